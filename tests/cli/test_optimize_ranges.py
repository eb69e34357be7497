"""`vnav optimize --altitudes/--mach`: every form of a range read one way, each malformed range
a one-line error with exit status 2, and a range the aircraft cannot fly at all an error naming
the option and the aircraft's limit (in `vnav batch --optimize`: an error row)."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
E190 = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"  # westbound (295 deg), FL350 M0.78
QUICK = ("--mach", "0.78", "--steps", "none")  # one Mach, no step climbs: a quick search


def run(*args: object) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


def error_line(err: str) -> str:
    """The one line of an error (after click's usage lines, for a bad option)."""
    assert "Traceback" not in err
    lines = [
        line
        for line in err.splitlines()
        if line and not line.startswith(("Usage: ", "Try ")) and " costed in " not in line
    ]
    assert len(lines) == 1, err
    assert lines[0].startswith("Error: "), err
    return lines[0]


def searched_ft(*altitudes: str) -> list[float]:
    code, out, err = run("optimize", E190, "--altitudes", *altitudes, *QUICK, "-f", "json")
    assert code == 0, err
    (report,) = json.loads(out)
    return [float(a) for a in report["search"]["altitudes_ft"]]


@pytest.mark.parametrize(
    "mixed", ["FL290-41000", "29000-FL410", "FL290-410", "290-41000", "fl 290 - 41000"]
)
def test_each_end_of_altitudes_is_read_on_its_own(mixed: str) -> None:
    # FL290-41000 was 29,000 to 4,100,000 ft (the FL of the low end taken for the high one too)
    expected = [float(ft) for ft in range(29000, 41001, 1000)]
    assert searched_ft("FL290-FL410") == expected
    assert searched_ft(mixed) == expected


def test_the_help_of_altitudes_gives_the_forms_and_the_mixed_one() -> None:
    code, out, _ = run("optimize", "--help")
    assert code == 0
    text = " ".join(out.split())
    assert "FL290-41000 is FL290-FL410" in text
    assert "(FL350, or 350) or feet (35000)" in text


@pytest.mark.parametrize(
    ("option", "value", "expected"),
    [
        ("--altitudes", "FL410-FL290", "the highest altitude is below the lowest (29,000 ft <"),
        ("--altitudes", "41000-29000", "the highest altitude is below the lowest"),
        ("--altitudes", "", "expected LOW-HIGH, each end a flight level"),
        ("--altitudes", "-", "expected LOW-HIGH"),
        ("--altitudes", "FL290-", "expected LOW-HIGH"),
        ("--altitudes", "high-low", "expected LOW-HIGH"),
        ("--altitudes", "FL290-FL410-FL450", "expected LOW-HIGH"),
        ("--altitudes", "-FL290", "an altitude is not negative"),
        ("--altitudes", "-29000--41000", "an altitude is not negative"),
        ("--altitudes", "FL290--FL410", "an altitude is not negative"),
        # was "4100000 ft is not a multiple of 1,000 ft ...": it is one
        ("--altitudes", "FL290-FL41000", "FL41000 is not a flight level"),
        ("--altitudes", "FL0410", "FL0410 is not a flight level"),  # was read as FL410
        ("--altitudes", "FL290-FL00410", "FL00410 is not a flight level"),
        ("--altitudes", "99999999", "99999999 ft is outside 3,000..60,000 ft"),
        ("--altitudes", "FL0-FL10", "0 ft is outside 3,000..60,000 ft"),
        ("--altitudes", "FL290-FL295", "29500 ft is not a multiple of 1,000 ft"),
        ("--mach", "0.82-0.72", "the highest Mach is below the lowest"),
        ("--mach", "", "expected LOW-HIGH Mach numbers"),
        ("--mach", "fast", "expected LOW-HIGH Mach numbers"),
        ("--mach", "-0.8", "expected LOW-HIGH Mach numbers"),
        ("--mach", "0.72-", "expected LOW-HIGH Mach numbers"),
        ("--mach", "0.2-0.8", "Mach 0.2 is outside 0.4..0.99"),
        ("--mach-step", "0", "0.0 is not in the range 0.001<=x<=0.1"),
        ("--mach-step", "-0.01", "is not in the range 0.001<=x<=0.1"),
        ("--mach-step", "step", "'step' is not a number"),
    ],
)
def test_a_malformed_range_is_a_one_line_error_with_status_2(
    option: str, value: str, expected: str
) -> None:
    code, out, err = run("optimize", E190, option, value)
    assert code == 2 and out == ""
    line = error_line(err)
    assert f"'{option}'" in line and expected in line, line


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (
            ["--altitudes", "FL450-FL500"],
            "--altitudes FL450-FL500: every altitude is above the E190's maximum altitude, "
            "FL410 (41,000 ft, max_altitude_ft of its PDB): no candidate profile can be flown",
        ),
        (
            ["--mach", "0.9-0.95"],
            "--mach 0.9-0.95: every Mach number is above the E190's MMO, M0.82 (mmo of its "
            "PDB): no candidate profile can be flown",
        ),
        (
            ["--altitudes", "45000", "--mach", "0.85"],
            "--altitudes FL450: every altitude is above the E190's maximum altitude, FL410 "
            "(41,000 ft, max_altitude_ft of its PDB); --mach 0.85: every Mach number is above "
            "the E190's MMO, M0.82",
        ),
        (
            ["--altitudes", "FL310", "--flight-levels", "semicircular"],
            "--altitudes FL310: no semicircular flight level for the westbound initial track "
            "(295 deg) in the range",
        ),
        (  # each Mach flyable, each altitude too, but not one pair of them: VMO
            ["--altitudes", "FL100-FL200", "--mach", "0.82"],
            "--altitudes FL100-FL200 --mach 0.82: no candidate profile can be flown at CI 0 "
            "kg/h (11 Mach above VMO at this altitude (VMO 320 kt)); widen --altitudes or --mach",
        ),
    ],
)
def test_a_range_the_aircraft_cannot_fly_is_an_error_naming_the_option_and_the_limit(
    args: list[str], expected: str
) -> None:
    # (the plan as given, FL350 M0.78, was the "optimum", with exit status 0)
    code, out, err = run("optimize", E190, *args, "--steps", "none")
    assert code == 2 and out == ""
    line = error_line(err)
    assert line.startswith(f"Error: {E190}: "), line
    assert expected in line, line


def test_a_range_partly_above_the_aircraft_is_searched_up_to_its_limit() -> None:
    code, out, err = run("optimize", E190, "--altitudes", "FL400-FL450", *QUICK, "-f", "json")
    assert code == 0, err
    (report,) = json.loads(out)
    best = report["optima"][0]["best"]
    assert best["altitude_ft"] in (40000.0, 41000.0)  # in the range asked, not the plan's FL350
    reasons = {r["reason"]: r["count"] for r in report["optima"][0]["left_out"]}
    assert reasons["above the aircraft's maximum altitude"] == 4  # FL420-FL450 at M0.78


def test_the_python_search_of_a_grid_beyond_the_aircraft_has_no_optimum() -> None:
    from vnav_cli.costing import load_flight
    from vnav_cli.planning.candidates import SearchGrid
    from vnav_cli.planning.optimize import optimize

    plan, pdb, route = load_flight(E190.read_text(encoding="utf-8"), str(E190), ())
    grid = SearchGrid(low_ft=45000.0, high_ft=47000.0, machs=(0.78,), step_ft=None)
    run_ = optimize(plan, pdb, route, grid, [0.0])
    (op,) = run_.optima
    assert op.best is None and op.best_result is None
    assert op.left_out == {"above the aircraft's maximum altitude": 3}
    message = run_.unflyable(pdb)
    assert message is not None and "3 above the aircraft's maximum altitude (41,000 ft)" in message


def test_batch_optimize_gives_an_error_row_for_a_range_the_aircraft_cannot_fly(
    tmp_path: Path,
) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,47000\n", encoding="utf-8"
    )
    # Named as vnav optimize names them: the option searched, and the aircraft's limit (the
    # rows said '66 above the aircraft's maximum altitude', counting candidates, no option).
    for args, reason in (
        (
            ("--altitudes", "FL450-FL500"),
            "--altitudes FL450-FL500: every altitude is above the E190's maximum altitude, "
            "FL410 (41,000 ft",
        ),
        (("--mach", "0.9-0.95"), "--mach 0.9-0.95: every Mach number is above the E190's MMO"),
        (
            ("--altitudes", "FL100-FL200", "--mach", "0.82"),
            "--altitudes FL100-FL200 --mach 0.82: no candidate profile can be flown at CI 0 "
            "kg/h (11 Mach above VMO at this altitude (VMO 320 kt)); widen --altitudes or --mach",
        ),
    ):
        code, out, err = run("batch", routes, "--optimize", *args, "--steps", "none", "--jobs", "1")
        assert code == 1, err  # a route in error (was: an ok row, the route as given)
        assert "Traceback" not in err
        (row,) = list(csv.DictReader(io.StringIO(out)))
        assert row["status"] == "error" and row["best_altitude_ft"] == ""
        assert "no candidate profile can be flown" in row["error"] and reason in row["error"]


def searched_machs(command: str, mach: str, tmp_path: Path) -> list[float]:
    """The Mach numbers `vnav optimize` (or `vnav batch --optimize`) searches for --mach."""
    if command == "optimize":
        code, out, err = run("optimize", E190, "--mach", mach, "--altitudes", "FL350", "-f", "json")
        assert code == 0, err
        (report,) = json.loads(out)
        return [float(m) for m in report["search"]["machs"]]
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,47000\n", encoding="utf-8"
    )
    code, out, err = run(
        "batch", routes, "--optimize", "--mach", mach, "--altitudes", "FL350", "--jobs", "1"
    )
    assert code == 0, err
    (row,) = list(csv.DictReader(io.StringIO(out)))
    return [float(row["best_mach"])]


@pytest.mark.parametrize(
    ("mach", "plain"),
    [
        ("M0.78", "0.78"),
        ("M.78", "0.78"),
        ("m0.78", "0.78"),
        (" M 0.78 ", "0.78"),
        ("M0.76-M0.80", "0.76-0.80"),
        ("M0.76-0.80", "0.76-0.80"),
        ("0.76-M0.80", "0.76-0.80"),
        (".76-.80", "0.76-0.80"),
        ("M.76 - M.80", "0.76-0.80"),
    ],
)
def test_mach_is_read_with_or_without_the_m_pilots_write(mach: str, plain: str) -> None:
    # M0.78 and M0.72-M0.82 (the way vnav itself prints a Mach) were refused as malformed.
    code, out, err = run("optimize", E190, "--mach", mach, *QUICK[2:], "-f", "json")
    assert code == 0, err
    (report,) = json.loads(out)
    code, want, err = run("optimize", E190, "--mach", plain, *QUICK[2:], "-f", "json")
    assert code == 0, err
    assert report["search"]["machs"] == json.loads(want)[0]["search"]["machs"]


@pytest.mark.parametrize("command", ["optimize", "batch"])
def test_every_command_with_mach_reads_the_m(command: str, tmp_path: Path) -> None:
    assert searched_machs(command, "M0.78", tmp_path) == [0.78]


MACH_FORMS = (
    "expected LOW-HIGH Mach numbers, each with or without M (M0.72, 0.72 or .72), e.g. "
    "0.72-0.82 or M0.72-M0.82 (one Mach number: M0.78)"
)


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        ("M78", f"'M78': M78 has no decimal point (Mach 0.78 is M0.78, 0.78 or .78); {MACH_FORMS}"),
        ("78", f"'78': 78 has no decimal point (Mach 0.78 is M0.78, 0.78 or .78); {MACH_FORMS}"),
        ("0.72-M82", "'0.72-M82': M82 has no decimal point"),
        ("-M0.78", f"'-M0.78': a Mach number is not negative; {MACH_FORMS}"),
        ("MM0.78", f"'MM0.78': {MACH_FORMS}"),
        ("Mach 0.78", f"'Mach 0.78': {MACH_FORMS}"),
        ("0,78", f"'0,78': {MACH_FORMS}"),
        ("M0.78-", f"'M0.78-': {MACH_FORMS}"),
        ("M0.72-M0.82-M0.9", f"'M0.72-M0.82-M0.9': {MACH_FORMS}"),
        ("M0.82-M0.72", "'M0.82-M0.72': the highest Mach is below the lowest (M0.72 < M0.82); "),
        ("M0.2-M0.8", "'M0.2-M0.8': Mach 0.2 is outside 0.4..0.99"),
    ],
)
@pytest.mark.parametrize("command", ["optimize", "batch"])
def test_a_malformed_mach_names_the_option_and_the_forms(
    command: str, value: str, expected: str, tmp_path: Path
) -> None:
    first = E190 if command == "optimize" else tmp_path / "routes.csv"
    if command == "batch":
        first.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,47000\n")
    extra = ("--optimize",) if command == "batch" else ()
    code, out, err = run(command, first, *extra, "--mach", value)
    assert code == 2 and out == ""
    line = error_line(err)
    assert "'--mach'" in line and expected in line, line


def test_a_grid_no_cell_of_which_is_flown_gives_the_plan_as_given_and_says_so() -> None:
    """--altitudes FL410 on the E190 at 47 t: every cell is too heavy to climb at 300 ft/min at
    its TOC (left out after costing, not beyond the aircraft's limits): the plan's own profile
    is the optimum, said to be the plan as given, with the cells left out counted."""
    code, out, err = run("optimize", E190, "--altitudes", "FL410", "--steps", "none")
    assert code == 0, err
    assert "best FL350 M0.78, no step climbs (the plan as given)" in out
    assert "11 left out: 11 less than 300 ft/min of climb at the top of climb" in out


def test_a_plan_no_profile_can_fly_says_why_not_to_widen_the_grid(tmp_path: Path) -> None:
    """An E190 at 28.5 t from CYUL to CYVR runs out of fuel whatever its altitude or Mach: the
    error gives the engine's reason, and says the plan as given fails too, rather than advise
    a wider grid (found by a hostile-input review: '122 the PDB cannot fly it; ...; widen
    --altitudes or --mach', where `vnav cost` names the OEW). In a batch, the row's error says
    the same."""
    plan = tmp_path / "light.yaml"
    plan.write_text(
        "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 28500\n", encoding="utf-8"
    )
    code, out, err = run("optimize", plan, *QUICK)
    assert code == 2 and out == ""
    line = error_line(err)
    assert "the PDB cannot fly it: the weight falls to " in line, line
    assert "below the aircraft's OEW 27753 kg" in line and "kg of fuel short" in line, line
    assert line.endswith("; nor can the plan as given") and "widen" not in line, line
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,28500\n", "utf-8")
    code, out, err = run("batch", routes, "--optimize", *QUICK, "--jobs", "1")
    (row,) = list(csv.DictReader(io.StringIO(out)))
    assert code == 1 and row["status"] == "error", err
    assert "OEW 27753 kg" in row["error"] and row["error"].endswith("nor can the plan as given")


def test_a_plan_as_given_that_fails_keeps_the_advice_when_the_grid_left_out_the_rest(
    tmp_path: Path,
) -> None:
    """The plan as given (M0.5 into a 300 kt wind: no ground speed) cannot be flown, but the
    grid's every pair was left out above VMO before costing: a wider grid may well fly, so the
    advice stays (found by a review: 1588dd1 dropped it whenever the plan as given failed)."""
    plan = tmp_path / "jet.yaml"
    plan.write_text(
        "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 47000\n"
        "cruise_altitude_ft: 35000\ncruise_mach: 0.5\nwind:\n"
        "  - {altitude_ft: 20000, speed_kt: 0, from_deg: 270}\n"
        "  - {altitude_ft: 35000, speed_kt: 300, from_deg: 270}\n",
        encoding="utf-8",
    )
    code, out, err = run("optimize", plan, "--altitudes", "FL100-FL200", "--mach", "0.82",
                         "--steps", "none")  # fmt: skip
    assert code == 2 and out == ""
    line = error_line(err)
    assert "11 Mach above VMO at this altitude (VMO 320 kt)" in line, line
    assert line.endswith("; widen --altitudes or --mach"), line


def test_an_altitude_far_too_large_is_not_shown_as_the_floats_digits() -> None:
    """`--altitudes 99999999999999999999999` said `99999999999999991611392 ft is outside`
    (found by a hostile-input sweep)."""
    from vnav_cli.planning.limits import altitude_problem

    assert altitude_problem(1e23) == "1e+23 ft is outside 3,000..60,000 ft"
    assert altitude_problem(61000.0) == "61000 ft is outside 3,000..60,000 ft"
