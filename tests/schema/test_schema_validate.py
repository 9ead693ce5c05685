"""``validate_path``: kind detection, summaries, JSON Schema, and a light import."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from schema_paths import ROOT

from tmp_idan_cli.errors import SchemaError, SemanticError
from tmp_idan_cli.schema.validate import (
    FileKind,
    domain_json_schema,
    scenario_json_schema,
    validate_path,
)


def test_domain_summary(at_root: Path) -> None:
    report = validate_path("domains/baxter-clutter.yaml")
    assert (report.kind, report.name, report.path) == (FileKind.DOMAIN, "baxter-clutter", "domains/baxter-clutter.yaml")
    assert report.summary["nodes"] == 8 and report.summary["hyper_arcs"] == 16
    assert report.summary["terminals"] == {"target_retrieved": "success", "object_stored": "failure",
                                          "object_buffered": "failure", "object_pushed": "failure"}
    assert report.warnings == ()


def test_scenario_summary(at_root: Path) -> None:
    report = validate_path("scenarios/clutter-15.yaml")
    assert report.kind is FileKind.SCENARIO and report.name == "clutter-15"
    assert report.summary["objects"] == 15 and report.summary["generated"] is True
    assert report.summary["cylinders"] + report.summary["boxes"] == 15


def test_scenario_summary_lists_the_generated_objects(at_root: Path) -> None:
    report = validate_path("scenarios/shelf-30.yaml")
    s = report.summary
    assert s["layout"] == "rows" and s["grasps"] == ["side"] and s["ceiling"] == 0.18
    listed = s["generated_objects"]
    scenario = report.loaded.scenario  # type: ignore[union-attr]
    assert [o["id"] for o in listed] == [o.id for o in scenario.objects]
    assert all(tuple(o["position"]) == obj.position for o, obj in zip(listed, scenario.objects))
    assert "generated_objects" not in validate_path("scenarios/blocked-target.yaml").summary


def test_andor_by_suffix_and_by_format(at_root: Path, tmp_path: Path) -> None:
    report = validate_path("tests/fixtures/andor/shared/tmp-idan-clutter.txt")
    assert report.kind is FileKind.ANDOR and report.summary["goal"] == "done"
    renamed = tmp_path / "graph.andor"
    renamed.write_text((ROOT / "tests/fixtures/andor/shared/tmp-idan-clutter.txt").read_text())
    assert validate_path(str(renamed), format="andor").summary["hyper_arcs"] == 19


def test_format_forces_the_kind(at_root: Path) -> None:
    # read as a scenario, a domain is named for what it is, not listed as a dozen unknown keys
    with pytest.raises(SchemaError) as info:
        validate_path("domains/pick-place.yaml", format="scenario")
    assert [p.message for p in info.value.problems] == [
        "this is a domain file (it has 'hyper_arcs'), expected a scenario file such as scenarios/clutter-4.yaml"]


def test_undetectable_kind(tmp_path: Path) -> None:
    path = tmp_path / "x.yaml"
    path.write_text("name: what\n")
    with pytest.raises(SchemaError, match="cannot tell whether this is a domain or a scenario"):
        validate_path(str(path))


def test_invalid_file_raises_with_every_problem(at_root: Path) -> None:
    with pytest.raises(SemanticError) as info:
        validate_path("tests/fixtures/domains/invalid/action-destination.yaml")
    assert len(info.value.problems) == 5


def test_json_schemas() -> None:
    domain = domain_json_schema()
    assert set(domain["required"]) == {"name", "nodes", "hyper_arcs"}
    assert domain["additionalProperties"] is False
    scenario = scenario_json_schema()
    assert {"domain", "objects", "clutter", "target", "limits"} <= set(scenario["properties"])
    json.dumps(domain), json.dumps(scenario)


def test_validate_imports_nothing_heavy() -> None:
    code = ("import sys, time; t = time.perf_counter()\n"
            "from tmp_idan_cli.schema.validate import validate_path\n"
            "validate_path('domains/baxter-clutter.yaml')\n"
            "print(time.perf_counter() - t)\n"
            "print(','.join(m for m in ('numpy', 'rich', 'pybullet', 'ompl', 'click') if m in sys.modules))\n")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    seconds, heavy = out.stdout.splitlines()
    assert heavy == ""  # its start-up time is measured and reported, not asserted
    assert float(seconds) > 0
