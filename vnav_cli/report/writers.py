"""Writers of flight results: a per-phase table, CSV, JSON and GeoJSON.

Every number is rounded here, once, so that the same result always prints the same bytes.
"""

from __future__ import annotations

import io
import itertools
import math
from collections.abc import Sequence
from typing import Any

from vnav_cli.co2 import co2_kg
from vnav_cli.engine.result import FlightResult, Phase, Segment
from vnav_cli.errors import VnavError, one_line
from vnav_cli.report.figures import shown
from vnav_cli.report.text_table import simple_table

FT_M = 0.3048
#: (CSV/JSON key, decimals) of a phase or segment row, in column order.
ROW_FIELDS: tuple[tuple[str, int | None], ...] = (
    ("phase", None),
    ("start_nm", 2),
    ("end_nm", 2),
    ("distance_nm", 2),
    ("air_distance_nm", 2),
    ("mean_wind_kt", 1),
    ("start_altitude_ft", 0),
    ("end_altitude_ft", 0),
    ("speed", None),
    ("start_tas_kt", 1),
    ("end_tas_kt", 1),
    ("start_weight_kg", 1),
    ("end_weight_kg", 1),
    ("fuel_kg", 2),
    ("co2_kg", 2),
    ("time_min", 3),
    ("start_lat_deg", 5),
    ("start_lon_deg", 5),
    ("end_lat_deg", 5),
    ("end_lon_deg", 5),
)
TOTAL_FIELDS: tuple[tuple[str, int], ...] = (
    ("fuel_kg", 2),
    ("co2_kg", 2),
    ("time_min", 3),
    ("cost_kg", 2),
    ("distance_nm", 2),
    ("air_distance_nm", 2),
    ("mean_wind_kt", 1),
    ("landing_weight_kg", 1),
    ("toc_nm", 2),
    ("tod_nm", 2),
)


#: The columns a fuel plan adds to a row of totals (`cost --totals`, `batch`), in order.
FUEL_PLAN_FIELDS: tuple[tuple[str, int], ...] = (
    ("taxi_kg", 1),
    ("trip_kg", 1),
    ("trip_time_min", 2),
    ("contingency_kg", 1),
    ("alternate_kg", 1),
    ("final_reserve_kg", 1),
    ("extra_kg", 1),
    ("block_fuel_kg", 1),
    ("block_co2_kg", 1),
    ("trip_co2_kg", 1),
    ("tow_kg", 1),
    ("lw_kg", 1),
)


def _value(item: Phase | Segment, key: str) -> Any:
    if key == "co2_kg":
        return co2_kg(item.fuel_kg)
    if key == "time_min":
        return item.time_s / 60.0
    if key.endswith("_deg"):
        return getattr(item, key[: -len("_deg")])
    return getattr(item, key)


def _round(value: Any, decimals: int | None) -> Any:
    if decimals is None:
        return value
    if not math.isfinite(value):
        # Every input is bounded so that this cannot happen; if it does, no figure is printed
        # that JSON cannot hold or a baseline would refuse.
        raise VnavError(f"a figure of the result is {float(value)!r}, not a finite number")
    r = round(value if type(value) is float else float(value), decimals)
    return int(r) if decimals == 0 else r + 0.0  # + 0.0 turns -0.0 into 0.0


def row_dict(item: Phase | Segment) -> dict[str, Any]:
    """One phase or segment as an ordered mapping of rounded values."""
    return {key: _round(_value(item, key), dec) for key, dec in ROW_FIELDS}


def totals_dict(result: FlightResult) -> dict[str, Any]:
    """The totals of a flight, rounded."""
    t = result.totals
    out = {
        key: _round(co2_kg(t.fuel_kg) if key == "co2_kg" else getattr(t, key), dec)
        for key, dec in TOTAL_FIELDS
    }
    out["cost_index_kg_h"] = result.cost_index_kg_h
    return out


def fuel_plan_row(result: FlightResult) -> dict[str, Any]:
    """The FUEL_PLAN_FIELDS of a flight (None each when it has no fuel plan)."""
    fp = result.fuel_plan
    if fp is None:
        return dict.fromkeys(k for k, _ in FUEL_PLAN_FIELDS)
    values = {
        "taxi_kg": fp.taxi_kg,
        "trip_kg": fp.trip_kg,
        "trip_time_min": fp.trip_min,
        "contingency_kg": fp.contingency_kg,
        "alternate_kg": fp.alternate_kg,
        "final_reserve_kg": fp.final_reserve_kg,
        "extra_kg": fp.extra_kg,
        "block_fuel_kg": fp.block_kg,
        "block_co2_kg": co2_kg(fp.block_kg),
        "trip_co2_kg": co2_kg(fp.trip_kg),
        "tow_kg": fp.tow_kg,
        "lw_kg": fp.lw_kg,
    }
    return {k: _round(values[k], dec) for k, dec in FUEL_PLAN_FIELDS}


def fuel_plan_dict(result: FlightResult) -> dict[str, Any]:
    """The JSON `fuel_plan` object of a flight with one (README's JSON contract)."""
    fp = result.fuel_plan
    items = []
    for item, fuel, minutes in fp.lines():
        entry = {"item": item, "fuel_kg": _round(fuel, 1), "co2_kg": _round(co2_kg(fuel), 1)}
        entry["time_min"] = None if math.isnan(minutes) else _round(minutes, 2)
        items.append(entry)
    parts = [
        ("takeoff", fp.takeoff_kg, fp.takeoff_min),
        ("enroute", fp.enroute_kg, fp.enroute_min),
        ("approach", fp.approach_kg, fp.approach_min),
    ]
    return {
        "items": items,
        "trip_parts": [
            {
                "part": p,
                "fuel_kg": _round(f, 1),
                "co2_kg": _round(co2_kg(f), 1),
                "time_min": _round(m, 2),
            }
            for p, f, m in parts
        ],
        "zfw_kg": _round(fp.zfw_kg, 1),
        "tow_kg": _round(fp.tow_kg, 1),
        "lw_kg": _round(fp.lw_kg, 1),
        "ramp_kg": _round(fp.ramp_kg, 1),
        "fuel_on_board_at_destination_kg": _round(fp.fuel_on_board_at_destination_kg, 1),
        "alternate": fp.alternate,
        "lto_included": fp.lto,
        "iterations": fp.iterations,
    }


def result_dict(result: FlightResult, segments: bool = False) -> dict[str, Any]:
    """The JSON object of one flight (the contract other tools parse)."""
    out: dict[str, Any] = {
        "name": result.name,
        "aircraft": result.aircraft,
        "cruise_altitude_ft": _round(result.cruise_altitude_ft, 0),
        "totals": totals_dict(result),
        "phases": [row_dict(p) for p in result.phases],
        "warnings": list(result.warnings),
    }
    if result.fuel_plan is not None:
        out["fuel_plan"] = fuel_plan_dict(result)
    if segments:
        out["segments"] = [row_dict(s) for s in result.segments]
    return out


def to_json(results: Sequence[FlightResult], segments: bool = False) -> str:
    """A list of flight objects, whatever the number of plans (one plan gives a list of one)."""
    import json

    objs = [result_dict(r, segments) for r in results]
    return json.dumps(objs, indent=2, ensure_ascii=False) + "\n"


def totals_row(result: FlightResult) -> dict[str, Any]:
    """One flight's row of totals: `name`, `aircraft` and the totals (the columns of a batch)."""
    row = {"name": result.name, "aircraft": result.aircraft, **totals_dict(result)}
    return {**row, **fuel_plan_row(result)} if result.fuel_plan is not None else row


def to_jsonl(results: Sequence[FlightResult], segments: bool = False, totals: bool = False) -> str:
    """JSON Lines: one flight object a line (with --totals, its row of totals)."""
    import json

    objs = [totals_row(r) if totals else result_dict(r, segments) for r in results]
    return "".join(json.dumps(o, ensure_ascii=False) + "\n" for o in objs)


def to_csv(results: Sequence[FlightResult], segments: bool = False, totals: bool = False) -> str:
    """One row per phase (or segment) of each flight; with totals, one row of totals a flight
    instead. Units in every header."""
    import csv

    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    if totals:
        rows = [totals_row(r) for r in results]
        if any(r.fuel_plan is not None for r in results):  # one header: every row its columns
            rows = [{**row, **fuel_plan_row(r)} for row, r in zip(rows, results, strict=True)]
        writer.writerow(rows[0].keys() if rows else ["name", "aircraft"])
        writer.writerows(row.values() for row in rows)
        return buf.getvalue()
    writer.writerow(["name", "aircraft", *(k for k, _ in ROW_FIELDS)])
    for r in results:
        items: Sequence[Phase | Segment] = r.segments if segments else r.phases
        for item in items:
            writer.writerow([r.name, r.aircraft, *row_dict(item).values()])
    return buf.getvalue()


TABLE_COLUMNS: tuple[tuple[str, str, str], ...] = (
    # (key, header, quantity: its format in vnav_cli/report/figures.py; "" for text)
    ("phase", "phase", ""),
    ("start_nm", "from\n(nm)", "distance_nm"),
    ("distance_nm", "dist\n(nm)", "distance_nm"),
    ("start_altitude_ft", "alt start\n(ft)", "altitude_ft"),
    ("end_altitude_ft", "alt end\n(ft)", "altitude_ft"),
    ("speed", "speed", ""),
    ("start_weight_kg", "weight at\nstart (kg)", "weight_kg"),
    ("fuel_kg", "fuel\n(kg)", "fuel_kg"),
    ("co2_kg", "CO2\n(kg)", "fuel_kg"),
    ("time_min", "time\n(min)", "time_min"),
)


#: The table's column of a flight in a wind: the mean along-track component (+ a tailwind).
WIND_COLUMN = ("mean_wind_kt", "wind\n(kt)", "wind_kt")


def summary_line(r: FlightResult, windy: bool = False) -> str:
    """The line above a flight's table: its totals, each figure as the table prints it; windy
    adds the mean wind component and the air distance."""
    t = r.totals
    line = (
        # (a name's newline or ESC escaped: one line, and no terminal control from a plan)
        f"{one_line(r.name)} ({r.aircraft}): fuel {shown(t.fuel_kg, 'fuel_kg')} kg, CO2 "
        f"{shown(co2_kg(t.fuel_kg), 'fuel_kg')} kg, time {shown(t.time_min, 'time_min')} min, "
        f"cost {shown(t.cost_kg, 'fuel_kg')} kg (CI "
        f"{r.cost_index_kg_h:g} kg/h), distance {shown(t.distance_nm, 'distance_nm')} nm, "
        # (the totals' weight at 2,000 ft before landing; a fuel plan's LW is at touchdown)
        f"landing weight {shown(t.landing_weight_kg, 'weight_kg')} kg (at 2,000 ft), "
        f"TOC {shown(t.toc_nm, 'distance_nm')} nm, TOD {shown(t.tod_nm, 'distance_nm')} nm"
    )
    if windy:
        line += (
            f", mean wind component {shown(t.mean_wind_kt, 'wind_kt')} kt, air distance "
            f"{shown(t.air_distance_nm, 'distance_nm')} nm"
        )
    return line


def to_table(results: Sequence[FlightResult], segments: bool = False) -> str:
    """Human-readable per-phase (or per-segment) tables with a totals line."""
    blocks = []
    for r in results:
        items: Sequence[Phase | Segment] = r.segments if segments else r.phases
        t = r.totals
        # a flight in a wind shows it (the mean along-track component of each row and in all)
        windy = any(item.mean_wind_kt != 0.0 for item in items)
        columns = TABLE_COLUMNS + ((WIND_COLUMN,) if windy else ())
        rows = []
        for item in items:
            rows.append([_fmt(_value(item, k), q) for k, _h, q in columns])
        total = [
            "total",
            _fmt(r.segments[0].start_nm, "distance_nm"),
            _fmt(t.distance_nm, "distance_nm"),
            "",
            "",
            "",
            _fmt(r.segments[0].start_weight_kg, "weight_kg"),
            _fmt(t.fuel_kg, "fuel_kg"),
            _fmt(co2_kg(t.fuel_kg), "fuel_kg"),
            _fmt(t.time_min, "time_min"),
        ]
        rows.append(total + ([_fmt(t.mean_wind_kt, "wind_kt")] if windy else []))
        headers = [h for _k, h, _f in columns]
        title = summary_line(r, windy)
        text = (
            title
            + "\n"
            + simple_table(
                rows,
                headers,
                ("left",) + ("right",) * 4 + ("left",) + ("right",) * (len(columns) - 6),
            )
        )
        if r.fuel_plan is not None:
            text += "\n\n" + _fuel_plan_table(r)
        for w in r.warnings:
            text += f"\nwarning: {w}"
        blocks.append(text)
    return "\n\n".join(blocks) + "\n"


def _fuel_plan_table(result: FlightResult) -> str:
    """The fuel plan block of the table output: the items, then the weights."""
    fp = result.fuel_plan
    rows = []
    for item, fuel, minutes in fp.lines():
        shown = "" if math.isnan(minutes) else f"{minutes:.1f}"
        rows.append([item.replace("_", " "), f"{fuel:.0f}", f"{co2_kg(fuel):.0f}", shown])
    where = f" (alternate {fp.alternate})" if fp.alternate else " (no alternate)"
    title = (
        f"fuel plan{where}: ZFW {fp.zfw_kg:.0f} kg, TOW {fp.tow_kg:.0f} kg, LW {fp.lw_kg:.0f} "
        f"kg, ramp {fp.ramp_kg:.0f} kg; trip = take-off {fp.takeoff_kg:.0f} + 2,000-2,000 ft "
        f"{fp.enroute_kg:.0f} + approach {fp.approach_kg:.0f} kg ({fp.iterations} iterations)"
    )
    table = simple_table(
        rows,
        ["item", "fuel\n(kg)", "CO2\n(kg)", "time\n(min)"],
        ("left", "right", "right", "right"),
    )
    return f"{title}\n{table}"


def _fmt(value: Any, quantity: str) -> str:
    if not quantity:
        return str(value)
    _round(value, 0)  # a figure that is not finite is an error, not "nan"
    return shown(value, quantity)


def antimeridian_cut(coords: list[list[float]]) -> list[list[list[float]]]:
    """A line of [lon, lat, altitude] points cut where it crosses the antimeridian (RFC 7946
    section 3.1.9): each part ends at longitude 180 (or -180) and the next begins at the other,
    at the latitude and altitude of the crossing (linear between the two points around it,
    which lie a waypoint apart). One part when the line does not cross it, one more for each
    crossing."""
    parts = [[coords[0]]]
    for a, b in itertools.pairwise(coords):
        step = b[0] - a[0]
        if abs(step) > 180.0:  # the short way round crosses 180 degrees
            edge = 180.0 if step < 0.0 else -180.0  # eastward: a's side is +180
            span = b[0] + (360.0 if step < 0.0 else -360.0) - a[0]
            t = (edge - a[0]) / span if span else 0.0  # (a on 180, b on -180: cut at a)
            lat, alt = (_round(a[k] + t * (b[k] - a[k]), d) for k, d in ((1, 6), (2, 1)))
            parts[-1].append([edge, lat, alt])
            parts.append([[-edge, lat, alt]])
        parts[-1].append(b)
    # (a line that starts or ends on the meridian has there a part of one point twice: none)
    kept = [p for p in parts if any(q != p[0] for q in p[1:])]
    return kept or parts[:1]


def to_geojson(results: Sequence[FlightResult]) -> str:
    """A FeatureCollection: one LineString [lon, lat, altitude_m] per flight, a MultiLineString
    of its parts for one that crosses the antimeridian (RFC 7946)."""
    features = []
    for r in results:
        segs = r.segments
        coords = [
            [
                _round(segs[0].start_lon, 6),
                _round(segs[0].start_lat, 6),
                _round(segs[0].start_altitude_ft * FT_M, 1),
            ]
        ]
        coords += [
            [_round(s.end_lon, 6), _round(s.end_lat, 6), _round(s.end_altitude_ft * FT_M, 1)]
            for s in segs
        ]
        parts = antimeridian_cut(coords)
        geometry = (
            {"type": "LineString", "coordinates": parts[0]}
            if len(parts) == 1
            else {"type": "MultiLineString", "coordinates": parts}
        )
        features.append(
            {
                "type": "Feature",
                "geometry": geometry,
                "properties": {
                    "name": r.name,
                    "aircraft": r.aircraft,
                    **{f"total_{k}": v for k, v in totals_dict(r).items()},
                    "phases": [p.phase for p in r.phases],
                },
            }
        )
    import json

    return json.dumps({"type": "FeatureCollection", "features": features}, indent=1) + "\n"


FORMATS = ("table", "csv", "json", "jsonl", "geojson")


def render(
    results: Sequence[FlightResult], fmt: str, segments: bool = False, totals: bool = False
) -> str:
    """Render results in one of FORMATS; totals (csv, jsonl): one row of totals a flight."""
    if fmt == "geojson":
        return to_geojson(results)
    if fmt == "csv":
        return to_csv(results, segments, totals)
    if fmt == "jsonl":
        return to_jsonl(results, segments, totals)
    if fmt == "json":
        return to_json(results, segments)
    return to_table(results, segments)
