"""Flight plans named on the command line: a file, or `-` for standard input."""

from __future__ import annotations

import sys
from collections.abc import Iterable
from pathlib import Path

from vnav_cli.errors import FlightPlanError

STDIN = "<stdin>"


def stdin_once(_ctx: object, _param: object, plans: tuple[str, ...]) -> tuple[str, ...]:
    """A plans argument's callback: `-`, standard input, can be read once (found by a
    hostile-input review: `vnav cost - -` costed it, then called the second `-` an empty
    plan)."""
    problem = stdin_twice(plans)
    if problem is not None:
        import click

        raise click.BadParameter(problem)
    return plans


def stdin_twice(names: Iterable[object]) -> str | None:
    """What is wrong when standard input (`-`, or a name of its descriptor) is among the
    inputs twice, else None."""
    read = [str(n) for n in names if str(n) == "-" or _names_stdin(str(n))]
    if len(read) < 2:
        return None
    shown = "'-'" if read.count("-") > 1 else f"{' and '.join(dict.fromkeys(read))}"
    return f"{shown} (standard input) is given twice; it can be read once"


def _names_stdin(plan: str) -> bool:
    """Whether a plan's name is standard input's descriptor (/dev/stdin, /dev/fd/0, ...): a
    review found `vnav cost - /dev/stdin` reading it twice."""
    from vnav_cli.outputs import descriptor_of

    try:
        return descriptor_of(plan) == 0
    except (OSError, ValueError):
        return False


def plan_text(spec: str) -> tuple[str, str]:
    """The text of the plan `spec` (a file, or - for stdin) and the name messages give it."""
    # Imported here: the command modules import this one, and `vnav --help` should stay light.
    from vnav_cli.plan import MAX_PLAN_BYTES, decode_plan, read_plan_text

    if spec == "-":
        if sys.stdin is None:  # `vnav cost - <&-`
            raise FlightPlanError(f"{STDIN}: standard input is closed; give a plan file")
        try:
            data = sys.stdin.buffer.read(MAX_PLAN_BYTES + 1)
        except (OSError, ValueError) as exc:
            reason = getattr(exc, "strerror", None) or exc
            raise FlightPlanError(f"{STDIN}: cannot read the flight plan: {reason}") from None
        return decode_plan(data, STDIN), STDIN
    return read_plan_text(Path(spec), spec), spec
