"""The PDB method against the reference simulation, phase by phase (`vnav validate`)."""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from typing import Any

from vnav_cli.costing import load_flight
from vnav_cli.engine.api import cost_flight
from vnav_cli.engine.result import PHASE_NAMES, FlightResult
from vnav_cli.errors import ModelError
from vnav_cli.model.bada import BadaModel
from vnav_cli.model.physics import load_openap_model
from vnav_cli.reference.simulate import DEFAULT_STEP_S, ReferenceResult, simulate


@dataclass(frozen=True)
class PhaseComparison:
    """Fuel and time of one phase (summed over its occurrences) by both methods."""

    phase: str
    fuel_pdb_kg: float
    fuel_ref_kg: float
    time_pdb_min: float
    time_ref_min: float

    @property
    def fuel_diff_kg(self) -> float:
        """PDB minus reference fuel."""
        return self.fuel_pdb_kg - self.fuel_ref_kg

    @property
    def fuel_diff_pct(self) -> float:
        """(pdb - ref) / ref x 100."""
        return _pct(self.fuel_pdb_kg, self.fuel_ref_kg)

    @property
    def time_diff_min(self) -> float:
        """PDB minus reference time."""
        return self.time_pdb_min - self.time_ref_min

    @property
    def time_diff_pct(self) -> float:
        """(pdb - ref) / ref x 100."""
        return _pct(self.time_pdb_min, self.time_ref_min)


@dataclass(frozen=True)
class SpacingPoint:
    """The PDB method at one waypoint spacing: its accuracy and its engine time."""

    spacing_nm: float
    fuel_pdb_kg: float
    fuel_diff_pct: float
    time_diff_pct: float
    engine_ms: float
    segments: int


@dataclass(frozen=True)
class Validation:
    """One plan costed both ways."""

    plan: str
    source: str
    aircraft: str
    distance_nm: float
    phases: tuple[PhaseComparison, ...]
    total: PhaseComparison
    engine_ms: float
    reference_s: float
    reference_step_s: float
    spacing: tuple[SpacingPoint, ...]
    pdb_result: FlightResult
    reference: ReferenceResult
    #: "vnav" (vnav's point-mass simulation) or "pybada" (pyBADA's trajectory segments)
    reference_kind: str = "vnav"

    @property
    def speed_ratio(self) -> float:
        """How many times faster the PDB method is than the reference simulation."""
        return self.reference_s * 1000.0 / self.engine_ms


def _pct(a: float, b: float) -> float:
    return (a - b) / b * 100.0 if b else float("nan")


def _engine_ms(pdb: Any, plan: Any, route: Any, min_time_s: float = 0.2) -> tuple[float, Any]:
    """Mean engine time (ms) over enough repeats to last `min_time_s`, and the result."""
    result = cost_flight(pdb, plan, route)
    n, elapsed = 0, 0.0
    start = time.perf_counter()
    while elapsed < min_time_s:
        cost_flight(pdb, plan, route)
        n += 1
        elapsed = time.perf_counter() - start
    return elapsed / n * 1000.0, result


#: The references `vnav validate --reference` offers.
REFERENCES = ("vnav", "pybada")


def model_of(pdb: Any, bada_dir: str | None = None) -> Any:
    """The aircraft model a PDB was built from: BADA (its aircraft.yaml `build.bada:`, read
    through pyBADA; `bada_dir` replaces the recorded folder) or else OpenAP, by its name."""
    from vnav_cli.model import bada

    model = bada.model_of_pdb(pdb.aircraft.build, bada_dir)
    if model is not None:
        return model
    if bada_dir is not None:
        raise ModelError(f"{pdb.path}: --bada-dir is for a PDB built from BADA; this one is not")
    return load_openap_model(pdb.aircraft.name)


def validate_plan_text(
    text: str,
    source: str,
    spacings_nm: tuple[float, ...] = (),
    step_s: float = DEFAULT_STEP_S,
    reference: str = "vnav",
    bada_dir: str | None = None,
) -> Validation:
    """Cost a plan with the PDB method and with a reference and compare them: vnav's own
    point-mass simulation of the PDB's aircraft model, or (`reference="pybada"`, a PDB built
    from BADA) pyBADA's trajectory segments flying the same schedule."""
    plan, pdb, route = load_flight(text, source)
    model = model_of(pdb, bada_dir)
    if reference == "pybada" and not isinstance(model, BadaModel):
        raise ModelError(
            f"{source}: --reference pybada needs a PDB built from BADA "
            f"(vnav pdb build --model bada3|bada4); {pdb.aircraft.name} was not"
        )
    if plan.zfw_kg is not None:
        # A fuel plan's trip is validated: from the weight at 2,000 ft its fuel plan finds.
        from vnav_cli.costing import fuel_plan_flight

        fp = fuel_plan_flight(pdb, plan, route).fuel_plan
        plan = dataclasses.replace(plan, weight_kg=fp.tow_kg - fp.takeoff_kg)
    engine_ms, result = _engine_ms(pdb, plan, route)
    ref_start = time.perf_counter()
    if reference == "pybada":
        from vnav_cli.reference.pybada_flight import simulate_pybada

        ref = simulate_pybada(model, plan, route.length_nm, result.cruise_altitude_ft)
    else:
        ref = simulate(model, plan, route.length_nm, result.cruise_altitude_ft, step_s, route)
    reference_s = time.perf_counter() - ref_start
    phases = _compare_phases(result, ref)
    total = PhaseComparison(
        "total", result.totals.fuel_kg, ref.fuel_kg, result.totals.time_min, ref.time_min
    )
    points = []
    for spacing in spacings_nm:
        other = dataclasses.replace(plan, waypoint_spacing_nm=float(spacing))
        ms, r = _engine_ms(pdb, other, route, 0.1)
        points.append(
            SpacingPoint(
                spacing_nm=float(spacing),
                fuel_pdb_kg=r.totals.fuel_kg,
                fuel_diff_pct=_pct(r.totals.fuel_kg, ref.fuel_kg),
                time_diff_pct=_pct(r.totals.time_min, ref.time_min),
                engine_ms=ms,
                segments=len(r.segments),
            )
        )
    return Validation(
        plan=plan.name,
        source=source,
        aircraft=pdb.aircraft.name,
        distance_nm=route.length_nm,
        phases=phases,
        total=total,
        engine_ms=engine_ms,
        reference_s=reference_s,
        reference_step_s=step_s,
        spacing=tuple(points),
        pdb_result=result,
        reference=ref,
        reference_kind=reference,
    )


def _compare_phases(result: FlightResult, ref: ReferenceResult) -> tuple[PhaseComparison, ...]:
    """Per phase name, in flight order; repeated phases (cruise, step_climb) summed."""
    sums: dict[str, list[float]] = {}
    for p in result.phases:
        sums.setdefault(p.phase, [0.0, 0.0, 0.0, 0.0])
        sums[p.phase][0] += p.fuel_kg
        sums[p.phase][2] += p.time_min
    for q in ref.phases:
        sums.setdefault(q.phase, [0.0, 0.0, 0.0, 0.0])
        sums[q.phase][1] += q.fuel_kg
        sums[q.phase][3] += q.time_min
    order = [name for name in PHASE_NAMES if name in sums]
    return tuple(PhaseComparison(name, *sums[name]) for name in order)
