"""SIGTERM stops any command as Ctrl-C does.

`kill PID`, a service manager, a container's stop and a job scheduler's time limit send SIGTERM.
Python's default for it ends the process at once: no cleanup, so an output's temporary file, a
batch's copy of its routes or a pool's workers were left behind. While a command runs, SIGTERM
raises `Terminated`, a KeyboardInterrupt, so every path that cleans up after a Ctrl-C cleans up
after it too; the command then ends with `terminated (SIGTERM)` and exit status 143 (128 + 15),
as a shell reports a process that SIGTERM ended.
"""

from __future__ import annotations

import os
import signal
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType
from typing import Any

#: The exit status of a command that Ctrl-C (SIGINT) stopped.
INTERRUPTED_STATUS = 130


class Terminated(KeyboardInterrupt):
    """A SIGTERM, which stops a command as Ctrl-C does; its exit status is 128 + the signal."""

    def __init__(self, signum: int = signal.SIGTERM) -> None:
        super().__init__(signum)
        self.signum = signum


def interruption(exc: BaseException | None) -> KeyboardInterrupt | None:
    """The Ctrl-C or SIGTERM behind exc: exc itself, or the one Python 3.11 wrapped when it came
    while a class was being made (`RuntimeError: Error calling __set_name__`, its cause: during
    an import, a tenth of a second into a command), else None."""
    for _ in range(8):  # (a chain of causes, not a cycle)
        if exc is None or isinstance(exc, KeyboardInterrupt):
            return exc
        exc = exc.__cause__
    return None


def stopped_by(exc: BaseException | None) -> str:
    """What stopped a command, as its one line says: `interrupted` or `terminated (SIGTERM)`."""
    return "terminated (SIGTERM)" if isinstance(exc, Terminated) else "interrupted"


def stop_status(exc: BaseException | None) -> int:
    """The exit status of a command that exc stopped: 130 for Ctrl-C, 143 for SIGTERM."""
    return 128 + exc.signum if isinstance(exc, Terminated) else INTERRUPTED_STATUS


@contextmanager
def terminate_as_interrupt() -> Iterator[None]:
    """Within: SIGTERM raises Terminated in this process; the handler before is restored after.

    A process forked meanwhile (a pool's worker) inherits the handler: there SIGTERM ends it
    as by default, as the pool's terminate() expects. Outside the main thread (vnav called
    from a program's thread) signals cannot be handled: nothing changes.
    """
    main_pid = os.getpid()

    def on_sigterm(signum: int, _frame: FrameType | None) -> None:
        if os.getpid() != main_pid:  # a forked worker: end as SIGTERM ends a process
            signal.signal(signum, signal.SIG_DFL)
            os.kill(os.getpid(), signum)
            return
        signal.signal(signum, signal.SIG_IGN)  # a second one must not interrupt the cleanup
        raise Terminated(signum)

    with _handlers({signal.SIGTERM: on_sigterm}):
        yield


@contextmanager
def cleanup_uninterrupted() -> Iterator[None]:
    """Within: neither Ctrl-C nor SIGTERM interrupts (a cleanup after one of them: a second
    Ctrl-C, or the one a terminal sends to the whole process group, must not cut it short);
    the handlers before are restored after, so that a program that called vnav in-process
    can still be stopped."""
    with _handlers({signal.SIGINT: signal.SIG_IGN, signal.SIGTERM: signal.SIG_IGN}):
        yield


@contextmanager
def _handlers(handlers: dict[int, Any]) -> Iterator[None]:
    """Within: these signal handlers; the ones before are restored after. Outside the main
    thread signals cannot be handled: nothing changes."""
    before: dict[int, Any] = {}
    try:
        for signum, handler in handlers.items():
            before[signum] = signal.signal(signum, handler)
    except ValueError:  # not the main thread (nothing was set)
        yield
        return
    try:
        yield
    finally:
        for signum, handler in before.items():
            signal.signal(signum, handler)
