"""`vnav optimize` through the command line: the report, CSV, JSON, -o that `vnav cost`
reproduces, and bad options as one-line errors with exit status 2."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
A320 = ROOT / "flightplans" / "a320-lfpg-lemd-steps.yaml"  # 574 nm: a quick optimisation
SMALL = ["--altitudes", "FL330-FL390", "--mach", "0.78-0.82", "--mach-step", "0.02"]


def run(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


def test_the_report_shows_the_optimum_the_plan_as_given_the_saving_and_the_econ_table() -> None:
    code, out, err = run("optimize", A320, *SMALL, "--ci", "0,1800,20000")
    assert code == 0, err
    assert "flights costed" in err  # progress on standard error
    assert out.count("ECON table, CI ") == 3
    assert "CI 1800 kg/h: best FL" in out and "the optimum saves" in out
    assert "initial FL" in out and "*" in out
    assert "how the optimum moves with the cost index:" in out
    assert "(kg/h)" in out and "(min)" in out  # units in the headers
    assert "left out" in out


def test_every_step_point_tries_more_flights_for_the_same_optimum_here() -> None:
    """--every-step-point turns the search's stopping rule off (SearchGrid.prune): more
    flights, and on this plan the same optimum."""
    code, out, err = run("optimize", A320, *SMALL, "-f", "json")
    assert code == 0, err
    code, every_out, err = run("optimize", A320, *SMALL, "-f", "json", "--every-step-point")
    assert code == 0, err
    pruned, every = json.loads(out), json.loads(every_out)
    (pruned,), (every,) = pruned, every
    assert every["search"]["every_step_point"] is True
    assert pruned["search"]["every_step_point"] is False
    assert every["search"]["flights_costed"] > pruned["search"]["flights_costed"]
    assert every["optima"][0]["best"] == pruned["optima"][0]["best"]
    code, out, err = run("optimize", A320, *SMALL, "--every-step-point")
    assert code == 0 and "at points every 100 nm, every point tried; " in out


def test_best_plan_written_with_o_costs_the_same_in_vnav_cost(tmp_path: Path) -> None:
    best = tmp_path / "best.yaml"
    code, _, err = run("optimize", A320, *SMALL, "--ci", "1800", "-f", "json", "-o", best)
    assert code == 0, err
    code, out, err = run("optimize", A320, *SMALL, "--ci", "1800", "-f", "json")
    (report,) = json.loads(out)
    (optimum,) = report["optima"]
    code, cost_out, err = run("cost", best, "--format", "json")
    assert code == 0, err
    (flight,) = json.loads(cost_out)
    totals = flight["totals"]
    # (vnav cost's JSON gives hundredths of a kilogram)
    assert totals["fuel_kg"] == pytest.approx(optimum["best"]["fuel_kg"], abs=0.006)
    assert totals["cost_kg"] == pytest.approx(optimum["best"]["cost_kg"], abs=0.006)
    assert totals["cost_index_kg_h"] == 1800
    text = best.read_text(encoding="utf-8")
    assert "cruise_altitude_ft:" in text and "isa_dev_c: 12" in text and "cost_index: 1800" in text


def test_o_dash_writes_the_best_plan_to_standard_output() -> None:
    code, out, err = run("optimize", A320, *SMALL, "--steps", "none", "-o", "-")
    assert code == 0, err
    assert out.startswith("# The least-cost profile") and "weight_kg: 70000" in out


def test_csv_has_a_row_per_cost_index_and_econ_rows_with_units_in_the_headers() -> None:
    code, out, err = run("optimize", A320, *SMALL, "--ci", "0,600", "-f", "csv")
    assert code == 0, err
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["cost_index_kg_h"] for r in rows] == ["0.0", "600.0"]
    assert {"altitude_ft", "mach", "fuel_kg", "time_min", "cost_kg", "saving_kg"} <= set(rows[0])
    code, out, err = run("optimize", A320, *SMALL, "-f", "csv", "--econ")
    assert code == 0, err
    econ = list(csv.DictReader(io.StringIO(out)))
    assert len(econ) == 7 * 3  # FL330-FL390 x M0.78, 0.80, 0.82
    assert sum(r["optimum"] == "1" for r in econ) == 1


def test_a_flight_without_a_plan_file_and_semicircular_levels() -> None:
    code, out, err = run(
        "optimize", "LFPG", "LEMD", "--aircraft", "A320", "--weight-kg", "70000",
        "--flight-levels", "semicircular", "--mach", "0.78-0.82", "--mach-step", "0.02",
        "-f", "json",
    )  # fmt: skip
    assert code == 0, err
    (report,) = json.loads(out)
    assert report["direction"] == "westbound"  # LFPG-LEMD: about 210 degrees
    best = report["optima"][0]["best"]
    assert best["altitude_ft"] % 2000 == 0 and best["altitude_ft"] <= 40000
    reasons = {r["reason"] for r in report["optima"][0]["left_out"]}
    assert "not a semicircular flight level for the initial track" in reasons


def test_help_gives_the_cost_index_units_and_an_example() -> None:
    code, out, _ = run("optimize", "--help")
    assert code == 0
    assert "kg/h" in out and "kg/min" in out and "x 60" in out
    assert "Examples:" in out and "vnav optimize flightplans/" in out


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (["--ci", "30,abc"], "'abc' is not a number"),
        (["--ci", "-5"], "outside 0..60000 kg/h"),
        (["--altitudes", "FL290-FL295"], "not a multiple of 1,000 ft"),
        (["--altitudes", "FL410-FL290"], "the highest altitude is below the lowest"),
        (["--altitudes", "high"], "expected LOW-HIGH"),
        (["--mach", "0.82-0.72"], "the highest Mach is below the lowest"),
        (["--mach", "1.5"], "outside 0.4..0.99"),
        # the search stopped at M0.81 without a word (and M0.78-0.781 searched M0.78 alone)
        (["--mach", "0.72-0.82", "--mach-step", "0.03"], "0.82 is not 0.72 + a whole number of"),
        (["--mach", "0.78-0.781"], "0.781 is not 0.78 + a whole number of"),
        (["--steps", "3000"], "'3000' is not one of"),
        (["--steps", "1000", "--flight-levels", "semicircular"], "leaves the semicircular"),
        (["--ci", "0,30", "-o", "best.yaml"], "-o writes one best profile"),
        (["--econ"], "--econ is a csv output"),
        (["--mach-step", "0.001", "--mach", "0.4-0.99", "--altitudes", "FL100-FL450"], "more than"),
    ],
)
def test_bad_options_are_one_line_errors_with_status_2(args: list[str], expected: str) -> None:
    code, out, err = run("optimize", A320, *args)
    assert code == 2
    assert expected in err
    assert "Traceback" not in err and out == ""


def test_a_bad_plan_value_names_the_option_and_no_candidate_is_an_error() -> None:
    code, _, err = run("optimize", A320, "--set", "cruise_mach=1.3")
    assert code == 2 and "--set cruise_mach=1.3: cruise_mach: 1.3 is above" in err
    code, _, err = run(
        "optimize", "LFPG", "LEMD", "--aircraft", "A320", "--weight-kg", "78000",
        "--set", "cruise_altitude_ft=39000", "--altitudes", "FL450-FL470",
    )  # fmt: skip
    assert code == 2
    assert "no candidate profile can be flown" in err and "maximum altitude" in err


def test_the_output_is_never_an_input() -> None:
    code, _, err = run("optimize", A320, "--steps", "none", "-o", A320)
    assert code == 2 and "is also an input" in err


def test_several_plans_each_get_their_optimum() -> None:
    b738 = ROOT / "flightplans" / "b738-kjfk-kmia-steps.yaml"
    code, out, err = run("optimize", A320, b738, *SMALL, "--steps", "none", "-f", "csv")
    assert code == 0, err
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["aircraft"] for r in rows] == ["A320", "B738"]
    code, out, err = run("optimize", A320, b738, *SMALL, "--steps", "none")
    assert code == 0 and out.count("ECON table") == 2
    code, _, err = run("optimize", A320, b738, *SMALL, "-o", "best.yaml")
    assert code == 2 and "one plan" in err


def test_a_plan_as_given_that_breaks_a_constraint_says_so() -> None:
    code, out, err = run(
        "optimize", "LFPG", "LEMD", "--aircraft", "A320", "--weight-kg", "78000",
        "--set", "cruise_altitude_ft=39000", *SMALL, "--steps", "none",
    )  # fmt: skip
    assert code == 0, err
    assert "(left out: less than 300 ft/min of climb at the top of climb)" in out


def test_one_batch_is_said_in_the_singular() -> None:
    """`134 flights costed in 1 batches` read as a slip; one batch, or one flight, is singular."""
    from vnav_cli.report.optimize import costed_text

    assert costed_text(134, 1) == "134 flights costed in 1 batch"
    assert costed_text(1, 1) == "1 flight costed in 1 batch"
    assert costed_text(1048, 8) == "1,048 flights costed in 8 batches"
    code, out, err = run("optimize", A320, *SMALL, "--steps", "none")
    assert code == 0 and "flights costed in 1 batch\n" in out and "in 1 batch, " in err


def test_of_several_plans_a_bad_one_is_reported_and_the_others_optimised(tmp_path: Path) -> None:
    """A plan that cannot be optimised (an unknown airport, a route too short for the grid)
    among several stopped the run after the plans before it had been searched, and printed
    nothing of them (found by a hostile-input sweep); as vnav cost does, each such plan is
    reported on its own line, the others optimised, and the exit status is 2."""
    bad = tmp_path / "bad.yaml"
    bad.write_text("origin: CYUL\ndestination: XXXX\naircraft: E190\nweight_kg: 45000\n")
    e190 = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
    code, out, err = run("optimize", e190, bad, A320, *SMALL, "--steps", "none", "-f", "csv")
    assert code == 2
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["name"] for r in rows] == [
        "E190 CYUL-CYVR flight 4",
        "A320 LFPG-LEMD warm, step climb",
    ]
    assert f"Error: {bad}:2: destination: unknown airport 'XXXX'" in err
    assert err.rstrip().endswith("1 of 3 plans could not be optimised")
    assert "Traceback" not in err


def test_the_optimums_warnings_are_in_the_table_and_the_csv() -> None:
    """The optimum's engine warnings (a trip fuel above the tank capacity here: the route flown
    there and back and there again) were only in the JSON (found by a hostile-input sweep)."""
    e190 = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
    args = ["--mach", "0.78-0.79", "--altitudes", "FL370-FL390", "--steps", "none"]
    args += ["--set", "via=[CYWG, CYUL, CYWG]"]
    code, out, err = run("optimize", e190, *args)
    assert code == 0, err
    lines = out.splitlines()
    at = next(i for i, line in enumerate(lines) if line.startswith("CI 0 kg/h: best "))
    assert lines[at + 1].startswith("  warning: the trip fuel ")
    assert "above the aircraft's tank capacity 12680 kg" in lines[at + 1]
    code, out, err = run("optimize", e190, *args, "-f", "csv")
    (row,) = csv.DictReader(io.StringIO(out))
    assert "above the aircraft's tank capacity 12680 kg" in row["warnings"]
    assert row["error"] == "" and row["left_out"] == "0"


def test_a_weather_file_that_is_not_there_is_the_plans_error(tmp_path: Path) -> None:
    """The plan's field missing: the optimizer said no candidate could be flown, 122 left out
    as `the PDB cannot fly it` (found by a hostile-input sweep); it is the plan's weather
    error, as vnav cost gives it, before any flight is costed."""
    plan = tmp_path / "field.yaml"
    source = ROOT / "flightplans" / "e190-cyul-cyvr-field.yaml"
    plan.write_text(source.read_text(encoding="utf-8"), encoding="utf-8")
    code, out, err = run("optimize", plan, "--mach", "0.78-0.8")
    assert code == 2 and out == ""
    assert err.startswith(f"Error: {plan}:13: weather: "), err
    assert "cannot read the weather file (No such file or directory)" in err
    assert "costed" not in err and len(err.splitlines()) == 1


def test_a_track_near_the_semicircles_boundary_is_shown_on_its_side() -> None:
    """A track of 179.97 deg printed as `180 deg (eastbound)` (found by a hostile-input sweep):
    a whole degree that would cross into the other semicircle is shown to two decimals."""
    from vnav_cli.report.optimize import _track_text

    assert _track_text(53.2) == "053" and _track_text(179.4) == "179"
    assert _track_text(179.97) == "179.97" and _track_text(359.98) == "359.98"
    assert _track_text(180.0) == "180" and _track_text(0.2) == "000"
    assert _track_text(-0.3) == "359.70"


def test_o_dash_with_a_format_given_is_refused() -> None:
    """`-f csv -o -` printed the best profile's YAML, not CSV, without a word (found by a
    hostile-input sweep): -o - replaces the report, so a --format given is refused."""
    code, out, err = run("optimize", A320, *SMALL, "-f", "csv", "-o", "-")
    assert code == 2 and out == ""
    assert (
        "-o - writes the best profile (YAML) instead of the report: it takes no --format csv" in err
    )


def test_whole_altitudes_are_written_as_whole_numbers(tmp_path: Path) -> None:
    """`41000`, as a plan writes it, not `41000.0` (left undone by an earlier session), in the
    CSV, the JSON and the batch's best_altitude_ft."""
    plan = str(ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml")
    options = ["--mach", "0.77-0.78", "--altitudes", "FL370-FL410"]
    code, out, err = run("optimize", plan, *options, "--format", "csv")
    (row,) = csv.DictReader(io.StringIO(out))
    assert code == 0 and row["altitude_ft"].isdigit(), (out, err)
    assert all(s.split(":")[1].isdigit() for s in row["step_climbs"].split()), row
    code, out, err = run("optimize", plan, *options, "--format", "json")
    (flight,) = json.loads(out)
    best = flight["optima"][0]["best"]
    assert code == 0 and type(best["altitude_ft"]) is int, err
    assert all(type(a) is int for a in flight["search"]["altitudes_ft"])
    assert all(type(s["altitude_ft"]) is int for s in best["step_climbs"])
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n")
    code, out, err = run("batch", str(routes), "--optimize", *options, "-q")
    (row,) = csv.DictReader(io.StringIO(out))
    assert code == 0 and row["best_altitude_ft"].isdigit(), (out, err)
