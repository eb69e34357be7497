"""One engine: a flight costs exactly the same alone as inside a batch of mixed flights.

The batches mix what used to be handed from one engine to another: step climbs (one, two,
back to back), ISA profiles along the route, winds (components, vectors, profiles), routes too
short for the planned cruise altitude, routes too short to fly at all, and several aircraft.
"""

from __future__ import annotations

import dataclasses
import random
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.segment_checks import check_segments
from vnav_cli.batch.costing import _cost_plans
from vnav_cli.engine.api import cost_flight
from vnav_cli.errors import VnavError
from vnav_cli.plan import StepClimb, read_plan
from vnav_cli.route import build_route, find_airport
from vnav_cli.wind import Wind, WindLevel

ROOT = Path(__file__).resolve().parents[2]
AIRPORTS = ["KLAX", "KMSP", "KJFK", "KORD", "KMDW", "KDFW", "KSEA", "KMIA", "KBOS", "CYUL"]
AIRPORTS += ["CYOW", "CYYZ", "CYVR", "KSFO", "KSAN", "KLAS", "KEWR", "KLGA"]
PLAN_FILES = ["e190-cyul-cyvr-4.yaml", "a320-lfpg-lemd-steps.yaml", "a333-klax-kmsp-4.yaml"]


def odd_flight(rng: random.Random, plan_file: str | None = None):  # type: ignore[no-untyped-def]
    base, pdb = read_plan(ROOT / "flightplans" / (plan_file or rng.choice(PLAN_FILES)))
    ac = pdb.aircraft
    a, b = rng.sample(AIRPORTS, 2)
    route = build_route((find_airport(a), find_airport(b)))
    length = route.length_nm
    alt = float(rng.randrange(25000, 40000, 1000))
    steps: tuple[StepClimb, ...] = ()
    if rng.random() < 0.4 and length > 300:
        ats = sorted(rng.uniform(50, length - 20) for _ in range(rng.choice([1, 2, 3])))
        if rng.random() < 0.3:
            ats = [ats[0], ats[0] + 1.0]  # back to back
        steps = tuple(StepClimb(x, alt + 2000 * (j + 1), 0) for j, x in enumerate(ats))
    wind = Wind()
    roll = rng.random()
    if roll < 0.2:
        wind = Wind(component_kt=rng.uniform(-80, 80))
    elif roll < 0.35:
        wind = Wind(levels=(WindLevel(0.0, rng.uniform(0, 120), rng.uniform(0, 360)),))
    elif roll < 0.45:
        wind = Wind(
            levels=tuple(
                WindLevel(a, rng.uniform(0, 150), rng.uniform(0, 360)) for a in (5000.0, 30000.0)
            )
        )
    profile: tuple[tuple[float, float], ...] = ()
    if rng.random() < 0.3:
        points = sorted(rng.uniform(0, length) for _ in range(rng.randint(2, 4)))
        profile = tuple((x, rng.uniform(-15, 15)) for x in points)
    plan = dataclasses.replace(
        base,
        origin=find_airport(a),
        destination=find_airport(b),
        weight_kg=rng.uniform(ac.oew_kg + 0.1 * (ac.mtow_kg - ac.oew_kg), ac.mtow_kg),
        cruise_altitude_ft=alt,
        cruise_mach=rng.choice([0.72, 0.76, 0.78]),
        climb_ias_kt=rng.choice([250.0, 270.0, 290.0, 300.0]),
        descent_ias_kt=rng.choice([250.0, 280.0, 300.0]),
        isa_dev_c=rng.uniform(-15, 15),
        isa_profile=profile,
        step_climbs=steps,
        waypoint_spacing_nm=rng.choice([10.0, 25.0, 50.0]),
        wind=wind,
    )
    return plan, pdb, route


def alone(item):  # type: ignore[no-untyped-def]
    plan, pdb, route = item
    try:
        return cost_flight(pdb, plan, route)
    except VnavError as exc:
        return exc


def assert_same(got, want) -> None:  # type: ignore[no-untyped-def]
    if isinstance(want, VnavError):
        assert type(got) is type(want) and str(got) == str(want)
        return
    assert got == want  # every field, every phase and every segment, to the last bit


@settings(max_examples=8, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(2, 64))
def test_a_batch_costs_every_flight_as_it_costs_alone(seed: int, n: int) -> None:
    rng = random.Random(seed)
    items = [odd_flight(rng) for _ in range(n)]
    for got, item in zip(_cost_plans(items), items, strict=True):
        assert_same(got, alone(item))


def test_the_sample_holds_what_it_claims() -> None:
    """The mix exercises lowered cruises, errors, steps and profiles, and every result holds."""
    rng = random.Random(7)
    items = [odd_flight(rng) for _ in range(64)]
    results = _cost_plans(items)
    ok = [(r, it) for r, it in zip(results, items, strict=True) if not isinstance(r, VnavError)]
    assert any(isinstance(r, VnavError) for r in results)
    assert any(r.cruise_altitude_ft < it[0].cruise_altitude_ft for r, it in ok)
    assert any(any(p.phase == "step_climb" for p in r.phases) for r, _ in ok)
    assert any(it[0].isa_profile for _, it in ok)
    assert any(it[0].wind.component_kt for _, it in ok)
    assert any(len(it[0].wind.levels) > 1 for _, it in ok)
    assert len({it[1].aircraft.name for _, it in ok}) == len(PLAN_FILES)
    for r, (plan, _pdb, _route) in ok:
        check_segments(r, plan.weight_kg)


def test_a_large_batch_of_one_aircraft_costs_every_flight_as_alone() -> None:
    """80 odd flights of one aircraft: a batch that large walks a climb or descent by the
    flights that fly it alone (engine/bands.py, COMPACT_MIN_FLIGHTS; the batches above are
    mostly smaller, by aircraft), which must change no figure of any flight, nor its errors
    and warnings."""
    from vnav_cli.engine import bands

    rng = random.Random(23)
    items = [odd_flight(rng, "a320-lfpg-lemd-steps.yaml") for _ in range(80)]
    assert len(items) >= 2 * bands.COMPACT_MIN_FLIGHTS
    results = _cost_plans(items)
    assert any(isinstance(r, VnavError) for r in results)
    assert any(r.warnings for r in results if not isinstance(r, VnavError))
    for got, item in zip(results, items, strict=True):
        assert_same(got, alone(item))


def test_a_flight_alone_costs_the_same_on_floats_as_on_arrays_of_one(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A flight alone in still air walks and cruises on Python floats (engine.run
    ALONE_IN_FLOATS); on arrays of one, as a batch's loops take them, it costs the same bits,
    errors and warnings included (odd flights of every sample aircraft, steps, profiles)."""
    from vnav_cli.engine import run as engine_run

    rng = random.Random(5)
    items = [odd_flight(rng) for _ in range(12)]
    items = [(dataclasses.replace(p, wind=Wind()), pdb, r) for p, pdb, r in items]
    floats = [alone(item) for item in items]
    monkeypatch.setattr(engine_run, "ALONE_IN_FLOATS", False)
    for want, item in zip(floats, items, strict=True):
        assert_same(alone(item), want)


@settings(max_examples=6, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(2, 48))
def test_a_flights_figures_alone_are_its_results_to_the_last_bit(seed: int, n: int) -> None:
    """cost_many(figures_only=True), which the optimizer costs its candidates with, gives each
    flight's totals, first cruise altitude and warnings (those of its MLW and tank capacity
    too) as its FlightResult holds them, and the same errors, in the same batches."""
    from vnav_cli.engine.api import cost_many
    from vnav_cli.engine.result import FlightFigures

    rng = random.Random(seed)
    item = odd_flight(rng)
    pdb = item[1]
    items = [item, *(odd_flight(rng, item[0].source.rsplit("/", 1)[-1]) for _ in range(n - 1))]
    plans, routes = [p for p, _, _ in items], [r for _, _, r in items]
    full = cost_many(pdb, plans, routes)
    lean = cost_many(pdb, plans, routes, figures_only=True)
    for got, want in zip(lean, full, strict=True):
        if isinstance(want, VnavError):
            assert_same(got, want)
            continue
        assert isinstance(got, FlightFigures)
        t = want.totals
        assert (got.fuel_kg, got.time_min, got.toc_nm, got.tod_nm) == (
            t.fuel_kg,
            t.time_min,
            t.toc_nm,
            t.tod_nm,
        )
        assert got.totals is got and got.name == want.name
        assert got.cruise_altitude_ft == want.cruise_altitude_ft
        assert got.warnings == want.warnings


@settings(max_examples=5, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(2, 40))
def test_figures_asked_for_some_flights_of_a_batch_leave_the_others_whole(
    seed: int, n: int
) -> None:
    """figures_only given a flag a plan (the optimizer's candidates with the plans it reports,
    in one batch): FlightFigures where asked, and elsewhere each FlightResult as a batch of
    FlightResults gives it, every phase and segment to the last bit."""
    from vnav_cli.engine.api import cost_many
    from vnav_cli.engine.result import FlightFigures

    rng = random.Random(seed)
    item = odd_flight(rng)
    pdb = item[1]
    items = [item, *(odd_flight(rng, item[0].source.rsplit("/", 1)[-1]) for _ in range(n - 1))]
    plans, routes = [p for p, _, _ in items], [r for _, _, r in items]
    lean = [rng.random() < 0.5 for _ in plans]
    mixed = cost_many(pdb, plans, routes, figures_only=lean)
    full = cost_many(pdb, plans, routes)
    figures = cost_many(pdb, plans, routes, figures_only=True)
    for got, flag, want, fig in zip(mixed, lean, full, figures, strict=True):
        if isinstance(want, VnavError):
            assert_same(got, want)
        elif flag:
            assert isinstance(got, FlightFigures) and got == fig
        else:
            assert_same(got, want)


def test_figures_asked_for_some_flights_through_a_field_or_a_fuel_plan() -> None:
    """A batch with a flight through a weather field, or a plan that gives zfw_kg, costs each
    kind as asked too (cost_many costs those apart)."""
    from vnav_cli.engine.api import cost_many
    from vnav_cli.engine.result import FlightFigures

    field_plan, pdb = read_plan(ROOT / "flightplans" / "e190-cyul-cyvr-field.yaml")
    plain, _ = read_plan(ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml")
    route = build_route(plain.places())
    field_route = build_route(field_plan.places())
    zfw = dataclasses.replace(plain, zfw_kg=plain.weight_kg)
    plans = [field_plan, plain, field_plan, plain, zfw]
    routes = [field_route, route, field_route, route, route]
    lean = [True, True, False, False, True]
    got = cost_many(pdb, plans, routes, figures_only=lean)
    full = cost_many(pdb, plans, routes)
    assert isinstance(got[0], FlightFigures) and isinstance(got[1], FlightFigures)
    assert got[0].fuel_kg == full[0].totals.fuel_kg and got[1].fuel_kg == full[1].totals.fuel_kg
    assert_same(got[2], full[2])
    assert_same(got[3], full[3])
    assert_same(got[4], full[4])  # the zfw_kg plan's error, as a full batch gives it
    with pytest.raises(ValueError, match="2 figures_only flags for 5 plans"):
        cost_many(pdb, plans, routes, figures_only=[True, False])
