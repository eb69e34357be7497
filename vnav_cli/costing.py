"""From plan text to a costed flight: parse, load the PDB, build the route, run the engine."""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable, Sequence
from typing import Any

from vnav_cli.engine.api import cost_flight, cost_many
from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import VnavError, one_line
from vnav_cli.overrides import Override
from vnav_cli.plan import FlightPlan, Reserves, check_against_route, parse_plan
from vnav_cli.route import Route, build_route

#: Routes kept by cached_route: a batch or a study flies the same few thousand pairs again and
#: again (a route is read only, and shared by the flights that fly it).
ROUTE_CACHE_SIZE = 4096


@functools.lru_cache(maxsize=ROUTE_CACHE_SIZE)
def cached_route(places: tuple[Any, ...]) -> Route:
    """build_route, once per process for each route."""
    return build_route(places)


def load_flight(
    text: str, source: str, overrides: Sequence[Override] = ()
) -> tuple[FlightPlan, Any, Route]:
    """The plan in YAML text (`source` names it in error messages), with the values of
    `overrides` in place of the text's, the PDB it flies and its route (checked against it)."""
    plan, pdb = parse_plan(text, source, overrides=overrides)
    return plan, pdb, routed(plan, source, overrides)


def routed(
    plan: FlightPlan,
    source: str,
    overrides: Sequence[Override] = (),
    route_of: Callable[[tuple[Any, ...]], Route] = build_route,
) -> Route:
    """The route of a checked plan (built by `route_of`, e.g. a batch's cache), checked against
    it (its steps on the route, its length); an error names `source`."""
    try:
        route = route_of(plan.places())
        check_against_route(plan, route.length_nm)
    except VnavError as exc:
        raise named(exc, source, overrides) from None
    return route


def alternate_route(plan: FlightPlan) -> Route | None:
    """The route from the destination to the alternate of a plan (None without one)."""
    if plan.alternate is None:
        return None
    return build_route((plan.destination, plan.alternate))


def fuel_plan_flight(pdb: Any, plan: FlightPlan, route: Route) -> FlightResult:
    """The fuel plan of one plan with zfw_kg: its trip's result with `fuel_plan`."""
    from vnav_cli.fuel_plan import plan_many

    (result,) = plan_many(pdb, [plan], [route], [alternate_route(plan)])
    if isinstance(result, VnavError):
        raise result
    return result


def trip_plan(pdb: Any, plan: FlightPlan, route: Route) -> FlightPlan:
    """A plan that gives zfw_kg as the plan of its trip: weight_kg the weight at 2,000 ft its
    fuel plan finds, and no fuel-planning keys (a plan with weight_kg as it is). What costs
    the 2,000 ft profile alone (the optimizer) must not take the ZFW for that weight."""
    if plan.zfw_kg is None:
        return plan
    fp = fuel_plan_flight(pdb, plan, route).fuel_plan
    assert fp is not None
    return dataclasses.replace(
        plan,
        weight_kg=fp.tow_kg - fp.takeoff_kg,
        zfw_kg=None,
        alternate=None,
        reserves=Reserves(),
        taxi_kg=None,
    )


def cost_items(
    items: Sequence[tuple[FlightPlan, Any, Route]],
    route_of: Callable[[tuple[Any, ...]], Route] = build_route,
) -> list[FlightResult | VnavError]:
    """Cost (plan, PDB, route) items, in order: each gives a FlightResult or the VnavError it
    raised. The flights of each PDB are costed together (engine.api.cost_many), those with
    zfw_kg through their fuel plans (`route_of` builds their alternates' routes)."""
    out: list[Any] = [None] * len(items)
    groups: dict[int, list[int]] = {}
    for index, (_plan, pdb, _route) in enumerate(items):
        groups.setdefault(id(pdb), []).append(index)
    for indices in groups.values():
        pdb = items[indices[0]][1]
        plain = [i for i in indices if items[i][0].zfw_kg is None]
        plans = [items[i][0] for i in plain]
        routes = [items[i][2] for i in plain]
        for i, result in zip(plain, cost_many(pdb, plans, routes), strict=True):
            out[i] = result
        planned = [i for i in indices if items[i][0].zfw_kg is not None]
        if planned:
            from vnav_cli.fuel_plan import plan_many

            plans = [items[i][0] for i in planned]
            alternates = [
                None if p.alternate is None else route_of((p.destination, p.alternate))
                for p in plans
            ]
            fuel_plans = plan_many(pdb, plans, [items[i][2] for i in planned], alternates)
            for i, result in zip(planned, fuel_plans, strict=True):
                out[i] = result
    return out


def cost_plan_text(text: str, source: str, overrides: Sequence[Override] = ()) -> FlightResult:
    """Cost one flight plan given as YAML text (`source` names it in error messages), with
    the values of `overrides` in place of the text's."""
    return cost_checked(*load_flight(text, source, overrides), source, overrides)


def cost_checked(
    plan: FlightPlan, pdb: Any, route: Route, source: str, overrides: Sequence[Override] = ()
) -> FlightResult:
    """One checked plan costed (with zfw_kg through its fuel plan); its error named."""
    try:
        if plan.zfw_kg is not None:
            return fuel_plan_flight(pdb, plan, route)
        return cost_flight(pdb, plan, route)
    except VnavError as exc:
        raise named(exc, source, overrides) from None


def named(exc: VnavError, source: str, overrides: Sequence[Override] = ()) -> VnavError:
    """The error with its message starting with the plan's name (or an option's), once.

    A lookup outside the PDB's grid or an atmosphere limit is raised deep in the engine, which
    does not know the file: it is named here.
    """
    message = str(exc)
    prefixes = (f"{source}:", *(f"{one_line(o.label)}:" for o in overrides))
    if message.startswith(prefixes):
        return exc
    return type(exc)(f"{source}: {message}")
