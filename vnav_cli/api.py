"""vnav from Python: flight plans in, costed flights out, without the command line.

The functions an optimizer, a notebook or a study of many flights calls; `docs/python-api.md`
describes them with examples. A plan is a flight-plan file's path, a mapping of the plan keys
of `docs/flight-plan.md` (checked exactly as a file is: the same rules and messages), or a
`Flight` made by `flight`. Bad input raises a `vnav_cli.errors.VnavError` naming the plan and
the key; a value of the wrong Python type (a plan that is neither of these) raises TypeError.

    from vnav_cli import api

    result = api.cost("flightplans/e190-cyul-cyvr-4.yaml")
    result.totals.fuel_kg, result.totals.time_min

    base = {"aircraft": "E190", "origin": "CYUL", "destination": "CYVR", "weight_kg": 47000,
            "cruise_altitude_ft": 35000, "cruise_mach": 0.78}
    for r in api.cost_many([{**base, "cruise_mach": m} for m in (0.74, 0.76, 0.78)]):
        print(r.totals.cost_kg)

`cost_many` costs the flights of each aircraft together, on arrays, as `vnav batch` does: each
flight's figures are exactly those `cost` gives it alone.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

from vnav_cli.costing import cost_checked, cost_items, load_flight, named, routed
from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import VnavError
from vnav_cli.plan import MAX_COST_INDEX_KG_H, FlightPlan, plan_from_mapping
from vnav_cli.plan import read_plan_text as _read_plan_text
from vnav_cli.planning.optimize import Optimization, SearchGrid
from vnav_cli.route import Route

__all__ = ["Flight", "Optimization", "SearchGrid", "cost", "cost_many", "flight", "optimize"]


class Flight(NamedTuple):
    """A checked plan, the PDB it flies and its route: what costing it needs."""

    plan: FlightPlan
    pdb: Any
    route: Route


def flight(plan: Any, source: str | None = None) -> Flight:
    """The checked plan, PDB and route of a plan file's path or a mapping of plan keys.

    `source` names a mapping in messages (default "plan"); a file is named by its path.
    Raises the VnavError of the first thing wrong, as `vnav cost` reports it."""
    if isinstance(plan, Flight):
        return plan
    if isinstance(plan, Mapping):
        label = "plan" if source is None else source
        checked, pdb = plan_from_mapping(_plain(plan), label)
        return Flight(checked, pdb, routed(checked, label))
    if isinstance(plan, str | os.PathLike):
        path = Path(plan)
        return Flight(*load_flight(_read_plan_text(path), str(path) if source is None else source))
    raise TypeError(
        f"a plan is a file's path, a mapping of plan keys or a Flight, not {type(plan).__name__}"
    )


def cost(plan: Any) -> FlightResult:
    """One flight costed (a plan with zfw_kg through its fuel plan: `result.fuel_plan`).
    Raises the VnavError that stops it."""
    f = flight(plan)
    return cost_checked(f.plan, f.pdb, f.route, f.plan.source)


def cost_many(plans: Iterable[Any]) -> list[FlightResult | VnavError]:
    """Many flights costed, in order: each one's FlightResult, or in its place the VnavError
    that stops it (a plan that cannot be read or checked too). Mappings are named `plans[i]`
    in messages. The flights of each aircraft are costed together, as `vnav batch` costs them."""
    out: list[FlightResult | VnavError | None] = []
    items: list[tuple[FlightPlan, Any, Route]] = []
    where: list[int] = []
    for i, plan in enumerate(plans):
        try:
            f = flight(plan, f"plans[{i}]" if isinstance(plan, Mapping) else None)
            items.append((f.plan, f.pdb, f.route))
            where.append(i)
            out.append(None)
        except VnavError as exc:
            out.append(exc)
    for i, item, result in zip(where, items, cost_items(items), strict=True):
        out[i] = named(result, item[0].source) if isinstance(result, VnavError) else result
    return [r for r in out if r is not None]


def optimize(
    plan: Any,
    cost_index_kg_h: float | Sequence[float] | None = None,
    grid: SearchGrid | None = None,
) -> Optimization:
    """The cruise altitude, Mach and step climbs that minimise fuel + CI x time, as `vnav
    optimize` finds them: at the plan's own cost index, or at each one given (kg/h; an Airbus
    CI in kg/min is 60 times smaller), over `grid` (default: FL290-FL410, M0.72-0.82 by 0.01,
    steps of 2,000 ft at least 200 nm apart). `result.optima[k].best_result` is the best
    profile costed; `.given` the plan as given."""
    from vnav_cli.planning.optimize import optimize as search

    f = flight(plan)
    grid = SearchGrid() if grid is None else grid
    problem = grid.problem()
    if problem is not None:
        raise VnavError(f"the search grid: {problem}")
    if cost_index_kg_h is None:
        given: Sequence[Any] = [f.plan.cost_index_kg_h]
    elif isinstance(cost_index_kg_h, int | float):
        given = [cost_index_kg_h]
    else:
        given = list(cost_index_kg_h)
    indexes = [_plain(ci) + 0.0 for ci in given]  # (+ 0.0: -0 is cost index 0)
    for ci in indexes:
        if not 0.0 <= ci <= MAX_COST_INDEX_KG_H:
            raise VnavError(
                f"cost index {ci:g} kg/h: a cost index is a number from 0 to "
                f"{MAX_COST_INDEX_KG_H:g} kg/h (an Airbus CI in kg/min is x 60)"
            )
    if len(set(indexes)) != len(indexes) or not indexes:
        raise VnavError("cost indexes: give each one once, at least one")
    try:
        return search(f.plan, f.pdb, f.route, grid, indexes)
    except VnavError as exc:
        raise named(exc, f.plan.source) from None


def _plain(value: Any) -> Any:
    """A mapping's values as YAML would give them: numpy numbers as Python numbers (a study's
    arrays hand out numpy.int64 and numpy.float32), tuples as lists, paths as text. A float32
    is read as the decimal it prints as (numpy.float32(0.78) is 0.78, not 0.77999997138977)."""
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, os.PathLike):  # (weather: Path("era5.nc"), aircraft: a PDB folder)
        return os.fspath(value)
    if type(value).__module__ == "numpy" and getattr(value, "ndim", None) == 0:
        kind = value.dtype.kind
        if kind == "f" and value.dtype.itemsize < 8:
            return float(str(value))
        if kind in "biuf":
            return value.item()
    return value
