"""Accuracy targets of the PDB method against the reference simulation, on every sample flight.

At 25 nm waypoint spacing: total fuel within 0.5 %, total time within 0.3 %, each phase's fuel
within 2 % (issue 4; the paper itself reached 1-3 %).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from vnav_cli.reference.compare import validate_plan_text

pytestmark = pytest.mark.needs_extra("model")

ROOT = Path(__file__).resolve().parents[2]
PLANS = sorted(
    p for p in (ROOT / "flightplans").glob("*.yaml") if not p.name.startswith("baseline")
)


@pytest.fixture(scope="module", params=PLANS, ids=lambda p: p.stem)
def validation(request: pytest.FixtureRequest):  # type: ignore[no-untyped-def]
    path: Path = request.param
    return validate_plan_text(path.read_text(), str(path.relative_to(ROOT)))


def test_total_fuel_within_half_a_percent(validation) -> None:  # type: ignore[no-untyped-def]
    assert abs(validation.total.fuel_diff_pct) < 0.5


def test_total_time_within_0_3_percent(validation) -> None:  # type: ignore[no-untyped-def]
    assert abs(validation.total.time_diff_pct) < 0.3


def test_each_phase_fuel_within_2_percent(validation) -> None:  # type: ignore[no-untyped-def]
    for phase in validation.phases:
        assert abs(phase.fuel_diff_pct) < 2.0, phase


def test_same_phases_in_both(validation) -> None:  # type: ignore[no-untyped-def]
    ref_names = {p.phase for p in validation.reference.phases}
    pdb_names = {p.phase for p in validation.pdb_result.phases}
    assert ref_names == pdb_names


def test_reference_closes_on_the_destination(validation) -> None:  # type: ignore[no-untyped-def]
    assert abs(validation.reference.distance_nm - validation.distance_nm) < 0.011
