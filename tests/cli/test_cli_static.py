"""CLI tests through click's runner: the commands that need no simulator (validate, solve, convert,
schema, --version, --help) and the error boundary's exit codes."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

import pytest
from click.testing import CliRunner

from tmp_idan_cli import __version__
from tmp_idan_cli.cli.main import COMMANDS, cli

ROOT = Path(__file__).resolve().parents[2]
SHARED = ROOT / "tests" / "fixtures" / "andor" / "shared"
INVALID_DOMAINS = ROOT / "tests" / "fixtures" / "domains" / "invalid"


@pytest.fixture
def run(monkeypatch: pytest.MonkeyPatch):  # type: ignore[no-untyped-def]
    monkeypatch.chdir(ROOT)
    runner = CliRunner()

    def invoke(*args: str):  # type: ignore[no-untyped-def]
        return runner.invoke(cli, list(args), catch_exceptions=False)

    return invoke


def test_version(run) -> None:  # type: ignore[no-untyped-def]
    result = run("--version")
    assert result.exit_code == 0
    assert __version__ in result.output


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_every_command_has_help_with_an_example(run, command: str) -> None:  # type: ignore[no-untyped-def]
    result = run(command, "--help")
    assert result.exit_code == 0, result.output
    assert "Example" in result.output
    assert f"tmp-idan {command}" in result.output


def test_validate_shipped_files(run) -> None:  # type: ignore[no-untyped-def]
    files = sorted(str(p.relative_to(ROOT)) for p in [*ROOT.glob("domains/*.yaml"), *ROOT.glob("scenarios/*.yaml")])
    result = run("validate", *files)
    assert result.exit_code == 0, result.output
    assert result.output.count(": ok — ") == len(files)


def test_validate_reports_every_file_and_exits_2(run) -> None:  # type: ignore[no-untyped-def]
    bad = "tests/fixtures/domains/invalid/terminal-as-child.yaml"
    result = run("validate", "domains/pick-place.yaml", bad)
    assert result.exit_code == 2
    assert "domains/pick-place.yaml: ok" in result.stdout
    expected = (INVALID_DOMAINS / "terminal-as-child.expected").read_text().splitlines()[1]
    assert expected in result.stderr
    assert "Traceback" not in result.output
    assert "1 of 2 files invalid" in result.stderr


def test_validate_json(run) -> None:  # type: ignore[no-untyped-def]
    result = run("validate", "--json", "domains/baxter-clutter.yaml", "tests/fixtures/domains/invalid/negative-cost.yaml")
    assert result.exit_code == 2
    reports = json.loads(result.stdout)
    assert [r["valid"] for r in reports] == [True, False]
    assert reports[0]["summary"]["terminals"] == {"target_retrieved": "success", "object_stored": "failure"}
    problem = reports[1]["problems"][0]
    assert problem["file"].endswith("negative-cost.yaml") and problem["line"] > 0 and problem["column"] > 0


def test_validate_missing_file(run) -> None:  # type: ignore[no-untyped-def]
    result = run("validate", "no/such/domain.yaml")
    assert result.exit_code == 2
    assert "no/such/domain.yaml" in result.stderr
    assert "Traceback" not in result.output


@pytest.mark.parametrize("name", ["tmp-idan-clutter", "table-assembly-1leg", "tmp-benchmark-hanoi"])
def test_solve_json_matches_the_engine(run, name: str) -> None:  # type: ignore[no-untyped-def]
    from tmp_idan_cli.andor.graph import AndOrGraph
    from tmp_idan_cli.andor.solve import solve
    from tmp_idan_cli.schema.andor_text import read_andor

    path = SHARED / f"{name}.txt"
    result = run("solve", "--json", str(path))
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    engine = solve(AndOrGraph.from_domain(read_andor(str(path)).domain))
    assert data["solved"] is True
    assert data["cost"] == engine.cost
    assert data["hyper_arcs"] == list(engine.hyper_arcs)


def test_solve_unsolvable_exits_1(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    graph = tmp_path / "unsolvable.txt"
    # goal 'c' needs 'b', which only 'c' itself produces: a cycle with no way in
    graph.write_text("loop 3 c\na 0\nb 0\nc 0\nh1 1 b 1 -\nc\nh2 2 c 1 -\na\nb\n")
    result = run("solve", str(graph))
    assert result.exit_code == 1, result.output
    assert "cannot be reached" in result.stdout


def test_solve_text_lists_an_execution_order(run) -> None:  # type: ignore[no-untyped-def]
    result = run("solve", str(SHARED / "table-assembly-1leg.txt"))
    assert result.exit_code == 0
    assert "solved, cost" in result.stdout
    assert "→ Table_FinalPose" in result.stdout


def test_convert_round_trips_through_validate(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "hanoi.yaml"
    result = run("convert", str(SHARED / "tmp-benchmark-hanoi.txt"), "-o", str(out))
    assert result.exit_code == 0, result.output
    checked = run("validate", str(out))
    assert checked.exit_code == 0, checked.output
    solved_txt = json.loads(run("solve", "--json", str(SHARED / "tmp-benchmark-hanoi.txt")).stdout)
    solved_yaml = json.loads(run("solve", "--json", str(out)).stdout)
    assert solved_txt["cost"] == solved_yaml["cost"]
    assert solved_txt["hyper_arcs"] == solved_yaml["hyper_arcs"]


def test_convert_malformed_writes_nothing(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    bad = tmp_path / "truncated.txt"
    bad.write_text("g 3 c\na 0\nb 0\n")
    out = tmp_path / "out.yaml"
    result = run("convert", str(bad), "-o", str(out))
    assert result.exit_code == 2
    assert f"{bad}:" in result.stderr
    assert not out.exists()
    assert list(tmp_path.iterdir()) == [bad]


def test_format_andor_forces_the_text_reader(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    copy = tmp_path / "graph.andor"
    copy.write_text((SHARED / "tmp-idan-clutter.txt").read_text())
    result = run("solve", "--format", "andor", "--json", str(copy))
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["solved"] is True


@pytest.mark.parametrize("kind", ["domain", "scenario"])
def test_schema_prints_json_schema(run, kind: str) -> None:  # type: ignore[no-untyped-def]
    result = run("schema", kind)
    assert result.exit_code == 0
    schema = json.loads(result.stdout)
    assert "properties" in schema or "anyOf" in schema or "oneOf" in schema


def test_unexpected_error_is_reported_without_traceback(run, monkeypatch: pytest.MonkeyPatch,  # type: ignore[no-untyped-def]
                                                         tmp_path: Path) -> None:
    import tmp_idan_cli.schema.validate as validate_module

    def broken(*_args: object, **_kwargs: object) -> None:
        raise RuntimeError("boom")

    monkeypatch.setattr(validate_module, "validate_path", broken)
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    tempfile.tempdir = None  # gettempdir() caches its answer
    try:
        result = run("validate", "domains/pick-place.yaml")
    finally:
        tempfile.tempdir = None
    assert result.exit_code == 3
    assert "internal error: RuntimeError: boom" in result.stderr
    assert "Traceback" not in result.output
    # the traceback went to a log file the message names, so the run need not be repeated
    (log,) = tmp_path.glob("tmp-idan-error-*.log")
    assert f"The traceback is in {log}" in result.stderr
    text = log.read_text()
    assert "Traceback" in text and "RuntimeError: boom" in text and "in broken" in text


def test_debug_shows_the_traceback(run, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    import tmp_idan_cli.schema.validate as validate_module

    def broken(*_args: object, **_kwargs: object) -> None:
        raise RuntimeError("boom")

    monkeypatch.setattr(validate_module, "validate_path", broken)
    with pytest.raises(RuntimeError, match="boom"):
        run("validate", "--debug", "domains/pick-place.yaml")


def test_keyboard_interrupt_exits_130(run, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    import tmp_idan_cli.schema.validate as validate_module

    def interrupted(*_args: object, **_kwargs: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(validate_module, "validate_path", interrupted)
    result = run("validate", "domains/pick-place.yaml")
    assert result.exit_code == 130
    assert "interrupted" in result.stderr


def test_validate_does_not_import_the_simulator() -> None:
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from tmp_idan_cli.cli.main import main\n"
        "try:\n    main(['validate', 'domains/baxter-clutter.yaml', 'scenarios/clutter-64.yaml'])\n"
        "except SystemExit as e:\n    assert e.code == 0, e.code\n"
        "heavy = [m for m in ('pybullet', 'ompl', 'numpy') if m in sys.modules]\n"
        "assert not heavy, heavy\n"
    )
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_gui_without_a_display_is_refused_clearly(run, monkeypatch: pytest.MonkeyPatch) -> None:  # type: ignore[no-untyped-def]
    # pybullet's GUI client would exit() the process from C with no X server
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    result = run("plan", "--gui", "scenarios/target-free.yaml")
    assert result.exit_code == 2
    assert "--gui needs a display" in result.stderr
    assert "Traceback" not in result.output


def test_convert_into_a_missing_folder_is_bad_input(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    result = run("convert", str(SHARED / "tmp-idan-clutter.txt"), "-o", str(tmp_path / "missing" / "x.yaml"))
    assert result.exit_code == 2
    assert "cannot write" in result.stderr and "Traceback" not in result.output


def test_converted_file_gets_the_usual_permissions(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    import os
    import stat

    out = tmp_path / "clutter.yaml"
    assert run("convert", str(SHARED / "tmp-idan-clutter.txt"), "-o", str(out)).exit_code == 0
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(out.stat().st_mode) == 0o666 & ~umask


def test_a_closed_pipe_is_not_a_bug(tmp_path: Path) -> None:
    import subprocess
    import sys

    from tmp_idan_cli.bench.engine import generated_domain
    from tmp_idan_cli.schema.domain_writer import domain_to_yaml

    big = tmp_path / "big.yaml"  # its solution prints far more than a pipe buffers
    big.write_text(domain_to_yaml(generated_domain(3_000, seed=1)))
    code = f"from tmp_idan_cli.cli.main import main\nmain(['solve', {str(big)!r}])"
    errors = tmp_path / "stderr.txt"  # a file, not a pipe: the domain's warnings must not block it
    with errors.open("wb") as err_file:
        proc = subprocess.Popen([sys.executable, "-c", code], cwd=ROOT, stdout=subprocess.PIPE, stderr=err_file)
        assert proc.stdout is not None
        assert proc.stdout.readline()
        proc.stdout.close()  # the reader goes away, as `| head -1` does
        proc.wait(timeout=120)
    err = errors.read_bytes()
    assert proc.returncode == 0, err[-2000:]
    assert b"internal error" not in err and b"Traceback" not in err
