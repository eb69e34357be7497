"""Ctrl-C at any moment of a batch on a process pool stops it: exit 130, one line, partial kept.

Each run is interrupted at another moment of its start-up (workers starting, loading their PDB,
waiting on the task queue, costing): one moment in ten used to leave the main process waiting
forever on a worker. The timeout below only bounds a hang; nothing here measures speed. (A
Ctrl-C in the first tenth of a second, while Python imports click, is Python's own.)
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HANG_S = 60


@pytest.fixture(scope="module")
def big(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    folder = tmp_path_factory.mktemp("interrupt")
    routes = folder / "big.csv"
    routes.write_text("origin,destination,weight_kg\n" + "CYUL,CYYZ,45000\n" * 3000)
    template = folder / "tpl.yaml"
    template.write_text("aircraft: E190\n")
    return routes, template


@pytest.mark.parametrize("wait_s", [0.3, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.8, 1.0])
def test_ctrl_c_during_start_up_stops_the_batch(big: tuple[Path, Path], wait_s: float) -> None:
    routes, template = big
    target = routes.with_name(f"out-{wait_s}.csv")
    command = [sys.executable, "-m", "vnav_cli", "batch", str(routes), "-t", str(template),
               "-j", "2", "--chunk-rows", "50", "-o", str(target)]  # fmt: skip
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    # A process group of its own, as a terminal's Ctrl-C reaches the workers too.
    proc = subprocess.Popen(
        command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True
    )
    time.sleep(wait_s)
    os.killpg(proc.pid, signal.SIGINT)
    try:
        _, err = proc.communicate(timeout=HANG_S)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        pytest.fail(f"the batch did not stop after Ctrl-C at {wait_s} s")
    text = err.decode()
    if proc.returncode == 0:  # finished before the signal came: nothing to check
        return
    if text.rstrip().endswith("KeyboardInterrupt") and "vnav_cli" not in text:
        # (a machine so loaded that the signal came while Python itself was starting, in its
        # site or runpy, before any line of vnav's ran: nothing of vnav's to check)
        assert not target.exists()
        return
    # 130, or -2: CPython ends by SIGINT itself when the KeyboardInterrupt went through C code
    # that runs Python (an extension's import) before vnav caught it, after vnav's line all
    # the same (seen in about one run in four at 0.15-0.17 s); a shell reports both as 130.
    assert proc.returncode in (130, -signal.SIGINT), text
    assert "Traceback" not in text and "Exception ignored" not in text, text
    assert len(text.splitlines()) == 1 and text.startswith("interrupted"), text
    assert not target.exists()
    if "--resume" in text:
        assert Path(f"{target}.partial").exists()


def test_a_stopped_pool_has_closed_its_wake_up_pipe_before_python_exits() -> None:
    """Ctrl-C about 0.5 s into `vnav batch routes.csv -j 2 -o out.csv` (a run in a hundred or so)
    ended with 'Exception ignored in: <module 'threading'> ... OSError: [Errno 9] Bad file
    descriptor' after its 'interrupted' line: _stop_pool's second shutdown(wait=True) waited for
    nothing (the first had dropped the pool's reference to its manager thread), so that thread
    closed its wake-up pipe while Python's exit wrote to it. When _stop_pool returns, the thread
    has ended and the pipe is closed: Python's exit finds nothing to wake."""
    from concurrent.futures import ProcessPoolExecutor

    from vnav_cli.batch.runner import _stop_pool

    pool = ProcessPoolExecutor(max_workers=2)
    futures = [pool.submit(time.sleep, 30) for _ in range(6)]
    time.sleep(0.2)  # the workers are costing ("sleeping"), more chunks wait
    manager = getattr(pool, "_executor_manager_thread", None)
    wakeup = getattr(pool, "_executor_manager_thread_wakeup", None)
    started = time.monotonic()
    _stop_pool(pool)
    assert time.monotonic() - started < HANG_S
    assert manager is not None and not manager.is_alive()
    assert wakeup is not None and wakeup._closed
    assert all(f.done() for f in futures)


_RESULT_FD = -1  # the pool's result pipe, as a forked worker has it


def _half_a_result() -> None:
    """A worker's task that writes the start of a result and no more, as a worker terminated
    while it sends a large chunk's results does."""
    import struct

    os.write(_RESULT_FD, struct.pack("!i", 1 << 20) + b"the start of a chunk's results")
    time.sleep(HANG_S)


def test_stopping_a_pool_whose_worker_was_cut_off_mid_result_does_not_hang() -> None:
    """The manager thread of a pool whose worker was terminated part-way through sending its
    results waits for the rest for ever; a cleanup that waits for the thread must end it."""
    import threading
    from concurrent.futures import ProcessPoolExecutor

    from vnav_cli.batch.runner import _stop_pool

    global _RESULT_FD
    pool = ProcessPoolExecutor(max_workers=1)
    _RESULT_FD = pool._result_queue._writer.fileno()  # type: ignore[attr-defined]
    pool.submit(_half_a_result)
    time.sleep(1.0)  # the worker has written its half result, the manager thread reads it
    manager = getattr(pool, "_executor_manager_thread", None)
    stopping = threading.Thread(target=_stop_pool, args=(pool,), daemon=True)
    stopping.start()
    stopping.join(HANG_S / 2)
    assert not stopping.is_alive(), "_stop_pool waits for ever"
    assert manager is not None and not manager.is_alive()
