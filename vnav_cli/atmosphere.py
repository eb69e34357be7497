"""ISA atmosphere with a temperature deviation, and the airspeed conversions built on it.

What: the International Standard Atmosphere (ICAO Doc 7488, identical to the US Standard
Atmosphere 1976 below 20 km) for the troposphere (lapse rate 0.0065 K/m up to 11,000 m) and the
isothermal lower stratosphere (216.65 K from 11,000 m to 20,000 m), with the constants of that
standard. On top of it: speed of sound, impact pressure and the IAS/TAS/Mach conversions.

Why the pressure-altitude convention: an aircraft flies a pressure altitude (its altimeter is set
to 1013.25 hPa), so pressure is a function of altitude alone and an ISA deviation dT only changes
the temperature, T = T_isa(h) + dT. Density (p / R T) and speed of sound (sqrt(gamma R T)) follow
the real temperature, so at a given IAS or Mach a warmer day gives a *higher* TAS. (Holding
sea-level density fixed instead, as some models do, gets the sign of that effect wrong.)

The speed conversions are the compressible, subsonic pitot relations of Murrieta-Mendoza & Botez,
"Vertical navigation trajectory optimization algorithm for a commercial aircraft",
IMECE2014-37568, eqs 2-4: impact pressure from IAS at sea-level conditions, then TAS (or Mach)
from that impact pressure at the static pressure and temperature of the altitude. IAS is taken
to be CAS (no instrument or position error). They are valid below Mach 1.

Altitudes are pressure altitudes in feet, valid from -2,000 ft to 20,000 m (65,616.8 ft); outside
that range, or for NaN, negative or infinite speeds, AtmosphereError is raised. Every public
function takes Python floats or numpy arrays (broadcasting): floats in give a float out, through
a `math`-only path fast enough for the costing engine's inner loops; arrays in give an ndarray.
"""

from __future__ import annotations

import math
from typing import NoReturn, overload

import numpy as np
import numpy.typing as npt

from vnav_cli.errors import AtmosphereError

# --- ISA constants (ICAO Doc 7488, 3rd ed.; US Standard Atmosphere 1976) -------------------------
GAMMA = 1.4
R_J_KG_K = 287.05287
G0_M_S2 = 9.80665
P0_PA = 101325.0
T0_K = 288.15
LAPSE_K_M = 0.0065
TROPOPAUSE_M = 11000.0
T_TROPOPAUSE_K = 216.65
MAX_ALTITUDE_M = 20000.0

# --- Unit conversions (exact by definition) ------------------------------------------------------
FT_M = 0.3048
KT_M_S = 1852.0 / 3600.0
NM_M = 1852.0

# --- Derived constants ---------------------------------------------------------------------------
A0_M_S = math.sqrt(GAMMA * R_J_KG_K * T0_K)  # sea-level speed of sound, ~340.294 m/s
A0_KT = A0_M_S / KT_M_S  # ~661.479 kt
TROPOPAUSE_FT = TROPOPAUSE_M / FT_M  # ~36,089.2 ft
MIN_ALTITUDE_FT = -2000.0
MAX_ALTITUDE_FT = MAX_ALTITUDE_M / FT_M  # ~65,616.8 ft

_P_EXP = G0_M_S2 / (LAPSE_K_M * R_J_KG_K)  # troposphere: p/p0 = (T/T0)^(g0/(L R)), ~5.2559
_INV_P_EXP = 1.0 / _P_EXP
_STRAT_SCALE_M = R_J_KG_K * T_TROPOPAUSE_K / G0_M_S2  # stratosphere scale height, ~6341.6 m
P_TROPOPAUSE_PA = P0_PA * (T_TROPOPAUSE_K / T0_K) ** _P_EXP  # ~22,632.06 Pa
_HALF_GM1 = (GAMMA - 1.0) / 2.0  # 0.2
_Q_EXP = GAMMA / (GAMMA - 1.0)  # 3.5
_INV_Q_EXP = (GAMMA - 1.0) / GAMMA  # 2/7
_TWO_OVER_GM1 = 2.0 / (GAMMA - 1.0)  # 5
_INF = math.inf


def _p_scalar(h_m: float) -> float:
    """Static pressure (Pa) at a geopotential pressure altitude in metres, no range check."""
    if h_m <= TROPOPAUSE_M:
        return P0_PA * (1.0 - LAPSE_K_M * h_m / T0_K) ** _P_EXP
    return P_TROPOPAUSE_PA * math.exp((TROPOPAUSE_M - h_m) / _STRAT_SCALE_M)


def _t_p_scalar(h_m: float, isa_dev_c: float) -> tuple[float, float]:
    """(temperature K, static pressure Pa) at a geopotential pressure altitude in metres with
    an ISA deviation, the temperature checked: the atmosphere of the scalar speed conversions
    (the reference simulation's; its pressure is _p_scalar's to within rounding)."""
    if h_m <= TROPOPAUSE_M:
        t_isa = T0_K - LAPSE_K_M * h_m
        p = P0_PA * (t_isa / T0_K) ** _P_EXP
    else:
        t_isa = T_TROPOPAUSE_K
        p = P_TROPOPAUSE_PA * math.exp((TROPOPAUSE_M - h_m) / _STRAT_SCALE_M)
    t = t_isa + isa_dev_c
    if not 0.0 < t < _INF:
        _raise_temperature(isa_dev_c, t)
    return t, p


P_MIN_PA = _p_scalar(MAX_ALTITUDE_M)  # pressure at 20,000 m, ~5474.9 Pa
P_MAX_PA = _p_scalar(MIN_ALTITUDE_FT * FT_M)  # pressure at -2,000 ft, ~108,866 Pa

FloatArray = npt.NDArray[np.float64]
ArrayIn = npt.ArrayLike


# --- Errors --------------------------------------------------------------------------------------
def _first_bad(values: FloatArray, bad: npt.NDArray[np.bool_]) -> float:
    """The first offending value of an array check, for the error message."""
    return float(values[bad].flat[0])


def _raise_altitude(altitude_ft: float) -> NoReturn:
    """Raise the error for an altitude outside the model's range."""
    raise AtmosphereError(
        f"altitude {altitude_ft:g} ft is outside the atmosphere model's range "
        f"{MIN_ALTITUDE_FT:g} to {MAX_ALTITUDE_FT:.1f} ft (pressure altitude, ISA up to 20 km)"
    )


def _raise_speed(name: str, value: float) -> NoReturn:
    """Raise the error for a negative, infinite or NaN speed or Mach number."""
    unit = "" if name == "Mach" else " kt"
    raise AtmosphereError(f"{name} {value:g}{unit} is not valid: it must be a finite number >= 0")


def _raise_temperature(isa_dev_c: float, t_k: float) -> NoReturn:
    """Raise the error for an ISA deviation that gives a non-physical temperature."""
    raise AtmosphereError(
        f"ISA deviation {isa_dev_c:g} C gives a temperature of {t_k:g} K: it must give a finite "
        "temperature above 0 K"
    )


def _raise_pressure(pressure_pa: float) -> NoReturn:
    """Raise the error for a pressure outside the model's range."""
    raise AtmosphereError(
        f"pressure {pressure_pa:g} Pa is outside the atmosphere model's range {P_MIN_PA:.1f} to "
        f"{P_MAX_PA:.1f} Pa ({MIN_ALTITUDE_FT:g} to {MAX_ALTITUDE_FT:.1f} ft)"
    )


# --- Array helpers -------------------------------------------------------------------------------
def _altitude_m_array(altitude_ft: ArrayIn) -> FloatArray:
    """Checked altitudes (ft) as an array of metres."""
    h = np.asarray(altitude_ft, dtype=np.float64)
    bad = ~((h >= MIN_ALTITUDE_FT) & (h <= MAX_ALTITUDE_FT))
    if bad.any():
        _raise_altitude(_first_bad(h, bad))
    return h * FT_M


def _speed_array(value: ArrayIn, name: str) -> FloatArray:
    """Checked non-negative, finite speeds or Mach numbers as an array."""
    v = np.asarray(value, dtype=np.float64)
    bad = ~((v >= 0.0) & (v < _INF))
    if bad.any():
        _raise_speed(name, _first_bad(v, bad))
    return v


def _t_isa_array(h_m: FloatArray) -> FloatArray:
    """ISA temperature (K) at altitudes in metres."""
    return np.where(h_m <= TROPOPAUSE_M, T0_K - LAPSE_K_M * h_m, T_TROPOPAUSE_K)


def _p_array(h_m: FloatArray) -> FloatArray:
    """Static pressure (Pa) at altitudes in metres."""
    return np.where(
        h_m <= TROPOPAUSE_M,
        P0_PA * (1.0 - LAPSE_K_M * h_m / T0_K) ** _P_EXP,
        P_TROPOPAUSE_PA * np.exp((TROPOPAUSE_M - h_m) / _STRAT_SCALE_M),
    )


def _t_array(h_m: FloatArray, isa_dev_c: ArrayIn) -> FloatArray:
    """Checked real temperature (K) at altitudes in metres with an ISA deviation."""
    dev = np.asarray(isa_dev_c, dtype=np.float64)
    t = _t_isa_array(h_m) + dev
    bad = ~((t > 0.0) & (t < _INF))
    if bad.any():
        dev_b = np.broadcast_to(dev, t.shape)
        _raise_temperature(_first_bad(dev_b, bad), _first_bad(t, bad))
    return t


def _qc_from_ias_array(ias_kt: FloatArray) -> FloatArray:
    """Impact pressure (Pa) of an array of IAS (kt)."""
    r = ias_kt / A0_KT
    return P0_PA * ((1.0 + _HALF_GM1 * r * r) ** _Q_EXP - 1.0)


def _ias_from_qc_array(qc_pa: FloatArray) -> FloatArray:
    """IAS (kt) of an array of impact pressures (Pa)."""
    return A0_KT * np.sqrt(_TWO_OVER_GM1 * ((qc_pa / P0_PA + 1.0) ** _INV_Q_EXP - 1.0))


def _mach_from_qc_array(qc_pa: FloatArray, p_pa: FloatArray) -> FloatArray:
    """Mach number of arrays of impact and static pressure (Pa)."""
    return np.sqrt(_TWO_OVER_GM1 * ((qc_pa / p_pa + 1.0) ** _INV_Q_EXP - 1.0))


def _qc_from_mach_array(mach: FloatArray, p_pa: FloatArray) -> FloatArray:
    """Impact pressure (Pa) of arrays of Mach number and static pressure (Pa)."""
    return p_pa * ((1.0 + _HALF_GM1 * mach * mach) ** _Q_EXP - 1.0)


def _pressure_altitude_ft_array(p: FloatArray) -> FloatArray:
    """Pressure altitude (ft) of an array of pressures (Pa), no range check."""
    safe = np.where(p > 0.0, p, 1.0)
    h_m = np.where(
        safe >= P_TROPOPAUSE_PA,
        T0_K / LAPSE_K_M * (1.0 - (safe / P0_PA) ** _INV_P_EXP),
        TROPOPAUSE_M + _STRAT_SCALE_M * np.log(P_TROPOPAUSE_PA / safe),
    )
    return np.asarray(h_m / FT_M)


# --- Temperature, pressure, density, speed of sound ----------------------------------------------
@overload
def temperature_isa_k(altitude_ft: float) -> float: ...
@overload
def temperature_isa_k(altitude_ft: ArrayIn) -> FloatArray: ...
def temperature_isa_k(altitude_ft: ArrayIn) -> float | FloatArray:
    """ISA temperature (K) at a pressure altitude (ft)."""
    if isinstance(altitude_ft, (float, int)):
        if not MIN_ALTITUDE_FT <= altitude_ft <= MAX_ALTITUDE_FT:
            _raise_altitude(altitude_ft)
        h_m = altitude_ft * FT_M
        return T0_K - LAPSE_K_M * h_m if h_m <= TROPOPAUSE_M else T_TROPOPAUSE_K
    return np.asarray(_t_isa_array(_altitude_m_array(altitude_ft)))


@overload
def temperature_k(altitude_ft: float, isa_dev_c: float = 0.0) -> float: ...
@overload
def temperature_k(altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> FloatArray: ...
def temperature_k(altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> float | FloatArray:
    """Real temperature (K), ISA plus the deviation, at a pressure altitude (ft)."""
    if isinstance(altitude_ft, (float, int)) and isinstance(isa_dev_c, (float, int)):
        if not MIN_ALTITUDE_FT <= altitude_ft <= MAX_ALTITUDE_FT:
            _raise_altitude(altitude_ft)
        h_m = altitude_ft * FT_M
        t = (T0_K - LAPSE_K_M * h_m if h_m <= TROPOPAUSE_M else T_TROPOPAUSE_K) + isa_dev_c
        if not 0.0 < t < _INF:
            _raise_temperature(isa_dev_c, t)
        return t
    return np.asarray(_t_array(_altitude_m_array(altitude_ft), isa_dev_c))


@overload
def pressure_pa(altitude_ft: float) -> float: ...
@overload
def pressure_pa(altitude_ft: ArrayIn) -> FloatArray: ...
def pressure_pa(altitude_ft: ArrayIn) -> float | FloatArray:
    """Static pressure (Pa) at a pressure altitude (ft); independent of the ISA deviation."""
    if isinstance(altitude_ft, (float, int)):
        if not MIN_ALTITUDE_FT <= altitude_ft <= MAX_ALTITUDE_FT:
            _raise_altitude(altitude_ft)
        return _p_scalar(altitude_ft * FT_M)
    return np.asarray(_p_array(_altitude_m_array(altitude_ft)))


@overload
def density_kg_m3(altitude_ft: float, isa_dev_c: float = 0.0) -> float: ...
@overload
def density_kg_m3(altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> FloatArray: ...
def density_kg_m3(altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> float | FloatArray:
    """Air density (kg/m3), p / (R T), at a pressure altitude (ft) with an ISA deviation."""
    if isinstance(altitude_ft, (float, int)) and isinstance(isa_dev_c, (float, int)):
        return pressure_pa(altitude_ft) / (R_J_KG_K * temperature_k(altitude_ft, isa_dev_c))
    h_m = _altitude_m_array(altitude_ft)
    return np.asarray(_p_array(h_m) / (R_J_KG_K * _t_array(h_m, isa_dev_c)))


@overload
def speed_of_sound_m_s(altitude_ft: float, isa_dev_c: float = 0.0) -> float: ...
@overload
def speed_of_sound_m_s(altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> FloatArray: ...
def speed_of_sound_m_s(altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> float | FloatArray:
    """Speed of sound (m/s), sqrt(gamma R T) at the real temperature."""
    if isinstance(altitude_ft, (float, int)) and isinstance(isa_dev_c, (float, int)):
        return math.sqrt(GAMMA * R_J_KG_K * temperature_k(altitude_ft, isa_dev_c))
    t = _t_array(_altitude_m_array(altitude_ft), isa_dev_c)
    return np.asarray(np.sqrt(GAMMA * R_J_KG_K * t))


@overload
def speed_of_sound_kt(altitude_ft: float, isa_dev_c: float = 0.0) -> float: ...
@overload
def speed_of_sound_kt(altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> FloatArray: ...
def speed_of_sound_kt(altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> float | FloatArray:
    """Speed of sound (kt), sqrt(gamma R T) at the real temperature."""
    if isinstance(altitude_ft, (float, int)) and isinstance(isa_dev_c, (float, int)):
        return math.sqrt(GAMMA * R_J_KG_K * temperature_k(altitude_ft, isa_dev_c)) / KT_M_S
    t = _t_array(_altitude_m_array(altitude_ft), isa_dev_c)
    return np.asarray(np.sqrt(GAMMA * R_J_KG_K * t) / KT_M_S)


# --- Airspeed conversions (Murrieta-Mendoza & Botez, IMECE2014-37568, eqs 2-4) -------------------
@overload
def impact_pressure_pa(ias_kt: float) -> float: ...
@overload
def impact_pressure_pa(ias_kt: ArrayIn) -> FloatArray: ...
def impact_pressure_pa(ias_kt: ArrayIn) -> float | FloatArray:
    """Impact pressure qc (Pa) of an IAS (kt), from the sea-level pitot relation."""
    if isinstance(ias_kt, (float, int)):
        if not 0.0 <= ias_kt < _INF:
            _raise_speed("IAS", ias_kt)
        r = ias_kt / A0_KT
        return P0_PA * ((1.0 + _HALF_GM1 * r * r) ** _Q_EXP - 1.0)
    return np.asarray(_qc_from_ias_array(_speed_array(ias_kt, "IAS")))


@overload
def ias_to_tas_kt(ias_kt: float, altitude_ft: float, isa_dev_c: float = 0.0) -> float: ...
@overload
def ias_to_tas_kt(
    ias_kt: ArrayIn, altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0
) -> FloatArray: ...
def ias_to_tas_kt(
    ias_kt: ArrayIn, altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0
) -> float | FloatArray:
    """TAS (kt) of an IAS (kt) at a pressure altitude (ft) with an ISA deviation (C)."""
    if (
        isinstance(ias_kt, (float, int))
        and isinstance(altitude_ft, (float, int))
        and isinstance(isa_dev_c, (float, int))
    ):
        if not MIN_ALTITUDE_FT <= altitude_ft <= MAX_ALTITUDE_FT:
            _raise_altitude(altitude_ft)
        if not 0.0 <= ias_kt < _INF:
            _raise_speed("IAS", ias_kt)
        t, p = _t_p_scalar(altitude_ft * FT_M, isa_dev_c)
        r = ias_kt / A0_KT
        qc = P0_PA * ((1.0 + _HALF_GM1 * r * r) ** _Q_EXP - 1.0)
        return A0_KT * math.sqrt(t / T0_K * _TWO_OVER_GM1 * ((qc / p + 1.0) ** _INV_Q_EXP - 1.0))
    ias = _speed_array(ias_kt, "IAS")
    h_m_a = _altitude_m_array(altitude_ft)
    t_a = _t_array(h_m_a, isa_dev_c)
    mach = _mach_from_qc_array(_qc_from_ias_array(ias), _p_array(h_m_a))
    return np.asarray(mach * np.sqrt(GAMMA * R_J_KG_K * t_a) / KT_M_S)


@overload
def tas_to_ias_kt(tas_kt: float, altitude_ft: float, isa_dev_c: float = 0.0) -> float: ...
@overload
def tas_to_ias_kt(
    tas_kt: ArrayIn, altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0
) -> FloatArray: ...
def tas_to_ias_kt(
    tas_kt: ArrayIn, altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0
) -> float | FloatArray:
    """IAS (kt) of a TAS (kt) at a pressure altitude (ft) with an ISA deviation (C)."""
    if (
        isinstance(tas_kt, (float, int))
        and isinstance(altitude_ft, (float, int))
        and isinstance(isa_dev_c, (float, int))
    ):
        if not MIN_ALTITUDE_FT <= altitude_ft <= MAX_ALTITUDE_FT:
            _raise_altitude(altitude_ft)
        if not 0.0 <= tas_kt < _INF:
            _raise_speed("TAS", tas_kt)
        t, p = _t_p_scalar(altitude_ft * FT_M, isa_dev_c)
        m2 = tas_kt * tas_kt * T0_K / (A0_KT * A0_KT * t)  # Mach squared
        qc = p * ((1.0 + _HALF_GM1 * m2) ** _Q_EXP - 1.0)
        return A0_KT * math.sqrt(_TWO_OVER_GM1 * ((qc / P0_PA + 1.0) ** _INV_Q_EXP - 1.0))
    tas = _speed_array(tas_kt, "TAS")
    h_m_a = _altitude_m_array(altitude_ft)
    t_a = _t_array(h_m_a, isa_dev_c)
    mach = tas * KT_M_S / np.sqrt(GAMMA * R_J_KG_K * t_a)
    return np.asarray(_ias_from_qc_array(_qc_from_mach_array(mach, _p_array(h_m_a))))


@overload
def mach_to_tas_kt(mach: float, altitude_ft: float, isa_dev_c: float = 0.0) -> float: ...
@overload
def mach_to_tas_kt(mach: ArrayIn, altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> FloatArray: ...
def mach_to_tas_kt(
    mach: ArrayIn, altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0
) -> float | FloatArray:
    """TAS (kt) of a Mach number at a pressure altitude (ft) with an ISA deviation (C)."""
    if (
        isinstance(mach, (float, int))
        and isinstance(altitude_ft, (float, int))
        and isinstance(isa_dev_c, (float, int))
    ):
        if not 0.0 <= mach < _INF:
            _raise_speed("Mach", mach)
        return mach * math.sqrt(GAMMA * R_J_KG_K * temperature_k(altitude_ft, isa_dev_c)) / KT_M_S
    m = _speed_array(mach, "Mach")
    t = _t_array(_altitude_m_array(altitude_ft), isa_dev_c)
    return np.asarray(m * np.sqrt(GAMMA * R_J_KG_K * t) / KT_M_S)


@overload
def tas_to_mach(tas_kt: float, altitude_ft: float, isa_dev_c: float = 0.0) -> float: ...
@overload
def tas_to_mach(tas_kt: ArrayIn, altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0) -> FloatArray: ...
def tas_to_mach(
    tas_kt: ArrayIn, altitude_ft: ArrayIn, isa_dev_c: ArrayIn = 0.0
) -> float | FloatArray:
    """Mach number of a TAS (kt) at a pressure altitude (ft) with an ISA deviation (C)."""
    if (
        isinstance(tas_kt, (float, int))
        and isinstance(altitude_ft, (float, int))
        and isinstance(isa_dev_c, (float, int))
    ):
        if not 0.0 <= tas_kt < _INF:
            _raise_speed("TAS", tas_kt)
        t = temperature_k(altitude_ft, isa_dev_c)
        return tas_kt * KT_M_S / math.sqrt(GAMMA * R_J_KG_K * t)
    tas = _speed_array(tas_kt, "TAS")
    t_a = _t_array(_altitude_m_array(altitude_ft), isa_dev_c)
    return np.asarray(tas * KT_M_S / np.sqrt(GAMMA * R_J_KG_K * t_a))


@overload
def ias_to_mach(ias_kt: float, altitude_ft: float) -> float: ...
@overload
def ias_to_mach(ias_kt: ArrayIn, altitude_ft: ArrayIn) -> FloatArray: ...
def ias_to_mach(ias_kt: ArrayIn, altitude_ft: ArrayIn) -> float | FloatArray:
    """Mach number of an IAS (kt) at a pressure altitude (ft); independent of the deviation."""
    if isinstance(ias_kt, (float, int)) and isinstance(altitude_ft, (float, int)):
        qc = impact_pressure_pa(ias_kt)
        p = pressure_pa(altitude_ft)
        return math.sqrt(_TWO_OVER_GM1 * ((qc / p + 1.0) ** _INV_Q_EXP - 1.0))
    ias = _speed_array(ias_kt, "IAS")
    p_a = _p_array(_altitude_m_array(altitude_ft))
    return np.asarray(_mach_from_qc_array(_qc_from_ias_array(ias), p_a))


@overload
def mach_to_ias_kt(mach: float, altitude_ft: float) -> float: ...
@overload
def mach_to_ias_kt(mach: ArrayIn, altitude_ft: ArrayIn) -> FloatArray: ...
def mach_to_ias_kt(mach: ArrayIn, altitude_ft: ArrayIn) -> float | FloatArray:
    """IAS (kt) of a Mach number at a pressure altitude (ft); independent of the deviation."""
    if isinstance(mach, (float, int)) and isinstance(altitude_ft, (float, int)):
        if not 0.0 <= mach < _INF:
            _raise_speed("Mach", mach)
        qc = pressure_pa(altitude_ft) * ((1.0 + _HALF_GM1 * mach * mach) ** _Q_EXP - 1.0)
        return A0_KT * math.sqrt(_TWO_OVER_GM1 * ((qc / P0_PA + 1.0) ** _INV_Q_EXP - 1.0))
    m = _speed_array(mach, "Mach")
    p_a = _p_array(_altitude_m_array(altitude_ft))
    return np.asarray(_ias_from_qc_array(_qc_from_mach_array(m, p_a)))


# --- Inverse: pressure altitude and crossover altitude -------------------------------------------
def _pressure_altitude_ft_scalar(p: float) -> float:
    """Pressure altitude (ft) of a positive pressure (Pa), no range check."""
    if p >= P_TROPOPAUSE_PA:
        h_m = T0_K / LAPSE_K_M * (1.0 - (p / P0_PA) ** _INV_P_EXP)
    else:
        h_m = TROPOPAUSE_M + _STRAT_SCALE_M * math.log(P_TROPOPAUSE_PA / p)
    return h_m / FT_M


@overload
def pressure_altitude_ft(pressure_pa: float) -> float: ...
@overload
def pressure_altitude_ft(pressure_pa: ArrayIn) -> FloatArray: ...
def pressure_altitude_ft(pressure_pa: ArrayIn) -> float | FloatArray:
    """Pressure altitude (ft) of a static pressure (Pa): the inverse of `pressure_pa`."""
    if isinstance(pressure_pa, (float, int)):
        if not P_MIN_PA <= pressure_pa <= P_MAX_PA:
            _raise_pressure(pressure_pa)
        return _pressure_altitude_ft_scalar(pressure_pa)
    p = np.asarray(pressure_pa, dtype=np.float64)
    bad = ~((p >= P_MIN_PA) & (p <= P_MAX_PA))
    if bad.any():
        _raise_pressure(_first_bad(p, bad))
    return _pressure_altitude_ft_array(p)


def _raise_crossover(ias_kt: float, mach: float, p: float) -> NoReturn:
    """Raise the error for a crossover altitude outside the model's range."""
    where = f"at {_pressure_altitude_ft_scalar(p):.0f} ft" if 0.0 < p < _INF else "nowhere"
    raise AtmosphereError(
        f"the crossover of {ias_kt:g} kt and Mach {mach:g} is {where}, outside the atmosphere "
        f"model's range {MIN_ALTITUDE_FT:g} to {MAX_ALTITUDE_FT:.1f} ft"
    )


@overload
def crossover_altitude_ft(ias_kt: float, mach: float) -> float: ...
@overload
def crossover_altitude_ft(ias_kt: ArrayIn, mach: ArrayIn) -> FloatArray: ...
def crossover_altitude_ft(ias_kt: ArrayIn, mach: ArrayIn) -> float | FloatArray:
    """Pressure altitude (ft) where an IAS (kt) and a Mach number give the same TAS."""
    if isinstance(ias_kt, (float, int)) and isinstance(mach, (float, int)):
        if not 0.0 <= mach < _INF:
            _raise_speed("Mach", mach)
        qc = impact_pressure_pa(ias_kt)
        denom = (1.0 + _HALF_GM1 * mach * mach) ** _Q_EXP - 1.0
        p = qc / denom if denom > 0.0 else _INF
        if not P_MIN_PA <= p <= P_MAX_PA:
            _raise_crossover(ias_kt, mach, p)
        return _pressure_altitude_ft_scalar(p)
    qc_a = _qc_from_ias_array(_speed_array(ias_kt, "IAS"))
    m = _speed_array(mach, "Mach")
    denom_a = (1.0 + _HALF_GM1 * m * m) ** _Q_EXP - 1.0
    with np.errstate(divide="ignore", invalid="ignore"):
        p_a = np.where(denom_a > 0.0, qc_a / np.where(denom_a > 0.0, denom_a, 1.0), _INF)
    bad = ~((p_a >= P_MIN_PA) & (p_a <= P_MAX_PA))
    if bad.any():
        ias_b = np.broadcast_to(np.asarray(ias_kt, dtype=np.float64), p_a.shape)
        m_b = np.broadcast_to(m, p_a.shape)
        _raise_crossover(_first_bad(ias_b, bad), _first_bad(m_b, bad), _first_bad(p_a, bad))
    return _pressure_altitude_ft_array(p_a)
