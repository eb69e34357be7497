"""A file name that can only name a folder is refused wherever vnav reads or writes a file.

pathlib drops a trailing slash and a trailing `/.`: Path("out/.") is Path("out"). So `-o out/.`
wrote a file named out, and `vnav cost plan.yaml/.` read plan.yaml (9857253 refused the slash
only). One rule, vnav_cli.outputs.folder_name, for command-line names and plan keys alike.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.cli.test_hostile_options import BASELINE, PLAN, assert_usage_error, run


@pytest.mark.parametrize(
    ("name", "why"),
    [
        ("out/", "ends in a slash"),
        ("out/.", "ends in . or .."),
        ("out/..", "ends in . or .."),
        (".", "ends in . or .."),
        ("..", "ends in . or .."),
        ("a/b/.", "ends in . or .."),
        ("out", None),
        ("out.csv", None),
        ("./out.csv", None),
        ("../out.csv", None),
        (".hidden", None),
        ("out..csv", None),
        ("...", None),
    ],
)
def test_folder_name(name: str, why: str | None) -> None:
    from vnav_cli.outputs import folder_name

    assert folder_name(name) == why


@pytest.mark.parametrize("tail", ["/.", "/.."])
@pytest.mark.parametrize(
    ("args", "option"),
    [
        (("cost", PLAN, "-o", "{out}{tail}"), "-o"),
        (("batch", "{routes}", "-o", "{out}{tail}"), "-o"),
        (("schema", "plan", "-o", "{out}{tail}"), "-o"),
        (("check", PLAN, "--baseline", BASELINE, "-f", "json", "-o", "{out}{tail}"), "-o"),
        (("batch", "{routes}{tail}"), "ROUTES"),
        (("check", PLAN, "--baseline", "{routes}{tail}"), "--baseline"),
    ],
)
def test_a_name_ending_in_a_dot_part_is_refused(
    tmp_path: Path, args: tuple[object, ...], option: str, tail: str
) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,45000\n")
    (tmp_path / "out").mkdir()
    names = {"out": tmp_path / "out", "routes": routes, "tail": tail}
    code, out, err = run(*(str(a).format(**names) for a in args))
    assert_usage_error(code, out, err, option, "ends in . or .., which names a folder")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out", "routes.csv"]
    assert not list((tmp_path / "out").iterdir())


def test_a_plan_name_ending_in_slash_dot_is_not_read_as_the_file(tmp_path: Path) -> None:
    plan = tmp_path / "p.yaml"
    plan.write_text("origin: CYUL\ndestination: CYYZ\naircraft: E190\nweight_kg: 45000\n")
    code, out, err = run("cost", f"{plan}/.")
    assert code != 0 and out == "" and "Traceback" not in err, (code, out, err)
    assert f"{plan}/.: ends in . or .., which names a folder; give a plan file" in err


def test_a_weather_key_naming_a_folder_is_refused(tmp_path: Path) -> None:
    """`weather: field.nc/.` read field.nc."""
    plan = tmp_path / "p.yaml"
    plan.write_text(
        "origin: CYUL\ndestination: CYYZ\naircraft: E190\nweight_kg: 45000\n"
        "departure_time: 2026-12-15T10:00:00Z\nweather: field.nc/.\n"
    )
    code, out, err = run("cost", plan)
    assert code != 0 and out == "" and "Traceback" not in err, (code, out, err)
    assert "p.yaml:6: weather: 'field.nc/.' names a folder; give a NetCDF or GRIB2 file" in err


@pytest.mark.parametrize("kind", ["device", "fifo"])
def test_batch_weather_that_is_not_a_regular_file_is_a_usage_error(
    tmp_path: Path, kind: str
) -> None:
    """`--weather /dev/zero` started the batch and gave every row 'not a regular file' (exit 1);
    a folder was refused at once (exit 2). Now a device or FIFO is refused as the folder is,
    before anything is written."""
    import os

    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,45000\n")
    if kind == "device":
        field = "/dev/zero"
    else:
        field = str(tmp_path / "fifo")
        os.mkfifo(field)
    code, out, err = run("batch", routes, "--weather", field, "-o", tmp_path / "out.csv")
    assert_usage_error(code, out, err, "--weather", "is not a regular file")
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["routes.csv", *(["fifo"] if kind == "fifo" else [])]
    )
