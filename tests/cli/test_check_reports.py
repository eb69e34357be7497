"""`vnav check --format json|junit`: reports a CI system shows, one testcase per plan."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from xml.etree import ElementTree

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
E190 = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
A320 = ROOT / "flightplans" / "a320-lfpg-lemd-steps.yaml"


def run(*args: object) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture
def moved(tmp_path: Path) -> tuple[list[Path], Path]:
    """Two plans and their baseline, then the A320's descent IAS lowered: its figures move."""
    plans = [Path(shutil.copy(p, tmp_path)) for p in (E190, A320)]
    baseline = tmp_path / "baseline.yml"
    assert run("check", *plans, "--baseline", baseline, "--update")[0] == 0
    text = plans[1].read_text(encoding="utf-8")
    assert "descent_ias_kt: 290" in text
    plans[1].write_text(text.replace("descent_ias_kt: 290", "descent_ias_kt: 280"), "utf-8")
    return plans, baseline


def test_junit_has_one_testcase_per_plan_and_fails_the_moved_one(
    moved: tuple[list[Path], Path], tmp_path: Path
) -> None:
    plans, baseline = moved
    report = tmp_path / "report.xml"
    code, out, err = run("check", *plans, "--baseline", baseline, "--format", "junit", "-o", report)
    assert code == 1 and out == "", err
    suite = ElementTree.parse(report).getroot().find("testsuite")
    assert suite is not None
    assert (suite.get("tests"), suite.get("failures")) == ("2", "1")
    cases = {c.get("name"): c for c in suite.iter("testcase")}
    assert set(cases) == {"e190-cyul-cyvr-4.yaml", "a320-lfpg-lemd-steps.yaml"}
    assert cases["e190-cyul-cyvr-4.yaml"].find("failure") is None
    failure = cases["a320-lfpg-lemd-steps.yaml"].find("failure")
    assert failure is not None and failure.text is not None
    assert failure.get("message") == "20 differences: beyond tolerance (--rtol 0.1 %)"
    # the moved figures, baseline -> now, as the table shows them
    assert any(
        line.startswith("total time_min: ") and "+0.51 %" in line
        for line in failure.text.splitlines()
    ), failure.text


def test_json_lists_every_plan_with_its_differences(moved: tuple[list[Path], Path]) -> None:
    plans, baseline = moved
    code, out, _ = run("check", *plans, "--baseline", baseline, "--format", "json")
    assert code == 1
    doc = json.loads(out)
    status = {p["plan"]: p["status"] for p in doc["plans"]}
    assert status == {"a320-lfpg-lemd-steps.yaml": "failed", "e190-cyul-cyvr-4.yaml": "ok"}
    assert doc["failures"] == 1 and doc["rtol_pct"] == 0.1
    total_fuel = next(
        d
        for d in doc["plans"][0]["differences"]
        if (d["phase"], d["figure"]) == ("total", "fuel_kg")
    )
    assert total_fuel["fails"] and total_fuel["change"] == pytest.approx(
        total_fuel["now"] - total_fuel["baseline"], abs=0.011
    )


def test_reports_of_an_unchanged_check_pass(moved: tuple[list[Path], Path]) -> None:
    plans, baseline = moved
    code, out, _ = run("check", plans[0], "--baseline", baseline, "--format", "junit")
    assert code == 1  # the A320 is in the baseline and not given: removed, a failure
    code, out, _ = run(
        "check", plans[0], "--baseline", baseline, "--format", "junit", "--rtol", "100"
    )
    assert code == 1 and "plan in the baseline, not given" in out
    assert run("check", *plans, "--baseline", baseline, "--update")[0] == 0
    code, out, _ = run("check", *plans, "--baseline", baseline, "--format", "json")
    assert code == 0 and {p["status"] for p in json.loads(out)["plans"]} == {"ok"}


def test_report_formats_are_not_for_update(moved: tuple[list[Path], Path]) -> None:
    plans, baseline = moved
    code, _, err = run("check", *plans, "--baseline", baseline, "--update", "--format", "json")
    assert code == 2 and "--update writes the baseline" in err


def test_output_is_for_a_report(moved: tuple[list[Path], Path], tmp_path: Path) -> None:
    plans, baseline = moved
    code, _, err = run("check", *plans, "--baseline", baseline, "-o", tmp_path / "r.txt")
    assert code == 2 and "-o writes a JSON or JUnit report: give --format json or junit" in err
    assert not (tmp_path / "r.txt").exists()


def test_output_takes_the_report_its_name_says(
    moved: tuple[list[Path], Path], tmp_path: Path
) -> None:
    """-o r.json without --format was refused ('-o writes a --format json or junit report'),
    while vnav cost -o takes the format from the name (found by a hostile-input review)."""
    plans, baseline = moved
    for name, start in (("r.json", "{"), ("r.xml", "<?xml")):
        code, _, err = run("check", *plans, "--baseline", baseline, "-o", tmp_path / name)
        assert code == 1 and "Traceback" not in err, err  # (the figures moved)
        assert (tmp_path / name).read_text(encoding="utf-8").startswith(start)
    code, _, err = run(
        "check", *plans, "--baseline", baseline, "--update", "-o", tmp_path / "u.json"
    )
    assert code == 2 and "-o writes a check's report; --update writes the baseline" in err
    # a --format given is written as given, whatever the name (as before)
    code, _, err = run(
        "check", *plans, "--baseline", baseline, "-f", "junit", "-o", tmp_path / "j.json"
    )
    assert code == 1 and (tmp_path / "j.json").read_text(encoding="utf-8").startswith("<?xml"), err


def test_junit_of_a_plan_whose_file_name_holds_a_control_character_is_well_formed(
    tmp_path: Path,
) -> None:
    """A plan named `a\\x01b.yaml` gave a report no XML parser reads (a CI's test reporter
    failed on it): XML 1.0 has no \\x01, not even escaped. Its name is shown escaped."""
    plan = Path(shutil.copy(E190, tmp_path / "a\x01b.yaml"))
    baseline = tmp_path / "base\x1bline.yml"
    assert run("check", plan, "--baseline", baseline, "--update")[0] == 0
    report = tmp_path / "report.xml"
    code, _, err = run("check", plan, "--baseline", baseline, "--format", "junit", "-o", report)
    assert code == 0, err
    suite = ElementTree.parse(report).getroot().find("testsuite")
    assert suite is not None
    assert [c.get("name") for c in suite.iter("testcase")] == ["a\\x01b.yaml"]
    assert suite.get("name") == f"vnav check {tmp_path}/base\\x1bline.yml"


def test_the_table_shows_a_plan_file_name_escaped(tmp_path: Path) -> None:
    """The table printed `a\\x01b.yaml` raw: a control character in a terminal, and columns
    out of line."""
    plan = Path(shutil.copy(E190, tmp_path / "a\x01b.yaml"))
    baseline = tmp_path / "baseline.yml"
    assert run("check", plan, "--baseline", baseline, "--update")[0] == 0
    plan.write_text(plan.read_text(encoding="utf-8").replace("47000", "47100"), "utf-8")
    code, out, err = run("check", plan, "--baseline", baseline)
    assert code == 1, err
    assert "\x01" not in out
    assert out.splitlines()[2].startswith("a\\x01b.yaml  total")
