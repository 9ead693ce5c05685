"""Schema layer: ``load_scenario()`` – a scenario file → a resolved ``Scenario`` and its domain.

Order of work: YAML syntax, then the schema and duplicate keys, the referenced domain file (its
own problems are reported against its own file), then the semantic checks: exactly one of
``objects``/``clutter``, the target, duplicate ids, objects off the table, too wide for the
grippers, or overlapping (real footprints), and a shelf board (``table.ceiling``) that is too low
(``schema/scenario_shelf.py``).  Clutter is generated before the object checks, so
generated objects pass the same checks as hand-placed ones.
"""

from __future__ import annotations

import difflib
import os
from dataclasses import dataclass

from tmp_idan_cli.errors import FileMissingError, InputError, Problem, SchemaError, SemanticError, Severity
from tmp_idan_cli.schema.clutter import TableFull, generate_clutter
from tmp_idan_cli.schema.domain_loader import LoadedDomain, load_domain
from tmp_idan_cli.schema.file_kinds import require_kind
from tmp_idan_cli.schema.input_file import require_regular_file
from tmp_idan_cli.schema.problems import Collector
from tmp_idan_cli.schema.pydantic_problems import start_document, validate_document
from tmp_idan_cli.schema.scenario import (
    MAX_GRASP_WIDTH,
    OVERLAP_CLEARANCE,
    Box,
    Clutter,
    Cylinder,
    Layout,
    Region,
    Scenario,
    ScenarioFile,
    usable_area,
)
from tmp_idan_cli.schema.scenario_shelf import shelf_problems
from tmp_idan_cli.schema.scenario_geometry import footprint, gap, inside, too_close
from tmp_idan_cli.schema.yaml_positions import KeyPath, YamlDocument, load_yaml


@dataclass(frozen=True)
class LoadedScenario:
    """A resolved scenario, its loaded domain, the scenario file (as given) and its warnings."""

    scenario: Scenario
    domain: LoadedDomain
    path: str
    warnings: tuple[Problem, ...] = ()


def _range(lo_hi: tuple[float, float]) -> str:
    return f"{lo_hi[0]:.3f}..{lo_hi[1]:.3f}"


def _load_referenced_domain(doc: YamlDocument, found: Collector) -> LoadedDomain | None:
    ref = doc.data.get("domain") if isinstance(doc.data, dict) else None
    if not isinstance(ref, str):
        return None  # the schema reports a missing or non-string domain
    resolved = os.path.normpath(os.path.join(os.path.dirname(doc.file), ref))
    if not os.path.exists(resolved):
        found.add(FileMissingError, [doc.problem(("domain",), f"domain file not found: {resolved}")])
        return None
    try:
        require_regular_file(resolved, what=f"domain file {resolved}")
    except FileMissingError as missing:  # said at the scenario's ``domain:`` key, where the fix is
        found.add(FileMissingError, [doc.problem(("domain",), p.message) for p in missing.problems])
        return None
    try:
        loaded = load_domain(resolved)
    except InputError as exc:
        found.absorb(exc)
        return None
    if loaded.domain.virtual is None:
        found.add(SemanticError, [doc.problem(("domain",), f"domain '{loaded.domain.name}' has no "
                                              "virtual node: a scenario needs an online domain")])
    return loaded


def _object_problems(objects: tuple[Cylinder | Box, ...], scenario: ScenarioFile, doc: YamlDocument,
                     base: KeyPath, clearance: float) -> list[Problem]:
    """Duplicate ids, off-table, too-wide and overlapping objects; ``base`` is where they are written."""
    out: list[Problem] = []
    table = scenario.table
    usable = usable_area(table)
    first_seen: dict[str, int] = {}
    prints = [footprint(o) for o in objects]
    for i, obj in enumerate(objects):
        here = base + (i,) if base == ("objects",) else base
        if obj.id in first_seen:
            line = doc.key_mark(base + (first_seen[obj.id],)).line
            out.append(doc.problem(here + ("id",), f"duplicate object id '{obj.id}' (first at line {line})"))
        first_seen.setdefault(obj.id, i)
        hx, hy = prints[i].extent()
        span = ((obj.position[0] - hx, obj.position[0] + hx), (obj.position[1] - hy, obj.position[1] + hy))
        if not inside(prints[i], table.x_range, table.y_range):
            out.append(doc.problem(here + ("position",), f"object '{obj.id}' is off the table: it spans "
                                   f"x {_range(span[0])}, y {_range(span[1])}; the table top is "
                                   f"x {_range(table.x_range)}, y {_range(table.y_range)}"))
        elif not inside(prints[i], *usable):
            out.append(doc.problem(here + ("position",), f"object '{obj.id}' is outside the usable area "
                                   f"(x {_range(usable[0])}): the arms may not reach it",
                                   severity=Severity.WARNING))
        if obj.grasp_width > MAX_GRASP_WIDTH + 1e-12:
            key = "radius" if isinstance(obj, Cylinder) else "size"
            out.append(doc.problem(here + (key,), f"object '{obj.id}' is too wide to grasp: "
                                   f"{obj.grasp_width:.3f} m at its narrowest, Baxter's grippers take at "
                                   f"most {MAX_GRASP_WIDTH:.3f} m"))
        for j in range(i):
            if too_close(prints[i], prints[j], clearance):
                g = gap(prints[i], prints[j])
                how = "overlap" if g < 0 else f"are closer than {clearance * 1000:g} mm ({g * 1000:.1f} mm)"
                out.append(doc.problem(here + ("position",), f"objects '{objects[j].id}' and '{obj.id}' {how}"))
                break  # the first neighbour says where to move it; n objects in a heap are not n² lines
    return out


def _overlap(a: Region, b: Region) -> bool:
    (ax0, ax1), (ay0, ay1), (bx0, bx1), (by0, by1) = a.x_range, a.y_range, b.x_range, b.y_range
    return ax0 < bx1 and bx0 < ax1 and ay0 < by1 and by0 < ay1


def _region_problems(spec: ScenarioFile, doc: YamlDocument) -> list[Problem]:
    """Storage and goal must be apart; on the table top they would sit among the clutter."""
    out = []
    if _overlap(spec.storage, spec.goal):
        out.append(doc.problem(("goal",), "the storage and goal areas overlap"))
    for key, region in (("storage", spec.storage), ("goal", spec.goal)):
        if _overlap(region, spec.table):
            out.append(doc.problem((key,), f"the {key} area overlaps the table top: objects put there "
                                   "stand among the clutter", severity=Severity.WARNING))
    return out


def _materialise(spec: ScenarioFile, doc: YamlDocument, found: Collector) -> Scenario | None:
    if (spec.objects is None) == (spec.clutter is None):
        message = ("'objects' and 'clutter' exclude each other: keep one" if spec.objects is not None
                   else "either 'objects' or 'clutter' is required")
        found.add(SchemaError, [doc.problem(("clutter",) if spec.clutter else (), message, at_key=True)])
        return None
    if spec.clutter is not None:
        return _from_clutter(spec, doc, found)
    assert spec.objects is not None
    objects = tuple(spec.objects)
    found.add(SemanticError, _object_problems(objects, spec, doc, ("objects",), OVERLAP_CLEARANCE))
    if spec.target is None:
        found.add(SchemaError, [doc.problem((), "missing required key 'target' (the object to retrieve)")])
        return None
    if spec.target not in {o.id for o in objects}:
        close = difflib.get_close_matches(spec.target, [o.id for o in objects], n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        found.add(SemanticError, [doc.problem(("target",), f"unknown target '{spec.target}'{hint}")])
        return None
    return Scenario(**spec.model_dump(exclude={"objects", "target"}), objects=objects, target=spec.target)


def _from_clutter(spec: ScenarioFile, doc: YamlDocument, found: Collector) -> Scenario | None:
    clutter = spec.clutter
    assert clutter is not None
    ranges_ok = True
    if clutter.gap is not None and clutter.layout is Layout.SCATTER:
        found.add(SemanticError, [doc.problem(("clutter", "gap"), "'gap' sets the packed, rings and rows layouts; "
                                              "scatter keeps its 'clearance' between objects")])
        ranges_ok = False
    for key in ("radius", "box_side", "height", "gap"):
        if getattr(clutter, key) is None:
            continue
        lo, hi = getattr(clutter, key)
        if lo > hi:
            found.add(SemanticError, [doc.problem(("clutter", key), "expected [min, max] with min ≤ max")])
            ranges_ok = False
    for key, widest in (("radius", 2 * clutter.radius[1]), ("box_side", clutter.box_side[1])):
        if widest > MAX_GRASP_WIDTH + 1e-12:
            found.add(SemanticError, [doc.problem(("clutter", key), f"objects up to {widest:.3f} m wide "
                                                  f"would be too wide to grasp (at most {MAX_GRASP_WIDTH:.3f} m)")])
            ranges_ok = False
    if not ranges_ok:
        return None
    seed = clutter.seed if clutter.seed is not None else spec.seed
    try:
        generated = generate_clutter(clutter, seed, spec.table, spec.target)
    except TableFull as full:
        found.add(SemanticError, [_table_full(clutter, full, doc)])
        return None
    if spec.target is not None and spec.target not in {o.id for o in generated.objects}:
        found.add(SemanticError, [doc.problem(("target",), f"unknown target '{spec.target}' (clutter "
                                              f"objects are {generated.objects[0].id}..{generated.objects[-1].id})")])
        return None
    found.add(SemanticError, _object_problems(generated.objects, spec, doc, ("clutter",), OVERLAP_CLEARANCE))
    return Scenario(**spec.model_dump(exclude={"objects", "target"}), objects=generated.objects,
                    target=generated.target)


def _table_full(clutter: Clutter, full: TableFull, doc: YamlDocument) -> Problem:
    if clutter.layout is Layout.SCATTER:
        return doc.problem(("clutter", "count"), f"the table cannot hold {full.count} objects of these sizes "
                           f"(placed {full.placed}): use fewer or smaller objects, or a smaller clearance")
    lo, hi = clutter.gap_range
    return doc.problem(("clutter", "gap") if clutter.gap is not None else ("clutter", "count"),
                       f"the table cannot hold {full.count} objects in the {clutter.layout.value} layout with "
                       f"surface gaps of {lo:g}..{hi:g} m (placed {full.placed}): use fewer objects or smaller gaps")


def scenario_from_document(doc: YamlDocument) -> LoadedScenario:
    """Validate parsed YAML as a scenario; raises an ``InputError`` subclass with every problem."""
    require_kind(doc, "scenario")
    found = start_document(doc, "a scenario file must be a mapping (domain, target, objects)")
    domain = _load_referenced_domain(doc, found)
    spec = validate_document(doc, ScenarioFile, found)
    found.add(SemanticError, _region_problems(spec, doc))
    scenario = _materialise(spec, doc, found)
    found.add(SemanticError, shelf_problems(spec, scenario.objects if scenario is not None else (), doc))
    found.raise_if_errors()
    assert scenario is not None and domain is not None
    resolved = scenario.model_copy(update={"domain": domain.path})
    return LoadedScenario(resolved, domain, doc.file, found.sorted_warnings())


def load_scenario(path: str) -> LoadedScenario:
    """Load and check a scenario and the domain it names; ``path`` is printed exactly as given."""
    return scenario_from_document(load_yaml(path))
