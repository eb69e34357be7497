"""The costing engine's entry points: many flights of one aircraft at once, or one flight.

`cost_many` costs every plan with the PDB method, all flights on arrays; `cost_flight` is a
batch of one. A flight too short for its planned cruise altitude climbs only as high as still
lets it descend in time (method.md 5.9): such flights are costed again a few lower altitudes at
a time, all of them at once. Neither reads files nor prints.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import partial
from typing import Any, Literal, NamedTuple, TypeVar, overload

import numpy as np

from vnav_cli.engine.assemble import (
    SlowBand,
    figures,
    results,
    slow_bands,
    slow_climb_warnings,
    warn_ias_cruise,
    warn_skipped_steps,
    warn_slow_climbs,
    with_times,
)
from vnav_cli.engine.closing import fly
from vnav_cli.engine.inputs import flight_inputs
from vnav_cli.engine.log import PHASE, Kept, Rows, gather_kept
from vnav_cli.engine.result import FlightFigures, FlightResult
from vnav_cli.engine.run import BAND_FT, Run
from vnav_cli.engine.state import Status
from vnav_cli.errors import FlightPlanError, VnavError
from vnav_cli.weather.along import cost_through_fields

_W = TypeVar("_W")

#: Lowest cruise altitude tried for a flight too short for its planned one (ft).
LOWEST_CRUISE_ALTITUDE_FT = 3000.0
#: Lower cruise altitudes tried at once for each flight too short for its planned one.
CANDIDATES_PER_PASS = 3


def next_lower_altitude(altitude_ft: float) -> float:
    """The next multiple of 1,000 ft below an altitude."""
    below = (altitude_ft // BAND_FT) * BAND_FT
    return below - BAND_FT if below >= altitude_ft else below


def cost_flight(pdb: Any, plan: Any, route: Any) -> FlightResult:
    """Cost one flight plan along its route; raises the VnavError that stops it."""
    (result,) = cost_many(pdb, [plan], [route])
    if isinstance(result, VnavError):
        raise result
    return result


@overload
def cost_many(
    pdb: Any, plans: Sequence[Any], routes: Sequence[Any], *, figures_only: Literal[False] = ...
) -> list[FlightResult | VnavError]: ...


@overload
def cost_many(
    pdb: Any, plans: Sequence[Any], routes: Sequence[Any], *, figures_only: Literal[True]
) -> list[FlightFigures | VnavError]: ...


@overload
def cost_many(
    pdb: Any, plans: Sequence[Any], routes: Sequence[Any], *, figures_only: bool | Sequence[bool]
) -> list[Any]: ...


def cost_many(
    pdb: Any,
    plans: Sequence[Any],
    routes: Sequence[Any],
    *,
    figures_only: bool | Sequence[bool] = False,
) -> list[FlightResult | VnavError] | list[FlightFigures | VnavError] | list[Any]:
    """Cost many plans of one PDB; an error is returned in its flight's place, not raised.
    Plans through a weather field are checked against its area, levels and times
    (vnav_cli/weather/along.py); the field is read once per process. `figures_only`: each
    flight's FlightFigures (its totals and warnings alone), not its FlightResult; or one flag
    per plan (a search's candidates and the plans it reports, in one batch)."""
    if not isinstance(figures_only, bool):
        lean = [bool(flag) for flag in figures_only]
        if len(lean) != len(plans):
            raise ValueError(f"cost_many: {len(lean)} figures_only flags for {len(plans)} plans")
        if all(lean) or not any(lean):
            return cost_many(pdb, plans, routes, figures_only=bool(lean and lean[0]))
        if any(_zfw_only(p) or getattr(p, "weather", None) is not None for p in plans):
            # (these paths cost a part of the plans: each kind costed on its own, as asked)
            out: list[Any] = [None] * len(plans)
            for flag in (True, False):
                at = [i for i, f in enumerate(lean) if f is flag]
                got = cost_many(
                    pdb, [plans[i] for i in at], [routes[i] for i in at], figures_only=flag
                )
                for i, result in zip(at, got, strict=True):
                    out[i] = result
            return out
        return _cost_many(pdb, plans, routes, lean)
    if any(_zfw_only(p) for p in plans):  # their weight_kg is their ZFW: not a flight's weight
        rest = [i for i, p in enumerate(plans) if not _zfw_only(p)]
        out = [_unsolved(p) for p in plans]
        costed = cost_many(
            pdb, [plans[i] for i in rest], [routes[i] for i in rest], figures_only=figures_only
        )
        for i, result in zip(rest, costed, strict=True):
            out[i] = result
        return out
    cost = partial(_cost_many, pdb, figures_only=figures_only)
    if any(getattr(p, "weather", None) is not None for p in plans):
        return cost_through_fields(cost, plans, routes)
    return cost(plans, routes)


def _unsolved(plan: Any) -> FlightPlanError:
    return FlightPlanError(
        f"{plan.location('zfw_kg')}: zfw_kg: a plan that gives the zero-fuel weight is costed "
        "through its fuel plan (vnav_cli.costing.fuel_plan_flight), which finds its weight at "
        "2,000 ft"
    )


def _zfw_only(plan: Any) -> bool:
    """A plan that gives zfw_kg, not yet solved: its weight_kg still holds the ZFW, as the
    plan reader leaves it (a fuel plan's trials fly from a take-off weight less the take-off
    fuel, never the ZFW itself)."""
    zfw = getattr(plan, "zfw_kg", None)
    return zfw is not None and plan.weight_kg == zfw


def _cost_many(
    pdb: Any,
    plans: Sequence[Any],
    routes: Sequence[Any],
    figures_only: bool | Sequence[bool] = False,
) -> list[Any]:
    inputs = flight_inputs(plans, routes)
    m = inputs.m
    lengths = inputs.length_nm.tolist()
    search = [_Search(float(a)) for a in inputs.cruise_altitude_ft.tolist()]
    outcome: list[Any] = [None] * m  # FlightResult (or FlightFigures) or VnavError
    parts: list[tuple[int, Kept]] = []  # each attempt's rows, and its first candidate number
    tries = {i: [s.planned_ft] for i, s in enumerate(search)}
    n_tried = 0
    while tries:
        flights = np.array([i for i, alts in tries.items() for _ in alts], dtype=np.intp)
        alts = np.array([a for alts in tries.values() for a in alts])
        first = n_tried == 0  # every flight at its planned altitude: the inputs as they are
        tried = inputs if first else inputs.take(flights, cruise_altitude_ft=alts)
        run = Run(pdb, tried, Status(len(flights)))
        attempt = fly(run)
        # (the slow bands, worded once a flight's altitudes tried are merged: _Search.warnings)
        climb_bands = slow_bands(attempt.climb_rows, len(flights))
        climbs = _ByFlight(attempt.climb_rows, run.m)
        # (lists, not numpy scalars, read a flight at a time)
        closed, fits, needed = (
            a.tolist() for a in (attempt.closed, attempt.fits, attempt.needed_nm)
        )
        for r, (i, alt) in enumerate(zip(flights.tolist(), alts.tolist(), strict=True)):
            error = run.status.errors[r]
            got = error if error is not None else n_tried + r if closed[r] else None
            search[i].tried[alt] = _Tried(
                climb_bands[r],
                attempt.enroute_warnings[r] if error is None and fits[r] else [],
                got,
                needed[r],
                0.0 if got is not None else _guess(alt, climbs.of(r), needed[r], lengths[i]),
            )
        parts.extend((n_tried, part) for part in attempt.parts)
        n_tried += len(flights)
        next_tries: dict[int, list[float]] = {}
        for i in tries:
            step = search[i].next_step()
            if isinstance(step, list):
                next_tries[i] = step
            elif step is None:
                outcome[i] = _too_short(inputs, i, search[i])
            elif isinstance(failed := search[i].tried[step].result, VnavError):
                outcome[i] = failed
            else:
                search[i].chosen_ft = step
        tries = next_tries
    done = [i for i in range(m) if search[i].chosen_ft is not None]
    if done:
        chosen_ft = [float(search[i].chosen_ft) for i in done]  # type: ignore[arg-type]
        final = inputs.take(np.array(done, dtype=np.intp), cruise_altitude_ft=np.array(chosen_ft))
        index = np.full(n_tried, -1)  # candidate number -> index among the closed flights
        # (a flight settled on an altitude that closed: its result there is a candidate number)
        chosen = [search[i].tried[alt].result for i, alt in zip(done, chosen_ft, strict=True)]
        index[np.array(chosen, dtype=np.intp)] = np.arange(len(done))
        # (a part's flight r is candidate first + r: its index among the closed flights)
        rows = gather_kept([p for _first, p in parts], [index[first:] for first, _p in parts])
        rows = with_times(rows)
        status = Status(len(done))
        status.warnings = [search[i].warnings(lengths[i]) for i in done]
        stepped = np.flatnonzero(rows["phase"] == PHASE["step_climb"])
        if len(stepped):
            warn_slow_climbs(rows.select(stepped), status)
        warn_skipped_steps(rows, final, status)
        warn_ias_cruise(rows, final, float(pdb.aircraft.vmo_kt), status)
        lean = (
            figures_only
            if isinstance(figures_only, bool)
            else [bool(figures_only[i]) for i in done]
        )
        made = _assembled(rows, final, [routes[i] for i in done], pdb.aircraft, status, lean)
        for i, result in zip(done, made, strict=True):
            outcome[i] = result
    return [r for r in outcome if r is not None]


def _assembled(
    rows: Rows,
    inputs: Any,
    routes: Sequence[Any],
    aircraft: Any,
    status: Status,
    lean: bool | Sequence[bool],
) -> list[Any]:
    """The closed flights' FlightResults, or FlightFigures where `lean` says (all, or by
    flight); the FlightResults of some made from their own rows alone (the same figures)."""
    warnings = status.warnings
    if not isinstance(lean, bool) and (all(lean) or not any(lean)):
        lean = all(lean)
    if lean is True:
        return list(figures(rows, inputs, aircraft, warnings))
    if lean is False:
        return list(results(rows, inputs, routes, aircraft, warnings))
    out: list[Any] = list(figures(rows, inputs, aircraft, warnings))
    full = np.flatnonzero(~np.asarray(lean, dtype=bool))
    number = np.full(inputs.m, -1)
    number[full] = np.arange(len(full))
    # (rows grouped by flight stay grouped: the flights kept are renumbered in their order)
    mine = rows.select(number[rows["flight"]] >= 0)
    mine = Rows({**mine.cols, "flight": number[mine["flight"]]})
    made = results(
        mine,
        inputs.take(full),
        [routes[k] for k in full.tolist()],
        aircraft,
        [warnings[k] for k in full.tolist()],
    )
    for k, result in zip(full.tolist(), made, strict=True):
        out[k] = result
    return out


class _ByFlight:
    """One flight's climb rows of a log in flown order (not grouped), grouped the first time a
    flight's are asked for (only a flight too short for its altitude needs them)."""

    def __init__(self, rows: Rows, m: int) -> None:
        self.rows, self.m = rows, m
        self._order: np.ndarray | None = None
        self._bounds: np.ndarray | None = None

    def of(self, r: int) -> tuple[np.ndarray, np.ndarray]:
        """(end altitude ft, end distance nm) of flight r's climb rows, in flown order."""
        if self._order is None:
            self._order = np.argsort(self.rows["flight"], kind="stable")
            flights = self.rows["flight"][self._order]
            self._bounds = np.searchsorted(flights, np.arange(self.m + 1))
        assert self._bounds is not None
        mine = self._order[self._bounds[r] : self._bounds[r + 1]]
        return self.rows["end_alt"][mine], self.rows["end_nm"][mine]


class _Tried(NamedTuple):
    """What flying one flight at one cruise altitude gave."""

    climb_bands: Sequence[SlowBand]  # its climb's bands slower than 300 ft/min
    enroute_warnings: Sequence[str]
    result: VnavError | int | None  # the error, the closed candidate's number, or None: no fit
    needed_nm: float  # climb and estimated descent
    guess_ft: float  # where a flight that does not fit seems to fit


class _Search:
    """The search for the highest cruise altitude at which a flight closes (method.md 5.9).

    The flight is first flown at its planned altitude. A route too short for it is flown at
    several lower altitudes at once, a window of CANDIDATES_PER_PASS around a guess from the
    climb already flown (its distance to each lower altitude) and the estimated descent (scaled
    with the altitude). The flight then cruises at the highest altitude at which it closes (or
    fails) whose next altitude up does not fit the route; the search assumes, as the distance
    that climb and descent need grows with the altitude, that no altitude above one that does
    not fit would fit.
    """

    def __init__(self, planned_ft: float) -> None:
        self.planned_ft = planned_ft
        self.tried: dict[float, _Tried] = {}
        self.chosen_ft: float | None = None

    def next_step(self) -> list[float] | float | None:
        """Altitudes to try next, or the altitude settled on, or None: no altitude fits."""
        only = self.tried.get(self.planned_ft) if len(self.tried) == 1 else None
        if only is not None and only.result is not None:  # (most flights: as below)
            return self.planned_ft
        no_fit = [a for a, t in self.tried.items() if t.result is None]
        ceiling = min(no_fit, default=np.inf)
        below = [a for a, t in self.tried.items() if t.result is not None and a < ceiling]
        if below:
            best = max(below)
            top = self.planned_ft if ceiling == np.inf else next_lower_altitude(ceiling)
            if best >= top:
                return best
            out: list[float] = []  # the altitudes between, from just above the best one up
            alt = best
            while len(out) < CANDIDATES_PER_PASS and alt < top:
                alt += BAND_FT
                out.append(alt)
            return out[::-1]
        alt = min(next_lower_altitude(ceiling), self.tried[ceiling].guess_ft + _ABOVE_GUESS_FT)
        if alt < LOWEST_CRUISE_ALTITUDE_FT:
            return None
        return _candidates(alt)

    def warnings(self, length_nm: float) -> list[str]:
        """The warnings of the altitudes tried from the planned one down to the chosen one: the
        slow climb bands of each once (the climbs to two altitudes share their lower bands),
        the en-route part's of the chosen one alone (a step climb skipped before the top of
        climb of an altitude not flown was not skipped, or not there, in the flight flown)."""
        chosen = self.chosen_ft
        if len(self.tried) == 1 and chosen == self.planned_ft:  # (most flights: as below)
            tried = self.tried[chosen]
            if not tried.enroute_warnings:
                return slow_climb_warnings(tried.climb_bands) if tried.climb_bands else []
        out: list[str | SlowBand] = []
        for alt in sorted(self.tried, reverse=True):
            if alt < chosen:  # type: ignore[operator]
                break
            tried = self.tried[alt]
            out = _merge(out, tried.climb_bands)
            if alt == chosen and alt < self.planned_ft:
                out = _merge(
                    out,
                    [
                        f"the route of {length_nm:.1f} nm is too short for the planned cruise "
                        f"altitude {self.planned_ft:.0f} ft: the flight climbs only to {alt:.0f} ft"
                    ],
                )
            if alt == chosen:
                out = _merge(out, tried.enroute_warnings)
        return slow_climb_warnings(out)


#: How far above the guessed altitude the window of lower altitudes tried starts (ft).
_ABOVE_GUESS_FT = 1000.0


def _guess(
    altitude_ft: float,
    climb: tuple[np.ndarray, np.ndarray],
    needed_nm: float,
    length_nm: float,
) -> float:
    """The highest 1,000 ft altitude below `altitude_ft` that the route seems to fit, from the
    climb to altitude_ft (its rows' end altitudes and distances: its distance to each lower
    altitude) and the descent it needed."""
    climb_alt_ft, climb_nm = climb
    if not len(climb_nm):
        return LOWEST_CRUISE_ALTITUDE_FT
    toc_nm = float(climb_nm[-1])
    descent_nm = max(needed_nm - toc_nm, 0.0)
    levels = np.arange(LOWEST_CRUISE_ALTITUDE_FT, altitude_ft, BAND_FT)
    climb_to = np.interp(levels, climb_alt_ft, climb_nm)
    scale = (levels - 2000.0) / max(altitude_ft - 2000.0, 1.0)
    fits = np.flatnonzero(climb_to + descent_nm * scale <= length_nm)
    return float(levels[fits[-1]]) if len(fits) else LOWEST_CRUISE_ALTITUDE_FT


def _too_short(inputs: Any, i: int, search: _Search) -> VnavError:
    lowest = min(search.tried)
    return VnavError(
        f"{inputs.plans[i].source}: the route of {inputs.length_nm[i]:.1f} nm is too short "
        "to climb from 2,000 ft and descend again (at least "
        f"{search.tried[lowest].needed_nm:.1f} nm needed at {lowest:.0f} ft)"
    )


def _candidates(altitude_ft: float) -> list[float]:
    """Up to CANDIDATES_PER_PASS cruise altitudes from this one down, every 1,000 ft."""
    out: list[float] = []
    while altitude_ft >= LOWEST_CRUISE_ALTITUDE_FT and len(out) < CANDIDATES_PER_PASS:
        out.append(altitude_ft)
        altitude_ft = next_lower_altitude(altitude_ft)
    return out


def _merge(first: Sequence[_W], then: Sequence[_W]) -> list[_W]:
    """Warnings (or slow bands) in order, each once."""
    out = list(first)
    out.extend(w for w in then if w not in out)
    return out
