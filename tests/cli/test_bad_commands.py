"""Bad input that is not a file's content: special files, the wrong kind of file for a command, a
broken ``bench`` output folder or sweep, an unusable cache.  Each case gives exit 2 and its exact
message, through click's runner (the fixtures of file contents are in ``tests/fixtures/inputs``).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Callable

import pytest
from click.testing import CliRunner

from tmp_idan_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def run(monkeypatch: pytest.MonkeyPatch) -> Callable[..., tuple[int, str]]:
    monkeypatch.chdir(ROOT)
    runner = CliRunner()

    def invoke(*args: str) -> tuple[int, str]:
        result = runner.invoke(cli, list(args))
        assert "Traceback" not in result.output and "internal error" not in result.output, result.output
        return result.exit_code, result.output

    return invoke


def _fifo(tmp: Path) -> str:
    os.mkfifo(tmp / "pipe.yaml")
    return str(tmp / "pipe.yaml")


def _big(tmp: Path) -> str:
    (tmp / "big.yaml").write_text("# " + "x" * (1024 * 1024) + "\n")
    return str(tmp / "big.yaml")


SPECIAL_FILES = {
    # a FIFO would block a reader forever, /dev/zero never ends, 1 MiB + a few bytes is past the limit
    "fifo": (_fifo, "file is a named pipe (FIFO): expected a regular file"),
    "dev-zero": (lambda tmp: "/dev/zero", "file is a device: expected a regular file"),
    "too-big": (_big, "file is larger than 1,048,576 bytes (1 MiB), the limit for an input file"),
    "below-a-file": (lambda tmp: "README.md/domain.yaml",
                     "file not found (a part of the path is a file, not a folder)"),
}


@pytest.mark.parametrize("case", sorted(SPECIAL_FILES))
@pytest.mark.parametrize("command", ["validate", "solve", "plan", "convert"])
def test_special_files_are_refused_before_reading(run, tmp_path: Path, case: str, command: str) -> None:  # type: ignore[no-untyped-def]
    make, message = SPECIAL_FILES[case]
    path = make(tmp_path)
    status, output = run(command, path)
    assert status == 2, output
    assert f"{path}:1:1: {message}\n" in output


def test_a_domain_given_to_plan_is_named_for_what_it_is(run) -> None:  # type: ignore[no-untyped-def]
    status, output = run("plan", "domains/pick-place.yaml")
    assert status == 2
    assert output.splitlines()[0] == ("domains/pick-place.yaml:13:1: this is a domain file (it has 'hyper_arcs'), "
                                      "expected a scenario file such as scenarios/clutter-4.yaml")


def test_a_yaml_domain_given_to_convert_is_named_for_what_it_is(run) -> None:  # type: ignore[no-untyped-def]
    status, output = run("convert", "domains/pick-place.yaml")
    assert status == 2
    assert output.splitlines()[0] == ("domains/pick-place.yaml:1:1: this is a YAML file, expected ANDOR text (first "
                                      "line 'NAME NODE_COUNT GOAL_NODE'): YAML domains are read as they are, "
                                      "without conversion")


def _doubling(levels: int) -> list[str]:
    """Each level's hyper-arc takes the level below twice: the tree cost is 2^(levels-1)."""
    lines = ["name: doubling", "nodes:", "  n0: {cost: 1}"] + [f"  n{i}: {{}}" for i in range(1, levels)]
    lines += ["  goal: {terminal: success}", "hyper_arcs:"]
    lines += [f"  a{i}: {{children: [n{i - 1}, n{i - 1}], parent: n{i}}}" for i in range(1, levels)]
    return lines + [f"  last: {{children: [n{levels - 1}], parent: goal}}"]


def test_a_tree_cost_near_the_float_limit_is_still_solved(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    graph = tmp_path / "doubling.yaml"
    graph.write_text("\n".join(_doubling(1000)) + "\n")  # 2^999 ≈ 5.4e300: finite
    status, output = run("solve", str(graph), "--json")
    assert status == 0, output
    assert '"cost": 5.357543035931337e+300' in output


def test_a_solve_whose_tree_cost_leaves_float_range_says_so(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    # each level shares the level below twice: the tree cost doubles 1100 times (2^1100 > 1.8e308)
    levels = 1100
    lines = ["name: doubling", "nodes:", "  n0: {cost: 1}"] + [f"  n{i}: {{}}" for i in range(1, levels)]
    lines += ["  goal: {terminal: success}", "hyper_arcs:"]
    lines += [f"  a{i}: {{children: [n{i - 1}, n{i - 1}], parent: n{i}}}" for i in range(1, levels)]
    lines += [f"  last: {{children: [n{levels - 1}], parent: goal}}"]
    graph = tmp_path / "doubling.yaml"
    graph.write_text("\n".join(lines) + "\n")
    status, output = run("solve", str(graph))
    assert status == 2
    assert output.splitlines()[0] == (f"{graph}:1:1: goal: 'goal' has no tree cost within 1.8e+308: a shared sub-tree "
                                      "counts once per use, so its cost doubles with every level that shares it")


BENCH = ["bench", "--objects", "4", "--runs", "1", "--no-pddl"]


def _corrupt(tmp: Path) -> Path:
    (tmp / "out").mkdir()
    (tmp / "out" / "runs.json").write_text("{not json")
    return tmp / "out"


def _not_rows(tmp: Path) -> Path:
    (tmp / "out").mkdir()
    (tmp / "out" / "runs.json").write_text('{"objects": 4}')
    return tmp / "out"


def _below_a_file(tmp: Path) -> Path:
    (tmp / "file").write_text("")
    return tmp / "file" / "out"


def _runs_json_is_a_folder(tmp: Path) -> Path:
    (tmp / "out" / "runs.json").mkdir(parents=True)
    return tmp / "out"


BENCH_OUT = {
    "corrupt": (_corrupt, "tmp-idan: {out}/runs.json is not a results file of tmp-idan bench (Expecting property "
                "name enclosed in double quotes: line 1 column 2 (char 1)): move it away or choose another --out"),
    "not-rows": (_not_rows, "tmp-idan: {out}/runs.json is not a results file of tmp-idan bench (expected a list of "
                 "rows with objects, run, seed and selection): move it away or choose another --out"),
    "below-a-file": (_below_a_file, "tmp-idan: cannot create {out}: a part of the path is a file, not a folder"),
    "runs-json-is-a-folder": (_runs_json_is_a_folder, "tmp-idan: cannot write {out}/runs.json: it is not a "
                              "regular file"),
}


@pytest.mark.parametrize("case", sorted(BENCH_OUT))
def test_bench_checks_its_output_folder_before_any_run(run, tmp_path: Path, case: str) -> None:  # type: ignore[no-untyped-def]
    make, message = BENCH_OUT[case]
    out = make(tmp_path)
    status, output = run(*BENCH, "--out", str(out))
    assert status == 2, output
    assert message.format(out=out) in output.splitlines()
    assert "runs" not in output.split("tmp-idan:")[0]  # no run started: no progress, no row


@pytest.mark.parametrize(("args", "message"), [
    (["--out", ""], "Error: Invalid value for '--out': expected a folder for the results, not an empty name"),
    (["--objects", "100000"], "Error: Invalid value for '--objects': at most 200 objects per scenario (the clutter "
                              "generator's limit)"),
    (["--selection", "cheapest"], "Error: Invalid value for '--selection': 'cheapest' is not one of 'paper', "
                                  "'blockers', 'fewest', 'both', 'all'."),
    (["--runs", "100000"], "Error: Invalid value for '--runs': 100000 is not in the range 1<=x<=1000."),
])
def test_bench_refuses_an_impossible_sweep_up_front(run, tmp_path: Path, args: list[str], message: str) -> None:  # type: ignore[no-untyped-def]
    status, output = run(*BENCH, "--out", str(tmp_path / "out"), *args)
    assert status == 2
    assert message in output.splitlines()
    assert not (tmp_path / "out" / "runs.json").exists()


def test_bench_refuses_a_table_too_full_for_a_run_before_any_run(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    status, output = run(*BENCH, "--objects", "200", "--out", str(tmp_path / "out"))
    assert status == 2
    line = next(x for x in output.splitlines() if x.startswith("tmp-idan:"))
    assert line.startswith("tmp-idan: --objects 200: the table cannot hold 200 objects (placed ")
    assert not (tmp_path / "out" / "runs.json").exists()


def test_an_unreachable_dask_scheduler_is_bad_input(run, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    status, output = run(*BENCH, "--executor", "dask", "--scheduler", "tcp://127.0.0.1:9", "--out", str(tmp_path))
    assert status == 2
    assert ("tmp-idan: cannot reach the Dask scheduler at tcp://127.0.0.1:9 within 5 s (OSError): check --scheduler"
            in output.splitlines())


def test_a_cache_folder_that_is_a_file_says_what_to_set(run, tmp_path: Path,  # type: ignore[no-untyped-def]
                                                         monkeypatch: pytest.MonkeyPatch) -> None:
    from tmp_idan_cli.world import baxter_model

    blocker = tmp_path / "cache"
    blocker.write_text("")
    monkeypatch.setenv("TMP_IDAN_CACHE", str(blocker))
    baxter_model.cache_dir.cache_clear()
    baxter_model.urdf_path.cache_clear()
    try:
        status, output = run("plan", "scenarios/clutter-4.yaml")
    finally:
        baxter_model.cache_dir.cache_clear()
        baxter_model.urdf_path.cache_clear()
    assert status == 2
    assert (f"tmp-idan: TMP_IDAN_CACHE={blocker} is not a writable folder: set it to one, or unset it to use "
            "~/.cache/tmp-idan") in output.splitlines()


def test_an_unusable_home_falls_back_to_a_temporary_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from tmp_idan_cli.world import baxter_model

    home = tmp_path / "home"
    home.write_text("")  # HOME is a file: ~/.cache cannot be made
    monkeypatch.delenv("TMP_IDAN_CACHE", raising=False)
    monkeypatch.setenv("HOME", str(home))
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    monkeypatch.setattr("tempfile.tempdir", None)
    baxter_model.cache_dir.cache_clear()
    try:
        folder = baxter_model.cache_dir()
    finally:
        baxter_model.cache_dir.cache_clear()
    assert folder.parent == tmp_path and folder.name.startswith("tmp-idan-cache-") and folder.is_dir()


def test_andor_text_given_to_plan_is_named_for_what_it_is(run) -> None:  # type: ignore[no-untyped-def]
    status, output = run("plan", "domains/andor/tmp-benchmark-hanoi.txt")
    assert status == 2
    assert output.splitlines()[0] == ("domains/andor/tmp-benchmark-hanoi.txt:1:1: this is ANDOR text (a static graph "
                                      "for solve and convert), expected a scenario YAML file such as "
                                      "scenarios/clutter-4.yaml")


def test_a_folder_that_cannot_be_written_is_found_before_any_run(run, tmp_path: Path,  # type: ignore[no-untyped-def]
                                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    # the tests run as root here, for whom chmod does not make a folder read-only: the write probe
    # is made to fail as it would on a read-only folder or mount
    import tempfile as tempfile_module

    def refuse(*args: object, **kwargs: object) -> None:
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(tempfile_module, "TemporaryFile", refuse)
    status, output = run(*BENCH, "--out", str(tmp_path))
    assert status == 2
    assert f"tmp-idan: cannot write results into {tmp_path}: Permission denied" in output.splitlines()
    assert not (tmp_path / "runs.json").exists()
