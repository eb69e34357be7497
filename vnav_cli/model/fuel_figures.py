"""What fuel planning needs of the model beyond the seven tables (docs/pdb-format.md):

- the `lto:` section of aircraft.yaml: take-off and initial climb to 2,000 ft, and approach and
  landing from 2,000 ft, as fuel, time and distance at a few weights;
- the holding table (holding.csv): fuel flow and speed holding at each weight and altitude;
- the taxi fuel default and the tank capacity.

All figures are for a sea-level airport in ISA and still air, flown on the same OpenAP model as
the tables (vnav_cli/model/physics.py), with OpenAP's non-clean drag (flaps, gear) for the
configurations below 2,000 ft and OpenAP's WRAP kinematic model (Sun, Ellerbroek & Hoekstra,
"WRAP: An open-source kinematic aircraft performance model", Transportation Research Part C 98,
2019) for the speeds an aircraft of the type actually flies there.
"""

from __future__ import annotations

import functools
import math
from typing import Any

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.model import physics as phy
from vnav_cli.model.fuel_capacities import manufacturer_capacity
from vnav_cli.pdb.table import Table

#: Altitude where the PDB method starts and ends (ft): the LTO figures cover what is below it.
TOP_FT = 2000.0
#: Weights of the `lto:` section, from OEW to MTOW.
LTO_WEIGHT_POINTS = 5
#: Flap deflection (degrees, OpenAP `Drag.nonclean`) in the take-off and initial climb, and on
#: the final approach (with the gear down); typical take-off and landing settings of airliners.
TAKEOFF_FLAP_DEG = 15.0
APPROACH_FLAP_DEG = 30.0
#: Rolling friction coefficient on a dry paved runway (a textbook value: Anderson, Aircraft
#: Performance and Design, 1999, section 6.7: 0.02 to 0.05 for dry concrete; the low end).
ROLLING_FRICTION = 0.02
#: The glide path of the final approach (degrees): the standard ILS glide slope.
GLIDE_PATH_DEG = 3.0
#: The IAS at which the PDB's climb starts and its descent ends at 2,000 ft (method.md 5).
LOW_IAS_KT = 250.0
#: Holding altitudes of the holding table (ft): 1,500 ft above airports up to 18,500 ft.
HOLDING_ALTITUDES_FT = tuple(float(a) for a in range(0, 21000, 1000))
#: ICAO's maximum holding speeds (PANS-OPS, Doc 8168 Vol I, holding procedures): 230 kt IAS up
#: to 14,000 ft, 240 kt above it up to 20,000 ft.
MAX_HOLDING_IAS_KT = ((14000.0, 230.0), (20000.0, 240.0))
#: Taxi-out time of the taxi fuel default (min): half of the 26 min "taxi/ground idle" of
#: ICAO's reference landing and take-off cycle (Annex 16 Vol II), which holds taxi-out and
#: taxi-in together. An operator's own taxi times should replace it (plan key taxi_kg).
TAXI_OUT_MIN = 13.0
#: Fuel density of the tank capacity in kg (kg/L): the one Airbus' Aircraft Characteristics
#: documents convert usable fuel with (A320 AC, section 2-1-1: 0.785 kg/L).
FUEL_DENSITY_KG_L = 0.785
_MS_KT = 1.0 / atm.KT_M_S


@functools.cache
def _openap(typecode: str) -> tuple[Any, Any, dict[str, Any]]:
    """OpenAP's Drag, WRAP and engine data of a type (the `model` extra)."""
    import openap
    from openap import prop

    ac = prop.aircraft(typecode)
    return (
        openap.Drag(typecode),
        openap.WRAP(typecode, use_synonym=True),
        prop.engine(ac["engine"]["default"]),
    )


def _rho0() -> float:
    return float(atm.density_kg_m3(0.0, 0.0))


def _nonclean_drag_n(
    model: phy.AircraftModel, mass_kg: float, tas_kt: float, alt_ft: float, flap: float, gear: bool
) -> float:
    drag, _wrap, _engine = _openap(model.typecode)
    return float(drag.nonclean(mass_kg, tas_kt, alt_ft, flap, vs=0, landing_gear=gear))


def _speeds_kt(model: phy.AircraftModel) -> tuple[float, float, float]:
    """Lift-off speed (TAS), initial-climb IAS (about V2 + 10 kt), final-approach IAS (WRAP)."""
    _drag, wrap, _engine = _openap(model.typecode)
    return (
        float(wrap.takeoff_speed()["default"]) * _MS_KT,
        float(wrap.initclimb_vcas()["default"]) * _MS_KT,
        float(wrap.finalapp_vcas()["default"]) * _MS_KT,
    )


def takeoff(model: phy.AircraftModel, tow_kg: float) -> tuple[float, float, float]:
    """Fuel (kg), time (s) and distance (nm) from brake release to 2,000 ft at 250 kt.

    Ground roll at take-off thrust to the lift-off speed; climb at the initial-climb IAS at
    take-off thrust (flaps at TAKEOFF_FLAP_DEG, gear up) to 2,000 ft; then a level acceleration
    to 250 kt at maximum climb thrust, clean, where the PDB's climb begins.
    """
    v_lof_kt, v_climb_kt, _ = _speeds_kt(model)
    m, t, x_m, v = tow_kg, 0.0, 0.0, 0.0
    dt = 0.5
    while v < v_lof_kt:  # ground roll
        thrust = float(phy.takeoff_thrust_n(model, max(v, 1.0), 0.0, 0.0))
        # On the ground the wing carries (almost) nothing: parasite and configuration drag only
        # (a 1 kg "mass" leaves the polar's lift-dependent part out), friction on the weight.
        drag = _nonclean_drag_n(model, 1.0, max(v, 1.0), 0.0, TAKEOFF_FLAP_DEG, True)
        accel = (thrust - drag - ROLLING_FRICTION * m * atm.G0_M_S2) / m
        m -= float(phy.fuel_flow_kg_s(model, thrust)) * dt
        x_m += v * atm.KT_M_S * dt
        v += accel * dt * _MS_KT
        t += dt
    h, dh = 0.0, 50.0
    while h < TOP_FT:  # initial climb at constant IAS, take-off thrust
        mid = h + dh / 2
        tas = float(atm.ias_to_tas_kt(v_climb_kt, mid, 0.0))
        thrust = float(phy.takeoff_thrust_n(model, tas, mid, 0.0))
        drag = _nonclean_drag_n(model, m, tas, mid, TAKEOFF_FLAP_DEG, False)
        roc_m_s = max((thrust - drag) * tas * atm.KT_M_S / (m * atm.G0_M_S2), 0.5)
        step_s = dh * 0.3048 / roc_m_s
        m -= float(phy.fuel_flow_kg_s(model, thrust)) * step_s
        x_m += tas * atm.KT_M_S * step_s
        t += step_s
        h += dh
    ias, dt = v_climb_kt, 1.0
    while ias < LOW_IAS_KT:  # level acceleration to 250 kt, clean
        tas = float(atm.ias_to_tas_kt(ias, TOP_FT, 0.0))
        thrust = float(phy.max_climb_thrust_n(model, tas, TOP_FT, 0.0, 0.0))
        drag = float(phy.drag_n(model, m, tas, TOP_FT, 0.0))
        accel_kt_s = max((thrust - drag) / m * _MS_KT, 0.05)
        tas_next = tas + accel_kt_s * dt
        ias = float(atm.tas_to_ias_kt(tas_next, TOP_FT, 0.0))
        m -= float(phy.fuel_flow_kg_s(model, thrust)) * dt
        x_m += (tas + tas_next) / 2 * atm.KT_M_S * dt
        t += dt
    return tow_kg - m, t, x_m / atm.NM_M


def approach(model: phy.AircraftModel, weight_kg: float) -> tuple[float, float, float]:
    """Fuel (kg), time (s) and distance (nm) from 2,000 ft at 250 kt to touchdown.

    A level deceleration at idle thrust, clean, from 250 kt to the final-approach IAS; then the
    final approach at that IAS on a 3 degree glide path (flaps at APPROACH_FLAP_DEG, gear down)
    at the thrust the path needs (drag less the weight's component along it; idle at least).
    """
    _, _, v_app_kt = _speeds_kt(model)
    m, t, x_m = weight_kg, 0.0, 0.0
    ias, dt = LOW_IAS_KT, 1.0
    while ias > v_app_kt:  # level deceleration at idle
        tas = float(atm.ias_to_tas_kt(ias, TOP_FT, 0.0))
        thrust = float(phy.idle_thrust_n(model, tas, TOP_FT, 0.0))
        drag = float(phy.drag_n(model, m, tas, TOP_FT, 0.0))
        decel_kt_s = max((drag - thrust) / m * _MS_KT, 0.05)
        tas_next = tas - decel_kt_s * dt
        ias = float(atm.tas_to_ias_kt(tas_next, TOP_FT, 0.0))
        m -= float(phy.fuel_flow_kg_s(model, thrust)) * dt
        x_m += (tas + tas_next) / 2 * atm.KT_M_S * dt
        t += dt
    gamma = math.radians(GLIDE_PATH_DEG)
    h, dh = TOP_FT, 50.0
    while h > 0.0:  # the glide path at constant IAS
        mid = h - dh / 2
        tas = float(atm.ias_to_tas_kt(v_app_kt, mid, 0.0))
        drag = _nonclean_drag_n(model, m, tas, mid, APPROACH_FLAP_DEG, True)
        needed = drag - m * atm.G0_M_S2 * math.sin(gamma)
        thrust = max(needed, float(phy.idle_thrust_n(model, tas, mid, 0.0)))
        step_m = dh * 0.3048 / math.tan(gamma)
        step_s = step_m / (tas * atm.KT_M_S * math.cos(gamma))
        m -= float(phy.fuel_flow_kg_s(model, thrust)) * step_s
        x_m += step_m
        t += step_s
        h -= dh
    return weight_kg - m, t, x_m / atm.NM_M


def lto_section(model: phy.AircraftModel) -> dict[str, list[float]]:
    """The `lto:` section of aircraft.yaml: take-off and approach figures at LTO_WEIGHT_POINTS
    weights from OEW to MTOW (the take-off's weight is the take-off weight, the approach's the
    weight at 2,000 ft)."""
    weights = [float(round(w)) for w in np.linspace(model.oew_kg, model.mtow_kg, LTO_WEIGHT_POINTS)]
    up = [takeoff(model, w) for w in weights]
    down = [approach(model, w) for w in weights]
    r = functools.partial(round, ndigits=2)
    return {
        "weight_kg": weights,
        "takeoff_fuel_kg": [r(f) for f, _, _ in up],
        "takeoff_time_s": [r(s) for _, s, _ in up],
        "takeoff_distance_nm": [r(d) for _, _, d in up],
        "approach_fuel_kg": [r(f) for f, _, _ in down],
        "approach_time_s": [r(s) for _, s, _ in down],
        "approach_distance_nm": [r(d) for _, _, d in down],
    }


def holding_ias_kt(model: phy.AircraftModel, mass_kg: Any, altitude_ft: Any) -> Any:
    """The holding speed: the minimum-drag speed (a jet's maximum-endurance speed), capped by
    ICAO's maximum holding speed at that altitude."""
    cl_md = math.sqrt(model.cd0 / model.k)
    eas_m_s = np.sqrt(2.0 * mass_kg * atm.G0_M_S2 / (_rho0() * model.wing_area_m2 * cl_md))
    alt = np.asarray(altitude_ft, dtype=float)
    tas_kt = eas_m_s * _MS_KT / np.sqrt(atm.density_kg_m3(alt, 0.0) / _rho0())
    ias = atm.tas_to_ias_kt(tas_kt, alt, 0.0)
    (low_ft, low_kt), (_high_ft, high_kt) = MAX_HOLDING_IAS_KT
    return np.minimum(ias, np.where(alt <= low_ft, low_kt, high_kt))


def holding_table(model: phy.AircraftModel, weights_kg: tuple[float, ...]) -> Table:
    """holding.csv: level flight at the holding speed, thrust = drag, ISA."""
    w, alt = np.meshgrid(np.array(weights_kg), np.array(HOLDING_ALTITUDES_FT), indexing="ij")
    ias = holding_ias_kt(model, w, alt)
    tas = atm.ias_to_tas_kt(ias, alt, 0.0)
    ff = phy.fuel_flow_kg_s(model, phy.drag_n(model, w, tas, alt, 0.0)) * 3600.0
    return Table(
        name="holding",
        axes=("weight_kg", "altitude_ft"),
        grids=(np.array(weights_kg), np.array(HOLDING_ALTITUDES_FT)),
        outputs=("fuel_flow_kg_h", "ias_kt"),
        values={"fuel_flow_kg_h": np.round(ff, 3), "ias_kt": np.round(ias, 2)},
    )


def taxi_kg(model: phy.AircraftModel) -> float:
    """The taxi fuel default: every engine at the ICAO Engine Emissions Databank's idle fuel
    flow (OpenAP's `ff_idl`) for TAXI_OUT_MIN."""
    _drag, _wrap, engine = _openap(model.typecode)
    return round(float(engine["ff_idl"]) * model.n_engines * TAXI_OUT_MIN * 60.0, 1)


def fuel_capacity_l(model: phy.AircraftModel) -> tuple[float | None, str]:
    """The usable fuel capacity in litres and where it comes from: the manufacturer's standard
    figure where vnav_cli/model/fuel_capacities.py has it, else OpenAP's `mfc`."""
    found = manufacturer_capacity(model.typecode, model.engine)
    if found is not None:
        return found.litres, found.source
    return model.fuel_capacity_l, "OpenAP mfc"


def fuel_capacity_kg(model: phy.AircraftModel) -> float | None:
    """The usable fuel capacity in kg: fuel_capacity_l at FUEL_DENSITY_KG_L."""
    litres, _source = fuel_capacity_l(model)
    if litres is None:
        return None
    return float(round(litres * FUEL_DENSITY_KG_L))


def fuel_planning_yaml(model: phy.AircraftModel) -> dict[str, Any]:
    """What the fuel-planning figures add to aircraft.yaml: limits, defaults, lto, build notes."""
    capacity = fuel_capacity_kg(model)
    litres, source = fuel_capacity_l(model)
    return {
        "limits": {} if capacity is None else {"fuel_capacity_kg": capacity},
        "defaults": {"taxi_kg": taxi_kg(model)},
        "lto": lto_section(model),
        "build_notes": {
            "lto": "sea-level airport, ISA, still air: take-off thrust to the lift-off and "
            f"initial-climb speeds of OpenAP WRAP (flaps {TAKEOFF_FLAP_DEG:g}), level "
            "acceleration to 250 kt at 2,000 ft; level deceleration at idle to WRAP's final-"
            f"approach speed, {GLIDE_PATH_DEG:g} degree glide path (flaps "
            f"{APPROACH_FLAP_DEG:g}, gear down)",
            "holding": "minimum-drag speed capped at ICAO's maximum holding speeds, thrust = drag",
            "taxi": f"{TAXI_OUT_MIN:g} min at the ICAO databank's idle fuel flow",
            "fuel_capacity": f"{source} {litres} L at {FUEL_DENSITY_KG_L} kg/L"
            if source == "OpenAP mfc"
            else f"{litres} L at {FUEL_DENSITY_KG_L} kg/L: {source}",
        },
    }


def add_fuel_planning(doc: dict[str, Any], model: phy.AircraftModel) -> dict[str, Any]:
    """aircraft.yaml's mapping with the fuel-planning figures written in (any older ones
    replaced), every other key as it was."""
    figures = fuel_planning_yaml(model)
    out = dict(doc)
    out["limits"] = {**dict(doc.get("limits") or {}), **figures["limits"]}
    out["defaults"] = {**dict(doc.get("defaults") or {}), **figures["defaults"]}
    out["lto"] = figures["lto"]
    out["build"] = {**dict(doc.get("build") or {}), "fuel_planning": figures["build_notes"]}
    return out


def write_fuel_planning(folder: Any, model: phy.AircraftModel, compress: bool) -> None:
    """Write the fuel-planning figures into an existing PDB folder: aircraft.yaml's sections
    and holding.csv (gzipped when `compress`); the seven tables are not touched."""
    from pathlib import Path

    from vnav_cli.outputs import OutputError, reason, show, write_whole
    from vnav_cli.pdb.aircraft import _YAML_RULES, AIRCRAFT_FILE
    from vnav_cli.pdb.compressed import write_table_file
    from vnav_cli.pdb.format import aircraft_yaml_text, encode_table, read_aircraft_yaml
    from vnav_cli.safe_yaml import compose, plain

    folder = Path(folder)
    read_aircraft_yaml(folder)  # refuse an invalid PDB before writing anything into it
    file = folder / AIRCRAFT_FILE
    root = compose(file.read_text(encoding="utf-8"), str(file), _YAML_RULES)
    doc = plain(root) if root is not None else {}
    new = add_fuel_planning(doc, model)
    holding = holding_table(model, _holding_weights(model))
    text = aircraft_yaml_text(new)
    # (each file whole or not at all: a full disk or a Ctrl-C leaves the PDB as it was, or
    # with its new holding table and its aircraft.yaml as it was, both valid)
    try:
        write_table_file(folder, "holding", encode_table(holding, compress), compress)
        write_whole(file, text.encode("utf-8"))
    except OSError as exc:
        raise OutputError(
            f"{show(folder)}: cannot write the fuel-planning figures: {reason(exc)}"
        ) from None


def _holding_weights(model: phy.AircraftModel) -> tuple[float, ...]:
    """The holding table's weights: the builder's cruise-table weights, OEW to MTOW."""
    return tuple(float(round(w)) for w in np.linspace(model.oew_kg, model.mtow_kg, 8))
