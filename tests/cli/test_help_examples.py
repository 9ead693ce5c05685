"""Every example in every ``--help`` runs from a fresh clone, and the README's two first commands are
the ones CI runs.

The examples are found generically (the group's help and every command in the registry, so a new
command's examples are covered too) and run in-process in a folder holding only what a clone
has: ``domains/`` and ``scenarios/`` (linked), so that outputs such as ``-o clutter.yaml`` land in
a temporary folder.  Shell globs and ``> file`` are handled as a shell would.  ``bench`` examples
run with a stand-in executor (a sweep of the real simulator takes minutes; its own tests run a
small real one): options, the up-front checks of every run's scenario, tables and plots are real.
"""

from __future__ import annotations

import glob
import re
import shlex
import tomllib
from pathlib import Path
from typing import Any, Iterator, Sequence

import pytest
from click.testing import CliRunner

from tmp_idan_cli.cli.main import COMMANDS, cli

ROOT = Path(__file__).resolve().parents[2]
runner = CliRunner()


def help_text(command: str | None) -> str:
    result = runner.invoke(cli, ([command] if command else []) + ["--help"], catch_exceptions=False)
    assert result.exit_code == 0, result.output
    return result.output


def examples_in(text: str) -> list[str]:
    """The ``tmp-idan ...`` lines of the help's Example(s) block."""
    found, inside = [], False
    for line in text.splitlines():
        if re.fullmatch(r"\s*Examples?:\s*", line):
            inside = True
        elif inside and line.strip().startswith("tmp-idan "):
            found.append(line.strip())
        elif inside and not line.strip():
            inside = False
    return found


def all_examples() -> list[str]:
    examples: list[str] = []
    for command in [None, *COMMANDS]:
        examples += [e for e in examples_in(help_text(command)) if e not in examples]
    return examples


def test_every_command_shows_examples() -> None:
    for command in COMMANDS:
        assert examples_in(help_text(command)), command
    assert len(all_examples()) >= len(COMMANDS)


def fake_row(spec: Any) -> dict[str, Any]:
    d = 2
    return {"objects": spec.objects, "run": spec.run, "seed": spec.seed, "selection": spec.selection,
            "target": "obj01", "status": "solved", "solved": True, "d": d, "objects_rearranged": d - 1,
            "rearranged": ["obj02"], "tp_s": 1e-3, "tp_search_s": 1e-3, "mp_attempts": 5, "executions": 3,
            "execution_s": 2.0, "mp_s": 0.1, "wall_s": 1.0, "peak_rss_mb": 190.0, "tp_graph_median_ms": 0.5,
            "mp_attempt_median_ms": 12.0,
            "graphs": [{"engine_s": 0.1, "search_s": 1e-3, "geometry_s": 0.099, "attempts": 5, "motion_s": 0.1,
                        "executions": 3, "execution_s": 2.0}] * d}


def stand_in(specs: Sequence[Any], workers: int = 1, scheduler: str | None = None) -> Iterator[Any]:
    for spec in specs:
        yield spec, fake_row(spec)


@pytest.fixture
def clone(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    for folder in ("domains", "scenarios"):
        (tmp_path / folder).symlink_to(ROOT / folder, target_is_directory=True)
    monkeypatch.chdir(tmp_path)
    return tmp_path


def examples_by_command() -> dict[str, list[str]]:
    """Each help's examples in order: a later one may read what an earlier one wrote (``> run.json``)."""
    grouped: dict[str, list[str]] = {}
    for command in [None, *COMMANDS]:
        grouped[command or "tmp-idan"] = examples_in(help_text(command))
    return grouped


def run_example(example: str, clone: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    words = shlex.split(example)[1:]
    redirect = None
    if ">" in words:
        at = words.index(">")
        words, redirect = words[:at], words[at + 1]
    args: list[str] = []
    for word in words:
        args += sorted(glob.glob(word)) if any(c in word for c in "*?[") else [word]
    if args[0] == "bench":
        from tmp_idan_cli.bench.executors import EXECUTORS

        for name in EXECUTORS:
            monkeypatch.setitem(EXECUTORS, name, stand_in)
    result = runner.invoke(cli, args)
    assert result.exit_code == 0, f"{example}\n{result.output[-3000:]}"
    assert "Traceback" not in result.output
    if redirect is not None:
        (clone / redirect).write_text(result.stdout)
        assert (clone / redirect).stat().st_size > 0


@pytest.mark.parametrize("command", list(examples_by_command()))
def test_help_examples_run_from_a_clone(command: str, clone: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """One command's examples, in the order its help gives them, in one fresh clone."""
    for example in examples_by_command()[command]:
        run_example(example, clone, monkeypatch)


def readme_commands() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    quick = text[text.index("## Quick start"):text.index("## What a run shows")]
    return re.findall(r"```bash\n(.+?)\n```", quick)


def test_the_readme_test_command_is_the_one_ci_runs() -> None:
    install, test = readme_commands()
    assert install.startswith("python3 -m venv .venv && ") and "pip install -e . " in install
    assert test.startswith("python3 -m venv .venv && ") and "pip install -e '.[test]'" in test
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    assert test in ci


def test_bench_needs_an_extra_that_the_tests_include() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    core = " ".join(project["dependencies"])
    extras = project["optional-dependencies"]
    for heavy in ("unified-planning", "up-fast-downward", "dask", "distributed"):
        assert heavy not in core and any(d.startswith(heavy) for d in extras["bench"]), heavy
    assert "tmp-idan[bench]" in extras["test"] and any(d.startswith("hypothesis") for d in extras["test"])
