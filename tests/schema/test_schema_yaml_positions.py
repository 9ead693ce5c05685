"""YAML loading with positions: keys, items, duplicates, syntax errors, missing files."""

from __future__ import annotations

from pathlib import Path

import pytest

from tmp_idan_cli.errors import FileMissingError, InputSyntaxError
from tmp_idan_cli.schema.yaml_positions import Mark, format_path, load_yaml, parse_yaml

TEXT = """\
name: x
hyper_arcs:
  pick:
    children: [init, held]
    actions:
      - {skill: pick, arm: left}
"""


def test_positions_of_keys_values_and_items() -> None:
    doc = parse_yaml(TEXT, "d.yaml")
    assert doc.data["hyper_arcs"]["pick"]["children"] == ["init", "held"]
    assert doc.keys[("hyper_arcs", "pick")] == Mark(3, 3)
    assert doc.values[("name",)] == Mark(1, 7)
    assert doc.keys[("hyper_arcs", "pick", "children", 1)] == Mark(4, 22)
    assert doc.keys[("hyper_arcs", "pick", "actions", 0)] == Mark(6, 9)
    assert doc.keys[("hyper_arcs", "pick", "actions", 0, "arm")] == Mark(6, 23)


def test_missing_key_points_at_nearest_ancestor() -> None:
    doc = parse_yaml(TEXT, "d.yaml")
    problem = doc.problem(("hyper_arcs", "pick", "parent"), "missing")
    assert (problem.line, problem.column, problem.key_path) == (3, 3, "hyper_arcs.pick.parent")
    assert str(problem) == "d.yaml:3:3: hyper_arcs.pick.parent: missing"


def test_format_path() -> None:
    assert format_path(("objects", 3, "radius")) == "objects[3].radius"
    assert format_path(("hyper_arcs", "pick_target_left", "children", 0)) == "hyper_arcs.pick_target_left.children[0]"
    assert format_path(()) == ""


def test_every_duplicate_key_is_found_and_the_first_value_kept() -> None:
    doc = parse_yaml("a: 1\nb: {c: 1, c: 2}\na: 3\n", "d.yaml")
    assert [(d.path, d.mark, d.first) for d in doc.duplicates] == [
        (("b", "c"), Mark(2, 11), Mark(2, 5)),
        (("a",), Mark(3, 1), Mark(1, 1)),
    ]
    assert doc.data == {"a": 1, "b": {"c": 1}}


def test_syntax_error_has_the_parsers_position() -> None:
    with pytest.raises(InputSyntaxError) as info:
        parse_yaml("a: b: c\n", "bad.yaml")
    (problem,) = info.value.problems
    assert (problem.file, problem.line, problem.column) == ("bad.yaml", 1, 5)
    assert "mapping values are not allowed here" in problem.message


def test_recursive_alias_is_a_syntax_error() -> None:
    with pytest.raises(InputSyntaxError, match="recursive alias"):
        parse_yaml("a: &x [1, *x]\n", "r.yaml")


def test_scalars_keep_their_yaml_types() -> None:
    doc = parse_yaml("a: [1, 1.5, true, null, '2', 0x10]\n", "t.yaml")
    assert doc.data["a"] == [1, 1.5, True, None, "2", 16]
    assert isinstance(doc.data["a"][0], int) and isinstance(doc.data["a"][2], bool)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(FileMissingError) as info:
        load_yaml(str(tmp_path / "nope.yaml"))
    assert info.value.problems[0].message == "file not found"


def test_empty_file_is_none(tmp_path: Path) -> None:
    path = tmp_path / "empty.yaml"
    path.write_text("", encoding="utf-8")
    assert load_yaml(str(path)).data is None


@pytest.mark.parametrize(("text", "where", "words"), [
    ("a: !thing 1\n", (1, 4), "could not determine a constructor for the tag '!thing'"),
    ("a: 2001-13-45\n", (1, 4), "invalid YAML value '2001-13-45' for !!timestamp: month must be in 1..12"),
    ("a: !!bool maybe\n", (1, 4), "invalid YAML value 'maybe' for !!bool"),
    ("a: !!float\n", (1, 4), "invalid YAML value '' for !!float"),
    ("a: 1\n---\nb: 2\n", (2, 1), "expected a single document"),
])
def test_construction_errors_are_syntax_errors(text: str, where: tuple[int, int], words: str) -> None:
    with pytest.raises(InputSyntaxError) as info:
        parse_yaml(text, "c.yaml")
    (problem,) = info.value.problems
    assert (problem.line, problem.column) == where and words in problem.message
