"""Are the small-batch paths worth their lines? The scalar forms beside the array forms.

Issue "One costing engine" asks that the twin kernels below the engine (scalar and array table
lookups, scalar and array atmosphere forms) be one, unless a benchmark shows that a
small-batch path is worth its lines. Two are kept, and this prints why:

- `Table.lookup_each` of one point takes the scalar kernel (`_Kernel.all_at`, also
  `Table.lookup`): the engine costing a single flight (a batch of one) looks up one point at a
  time. And a flight alone in still air walks its bands and flies its cruise legs on Python
  floats (`vnav_cli.engine.run.ALONE_IN_FLOATS`), in the loops that take a batch's arrays.
  Shown: one point by each path, and `cost_flight` of a sample plan as it is and with every
  one-point lookup sent through the array path and the loops on arrays of one instead.
- The atmosphere's float forms (`vnav_cli/atmosphere.py`, e.g. `ias_to_tas_kt(float, ...)`):
  the reference simulation integrates one aircraft, a float at a time. Shown: one call of
  each form, and `simulate` of a sample plan with the float forms and with every float call
  sent through the array forms instead.

Either path gives the same figures (tests/unit/test_atmosphere.py checks the atmosphere's forms
against each other; the table's one-point kernel is the array path's arithmetic, operation for
operation); only the time differs.

    python benchmarks/bench_small_paths.py
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.engine import run as engine_run
from vnav_cli.engine.api import cost_flight
from vnav_cli.pdb.table import Table
from vnav_cli.plan import read_plan
from vnav_cli.reference.compare import model_of
from vnav_cli.reference.simulate import simulate
from vnav_cli.route import build_route

ROOT = Path(__file__).resolve().parents[1]
PLAN = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
#: the atmosphere's functions with a float form
ATMOSPHERE = (
    "temperature_isa_k", "temperature_k", "pressure_pa", "density_kg_m3", "speed_of_sound_m_s",
    "speed_of_sound_kt", "impact_pressure_pa", "ias_to_tas_kt", "tas_to_ias_kt",
    "mach_to_tas_kt", "tas_to_mach", "ias_to_mach", "mach_to_ias_kt", "pressure_altitude_ft",
    "crossover_altitude_ft",
)  # fmt: skip


def best_s(fn: Callable[[], Any], number: int, repeats: int = 5) -> float:
    """Best-of-`repeats` mean time of one call (s)."""
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        best = min(best, (time.perf_counter() - t0) / number)
    return best


def through_arrays(fn: Callable[..., Any]) -> Callable[..., Any]:
    """fn with every all-float call made on arrays of one point (its float result back)."""

    @functools.wraps(fn)
    def call(*args: Any) -> Any:
        if all(isinstance(a, float | int) for a in args):
            return float(fn(*(np.array([float(a)]) for a in args))[0])
        return fn(*args)

    return call


class ArraysOnly:
    """Within it, the atmosphere's float forms and the one-point table kernel are not used."""

    def __enter__(self) -> None:
        self.saved = {name: getattr(atm, name) for name in ATMOSPHERE}
        for name, fn in self.saved.items():
            setattr(atm, name, through_arrays(fn))
        self.lookup_each = Table.lookup_each
        self.floats = engine_run.ALONE_IN_FLOATS
        engine_run.ALONE_IN_FLOATS = False

        def lookup_each(table: Table, *coords: Any) -> Any:
            first = coords[0]
            if len(getattr(first, "x", first)) != 1:
                return self.lookup_each(table, *coords)
            # two copies of the point: the array path (for any number of points but one)
            two = [np.repeat(np.asarray(getattr(c, "x", c)), 2) for c in coords]
            values, outside = self.lookup_each(table, *two)
            return tuple(v[:1] for v in values), None if outside is None else outside[:1]

        Table.lookup_each = lookup_each  # type: ignore[method-assign,assignment]

    def __exit__(self, *exc: object) -> None:
        for name, fn in self.saved.items():
            setattr(atm, name, fn)
        Table.lookup_each = self.lookup_each  # type: ignore[method-assign]
        engine_run.ALONE_IN_FLOATS = self.floats


def main() -> None:
    plan, pdb = read_plan(PLAN)
    route = build_route(plan.places())
    model = model_of(pdb, None)
    table = pdb.climb_ias
    # (the atmosphere's point, 280 kt at 25,000 ft, is this point's IAS and altitude)
    point = [np.array([x]) for x in (280.0, 40000.0, 0.0, 25000.0)]
    scalar_point = [float(x[0]) for x in point]

    rows = [
        (
            "atmosphere: ias_to_tas_kt, one call (us)",
            best_s(lambda: atm.ias_to_tas_kt(280.0, 25000.0, 5.0), 20000) * 1e6,
            best_s(lambda: atm.ias_to_tas_kt(point[0], point[3], 5.0), 20000) * 1e6,
        ),
        (
            "table: one point, every output (us)",
            best_s(lambda: table.lookup_all(*scalar_point), 20000) * 1e6,
            best_s(lambda: table.lookup_all_array(*point), 20000) * 1e6,
        ),
    ]

    def engine() -> Any:
        return cost_flight(pdb, plan, route)

    def reference() -> Any:
        return simulate(model, plan, route.length_nm, route=route)

    engine_s, reference_s = best_s(engine, 50), best_s(reference, 1, 3)
    with ArraysOnly():
        engine_arrays_s, reference_arrays_s = best_s(engine, 50), best_s(reference, 1, 3)
    rows.append(("engine: one flight, cost_flight (ms)", engine_s * 1e3, engine_arrays_s * 1e3))
    rows.append(("reference: simulate of the same (s)", reference_s, reference_arrays_s))

    width = max(len(r[0]) for r in rows)
    print(f"plan: {PLAN.relative_to(ROOT)}; reference model: {type(model).__name__}")
    print(f"{'':<{width}}  {'float form':>11}  {'arrays only':>11}  {'ratio':>6}")
    for name, small, arrays in rows:
        print(f"{name:<{width}}  {small:>11.3f}  {arrays:>11.3f}  {arrays / small:>6.1f}")


if __name__ == "__main__":
    main()
