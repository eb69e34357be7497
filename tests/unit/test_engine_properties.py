"""Properties of the engine on the shipped PDBs, generated with Hypothesis."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st

from tests.segment_checks import check_segments
from vnav_cli.engine.api import cost_flight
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
def test_segment_log_holds_and_distance_closes(weight_kg: float, isa_c: float, mach: float) -> None:
    r = cost(weight_kg=weight_kg, isa_dev_c=isa_c, cruise_mach=mach)
    check_segments(r, weight_kg)  # the sums, checked against the weight chain segment by segment
    assert ROUTE.length_nm - PLAN.tolerance_nm <= r.totals.distance_nm <= ROUTE.length_nm + 1e-6


SPACINGS_NM = (5.0, 10.0, 25.0, 50.0, 100.0)


@settings(max_examples=10, deadline=None)
@given(st.floats(36000, 48000), st.floats(-15, 15))
def test_the_spacing_no_longer_moves_the_fuel(weight_kg: float, isa_c: float) -> None:
    """The paper's start-weight fuel flow made coarser spacings burn more, in proportion to the
    spacing (+0.2 % at 100 nm on this flight). With the flow at the mid-segment weight the error
    is of the spacing squared: from 5 to 100 nm the fuel moves by less than 0.002 %."""
    fuel = [
        cost(weight_kg=weight_kg, isa_dev_c=isa_c, waypoint_spacing_nm=s).totals.fuel_kg
        for s in SPACINGS_NM
    ]
    assert (max(fuel) - min(fuel)) / fuel[0] < 2e-5, fuel
