"""CLI layer: ``tmp-idan validate`` — check domain, scenario and ANDOR files, every problem at once."""

from __future__ import annotations

from typing import Any

import click

from tmp_idan_cli.cli.error_boundary import ExitCode, debug_option, exit_with
from tmp_idan_cli.cli.output import echo_json


def _count(n: int, one: str, many: str | None = None) -> str:
    return f"{n} {one if n == 1 else (many or one + 's')}"


def _summary_line(report: Any) -> str:
    s = report.summary
    if report.kind.value == "scenario":
        return (
            f"{report.path}: ok — scenario {report.name}: {_count(s['objects'], 'object')} "
            f"({_count(s['cylinders'], 'cylinder')}, {_count(s['boxes'], 'box', 'boxes')}), target {s['target']}"
        )
    terminals = ", ".join(f"{n} ({kind})" for n, kind in s["terminals"].items()) or "none"
    what = "ANDOR graph" if report.kind.value == "andor" else "domain"
    return (
        f"{report.path}: ok — {what} {report.name}: {s['nodes']} nodes, {s['hyper_arcs']} hyper-arcs, "
        f"terminals: {terminals}"
    )


@click.command()
@click.argument("files", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option(
    "--format",
    "file_format",
    type=click.Choice(["auto", "domain", "scenario", "andor"]),
    default="auto",
    show_default=True,
    help="Treat every file as this kind (auto: .txt is ANDOR text; YAML by its keys).",
)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object per file (valid, summary, problems).")
@debug_option
def validate(files: tuple[str, ...], file_format: str, as_json: bool) -> None:
    """Check domain, scenario and ANDOR text files.

    Every problem is printed as FILE:LINE:COLUMN: KEY.PATH: MESSAGE; warnings (legal but
    suspicious) as well, marked 'warning:'. Exits 2 if any file has an error. Never starts the
    simulator or the motion planner.

    \b
    Example:
      tmp-idan validate domains/*.yaml scenarios/*.yaml
    """
    from tmp_idan_cli.errors import InputError
    from tmp_idan_cli.schema.validate import validate_path

    results: list[dict[str, Any]] = []
    failed = 0
    for path in files:
        try:
            report = validate_path(path, None if file_format == "auto" else file_format)
        except InputError as error:
            failed += 1
            problems = error.problems + error.warnings
            if as_json:
                results.append({"file": path, "valid": False, "problems": [_problem_json(p) for p in problems]})
            else:
                for problem in problems:
                    click.echo(str(problem), err=True)
            continue
        if as_json:
            results.append(
                {
                    "file": path,
                    "valid": True,
                    "kind": report.kind.value,
                    "name": report.name,
                    "summary": report.summary,
                    "problems": [_problem_json(p) for p in report.warnings],
                }
            )
        else:
            for warning in report.warnings:
                click.echo(str(warning), err=True)
            click.echo(_summary_line(report))
    if as_json:
        echo_json(results)
    elif failed:
        click.echo(f"tmp-idan: {failed} of {len(files)} file{'s' if len(files) != 1 else ''} invalid", err=True)
    if failed:
        exit_with(ExitCode.BAD_INPUT)


def _problem_json(problem: Any) -> dict[str, Any]:
    return {
        "file": problem.file,
        "line": problem.line,
        "column": problem.column,
        "key": problem.key_path,
        "message": problem.message,
        "severity": problem.severity.value,
    }
