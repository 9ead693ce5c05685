"""Schema layer: YAML loading that keeps the line and column of every key, value and sequence item.

The document is composed with ruamel.yaml (safe, pure Python) and turned into plain Python data by
hand, so that every mapping key and sequence item keeps its position and *every* duplicate key is
found (ruamel's own constructor stops at the first one).  Paths are tuples such as
``("hyper_arcs", "pick", "children", 0)``; ``format_path`` prints them as
``hyper_arcs.pick.children[0]``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Hashable

from ruamel.yaml import YAML
from ruamel.yaml.error import MarkedYAMLError, YAMLError
from ruamel.yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from tmp_idan_cli.errors import InputSyntaxError, Problem, Severity
from tmp_idan_cli.schema.input_file import read_text

__all__ = ["KeyPath", "Mark", "START", "YamlDocument", "format_path", "parse_yaml", "load_yaml",
           "read_text", "MAX_DEPTH", "MAX_VALUES"]

KeyPath = tuple[str | int, ...]

# Documented limits (README, "Limits"): the shipped files nest 5 levels and hold a few hundred
# values; without a bound, 500 levels overflow Python's stack and nine levels of ten aliases
# ("billion laughs") expand to 10^9 values.
MAX_DEPTH = 50
MAX_VALUES = 100_000


@dataclass(frozen=True)
class Mark:
    """A 1-based position in a file."""

    line: int
    column: int


START = Mark(1, 1)


@dataclass(frozen=True)
class Duplicate:
    """A mapping key written again at ``mark``; ``first`` is where it was first written."""

    path: KeyPath
    mark: Mark
    first: Mark


def format_path(path: KeyPath) -> str:
    """``("objects", 3, "radius")`` → ``objects[3].radius``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out


@dataclass
class YamlDocument:
    """Plain data plus the positions of its parts."""

    file: str
    data: Any
    keys: dict[KeyPath, Mark] = field(default_factory=dict)  # the key token, or the sequence item
    values: dict[KeyPath, Mark] = field(default_factory=dict)  # the value node
    duplicates: list[Duplicate] = field(default_factory=list)

    def _nearest(self, table: dict[KeyPath, Mark], path: KeyPath) -> Mark:
        # a path the data does not contain (a missing key) points at its nearest existing ancestor
        while path:
            if path in table:
                return table[path]
            path = path[:-1]
        return table.get((), START)

    def key_mark(self, path: KeyPath) -> Mark:
        return self._nearest(self.keys, path)

    def value_mark(self, path: KeyPath) -> Mark:
        if path in self.values:
            return self.values[path]
        return self._nearest(self.keys, path)

    def problem(
        self,
        path: KeyPath,
        message: str,
        *,
        at_key: bool = False,
        severity: Severity = Severity.ERROR,
    ) -> Problem:
        mark = self.key_mark(path) if at_key else self.value_mark(path)
        return Problem(self.file, mark.line, mark.column, format_path(path), message, severity)


def _mark(node: Node) -> Mark:
    return Mark(node.start_mark.line + 1, node.start_mark.column + 1)


def _too_much(file: str, node: Node, path: KeyPath, message: str) -> InputSyntaxError:
    return InputSyntaxError([Problem(file, *_pos(node), format_path(path), message)])


class _Builder:
    """Walks a composed node tree into plain data, recording positions and duplicates.

    Aliases are expanded here (the composer shares their nodes), so the count of values built is
    what bounds an alias bomb.
    """

    def __init__(self, yaml: YAML, doc: YamlDocument):
        self._constructor = yaml.constructor
        self._doc = doc
        self._active: set[int] = set()  # node ids on the current path: a recursive alias stops here
        self._values = 0

    def build(self, node: Node, path: KeyPath) -> Any:
        self._values += 1
        if self._values > MAX_VALUES:
            raise _too_much(self._doc.file, node, path, f"the document expands to more than {MAX_VALUES:,} "
                            "values (aliases repeated within aliases?): the limit for an input file")
        self._doc.values.setdefault(path, _mark(node))
        if isinstance(node, ScalarNode):
            return self._scalar(node, path)
        if id(node) in self._active:
            raise _too_much(self._doc.file, node, path, "recursive alias")
        if len(path) >= MAX_DEPTH:  # _bound_nesting bounds written nesting; aliases can add more
            raise _too_much(self._doc.file, node, path, f"nested more than {MAX_DEPTH} levels deep: the "
                            "limit for an input file")
        self._active.add(id(node))
        try:
            if isinstance(node, SequenceNode):
                return self._sequence(node, path)
            if isinstance(node, MappingNode):
                return self._mapping(node, path)
            raise AssertionError(f"unexpected YAML node {node!r}")
        finally:
            self._active.discard(id(node))

    def _scalar(self, node: ScalarNode, path: KeyPath) -> Any:
        try:
            return self._constructor.construct_object(node, deep=True)
        except MarkedYAMLError:
            raise
        except (ValueError, KeyError, IndexError, TypeError, OverflowError, AttributeError, YAMLError) as exc:
            # the resolver or an explicit tag matched and the constructor refused the text:
            # a timestamp with month 13, ``!!bool maybe``, an empty ``!!float``
            tag = str(node.tag).replace("tag:yaml.org,2002:", "!!")
            detail = f": {exc}" if isinstance(exc, ValueError) and str(exc) else ""
            raise _too_much(self._doc.file, node, path,
                            f"invalid YAML value {node.value!r} for {tag}{detail}") from None

    def _sequence(self, node: SequenceNode, path: KeyPath) -> list[Any]:
        items = []
        for index, item in enumerate(node.value):
            self._doc.keys[path + (index,)] = _mark(item)
            items.append(self.build(item, path + (index,)))
        return items

    def _mapping(self, node: MappingNode, path: KeyPath) -> dict[Hashable, Any]:
        out: dict[Hashable, Any] = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, ScalarNode):
                raise _too_much(self._doc.file, key_node, path, "a key must be a plain value")
            key = self._scalar(key_node, path)
            if not isinstance(key, Hashable):
                raise _too_much(self._doc.file, key_node, path, "a key must be a plain value")
            child = path + (key,)
            if key in out:
                # keep the first definition and go on: every duplicate is reported, not just one
                self._doc.duplicates.append(Duplicate(child, _mark(key_node), self._doc.keys[child]))
                continue
            self._doc.keys[child] = _mark(key_node)
            out[key] = self.build(value_node, child)
        return out


def _pos(node: Node) -> tuple[int, int]:
    m = _mark(node)
    return m.line, m.column


def _bound_nesting(yaml: YAML, file: str) -> None:
    """Refuse deep nesting while composing: ruamel's composer recurses once per level, so 500
    levels would exhaust Python's stack; the count is kept around its own ``compose_node``."""
    composer = yaml.composer
    compose_node = composer.compose_node
    depth = 0

    def bounded(parent: Any, index: Any) -> Any:
        nonlocal depth
        depth += 1
        try:
            if depth > MAX_DEPTH + 1:  # the root is level 0
                mark = composer.parser.peek_event().start_mark
                raise InputSyntaxError([Problem(file, mark.line + 1, mark.column + 1, "",
                                                f"nested more than {MAX_DEPTH} levels deep: the limit "
                                                "for an input file")])
            return compose_node(parent, index)
        finally:
            depth -= 1

    composer.compose_node = bounded


def parse_yaml(text: str, file: str) -> YamlDocument:
    """Parse YAML text; a syntax error raises ``InputSyntaxError`` at the parser's position.

    Nesting deeper than ``MAX_DEPTH`` and documents expanding to more than ``MAX_VALUES`` values
    are refused the same way, so no input can exhaust the stack or the memory.
    """
    yaml = YAML(typ="safe", pure=True)
    doc = YamlDocument(file, None)
    try:
        _bound_nesting(yaml, file)
        root = yaml.compose(text)
        # scalars are constructed while walking: an unknown tag (``!thing``) fails here
        doc.data = None if root is None else _Builder(yaml, doc).build(root, ())
    except MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, column = (mark.line + 1, mark.column + 1) if mark is not None else (1, 1)
        message = exc.problem or exc.context or "invalid YAML"
        if exc.context and exc.problem:
            message = f"{exc.problem} ({exc.context})"
        raise InputSyntaxError([Problem(file, line, column, "", f"invalid YAML: {message}")]) from None
    except YAMLError as exc:  # unmarked: e.g. the reader's own complaint about a character
        raise InputSyntaxError([Problem(file, 1, 1, "", f"invalid YAML: {exc}")]) from None
    return doc


def load_yaml(path: str) -> YamlDocument:
    """Read and parse a YAML file, keeping positions (``input_file`` bounds what is read)."""
    return parse_yaml(read_text(path), path)
