"""Fuzzing the readers: random mutations of every shipped domain, scenario and ANDOR file must end
in exit 0, 1 or 2 with a message — never an internal error (exit 3), never a traceback.

Hypothesis mutates the text (spans deleted, duplicated or swapped, characters and YAML indicators
inserted, numbers replaced by extreme ones, the file cut short) and each mutant goes through
``validate`` and, for graphs, ``solve`` in-process with click's runner.  Memory is bounded per run
(tracemalloc's peak); time is reported by ``TMP_IDAN_FUZZ_REPORT=1`` rather than asserted (the
suite has no timed tests).  ``TMP_IDAN_FUZZ_EXAMPLES=N`` runs N examples per file kind instead of
the CI default.
"""

from __future__ import annotations

import os
import shutil
import time
import tracemalloc
from pathlib import Path

import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tmp_idan_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = int(os.environ.get("TMP_IDAN_FUZZ_EXAMPLES", "170"))  # per kind: 3 kinds, 510 in CI
PEAK_BYTES = 300 * 1024 * 1024
SEEDS = {
    "domain": sorted((ROOT / "domains").glob("*.yaml")),
    "scenario": sorted((ROOT / "scenarios").glob("*.yaml")),
    "andor": sorted((ROOT / "domains" / "andor").glob("*.txt")),
}
SUFFIX = {"domain": ".yaml", "scenario": ".yaml", "andor": ".txt"}
# what tends to break readers: YAML indicators, anchors, tags, control and odd characters
FRAGMENTS = ["&a ", "*a", "<<: *a", "!!bool ", "!!float ", "!!int ", "!!str ", "!!binary ", "!thing ", "[", "]",
             "{", "}", ": ", "- ", "? ", "|", ">", "#", "'", '"', "%YAML 1.2\n", "---\n", "...\n", "\t", "\x00",
             "\x07", "\x1b", "\ufeff", "\u2028", "\r", "\n", "  ", "~", "null", "yes", "1_0", "0x1F", "0o7",
             "2001-13-45", "-", "é"]
NUMBERS = ["0", "-0", "-1", "1e308", "-1e308", "1e400", ".inf", "-.inf", ".nan", "1e-320", "9" * 400,
           "1_0", "0x10", "2.5", "200", "201", "100000", "true", "[1, 2]", "{}", "''", "-50"]

runner = CliRunner()
durations: list[float] = []


@pytest.fixture(scope="module")
def workspace(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A copy of domains/ and scenarios/: a mutated scenario still finds its (intact) domain."""
    root = tmp_path_factory.mktemp("fuzz")
    shutil.copytree(ROOT / "domains", root / "domains")
    shutil.copytree(ROOT / "scenarios", root / "scenarios")
    for command in ("validate", "solve"):  # import the commands' modules once, outside the measurements
        assert runner.invoke(cli, [command, str(root / "domains" / "pick-place.yaml")]).exit_code == 0
    return root


@st.composite
def mutants(draw: st.DrawFn, kind: str) -> str:
    text = draw(st.sampled_from(SEEDS[kind])).read_text(encoding="utf-8")
    for _ in range(draw(st.integers(1, 4))):
        n = len(text)
        a = draw(st.integers(0, n))
        b = draw(st.integers(a, min(n, a + 80)))
        how = draw(st.sampled_from(["delete", "insert", "number", "duplicate", "swap", "cut", "repeat"]))
        if how == "delete":
            text = text[:a] + text[b:]
        elif how == "insert":
            piece = draw(st.sampled_from(FRAGMENTS) | st.text(max_size=6))
            text = text[:a] + piece + text[a:]
        elif how == "number":
            digits = [i for i, c in enumerate(text) if c.isdigit()]
            if digits:
                i = draw(st.sampled_from(digits))
                j = i
                while j < n and (text[j].isdigit() or text[j] in ".e-"):
                    j += 1
                text = text[:i] + draw(st.sampled_from(NUMBERS)) + text[j:]
        elif how == "duplicate":
            text = text[:b] + text[a:b] + text[b:]
        elif how == "swap":
            lines = text.split("\n")
            i, j = draw(st.integers(0, len(lines) - 1)), draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
            text = "\n".join(lines)
        elif how == "cut":
            text = text[:a]
        else:  # a line repeated: deep lists, duplicate keys, long files
            lines = text.split("\n")
            i = draw(st.integers(0, len(lines) - 1))
            text = "\n".join(lines[:i] + [lines[i]] * draw(st.integers(2, 300)) + lines[i:])
    return text


def check(workspace: Path, kind: str, text: str) -> None:
    folder = workspace / ("domains/andor" if kind == "andor" else f"{kind}s")
    path = folder / f"fuzzed{SUFFIX[kind]}"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    commands = [["validate", str(path)]]
    if kind != "scenario":
        commands.append(["solve", str(path)])
    for args in commands:
        tracemalloc.start()
        started = time.perf_counter()
        try:
            result = runner.invoke(cli, args)
            _, peak = tracemalloc.get_traced_memory()
        finally:
            tracemalloc.stop()
        durations.append(time.perf_counter() - started)
        shown = f"{args[0]} of:\n{text[:3000]!r}\n--- output:\n{result.output[-2000:]}"
        assert result.exit_code in (0, 1, 2), shown
        assert not isinstance(result.exception, Exception) or isinstance(result.exception, SystemExit), shown
        assert "Traceback" not in result.output and "internal error" not in result.output, shown
        if result.exit_code == 2:  # the problems point into a file: file:line:column
            assert f"{path}:" in result.output or "Error:" in result.output, shown
        assert peak <= PEAK_BYTES, f"{peak / 2**20:.0f} MB: {shown}"


FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture,
                                       HealthCheck.data_too_large])


@pytest.mark.parametrize("kind", sorted(SEEDS))
def test_mutated_shipped_files_end_in_a_message(kind: str, workspace: Path) -> None:
    assert SEEDS[kind], kind

    @FUZZ
    @given(st.data())
    def fuzz(data: st.DataObject) -> None:
        check(workspace, kind, data.draw(mutants(kind)))

    fuzz()
    if os.environ.get("TMP_IDAN_FUZZ_REPORT") == "1":
        ordered = sorted(durations)
        print(f"\n{kind}: {len(ordered)} runs, median {ordered[len(ordered) // 2] * 1e3:.1f} ms, "
              f"max {ordered[-1] * 1e3:.0f} ms")
