"""Results of the vectorised engine: phase boundaries positioned in one call, FlightResults built
from the arrays."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.engine.context import speed_label
from vnav_cli.engine.result import FlightResult, Phase, Totals

if TYPE_CHECKING:
    from vnav_cli.engine.vector_batch import _Batch, _PhaseAcc


def phase_positions(
    batch: _Batch, good: list[int], climb: dict[str, _PhaseAcc], final: dict[int, Any]
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Lat/lon of every phase boundary of the good flights, in one geodesic call."""
    from vnav_cli.route import positions_many

    bounds = []
    for i in good:
        _state, cruise, descent, _end, _drun = final[i]
        ends = [
            float(climb[n].values["end_nm"][i])
            for n in ("climb_ias_250", "acceleration", "climb_ias", "climb_mach")
            if climb[n].present[i]
        ]
        if cruise["present"]:
            ends.append(float(_state["d"]))
        ends += [v["end_nm"] for present, v in descent.values() if present]
        length = float(batch.routes[i].length_nm)
        bounds.append(np.clip(np.array([0.0, *ends]), 0.0, length))
    return positions_many([batch.routes[i] for i in good], bounds)


def assemble(
    batch: _Batch,
    i: int,
    climb: dict[str, _PhaseAcc],
    toc: dict[str, np.ndarray],
    final: dict[int, Any],
    positions: dict[int, tuple[np.ndarray, np.ndarray]],
) -> FlightResult:
    """Assemble one flight's FlightResult from the arrays."""
    plan = batch.plans[i]
    state, cruise, descent, end, drun = final[i]
    labels = {
        "climb_ias_250": speed_label("ias", batch.low_climb[i]),
        "acceleration": f"{speed_label('ias', batch.low_climb[i])}-"
        f"{speed_label('ias', batch.climb_ias[i])}",
        "climb_ias": speed_label("ias", batch.climb_ias[i]),
        "climb_mach": speed_label("mach", batch.climb_mach[i]),
        "cruise": speed_label("mach", batch.cruise_mach[i]),
        "descent_mach": speed_label("mach", batch.descent_mach[i]),
        "descent_ias": speed_label("ias", batch.descent_ias[i]),
        "deceleration": f"{speed_label('ias', batch.descent_ias[i])}-"
        f"{speed_label('ias', batch.low_descent[i])}",
        "descent_ias_250": speed_label("ias", batch.low_descent[i]),
    }
    rows: list[tuple[str, dict[str, float]]] = []
    for name in ("climb_ias_250", "acceleration", "climb_ias", "climb_mach"):
        acc = climb[name]
        if acc.present[i]:
            rows.append((name, {k: float(v[i]) for k, v in acc.values.items()}))
    toc_nm = rows[-1][1]["end_nm"] if rows else 0.0
    if cruise["present"]:
        tas = float(
            atm.mach_to_tas_kt(
                float(batch.cruise_mach[i]), float(toc["alt"][i]), float(batch.isa[i])
            )
        )
        rows.append(
            (
                "cruise",
                {
                    "start_nm": float(toc["d"][i]),
                    "end_nm": float(state["d"]),
                    "start_alt": float(toc["alt"][i]),
                    "end_alt": float(toc["alt"][i]),
                    "start_tas": tas,
                    "end_tas": tas,
                    "start_w": float(toc["w"][i]),
                    "end_w": float(state["w"]),
                    "fuel": float(cruise["fuel"]),
                    "time": float(cruise["time"]),
                    "nseg": float(cruise["nseg"]),
                },
            )
        )
    for name in ("descent_mach", "descent_ias", "deceleration", "descent_ias_250"):
        present, values = descent[name]
        if present:
            rows.append((name, values))
    lats, lons = positions[i]
    phases = tuple(
        Phase(
            phase=name,
            start_nm=v["start_nm"],
            end_nm=v["end_nm"],
            start_altitude_ft=v["start_alt"],
            end_altitude_ft=v["end_alt"],
            start_tas_kt=v["start_tas"],
            end_tas_kt=v["end_tas"],
            speed=labels[name],
            start_weight_kg=v["start_w"],
            end_weight_kg=v["end_w"],
            fuel_kg=v["fuel"],
            time_s=v["time"],
            n_segments=int(v["nseg"]),
            start_lat=float(lats[k]),
            start_lon=float(lons[k]),
            end_lat=float(lats[k + 1]),
            end_lon=float(lons[k + 1]),
        )
        for k, (name, v) in enumerate(rows)
    )
    fuel = float(cruise["run_fuel"]) + drun["fuel"]
    time_s = float(cruise["run_time"]) + drun["time"]
    first_descent = next(
        (p for p in phases if p.phase.startswith("descent") or p.phase == "deceleration"), None
    )
    totals = Totals(
        fuel_kg=fuel,
        time_min=time_s / 60.0,
        cost_kg=fuel + plan.cost_index_kg_h * time_s / 3600.0,
        distance_nm=end["d"] - 0.0,
        landing_weight_kg=end["w"],
        toc_nm=toc_nm,
        tod_nm=first_descent.start_nm if first_descent else end["d"],
    )
    return FlightResult(
        name=plan.name,
        aircraft=batch.pdb.aircraft.name,
        cruise_altitude_ft=float(batch.cruise_alt[i]),
        cost_index_kg_h=float(plan.cost_index_kg_h),
        segments=(),
        phases=phases,
        totals=totals,
        warnings=tuple(batch.warnings[i]),
    )
