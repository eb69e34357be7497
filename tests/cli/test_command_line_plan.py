"""A flight without a plan file (`vnav cost LFPG LIRF --aircraft A320 ...`); `--set` overrides."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
E190 = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"


def run(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, list(args))
    return result.exit_code, result.stdout, result.stderr


def flight(out: str) -> dict[str, Any]:
    data = json.loads(out)
    return data[0] if isinstance(data, list) else data


def test_a_flight_from_options_costs_as_the_same_plan_file(tmp_path: Path) -> None:
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        "name: LFPG-LIRF\naircraft: A320\norigin: LFPG\ndestination: LIRF\nweight_kg: 70000\n"
        "cruise_mach: 0.79\nisa_dev_c: 10\nvia: [LFLL]\n",
        encoding="utf-8",
    )
    code, from_file, err = run("cost", str(plan), "--format", "json")
    assert code == 0, err
    code, from_options, err = run(
        "cost", "LFPG", "LIRF", "--aircraft", "A320", "--weight-kg", "70000",
        "--set", "cruise_mach=0.79", "--set", "isa_dev_c=10", "--set", "via=[LFLL]",
        "--format", "json",
    )  # fmt: skip
    assert code == 0, err
    assert from_options == from_file
    assert flight(from_options)["name"] == "LFPG-LIRF"


def test_set_overrides_a_plan_files_value(tmp_path: Path) -> None:
    edited = tmp_path / "e190.yaml"
    text = E190.read_text(encoding="utf-8")
    assert "isa_dev_c" not in text
    edited.write_text(text + "isa_dev_c: 7\n", encoding="utf-8")
    _, want, _ = run("cost", str(edited), "--format", "json")
    code, got, err = run("cost", str(E190), "--set", "isa_dev_c=7", "--format", "json")
    assert code == 0, err
    assert flight(got)["totals"] == flight(want)["totals"]
    _, plain, _ = run("cost", str(E190), "--format", "json")
    assert flight(plain)["totals"] != flight(got)["totals"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["--aircraft", "A320", "--weight-kg", "70000", "--set", "cruise_mach=1.3"],
            "Error: --set cruise_mach=1.3: cruise_mach: 1.3 is above the aircraft's MMO 0.82\n",
        ),
        (
            ["--aircraft", "A320", "--weight-kg", "70000", "--set", "cruise_mah=0.7"],
            "Error: --set cruise_mah=0.7: cruise_mah: unknown key 'cruise_mah'; did you mean "
            "'cruise_mach'?\n",
        ),
        (
            ["--aircraft", "A320"],
            "Error: <command line>: weight_kg: missing; required: aircraft, origin, "
            "destination, weight_kg (or zfw_kg, for a fuel plan)\n",
        ),
        (
            ["--aircraft", "A320", "--weight-kg", "heavy"],
            "Error: --weight-kg heavy: weight_kg: expected a number from 42600 to 78000 kg, got "
            "text 'heavy'\n",
        ),
        (
            ["--aircraft", "A320", "--weight-kg", "70000", "--set", "cost_index"],
            "Error: --set cost_index: expected KEY=VALUE with a plan key, e.g. cruise_mach=0.79\n",
        ),
        (
            ["--aircraft", "A320", "--set", "weight_kg=070000"],
            "Error: --set weight_kg=070000: '070000' is not a plain decimal number",
        ),
    ],
)
def test_a_wrong_value_names_its_option(args: list[str], message: str) -> None:
    code, out, err = run("cost", "LFPG", "LIRF", *args)
    assert code == 2 and out == ""
    assert err.startswith(message)
    assert err.count("\n") == 1


def test_an_override_outside_the_route_names_its_option() -> None:
    pair = "step_climbs=[{at_nm: 3000}]"
    code, _, err = run("cost", str(E190), "--set", pair)
    assert code == 2
    outside = "step_climbs[0].at_nm: 3000 is outside the route (0..1993.9 nm)"
    assert err == f"Error: --set {pair}: {outside}\n"


def test_an_unknown_airport_argument_is_named() -> None:
    code, _, err = run("cost", "LFPG", "XQXQ", "--aircraft", "A320", "--weight-kg", "70000")
    assert code == 2
    assert err.startswith("Error: DESTINATION XQXQ: destination: unknown airport 'XQXQ'")


def test_one_exit_status_scheme_for_every_command(tmp_path: Path) -> None:
    """0 all good; 1 the result is wrong; 2 bad usage or bad input (as `vnav --help` says)."""
    missing = str(tmp_path / "none.yaml")
    for args in (["cost", missing], ["validate", missing], ["batch", missing]):
        assert run(*args)[0] == 2, args
    baseline = tmp_path / "baseline.yml"
    assert run("check", missing, "--baseline", str(baseline))[0] == 2
    invalid = tmp_path / "invalid.yaml"
    invalid.write_text("aircraft: E190\n", encoding="utf-8")
    assert run("cost", str(invalid))[0] == 2
    assert run("check", str(invalid), "--baseline", str(baseline))[0] == 2
    assert run("pdb", "info", "NOSUCH")[0] == 2
    code, out, _ = run("--help")
    assert code == 0 and "Exit status" in out and "bad usage or bad input" in out


def test_set_from_the_environment_is_one_key_value_a_line() -> None:
    """VNAV_COST_SET gives --set values one a line: a value may hold spaces (click's default
    split at every space cut `name=My flight` into `name=My` and `flight`, an error)."""
    env = {"VNAV_COST_SET": "name=Montreal - Vancouver\n\ncruise_mach=0.79\n"}
    result = CliRunner().invoke(cli, ["cost", str(E190), "--format", "json"], env=env)
    assert result.exit_code == 0, result.stderr
    got = flight(result.stdout)
    assert got["name"] == "Montreal - Vancouver"
    code, out, _ = run("cost", str(E190), "--format", "json", "--set", "cruise_mach=0.79")
    assert code == 0 and got["totals"] == flight(out)["totals"]


def test_a_place_given_as_a_mapping_on_the_command_line() -> None:
    """`vnav cost CYUL "{lat: 45.6, lon: -75.0}"` failed with `the flight's name: malformed
    YAML` (found by a hostile-input sweep): the flight is named after its two places."""
    code, out, err = run(
        "cost", "CYUL", "{lat: 45.6, lon: -75.0}", "--aircraft", "E190", "--weight-kg", "45000",
        "-f", "json",
    )  # fmt: skip
    assert code == 0, err
    (flight,) = json.loads(out)
    assert flight["name"] == "CYUL-45.6000,-75.0000"
    assert 50.0 < flight["totals"]["distance_nm"] < 70.0
    # named by the place's name, not its YAML (found by a review: the flight was named
    # "{name: Home, lat: 45.6, lon: -75.0}-CYVR"); an airport by its ICAO code, as typed or not
    code, out, err = run(
        "cost", "{name: Home, lat: 45.6, lon: -75.0}", "yvr", "--aircraft", "E190",
        "--weight-kg", "45000", "-f", "json",
    )  # fmt: skip
    assert code == 0, err
    assert json.loads(out)[0]["name"] == "Home-CYVR"
    code, _, err = run(
        "optimize", "CYUL", "{lat: 45.6, lon: -75.0}", "--aircraft", "E190", "--weight-kg",
        "45000", "--altitudes", "FL100-FL200", "--steps", "none",
    )  # fmt: skip
    assert "malformed YAML" not in err


def test_a_blank_option_value_is_named_quoted_and_asked_for_as_a_value() -> None:
    """`--weight-kg ''` said `--weight-kg : weight_kg: no value; give KEY=VALUE`, the form of
    --set (found by a hostile-input sweep)."""
    plan = str(Path(__file__).resolve().parents[2] / "flightplans" / "a320-lfpg-lemd-steps.yaml")
    code, _, err = run("cost", plan, "--weight-kg", "")
    assert code == 2 and err.strip() == "Error: --weight-kg '': weight_kg: no value; give a value"
    code, _, err = run("cost", plan, "--set", "weight_kg=")
    assert (
        code == 2 and err.strip() == "Error: --set weight_kg=: weight_kg: no value; give KEY=VALUE"
    )


@pytest.mark.parametrize(
    ("value", "key"),
    [("name=Flight #12", "name"), ("cruise_mach=0.79 # comment", "cruise_mach"),
     ("name=#hash", "name")],
)  # fmt: skip
def test_a_set_value_with_a_yaml_comment_is_refused_not_cut(value: str, key: str) -> None:
    """YAML reads ' #' as a comment: --set 'name=Flight #12' named the flight 'Flight', '0.79 #
    comment' was 0.79 and 'name=#hash' had 'no value', each without a word (found by a
    hostile-input review). Refused, asking for quotes; a quoted value and a # inside a word
    keep theirs."""
    code, _, err = run("cost", str(E190), "--set", value)
    assert code == 2 and err.count("\n") == 1, err
    assert f"Error: --set {value}: {key}: a # at the start of a value or after a space" in err
    for kept, name in (('name="Flight #12"', "Flight #12"), ("name=C#", "C#")):
        code, out, err = run("cost", str(E190), "--set", kept)
        assert code == 0 and out.startswith(f"{name} (E190): "), err


def test_a_set_value_with_a_line_break_is_refused_not_folded() -> None:
    code, _, err = run("cost", str(E190), "--set", "name=a\nb")
    assert code == 2 and "name: a line break in a value; give it on one line" in err, err


@pytest.mark.parametrize("files", [["LIRF"], ["LFPG", "LIRF"]])
def test_airport_codes_that_are_also_files_here_are_refused_as_ambiguous(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, files: list[str]
) -> None:
    """Found by a hostile-input review: with a plan file named LIRF in the folder, `vnav cost
    LFPG LIRF --aircraft A320 ...` said LFPG was no such file and costed the file as an A320
    (with files of both names, two CYUL-CYVR flights and exit 0)."""
    for name in files:
        (tmp_path / name).write_bytes(E190.read_bytes())
    monkeypatch.chdir(tmp_path)
    for command, *extra in (["cost"], ["optimize"], ["plot", "-o", "flight.png"]):
        code, out, err = run(
            command, "LFPG", "LIRF", "--aircraft", "A320", "--weight-kg", "60000", *extra
        )
        assert code == 2 and out == "", (command, err)
        assert err == (
            f"Error: {files[0]}: both a file here and an airport code: write "
            + " ".join(f"./{name}" for name in files)
            + f" to cost the plan file{'s' if len(files) > 1 else ''}, or run vnav from a folder "
            "without files named as the airports for the flight between them\n"
        )
    assert not (tmp_path / "flight.png").exists()
    # written as paths, they are the plan files; plan files not named as airports are too
    code, out, err = run("cost", *(f"./{name}" for name in files), "--format", "csv", "--totals")
    assert code == 0 and out.count("E190 CYUL-CYVR flight 4") == len(files), err
    for name in ("plan", "test"):
        (tmp_path / name).write_bytes(E190.read_bytes())
    code, out, err = run("cost", "plan", "test", "--format", "csv", "--totals")
    assert code == 0 and out.count("E190 CYUL-CYVR flight 4") == 2, err
