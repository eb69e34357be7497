"""docs/batch.md's two examples are what `vnav batch` writes today (they had drifted twice,
unseen: a column added, figures of earlier engines, the columns a `cut` picked), and what it
says of exit statuses and limits is what the code does."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DOC = (ROOT / "docs" / "batch.md").read_text(encoding="utf-8")


def _after(command: str) -> str:
    """The lines the doc shows after `$ command`, up to the next `$ ` or the block's end."""
    start = DOC.index(f"$ {command}\n") + len(command) + 3
    end = min(i for i in (DOC.find("\n$ ", start), DOC.index("\n```", start)) if i >= 0)
    return DOC[start : end + 1]


def _vnav(folder: Path, *args: str) -> int:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    command = [sys.executable, "-m", "vnav_cli", *args]
    proc = subprocess.run(command, cwd=folder, env=env, check=False, capture_output=True)
    return proc.returncode


def test_the_batch_example_writes_the_results_shown(tmp_path: Path) -> None:
    (tmp_path / "routes.csv").write_text(_after("cat routes.csv"), encoding="utf-8")
    shutil.copy(ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml", tmp_path / "plan.yaml")
    _vnav(tmp_path, "batch", "routes.csv", "--template", "plan.yaml", "-o", "results.csv", "-q")
    got = (tmp_path / "results.csv").read_text(encoding="utf-8")
    assert got == _after("cat results.csv")


def test_the_fuel_plan_example_cuts_the_columns_shown(tmp_path: Path) -> None:
    (tmp_path / "fuel.csv").write_text(_after("cat fuel.csv"), encoding="utf-8")
    _vnav(tmp_path, "batch", "fuel.csv", "-o", "fuel-results.csv", "-q")
    command = (
        "vnav batch fuel.csv -o fuel-results.csv -q && cut -d, -f1-4,35,36,38 fuel-results.csv"
    )
    shown = _after(command).splitlines()
    rows = (tmp_path / "fuel-results.csv").read_text(encoding="utf-8").splitlines()
    cut = [
        ",".join(c for k, c in enumerate(r.split(","), 1) if k <= 4 or k in (35, 36, 38))
        for r in rows
    ]
    assert cut == shown
    assert shown[0] == "row,name,origin,destination,block_fuel_kg,block_co2_kg,tow_kg"


def _exit_statuses() -> dict[int, str]:
    """The doc's table of exit statuses: status -> when."""
    table = DOC[DOC.index("**Exit status**") :].split("\n\n")[1]
    rows = re.findall(r"^\| (\d+) \| (.*) \|$", table, re.MULTILINE)
    return {int(status): when for status, when in rows}


def test_the_exit_statuses_are_those_the_doc_gives(tmp_path: Path) -> None:
    """The doc said 1 for a batch that could not start (a route file without an origin
    column, an unreadable template): it exits 2, as every command does for bad input."""
    statuses = _exit_statuses()
    assert sorted(statuses) == [0, 1, 2, 130, 143], statuses
    (tmp_path / "ok.csv").write_text(
        "origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,45000\n"
    )
    (tmp_path / "bad.csv").write_text(
        "origin,destination,aircraft,weight_kg\nCYUL,XXXX,E190,45000\n"
    )
    (tmp_path / "no-origin.csv").write_text("destination,aircraft\nCYYZ,E190\n")
    (tmp_path / "unknown.csv").write_text("origin,destination,cruise_altitude\nCYUL,CYYZ,1\n")
    (tmp_path / "bad.yaml").write_text("aircraft: [\n")
    cases = [
        ("every route was costed", ["ok.csv"]),
        ("at least one route has an error row", ["bad.csv"]),
        ("could not be written", ["ok.csv", "-o", "/dev/full"]),
        ("a missing file", ["missing.csv"]),
        ("without an `origin` column", ["no-origin.csv"]),
        ("with an unknown column", ["unknown.csv"]),
        ("an unreadable template", ["ok.csv", "-t", "bad.yaml"]),
    ]
    for said, args in cases:
        if "/dev/full" in args and not Path("/dev/full").exists():
            continue
        status = _vnav(tmp_path, "batch", *args, "-q", "-j", "1")
        assert said in statuses[status], (said, status, statuses)


def test_the_yaml_route_file_limits_are_the_codes() -> None:
    """The doc said a YAML route file is read up to 64 MiB in one place and 8 MiB in another;
    the code reads 8 MiB and 200,000 values."""
    from vnav_cli.batch.routes import MAX_YAML_BYTES, MAX_YAML_VALUES

    text = " ".join(DOC.split())
    limits = re.findall(
        r"YAML route file (?:is read whole \(at most|holds at most) ([\d,]+) MiB", text
    )
    assert limits and set(limits) == {f"{MAX_YAML_BYTES >> 20}"}, limits
    values = re.findall(r"at most [\d,]+ MiB and ([\d,]+) values", text)
    assert values and set(values) == {f"{MAX_YAML_VALUES:,}"}, values
