"""Schema layer: the authors' ANDOR text format (examples: ``domains/andor/``) → a static ``Domain``.

Format: ``NAME NODE_COUNT GOAL`` on line 1, ``NODE COST`` lines, then hyper-arc blocks
``HYPERARC K PARENT COST -`` followed by K child lines.  A structural error (wrong counts, a
truncated file, a non-numeric field) stops the reader at once with ``InputSyntaxError`` – what follows
it cannot be read reliably; reference errors (unknown or duplicate names, negative costs) are
collected and raised together as ``SemanticError``.  Quirks of real files become warnings.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

from tmp_idan_cli.errors import InputSyntaxError, Problem, SemanticError, Severity
from tmp_idan_cli.schema.domain import MAX_COST, Domain, HyperArc, Node
from tmp_idan_cli.schema.domain_checks import check_domain
from tmp_idan_cli.schema.domain_loader import LoadedDomain
from tmp_idan_cli.schema.domain_writer import domain_to_yaml
from tmp_idan_cli.schema.problems import Collector
from tmp_idan_cli.schema.yaml_positions import START, KeyPath, Mark, format_path, read_text

__all__ = ["read_andor", "parse_andor", "domain_to_yaml"]

_HEADER = "'NAME NODE_COUNT GOAL_NODE'"
_ARC = "'HYPERARC CHILD_COUNT PARENT COST -'"
# what the authors' C++ reader (``std::stoi``/``std::stod``) takes; Python's int() and float() would
# also take ``1_0`` as 10 and words such as ``infinity``
_WHOLE = re.compile(r"[+-]?[0-9]+")
_DECIMAL = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?")


@dataclass(frozen=True)
class _Line:
    number: int
    tokens: tuple[str, ...]
    columns: tuple[int, ...]  # 1-based column of each token


@dataclass
class _Positions:
    """The ``Locator`` of a text file: key paths → the line (and token) they came from."""

    file: str
    marks: dict[KeyPath, Mark] = field(default_factory=dict)

    def problem(self, path: KeyPath, message: str, *, at_key: bool = False,
                severity: Severity = Severity.ERROR) -> Problem:
        probe = path
        while probe and probe not in self.marks:
            probe = probe[:-1]
        mark = self.marks.get(probe, START)
        return Problem(self.file, mark.line, mark.column, format_path(path), message, severity)


def _split(number: int, text: str) -> _Line:
    tokens, columns, i = [], [], 0
    while i < len(text):
        if text[i].isspace():
            i += 1
            continue
        start = i
        while i < len(text) and not text[i].isspace():
            i += 1
        tokens.append(text[start:i])
        columns.append(start + 1)
    return _Line(number, tuple(tokens), tuple(columns))


class _Reader:
    def __init__(self, text: str, file: str):
        self.file = file
        self.at = _Positions(file)
        self.found = Collector()
        raw = text.replace("\r\n", "\n").split("\n")
        if raw and raw[-1] == "":
            raw.pop()  # the newline that ends the last line
        self.last_line = max(len(raw), 1)
        self.lines: list[_Line] = []
        content_end = max((i for i, t in enumerate(raw) if t.strip()), default=-1)
        for index, text_line in enumerate(raw):
            if text_line.strip():
                self.lines.append(_split(index + 1, text_line))
            elif index > content_end:
                count = len(raw) - index
                self.warn(index + 1, 1, f"{count} trailing blank line{'s' if count > 1 else ''} ignored")
                break
            else:
                self.warn(index + 1, 1, "blank line ignored")
        self.pos = 0

    def warn(self, line: int, column: int, message: str, path: str = "") -> None:
        self.found.warnings.append(Problem(self.file, line, column, path, message, Severity.WARNING))

    def fail(self, line: int, column: int, message: str) -> InputSyntaxError:
        return InputSyntaxError([Problem(self.file, line, column, "", message)] + self.found.warnings)

    def semantic(self, line: _Line, token: int, path: KeyPath, message: str) -> None:
        column = line.columns[token] if token < len(line.columns) else 1
        self.found.add(SemanticError, [Problem(self.file, line.number, column, format_path(path), message)])

    def next_line(self, what: str) -> _Line:
        if self.pos >= len(self.lines):
            raise self.fail(self.last_line, 1, f"the file ends where {what} was expected")
        self.pos += 1
        return self.lines[self.pos - 1]

    def number(self, line: _Line, token: int, what: str, *, whole: bool = False) -> float:
        text = line.tokens[token]
        if not (_WHOLE if whole else _DECIMAL).fullmatch(text):
            kind = "a whole number" if whole else "a number"
            raise self.fail(line.number, line.columns[token], f"{what} '{text}' is not {kind}")
        if len(text) > 300:  # int() refuses 4,300 digits; no count or cost needs so many
            raise self.fail(line.number, line.columns[token], f"{what} has {len(text)} digits: too large")
        value = int(text) if whole else float(text)
        if not math.isfinite(value):
            raise self.fail(line.number, line.columns[token], f"{what} '{text}' is not a finite number")
        return value


def parse_andor(text: str, file: str = "<string>", *, goal_required: bool = True) -> LoadedDomain:
    """Read ANDOR text into a static ``Domain`` (no virtual node; ``goal`` is the file's goal)."""
    reader = _Reader(text, file)
    header = reader.next_line("the header " + _HEADER)
    if _looks_like_yaml(file, header):
        raise reader.fail(header.number, 1, "this is a YAML file, expected ANDOR text (first line "
                          f"{_HEADER}): YAML domains are read as they are, without conversion")
    if len(header.tokens) != 3:
        raise reader.fail(header.number, 1, f"expected the header {_HEADER}, got {len(header.tokens)} fields")
    name, goal = header.tokens[0], header.tokens[2]
    count = int(reader.number(header, 1, "node count", whole=True))
    if count < 1:
        raise reader.fail(header.number, header.columns[1], f"node count {count} must be at least 1")
    at = reader.at
    at.marks[()] = at.marks[("name",)] = Mark(header.number, 1)
    at.marks[("goal",)] = Mark(header.number, header.columns[2])
    nodes = _read_nodes(reader, count)
    arcs = _read_arcs(reader, nodes)
    if goal not in nodes:
        reader.semantic(header, 2, ("goal",), f"unknown goal node '{goal}'")
    reader.found.raise_if_errors()
    domain = Domain(name=name, goal=goal, nodes=nodes, hyper_arcs=arcs)
    reader.found.add(SemanticError, check_domain(domain, at, goal_required=goal_required))
    reader.found.raise_if_errors()
    return LoadedDomain(domain, file, reader.found.sorted_warnings())


def _checked_cost(reader: _Reader, line: _Line, token: int, path: KeyPath, cost: float) -> float:
    """The cost, or 0 after reporting a negative one or one above ``MAX_COST`` (as the YAML schema does)."""
    if cost < 0:
        reader.semantic(line, token, path, f"negative cost {line.tokens[token]}")
        return 0.0
    if cost > MAX_COST:
        reader.semantic(line, token, path, f"cost {line.tokens[token]} is above the limit {MAX_COST:g}")
        return 0.0
    return cost


def _looks_like_yaml(file: str, header: _Line) -> bool:
    first = header.tokens[0]
    # by the content, not the suffix: --format andor may be forced on any file name
    return first.endswith(":") or first in ("---", "%YAML") or first.startswith("#")


def _read_nodes(reader: _Reader, count: int) -> dict[str, Node]:
    nodes: dict[str, Node] = {}
    for index in range(count):
        line = reader.next_line(f"node line {index + 1} of {count}")
        if len(line.tokens) != 2:
            hint = ": is the node count in line 1 too large?" if len(line.tokens) >= 4 else ""
            raise reader.fail(line.number, 1, f"expected a node line 'NODE COST' (node {index + 1} of "
                              f"{count}), got {len(line.tokens)} fields{hint}")
        node, cost = line.tokens[0], reader.number(line, 1, "cost")
        path = ("nodes", node)
        if node in nodes:
            first = reader.at.marks[path].line
            reader.semantic(line, 0, path, f"duplicate node '{node}' (first defined at line {first})")
            continue
        reader.at.marks[path] = Mark(line.number, 1)
        reader.at.marks[path + ("cost",)] = Mark(line.number, line.columns[1])
        cost = _checked_cost(reader, line, 1, path + ("cost",), cost)
        nodes[node] = Node(cost=cost)
    return nodes


def _read_arcs(reader: _Reader, nodes: dict[str, Node]) -> dict[str, HyperArc]:
    arcs: dict[str, HyperArc] = {}
    while reader.pos < len(reader.lines):
        line = reader.next_line("a hyper-arc line " + _ARC)
        if len(line.tokens) not in (4, 5) or (len(line.tokens) == 5 and line.tokens[4] != "-"):
            hint = {1: ": does the previous hyper-arc declare too few children?",
                    2: ": is the node count in line 1 too small?"}.get(len(line.tokens), "")
            raise reader.fail(line.number, 1, f"expected a hyper-arc line {_ARC}, got "
                              f"{len(line.tokens)} field{'s' if len(line.tokens) != 1 else ''}{hint}")
        name, parent = line.tokens[0], line.tokens[2]
        k = int(reader.number(line, 1, "child count", whole=True))
        cost = reader.number(line, 3, "cost")
        if k < 1:
            raise reader.fail(line.number, line.columns[1], f"child count {k} must be at least 1")
        path: KeyPath = ("hyper_arcs", name)
        if len(line.tokens) == 4:
            reader.warn(line.number, line.columns[3] + len(line.tokens[3]), "missing the trailing '-'",
                         format_path(path))
        children = [_read_child(reader, name, i, k, nodes) for i in range(k)]
        if name in arcs or path in reader.at.marks:
            first = reader.at.marks[path].line
            reader.semantic(line, 0, path, f"duplicate hyper-arc '{name}' (first defined at line {first})")
            continue
        reader.at.marks[path] = Mark(line.number, 1)
        reader.at.marks[path + ("children",)] = Mark(line.number, line.columns[1])
        reader.at.marks[path + ("parent",)] = Mark(line.number, line.columns[2])
        reader.at.marks[path + ("cost",)] = Mark(line.number, line.columns[3])
        for i, (child_line, _) in enumerate(children):
            reader.at.marks[path + ("children", i)] = Mark(child_line, 1)
        if parent not in nodes:
            reader.semantic(line, 2, path + ("parent",), f"unknown node '{parent}'")
        cost = _checked_cost(reader, line, 3, path + ("cost",), cost)
        if name.endswith("_human"):
            reader.warn(line.number, 1, f"hyper-arc '{name}' is meant for a human operator; "
                         "it is kept as an ordinary hyper-arc", format_path(path))
        arcs[name] = HyperArc(children=[c for _, c in children], parent=parent, cost=cost)
    return arcs


def _read_child(reader: _Reader, arc: str, index: int, k: int, nodes: dict[str, Node]) -> tuple[int, str]:
    line = reader.next_line(f"child {index + 1} of {k} of hyper-arc '{arc}'")
    if len(line.tokens) != 1:
        raise reader.fail(line.number, 1, f"expected child {index + 1} of {k} of hyper-arc '{arc}' (one "
                          f"node name), got {len(line.tokens)} fields: does '{arc}' declare too many children?")
    if line.tokens[0] not in nodes:
        reader.semantic(line, 0, ("hyper_arcs", arc, "children", index), f"unknown node '{line.tokens[0]}'")
    return line.number, line.tokens[0]


def read_andor(path: str, *, goal_required: bool = True) -> LoadedDomain:
    """Read an ANDOR ``.txt`` file; ``path`` is printed in problems exactly as given."""
    return parse_andor(read_text(path), path, goal_required=goal_required)
