"""The costing method on many flights at once: every phase on numpy arrays of aircraft states.

`cost_many` gives the same results as calling `cost_flight` on each plan (to rounding: the
table lookups and speed conversions run through numpy instead of Python floats), 10-20 times
faster per flight, for batch runs. It vectorises the common case: a constant ISA deviation and
no step climbs. Any other flight, and any flight that leaves a table's grid or does not close on
its destination, is handed to the scalar engine, which costs it or raises the error a user would
get from `vnav cost`. A flight too short for its planned cruise altitude is costed again 1,000 ft
lower, all such flights at once, as the scalar engine does one by one.

Results carry phases and totals but no per-segment trajectory (`segments` is empty): batch
output does not need it, and building it would cost more than the costing.

This module is the entry point and the short-route logic; the phases on arrays are in
`vector_batch.py`, the assembly of results in `vector_result.py`.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from vnav_cli.engine.flight import (
    LOWEST_CRUISE_ALTITUDE_FT,
    _next_lower_altitude,
    cost_flight,
)
from vnav_cli.engine.result import FlightResult
from vnav_cli.engine.vector_batch import _Batch
from vnav_cli.errors import VnavError

#: Lower cruise altitudes tried at once for each flight too short for its planned one.
_CANDIDATES_PER_PASS = 5


def cost_many(pdb: Any, plans: list[Any], routes: list[Any]) -> list[FlightResult | VnavError]:
    """Cost many plans of one PDB; an error is returned in its flight's place, not raised."""
    results: list[FlightResult | VnavError | None] = [None] * len(plans)
    todo = [i for i, p in enumerate(plans) if not p.step_climbs and not p.isa_profile]
    flown = {i: plans[i] for i in todo}  # the plan as flown: its cruise altitude may be lowered
    carried: dict[int, list[str]] = {i: [] for i in todo}  # warnings of climbs tried higher up
    for attempt in range(2):
        if not todo:
            break
        batch = _Batch(pdb, [flown[i] for i in todo], [routes[i] for i in todo])
        short = []
        for k, (i, got) in enumerate(zip(todo, batch.run(), strict=True)):
            if got is not None:
                results[i] = _with_earlier_warnings(got, plans[i], flown[i], routes[i], carried[i])
            elif attempt == 0 and batch.short[k] and not batch.bad_other[k]:
                carried[i] = _merge(carried[i], batch.warnings[k])
                short.append(i)
        todo = _lower_cruise(pdb, short, flown, routes, carried) if attempt == 0 else []
    for i, r in enumerate(results):
        if r is None:
            try:
                results[i] = cost_flight(pdb, plans[i], routes[i])
            except VnavError as exc:
                results[i] = exc
    return [r for r in results if r is not None]


def _lower_cruise(
    pdb: Any,
    short: list[int],
    flown: dict[int, Any],
    routes: list[Any],
    carried: dict[int, list[str]],
) -> list[int]:
    """The highest cruise altitude that fits each short route, candidates climbed on arrays.

    engine.flight.cost_flight tries 1,000 ft lower until the climb and the descent fit in the
    route, keeping the warnings of every climb it tried; so does this, in vectorised passes over
    (flight, candidate altitude) pairs, a few candidates per flight per pass. Returns the
    flights to cost at their new altitude (`flown` and `carried` are updated); the others go
    to the scalar engine.
    """
    chosen: dict[int, Any] = {}
    given_up: set[int] = set()
    next_alt = {i: _next_lower_altitude(flown[i].cruise_altitude_ft) for i in short}
    while True:
        # a few candidates per flight at a time: most short routes fit a few thousand feet lower
        pairs: list[tuple[int, Any]] = []
        for i in short:
            if i in chosen or i in given_up:
                continue
            alt = next_alt[i]
            for _ in range(_CANDIDATES_PER_PASS):
                if alt < LOWEST_CRUISE_ALTITUDE_FT:
                    break
                pairs.append((i, dataclasses.replace(flown[i], cruise_altitude_ft=alt)))
                alt = _next_lower_altitude(alt)
            next_alt[i] = alt
        if not pairs:
            break
        probe = _Batch(pdb, [p for _, p in pairs], [routes[i] for i, _ in pairs])
        probe.climb_and_estimate()
        for k, (i, plan) in enumerate(pairs):
            if i in chosen or i in given_up:
                continue
            if probe.bad_other[k]:
                given_up.add(i)  # the scalar engine will say what is wrong
                continue
            carried[i] = _merge(carried[i], probe.warnings[k])
            if not probe.short[k]:
                chosen[i] = plan
        for i in short:
            if i not in chosen and next_alt[i] < LOWEST_CRUISE_ALTITUDE_FT:
                given_up.add(i)  # too short at any altitude: the scalar engine says so
    for i, plan in chosen.items():
        flown[i] = plan
    return [i for i in short if i in chosen]


def _merge(first: list[str], then: list[str]) -> list[str]:
    """Warnings in order, each once (as FlightContext.warn keeps them)."""
    out = list(first)
    out.extend(w for w in then if w not in out)
    return out


def _with_earlier_warnings(
    result: FlightResult, plan: Any, flown: Any, route: Any, carried: list[str]
) -> FlightResult:
    """A lowered flight's warnings as the scalar engine gives them: every climb tried, in order,
    then the short-route warning."""
    if flown.cruise_altitude_ft >= plan.cruise_altitude_ft:
        return result
    warnings = _merge(carried, list(result.warnings))
    warnings = _merge(
        warnings,
        [
            f"the route of {float(route.length_nm):.1f} nm is too short for the planned cruise "
            f"altitude {plan.cruise_altitude_ft:.0f} ft: the flight climbs only to "
            f"{flown.cruise_altitude_ft:.0f} ft"
        ],
    )
    return dataclasses.replace(result, warnings=tuple(warnings))
