"""The package's import graph, read from the source with ``ast`` (no module is imported).

``docs/architecture.md`` draws the arrows between the packages of ``tmp_idan_cli``; the test in
``tests/test_architecture.py`` derives them again here and fails when the two differ.  Rewrite the
doc's block on purpose with ``python tests/import_graph.py --write``.
"""

from __future__ import annotations

import ast
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "tmp_idan_cli"
DOC = ROOT / "docs" / "architecture.md"
BEGIN, END = "<!-- import-arrows: begin (python tests/import_graph.py --write) -->", "<!-- import-arrows: end -->"


def module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _runtime_nodes(tree: ast.AST) -> list[ast.AST]:
    """Every node but those under ``if TYPE_CHECKING:`` (annotations only: no dependency at run time)."""
    out: list[ast.AST] = []
    todo = [tree]
    while todo:
        node = todo.pop()
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            todo.extend(node.orelse)
            continue
        out.append(node)
        todo.extend(ast.iter_child_nodes(node))
    return out


def module_imports() -> dict[str, set[str]]:
    """Each module of the package -> the package's modules it imports at run time, lazily (in a function) or not."""
    modules = {module_name(p): p for p in sorted((ROOT / PACKAGE).rglob("*.py"))}
    out: dict[str, set[str]] = {}
    for name, path in modules.items():
        found: set[str] = set()
        for node in _runtime_nodes(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                found.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                # "from pkg import module" names a module; "from module import name" names the module
                found.update(f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in modules else node.module
                             for a in node.names)
        out[name] = {m for m in found if m in modules and m != name}
    return out


def package_of(module: str) -> str:
    """``tmp_idan_cli.world.sim`` -> ``world``; top-level modules (``errors``, ``planning``) are their own."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else PACKAGE


def package_arrows() -> dict[str, list[str]]:
    """Package -> the packages it imports, sorted (the root package's ``__init__`` imports nothing)."""
    arrows: dict[str, set[str]] = defaultdict(set)
    for module, imported in module_imports().items():
        arrows[package_of(module)].update(package_of(m) for m in imported)
    return {pkg: sorted(deps - {pkg}) for pkg, deps in sorted(arrows.items())}


def module_cycles() -> list[list[str]]:
    """Strongly connected groups of more than one module (Tarjan's algorithm)."""
    graph = module_imports()
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                cycles.append(sorted(group))

    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10_000))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return cycles


def arrows_block() -> str:
    lines = [f"{pkg:<14} → {', '.join(deps) if deps else '(nothing of the package)'}"
             for pkg, deps in package_arrows().items()]
    return "\n".join([BEGIN, "```", *lines, "```", END])


def doc_block(text: str) -> str:
    start, end = text.index(BEGIN), text.index(END) + len(END)
    return text[start:end]


if __name__ == "__main__":
    if sys.argv[1:] == ["--write"]:
        text = DOC.read_text(encoding="utf-8")
        DOC.write_text(text.replace(doc_block(text), arrows_block()), encoding="utf-8")
    else:
        print(arrows_block())
        print("module cycles:", module_cycles() or "none")
