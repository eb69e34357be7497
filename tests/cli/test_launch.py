"""A Ctrl-C while the command line is still being imported: exit 130 and one line, no traceback."""

from __future__ import annotations

import os
import subprocess
import sys

#: Runs vnav with a Ctrl-C arriving while vnav_cli.cli.main is imported (an import hook that
#: raises KeyboardInterrupt there, as SIGINT would).
_INTERRUPTED_IMPORT = """
import sys
class Interrupt:
    def find_spec(self, name, path=None, target=None):
        if name == "vnav_cli.cli.main":
            raise KeyboardInterrupt
        return None
sys.meta_path.insert(0, Interrupt())
sys.argv = ["vnav", "--version"]
from vnav_cli.launch import main
main()
"""


def test_a_ctrl_c_while_importing_is_an_interruption_not_a_traceback() -> None:
    done = subprocess.run(
        [sys.executable, "-c", _INTERRUPTED_IMPORT], capture_output=True, text=True, check=False
    )
    assert done.returncode == 130
    assert done.stderr == "interrupted\n"


def test_the_launcher_runs_the_command_line() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "vnav_cli", "--version"], capture_output=True, text=True, check=False
    )
    assert done.returncode == 0 and "vnav" in done.stdout.lower()


#: Runs `vnav --version`, then reports the BLAS thread setting and the threads numpy started.
_BLAS_THREADS = """
import os, sys
sys.argv = ["vnav", "--version"]
from vnav_cli.launch import main
try:
    main()
except SystemExit:
    pass
import numpy
tasks = len(os.listdir("/proc/self/task")) if os.path.isdir("/proc/self/task") else 1
print(os.environ.get("OPENBLAS_NUM_THREADS"), tasks)
"""


def test_the_command_line_keeps_numpy_to_one_blas_thread_unless_told_otherwise() -> None:
    settings = ("OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS")
    env = {k: v for k, v in os.environ.items() if k not in settings}
    done = subprocess.run(
        [sys.executable, "-c", _BLAS_THREADS], capture_output=True, text=True, env=env, check=True
    )
    assert done.stdout.split()[-2:] == ["1", "1"]  # the setting, and no thread beside the main
    for name in settings:  # a user's own number of threads, in any form OpenBLAS reads, stays
        told = subprocess.run(
            [sys.executable, "-c", _BLAS_THREADS],
            capture_output=True,
            text=True,
            env={**env, name: "2"},
            check=True,
        )
        shown = told.stdout.split()[-2]
        assert shown == ("2" if name == "OPENBLAS_NUM_THREADS" else "None"), name
