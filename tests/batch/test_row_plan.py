"""A CSV row's quick plan (vnav_cli/batch/row_plan.py) is plan_from_mapping's plan, lines
included, and whatever the quick checks doubt goes the full way: same plans, same messages."""

from __future__ import annotations

import csv
import random
from pathlib import Path
from typing import Any

import pytest

from vnav_cli.batch import costing
from vnav_cli.batch.costing import BatchJob, _name, cost_chunk
from vnav_cli.batch.routes import RouteFile, Template, read_template
from vnav_cli.batch.row_plan import RowPlans, mapping
from vnav_cli.errors import VnavError
from vnav_cli.plan import plan_from_mapping

TEMPLATES = {
    "none": None,
    "profiles": (
        "aircraft: E190\nweight_kg: 44000\ncruise_mach: 0.78\ncost_index: 20\n"
        "isa_dev_c: [{at_nm: 0, isa_dev_c: 5}, {at_nm: 100, isa_dev_c: 10}]\n"
        "step_climbs: [{at_nm: 150, altitude_ft: 37000}, {at_nm: 300}]\n"
        "wind: {speed_kt: 50, from_deg: 270}\n"
    ),
    "wind-levels": (
        "aircraft: A320\ncruise_altitude_ft: 35000\nvia: [LFBO]\n"
        "wind: [{altitude_ft: 0, speed_kt: 10, from_deg: 200}, "
        "{altitude_ft: 30000, speed_kt: 60, from_deg: 250}]\n"
    ),
    "component": "aircraft: B738\nweight_kg: 70000\nwind: {component_kt: -30}\nisa_dev_c: 4\n",
    "fuel-plan": (
        "aircraft: A320\nzfw_kg: 55000\nalternate: LEBL\ntaxi_kg: 150\n"
        "reserves: {contingency_pct: 3, extra_kg: 500}\n"
    ),
    "fuel-plan-alternate-altitude": (
        "aircraft: A320\nzfw_kg: 55000\n"
        "reserves: {contingency_pct: 3, alternate_cruise_altitude_ft: 25000}\n"
    ),
    "weather": (
        "aircraft: E190\nweight_kg: 44000\nweather: field.nc\n"
        "departure_time: 2026-12-15T10:00:00Z\n"
    ),
    "point": "aircraft: E190\norigin: {lat: 45.47, lon: -73.74, name: YUL}\nlow_ias_kt: 240\n",
    "bad-values": "aircraft: E190\ncruise_mach: 0.95\nclimb_ias_kt: 200\n",
}
#: Each column's cells: (good ones, empty ones among them; bad ones of every kind).
CELLS: dict[str, tuple[list[str], list[str]]] = {
    "name": (["", "", "flight 1"], ["  "]),
    "origin": (["CYUL", "LFPG", "KJFK", "kmia", "EDDF", "cyvr"], ["XXXX", ""]),
    "destination": (["CYVR", "LEMD", "KMSP", "EGLL", "CYUL"], ["ZZZZ", ""]),
    "via": (["", "", "", "CYWG", "CYWG;CYYZ", " ; "], ["QQQQ", "CYUL"]),
    "aircraft": (["", "E190", "A320", "B738", "A333", "e190"], ["NOPE"]),
    "weight_kg": (["", "44000", "68000", "70000", "200000"], ["045000", "abc", "1e400", "-5"]),
    "cruise_altitude_ft": (["", "", "31000", "35000", "39000"], ["031000", "60000", "5000"]),
    "cruise_mach": (["", "", "0.78", "0.8"], ["2", "0.1", "nan", "1_0"]),
    "climb_ias_kt": (["", "", "", "280"], ["200", "400"]),
    "climb_mach": (["", "", "", "0.74"], ["0.3", "0.5"]),  # 0.5: inside MMO, outside the grid
    "descent_mach": (["", "", "", "0.76"], ["0.9"]),
    "descent_ias_kt": (["", "", "", "280"], ["230"]),
    "low_ias_kt": (["", "", "", "", "250"], ["300"]),
    "isa_dev_c": (["", "", "", "5", "10.5", "20"], ["-80", "40", "20.5", "text"]),
    "waypoint_spacing_nm": (["", "", "10", "25"], ["0"]),
    "cost_index": (["", "", "30"], ["-1"]),
    "tolerance_nm": (["", "", "", "0.5"], ["0"]),
    "wind_component_kt": (["", "", "", "-40", "30"], ["500"]),
    "zfw_kg": (["", "", "", "", "", "", "55000"], ["30000"]),
    "taxi_kg": (["", "", "", "120"], ["-3"]),
    "alternate": (["", "", "", "LEBL"], ["YYYY"]),
    "departure_time": (["", "", "", "2026-12-15T11:00:00Z"], ["2026-12-15T11:00:00", "noon"]),
    "weather": (["", "", "", "", "", "other.nc"], [" "]),
}
BAD_SHARE = 0.04


def _routes(path: Path, columns: list[str], n: int, seed: int) -> None:
    rng = random.Random(seed)
    with path.open("w", encoding="utf-8", newline="") as stream:
        out = csv.writer(stream, lineterminator="\n")
        out.writerow(columns)
        for _ in range(n):
            out.writerow([rng.choice(CELLS[c][rng.random() < BAD_SHARE]) for c in columns])


def _job(tmp_path: Path, template_text: str | None, columns: list[str], n: int, seed: int):
    routes = tmp_path / "routes.csv"
    _routes(routes, columns, n, seed)
    template = Template()
    if template_text is not None:
        (tmp_path / "t.yaml").write_text(template_text, encoding="utf-8")
        template = read_template(tmp_path / "t.yaml")
    route_file = RouteFile(routes, template, str(routes))
    job = BatchJob(str(routes), "csv", route_file.columns, template)
    return job, list(route_file.rows())


def _full(row: Any, job: BatchJob, name: str) -> Any:
    try:
        given = mapping(row, job.template, job.kind, name)
        return plan_from_mapping(given, job.source, row.line, costing._pdb)
    except VnavError as exc:
        return exc


def _same(quick: Any, full: Any) -> bool:
    (a, pdb_a), (b, pdb_b) = quick, full
    return (
        a == b
        and dict(a.lines) == dict(b.lines)
        and dict(a.labels) == dict(b.labels)
        and (pdb_a is pdb_b)
    )


@pytest.mark.parametrize("template", TEMPLATES, ids=str)
def test_the_quick_plan_is_the_full_plan(tmp_path: Path, template: str) -> None:
    rng = random.Random(template)
    accepted = refused = missed = 0
    for seed in range(4):
        keys = [k for k in CELLS if k not in ("origin", "destination")]
        columns = ["origin", "destination", *rng.sample(keys, rng.randrange(2, 9))]
        text = TEMPLATES[template] or ""
        columns += [k for k in ("aircraft", "weight_kg") if k not in columns and k not in text]
        job, rows = _job(tmp_path, TEMPLATES[template], columns, 150, seed)
        quick = RowPlans(job.template, job.source, costing._pdb)
        for row in rows:
            name = _name(row, job)
            got, full = quick.plan(row, name), _full(row, job, name)
            if isinstance(full, VnavError):
                assert got is None, (row, full)
                refused += 1
            elif got is not None:
                assert _same(got, full), row
                accepted += 1
            else:
                missed += 1
    # every plan the full checks accept, the quick way gives (on these cells)
    assert missed == 0 and refused > 0
    assert accepted > 0 or template == "bad-values"


def test_the_benchmark_rows_take_the_quick_way(tmp_path: Path) -> None:
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
    from bench_batch import write_routes

    routes = tmp_path / "bench.csv"
    write_routes(routes, 300, wind=True)
    route_file = RouteFile(routes, Template(), str(routes))
    job = BatchJob(str(routes), "csv", route_file.columns)
    quick = RowPlans(job.template, job.source, costing._pdb)
    for row in route_file.rows():
        name = _name(row, job)
        got = quick.plan(row, name)
        assert got is not None and _same(got, _full(row, job, name))


@pytest.mark.parametrize("template", ["none", "profiles", "fuel-plan", "bad-values"], ids=str)
def test_a_chunk_gives_the_same_rows_either_way(tmp_path: Path, template: str, monkeypatch) -> None:
    columns = ["origin", "destination", "aircraft", "weight_kg", "cruise_altitude_ft", "via"]
    columns += ["isa_dev_c", "zfw_kg", "cruise_mach", "climb_ias_kt", "name"]
    job, rows = _job(tmp_path, TEMPLATES[template], columns, 120, 7)
    quick = cost_chunk(rows, job)

    class FullWay(RowPlans):
        def plan(self, row: Any, name: str) -> None:
            return None

    monkeypatch.setattr(costing, "RowPlans", FullWay)
    assert cost_chunk(rows, job) == quick
