"""The vertical profile of least cost: initial cruise altitude, cruise Mach and step climbs.

cost = fuel + CI x time (method.md section 1; CI in kg/h). For one plan (its aircraft, route,
weight, climb and descent speeds, ISA deviation and wind stay as given) every initial cruise
altitude and Mach of a SearchGrid is a *cell*; the step climbs of each cell are chosen by dynamic
programming over the step points of the cruise (method.md section 7):

- Stage 0 costs every cell without step climbs, all cells as one batch (`cost_many`).
- The step points lie every `step_every_nm` along the route. Walking them in order, a state is
  (cell, altitude reached, last step point); a state whose last step lies at least
  `min_step_nm` behind the point is *ready*, and ready states of one cell and altitude are
  merged, keeping the profile that costs least when flown on without further steps (the
  weight along it, and what that weight costs later, is in that whole-flight cost). At each
  point every ready state is extended by one step climb of `step_ft`, and every such candidate
  of the stage, of all cells, is costed together as one batch. A state stops stepping once
  its step's cost has risen clearly, or two points in a row (_Trend); so that it stops as soon
  as it can, each point is a stage of its own (without that pruning, the points closer
  together than `min_step_nm`, which do not depend on each other, make one stage).
- The best profile of a cell is the cheapest one costed for it (the ECON table); the optimum
  is the cheapest cell, or the plan's own profile when that is cheaper. A grid whose every
  cell is left out before costing (beyond the aircraft's limits) has no optimum.
- Searches (one per cost index, one per route of a batch) run in lockstep (`run_searches`):
  each round, what all of them ask is costed together, one batch per PDB.

A candidate the PDB cannot fly is left out, not an error, with its reason counted: a Mach above
MMO, or above VMO at the altitude; an altitude above the aircraft's maximum, or not on the
semicircular rule's levels for the initial track; a Mach the cruise would not fly there (below
the crossover of the climb IAS); less than 300 ft/min of climb at the top of climb or at the
end of a step climb (the engine's own warning: a band's rate from its distance in the climb
table over its TAS); a step the engine left out (it would not end before the top of descent);
a route too short to reach the altitude; a lookup outside the PDB's grid. docs/optimize.md
describes it all for users. Nothing here reads files or prints; `progress` is told how far it
is.
"""

from __future__ import annotations

import functools
import itertools
import math
import re
from collections import Counter
from collections.abc import Callable, Generator, Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from vnav_cli import atmosphere as atm
from vnav_cli.engine.api import cost_many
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
_EPS_NM = 1e-6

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
        return Outcome(profile, reason=REASON_PDB, detail=message)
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


#: The engine's warnings (vnav_cli/engine/assemble.py, enroute.py) that leave a candidate out.
_SLOW_CLIMB = re.compile(
    r"(?P<phase>[a-z_0-9]+): the climb through .* is only -?\d+( to -?\d+)? ft/min"
)
_SKIPPED_STEP = re.compile(r"step climb at .* nm skipped: ")


def step_points_nm(grid: SearchGrid, length_nm: float) -> list[float]:
    """The points where a step climb may begin: every step_every_nm along the route."""
    out, k = [], 1
    while k * grid.step_every_nm < length_nm - _EPS_NM:
        out.append(round(k * grid.step_every_nm, 6))
        k += 1
    return out


def may_step(outcome: Outcome, at_nm: float, altitude_ft: float, levels: set[float]) -> bool:
    """Whether a flown profile may take one more step climb, to altitude_ft at at_nm: a level
    of the search, a point after the top of climb and before the top of descent."""
    return (
        altitude_ft in levels
        and at_nm > outcome.toc_nm + _EPS_NM
        and at_nm < outcome.tod_nm - _EPS_NM
    )


class Coster:
    """The profiles of one plan costed so far, each once (fuel and time do not depend on the
    cost index, so one search's flights serve the next), and how many flights and batches."""

    def __init__(self, plan: FlightPlan, pdb: Any, route: Any) -> None:
        self.plan, self.pdb, self.route = plan, pdb, route
        self.cache: dict[Profile, Outcome] = {}
        self.n_flights = 0
        self.n_batches = 0


@dataclass(frozen=True)
class _Ask:
    """What a search needs next: the outcomes of profiles of its plan, and flights costed as
    given (`plans`, each at its own cost index)."""

    coster: Coster
    profiles: Sequence[Profile] = ()
    plans: Sequence[FlightPlan] = ()


#: The reply to an ask: the outcomes of its profiles, and the results of its plans, in order.
_Reply = tuple[list[Outcome], list[FlightResult | VnavError]]


def _answer(asks: Sequence[_Ask]) -> list[_Reply]:
    """The replies to every search's ask, all the flights of one PDB costed in one batch: the
    candidates for their figures alone (FlightFigures), the plans asked as given in full."""
    # Per PDB: the candidates' plans (costed for their figures alone) with (coster, profile)
    # of each, and the plans asked as given (costed in full) with (ask, index) of each.
    groups: dict[int, tuple[Any, list[FlightPlan], list[Any], list[Any], list[Any]]] = {}
    queued: set[tuple[int, Profile]] = set()
    flights: list[list[Any]] = [[None] * len(a.plans) for a in asks]
    for i, ask in enumerate(asks):
        c = ask.coster
        group = groups.setdefault(id(c.pdb), (c.pdb, [], [], [], []))
        for profile in ask.profiles:
            if profile not in c.cache and (id(c), profile) not in queued:
                queued.add((id(c), profile))
                group[1].append(profile.plan(c.plan))
                group[2].append((c, profile))
        group[3].extend(ask.plans)
        group[4].extend((i, k) for k in range(len(ask.plans)))
    for pdb, plans, whose, given, where in groups.values():
        if not plans and not given:
            continue
        routes = [c.route for c, _ in whose] + [asks[i].coster.route for i, _ in where]
        lean = [True] * len(plans) + [False] * len(given)
        costed = cost_many(pdb, [*plans, *given], routes, figures_only=lean)
        counted: set[int] = set()
        for (c, profile), result in zip(whose, costed[: len(plans)], strict=True):
            c.cache[profile] = judge(result, profile, c.plan)
            c.n_flights += 1
            if id(c) not in counted:
                counted.add(id(c))
                c.n_batches += 1
        for (i, k), flight in zip(where, costed[len(plans) :], strict=True):
            flights[i][k] = flight
    return [([a.coster.cache[p] for p in a.profiles], flights[i]) for i, a in enumerate(asks)]


_Search = Generator[_Ask, _Reply, "Optimum"]


def run_searches(searches: Sequence[_Search]) -> list[Optimum]:
    """Run searches in lockstep: each round, what all of them ask is costed together (a batch
    costs far less a flight than the same flights one search at a time)."""
    out: list[Optimum | None] = [None] * len(searches)
    asks: dict[int, _Ask] = {}
    for i, search in enumerate(searches):
        asks[i] = next(search)
    while asks:
        order = list(asks)
        replies = _answer([asks[i] for i in order])
        asks = {}
        for i, reply in zip(order, replies, strict=True):
            try:
                asks[i] = searches[i].send(reply)
            except StopIteration as stop:
                out[i] = stop.value
    return [o for o in out if o is not None]


@dataclass(frozen=True)
class Optimum:
    """The search's answer for one cost index."""

    cost_index_kg_h: float
    best: Outcome | None  # None: no candidate can be flown, or no cell of the grid
    best_result: FlightResult | None  # the best profile costed as `vnav cost` costs it
    given: FlightResult | VnavError  # the plan as given, at this cost index
    econ: dict[tuple[float, float], Outcome | None]  # best per (initial altitude, Mach)
    left_out: dict[str, int]  # reason -> how many candidates
    examples: dict[str, str]  # reason -> one engine message, where there is one
    n_candidates: int  # candidate profiles considered (costed or left out before)
    given_reason: str | None = None  # why the plan as given is itself left out, if it is

    @property
    def saving_kg(self) -> float | None:
        """The plan as given's cost less the optimum's."""
        if self.best_result is None or isinstance(self.given, VnavError):
            return None
        return self.given.totals.cost_kg - self.best_result.totals.cost_kg


@dataclass(frozen=True)
class Optimization:
    """The optimum of one plan at each cost index asked for, with what the search covered."""

    plan: FlightPlan
    grid: SearchGrid
    length_nm: float
    track_deg: float
    levels_ft: tuple[float, ...]
    optima: tuple[Optimum, ...]
    n_flights: int  # flights costed (each profile once across cost indexes)
    n_batches: int
    outcomes: tuple[Outcome, ...] = ()  # every profile costed, in the order costed

    def unflyable(self, pdb: Any = None) -> str | None:
        """`no candidate profile can be flown at CI ... kg/h (why)` for the first cost index
        at which none can (None: each has its optimum); with the plan's PDB, each reason that
        is one of the aircraft's limits gives the limit, and the PDB's failures give one
        engine message (`122 the PDB cannot fly it: the weight falls to ...`)."""
        op = self.unflown()
        if op is None:
            return None
        reasons = "; ".join(_reason_text(why, n, op, pdb) for why, n in op.left_out.items())
        return f"no candidate profile can be flown at CI {op.cost_index_kg_h:g} kg/h ({reasons})"

    def unflown(self) -> Optimum | None:
        """The first cost index's optimum that has none (None: each has its optimum)."""
        for op in self.optima:
            if op.best is None or op.best_result is None:
                return op
        return None


def _reason_text(why: str, n: int, op: Optimum, pdb: Any) -> str:
    """`11 Mach above VMO at this altitude (VMO 320 kt)`, `122 the PDB cannot fly it: ...`."""
    if (limit := _limit(why, pdb)) is not None:
        return f"{n} {why} ({limit})"
    if why == REASON_PDB and op.examples.get(why):
        return f"{n} {why}: {op.examples[why]}"
    return f"{n} {why}"


def option_text(what: str, grid: SearchGrid) -> str:
    """The --altitudes or --mach option (`what`: "altitudes" or "machs") a grid was made of, as
    a message names it: `--altitudes FL290-FL410`, `--mach 0.78`."""
    if what == "altitudes":
        low, high = (f"FL{ft / 100.0:03.0f}" for ft in (grid.low_ft, grid.high_ft))
        return f"--altitudes {low}" + ("" if high == low else f"-{high}")
    low, high = (f"{m:g}" for m in (grid.machs[0], grid.machs[-1]))
    return f"--mach {low}" + ("" if high == low else f"-{high}")


def field_problem(plan: FlightPlan, route: Any) -> VnavError | None:
    """What keeps a plan through a weather field from being flown at all, whatever the
    profile (its file, the field's area or levels, the departure outside its times), as the
    plan's own error; None: nothing (or no field). Said before the search, so that it is not
    every candidate's `the PDB cannot fly it`."""
    if getattr(plan, "weather", None) is None:
        return None
    from vnav_cli.weather.along import uncovered_errors

    return uncovered_errors([plan], [route]).get(0)


def beyond_message(grid: SearchGrid, pdb: Any, track_deg: float) -> str | None:
    """The error when the aircraft cannot fly any candidate of the grid (beyond_aircraft),
    naming the options: `--altitudes FL450-FL500: every altitude is above ...: no candidate
    profile can be flown` (None: some candidate is left to cost)."""
    problems = beyond_aircraft(grid, pdb, track_deg)
    if not problems:
        return None
    said = "; ".join(f"{option_text(what, grid)}: {why}" for what, why in problems)
    return f"{said}: no candidate profile can be flown"


def unflyable_message(run: Optimization, pdb: Any = None) -> str | None:
    """The error when no candidate the search costed can be flown (Optimization.unflyable),
    naming the options it searched and what to do (None: each cost index has its optimum)."""
    unflyable = run.unflyable(pdb)
    if unflyable is None:
        return None
    options = f"{option_text('altitudes', run.grid)} {option_text('machs', run.grid)}"
    return f"{options}: {unflyable}; {unflyable_advice(run)}"


#: The reasons a candidate is left out before it is costed: the grid's own limits.
_BEFORE_COSTING = frozenset({REASON_MMO, REASON_VMO, REASON_MAX_ALTITUDE, REASON_LEVEL, REASON_IAS})


def unflyable_advice(run: Optimization, widen: str = "widen --altitudes or --mach") -> str:
    """What to do when no candidate can be flown: widen the grid, unless the plan as given
    cannot be flown either and every candidate costed (more than the plan's own profile) was
    one the engine could not fly (a weight that cannot carry the route's fuel: no altitude or
    Mach would help, as a rule). Candidates the grid's limits left out before costing (above
    VMO, say) leave the advice."""
    op = run.unflown()
    if op is None or not isinstance(op.given, VnavError):
        return widen
    costed = {why: n for why, n in op.left_out.items() if why not in _BEFORE_COSTING}
    if set(costed) == {REASON_PDB} and costed[REASON_PDB] > 1:
        return "nor can the plan as given"
    return widen


def _limit(reason: str, pdb: Any) -> str | None:
    """The aircraft's limit behind a reason a candidate is left out (None: none, or no PDB)."""
    if pdb is None:
        return None
    info = pdb.aircraft
    if reason == REASON_MMO:
        return f"MMO M{float(info.mmo):g}"
    if reason == REASON_MAX_ALTITUDE:
        return f"{float(info.max_altitude_ft):,.0f} ft"
    if reason == REASON_VMO:
        return f"VMO {float(info.vmo_kt):g} kt"
    return None


def beyond_aircraft(grid: SearchGrid, pdb: Any, track_deg: float) -> list[tuple[str, str]]:
    """What rules out every candidate of the grid before any is costed, as (what of the grid:
    "altitudes" or "machs", why naming the limit): no level of the grid on the semicircular
    rule for the initial track, every level above the aircraft's maximum altitude, every Mach
    above its MMO (empty: some candidate is left to cost)."""
    info = pdb.aircraft
    out = []
    east = eastbound(track_deg)
    levels = levels_ft(grid, east)
    max_ft, mmo = float(info.max_altitude_ft), float(info.mmo)
    if not levels:
        way = "eastbound" if east else "westbound"
        out.append(
            ("altitudes", f"no semicircular flight level for the {way} initial track "
             f"({track_deg % 360.0:.0f} deg) in the range")
        )  # fmt: skip
    elif all(alt > max_ft + 1e-6 for alt in levels):
        out.append(
            ("altitudes", f"every altitude is above the {info.name}'s maximum altitude, "
             f"FL{max_ft / 100.0:03.0f} ({max_ft:,.0f} ft, max_altitude_ft of its PDB)")
        )  # fmt: skip
    if all(mach > mmo + 1e-9 for mach in grid.machs):
        out.append(
            ("machs", f"every Mach number is above the {info.name}'s MMO, M{mmo:g} (mmo of "
             "its PDB)")
        )  # fmt: skip
    return out


def optimize(
    plan: FlightPlan,
    pdb: Any,
    route: Any,
    grid: SearchGrid,
    cost_indexes_kg_h: Sequence[float],
    progress: Callable[[float, int, int], None] | None = None,
) -> Optimization:
    """The least-cost profile of `plan` over `grid` at each cost index (kg/h)."""
    (run,) = optimize_many([(plan, pdb, route, cost_indexes_kg_h)], grid, progress)
    return run


def optimize_many(
    items: Sequence[tuple[FlightPlan, Any, Any, Sequence[float]]],
    grid: SearchGrid,
    progress: Callable[[float, int, int], None] | None = None,
) -> list[Optimization]:
    """optimize() of many (plan, PDB, route, cost indexes), every search in lockstep. A plan
    that gives zfw_kg is optimised as its trip, at the weight at 2,000 ft its fuel plan finds
    for the plan as given (costing.trip_plan); a fuel plan that fails raises its VnavError."""
    from vnav_cli.costing import trip_plan

    setups = []
    searches: list[_Search] = []
    for given, pdb, route, cost_indexes_kg_h in items:
        plan = trip_plan(pdb, given, route)
        track = float(route.track_deg([0.0])[0])
        east = eastbound(track)
        levels = levels_ft(grid, east)
        coster = Coster(plan, pdb, route)
        setups.append((plan, route, track, levels, coster, len(cost_indexes_kg_h)))
        for ci in cost_indexes_kg_h:
            searches.append(_search(plan, pdb, route, grid, ci, east, levels, coster, progress))
    optima = iter(run_searches(searches))
    out = []
    for plan, route, track, levels, coster, n in setups:
        out.append(
            Optimization(
                plan=plan,
                grid=grid,
                length_nm=float(route.length_nm),
                track_deg=track,
                levels_ft=levels,
                optima=tuple(next(optima) for _ in range(n)),
                n_flights=coster.n_flights,
                n_batches=coster.n_batches,
                outcomes=tuple(coster.cache.values()),
            )
        )
    return out


def _search(
    plan: FlightPlan,
    pdb: Any,
    route: Any,
    grid: SearchGrid,
    ci: float,
    east: bool,
    levels: tuple[float, ...],
    coster: Coster,
    progress: Callable[[float, int, int], None] | None,
) -> _Search:
    """One cost index's search, asking for what it needs costed (run_searches answers)."""
    left: Counter[str] = Counter()
    examples: dict[str, str] = {}
    n_candidates = 0
    cells: list[Profile] = []
    first = math.ceil(grid.low_ft / BAND_FT - 1e-9) * BAND_FT
    alt = first
    while alt <= grid.high_ft + 1e-6:
        for mach in grid.machs:
            reason = REASON_LEVEL if alt not in levels else cell_reason(plan, pdb, alt, mach)
            if reason is not None:  # left out before costing (costed ones are counted below)
                left[reason] += 1
                n_candidates += 1
            else:
                cells.append(Profile(alt, mach))
        alt += BAND_FT
    # A step may climb only to a level the cruise may be at.
    step_levels = {a for a in levels if a <= float(pdb.aircraft.max_altitude_ft) + 1e-6}

    def cost(o: Outcome) -> float:
        return o.cost_kg(ci)

    seen: set[Profile] = set()
    best: dict[tuple[float, float], Outcome] = {}

    def note(outcomes: Sequence[Outcome]) -> None:
        nonlocal n_candidates
        for o in outcomes:
            if o.profile in seen:
                continue
            seen.add(o.profile)
            n_candidates += 1
            if o.reason is not None:
                left[o.reason] += 1
                if o.detail:
                    examples.setdefault(o.reason, o.detail)
                continue
            held = best.get(o.profile.cell)
            if held is None or cost(o) < cost(held):
                best[o.profile.cell] = o

    *bases, own = (yield _Ask(coster, profiles=[*cells, given_profile(plan)]))[0]
    note(bases)
    # The plan's own profile is a candidate too, so that the optimum never costs more than the
    # plan as given when that keeps to the constraints (its Mach or steps may be off the grid);
    # it is noted last.
    altitudes = [own.profile.altitude_ft, *(alt for _, alt in own.profile.steps)]
    if grid.flight_levels == "semicircular" and not all(semicircular(a, east) for a in altitudes):
        own = replace(own, reason=REASON_LEVEL)
    elif own.reason is None:
        # the limits every cell is held to (MMO, VMO at the altitude, a Mach the cruise flies),
        # at each of its altitudes: a plan below its crossover flies an IAS, not its Mach
        # (found by a review: "best FL270 M0.8 (the plan as given)", flown at 300 kt)
        for alt in dict.fromkeys(altitudes):
            reason = cell_reason(plan, pdb, alt, own.profile.mach)
            if reason is not None:
                own = replace(own, reason=reason)
                break
    as_given = replace(plan, cost_index_kg_h=ci)
    # The plan as given and the optimum at this cost index, as `vnav cost` gives them, are
    # costed with the last stage's candidates (the optimum as it stands then, which it stays
    # unless a last candidate beats it): a round of its own would cost a batch per PDB.
    final: tuple[Outcome | None, list[Any]] | None = None
    points = step_points_nm(grid, float(route.length_nm)) if grid.step_ft else []
    if progress is not None:
        progress(ci, 0, len(points))
    ready: dict[tuple[float, float], dict[float, Outcome]] = {
        o.profile.cell: {o.profile.altitude_ft: o} for o in bases if o.reason is None
    }
    pending: dict[tuple[float, float], list[tuple[float, Outcome]]] = {c: [] for c in ready}
    step_ft = grid.step_ft or 0.0
    # A clear rise stops a state only where the step's cost is U-shaped along the route: the
    # wind and the temperature the same all along it (_Trend.update, uniform_along); else the
    # TOD closing's window is taken as unbounded, and two rises in a row stop it.
    clear_rises = grid.prune and uniform_along(plan)
    window_per_nm = plan.tolerance_nm / max(float(route.length_nm), 1.0)
    if not clear_rises:
        window_per_nm = math.inf
    # Per ready state (cell, altitude): the prefix its steps start from, the cost of its last
    # step flown, how many times in a row that cost rose, and whether it stopped stepping.
    trend: dict[tuple[tuple[float, float], float], _Trend] = {}
    # A step at a point makes a state ready only min_step_nm later: the points closer together
    # than that do not depend on each other and make one stage; where a clear rise stops a
    # state, each point is a stage of its own, so that a state whose step's cost rose at one
    # point takes no step at the next (a quarter fewer flights, for twice the batches).
    group = 1
    if points and not clear_rises:
        group = max(1, math.ceil(grid.min_step_nm / grid.step_every_nm - 1e-9))
    # The cells that may still step: a cell none of whose states will ever step again (each
    # stopped, or at the top of its levels, or past its top of descent) with none waiting to
    # be ready is done with, and not walked again.
    live = dict(ready)
    for k in range(0, len(points), group):
        candidates: list[Profile] = []
        origins: list[tuple[float, _Trend]] = []
        # (a cell that steps at one point of a stage has states waiting after it: not done)
        done: set[tuple[float, float]] = set()
        stepped: set[tuple[float, float]] = set()
        for at_nm in points[k : k + group]:
            for cell, states in live.items():
                waiting = []
                for last_nm, o in pending[cell]:
                    if last_nm <= at_nm - grid.min_step_nm + _EPS_NM:
                        a = o.profile.final_altitude_ft
                        if a not in states or cost(o) < cost(states[a]):
                            states[a] = o
                    else:
                        waiting.append((last_nm, o))
                pending[cell] = waiting
                goes_on = bool(waiting)  # whether the cell may step at a later point
                for a, o in states.items():
                    t = trend.get((cell, a))
                    if t is None or (t.prefix is not o.profile and t.prefix != o.profile):
                        t = trend[(cell, a)] = _Trend(o.profile)
                    if t.stopped or a + step_ft not in step_levels:
                        continue
                    if not may_step(o, at_nm, a + step_ft, step_levels):
                        goes_on = goes_on or at_nm < o.tod_nm - _EPS_NM  # (before its TOC)
                        continue
                    goes_on = True
                    stepped.add(cell)
                    candidates.append(o.profile.with_step(at_nm, a + step_ft))
                    origins.append((at_nm, t))
                if not goes_on:
                    done.add(cell)
        for cell in done - stepped:
            del live[cell]
        if candidates:
            later = points[k + group : k + group + 1]

            def tods() -> Iterator[float]:
                yield from (
                    o.tod_nm
                    for cell, states in ready.items()
                    for a, o in states.items()
                    if a + step_ft in step_levels and not _stopped(trend.get((cell, a)), o)
                )
                yield from (
                    o.tod_nm
                    for waiting in pending.values()
                    for _, o in waiting
                    if o.profile.final_altitude_ft + step_ft in step_levels
                )

            last = _likely_last(len(candidates), later[0] if later else None, tods)
            ahead = None
            if last:
                flown = [*best.values(), *([own] if own.reason is None else [])]
                ahead = min(flown, key=cost, default=None)
            plans = [] if not last else [as_given, *_plan_of(ahead, plan, ci)]
            outcomes, flights = yield _Ask(coster, profiles=candidates, plans=plans)
            if last:
                final = (ahead, flights)
            note(outcomes)
            for o, (at_nm, t) in zip(outcomes, origins, strict=True):
                if o.reason is None:
                    pending[o.profile.cell].append((at_nm, o))
                if grid.prune:
                    t.update(o, cost, window_per_nm)
        if progress is not None:
            progress(ci, min(k + group, len(points)), len(points))
    note([own])
    econ: dict[tuple[float, float], Outcome | None] = {
        (a, m): best.get((a, m)) for a in levels for m in grid.machs
    }
    # A grid the aircraft cannot fly at all (every cell left out before costing: above its
    # maximum altitude or MMO, ...) has no optimum: the plan as given, off the grid, is none.
    top = min(best.values(), key=cost, default=None) if cells else None
    ahead_ok = final is not None and (
        final[0] is top if top is None or final[0] is None else final[0].profile == top.profile
    )
    if final is None or not ahead_ok:  # no last stage, or it beat the optimum as it stood
        final = (top, (yield _Ask(coster, plans=[as_given, *_plan_of(top, plan, ci)]))[1])
    given, *got = final[1]
    best_result = got[0] if got and isinstance(got[0], FlightResult) else None
    return Optimum(
        cost_index_kg_h=ci,
        best=top,
        best_result=best_result,
        given=given,
        econ=econ,
        left_out=dict(left.most_common()),
        examples=examples,
        n_candidates=n_candidates,
        given_reason=own.reason,
    )


#: A stage with no more candidates than this (of one search) is likely its last.
FEW_CANDIDATES = 16


def _likely_last(
    n_candidates: int, next_nm: float | None, tods_nm: Callable[[], Iterable[float]]
) -> bool:
    """Whether a stage is likely a search's last to ask: few candidates are left, or no later
    point (next_nm the next) lies before the top of descent of a profile flown so far that
    may step again (tods_nm gives them, read only until one lies beyond the next point; one
    more step climb moves it no later, as a rule)."""
    if n_candidates <= FEW_CANDIDATES or next_nm is None:
        return True
    return not any(tod - _EPS_NM > next_nm for tod in tods_nm())


def _stopped(trend: _Trend | None, outcome: Outcome) -> bool:
    """Whether the state flying this outcome's profile has stopped stepping."""
    if trend is None or not trend.stopped:
        return False
    return trend.prefix is outcome.profile or trend.prefix == outcome.profile


def _plan_of(outcome: Outcome | None, plan: FlightPlan, ci: float) -> list[FlightPlan]:
    """The plan flying an outcome's profile at cost index ci (none for no outcome)."""
    return [] if outcome is None else [outcome.profile.plan(plan, ci)]


#: A state stops stepping after its step's cost rose this many step points in a row, or, where
#: the wind and temperature are the same all along the route, at the first rise that is clear
#: of the closing's noise (CLEAR_RISE_WINDOWS).
RISES_TO_STOP = 2
#: A rise of a step's cost is clear when it is more than this many times what the TOD closing's
#: tolerance window (tolerance_nm, where the descent may end short of the destination) costs at
#: the flight's mean cost per nm: the figures of two candidates may differ by up to about one
#: window's cost for where their closing passes happened to end, not for their steps. In air
#: the same all along the route the step's cost is U-shaped (the weight only falls, and the
#: higher level gains as it falls; the cruise left to gain in only shrinks): over every sample
#: plan at CI 0, its own and 3,000 kg/h, with every step point tried (prune=False), a cost that
#: rose once never fell below the lower points' again, but for two rises of 0.13 kg followed by
#: a cost 0.01-0.02 kg lower (E190 CYUL-CYVR in a headwind, CI 3,000: a window there costs some
#: 1.1 kg). A wind whose along-track part changes along the route need not leave it U-shaped:
#: on a route that turns back east-west-east under a westerly that grows with altitude the
#: higher level's gain changes sign with the track, and a step's cost rises for a point, then
#: falls for many (found by a review; uniform_along).
CLEAR_RISE_WINDOWS = 2.0


def uniform_along(plan: FlightPlan) -> bool:
    """Whether a plan's wind and temperature are the same all along its route: still air or
    an along-track component, one ISA deviation, no weather field (a wind vector's along-track
    part changes with the track)."""
    return not plan.wind.levels and not plan.isa_profile and plan.weather is None


class _Trend:
    """How the cost of one more step from one prefix moves along the step points."""

    def __init__(self, prefix: Profile) -> None:
        self.prefix = prefix
        self.last_kg = math.inf
        self.rises = 0
        self.stopped = False

    def update(
        self, outcome: Outcome, cost: Callable[[Outcome], float], window_per_nm: float
    ) -> None:
        """A step later than one in the descent is in the descent too; once the step's cost
        has risen clearly (more than CLEAR_RISE_WINDOWS closing windows: window_per_nm is the
        tolerance over the route's length, times a flight's cost the window's) or
        RISES_TO_STOP points in a row, a later step costs more still (the cost of a step is
        U-shaped along the route: too heavy early, too little cruise left late) and its
        profile would lose to the earlier one, which also may step again sooner."""
        if outcome.reason == REASON_DESCENT:
            self.stopped = True
        elif outcome.reason is None:
            kg = cost(outcome)
            rise_kg = kg - self.last_kg
            self.rises = self.rises + 1 if rise_kg > 0.0 else 0
            self.last_kg = kg
            clear = rise_kg > CLEAR_RISE_WINDOWS * window_per_nm * kg
            self.stopped = self.rises >= RISES_TO_STOP or (self.rises > 0 and clear)


def given_profile(plan: FlightPlan) -> Profile:
    """The profile a plan flies as given."""
    steps = tuple((s.at_nm, s.altitude_ft) for s in plan.step_climbs)
    return Profile(plan.cruise_altitude_ft, plan.cruise_mach, steps)
