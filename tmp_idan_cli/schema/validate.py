"""Schema layer: ``validate_path()`` behind ``tmp-idan validate`` – detect the file kind, load, summarise.

Imports only the schema layer (pydantic, ruamel.yaml): never pybullet, OMPL, numpy or rich, so that
validating a file takes a fraction of a second.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from tmp_idan_cli.errors import Problem, SchemaError
from tmp_idan_cli.schema.andor_text import read_andor
from tmp_idan_cli.schema.domain import Domain
from tmp_idan_cli.schema.domain_loader import LoadedDomain, domain_from_document
from tmp_idan_cli.schema.file_kinds import FileKind, forced_kind, guess_kind, is_andor_text
from tmp_idan_cli.schema.scenario import Box, Cylinder, ScenarioFile
from tmp_idan_cli.schema.scenario_loader import LoadedScenario, scenario_from_document
from tmp_idan_cli.schema.yaml_positions import load_yaml


@dataclass(frozen=True)
class ValidationReport:
    """What a valid file contains, for the CLI to render; ``loaded`` is the full result."""

    kind: FileKind
    path: str
    name: str
    summary: dict[str, Any]
    warnings: tuple[Problem, ...] = ()
    loaded: LoadedDomain | LoadedScenario | None = field(default=None, compare=False, repr=False)


def _domain_summary(domain: Domain) -> dict[str, Any]:
    terminals = {n: node.terminal.value for n, node in domain.nodes.items() if node.terminal}
    summary: dict[str, Any] = {"nodes": len(domain.nodes), "hyper_arcs": len(domain.hyper_arcs),
                               "terminals": terminals}
    if domain.virtual is not None:
        summary["virtual"] = domain.virtual
        summary["entry_hyper_arcs"] = [h for h, arc in domain.hyper_arcs.items() if domain.virtual in arc.children]
    if domain.goal is not None:
        summary["goal"] = domain.goal
    return summary


def _domain_report(kind: FileKind, loaded: LoadedDomain) -> ValidationReport:
    return ValidationReport(kind, loaded.path, loaded.domain.name, _domain_summary(loaded.domain),
                            loaded.warnings, loaded)


def _object_summary(obj: Cylinder | Box) -> dict[str, Any]:
    """One generated object as plain data: what ``tmp-idan validate`` lists."""
    dims: dict[str, Any] = ({"radius": obj.radius, "height": obj.height} if isinstance(obj, Cylinder)
                            else {"size": list(obj.size), "yaw": obj.yaw})
    return {"id": obj.id, "shape": obj.shape, "position": list(obj.position), **dims}


def _scenario_report(loaded: LoadedScenario) -> ValidationReport:
    s = loaded.scenario
    summary = {"objects": len(s.objects), "target": s.target, "domain": s.domain,
               "cylinders": sum(1 for o in s.objects if o.shape == "cylinder"),
               "boxes": sum(1 for o in s.objects if o.shape == "box"),
               "generated": s.clutter is not None, "depth_limit": s.limits.depth,
               "grasps": [k.value for k in s.grasps], "ceiling": s.table.ceiling}
    if s.clutter is not None:
        summary["layout"] = s.clutter.layout.value
        summary["generated_objects"] = [_object_summary(o) for o in s.objects]
    name = loaded.path.rsplit("/", 1)[-1].removesuffix(".yaml").removesuffix(".yml")
    return ValidationReport(FileKind.SCENARIO, loaded.path, name, summary,
                            loaded.warnings + loaded.domain.warnings, loaded)


def validate_path(path: str, format: str | None = None) -> ValidationReport:
    """Validate a domain, scenario or ANDOR file; raises ``InputError`` with every problem found.

    ``format`` forces ``domain``, ``scenario`` or ``andor``; by default a ``.txt`` file (any case) is ANDOR text
    and a YAML file is a scenario if it has ``objects``/``clutter``/``target``, else a domain.
    """
    kind = forced_kind(format)
    if kind is FileKind.ANDOR or (kind is None and is_andor_text(path)):
        return _domain_report(FileKind.ANDOR, read_andor(path))
    doc = load_yaml(path)
    if kind is None and (guessed := guess_kind(doc.data)) is not None:
        kind = FileKind(guessed)
    if kind is None:
        raise SchemaError([doc.problem((), "cannot tell whether this is a domain or a scenario: a domain "
                                       "has 'hyper_arcs', a scenario 'objects' or 'clutter'")])
    if kind is FileKind.SCENARIO:
        return _scenario_report(scenario_from_document(doc))
    return _domain_report(FileKind.DOMAIN, domain_from_document(doc))


def domain_json_schema() -> dict[str, Any]:
    """JSON Schema of a domain file (editor completion; the semantic checks are not expressible)."""
    return Domain.model_json_schema()


def scenario_json_schema() -> dict[str, Any]:
    """JSON Schema of a scenario file as written (``objects`` or ``clutter``)."""
    return ScenarioFile.model_json_schema()
