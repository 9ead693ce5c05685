"""Every field of the scenario schema carries a description (an editor shows it), and every number
its unit or range, as ``tmp-idan schema scenario`` prints them."""

from __future__ import annotations

import re
from typing import Any

from tmp_idan_cli.schema.validate import scenario_json_schema

UNIT_OR_RANGE = re.compile(r"\b(m|s|kg|rad)\b|\d\.\.\d|\(0\.\.1\)|\d+\.\.\d+")


def _fields(schema: dict[str, Any]) -> list[tuple[str, dict[str, Any]]]:
    out = [(f"root.{k}", v) for k, v in schema["properties"].items()]
    for name, model in schema.get("$defs", {}).items():
        out += [(f"{name}.{k}", v) for k, v in model.get("properties", {}).items()]
    return out


def _is_number(field: dict[str, Any]) -> bool:
    text = str(field)
    return "'number'" in text or "'integer'" in text


def test_every_scenario_field_is_described() -> None:
    fields = _fields(scenario_json_schema())
    assert len(fields) > 30
    missing = [name for name, field in fields if not field.get("description")]
    assert missing == []


def test_every_number_states_its_unit_or_range() -> None:
    vague = [name for name, field in _fields(scenario_json_schema())
             if _is_number(field) and not UNIT_OR_RANGE.search(field["description"])]
    assert vague == []
