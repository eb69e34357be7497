"""The `vnav` command's entry point: the command line, with a Ctrl-C while it is still being
imported (the first tenth of a second or so) read as the interruption it is, exit status 130
and one line, not a Python traceback; once imported, vnav_cli.cli.main handles it. No Python
warning is printed unless asked for (python -W, PYTHONWARNINGS)."""

from __future__ import annotations

import sys


def main() -> None:
    if not sys.warnoptions:  # (-W or PYTHONWARNINGS: a developer asked to see them)
        import warnings

        # A library's warning (xarray's of a time axis it cannot decode, numpy's of a NaN) is
        # not a message of vnav's: what it warns of, vnav checks, and says in one line.
        warnings.simplefilter("ignore")
    try:
        from vnav_cli.cli.main import main as command_line
    except KeyboardInterrupt:
        sys.stderr.write("interrupted\n")
        raise SystemExit(130) from None
    command_line()
