"""From plan text to a costed flight: parse, load the PDB, build the route, run the engine."""

from __future__ import annotations

from vnav_cli.engine.api import cost_flight
from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import VnavError
from vnav_cli.plan import check_against_route, parse_plan
from vnav_cli.route import build_route


def cost_plan_text(text: str, source: str) -> FlightResult:
    """Cost one flight plan given as YAML text (`source` names it in error messages)."""
    plan, pdb = parse_plan(text, source)
    try:
        route = build_route(plan.places())
        check_against_route(plan, route.length_nm)
        return cost_flight(pdb, plan, route)
    except VnavError as exc:
        # A lookup outside the PDB's grid or an atmosphere limit is raised deep in the engine,
        # which does not know the file: name it here, once.
        message = str(exc)
        if message.startswith(f"{source}:"):
            raise
        raise type(exc)(f"{source}: {message}") from None
