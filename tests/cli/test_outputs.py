"""Outputs: never an input, atomic when regular (keeping the mode), written through otherwise,
one batch at a time per results file, and every write failure a one-line error."""

from __future__ import annotations

import fcntl
import os
import resource
import stat
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from click.testing import CliRunner

from tests.conftest import skip_unless_ci
from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
ROUTES = "origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,45000\nCYUL,CYVR,E190,47000\n"


def run(*args: object) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


def one_line_error(code: int, err: str, reason: str, status: int = 1) -> None:
    """A one-line message; status 1 when a result could not be written, 2 for bad input."""
    assert code == status, (code, err)
    assert "Traceback" not in err and len(err.splitlines()) == 1, err
    assert err.startswith("Error: ") and reason in err, err


@pytest.fixture
def routes(tmp_path: Path) -> Path:
    path = tmp_path / "routes.csv"
    path.write_text(ROUTES, encoding="utf-8")
    return path


# --- outputs that are not regular files ----------------------------------------------------------


class _Reader(threading.Thread):
    """Reads a FIFO to its end, as a consumer of vnav's output would."""

    def __init__(self, fifo: Path) -> None:
        super().__init__(daemon=True)
        self.fifo, self.data = fifo, b""

    def run(self) -> None:
        with self.fifo.open("rb") as stream:
            self.data = stream.read()


@pytest.mark.parametrize("command", ["cost", "batch"])
def test_a_fifo_output_is_written_through_not_replaced(
    tmp_path: Path, routes: Path, command: str
) -> None:
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    reader = _Reader(fifo)
    reader.start()
    args = ["cost", PLAN, "--format", "json"] if command == "cost" else ["batch", routes, "-j", "1"]
    code, _, err = run(*args, "-o", fifo)
    reader.join(30)
    assert code == 0, err
    assert stat.S_ISFIFO(fifo.lstat().st_mode)
    assert reader.data.startswith(b"[" if command == "cost" else b"row,")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.fifo", "routes.csv"]


def test_a_device_output_is_written_through(tmp_path: Path, routes: Path) -> None:
    # Through a symbolic link: were the device replaced, the link would be, not /dev/null.
    link = tmp_path / "null"
    link.symlink_to(os.devnull)
    for args in (["cost", PLAN], ["batch", routes, "-j", "1", "--quiet"]):
        code, _, err = run(*args, "-o", link)
        assert code == 0, err
        assert link.is_symlink() and stat.S_ISCHR(link.stat().st_mode)
    code, _, err = run("batch", routes, "-o", link, "--resume")
    one_line_error(code, err, "not a regular file", 2)


# --- outputs that are inputs ---------------------------------------------------------------------


def _shell(command: str, folder: Path) -> subprocess.CompletedProcess[str]:
    """A command line run by sh in folder, `vnav` the python running these tests."""
    vnav = f"'{sys.executable}' -m vnav_cli"
    return subprocess.run(
        ["sh", "-c", command.replace("vnav ", vnav + " ")],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )


@pytest.mark.parametrize(
    "command",
    [
        "vnav cost {plan} --totals -f csv -o /dev/stdout >> log.txt",
        "vnav batch routes.csv -q -o /dev/stdout >> log.txt",
        "vnav optimize {plan} --mach 0.78 --altitudes FL370 --steps none -o /dev/stdout >> log.txt",
        "vnav cost {plan} --totals -f csv -o /dev/fd/1 >> log.txt",
        "ln -sf /dev/stdout out.csv && vnav cost {plan} --totals -o out.csv >> log.txt",
    ],
)
def test_standard_output_named_as_the_output_is_written_through_its_stream(
    tmp_path: Path, routes: Path, command: str
) -> None:
    """-o /dev/stdout (or /dev/fd/1, or a link to either) with standard output appended to a
    file: the file the shell opened was replaced by the output, what it held before lost (a
    hostile-input sweep found it); and into a pipe the command failed after its work
    (`/dev/stdout: cannot write`, or a partial file named `pipe:[...]`). The stream is
    written through, as the shell opened it."""
    (tmp_path / "log.txt").write_text("KEPT LINE\n", encoding="utf-8")
    done = _shell(command.format(plan=PLAN), tmp_path)
    assert done.returncode == 0, done.stderr
    log = (tmp_path / "log.txt").read_text(encoding="utf-8")
    assert log.startswith("KEPT LINE\n") and len(log.splitlines()) > 2, log
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".")) == []
    piped = _shell(command.format(plan=PLAN).replace(">> log.txt", "| cat"), tmp_path)
    assert piped.returncode == 0, piped.stderr
    assert len(piped.stdout.splitlines()) > 1 and "Error" not in piped.stderr


def test_a_descriptor_not_open_is_a_one_line_error(tmp_path: Path) -> None:
    done = _shell(f"vnav cost {PLAN} -o /dev/fd/9", tmp_path)
    assert done.returncode == 1 and "Traceback" not in done.stderr
    assert done.stderr.strip() == "Error: /dev/fd/9: cannot write: Bad file descriptor"


def test_an_output_that_is_an_input_is_refused_untouched(tmp_path: Path, routes: Path) -> None:
    plan = tmp_path / "plan.yaml"
    plan.write_bytes(PLAN.read_bytes())
    template = tmp_path / "template.yaml"
    template.write_text("cruise_mach: 0.78\n", encoding="utf-8")
    own_partial = tmp_path / "res.csv.partial"
    own_partial.write_text(ROUTES, encoding="utf-8")
    compose = tmp_path / "docker-compose.yml"
    compose.write_text("services: {}\n", encoding="utf-8")
    before = {p: p.read_bytes() for p in (plan, template, routes, own_partial, compose)}
    cases = [
        (["cost", plan, "-o", plan], "is also an input"),
        (["cost", PLAN, plan, "--format", "csv", "-o", tmp_path / "." / "plan.yaml"], "is also"),
        (["batch", routes, "-t", template, "-o", template], "is also an input"),
        (["batch", own_partial, "-o", tmp_path / "res.csv"], "the partial results file is also"),
        (["check", plan, "--baseline", plan, "--update"], "not a vnav baseline"),
        (["check", plan, "--baseline", compose, "--update"], "not a vnav baseline"),
        (["validate", plan, "-o", plan], "is also an input"),
    ]
    for args, reason in cases:
        code, out, err = run(*args)
        one_line_error(code, err, reason, 2)
        assert out == ""
    assert {p: p.read_bytes() for p in before} == before
    assert not (tmp_path / "res.csv").exists()


@pytest.mark.parametrize(
    "command",
    [
        "vnav cost - -o plan.yaml < plan.yaml",
        "vnav cost - --format csv -o ./plan.yaml < plan.yaml",
        "vnav batch - -o routes.csv < routes.csv",
        "vnav optimize - --steps none -o plan.yaml < plan.yaml",
        "vnav validate - -o plan.yaml < plan.yaml",
    ],
)
def test_an_output_that_standard_input_reads_is_refused_untouched(
    tmp_path: Path, command: str
) -> None:
    """`-` is the file the shell opened for it: found by a hostile-input review, `vnav cost -
    -o p.yaml < p.yaml` replaced the plan with its table."""
    (tmp_path / "plan.yaml").write_bytes(PLAN.read_bytes())
    (tmp_path / "routes.csv").write_text(ROUTES, encoding="utf-8")
    before = {p: p.read_bytes() for p in tmp_path.iterdir()}
    done = _shell(command, tmp_path)
    assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr
    assert len(done.stderr.splitlines()) == 1, done.stderr
    assert "is also an input (standard input reads it)" in done.stderr, done.stderr
    assert {p: p.read_bytes() for p in tmp_path.iterdir()} == before


def test_check_update_rewrites_a_baseline_and_a_missing_file(tmp_path: Path) -> None:
    baseline = tmp_path / "baseline.yml"
    for _ in range(2):  # written afresh, then rewritten
        code, out, err = run("check", PLAN, "--baseline", baseline, "--update")
        assert code == 0 and out.endswith("written, 1 plan\n"), err
    # A baseline that no longer reads (e.g. a figure of .inf) is still a baseline to rewrite.
    baseline.write_text(baseline.read_text().replace("fuel_kg: ", "fuel_kg: .inf #", 1))
    code, _, err = run("check", PLAN, "--baseline", baseline, "--update")
    assert code == 0, err


# --- two runs, one output ------------------------------------------------------------------------


def test_a_second_batch_on_the_same_output_is_refused(tmp_path: Path, routes: Path) -> None:
    target = tmp_path / "res.csv"
    partial = tmp_path / "res.csv.partial"
    partial.write_text("row,name\n1,being written\n", encoding="utf-8")
    with partial.open("rb") as held:
        fcntl.flock(held.fileno(), fcntl.LOCK_EX)  # as the first run holds it
        for extra in ([], ["--resume"]):
            code, _, err = run("batch", routes, "-o", target, "-j", "1", *extra)
            one_line_error(code, err, "another vnav batch is writing these results", 2)
    assert partial.read_text(encoding="utf-8") == "row,name\n1,being written\n"
    assert not target.exists()


# --- atomic writes and modes ---------------------------------------------------------------------


def test_rewritten_outputs_keep_their_mode_and_new_ones_follow_the_umask(
    tmp_path: Path, routes: Path
) -> None:
    outputs = {
        "cost": (tmp_path / "out.json", ["cost", PLAN, "--format", "json"]),
        "check": (tmp_path / "baseline.yml", ["check", PLAN, "--update", "--baseline"]),
        "batch": (tmp_path / "res.csv", ["batch", routes, "-j", "1", "--quiet"]),
    }
    old = os.umask(0o027)
    try:
        for path, args in outputs.values():
            option = [] if args[-1] == "--baseline" else ["-o"]
            code, _, err = run(*args, *option, path)
            assert code == 0, err
            assert stat.S_IMODE(path.stat().st_mode) == 0o640, path
            path.chmod(0o604)
            code, _, err = run(*args, *option, path)
            assert code == 0, err
            assert stat.S_IMODE(path.stat().st_mode) == 0o604, path
    finally:
        os.umask(old)
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "baseline.yml", "out.json", "res.csv", "routes.csv"
    ]  # fmt: skip


def test_an_output_that_is_a_symbolic_link_is_written_through_the_link(
    tmp_path: Path, routes: Path
) -> None:
    """`vnav check ... --update` on a baseline.yml linked to baselines/v2.yml replaced the link
    with a file, leaving v2.yml as it was (cost and batch -o the same)."""
    real = tmp_path / "real"
    real.mkdir()
    outputs = {
        "cost": ("out.json", ["cost", PLAN, "--format", "json", "-o"]),
        "check": ("baseline.yml", ["check", PLAN, "--update", "--baseline"]),
        "batch": ("res.csv", ["batch", routes, "-j", "1", "--quiet", "-o"]),
    }
    for name, args in outputs.values():
        code, _, err = run(*args, real / name)
        assert code == 0, err
        written = (real / name).read_bytes(), (real / name).stat().st_ino
        (tmp_path / name).symlink_to(real / name)
        code, _, err = run(*args, tmp_path / name)
        assert code == 0, err
        assert (tmp_path / name).is_symlink(), name
        # rewritten (a new file renamed over it), with the same content
        assert (real / name).read_bytes() == written[0], name
        assert (real / name).stat().st_ino != written[1], name
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "baseline.yml", "out.json", "real", "res.csv", "routes.csv"
    ]  # fmt: skip
    assert sorted(p.name for p in real.iterdir()) == ["baseline.yml", "out.json", "res.csv"]


def test_a_failed_write_leaves_the_previous_output(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    out = tmp_path / "out.json"
    out.write_text("previous results\n", encoding="utf-8")

    def full(_fd: int) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", full)
    for args in (["cost", PLAN, "-o", out], ["check", PLAN, "--update", "--baseline", out]):
        if args[0] == "check":
            out = tmp_path / "baseline.json"
            out.write_text('{"format": "vnav-baseline/1", "plans": {}}\n', encoding="utf-8")
            args[-1] = out
        previous = out.read_bytes()
        code, _, err = run(*args)
        one_line_error(code, err, f"{out}: cannot write")
        assert "No space left on device" in err
        assert out.read_bytes() == previous
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


# --- standard streams and file-size limits, through the real entry point ----------------------


def vnav(*args: object, **popen: object) -> subprocess.CompletedProcess[bytes]:
    """Run vnav in a subprocess; stdout and stderr are captured unless given."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    command = [sys.executable, "-m", "vnav_cli", *map(str, args)]
    streams = {"stdout": subprocess.PIPE, "stderr": subprocess.PIPE, **popen}
    return subprocess.run(command, env=env, check=False, timeout=120, **streams)  # type: ignore[call-overload,no-any-return]


def one_line_failure(
    proc: subprocess.CompletedProcess[bytes], reason: str, status: int = 1
) -> None:
    err = proc.stderr.decode()
    assert proc.returncode == status, (proc.returncode, err)
    assert "Traceback" not in err and "Exception ignored" not in err, err
    assert len(err.splitlines()) == 1 and reason in err, err


def test_a_full_or_closed_standard_output_is_an_error() -> None:
    if not Path("/dev/full").exists():
        skip_unless_ci("needs /dev/full")
    with open("/dev/full", "wb") as full:
        one_line_failure(vnav("cost", PLAN, stdout=full), "<stdout>: cannot write: No space left")
    # >&- : no standard output at all; nothing written must not read as success.
    one_line_failure(
        vnav("cost", PLAN, preexec_fn=lambda: os.close(1)),
        "standard output is closed",
    )


def test_a_closed_standard_input_is_an_error() -> None:
    proc = vnav("cost", "-", preexec_fn=lambda: os.close(0))
    one_line_failure(proc, "<stdin>: standard input is closed", 2)


def test_a_file_size_limit_stops_a_batch_cleanly_keeping_the_partial_file(
    tmp_path: Path, routes: Path
) -> None:
    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (300, 300))

    target = tmp_path / "res.csv"
    proc = vnav("batch", routes, "-o", target, "-j", "1", "--quiet", preexec_fn=limit)
    one_line_failure(proc, "res.csv.partial: cannot write: File too large")
    assert "the results so far are in" in proc.stderr.decode()
    assert (tmp_path / "res.csv.partial").exists() and not target.exists()


# --- inputs that are streams, and names that are not one line ------------------------------------


def test_a_route_list_from_a_pipe_is_read_once(tmp_path: Path, routes: Path) -> None:
    reference = vnav("batch", routes, "-j", "1", "--quiet")
    assert reference.returncode == 0, reference.stderr
    with routes.open("rb") as stream:
        piped = vnav("batch", "/dev/stdin", "-j", "1", "--quiet", stdin=stream)
    assert piped.returncode == 0, piped.stderr
    assert piped.stdout == reference.stdout
    fifo = tmp_path / "routes.fifo"
    os.mkfifo(fifo)

    def feed() -> None:
        with fifo.open("wb") as stream:
            stream.write(routes.read_bytes())

    writer = threading.Thread(target=feed, daemon=True)
    writer.start()
    target = tmp_path / "res.csv"
    from_fifo = vnav("batch", fifo, "-j", "1", "--quiet", "-o", target)
    writer.join(30)
    assert from_fifo.returncode == 0, from_fifo.stderr
    assert target.read_bytes() == reference.stdout


def test_a_file_name_with_a_newline_gives_a_one_line_message(tmp_path: Path) -> None:
    odd = tmp_path / "two\nlines.yaml"
    odd.write_text("aircraft: E190\norigin: CYUL\n", encoding="utf-8")
    for args in (["cost", odd], ["check", odd, "--baseline", tmp_path / "b.yml"]):
        code, _, err = run(*args)
        one_line_error(code, err, "two\\nlines.yaml:1: destination: missing", 2)
    code, _, err = run("cost", tmp_path / "no\nsuch.yaml")
    one_line_error(code, err, "no\\nsuch.yaml: no such flight plan file", 2)
    routes = tmp_path / "r\n.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,1\n", encoding="utf-8")
    code, _, err = run("batch", routes, "-j", "1", "-o", tmp_path / "o\nut.csv")
    assert code == 1 and "Traceback" not in err
    assert len(err.splitlines()) == 2 and "r\\n.csv:2: weight_kg" in err, err


def test_a_partial_file_that_is_a_symbolic_link_is_refused_with_a_reason(
    tmp_path: Path, routes: Path
) -> None:
    """A res.csv.partial linked elsewhere was refused as 'cannot write: Too many levels of
    symbolic links' (exit 1), which says nothing of what to do."""
    elsewhere = tmp_path / "elsewhere.txt"
    elsewhere.write_text("keep\n")
    Path(f"{tmp_path / 'res.csv'}.partial").symlink_to(elsewhere)
    code, _, err = run("batch", routes, "-j", "1", "-q", "-o", tmp_path / "res.csv")
    one_line_error(code, err, "is a symbolic link; vnav batch writes its partial results", 2)
    assert elsewhere.read_text() == "keep\n"


@pytest.mark.parametrize(
    ("name", "starts"),
    [("out.json", "[\n  {"), ("out.csv", "name,aircraft,phase,"),
     ("out.geojson", '{\n "type": "FeatureCollection"'), ("out.jsonl", '{"name": '),
     ("out.txt", "E190 CYUL-CYVR flight 4 (E190): fuel")],
)  # fmt: skip
def test_cost_writes_the_format_its_output_file_is_named_for(
    tmp_path: Path, name: str, starts: str
) -> None:
    """`vnav cost plan.yaml -o out.json` wrote the text table into out.json: without --format,
    the file's name ending says the format (any other name: the table)."""
    out = tmp_path / name
    code, _, err = run("cost", PLAN, "-o", out)
    assert code == 0, err
    assert out.read_text(encoding="utf-8").startswith(starts)


@pytest.mark.parametrize(
    "args",
    [("cost", PLAN, "--format", "csv", "-o", "x.json"),
     ("cost", PLAN, "--format", "table", "-o", "x.csv"),
     ("batch", "ROUTES", "--format", "json", "-o", "x.csv")],
)  # fmt: skip
def test_a_format_the_output_files_name_contradicts_is_refused(
    tmp_path: Path, routes: Path, args: tuple[object, ...]
) -> None:
    """--format csv -o x.json would write CSV under a JSON name: refused before any work, and
    nothing written; JSON, JSON Lines and GeoJSON share a name ending (.json)."""
    given = [
        routes if a == "ROUTES" else tmp_path / a if str(a).startswith("x.") else a for a in args
    ]
    code, _, err = run(*given)
    assert code == 2 and "Traceback" not in err, err
    assert "whose name says" in err and "Invalid value for '--format'" in err, err
    assert not list(tmp_path.glob("x.*"))
    code, _, err = run("cost", PLAN, "--format", "geojson", "-o", tmp_path / "x.json")
    assert code == 0, err


def test_batch_writes_json_lines_into_a_file_named_json(tmp_path: Path, routes: Path) -> None:
    out = tmp_path / "results.jsonl"
    code, _, err = run("batch", routes, "-o", out, "-q")
    assert code == 0, err
    lines = out.read_text(encoding="utf-8").splitlines()
    assert len(lines) == 2 and all(line.startswith('{"row": ') for line in lines)
