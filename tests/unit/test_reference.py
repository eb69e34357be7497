"""The reference simulation: step convergence, conservation, and independence from the PDB."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from vnav_cli.model.physics import load_openap_model
from vnav_cli.plan import read_plan
from vnav_cli.reference.simulate import DEFAULT_STEP_S, simulate
from vnav_cli.route import build_route

pytestmark = pytest.mark.needs_extra("model")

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


# In a fresh interpreter, with the costing engine made unimportable before anything is imported:
# importing the module given, and flying a plan with the reference, must not reach for it.
_WITHOUT_THE_ENGINE = """
import sys
from pathlib import Path


class RefuseTheEngine:
    def find_spec(self, name, path=None, target=None):
        if name == "vnav_cli.engine" or name.startswith("vnav_cli.engine."):
            raise ImportError(f"the reference imported {{name}}")
        return None


sys.meta_path.insert(0, RefuseTheEngine())
import {module}
from vnav_cli.model.physics import load_openap_model
from vnav_cli.plan import read_plan
from vnav_cli.reference.simulate import simulate
from vnav_cli.route import build_route

plan, _pdb = read_plan(Path(sys.argv[1]))
ref = simulate(load_openap_model("E190"), plan, build_route(plan.places()).length_nm)
print(f"{{ref.fuel_kg:.1f}}")
"""


def _fly_without_the_engine(module: str) -> subprocess.CompletedProcess[str]:
    script = _WITHOUT_THE_ENGINE.format(module=module)
    plan = ROOT / "flightplans" / "e190-klax-kmsp-1.yaml"
    return subprocess.run(
        [sys.executable, "-c", script, str(plan)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )


def test_the_reference_never_imports_the_costing_engine() -> None:
    """The reference stands apart from the method it checks: it must not import vnav_cli.engine."""
    done = _fly_without_the_engine("vnav_cli.reference.simulate")
    assert done.returncode == 0, done.stderr
    assert float(done.stdout) > 1000.0
    # The check can fail: the comparison module, which runs both, does import the engine.
    done = _fly_without_the_engine("vnav_cli.reference.compare")
    assert done.returncode == 1
    assert done.stderr.endswith("ImportError: the reference imported vnav_cli.engine\n")
