"""The optimizer's options as a hostile-input sweep found them (session 20): a Mach number
silently rounded, options silently dropped, messages that blamed an option the user never
typed, route files of JSON read as CSV, the schema allowing what the checker refuses."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
E190 = str(ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml")
ONE_CELL = ["--altitudes", "FL350", "--mach", "0.78", "--steps", "none"]


def run(*args: object, env: dict[str, str] | None = None) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args], env=env)
    return result.exit_code, result.stdout, result.stderr


@pytest.mark.parametrize(
    ("mach", "end"),
    [("0.8200001", "0.8200001"), ("0.76-0.8200001", "0.8200001"), ("0.78001", "0.78001")],
)
def test_a_mach_of_more_than_four_decimals_is_refused_not_rounded(mach: str, end: str) -> None:
    """The grid's Mach numbers are rounded to 1e-4: --mach 0.8200001 (above the E190's MMO)
    was searched as M0.82, and 0.78001 met 'is not 0.78001 + a whole number of --mach-step'."""
    code, out, err = run("optimize", E190, "--altitudes", "FL350", "--mach", mach)
    assert (code, out) == (2, "")
    assert f"{end} has more than 4 decimals" in err and "Traceback" not in err
    code, _, err = run("optimize", E190, "--altitudes", "FL350", "--mach-step", "0.00125")
    assert code == 2 and "0.00125 has more than 4 decimals" in err
    code, out, _ = run(
        "optimize",
        E190,
        "--altitudes",
        "FL350",
        "--mach",
        "0.7825",
        "--steps",
        "none",
        "-f",
        "json",
    )
    assert code == 0 and json.loads(out)[0]["search"]["machs"] == [0.7825]


def test_an_option_of_optimize_from_its_variable_is_refused_without_optimize(
    tmp_path: Path,
) -> None:
    """VNAV_BATCH_CI=1800 without --optimize was dropped without a word (--ci on the command
    line was refused)."""
    routes = tmp_path / "r.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n")
    for variable in ("VNAV_BATCH_CI", "VNAV_BATCH_ALTITUDES"):
        value = "1800" if variable.endswith("CI") else "FL330-FL350"
        code, out, err = run("batch", routes, "-q", env={variable: value})
        assert (code, out) == (2, "")
        assert f"(from {variable}) is an option of --optimize" in err
    code, _, err = run("batch", routes, "-q", "--ci", "1800")
    assert code == 2 and "Error: --ci is an option of --optimize" in err


@pytest.mark.parametrize(
    "extra",
    [["--min-step-nm", "50"], ["--step-every-nm", "50"], ["--every-step-point"]],
)
def test_a_step_option_with_steps_none_is_refused(extra: list[str], tmp_path: Path) -> None:
    """--steps none --min-step-nm 50 optimised with no step climbs, the option ignored."""
    code, out, err = run("optimize", E190, *ONE_CELL, *extra)
    assert (code, out) == (2, "")
    assert f"{extra[0]} is an option of the step climbs, which --steps none leaves out" in err
    routes = tmp_path / "r.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n")
    code, _, err = run("batch", routes, "--optimize", *ONE_CELL, *extra)
    assert code == 2 and "which --steps none leaves out" in err
    env = {"VNAV_OPTIMIZE_STEPS": "none"}
    code, _, err = run("optimize", E190, "--altitudes", "FL350", "--mach", "0.78", *extra, env=env)
    assert code == 2 and "--steps none (from VNAV_OPTIMIZE_STEPS) leaves out" in err


def test_a_cost_index_out_of_range_is_shown_as_given() -> None:
    """'60000 is outside 0..60000 kg/h' for --ci 60000.0001."""
    code, _, err = run("optimize", E190, *ONE_CELL, "--ci", "60000.0001")
    assert code == 2 and "60000.0001 is outside 0..60000 kg/h" in err


def test_grid_errors_name_the_variable_the_option_came_from() -> None:
    """`--mach 0.765-0.78: ...` and `--altitudes FL450-FL500: ...` blamed options the user
    never typed: the values came from VNAV_OPTIMIZE_MACH and VNAV_OPTIMIZE_ALTITUDES."""
    code, _, err = run(
        "optimize", E190, "--altitudes", "FL350", env={"VNAV_OPTIMIZE_MACH": "0.765-0.78"}
    )
    assert code == 2 and "--mach 0.765-0.78 (from VNAV_OPTIMIZE_MACH): 0.78 is not" in err
    env = {"VNAV_OPTIMIZE_ALTITUDES": "FL450-FL500"}
    code, _, err = run("optimize", E190, "--mach", "0.78", env=env)
    assert code == 2
    assert "--altitudes FL450-FL500 (from VNAV_OPTIMIZE_ALTITUDES): every altitude is above" in err
    code, _, err = run("optimize", E190, "--mach", "0.78", "--altitudes", "FL450-FL500")
    assert code == 2 and "--altitudes FL450-FL500: every altitude" in err and "from" not in err
    # a plan value given by a variable: its message names the variable too
    code, _, err = run("cost", E190, env={"VNAV_COST_WEIGHT_KG": "abc"})
    assert code == 2 and "Error: --weight-kg abc (from VNAV_COST_WEIGHT_KG): weight_kg:" in err
    code, _, err = run("cost", E190, env={"VNAV_COST_SET": "weight_kg=abc"})
    assert code == 2 and "Error: --set weight_kg=abc (from VNAV_COST_SET): weight_kg:" in err


def test_json_and_json_lines_route_files_are_read_as_lists_of_plans(tmp_path: Path) -> None:
    """A route file named .json was read as CSV ('cannot read the CSV header: a cell goes on
    after its closing "'), and .jsonl too ('unknown key {"row": 1')."""
    plans = [
        {"origin": "CYUL", "destination": "CYVR", "aircraft": "E190", "weight_kg": 45000},
        {"origin": "LFPG", "destination": "LEMD", "aircraft": "A320", "weight_kg": 65000},
    ]
    as_yaml = tmp_path / "r.yaml"
    as_yaml.write_text(json.dumps(plans))
    code, expected, err = run("batch", as_yaml, "-q")
    assert code == 0, err
    as_json = tmp_path / "r.json"
    as_json.write_text(json.dumps(plans, indent=2))
    assert run("batch", as_json, "-q")[:2] == (0, expected)
    lines = tmp_path / "r.jsonl"
    lines.write_text(f"{json.dumps(plans[0])}\n\n{json.dumps(plans[1])}\n")
    assert run("batch", lines, "-q")[:2] == (0, expected)
    # from standard input: a first character { is JSON Lines
    result = CliRunner().invoke(cli, ["batch", "-", "-q"], input=lines.read_text())
    assert result.exit_code == 0 and result.stdout == expected
    # a line that is not a plan is its route's error row, naming the line
    lines.write_text(f"{json.dumps(plans[0])}\n[1, 2]\n")
    code, out, _ = run("batch", lines, "-q")
    assert code == 1 and "r.jsonl:2: expected a flight-plan mapping" in out
    # a line that is no JSON is refused, naming it (the YAML reader named the file's end)
    lines.write_text(f'{json.dumps(plans[0])}\n{{"origin": "LFPG", "destination":\n\n')
    code, out, err = run("batch", lines, "-q")
    assert (code, out) == (2, "")
    assert "r.jsonl:2: not a line of JSON Lines: Expecting value at column 34" in err
    lines.write_text("[" * 100_000 + "\n")
    code, _, err = run("batch", lines, "-q")
    assert code == 2 and "r.jsonl:1: not a line of JSON Lines: nested too deep" in err
    # read as JSON means it, not as YAML would read the line: a character beyond U+FFFF that
    # JSON escapes as a surrogate pair is itself (YAML read two lone surrogates); a key given
    # twice, NaN and a number beyond a float are refused (JSON readers take them silently)
    lines.write_text(json.dumps({**plans[0], "name": "F\U0001f600\u2028x"}) + "\n")
    code, out, err = run("batch", lines, "-q", "-f", "json")
    assert code == 0, err
    assert json.loads(out)["name"] == "F\U0001f600\u2028x"
    for line, said in (
        ('{"origin": "CYUL", "origin": "LFPG"}', "origin: duplicate key; give each key once"),
        ('{"origin": "CYUL", "weight_kg": NaN}', "NaN is no JSON number"),
        ('{"origin": "CYUL", "weight_kg": 1e999}', "1e999 is beyond a float"),
    ):
        lines.write_text(f"{json.dumps(plans[0])}\n{line}\n")
        code, out, err = run("batch", lines, "-q")
        assert (code, out) == (2, "") and f"r.jsonl:2: {said}" in err, err
    # so does a JSON list's: the pair is one character, an escaped backslash before it kept
    name = "a\U0001f600 \\ud83d \\\U0001f600"
    as_json.write_text(json.dumps([{**plans[0], "name": name}]))
    code, out, err = run("batch", as_json, "-q", "-f", "json")
    assert code == 0 and json.loads(out)["name"] == name, err
    # a .json file of objects a line is JSON Lines (vnav batch -o x.json writes that); one
    # object over several lines is neither
    as_json.write_text(lines_text := f"{json.dumps(plans[0])}\n{json.dumps(plans[1])}\n")
    assert run("batch", as_json, "-q")[:2] == (0, expected), lines_text
    as_json.write_text(json.dumps(plans[0], indent=2))
    code, _, err = run("batch", as_json, "-q")
    assert code == 2 and "r.json:1: one JSON object over several lines" in err
    # the results vnav batch writes are no route file: each row names its first output key
    results = tmp_path / "out.jsonl"
    assert run("batch", as_yaml, "-q", "-o", results)[0] == 0
    code, out, _ = run("batch", results, "-q")
    assert code == 1 and "out.jsonl:1: row: unknown key 'row'" in out


def test_a_left_out_reason_gives_an_example_of_itself() -> None:
    """The semicircular reason's example was the engine's error of the plan as given (the
    weight falls below the OEW), an example of another reason."""
    code, out, err = run(
        "optimize", ROOT / "flightplans" / "a359-lfpg-kjfk.yaml", "--set", "weight_kg=185000",
        "--altitudes", "FL380-FL420", "--mach", "0.85", "--flight-levels", "semicircular",
        "-f", "json",
    )  # fmt: skip
    assert code in (0, 1), err
    left = {item["reason"]: item["example"] for item in json.loads(out)[0]["optima"][0]["left_out"]}
    assert left["not a semicircular flight level for the initial track"] == ""
    assert "below the aircraft's OEW" in left["the PDB cannot fly it"]


def test_the_schema_refuses_a_step_climb_at_the_origin() -> None:
    """The schema allowed step_climbs[].at_nm: 0 (minimum 0), which vnav refuses."""
    code, out, _ = run("schema", "plan")
    assert code == 0
    at_nm = json.loads(out)["properties"]["step_climbs"]["items"]["properties"]["at_nm"]
    assert at_nm["exclusiveMinimum"] == 0.0 and "minimum" not in at_nm


def test_json_route_files_that_yaml_would_misread(tmp_path: Path) -> None:
    """A review of the JSON route files: a tab-indented JSON list (jq --tab) and a line of a
    tab alone were 'malformed YAML'; U+0085 in a name became a space and U+2028 moved the lines
    after it down one; a DEL refused the file; NaN in a JSON list was the text 'NaN'."""
    plan = {"aircraft": "A320", "origin": "CYUL", "destination": "CYYZ", "weight_kg": 60000}
    routes = tmp_path / "r.json"
    name = "a\x85b\u2028c\x7fd"
    # (the characters raw in the file, as json.dumps(..., ensure_ascii=False) writes them)
    raw = json.dumps(
        [{**plan, "name": name}, {**plan, "weight_kg": 1}], indent="\t", ensure_ascii=False
    )
    routes.write_text(raw, encoding="utf-8")
    assert json.loads(routes.read_text(encoding="utf-8"))[0]["name"] == name
    code, out, err = run("batch", routes, "-q", "-f", "json")
    assert code == 1, err
    first, second = (json.loads(line) for line in out.splitlines())
    assert first["name"] == name and first["status"] == "ok"
    # (the second route's weight_kg is on line 13 of the file)
    assert second["error"].endswith("r.json:13: weight_kg: 1 is below the aircraft's OEW 42600 kg")
    lines = tmp_path / "r.jsonl"
    lines.write_text(f"{json.dumps({**plan, 'name': 'a'})}\n\t\n{json.dumps(plan)}\n")
    code, out, err = run("batch", lines, "-q")
    assert code == 0, err
    routes.write_text(f'[{json.dumps(plan)[:-1]}, "name": NaN}}]')
    code, out, err = run("batch", routes, "-q")
    assert (code, out) == (2, "") and "r.json:1: NaN is no JSON number" in err
    # the line of what strict JSON refuses in a list over many lines (json's hooks see no
    # lines: the file alone was named, left undone last session)
    body = json.dumps([plan, plan], indent=2).splitlines()
    for k, line in enumerate(body):
        if '"weight_kg"' in line and k > len(body) // 2:
            body.insert(k, '    "origin": "KJFK",')  # (before the second plan's weight)
            break
    routes.write_text("\n".join(body), encoding="utf-8")
    code, out, err = run("batch", routes, "-q")
    assert (code, out) == (2, ""), err
    assert err == f"Error: {routes}:{k + 1}: origin: duplicate key; give each key once\n", err
    routes.write_text('[{"aircraft": "A320",\n "origin": }]')
    code, _, err = run("batch", routes, "-q")
    assert code == 2 and "r.json:2: not JSON: Expecting value at column 12" in err


def test_an_option_left_as_its_default_or_typed_over_is_no_contradiction(tmp_path: Path) -> None:
    """A review: VNAV_BATCH_EVERY_STEP_POINT=0 (a flag set to false) counted as given; --mach
    0.72000 was refused for its zeros; a step option kept in a variable refused --steps none
    typed on the command line."""
    routes = tmp_path / "r.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n")
    code, _, err = run("batch", routes, "-q", env={"VNAV_BATCH_EVERY_STEP_POINT": "0"})
    assert code == 0, err
    env = {"VNAV_OPTIMIZE_EVERY_STEP_POINT": "false"}
    assert run("optimize", E190, *ONE_CELL, env=env)[0] == 0
    code, _, err = run(
        "optimize", E190, "--altitudes", "FL350", "--mach", "0.78000", "--steps", "none"
    )
    assert code == 0, err
    env = {"VNAV_OPTIMIZE_MIN_STEP_NM": "50"}
    assert run("optimize", E190, *ONE_CELL, env=env)[0] == 0
    env = {**env, "VNAV_OPTIMIZE_STEPS": "none"}
    code, _, err = run("optimize", E190, "--altitudes", "FL350", "--mach", "0.78", env=env)
    assert code == 2 and "--min-step-nm (from VNAV_OPTIMIZE_MIN_STEP_NM) is an option of" in err
