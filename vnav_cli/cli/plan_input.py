"""Flight plans named on the command line: a file, or `-` for standard input."""

from __future__ import annotations

import sys
from pathlib import Path

from vnav_cli.errors import FlightPlanError

STDIN = "<stdin>"


def plan_text(spec: str) -> tuple[str, str]:
    """The text of the plan `spec` (a file, or - for stdin) and the name messages give it."""
    # Imported here: the command modules import this one, and `vnav --help` should stay light.
    from vnav_cli.plan import MAX_PLAN_BYTES, decode_plan

    if spec == "-":
        if sys.stdin is None:  # `vnav cost - <&-`
            raise FlightPlanError(f"{STDIN}: standard input is closed; give a plan file")
        try:
            data = sys.stdin.buffer.read(MAX_PLAN_BYTES + 1)
        except (OSError, ValueError) as exc:
            reason = getattr(exc, "strerror", None) or exc
            raise FlightPlanError(f"{STDIN}: cannot read the flight plan: {reason}") from None
        return decode_plan(data, STDIN), STDIN
    if spec == "":  # Path("") is the current folder
        raise FlightPlanError("'': an empty file name; give a flight plan file, or - for stdin")
    path = Path(spec)
    if path.is_dir():
        raise FlightPlanError(f"{spec}: a folder, not a flight plan file")
    try:
        # Read no further than the bound: the path may be a pipe or a device.
        with path.open("rb") as stream:
            data = stream.read(MAX_PLAN_BYTES + 1)
    except FileNotFoundError:
        raise FlightPlanError(f"{spec}: no such flight plan file") from None
    except (OSError, ValueError) as exc:
        reason = getattr(exc, "strerror", None) or exc
        raise FlightPlanError(f"{spec}: cannot read the flight plan: {reason}") from None
    return decode_plan(data, spec), spec
