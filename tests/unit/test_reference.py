"""The reference simulation: step convergence, conservation, and independence from the PDB."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

pytest.importorskip("openap")

from vnav_cli.model.physics import load_openap_model
from vnav_cli.plan import read_plan
from vnav_cli.reference.simulate import DEFAULT_STEP_S, simulate
from vnav_cli.route import build_route

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("name", ["e190-klax-kmsp-1", "b738-kjfk-kmia-steps"])
def test_halving_the_step_changes_fuel_by_under_0_05_percent(name: str) -> None:
    plan, pdb = read_plan(ROOT / "flightplans" / f"{name}.yaml")
    route = build_route(plan.places())
    model = load_openap_model(pdb.aircraft.name)
    coarse = simulate(model, plan, route.length_nm, step_s=DEFAULT_STEP_S)
    fine = simulate(model, plan, route.length_nm, step_s=DEFAULT_STEP_S / 2)
    assert abs(coarse.fuel_kg - fine.fuel_kg) / fine.fuel_kg < 0.0005
    assert abs(coarse.time_min - fine.time_min) / fine.time_min < 0.0005


def test_phases_are_contiguous_and_sum_to_totals() -> None:
    plan, _pdb = read_plan(ROOT / "flightplans" / "b738-kjfk-kmia-steps.yaml")
    route = build_route(plan.places())
    ref = simulate(load_openap_model("B738"), plan, route.length_nm)
    names = [p.phase for p in ref.phases]
    assert names.count("step_climb") == 2
    assert names[0] == "climb_ias_250" and names[-1] == "descent_ias_250"
    for a, b in zip(ref.phases, ref.phases[1:], strict=False):
        assert b.start_nm == pytest.approx(a.end_nm, abs=1e-9)
        assert b.start_altitude_ft == pytest.approx(a.end_altitude_ft, abs=1e-6)
    assert ref.fuel_kg == pytest.approx(sum(p.fuel_kg for p in ref.phases))
    assert ref.landing_weight_kg == pytest.approx(plan.weight_kg - ref.fuel_kg)
    assert ref.phases[-1].end_altitude_ft == 2000.0
    dec = next(p for p in ref.phases if p.phase == "deceleration")
    assert dec.end_altitude_ft == pytest.approx(10000.0, abs=1.0)


def test_reference_does_not_read_the_pdb(monkeypatch: pytest.MonkeyPatch) -> None:
    """The reference must stand on the model alone: break every table lookup and fly anyway."""
    plan, _pdb = read_plan(ROOT / "flightplans" / "a333-cyul-cyyz-1.yaml")
    route = build_route(plan.places())
    from vnav_cli.pdb.table import Table

    def refuse(*_a: object, **_k: object) -> None:
        raise AssertionError("the reference simulation looked up a PDB table")

    for name in ("lookup", "lookup_all", "lookup_array", "lookup_all_array"):
        monkeypatch.setattr(Table, name, refuse)
    ref = simulate(load_openap_model("A333"), plan, route.length_nm)
    assert ref.fuel_kg > 0
    assert "vnav_cli.engine.flight" not in {m for m in sys.modules if "reference" in m}
