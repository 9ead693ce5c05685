"""CLI layer: the ``tmp-idan`` command group; subcommands are loaded lazily from a registry."""

from __future__ import annotations

import importlib
from typing import Any

import click

from tmp_idan_cli import __version__
from tmp_idan_cli.cli.error_boundary import BoundaryGroup, debug_option

# name -> "module:attribute"; a command's module is imported only when that command runs (or when
# --help lists it), so `tmp-idan validate` never pays for pybullet or OMPL.
COMMANDS: dict[str, str] = {
    "validate": "tmp_idan_cli.cli.commands.validate:validate",
    "convert": "tmp_idan_cli.cli.commands.convert:convert",
    "solve": "tmp_idan_cli.cli.commands.solve:solve",
    "schema": "tmp_idan_cli.cli.commands.schema:schema",
    "plan": "tmp_idan_cli.cli.commands.plan:plan",
    "trace": "tmp_idan_cli.cli.commands.plan:trace",
    "bench-engine": "tmp_idan_cli.cli.commands.bench_engine:bench_engine",
    "bench": "tmp_idan_cli.cli.commands.bench:bench",
    "graph": "tmp_idan_cli.cli.commands.graph:graph",
    "bench-motion": "tmp_idan_cli.cli.commands.bench_motion:bench_motion",
}


class LazyGroup(BoundaryGroup):
    def list_commands(self, ctx: click.Context) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        target = COMMANDS.get(cmd_name)
        if target is None:
            return None
        module_name, attribute = target.split(":")
        command: click.Command = getattr(importlib.import_module(module_name), attribute)
        return command


@click.group(cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, "--version", prog_name="tmp-idan")
@debug_option
def cli() -> None:
    """Task-motion planning with iteratively deepened AND/OR graph networks (TMP-IDAN).

    A dual-arm Baxter in PyBullet retrieves a target object from clutter; the task level grows a
    network of augmented AND/OR graphs online, one per re-arranged object.

    \b
    Examples:
      tmp-idan validate domains/*.yaml scenarios/*.yaml
      tmp-idan solve domains/andor/tmp-benchmark-hanoi.txt
      tmp-idan plan scenarios/clutter-8.yaml
      tmp-idan trace scenarios/clutter-4.yaml --depth-limit 5

    Exit status: 0 done, 1 not solved, 2 bad input, 3 internal error (a bug), 130 interrupted
    (Ctrl-C), 143 terminated (SIGTERM).
    """


def main(argv: list[str] | None = None) -> Any:
    return cli.main(args=argv, prog_name="tmp-idan")
