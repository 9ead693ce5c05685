"""The ANDOR text reader and the YAML writer: the authors' files load and round-trip."""

from __future__ import annotations

from pathlib import Path

import pytest
from schema_paths import ROOT, SHARED_ANDOR

from tmp_idan_cli.errors import InputSyntaxError
from tmp_idan_cli.schema.andor_text import parse_andor, read_andor
from tmp_idan_cli.schema.domain import Cost, Domain, HyperArc, Node
from tmp_idan_cli.schema.domain_loader import load_domain, parse_domain
from tmp_idan_cli.schema.domain_writer import domain_to_yaml

# name, nodes, hyper-arcs, goal of each shared file (counted by hand from the files)
EXPECTED = {
    "simple-task-dual.txt": ("simpletaskdual", 25, 29, "done"),
    "table-assembly-1leg.txt": ("TableAssembly", 6, 7, "Table_FinalPose"),
    "tmp-benchmark-hanoi.txt": ("hanoi", 50, 61, "done"),
    "tmp-benchmark-nonmonotonic.txt": ("nonmonotonic", 34, 47, "finish"),
    "tmp-idan-clutter.txt": ("tamp", 13, 19, "done"),
}


def test_all_five_shared_files_are_present() -> None:
    assert sorted(p.name for p in SHARED_ANDOR) == sorted(EXPECTED)


@pytest.mark.parametrize("path", SHARED_ANDOR, ids=lambda p: p.name)
def test_shared_file_loads(path: Path) -> None:
    domain = read_andor(str(path)).domain
    name, nodes, arcs, goal = EXPECTED[path.name]
    assert (domain.name, len(domain.nodes), len(domain.hyper_arcs), domain.goal) == (name, nodes, arcs, goal)
    assert domain.virtual is None


@pytest.mark.parametrize("path", SHARED_ANDOR, ids=lambda p: p.name)
def test_shared_file_round_trips_through_yaml(path: Path, tmp_path: Path) -> None:
    domain = read_andor(str(path)).domain
    text = domain_to_yaml(domain, source=path.name)
    assert text.startswith(f"# Domain '{domain.name}', converted from {path.name}")
    out = tmp_path / "converted.yaml"
    out.write_text(text, encoding="utf-8")
    again = load_domain(str(out)).domain
    assert again == domain
    assert list(again.hyper_arcs) == list(domain.hyper_arcs)  # declaration order breaks ties


def test_quirks_of_real_files_are_warnings() -> None:
    hanoi = {w.message for w in read_andor(str(ROOT / "tests/fixtures/andor/shared/tmp-benchmark-hanoi.txt")).warnings}
    assert "hyper-arc 'h31' repeats 'h25' (same children and parent 'stage')" in hanoi
    assert "node 'pl211' leads nowhere: it is no hyper-arc's child and not the goal" in hanoi
    table = read_andor(str(ROOT / "tests/fixtures/andor/shared/table-assembly-1leg.txt")).warnings
    assert [(w.line, w.key_path) for w in table] == [(18, "hyper_arcs.h4_human"), (20, "hyper_arcs.h5_human")]


def test_costs_and_children_are_kept() -> None:
    domain = parse_andor("g 3 c\na 0\nb 0.5\nc 1\nh 2 c 2.25 -\na\nb\n", "g.txt").domain
    assert domain.nodes["b"] == Node(cost=0.5)
    assert domain.hyper_arcs["h"] == HyperArc(children=["a", "b"], parent="c", cost=2.25)


def test_crlf_line_endings() -> None:
    assert parse_andor("g 2 b\r\na 0\r\nb 0\r\nh 1 b 1 -\r\na\r\n").domain.goal == "b"


def test_syntax_error_carries_earlier_warnings() -> None:
    with pytest.raises(InputSyntaxError) as info:
        parse_andor("g 2 b\na 0\n\nb 0\nh 1 b x -\na\n", "w.txt")
    assert [str(p) for p in info.value.problems] == ["w.txt:5:7: cost 'x' is not a number"]
    assert [w.line for w in info.value.warnings] == [3]


def test_writer_quotes_what_yaml_would_misread() -> None:
    domain = Domain(name="yes", description="a: b", virtual="on", nodes={
        "1": Node(cost=0.1, description="x"), "null": Node(terminal="success"), "plain_id": Node()},
        hyper_arcs={"h 1": HyperArc(children=["on"], parent="1", object="any", when=["reachable"],
                                    cost=Cost(constant=1.5, terms={"size": 2}),
                                    actions=[{"skill": "pick", "arm": "left"}]),
                    "h2": HyperArc(children=["1"], parent="null", object="held",
                                   actions=[{"skill": "place", "arm": "left", "to": "goal"}])})
    assert parse_domain(domain_to_yaml(domain)).domain == domain
