"""Descent: Mach descent to the crossover, IAS descent, deceleration to 250 kt at 10,000 ft, 250 kt
descent to 2,000 ft. method.md section 5 step 8.
"""

from __future__ import annotations

from vnav_cli import atmosphere as atm
from vnav_cli.engine.climb import SPEED_LIMIT_ALTITUDE_FT, START_ALTITUDE_FT
from vnav_cli.engine.context import (
    FlightContext,
    State,
    speed_change_lookup,
    speed_label,
    walk_bands,
)
from vnav_cli.engine.result import Segment

END_ALTITUDE_FT = START_ALTITUDE_FT


def descend(ctx: FlightContext, tod: State) -> tuple[list[Segment], State]:
    """Descend from the top of descent to 2,000 ft; returns the segments and the end state."""
    plan, pdb = ctx.plan, ctx.pdb
    segs: list[Segment] = []
    state = tod
    low_ias = min(plan.low_ias_kt, plan.descent_ias_kt)
    if state.altitude_ft > SPEED_LIMIT_ALTITUDE_FT:
        crossover_ft = atm.crossover_altitude_ft(plan.descent_ias_kt, plan.descent_mach)
        if state.altitude_ft > crossover_ft:
            state = walk_bands(
                ctx,
                pdb.descent_mach,
                "descent_mach",
                "mach",
                plan.descent_mach,
                state,
                max(crossover_ft, SPEED_LIMIT_ALTITUDE_FT),
                segs,
            )
        if plan.descent_ias_kt > low_ias:
            state = _descend_and_decelerate(ctx, state, plan.descent_ias_kt, low_ias, segs)
        else:
            state = walk_bands(
                ctx,
                pdb.descent_ias,
                "descent_ias",
                "ias",
                plan.descent_ias_kt,
                state,
                SPEED_LIMIT_ALTITUDE_FT,
                segs,
            )
    state = walk_bands(
        ctx, pdb.descent_ias, "descent_ias_250", "ias", low_ias, state, END_ALTITUDE_FT, segs
    )
    return segs, state


def _descend_and_decelerate(
    ctx: FlightContext, state: State, from_ias_kt: float, to_ias_kt: float, segs: list[Segment]
) -> State:
    """IAS descent down to where the deceleration starts, then the deceleration to 10,000 ft.

    The Deceleration table gives the altitude lost while slowing down for a deceleration that
    ENDS at 10,000 ft; its fuel and distance are looked up with the weight at its start.
    """
    pdb = ctx.pdb
    delta = from_ias_kt - to_ias_kt
    isa = ctx.isa_at(state.distance_nm)
    # The altitude lost while decelerating hardly depends on the weight (for a fixed share of
    # the energy it does not at all), so the weight at the top of the IAS descent places it.
    _f, _d, loss_ft = speed_change_lookup(
        pdb.descent_decel, state.weight_kg, from_ias_kt, SPEED_LIMIT_ALTITUDE_FT, delta, isa
    )
    start_alt = min(SPEED_LIMIT_ALTITUDE_FT + loss_ft, state.altitude_ft)
    ias_state = walk_bands(
        ctx, pdb.descent_ias, "descent_ias", "ias", from_ias_kt, state, start_alt, segs
    )
    weight_at_decel = ias_state.weight_kg
    isa = ctx.isa_at(ias_state.distance_nm)
    fuel_kg, dist_nm, _loss = speed_change_lookup(
        pdb.descent_decel, weight_at_decel, from_ias_kt, SPEED_LIMIT_ALTITUDE_FT, delta, isa
    )
    tas0 = atm.ias_to_tas_kt(from_ias_kt, start_alt, isa)
    tas1 = atm.ias_to_tas_kt(to_ias_kt, SPEED_LIMIT_ALTITUDE_FT, isa)
    time_s = dist_nm / (0.5 * (tas0 + tas1)) * 3600.0
    segs.append(
        Segment(
            phase="deceleration",
            start_nm=ias_state.distance_nm,
            end_nm=ias_state.distance_nm + dist_nm,
            start_altitude_ft=start_alt,
            end_altitude_ft=SPEED_LIMIT_ALTITUDE_FT,
            start_tas_kt=tas0,
            end_tas_kt=tas1,
            speed=f"{speed_label('ias', from_ias_kt)}-{speed_label('ias', to_ias_kt)}",
            start_weight_kg=weight_at_decel,
            fuel_kg=fuel_kg,
            time_s=time_s,
            isa_dev_c=isa,
        )
    )
    return State(
        ias_state.distance_nm + dist_nm, SPEED_LIMIT_ALTITUDE_FT, weight_at_decel - fuel_kg
    )
