"""The engine against a hand computation on a synthetic PDB whose values vary with every input.

Every table here is a multilinear formula of its inputs (weight, ISA deviation, speed, altitude,
delta speed), which multilinear interpolation reproduces exactly, so the test can say what each
band, speed change and cruise segment must cost without going through the PDB. The climb and
descent speeds differ (two different crossover altitudes), the ISA deviation is not zero and
changes along the route, and fuel flow depends on weight: a lookup at the wrong weight, ISA,
speed or altitude, a swapped crossover, a skipped phase or a wrong unit moves a figure here.

The hand walk below is written from method.md section 5, not from the engine's code.
"""

from __future__ import annotations

import itertools
import math
from types import SimpleNamespace

import numpy as np
import pytest

from tests.unit.test_engine import FlatRoute, phase
from vnav_cli import atmosphere as atm
from vnav_cli.engine.api import cost_flight
from vnav_cli.pdb.table import Table

WEIGHTS = np.array([30000.0, 90000.0])
ISA = np.array([-30.0, 40.0])
ALTS = np.array([0.0, 45000.0])
IAS = np.array([200.0, 350.0])
MACH = np.array([0.5, 0.9])


# --- the tables' formulas ------------------------------------------------------------------


def climb_ias_band(ias: float, w: float, isa: float, alt: float) -> tuple[float, float]:
    """Fuel (kg) and distance (nm) of the 1,000 ft climb band whose lower edge is `alt`."""
    fuel = 60.0 + 0.0012 * w + 0.6 * isa + 0.15 * (ias - 250.0) - 0.0008 * alt
    dist = 2.0 + 0.00003 * w + 0.012 * isa + 0.01 * (ias - 250.0) + 0.00006 * alt
    return fuel, dist


def climb_mach_band(mach: float, w: float, isa: float, alt: float) -> tuple[float, float]:
    fuel = 40.0 + 0.0015 * w + 0.4 * isa + 90.0 * (mach - 0.7) - 0.0006 * alt
    dist = 3.0 + 0.00004 * w + 0.02 * isa + 6.0 * (mach - 0.7) + 0.00005 * alt
    return fuel, dist


def descent_mach_band(mach: float, w: float, isa: float, alt: float) -> tuple[float, float]:
    fuel = 8.0 + 0.0001 * w + 0.05 * isa + 10.0 * (mach - 0.7) - 0.0001 * alt
    dist = 4.5 + 0.00001 * w + 0.01 * isa + 3.0 * (mach - 0.7) + 0.00002 * alt
    return fuel, dist


def descent_ias_band(ias: float, w: float, isa: float, alt: float) -> tuple[float, float]:
    fuel = 11.0 + 0.00012 * w + 0.04 * isa + 0.02 * (ias - 250.0) - 0.0002 * alt
    dist = 3.2 + 0.00002 * w + 0.008 * isa + 0.006 * (ias - 250.0) + 0.00003 * alt
    return fuel, dist


def accel(w: float, ias: float, alt: float, delta: float, isa: float) -> tuple[float, ...]:
    """Fuel (kg), distance (nm), altitude gained (ft) accelerating by `delta` kt from `ias`."""
    fuel = delta * (0.6 + 0.00001 * w + 0.002 * isa)
    dist = delta * (0.08 + 0.0000005 * w) + 0.0001 * alt
    gain = delta * (9.0 - 0.00002 * w) + 0.001 * (ias - 250.0) * delta
    return fuel, dist, gain


def decel(w: float, ias: float, alt: float, delta: float, isa: float) -> tuple[float, ...]:
    """Fuel (kg), distance (nm), altitude lost (ft) slowing by `delta` kt from `ias`."""
    fuel = delta * (0.3 + 0.000004 * w + 0.001 * isa)
    dist = delta * (0.15 + 0.000001 * w) + 0.00005 * alt
    loss = delta * (11.0 + 0.01 * (ias - 250.0)) + 0.0001 * w
    return fuel, dist, loss


def cruise_ff(mach: float, w: float, isa: float, alt: float) -> float:
    """Cruise fuel flow (kg/h)."""
    return 1500.0 + 0.03 * w + 6.0 * isa + 2500.0 * (mach - 0.7) - 0.02 * (alt - 30000.0)


def _grid_table(name: str, axes: tuple[str, ...], grids: tuple, outputs: tuple, fn) -> Table:  # type: ignore[no-untyped-def,type-arg]
    mesh = np.meshgrid(*grids, indexing="ij")
    vals = np.vectorize(fn, otypes=[float] * len(outputs))(*mesh)
    vals = vals if isinstance(vals, tuple) else (vals,)
    return Table(name, axes, grids, outputs, dict(zip(outputs, vals, strict=True)))


def varying_pdb() -> SimpleNamespace:
    band = ("weight_kg", "isa_dev_c", "altitude_ft")
    speed_change_grids = (WEIGHTS, IAS, np.array([8000.0, 12000.0]), np.array([0.0, 150.0]), ISA)
    speed_change_axes = ("weight_kg", "ias_kt", "altitude_ft", "delta_ias_kt", "isa_dev_c")
    fd = ("fuel_kg", "distance_nm")
    return SimpleNamespace(
        aircraft=SimpleNamespace(
            name="VARY", max_altitude_ft=41000.0, oew_kg=30000.0, vmo_kt=340.0
        ),
        climb_ias=_grid_table(
            "climb_ias", ("ias_kt", *band), (IAS, WEIGHTS, ISA, ALTS), fd, climb_ias_band
        ),
        climb_mach=_grid_table(
            "climb_mach", ("mach", *band), (MACH, WEIGHTS, ISA, ALTS), fd, climb_mach_band
        ),
        descent_mach=_grid_table(
            "descent_mach", ("mach", *band), (MACH, WEIGHTS, ISA, ALTS), fd, descent_mach_band
        ),
        descent_ias=_grid_table(
            "descent_ias", ("ias_kt", *band), (IAS, WEIGHTS, ISA, ALTS), fd, descent_ias_band
        ),
        climb_accel=_grid_table(
            "climb_accel",
            speed_change_axes,
            speed_change_grids,
            ("fuel_kg", "distance_nm", "altitude_gain_ft"),
            accel,
        ),
        descent_decel=_grid_table(
            "descent_decel",
            speed_change_axes,
            speed_change_grids,
            ("fuel_kg", "distance_nm", "altitude_loss_ft"),
            decel,
        ),
        cruise_mach=_grid_table(
            "cruise_mach",
            ("mach", *band),
            (MACH, WEIGHTS, ISA, ALTS),
            ("fuel_flow_kg_h",),
            cruise_ff,
        ),
    )


ISA_PROFILE = ((0.0, 6.0), (2000.0, 14.0))


def isa_at(distance_nm: float) -> float:
    """The plan's ISA deviation along the route: warmer towards the destination."""
    return 6.0 + 0.004 * distance_nm


def varying_plan(**over: object) -> SimpleNamespace:
    fields: dict[str, object] = dict(
        name="varying",
        source="varying.yaml",
        weight_kg=72000.0,
        cruise_altitude_ft=37000.0,
        cruise_mach=0.79,
        climb_ias_kt=290.0,
        climb_mach=0.76,
        descent_mach=0.80,
        descent_ias_kt=280.0,
        low_ias_kt=250.0,
        step_climbs=(),
        waypoint_spacing_nm=25.0,
        cost_index_kg_h=0.0,
        tolerance_nm=0.5,
    )
    fields.update(over)
    plan = SimpleNamespace(**fields)
    plan.isa_dev_at = isa_at
    plan.isa_profile = ISA_PROFILE  # the same deviation, as the engine reads a plan's profile
    return plan


# --- the hand computation ------------------------------------------------------------------


def crossover_by_bisection(ias_kt: float, mach: float) -> float:
    """Where an IAS and a Mach give the same TAS (independent of atm.crossover_altitude_ft)."""
    lo, hi = 0.0, 60000.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if atm.ias_to_tas_kt(ias_kt, mid) > atm.mach_to_tas_kt(mach, mid):
            hi = mid  # above the crossover the IAS gives the greater TAS
        else:
            lo = mid
    return 0.5 * (lo + hi)


class Hand:
    """A flight walked by hand: distance, altitude, weight, and what each phase cost."""

    def __init__(self, distance_nm: float, altitude_ft: float, weight_kg: float) -> None:
        self.d, self.alt, self.w = distance_nm, altitude_ft, weight_kg
        self.fuel = self.dist = self.time = 0.0

    def _add(self, fuel: float, dist: float, time_s: float) -> None:
        self.fuel += fuel
        self.dist += dist
        self.time += time_s
        self.d += dist
        self.w -= fuel

    def bands(self, fn, speed: float, tas_fn, to_alt: float) -> None:  # type: ignore[no-untyped-def]
        """Band by band; a band partly flown costs its fraction (paper eq. 7)."""
        while abs(to_alt - self.alt) > 1e-6:
            if to_alt > self.alt:
                lower = math.floor(self.alt / 1000.0 + 1e-9) * 1000.0
                end = min(lower + 1000.0, to_alt)
            else:
                lower = math.ceil(self.alt / 1000.0 - 1e-9) * 1000.0 - 1000.0
                end = max(lower, to_alt)
            frac = abs(end - self.alt) / 1000.0
            isa = isa_at(self.d)
            fuel, dist = fn(speed, self.w, isa, lower)
            tas = tas_fn(speed, 0.5 * (self.alt + end), isa)
            self._add(fuel * frac, dist * frac, dist * frac / tas * 3600.0)
            self.alt = end

    def speed_change(self, fn, from_ias: float, to_ias: float, start_alt: float, end_alt: float):  # type: ignore[no-untyped-def]
        isa = isa_at(self.d)
        fuel, dist, _h = fn(self.w, from_ias, 10000.0, abs(to_ias - from_ias), isa)
        tas0 = atm.ias_to_tas_kt(from_ias, start_alt, isa)
        tas1 = atm.ias_to_tas_kt(to_ias, end_alt, isa)
        self._add(fuel, dist, dist / (0.5 * (tas0 + tas1)) * 3600.0)
        self.alt = end_alt

    def take(self) -> tuple[float, float, float, float]:
        """This phase's fuel, distance, time (s) and end weight; starts the next phase."""
        out = (self.fuel, self.dist, self.time, self.w)
        self.fuel = self.dist = self.time = 0.0
        return out


IAS_TAS = atm.ias_to_tas_kt
MACH_TAS = atm.mach_to_tas_kt


def hand_climb(plan: SimpleNamespace) -> dict[str, tuple[float, float, float, float]]:
    h = Hand(0.0, 2000.0, plan.weight_kg)
    out = {}
    h.bands(climb_ias_band, 250.0, IAS_TAS, 10000.0)
    out["climb_ias_250"] = h.take()
    isa = isa_at(h.d)
    delta = plan.climb_ias_kt - 250.0
    gain = accel(h.w, 250.0, 10000.0, delta, isa)[2]
    h.speed_change(accel, 250.0, plan.climb_ias_kt, 10000.0, 10000.0 + gain)
    out["acceleration"] = h.take()
    h.bands(climb_ias_band, plan.climb_ias_kt, IAS_TAS, crossover_by_bisection(290.0, 0.76))
    out["climb_ias"] = h.take()
    h.bands(climb_mach_band, plan.climb_mach, MACH_TAS, plan.cruise_altitude_ft)
    out["climb_mach"] = h.take()
    return out


def hand_descent(
    plan: SimpleNamespace, tod_nm: float, tod_alt: float, tod_w: float
) -> dict[str, tuple[float, float, float, float]]:
    h = Hand(tod_nm, tod_alt, tod_w)
    out = {}
    h.bands(descent_mach_band, plan.descent_mach, MACH_TAS, crossover_by_bisection(280.0, 0.80))
    out["descent_mach"] = h.take()
    delta = plan.descent_ias_kt - 250.0
    loss = decel(h.w, plan.descent_ias_kt, 10000.0, delta, isa_at(h.d))[2]
    h.bands(descent_ias_band, plan.descent_ias_kt, IAS_TAS, 10000.0 + loss)
    out["descent_ias"] = h.take()
    h.speed_change(decel, plan.descent_ias_kt, 250.0, 10000.0 + loss, 10000.0)
    out["deceleration"] = h.take()
    h.bands(descent_ias_band, 250.0, IAS_TAS, 2000.0)
    out["descent_ias_250"] = h.take()
    return out


def assert_phases(result, hand, start_weight_kg: float) -> None:  # type: ignore[no-untyped-def]
    """Every phase's fuel, distance, time and the weight at both its ends, as by hand."""
    w = start_weight_kg
    for name, (fuel, dist, time_s, end_w) in hand.items():
        p = phase(result, name)
        assert p.start_weight_kg == pytest.approx(w, rel=1e-12), name
        assert p.fuel_kg == pytest.approx(fuel, rel=1e-10), name
        assert p.distance_nm == pytest.approx(dist, rel=1e-10), name
        assert p.time_s == pytest.approx(time_s, rel=1e-10), name
        assert p.end_weight_kg == pytest.approx(end_w, rel=1e-12), name
        w = end_w


# --- the tests -----------------------------------------------------------------------------

LENGTH_NM = 900.0


@pytest.fixture(scope="module")
def flight():  # type: ignore[no-untyped-def]
    plan = varying_plan()
    return plan, cost_flight(varying_pdb(), plan, FlatRoute(LENGTH_NM))


def test_the_tables_reproduce_their_formulas() -> None:
    """The premise of the hand computation: interpolation is exact on these tables."""
    pdb = varying_pdb()
    assert pdb.climb_ias.lookup_all(287.0, 61234.0, 7.5, 23000.0) == pytest.approx(
        climb_ias_band(287.0, 61234.0, 7.5, 23000.0), rel=1e-12
    )
    assert pdb.cruise_mach.lookup("fuel_flow_kg_h", 0.79, 65432.1, 9.0, 37000.0) == (
        pytest.approx(cruise_ff(0.79, 65432.1, 9.0, 37000.0), rel=1e-12)
    )
    assert pdb.descent_decel.lookup_all(70000.0, 280.0, 10000.0, 30.0, 9.0) == pytest.approx(
        decel(70000.0, 280.0, 10000.0, 30.0, 9.0), rel=1e-12
    )


def test_crossovers_differ_and_each_schedule_uses_its_own(flight) -> None:  # type: ignore[no-untyped-def]
    _plan, r = flight
    climb_x = crossover_by_bisection(290.0, 0.76)
    descent_x = crossover_by_bisection(280.0, 0.80)
    assert abs(climb_x - descent_x) > 1000.0  # the test would not see a swap otherwise
    assert atm.crossover_altitude_ft(290.0, 0.76) == pytest.approx(climb_x, abs=1e-6)
    assert atm.crossover_altitude_ft(280.0, 0.80) == pytest.approx(descent_x, abs=1e-6)
    assert phase(r, "climb_ias").end_altitude_ft == pytest.approx(climb_x, abs=1e-6)
    assert phase(r, "climb_mach").start_altitude_ft == pytest.approx(climb_x, abs=1e-6)
    assert phase(r, "descent_mach").end_altitude_ft == pytest.approx(descent_x, abs=1e-6)
    assert phase(r, "descent_ias").start_altitude_ft == pytest.approx(descent_x, abs=1e-6)


def test_climb_phases_by_hand(flight) -> None:  # type: ignore[no-untyped-def]
    plan, r = flight
    hand = hand_climb(plan)
    assert_phases(r, hand, plan.weight_kg)
    isa = isa_at(phase(r, "acceleration").start_nm)
    gain = accel(phase(r, "acceleration").start_weight_kg, 250.0, 10000.0, 40.0, isa)[2]
    assert phase(r, "acceleration").end_altitude_ft == pytest.approx(10000.0 + gain)
    assert r.totals.toc_nm == pytest.approx(sum(v[1] for v in hand.values()), rel=1e-12)


def cruise_leg_by_hand(plan, w: float, d: float, length: float, alt: float, flow=None):  # type: ignore[no-untyped-def]
    """Fuel (kg), time (s) and fuel flow (kg/h) of a cruise leg: the deviation at mid-leg, the
    flow at the mid-leg weight, that weight placed with the previous leg's flow (`flow`) or,
    on the first leg after the TOC or a step, the flow at the start weight (method.md 7)."""
    isa = isa_at(d + 0.5 * length)
    tas = atm.mach_to_tas_kt(plan.cruise_mach, alt, isa)
    time_s = length / tas * 3600.0
    if flow is None:
        flow = cruise_ff(plan.cruise_mach, w, isa, alt)
    mid = w - 0.5 * flow * time_s / 3600.0
    ff = cruise_ff(plan.cruise_mach, mid, isa, alt)
    return ff * time_s / 3600.0, time_s, ff


def test_cruise_is_the_sum_of_its_segments_by_hand(flight) -> None:  # type: ignore[no-untyped-def]
    """Each segment as cruise_leg_by_hand, the weight carried from one to the next."""
    plan, r = flight
    segs = [s for s in r.segments if s.phase == "cruise"]
    toc_nm, toc_w = r.totals.toc_nm, phase(r, "climb_mach").end_weight_kg
    assert segs[0].start_nm == pytest.approx(toc_nm, rel=1e-12)
    w, d, fuel_sum, time_sum, flow = toc_w, toc_nm, 0.0, 0.0, None
    for k, s in enumerate(segs):
        assert s.start_nm == pytest.approx(d, rel=1e-12)
        assert s.start_weight_kg == pytest.approx(w, rel=1e-12)
        length = s.end_nm - d
        if k < len(segs) - 1:  # equidistant waypoints from the TOC; the last is what remains
            assert length == pytest.approx(plan.waypoint_spacing_nm, rel=1e-9)
        else:
            assert 0.0 < length <= plan.waypoint_spacing_nm + 1e-9
        if k == len(segs) - 1:
            flow = None  # the leg cut at the TOD is costed afresh, from its start weight's flow
        fuel, time_s, flow = cruise_leg_by_hand(plan, w, d, length, plan.cruise_altitude_ft, flow)
        assert s.time_s == pytest.approx(time_s, rel=1e-12)
        assert s.fuel_kg == pytest.approx(fuel, rel=1e-12)
        w, d = w - fuel, d + length
        fuel_sum += fuel
        time_sum += time_s
    cr = phase(r, "cruise")
    assert cr.fuel_kg == pytest.approx(fuel_sum, rel=1e-12)
    assert cr.time_s == pytest.approx(time_sum, rel=1e-12)
    assert cr.end_weight_kg == pytest.approx(w, rel=1e-12)
    assert r.totals.tod_nm == pytest.approx(d, rel=1e-12)


def test_descent_phases_by_hand(flight) -> None:  # type: ignore[no-untyped-def]
    plan, r = flight
    cr = phase(r, "cruise")
    hand = hand_descent(plan, cr.end_nm, plan.cruise_altitude_ft, cr.end_weight_kg)
    assert_phases(r, hand, cr.end_weight_kg)
    end_nm = cr.end_nm + sum(v[1] for v in hand.values())
    assert LENGTH_NM - plan.tolerance_nm <= end_nm <= LENGTH_NM + 1e-6
    assert r.totals.distance_nm == pytest.approx(end_nm, rel=1e-12)


def test_totals_from_the_hand_walk(flight) -> None:  # type: ignore[no-untyped-def]
    """Totals against the hand figures (not against the engine's own phase sums)."""
    plan, r = flight
    cr = phase(r, "cruise")
    climb = hand_climb(plan)
    descent = hand_descent(plan, cr.end_nm, plan.cruise_altitude_ft, cr.end_weight_kg)
    fuel = sum(v[0] for v in climb.values()) + cr.fuel_kg + sum(v[0] for v in descent.values())
    time_s = sum(v[2] for v in climb.values()) + cr.time_s + sum(v[2] for v in descent.values())
    assert r.totals.fuel_kg == pytest.approx(fuel, rel=1e-12)
    assert r.totals.time_min == pytest.approx(time_s / 60.0, rel=1e-12)
    assert r.totals.landing_weight_kg == pytest.approx(plan.weight_kg - fuel, rel=1e-12)
    assert r.totals.landing_weight_kg == pytest.approx(descent["descent_ias_250"][3], rel=1e-12)


def test_cost_index_charges_time_in_hours() -> None:
    plan = varying_plan(cost_index_kg_h=45.0)
    r = cost_flight(varying_pdb(), plan, FlatRoute(LENGTH_NM))
    assert r.totals.cost_kg == pytest.approx(r.totals.fuel_kg + 45.0 * r.totals.time_min / 60.0)


def test_step_climb_by_hand() -> None:
    step = SimpleNamespace(at_nm=400.0, altitude_ft=39000.0, line=1)
    plan = varying_plan(step_climbs=(step,))
    r = cost_flight(varying_pdb(), plan, FlatRoute(LENGTH_NM))
    assert [p.phase for p in r.phases][4:7] == ["cruise", "step_climb", "cruise"]
    first = r.phases[4]
    sc = phase(r, "step_climb")
    assert first.end_nm == pytest.approx(400.0) and sc.start_nm == pytest.approx(400.0)
    h = Hand(400.0, 37000.0, first.end_weight_kg)
    h.bands(climb_mach_band, plan.climb_mach, MACH_TAS, 39000.0)
    fuel, dist, time_s, end_w = h.take()
    assert (sc.fuel_kg, sc.distance_nm, sc.time_s) == pytest.approx((fuel, dist, time_s))
    assert sc.end_weight_kg == pytest.approx(end_w, rel=1e-12)
    second = r.phases[6]
    assert second.start_nm == pytest.approx(400.0 + dist)
    cruise2 = [s for s in r.segments if s.phase == "cruise" and s.start_nm >= 400.0]
    # waypoints restart at the step's end; every segment at the new altitude's fuel flow
    for a, b in itertools.pairwise(cruise2):
        assert a.end_nm - a.start_nm == pytest.approx(plan.waypoint_spacing_nm)
        assert b.start_weight_kg == pytest.approx(a.end_weight_kg, rel=1e-12)
    flow = None
    for n, s in enumerate(cruise2):
        if n == len(cruise2) - 1:
            flow = None  # the leg cut at the TOD
        fuel, time_s, flow = cruise_leg_by_hand(
            plan, s.start_weight_kg, s.start_nm, s.distance_nm, 39000.0, flow
        )
        assert (s.fuel_kg, s.time_s) == pytest.approx((fuel, time_s), rel=1e-12)
    hand = hand_descent(plan, second.end_nm, 39000.0, second.end_weight_kg)
    assert_phases(r, hand, second.end_weight_kg)


def test_cruise_below_the_speed_change_altitudes() -> None:
    """A route too short for FL370 climbs lower; the phases are still as computed by hand."""
    plan = varying_plan()
    r = cost_flight(varying_pdb(), plan, FlatRoute(160.0))
    assert r.cruise_altitude_ft < 37000.0
    assert any("too short" in w for w in r.warnings)
    assert 159.5 <= r.totals.distance_nm <= 160.0 + 1e-6
    assert r.totals.fuel_kg == pytest.approx(sum(s.fuel_kg for s in r.segments), rel=1e-12)
