"""Cost a whole flight: climb, cruise with step climbs, descent, and the top-of-descent iteration.

method.md section 5 steps 5 and 9. `cost_flight` is handed a loaded PDB, a plan and its route; it
reads no files and prints nothing.
"""

from __future__ import annotations

import itertools
from typing import Any

from vnav_cli import atmosphere as atm
from vnav_cli.engine.climb import climb
from vnav_cli.engine.context import BAND_FT, FlightContext, State
from vnav_cli.engine.cruise import Enroute
from vnav_cli.engine.descent import descend
from vnav_cli.engine.result import FlightResult, Segment, Totals, summarize_phases, with_positions
from vnav_cli.errors import VnavError

MAX_TOD_ITERATIONS = 30
#: Lowest cruise altitude tried for a flight too short for its planned one (ft).
LOWEST_CRUISE_ALTITUDE_FT = 3000.0


def cost_flight(pdb: Any, plan: Any, route: Any) -> FlightResult:
    """Cost one flight plan along its route with the PDB method."""
    ctx = FlightContext(pdb=pdb, plan=plan)
    length_nm = float(route.length_nm)
    cruise_alt = float(plan.cruise_altitude_ft)
    while True:
        climb_segs, toc = climb(ctx, float(plan.weight_kg), cruise_alt)
        tod_weight = _estimate_tod_weight_kg(ctx, toc, length_nm)
        _estimate, end = descend(ctx, State(0.0, toc.altitude_ft, tod_weight))
        if toc.distance_nm + end.distance_nm <= length_nm:
            short_warning = (
                f"the route of {length_nm:.1f} nm is too short for the planned cruise altitude "
                f"{plan.cruise_altitude_ft:.0f} ft: the flight climbs only to {cruise_alt:.0f} ft"
            )
            if cruise_alt < plan.cruise_altitude_ft:
                ctx.warn(short_warning)
            try:
                segments = _close_on_destination(ctx, climb_segs, toc, end.distance_nm, length_nm)
                break
            except _NoRoomToCruiseError:
                # the estimate fitted, the descent from the real TOC weight does not: lower
                if short_warning in ctx.warnings:
                    ctx.warnings.remove(short_warning)
        lower = _next_lower_altitude(cruise_alt)
        if lower < LOWEST_CRUISE_ALTITUDE_FT:
            raise VnavError(
                f"{plan.source}: the route of {length_nm:.1f} nm is too short to climb from "
                f"2,000 ft and descend again (at least "
                f"{toc.distance_nm + end.distance_nm:.1f} nm needed at {cruise_alt:.0f} ft)"
            )
        cruise_alt = lower
    lats, lons = _positions(route, segments, length_nm)
    segs = with_positions(segments, lats, lons)
    fuel_kg = sum(s.fuel_kg for s in segs)
    time_s = sum(s.time_s for s in segs)
    toc_nm = climb_segs[-1].end_nm if climb_segs else 0.0
    first_descent = next(
        (s for s in segs if s.phase.startswith("descent") or s.phase == "deceleration"), None
    )
    tod_nm = first_descent.start_nm if first_descent else segs[-1].end_nm
    totals = Totals(
        fuel_kg=fuel_kg,
        time_min=time_s / 60.0,
        cost_kg=fuel_kg + plan.cost_index_kg_h * time_s / 3600.0,
        distance_nm=segs[-1].end_nm - segs[0].start_nm,
        landing_weight_kg=segs[-1].end_weight_kg,
        toc_nm=toc_nm,
        tod_nm=tod_nm,
    )
    return FlightResult(
        name=plan.name,
        aircraft=pdb.aircraft.name,
        cruise_altitude_ft=cruise_alt,
        cost_index_kg_h=float(plan.cost_index_kg_h),
        segments=segs,
        phases=summarize_phases(segs),
        totals=totals,
        warnings=tuple(ctx.warnings),
    )


#: A rough descent gradient (nm per 1,000 ft) used only to guess the cruise length up front.
_DESCENT_NM_PER_1000_FT = 3.2


def _estimate_tod_weight_kg(ctx: FlightContext, toc: State, length_nm: float) -> float:
    """A first guess of the weight at the TOD: the TOC weight less a cruise at the TOC fuel flow.

    Placing the first TOD with a descent from this weight, rather than from the TOC weight,
    usually closes on the destination at the first pass and saves one descent computation.
    """
    plan = ctx.plan
    descent_guess_nm = (toc.altitude_ft - 2000.0) / BAND_FT * _DESCENT_NM_PER_1000_FT
    cruise_nm = length_nm - toc.distance_nm - descent_guess_nm
    if cruise_nm <= 0.0:
        return toc.weight_kg
    isa = plan.isa_dev_at(toc.distance_nm)
    table, mach, alt = ctx.pdb.cruise_mach, plan.cruise_mach, toc.altitude_ft
    hours = cruise_nm / atm.mach_to_tas_kt(mach, alt, isa)
    floor_kg = max(ctx.pdb.aircraft.oew_kg, table.bounds("weight_kg")[0])
    burn_kg = table.lookup("fuel_flow_kg_h", mach, toc.weight_kg, isa, alt) * hours
    mid_kg = max(toc.weight_kg - 0.5 * burn_kg, floor_kg)  # the fuel flow at mid-cruise weight
    burn_kg = table.lookup("fuel_flow_kg_h", mach, mid_kg, isa, alt) * hours
    return max(toc.weight_kg - burn_kg, floor_kg)


def _next_lower_altitude(altitude_ft: float) -> float:
    """The next multiple of 1,000 ft below an altitude."""
    below = (altitude_ft // BAND_FT) * BAND_FT
    return below - BAND_FT if below >= altitude_ft else below


class _NoRoomToCruiseError(Exception):
    """Even a descent that starts at the TOC ends past the destination: climb lower."""


def _close_on_destination(
    ctx: FlightContext,
    climb_segs: list[Segment],
    toc: State,
    descent_estimate_nm: float,
    length_nm: float,
) -> list[Segment]:
    """Move the TOD until the descent ends within the tolerance short of the destination.

    The descent is recomputed from each new TOD weight and altitude (method.md 5.9). The target
    is the middle of the tolerance window, which converges in two or three passes.
    """
    tol = float(ctx.plan.tolerance_nm)
    enroute = Enroute(ctx, toc, length_nm)
    tod_nm = max(length_nm - descent_estimate_nm - 0.5 * tol, toc.distance_nm)
    best: list[Segment] | None = None
    warnings_before = list(ctx.warnings)
    for _ in range(MAX_TOD_ITERATIONS):
        ctx.warnings[:] = warnings_before
        if tod_nm > toc.distance_nm + 1e-9:
            cruise_segs, tod_state, _steps = enroute.until(tod_nm)
        else:
            cruise_segs, tod_state = [], State(toc.distance_nm, toc.altitude_ft, toc.weight_kg)
        descent_segs, end = descend(ctx, tod_state)
        error_nm = end.distance_nm - length_nm  # > 0: past the destination
        if -tol <= error_nm <= 1e-6:
            best = climb_segs + cruise_segs + descent_segs
            break
        if error_nm > 1e-6 and tod_state.distance_nm <= toc.distance_nm + 1e-9:
            ctx.warnings[:] = warnings_before
            raise _NoRoomToCruiseError
        tod_nm = max(tod_state.distance_nm - error_nm - 0.5 * tol, toc.distance_nm)
    if best is None:
        raise VnavError(
            f"{ctx.plan.source}: the top-of-descent iteration did not close on the destination "
            f"within {tol:g} nm after {MAX_TOD_ITERATIONS} passes"
        )
    _warn_skipped_steps(ctx, best)
    return best


def _warn_skipped_steps(ctx: FlightContext, segments: list[Segment]) -> None:
    """Warn about planned step climbs the flight did not fly (beyond its top of descent)."""
    flown = sum(
        1
        for a, b in itertools.pairwise(segments)
        if b.phase == "step_climb" and a.phase != "step_climb"
    )
    planned = [s for s in ctx.plan.step_climbs if s.at_nm > segments[0].start_nm]
    climb_end = next((s.end_nm for s in reversed(segments) if s.phase.startswith("climb")), 0.0)
    after_toc = [s for s in planned if s.at_nm > climb_end]
    for step in after_toc[flown:]:
        ctx.warn(
            f"step climb at {step.at_nm:g} nm skipped: it would not end before the top of descent"
        )


def _positions(
    route: Any, segments: list[Segment], length_nm: float
) -> tuple[list[float], list[float]]:
    """Lat/lon of every segment boundary, from the route (clamped to the route's ends)."""
    import numpy as np

    bounds = [segments[0].start_nm] + [s.end_nm for s in segments]
    d = np.clip(np.array(bounds), 0.0, length_nm)
    lats, lons = route.positions(d)
    return [float(v) for v in lats], [float(v) for v in lons]
