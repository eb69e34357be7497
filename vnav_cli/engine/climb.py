"""Climb: 250 kt to 10,000 ft, acceleration, IAS climb to the crossover, Mach climb to the TOC.

method.md section 5 steps 1-4.
"""

from __future__ import annotations

from vnav_cli import atmosphere as atm
from vnav_cli.engine.context import (
    FlightContext,
    State,
    speed_change_lookup,
    speed_label,
    walk_bands,
)
from vnav_cli.engine.result import Segment

START_ALTITUDE_FT = 2000.0
SPEED_LIMIT_ALTITUDE_FT = 10000.0


def climb(
    ctx: FlightContext, weight_kg: float, top_altitude_ft: float
) -> tuple[list[Segment], State]:
    """Climb from 2,000 ft at the origin to `top_altitude_ft`: the segments and the TOC state."""
    plan, pdb = ctx.plan, ctx.pdb
    segs: list[Segment] = []
    low_ias = min(plan.low_ias_kt, plan.climb_ias_kt)
    state = State(0.0, START_ALTITUDE_FT, weight_kg)
    state = walk_bands(
        ctx,
        pdb.climb_ias,
        "climb_ias_250",
        "ias",
        low_ias,
        state,
        min(SPEED_LIMIT_ALTITUDE_FT, top_altitude_ft),
        segs,
    )
    if top_altitude_ft <= SPEED_LIMIT_ALTITUDE_FT:
        return segs, state
    if plan.climb_ias_kt > low_ias:
        state = _accelerate(ctx, state, low_ias, plan.climb_ias_kt, top_altitude_ft, segs)
    crossover_ft = atm.crossover_altitude_ft(plan.climb_ias_kt, plan.climb_mach)
    if state.altitude_ft < crossover_ft:
        state = walk_bands(
            ctx,
            pdb.climb_ias,
            "climb_ias",
            "ias",
            plan.climb_ias_kt,
            state,
            min(crossover_ft, top_altitude_ft),
            segs,
        )
    if state.altitude_ft < top_altitude_ft:
        state = walk_bands(
            ctx, pdb.climb_mach, "climb_mach", "mach", plan.climb_mach, state, top_altitude_ft, segs
        )
    return segs, state


def _accelerate(
    ctx: FlightContext,
    state: State,
    from_ias_kt: float,
    to_ias_kt: float,
    top_altitude_ft: float,
    segs: list[Segment],
) -> State:
    """Accelerate at 10,000 ft from `from_ias_kt` to `to_ias_kt` (Climb acceleration table).

    The time uses the mean of the initial and final TAS (method.md 5.2).
    """
    isa = ctx.isa_at(state.distance_nm)
    delta = to_ias_kt - from_ias_kt
    fuel_kg, dist_nm, gain_ft = speed_change_lookup(
        ctx.pdb.climb_accel, state.weight_kg, from_ias_kt, state.altitude_ft, delta, isa
    )
    end_alt = min(state.altitude_ft + gain_ft, top_altitude_ft)
    tas0 = atm.ias_to_tas_kt(from_ias_kt, state.altitude_ft, isa)
    tas1 = atm.ias_to_tas_kt(to_ias_kt, end_alt, isa)
    time_s = dist_nm / (0.5 * (tas0 + tas1)) * 3600.0
    segs.append(
        Segment(
            phase="acceleration",
            start_nm=state.distance_nm,
            end_nm=state.distance_nm + dist_nm,
            start_altitude_ft=state.altitude_ft,
            end_altitude_ft=end_alt,
            start_tas_kt=tas0,
            end_tas_kt=tas1,
            speed=f"{speed_label('ias', from_ias_kt)}-{speed_label('ias', to_ias_kt)}",
            start_weight_kg=state.weight_kg,
            fuel_kg=fuel_kg,
            time_s=time_s,
            isa_dev_c=isa,
        )
    )
    return State(state.distance_nm + dist_nm, end_alt, state.weight_kg - fuel_kg)
