"""`vnav batch --optimize`: each route's optimum as `vnav optimize` finds it, a row a route."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from tests.batch.test_batch_cli import _interrupt_after, write
from vnav_cli.cli.main import cli

ROUTES = """\
origin,destination,aircraft,weight_kg,cost_index
LFPG,LEMD,A320,70000,
LFPG,LEMD,A320,64000,600
KJFK,KMIA,B738,90000,
"""
SMALL = ("--altitudes", "FL330-FL390", "--mach", "0.78-0.82", "--mach-step", "0.02")


def run(*args: object) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


def test_each_route_gets_the_optimum_vnav_optimize_finds(tmp_path: Path) -> None:
    routes = write(tmp_path / "routes.csv", ROUTES)
    code, out, err = run("batch", routes, "--optimize", *SMALL, "--jobs", "1")
    assert code == 1, err  # the B738 route is above its MTOW: an error row
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["status"] for r in rows] == ["ok", "ok", "error"]
    assert "routes/s" in err and "MTOW" in rows[2]["error"]
    for row, ci in zip(rows[:2], ("0", "600"), strict=True):
        code, report, err = run(
            "optimize", "LFPG", "LEMD", "--aircraft", "A320", "--weight-kg", row["weight_kg"],
            "--ci", ci, *SMALL, "-f", "json",
        )  # fmt: skip
        assert code == 0, err
        best = json.loads(report)[0]["optima"][0]["best"]
        assert float(row["best_altitude_ft"]) == best["altitude_ft"]
        assert float(row["best_mach"]) == best["mach"]
        steps = " ".join(f"{s['at_nm']:g}:{s['altitude_ft']:.0f}" for s in best["step_climbs"])
        assert row["best_step_climbs"] == steps
        assert float(row["cost_kg"]) == pytest.approx(best["cost_kg"], abs=0.006)
        assert float(row["cost_index_kg_h"]) == float(ci)
        assert float(row["saving_kg"]) >= 0.0 and int(row["candidates"]) > 0


def test_ci_overrides_each_routes_cost_index_and_json_lines(tmp_path: Path) -> None:
    routes = write(tmp_path / "routes.csv", ROUTES.replace("KJFK,KMIA,B738,90000,\n", ""))
    code, out, err = run(
        "batch", routes, "--optimize", "--ci", "3000", "--steps", "none", *SMALL,
        "--jobs", "1", "--format", "json",
    )  # fmt: skip
    assert code == 0, err
    rows = [json.loads(line) for line in out.splitlines()]
    assert [r["cost_index_kg_h"] for r in rows] == [3000.0, 3000.0]
    assert all(r["best_step_climbs"] is None for r in rows)


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (["--ci", "30"], "--ci is an option of --optimize"),
        (["--steps", "none"], "--steps is an option of --optimize"),
        (["--optimize", "--phases"], "does not take --phases"),
        (["--optimize", "--ci", "0,30"], "give one cost index"),
    ],
)
def test_bad_option_combinations_exit_2(tmp_path: Path, args: list[str], expected: str) -> None:
    routes = write(tmp_path / "routes.csv", ROUTES)
    code, _, err = run("batch", routes, *args)
    assert code == 2 and expected in err, err


def test_resume_refuses_other_optimize_options(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    routes = write(tmp_path / "routes.csv", ROUTES.replace("90000", "70000") * 1)
    target = tmp_path / "optima.csv"
    options = ("--optimize", "--steps", "none", *SMALL, "--jobs", "1", "--chunk-rows", "1", "-q")
    with monkeypatch.context() as patch:
        _interrupt_after(patch, 1)
        code, _, _ = run("batch", routes, "-o", target, *options)
    assert code == 130 and Path(f"{target}.partial").exists()
    code, _, err = run("batch", routes, "-o", target, "--resume", *options, "--ci", "60")
    assert code == 2 and "cannot resume: --optimize or its options changed" in err, err
    code, _, err = run("batch", routes, "-o", target, "--resume", *options)
    assert code == 0, err
    rows = list(csv.DictReader(target.open(encoding="utf-8")))
    assert [r["status"] for r in rows] == ["ok", "ok", "ok"]


MIXED = """\
origin,destination,aircraft,weight_kg,cost_index,isa_dev_c
LFPG,LEMD,A320,70000,,
KJFK,KMIA,B738,70000,1800,
LFPG,LEMD,A320,64000,600,10
KJFK,KMIA,B738,90000,,
KJFK,KMIA,B738,62000,,-5
LFPG,LEMD,A320,76000,3000,
KLAX,KMSP,A333,185000,,
KLAX,KMSP,A333,200000,1800,
"""


def test_routes_optimised_together_give_the_rows_each_gives_alone(tmp_path: Path) -> None:
    # A chunk's searches run in lockstep, their candidates costed in shared batches (and the
    # optimum as it stands with a last stage): every row must be the one its route gives alone,
    # to the last digit, error rows too.
    routes = write(tmp_path / "routes.csv", MIXED)
    options = ("--optimize", *SMALL, "--jobs", "1", "-q")
    code, together, err = run("batch", routes, *options, "--chunk-rows", "8")
    # (errors: the B738 at 90,000 kg is above its MTOW; the heavy A333 climbs too slowly)
    assert code == 1, err
    code, alone, err = run("batch", routes, *options, "--chunk-rows", "1")
    assert code == 1, err
    rows = list(csv.DictReader(io.StringIO(together)))
    assert [r["status"] for r in rows] == ["ok", "ok", "ok", "error", "ok", "ok", "ok", "error"]
    assert any(r["best_step_climbs"] for r in rows)  # the steps are searched too
    assert together == alone


def test_a_route_outside_the_fields_times_is_its_own_error_row_not_the_pdbs(tmp_path: Path) -> None:
    """A route departing outside the weather field's times: every candidate was left out as
    `the PDB cannot fly it`, the field's message inside, its location twice (found by a
    hostile-input sweep); it is the error a plain batch gives, before any candidate."""
    field = Path(__file__).resolve().parents[2] / "flightplans" / "weather"
    nc = field / "jet-2026-12-15-era5-layout.nc"
    routes = tmp_path / "dep.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg,departure_time\n"
        "CYUL,CYVR,E190,45000,2026-12-15T10:00:00Z\n"
        "CYUL,CYVR,E190,45000,2030-12-15T10:00:00Z\n",
        encoding="utf-8",
    )
    out = tmp_path / "out.csv"
    code, _, err = run(
        "batch", routes, "--weather", nc, "--optimize", "--mach", "0.78-0.80", "-q", "-o", out
    )
    assert code == 1, err
    ok, bad = csv.DictReader(io.StringIO(out.read_text(encoding="utf-8")))
    assert ok["status"] == "ok" and bad["status"] == "error"
    assert bad["error"].startswith(f"{routes}:3: weather: ") or bad["error"].startswith("dep.csv:3")
    assert "the flight leaves the field's times: 2030-12-15T10:00Z is outside" in bad["error"]
    assert "the PDB cannot fly it" not in bad["error"] and bad["error"].count(":3: ") == 1


def test_a_fuel_plans_route_shows_the_weight_its_trip_was_optimised_at(tmp_path: Path) -> None:
    """A route that gives zfw_kg is optimised as its trip, at the weight at 2,000 ft its fuel
    plan finds; its weight_kg cell was left empty (found by a hostile-input sweep)."""
    from vnav_cli.costing import load_flight
    from vnav_cli.planning.candidates import SearchGrid
    from vnav_cli.planning.optimize import optimize

    routes = tmp_path / "zfw.csv"
    routes.write_text("origin,destination,aircraft,zfw_kg\nLFPG,LEMD,A320,60000\n")
    out = tmp_path / "out.csv"
    code, _, err = run("batch", routes, "--optimize", "--mach", "0.78-0.8", "-q", "-o", out)
    assert code == 0, err
    (row,) = csv.DictReader(io.StringIO(out.read_text(encoding="utf-8")))
    text = "aircraft: A320\norigin: LFPG\ndestination: LEMD\nzfw_kg: 60000\n"
    plan, pdb, route = load_flight(text, "zfw.yaml", [])
    run_ = optimize(plan, pdb, route, SearchGrid(machs=(0.78, 0.79, 0.8)), [0.0])
    assert float(row["weight_kg"]) == round(run_.plan.weight_kg, 1) > 60000.0
    assert row["zfw_kg"] == "60000"
