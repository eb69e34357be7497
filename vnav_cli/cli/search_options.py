"""The options of an optimisation, shared by `vnav optimize` and `vnav batch --optimize`: the
cost index and the grid searched (altitudes, Mach numbers, step climbs, flight-level rule)."""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import click

from vnav_cli.cli.numbers import DecimalRange, plain_number, too_small
from vnav_cli.planning.limits import MIN_STEP_LIMITS_NM, STEP_EVERY_LIMITS_NM

# One end of --altitudes: FL and a flight level, or a number: a flight level below 1,000, else
# feet. Each end is read on its own, so FL290-41000 is FL290-FL410, as 29000-FL410 is.
# (re.ASCII: the digits 0-9, not ٣ or ４, which float() would read)
_ALTITUDE = r"(FL)?\s*(\d+)"
_ALTITUDES = re.compile(rf"^\s*{_ALTITUDE}\s*(?:-\s*{_ALTITUDE}\s*)?$", re.IGNORECASE | re.ASCII)
_ALTITUDE_FORMS = (
    "LOW-HIGH, each end a flight level (FL350, or 350) or feet (35000), e.g. FL290-FL410, "
    "29000-41000 or FL290-41000 (one altitude: FL350)"
)
# One end of --mach: a Mach number, with or without the M pilots write it with (M0.78, M.78).
_MACH = r"(?:M\s*)?(\d*\.\d+)"
_MACHS = re.compile(rf"^\s*{_MACH}\s*(?:-\s*{_MACH}\s*)?$", re.IGNORECASE | re.ASCII)
_MACH_FORMS = (
    "LOW-HIGH Mach numbers, each with or without M (M0.72, 0.72 or .72), e.g. 0.72-0.82 or "
    "M0.72-M0.82 (one Mach number: M0.78)"
)
#: The decimals a searched Mach number may have (the grid holds them rounded to 1e-4).
MACH_DECIMALS = 4
# An end without a decimal point (M78, 78): not read as M0.78, nor as Mach 78.
_WHOLE_MACH = re.compile(r"(?:M\s*)?\d+", re.IGNORECASE | re.ASCII)


def _cost_indexes(
    _ctx: click.Context, _param: click.Parameter, value: str | None
) -> list[float] | None:
    if value is None:
        return None
    from vnav_cli.planning.limits import cost_index_problem

    out: list[float] = []
    for part in value.split(","):
        ci = plain_number(part)
        if ci is None:
            what = too_small(part) or f"{part.strip()!r} is not a number in plain decimal (finite)"
            raise click.BadParameter(f"{what}; give cost indexes in kg/h, e.g. 0,30,60")
        if (problem := cost_index_problem(ci, out)) is not None:
            raise click.BadParameter(problem)
        out.append(ci)
    return out


def _negative(value: str) -> bool:
    """Whether a LOW-HIGH range that did not parse has a negative end (`-FL290`, `0.7--0.8`)."""
    return re.match(r"^\s*-|.*-\s*-", value) is not None and value.strip() != "-"


def _feet(value: str, fl: str | None, digits: str) -> float:
    """The altitude (ft) of one end of --altitudes."""
    number = float(digits)
    if fl:
        if len(digits) > 3:  # (FL0410 too: a flight level is written with 3 digits)
            raise click.BadParameter(
                f"{value!r}: FL{digits} is not a flight level (FL and at most 3 digits, in "
                f"hundreds of feet: FL410 is 41,000 ft); expected {_ALTITUDE_FORMS}"
            )
        return number * 100.0
    return number * 100.0 if number < 1000.0 else number


def _altitudes(_ctx: click.Context, _param: click.Parameter, value: str) -> tuple[float, float]:
    m = _ALTITUDES.match(value)
    if m is None:
        hint = "an altitude is not negative; " if _negative(value) else ""
        raise click.BadParameter(f"{value!r}: {hint}expected {_ALTITUDE_FORMS}")
    low = _feet(value, m[1], m[2])
    high = _feet(value, m[3], m[4]) if m[4] else low
    from vnav_cli.planning.limits import altitude_problem

    for alt in (low, high):
        if (problem := altitude_problem(alt)) is not None:
            raise click.BadParameter(f"{value!r}: {problem}")
    if high < low:
        raise click.BadParameter(
            f"{value!r}: the highest altitude is below the lowest ({high:,.0f} ft < "
            f"{low:,.0f} ft); give LOW-HIGH"
        )
    return low, high


def _mach_bounds(_ctx: click.Context, _param: click.Parameter, value: str) -> tuple[float, float]:
    m = _MACHS.match(value)
    if m is None:
        hint = ""
        if _negative(value):
            hint = "a Mach number is not negative; "
        elif whole := [e.strip() for e in value.split("-") if _WHOLE_MACH.fullmatch(e.strip())]:
            hint = f"{whole[0]} has no decimal point (Mach 0.78 is M0.78, 0.78 or .78); "
        raise click.BadParameter(f"{value!r}: {hint}expected {_MACH_FORMS}")
    for end in (m[1], m[2]):
        if end and len(end.partition(".")[2].rstrip("0")) > MACH_DECIMALS:
            # (the grid's Mach numbers are rounded to 1e-4: M0.8200001 was searched as M0.82)
            raise click.BadParameter(
                f"{value!r}: {end} has more than {MACH_DECIMALS} decimals; give Mach numbers to "
                f"{MACH_DECIMALS} decimals at most (e.g. 0.7825)"
            )
    low = float(m[1])
    high = float(m[2]) if m[2] else low
    from vnav_cli.planning.limits import mach_problem

    for mach in (low, high):
        if (problem := mach_problem(mach)) is not None:
            raise click.BadParameter(f"{value!r}: {problem}")
    if high < low:
        raise click.BadParameter(
            f"{value!r}: the highest Mach is below the lowest (M{high:g} < M{low:g}); give LOW-HIGH"
        )
    return low, high


def _mach_step(step: float) -> float:
    if round(step, MACH_DECIMALS) != step:
        raise click.BadParameter(
            f"{step!r} has more than {MACH_DECIMALS} decimals; give it to {MACH_DECIMALS} "
            "decimals at most, e.g. 0.005 (the Mach numbers searched are)"
        )
    return step


def cost_index_option(many: bool) -> Callable[..., Any]:
    """--ci: comma-separated cost indexes (kg/h) when `many`, else one."""
    return click.option(
        "--ci",
        "cost_indexes",
        metavar="KG_H[,KG_H...]" if many else "KG_H",
        callback=_cost_indexes if many else _one_cost_index,
        help=(
            "Cost indexes in kg/h (cost = fuel + CI x time), comma-separated"
            if many
            else "The cost index in kg/h (cost = fuel + CI x time)"
        )
        + "; default: the plan's cost_index. An Airbus FMS CI is in kg/min: multiply it by 60 "
        "(CI 30 = 1800 kg/h).",
    )


def _one_cost_index(
    ctx: click.Context, param: click.Parameter, value: str | None
) -> list[float] | None:
    out = _cost_indexes(ctx, param, value)
    if out is not None and len(out) != 1:
        raise click.BadParameter("give one cost index (kg/h)")
    return out


def search_options(command: Callable[..., Any]) -> Callable[..., Any]:
    """--altitudes, --mach, --mach-step, --steps, --min-step-nm, --step-every-nm,
    --flight-levels, --every-step-point."""
    for decorator in reversed(_SEARCH_OPTIONS):
        command = decorator(command)
    return command


_SEARCH_OPTIONS = (
    click.option(
        "--altitudes",
        metavar="LOW-HIGH",
        default="FL290-FL410",
        show_default=True,
        callback=_altitudes,
        help="Initial cruise altitudes searched (and the highest a step may reach), LOW-HIGH, "
        "each end in flight levels (FL350, or 350) or feet (35000): FL290-41000 is "
        "FL290-FL410. At least one must be at or below the aircraft's maximum altitude.",
    ),
    click.option(
        "--mach",
        "mach_bounds",
        metavar="LOW-HIGH",
        default="0.72-0.82",
        show_default=True,
        callback=_mach_bounds,
        help="Cruise Mach numbers searched, LOW-HIGH (or one Mach number), each with or without "
        "M: 0.72-0.82, M0.72-M0.82 or .72-.82; never above MMO, nor VMO at the altitude: at "
        "least one must be at or below MMO.",
    ),
    click.option(
        "--mach-step",
        type=DecimalRange(0.001, 0.1),
        default=0.01,
        show_default=True,
        callback=lambda _ctx, _param, value: _mach_step(value),
        help="Step of the Mach numbers searched (to 4 decimals at most).",
    ),
    click.option(
        "--steps",
        type=click.Choice(["none", "1000", "2000", "4000"]),
        default="2000",
        show_default=True,
        help="Step climb size (ft), or none: no step climbs. Steps only climb, a whole step at a "
        "time, never within the descent, each leaving at least 300 ft/min of climb.",
    ),
    click.option(
        "--min-step-nm",
        type=DecimalRange(*MIN_STEP_LIMITS_NM),
        default=200.0,
        show_default=True,
        help="Least distance between two step climbs (nm).",
    ),
    click.option(
        "--step-every-nm",
        type=DecimalRange(*STEP_EVERY_LIMITS_NM),
        default=100.0,
        show_default=True,
        help="Spacing of the points along the route where a step climb may begin (nm).",
    ),
    click.option(
        "--flight-levels",
        type=click.Choice(["any", "semicircular"]),
        default="any",
        show_default=True,
        help="any: every 1,000 ft; semicircular: odd flight levels eastbound (initial track "
        "000-179), even westbound (RVSM: FL290, 310 ... 410 east, FL300 ... 400 west).",
    ),
    click.option(
        "--every-step-point",
        is_flag=True,
        help="Try a step climb at every step point from every profile (2 to 7 times the "
        "flights): by default a profile stops stepping once its step's cost rises (clearly, or "
        "twice in a row where the wind or temperature changes along the route), which can miss "
        "the optimum where the wind's gain between levels changes sign along the route "
        "(docs/optimize.md).",
    ),
)


def given(ctx: click.Context | None, name: str) -> bool:
    """Whether the user gave the option of parameter `name`: on the command line or in its
    VNAV_ variable (not its default); a flag its variable sets to false is not given (there is
    no --no-FLAG to say so on the command line)."""
    if ctx is None:
        return False
    source = ctx.get_parameter_source(name)
    if source == click.core.ParameterSource.ENVIRONMENT:
        param = _param(ctx, name)
        return not (isinstance(param, click.Option) and param.is_flag and not ctx.params.get(name))
    return source == click.core.ParameterSource.COMMANDLINE


def option_named(ctx: click.Context | None, name: str, shown: str = "") -> str:
    """The option of parameter `name` as a message names it, with `shown` (its value as
    given) after it, and the VNAV_ variable it came from: `--mach 0.765-0.78 (from
    VNAV_OPTIMIZE_MACH)`; a user who never typed the option is told where it came from."""
    param = _param(ctx, name)
    option = max(param.opts, key=len) if param is not None and param.opts else f"--{name}"
    text = f"{option} {shown}" if shown else option
    return text + came_from(ctx, name)


def came_from(ctx: click.Context | None, name: str) -> str:
    """` (from VNAV_...)` when the value of parameter `name` came from its variable, else ""."""
    param = _param(ctx, name)
    if ctx is None or not isinstance(param, click.Option) or not param.envvar:
        return ""
    if ctx.get_parameter_source(name) != click.core.ParameterSource.ENVIRONMENT:
        return ""
    return f" (from {param.envvar})"


def _param(ctx: click.Context | None, name: str) -> click.Parameter | None:
    return next((p for p in ctx.command.params if p.name == name), None) if ctx else None


def with_sources(ctx: click.Context | None, message: str) -> str:
    """A message of the core that names --altitudes or --mach with its value (planning/
    results.py: `--altitudes FL450-FL500: every altitude is above ...`), each naming the VNAV_
    variable it came from, if it did."""
    for name, option in (("altitudes", "--altitudes"), ("mach_bounds", "--mach")):
        named = option_named(ctx, name)
        if named != option:  # (from its variable)
            tail = named[len(option) :]
            found = re.search(rf"{option} [^\s:;,]+", message)
            if found is not None:
                message = message[: found.end()] + tail + message[found.end() :]
    return message


#: The options of the step climbs: none of them means anything with --steps none.
_STEP_OPTIONS = ("min_step_nm", "step_every_nm", "every_step_point")


def search_grid(
    altitudes: tuple[float, float],
    mach_bounds: tuple[float, float],
    mach_step: float,
    steps: str,
    min_step_nm: float,
    step_every_nm: float,
    flight_levels: str,
    every_step_point: bool = False,
) -> Any:
    """The SearchGrid of the search options; UsageError for a combination that cannot be (each
    option named with the VNAV_ variable it came from, if it did)."""
    from vnav_cli.planning.candidates import SearchGrid, mach_range
    from vnav_cli.planning.limits import SEMICIRCULAR_STEP, cells_problem

    ctx = click.get_current_context(silent=True)
    step_ft = None if steps == "none" else float(steps)
    if step_ft is None:
        for name in _STEP_OPTIONS:
            # (a step option kept in its variable, a standing default, gives way to --steps
            # none typed on the command line; given with it, or both from variables, it is
            # refused)
            typed_none = ctx is not None and (
                ctx.get_parameter_source("steps") == click.core.ParameterSource.COMMANDLINE
            )
            from_variable = came_from(ctx, name) != ""
            if given(ctx, name) and not (from_variable and typed_none):
                raise click.UsageError(
                    f"{option_named(ctx, name)} is an option of the step climbs, which "
                    f"{option_named(ctx, 'steps', 'none')} leaves out: give one or the other"
                )
    if flight_levels == "semicircular" and step_ft == 1000.0:
        raise click.UsageError(
            f"{option_named(ctx, 'steps', '1000')}: {SEMICIRCULAR_STEP}: use --steps 2000 or "
            "4000, or --flight-levels any"
        )
    machs = mach_range(*mach_bounds, mach_step)
    low, high = mach_bounds
    if abs(machs[-1] - high) > 1e-6:  # the grid would stop short of the Mach asked for
        raise click.UsageError(
            f"{option_named(ctx, 'mach_bounds', f'{low:g}-{high:g}')}: {high:g} is not {low:g} "
            f"+ a whole number of --mach-step {mach_step:g} (the last would be "
            f"{machs[-1]:g}); give --mach {low:g}-{machs[-1]:g} or another --mach-step"
        )
    if (problem := cells_problem(*altitudes, len(machs))) is not None:
        raise click.UsageError(f"{problem}: narrow --altitudes or --mach, or raise --mach-step")
    grid = SearchGrid(
        low_ft=altitudes[0],
        high_ft=altitudes[1],
        machs=machs,
        step_ft=step_ft,
        min_step_nm=min_step_nm,
        step_every_nm=step_every_nm,
        flight_levels=flight_levels,
        prune=not every_step_point,
    )
    problem = grid.problem()  # (the options above say it first, of themselves)
    if problem is not None:
        raise click.UsageError(f"the search grid: {problem}")
    return grid
