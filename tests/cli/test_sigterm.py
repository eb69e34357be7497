"""SIGTERM stops any command as Ctrl-C does (vnav_cli/cli/signals.py): one line, `terminated
(SIGTERM)`, exit status 143, after the same cleanup. Python's default ended the process at once,
silently, with whatever it had started left behind (only `vnav batch` handled it).

The subprocess test runs vnav through its real entry point; its timeout only bounds a hang.
"""

from __future__ import annotations

import importlib.util
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.batch.test_batch_reliability import _group_gone
from tests.conftest import skip_unless_ci
from vnav_cli.cli.signals import (
    Terminated,
    cleanup_uninterrupted,
    stop_status,
    stopped_by,
    terminate_as_interrupt,
)

ROOT = Path(__file__).resolve().parents[2]


def test_sigterm_within_raises_terminated_and_the_handler_is_restored_after() -> None:
    before = signal.getsignal(signal.SIGTERM)
    with pytest.raises(Terminated) as caught, terminate_as_interrupt():
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(1.0)  # (the handler runs at the next bytecode)
    assert isinstance(caught.value, KeyboardInterrupt)
    assert stopped_by(caught.value) == "terminated (SIGTERM)" and stop_status(caught.value) == 143
    assert stopped_by(KeyboardInterrupt()) == "interrupted"
    assert stop_status(KeyboardInterrupt()) == 130
    assert signal.getsignal(signal.SIGTERM) is before


def test_a_cleanup_is_not_interrupted_and_the_handlers_come_back() -> None:
    """A batch's cleanup ignored SIGINT and SIGTERM and left them ignored: a program (or pytest)
    that had called vnav in-process could no longer be stopped by either."""
    before = (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM))
    with cleanup_uninterrupted():
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_IGN
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before


@pytest.mark.parametrize(
    "args",
    [
        ("validate", *sorted((ROOT / "flightplans").glob("*.yaml"))),  # minutes: it lands
        ("pdb", "build", "--aircraft", "E190", "-o", "{tmp}/E190", "--jobs", "2"),  # a pool
    ],
)
def test_sigterm_stops_a_command_in_one_line_with_status_143(
    args: tuple[object, ...], tmp_path: Path
) -> None:
    if args[0] == "pdb" and importlib.util.find_spec("openap") is None:
        skip_unless_ci("needs the model extra (openap): pip install -e '.[model]'")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    command = [sys.executable, "-m", "vnav_cli", *(str(a).format(tmp=tmp_path) for a in args)]
    proc = subprocess.Popen(
        command,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        start_new_session=True,  # its own process group: any worker left is found by it
    )
    time.sleep(2.5)  # into the reference simulation, or the build (seconds each)
    proc.send_signal(signal.SIGTERM)  # the main process only, as `kill PID` does
    try:
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    text = err.decode()
    assert proc.returncode == 143, (proc.returncode, text)  # (0: it ended before the signal)
    assert "Traceback" not in text and "Exception ignored" not in text, text
    assert text.splitlines()[-1:] == ["terminated (SIGTERM)"], text
    assert _group_gone(proc.pid, 10), "a worker outlived the command"


def test_sigterm_while_vnav_is_still_imported_is_handled_too(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """The first tenth of a second (importing the command line): a Ctrl-C there was already
    'interrupted', 130, but a SIGTERM ended vnav silently (-15). The handler is now installed
    before that import; a SIGTERM during it ends the command in one line, 143."""
    import importlib.abc

    from vnav_cli import launch

    seen: list[object] = []

    class SigtermDuringImport(importlib.abc.MetaPathFinder):
        def find_spec(self, name: str, *_args: object) -> None:
            if name == "vnav_cli.cli.main":
                seen.append(signal.getsignal(signal.SIGTERM))
                os.kill(os.getpid(), signal.SIGTERM)
                time.sleep(1.0)  # (the handler runs at the next bytecode)

    monkeypatch.delitem(sys.modules, "vnav_cli.cli.main", raising=False)
    monkeypatch.setattr(sys, "meta_path", [SigtermDuringImport(), *sys.meta_path])
    before = signal.getsignal(signal.SIGTERM)
    with pytest.raises(SystemExit) as stopped:
        launch.main()
    assert stopped.value.code == 143
    assert capsys.readouterr().err == "terminated (SIGTERM)\n"
    assert seen and seen[0] not in (signal.SIG_DFL, signal.SIG_IGN, None)
    assert signal.getsignal(signal.SIGTERM) is before


def _wrapped_interrupt() -> RuntimeError:
    """What Python 3.11 raises for a Ctrl-C that comes while a class is being made (a
    descriptor's __set_name__ interrupted): a RuntimeError whose cause is the interrupt."""
    error = RuntimeError("Error calling __set_name__ on '_Thing' instance 'x' in 'Owner'")
    error.__cause__ = KeyboardInterrupt()
    return error


def test_a_ctrl_c_wrapped_by_python_while_vnav_is_imported_is_an_interruption(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """Ctrl-C about 0.33 s into a command gave a traceback ending in that RuntimeError, exit 1."""
    import importlib.abc

    from vnav_cli import launch

    class InterruptedImport(importlib.abc.MetaPathFinder):
        def find_spec(self, name: str, *_args: object) -> None:
            if name == "vnav_cli.cli.main":
                raise _wrapped_interrupt()

    monkeypatch.delitem(sys.modules, "vnav_cli.cli.main", raising=False)
    monkeypatch.setattr(sys, "meta_path", [InterruptedImport(), *sys.meta_path])
    with pytest.raises(SystemExit) as stopped:
        launch.main()
    assert stopped.value.code == 130
    assert capsys.readouterr().err == "interrupted\n"


def test_a_wrapped_ctrl_c_during_a_command_is_an_interruption(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from vnav_cli.cli import main as command_line

    def interrupted(*_args: object, **_kwargs: object) -> None:
        raise _wrapped_interrupt()

    monkeypatch.setattr(command_line.cli, "main", interrupted)
    with pytest.raises(SystemExit) as stopped:
        command_line.main()
    assert stopped.value.code == 130
    assert capsys.readouterr().err == "interrupted\n"


def test_a_runtime_error_that_is_no_interruption_is_not_hidden(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from vnav_cli.cli import main as command_line

    def broken(*_args: object, **_kwargs: object) -> None:
        raise RuntimeError("a bug")

    monkeypatch.setattr(command_line.cli, "main", broken)
    with pytest.raises(RuntimeError, match="a bug"):
        command_line.main()
