"""Numbers given on the command line, read by the rule of every file vnav reads: plain decimal
and finite (`nan`, `inf`, `1_000` or `0x10` are refused, not read as a number Python's float()
makes of them), so that `--rtol nan` cannot pass every figure nor `--min-step-nm nan` crash."""

from __future__ import annotations

import math
import re
from typing import Any

import click


def plain_number(text: str) -> float | None:
    """The finite number that text writes in plain decimal, else None."""
    # imported here: PyYAML is loaded when an option is read, not by `vnav --help`
    from vnav_cli.safe_yaml import decimal

    number = decimal(text.strip())
    # + 0.0 turns -0.0 into 0.0, as a plan's numbers are: `--ci -0` is cost index 0
    return number + 0.0 if number is not None and math.isfinite(number) else None


def too_small(text: str) -> str | None:
    """What is wrong with a number too small for a float (1e-400, which would read as 0), the
    one plain decimal number plain_number refuses, else None."""
    from vnav_cli.safe_yaml import too_small_problem

    return too_small_problem(text.strip())


class DecimalRange(click.FloatRange):
    """click.FloatRange that takes only finite numbers in plain decimal."""

    name = "decimal range"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if isinstance(value, str) and plain_number(value) is None:
            what = (
                too_small(value) or f"{value!r} is not a number in plain decimal (finite, e.g. 0.5)"
            )
            self.fail(f"{what}; allowed: {self._describe_range()}", param, ctx)
        return super().convert(value, param, ctx) + 0.0  # -0.0 is 0.0


#: The most processes --jobs starts: more than any machine has cores, fewer than would stop it.
MAX_JOBS = 256


class WholeRange(click.IntRange):
    """click.IntRange that takes only whole numbers written in the digits 0-9 (`1_0` or a digit
    of another script is refused, not read as the 10 or 2 Python's int() makes of it)."""

    name = "integer range"

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if isinstance(value, str) and not re.fullmatch(r"[-+]?[0-9]+", value.strip()):
            self.fail(
                f"{value!r} is not a whole number in plain decimal (e.g. 4); allowed: "
                f"{self._describe_range()}",
                param,
                ctx,
            )
        return super().convert(value, param, ctx)
