"""Properties of the engine on the shipped PDBs, generated with Hypothesis."""

from __future__ import annotations

import dataclasses
import itertools
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from vnav_cli.engine.flight import cost_flight
from vnav_cli.plan import read_plan
from vnav_cli.route import build_route

ROOT = Path(__file__).resolve().parents[2]
PLAN, PDB = read_plan(ROOT / "flightplans" / "e190-klax-kmsp-1.yaml")
ROUTE = build_route(PLAN.places())


def cost(**changes: float):  # type: ignore[no-untyped-def]
    return cost_flight(PDB, dataclasses.replace(PLAN, **changes), ROUTE)


@settings(max_examples=25, deadline=None)
@given(st.floats(36000, 48000), st.floats(1000, 2000))
def test_more_weight_never_burns_less(weight_kg: float, extra_kg: float) -> None:
    light, heavy = cost(weight_kg=weight_kg), cost(weight_kg=weight_kg + extra_kg)
    assert heavy.totals.fuel_kg > light.totals.fuel_kg


@settings(max_examples=25, deadline=None)
@given(st.floats(36000, 50000), st.floats(-20, 20), st.floats(0.70, 0.80))
def test_totals_are_sums_and_distance_closes(weight_kg: float, isa_c: float, mach: float) -> None:
    r = cost(weight_kg=weight_kg, isa_dev_c=isa_c, cruise_mach=mach)
    assert abs(r.totals.fuel_kg - sum(p.fuel_kg for p in r.phases)) < 1e-6
    assert abs(r.totals.time_min - sum(p.time_min for p in r.phases)) < 1e-9
    assert ROUTE.length_nm - PLAN.tolerance_nm <= r.totals.distance_nm <= ROUTE.length_nm + 1e-6
    weights = [s.start_weight_kg for s in r.segments]
    assert all(b < a for a, b in itertools.pairwise(weights))
    assert r.segments[-1].end_altitude_ft == 2000.0 and r.segments[0].start_altitude_ft == 2000.0


@settings(max_examples=15, deadline=None)
@given(st.sampled_from([5.0, 10.0, 25.0, 50.0, 100.0]))
def test_spacing_changes_fuel_only_a_little(spacing_nm: float) -> None:
    """Weight updated less often burns a little more (the paper's main source of error)."""
    base = cost(waypoint_spacing_nm=25.0).totals.fuel_kg
    other = cost(waypoint_spacing_nm=spacing_nm).totals.fuel_kg
    assert abs(other - base) / base < 0.01
