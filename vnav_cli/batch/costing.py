"""Cost one chunk of routes: each row validated into (plan, PDB, route), costed, made output rows.

`cost_chunk` is what a worker (a local process or a Dask worker) runs; it never raises for one
route's problem: the route gets an error row and the chunk goes on.
"""

from __future__ import annotations

import contextlib
import functools
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from vnav_cli.batch.output import CsvNumberCell
from vnav_cli.batch.routes import CSV_ONLY, RouteRow, Template
from vnav_cli.batch.row_plan import NUMBER_KEYS, RowPlans, mapping
from vnav_cli.errors import FlightPlanError, VnavError
from vnav_cli.plan import plan_from_mapping
from vnav_cli.report.writers import (
    FUEL_PLAN_FIELDS,
    ROW_FIELDS,
    TOTAL_FIELDS,
    fuel_plan_row,
    row_dict,
    totals_dict,
)

#: The plan values every output row shows as flown, whether the route gave them or they came
#: from the template or the aircraft's defaults: (column, FlightPlan field).
USED = (
    ("aircraft", "aircraft"), ("weight_kg", "weight_kg"),
    ("cruise_altitude_ft", "cruise_altitude_ft"), ("cruise_mach", "cruise_mach"),
    ("climb_ias_kt", "climb_ias_kt"), ("climb_mach", "climb_mach"),
    ("descent_mach", "descent_mach"), ("descent_ias_kt", "descent_ias_kt"),
    ("low_ias_kt", "low_ias_kt"), ("isa_dev_c", "isa_dev_c"), ("cost_index", "cost_index_kg_h"),
)  # fmt: skip
USED_COLUMNS = tuple(column for column, _ in USED)
_LINE = re.compile(r"\d+: ")
_TOP_KEY = re.compile(r"[^.\[:]*")


@dataclass(frozen=True)
class BatchJob:
    """What every chunk of one batch shares: the route file's name and kind, template, options."""

    source: str
    kind: str  # "csv" or "yaml"
    columns: tuple[str, ...]
    template: Template = field(default_factory=Template)
    phases: bool = False
    #: `--optimize`: (the SearchGrid, the cost index in kg/h or None for each route's own);
    #: each route's row is then its optimum (vnav_cli/planning/optimize.py).
    optimize: tuple[Any, float | None] | None = None
    #: A `zfw_kg` column or template value: the rows of totals get the fuel plan's columns.
    fuel_planning: bool = False


@functools.lru_cache(maxsize=32)
def _pdb(name_or_path: str) -> Any:
    """The PDB of an aircraft name or path, found and read once per process."""
    # The flight plan's own loader, so that a name or path means what it means in a plan file;
    # finding a PDB lists the search path's folders, which a batch should do once per aircraft.
    from vnav_cli.plan import _load_by_default

    return _load_by_default(name_or_path)


def _route(places: tuple[Any, ...]) -> Any:
    from vnav_cli.costing import cached_route

    return cached_route(places)


def warm(job: BatchJob) -> None:
    """Load once, in a fresh worker, what its first chunk would: the engine, the geodesic
    solver, the airport index (when the routes or the template name airports) and the template
    PDB. A pool's workers do it while the main process reads their first chunks; left to the
    first chunk, it made it 0.15-0.2 s slower than the next (pyproj 0.09 s, the index 0.05 s)."""
    import vnav_cli.engine.api  # noqa: F401
    from vnav_cli import geodesic, route

    geodesic._geod()
    keys = {*job.columns, *job.template.values}
    if keys & {"origin", "destination", "alternate"}:
        route._airport_index()
    aircraft = job.template.values.get("aircraft")
    if isinstance(aircraft, str):
        with contextlib.suppress(VnavError):  # reported in every row that flies it
            _pdb(aircraft)


def _default_name(row: RouteRow, merged: Mapping[str, Any]) -> str:
    """A route without a name is named after its ends: an airport by its ICAO code, as `vnav
    cost yul yvr` names the flight (CYUL-CYVR; its cells named it yul-yvr), another place as
    written."""
    ends = [_end_label(row.shown.get(key) or merged.get(key)) for key in ("origin", "destination")]
    return "-".join(ends) if all(ends) else f"row {row.row}"


def _end_label(value: Any) -> str:
    label = _plain_label(value)
    if not label or not isinstance(getattr(value, "value", value), str):
        return label
    from vnav_cli.route import find_airport

    try:
        return find_airport(label).label()
    except VnavError:  # (the row's error says so)
        return label


def _plain_label(value: Any) -> str:
    if hasattr(value, "value"):  # a plan node
        value = value.value
    if isinstance(value, str):
        return value.strip()
    if isinstance(value, dict) and "lat" in value and "lon" in value:
        return "{},{}".format(*(getattr(value[k], "value", value[k]) for k in ("lat", "lon")))
    return ""


def _name(row: RouteRow, job: BatchJob) -> str:
    given = row.given.get("name", job.template.values.get("name"))
    label = _plain_label(given) if given is not None else ""
    return label or _default_name(row, job.template.values)


def _validate(
    row: RouteRow, job: BatchJob, name: str, rows: RowPlans | None = None
) -> tuple[Any, Any, Any]:
    """(plan, PDB, route) of one route, checked as a flight-plan file is (`rows`: a CSV row's
    quick way to the same plan, which leaves what it doubts to the full checks)."""
    if row.problem is not None:
        raise FlightPlanError(row.problem)
    found = None
    if rows is not None:
        with contextlib.suppress(Exception):  # the full checks below say what is wrong
            found = rows.plan(row, name)
    if found is None:
        given = mapping(row, job.template, job.kind, name)
        found = plan_from_mapping(given, job.source, row.line, _pdb)
    plan, pdb = found
    from vnav_cli.costing import routed

    return plan, pdb, routed(plan, job.source, route_of=_route)


def _located(message: str, row: RouteRow, job: BatchJob) -> str:
    """The message as `FILE:LINE: ...`, naming the template's line for a value taken from it."""
    head = f"{job.source}:"
    prefix = f"{head}{row.line}: "
    if message.startswith(f"{head} "):  # the engine names the file, not the line
        message = prefix + message[len(head) + 1 :]
    elif not (message.startswith(head) and _LINE.match(message, len(head))):
        message = prefix + message
    if message.startswith(prefix):
        said = message[len(prefix) :]
        key = _TOP_KEY.match(said)
        top = key.group(0) if key else ""
        template = job.template
        # (a value of the template's, as the route flew it: not one the route gave itself, in a
        # column of its own name or one that stands for it (wind_component_kt for wind), nor a
        # fixed key's, --weather's in place of the template's own, nor one --weather took out
        # of the template, as it does its wind: the template still records their lines)
        given = top in row.given or any(
            column in row.given for column, (plan_key, _) in CSV_ONLY.items() if plan_key == top
        )
        if (
            top in template.lines
            and top in template.values
            and not given
            and top not in template.fixed
        ):
            message += f" (the template's value, {template.source}:{template.lines[top]})"
        elif (
            "weather" in template.fixed
            and "weather" not in row.given
            and said.startswith(_FIELD_CLASHES)
        ):
            message += " (--weather: every route flies its field)"
    return message


#: The messages of a route meeting --weather's field (plan._weather's words): its own wind or
#: ISA deviation beside the field, or no departure time to fly the field from. Only these say
#: where the field came from; a message about a value itself (isa_dev_c[0].altitude_ft: unknown
#: key ...) or the field's contents (weather: FILE: ... the field's area) does not.
_FIELD_CLASHES = (
    "wind: the plan gives a weather field,",
    "isa_dev_c: the plan gives a weather field,",
    "weather: needs departure_time too:",
)


def _one_line(message: str) -> str:
    if message.isprintable():
        return message
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in message)


def _cost_plans(items: Sequence[tuple[Any, Any, Any]]) -> list[Any]:
    """Cost (plan, PDB, route) items (vnav_cli.costing.cost_items, the Python API's too)."""
    from vnav_cli.costing import cost_items

    return cost_items(items, _route)


def input_cells(row: RouteRow, job: BatchJob) -> dict[str, Any]:
    """The cells of a route's output rows that repeat its inputs (row, name, route, columns)."""
    return _inputs(row, job, _name(row, job))


def _inputs(row: RouteRow, job: BatchJob, name: str) -> dict[str, Any]:
    shown = row.shown
    keys, used = _input_keys(job.columns)
    # (a CSV file's number cells are marked as such: a JSON record gives them as numbers; a
    # YAML route file's values keep the types YAML gave them)
    numbers = NUMBER_KEYS if job.kind == "csv" else ()
    out: dict[str, Any] = {"row": row.row, "name": name}
    for key in keys:
        value = shown.get(key)
        if value == "":
            value = None
        elif key in numbers and type(value) is str:
            value = CsvNumberCell(value)
        out[key] = value
    out.update(used)  # filled with the values flown once the plan is known
    return out


@functools.lru_cache(maxsize=8)
def _input_keys(columns: tuple[str, ...]) -> tuple[tuple[str, ...], dict[str, None]]:
    """The input cells' keys of a route file's columns, and the USED columns it has none for."""
    keys = tuple(dict.fromkeys(("origin", "destination", *columns)))
    return keys, dict.fromkeys(k for k in USED_COLUMNS if k not in keys)


def _used(inputs: dict[str, Any], plan: Any, outcome: Any = None) -> dict[str, Any]:
    """The input cells, each empty USED cell filled with the plan value the flight flew (the
    template's or the aircraft's default); a value the route gave stays as it gave it. A fuel
    plan's weight_kg is the weight at 2,000 ft it found (for the plan as given: an optimisation
    is of the trip at that weight); a flight through a weather field has no isa_dev_c of its
    own (the field's temperatures are flown)."""
    out = dict(inputs)
    for column, attribute in USED:
        if out.get(column) is not None:
            continue
        value = getattr(plan, attribute)
        if column == "weight_kg" and getattr(plan, "zfw_kg", None) is not None:
            fp = getattr(outcome, "fuel_plan", None)
            value = None if fp is None else round(fp.tow_kg - fp.takeoff_kg, 1)
            if fp is None and hasattr(outcome, "optima"):  # an optimisation: of its trip plan,
                value = round(outcome.plan.weight_kg, 1)  # at the weight its fuel plan found
        elif column == "isa_dev_c" and getattr(plan, "weather", None) is not None:
            value = None
        elif column == "isa_dev_c" and plan.isa_profile:
            value = [list(point) for point in plan.isa_profile]
        elif isinstance(value, float) and value.is_integer():
            value = int(value)
        out[column] = value
    return out


def _error_row(inputs: dict[str, Any], job: BatchJob, message: str) -> dict[str, Any]:
    if job.optimize is not None:
        from vnav_cli.report.optimize import BATCH_FIELDS

        fields: Sequence[tuple[str, Any]] = BATCH_FIELDS
    else:
        fields = ROW_FIELDS if job.phases else TOTAL_FIELDS
        if job.fuel_planning and not job.phases:
            fields = TOTAL_FIELDS + FUEL_PLAN_FIELDS
    return {
        **inputs,
        **dict.fromkeys(k for k, _ in fields),
        "status": "error",
        "error": _one_line(message),
        "warnings": None,
    }


def _result_rows(inputs: dict[str, Any], job: BatchJob, result: Any) -> list[dict[str, Any]]:
    if job.optimize is not None:
        from vnav_cli.report.optimize import batch_dict

        (op,) = result.optima
        warnings = op.best_result.warnings if op.best_result is not None else ()
        tail = {"status": "ok", "error": None, "warnings": "; ".join(warnings) or None}
        return [{**inputs, **batch_dict(result), **tail}]
    tail = {"status": "ok", "error": None, "warnings": "; ".join(result.warnings) or None}
    if job.phases:
        return [{**inputs, **row_dict(phase), **tail} for phase in result.phases]
    totals = totals_dict(result)
    del totals["cost_index_kg_h"]
    if job.fuel_planning:
        totals.update(fuel_plan_row(result))
    # (inputs is this route's own copy, _used's: filled in place, not copied again)
    inputs.update(totals)
    inputs.update(tail)
    return [inputs]


def cost_chunk(rows: Sequence[RouteRow], job: BatchJob) -> list[dict[str, Any]]:
    """The output rows of a chunk of routes, in order: one per route (or per phase), errors too."""
    from vnav_cli import geodesic

    geodesic.memo_off()  # (a batch's routes are its own: pyproj answers them)
    names = [_name(row, job) for row in rows]
    fast = RowPlans(job.template, job.source, _pdb) if job.kind == "csv" else None
    outcomes: list[Any] = [None] * len(rows)
    items: list[tuple[Any, Any, Any]] = []
    where: list[int] = []
    for index, row in enumerate(rows):
        try:
            items.append(_validate(row, job, names[index], fast))
            where.append(index)
        except VnavError as exc:
            outcomes[index] = exc
        except Exception as exc:  # a bug must not sink the batch: it shows in its row
            outcomes[index] = _internal(exc)
    if job.optimize is not None:
        try:
            costed = _optimized(items, *job.optimize)
        except Exception:  # one route broke the searches: optimise them one by one to find it
            costed = [_guarded_optimum(item, *job.optimize) for item in items]
    else:
        try:
            costed = _cost_plans(items)
        except Exception:  # one flight broke the group: cost them one by one to find it
            costed = [_guarded(item) for item in items]
    plans: list[Any] = [None] * len(rows)
    for index, outcome, item in zip(where, costed, items, strict=True):
        outcomes[index] = outcome
        plans[index] = item[0]
    out: list[dict[str, Any]] = []
    for row, name, outcome, plan in zip(rows, names, outcomes, plans, strict=True):
        inputs = _inputs(row, job, name)
        if not isinstance(outcome, BaseException):
            try:
                out.extend(_result_rows(_used(inputs, plan, outcome), job, outcome))
                continue
            except VnavError as exc:  # a figure that is not finite
                outcome = exc
        out.append(_error_row(inputs, job, _located(str(outcome), row, job)))
    return out


def _optimized(
    items: Sequence[tuple[Any, Any, Any]], grid: Any, cost_index_kg_h: float | None
) -> list[Any]:
    """The optimisations of (plan, PDB, route) items at their cost index (or the one given),
    all searched in lockstep, so that a chunk's candidates are costed in few batches."""
    from vnav_cli.planning.optimize import optimize_many
    from vnav_cli.planning.results import beyond_message, field_problem, unflyable_message

    # A route whose aircraft cannot fly the grid at all is an error before any flight is
    # costed, and one none of whose candidates could be flown after: both named as
    # `vnav optimize` names them, with the --altitudes and --mach options that were searched.
    out: list[Any] = []
    searches, where = [], []
    for plan, pdb, route in items:
        beyond = beyond_message(grid, pdb, float(route.track_deg([0.0])[0]))
        problem = VnavError(beyond) if beyond is not None else field_problem(plan, route)
        out.append(problem)
        if problem is None:
            ci = plan.cost_index_kg_h if cost_index_kg_h is None else cost_index_kg_h
            searches.append((plan, pdb, route, [ci]))
            where.append(len(out) - 1)
    for index, run in zip(where, optimize_many(searches, grid), strict=True):
        unflyable = unflyable_message(run, items[index][1])
        out[index] = run if unflyable is None else VnavError(unflyable)
    return out


def _guarded_optimum(item: tuple[Any, Any, Any], grid: Any, cost_index_kg_h: float | None) -> Any:
    try:
        return _optimized([item], grid, cost_index_kg_h)[0]
    except VnavError as exc:
        return exc
    except Exception as exc:
        return _internal(exc)


def _guarded(item: tuple[Any, Any, Any]) -> Any:
    try:
        return _cost_plans([item])[0]
    except Exception as exc:
        return _internal(exc)


def _internal(exc: Exception) -> VnavError:
    return VnavError(f"internal error ({type(exc).__name__}: {exc}); please report it")
