"""What users look for: --version, `vnav airports`, shell completion, VNAV_ variables, the
progress line of `vnav validate`."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from importlib import metadata
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
FLIGHTPLANS = ROOT / "flightplans"
E190 = FLIGHTPLANS / "e190-cyul-cyvr-4.yaml"


def run(*args: object, env: dict[str, str] | None = None) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args], env=env)
    return result.exit_code, result.stdout, result.stderr


def test_version_names_vnav_the_shipped_pdbs_and_airportsdata() -> None:
    code, out, _ = run("--version")
    assert code == 0
    lines = out.splitlines()
    assert lines[0] == f"vnav {metadata.version('vnav-cli')}"
    shipped = len(list((ROOT / "pdb").glob("*/aircraft.yaml")))
    assert re.fullmatch(
        rf"shipped PDBs: {shipped} types built with openap 2\.6\.2, content [0-9a-f]{{12}}",
        lines[1],
    ), lines[1]
    assert lines[2] == f"airportsdata {metadata.version('airportsdata')}"


def test_the_pdb_digest_of_version_moves_with_a_table(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import shutil

    from vnav_cli import versions
    from vnav_cli.pdb import search

    copy = tmp_path / "pdb"
    shutil.copytree(ROOT / "pdb" / "E190", copy / "E190")
    monkeypatch.setattr(search, "shipped_pdb_dir", lambda: copy)
    before = versions.shipped_pdbs()
    assert before.startswith("1 types built with openap 2.6.2, content ")
    table = copy / "E190" / "cruise_mach.csv.gz"
    table.write_bytes(table.read_bytes() + b"\0")
    assert versions.shipped_pdbs() != before


def test_airportsdata_range_is_pinned() -> None:
    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    pin = re.search(r'"airportsdata>=(\d{8}),<(\d{8})"', text)
    assert pin is not None, "airportsdata needs a lower and an upper bound"
    installed = int(metadata.version("airportsdata"))
    assert int(pin.group(1)) <= installed < int(pin.group(2))


@pytest.mark.parametrize(
    ("query", "first"),
    [
        ("LFPG", "LFPG"), ("cdg", "LFPG"), ("zürich", "LSZH"), ("los angeles", "KLAX"),
        # a name as it is printed, punctuation and all, and letters with a stroke or a ligature
        # written plain (each found nothing: a hostile-input review)
        ("Paris-Orly", "LFPO"), ("Paris-Orly Airport", "LFPO"), ("Wilkes-Barre", "KWBW"),
        ("tromso", "ENTC"), ("Tromsø", "ENTC"), ("lodz", "EPLL"), ("Łódź", "EPLL"),
    ],
)  # fmt: skip
def test_airports_by_code_name_or_city(query: str, first: str) -> None:
    code, out, _ = run("airports", *query.split())
    assert code == 0
    head, _rule, row, *_ = out.splitlines()
    assert head.split()[:3] == ["icao", "iata", "name"] and "(deg)" in head and "(ft)" in head
    assert row.split()[0] == first


def test_airports_tsv_and_nothing_found() -> None:
    code, out, _ = run("airports", "CYUL", "--format", "tsv")
    assert code == 0
    header, row = out.splitlines()[:2]
    cells = row.split("\t")
    assert header.split("\t")[0] == "icao" and cells[:2] == ["CYUL", "YUL"]
    assert abs(float(cells[5]) - 45.47) < 0.01 and abs(float(cells[6]) + 73.74) < 0.01
    code, out, err = run("airports", "qxqxqxq")
    assert (code, out, err) == (1, "", "no airport matches 'qxqxqxq'\n")


def test_airports_says_how_many_it_did_not_show() -> None:
    """Found by a hostile-input review: `vnav airports international` printed 20 rows and no
    word of the hundreds more that match."""
    code, out, err = run("airports", "paris", "--format", "tsv")
    rows = out.splitlines()[1:]
    total = int(err.split(" of ")[1].split()[0])
    assert code == 0 and len(rows) == 20 and total > 20
    assert err == f"20 of {total} airports shown; -n {total} shows all\n"
    code, out, err = run("airports", "paris", "-n", str(total), "--format", "tsv")
    assert code == 0 and len(out.splitlines()) == total + 1 and err == ""


def _complete(*words: str) -> list[str]:
    env = {
        **os.environ,
        "COMP_WORDS": " ".join(("vnav", *words)),
        "COMP_CWORD": str(len(words)),
        "_VNAV_COMPLETE": "bash_complete",
        "PYTHONPATH": str(ROOT),
        "VNAV_PDB_PATH": "",
    }
    done = subprocess.run(
        [sys.executable, "-m", "vnav_cli"], env=env, capture_output=True, text=True, cwd=ROOT
    )
    assert done.returncode == 0, done.stderr
    return [line.split(",", 1)[1] for line in done.stdout.splitlines()]


def test_completion_of_pdb_names_and_plan_files() -> None:
    assert _complete("cost", "--aircraft", "B7") == ["B738", "B752", "B77W", "B789"]
    assert _complete("pdb", "info", "a3") == ["A319", "A320", "A321", "A333", "A359"]
    plans = _complete("cost", "flightplans/e190-cyul")
    expected = sorted(f"flightplans/{p.name}" for p in FLIGHTPLANS.glob("e190-cyul*.y*ml"))
    assert plans == expected and "flightplans/e190-cyul-cyvr-4.yaml" in plans
    assert "flightplans/" in _complete("check", "fl")
    assert "--baseline" in _complete("check", "--b")


def test_vnav_variables_set_options_and_help_names_them() -> None:
    code, out, _ = run("check", "--help")
    assert "VNAV_CHECK_RTOL" in out and "VNAV_CHECK_UPDATE" not in out
    code, out, _ = run("batch", "--help")
    assert "VNAV_BATCH_JOBS" in out and "VNAV_BATCH_RESUME" not in out
    code, out, _ = run("cost", E190, "--format", "json", env={"VNAV_COST_FORMAT": "csv"})
    assert code == 0 and out.startswith("[")  # the command line wins
    code, out, _ = run("cost", E190, env={"VNAV_COST_FORMAT": "csv", "VNAV_COST_TOTALS": "1"})
    assert code == 0 and out.startswith("name,aircraft,fuel_kg,")
    code, _, err = run("cost", E190, env={"VNAV_COST_FORMAT": "xml"})
    assert code == 2 and "'xml' is not one of" in err


def test_a_bad_value_names_its_variable_only_when_it_came_from_one() -> None:
    """click named the variable (env var: 'VNAV_CHECK_RTOL') beside every bad value of an
    option that has one, even one typed on the command line, sending the user to a variable
    they never set."""
    baseline = FLIGHTPLANS / "baseline.yml"
    code, _, err = run("check", E190, "--baseline", baseline, "--rtol", "abc")
    assert code == 2 and "Invalid value for '--rtol': 'abc'" in err and "env var" not in err
    code, _, err = run("check", E190, "--baseline", baseline, env={"VNAV_CHECK_RTOL": "abc"})
    assert code == 2 and "'--rtol' (env var: 'VNAV_CHECK_RTOL'): 'abc'" in err
    # the command line wins over a variable set as well, and is the one named
    env = {"VNAV_CHECK_RTOL": "0.5"}
    code, _, err = run("check", E190, "--baseline", baseline, "--rtol", "-1", env=env)
    assert code == 2 and "Invalid value for '--rtol': " in err and "env var" not in err
    # a missing option can still be given by its variable: the message says which
    code, _, err = run("check", E190)
    assert code == 2 and "VNAV_CHECK_BASELINE" in err
    code, _, err = run("cost", E190, "--format", "xml")
    assert code == 2 and "Invalid value for '-f' / '--format': 'xml'" in err


def test_no_click_call_that_click_9_removes() -> None:
    for path in (ROOT / "vnav_cli").rglob("*.py"):
        assert "get_text_stream" not in path.read_text(encoding="utf-8"), path


@pytest.mark.needs_extra("model")
def test_validate_progress_line_only_when_asked(tmp_path: Path) -> None:
    code, _, err = run("validate", E190, "--format", "csv")
    assert code == 0 and err == ""  # not a terminal: no progress
    code, _, err = run("validate", E190, E190, "--format", "csv", "--progress")
    assert code == 0
    first, second = err.splitlines()
    assert first == f"[1/2] {E190}"
    assert re.fullmatch(
        rf"\[2/2\] {re.escape(str(E190))} \(\d+ s so far, about \d+:\d\d left\)", second
    )


def test_progress_line_says_the_time_left() -> None:
    from vnav_cli.cli.validate_cmd import progress_line

    assert progress_line(1, 22, "a.yaml", 0.0) == "[1/22] a.yaml"
    assert progress_line(3, 22, "a.yaml", 40.0) == "[3/22] a.yaml (40 s so far, about 6:40 left)"
