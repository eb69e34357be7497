"""One cruise leg at Cruise Mach (or below its crossover at an IAS), on arrays, and the log of
a run of legs. method.md section 5 step 6; the legs and step climbs after the TOC are flown by
vnav_cli/engine/enroute.py.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.engine.log import CRUISE, PHASE, Log
from vnav_cli.engine.run import Run
from vnav_cli.engine.state import FlightState
from vnav_cli.pdb.table import Placed
from vnav_cli.wind import ground_speed_kt


def cruise_leg(
    run: Run,
    start: FlightState,
    end_nm: np.ndarray,
    mask: np.ndarray,
    mach: np.ndarray,
    tas_kt: np.ndarray | None = None,
    flow_estimate_kg_h: np.ndarray | None = None,
    placed: tuple[Placed, Placed | None, Placed] | None = None,
    gs_estimate_kt: np.ndarray | None = None,
    gs_kt: np.ndarray | None = None,
) -> tuple[dict[str, np.ndarray], FlightState]:
    """One cruise leg per flight in mask: fuel = fuel flow (mid-leg weight) x distance / TAS.

    `mach` is the Mach number flown (Run.cruise_speed at the leg's altitude). `tas_kt`, when
    given, is the leg's TAS (with one deviation per flight, the TAS at its altitude).
    `flow_estimate_kg_h` places the mid-leg weight: the flow of the leg before, else the flow
    at the start weight is looked up. Returns the leg's log columns (with its flow, "flow")
    and the states at its end. `placed`: the Mach, the deviation (None with a profile) and the
    altitude already placed in the cruise table's grid, for a run of legs. Through a field,
    `gs_estimate_kt` (the leg before's ground speed, "gs"; else the ground speed at mid-leg
    at a first guess of the time) places the time at mid-leg, where the field is taken.
    `gs_kt`: the leg's ground speed when it is known beforehand (a positive one, in a wind the
    same everywhere: WindSampler.uniform).
    """
    sampler, e = run.inputs.isa, start.elapsed_s
    if e is not None and not mask.all():
        # Through a field, a flight that does not fly this leg stays where it is: it is
        # sampled where it was at the leg before, and the field's last answer serves it
        # (FieldAlong._at). Its figures for the leg are not used.
        end_nm = np.where(mask, end_nm, start.distance_nm)
    dist = end_nm - start.distance_nm
    mid_e = None  # through a field: about when the flight is at mid-leg
    if e is not None:
        mid_nm = start.distance_nm + 0.5 * dist
        if gs_estimate_kt is None:  # the ground speed at mid-leg at a first guess of the time
            first_e = e + 0.5 * dist / atm.mach_to_tas_kt(mach, start.altitude_ft, 0.0) * 3600.0
            tas0 = atm.mach_to_tas_kt(
                mach, start.altitude_ft, sampler.at(mid_nm, start.altitude_ft, first_e)
            )
            gs0 = ground_speed_kt(tas0, *run.inputs.wind.at(mid_nm, start.altitude_ft, first_e))
            gs_estimate_kt = np.where(gs0 > 0.0, gs0, tas0)
        mid_e = e + 0.5 * dist / gs_estimate_kt * 3600.0
    # The deviation at mid-leg, for the same reason as the weight below (with one deviation
    # for the whole route it is that deviation).
    isa = (
        sampler.isa_dev_c[:, 0]
        if sampler.constant
        else sampler.at(start.distance_nm + 0.5 * dist, start.altitude_ft, mid_e)
    )
    if isinstance(start.weight_kg, float):  # a flight alone, on Python floats (Enroute._legs)
        isa = float(isa[0])
    w, alt = start.weight_kg, start.altitude_ft
    table = run.pdb.cruise_mach
    tas = atm.mach_to_tas_kt(mach, alt, isa) if tas_kt is None else tas_kt
    gs, wind = tas, None  # the leg's ground speed and wind, at mid-leg
    if gs_kt is not None:
        gs, wind = gs_kt, run.inputs.wind.along_kt
    elif not run.inputs.wind.calm:
        along, cross = run.inputs.wind.at(start.distance_nm + 0.5 * dist, alt, mid_e)
        gs, wind = ground_speed_kt(tas, along, cross), along
        run.check_ground_speed(gs, tas, along, cross, start.distance_nm, mask)
        # (a flight without a ground speed has failed: it flies on at its TAS, so that no NaN
        # reaches its time, weight or clock, nor anything computed from them)
        gs = np.where(gs > 0.0, gs, tas)
    time_s = dist / gs * 3600.0
    # Second order in the weight (method.md section 7): the flow at the mid-leg weight. The
    # paper's start-weight flow overestimates the fuel in proportion to the spacing; this
    # leaves an error of the spacing squared. The mid-leg weight needs only an estimate of
    # the burn: the previous leg's flow gives it as well as a lookup at the start would (the
    # two differ by the flow's change over one leg, a part in a thousand of half a leg's burn).
    at_mach, at_isa, at_alt = placed or (mach, None, alt)
    if flow_estimate_kg_h is None:
        (flow_estimate_kg_h,) = run.lookup(
            table, [at_mach, w, isa if at_isa is None else at_isa, at_alt], mask
        )
    # (held at the OEW, which a flight below it fails at the leg's end, so that it meets the
    # OEW error rather than the edge of the table's grid)
    mid_kg: Any = w - 0.5 * flow_estimate_kg_h * time_s / 3600.0
    # (max of floats is np.maximum's answer, NaN too, without numpy's cost for a flight alone)
    oew_kg = run.oew_kg
    mid_kg = max(mid_kg, oew_kg) if isinstance(mid_kg, float) else np.maximum(mid_kg, oew_kg)
    (ff_kg_h,) = run.lookup(
        table, [at_mach, mid_kg, isa if at_isa is None else at_isa, at_alt], mask
    )
    fuel = ff_kg_h * time_s / 3600.0
    cols = {
        "start_nm": start.distance_nm,
        "end_nm": end_nm,
        "dist": dist if gs is tas else dist * (tas / gs),  # the air distance
        "start_alt": alt,
        "start_w": w,
        "fuel": fuel,
        "isa": isa,
        "time": time_s,
        "flow": ff_kg_h,
        "gs": gs,
    }
    if e is not None:
        cols["start_s"] = e
    if wind is not None:  # (in still air the log's default, 0)
        cols["wind"] = wind
    if mask[0] if mask.size == 1 else mask.all():  # (every flight flies the leg, as a flight
        # alone does: no selection)
        end = FlightState(end_nm, alt, w - fuel, None if e is None else e + time_s)
    else:
        end = FlightState(
            np.where(mask, end_nm, start.distance_nm),
            alt,
            np.where(mask, w - fuel, w),
            None if e is None else np.where(mask, e + time_s, e),
        )
    run.check_weight(end.weight_kg, end.distance_nm, mask)
    return cols, end


def log_legs(
    log: Log,
    masks: list[np.ndarray],
    legs: list[dict[str, np.ndarray]],
    shown: list[tuple[np.ndarray, np.ndarray]],
) -> None:
    """Cruise legs flown one after the other (a mask, the columns and the speed shown, with
    its Schedule, of each), as one block."""
    if not masks:
        return
    many = len(masks) > 1
    # (np.array of the rows, each of the flights' shape: np.vstack makes each one 2-D first)
    mask = np.array(masks) if many else masks[0]
    # (a flight alone's legs are numbers: as rows of one flight, the shape of the mask)
    cols = {
        k: np.array([c[k] for c in legs]).reshape(mask.shape) if many else legs[0][k]
        for k in legs[0]
    }
    speed = np.array([s for s, _ in shown]) if many else shown[0][0]
    schedule = np.array([k for _, k in shown]) if many else shown[0][1]
    log.add(
        mask,
        phase=PHASE["cruise"],
        schedule=schedule,
        kind=CRUISE,
        speed0=speed,
        speed1=speed,
        end_alt=cols["start_alt"],
        **cols,
    )
