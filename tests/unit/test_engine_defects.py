"""Defects that odd plans exposed (issue "One costing engine"), each pinned by a test."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from vnav_cli.engine.api import cost_flight
from vnav_cli.plan import StepClimb, read_plan
from vnav_cli.route import build_route, find_airport

ROOT = Path(__file__).resolve().parents[2]
E190, E190_PDB = read_plan(ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml")
CYUL_CYVR = build_route(E190.places())


def e190(**changes: object):  # type: ignore[no-untyped-def]
    return cost_flight(E190_PDB, dataclasses.replace(E190, **changes), CYUL_CYVR)


@pytest.mark.parametrize("at_nm", [1867.0, 1868.5, 1870.0, 1871.5])
def test_a_step_climb_just_before_the_tod_is_dropped_not_a_failure(at_nm: float) -> None:
    """With the step the descent ends past CYVR, without it short: no TOD closes around it.

    The step is left out with a warning, every time, and the flight is costed as one that
    never planned it (to the TOD's tolerance).
    """
    base = {"weight_kg": 45000.0, "cruise_altitude_ft": 35000.0}
    step = (StepClimb(at_nm, 37000.0, 1),)
    r = e190(**base, step_climbs=step)
    assert "step_climb" not in [p.phase for p in r.phases]
    assert r.warnings == (
        f"step climb at {at_nm:g} nm skipped: it would not end before the top of descent",
    )
    plain = e190(**base)
    assert r.totals.fuel_kg == pytest.approx(plain.totals.fuel_kg, abs=2.0)
    assert CYUL_CYVR.length_nm - E190.tolerance_nm <= r.totals.distance_nm <= CYUL_CYVR.length_nm


def test_back_to_back_step_climbs_are_both_flown_the_second_where_the_first_ends() -> None:
    """Both are flown, and no warning says the second was skipped; it begins where the first
    ends, 0.6 nm after its point, and a warning says so (the two ran into one another with no
    word: found by a hostile-input review)."""
    steps = (StepClimb(153.0, 35000.0, 1), StepClimb(168.0, 37000.0, 2))
    r = e190(cruise_altitude_ft=33000.0, step_climbs=steps)
    names = [p.phase for p in r.phases]
    assert names.count("step_climb") == 1  # the two run into one another
    step = r.phases[names.index("step_climb")]
    assert (step.start_altitude_ft, step.end_altitude_ft) == (33000.0, 37000.0)
    climbs = [s for s in r.segments if s.phase == "step_climb"]
    assert {s.end_altitude_ft for s in climbs} >= {35000.0, 37000.0}
    (second,) = [s for s in climbs if s.start_altitude_ft == 35000.0]  # the second's first band
    assert second.start_nm > 168.05
    assert r.warnings == (
        f"step climb at 168 nm begins at {second.start_nm:.1f} nm, where the step climb before "
        "it ends",
    )


def test_a_landing_weight_above_the_mlw_is_warned_about() -> None:
    """Montreal - Quebec (about 130 nm) at the E190's MTOW lands some 6 t above its MLW."""
    ac = E190_PDB.aircraft
    route = build_route((find_airport("CYUL"), find_airport("CYQB")))
    r = cost_flight(E190_PDB, dataclasses.replace(E190, weight_kg=ac.mtow_kg), route)
    lw = r.totals.landing_weight_kg
    assert lw > ac.mlw_kg + 5000.0
    assert r.warnings[-1] == (
        f"the landing weight {lw:.0f} kg (at 2,000 ft) is above the aircraft's MLW "
        f"{ac.mlw_kg:.0f} kg"
    )
    below = e190(weight_kg=ac.mlw_kg + 500.0)  # the long route burns it off
    assert not any("MLW" in w for w in below.warnings)


def test_a_trip_fuel_above_the_tank_capacity_is_warned_about() -> None:
    """Montreal - Paris (about 3,000 nm) at 50 t burns some 13.8 t; an E190's tanks hold
    12,680 kg: a plan by weight_kg (no fuel plan to refuse it) said nothing."""
    ac = E190_PDB.aircraft
    route = build_route((find_airport("CYUL"), find_airport("LFPG")))
    r = cost_flight(E190_PDB, dataclasses.replace(E190, weight_kg=50000.0), route)
    assert r.totals.fuel_kg > ac.fuel_capacity_kg + 500.0
    assert r.warnings[-1] == (
        f"the trip fuel {r.totals.fuel_kg:.0f} kg is above the aircraft's tank capacity "
        f"{ac.fuel_capacity_kg:.0f} kg: the flight cannot be flown without a fuel stop"
    )
    assert not any("tank capacity" in w for w in e190().warnings)  # CYUL-CYVR: within it


def test_below_the_oew_says_how_short_the_flight_is() -> None:
    from vnav_cli.errors import VnavError

    with pytest.raises(VnavError) as caught:
        e190(weight_kg=E190_PDB.aircraft.oew_kg + 3000.0)
    message = str(caught.value)
    assert "below the aircraft's OEW" in message
    assert message.endswith("kg of fuel short)") and " of 1994 nm it is already " in message


def test_an_acceleration_cut_short_by_the_cruise_altitude_is_charged_the_part_flown() -> None:
    """Synthetic PDB: 250 -> 300 kt costs 50 kg and 5 nm and gains 500 ft; cruising at
    10,200 ft flies 200 of those 500 ft, so 2/5 of it, and leaves the flight at 270 kt."""
    from tests.unit.test_engine import FlatRoute, phase, synthetic_pdb, synthetic_plan

    r = cost_flight(synthetic_pdb(), synthetic_plan(cruise_altitude_ft=10200.0), FlatRoute(300.0))
    acc = phase(r, "acceleration")
    assert (acc.fuel_kg, acc.distance_nm, acc.end_altitude_ft) == pytest.approx((20, 2, 10200))
    assert acc.speed == "250 kt-270 kt"
    # the descent from 10,200 ft is 2/5 of the 300 -> 250 kt deceleration (25 kg, 10 nm)
    dec = phase(r, "deceleration")
    assert (dec.fuel_kg, dec.distance_nm, dec.start_altitude_ft) == pytest.approx((10, 4, 10200))
    assert dec.speed == "270 kt-250 kt"
    full = cost_flight(synthetic_pdb(), synthetic_plan(), FlatRoute(500.0))
    assert phase(full, "acceleration").fuel_kg == pytest.approx(50.0)


@pytest.mark.parametrize(("length_nm", "ias_kt"), [(50.0, 250.0), (60.0, 290.0)])
def test_a_low_cruise_flies_a_legal_indicated_speed(length_nm: float, ias_kt: float) -> None:
    """A 50 nm route cruises at 10,000 ft: at 250 kt IAS, not at M0.78 (437 kt there,
    above the E190's VMO of 320 kt and the 250 kt limit); 60 nm, at 11,000 ft, at the climb
    IAS of 290 kt. The cruise table is entered at the Mach of that IAS."""
    from tests.unit.test_engine_failures import due_east
    from vnav_cli import atmosphere as atm
    from vnav_cli.costing import cost_plan_text

    r = cost_plan_text(due_east(length_nm, 40000.0), "low.yaml")
    cruise = next(p for p in r.phases if p.phase == "cruise")
    alt = cruise.start_altitude_ft
    assert (alt <= 10000.0) == (ias_kt == 250.0)
    isa = 0.0
    assert atm.tas_to_ias_kt(cruise.start_tas_kt, alt, isa) == pytest.approx(ias_kt)
    assert cruise.speed == f"{ias_kt:g} kt"
    assert ias_kt <= E190_PDB.aircraft.vmo_kt
    assert any(
        w.startswith(f"the cruise at {alt:.0f} ft flies {ias_kt:g} kt IAS") for w in r.warnings
    )


def test_the_cruise_speed_rule() -> None:
    """speeds.cruise_mach: the plan's Mach above the crossover; below it the climb IAS, capped
    by VMO, and 250 kt at or below 10,000 ft."""
    from vnav_cli import atmosphere as atm
    from vnav_cli.speeds import cruise_mach

    mach, cap, by_ias = cruise_mach(0.78, 290.0, 250.0, 320.0, 37000.0)
    assert (float(mach), bool(by_ias)) == (0.78, False)
    mach, cap, by_ias = cruise_mach(0.78, 290.0, 250.0, 320.0, 20000.0)
    assert bool(by_ias) and float(cap) == 290.0
    assert float(mach) == pytest.approx(atm.ias_to_mach(290.0, 20000.0))
    mach, cap, by_ias = cruise_mach(0.78, 340.0, 250.0, 320.0, 20000.0)
    assert float(cap) == 320.0  # VMO
    mach, cap, by_ias = cruise_mach(0.78, 290.0, 250.0, 320.0, 10000.0)
    assert float(cap) == 250.0 and float(mach) == pytest.approx(atm.ias_to_mach(250.0, 10000.0))


def test_a_weight_that_reaches_the_oew_only_past_the_tod_is_not_an_error() -> None:
    """A 100 nm leg that would end below the OEW, cut by a TOD before that: the flight lands
    above the OEW and is costed (the leg's failure once counted from its start)."""
    plan, pdb = read_plan(ROOT / "flightplans" / "e190-klax-kmsp-1.yaml")
    route = build_route(plan.places())
    for weight_kg in (33150.3, 33150.2):
        r = cost_flight(
            pdb, dataclasses.replace(plan, weight_kg=weight_kg, waypoint_spacing_nm=100.0), route
        )
        assert r.totals.landing_weight_kg > pdb.aircraft.oew_kg


def test_a_step_climb_below_the_crossover_climbs_at_the_climb_ias() -> None:
    """Cruising at FL150 and FL170 at 290 kt IAS, the step between them climbs at 290 kt too,
    not at M0.76 (about 480 kt TAS there, far above VMO)."""
    route = build_route((find_airport("CYUL"), find_airport("CYYZ")))
    steps = (StepClimb(100.0, 17000.0, 1),)
    r = cost_flight(
        E190_PDB,
        dataclasses.replace(E190, weight_kg=42000.0, cruise_altitude_ft=15000.0, step_climbs=steps),
        route,
    )
    step = next(p for p in r.phases if p.phase == "step_climb")
    assert step.speed == "290 kt" and (step.start_altitude_ft, step.end_altitude_ft) == (
        15000,
        17000,
    )
    assert not any(w.startswith("step_climb:") for w in r.warnings)
    assert step.fuel_kg < 200.0  # 2,000 ft, not the 700 kg it took at M0.76


def test_a_pdb_whose_cruise_table_starts_at_m0_6_says_why_a_low_cruise_fails(
    tmp_path: Path,
) -> None:
    """PDBs built before the cruise tables started at M0.32: a cruise held at an IAS below
    their Mach numbers is a clear error, not a grid error from deep inside."""
    from tests.unit.test_engine_failures import due_east
    from vnav_cli.costing import cost_plan_text
    from vnav_cli.errors import VnavError
    from vnav_cli.pdb import read_pdb, write_pdb

    old = tmp_path / "OLD190"
    pdb = read_pdb(ROOT / "pdb" / "E190")
    tables = pdb.tables()
    cruise = tables["cruise_mach"]
    keep = cruise.grids[0] >= 0.6 - 1e-9
    tables["cruise_mach"] = type(cruise)(
        cruise.name,
        cruise.axes,
        (cruise.grids[0][keep], *cruise.grids[1:]),
        cruise.outputs,
        {o: v[keep] for o, v in cruise.values.items()},
    )
    import yaml

    meta = yaml.safe_load((ROOT / "pdb" / "E190" / "aircraft.yaml").read_text(encoding="utf-8"))
    write_pdb(old, {**meta, "name": "OLD190"}, tables)
    text = due_east(60.0, 40000.0).replace("aircraft: E190", f"aircraft: {old}")
    with pytest.raises(VnavError) as caught:
        cost_plan_text(text, "low.yaml")
    message = str(caught.value)
    assert message.startswith("low.yaml: the cruise at ")
    assert "below the Mach numbers of this PDB's cruise table (0.6..0.82)" in message
    assert "vnav pdb build" in message


def test_waypoints_after_a_dropped_step_are_never_farther_apart_than_the_spacing() -> None:
    steps = (StepClimb(1825.4, 37000.0, 1), StepClimb(1855.4, 39000.0, 2))
    r = e190(waypoint_spacing_nm=7.0, step_climbs=steps)
    legs = [s for s in r.segments if s.phase == "cruise"][:-1]  # the last is cut at the TOD
    assert max(s.distance_nm for s in legs) <= 7.0 + 1e-9


def test_a_step_climb_planned_within_the_one_before_is_warned_about_where_it_began() -> None:
    """A step at 510 nm, 10 nm after one at 500 nm whose climb takes some 16 nm: it begins
    where that one ends, and says so; a step on its own point says nothing."""
    steps = (StepClimb(500.0, 37000.0, 1), StepClimb(510.0, 39000.0, 2))
    r = e190(cruise_altitude_ft=35000.0, step_climbs=steps)
    (late,) = r.warnings
    began = float(late.split(" begins at ")[1].split(" nm")[0])
    assert (
        late
        == f"step climb at 510 nm begins at {began:.1f} nm, where the step climb before it ends"
    )
    climbs = [s for s in r.segments if s.phase == "step_climb"]
    first_ends = max(s.end_nm for s in climbs if s.end_altitude_ft == 37000.0)
    assert began == round(first_ends, 1) and began > 512.0
    apart = (StepClimb(500.0, 37000.0, 1), StepClimb(900.0, 39000.0, 2))
    assert e190(cruise_altitude_ft=35000.0, step_climbs=apart).warnings == ()
