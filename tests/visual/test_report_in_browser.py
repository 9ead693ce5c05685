"""``plan --report``: the self-contained HTML report, opened in headless Chromium as a person would."""

from __future__ import annotations

import io
import re
from pathlib import Path

import numpy as np
from PIL import Image

from chromium import inspect_page  # tests/visual/chromium.py (pytest puts this folder on sys.path)

PAGE_STATE = """({
  images: [...document.images].map(i => ({alt: i.alt, ok: i.complete && i.naturalWidth > 0})),
  video: (v => v && {ready: v.readyState, duration: v.duration, width: v.videoWidth})(document.querySelector('video')),
  summary: (t => t && t.innerText)(document.querySelector('#summary-table')),
  sections: [...document.querySelectorAll('section')].map(s => s.id),
  timeline: [...document.querySelectorAll('#trace details summary')].map(s => s.innerText),
  external: [...document.querySelectorAll('[src]')].map(e => e.getAttribute('src')).filter(s => !s.startsWith('data:')),
})"""
VIDEO_READY = "(v => !v || v.readyState >= 2)(document.querySelector('video'))"


def test_the_report_is_one_self_contained_file(report_run) -> None:
    html = report_run.report.read_text(encoding="utf-8")
    sources = re.findall(r"src='([^']*)'", html)
    assert sources and all(s.startswith("data:") for s in sources)
    assert "<link rel='stylesheet'" not in html and "http://" not in html.replace("http://www.w3.org", "")
    assert not list(report_run.report.parent.glob(".*part*"))


def test_the_report_loads_in_headless_chromium_with_every_part(report_run) -> None:
    result = inspect_page(report_run.report, PAGE_STATE, VIDEO_READY)
    state = result.value
    assert result.console == [], result.console  # no errors, no warnings, nothing logged
    assert state["sections"] == ["summary", "network", "snapshots", "video-section", "trace", "final"]
    run = report_run.run
    for row in ("network depth d", "objects re-arranged", "task planning (s)", "motion planning (s)",
                "motion-planning attempts"):
        assert row in state["summary"]
    assert f"network depth d\t{run['depth']}" in state["summary"]
    alts = [i["alt"] for i in state["images"]]
    assert alts == ["graph network", *[f"G{i}" for i in range(run["depth"])], "final scene"]
    assert all(i["ok"] for i in state["images"]), state["images"]
    assert state["video"]["ready"] >= 2 and state["video"]["duration"] > 0.5 and state["video"]["width"] == 320
    assert [t.split(" — ")[0] for t in state["timeline"]][1:] == [f"G{i}" for i in range(run["depth"])]
    assert state["external"] == []
    shot = np.asarray(Image.open(io.BytesIO(result.screenshot)).convert("RGB")).astype(int)
    assert shot.shape[0] > 500 and shot.shape[1] > 800
    assert shot.std() > 20  # not a blank page: text, tables and pictures
    assert len(np.unique(shot.reshape(-1, 3) // 16, axis=0)) > 50


def test_a_report_alone_makes_its_own_pictures_and_leaves_no_scratch(tmp_path, monkeypatch) -> None:
    import tempfile

    from click.testing import CliRunner

    from tmp_idan_cli.cli.main import cli

    scratch = tmp_path / "tmp"
    scratch.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))
    report = tmp_path / "alone.html"
    scenario = str(Path(__file__).resolve().parents[2] / "scenarios" / "target-free.yaml")
    result = CliRunner().invoke(cli, ["plan", scenario, "--report", str(report)], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    html = report.read_text(encoding="utf-8")
    assert "alt='G0' src='data:image/png;base64," in html and "<video id='video'" in html
    assert "src='data:video/mp4;base64," in html
    assert list(scratch.iterdir()) == []  # the pictures made for the report are gone
    assert sorted(p.name for p in tmp_path.iterdir()) == ["alone.html", "tmp"]
