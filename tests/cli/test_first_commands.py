"""The README's quick start: CI runs exactly its test command, and its main job names a shipped scenario."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _quick_start_commands() -> list[str]:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    return [block.strip() for block in re.findall(r"```bash\n(.*?)```", section, flags=re.S)]


def test_ci_runs_the_readme_test_command() -> None:
    commands = _quick_start_commands()
    assert len(commands) == 2, commands
    ci_lines = [line for line in (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines()
                if line.strip() and not line.lstrip().startswith("#")]
    assert ci_lines[-1].strip() == commands[1]


def test_the_readme_main_job_plans_a_shipped_scenario() -> None:
    main_job = _quick_start_commands()[0]
    found = re.search(r"tmp-idan plan (\S+\.yaml)", main_job)
    assert found is not None, main_job
    assert (ROOT / found.group(1)).is_file()
