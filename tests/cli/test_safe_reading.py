"""Safe reading: safe YAML loaders, bounded reads, and PDBs by name only from the search path."""

from __future__ import annotations

import os
import re
import threading
from pathlib import Path

import pytest
from click.testing import CliRunner

from tests.conftest import skip_unless_ci
from tests.pdbfactory import write_tiny_pdb
from vnav_cli.cli.main import cli
from vnav_cli.pdb import search
from vnav_cli.pdb.format import MAX_AIRCRAFT_BYTES, MAX_TABLE_BYTES
from vnav_cli.plan import MAX_PLAN_BYTES, parse_plan

ROOT = Path(__file__).resolve().parents[2]
PLAN = "aircraft: {}\norigin: CYUL\ndestination: CYYZ\nweight_kg: 45000\n"
# Every way PyYAML can build arbitrary objects, or read without the safe constructor.
UNSAFE_YAML = re.compile(
    r"yaml\.(load|load_all|full_load|full_load_all|unsafe_load|unsafe_load_all)\s*\("
    r"|\b(Full|Unsafe|C)?Loader\s*=\s*yaml\.(?!Safe)"
    r"|yaml\.(FullLoader|UnsafeLoader|Loader|CLoader|CFullLoader|CUnsafeLoader|Constructor)\b"
)


def test_yaml_is_only_read_with_safe_loaders() -> None:
    offenders = [
        f"{path.relative_to(ROOT)}:{number}: {line.strip()}"
        for path in sorted((ROOT / "vnav_cli").rglob("*.py"))
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if UNSAFE_YAML.search(line)
    ]
    assert offenders == []
    # The pattern does catch what it is meant to.
    assert UNSAFE_YAML.search("doc = yaml.load(text, Loader=yaml.FullLoader)")
    assert not UNSAFE_YAML.search("doc = yaml.safe_load(text)")


def test_the_reading_bounds() -> None:
    assert MAX_PLAN_BYTES == 1 << 20
    assert MAX_AIRCRAFT_BYTES == 1 << 20
    assert MAX_TABLE_BYTES == 64 << 20


def test_an_endless_file_is_read_no_further_than_the_bound(tmp_path: Path) -> None:
    if not Path("/dev/zero").exists():
        skip_unless_ci("needs /dev/zero")
    result = CliRunner().invoke(cli, ["cost", "/dev/zero"])
    assert result.exit_code == 2 and result.stderr == (
        "Error: /dev/zero: larger than 1 MiB; is it a flight plan?\n"
    )
    folder = write_tiny_pdb(tmp_path, "ZERO")
    (folder / "climb_ias.csv").unlink()
    (folder / "climb_ias.csv").symlink_to("/dev/zero")
    result = CliRunner().invoke(cli, ["pdb", "check", str(folder)])
    assert result.exit_code == 2
    assert f"{folder / 'climb_ias.csv'}: not a regular file" in result.stderr


@pytest.mark.parametrize("kind", ["device", "fifo"])
def test_a_weather_field_that_is_not_a_regular_file_is_refused_not_read_for_ever(
    tmp_path: Path, kind: str
) -> None:
    """`weather: zero.nc` leading to /dev/zero hashed an endless stream (the field cache's key),
    and a FIFO's open waited for a writer: in a plan, and with `vnav batch --weather -o`, whose
    resume record digests the field first."""
    field = tmp_path / "field.nc"
    if kind == "fifo":
        os.mkfifo(field)
    elif Path("/dev/zero").exists():
        field.symlink_to("/dev/zero")
    else:
        skip_unless_ci("needs /dev/zero")
    plan = tmp_path / "plan.yaml"
    plan.write_text(
        "aircraft: E190\norigin: CYUL\ndestination: CYYZ\nweight_kg: 45000\n"
        "weather: field.nc\ndeparture_time: 2026-12-15T10:00:00Z\n"
    )
    result = CliRunner().invoke(cli, ["cost", str(plan)])
    assert result.exit_code == 2 and "Traceback" not in result.stderr, result.stderr
    assert result.stderr.startswith(f"Error: {plan}:5: weather: ")
    assert "field.nc: not a regular file; a weather field is read from a NetCDF or GRIB2" in (
        result.stderr
    )
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg,departure_time\n"
        "CYUL,CYYZ,E190,45000,2026-12-15T10:00:00Z\n"
    )
    out = tmp_path / "out.csv"
    args = ["batch", str(routes), "--weather", str(field), "-j", "1", "-q", "-o", str(out)]
    result = CliRunner().invoke(cli, args)
    # --weather is refused as the option it is, before anything is written (82578c6; it gave
    # every route an error row, exit 1)
    assert result.exit_code == 2 and "Traceback" not in result.stderr, result.stderr
    assert "'--weather'" in result.stderr and "is not a regular file" in result.stderr
    assert not out.exists()
    # a route file's weather column naming it: that route's error row, the batch goes on
    routes.write_text(
        "origin,destination,aircraft,weight_kg,weather,departure_time\n"
        f"CYUL,CYYZ,E190,45000,{field},2026-12-15T10:00:00Z\n"
    )
    result = CliRunner().invoke(cli, ["batch", str(routes), "-j", "1", "-q", "-o", str(out)])
    assert result.exit_code == 1 and "Traceback" not in result.stderr, result.stderr
    assert "not a regular file; a weather field is read from a NetCDF" in out.read_text()


def test_a_template_read_from_a_pipe_is_recorded_by_its_values_for_resume(
    tmp_path: Path,
) -> None:
    """`vnav batch routes.csv -t <(gen) -o out.csv` waited for ever: the resume record read the
    template's pipe a second time, to digest it."""
    fifo = tmp_path / "template.yaml"
    os.mkfifo(fifo)
    writer = threading.Thread(target=lambda: fifo.write_text("aircraft: E190\nweight_kg: 45000\n"))
    writer.start()
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination\nCYUL,CYYZ\n")
    out = tmp_path / "out.csv"
    result = CliRunner().invoke(cli, ["batch", str(routes), "-t", str(fifo), "-q", "-j", "1",
                                      "-o", str(out)])  # fmt: skip
    writer.join(timeout=10)
    assert result.exit_code == 0, result.stderr
    assert out.read_text().count("\n") == 2


@pytest.fixture
def here(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A working folder holding PDB folders named like aircraft: one new, one like a shipped one."""
    write_tiny_pdb(tmp_path, "ZZ99")
    write_tiny_pdb(tmp_path, "E190")
    (tmp_path / "plans").mkdir()
    write_tiny_pdb(tmp_path / "plans", "ZZ98")
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("VNAV_PDB_PATH", raising=False)
    search._read_cached.cache_clear()
    return tmp_path


@pytest.mark.parametrize(
    ("plan", "aircraft"),
    [("plan.yaml", "ZZ99"), ("plan.yaml", "zz99"), ("plans/plan.yaml", "ZZ98")],
)
def test_a_folder_named_like_the_aircraft_is_not_picked_up(
    here: Path, plan: str, aircraft: str
) -> None:
    (here / plan).write_text(PLAN.format(aircraft))
    result = CliRunner().invoke(cli, ["cost", plan])
    assert result.exit_code == 2 and result.stdout == ""
    assert result.stderr.startswith(f"Error: {plan}:1: aircraft: unknown aircraft '{aircraft}'")
    result = CliRunner().invoke(cli, ["pdb", "info", aircraft])
    assert result.exit_code == 2 and "unknown aircraft" in result.stderr


def test_a_shipped_name_is_the_shipped_pdb_even_beside_a_folder_of_that_name(here: Path) -> None:
    _, pdb = parse_plan(PLAN.format("E190"), "plan.yaml")
    assert pdb.path == (ROOT / "pdb" / "E190").resolve()
    assert pdb.aircraft.mtow_kg != 78000.0  # the tiny PDB's


@pytest.mark.parametrize("aircraft", ["./ZZ99", str(Path("plans") / "ZZ98")])
def test_an_explicit_path_opens_that_folder(here: Path, aircraft: str) -> None:
    _, pdb = parse_plan(PLAN.format(aircraft) + "cruise_altitude_ft: 5000\n", "plan.yaml")
    assert pdb.path == (here / aircraft).resolve()
    assert pdb.aircraft.mtow_kg == 78000.0


@pytest.mark.parametrize(
    "command",
    [
        "batch <(cat routes.csv) -q -j 1",  # the route file's aircraft column
        "batch plain.csv -t <(cat template.yaml) -q -j 1",  # the template's aircraft
        "cost <(cat plan.yaml) -f csv --totals",  # the plan's
    ],
)
def test_paths_in_a_piped_file_are_relative_to_the_current_folder(
    tmp_path: Path, command: str
) -> None:
    """A pipe is read as /dev/fd/63: './myE190' was looked for as /dev/fd/myE190, where no
    file's folder is. As for standard input, the current folder is the pipe's."""
    import shutil
    import subprocess
    import sys

    shutil.copytree(ROOT / "pdb" / "E190", tmp_path / "myE190")
    (tmp_path / "routes.csv").write_text(
        "origin,destination,aircraft,weight_kg\nCYUL,CYYZ,./myE190,45000\n"
    )
    (tmp_path / "plain.csv").write_text("origin,destination,weight_kg\nCYUL,CYYZ,45000\n")
    (tmp_path / "template.yaml").write_text("aircraft: ./myE190\n")
    (tmp_path / "plan.yaml").write_text(PLAN.format("./myE190"))
    if shutil.which("bash") is None:
        skip_unless_ci("needs bash for a pipe (<(...))")
    done = subprocess.run(
        ["bash", "-c", f"{sys.executable} -m vnav_cli {command}"],
        cwd=tmp_path, capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert "1539.52" in done.stdout  # pdb/E190's fuel for the flight
