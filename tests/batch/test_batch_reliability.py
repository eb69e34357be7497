"""`vnav batch` when its surroundings fail: a full output device, a corrupt weather file, a
SIGTERM, an unreachable Dask scheduler. Each ends in one line of vnav's own on standard error,
no traceback, and leaves behind only what --resume can use.

The subprocess tests run vnav through its real entry point (`python -m vnav_cli`), as a shell
would; their timeouts only bound a hang, nothing here measures speed.
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from tests.conftest import skip_unless_ci

ROOT = Path(__file__).resolve().parents[2]
HANG_S = 60
N_ROUTES = 20_000
ROUTES = "origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,45000\nLFPG,LEMD,A320,70000\n"


def vnav(*args: object, **popen: Any) -> subprocess.CompletedProcess[bytes]:
    env = {**os.environ, "PYTHONPATH": str(ROOT), **popen.pop("env", {})}
    command = [sys.executable, "-m", "vnav_cli", *map(str, args)]
    streams = {"stdout": subprocess.PIPE, "stderr": subprocess.PIPE, **popen}
    return subprocess.run(command, env=env, check=False, timeout=HANG_S * 2, **streams)  # type: ignore[call-overload,no-any-return]


def one_line(proc: subprocess.CompletedProcess[bytes], status: int) -> str:
    err = proc.stderr.decode()
    assert proc.returncode == status, (proc.returncode, err)
    assert "Traceback" not in err and "Exception ignored" not in err, err
    assert len(err.splitlines()) == 1, err
    return err


@pytest.fixture
def routes(tmp_path: Path) -> Path:
    path = tmp_path / "routes.csv"
    path.write_text(ROUTES, encoding="utf-8")
    return path


# --- 1. an output that cannot be written ---------------------------------------------------------


def test_a_full_output_device_says_why_and_does_not_offer_resume(routes: Path) -> None:
    """`-o /dev/full` said '...; the results so far are in /dev/full (--resume)': a device is
    written directly, and leaves nothing that --resume could continue."""
    if not Path("/dev/full").exists():
        skip_unless_ci("needs /dev/full")
    for jobs in ("1", "2"):
        err = one_line(vnav("batch", routes, "-j", jobs, "-o", "/dev/full"), 1)
        assert "/dev/full: cannot write" in err and "No space left on device" in err, err
        assert "resume" not in err, err


def test_a_full_disk_mid_batch_still_offers_resume(
    routes: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The other side of the fix above: a regular -o's partial file, its header written, is
    what --resume continues, and the message still says so."""
    from click.testing import CliRunner

    from vnav_cli.batch.partial import PartialFile
    from vnav_cli.batch.routes import BatchWriteError
    from vnav_cli.cli.main import cli

    original = PartialFile.write
    calls = []

    def full_after_the_header(self: PartialFile, text: str) -> None:
        calls.append(text)
        if len(calls) > 1:
            raise BatchWriteError(f"{self.partial}: cannot write: No space left on device")
        original(self, text)

    monkeypatch.setattr(PartialFile, "write", full_after_the_header)
    target = tmp_path / "res.csv"
    result = CliRunner().invoke(cli, ["batch", str(routes), "-j", "1", "-o", str(target)])
    assert result.exit_code == 1, result.output
    assert "cannot write: No space left on device" in result.stderr
    assert f"the results so far are in {target}.partial (--resume)" in result.stderr
    assert Path(f"{target}.partial").exists() and not target.exists()


# --- 2. a corrupt weather file ------------------------------------------------------------------

#: A file named as GRIB2 that holds no GRIB message: its magic, then garbage.
CORRUPT_GRIB = b"GRIB" + bytes(range(256)) * 4


@pytest.mark.needs_extra("weather")
@pytest.mark.parametrize("jobs", ["1", "2"])
def test_a_corrupt_grib_field_in_a_batch_says_only_vnavs_line(tmp_path: Path, jobs: str) -> None:
    """`vnav batch routes.csv --weather bad.grib2` printed cfgrib's 'skipping corrupted Message'
    and its traceback (Python's last-resort log handler) before vnav's error rows' summary, from
    the process that read the field (a pool worker with -j 2). A route's own `weather` cell
    naming it gives that route an error row; --weather naming it, for every route, stops the
    run first (exit status 2, no results)."""
    bad = tmp_path / "bad.grib2"
    bad.write_bytes(CORRUPT_GRIB)
    routes = tmp_path / "departures.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg,departure_time,weather\n"
        f"CYUL,CYYZ,E190,45000,2026-12-15T10:00:00Z,{bad}\n"
    )
    proc = vnav("batch", routes, "-j", jobs, "-q", "-o", tmp_path / "out.csv")
    err = proc.stderr.decode()
    assert proc.returncode == 1, err
    assert "Traceback" not in err and "skipping" not in err, err
    summary, reason = err.splitlines()  # vnav's summary and its error row's reason, no more
    assert summary.startswith("1 route: 0 ok, 1 error"), err
    assert reason.startswith(f"  row 1: {routes}:2: weather: {bad}: cannot read it as cfgrib"), err
    routes.write_text(
        "origin,destination,aircraft,weight_kg,departure_time\n"
        "CYUL,CYYZ,E190,45000,2026-12-15T10:00:00Z\n"
    )
    out = tmp_path / "for-all.csv"
    proc = vnav("batch", routes, "--weather", bad, "-j", jobs, "-q", "-o", out)
    err = proc.stderr.decode()
    assert proc.returncode == 2 and not out.exists(), err
    (line,) = err.splitlines()
    assert line.startswith(f"Error: --weather: {bad}: cannot read it as cfgrib"), err


@pytest.mark.needs_extra("weather")
def test_a_corrupt_grib_field_in_a_plan_says_only_vnavs_line(tmp_path: Path) -> None:
    """`weather: bad.grib2` in a plan for `vnav cost`: the same traceback before its one line."""
    bad = tmp_path / "bad.grib2"
    bad.write_bytes(CORRUPT_GRIB)
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        "aircraft: E190\norigin: CYUL\ndestination: CYYZ\nweight_kg: 45000\n"
        "weather: bad.grib2\ndeparture_time: 2026-12-15T10:00:00Z\n"
    )
    err = one_line(vnav("cost", plan), 2)
    assert err.startswith(f"Error: {plan}:5: weather: {bad}: cannot read it as cfgrib"), err


# --- 3. SIGTERM ----------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def many(tmp_path_factory: pytest.TempPathFactory) -> tuple[bytes, Path]:
    folder = tmp_path_factory.mktemp("sigterm")
    template = folder / "tpl.yaml"
    template.write_text("aircraft: E190\n")
    # Enough routes that a SIGTERM sent once the first rows are written lands before the end
    # (3,000 were done in half a second on a quiet machine, and the test then checked nothing).
    return b"origin,destination,weight_kg\n" + b"CYUL,CYYZ,45000\n" * N_ROUTES, template


def _until_costing(proc: subprocess.Popen[bytes], partial: Path) -> None:
    """Wait until the batch has written its first rows (or has ended)."""
    deadline = time.monotonic() + HANG_S
    while time.monotonic() < deadline and proc.poll() is None:
        if partial.exists() and partial.read_bytes().count(b"\n") > 1:
            return
        time.sleep(0.02)


def _reap(proc: subprocess.Popen[bytes]) -> bool:
    """End the batch's process group (whatever is left of it): True when nothing was left."""
    workers_gone = _group_gone(proc.pid, 10)
    if not workers_gone:
        os.killpg(proc.pid, signal.SIGKILL)
    proc.kill()
    proc.wait()
    return workers_gone


def _group_gone(pgid: int, within_s: float) -> bool:
    """True once no process is left in the process group (the batch and its workers)."""
    deadline = time.monotonic() + within_s
    while True:
        try:
            os.killpg(pgid, 0)
        except ProcessLookupError:
            return True
        except PermissionError:  # pragma: no cover - a zombie of another owner
            return False
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)


@pytest.mark.parametrize("moment", ["0.3", "0.6", "1.0", "costing"])
def test_sigterm_stops_a_batch_as_ctrl_c_does(
    tmp_path: Path, many: tuple[bytes, Path], moment: str
) -> None:
    """SIGTERM to the main process of `vnav batch - -j 2` (routes on standard input) left the
    temporary copy of the routes in $TMPDIR and the pool's workers running."""
    text, template = many
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    target = tmp_path / "out.csv"
    partial = Path(f"{target}.partial")
    command = [sys.executable, "-m", "vnav_cli", "batch", "-", "-t", str(template),
               "-j", "2", "--chunk-rows", "50", "-q", "-o", str(target)]  # fmt: skip
    env = {**os.environ, "PYTHONPATH": str(ROOT), "TMPDIR": str(tmp)}
    source = tmp_path / "routes.csv"  # standard input: `-` is copied, whatever stdin is
    source.write_bytes(text)
    with source.open("rb") as stdin:
        proc = subprocess.Popen(
            command,
            env=env,
            stdin=stdin,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            start_new_session=True,  # its own process group: its workers are found by it
        )
    try:
        if moment == "costing":  # once the first rows are written
            _until_costing(proc, partial)
        else:
            time.sleep(float(moment))
        proc.send_signal(signal.SIGTERM)  # the main process only, as `kill PID` does
        _, err = proc.communicate(timeout=HANG_S)
    except subprocess.TimeoutExpired:
        pytest.fail(f"the batch did not stop after SIGTERM at {moment}")
    finally:
        workers_gone = _reap(proc)
    message = err.decode()
    assert workers_gone, f"pool workers left running after SIGTERM at {moment}: {message}"
    assert not list(tmp.iterdir()), list(tmp.iterdir())  # no vnav-routes-* copy left
    if proc.returncode == 0:  # finished before the signal came: nothing more to check
        assert moment != "costing", "the batch ended before the SIGTERM sent while it costed"
        return
    if proc.returncode == -signal.SIGTERM:  # still starting Python: vnav had not yet begun
        assert not target.exists() and not partial.exists()
        return
    assert proc.returncode == 143, message
    assert "Traceback" not in message and "Exception ignored" not in message, message
    assert len(message.splitlines()) == 1 and message.startswith("terminated"), message
    assert not target.exists()
    if "--resume" in message:
        assert partial.exists()
    if moment == "costing":  # (resumed once: the rest of the 20,000 routes take seconds)
        assert "--resume" in message and partial.exists(), message
        resumed = vnav("batch", "-", "-t", template, "-j", "1", "-q", "-o", target, "--resume",
                       input=text, env={"TMPDIR": str(tmp)})  # fmt: skip
        assert resumed.returncode == 0, resumed.stderr.decode()
        assert target.read_bytes().count(b"\n") == N_ROUTES + 1


def test_sigterm_to_the_whole_process_group_stops_the_batch(
    tmp_path: Path, many: tuple[bytes, Path]
) -> None:
    """`kill -TERM -PGID` (a job scheduler, a container's stop) reaches the workers too: the
    batch still ends as terminated, not as a worker that failed."""
    text, template = many
    routes = tmp_path / "routes.csv"
    routes.write_bytes(text)
    target = tmp_path / "out.csv"
    partial = Path(f"{target}.partial")
    command = [sys.executable, "-m", "vnav_cli", "batch", str(routes), "-t", str(template),
               "-j", "2", "--chunk-rows", "50", "-q", "-o", str(target)]  # fmt: skip
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen(
        command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True
    )
    try:
        _until_costing(proc, partial)
        os.killpg(proc.pid, signal.SIGTERM)
        _, err = proc.communicate(timeout=HANG_S)
    except subprocess.TimeoutExpired:
        pytest.fail("the batch did not stop after SIGTERM to its process group")
    finally:
        workers_gone = _reap(proc)
    message = err.decode()
    assert workers_gone, message
    assert proc.returncode != 0, "the batch ended before the SIGTERM sent while it costed"
    assert proc.returncode == 143, message
    assert "Traceback" not in message and "Exception ignored" not in message, message
    assert len(message.splitlines()) == 1 and message.startswith("terminated"), message
    assert "--resume" in message and partial.exists(), message


# --- 4. a Dask scheduler that is not there -------------------------------------------------------


def _free_port() -> int:
    """A port of the loopback interface on which nothing listens."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@pytest.fixture
def silent_server() -> Iterator[str]:
    """The address of a server that accepts connections and says nothing (no Dask scheduler)."""
    server = socket.create_server(("127.0.0.1", 0))
    accepted: list[socket.socket] = []

    def serve() -> None:
        with contextlib.suppress(OSError):
            while True:
                accepted.append(server.accept()[0])

    threading.Thread(target=serve, daemon=True).start()
    yield f"tcp://127.0.0.1:{server.getsockname()[1]}"
    server.close()
    for connection in accepted:
        connection.close()


UNREACHABLE = "cannot reach the Dask scheduler ("
NOT_AN_ADDRESS = "is not a Dask scheduler address; give tcp://HOST:PORT (or tls://, ws://, wss://)"


@pytest.mark.needs_extra("dask")
@pytest.mark.parametrize(
    ("address", "says"),
    [
        ("nothing listening", UNREACHABLE + "Connection refused)"),
        ("nonsense", NOT_AN_ADDRESS),
        ("", NOT_AN_ADDRESS),
        ("tcp://127.0.0.1:99999", NOT_AN_ADDRESS),
        ("inproc://x", NOT_AN_ADDRESS),
        ("tcp://127.0.0.1:0", NOT_AN_ADDRESS),  # was 'cannot reach' (port 0)
        ("tcp://user@127.0.0.1:1", NOT_AN_ADDRESS),  # was passed on to Dask
        ("tcp://127.0.0.1:1?x=1", NOT_AN_ADDRESS),
    ],
    ids=["refused", "nonsense", "empty", "port", "inproc", "port-0", "user", "query"],
)
def test_a_bad_scheduler_is_one_line_and_leaves_nothing(
    routes: Path, tmp_path: Path, address: str, says: str
) -> None:
    """`--scheduler tcp://127.0.0.1:1` (nothing listening) took Dask's connect timeout (10 s)
    to fail, and `--scheduler nonsense` 20 s more and a traceback (Client.__del__); both after
    creating out.csv.partial and its .inputs, which stayed behind (and offered --resume)."""
    if address == "nothing listening":
        address = f"tcp://127.0.0.1:{_free_port()}"
    target = tmp_path / "out.csv"
    err = one_line(vnav("batch", routes, "--scheduler", address, "-o", target), 2)
    named = f"--scheduler: {address!r} " if says == NOT_AN_ADDRESS else f"--scheduler {address}: "
    assert err.startswith(f"Error: {named}{says}"), err
    assert "resume" not in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["routes.csv"]  # no out.csv*


@pytest.mark.needs_extra("dask")
def test_a_server_that_is_no_dask_scheduler_is_one_line(
    routes: Path, tmp_path: Path, silent_server: str
) -> None:
    """A server that accepts the connection and never answers held the batch for ever (Dask
    bounds its connection attempts by its timeout, not the handshake that follows)."""
    target = tmp_path / "out.csv"
    started = time.monotonic()
    err = one_line(vnav("batch", routes, "--scheduler", silent_server, "-o", target), 2)
    assert time.monotonic() - started < HANG_S / 2, err
    said = f"Error: --scheduler {silent_server}: {UNREACHABLE}it answers, but no Dask handshake"
    assert err.startswith(said), err
    assert not list(tmp_path.glob("out.csv*"))


@pytest.mark.needs_extra("dask")
def test_a_bad_scheduler_leaves_the_partial_file_to_resume_as_it_was(
    routes: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """--resume with a scheduler that is not there dropped the last route of the interrupted
    run's partial file (as resuming does) before finding that out: nothing is opened now
    before the cluster answers."""
    from click.testing import CliRunner

    from vnav_cli.batch.partial import PartialFile
    from vnav_cli.batch.routes import BatchWriteError
    from vnav_cli.cli.main import cli

    original = PartialFile.write
    calls = []

    def full_after_the_first_route(self: PartialFile, text: str) -> None:
        calls.append(text)
        if len(calls) > 2:  # the header, then the first route's row
            raise BatchWriteError(f"{self.partial}: cannot write: No space left on device")
        original(self, text)

    monkeypatch.setattr(PartialFile, "write", full_after_the_first_route)
    target = tmp_path / "out.csv"
    result = CliRunner().invoke(cli, ["batch", str(routes), "-j", "1", "-o", str(target)])
    assert result.exit_code == 1 and "(--resume)" in result.stderr, result.output
    partial, inputs = Path(f"{target}.partial"), Path(f"{target}.partial.inputs")
    kept = partial.read_bytes(), inputs.read_bytes()
    assert kept[0].count(b"\n") == 2  # the header and one route
    address = f"tcp://127.0.0.1:{_free_port()}"
    one_line(vnav("batch", routes, "-j", "1", "--scheduler", address, "-o", target, "--resume"), 2)
    assert (partial.read_bytes(), inputs.read_bytes()) == kept
    assert not target.exists()


def test_an_interrupted_batch_in_process_leaves_the_signal_handlers_as_they_were(
    routes: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A batch stopped by Ctrl-C ignored SIGINT and SIGTERM for its cleanup and left them
    ignored: a program (or pytest) that called vnav in-process could no longer be stopped."""
    from click.testing import CliRunner

    from vnav_cli.batch import runner
    from vnav_cli.cli.main import cli

    def interrupted(*_args: object, **_kwargs: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(runner, "run", interrupted)
    before = (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM))
    result = CliRunner().invoke(cli, ["batch", str(routes), "-o", str(tmp_path / "out.csv")])
    assert result.exit_code == 130, result.output
    assert "interrupted" in result.stderr
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before


@pytest.mark.needs_extra("dask")
def test_a_malformed_scheduler_is_refused_before_the_routes_are_read(tmp_path: Path) -> None:
    """The address was checked after the route file had been read and counted (seconds for a
    large one, or standard input waited for): now it is the option's own check."""
    fifo = tmp_path / "routes.csv"
    os.mkfifo(fifo)  # nothing ever writes it: reading it would wait for ever
    err = one_line(vnav("batch", fifo, "--scheduler", "nonsense"), 2)
    assert NOT_AN_ADDRESS in err, err
