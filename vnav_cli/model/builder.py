"""Build a vnav-pdb/1 Performance Database by integrating the OpenAP point-mass model.

Each row of a climb or descent table is one 1,000 ft band flown at constant IAS or Mach from the
row's start weight, integrated in altitude sub-steps with the weight decreasing as fuel burns
(maximum climb thrust in climb, idle in descent). Acceleration and deceleration rows are
integrated in IAS sub-steps with the excess power shared between speed and altitude. Cruise rows
are the fuel flow at thrust = drag. Every grid cell is integrated at once with numpy.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.model import physics as phy
from vnav_cli.pdb.format import encode_table, write_encoded_pdb
from vnav_cli.pdb.table import TABLE_SPECS, Table

ProgressFn = Callable[[str], None]

#: Rate of climb below which a climb band is beyond the aircraft's climb capability. The band is
#: still tabulated (the grid must be dense) at this minimum rate, with the fuel flow of the
#: thrust that rate needs (above maximum climb thrust, so that more weight still costs more),
#: and counted in `build:` so that a user can see how much of the grid lies outside the envelope.
MIN_ROC_FPM = 100.0
#: Same for descents: a band where idle thrust would not let the aircraft descend (never seen in
#: practice) is tabulated at this minimum rate of descent.
MIN_ROD_FPM = 100.0
#: Smallest rate of speed change while accelerating or decelerating (kt/s), same idea.
MIN_SPEED_RATE_KT_S = 0.05


#: Weights in the climb tables. Near the ceiling a band's fuel grows sharply as the weight
#: rises (the rate of climb tends to zero), so linear interpolation between weights overestimates
#: it; with 8 weights the A330-300's climbs came out up to 3 % high against the reference
#: simulation (docs/validation.md); with 22 the worst phase is within 0.5 %. (Weights bunched
#: towards MTOW were tried and did worse: the sample flights' weights are mid-range.)
CLIMB_WEIGHT_POINTS = 22
#: Weights in the cruise table. Level-flight fuel flow is convex in weight (induced drag grows
#: as its square), so linear interpolation between 8 weights put the cruise 0.04 % high against
#: the reference simulation whatever the waypoint spacing (B789 KSFO-PHNL: +9 kg of 22,159);
#: 22 weights cut that error about eightfold for a table of a few hundred kilobytes.
CRUISE_WEIGHT_POINTS = 22


@dataclass(frozen=True)
class BuildGrid:
    """The axis values of the tables to build."""

    ias_kt: tuple[float, ...]
    mach: tuple[float, ...]
    weight_kg: tuple[float, ...]
    climb_weight_kg: tuple[float, ...]  # denser: band fuel is convex in weight near the ceiling
    cruise_weight_kg: tuple[float, ...]  # denser: level-flight fuel flow is convex in weight
    isa_dev_c: tuple[float, ...]
    band_altitude_ft: tuple[float, ...]  # lower edges of the 1,000 ft bands
    cruise_altitude_ft: tuple[float, ...]
    accel_ias_kt: tuple[float, ...] = (
        220.0,
        230.0,
        240.0,
        250.0,
        260.0,
        270.0,
        280.0,
        290.0,
        300.0,
    )
    accel_altitude_ft: tuple[float, ...] = (8000.0, 10000.0, 12000.0)
    decel_ias_kt: tuple[float, ...] = tuple(float(v) for v in range(230, 360, 10))
    decel_altitude_ft: tuple[float, ...] = (8000.0, 10000.0, 12000.0)
    delta_ias_kt: tuple[float, ...] = tuple(float(v) for v in range(0, 130, 10))
    #: Cruise Mach numbers, from lower down than the climb and descent tables: a cruise below
    #: its crossover flies an IAS (vnav_cli/speeds.py), 250 kt at 3,000 ft being about M0.39.
    cruise_mach: tuple[float, ...] = ()


@dataclass
class BuildReport:
    """What a build did: counts of grid cells beyond the envelope, per table."""

    cells: dict[str, int] = field(default_factory=dict)
    beyond_envelope: dict[str, int] = field(default_factory=dict)


def default_grid(model: phy.Model) -> BuildGrid:
    """The grid vnav ships: IAS 220-340 kt, Mach 0.60-MMO (every 0.01 from M0.70; cruise from
    0.32), OEW-MTOW, ISA -20..+20 C, 2,000 ft up."""
    max_alt_ft = math.floor(model.ceiling_ft / 1000.0) * 1000.0
    # every 0.02 up to M0.70, then every 0.01: above the critical Mach (about M0.72 at a cruise
    # lift coefficient) the wave drag rises as (M - Mcr)^4, which linear interpolation over
    # 0.02 put a flight between two nodes up to 0.14 % high (A359 LFPG-KJFK at M0.85)
    machs = [round(0.60 + 0.02 * i, 2) for i in range(5)]
    machs += [
        round(0.70 + 0.01 * i, 2) for i in range(math.floor((model.mmo - 0.70) / 0.01 + 1e-9) + 1)
    ]
    machs = [m for m in machs if m <= model.mmo + 1e-9]  # (none above MMO, whatever it is)
    if not machs or machs[-1] < model.mmo - 1e-9:
        machs.append(round(model.mmo, 3))
    weights = np.linspace(model.oew_kg, model.mtow_kg, 8)
    climb_weights = np.linspace(model.oew_kg, model.mtow_kg, CLIMB_WEIGHT_POINTS)
    cruise_weights = np.linspace(model.oew_kg, model.mtow_kg, CRUISE_WEIGHT_POINTS)
    return BuildGrid(
        ias_kt=tuple(float(v) for v in range(220, 350, 10)),
        mach=tuple(machs),
        cruise_mach=tuple(round(0.32 + 0.04 * i, 2) for i in range(7)) + tuple(machs),
        weight_kg=tuple(float(round(w)) for w in weights),
        climb_weight_kg=tuple(float(round(w)) for w in climb_weights),
        cruise_weight_kg=tuple(float(round(w)) for w in cruise_weights),
        isa_dev_c=(-20.0, -10.0, 0.0, 10.0, 20.0),
        band_altitude_ft=tuple(float(a) for a in np.arange(2000.0, max_alt_ft, 1000.0)),
        cruise_altitude_ft=tuple(float(a) for a in np.arange(2000.0, max_alt_ft + 1.0, 1000.0)),
    )


def _band_table(
    model: phy.Model,
    name: str,
    schedule: str,
    speeds: tuple[float, ...],
    grid: BuildGrid,
    climbing: bool,
    report: BuildReport,
    substeps: int = 20,
) -> Table:
    """Integrate every 1,000 ft band of a climb or descent table at once (RK2 in altitude)."""
    weights = np.array(grid.climb_weight_kg if climbing else grid.weight_kg)
    spd, w0, isa, lower = np.meshgrid(
        np.array(speeds),
        weights,
        np.array(grid.isa_dev_c),
        np.array(grid.band_altitude_ft),
        indexing="ij",
    )
    thrust = "climb" if climbing else "idle"
    dh_ft = (1000.0 if climbing else -1000.0) / substeps
    h = lower.copy() if climbing else lower + 1000.0
    m = w0.copy()
    x_m = np.zeros_like(w0)
    slow = np.zeros(w0.shape, dtype=bool)

    def rates(mass: np.ndarray, alt: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        roc, tas, ff = phy.climb_rates(model, schedule, spd, mass, alt, isa, thrust)
        if climbing:
            limited = roc < MIN_ROC_FPM
            if limited.any():
                needed = phy.thrust_for_climb_n(model, schedule, spd, mass, alt, isa, MIN_ROC_FPM)
                tas = phy.tas_kt_at(schedule, spd, alt, isa)
                ff_needed = phy.fuel_flow_kg_s(model, needed, tas, alt, isa, "adapted")
                ff = np.where(limited, ff_needed, ff)
            roc = np.maximum(roc, MIN_ROC_FPM)
        else:
            limited = roc > -MIN_ROD_FPM
            roc = np.minimum(roc, -MIN_ROD_FPM)
        slow[...] |= limited
        return roc, tas, ff

    for _ in range(substeps):
        roc0, _tas0, ff0 = rates(m, h)
        dt0_s = dh_ft * 60.0 / roc0
        roc1, tas1, ff1 = rates(m - ff0 * dt0_s / 2, h + dh_ft / 2)
        dt_s = dh_ft * 60.0 / roc1
        v = tas1 * atm.KT_M_S
        vs = roc1 * phy.FPM_M_S
        x_m += np.sqrt(np.maximum(v * v - vs * vs, 0.0)) * dt_s
        m = m - ff1 * dt_s
        h = h + dh_ft
    report.cells[name] = int(w0.size)
    report.beyond_envelope[name] = int(slow.sum())
    axis0 = "ias_kt" if schedule == "ias" else "mach"
    return Table(
        name=name,
        axes=(axis0, "weight_kg", "isa_dev_c", "altitude_ft"),
        grids=(
            np.array(speeds),
            weights,
            np.array(grid.isa_dev_c),
            np.array(grid.band_altitude_ft),
        ),
        outputs=("fuel_kg", "distance_nm"),
        values={"fuel_kg": w0 - m, "distance_nm": x_m / atm.NM_M},
    )


def _speed_change(
    model: phy.Model,
    ias_start: np.ndarray,
    delta: np.ndarray,
    mass_start: np.ndarray,
    alt_start: np.ndarray,
    isa: np.ndarray,
    accelerating: bool,
    substeps: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Integrate an IAS change of `delta` kt (RK2 in IAS).

    Accelerating: forward in time from the start state, with climb thrust. Decelerating: the
    start state is the END of the deceleration and the integration runs backward in time (IAS
    rising), with idle thrust, so that the table can say where a deceleration must start to end
    at a given altitude. Returns fuel (kg), distance (m), |altitude change| (ft), time (s) and a
    mask of cells whose rate was limited.
    """
    thrust = "climb" if accelerating else "idle"
    sign = 1.0 if accelerating else -1.0  # forward time: +1; backward: -1
    d_ias = delta / substeps
    ias, h, m = ias_start.copy(), alt_start.copy(), mass_start.copy()
    x_m = np.zeros_like(m)
    t_s = np.zeros_like(m)
    slow = np.zeros(m.shape, dtype=bool)
    moving = delta > 0

    def rates(i: np.ndarray, mass: np.ndarray, alt: np.ndarray) -> tuple[np.ndarray, ...]:
        dias_dt, dh_dt, tas, ff = phy.speed_change_rates(model, i, mass, alt, isa, thrust)
        speed_rate = sign * dias_dt  # >0 when the aircraft changes speed the intended way
        slow[...] |= moving & (speed_rate < MIN_SPEED_RATE_KT_S)
        speed_rate = np.maximum(speed_rate, MIN_SPEED_RATE_KT_S)
        return speed_rate, dh_dt, tas, ff

    for _ in range(substeps):
        r0, dh0, _tas0, ff0 = rates(ias, m, h)
        dt0 = d_ias / r0
        # In backward time the altitude moves against dh/dt and the mass grows.
        r1, dh1, tas1, ff1 = rates(
            ias + d_ias / 2, m - sign * ff0 * dt0 / 2, h + sign * dh0 * dt0 / 2
        )
        dt = d_ias / r1
        h = h + sign * dh1 * dt
        m = m - sign * ff1 * dt
        v = tas1 * atm.KT_M_S
        vs = dh1 * 0.3048
        x_m += np.sqrt(np.maximum(v * v - vs * vs, 0.0)) * dt  # horizontal distance
        t_s += dt
        ias = ias + d_ias
    fuel = sign * (mass_start - m)
    return fuel, x_m, np.abs(h - alt_start), t_s, slow


def _accel_table(model: phy.Model, grid: BuildGrid, report: BuildReport) -> Table:
    """Climb acceleration: from (weight, IAS, altitude) by delta IAS, with climb thrust."""
    axes_vals = (
        grid.weight_kg,
        grid.accel_ias_kt,
        grid.accel_altitude_ft,
        grid.delta_ias_kt,
        grid.isa_dev_c,
    )
    w, ias0, alt, delta, isa = np.meshgrid(*[np.array(v) for v in axes_vals], indexing="ij")
    fuel, x_m, gain, _t, slow = _speed_change(model, ias0, delta, w, alt, isa, True, 40)
    report.cells["climb_accel"] = int(w.size)
    report.beyond_envelope["climb_accel"] = int(slow.sum())
    return Table(
        name="climb_accel",
        axes=("weight_kg", "ias_kt", "altitude_ft", "delta_ias_kt", "isa_dev_c"),
        grids=tuple(np.array(v) for v in axes_vals),
        outputs=("fuel_kg", "distance_nm", "altitude_gain_ft"),
        values={"fuel_kg": fuel, "distance_nm": x_m / atm.NM_M, "altitude_gain_ft": gain},
    )


def _decel_table(model: phy.Model, grid: BuildGrid, report: BuildReport) -> Table:
    """Descent deceleration from IAS by delta IAS that ENDS at the row's altitude, idle thrust."""
    axes_vals = (
        grid.weight_kg,
        grid.decel_ias_kt,
        grid.decel_altitude_ft,
        grid.delta_ias_kt,
        grid.isa_dev_c,
    )
    w, ias0, alt_end, delta, isa = np.meshgrid(*[np.array(v) for v in axes_vals], indexing="ij")
    ias_end = ias0 - delta
    # The row's weight is the weight at the START; integrate back from the end with the end
    # weight estimated from a first pass.
    fuel, *_ = _speed_change(model, ias_end, delta, w, alt_end, isa, False, 40)
    fuel, x_m, loss, _t, slow = _speed_change(
        model, ias_end, delta, w - fuel, alt_end, isa, False, 40
    )
    report.cells["descent_decel"] = int(w.size)
    report.beyond_envelope["descent_decel"] = int(slow.sum())
    return Table(
        name="descent_decel",
        axes=("weight_kg", "ias_kt", "altitude_ft", "delta_ias_kt", "isa_dev_c"),
        grids=tuple(np.array(v) for v in axes_vals),
        outputs=("fuel_kg", "distance_nm", "altitude_loss_ft"),
        values={"fuel_kg": fuel, "distance_nm": x_m / atm.NM_M, "altitude_loss_ft": loss},
    )


def _cruise_table(model: phy.Model, grid: BuildGrid, report: BuildReport) -> Table:
    """Cruise: fuel flow at thrust = drag, level flight."""
    axes_vals = (
        grid.cruise_mach or grid.mach,
        grid.cruise_weight_kg,
        grid.isa_dev_c,
        grid.cruise_altitude_ft,
    )
    mach, w, isa, alt = np.meshgrid(*[np.array(v) for v in axes_vals], indexing="ij")
    tas = atm.mach_to_tas_kt(mach, alt, isa)
    drag = phy.drag_n(model, w, tas, alt, isa)
    max_thrust = phy.max_climb_thrust_n(model, tas, alt, isa, 0.0)
    report.cells["cruise_mach"] = int(w.size)
    report.beyond_envelope["cruise_mach"] = int((drag > max_thrust).sum())
    ff_kg_h = phy.fuel_flow_kg_s(model, drag, tas, alt, isa, "cruise") * 3600.0
    return Table(
        name="cruise_mach",
        axes=("mach", "weight_kg", "isa_dev_c", "altitude_ft"),
        grids=tuple(np.array(v) for v in axes_vals),
        outputs=("fuel_flow_kg_h",),
        values={"fuel_flow_kg_h": ff_kg_h},
    )


def build_table(model: phy.Model, grid: BuildGrid, name: str, report: BuildReport) -> Table:
    """Integrate one of the seven sub-databases on `grid` (its cell counts go into `report`)."""
    if name in ("climb_ias", "descent_ias"):
        return _band_table(model, name, "ias", grid.ias_kt, grid, name == "climb_ias", report)
    if name in ("climb_mach", "descent_mach"):
        return _band_table(model, name, "mach", grid.mach, grid, name == "climb_mach", report)
    makers = {
        "climb_accel": _accel_table,
        "cruise_mach": _cruise_table,
        "descent_decel": _decel_table,
    }
    return makers[name](model, grid, report)


def build_tables(
    model: phy.Model, grid: BuildGrid, progress: ProgressFn | None = None
) -> tuple[dict[str, Table], BuildReport]:
    """Integrate all seven sub-databases on `grid`."""
    report = BuildReport()
    tables: dict[str, Table] = {}
    for name in TABLE_SPECS:
        if progress is not None:
            progress(name)
        tables[name] = build_table(model, grid, name, report)
    return tables, report


def aircraft_yaml(model: phy.Model, grid: BuildGrid, report: BuildReport) -> dict[str, Any]:
    """The aircraft.yaml mapping of a PDB built from OpenAP (with the fuel-planning figures) or
    from BADA (through pyBADA; without them: vnav_cli/model/fuel_figures.py needs OpenAP's
    take-off and approach data)."""
    mapping = _aircraft_yaml(model, grid, report)
    if not isinstance(model, phy.AircraftModel):
        return mapping
    from vnav_cli.model.fuel_figures import add_fuel_planning

    return add_fuel_planning(mapping, model)


def _aircraft_yaml(model: phy.Model, grid: BuildGrid, report: BuildReport) -> dict[str, Any]:
    from vnav_cli import __version__

    cruise_alt_ft = min(
        math.floor(model.typical_cruise_altitude_ft / 1000.0) * 1000.0,
        grid.cruise_altitude_ft[-1],
    )
    cruise_mach = min(round(model.typical_cruise_mach, 2), model.mmo)
    if isinstance(model, phy.AircraftModel):
        openap_version = _openap_version()
        source = (
            f"built by vnav {__version__} from OpenAP {openap_version} aircraft data "
            "(drag polar, wing, engine, fuel-flow model)"
        )
        license_ = (
            "GPL-3.0-only (derived from OpenAP's aircraft data, "
            "https://github.com/junzis/openap; see pdb/LICENSE)"
        )
        ias = 300.0 if model.vmo_kt >= 330 else 290.0
        defaults: dict[str, float] = {
            "climb_ias_kt": ias,
            "climb_mach": cruise_mach,
            "cruise_mach": cruise_mach,
            "cruise_altitude_ft": cruise_alt_ft,
            "descent_mach": cruise_mach,
            "descent_ias_kt": ias,
        }
        build_model = f"openap {openap_version}"
        thrust = (
            "maximum climb thrust in climb and acceleration, idle (7 % of take-off) "
            "in descent and deceleration, thrust = drag in cruise"
        )
        extra: dict[str, Any] = {
            "drag": (
                f"OpenAP's clean polar (CD0 {model.cd0:g}, k {model.k:g}) and wave drag "
                f"20 (M - Mcr)^4 above the Korn equation's critical Mach (kappa "
                f"{phy.KORN_KAPPA:g}, sweep {model.wing_sweep_deg:g} deg, t/c "
                f"{model.wing_tc:g}; Gur, Mason & Schetz 2010)"
            )
        }
    else:
        from vnav_cli.model import bada

        info = bada.provenance(model)
        source, license_, build_model, thrust = (
            info["source"],
            info["license"],
            info["model"],
            info["thrust"],
        )
        defaults = dict(info["defaults"])
        defaults["cruise_altitude_ft"] = min(defaults["cruise_altitude_ft"], cruise_alt_ft)
        extra = {"bada": info["bada"]}
    limits: dict[str, float] = {"mtow_kg": model.mtow_kg, "oew_kg": model.oew_kg}
    if model.mlw_kg is not None:
        limits["mlw_kg"] = model.mlw_kg
    limits.update(
        max_altitude_ft=float(grid.cruise_altitude_ft[-1]), vmo_kt=model.vmo_kt, mmo=model.mmo
    )
    return {
        "format": "vnav-pdb/1",
        "name": model.typecode,
        "description": model.description,
        "source": source,
        "license": license_,
        "limits": limits,
        "defaults": defaults,
        "build": {
            "model": build_model,
            "engine": model.engine,
            "thrust": thrust,
            "energy_share_accel": phy.ENERGY_SHARE_ACCEL,
            "min_rate_of_climb_fpm": MIN_ROC_FPM,
            **extra,
            "cells": dict(report.cells),
            "cells_beyond_envelope": dict(report.beyond_envelope),
        },
    }


#: Decimals kept when writing: far below the model's own accuracy, and it keeps the CSVs small.
OUTPUT_DECIMALS = {
    "fuel_kg": 4,
    "distance_nm": 5,
    "altitude_gain_ft": 2,
    "altitude_loss_ft": 2,
    "fuel_flow_kg_h": 3,
}


def rounded(table: Table) -> Table:
    """The table with its outputs rounded as written (OUTPUT_DECIMALS)."""
    return Table(
        name=table.name,
        axes=table.axes,
        grids=table.grids,
        outputs=table.outputs,
        values={k: np.round(v, OUTPUT_DECIMALS[k]) for k, v in table.values.items()},
    )


def _openap_version() -> str:
    from importlib.metadata import version

    return version("openap")


def build_pdb(
    typecode: str, out_dir: Path, progress: ProgressFn | None = None, compress: bool = False
) -> tuple[Path, BuildReport]:
    """Build the PDB of one OpenAP aircraft type into `out_dir` (tables gzipped if `compress`)."""
    model = phy.load_openap_model(typecode)
    grid = default_grid(model)
    tables, report = build_tables(model, grid, progress)
    if progress is not None:
        progress("writing")
    write_built_pdb(out_dir, model, grid, tables, report, compress)
    return out_dir, report


def write_built_pdb(
    out_dir: Path,
    model: phy.Model,
    grid: BuildGrid,
    tables: dict[str, Table],
    report: BuildReport,
    compress: bool,
) -> None:
    """Write the seven built tables, rounded, and their aircraft.yaml."""
    files = {name: encode_built_table(tables[name], compress) for name in TABLE_SPECS}
    write_built_files(out_dir, model, grid, files, report, compress)


def encode_built_table(table: Table, compress: bool) -> bytes:
    """A built table's file bytes: rounded as written (OUTPUT_DECIMALS), then encoded."""
    return encode_table(rounded(table), compress)


def write_built_files(
    out_dir: Path,
    model: phy.Model,
    grid: BuildGrid,
    files: dict[str, bytes],
    report: BuildReport,
    compress: bool,
) -> None:
    """Write the seven encode_built_table files, the holding table (from OpenAP's drag polar:
    not for a BADA model, vnav_cli/model/fuel_figures.py) and their aircraft.yaml."""
    if isinstance(model, phy.AircraftModel):
        from vnav_cli.model.fuel_figures import holding_table

        holding = holding_table(model, grid.weight_kg)
        files = {**files, "holding": encode_table(holding, compress)}
    write_encoded_pdb(out_dir, aircraft_yaml(model, grid, report), files, compress)
