"""``tmp-idan graph``: a domain's AND/OR graph and a run's network in every output format."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from click.testing import CliRunner
from PIL import Image

from tmp_idan_cli.cli.main import cli
from tmp_idan_cli.schema.domain_loader import load_domain

ROOT = Path(__file__).resolve().parents[2]
DOMAIN = ROOT / "domains" / "baxter-clutter.yaml"
SVG = "{http://www.w3.org/2000/svg}"


def graph(*args: str) -> object:
    return CliRunner().invoke(cli, ["graph", *args], catch_exceptions=False)


def svg_texts(path: Path) -> tuple[ET.Element, list[str]]:
    root = ET.parse(path).getroot()
    assert root.tag == f"{SVG}svg"
    return root, [t.text or "" for t in root.iter(f"{SVG}text")]


def groups(root: ET.Element) -> dict[str, ET.Element]:
    return {el.get("id", ""): el for el in root.iter() if el.get("id")}


def test_domain_svg_names_every_node_and_hyper_arc_and_colours_terminals(tmp_path: Path) -> None:
    out = tmp_path / "g.svg"
    result = graph(str(DOMAIN), "-o", str(out))
    assert result.exit_code == 0, result.output
    root, texts = svg_texts(out)
    domain = load_domain(str(DOMAIN)).domain
    by_id = groups(root)
    for node in [*domain.nodes, domain.virtual]:
        assert node in texts and f"node:{node}" in by_id, node
    for arc_id, arc in domain.hyper_arcs.items():
        assert arc_id in texts and f"arc:{arc_id}" in by_id, arc_id
        for child in arc.children:  # one line per child into the AND junction
            assert f"arc:{arc_id}:{child}" in by_id
    assert "2" in texts and "10 + 4 d_target + 0.5 d_base + 0.5 d_left + size" in texts  # costs
    rect = lambda key: by_id[key].find(f"{SVG}rect")  # noqa: E731
    assert rect("node:target_retrieved").get("fill") == "#d8f5d8"  # success terminal: green
    assert rect("node:object_stored").get("fill") == "#fadada"  # failure terminal: red
    assert rect("node:init").get("stroke-dasharray")  # the virtual node is dashed
    assert "success terminal" in texts and "virtual node n^v" in texts


def test_an_and_arc_joins_the_children_of_a_hyper_arc_with_several(tmp_path: Path) -> None:
    source = ROOT / "tests" / "fixtures" / "andor" / "valid" / "quirks.txt"
    out = tmp_path / "a.svg"
    assert graph(str(source), "-o", str(out)).exit_code == 0
    from tmp_idan_cli.schema.andor_text import read_andor

    domain = read_andor(str(source), goal_required=False).domain
    by_id = groups(ET.parse(out).getroot())
    multi = [a for a, h in domain.hyper_arcs.items() if len(set(h.children)) > 1]
    assert multi, "the fixture has an AND hyper-arc"
    assert all(f"and:{a}" in by_id for a in multi)
    assert not any(f"and:{a}" in by_id for a, h in domain.hyper_arcs.items() if len(set(h.children)) == 1)


def test_domain_dot_mermaid_and_png(tmp_path: Path) -> None:
    domain = load_domain(str(DOMAIN)).domain
    for suffix in (".dot", ".mmd"):
        out = tmp_path / f"g{suffix}"
        assert graph(str(DOMAIN), "-o", str(out)).exit_code == 0
        text = out.read_text()
        assert all(n in text for n in domain.nodes) and all(a in text for a in domain.hyper_arcs)
    assert (tmp_path / "g.dot").read_text().startswith('digraph "baxter-clutter"')
    assert (tmp_path / "g.mmd").read_text().startswith("flowchart BT")
    png = tmp_path / "g.png"
    assert graph(str(DOMAIN), "-o", str(png)).exit_code == 0
    with Image.open(png) as image:
        assert image.format == "PNG" and image.width > 400 and image.height > 300
        colours = image.convert("RGB").getcolors(1 << 20)
        assert colours is not None and len(colours) > 20  # drawn, not blank
    stdout = graph(str(DOMAIN))
    assert stdout.exit_code == 0 and stdout.output.startswith('digraph "baxter-clutter"')


def test_network_drawing_shows_each_graph_chosen_and_excluded_arcs_and_outcome(blocked_run, tmp_path: Path) -> None:
    run = blocked_run.run
    out = tmp_path / "n.svg"
    result = graph("--network", str(blocked_run.json_file), "-o", str(out))
    assert result.exit_code == 0, result.output
    root, texts = svg_texts(out)
    by_id = groups(root)
    events = run["events"]
    grown = [e for e in events if e["type"] == "GraphGrown"]
    assert len(grown) == run["depth"] == 4
    for e in grown:
        assert f"graph:G{e['graph']}" in by_id and e["label"] in texts
    joined = "\n".join(texts)
    carried = [e["candidate"] for e in events if e["type"] == "StateChosen"]
    excluded = [e for e in events if e["type"] == "CandidateExcluded"]
    assert excluded, "blocked-target excludes the blocked grasps"
    for e in excluded:
        c = e["candidate"]
        assert f"x {c['hyper_arc']}({c['object']}): {e['status']}" in texts
    for c in carried:
        assert f"{c['hyper_arc']}({c['object']})" in joined
    ends = [e for e in events if e["type"] == "GraphEnded"]
    for e in ends:
        assert any(t.startswith(f"ended: {e['terminal']}") for t in texts if t)
    assert "target_retrieved" in texts and texts.count("object_stored") == 3
    # each hyper-arc carried out leads to the node the domain says it achieves, in each graph
    parents = {a: h.parent for a, h in load_domain(str(DOMAIN)).domain.hyper_arcs.items()}
    graph_of = None
    for e in events:
        if e["type"] == "StateChosen":
            graph_of = e
        elif e["type"] == "Acknowledged" and e["ack"]["status"] == "success" and graph_of is not None:
            assert f"node:G{e['graph']}:{parents[graph_of['candidate']['hyper_arc']]}" in by_id
    for suffix, head in ((".dot", "digraph network"), (".mmd", "flowchart LR")):
        text_out = tmp_path / f"n{suffix}"
        assert graph("--network", str(blocked_run.json_file), "-o", str(text_out)).exit_code == 0
        text = text_out.read_text()
        assert text.startswith(head) and all(f"INIT#{i}" in text for i in range(4))
    png = tmp_path / "n.png"
    assert graph("--network", str(blocked_run.json_file), "-o", str(png)).exit_code == 0
    with Image.open(png) as image:
        assert image.format == "PNG" and image.width > 800


@pytest.mark.parametrize("content, message", [
    ("{not json", "not a run report: invalid JSON"),
    ('{"scenario": "x"}', "not a run report (missing status, depth, events)"),
    ('{"status": "solved", "depth": 1, "events": [1]}', "not a run report (its events have no 'type')"),
])
def test_a_network_file_that_is_not_a_run_report_exits_2_naming_it(tmp_path: Path, content: str, message: str) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text(content)
    result = graph("--network", str(bad), "-o", str(tmp_path / "n.svg"))
    assert result.exit_code == 2
    assert result.stderr.startswith(f"{bad}:1:") and message in result.stderr
    assert "Traceback" not in result.output and not (tmp_path / "n.svg").exists()


def test_graph_output_with_an_unknown_suffix_or_folder_exits_2(tmp_path: Path) -> None:
    result = graph(str(DOMAIN), "-o", str(tmp_path / "g.pdf"))
    assert result.exit_code == 2 and f"{tmp_path / 'g.pdf'}:1:1: --output: unknown suffix '.pdf'" in result.stderr
    missing = tmp_path / "no" / "g.svg"
    result = graph(str(DOMAIN), "-o", str(missing))
    assert result.exit_code == 2 and f"{missing}:1:1: --output: cannot write: folder" in result.stderr


def test_a_run_whose_scenario_cannot_be_found_needs_its_domain(blocked_run, tmp_path: Path) -> None:
    import json

    moved = tmp_path / "run.json"
    moved.write_text(json.dumps({**blocked_run.run, "scenario": "gone/blocked-target.yaml"}))
    result = graph("--network", str(moved), "-o", str(tmp_path / "n.svg"))
    assert result.exit_code == 2 and f"{moved}:1:1: scenario: cannot find the scenario" in result.stderr
    assert "--domain FILE" in result.stderr
    result = graph("--network", str(moved), "--domain", str(DOMAIN), "-o", str(tmp_path / "n.svg"))
    assert result.exit_code == 0 and "INIT#3" in (tmp_path / "n.svg").read_text()
