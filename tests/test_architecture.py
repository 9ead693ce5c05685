"""docs/architecture.md draws the package arrows the imports make, and no module imports itself back."""

from __future__ import annotations

from import_graph import DOC, arrows_block, doc_block, module_cycles, package_arrows


def test_the_docs_arrows_are_the_imports() -> None:
    # rewrite on purpose with: python tests/import_graph.py --write (then review the diff)
    assert doc_block(DOC.read_text(encoding="utf-8")) == arrows_block()


def test_no_module_cycle() -> None:
    assert module_cycles() == []


def test_the_engine_and_the_schema_stand_below_the_geometry() -> None:
    arrows = package_arrows()
    geometry = {"world", "motion", "tmp_interface", "perception", "knowledge", "visual"}
    for low in ("schema", "andor", "task_planner", "trace"):
        assert not geometry & set(arrows[low]), low
    assert "task_planner" in arrows["tmp_interface"] and "tmp_interface" not in arrows["task_planner"]


def test_the_world_never_imports_what_draws_it() -> None:
    # the --gui window is handed to the simulation by its caller (Simulation(scene, window=...))
    arrows = package_arrows()
    assert "visual" not in arrows["world"] and "world" in arrows["visual"]
