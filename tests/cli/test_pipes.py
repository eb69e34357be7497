"""Pipes: `-o -` is standard output, `vnav batch -` reads standard input, and a pipe whose reader
has gone (`vnav pdb list | head -1`) ends the command quietly, with status 0 unless it had found
a failure to report."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
ROUTES = "origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,47000\nLFPG,LEMD,A320,70000\n"
ROUTES_YAML = (
    "- {origin: CYUL, destination: CYVR, aircraft: E190, weight_kg: 47000}\n"
    "- {origin: LFPG, destination: LEMD, aircraft: A320, weight_kg: 70000}\n"
)


def run(*args: str, stdin: str | None = None) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, list(args), input=stdin, prog_name="vnav")
    return result.exit_code, result.stdout, result.stderr


@pytest.mark.parametrize(
    "args",
    [
        ("cost", str(PLAN), "--format", "csv"),
        ("batch", "ROUTES", "-j", "1", "--quiet"),
    ],
)
def test_dash_output_is_standard_output(
    args: tuple[str, ...], tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "ROUTES").write_text(ROUTES, encoding="utf-8")
    code, plain, err = run(*args)
    assert code == 0, err
    code, dashed, err = run(*args, "-o", "-")
    assert code == 0, err
    assert dashed == plain and plain
    assert not (tmp_path / "-").exists()


def test_pdb_build_refuses_dash_as_a_folder() -> None:
    code, _, err = run("pdb", "build", "--aircraft", "A320", "-o", "-")
    assert code == 2 and "a PDB is a folder of files: give a folder, not `-`" in err


@pytest.mark.parametrize("text", [ROUTES, ROUTES_YAML], ids=["csv", "yaml"])
def test_batch_reads_the_route_list_from_standard_input(text: str, tmp_path: Path) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text(ROUTES, encoding="utf-8")
    code, want, err = run("batch", str(routes), "-j", "1", "--quiet")
    assert code == 0, err
    code, got, err = run("batch", "-", "-j", "1", "--quiet", stdin=text)
    assert code == 0, err
    assert got == want


def test_batch_errors_from_standard_input_name_it() -> None:
    code, _, err = run("batch", "-", "-j", "1", stdin="origin,destination,weight\n")
    assert code != 0
    assert err.startswith("Error: <stdin>:1: weight: unknown key 'weight'")


def _with_closed_reader(*args: str, both: bool = False) -> subprocess.CompletedProcess[bytes]:
    """vnav with standard output a pipe whose reader has already closed it: every write fails
    with EPIPE, as when `head -1` has read its line and gone (`both`: standard error too, as
    with `2>&1 | head -1`)."""
    read_end, write_end = os.pipe()
    os.close(read_end)
    try:
        return subprocess.run(
            [sys.executable, "-m", "vnav_cli", *args],
            env={**os.environ, "PYTHONPATH": str(ROOT)},
            stdout=write_end,
            stderr=write_end if both else subprocess.PIPE,
            check=False,
            timeout=120,
        )
    finally:
        os.close(write_end)


@pytest.mark.parametrize(
    "args",
    [
        ("pdb", "list"),
        ("cost", str(PLAN)),
        ("batch", "ROUTES", "-j", "1", "-o", "-"),
        ("batch", "ROUTES", "-j", "2", "--quiet"),
    ],
    ids=["pdb-list", "cost", "batch-j1", "batch-j2"],
)
def test_a_closed_pipe_ends_quietly_with_status_0(args: tuple[str, ...], tmp_path: Path) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text(ROUTES, encoding="utf-8")
    proc = _with_closed_reader(*(str(routes) if a == "ROUTES" else a for a in args))
    assert proc.returncode == 0, proc.stderr.decode()
    assert proc.stderr == b""


def _piped(text: str) -> str:
    """/dev/fd/N of a pipe holding text, as the shell's `<(cat plan.yaml)` gives one."""
    read_end, write_end = os.pipe()
    os.write(write_end, text.encode())
    os.close(write_end)
    return f"/dev/fd/{read_end}"


NAMELESS = "".join(
    line
    for line in PLAN.read_text(encoding="utf-8").splitlines(True)
    if not line.startswith("name:")
)


@pytest.mark.parametrize("fmt", ["csv", "json", "geojson", "table"])
def test_a_piped_plan_without_a_name_is_named_by_its_route(fmt: str) -> None:
    # `vnav cost <(cat plan.yaml)` named the flight "63", after /dev/fd/63.
    pipe = _piped(NAMELESS)
    try:
        code, out, err = run("cost", pipe, "--format", fmt, *(["--totals"] if fmt == "csv" else []))
    finally:
        os.close(int(pipe.rsplit("/", 1)[1]))
    assert code == 0, err
    if fmt == "csv":
        assert out.splitlines()[1].startswith("CYUL-CYVR,E190,")
    elif fmt == "table":
        assert out.startswith("CYUL-CYVR (E190): fuel ")
    else:
        assert '"name": "CYUL-CYVR"' in out


def test_a_plan_from_standard_input_without_a_name_is_named_by_its_route() -> None:
    code, out, err = run("cost", "-", "--format", "csv", "--totals", stdin=NAMELESS)
    assert code == 0, err
    assert out.splitlines()[1].startswith("CYUL-CYVR,E190,")  # it was "stdin"


def test_check_refuses_piped_plans(tmp_path: Path) -> None:
    # Keyed by file name, two piped plans went into the baseline as "63" and "62", names the
    # next run gives to other plans, or none.
    pipes = [_piped(NAMELESS), _piped(NAMELESS)]
    baseline = tmp_path / "baseline.yml"
    try:
        code, _, err = run("check", *pipes, "--baseline", str(baseline), "--update")
    finally:
        for pipe in pipes:
            os.close(int(pipe.rsplit("/", 1)[1]))
    assert code == 2
    assert err.splitlines()[-1] == (
        f"Error: {pipes[0]} (a pipe): check reads plan files, as a baseline keys plans by file "
        "name; save the plan to a file (see 'vnav check --help')"
    )
    assert not baseline.exists()


def test_a_closed_pipe_keeps_the_failure_a_command_had_found(tmp_path: Path) -> None:
    """A failing command whose pipe's reader has gone ended with status 0, as a successful
    one does: a CI step such as `vnav pdb check X 2>&1 | head` passed a broken PDB (found by a
    hostile-input review). Standard error is the closed pipe too here, as with 2>&1."""
    empty = tmp_path / "empty"
    empty.mkdir()
    bad = tmp_path / "bad.yaml"
    bad.write_text("aircraft: E190\norigin: XXXX\ndestination: CYVR\nweight_kg: 45000\n")

    def closed_both(*args: str) -> int:
        return _with_closed_reader(*args, both=True).returncode

    assert closed_both("pdb", "check", str(empty)) == 2
    assert closed_both("airports", "zzzzzq") == 1
    assert closed_both("cost", str(bad), str(PLAN), "--format", "csv", "--totals") == 2
    assert closed_both("pdb", "list") == 0  # and a command that found nothing wrong: 0
    routes = tmp_path / "routes.csv"  # (a batch to a file: its summary is the closed pipe)
    routes.write_text(ROUTES.replace("CYUL,CYVR", "XXXX,CYVR"), encoding="utf-8")
    assert closed_both("batch", str(routes), "-j", "1", "-o", str(tmp_path / "out.csv")) == 1
    proc = _with_closed_reader("cost", str(bad), str(PLAN), "--format", "csv", "--totals")
    assert proc.returncode == 2, proc.stderr.decode()


def test_each_command_starts_with_nothing_settled() -> None:
    """What a failing command said it would end with does not carry over to the next command
    of the same process (tests run many): a closed pipe there would end it with that status."""
    from vnav_cli.cli import stdout

    assert run("airports", "zzzzzq")[0] == 1 and stdout.settled_status() == 1
    assert run("airports", "LFPG")[0] == 0 and stdout.settled_status() == 0


@pytest.mark.parametrize("command", ["cost", "optimize", "plot", "check", "validate"])
def test_standard_input_given_twice_is_refused(command: str) -> None:
    """Found by a hostile-input review: `vnav cost - -` costed standard input, then called the
    second `-` an empty plan."""
    for plans, named in [(["-", "-"], "'-'"), (["-", "/dev/stdin"], "- and /dev/stdin")]:
        code, out, err = run(command, *plans, stdin=PLAN.read_text(encoding="utf-8"))
        assert code == 2 and out == "", err
        assert err.startswith("Error: Invalid value for 'PLAN")
        assert f"{named} (standard input) is given twice; it can be read once" in err, err
        assert len(err.splitlines()) == 1


def test_batch_refuses_standard_input_as_routes_and_template() -> None:
    """A review found `cat r.csv | vnav batch - -t /dev/stdin` reading the routes as the
    template."""
    routes = "origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n"
    code, out, err = run("batch", "-", "-t", "/dev/stdin", stdin=routes)
    assert code == 2 and out == "", err
    assert err == (
        "Error: ROUTES, -t and --weather: - and /dev/stdin (standard input) is given twice; "
        "it can be read once (see 'vnav batch --help')\n"
    )
