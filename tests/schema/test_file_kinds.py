"""One rule for ANDOR text and one ``--format`` vocabulary, for ``validate`` and the graph commands alike."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from schema_paths import FIXTURES

from tmp_idan_cli.errors import InputError
from tmp_idan_cli.schema.file_kinds import ALL_FORMATS, GRAPH_FORMATS, FileKind, is_andor_text
from tmp_idan_cli.schema.graph_file import load_graph_file
from tmp_idan_cli.schema.validate import validate_path

SHARED = sorted((FIXTURES / "andor" / "shared").glob("*.txt"))[0]


def test_the_suffix_rule_ignores_case() -> None:
    assert is_andor_text("a/b.txt") and is_andor_text("B.TXT") and is_andor_text("c.Txt")
    assert not is_andor_text("d.yaml") and not is_andor_text("txt")


def test_an_upper_case_suffix_is_andor_text_everywhere(tmp_path: Path) -> None:
    upper = tmp_path / "GRAPH.TXT"
    shutil.copy(SHARED, upper)
    assert validate_path(str(upper)).kind is FileKind.ANDOR
    assert load_graph_file(str(upper)).domain.hyper_arcs == load_graph_file(str(SHARED)).domain.hyper_arcs


def test_a_forced_format_overrides_the_suffix(tmp_path: Path) -> None:
    renamed = tmp_path / "graph.yaml"
    shutil.copy(SHARED, renamed)
    assert validate_path(str(renamed), "andor").kind is FileKind.ANDOR
    assert load_graph_file(str(renamed), "andor").domain.hyper_arcs
    with pytest.raises(InputError):  # ANDOR text read as a domain YAML
        load_graph_file(str(renamed), "domain")


def test_the_graph_formats_are_a_subset_of_one_vocabulary() -> None:
    assert set(GRAPH_FORMATS) < set(ALL_FORMATS) and "scenario" not in GRAPH_FORMATS
