"""Schema layer: ``load_domain()`` – a domain YAML file → a frozen ``Domain`` with its warnings.

Order of work: YAML syntax (stops at once: nothing else can be trusted), then the pydantic schema and
duplicate ids together, then – only on a schema-valid model – the semantic checks of
``domain_checks``.  Every problem of a stage is reported, not just the first.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from tmp_idan_cli.errors import Problem, SemanticError
from tmp_idan_cli.schema.domain import Domain
from tmp_idan_cli.schema.domain_checks import check_domain
from tmp_idan_cli.schema.file_kinds import require_kind
from tmp_idan_cli.schema.input_file import read_text
from tmp_idan_cli.schema.pydantic_problems import start_document, validate_document
from tmp_idan_cli.schema.yaml_positions import YamlDocument, parse_yaml


@dataclass(frozen=True)
class LoadedDomain:
    """A validated domain, the file it came from (as given) and its warnings."""

    domain: Domain
    path: str
    warnings: tuple[Problem, ...] = ()


def domain_from_document(doc: YamlDocument, *, goal_required: bool = True) -> LoadedDomain:
    """Validate parsed YAML as a domain; raises ``SchemaError``/``SemanticError`` with every problem."""
    require_kind(doc, "domain")
    found = start_document(doc, "a domain file must be a mapping (name, nodes, hyper_arcs)")
    domain = validate_document(doc, Domain, found)
    found.add(SemanticError, check_domain(domain, doc, goal_required=goal_required))
    found.raise_if_errors()
    return LoadedDomain(domain, doc.file, found.sorted_warnings())


def load_domain(path: str, *, goal_required: bool = True) -> LoadedDomain:
    """Load and check a domain file; ``path`` is printed in problems exactly as given.

    ``goal_required=False`` turns an unreachable goal into a warning (see ``check_domain``).
    """
    return _checked_domain(path, goal_required, read_text(path))


@lru_cache(maxsize=16)
def _checked_domain(path: str, goal_required: bool, text: str) -> LoadedDomain:
    """One parse per file content: every scenario names its domain, and a bench or a batch of
    validations loads the same one again and again (ruamel's parse is most of a validation's time).
    Keyed on the text read (``read_text`` refuses special and oversized files first), so an edited
    file is parsed afresh; only successes are kept, since errors raise."""
    return domain_from_document(parse_yaml(text, path), goal_required=goal_required)


def parse_domain(text: str, file: str = "<string>") -> LoadedDomain:
    """Like ``load_domain`` for YAML text (tests, converted ANDOR files)."""
    return domain_from_document(parse_yaml(text, file))
