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

import dataclasses
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any, NamedTuple

from vnav_cli.costing import (
    cached_route,
    cost_checked,
    cost_items,
    load_flight,
    named,
    routed,
)
from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import FlightPlanError, VnavError
from vnav_cli.plan import PLAN_YAML, FlightPlan, plan_from_mapping
from vnav_cli.plan import read_plan_text as _read_plan_text
from vnav_cli.planning.candidates import SearchGrid
from vnav_cli.planning.limits import cost_index_problem
from vnav_cli.planning.results import Optimization, unflyable_advice
from vnav_cli.route import Route

__all__ = ["Flight", "Optimization", "SearchGrid", "cost", "cost_many", "flight", "optimize"]


class Flight(NamedTuple):
    """A checked plan, the PDB it flies and its route: what costing it needs (as `flight`
    makes it; one changed by hand is not checked again)."""

    plan: FlightPlan
    pdb: Any
    route: Route


def flight(plan: Any, source: str | None = None) -> Flight:
    """The checked plan, PDB and route of a plan file's path or a mapping of plan keys.

    A file is named by its path. A mapping stands for a plan file named `source` (default
    "plan"): messages name it, and a relative path in it (an aircraft's PDB folder, a weather
    file) is read from that name's folder, as a plan file's are from its own (the current
    folder for a bare name). Raises the VnavError of the first thing wrong, as `vnav cost`
    reports it."""
    if isinstance(plan, Flight):
        return plan
    if isinstance(plan, Mapping):
        if source is not None and not isinstance(source, str | os.PathLike):
            raise TypeError(
                f"source is the name of a plan file (text or a path), not {type(source).__name__}"
            )
        label = "plan" if source is None else os.fspath(source)
        if not label.strip():  # (it names the plan, and its name when the mapping gives none)
            raise TypeError("source is the name of a plan file: give a name, not empty text")
        checked, pdb = plan_from_mapping(_plain_mapping(plan, label), label)
        return Flight(checked, pdb, routed(checked, label, route_of=cached_route))
    if isinstance(plan, str | os.PathLike):
        if source is not None:
            raise TypeError("source names a mapping; a plan file is named by its path")
        path = Path(plan)
        return Flight(*load_flight(_read_plan_text(path, os.fspath(plan)), os.fspath(plan)))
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
    if isinstance(plans, str | bytes | os.PathLike | Mapping | Flight):
        raise TypeError(f"cost_many takes a list of plans, not one plan ({type(plans).__name__})")
    if not isinstance(plans, Iterable):
        raise TypeError(f"cost_many takes a list of plans, not {type(plans).__name__}")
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
    cost_index_kg_h: Any = None,
    grid: SearchGrid | None = None,
) -> Optimization:
    """The cruise altitude, Mach and step climbs that minimise fuel + CI x time, as `vnav
    optimize` finds them: at the plan's own cost index, or at each one given (kg/h; an Airbus
    CI in kg/min is 60 times smaller), over `grid` (default: FL290-FL410, M0.72-0.82 by 0.01,
    steps of 2,000 ft at least 200 nm apart). `result.optima[k].best_result` is the best
    profile costed; `.given` the plan as given. Raises VnavError when at some cost index no
    candidate can be flown, as `vnav optimize` says it."""
    from vnav_cli.planning.optimize import optimize as search

    f = flight(plan)
    grid = _checked_grid(SearchGrid() if grid is None else grid)
    if cost_index_kg_h is None:
        given: list[Any] = [f.plan.cost_index_kg_h]
    elif isinstance(cost_index_kg_h, list | tuple) or _is_array(cost_index_kg_h):
        given = list(cost_index_kg_h)
    else:
        given = [cost_index_kg_h]
    indexes: list[float] = []
    for value in given:
        ci = _number(value, "cost index")
        if (problem := cost_index_problem(ci, indexes)) is not None:
            raise VnavError(f"cost index {problem}")
        indexes.append(ci)
    if not indexes:
        raise VnavError("cost index: give at least one")
    try:
        run = search(f.plan, f.pdb, f.route, grid, indexes)
    except VnavError as exc:
        raise named(exc, f.plan.source) from None
    if (unflyable := run.unflyable()) is not None:
        advice = unflyable_advice(run, "widen the grid's altitudes or Mach numbers")
        raise VnavError(f"{f.plan.source}: {unflyable}; {advice}")
    return run


def _checked_grid(grid: Any) -> SearchGrid:
    """The grid with numpy numbers as Python numbers, or the VnavError of what is wrong."""
    if not isinstance(grid, SearchGrid):
        raise TypeError(f"grid is a SearchGrid, not {type(grid).__name__}")
    machs = grid.machs
    if isinstance(machs, list) or _is_array(machs):
        machs = tuple(machs)
    if isinstance(machs, tuple):
        machs = tuple(_number(m, "the search grid: machs") for m in machs)
    step_ft = grid.step_ft if grid.step_ft is None else _number(grid.step_ft, "the search grid")
    checked = dataclasses.replace(
        grid,
        low_ft=_number(grid.low_ft, "the search grid: low_ft"),
        high_ft=_number(grid.high_ft, "the search grid: high_ft"),
        machs=machs,
        step_ft=step_ft,
        min_step_nm=_number(grid.min_step_nm, "the search grid: min_step_nm"),
        step_every_nm=_number(grid.step_every_nm, "the search grid: step_every_nm"),
    )
    if (problem := checked.problem()) is not None:
        raise VnavError(f"the search grid: {problem}")
    return checked


def _number(value: Any, what: str) -> float:
    """A Python or numpy number (not a yes/no value) as a float, -0 as 0."""
    value = _plain(value)
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise VnavError(f"{what}: expected a number, got {type(value).__name__} {value!r:.40}")
    return float(value) + 0.0


def _is_array(value: Any) -> bool:
    return type(value).__module__ == "numpy" and getattr(value, "ndim", 0) >= 1


def _plain_mapping(plan: Mapping[Any, Any], source: str) -> dict[str, Any]:
    """A mapping as a plan file's YAML would give it (_plain), within a plan file's bounds:
    at most PLAN_YAML's values, items a list and depth (a mapping holding itself too)."""
    count = [0]

    def refuse(message: str) -> FlightPlanError:
        return FlightPlanError(f"{source}:1: {message}")

    def walk(value: Any, depth: int, key: str | None) -> Any:
        count[0] += 1
        if count[0] > PLAN_YAML.max_nodes:
            raise refuse(f"more than {PLAN_YAML.max_nodes:,} values, the most vnav reads in a plan")
        if depth > PLAN_YAML.max_depth:
            raise refuse(f"{key}: nested too deeply")
        if isinstance(value, Mapping):
            out = {}
            for k, v in value.items():
                if not isinstance(k, str):
                    raise refuse(f"{k!r:.40}: a key must be a name such as {PLAN_YAML.key_example}")
                name = str.__str__(k)  # (a str subclass, e.g. an Enum's value, as its text)
                out[name] = walk(v, depth + 1, name if key is None else f"{key}.{name}")
            return out
        if isinstance(value, list | tuple):
            if depth > 1 and len(value) > PLAN_YAML.max_items:
                raise refuse(
                    f"{key}: a list of more than {PLAN_YAML.max_items:,} items, the most vnav "
                    "reads in a flight plan"
                )
            return [walk(v, depth + 1, key) for v in value]
        return _plain(value)

    return walk(plan, 1, None)


def _plain(value: Any) -> Any:
    """A value as YAML would give it: a numpy number as a Python number (a study's arrays hand
    out numpy.int64 and numpy.float32; a float32 or a long double is read as the decimal it
    prints as: numpy.float32(0.78) is 0.78, not 0.77999997138977), text of a str subclass as
    text, a path as text (one without a folder as ./NAME: a Path is never an aircraft's name)."""
    if isinstance(value, str):
        return str.__str__(value)
    if isinstance(value, os.PathLike):
        text = os.fspath(value)
        if isinstance(text, str) and not os.path.dirname(text) and not text.startswith("~"):
            return os.path.join(os.curdir, text)
        return text
    if type(value).__module__ == "numpy" and getattr(value, "ndim", None) == 0:
        kind, size = value.dtype.kind, value.dtype.itemsize
        if kind == "f":
            return value.item() if size == 8 else float(str(value))
        if kind in "biu":
            return value.item()
    return value
