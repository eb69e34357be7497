"""A batch process keeps the memory it frees for the next arrays (vnav_cli/batch/memory.py)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from tests.conftest import skip_unless_ci
from vnav_cli.batch import memory


def _glibc() -> bool:
    try:
        return sys.platform.startswith("linux") and "glibc" in os.confstr("CS_GNU_LIBC_VERSION")
    except (AttributeError, ValueError, OSError):
        return False


def _needs_glibc() -> None:
    if not _glibc():
        skip_unless_ci("glibc's malloc only")


# Arrays of 0.16-24 MB made and dropped as a chunk makes them; the minor page faults they cost.
WORKLOAD = """
import random, resource, sys
import numpy as np
from vnav_cli.batch.memory import keep_freed_memory
if sys.argv[1] == "kept":
    assert keep_freed_memory()
rng = random.Random(1)
def faults():
    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt
a = [np.ones(rng.randint(100_000, 3_000_000)) for _ in range(5)]
del a
before = faults()
for _ in range(40):
    a = [np.ones(rng.randint(20_000, 3_000_000)) for _ in range(5)]
    b = [x * 2.0 for x in a]
    del a, b
print(faults() - before)
"""


def _faults(how: str, **env: str) -> int:
    environ = {k: v for k, v in os.environ.items() if k not in memory.MALLOC_SETTINGS} | env
    out = subprocess.run(
        [sys.executable, "-c", WORKLOAD, how],
        check=True,
        capture_output=True,
        text=True,
        env=environ,
    )
    return int(out.stdout)


def test_freed_arrays_are_reused_without_new_page_faults() -> None:
    _needs_glibc()
    as_was, kept = _faults("as glibc does"), _faults("kept")
    # (some 196,000 against 5,000 on this project's machines)
    assert kept * 10 < as_was, (kept, as_was)


def test_a_users_own_malloc_settings_are_left_alone(monkeypatch: pytest.MonkeyPatch) -> None:
    _needs_glibc()
    monkeypatch.setattr(memory, "_done", False)
    monkeypatch.setenv("MALLOC_TRIM_THRESHOLD_", "65536")
    assert memory.keep_freed_memory() is False
    assert not memory._done


def test_nothing_is_set_off_linux(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(memory, "_done", False)
    monkeypatch.setattr(sys, "platform", "darwin")
    assert memory.keep_freed_memory() is False


def test_a_local_batch_sets_it_and_a_dask_one_does_not(monkeypatch: pytest.MonkeyPatch) -> None:
    from vnav_cli.batch import runner
    from vnav_cli.batch.costing import BatchJob

    calls: list[int] = []
    monkeypatch.setattr(runner, "keep_freed_memory", lambda: calls.append(1) or True)
    job = BatchJob("r.csv", "csv", ("aircraft",))
    with runner._executor(job, runner.Plan(jobs=1), "csv"):
        pass
    assert calls == [1]

    class Client:  # (Dask workers are the cluster's processes: their malloc is theirs)
        def nthreads(self) -> dict[str, int]:
            return {"w": 1}

    with runner._executor(job, runner.Plan(scheduler="tcp://h:1"), "csv", Client()):
        pass
    assert calls == [1]
