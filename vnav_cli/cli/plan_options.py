"""The options that give plan values on the command line, shared by the commands that cost plans.

`vnav cost LFPG LIRF --aircraft A320 --weight-kg 70000 --set cruise_mach=0.79` is a flight
without a plan file; on plan files the same options override the files' values.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import click

from vnav_cli.cli.completion import complete_pdb, complete_plan
from vnav_cli.cli.plan_input import stdin_once

#: The file names a plan argument has (anything else, two of them, may be two airports).
PLAN_SUFFIXES = (".yaml", ".yml")


class KeyValue(click.ParamType):
    """A --set KEY=VALUE. From its environment variable (VNAV_COST_SET, ...) one a line: a
    value may hold spaces (`name=Montreal - Vancouver`, `via=[CYWG, KORD]`), which click's
    default, a split at every space, would have cut into pieces."""

    name = "KEY=VALUE"
    envvar_list_splitter = "\n"

    def split_envvar_value(self, rv: str) -> list[str]:
        return [line for line in rv.splitlines() if line.strip()]

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        return value


def plan_value_options(command: Callable[..., Any]) -> Callable[..., Any]:
    """--aircraft, --weight-kg and --set KEY=VALUE (repeatable)."""
    for decorator in reversed(
        (
            click.option(
                "--aircraft",
                metavar="PDB",
                shell_complete=complete_pdb,
                help="The aircraft (a PDB name or folder); with two airports as arguments, "
                "costs a flight without a plan file.",
            ),
            click.option(
                "--weight-kg", metavar="KG", help="The weight at 2,000 ft (kg), as weight_kg."
            ),
            click.option(
                "--set",
                "sets",
                multiple=True,
                type=KeyValue(),
                metavar="KEY=VALUE",
                help="A plan key's value (any key of docs/flight-plan.md, e.g. cruise_mach=0.79 "
                "or 'via=[CYWG]'), over the plan file's; repeatable (from the environment "
                "variable, one KEY=VALUE a line).",
            ),
        )
    ):
        command = decorator(command)
    return command


@dataclass(frozen=True)
class PlanSpec:
    """One plan to cost: a file (or `-`), or None for a flight given wholly by options."""

    spec: str | None
    overrides: tuple[Any, ...]


def plan_specs(
    args: tuple[str, ...], aircraft: str | None, weight_kg: str | None, sets: tuple[str, ...]
) -> list[PlanSpec]:
    """The plans the arguments and options name: the files given, each with the overrides;
    or, when there are two arguments that are not plan files, one flight between them."""
    from vnav_cli.cli.search_options import came_from, option_named
    from vnav_cli.overrides import Override, parse_set

    # (an option's value that came from its VNAV_ variable is named with it: the user never
    # typed --weight-kg)
    ctx = click.get_current_context(silent=True)
    overrides = [parse_set(pair) for pair in sets]
    from_variable = came_from(ctx, "sets")  # ` (from VNAV_COST_SET)`, or ""
    overrides = [replace(o, label=o.label + from_variable) for o in overrides]
    if aircraft is not None:
        label = option_named(ctx, "aircraft", _shown(aircraft))
        overrides.insert(0, Override("aircraft", aircraft, label))
    if weight_kg is not None:
        label = option_named(ctx, "weight_kg", _shown(weight_kg))
        overrides.insert(0, Override("weight_kg", weight_kg, label))
    if _airports(args):
        origin, destination = args
        # (without --set name=..., the plan is named after its ends: plan.py)
        ends = [
            Override("origin", origin, f"ORIGIN {origin}"),
            Override("destination", destination, f"DESTINATION {destination}"),
        ]
        overrides = [*ends, *overrides]
    _refuse_twice(overrides)
    if _airports(args):
        return [PlanSpec(None, tuple(overrides))]
    return [PlanSpec(spec, tuple(overrides)) for spec in args]


def _shown(value: str) -> str:
    """An option's value as a message names it: quoted when blank (`--weight-kg ''`)."""
    return value if value.strip() else repr(value)


def _refuse_twice(overrides: list[Any]) -> None:
    """FlightPlanError for a plan key given twice on the command line (`--set cruise_mach=0.7
    --set cruise_mach=0.8`, `--weight-kg` and `--set weight_kg=`): the last would win, silently."""
    from vnav_cli.errors import FlightPlanError, one_line

    first: dict[str, str] = {}
    for override in overrides:
        if override.key in first:
            raise FlightPlanError(
                one_line(
                    f"{override.label}: {override.key}: given twice (first by "
                    f"{first[override.key]}); give each plan key once"
                )
            )
        first[override.key] = override.label


def _airports(args: tuple[str, ...]) -> bool:
    """Whether two arguments are an origin and a destination: neither is `-`, a plan file's
    name (.yaml, .yml) or a path that exists. Two airport codes of which one or both are also
    files here (a folder of plans named LFPG, LIRF) are refused as ambiguous: found by a
    hostile-input review, `vnav cost LFPG LIRF --aircraft A320` with a plan file named LIRF
    said LFPG was no such file and costed that plan as an A320."""
    if len(args) != 2:
        return False
    if any(arg == "-" or Path(arg).suffix.lower() in PLAN_SUFFIXES for arg in args):
        return False
    files = [arg for arg in args if _exists(arg)]
    if not files:
        return True
    if all(_airport_code(arg) for arg in args):
        from vnav_cli.errors import FlightPlanError

        shown = " ".join(f"./{arg}" for arg in files)
        raise FlightPlanError(
            f"{files[0]}: both a file here and an airport code: write {shown} to cost the plan "
            f"file{'s' if len(files) > 1 else ''}, or run vnav from a folder without files "
            "named as the airports for the flight between them"
        )
    return False


def _exists(arg: str) -> bool:
    """Whether a path exists; a name the system cannot look up (5,000 characters long) does
    not (a review found it a traceback)."""
    try:
        return Path(arg).exists()
    except (OSError, ValueError):
        return False


def _airport_code(arg: str) -> bool:
    """Whether an argument is an airport's ICAO or IATA code (as the plan's places read it)."""
    from vnav_cli.errors import VnavError
    from vnav_cli.route import find_airport

    try:
        find_airport(arg)
    except VnavError:
        return False
    return True


def plan_source(spec: PlanSpec) -> tuple[str, str]:
    """The text of a plan and the name its messages give it."""
    from vnav_cli.cli.plan_input import plan_text
    from vnav_cli.overrides import COMMAND_LINE

    if spec.spec is None:
        return "", COMMAND_LINE
    return plan_text(spec.spec)


#: The plans of `cost`, `optimize` and `plot`: plan files, or an origin and a destination with
#: --aircraft and --weight-kg (plan_value_options).
plans_argument = click.argument(
    "plans",
    nargs=-1,
    required=True,
    metavar="PLAN... | ORIGIN DESTINATION",
    shell_complete=complete_plan,
    callback=stdin_once,
)
