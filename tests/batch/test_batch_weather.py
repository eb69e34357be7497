"""A weather field in a batch (`--weather FILE` for the whole run, a departure_time column), and
which of a template's keys a route's own keys replace."""

from __future__ import annotations

import csv
import io
import os
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli
from vnav_cli.costing import cost_plan_text
from vnav_cli.weather.files import jet_stream, write_era5_netcdf

pytestmark = pytest.mark.needs_extra("weather")

T0 = datetime(2026, 12, 15, 9, tzinfo=UTC).timestamp()
LEVELS = np.array([1000.0, 850.0, 700.0, 500.0, 400.0, 300.0, 250.0, 200.0, 150.0])


@pytest.fixture(scope="module")
def field(tmp_path_factory: pytest.TempPathFactory) -> Path:
    grid = jet_stream(
        T0 + 3 * 3600.0 * np.arange(5), np.arange(60.0, 34.9, -1.0),
        np.arange(-95.0, -64.9, 1.0), LEVELS, core_lat_deg=44.0, drift_kt_per_h=8.0,
    )  # fmt: skip
    return write_era5_netcdf(tmp_path_factory.mktemp("wx") / "era5.nc", grid)


def _batch(*args: str) -> tuple[int, list[dict[str, str]], str]:
    result = CliRunner().invoke(cli, ["batch", *args, "--quiet", "-j", "1"])
    rows = list(csv.DictReader(io.StringIO(result.stdout))) if result.stdout else []
    return result.exit_code, rows, result.stderr


def test_each_row_flies_the_field_as_it_would_alone(tmp_path: Path, field: Path) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg,departure_time\n"
        "CYUL,CYYZ,E190,42000,2026-12-15T10:00:00Z\n"
        "CYYZ,CYUL,E190,42000,2026-12-15T10:00:00Z\n"
        "CYUL,CYYZ,E190,42000,2026-12-15T16:00:00Z\n"
    )
    code, rows, err = _batch(str(routes), "--weather", str(field))
    assert code == 0, err
    for row in rows:
        alone = cost_plan_text(
            f"aircraft: E190\norigin: {row['origin']}\ndestination: {row['destination']}\n"
            f"weight_kg: 42000\nweather: {field}\ndeparture_time: {row['departure_time']}\n",
            str(tmp_path / "alone.yaml"),
        )
        assert float(row["fuel_kg"]) == round(alone.totals.fuel_kg, 2)
        assert float(row["time_min"]) == round(alone.totals.time_min, 3)
    west, east, later = (float(r["mean_wind_kt"]) for r in rows)
    assert west < -20.0 < 20.0 < east  # a westerly jet: against to Toronto, with it back
    assert later < west  # the jet strengthens during the day


def test_rows_outside_the_field_are_error_rows(tmp_path: Path, field: Path) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg,departure_time\n"
        "CYUL,CYYZ,E190,42000,2026-12-15T10:00:00Z\n"
        "CYUL,KATL,E190,42000,2026-12-15T10:00:00Z\n"
        "CYUL,CYYZ,E190,42000,2026-12-16T10:00:00Z\n"
        "CYUL,CYYZ,E190,42000,\n"
    )
    code, rows, _ = _batch(str(routes), "--weather", str(field))
    assert code == 1
    assert [r["status"] for r in rows] == ["ok", "error", "error", "error"]
    assert "the field's area (latitude)" in rows[1]["error"]
    assert "the field's times" in rows[2]["error"]
    assert "needs departure_time" in rows[3]["error"]


def test_a_missing_weather_file_is_a_usage_error(tmp_path: Path) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination\nCYUL,CYYZ\n")
    code, _, err = _batch(str(routes), "--weather", str(tmp_path / "none.nc"))
    assert code == 2 and "Traceback" not in err and "none.nc" in err


@pytest.mark.parametrize("content", [b"", b"CDF\x01 not a field", bytes(range(256)) * 20])
@pytest.mark.parametrize("how", ["--weather", "--template"])
def test_a_weather_file_for_the_whole_run_that_cannot_be_read_is_bad_input(
    tmp_path: Path, content: bytes, how: str
) -> None:
    """A field named for every route (--weather, or the template's weather) that is no field
    stops the run before any route, exit status 2, no results file: not an error row for every
    route and exit status 1 (found by a hostile-input review)."""
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg,departure_time\n"
        "CYUL,CYYZ,E190,42000,2026-12-15T10:00:00Z\n"
    )
    bad = tmp_path / "bad.nc"
    bad.write_bytes(content)
    out = tmp_path / "out.csv"
    args = ["--weather", str(bad)]
    if how == "--template":
        template = tmp_path / "template.yaml"
        template.write_text("cruise_mach: 0.78\nweather: bad.nc\n")
        args = ["--template", str(template)]
    code, rows, err = _batch(str(routes), *args, "-o", str(out))
    assert code == 2 and rows == [] and not out.exists(), err
    (line,) = err.splitlines()
    place = "--weather: " if how == "--weather" else f"Error: {template}:2: weather: "
    assert line.startswith("Error: " + place if how == "--weather" else place), line
    assert "bad.nc" in line and "Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["routes.csv", "bad.nc", *(["template.yaml"] if how == "--template" else [])]
    )


def test_a_bad_run_field_that_routes_may_replace_is_their_rows_matter(
    tmp_path: Path, field: Path
) -> None:
    """With a weather column, a route's own field replaces --weather's: the run goes on, and
    only a route that flies the bad field is an error row (found by a review: 6b9e54e refused
    the run, though this one never flew it)."""
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg,departure_time,weather\n"
        f"CYUL,CYYZ,E190,42000,2026-12-15T10:00:00Z,{field}\n"
        "CYUL,CYYZ,E190,42000,2026-12-15T10:00:00Z,\n"
    )
    bad = tmp_path / "bad.nc"
    bad.write_bytes(b"")
    code, rows, err = _batch(str(routes), "--weather", str(bad))
    assert code == 1, err
    assert [r["status"] for r in rows] == ["ok", "error"]
    assert "bad.nc: cannot read it as" in rows[1]["error"]


def test_the_field_replaces_the_templates_wind_and_isa(tmp_path: Path, field: Path) -> None:
    """--weather on a template that gives a wind and an ISA deviation: the field's are flown,
    as the route alone with the field (not an error row for giving both)."""
    template = tmp_path / "t.yaml"
    template.write_text(
        "aircraft: E190\nweight_kg: 42000\nwind: {component_kt: -50}\nisa_dev_c: 12\n"
    )
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,departure_time\nCYUL,CYYZ,2026-12-15T10:00:00Z\n")
    code, rows, err = _batch(str(routes), "--weather", str(field), "--template", str(template))
    assert code == 0, err
    alone = cost_plan_text(
        f"aircraft: E190\norigin: CYUL\ndestination: CYYZ\nweight_kg: 42000\n"
        f"weather: {field}\ndeparture_time: 2026-12-15T10:00:00Z\n",
        str(tmp_path / "alone.yaml"),
    )
    assert float(rows[0]["fuel_kg"]) == round(alone.totals.fuel_kg, 2)
    assert rows[0]["isa_dev_c"] == ""  # the field's temperatures, not a deviation of its own


def test_a_routes_zfw_replaces_the_templates_weight(tmp_path: Path) -> None:
    """A route that gives zfw_kg asks for a fuel plan, whatever weight_kg the template gives;
    its weight_kg column is then the weight at 2,000 ft the fuel plan found."""
    template = tmp_path / "t.yaml"
    template.write_text("aircraft: A320\nweight_kg: 70000\n")
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,zfw_kg\nLFPG,LEMD,60000\nLFPG,LEMD,\n")
    code, rows, err = _batch(str(routes), "--template", str(template))
    assert code == 0, err
    planned, given = rows
    # the take-off weight less the fuel of the take-off to 2,000 ft (an A320's: 127-276 kg)
    takeoff_kg = float(planned["tow_kg"]) - float(planned["weight_kg"])
    assert 100.0 < takeoff_kg < 300.0
    assert given["weight_kg"] == "70000" and given["tow_kg"] == ""


def test_a_routes_own_wind_or_isa_beside_the_field_is_an_error_row(
    tmp_path: Path, field: Path
) -> None:
    """--weather: a route giving its own ISA deviation or wind beside the field is refused, as a
    plan giving both is; it was flown in still air at its own ISA deviation, dropping the field."""
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg,departure_time,isa_dev_c,wind_component_kt\n"
        "CYUL,CYYZ,E190,42000,2026-12-15T10:00:00Z,,\n"
        "CYUL,CYYZ,E190,42000,2026-12-15T10:00:00Z,10,\n"
        "CYUL,CYYZ,E190,42000,2026-12-15T10:00:00Z,,-30\n"
    )
    code, rows, err = _batch(str(routes), "--weather", str(field))
    assert code == 1, err
    assert [r["status"] for r in rows] == ["ok", "error", "error"]
    for row in rows[1:]:
        assert "--weather: every route flies its field" in row["error"], row["error"]


PIPED_ROUTES = "origin,destination,weather,departure_time\nCYUL,CYYZ,here.nc,2026-12-15T10:00:00Z\n"


def _piped(text: str) -> str:
    """/dev/fd/N of a pipe holding text, as the shell's `<(cat routes.csv)` gives one."""
    read_end, write_end = os.pipe()
    os.write(write_end, text.encode())
    os.close(write_end)
    return f"/dev/fd/{read_end}"


@pytest.mark.parametrize("how", ["pipe", "stdin"])
def test_an_output_that_a_piped_route_files_weather_names_is_refused(
    how: str, tmp_path: Path, field: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """`vnav batch <(cat r.csv) -t t.yaml -o here.nc`, r.csv's weather column naming here.nc:
    costing reads here.nc from the current folder (a pipe has no folder of its own), the check
    of -o against the inputs looked beside /dev/fd/63, and wrote CSV over the field, exit 0."""
    monkeypatch.chdir(tmp_path)
    here = tmp_path / "here.nc"
    here.write_bytes(field.read_bytes())
    (tmp_path / "t.yaml").write_text("aircraft: E190\nweight_kg: 42000\n")
    routes = _piped(PIPED_ROUTES) if how == "pipe" else "-"
    try:
        result = CliRunner().invoke(
            cli,
            ["batch", routes, "-t", "t.yaml", "-o", "here.nc", "--quiet", "-j", "1"],
            input=PIPED_ROUTES if how == "stdin" else None,
        )
    finally:
        if how == "pipe":
            os.close(int(routes.rsplit("/", 1)[1]))
    assert result.exit_code == 2, result.stderr
    assert "Traceback" not in result.stderr
    assert "the output (-o) is also an input (here.nc)" in result.stderr.splitlines()[-1]
    assert here.read_bytes() == field.read_bytes()


def test_the_inputs_record_of_a_piped_route_file_holds_its_weather_field(
    tmp_path: Path, field: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The --resume record of a piped route file's weather field is the field's digest, found
    where costing finds it (the current folder), not 'not found' (beside /dev/fd/63)."""
    from vnav_cli.batch.fingerprint import file_digest, fingerprint
    from vnav_cli.batch.routes import RouteFile, Template

    monkeypatch.chdir(tmp_path)
    (tmp_path / "here.nc").write_bytes(field.read_bytes())
    copy = tmp_path / "copy.csv"  # what `readable` makes of the pipe
    copy.write_text(PIPED_ROUTES)
    template = Template(values={"aircraft": "E190", "weight_kg": 42000})
    for source in ("/dev/fd/63", "<stdin>", "/proc/self/fd/0"):
        route_file = RouteFile(copy, template, source)
        record = fingerprint(route_file, template, None, "csv", False)
        assert record["weather"] == {"here.nc": file_digest(field)}, source


@pytest.mark.parametrize("kind", ["csv", "yaml"])
def test_a_routes_own_wind_or_isa_beside_the_field_keeps_the_templates_departure_time(
    kind: str, tmp_path: Path, field: Path
) -> None:
    """--weather with a template giving departure_time: a route's own isa_dev_c or wind dropped
    the template's departure_time (as it drops a template's field), so its row said 'weather:
    needs departure_time too' though the template gives one; the row names the clash."""
    template = tmp_path / "t.yaml"
    template.write_text("aircraft: E190\nweight_kg: 42000\ndeparture_time: 2026-12-15T10:00:00Z\n")
    if kind == "csv":
        routes = tmp_path / "routes.csv"
        routes.write_text(
            "origin,destination,isa_dev_c,wind_component_kt\n"
            "CYUL,CYYZ,,\nCYUL,CYYZ,10,\nCYUL,CYYZ,,-30\n"
        )
    else:
        routes = tmp_path / "routes.yaml"
        routes.write_text(
            "- {origin: CYUL, destination: CYYZ}\n"
            "- {origin: CYUL, destination: CYYZ, isa_dev_c: 10}\n"
            "- {origin: CYUL, destination: CYYZ, wind: {component_kt: -30}}\n"
        )
    code, rows, err = _batch(str(routes), "-t", str(template), "--weather", str(field))
    assert code == 1, err
    assert [r["status"] for r in rows] == ["ok", "error", "error"]
    for row, key in zip(rows[1:], ("isa_dev_c", "wind"), strict=True):
        assert "needs departure_time" not in row["error"], row["error"]
        assert f": {key}: the plan gives a weather field" in row["error"], row["error"]
        assert row["error"].endswith("(--weather: every route flies its field)"), row["error"]


def test_a_routes_own_wind_beside_weather_is_not_the_templates(tmp_path: Path, field: Path) -> None:
    """A route's wind_component_kt beside --weather was blamed on the template's wind, which
    --weather takes out ('... (the template's value, t.yaml:3)'; found by a hostile-input
    review): the row names the clash with the field, as a route's own wind column gets."""
    template = tmp_path / "t.yaml"
    template.write_text(
        "aircraft: E190\nweight_kg: 42000\nwind: {component_kt: 100}\n"
        "departure_time: 2026-12-15T10:00:00Z\n"
    )
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,wind_component_kt\nCYUL,CYYZ,\nCYUL,CYYZ,-20\n")
    code, rows, err = _batch(str(routes), "-t", str(template), "--weather", str(field))
    assert code == 1, err
    assert [r["status"] for r in rows] == ["ok", "error"]
    error = rows[1]["error"]
    assert ": wind: the plan gives a weather field" in error and "template" not in error, error
    assert error.endswith("(--weather: every route flies its field)"), error


def test_only_a_clash_with_the_field_says_every_route_flies_it(tmp_path: Path, field: Path) -> None:
    """'(--weather: every route flies its field)' was added to any message about a route's
    weather, departure_time, wind or ISA deviation, e.g. 'isa_dev_c[0].altitude_ft: unknown key';
    now only to a route meeting the field (its own wind or ISA deviation, no departure time).
    And a message about --weather's field is not 'the template's value' where the template
    gave a weather: of its own, which --weather replaces."""
    template = tmp_path / "t.yaml"
    template.write_text("aircraft: E190\nweight_kg: 42000\nweather: other.nc\n")
    routes = tmp_path / "routes.yaml"
    routes.write_text(
        "- {origin: CYUL, destination: CYYZ, departure_time: 2026-12-15T10:00:00Z,"
        " isa_dev_c: [{at_nm: 0, isa_dev_c: 5, altitude_ft: 3000}]}\n"
        "- {origin: CYUL, destination: CYYZ, departure_time: tomorrow}\n"
        "- {origin: CYUL, destination: KATL, departure_time: 2026-12-15T10:00:00Z}\n"
        "- {origin: CYUL, destination: CYYZ, departure_time: 2026-12-15T10:00:00Z,"
        " wind: {component_kt: -30}}\n"
        "- {origin: CYUL, destination: CYYZ}\n"
    )
    code, rows, err = _batch(str(routes), "-t", str(template), "--weather", str(field))
    assert code == 1, err
    assert [r["status"] for r in rows] == ["error"] * 5
    unknown, bad_time, outside, clash, no_time = (r["error"] for r in rows)
    assert "isa_dev_c[0].altitude_ft: unknown key 'altitude_ft'" in unknown
    assert "departure_time: 'tomorrow' is not" in bad_time
    assert "the field's area (latitude)" in outside
    for message in (unknown, bad_time, outside):
        assert "--weather" not in message and "template" not in message, message
    assert "wind: the plan gives a weather field" in clash
    assert "weather: needs departure_time too" in no_time
    for message in (clash, no_time):
        assert message.endswith(" (--weather: every route flies its field)"), message
