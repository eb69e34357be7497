"""`vnav optimize` output: the optimum per cost index, the plan as given, the ECON table, the
candidates left out and why; as a table, CSV (a row per plan and cost index, or with `econ` a
row per initial altitude and Mach) or JSON (a list of plans, everything)."""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Sequence
from typing import Any

from vnav_cli.errors import VnavError, one_line
from vnav_cli.planning.candidates import Outcome, Profile, given_profile
from vnav_cli.planning.results import Optimization, Optimum


def _fl(altitude_ft: float) -> str:
    return f"FL{altitude_ft / 100:.0f}"


def _steps_text(steps: Sequence[tuple[float, float]]) -> str:
    """`600:39000 1200:41000` (at_nm:altitude_ft), empty for none."""
    return " ".join(f"{at:g}:{alt:.0f}" for at, alt in steps)


def _left_text(op: Optimum) -> str:
    n = sum(op.left_out.values())
    if not n:
        return f"{op.n_candidates:,} candidates, none left out"
    parts = "; ".join(f"{count:,} {reason}" for reason, count in op.left_out.items())
    return f"{op.n_candidates:,} candidates, {n:,} left out: {parts}"


def costed_text(n_flights: int, n_batches: int) -> str:
    """`1,048 flights costed in 8 batches` (`1 flight`, `1 batch` in the singular)."""
    flights = "flight" if n_flights == 1 else "flights"
    batches = "batch" if n_batches == 1 else "batches"
    return f"{n_flights:,} {flights} costed in {n_batches} {batches}"


def _search_text(o: Optimization) -> str:
    g = o.grid
    rule = "semicircular levels" if g.flight_levels == "semicircular" else "every 1,000 ft"
    machs = g.machs
    mach = f"M{machs[0]:g}" if len(machs) == 1 else f"M{machs[0]:g}-M{machs[-1]:g} ({len(machs)})"
    steps = (
        "no step climbs"
        if not g.step_ft
        else f"steps of {g.step_ft:,.0f} ft at least {g.min_step_nm:g} nm apart, at points "
        f"every {g.step_every_nm:g} nm" + ("" if g.prune else ", every point tried")
    )
    return (
        f"search: {_fl(g.low_ft)}-{_fl(g.high_ft)} on {rule}, {mach}, {steps}; "
        f"{costed_text(o.n_flights, o.n_batches)}"
    )


def _track_text(track_deg: float) -> str:
    """`053`; to two decimals where a whole degree would cross into the other semicircle of
    the semicircular rule (179.97 is eastbound, `180` would read westbound: `179.97`)."""
    from vnav_cli.planning.candidates import eastbound

    whole = round(track_deg % 360.0) % 360
    if eastbound(float(whole)) != eastbound(track_deg):
        return f"{track_deg % 360.0:06.2f}"
    return f"{whole:03d}"


def _direction(o: Optimization) -> str:
    from vnav_cli.planning.candidates import eastbound

    return "eastbound" if eastbound(o.track_deg) else "westbound"


def render_table(runs: Sequence[Optimization]) -> str:
    """The report for people: per plan the search, per cost index the optimum against the plan
    as given and the ECON table, and how the optimum moves with the cost index."""
    out: list[str] = []
    for o in runs:
        plan = o.plan
        out.append(
            f"{one_line(plan.name)} ({plan.aircraft}): {o.length_nm:.1f} nm, initial track "
            f"{_track_text(o.track_deg)} deg ({_direction(o)}), weight {plan.weight_kg:.0f} kg"
        )
        out.append(_search_text(o))
        given = given_profile(o.plan)
        for op in o.optima:
            ci = op.cost_index_kg_h
            out.append("")
            if op.best is None or op.best_result is None:
                out.append(f"CI {ci:g} kg/h: no candidate can be flown; {_left_text(op)}")
                continue
            t = op.best_result.totals
            own = " (the plan as given)" if op.best.profile == given else ""
            out.append(
                f"CI {ci:g} kg/h: best {op.best.profile.label()}{own}: fuel {t.fuel_kg:.1f} kg, "
                f"time {t.time_min:.2f} min, cost {t.cost_kg:.1f} kg"
            )
            out.extend(f"  warning: {one_line(w)}" for w in op.best_result.warnings)
            if isinstance(op.given, VnavError):
                out.append(f"  as given ({given.label()}): cannot be flown: {op.given}")
            else:
                g = op.given.totals
                saving = op.saving_kg or 0.0
                pct = 100.0 * saving / g.cost_kg if g.cost_kg else 0.0
                broken = "" if op.given_reason is None else f" (left out: {op.given_reason})"
                out.append(
                    f"  as given ({given.label()}){broken}: fuel {g.fuel_kg:.1f} kg, time "
                    f"{g.time_min:.2f} min, cost {g.cost_kg:.1f} kg; the optimum saves "
                    f"{saving:.1f} kg ({pct:.2f} %)"
                )
            out.append(f"  {_left_text(op)}")
            out.append("")
            out.append(
                f"ECON table, CI {ci:g} kg/h: best cost (kg) at each initial altitude and Mach, "
                "step climbs included (-: none can be flown, *: the optimum)"
            )
            out.append(_econ_table(o, op))
        if len(o.optima) > 1:
            out.append("")
            out.append("how the optimum moves with the cost index:")
            out.append(_ci_table(o))
        out.append("")
    return "\n".join(out[:-1]) + "\n"


def _econ_table(o: Optimization, op: Optimum) -> str:
    from tabulate import tabulate

    machs = o.grid.machs
    headers = ["initial FL", *(f"M{m:g}" for m in machs)]
    rows = []
    best = op.best.profile.cell if op.best is not None else None
    for alt in sorted(o.levels_ft, reverse=True):
        row: list[str] = [_fl(alt)]
        for m in machs:
            cell = op.econ.get((alt, m))
            if cell is None:
                row.append("-")
            else:
                mark = "*" if (alt, m) == best else ""
                row.append(f"{cell.cost_kg(op.cost_index_kg_h):.0f}{mark}")
        rows.append(row)
    return tabulate(rows, headers=headers, tablefmt="simple", disable_numparse=True)


def _ci_table(o: Optimization) -> str:
    from tabulate import tabulate

    headers = [
        "CI\n(kg/h)",
        "initial\nFL",
        "Mach",
        "step climbs\n(FL at nm)",
        "fuel\n(kg)",
        "time\n(min)",
        "cost\n(kg)",
        "as given\n(kg)",
        "saving\n(kg)",
    ]
    rows = []
    for op in o.optima:
        if op.best is None or op.best_result is None:
            rows.append([f"{op.cost_index_kg_h:g}", "-", "-", "-", "", "", "", "", ""])
            continue
        p, t = op.best.profile, op.best_result.totals
        steps = ", ".join(f"{_fl(alt)} at {at:g}" for at, alt in p.steps) or "none"
        given = "" if isinstance(op.given, VnavError) else f"{op.given.totals.cost_kg:.1f}"
        saving = "" if op.saving_kg is None else f"{op.saving_kg:.1f}"
        rows.append(
            [
                f"{op.cost_index_kg_h:g}",
                _fl(p.altitude_ft),
                f"{p.mach:g}",
                steps,
                f"{t.fuel_kg:.1f}",
                f"{t.time_min:.2f}",
                f"{t.cost_kg:.1f}",
                given,
                saving,
            ]
        )
    return tabulate(rows, headers=headers, tablefmt="simple", disable_numparse=True)


SUMMARY_COLUMNS = (
    "name",
    "aircraft",
    "cost_index_kg_h",
    "altitude_ft",
    "mach",
    "step_climbs",
    "fuel_kg",
    "time_min",
    "cost_kg",
    "given_fuel_kg",
    "given_time_min",
    "given_cost_kg",
    "saving_kg",
    "candidates",
    "left_out",
    "error",
    "warnings",
)
ECON_COLUMNS = (
    "name",
    "aircraft",
    "cost_index_kg_h",
    "altitude_ft",
    "mach",
    "cost_kg",
    "fuel_kg",
    "time_min",
    "step_climbs",
    "optimum",
)


def _r(x: float, digits: int) -> float | str:
    return "" if x is None or not math.isfinite(x) else round(x, digits)


def _ft(altitude_ft: float) -> float | int:
    """An altitude as the CSV and JSON give it: a whole number of feet as one (41000, not
    41000.0, as a plan writes it), another as it is."""
    return int(altitude_ft) if float(altitude_ft).is_integer() else altitude_ft


def render_csv(runs: Sequence[Optimization], econ: bool = False) -> str:
    """A row per plan and cost index (the optimum; `step_climbs` as `AT_NM:ALTITUDE_FT ...`),
    or with `econ` a row per plan, cost index, initial altitude and Mach."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(ECON_COLUMNS if econ else SUMMARY_COLUMNS)
    for o in runs:
        name, aircraft = o.plan.name, o.plan.aircraft
        for op in o.optima:
            ci = op.cost_index_kg_h
            if econ:
                best = op.best.profile.cell if op.best is not None else None
                for alt in o.levels_ft:
                    for m in o.grid.machs:
                        cell = op.econ.get((alt, m))
                        figures: list[Any] = ["", "", "", ""]
                        if cell is not None:
                            figures = [
                                _r(cell.cost_kg(ci), 1),
                                _r(cell.fuel_kg, 1),
                                _r(cell.time_min, 3),
                                _steps_text(cell.profile.steps),
                            ]
                        writer.writerow(
                            [name, aircraft, ci, _ft(alt), m, *figures, int((alt, m) == best)]
                        )
                continue
            writer.writerow(_summary_row(name, aircraft, op))
    return buf.getvalue()


def _summary_row(name: str, aircraft: str, op: Optimum) -> list[Any]:
    n_left = sum(op.left_out.values())
    if op.best is None or op.best_result is None:  # (the optimum's ten columns empty)
        return [name, aircraft, op.cost_index_kg_h, *[""] * 10, op.n_candidates, n_left, "", ""]
    p, t = op.best.profile, op.best_result.totals
    given: list[Any] = ["", "", ""]
    error = ""
    if isinstance(op.given, VnavError):
        error = str(op.given)
    else:
        g = op.given.totals
        given = [_r(g.fuel_kg, 1), _r(g.time_min, 3), _r(g.cost_kg, 1)]
    saving = "" if op.saving_kg is None else _r(op.saving_kg, 1)
    return [
        name,
        aircraft,
        op.cost_index_kg_h,
        _ft(p.altitude_ft),
        p.mach,
        _steps_text(p.steps),
        _r(t.fuel_kg, 1),
        _r(t.time_min, 3),
        _r(t.cost_kg, 1),
        *given,
        saving,
        op.n_candidates,
        n_left,
        error,
        "; ".join(op.best_result.warnings),
    ]


def _profile_json(p: Profile) -> dict[str, Any]:
    return {
        "altitude_ft": _ft(p.altitude_ft),
        "mach": p.mach,
        "step_climbs": [{"at_nm": at, "altitude_ft": _ft(alt)} for at, alt in p.steps],
    }


def _outcome_json(c: Outcome, ci: float) -> dict[str, Any]:
    return {
        **_profile_json(c.profile),
        "fuel_kg": round(c.fuel_kg, 3),
        "time_min": round(c.time_min, 4),
        "cost_kg": round(c.cost_kg(ci), 3),
    }


def render_json(runs: Sequence[Optimization]) -> str:
    """A list of plans, each with its search and, per cost index, the optimum, the plan as
    given, the saving, the candidates left out by reason and the ECON table."""
    out = []
    for o in runs:
        g = o.grid
        optima = []
        for op in o.optima:
            ci = op.cost_index_kg_h
            entry: dict[str, Any] = {"cost_index_kg_h": ci, "best": None}
            if op.best is not None and op.best_result is not None:
                t = op.best_result.totals
                entry["best"] = {
                    **_profile_json(op.best.profile),
                    "fuel_kg": round(t.fuel_kg, 3),
                    "time_min": round(t.time_min, 4),
                    "cost_kg": round(t.cost_kg, 3),
                    "toc_nm": round(t.toc_nm, 3),
                    "tod_nm": round(t.tod_nm, 3),
                    "warnings": list(op.best_result.warnings),
                }
            if isinstance(op.given, VnavError):
                entry["as_given"] = {"error": str(op.given)}
            else:
                gt = op.given.totals
                entry["as_given"] = {
                    **_profile_json(given_profile(o.plan)),
                    "left_out": op.given_reason,
                    "fuel_kg": round(gt.fuel_kg, 3),
                    "time_min": round(gt.time_min, 4),
                    "cost_kg": round(gt.cost_kg, 3),
                }
            entry["saving_kg"] = None if op.saving_kg is None else round(op.saving_kg, 3)
            entry["candidates"] = op.n_candidates
            entry["left_out"] = [
                {"reason": reason, "count": count, "example": op.examples.get(reason, "")}
                for reason, count in op.left_out.items()
            ]
            entry["econ"] = [
                _outcome_json(cell, ci) for _, cell in sorted(op.econ.items()) if cell is not None
            ]
            optima.append(entry)
        out.append(
            {
                "name": o.plan.name,
                "aircraft": o.plan.aircraft,
                "distance_nm": round(o.length_nm, 3),
                "initial_track_deg": round(o.track_deg, 2),
                "direction": _direction(o),
                "search": {
                    "altitudes_ft": [_ft(a) for a in o.levels_ft],
                    "machs": list(g.machs),
                    "step_ft": None if g.step_ft is None else _ft(g.step_ft),
                    "min_step_nm": g.min_step_nm,
                    "step_every_nm": g.step_every_nm,
                    "flight_levels": g.flight_levels,
                    "every_step_point": not g.prune,
                    "flights_costed": o.n_flights,
                    "batches": o.n_batches,
                },
                "optima": optima,
            }
        )
    return json.dumps(out, indent=1) + "\n"


#: The figures of `vnav batch --optimize`, a row a route: the optimum at its cost index.
BATCH_FIELDS = (
    ("cost_index_kg_h", "cost index used (kg/h)"),
    ("best_altitude_ft", "initial cruise altitude of the optimum (ft)"),
    ("best_mach", "cruise Mach of the optimum"),
    ("best_step_climbs", "its step climbs, AT_NM:ALTITUDE_FT separated by spaces"),
    ("fuel_kg", "fuel of the optimum (kg)"),
    ("time_min", "flight time of the optimum (min)"),
    ("cost_kg", "cost of the optimum (kg)"),
    ("given_cost_kg", "cost of the route as given (kg)"),
    ("saving_kg", "given_cost_kg - cost_kg"),
    ("candidates", "candidate profiles considered"),
    ("left_out", "candidates left out"),
)


def batch_dict(run: Optimization) -> dict[str, Any]:
    """The BATCH_FIELDS of a one-cost-index optimisation; VnavError when nothing can be flown."""
    from vnav_cli.planning.results import unflyable_message

    (op,) = run.optima
    if op.best is None or op.best_result is None:
        raise VnavError(unflyable_message(run) or "no candidate profile can be flown")
    p, t = op.best.profile, op.best_result.totals
    given = None if isinstance(op.given, VnavError) else _r(op.given.totals.cost_kg, 2)
    return {
        "cost_index_kg_h": op.cost_index_kg_h,
        "best_altitude_ft": _ft(p.altitude_ft),
        "best_mach": p.mach,
        "best_step_climbs": _steps_text(p.steps) or None,
        "fuel_kg": _r(t.fuel_kg, 2),
        "time_min": _r(t.time_min, 3),
        "cost_kg": _r(t.cost_kg, 2),
        "given_cost_kg": given,
        "saving_kg": None if op.saving_kg is None else _r(op.saving_kg, 2),
        "candidates": op.n_candidates,
        "left_out": sum(op.left_out.values()),
    }
