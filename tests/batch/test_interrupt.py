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
    # 130, or ended by the SIGINT itself (-2) when it came while Python was still starting: a
    # shell reports both as 130, and the line below is vnav's all the same.
    assert proc.returncode in (130, -signal.SIGINT), text
    assert "Traceback" not in text and "Exception ignored" not in text, text
    assert len(text.splitlines()) == 1 and text.startswith("interrupted"), text
    assert not target.exists()
    if "--resume" in text:
        assert Path(f"{target}.partial").exists()
