"""Schema layer: pydantic validation errors → short positioned ``Problem``s.

A pydantic ``loc`` is walked against the loaded data: parts that do not exist in the data are union
tags (``number``, ``cost``, ``str-enum[Place]``) and are dropped, ``[key]`` means the error is about a
mapping key.  Messages are rewritten into the project's short forms (``unknown key 'colour'``,
``expected a number``, ``must be ≥ 0``); enum errors list the allowed values.  Every loader
starts and validates its document through ``start_document`` and ``validate_document``.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from functools import cache
from typing import Any, TypeVar, get_args

from pydantic import BaseModel, ValidationError

from tmp_idan_cli.errors import Problem, SchemaError, SemanticError
from tmp_idan_cli.schema.problems import Collector, duplicate_problems
from tmp_idan_cli.schema.yaml_positions import KeyPath, YamlDocument

_TYPE_WORDS = {
    "float_type": "expected a number",
    "float_parsing": "expected a number",
    "finite_number": "expected a finite number",
    "int_type": "expected an integer",
    "int_parsing": "expected an integer",
    "int_from_float": "expected an integer",
    "string_type": "expected a string",
    "bool_type": "expected true or false",
    "bool_parsing": "expected true or false",
    "list_type": "expected a list",
    "tuple_type": "expected a list",
    "dict_type": "expected a mapping",
    "model_type": "expected a mapping",
    "model_attributes_type": "expected a mapping",
}

_BOUNDS = {"greater_than_equal": ("≥", "ge"), "greater_than": (">", "gt"),
           "less_than_equal": ("≤", "le"), "less_than": ("<", "lt")}


@dataclass(frozen=True)
class _Finding:
    path: KeyPath
    message: str
    at_key: bool
    expected: tuple[str, ...] = ()  # enum choices, merged across union branches


def _resolve(loc: tuple[Any, ...], data: Any, missing: bool) -> tuple[KeyPath, bool]:
    """The data path a ``loc`` names, and whether the error is about a mapping key.

    With ``missing`` the last part is a key absent from the data and is kept as the path's end.
    """
    path: list[str | int] = []
    node = data
    for index, part in enumerate(loc):
        if part == "[key]":
            return tuple(path), True
        if isinstance(node, dict) and part in node:
            path.append(part)
            node = node[part]
        elif isinstance(node, list) and isinstance(part, int) and 0 <= part < len(node):
            path.append(part)
            node = node[part]
        elif missing and index == len(loc) - 1:
            path.append(part)
        # otherwise a union tag: skip it
    return tuple(path), False


def _choices(ctx: dict[str, Any] | None, key: str) -> tuple[str, ...]:
    return tuple(re.findall(r"'([^']*)'", str((ctx or {}).get(key, ""))))


def _plain(value: Any) -> str:
    return repr(value) if not isinstance(value, str) else f"'{value}'"


def _finding(error: dict[str, Any], data: Any) -> _Finding:
    kind = error["type"]
    ctx = error.get("ctx")
    path, about_key = _resolve(error["loc"], data, kind == "missing")
    got = error.get("input")
    if kind == "extra_forbidden":
        return _Finding(path, f"unknown key {_plain(path[-1])}", True)
    if kind == "missing" and isinstance(error["loc"][-1], int):  # a fixed-length list too short
        return _Finding(path[:-1], f"missing item {error['loc'][-1] + 1} (got {error['loc'][-1]} items)", False)
    if kind in ("missing", "union_tag_not_found"):
        name = error["loc"][-1] if kind == "missing" else str(ctx["discriminator"]).strip("'")
        return _Finding(path[:-1] if kind == "missing" else path, f"missing required key '{name}'", True)
    if kind == "union_tag_invalid":
        name = str(ctx["discriminator"]).strip("'")
        return _Finding(path + (name,), f"unknown {name} {_plain(ctx['tag'])}", False,
                        _choices(ctx, "expected_tags"))
    if kind in ("enum", "literal_error"):
        what = "key" if about_key else "value"
        if about_key and path[-2:-1] == ("terms",):
            what = "cost term"
        return _Finding(path, f"unknown {what} {_plain(got)}", about_key, _choices(ctx, "expected"))
    if about_key:
        return _Finding(path, f"invalid key {_plain(got)}: {_TYPE_WORDS.get(kind, error['msg'])}", True)
    if kind in _BOUNDS:
        sign, name = _BOUNDS[kind]
        return _Finding(path, f"must be {sign} {_number(ctx[name])} (got {_plain(got)})", False)
    if kind in ("too_short", "too_long"):
        return _Finding(path, _length_message(kind, ctx, got), False)
    if kind == "value_error":
        return _Finding(path, str(error["msg"]).removeprefix("Value error, "), False)
    if kind in _TYPE_WORDS:
        return _Finding(path, f"{_TYPE_WORDS[kind]} (got {_plain(got)})", False)
    message = str(error["msg"])
    return _Finding(path, message[:1].lower() + message[1:], False)


def _number(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _length_message(kind: str, ctx: dict[str, Any] | None, got: Any) -> str:
    ctx = ctx or {}
    low, high = ctx.get("min_length"), ctx.get("max_length")
    actual = ctx.get("actual_length", len(got) if hasattr(got, "__len__") else "?")
    if kind == "too_short" and (high is None or low != high):
        return f"expected at least {low} item{'s' if low != 1 else ''} (got {actual})"
    if kind == "too_long" and (low is None or low != high):
        return f"expected at most {high} items (got {actual})"
    return f"expected exactly {low if low is not None else high} items (got {actual})"


@cache
def known_keys(model: type[BaseModel]) -> frozenset[str]:
    """Every field name of ``model`` and the models nested in it (the vocabulary for key hints)."""
    names: set[str] = set()
    pending: list[Any] = [model]
    seen: set[Any] = set()
    while pending:
        kind = pending.pop()
        if kind in seen:
            continue
        seen.add(kind)
        if isinstance(kind, type) and issubclass(kind, BaseModel):
            names.update(kind.model_fields)
            pending += [f.annotation for f in kind.model_fields.values()]
        else:
            pending += list(get_args(kind))
    return frozenset(names)


def _with_hint(found: _Finding, error: dict[str, Any], vocabulary: frozenset[str]) -> _Finding:
    if error["type"] != "extra_forbidden" or not isinstance(found.path[-1], str):
        return found
    if found.path[-1] in vocabulary:  # a real key, of another model (``size`` on a cylinder)
        return _Finding(found.path, f"{found.message} (not allowed here)", found.at_key)
    close = difflib.get_close_matches(found.path[-1], sorted(vocabulary), n=1, cutoff=0.75)
    if not close:
        return found
    return _Finding(found.path, f"{found.message} (did you mean '{close[0]}'?)", found.at_key)


def validation_problems(exc: ValidationError, doc: YamlDocument,
                        model: type[BaseModel] | None = None) -> list[Problem]:
    """Every error of ``exc`` as a ``Problem`` positioned in ``doc``; union branches merged.

    With ``model``, an unknown key close to one of its field names gets a "did you mean" hint.
    """
    vocabulary = known_keys(model) if model is not None else frozenset()
    merged: dict[tuple[KeyPath, str], _Finding] = {}
    for error in exc.errors():
        found = _with_hint(_finding(error, doc.data), error, vocabulary)
        key = (found.path, found.message)
        if key in merged:  # one enum error per union branch: list every branch's choices once
            old = merged[key]
            extra = tuple(c for c in found.expected if c not in old.expected)
            merged[key] = _Finding(old.path, old.message, old.at_key, old.expected + extra)
        elif found.expected or not any(p == found.path for p, _ in merged):
            merged[key] = found
    problems = []
    for found in merged.values():
        message = found.message
        if found.expected:
            message += f" (expected one of: {', '.join(found.expected)})"
        problems.append(doc.problem(found.path, message, at_key=found.at_key))
    return problems


M = TypeVar("M", bound=BaseModel)


def start_document(doc: YamlDocument, not_a_mapping: str) -> Collector:
    """A collector holding the document's duplicate keys; raises ``not_a_mapping`` at once unless
    the document is a mapping (nothing else can be checked then)."""
    found = Collector()
    found.add(SemanticError, duplicate_problems(doc))
    if not isinstance(doc.data, dict):
        found.add(SchemaError, [doc.problem((), not_a_mapping)])
        found.raise_if_errors()
    return found


def validate_document(doc: YamlDocument, model: type[M], found: Collector) -> M:
    """The document as ``model``; on schema errors raises them with everything found so far."""
    try:
        return model.model_validate(doc.data)
    except ValidationError as exc:
        found.add(SchemaError, validation_problems(exc, doc, model))
        found.raise_if_errors()
        raise AssertionError("unreachable: schema errors were just added") from exc
