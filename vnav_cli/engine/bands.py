"""The band walker, the heart of the method (method.md 5.1-5.4 and 5.8), on arrays of flights.

A climb or descent between two altitudes is walked band by band, each 1,000 ft band looked up
in a table by its LOWER edge; a band only partly flown costs the fraction (A1 - A0) / 1000 of it
(paper eq. 7). The weight is updated after every band. Which bands a flight flies does not
depend on its weight, so they are laid out for all flights first; only the weight (and, with
an ISA profile, the deviation at the band's start) is carried from band to band.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from vnav_cli.engine.log import BAND, PHASE, SPEED_CHANGE, Log
from vnav_cli.engine.run import ALT_EPS_FT, BAND_FT, Run, ground_nm
from vnav_cli.engine.schedule import Schedule
from vnav_cli.engine.state import FlightState
from vnav_cli.pdb.table import Placed, Table
from vnav_cli.wind import ground_speed_kt

#: A walk that some flights of a batch do not fly (their climb or descent is over, or not
#: theirs: a step climb, a phase below the crossover) is walked by the others alone when they
#: are at most this share of a batch of at least COMPACT_MIN_FLIGHTS: a fifth of the work or
#: more saved pays for taking their inputs (Run.subset); a flight alone needs none of it.
COMPACT_SHARE = 0.8
COMPACT_MIN_FLIGHTS = 32


def _of_rows(values: Any, rows: np.ndarray) -> Any:
    """These flights' values of a per-flight array (a number is the same for all)."""
    return values[rows] if isinstance(values, np.ndarray) and values.ndim else values


def walk(
    run: Run,
    table: Table,
    phase: str,
    schedule: Schedule,
    speed: np.ndarray,
    state: FlightState,
    to_altitude_ft: np.ndarray,
    active: np.ndarray,
    log: Log,
    step: np.ndarray | int = -1,
) -> FlightState:
    """Climb or descend the active flights to `to_altitude_ft`; the others stay as they are."""
    alt0 = state.altitude_ft
    climbing = to_altitude_ft > alt0
    remaining = np.abs(to_altitude_ft - alt0)
    go = active & (remaining > ALT_EPS_FT)
    end_state = FlightState(
        state.distance_nm,
        np.where(active, to_altitude_ft, alt0),
        state.weight_kg,
        state.elapsed_s,
    )
    n_go = int(np.count_nonzero(go))
    if not n_go:
        return end_state
    if run.m >= COMPACT_MIN_FLIGHTS and n_go <= COMPACT_SHARE * run.m:
        # Walked by the flights that fly it alone: each flight's bands are the same, and so
        # are its figures (every one is computed flight by flight), at a fraction of the work.
        rows = np.flatnonzero(go)
        flown = walk(
            run.subset(rows),
            table,
            phase,
            schedule,
            _of_rows(speed, rows),
            state.take(rows),
            to_altitude_ft[rows],
            np.ones(n_go, dtype=bool),
            log.for_flights(rows),
            _of_rows(step, rows),
        )
        return end_state.put(rows, flown)
    lower0 = np.where(
        climbing,
        np.floor(alt0 / BAND_FT + 1e-9) * BAND_FT,
        np.ceil(alt0 / BAND_FT - 1e-9) * BAND_FT - BAND_FT,
    )
    n_bands = int(np.where(go, np.ceil(remaining / BAND_FT), 0.0).max()) + 1
    j = np.arange(n_bands, dtype=np.float64)[:, None]
    lowers = lower0 + np.where(climbing, BAND_FT, -BAND_FT) * j  # (bands, flights)
    ends = np.where(
        climbing, np.minimum(lowers + BAND_FT, to_altitude_ft), np.maximum(lowers, to_altitude_ft)
    )
    starts = np.concatenate([alt0[None, :], ends[:-1]])
    valid = go & np.where(
        climbing, to_altitude_ft - starts > ALT_EPS_FT, starts - to_altitude_ft > ALT_EPS_FT
    )
    # (0 for a band a flight does not fly: its fuel and distance are then exactly 0)
    fractions = np.where(valid, np.abs(ends - starts) / BAND_FT, 0.0)
    # (d and w are Python floats for a flight alone in still air: see `alone` below)
    d: Any = state.distance_nm
    w: Any = state.weight_kg
    e = state.elapsed_s
    # (rows of one block: one allocation, not nine)
    start_nm, start_w, isas, fuels, dists, grounds, winds, times, clocks = np.empty(
        (9, *starts.shape)
    )
    # In still air a band's time is computed from the log (assemble.with_times); in a wind it
    # is computed here, from the TAS the ground speed needed (by the same formula, band_time_s,
    # on the same TAS: tests/unit/test_batch_of_one.py costs still-air flights in windy batches
    # and alone), and through a weather field it is the clock's (FlightState.elapsed_s).
    times[:] = np.nan
    clocks[:] = np.nan
    used = int(np.count_nonzero(valid.any(axis=1)))  # valid is a prefix of the bands
    # What stays from band to band is placed in the grid once: the speed, the band altitudes
    # and, without an ISA profile, the deviation (axes: speed, weight, ISA, altitude). A single
    # flight takes the scalar kernel, which needs none of it.
    many = run.m > 1
    speed_at: Any = table.place(0, speed) if many else speed
    lowers_at = table.place(3, lowers[:used]) if many else lowers
    isa_at = table.place(2, run.isa_at(d, alt0, e)) if many and run.inputs.isa.constant else None
    calm, constant = run.inputs.wind.calm, run.inputs.isa.constant
    mids = 0.5 * (starts[:used] + ends[:used])
    # With one ISA deviation per flight, the deviation and, in a wind, each band's TAS at its
    # mid-altitude do not depend on where the band is flown: every band's is found at once.
    isa: Any = run.isa_at(d, alt0, e) if constant else isas[0]  # (else found at every band)
    tas_all = None if calm or not constant else schedule.tas_kt(speed, mids, isa)
    if constant:
        isas[:used] = isa
    # A flight alone in still air with one deviation: the same loop on Python floats, which
    # are the same IEEE doubles as a batch's arrays (and so the same figures), at a fraction of
    # the cost of arrays of one.
    alone = run.in_floats
    bands_at: Any = lowers_at
    parts: Any = fractions
    if alone:
        speed_at, isa = float(speed[0]), float(isa[0])
        bands_at, parts = lowers[:used, 0].tolist(), fractions[:used, 0].tolist()
        d, w = float(d[0]), float(w[0])
    if calm:  # in still air the ground distance is the air distance, and there is no wind
        grounds, winds[:used] = dists, 0.0
    # A wind the same everywhere (WindSampler.uniform): every band's ground speed is known
    # before the bands are flown, from its TAS; found at once (else band by band, in
    # Run.over_ground, which also fails a flight a wind leaves no ground speed).
    gs_all = None
    if not calm and tas_all is not None and run.inputs.wind.uniform:
        along = run.inputs.wind.along_kt
        gs_all = ground_speed_kt(tas_all, along, 0.0)
        if (valid[:used] & ~(gs_all > 0.0)).any():
            gs_all = None
        else:
            winds[:used] = along
    # Through a field, a flight that flies no band k is sampled where it was at the band
    # before (it has not moved): the field's last answer serves it (FieldAlong._at), and only
    # the flights that fly the band are sampled again. Its figures for the band are not used.
    held_ft = mids[0]
    for k in range(used):
        v = valid[k]
        if not constant:  # (a field: its mid-band temperature when the band begins)
            held_ft = mids[k] if k == 0 else np.where(v, mids[k], held_ft)
            isa = isas[k] = run.isa_at(d, held_ft, e)
        at: list[np.ndarray | Placed] = [
            speed_at,
            w,
            isa if isa_at is None else isa_at,
            bands_at[k],
        ]
        fuel, dist = run.lookup(table, at, v)
        fraction = parts[k]
        fuel = fuel * fraction
        dist = dist * fraction
        ground = dist
        if gs_all is not None and tas_all is not None:  # (both or neither)
            grounds[k] = ground = ground_nm(dist, gs_all[k], tas_all[k], v)
        elif not calm:  # the band's time at its mid-altitude TAS, over the ground
            mid = mids[k] if constant else held_ft
            tas = schedule.tas_kt(speed, mid, isa) if tas_all is None else tas_all[k]
            ground, winds[k] = run.over_ground(dist, tas, d, mid, v, e)
            grounds[k] = ground
            # (its TAS is at hand: assemble.with_times would find it again, by the same formula)
            times[k] = band_time_s(dist, tas)
            if e is not None:
                clocks[k] = e
                e = e + np.where(v, times[k], 0.0)
        start_nm[k], start_w[k], fuels[k], dists[k] = d, w, fuel, dist
        d = d + ground
        w = w - fuel
        run.check_weight(w, d, v)
    if gs_all is not None and tas_all is not None:
        times[:used] = band_time_s(dists[:used], tas_all)
    block = {
        "start_nm": start_nm[:used],
        "start_w": start_w[:used],
        "isa": isas[:used],
        "fuel": fuels[:used],
        "dist": dists[:used],
        "ground": grounds[:used],
        "wind": winds[:used],
    }
    log.add(
        valid[:used],
        phase=PHASE[phase],
        schedule=int(schedule),
        kind=BAND,
        step=step,
        speed0=speed,
        speed1=speed,
        start_nm=block["start_nm"],
        end_nm=block["start_nm"] + block["ground"],
        dist=block["dist"],
        wind=block["wind"],
        start_alt=starts[:used],
        end_alt=ends[:used],
        start_w=block["start_w"],
        fuel=block["fuel"],
        isa=block["isa"],
        time=times[:used],
        start_s=clocks[:used],
    )
    if alone:
        d, w = np.array([d]), np.array([w])
    return FlightState(d, end_state.altitude_ft, w, e)


def band_time_s(air_nm: np.ndarray, tas_kt: np.ndarray) -> np.ndarray:
    """The time of an air distance flown at a TAS (method.md 5.1 and 5.2; eq. 5 of section 2,
    distance over speed, on the air distance and TAS): a band's at its
    mid-altitude TAS, a speed change's at the mean of its initial and final TAS."""
    return air_nm / tas_kt * 3600.0


def part_flown(done_ft: np.ndarray, whole_ft: np.ndarray) -> np.ndarray:
    """The share of a speed change flown when a cruise altitude cuts it short (1 when not)."""
    return np.where(
        whole_ft > 0.0, np.clip(done_ft / np.where(whole_ft > 0.0, whole_ft, 1.0), 0.0, 1.0), 1.0
    )


def change_speed(
    run: Run,
    phase: str,
    state: FlightState,
    mask: np.ndarray,
    ias_kt: tuple[np.ndarray, np.ndarray],
    fuel_kg: np.ndarray,
    dist_nm: np.ndarray,
    altitude_ft: tuple[np.ndarray, np.ndarray],
    isa_dev_c: np.ndarray,
    log: Log,
) -> FlightState:
    """An acceleration or deceleration (a Climb acceleration or Deceleration row already
    scaled to the part flown) from ias_kt[0] at altitude_ft[0] to ias_kt[1] at altitude_ft[1]:
    logged, and applied to the flights in mask. Its time uses the mean of the initial and final
    TAS (method.md 5.2): in still air found from the log (assemble.with_times), in a wind here,
    where its ground distance needs that TAS."""
    d, w, e = state.distance_nm, state.weight_kg, state.elapsed_s
    ground_nm, wind = dist_nm, None
    time_s: float | np.ndarray = np.nan
    if not run.inputs.wind.calm:  # at the mean of the initial and final TAS, as its time
        ias = Schedule.IAS
        tas0 = ias.tas_kt(ias_kt[0], np.broadcast_to(altitude_ft[0], d.shape), isa_dev_c)
        tas1 = ias.tas_kt(ias_kt[1], np.broadcast_to(altitude_ft[1], d.shape), isa_dev_c)
        mid_ft = 0.5 * (altitude_ft[0] + altitude_ft[1])
        mean_tas = 0.5 * (tas0 + tas1)
        ground_nm, wind = run.over_ground(dist_nm, mean_tas, d, mid_ft, mask, e)
        time_s = band_time_s(dist_nm, mean_tas)  # (as assemble.with_times would find it)
        if e is not None:
            e = e + np.where(mask, time_s, 0.0)
    log.add(
        mask,
        phase=PHASE[phase],
        schedule=int(Schedule.IAS),
        kind=SPEED_CHANGE,
        speed0=ias_kt[0],
        speed1=ias_kt[1],
        start_nm=d,
        end_nm=d + ground_nm,
        dist=dist_nm,
        wind=0.0 if wind is None else wind,
        start_alt=altitude_ft[0],
        end_alt=altitude_ft[1],
        start_w=w,
        fuel=fuel_kg,
        isa=isa_dev_c,
        time=time_s,
        start_s=np.nan if e is None else e,
    )
    after = FlightState(d + ground_nm, np.broadcast_to(altitude_ft[1], d.shape), w - fuel_kg, e)
    run.check_weight(after.weight_kg, after.distance_nm, mask)
    return state.where(mask, after)
