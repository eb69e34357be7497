"""The vectorised engine gives the scalar engine's results, flight for flight."""

from __future__ import annotations

import dataclasses
import random
from pathlib import Path

import pytest

from vnav_cli.engine.flight import cost_flight
from vnav_cli.engine.vector import cost_many
from vnav_cli.errors import VnavError
from vnav_cli.plan import StepClimb, read_plan
from vnav_cli.route import build_route, find_airport

ROOT = Path(__file__).resolve().parents[2]
AIRPORTS = [
    "KLAX",
    "KMSP",
    "KJFK",
    "KORD",
    "KDFW",
    "KDEN",
    "KSEA",
    "KATL",
    "KMIA",
    "KBOS",
    "CYUL",
    "CYYZ",
    "CYVR",
    "KSFO",
    "KPHX",
    "KIAH",
    "KLAS",
    "KSAN",
]


def random_flights(plan_file: str, n: int, seed: int):  # type: ignore[no-untyped-def]
    base, pdb = read_plan(ROOT / "flightplans" / plan_file)
    ac = pdb.aircraft
    rng = random.Random(seed)
    plans, routes = [], []
    for _ in range(n):
        a, b = rng.sample(AIRPORTS, 2)
        plans.append(
            dataclasses.replace(
                base,
                origin=find_airport(a),
                destination=find_airport(b),
                weight_kg=rng.uniform(ac.oew_kg + 0.15 * (ac.mtow_kg - ac.oew_kg), ac.mtow_kg),
                cruise_altitude_ft=float(rng.randrange(25000, 40000, 1000)),
                cruise_mach=rng.choice([0.72, 0.74, 0.76, 0.78]),
                climb_ias_kt=rng.choice([250.0, 270.0, 290.0, 300.0]),
                descent_ias_kt=rng.choice([250.0, 280.0, 300.0]),
                isa_dev_c=rng.uniform(-20, 20),
                cost_index_kg_h=rng.choice([0.0, 25.0]),
                waypoint_spacing_nm=rng.choice([10.0, 25.0, 50.0]),
            )
        )
        routes.append(build_route([find_airport(a), find_airport(b)]))
    return pdb, plans, routes


def close(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-9 * max(1.0, abs(a))


@pytest.mark.parametrize(
    ("plan_file", "seed"),
    [("e190-klax-kmsp-1.yaml", 1), ("a333-klax-kmsp-4.yaml", 2), ("a320-lfpg-lemd-steps.yaml", 3)],
)
def test_same_results_as_the_scalar_engine(plan_file: str, seed: int) -> None:
    pdb, plans, routes = random_flights(plan_file, 60, seed)
    # mix in what the vector path hands back: a step climb and a hopelessly short route
    plans[0] = dataclasses.replace(plans[0], step_climbs=(StepClimb(300.0, 41000.0, 1),))
    short = build_route([find_airport("KLAX"), find_airport("KSAN")])
    routes[1] = short
    vector = cost_many(pdb, plans, routes)
    assert len(vector) == len(plans)
    lowered = [
        r
        for r in vector
        if not isinstance(r, VnavError)
        and r.cruise_altitude_ft < plans[vector.index(r)].cruise_altitude_ft
    ]
    assert lowered, "the sample should hold a flight too short for its cruise altitude"
    for plan, route, got in zip(plans, routes, vector, strict=True):
        try:
            want = cost_flight(pdb, plan, route)
        except VnavError as exc:
            assert isinstance(got, VnavError) and str(got) == str(exc)
            continue
        assert not isinstance(got, VnavError), got
        for key in (
            "fuel_kg",
            "time_min",
            "cost_kg",
            "distance_nm",
            "landing_weight_kg",
            "toc_nm",
            "tod_nm",
        ):
            assert close(getattr(got.totals, key), getattr(want.totals, key)), key
        assert [p.phase for p in got.phases] == [p.phase for p in want.phases]
        for pg, pw in zip(got.phases, want.phases, strict=True):
            assert pg.speed == pw.speed and pg.n_segments == pw.n_segments
            for key in (
                "fuel_kg",
                "time_s",
                "start_nm",
                "end_nm",
                "start_altitude_ft",
                "end_altitude_ft",
                "start_weight_kg",
                "end_weight_kg",
                "start_tas_kt",
                "end_tas_kt",
                "start_lat",
                "start_lon",
                "end_lat",
                "end_lon",
            ):
                assert close(getattr(pg, key), getattr(pw, key)), (pg.phase, key)
        assert got.warnings == want.warnings
        assert got.cruise_altitude_ft == want.cruise_altitude_ft
