"""Hostile inputs that the corpus format (one file, one message) does not hold: a batch's
template with a row, route CSVs whose quoting is broken, plans and the routes they make."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli


def run(*args: object) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


def test_a_template_s_fuel_plan_keys_are_for_its_fuel_plan_rows_a_row_s_own_are_checked(
    tmp_path: Path,
) -> None:
    template = tmp_path / "template.yaml"
    template.write_text("aircraft: A320\nweight_kg: 70000\nreserves: {contingency_pct: 3}\n")
    routes = tmp_path / "fuel.csv"
    routes.write_text(
        "origin,destination,zfw_kg,alternate,weight_kg\n"
        "LFPG,LEMD,60000,LEBL,\n"  # a fuel plan, with the template's reserves
        "LFPG,LIRF,,,70000\n"  # not one: the template's reserves are not for it
        "LFPG,LIRF,,LEBL,70000\n"  # its own alternate beside weight_kg: it would be ignored
    )
    out = tmp_path / "out.csv"
    code, _, err = run("batch", routes, "-t", template, "-j", "1", "-q", "-o", out)
    assert code == 1, err
    rows = list(csv.DictReader(out.open()))
    assert [r["status"] for r in rows] == ["ok", "ok", "error"]
    assert rows[0]["block_fuel_kg"] and not rows[1]["block_fuel_kg"]
    assert rows[2]["error"].startswith(f"{routes}:4: alternate: only a fuel plan uses it")


HEADER = "origin,destination,aircraft,weight_kg\n"


@pytest.mark.parametrize(
    ("rows", "line", "reason"),
    [
        # the quote never closed ran over the rows after it: 4 routes read as 2
        (
            'CYUL,CYYZ,E190,45000\nCYUL,CYYZ,"E190,45000\nCYUL,CYOW,E190,45000\n',
            3,
            "a quoted cell that starts on this line is never closed",
        ),
        ('CYUL,CYYZ,E190,"45000\n', 2, "a quoted cell that starts on this line is never closed"),
        ('CYUL,"CY"YZ,E190,45000\n', 2, 'a cell goes on after its closing "'),  # read as CYYZ
    ],
)
def test_a_route_csv_with_broken_quotes_is_refused_not_read_loosely(
    tmp_path: Path, rows: str, line: int, reason: str
) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text(HEADER + rows)
    code, _, err = run("batch", routes, "-j", "1", "-q")
    assert code == 2 and "Traceback" not in err, err
    assert err.startswith(f"Error: {routes}:{line}: cannot read the CSV file: {reason}"), err


def test_a_quoted_cell_over_two_lines_is_still_one_cell(tmp_path: Path) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "name," + HEADER + '"a\nb",CYUL,CYYZ,E190,45000\n"x ""y""",CYUL,CYYZ,E190,45000\n'
    )
    out = tmp_path / "out.csv"
    code, _, err = run("batch", routes, "-j", "1", "-q", "-o", out)
    assert code == 0, err
    assert [r["name"] for r in csv.DictReader(out.open())] == ["a\\nb", 'x "y"']  # (names escaped)


def test_minus_zero_is_zero(tmp_path: Path) -> None:
    plan = tmp_path / "plan.yaml"
    plan.write_text("aircraft: E190\norigin: CYUL\ndestination: CYYZ\nweight_kg: 45000\n"
                    "cost_index: -0.0\nisa_dev_c: -0.0\n")  # fmt: skip
    code, out, err = run("cost", plan)
    assert code == 0, err
    assert "(CI 0 kg/h)" in out.splitlines()[0]
    code, out, err = run("cost", plan, "--format", "json")
    assert '"cost_index_kg_h": 0.0' in out and "-0.0" not in out


@pytest.mark.parametrize("tag", ["!!str", "!<tag:yaml.org,2002:str>"])
def test_a_value_tagged_str_is_text_as_if_quoted(tmp_path: Path, tag: str) -> None:
    """`name: !!str 12` was refused as 'got the number 12.0', and `weight_kg: !!str 45000`
    costed as the number 45000: the tag says text, and text it is."""
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        f"name: {tag} 12\naircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"
    )
    code, out, err = run("cost", plan, "--format", "csv", "--totals")
    assert code == 0, err
    (row,) = csv.DictReader(out.splitlines())
    assert row["name"] == "12"


FULL_WIDTH_4 = "\uff14"  # ４, which float() reads as 4
ARABIC_INDIC_3 = "\u0663"  # ٣, which float() reads as 3


@pytest.mark.parametrize(
    ("plan_line", "where"),
    [
        (f"weight_kg: 4{FULL_WIDTH_4}000", "weight_kg"),  # was read as 44000
        (f"weight_kg: {FULL_WIDTH_4}5000", "weight_kg"),  # refused, as 'a leading zero'
        (f"cruise_altitude_ft: {ARABIC_INDIC_3}5000\nweight_kg: 45000", "cruise_altitude_ft"),
    ],
)
def test_a_number_is_written_in_the_digits_0_to_9_in_a_plan(
    tmp_path: Path, plan_line: str, where: str
) -> None:
    plan = tmp_path / "plan.yaml"
    plan.write_text(f"aircraft: E190\norigin: CYUL\ndestination: CYVR\n{plan_line}\n")
    code, out, err = run("cost", plan)
    assert code == 2 and out == "" and "Traceback" not in err, err
    assert err.startswith(f"Error: {plan}:4: {where}: "), err
    assert "is not a plain decimal number (digits other than 0-9)" in err, err


@pytest.mark.parametrize(
    "args",
    [
        ("cost", "CYUL", "CYVR", "--aircraft", "E190", "--weight-kg", f"4{FULL_WIDTH_4}000"),
        ("cost", "{plan}", "--set", f"weight_kg=4{FULL_WIDTH_4}000"),
        ("optimize", "{plan}", "--altitudes", f"FL{ARABIC_INDIC_3}50"),  # was FL350
        ("optimize", "{plan}", "--mach", f"0.7{ARABIC_INDIC_3}-0.82"),
        ("optimize", "{plan}", "--min-step-nm", f"2{ARABIC_INDIC_3}0"),  # was 230
    ],
)
def test_a_number_is_written_in_the_digits_0_to_9_on_the_command_line(
    tmp_path: Path, args: tuple[str, ...]
) -> None:
    plan = tmp_path / "plan.yaml"
    plan.write_text("aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n")
    code, out, err = run(*(a.format(plan=plan) for a in args))
    assert code == 2 and out == "" and "Traceback" not in err, err
    assert len([line for line in err.splitlines() if line.startswith("Error:")]) == 1, err


def test_a_route_cell_is_written_in_the_digits_0_to_9(tmp_path: Path) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text(f"origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,4{FULL_WIDTH_4}000\n")
    code, out, err = run("batch", routes, "-j", "1", "-q")
    assert code == 1, err
    (row,) = csv.DictReader(out.splitlines())
    assert row["status"] == "error"
    assert row["error"].startswith(f"{routes}:2: weight_kg: '4{FULL_WIDTH_4}000' is not a plain")


def test_a_pdb_cell_is_written_in_the_digits_0_to_9(tmp_path: Path) -> None:
    """`vnav pdb check` passed a table whose fuel flow was written ١٠٠٠ (read as 1000)."""
    import gzip
    import shutil

    root = Path(__file__).resolve().parents[2]
    pdb = tmp_path / "E190"
    shutil.copytree(root / "pdb" / "E190", pdb)
    table = pdb / "cruise_mach.csv.gz"
    lines = gzip.decompress(table.read_bytes()).decode().split("\n")
    cells = lines[9].split(",")
    cells[-1] = "\u0661\u0660\u0660\u0660"
    lines[9] = ",".join(cells)
    table.unlink()
    (pdb / "cruise_mach.csv").write_text("\n".join(lines))
    code, out, err = run("pdb", "check", pdb)
    assert code == 2, (out, err)
    assert f"{pdb}/cruise_mach.csv:10: column fuel_flow_kg_h: '" in out + err, out + err


NAME_WITH_CONTROLS = 'name: "x\\e[31mRED\\e[0m\\ny"\n'  # ESC [31m ... ESC [0m, a newline


def test_standard_output_is_the_bytes_of_the_output_file(tmp_path: Path) -> None:
    """`vnav cost plan.yaml -f csv --totals > out.csv` dropped the name's ESC [31m (click strips
    what looks like a colour code when standard output is not a terminal), while `-o out.csv`
    kept it: the same command wrote two different files."""
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        NAME_WITH_CONTROLS + "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"
    )
    target = tmp_path / "out.csv"
    assert run("cost", plan, "-f", "csv", "--totals", "-o", target)[0] == 0
    code, out, err = run("cost", plan, "-f", "csv", "--totals")
    assert code == 0, err
    assert out == target.read_text(encoding="utf-8")
    (row,) = csv.DictReader(out.splitlines(keepends=True))
    assert row["name"] == "x\x1b[31mRED\x1b[0m\ny"


def test_the_table_s_summary_line_shows_a_name_s_control_characters_escaped(
    tmp_path: Path,
) -> None:
    """The name's newline split the summary line in two, and its ESC sequences reached the
    terminal (colouring what followed); the table escapes them as messages do."""
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        NAME_WITH_CONTROLS + "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"
    )
    code, out, err = run("cost", plan)
    assert code == 0, err
    assert out.splitlines()[0].startswith("x\\x1b[31mRED\\x1b[0m\\ny (E190): fuel ")


SAMPLE_FIELD = Path(__file__).resolve().parents[2] / "flightplans" / "weather"
FIELD_PLAN = Path(__file__).resolve().parents[2] / "flightplans" / "e190-cyul-cyvr-field.yaml"


def _edited_field(tmp_path: Path, edit: object) -> Path:
    """The plan of the sample field, flown through a copy of its field edited by edit(nc)."""
    import shutil

    import netCDF4

    field = tmp_path / "field.nc"
    shutil.copy(SAMPLE_FIELD / "jet-2026-12-15-era5-layout.nc", field)
    with netCDF4.Dataset(field, "a") as nc:
        edit(nc)  # type: ignore[operator]
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        FIELD_PLAN.read_text().replace("weather/jet-2026-12-15-era5-layout.nc", str(field))
    )
    return plan


def _set_attr(variable: str, name: str, value: object) -> object:
    return lambda nc: nc[variable].setncattr(name, value)


@pytest.mark.needs_extra("weather")
@pytest.mark.parametrize(
    ("edit", "reason"),
    [
        # the 5 times were read as seconds since 1970 (right here, by chance); hours since 1900
        # without their units would be too
        (lambda nc: nc["valid_time"].delncattr("units"), "the times are plain numbers, without"),
        # a missing time (NaT) was sorted first, as the year -292 billion: a flight before the
        # field's first time was costed on it, one after a field's gap, across the gap
        (_set_attr("valid_time", "missing_value", 1797336000), "the times have missing values"),
        # a 360-day year's dates were read as days of the standard calendar
        (_set_attr("valid_time", "calendar", "360_day"), "dates in the calendar '360_day'"),
        # seconds labelled hours: the year 207007 crashed the message (a traceback)
        (_set_attr("valid_time", "units", "hours since 1970-01-01"), "beyond the years 1900"),
        (_set_attr("valid_time", "units", "seconds since 1700-01-01"), "beyond the years 1900"),
    ],
)
def test_a_field_s_times_are_cf_times_or_refused(
    tmp_path: Path, edit: object, reason: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("VNAV_CACHE_DIR", "off")
    plan = _edited_field(tmp_path, edit)
    code, out, err = run("cost", plan)
    assert code == 2 and out == "" and "Traceback" not in err, err
    assert err.startswith(f"Error: {plan}:13: weather: {tmp_path / 'field.nc'}: "), err
    assert reason in err, err


@pytest.mark.needs_extra("weather")
def test_a_field_the_readers_warn_of_is_one_line_and_no_warning(tmp_path: Path) -> None:
    """Times in hours read as seconds: xarray's SerializationWarning (twice, with the source
    line of vnav's reader) reached the terminal before vnav's one line; a library's warning
    is never printed by the command (unless python -W asks)."""
    import os
    import subprocess
    import sys

    plan = _edited_field(tmp_path, _set_attr("valid_time", "units", "hours since 1970-01-01"))
    env = {**os.environ, "VNAV_CACHE_DIR": "off"}
    env.pop("PYTHONWARNINGS", None)
    done = subprocess.run(
        [sys.executable, "-m", "vnav_cli", "cost", str(plan)],
        capture_output=True, text=True, env=env, check=False,
    )  # fmt: skip
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.count("\n") == 1 and "beyond the years 1900" in done.stderr, done.stderr
    assert "Warning" not in done.stderr


@pytest.mark.needs_extra("weather")
@pytest.mark.parametrize(
    ("edit", "reason"),
    [
        # levels in atm (1..0.15) were read as hPa; in kPa, refused only as beyond the
        # atmosphere model
        (_set_attr("pressure_level", "units", "atm"), "the pressure levels (pressure_level) are"),
        (_set_attr("pressure_level", "units", "kPa"), "are in 'kPa'; vnav reads them in hPa"),
        # axes in radians were read as degrees
        (_set_attr("longitude", "units", "radians"), "the longitude axis is in 'radians'"),
        (_set_attr("latitude", "units", "radians"), "the latitude axis is in 'radians'"),
        # a latitude of 120..165 was a field, and only its flights failed
        (lambda nc: nc["latitude"].__setitem__(slice(None), nc["latitude"][:] + 100.0),
         "the latitude axis runs 120..165, beyond -90..90 degrees"),
    ],
)  # fmt: skip
def test_a_field_s_axes_are_in_the_units_vnav_reads_or_refused(
    tmp_path: Path, edit: object, reason: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("VNAV_CACHE_DIR", "off")
    plan = _edited_field(tmp_path, edit)
    code, out, err = run("cost", plan)
    assert code == 2 and out == "" and "Traceback" not in err, err
    assert err.startswith(f"Error: {plan}:13: weather: {tmp_path / 'field.nc'}: "), err
    assert reason in err, err


@pytest.mark.needs_extra("weather")
def test_a_field_s_levels_in_pa_or_mbar_read_as_in_hpa(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("VNAV_CACHE_DIR", "off")
    costs = []
    for units, scale in (("hPa", 1.0), ("millibars", 1.0), ("Pa", 100.0)):

        def edit(nc: Any, units: str = units, scale: float = scale) -> None:
            nc["pressure_level"].units = units
            nc["pressure_level"][:] = nc["pressure_level"][:] * scale

        (tmp_path / units).mkdir()
        code, out, err = run("cost", _edited_field(tmp_path / units, edit), "-f", "csv")
        assert code == 0, err
        costs.append(out)
    assert costs[0] == costs[1] == costs[2]


@pytest.mark.parametrize(
    ("keys", "start"),
    [
        ("zfw_kg: 78000\n", "ZFW 78000 kg plus extra fuel 0 kg and the final reserve's 30 min"),
        ("zfw_kg: 77900\n", "ZFW 77900 kg plus extra fuel 0 kg"),
        ("zfw_kg: 50000\nreserves: {extra_kg: 30000}\n", "ZFW 50000 kg plus extra fuel 30000 kg"),
    ],
)
def test_a_fuel_plan_whose_final_reserve_is_heavier_than_the_aircraft_names_zfw_kg(
    tmp_path: Path, keys: str, start: str
) -> None:
    """ZFW + extra at or near MTOW failed as `plan.yaml: holding: weight_kg 78127.836863 is
    outside the table's grid 42600..78000`, naming no key, no line and nothing to change."""
    plan = tmp_path / "plan.yaml"
    plan.write_text("aircraft: A320\norigin: LFPG\ndestination: LEMD\n" + keys)
    code, out, err = run("cost", plan)
    assert code == 2 and out == "" and "Traceback" not in err, err
    assert err.startswith(f"Error: {plan}:4: zfw_kg: {start}"), err
    assert "the heaviest weight of the PDB's holding table, the aircraft's MTOW 78000 kg" in err
    assert err.rstrip().endswith("cut the payload or the extra fuel"), err
    assert len(err.splitlines()) == 1, err


def test_a_route_csv_of_fuel_plans_needs_no_weight_kg_column(tmp_path: Path) -> None:
    """A route file whose rows are all fuel plans (zfw_kg instead of weight_kg, as a plan
    gives it) was refused whole: 'no weight_kg column and no template giving it'."""
    routes = tmp_path / "fuel.csv"
    routes.write_text("origin,destination,aircraft,zfw_kg\nLFPG,LEMD,A320,60000\nLFPG,LEMD,A320,\n")
    out = tmp_path / "out.csv"
    code, _, err = run("batch", routes, "-j", "1", "-q", "-o", out)
    assert code == 1, err
    rows = list(csv.DictReader(out.open()))
    assert [r["status"] for r in rows] == ["ok", "error"]
    assert rows[0]["block_fuel_kg"] and rows[0]["weight_kg"]
    assert rows[1]["error"].startswith(f"{routes}:3: weight_kg: missing"), rows[1]["error"]
    routes.write_text("origin,destination,aircraft\nLFPG,LEMD,A320\n")
    code, _, err = run("batch", routes, "-j", "1", "-q")
    assert code == 2 and "Traceback" not in err, err
    assert err.startswith(f"Error: {routes}: no weight_kg column and no template giving it"), err
    assert "(or a zfw_kg column, for fuel plans)" in err, err


def _rewritten_field(tmp_path: Path, leave_out: str = "", t_at_first_time: bool = False) -> Path:
    """The plan of the sample field through a copy of its field without the variable
    `leave_out`, or with t on (level, latitude, longitude) only."""
    import netCDF4

    field = tmp_path / "field.nc"
    with (
        netCDF4.Dataset(SAMPLE_FIELD / "jet-2026-12-15-era5-layout.nc") as src,
        netCDF4.Dataset(field, "w") as nc,
    ):
        for name, dim in src.dimensions.items():
            nc.createDimension(name, len(dim))
        for name, var in src.variables.items():
            if name == leave_out:
                continue
            dims, attrs = var.dimensions, {a: var.getncattr(a) for a in var.ncattrs()}
            if name == "t" and t_at_first_time:
                dims = dims[1:]
            copy = nc.createVariable(
                name, var.datatype, dims, fill_value=attrs.pop("_FillValue", None)
            )
            copy.setncatts(attrs)
            if var.shape == ():
                copy.assignValue(var.getValue())
            else:
                copy[:] = var[:][0] if dims != var.dimensions else var[:]
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        FIELD_PLAN.read_text().replace("weather/jet-2026-12-15-era5-layout.nc", str(field))
    )
    return plan


@pytest.mark.needs_extra("weather")
@pytest.mark.parametrize(
    ("change", "reason"),
    [
        # the latitudes were the dimension's indexes, 0..45: a flight at 30-40 N was costed on
        # the field's 30-40th rows (65-55 N)
        ({"leave_out": "latitude"}, "the dimension latitude has no coordinate variable"),
        ({"leave_out": "pressure_level"}, "the dimension pressure_level has no coordinate"),
        # t without a time dimension: an IndexError traceback
        ({"t_at_first_time": True}, "t is on the dimensions (pressure_level, latitude, longitude)"),
    ],
)
def test_a_field_s_variables_are_on_its_four_coordinates_or_refused(
    tmp_path: Path, change: dict[str, Any], reason: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("VNAV_CACHE_DIR", "off")
    plan = _rewritten_field(tmp_path, **change)
    code, out, err = run("cost", plan, "--set", "origin={lat: 30, lon: -80}",
                         "--set", "destination={lat: 40, lon: -100}")  # fmt: skip
    assert code == 2 and out == "" and "Traceback" not in err, err
    assert err.startswith(f"Error: {plan}:13: weather: {tmp_path / 'field.nc'}: {reason}"), err


@pytest.mark.parametrize(
    ("value", "shown"),
    [
        ('!!int "071000"', "(YAML 1.1 reads it as 29184)"),  # octal: it flew at 29,184 ft
        ('!!int "9:40:00"', "(YAML 1.1 reads it as 34800)"),  # base 60: at 34,800 ft
        ('!!float "3_1000"', "(YAML 1.1 reads it as 31000)"),  # Python's float() reads it too
        ('!!int "0x7918"', "(YAML 1.1 reads it as 31000)"),
        ('!!int "3.1e4"', "is not an integer in plain decimal digits"),
        ('!<tag:yaml.org,2002:int> "031000"', "(YAML 1.1 reads it as 12800)"),
    ],
)
def test_a_number_tagged_int_or_float_is_read_by_the_plain_decimal_rule_too(
    tmp_path: Path, value: str, shown: str
) -> None:
    """`cruise_altitude_ft: !!int "071000"` costed a flight at 29,184 ft (YAML 1.1's octal),
    where the untagged 071000 is refused: a tag does not get a number past the rule."""
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        f"aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"
        f"cruise_altitude_ft: {value}\n"
    )
    code, out, err = run("cost", plan)
    assert code == 2 and out == "" and "Traceback" not in err, err
    assert err.startswith(f"Error: {plan}:5: cruise_altitude_ft: "), err
    assert shown in err, err
    code, out, err = run(
        "cost", "CYUL", "CYVR", "--aircraft", "E190", "--weight-kg", "45000",
        "--set", f"cruise_altitude_ft={value}",
    )  # fmt: skip
    assert code == 2 and out == "" and "Traceback" not in err, err
    assert "cruise_altitude_ft" in err and shown in err, err


@pytest.mark.parametrize("value", ['!!int "35000"', '!!float "35000"', '!!float "3.5e4"'])
def test_a_tagged_number_in_plain_decimal_is_that_number(tmp_path: Path, value: str) -> None:
    plan = tmp_path / "plan.yaml"
    base = "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"
    plan.write_text(f"{base}cruise_altitude_ft: {value}\n")
    plain = tmp_path / "plain.yaml"
    plain.write_text(f"{base}cruise_altitude_ft: 35000\n")
    code, out, err = run("cost", plan, "--format", "csv", "--totals")
    assert code == 0, err
    _, plain_out, _ = run("cost", plain, "--format", "csv", "--totals")
    # (the same figures: only the name, the file's, differs)
    assert out.splitlines()[1].split(",")[1:] == plain_out.splitlines()[1].split(",")[1:]


def _saved_as(tmp_path: Path, kind: str, encoding: str) -> tuple[object, ...]:
    """A sample plan, the baseline or an aircraft.yaml saved in `encoding` under tmp_path, and
    the command that reads it."""
    import shutil

    root = Path(__file__).resolve().parents[2]
    plan = root / "flightplans" / "e190-cyul-cyvr-4.yaml"
    if kind == "plan":
        target = tmp_path / "plan.yaml"
        args: tuple[object, ...] = ("cost", target)
        source = plan
    elif kind == "baseline":
        target = tmp_path / "baseline.yml"
        args = ("check", plan, "--baseline", target)
        source = root / "flightplans" / "baseline.yml"
    else:
        shutil.copytree(root / "pdb" / "E190", tmp_path / "E190")
        target = tmp_path / "E190" / "aircraft.yaml"
        args = ("pdb", "check", tmp_path / "E190")
        source = target
    target.write_bytes(source.read_text(encoding="utf-8").encode(encoding))
    return args


@pytest.mark.parametrize("encoding", ["utf-16", "utf-32"])
@pytest.mark.parametrize("kind", ["plan", "baseline", "aircraft.yaml"])
def test_a_file_saved_as_utf_16_or_32_is_named_as_such(
    tmp_path: Path, encoding: str, kind: str
) -> None:
    """Windows' "Unicode" text: the message said 'not UTF-8 text (byte 0)', and of a plan 'is
    it a flight plan?', where the byte-order mark says what the file is and what to do."""
    code, _, err = run(*_saved_as(tmp_path, kind, encoding))
    assert code == 2 and "Traceback" not in err
    name = encoding.upper()
    assert "not UTF-8 text" in err and f"; it is {name} text" in err and "save it as UTF-8" in err


@pytest.mark.parametrize("encoding", ["utf-16-le", "utf-16-be", "utf-32-le", "utf-32-be"])
@pytest.mark.parametrize("kind", ["plan", "baseline", "aircraft.yaml"])
def test_a_file_saved_as_utf_16_or_32_without_a_mark_is_named_as_such(
    tmp_path: Path, encoding: str, kind: str
) -> None:
    """Without a byte-order mark the bytes decode (a NUL byte is UTF-8), and the message was
    'character #x0000 is not allowed': it now says what the NUL bytes beside every character
    most likely are."""
    code, _, err = run(*_saved_as(tmp_path, kind, encoding))
    assert code == 2 and "Traceback" not in err
    name = encoding[:6].upper()
    assert f"it looks like {name} text without a byte-order mark" in err, err
    assert "save it as UTF-8" in err


def test_a_nul_byte_in_a_plan_is_called_binary_data_not_a_mis_saved_encoding(
    tmp_path: Path,
) -> None:
    target = tmp_path / "plan.yaml"
    target.write_bytes(b"origin: CYUL\ndestination: CYOW\x00\n")
    code, _, err = run("cost", target)
    assert code == 2 and "Traceback" not in err
    assert "plan.yaml:2" in err and "character #x0000 is not allowed (binary data)" in err, err
