"""`vnav cost` end to end through click's CliRunner: formats, golden outputs, errors."""

from __future__ import annotations

import csv
import io
import itertools
import json
import re
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
PLANS = sorted((ROOT / "flightplans").glob("*.yaml"))
GOLDEN = ROOT / "tests" / "golden"
E190 = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"


def run(*args: str, stdin: str | None = None) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, list(args), input=stdin)
    return result.exit_code, result.stdout, result.stderr


def test_sample_plans_exist() -> None:
    """The paper's ten flights (numbered), the two with steps, and the two in a wind."""
    names = {p.name for p in PLANS}
    assert sum(re.match(r"a333-cyul-cyyz-\d", n) is not None for n in names) == 3
    assert sum(re.match(r"a333-klax-kmsp-\d", n) is not None for n in names) == 2
    assert sum(re.match(r"e190-klax-kmsp-\d", n) is not None for n in names) == 3
    assert sum(re.match(r"e190-cyul-cyvr-\d", n) is not None for n in names) == 2
    assert {"a333-klax-kmsp-jetstream.yaml", "e190-cyul-cyvr-headwind.yaml"} <= names
    assert any(n.startswith("a320") for n in names) and any(n.startswith("b738") for n in names)


@pytest.mark.parametrize("plan", PLANS, ids=lambda p: p.stem)
def test_every_sample_plan_costs_and_matches_golden(plan: Path, update_golden: bool) -> None:
    code, out, err = run("cost", str(plan), "--format", "json")
    assert code == 0, err
    flights = json.loads(out)
    assert isinstance(flights, list) and len(flights) == 1
    data = flights[0]
    t = data["totals"]
    assert t["fuel_kg"] > 0 and t["time_min"] > 0
    assert t["fuel_kg"] == pytest.approx(sum(p["fuel_kg"] for p in data["phases"]), abs=0.05)
    assert t["time_min"] == pytest.approx(sum(p["time_min"] for p in data["phases"]), abs=0.01)
    golden = GOLDEN / f"{plan.stem}.json"
    if update_golden or not golden.exists():
        GOLDEN.mkdir(exist_ok=True)
        golden.write_text(out, encoding="utf-8")
        if not update_golden:
            pytest.fail(f"{golden} did not exist and was written; run the tests again")
    assert out == golden.read_text(encoding="utf-8"), (
        f"{plan.name} no longer costs what tests/golden/{golden.name} says; if the change is "
        "intended, run `python -m pytest --update-golden` and commit the new files"
    )


def test_table_output_has_units_and_totals() -> None:
    code, out, _ = run("cost", str(E190))
    assert code == 0
    assert "(nm)" in out and "(kg)" in out and "(min)" in out and "(ft)" in out
    lines = out.splitlines()
    assert any(line.startswith("total") for line in lines)
    for phase in (
        "climb_ias_250",
        "acceleration",
        "climb_ias",
        "climb_mach",
        "cruise",
        "descent_mach",
        "descent_ias",
        "deceleration",
        "descent_ias_250",
    ):
        assert any(line.startswith(phase + " ") for line in lines), phase


def test_json_contract_one_and_many() -> None:
    _code, out, _ = run("cost", str(E190), "--format", "json")
    listed = json.loads(out)
    assert isinstance(listed, list) and len(listed) == 1, "one plan is a list of one"
    one = listed[0]
    assert set(one) >= {"name", "aircraft", "totals", "phases", "warnings"}
    assert set(one["totals"]) >= {
        "fuel_kg",
        "time_min",
        "cost_kg",
        "distance_nm",
        "landing_weight_kg",
    }
    assert set(one["phases"][0]) >= {
        "phase",
        "fuel_kg",
        "time_min",
        "distance_nm",
        "start_altitude_ft",
        "end_altitude_ft",
    }
    _code, out, _ = run("cost", str(E190), str(PLANS[0]), "--format", "json")
    many = json.loads(out)
    assert isinstance(many, list) and len(many) == 2


def test_csv_phases_and_totals_apart_with_batchs_column_names(tmp_path: Path) -> None:
    code, out, _ = run("cost", str(E190), "--format", "csv")
    assert code == 0
    rows = list(csv.DictReader(io.StringIO(out)))
    header = out.splitlines()[0].split(",")
    assert header[:2] == ["name", "aircraft"]
    unitless = {"name", "aircraft", "phase", "speed"}
    units = {"nm", "ft", "kt", "kg", "min", "deg"}
    for col in header:
        assert col in unitless or col.rsplit("_", 1)[-1] in units, col
    assert "total" not in {r["phase"] for r in rows}
    code, out, _ = run("cost", str(E190), str(PLANS[0]), "--format", "csv", "--totals")
    assert code == 0
    totals = list(csv.DictReader(io.StringIO(out)))
    assert len(totals) == 2
    assert float(totals[0]["fuel_kg"]) == pytest.approx(
        sum(float(r["fuel_kg"]) for r in rows), abs=0.05
    )
    # The same columns, and figures, as a batch's row of the same flight.
    routes = tmp_path / "routes.yaml"
    routes.write_text("- " + E190.read_text(encoding="utf-8").replace("\n", "\n  "))
    _, batch_out, err = run("batch", str(routes), "-j", "1", "--quiet")
    batch_row = next(csv.DictReader(io.StringIO(batch_out)))
    for key, value in totals[0].items():
        if key != "cost_index_kg_h":
            assert batch_row[key] == value, key
    code, out, _ = run("cost", str(E190), "--format", "jsonl")
    assert code == 0 and len(out.splitlines()) == 1
    assert json.loads(out)["totals"]["fuel_kg"] == float(totals[0]["fuel_kg"])
    code, out, _ = run("cost", str(E190), str(PLANS[0]), "--format", "jsonl", "--totals")
    assert [json.loads(line)["name"] for line in out.splitlines()] == [r["name"] for r in totals]
    code, _, err = run("cost", str(E190), "--totals")
    assert code == 2 and "--totals" in err


def test_json_is_a_list_whatever_the_glob_matches(tmp_path: Path) -> None:
    (tmp_path / "one.yaml").write_text(E190.read_text(encoding="utf-8"))
    code, out, _ = run("cost", *map(str, tmp_path.glob("*.yaml")), "--format", "json")
    assert code == 0 and isinstance(json.loads(out), list)


def test_segments_geojson_stdin_and_output_file(tmp_path: Path) -> None:
    code, out, _ = run("cost", str(E190), "--segments", "--format", "csv")
    assert code == 0 and len(out.splitlines()) > 50
    code, out, _ = run("cost", str(E190), "--format", "geojson")
    gj = json.loads(out)
    assert gj["type"] == "FeatureCollection"
    line = gj["features"][0]["geometry"]
    assert line["type"] == "LineString"
    lon, lat, alt_m = line["coordinates"][0]
    assert (round(lat, 1), round(lon, 1), round(alt_m)) == (45.5, -73.7, 610)
    target = tmp_path / "out.json"
    text = E190.read_text()
    code, out, _ = run("cost", "-", "--format", "json", "-o", str(target), stdin=text)
    assert code == 0 and out == ""
    assert json.loads(target.read_text())[0]["totals"]["fuel_kg"] > 0


@pytest.mark.parametrize(("origin", "destination"), [("RJAA", "PHNL"), ("PHNL", "RJAA")])
def test_geojson_of_a_flight_across_the_antimeridian_is_cut_there(
    origin: str, destination: str
) -> None:
    """RFC 7946 section 3.1.9: a line that crosses the antimeridian is cut in two, each part
    ending at longitude 180 or -180 (one LineString jumped from 179.9 to -179.6, which map
    tools draw across the whole globe; found by a hostile-input review)."""
    args = ["--aircraft", "B789", "--weight-kg", "230000", "--format", "geojson"]
    code, out, err = run("cost", origin, destination, *args)
    assert code == 0, err
    (feature,) = json.loads(out)["features"]
    geometry = feature["geometry"]
    assert geometry["type"] == "MultiLineString"
    first, second = geometry["coordinates"]
    for part in (first, second):
        assert all(abs(b[0] - a[0]) < 5.0 for a, b in itertools.pairwise(part))  # no jump
    east = origin == "RJAA"
    assert first[-1][0] == (180.0 if east else -180.0) and second[0][0] == -first[-1][0]
    assert first[-1][1:] == second[0][1:]  # the same crossing point, seen from each side
    assert 30.0 < first[-1][1] < 31.0  # (the great circle's latitude at 180 degrees)
    code, out, _ = run("cost", origin, destination, *args[:-1], "json", "--segments")
    (flight,) = json.loads(out)
    # every point of the flight once (its start, each segment's end), and the crossing twice
    assert len(first) + len(second) == 1 + len(flight["segments"]) + 2


def test_antimeridian_cut_by_hand() -> None:
    from vnav_cli.report.writers import antimeridian_cut

    line = [[170.0, 0.0, 0.0], [179.0, 0.0, 0.0], [-179.0, 2.0, 100.0], [-170.0, 2.0, 100.0]]
    assert antimeridian_cut(line) == [
        [[170.0, 0.0, 0.0], [179.0, 0.0, 0.0], [180.0, 1.0, 50.0]],
        [[-180.0, 1.0, 50.0], [-179.0, 2.0, 100.0], [-170.0, 2.0, 100.0]],
    ]
    back = [[-179.0, 0.0, 0.0], [179.0, 2.0, 100.0]]
    assert antimeridian_cut(back) == [[[-179.0, 0.0, 0.0], [-180.0, 1.0, 50.0]],
                                      [[180.0, 1.0, 50.0], [179.0, 2.0, 100.0]]]  # fmt: skip
    # two points on the one meridian, either side of it (a ZeroDivisionError; found by a review)
    on = [[180.0, 0.0, 0.0], [-180.0, 1.0, 1.0]]
    assert antimeridian_cut(on) == [[[-180.0, 0.0, 0.0], [-180.0, 1.0, 1.0]]]
    # a line that starts on the meridian: no part of one point twice (found by a review)
    start = [[180.0, 0.0, 0.0], [-179.0, 0.0, 0.0], [-178.0, 0.0, 0.0]]
    assert antimeridian_cut(start) == [[[-180.0, 0.0, 0.0], [-179.0, 0.0, 0.0], [-178.0, 0.0, 0.0]]]
    end = [[178.0, 0.0, 0.0], [179.0, 0.0, 0.0], [-180.0, 0.0, 0.0]]
    assert antimeridian_cut(end) == [[[178.0, 0.0, 0.0], [179.0, 0.0, 0.0], [180.0, 0.0, 0.0]]]
    twice = [[179.0, 0.0, 0.0], [-179.0, 0.0, 0.0], [179.0, 0.0, 0.0]]
    assert [len(p) for p in antimeridian_cut(twice)] == [2, 3, 2]  # 179, -179 and 179 between
    assert antimeridian_cut([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]) == [
        [[0.0, 0.0, 0.0], [1.0, 1.0, 1.0]]
    ]


@pytest.mark.parametrize(
    ("content", "expected"),
    [
        ("aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 99000\n", "MTOW"),
        ("aircraft: E190\norigin: CYUL\ndestination: ZZZZ\nweight_kg: 45000\n", "ZZZZ"),
        ("aircraft: NOPE\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n", "NOPE"),
        (
            "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\ncruise_mach: 1.3\n",
            "MMO",
        ),
        (
            "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\ncruise_alt: 1\n",
            "cruise_alt",
        ),
        (
            "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"
            "step_climbs: [{at_nm: 5000}]\n",
            "step_climbs",
        ),
        ("[1, 2", "plan.yaml"),
        ("", "plan.yaml"),
    ],
)
def test_bad_plans_fail_with_one_line_and_no_traceback(
    tmp_path: Path, content: str, expected: str
) -> None:
    plan = tmp_path / "plan.yaml"
    plan.write_text(content)
    code, _out, err = run("cost", str(plan))
    assert code == 2
    assert "Traceback" not in err
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1, err
    assert expected in lines[0]
    assert "plan.yaml" in lines[0]


def test_missing_and_binary_files(tmp_path: Path) -> None:
    code, _, err = run("cost", str(tmp_path / "nothing.yaml"))
    assert code == 2 and "no such flight plan file" in err
    garbage = tmp_path / "garbage.yaml"
    garbage.write_bytes(bytes(range(256)) * 4)
    code, _, err = run("cost", str(garbage))
    assert code == 2 and "garbage.yaml:2: not UTF-8 text" in err and "Traceback" not in err


def test_every_command_has_help() -> None:
    import click

    from vnav_cli.cli.main import COMMANDS

    paths: list[list[str]] = []
    for name in COMMANDS:
        command = cli.get_command(click.Context(cli), name)
        paths.append([name])
        if isinstance(command, click.Group):
            paths += [[name, sub] for sub in command.commands]
    assert ["airports"] in paths and ["pdb", "build"] in paths
    code, out, _ = run("--help")
    assert code == 0 and "Usage" in out and "Example" in out
    for args in paths:
        code, out, _ = run(*args, "--help")
        assert code == 0 and "Usage" in out, args
        assert "Example" in out, args


def test_the_two_landing_weights_of_a_fuel_plan_say_where_they_are() -> None:
    """The totals' landing weight is at 2,000 ft, where they end; a fuel plan's LW at touchdown,
    after the approach fuel: the table printed both as 'landing weight' and 'LW', 109 kg apart,
    with no word of which is which (found by a hostile-input review)."""
    code, out, _ = run("cost", str(ROOT / "flightplans" / "a320-lfpg-lemd-fuel-plan.yaml"))
    assert code == 0
    head = out.splitlines()[0]
    assert re.search(r", landing weight \d+ kg \(at 2,000 ft\), TOC ", head), head
    assert re.search(r"\+ approach \d+ kg", out) and re.search(r", LW \d+ kg, ", out)
