"""The candidates of the least-cost search (planning/optimize.py): the grid it may choose from,
a candidate profile (initial cruise altitude, cruise Mach, step climbs) and what costing it gave,
and the rules that leave a candidate out.

A candidate the PDB cannot fly is left out, not an error, with its reason counted: a Mach above
MMO, or above VMO at the altitude; an altitude above the aircraft's maximum, or not on the
semicircular rule's levels for the initial track; a Mach the cruise would not fly there (below
the crossover of the climb IAS); less than 300 ft/min of climb at the top of climb or at the
end of a step climb (the engine's own warning: a band's rate from its distance in the climb
table over its TAS); a step the engine left out (it would not end before the top of descent);
a route too short to reach the altitude; a flight that leaves the plan's weather field (its
levels, area or times); a lookup outside the PDB's grid. docs/optimize.md describes it all
for users.
"""

from __future__ import annotations

import functools
import itertools
import math
import re
from dataclasses import dataclass, field
from typing import Any

from vnav_cli import atmosphere as atm
from vnav_cli.engine.assemble import MIN_USEFUL_ROC_FPM
from vnav_cli.engine.result import FlightFigures, FlightResult
from vnav_cli.errors import VnavError
from vnav_cli.plan import FlightPlan, StepClimb, replaced_plan
from vnav_cli.planning import limits
from vnav_cli.speeds import cruise_mach as cruise_speed

#: A climb slower than this (ft/min) at the top of climb or after a step is beyond the aircraft:
#: the residual rate of climb that sets the maximum altitude, as the engine warns of it.
MIN_CLIMB_FPM = MIN_USEFUL_ROC_FPM
BAND_FT = 1000.0
#: Distances closer than this (nm) are the same point.
EPS_NM = 1e-6

REASON_MMO = "Mach above the aircraft's MMO"
REASON_VMO = "Mach above VMO at this altitude"
REASON_MAX_ALTITUDE = "above the aircraft's maximum altitude"
REASON_LEVEL = "not a semicircular flight level for the initial track"
REASON_IAS = "below the crossover of the climb IAS and this Mach (the cruise would fly the IAS)"
REASON_TOC = f"less than {MIN_CLIMB_FPM:g} ft/min of climb at the top of climb"
REASON_STEP = f"less than {MIN_CLIMB_FPM:g} ft/min of climb at the end of a step climb"
REASON_DESCENT = "a step climb the engine left out (before the top of climb or in the descent)"
REASON_SHORT = "the route is too short to climb to this altitude"
REASON_PDB = "the PDB cannot fly it"
REASON_FIELD = "the flight leaves the plan's weather field (its levels, area or times)"


def mach_range(low: float, high: float, step: float) -> tuple[float, ...]:
    """Mach numbers from low to high (both included when on the step), rounded to 1e-4."""
    n = math.floor((high - low) / step + 1e-6)
    return tuple(round(low + k * step, 4) for k in range(n + 1))


@dataclass(frozen=True)
class SearchGrid:
    """What the optimizer may choose: initial altitudes (low_ft..high_ft, every 1,000 ft or on
    the semicircular levels), Mach numbers, the step size (None: no step climbs), how far apart
    steps are, and the step points' spacing."""

    low_ft: float = 29000.0
    high_ft: float = 41000.0
    machs: tuple[float, ...] = mach_range(0.72, 0.82, 0.01)
    step_ft: float | None = 2000.0
    min_step_nm: float = 200.0
    step_every_nm: float = 100.0
    flight_levels: str = "any"
    #: Stop stepping from a prefix once its step's cost rises (see _Trend); False: every point.
    prune: bool = True

    def problem(self) -> str | None:
        """What makes this grid one the search cannot take (None: nothing): `vnav optimize`'s
        options say it of themselves first; this is the rule for a grid made in Python
        (vnav_cli/planning/limits.py holds both's rules)."""
        numbers = (self.low_ft, self.high_ft, self.min_step_nm, self.step_every_nm)
        if not isinstance(self.machs, tuple) or not all(_real(v) for v in (*numbers, *self.machs)):
            return "low_ft, high_ft, min_step_nm, step_every_nm and machs (a tuple) are numbers"
        if not limits.finite(*numbers, *self.machs):
            return "every altitude, Mach number and distance must be a finite number"
        for alt in (self.low_ft, self.high_ft):
            if (problem := limits.altitude_problem(alt)) is not None:
                return problem
        if self.high_ft < self.low_ft:
            return "high_ft is below low_ft"
        if not self.machs:
            return "machs: give at least one Mach number"
        for mach in self.machs:
            if (problem := limits.mach_problem(mach)) is not None:
                return f"machs: {problem}"
        if any(b <= a for a, b in itertools.pairwise(self.machs)):
            return "machs: give each Mach number once, in increasing order"
        if self.step_ft not in limits.STEP_SIZES_FT or isinstance(self.step_ft, bool):
            return f"step_ft: {self.step_ft!r} is not one of None (no steps), 1000, 2000, 4000"
        (lo, hi), (lo_every, hi_every) = limits.MIN_STEP_LIMITS_NM, limits.STEP_EVERY_LIMITS_NM
        if not lo <= self.min_step_nm <= hi or not lo_every <= self.step_every_nm <= hi_every:
            return (
                f"min_step_nm must be {lo:g}..{hi:g} nm, step_every_nm {lo_every:g}..{hi_every:g}"
            )
        if self.flight_levels not in limits.FLIGHT_LEVELS:
            return f"flight_levels: {self.flight_levels!r} is not 'any' or 'semicircular'"
        if self.flight_levels == "semicircular" and self.step_ft == 1000.0:
            return limits.SEMICIRCULAR_STEP
        return limits.cells_problem(self.low_ft, self.high_ft, len(self.machs))


def _real(value: object) -> bool:
    """A Python number (not a yes/no value): what a SearchGrid holds."""
    return isinstance(value, int | float) and not isinstance(value, bool)


@dataclass(frozen=True, order=True)
class Profile:
    """A candidate vertical profile: initial cruise altitude, cruise Mach, step climbs
    ((at_nm, altitude_ft) in order)."""

    altitude_ft: float
    mach: float
    steps: tuple[tuple[float, float], ...] = ()
    # A profile is looked up some seven times between being asked for and noted: its hash (of
    # the steps' tuples) is kept rather than made each time.
    _hash: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_hash", hash((self.altitude_ft, self.mach, self.steps)))

    def __hash__(self) -> int:
        return self._hash

    @property
    def cell(self) -> tuple[float, float]:
        """(initial altitude, Mach): the ECON table's cell."""
        return (self.altitude_ft, self.mach)

    @property
    def final_altitude_ft(self) -> float:
        return self.steps[-1][1] if self.steps else self.altitude_ft

    def with_step(self, at_nm: float, altitude_ft: float) -> Profile:
        return Profile(self.altitude_ft, self.mach, (*self.steps, (at_nm, altitude_ft)))

    def plan(self, plan: FlightPlan, cost_index_kg_h: float | None = None) -> FlightPlan:
        """The plan flying this profile (everything else as given)."""
        ci = plan.cost_index_kg_h if cost_index_kg_h is None else cost_index_kg_h
        return replaced_plan(
            plan,
            cruise_altitude_ft=self.altitude_ft,
            cruise_mach=self.mach,
            step_climbs=tuple([_step_climb(at, alt) for at, alt in self.steps]),
            cost_index_kg_h=ci,
        )

    def label(self) -> str:
        """`FL350 M0.78, steps to FL370 at 600 nm, FL390 at 1200 nm`."""
        text = f"FL{self.altitude_ft / 100:.0f} M{self.mach:g}"
        if not self.steps:
            return f"{text}, no step climbs"
        steps = ", ".join(f"FL{alt / 100:.0f} at {at:g} nm" for at, alt in self.steps)
        return f"{text}, steps to {steps}"


@functools.lru_cache(maxsize=4096)
def _step_climb(at_nm: float, altitude_ft: float) -> StepClimb:
    """A profile's step climb as a plan holds it (the same few hundred, again and again)."""
    return StepClimb(at_nm, altitude_ft, 0)


@dataclass(frozen=True)
class Outcome:
    """What costing a profile gave: fuel, time, TOC and TOD; `reason` None when it can be flown
    within the constraints, else why it is left out (`detail`: the engine's message)."""

    profile: Profile
    fuel_kg: float = math.nan
    time_min: float = math.nan
    toc_nm: float = math.nan
    tod_nm: float = math.nan
    reason: str | None = None
    detail: str = ""

    def cost_kg(self, cost_index_kg_h: float) -> float:
        """fuel + CI x time (CI in kg/h)."""
        return self.fuel_kg + cost_index_kg_h * self.time_min / 60.0


def eastbound(track_deg: float) -> bool:
    """The semicircular rule's direction: a track of 000-179 degrees is eastbound."""
    return 0.0 <= track_deg % 360.0 < 180.0


def semicircular(altitude_ft: float, east: bool) -> bool:
    """Whether an altitude is a flight level of the semicircular rule (ICAO Annex 2, Appendix 3,
    RVSM): eastbound FL290, 310, ..., 410, then 450, 490, ...; westbound FL300, ..., 400, then
    430, 470, ...; below FL290 odd (eastbound) or even (westbound) thousands of feet."""
    fl = round(altitude_ft / 100.0)
    if abs(fl * 100.0 - altitude_ft) > 1e-6 or fl % 10:
        return False
    if fl <= 410:
        return (fl // 10) % 2 == (1 if east else 0)
    first = 450 if east else 430
    return fl >= first and (fl - first) % 40 == 0


def levels_ft(grid: SearchGrid, east: bool) -> tuple[float, ...]:
    """Every 1,000 ft from low_ft to high_ft (the semicircular rule's only, when asked)."""
    first = math.ceil(grid.low_ft / BAND_FT - 1e-9) * BAND_FT
    out = []
    alt = first
    while alt <= grid.high_ft + 1e-6:
        if grid.flight_levels == "any" or semicircular(alt, east):
            out.append(alt)
        alt += BAND_FT
    return tuple(out)


def cell_reason(plan: FlightPlan, pdb: Any, altitude_ft: float, mach: float) -> str | None:
    """Why a cruise at this altitude and Mach is left out before costing, else None."""
    info = pdb.aircraft
    return _cell_reason(
        float(info.mmo),
        float(info.max_altitude_ft),
        float(info.vmo_kt),
        plan.climb_ias_kt,
        plan.low_ias_kt,
        altitude_ft,
        mach,
    )


# The routes of a batch ask again and again about the same cells of the same aircraft and
# speeds: each answer, four conversions on numpy scalars, is worked out once.
@functools.lru_cache(maxsize=4096)
def _cell_reason(
    mmo: float,
    max_altitude_ft: float,
    vmo_kt: float,
    climb_ias_kt: float,
    low_ias_kt: float,
    altitude_ft: float,
    mach: float,
) -> str | None:
    if mach > mmo + 1e-9:
        return REASON_MMO
    if altitude_ft > max_altitude_ft + 1e-6:
        return REASON_MAX_ALTITUDE
    if float(atm.mach_to_ias_kt(mach, altitude_ft)) > vmo_kt + 1e-9:
        return REASON_VMO
    _, _, by_ias = cruise_speed(mach, climb_ias_kt, low_ias_kt, vmo_kt, altitude_ft)
    if bool(by_ias):
        return REASON_IAS
    return None


def judge(
    result: FlightResult | FlightFigures | VnavError, profile: Profile, plan: FlightPlan
) -> Outcome:
    """The outcome of a costed profile: its figures, and whether it keeps to the constraints.

    The engine is the judge of what was flown: it warns about every climb band slower than
    MIN_CLIMB_FPM (its rate from the climb table: the band's distance over its TAS gives its
    time; the last band before the top of climb or the end of a step is the slowest; one
    warning for each run of such bands in a phase) and about
    every step climb it left out, and a route too short for the altitude is cruised lower.
    """
    if isinstance(result, VnavError):
        message = str(result).removeprefix(f"{plan.source}: ")
        # (a field that stops below an altitude, or ends before a slow Mach lands, is the
        # field's limit, not the PDB's: found by a hostile-input review)
        why = REASON_FIELD if _LEAVES_FIELD in message else REASON_PDB
        return Outcome(profile, reason=why, detail=message)
    t = result.totals
    reason, detail = None, ""
    if result.cruise_altitude_ft < profile.altitude_ft - 1e-6:
        reason = REASON_SHORT
    else:
        for warning in result.warnings:
            # (a substring first: most warnings, the MLW's say, are neither)
            slow = _SLOW_CLIMB.match(warning) if ": the climb through " in warning else None
            if slow is not None:
                reason = REASON_STEP if slow["phase"] == "step_climb" else REASON_TOC
            elif " skipped: " in warning and _SKIPPED_STEP.match(warning):
                reason = REASON_DESCENT
            if reason is not None:
                detail = warning
                break
    return Outcome(profile, t.fuel_kg, t.time_min, t.toc_nm, t.tod_nm, reason, detail)


#: What the engine's error says of a flight through a weather field that leaves it
#: (vnav_cli/weather/field.py, along.py).
_LEAVES_FIELD = ": the flight leaves the field's "
#: The engine's warnings (vnav_cli/engine/assemble.py, enroute.py) that leave a candidate out.
_SLOW_CLIMB = re.compile(
    r"(?P<phase>[a-z_0-9]+): the climb through .* is only -?\d+( to -?\d+)? ft/min"
)
_SKIPPED_STEP = re.compile(r"step climb at .* nm skipped: ")


def step_points_nm(grid: SearchGrid, length_nm: float) -> list[float]:
    """The points where a step climb may begin: every step_every_nm along the route."""
    out, k = [], 1
    while k * grid.step_every_nm < length_nm - EPS_NM:
        out.append(round(k * grid.step_every_nm, 6))
        k += 1
    return out


def may_step(outcome: Outcome, at_nm: float, altitude_ft: float, levels: set[float]) -> bool:
    """Whether a flown profile may take one more step climb, to altitude_ft at at_nm: a level
    of the search, a point after the top of climb and before the top of descent."""
    return (
        altitude_ft in levels
        and at_nm > outcome.toc_nm + EPS_NM
        and at_nm < outcome.tod_nm - EPS_NM
    )


def given_profile(plan: FlightPlan) -> Profile:
    """The profile a plan flies as given."""
    steps = tuple((s.at_nm, s.altitude_ft) for s in plan.step_climbs)
    return Profile(plan.cruise_altitude_ft, plan.cruise_mach, steps)
