"""Point-mass physics of the OpenAP aircraft model in ISA-correct conditions.

This is the one place where forces and fuel flow are computed. The PDB builder integrates these
functions band by band, and the reference simulation integrates them over a whole flight, so the
two see exactly the same aircraft.

Why we do not call OpenAP's own force functions directly (verified on OpenAP 2.6.2):
- its ISA deviation holds sea-level density fixed instead of pressure, so its `cas2tas` at
  dT = +10 C returns a *lower* TAS; vnav's atmosphere uses the pressure-altitude convention;
- `FuelFlow.enroute` does not cap thrust at the maximum, and `FuelFlow.idle` does not exist.
So vnav takes OpenAP's *data* (drag polar, wing area, engine parameters, fuel-flow curve) and
re-evaluates OpenAP's thrust model (Bartel & Young 2008, as coded in `openap/thrust.py`) with vnav's
atmosphere. Only `FuelFlow.at_thrust`, which depends on thrust alone, is called as it is.

All functions take and return numpy arrays (or floats) and broadcast.

The same power balance serves every aircraft model: the four force functions (`drag_n`,
`max_climb_thrust_n`, `idle_thrust_n`, `fuel_flow_kg_s`) evaluate OpenAP's model for an
`AircraftModel` and hand any other model (a `ForceModel`, e.g. BADA through pyBADA in
`vnav_cli/model/bada.py`) to its own methods of the same names.
"""

from __future__ import annotations

import math
import re
import warnings
from dataclasses import dataclass
from typing import Any, Literal, Protocol, runtime_checkable

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.errors import ModelError

FPM_M_S = 0.3048 / 60.0
#: Share of the excess power that goes into climbing while accelerating in climb, and into
#: descending while decelerating in descent (BADA 3 user manual, EUROCONTROL, section 3.5:
#: energy share factor 0.3 for acceleration in climb and deceleration in descent).
ENERGY_SHARE_ACCEL = 0.3
#: Idle thrust as a fraction of take-off thrust (OpenAP `Thrust.descent_idle`).
IDLE_THRUST_FRACTION = 0.07

Array = Any  # numpy array or float; numpy broadcasting does the rest

#: What the thrust is set to, for the fuel flow: maximum climb thrust, idle, thrust = drag in
#: level flight, or a thrust computed for a required rate of climb.
Rating = Literal["climb", "idle", "cruise", "adapted"]


@runtime_checkable
class ForceModel(Protocol):
    """An aircraft model other than OpenAP's: the forces and fuel flow as functions of state.

    Besides these methods it has the attributes of `AircraftModel` that the builder and the
    reference simulation read (typecode, description, limits, ceiling_ft, typical cruise).
    `geometric_rates` True: the model's rates of climb are geometric (BADA), so the pressure-
    altitude rate carries the factor (T - dT) / T, as BADA's ROCD equation does.
    """

    typecode: str
    vmo_kt: float
    ceiling_ft: float
    geometric_rates: bool

    def drag_n(
        self, mass_kg: Array, tas_kt: Array, altitude_ft: Array, isa_dev_c: Array
    ) -> Array: ...

    def max_climb_thrust_n(self, tas_kt: Array, altitude_ft: Array, isa_dev_c: Array) -> Array: ...

    def idle_thrust_n(self, tas_kt: Array, altitude_ft: Array, isa_dev_c: Array) -> Array: ...

    def fuel_flow_kg_s(
        self, thrust_n: Array, tas_kt: Array, altitude_ft: Array, isa_dev_c: Array, rating: Rating
    ) -> Array: ...


Model = Any  # AircraftModel or ForceModel


@dataclass(frozen=True)
class AircraftModel:
    """The OpenAP data of one aircraft type, in SI units, with the fuel-flow function attached."""

    typecode: str
    description: str
    mtow_kg: float
    oew_kg: float
    mlw_kg: float
    vmo_kt: float
    mmo: float
    ceiling_ft: float
    wing_area_m2: float
    cd0: float
    k: float
    n_engines: int
    engine: str
    bpr: float
    max_thrust_n: float  # per engine, static sea level
    cruise_thrust_n: float  # per engine, at the reference cruise condition
    ref_cruise_altitude_ft: float
    ref_cruise_mach: float
    typical_cruise_mach: float  # the aircraft's usual cruise Mach (OpenAP `cruise.mach`)
    typical_cruise_altitude_ft: float
    fuel_flow: Any  # openap.FuelFlow; its at_thrust(total thrust N) gives kg/s
    fuel_capacity_l: float | None = None  # usable fuel (OpenAP `mfc`, litres)
    #: The wing's quarter-chord sweep (deg) and thickness-to-chord ratio, for the wave drag
    #: (OpenAP's `wing.sweep` and `wing.t/c`; a type without t/c takes DEFAULT_TC).
    wing_sweep_deg: float = 25.0
    wing_tc: float = 0.12


def load_openap_model(typecode: str) -> AircraftModel:
    """Load the OpenAP model of an aircraft type (needs the optional extra `vnav-cli[model]`)."""
    try:
        import openap
        from openap import prop
    except ImportError as exc:
        raise ModelError("the aircraft model needs OpenAP: pip install 'vnav-cli[model]'") from exc
    try:
        # OpenAP warns (UserWarning) where it guesses (a synonym type, experimental wave drag):
        # vnav never builds on a guess, so such a warning is an error that names OpenAP. The
        # deprecation notices of the libraries under it say nothing about the model: hidden.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            warnings.simplefilter("ignore", FutureWarning)
            warnings.simplefilter("error", UserWarning)
            return _model_of(openap, prop, typecode)
    except Exception as exc:  # OpenAP raises bare RuntimeError/ValueError/KeyError/TypeError
        raise ModelError(_openap_problem(typecode, exc)) from None


#: What OpenAP appends to "not available"; vnav does not take synonyms, so it is left out.
_SYNONYM_HINT = re.compile(r"\s*Try to set `use_synonym=True`[^.]*\.?")


def _openap_problem(typecode: str, exc: Exception) -> str:
    """A one-line reason OpenAP cannot give a model, naming OpenAP and what it said."""
    said = _SYNONYM_HINT.sub("", str(exc)).strip().rstrip(".") or type(exc).__name__
    if isinstance(exc, Warning):
        said = f"OpenAP warned: {said}"
    elif isinstance(exc, TypeError | KeyError):  # a value missing from its data (None, no key)
        said = f"a value vnav needs is missing from OpenAP's data ({type(exc).__name__}: {said})"
    return (
        f"OpenAP has no complete model of aircraft {typecode!r}: {said}; vnav builds only from "
        "OpenAP's own data of a type, never a similar type's (see vnav pdb build --list)"
    )


def _model_of(openap: Any, prop: Any, typecode: str) -> AircraftModel:
    ac = prop.aircraft(typecode)
    thrust = openap.Thrust(typecode)
    drag = openap.Drag(typecode)
    fuel = openap.FuelFlow(typecode)
    eng_name = str(ac["engine"]["default"])
    return AircraftModel(
        typecode=typecode.upper(),
        description=f"{ac.get('aircraft', typecode)}, {eng_name} engines",
        mtow_kg=float(ac["mtow"]),
        oew_kg=float(ac["oew"]),
        mlw_kg=float(ac["mlw"]),
        vmo_kt=float(ac["vmo"]),
        mmo=float(ac["mmo"]),
        ceiling_ft=float(ac["ceiling"]) / 0.3048,
        wing_area_m2=float(ac["wing"]["area"]),
        cd0=float(drag.polar["clean"]["cd0"]),
        k=float(drag.polar["clean"]["k"]),
        n_engines=int(ac["engine"]["number"]),
        engine=eng_name,
        bpr=float(thrust.eng_bpr),
        max_thrust_n=float(thrust.eng_max_thrust),
        cruise_thrust_n=float(thrust.eng_cruise_thrust),
        ref_cruise_altitude_ft=float(thrust.cruise_alt),
        ref_cruise_mach=float(thrust.cruise_mach),
        typical_cruise_mach=float(ac["cruise"]["mach"]),
        typical_cruise_altitude_ft=float(ac["cruise"]["height"]) / 0.3048,
        fuel_flow=fuel,
        fuel_capacity_l=float(ac["mfc"]) if ac.get("mfc") else None,
        wing_sweep_deg=float(ac["wing"]["sweep"]),
        wing_tc=float(ac["wing"]["t/c"]) if ac["wing"].get("t/c") else DEFAULT_TC,
    )


#: Compressibility (wave) drag, as Gur, Mason & Schetz (2010), "Full-configuration drag
#: estimation", Journal of Aircraft 47(4), 1356-1367, eqs. 15, 17 and 18 (the model OpenAP
#: offers as `Drag(wave_drag=True)`): the Korn equation's drag-divergence Mach,
#: M_dd = kappa / cos L - (t/c) / cos^2 L - C_L / (10 cos^3 L), with kappa 0.95 for
#: supercritical sections; the critical Mach M_cr = M_dd - (0.1 / 80)^(1/3), where Lock's
#: rise dC_D/dM reaches 0.1; and above it C_Dw = 20 (M - M_cr)^4. OpenAP's parabolic polar alone
#: has no drag rise, so the fuel per mile fell up to MMO and every cost index flew MMO.
KORN_KAPPA = 0.95
LOCK_FACTOR = 20.0
CRITICAL_BELOW_DD = (0.1 / 80.0) ** (1.0 / 3.0)  # 0.108
#: The thickness-to-chord ratio of a type whose OpenAP data gives none (Obert 2009, as OpenAP).
DEFAULT_TC = 0.12


def wave_drag_coefficient(model: AircraftModel, mach: Array, cl: Array) -> Array:
    """C_Dw of the wing at a Mach number and lift coefficient (Gur et al. 2010, above)."""
    cos_sweep = math.cos(math.radians(model.wing_sweep_deg))
    m_dd = (
        KORN_KAPPA / cos_sweep
        - model.wing_tc / cos_sweep**2
        - np.asarray(cl) / (10.0 * cos_sweep**3)
    )
    beyond = np.maximum(np.asarray(mach) - (m_dd - CRITICAL_BELOW_DD), 0.0)
    return LOCK_FACTOR * beyond**4


def drag_n(
    model: Model,
    mass_kg: Array,
    tas_kt: Array,
    altitude_ft: Array,
    isa_dev_c: Array,
    cos_gamma: Array = 1.0,
) -> Array:
    """Clean-configuration drag: OpenAP's parabolic polar, lift = m g cos(gamma), and the
    wave drag of the Mach number (wave_drag_coefficient).

    Any other model's own drag (BADA's lift coefficient leaves out the flight-path angle)."""
    if not isinstance(model, AircraftModel):
        return model.drag_n(mass_kg, tas_kt, altitude_ft, isa_dev_c)
    altitude_ft = np.asarray(altitude_ft, dtype=float)
    isa_dev_c = np.asarray(isa_dev_c, dtype=float)
    v = np.asarray(tas_kt) * atm.KT_M_S
    rho = atm.density_kg_m3(altitude_ft, isa_dev_c)
    qs = 0.5 * rho * v * v * model.wing_area_m2
    cl = mass_kg * atm.G0_M_S2 * cos_gamma / qs
    mach = v / atm.speed_of_sound_m_s(altitude_ft, isa_dev_c)
    return qs * (model.cd0 + wave_drag_coefficient(model, mach, cl) + model.k * cl * cl)


def max_climb_thrust_n(
    model: Model, tas_kt: Array, altitude_ft: Array, isa_dev_c: Array, roc_fpm: Array
) -> Array:
    """Maximum climb thrust of all engines: OpenAP `Thrust.climb`, with vnav's atmosphere."""
    if not isinstance(model, AircraftModel):
        return model.max_climb_thrust_n(tas_kt, altitude_ft, isa_dev_c)
    alt = np.asarray(altitude_ft, dtype=float)
    isa = np.asarray(isa_dev_c, dtype=float)
    tas = np.maximum(10.0, np.asarray(tas_kt, dtype=float))
    roc = np.abs(np.asarray(roc_fpm, dtype=float))
    mach = atm.tas_to_mach(tas, alt, isa)
    vcas = atm.tas_to_ias_kt(tas, alt, isa)
    p = atm.pressure_pa(alt)
    p10 = atm.pressure_pa(10000.0)
    pcr = atm.pressure_pa(model.ref_cruise_altitude_ft)
    fcr = model.cruise_thrust_n * model.n_engines
    vcas_ref = atm.mach_to_ias_kt(model.ref_cruise_mach, model.ref_cruise_altitude_ft)
    mratio = mach / model.ref_cruise_mach
    vratio = vcas / vcas_ref
    # Bartel & Young (2008) eqs 15-19, fitted coefficients as in openap/thrust.py.
    d = -0.4204 * mratio + 1.0824
    ratio_seg3 = d * np.log(p / pcr) + mratio**-0.11
    a = vratio**-0.1
    n = 2.667e-05 * roc + 0.8633
    ratio_seg2 = a * (p / pcr) ** (-0.355 * vratio + n)
    f10 = fcr * a * (p10 / pcr) ** (-0.355 * vratio + n)
    m = -1.2043e-1 * vratio - 8.8889e-9 * roc**2 + 2.4444e-5 * roc + 4.7379e-1
    ratio_seg1 = m * (p / pcr) + (f10 / fcr - m * (p10 / pcr))
    ratio = np.where(alt > 30000, ratio_seg3, np.where(alt > 10000, ratio_seg2, ratio_seg1))
    return ratio * fcr


def takeoff_thrust_n(
    model: AircraftModel, tas_kt: Array, altitude_ft: Array, isa_dev_c: Array
) -> Array:
    """Take-off thrust of all engines at the given flight condition (OpenAP `Thrust.takeoff`).

    OpenAP evaluates the Mach number at sea level whatever the altitude; vnav uses the Mach
    number at the aircraft's real altitude and temperature.
    """
    alt = np.asarray(altitude_ft, dtype=float)
    mach = atm.tas_to_mach(np.asarray(tas_kt, dtype=float), alt, np.asarray(isa_dev_c, float))
    bpr = model.bpr
    g0 = 0.0606 * bpr + 0.6337
    dp = atm.pressure_pa(alt) / atm.P0_PA
    a = -0.4327 * dp**2 + 1.3855 * dp + 0.0472
    z = 0.9106 * dp**3 - 1.7736 * dp**2 + 1.8697 * dp
    x = 0.1377 * dp**3 - 0.4374 * dp**2 + 1.3003 * dp
    ratio = (
        a
        - 0.377 * (1 + bpr) / math.sqrt((1 + 0.82 * bpr) * g0) * z * mach
        + (0.23 + 0.19 * math.sqrt(bpr)) * x * mach**2
    )
    return ratio * model.max_thrust_n * model.n_engines


def idle_thrust_n(model: Model, tas_kt: Array, altitude_ft: Array, isa_dev_c: Array) -> Array:
    """Idle thrust in descent: 7 % of take-off thrust (OpenAP's approximation)."""
    if not isinstance(model, AircraftModel):
        return model.idle_thrust_n(tas_kt, altitude_ft, isa_dev_c)
    return IDLE_THRUST_FRACTION * takeoff_thrust_n(model, tas_kt, altitude_ft, isa_dev_c)


def fuel_flow_kg_s(
    model: Model,
    thrust_n: Array,
    tas_kt: Array = None,
    altitude_ft: Array = None,
    isa_dev_c: Array = None,
    rating: Rating = "climb",
) -> Array:
    """Fuel flow of all engines at a total net thrust (OpenAP `FuelFlow.at_thrust`, which
    depends on thrust alone); any other model's own, which may also depend on the flight
    condition and the rating."""
    if not isinstance(model, AircraftModel):
        return model.fuel_flow_kg_s(thrust_n, tas_kt, altitude_ft, isa_dev_c, rating)
    return np.asarray(model.fuel_flow.at_thrust(np.asarray(thrust_n, dtype=float)), dtype=float)


def pressure_rate_factor(model: Model, altitude_ft: Array, isa_dev_c: Array) -> Array:
    """dHp/dh: 1 for OpenAP (its rates are taken as pressure-altitude rates), (T - dT) / T for
    a model whose rates are geometric (BADA: T the real temperature, dT the ISA deviation)."""
    if not getattr(model, "geometric_rates", False):
        return 1.0
    t_k = atm.temperature_k(np.asarray(altitude_ft, dtype=float), np.asarray(isa_dev_c, float))
    return (t_k - np.asarray(isa_dev_c, dtype=float)) / t_k


def tas_kt_at(schedule: str, speed: Array, altitude_ft: Array, isa_dev_c: Array) -> Array:
    """TAS of a speed schedule: `"ias"` (speed in kt) or `"mach"` (speed a Mach number)."""
    if schedule == "ias":
        return atm.ias_to_tas_kt(speed, altitude_ft, isa_dev_c)
    if schedule == "mach":
        return atm.mach_to_tas_kt(speed, altitude_ft, isa_dev_c)
    raise ValueError(f"unknown speed schedule {schedule!r}")


def dtas_dh_per_ft(schedule: str, speed: Array, altitude_ft: Array, isa_dev_c: Array) -> Array:
    """d(TAS)/d(altitude) in kt per ft along a constant-IAS or constant-Mach schedule."""
    h = np.asarray(altitude_ft, dtype=float)
    step_ft = 10.0
    up = tas_kt_at(schedule, speed, h + step_ft, isa_dev_c)
    down = tas_kt_at(schedule, speed, h - step_ft, isa_dev_c)
    return (up - down) / (2 * step_ft)


def climb_rates(
    model: Model,
    schedule: str,
    speed: Array,
    mass_kg: Array,
    altitude_ft: Array,
    isa_dev_c: Array,
    thrust: str,
) -> tuple[Array, Array, Array]:
    """Rate of climb (ft/min, < 0 in descent), TAS (kt), fuel flow (kg/s) at constant IAS or Mach.

    Power balance (T - D) V = m g dh/dt + m V dV/dt with dV/dt = (dV/dh) dh/dt, so
    dh/dt = (T - D) V / (m g (1 + V/g dV/dh)). `thrust` is "climb" (maximum climb thrust,
    which itself depends on the rate of climb: two fixed-point passes) or "idle". For a model
    with geometric rates (BADA) dh is geometric and the pressure-altitude rate is f dh/dt,
    f = pressure_rate_factor: dHp/dt = f (T - D) V / (m g (1 + f V/g dV/dHp)), which is BADA's
    ROCD = (T - dT)/T (T - D) V ESF / (m g) (BADA 3 user manual, eq. 3.2-10 and section 3.2).
    """
    tas = tas_kt_at(schedule, speed, altitude_ft, isa_dev_c)
    v = tas * atm.KT_M_S
    f = pressure_rate_factor(model, altitude_ft, isa_dev_c)
    dv_dh = dtas_dh_per_ft(schedule, speed, altitude_ft, isa_dev_c) * atm.KT_M_S / 0.3048
    accel_factor = 1.0 + f * v / atm.G0_M_S2 * dv_dh
    roc_fpm: Array = np.full(np.shape(tas), 1500.0 if thrust == "climb" else -1500.0)
    for _ in range(3):
        sin_g = np.clip(roc_fpm * FPM_M_S / v, -0.5, 0.5)
        cos_g = np.sqrt(1.0 - sin_g * sin_g)
        if thrust == "climb":
            t_n = max_climb_thrust_n(model, tas, altitude_ft, isa_dev_c, roc_fpm)
        else:
            t_n = idle_thrust_n(model, tas, altitude_ft, isa_dev_c)
        d_n = drag_n(model, mass_kg, tas, altitude_ft, isa_dev_c, cos_g)
        roc_fpm = f * (t_n - d_n) * v / (mass_kg * atm.G0_M_S2 * accel_factor) / FPM_M_S
    rating: Rating = "climb" if thrust == "climb" else "idle"
    return roc_fpm, tas, fuel_flow_kg_s(model, t_n, tas, altitude_ft, isa_dev_c, rating)


def thrust_for_climb_n(
    model: Model,
    schedule: str,
    speed: Array,
    mass_kg: Array,
    altitude_ft: Array,
    isa_dev_c: Array,
    roc_fpm: Array,
) -> Array:
    """Thrust needed to climb at `roc_fpm` at constant IAS/Mach (the power balance solved for T)."""
    tas = tas_kt_at(schedule, speed, altitude_ft, isa_dev_c)
    v = tas * atm.KT_M_S
    f = pressure_rate_factor(model, altitude_ft, isa_dev_c)
    dv_dh = dtas_dh_per_ft(schedule, speed, altitude_ft, isa_dev_c) * atm.KT_M_S / 0.3048
    accel_factor = 1.0 + f * v / atm.G0_M_S2 * dv_dh
    sin_g = np.clip(roc_fpm * FPM_M_S / v, -0.5, 0.5)
    d_n = drag_n(model, mass_kg, tas, altitude_ft, isa_dev_c, np.sqrt(1.0 - sin_g * sin_g))
    return d_n + mass_kg * atm.G0_M_S2 * accel_factor * roc_fpm * FPM_M_S / (f * v)


def speed_change_rates(
    model: Model,
    ias_kt: Array,
    mass_kg: Array,
    altitude_ft: Array,
    isa_dev_c: Array,
    thrust: str,
) -> tuple[Array, Array, Array, Array]:
    """Rates while changing speed: d(IAS)/dt (kt/s), dh/dt (ft/s), TAS (kt), fuel flow (kg/s).

    The excess power (T - D) V is shared: ENERGY_SHARE_ACCEL of it goes into altitude, the rest
    into TAS. `thrust` is "climb" (acceleration in climb) or "idle" (deceleration in descent).
    """
    tas = atm.ias_to_tas_kt(ias_kt, altitude_ft, isa_dev_c)
    v = tas * atm.KT_M_S
    if thrust == "climb":
        t_n = max_climb_thrust_n(model, tas, altitude_ft, isa_dev_c, 1000.0)
    else:
        t_n = idle_thrust_n(model, tas, altitude_ft, isa_dev_c)
    d_n = drag_n(model, mass_kg, tas, altitude_ft, isa_dev_c)
    power_w = (t_n - d_n) * v
    f = pressure_rate_factor(model, altitude_ft, isa_dev_c)
    dh_dt_m_s = f * ENERGY_SHARE_ACCEL * power_w / (mass_kg * atm.G0_M_S2)
    dv_dt_m_s2 = (1.0 - ENERGY_SHARE_ACCEL) * power_w / (mass_kg * v)
    # TAS = f(IAS, h): dTAS/dt = f_ias dIAS/dt + f_h dh/dt, solved for dIAS/dt.
    f_ias = atm.ias_to_tas_kt(ias_kt + 0.5, altitude_ft, isa_dev_c) - atm.ias_to_tas_kt(
        ias_kt - 0.5, altitude_ft, isa_dev_c
    )
    f_h_kt_per_ft = dtas_dh_per_ft("ias", ias_kt, altitude_ft, isa_dev_c)
    dh_dt_ft_s = dh_dt_m_s / 0.3048
    dtas_dt_kt_s = dv_dt_m_s2 / atm.KT_M_S
    dias_dt = (dtas_dt_kt_s - f_h_kt_per_ft * dh_dt_ft_s) / f_ias
    rating: Rating = "climb" if thrust == "climb" else "idle"
    return dias_dt, dh_dt_ft_s, tas, fuel_flow_kg_s(model, t_n, tas, altitude_ft, isa_dev_c, rating)


def cruise_fuel_flow_kg_s(
    model: Model, mass_kg: Array, tas_kt: Array, altitude_ft: Array, isa_dev_c: Array
) -> Array:
    """Fuel flow in steady level flight, thrust = drag."""
    drag = drag_n(model, mass_kg, tas_kt, altitude_ft, isa_dev_c)
    return fuel_flow_kg_s(model, drag, tas_kt, altitude_ft, isa_dev_c, "cruise")
