"""Tests of vnav_cli.atmosphere: ISA tables, ISA deviation, speed conversions, arrays, errors."""

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from vnav_cli import atmosphere as atm
from vnav_cli.errors import AtmosphereError, VnavError

# --- Strategies ----------------------------------------------------------------------------------
ALTITUDES = st.floats(0.0, 60000.0)
ISA_DEVS = st.floats(-40.0, 40.0)
IAS = st.floats(100.0, 400.0)
MACHS = st.floats(0.2, 0.95)
SHAPES = hnp.array_shapes(max_dims=2, max_side=5)


def _array(elements: st.SearchStrategy[float]) -> st.SearchStrategy[np.ndarray]:
    """Float64 arrays of a small shape with the given elements."""
    return hnp.arrays(np.float64, SHAPES, elements=elements)


# --- Constants -----------------------------------------------------------------------------------
def test_constants() -> None:
    assert math.isclose(atm.A0_M_S, 340.294, abs_tol=1e-3)
    assert math.isclose(atm.KT_M_S, 0.514444, rel_tol=1e-6)
    assert math.isclose(atm.TROPOPAUSE_FT, 36089.24, abs_tol=0.01)
    assert math.isclose(atm.MAX_ALTITUDE_FT, 65616.8, abs_tol=0.1)
    assert atm.NM_M == 1852.0


# --- Known values (ICAO Doc 7488 / US Standard Atmosphere 1976) ----------------------------------
def test_sea_level() -> None:
    assert atm.pressure_pa(0.0) == pytest.approx(101325.0, rel=1e-12)
    assert atm.temperature_k(0.0) == pytest.approx(288.15, rel=1e-12)
    assert atm.temperature_isa_k(0.0) == pytest.approx(288.15, rel=1e-12)
    assert atm.density_kg_m3(0.0) == pytest.approx(1.225, rel=1e-4)
    assert atm.speed_of_sound_m_s(0.0) == pytest.approx(340.29, rel=1e-4)
    assert atm.speed_of_sound_kt(0.0) == pytest.approx(661.47, rel=1e-4)


def test_tropopause() -> None:
    h_ft = 11000.0 / 0.3048
    assert atm.pressure_pa(h_ft) == pytest.approx(22632.0, rel=1e-4)
    assert atm.temperature_k(h_ft) == pytest.approx(216.65, rel=1e-9)
    assert atm.speed_of_sound_m_s(h_ft) == pytest.approx(295.07, rel=1e-4)
    # 36,089 ft is the tropopause to the published precision.
    assert atm.pressure_pa(36089.0) == pytest.approx(22632.0, rel=1e-4)
    assert atm.temperature_k(36089.0) == pytest.approx(216.65, rel=1e-5)
    assert atm.speed_of_sound_m_s(36089.0) == pytest.approx(295.07, rel=1e-4)


def test_stratosphere_40000_ft() -> None:
    assert atm.pressure_pa(40000.0) == pytest.approx(18754.0, rel=1e-3)
    assert atm.temperature_k(40000.0) == pytest.approx(216.65, rel=1e-12)
    assert atm.temperature_isa_k(60000.0) == pytest.approx(216.65, rel=1e-12)


def test_10000_ft() -> None:
    assert atm.pressure_pa(10000.0) == pytest.approx(69682.0, rel=1e-4)
    assert atm.temperature_k(10000.0) == pytest.approx(268.34, rel=1e-4)


def test_layers_are_continuous_at_tropopause() -> None:
    below = atm.pressure_pa(atm.TROPOPAUSE_FT - 1e-6)
    above = atm.pressure_pa(atm.TROPOPAUSE_FT + 1e-6)
    assert below == pytest.approx(above, rel=1e-9)
    assert atm.temperature_k(atm.TROPOPAUSE_FT - 1e-6) == pytest.approx(216.65, rel=1e-9)


# --- ISA deviation (pressure-altitude convention) ------------------------------------------------
@pytest.mark.parametrize("altitude_ft", [0.0, 10000.0, 35000.0, 45000.0])
def test_isa_deviation(altitude_ft: float) -> None:
    t_isa = atm.temperature_k(altitude_ft)
    assert atm.temperature_k(altitude_ft, 15.0) == pytest.approx(t_isa + 15.0, rel=1e-12)
    assert atm.temperature_k(altitude_ft, -20.0) == pytest.approx(t_isa - 20.0, rel=1e-12)
    assert atm.temperature_isa_k(altitude_ft) == pytest.approx(t_isa, rel=1e-12)
    # Pressure depends on the pressure altitude only; density follows the real temperature.
    rho_warm = atm.density_kg_m3(altitude_ft, 10.0)
    assert rho_warm == pytest.approx(atm.density_kg_m3(altitude_ft) * t_isa / (t_isa + 10.0))
    # A warmer day gives a higher TAS at the same IAS (OpenAP's convention gives a lower one).
    assert atm.ias_to_tas_kt(250.0, altitude_ft, 10.0) > atm.ias_to_tas_kt(250.0, altitude_ft)
    assert atm.ias_to_tas_kt(250.0, altitude_ft, -10.0) < atm.ias_to_tas_kt(250.0, altitude_ft)
    # Mach -> TAS scales with sqrt(T); so does the speed of sound.
    ratio = math.sqrt((t_isa + 10.0) / t_isa)
    tas_warm = atm.mach_to_tas_kt(0.78, altitude_ft, 10.0)
    assert tas_warm == pytest.approx(atm.mach_to_tas_kt(0.78, altitude_ft) * ratio, rel=1e-12)
    assert atm.speed_of_sound_kt(altitude_ft, 10.0) == pytest.approx(
        atm.speed_of_sound_kt(altitude_ft) * ratio, rel=1e-12
    )
    # IAS <-> Mach does not depend on the deviation: TAS at a given IAS scales with sqrt(T) too.
    tas_warm_ias = atm.ias_to_tas_kt(250.0, altitude_ft, 10.0)
    assert tas_warm_ias == pytest.approx(atm.ias_to_tas_kt(250.0, altitude_ft) * ratio, rel=1e-12)


# --- Speed conversions ---------------------------------------------------------------------------
@pytest.mark.parametrize("ias_kt", [0.0, 100.0, 250.0, 400.0])
def test_sea_level_ias_equals_tas(ias_kt: float) -> None:
    assert atm.ias_to_tas_kt(ias_kt, 0.0) == pytest.approx(ias_kt, rel=1e-12, abs=1e-12)
    assert atm.tas_to_ias_kt(ias_kt, 0.0) == pytest.approx(ias_kt, rel=1e-12, abs=1e-12)


def test_impact_pressure() -> None:
    assert atm.impact_pressure_pa(0.0) == 0.0
    # At low speed qc tends to the incompressible dynamic pressure 1/2 rho0 V^2.
    v_m_s = 10.0 * atm.KT_M_S
    assert atm.impact_pressure_pa(10.0) == pytest.approx(0.5 * 1.225 * v_m_s**2, rel=1e-3)


def test_250_kias_at_10000_ft() -> None:
    # By hand from the ISA table values at 10,000 ft (p = 69,682 Pa, T = 268.34 K).
    p0, p, t, a0_kt = 101325.0, 69682.0, 268.34, 661.4786
    qc = p0 * ((1 + 0.2 * (250.0 / a0_kt) ** 2) ** 3.5 - 1)
    mach = math.sqrt(5 * ((qc / p + 1) ** (1 / 3.5) - 1))
    tas_by_hand = mach * a0_kt * math.sqrt(t / 288.15)
    tas = atm.ias_to_tas_kt(250.0, 10000.0)
    assert tas == pytest.approx(tas_by_hand, abs=0.5)
    assert tas == pytest.approx(288.6, abs=0.5)
    assert atm.ias_to_mach(250.0, 10000.0) == pytest.approx(mach, rel=1e-4)


def test_mach_078_at_35000_ft() -> None:
    tas = atm.mach_to_tas_kt(0.78, 35000.0)
    assert 447.0 <= tas <= 452.0
    assert atm.tas_to_mach(tas, 35000.0) == pytest.approx(0.78, rel=1e-12)


def test_crossover_in_troposphere() -> None:
    h = atm.crossover_altitude_ft(300.0, 0.78)
    assert 29000.0 <= h <= 30500.0
    assert h < atm.TROPOPAUSE_FT
    assert atm.ias_to_tas_kt(300.0, h) == pytest.approx(atm.mach_to_tas_kt(0.78, h), rel=1e-10)
    assert atm.ias_to_mach(300.0, h) == pytest.approx(0.78, rel=1e-10)
    assert atm.mach_to_ias_kt(0.78, h) == pytest.approx(300.0, rel=1e-10)


def test_crossover_in_stratosphere() -> None:
    h = atm.crossover_altitude_ft(250.0, 0.84)
    assert h > atm.TROPOPAUSE_FT
    assert atm.ias_to_tas_kt(250.0, h) == pytest.approx(atm.mach_to_tas_kt(0.84, h), rel=1e-10)
    assert atm.ias_to_mach(250.0, h) == pytest.approx(0.84, rel=1e-10)


@pytest.mark.parametrize("isa_dev_c", [-30.0, 0.0, 25.0])
def test_crossover_independent_of_isa_deviation(isa_dev_c: float) -> None:
    h = atm.crossover_altitude_ft(280.0, 0.80)
    tas_ias = atm.ias_to_tas_kt(280.0, h, isa_dev_c)
    assert tas_ias == pytest.approx(atm.mach_to_tas_kt(0.80, h, isa_dev_c), rel=1e-10)


def test_crossover_out_of_range() -> None:
    with pytest.raises(AtmosphereError, match="crossover"):
        atm.crossover_altitude_ft(100.0, 0.95)  # above 20 km
    with pytest.raises(AtmosphereError, match="crossover"):
        atm.crossover_altitude_ft(400.0, 0.3)  # far below sea level
    with pytest.raises(AtmosphereError, match="crossover"):
        atm.crossover_altitude_ft(250.0, 0.0)
    with pytest.raises(AtmosphereError, match="crossover"):
        atm.crossover_altitude_ft(np.array([300.0, 100.0]), 0.95)


# --- Round trips (Hypothesis) --------------------------------------------------------------------
@given(IAS, ALTITUDES, ISA_DEVS)
def test_ias_tas_round_trip(ias_kt: float, altitude_ft: float, isa_dev_c: float) -> None:
    tas = atm.ias_to_tas_kt(ias_kt, altitude_ft, isa_dev_c)
    assert atm.tas_to_ias_kt(tas, altitude_ft, isa_dev_c) == pytest.approx(ias_kt, rel=1e-9)


@given(MACHS, ALTITUDES, ISA_DEVS)
def test_mach_round_trips(mach: float, altitude_ft: float, isa_dev_c: float) -> None:
    tas = atm.mach_to_tas_kt(mach, altitude_ft, isa_dev_c)
    assert atm.tas_to_mach(tas, altitude_ft, isa_dev_c) == pytest.approx(mach, rel=1e-12)
    ias = atm.mach_to_ias_kt(mach, altitude_ft)
    assert atm.ias_to_mach(ias, altitude_ft) == pytest.approx(mach, rel=1e-9)
    # IAS -> TAS and Mach -> TAS agree at the IAS of that Mach, whatever the deviation.
    assert atm.ias_to_tas_kt(ias, altitude_ft, isa_dev_c) == pytest.approx(tas, rel=1e-9)


@given(st.floats(atm.MIN_ALTITUDE_FT, atm.MAX_ALTITUDE_FT))
def test_pressure_altitude_round_trip(altitude_ft: float) -> None:
    p = atm.pressure_pa(altitude_ft)
    assert atm.pressure_altitude_ft(p) == pytest.approx(altitude_ft, abs=1e-6)


@given(st.floats(200.0, 400.0), st.floats(0.5, 0.95))
def test_crossover_property(ias_kt: float, mach: float) -> None:
    try:
        h = atm.crossover_altitude_ft(ias_kt, mach)
    except AtmosphereError:
        return
    assert atm.ias_to_tas_kt(ias_kt, h) == pytest.approx(atm.mach_to_tas_kt(mach, h), rel=1e-9)


@settings(max_examples=50)
@given(_array(IAS), _array(ALTITUDES), _array(ISA_DEVS))
def test_round_trips_arrays(ias: np.ndarray, alt: np.ndarray, dev: np.ndarray) -> None:
    # Independent shapes: broadcast them against each other along three axes.
    ias_b, alt_b, dev_b = ias.reshape(-1, 1, 1), alt.reshape(1, -1, 1), dev.reshape(1, 1, -1)
    tas = atm.ias_to_tas_kt(ias_b, alt_b, dev_b)
    assert tas.shape == (ias.size, alt.size, dev.size)
    back = atm.tas_to_ias_kt(tas, alt_b, dev_b)
    np.testing.assert_allclose(back, np.broadcast_to(ias_b, back.shape), rtol=1e-9)
    mach = atm.tas_to_mach(tas, alt_b, dev_b)
    np.testing.assert_allclose(atm.mach_to_tas_kt(mach, alt_b, dev_b), tas, rtol=1e-12)
    np.testing.assert_allclose(atm.mach_to_ias_kt(mach, alt_b), back, rtol=1e-9)
    np.testing.assert_allclose(atm.pressure_altitude_ft(atm.pressure_pa(alt)), alt, atol=1e-6)


# --- Arrays match scalars ------------------------------------------------------------------------
@settings(max_examples=50)
@given(_array(ALTITUDES), ISA_DEVS, IAS, MACHS)
def test_arrays_match_scalars(alt: np.ndarray, dev: float, ias: float, mach: float) -> None:
    cases: list[tuple[Callable[..., Any], Callable[[Any], tuple[Any, ...]]]] = [
        (atm.temperature_isa_k, lambda h: (h,)),
        (atm.temperature_k, lambda h: (h, dev)),
        (atm.pressure_pa, lambda h: (h,)),
        (atm.density_kg_m3, lambda h: (h, dev)),
        (atm.speed_of_sound_m_s, lambda h: (h, dev)),
        (atm.speed_of_sound_kt, lambda h: (h, dev)),
        (atm.ias_to_tas_kt, lambda h: (ias, h, dev)),
        (atm.tas_to_ias_kt, lambda h: (ias, h, dev)),
        (atm.mach_to_tas_kt, lambda h: (mach, h, dev)),
        (atm.tas_to_mach, lambda h: (ias, h, dev)),
        (atm.ias_to_mach, lambda h: (ias, h)),
        (atm.mach_to_ias_kt, lambda h: (mach, h)),
    ]
    for func, args in cases:
        result = func(*args(alt))
        assert isinstance(result, np.ndarray), func.__name__
        assert result.shape == alt.shape, func.__name__
        expected = [func(*args(float(h))) for h in alt.flat]
        assert all(isinstance(e, float) for e in expected), func.__name__
        np.testing.assert_allclose(result.ravel(), expected, rtol=1e-11, err_msg=func.__name__)


def test_arrays_of_speeds_match_scalars() -> None:
    ias = np.array([0.0, 150.0, 250.0, 320.0])
    machs = np.array([0.5, 0.7, 0.78, 0.84])
    np.testing.assert_allclose(
        atm.impact_pressure_pa(ias), [atm.impact_pressure_pa(float(v)) for v in ias], rtol=1e-13
    )
    np.testing.assert_allclose(
        atm.crossover_altitude_ft(ias[1:], machs[1:]),
        [
            atm.crossover_altitude_ft(float(v), float(m))
            for v, m in zip(ias[1:], machs[1:], strict=True)
        ],
        rtol=1e-13,
    )
    p = np.array([100000.0, 50000.0, 22632.0, 10000.0])
    np.testing.assert_allclose(
        atm.pressure_altitude_ft(p), [atm.pressure_altitude_ft(float(v)) for v in p], rtol=1e-13
    )


def test_float_in_float_out() -> None:
    assert type(atm.pressure_pa(1000.0)) is float
    assert type(atm.pressure_pa(1000)) is float
    assert type(atm.temperature_isa_k(50000)) is float
    assert type(atm.temperature_k(0, 5)) is float
    assert type(atm.ias_to_tas_kt(250, 10000, 0)) is float
    assert type(atm.mach_to_tas_kt(0.8, 35000.0)) is float
    assert type(atm.crossover_altitude_ft(300, 0.78)) is float
    assert type(atm.pressure_altitude_ft(50000.0)) is float


def test_array_in_array_out() -> None:
    assert isinstance(atm.pressure_pa(np.array(1000.0)), np.ndarray)  # 0-d array
    assert isinstance(atm.pressure_pa([0.0, 1000.0]), np.ndarray)  # list
    mixed = atm.ias_to_tas_kt(250.0, np.array([0.0, 10000.0]), 5.0)  # scalar and array mixed
    assert isinstance(mixed, np.ndarray)
    assert mixed.shape == (2,)
    assert mixed[1] == pytest.approx(atm.ias_to_tas_kt(250.0, 10000.0, 5.0), rel=1e-13)


# --- Errors --------------------------------------------------------------------------------------
@pytest.mark.parametrize("altitude_ft", [70000.0, -2500.0, math.nan, math.inf])
def test_altitude_out_of_range(altitude_ft: float) -> None:
    with pytest.raises(AtmosphereError, match=r"altitude .* outside .* -2000 to 65616\.8 ft"):
        atm.pressure_pa(altitude_ft)
    with pytest.raises(AtmosphereError):
        atm.ias_to_tas_kt(250.0, altitude_ft)
    with pytest.raises(AtmosphereError):
        atm.temperature_k(np.array([0.0, altitude_ft]))


def test_range_limits_are_valid() -> None:
    assert atm.pressure_pa(-2000.0) > atm.P0_PA
    assert atm.temperature_k(atm.MAX_ALTITUDE_FT) == 216.65
    assert atm.pressure_altitude_ft(atm.P_MIN_PA) == pytest.approx(atm.MAX_ALTITUDE_FT)


def test_error_message_names_value() -> None:
    with pytest.raises(AtmosphereError, match="70000"):
        atm.pressure_pa(70000.0)
    with pytest.raises(AtmosphereError, match="70000"):
        atm.pressure_pa(np.array([0.0, 70000.0]))


def test_atmosphere_error_is_vnav_error() -> None:
    with pytest.raises(VnavError):
        atm.pressure_pa(70000.0)


@pytest.mark.parametrize("bad", [-1.0, math.nan, math.inf])
def test_bad_speeds(bad: float) -> None:
    with pytest.raises(AtmosphereError, match="IAS"):
        atm.ias_to_tas_kt(bad, 10000.0)
    with pytest.raises(AtmosphereError, match="TAS"):
        atm.tas_to_ias_kt(bad, 10000.0)
    with pytest.raises(AtmosphereError, match="Mach"):
        atm.mach_to_tas_kt(bad, 10000.0)
    with pytest.raises(AtmosphereError, match="TAS"):
        atm.tas_to_mach(bad, 10000.0)
    with pytest.raises(AtmosphereError, match="IAS"):
        atm.ias_to_mach(bad, 10000.0)
    with pytest.raises(AtmosphereError, match="Mach"):
        atm.mach_to_ias_kt(bad, 10000.0)
    with pytest.raises(AtmosphereError, match="IAS"):
        atm.impact_pressure_pa(bad)
    with pytest.raises(AtmosphereError, match="IAS"):
        atm.ias_to_tas_kt(np.array([250.0, bad]), 10000.0)
    with pytest.raises(AtmosphereError, match="Mach"):
        atm.crossover_altitude_ft(300.0, bad)


def test_bad_isa_deviation() -> None:
    with pytest.raises(AtmosphereError, match="ISA deviation"):
        atm.temperature_k(0.0, -300.0)
    with pytest.raises(AtmosphereError, match="ISA deviation"):
        atm.ias_to_tas_kt(250.0, 0.0, math.nan)
    with pytest.raises(AtmosphereError, match="ISA deviation"):
        atm.density_kg_m3(np.array([0.0, 10000.0]), np.array([0.0, -300.0]))


@pytest.mark.parametrize("pressure", [0.0, -5.0, 1000.0, 200000.0, math.nan])
def test_pressure_altitude_out_of_range(pressure: float) -> None:
    with pytest.raises(AtmosphereError, match="pressure"):
        atm.pressure_altitude_ft(pressure)
    with pytest.raises(AtmosphereError, match="pressure"):
        atm.pressure_altitude_ft(np.array([50000.0, pressure]))
