"""`vnav check` through CliRunner: the committed baseline, moves, added and removed plans."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest
import yaml
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
FLIGHTPLANS = ROOT / "flightplans"
BASELINE = FLIGHTPLANS / "baseline.yml"
E190 = FLIGHTPLANS / "e190-cyul-cyvr-4.yaml"
A320 = FLIGHTPLANS / "a320-lfpg-lemd-steps.yaml"


def run(*args: object) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


def test_the_committed_baseline_is_what_update_writes(tmp_path: Path, update_golden: bool) -> None:
    target = BASELINE if update_golden else tmp_path / "baseline.yml"
    plans = sorted(FLIGHTPLANS.glob("*.yaml"))
    code, out, _ = run("check", *plans, "--baseline", target, "--update")
    assert code == 0 and out.endswith(f"{target}: written, {len(plans)} plans\n")
    assert target.read_bytes() == BASELINE.read_bytes(), (
        "the sample flights no longer cost what flightplans/baseline.yml says; if the change is "
        "intended, run `python -m pytest --update-golden` (or vnav check --update) and commit it"
    )


def test_the_sample_flights_match_the_committed_baseline() -> None:
    plans = sorted(FLIGHTPLANS.glob("*.yaml"))
    code, out, err = run("check", *plans, "--baseline", BASELINE)
    assert code == 0, out + err
    assert out == f"{BASELINE}: {len(plans)} plans, every figure as in the baseline\n"
    # A glob that also matches the baseline itself: the baseline is not taken for a plan.
    code, out, _ = run("check", *sorted(FLIGHTPLANS.glob("*.y*ml")), "--baseline", BASELINE)
    assert code == 0, out


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    """Two plans and their baseline (.yml, so that a glob of the plans, *.yaml, leaves it out)."""
    for plan in (E190, A320):
        shutil.copy(plan, tmp_path / plan.name)
    code, _, err = run("check", tmp_path / E190.name, tmp_path / A320.name, "--baseline",
                       tmp_path / "baseline.yml", "--update")  # fmt: skip
    assert code == 0, err
    return tmp_path


def check(folder: Path, *extra: object, baseline: str = "baseline.yml") -> tuple[int, str, str]:
    return run("check", *sorted(folder.glob("*.yaml")), "--baseline", folder / baseline, *extra)


def edit_baseline(folder: Path, edit: object) -> None:
    path = folder / "baseline.yml"
    doc = yaml.safe_load(path.read_text())
    edit(doc)  # type: ignore[operator]
    path.write_text(yaml.safe_dump(doc))


def test_update_is_stable_sorted_and_readable(folder: Path) -> None:
    text = (folder / "baseline.yml").read_text()
    code, _, _ = check(folder, "--update")
    assert code == 0 and (folder / "baseline.yml").read_text() == text
    doc = yaml.safe_load(text)
    assert doc["format"] == "vnav-baseline/1"
    assert list(doc["plans"]) == sorted([E190.name, A320.name])
    entry = doc["plans"][A320.name]
    assert list(entry) == ["aircraft", "phases", "totals"]
    assert list(entry["totals"]) == sorted(entry["totals"])
    assert set(entry["totals"]) == {"fuel_kg", "time_min", "cost_kg", "distance_nm", "toc_nm",
                                    "tod_nm"}  # fmt: skip
    names = [p["phase"] for p in entry["phases"]]
    assert names[names.index("step_climb") - 1 : names.index("step_climb") + 2] == [
        "cruise", "step_climb", "cruise"
    ]  # fmt: skip
    # One line per phase: a moved phase is one line of the diff.
    assert re.search(r"^    - \{cost_kg: [\d.]+, distance_nm: [\d.]+, fuel_kg: [\d.]+, "
                     r"phase: climb_ias_250, time_min: [\d.]+\}$", text, re.M)  # fmt: skip


def test_json_baseline(folder: Path) -> None:
    code, _, _ = check(folder, "--update", baseline="baseline.json")
    assert code == 0
    text = (folder / "baseline.json").read_text()
    doc = json.loads(text)
    assert doc["plans"][E190.name]["aircraft"] == "E190"
    assert text == json.dumps(doc, indent=2, sort_keys=True) + "\n"
    assert check(folder, baseline="baseline.json")[0] == 0


def test_a_figure_moved_beyond_tolerance_fails_with_a_table(folder: Path) -> None:
    def move(doc: dict) -> None:
        totals = doc["plans"][E190.name]["totals"]
        totals["fuel_kg"] = round(totals["fuel_kg"] * 0.99, 2)  # now 1 % above it

    edit_baseline(folder, move)
    code, out, err = check(folder)
    assert code == 1 and err == ""
    row = next(line for line in out.splitlines() if line.startswith(E190.name))
    assert re.search(r"total\s+fuel_kg\s+[\d.]+\s+[\d.]+\s+\+[\d.]+\s+\+1\.01 %\s+beyond tolerance",
                     row), row  # fmt: skip
    assert out.splitlines()[-1].startswith(
        f"{folder / 'baseline.yml'}: 1 difference beyond tolerance (--rtol 0.1 %) in 1 of 2"
    )
    assert check(folder, "--rtol", "2")[0] == 0
    code, out, _ = check(folder, "--update")
    assert code == 0 and "was beyond tolerance" in out
    assert check(folder)[0] == 0


def test_moves_within_tolerance_and_the_absolute_floor_pass(folder: Path) -> None:
    def move(doc: dict) -> None:
        entry = doc["plans"][E190.name]
        entry["totals"]["fuel_kg"] = round(entry["totals"]["fuel_kg"] * 0.9995, 2)  # 0.05 %
        entry["phases"][0]["fuel_kg"] = 0.0  # was a few hundred kg: beyond
        entry["phases"][1]["time_min"] += 0.01  # at the 0.01 min floor of a short phase

    edit_baseline(folder, move)
    code, out, _ = check(folder)
    assert code == 1
    lines = out.splitlines()
    assert any("total" in line and "within tolerance" in line for line in lines)
    assert any("climb_ias_250" in line and "beyond tolerance" in line for line in lines)
    assert any("acceleration" in line and "within tolerance" in line for line in lines)


def test_a_plan_added_or_removed_is_a_difference(folder: Path) -> None:
    shutil.copy(FLIGHTPLANS / "e190-klax-kmsp-1.yaml", folder / "e190-klax-kmsp-1.yaml")
    code, out, _ = check(folder)
    assert code == 1 and re.search(r"e190-klax-kmsp-1\.yaml .* plan not in the baseline", out)
    code, out, _ = check(folder, "--update")
    assert code == 0 and "plan added" in out
    (folder / A320.name).unlink()
    code, out, _ = check(folder)
    assert code == 1 and re.search(
        rf"{re.escape(A320.name)} .* plan in the baseline, not given", out
    )
    code, out, _ = check(folder, "--update")
    assert code == 0 and "plan removed" in out
    assert A320.name not in (folder / "baseline.yml").read_text()
    assert check(folder)[0] == 0


def test_a_phase_that_appears_or_disappears_is_a_difference(folder: Path) -> None:
    def drop_step(doc: dict) -> None:
        phases = doc["plans"][A320.name]["phases"]
        doc["plans"][A320.name]["phases"] = [p for p in phases if p["phase"] != "step_climb"]
        doc["plans"][E190.name]["phases"].append({**phases[0], "phase": "step_climb"})

    edit_baseline(folder, drop_step)
    code, out, _ = check(folder)
    assert code == 1
    assert re.search(rf"{re.escape(A320.name)}\s+step_climb\s+.*phase not in the baseline", out)
    assert re.search(rf"{re.escape(E190.name)}\s+step_climb\s+.*phase no longer flown", out)


def test_other_aircraft_is_a_difference(folder: Path) -> None:
    edit_baseline(folder, lambda doc: doc["plans"][E190.name].update(aircraft="B738"))
    code, out, _ = check(folder)
    assert code == 1 and re.search(r"aircraft\s+B738\s+E190\s+.*other aircraft", out)


def test_a_missing_or_broken_baseline(folder: Path) -> None:
    code, out, err = check(folder, baseline="none.yml")
    assert code == 2 and out == ""
    assert (
        err
        == f"Error: {folder / 'none.yml'}: no such baseline; write it with --update and commit it\n"
    )
    for text, reason in [
        ("plans: [1\n", "none.yml:2: not valid YAML"),
        ("format: vnav-baseline/1\nplans: []\n", "plans: expected a mapping"),
        ("format: vnav-baseline/9\nplans: {}\n", "format: expected vnav-baseline/1"),
        ("a: &a 1\nb: *a\n",
         "none.yml:1: YAML anchors and aliases (&name, *name) are not allowed in a baseline"),
        ("x: " + "[" * 100 + "]" * 100, "nested too deeply"),
        ("format: vnav-baseline/1\nplans:\n  p.yaml: {aircraft: E190, totals: {}, phases: []}\n",
         "plans.p.yaml.totals: expected exactly fuel_kg"),
    ]:  # fmt: skip
        (folder / "none.yml").write_text(text)
        code, out, err = check(folder, baseline="none.yml")
        assert code == 2 and out == "" and len(err.splitlines()) == 1, err
        assert reason in err and "Traceback" not in err, err
    (folder / "none.json").write_text('{"format": "vnav-baseline/1", "plans": NaN}')
    code, _, err = check(folder, baseline="none.json")
    assert code == 2 and "NaN is not a number a baseline holds" in err
    # (a review found 1e-400 read as 0 in a JSON baseline: 'baseline 0.00 ... beyond tolerance')
    (folder / "none.json").write_text('{"format": "vnav-baseline/1", "plans": {"a": 1e-400}}')
    code, _, err = check(folder, baseline="none.json")
    assert code == 2 and len(err.splitlines()) == 1, err
    assert "1e-400 is smaller than any number vnav can hold" in err, err
    # --update writes a broken baseline afresh.
    code, _, _ = check(folder, "--update", baseline="none.yml")
    assert code == 0 and check(folder, baseline="none.yml")[0] == 0


def test_bad_invocations_exit_2(folder: Path) -> None:
    code, _, err = run("check", E190, "--baseline", folder / "baseline.txt")
    assert code == 2 and "must end in .yaml, .yml, .json" in err
    assert run("check", "-", "--baseline", folder / "b.yaml")[0] == 2
    (folder / "sub").mkdir()
    shutil.copy(E190, folder / "sub" / E190.name)
    code, _, err = run("check", E190, folder / "sub" / E190.name, "--baseline", folder / "b.yaml")
    assert code == 2 and "have the same file name" in err
    assert run("check", E190, "--baseline", folder / "b.yaml", "--rtol", "-1")[0] == 2
    assert run("check", E190)[0] == 2


def test_help_has_an_example() -> None:
    code, out, _ = run("check", "--help")
    assert code == 0 and "Examples:" in out
    assert "vnav check flightplans/*.yaml --baseline flightplans/baseline.yml" in out
    assert "--rtol PCT" in out and "--update" in out


def test_update_with_some_plans_left_off_is_refused_before_writing(folder: Path) -> None:
    """`vnav check one.yaml --update` rewrote the baseline with that plan alone, dropping every
    other (each listed as 'plan removed', after the fact): a plan of the baseline whose file
    is still beside the plans given is now a usage error, and the baseline is not touched. A
    plan whose file was deleted is still dropped (test_a_plan_added_or_removed_...)."""
    baseline = folder / "baseline.yml"
    before = baseline.read_bytes()
    code, _, err = run("check", str(folder / E190.name), "--baseline", str(baseline), "--update")
    assert code == 2 and "Traceback" not in err
    assert f"--update would drop 1 plan of {baseline} whose file is there but not given" in err
    assert A320.name in err
    assert baseline.read_bytes() == before


@pytest.mark.parametrize(
    "flaw",
    ["a key given twice", "a figure mistyped", "cut short", "as JSON, a key given twice"],
)
def test_update_over_a_baseline_that_cannot_be_read_drops_no_plan_it_names(
    folder: Path, flaw: str
) -> None:
    """A baseline with a flaw (a key given twice, a figure that is text, a file cut short) was
    read as empty by --update, which then wrote the plans given alone, dropping every other
    plan it held without a word (found by a hostile-input review). The plans its text names
    whose files are there are now kept as a readable baseline's are: refused before writing;
    given them all, it is rewritten afresh."""
    baseline = folder / "baseline.yml"
    text = baseline.read_text(encoding="utf-8")
    if flaw.startswith("as JSON"):
        baseline = folder / "baseline.json"
        assert (
            run("check", *sorted(folder.glob("*.yaml")), "--baseline", baseline, "--update")[0] == 0
        )
        text = baseline.read_text(encoding="utf-8")
        text = text.replace('"cost_kg": ', '"cost_kg": 1, "cost_kg": ', 1)
    elif flaw == "a key given twice":
        text = re.sub(r"^( +)cost_kg: ", r"\1cost_kg: 1\n\1cost_kg: ", text, count=1, flags=re.M)
    elif flaw == "a figure mistyped":
        text = re.sub(r"(fuel_kg: )[0-9.]+", r"\1 12,345.6x", text, count=1)
    else:
        text = text[: len(text) // 2]
    baseline.write_text(text, encoding="utf-8")
    before = baseline.read_bytes()
    code, _, err = run("check", folder / E190.name, "--baseline", baseline, "--update")
    assert code == 2 and "Traceback" not in err, err
    assert f"--update would drop 1 plan of {baseline} whose file is there but not given" in err
    assert A320.name in err and "it cannot be read" in err
    assert baseline.read_bytes() == before
    code, out, err = run(
        "check", *sorted(folder.glob("*.yaml")), "--baseline", baseline, "--update"
    )
    assert code == 0 and "written, 2 plans" in out, err
    assert check(folder, baseline=baseline.name)[0] == 0


def test_update_over_an_unreadable_baseline_keeps_plans_of_any_name(tmp_path: Path) -> None:
    """The plans an unreadable baseline names are found by their names as YAML and JSON write
    them as keys, whatever a plan file's name ends in: p.txt, noext, "#it's.yaml" (quoted
    '#it''s.yaml'), q"b.yaml (JSON's "q\\"b.yaml") were dropped without a word (a review)."""
    names = ["a.yaml", "p.txt", "noext", "#it's.yaml", 'q"b.yaml']
    for name in names:
        shutil.copy(E190, tmp_path / name)
    for baseline in (tmp_path / "b.yml", tmp_path / "b.json"):
        given = [tmp_path / n for n in names]
        assert run("check", *given, "--baseline", baseline, "--update")[0] == 0
        text = baseline.read_text(encoding="utf-8")
        # a key given twice: the first plan's aircraft
        twice = r"\1, \1" if baseline.suffix == ".json" else r"\1\n    \1"
        broken = re.sub(r'("?aircraft"?: ?"?E190"?)', twice, text, count=1)
        assert broken != text
        baseline.write_text(broken, encoding="utf-8")
        before = baseline.read_bytes()
        code, _, err = run("check", tmp_path / "a.yaml", "--baseline", baseline, "--update")
        assert code == 2 and "would drop 4 plans" in err, err
        for name in names[1:]:
            assert name in err
        assert "rewrite it with --update" not in err  # (what is refused)
        assert baseline.read_bytes() == before


def test_a_device_given_as_a_plan_is_called_a_device(folder: Path) -> None:
    """`vnav check /dev/null` was refused as '/dev/null (a pipe)' (a hostile-input review)."""
    code, _, err = run("check", "/dev/null", "--baseline", folder / "baseline.yml")
    assert code == 2 and "/dev/null (a device): check reads plan files" in err


def test_a_fuel_plans_figures_are_checked(tmp_path: Path) -> None:
    """A plan with zfw_kg's fuel plan is in its baseline entry: a taxi fuel of 900 kg for 167
    moved the block fuel by 733 kg and the check said 'every figure as in the baseline', as it
    held the 2,000 ft to 2,000 ft figures alone (found by a hostile-input review). A baseline
    written before (no fuel_plan:) is a difference to review, as a phase added is."""
    plan = tmp_path / "fp.yaml"
    shutil.copy(FLIGHTPLANS / "a320-lfpg-lemd-fuel-plan.yaml", plan)
    baseline = tmp_path / "baseline.yml"
    assert run("check", plan, "--baseline", baseline, "--update")[0] == 0
    written = yaml.safe_load(baseline.read_text(encoding="utf-8"))
    assert set(written["plans"]["fp.yaml"]["fuel_plan"]) == {
        "taxi_kg", "trip_kg", "contingency_kg", "alternate_kg", "final_reserve_kg", "extra_kg",
        "block_kg", "tow_kg", "lw_kg",
    }  # fmt: skip
    text = re.sub(r"(?m)^taxi_kg:.*\n", "", plan.read_text(encoding="utf-8"))
    plan.write_text(text + "taxi_kg: 900\n", encoding="utf-8")
    code, out, _ = run("check", plan, "--baseline", baseline)
    assert code == 1
    assert re.search(r"fuel plan +taxi_kg +166\.90 +900\.00 .*beyond tolerance", out), out
    assert re.search(r"fuel plan +block_kg .*beyond tolerance", out), out
    del written["plans"]["fp.yaml"]["fuel_plan"]  # a baseline of an earlier vnav
    baseline.write_text(yaml.safe_dump(written), encoding="utf-8")
    code, out, _ = run("check", plan, "--baseline", baseline)
    assert code == 1 and "fuel plan not in the baseline" in out
    code, out, _ = run("check", plan, "--baseline", baseline, "--update")
    assert code == 0 and "fuel plan added" in out
