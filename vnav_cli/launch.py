"""The `vnav` command's entry point: the command line, with a Ctrl-C or a SIGTERM while it is
still being imported (the first tenth of a second or so) read as the interruption it is, exit
status 130 or 143 and one line, not a Python traceback nor a silent end; once imported,
vnav_cli.cli.main handles them. No Python warning is printed unless asked for (python -W,
PYTHONWARNINGS)."""

from __future__ import annotations

import os
import sys

#: numpy's OpenBLAS starts a thread per core when numpy is imported, and they spin for a while
#: waiting for matrix work that vnav never gives them (its arithmetic is element by element):
#: some 0.1 s of CPU a command, taken on a 2-core machine from a batch's workers as they start.
#: One thread, unless the user's environment sets a number of threads OpenBLAS reads (it reads
#: OPENBLAS_NUM_THREADS, else GOTO_NUM_THREADS, else OMP_NUM_THREADS).
BLAS_THREADS = ("OPENBLAS_NUM_THREADS", "1")
BLAS_THREAD_SETTINGS = ("OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS")
#: Whether this process is the vnav command's own (main() ran; the workers its pool forks
#: inherit it), where nothing asks pyproj for more than its geodesics: pyproj's geod module
#: is then loaded alone (vnav_cli/geodesic.py, _light_geod_class). Anywhere else (the Python
#: API in someone's notebook or study, a Dask worker) pyproj is imported whole: there, code of
#: someone else's might import a pyproj submodule directly (`from pyproj.transformer import
#: Transformer`), which the half-loaded package would not survive.
COMMAND_PROCESS = [False]


def main() -> None:
    if not any(os.environ.get(name) for name in BLAS_THREAD_SETTINGS):
        os.environ.setdefault(*BLAS_THREADS)  # (before anything imports numpy)
    COMMAND_PROCESS[0] = True
    try:
        # (light: the signal module and a few lines; SIGTERM is then handled from here on)
        from vnav_cli.cli.signals import (
            interruption,
            stop_status,
            stopped_by,
            terminate_as_interrupt,
        )
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        raise SystemExit(130) from None
    with terminate_as_interrupt():
        try:
            if not sys.warnoptions:  # (-W or PYTHONWARNINGS: a developer asked to see them)
                import warnings

                # A library's warning (xarray's of a time axis it cannot decode, numpy's of a
                # NaN) is not a message of vnav's: what it warns of, vnav checks, and says in
                # one line.
                warnings.simplefilter("ignore")
            from vnav_cli.cli.main import main as command_line
        except (KeyboardInterrupt, RuntimeError) as exc:  # (or signals.Terminated)
            if (stop := interruption(exc)) is None:
                raise
            sys.stderr.write(f"{stopped_by(stop)}\n")
            raise SystemExit(stop_status(stop)) from None
        command_line()
