"""The costing engine's entry points: many flights of one aircraft at once, or one flight.

`cost_many` costs every plan with the PDB method, all flights on arrays; `cost_flight` is a
batch of one. A flight too short for its planned cruise altitude climbs only as high as still
lets it descend in time (method.md 5.9): such flights are costed again a few lower altitudes at
a time, all of them at once. Neither reads files nor prints.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from vnav_cli.engine.assemble import (
    results,
    warn_ias_cruise,
    warn_skipped_steps,
    warn_slow_climbs,
    with_times,
)
from vnav_cli.engine.closing import fly
from vnav_cli.engine.inputs import flight_inputs
from vnav_cli.engine.log import PHASE, Rows
from vnav_cli.engine.result import FlightResult
from vnav_cli.engine.run import BAND_FT, Run
from vnav_cli.engine.state import Status
from vnav_cli.errors import VnavError

#: Lowest cruise altitude tried for a flight too short for its planned one (ft).
LOWEST_CRUISE_ALTITUDE_FT = 3000.0
#: Lower cruise altitudes tried at once for each flight too short for its planned one.
CANDIDATES_PER_PASS = 5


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


def cost_many(
    pdb: Any, plans: Sequence[Any], routes: Sequence[Any]
) -> list[FlightResult | VnavError]:
    """Cost many plans of one PDB; an error is returned in its flight's place, not raised."""
    inputs = flight_inputs(plans, routes)
    m = inputs.m
    outcome: list[FlightResult | VnavError | None] = [None] * m
    carried: list[list[str]] = [[] for _ in range(m)]  # warnings of the climbs tried so far
    chosen: dict[int, tuple[float, list[str]]] = {}  # flight -> altitude flown, warnings
    parts: list[Rows] = []  # the rows of the chosen candidates, "flight" the plan's index
    tries = {i: [float(inputs.cruise_altitude_ft[i])] for i in range(m)}
    while tries:
        flights = np.array([i for i, alts in tries.items() for _ in alts], dtype=np.intp)
        alts = np.array([a for alts in tries.values() for a in alts])
        run = Run(pdb, inputs.take(flights, cruise_altitude_ft=alts), Status(len(flights)))
        attempt = fly(run)
        climb_warnings = Status(len(flights))
        warn_slow_climbs(with_times(attempt.climb_rows), climb_warnings)
        picked = np.full(len(flights), -1)  # candidate -> plan index, for those chosen
        next_tries: dict[int, list[float]] = {}
        for r, i in enumerate(flights.tolist()):
            if outcome[i] is not None or i in chosen:
                continue  # settled by a higher candidate of this pass
            carried[i] = _merge(carried[i], climb_warnings.warnings[r])
            error = run.status.errors[r]
            if error is not None:
                outcome[i] = error
            elif attempt.closed[r]:
                warnings = list(carried[i])
                planned_ft = float(inputs.cruise_altitude_ft[i])
                if alts[r] < planned_ft:
                    warnings = _merge(
                        warnings,
                        [
                            f"the route of {inputs.length_nm[i]:.1f} nm is too short for the "
                            f"planned cruise altitude {planned_ft:.0f} ft: the flight climbs "
                            f"only to {alts[r]:.0f} ft"
                        ],
                    )
                warnings = _merge(warnings, attempt.enroute_warnings[r])
                chosen[i] = (float(alts[r]), warnings)
                picked[r] = i
            else:
                if attempt.fits[r]:  # no room to cruise: its en-route warnings stay
                    carried[i] = _merge(carried[i], attempt.enroute_warnings[r])
                if r == len(flights) - 1 or flights[r + 1] != i:  # its last candidate
                    lower = next_lower_altitude(float(alts[r]))
                    if lower < LOWEST_CRUISE_ALTITUDE_FT:
                        outcome[i] = VnavError(
                            f"{inputs.plans[i].source}: the route of {inputs.length_nm[i]:.1f} "
                            "nm is too short to climb from 2,000 ft and descend again (at least "
                            f"{attempt.needed_nm[r]:.1f} nm needed at {alts[r]:.0f} ft)"
                        )
                    else:
                        next_tries[i] = _candidates(lower)
        rows = attempt.rows.select(picked[attempt.rows["flight"]] >= 0)
        parts.append(Rows({**rows.cols, "flight": picked[rows["flight"]]}))
        tries = next_tries
    done = sorted(chosen)
    if done:
        final = inputs.take(
            np.array(done, dtype=np.intp),
            cruise_altitude_ft=np.array([chosen[i][0] for i in done]),
        )
        index = np.full(m, -1)
        index[done] = np.arange(len(done))  # plan index -> index among the closed flights
        rows = Rows.concat([Rows({**p.cols, "flight": index[p["flight"]]}) for p in parts])
        rows = with_times(rows)
        status = Status(len(done))
        status.warnings = [chosen[i][1] for i in done]
        steps = rows.select(rows["phase"] == PHASE["step_climb"])
        warn_slow_climbs(steps, status)
        warn_skipped_steps(rows, final, status)
        warn_ias_cruise(rows, final, float(pdb.aircraft.vmo_kt), status)
        for i, result in zip(
            done,
            results(rows, final, [routes[i] for i in done], pdb.aircraft, status.warnings),
            strict=True,
        ):
            outcome[i] = result
    return [r for r in outcome if r is not None]


def _candidates(altitude_ft: float) -> list[float]:
    """Up to CANDIDATES_PER_PASS cruise altitudes from this one down, every 1,000 ft."""
    out: list[float] = []
    while altitude_ft >= LOWEST_CRUISE_ALTITUDE_FT and len(out) < CANDIDATES_PER_PASS:
        out.append(altitude_ft)
        altitude_ft = next_lower_altitude(altitude_ft)
    return out


def _merge(first: list[str], then: list[str]) -> list[str]:
    """Warnings in order, each once."""
    out = list(first)
    out.extend(w for w in then if w not in out)
    return out
