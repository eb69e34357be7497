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

The candidates, and why one is left out, are planning/candidates.py's; what a search found,
planning/results.py's. Nothing here reads files or prints; `progress` is told how far it is.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Generator, Iterable, Iterator, Sequence
from dataclasses import dataclass, replace
from typing import Any

from vnav_cli.engine.api import cost_many
from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import VnavError
from vnav_cli.plan import FlightPlan
from vnav_cli.planning.candidates import (
    BAND_FT,
    EPS_NM,
    REASON_DESCENT,
    REASON_LEVEL,
    Outcome,
    Profile,
    SearchGrid,
    cell_reason,
    eastbound,
    given_profile,
    judge,
    levels_ft,
    may_step,
    semicircular,
    step_points_nm,
)
from vnav_cli.planning.results import Optimization, Optimum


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
        own = replace(own, reason=REASON_LEVEL, detail="")  # (an engine error is not why)
    elif own.reason is None:
        # the limits every cell is held to (MMO, VMO at the altitude, a Mach the cruise flies),
        # at each of its altitudes: a plan below its crossover flies an IAS, not its Mach
        # (found by a review: "best FL270 M0.8 (the plan as given)", flown at 300 kt)
        for alt in dict.fromkeys(altitudes):
            reason = cell_reason(plan, pdb, alt, own.profile.mach)
            if reason is not None:
                own = replace(own, reason=reason, detail="")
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
                    if last_nm <= at_nm - grid.min_step_nm + EPS_NM:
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
                        goes_on = goes_on or at_nm < o.tod_nm - EPS_NM  # (before its TOC)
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
    return not any(tod - EPS_NM > next_nm for tod in tods_nm())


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
