"""`vnav batch` end to end: route files, template, error rows, formats, order, resume, Dask."""

from __future__ import annotations

import csv
import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
E190_PLAN = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
GOLDEN_E190 = ROOT / "tests" / "golden" / "e190-cyul-cyvr-4.json"
TOTALS = ("fuel_kg", "time_min", "cost_kg", "distance_nm", "landing_weight_kg", "toc_nm", "tod_nm")

MIXED = """\
origin,destination,aircraft,weight_kg,cruise_altitude_ft,cruise_mach,isa_dev_c,cost_index
CYUL,CYVR,E190,47000,35000,0.78,,
LFPG,LEMD,A320,70000,,,12,30
KJFK,KMIA,B738,90000,,,,
XXXX,KMIA,B738,70000,,,,
LFPG,LFPB,E190,45000,,,,
KLAX,KMSP,E190,45000,37000,0.76,-5,
CYUL,CYYZ,A333,190000,33000,,,
"""
MIXED_ROUTES = 7


def run(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, list(args))
    return result.exit_code, result.stdout, result.stderr


def write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def rows_of(text: str) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(text)))


@pytest.fixture
def mixed(tmp_path: Path) -> Path:
    return write(tmp_path / "routes.csv", MIXED)


def test_help_has_examples() -> None:
    code, out, _ = run("batch", "--help")
    assert code == 0 and "Examples:" in out and "--resume" in out and "--scheduler" in out


def test_template_route_costs_as_vnav_cost(tmp_path: Path) -> None:
    routes = write(tmp_path / "routes.csv", "origin,destination\nCYUL,CYVR\n")
    code, out, err = run("batch", str(routes), "--template", str(E190_PLAN), "--jobs", "1")
    assert code == 0, err
    (row,) = rows_of(out)
    golden = json.loads(GOLDEN_E190.read_text(encoding="utf-8"))[0]["totals"]
    for key in TOTALS:
        assert float(row[key]) == golden[key], key
    assert (row["row"], row["name"], row["status"], row["error"]) == ("1", "CYUL-CYVR", "ok", "")
    assert "1 route: 1 ok, 0 errors (1 costed in " in err


def test_template_overrides_and_empty_cells(tmp_path: Path) -> None:
    routes = write(
        tmp_path / "routes.csv",
        "name,origin,destination,weight_kg,cruise_mach\n"
        "same,CYUL,CYVR,,\n"
        "lighter,CYUL,CYVR,44000,\n"
        "slower,CYUL,CYVR,,0.74\n"
        ",KLAX,KMSP,,\n",
    )
    code, out, err = run("batch", str(routes), "--template", str(E190_PLAN), "--jobs", "1")
    assert code == 0, err
    got = {r["name"]: r for r in rows_of(out)}
    golden = json.loads(GOLDEN_E190.read_text(encoding="utf-8"))[0]["totals"]
    assert float(got["same"]["fuel_kg"]) == golden["fuel_kg"]
    assert float(got["lighter"]["fuel_kg"]) < golden["fuel_kg"]
    assert float(got["slower"]["time_min"]) > golden["time_min"]
    assert got["slower"]["cruise_mach"] == "0.74"
    # An empty cell shows the value flown: the template's weight, the template's Mach.
    assert got["same"]["weight_kg"] == "47000" and got["same"]["cruise_mach"] == "0.78"
    # Keys the route file has no column for show too (the template's, or the aircraft's).
    assert got["same"]["cruise_altitude_ft"] == "35000" and got["same"]["aircraft"] == "E190"
    assert "KLAX-KMSP" in got  # an empty name takes the default, not the template's name
    header = out.splitlines()[0].split(",")
    assert header[:6] == ["row", "name", "origin", "destination", "weight_kg", "cruise_mach"]


def test_error_rows_keep_the_batch_going(mixed: Path) -> None:
    code, out, err = run("batch", str(mixed), "--jobs", "1")
    assert code == 1
    rows = rows_of(out)
    assert [r["row"] for r in rows] == [str(i) for i in range(1, MIXED_ROUTES + 1)]
    status = [r["status"] for r in rows]
    assert status == ["ok", "ok", "error", "error", "error", "ok", "ok"]
    reasons = [r["error"] for r in rows]
    assert reasons[2] == f"{mixed}:4: weight_kg: 90000 is above the aircraft's MTOW 79000 kg"
    assert reasons[3].startswith(f"{mixed}:5: origin: unknown airport 'XXXX'")
    assert reasons[4].startswith(f"{mixed}:6: the route of 5.0 nm is too short")
    for r in rows:
        assert (r["fuel_kg"] == "") == (r["status"] == "error")
    assert f"{MIXED_ROUTES} routes: 4 ok, 3 errors" in err
    assert f"  row 3: {mixed}:4: weight_kg: 90000 is above" in err
    assert "Traceback" not in err


def test_a_value_from_the_template_is_named_as_such(tmp_path: Path) -> None:
    template = write(tmp_path / "t.yaml", "aircraft: E190\nweight_kg: 45000\ncruise_mach: 0.9\n")
    routes = write(
        tmp_path / "r.csv", "origin,destination,cruise_mach\nCYUL,CYVR,\nCYUL,CYVR,0.8\n"
    )
    code, out, _ = run("batch", str(routes), "--template", str(template), "--jobs", "1")
    assert code == 1
    first, second = rows_of(out)
    assert first["error"] == (
        f"{routes}:2: cruise_mach: 0.9 is above the aircraft's MMO 0.82 "
        f"(the template's value, {template}:3)"
    )
    assert second["status"] == "ok"


def test_bad_values_in_cells(tmp_path: Path) -> None:
    routes = write(
        tmp_path / "r.csv",
        "origin,destination,aircraft,weight_kg,isa_dev_c\n"
        "CYUL,CYVR,E190,heavy,\n"
        "CYUL,CYVR,E190,45000,nan\n"
        "CYUL,CYVR,E190,45000,4,5\n"
        "CYUL,CYVR,E190,4.5e4,\n",
    )
    code, out, _ = run("batch", str(routes), "--jobs", "1")
    assert code == 1
    rows = rows_of(out)
    assert rows[0]["error"].startswith(f"{routes}:2: weight_kg: expected a number")
    assert "text 'heavy'" in rows[0]["error"]
    assert rows[1]["error"].startswith(f"{routes}:3: isa_dev_c: expected")
    assert rows[2]["error"].startswith(f"{routes}:4: 6 cells, the header has 5")
    assert rows[3]["status"] == "ok"


@pytest.mark.parametrize(
    ("header", "template", "expected"),
    [
        ("destination,aircraft,weight_kg", None, "no origin column"),
        ("origin,destination", None, "no aircraft column and no template giving it"),
        ("origin,destination,aircraft", None, "no weight_kg column"),
        ("origin,destination,cruise_altitude", "E190", "did you mean 'cruise_altitude_ft'?"),
        ("origin,destination,step_climbs", "E190", "step_climbs: a list"),
        # (every filled cell was an error row: 'expected a mapping ..., got text')
        (
            "origin,destination,zfw_kg,reserves",
            "E190",
            "reserves: a list or mapping, which a "
            "CSV cell cannot hold; give reserves in the template, or use a YAML route file",
        ),
        ("origin,destination,origin", "E190", "origin: the column appears twice"),
    ],
)
def test_route_files_refused_before_costing(
    tmp_path: Path, header: str, template: str | None, expected: str
) -> None:
    routes = write(tmp_path / "r.csv", header + "\n")
    args = ["batch", str(routes)]
    if template:
        args += ["--template", str(E190_PLAN)]
    code, out, err = run(*args)
    assert code == 2 and out == ""
    assert expected in err and len(err.strip().splitlines()) == 1, err


def test_bad_invocations(tmp_path: Path, mixed: Path) -> None:
    code, _, err = run("batch", str(tmp_path / "missing.csv"))
    assert code == 2 and "does not exist" in err
    bad = write(tmp_path / "bad.yaml", "aircraft: E190\ncruise_altitude: 3\n")
    code, _, err = run("batch", str(mixed), "--template", str(bad))
    assert code == 2
    assert err.strip() == (
        f"Error: {bad}:2: cruise_altitude: unknown key 'cruise_altitude'; "
        "did you mean 'cruise_altitude_ft'?"
    )
    broken = write(tmp_path / "broken.yaml", "aircraft: [E190\n")
    code, _, err = run("batch", str(mixed), "--template", str(broken))
    assert code == 2 and "malformed YAML" in err and "Traceback" not in err
    code, _, err = run("batch", str(mixed), "--resume")
    assert code == 2 and "give it with -o" in err
    code, _, err = run("batch", str(mixed), "-o", str(mixed))
    assert code == 2 and "is also an input" in err


def test_yaml_route_file(tmp_path: Path) -> None:
    routes = write(
        tmp_path / "routes.yaml",
        "- {origin: CYUL, destination: CYVR, aircraft: E190, weight_kg: 47000,\n"
        "   cruise_altitude_ft: 35000, cruise_mach: 0.78, climb_ias_kt: 290, climb_mach: 0.76,\n"
        "   descent_mach: 0.78, descent_ias_kt: 290}\n"
        "- name: steps\n"
        "  origin: LFPG\n"
        "  destination: LEMD\n"
        "  aircraft: A320\n"
        "  weight_kg: 70000\n"
        "  step_climbs: [{at_nm: 250, altitude_ft: 37000}]\n"
        "- origin: CYUL\n"
        "  destination: {lat: 43.68, lon: -79.63}\n"
        "  aircraft: E190\n"
        "  weight_kg: 99000\n"
        "- just text\n",
    )
    code, out, err = run("batch", str(routes), "--jobs", "1")
    assert code == 1, err
    rows = rows_of(out)
    golden = json.loads(GOLDEN_E190.read_text(encoding="utf-8"))[0]["totals"]
    assert float(rows[0]["fuel_kg"]) == golden["fuel_kg"]
    assert rows[1]["name"] == "steps" and rows[1]["status"] == "ok"
    assert rows[1]["step_climbs"] == '[{"at_nm":250,"altitude_ft":37000}]'
    assert rows[2]["destination"] == '{"lat":43.68,"lon":-79.63}'
    assert rows[2]["name"] == "CYUL-43.68,-79.63"
    # the line of the key itself, as in a flight-plan file
    assert rows[2]["error"].startswith(f"{routes}:13: weight_kg: 99000 is above")
    assert rows[3]["error"] == f"{routes}:14: expected a flight-plan mapping"


def test_json_lines_output(mixed: Path) -> None:
    code, out, _ = run("batch", str(mixed), "--format", "json", "--jobs", "1")
    assert code == 1
    _, csv_out, _ = run("batch", str(mixed), "--jobs", "1")
    objects = [json.loads(line) for line in out.splitlines()]
    assert len(objects) == MIXED_ROUTES
    header = csv_out.splitlines()[0].split(",")
    for obj, row in zip(objects, rows_of(csv_out), strict=True):
        assert list(obj) == header
        assert obj["row"] == int(row["row"]) and obj["status"] == row["status"]
        if obj["status"] == "ok":
            assert obj["fuel_kg"] == float(row["fuel_kg"]) and obj["error"] is None
        else:
            assert obj["fuel_kg"] is None and obj["error"] == row["error"]


@pytest.mark.parametrize("phases", [(), ("--phases",)])
def test_json_lines_write_a_routes_numbers_as_numbers(
    tmp_path: Path, phases: tuple[str, ...]
) -> None:
    """A route's own cells of number keys were strings ("weight_kg": "45000"), the values
    filled from the template or defaults numbers: a JSON reader saw two types in one column."""
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,weight_kg,cruise_mach,isa_dev_c,wind_component_kt,name\n"
        "CYUL,CYYZ,E190,45000,0.78,-5,-20.5,007\n"
        "CYUL,CYYZ,E190,45000.5,fast,,,\n"
    )
    code, out, err = run("batch", str(routes), "-f", "json", "-j", "1", "-q", *phases)
    assert code == 1, err
    first, second = (json.loads(line) for line in (out.splitlines()[0], out.splitlines()[-1]))
    assert first["status"] == "ok" and second["status"] == "error"
    assert (first["weight_kg"], first["cruise_mach"], first["isa_dev_c"]) == (45000, 0.78, -5)
    assert first["wind_component_kt"] == -20.5 and first["climb_ias_kt"] == 290
    assert first["name"] == "007"  # text stays text
    assert second["weight_kg"] == 45000.5 and second["cruise_mach"] == "fast"


def test_json_lines_write_a_yaml_route_files_text_as_text(tmp_path: Path) -> None:
    """--format json wrote a YAML route file's quoted "45000" as the number 45000, while the
    same row's error said 'weight_kg: expected a number, got text 45000': only a CSV route
    file's cells, always text, are read as numbers; a YAML value keeps the type YAML gave it."""
    routes = tmp_path / "routes.yaml"
    routes.write_text(
        "- {origin: CYUL, destination: CYYZ, aircraft: E190, weight_kg: '45000'}\n"
        "- {origin: CYUL, destination: CYYZ, aircraft: E190, weight_kg: 45000,"
        " cruise_mach: '0.78', isa_dev_c: '-5'}\n"
        "- {origin: CYUL, destination: CYYZ, aircraft: E190, weight_kg: 45000, cruise_mach: 0.78}\n"
    )
    code, out, err = run("batch", str(routes), "-f", "json", "-j", "1", "-q")
    assert code == 1, err
    quoted, quoted_mach, plain = (json.loads(line) for line in out.splitlines())
    assert quoted["weight_kg"] == "45000"
    assert "weight_kg: expected a number" in quoted["error"]
    assert quoted["error"].endswith("got text '45000'")
    assert (quoted_mach["cruise_mach"], quoted_mach["isa_dev_c"]) == ("0.78", "-5")
    assert "got text '0.78'" in quoted_mach["error"]
    assert plain["status"] == "ok", plain["error"]
    assert (plain["weight_kg"], plain["cruise_mach"]) == (45000, 0.78)


def test_a_templates_alternate_altitude_is_for_the_routes_with_an_alternate(
    tmp_path: Path,
) -> None:
    """A template's reserves.alternate_cruise_altitude_ft made every fuel plan without an
    alternate an error row ('the plan gives no alternate ... (the template's value)'): it is
    the alternate leg's altitude, for the routes that give one; the others fly the template's
    other reserves. A route's own reserves giving it without an alternate is refused."""
    reserves = "reserves: {contingency_pct: 3, alternate_cruise_altitude_ft: 25000}\n"
    template = write(tmp_path / "t.yaml", "aircraft: A320\nzfw_kg: 55000\n" + reserves)
    plain = write(
        tmp_path / "plain.yaml", "aircraft: A320\nzfw_kg: 55000\nreserves: {contingency_pct: 3}\n"
    )
    routes = write(
        tmp_path / "routes.csv", "origin,destination,alternate\nLFPG,LEMD,LEBL\nLFPG,LEMD,\n"
    )
    code, out, err = run("batch", str(routes), "-t", str(template), "-j", "1", "-q")
    assert code == 0, err
    with_alternate, without = rows_of(out)
    code, out, err = run("batch", str(routes), "-t", str(plain), "-j", "1", "-q")
    assert code == 0, err
    plain_alternate, plain_without = rows_of(out)
    assert without == plain_without  # the template's other reserves, flown
    assert with_alternate["alternate_kg"] != plain_alternate["alternate_kg"]  # at 25,000 ft
    own = write(
        tmp_path / "routes.yaml",
        "- {origin: LFPG, destination: LEMD}\n"
        "- {origin: LFPG, destination: LEMD, reserves: {alternate_cruise_altitude_ft: 20000}}\n",
    )
    code, out, err = run("batch", str(own), "-t", str(template), "-j", "1", "-q")
    assert code == 1, err
    ok, refused = rows_of(out)
    assert ok["status"] == "ok" and ok["block_fuel_kg"] == without["block_fuel_kg"]
    assert refused["error"].startswith(
        f"{own}:2: reserves.alternate_cruise_altitude_ft: the plan gives no alternate"
    )
    assert "(the template's value" not in refused["error"]


def test_phases_rows(mixed: Path) -> None:
    code, out, _ = run("batch", str(mixed), "--phases", "--jobs", "1")
    assert code == 1
    _, totals_out, _ = run("batch", str(mixed), "--jobs", "1")
    totals = {r["row"]: r for r in rows_of(totals_out)}
    rows = rows_of(out)
    assert rows[0]["phase"] == "climb_ias_250" and "start_altitude_ft" in rows[0]
    by_route: dict[str, list[dict[str, str]]] = {}
    for r in rows:
        by_route.setdefault(r["row"], []).append(r)
    assert list(by_route) == [str(i) for i in range(1, MIXED_ROUTES + 1)]
    for row, phases in by_route.items():
        if totals[row]["status"] == "error":
            assert len(phases) == 1 and phases[0]["phase"] == ""
            assert phases[0]["error"] == totals[row]["error"]
            continue
        fuel = sum(float(p["fuel_kg"]) for p in phases)
        assert fuel == pytest.approx(float(totals[row]["fuel_kg"]), abs=0.05)
        assert phases[-1]["phase"] == "descent_ias_250"


def _many_routes(tmp_path: Path, copies: int = 4) -> Path:
    body = MIXED.split("\n", 1)[1]
    return write(tmp_path / "many.csv", MIXED.split("\n", 1)[0] + "\n" + body * copies)


@pytest.mark.parametrize("phases", [False, True])
def test_jobs_1_and_2_give_the_same_bytes(tmp_path: Path, phases: bool) -> None:
    routes = _many_routes(tmp_path)
    outputs = []
    # different chunks too: a flight's figures must not depend on the flights costed with it
    for jobs, chunk in (("1", "5"), ("2", "3")):
        target = tmp_path / f"out-{jobs}.csv"
        args = ["batch", str(routes), "-o", str(target), "--jobs", jobs, "--chunk-rows", chunk]
        code, out, err = run(*args, *(["--phases"] if phases else []))
        assert code == 1 and out == ""
        assert f"{4 * MIXED_ROUTES} routes: 16 ok, 12 errors" in err
        outputs.append(target.read_bytes())
        assert not Path(f"{target}.partial").exists()
    assert outputs[0] == outputs[1]


def test_output_file_is_written_through_a_partial_file(tmp_path: Path, mixed: Path) -> None:
    target = tmp_path / "results.csv"
    target.write_text("an older result\n")
    code, out, _ = run("batch", str(mixed), "-o", str(target), "--jobs", "1")
    assert code == 1 and out == ""
    _, stdout_run, _ = run("batch", str(mixed), "--jobs", "1")
    assert target.read_text(encoding="utf-8") == stdout_run


def _interrupt_after(monkeypatch: pytest.MonkeyPatch, chunks: int) -> None:
    from vnav_cli.batch import runner

    real = runner.cost_chunk
    calls = {"n": 0}

    def flaky(rows, job):  # type: ignore[no-untyped-def]
        calls["n"] += 1
        if calls["n"] > chunks:
            raise KeyboardInterrupt
        return real(rows, job)

    monkeypatch.setattr(runner, "cost_chunk", flaky)


@pytest.mark.parametrize(("fmt", "phases"), [("csv", False), ("json", False), ("csv", True)])
def test_interrupted_run_then_resume_gives_the_same_bytes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, fmt: str, phases: bool
) -> None:
    routes = _many_routes(tmp_path)
    extra = ["--format", fmt, "--jobs", "1", "--chunk-rows", "4"] + (["--phases"] if phases else [])
    reference = tmp_path / "reference.out"
    run("batch", str(routes), "-o", str(reference), *extra)
    target = tmp_path / "results.out"
    partial = tmp_path / "results.out.partial"

    with monkeypatch.context() as patch:
        # chunks hold one aircraft's routes: the routes written in order lag the chunks costed
        _interrupt_after(patch, 5)
        code, _, err = run("batch", str(routes), "-o", str(target), *extra)
    assert code == 130 and "--resume" in err
    assert not target.exists() and partial.exists()
    kept = partial.read_bytes()
    assert reference.read_bytes().startswith(kept) and len(kept) > 0

    # a crash mid-write leaves half a line: resume drops it
    partial.write_bytes(kept + reference.read_bytes()[len(kept) : len(kept) + 25])
    code, _, err = run("batch", str(routes), "-o", str(target), "--resume", *extra)
    assert code == 1
    assert "kept from the interrupted run" in err
    assert f"{4 * MIXED_ROUTES} routes: 16 ok, 12 errors" in err
    assert target.read_bytes() == reference.read_bytes()
    assert not partial.exists()


def test_a_route_without_a_name_is_named_as_cost_names_it_and_resumes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A route without a name is named after its airports as `vnav cost yul yvr` names the
    flight, CYUL-CYVR (its raw cells named it yul-yvr); a row that fails keeps its cells' name,
    and an interrupted run of such routes resumes to the same bytes."""
    routes = tmp_path / "routes.csv"
    ends = [("yul", "yvr"), ("CYUL", "cyyz"), ("lfpg", "LIRF"), ("xxx", "CYVR")] * 3
    routes.write_text(
        "origin,destination,aircraft,weight_kg\n"
        + "".join(
            f"{o},{d},E190,{45000 - k}\n" if k % 2 else f"{o},{d},A320,{60000 - k}\n"
            for k, (o, d) in enumerate(ends)
        ),
        encoding="utf-8",
    )
    code, out, err = run("batch", str(routes), "--jobs", "1")
    names = [row["name"] for row in csv.DictReader(io.StringIO(out))]
    assert names == ["CYUL-CYVR", "CYUL-CYYZ", "LFPG-LIRF", "xxx-CYVR"] * 3, err
    _, cost, _ = run("cost", "yul", "yvr", "--aircraft", "A320", "--weight-kg", "60000")
    assert cost.startswith("CYUL-CYVR (A320): ")
    reference = tmp_path / "reference.csv"
    extra = ["--jobs", "1", "--chunk-rows", "2"]
    run("batch", str(routes), "-o", str(reference), *extra)
    target = tmp_path / "results.csv"
    with monkeypatch.context() as patch:
        _interrupt_after(patch, 3)
        code, _, err = run("batch", str(routes), "-o", str(target), *extra)
    assert code == 130 and (tmp_path / "results.csv.partial").exists()
    code, _, err = run("batch", str(routes), "-o", str(target), "--resume", *extra)
    assert code == 1 and "kept from the interrupted run" in err, err
    assert target.read_bytes() == reference.read_bytes()
    # a partial file of a vnav that named these rows by their cells is refused as such (a
    # review found it refused as 'row 1's name is not the route file's')
    with monkeypatch.context() as patch:
        _interrupt_after(patch, 3)
        run("batch", str(routes), "-o", str(target), *extra)
    record = tmp_path / "results.csv.partial.inputs"
    recorded = json.loads(record.read_text(encoding="utf-8"))
    del recorded["results"]
    record.write_text(json.dumps(recorded), encoding="utf-8")
    code, _, err = run("batch", str(routes), "-o", str(target), "--resume", *extra)
    assert code == 2 and "what vnav writes in a results row (a newer vnav) changed" in err, err


def test_resume_refuses_a_partial_file_of_another_batch(tmp_path: Path, mixed: Path) -> None:
    target = tmp_path / "results.csv"
    Path(f"{target}.partial").write_text("row,name,other\n1,x,y\n")
    code, _, err = run("batch", str(mixed), "-o", str(target), "--resume")
    assert code == 2 and "cannot resume: there is no results.csv.partial.inputs" in err
    assert not target.exists()


def test_resume_without_a_partial_file_starts_afresh(tmp_path: Path, mixed: Path) -> None:
    target = tmp_path / "results.csv"
    code, _, _ = run("batch", str(mixed), "-o", str(target), "--resume", "--jobs", "1")
    _, stdout_run, _ = run("batch", str(mixed), "--jobs", "1")
    assert code == 1 and target.read_text(encoding="utf-8") == stdout_run


def test_killed_process_leaves_no_target_and_resumes(tmp_path: Path) -> None:
    routes = _many_routes(tmp_path, copies=10)  # 70 routes
    target = tmp_path / "results.csv"
    partial = tmp_path / "results.csv.partial"
    options = ["--jobs", "1", "--chunk-rows", "5", "--quiet"]
    command = [sys.executable, "-m", "vnav_cli", "batch", str(routes), "-o", str(target), *options]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen(command, cwd=ROOT, env=env, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and proc.poll() is None:
        if partial.exists() and partial.read_bytes().count(b"\n") > 10:
            break
        time.sleep(0.002)
    assert proc.poll() is None, "the batch ended before it could be killed"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert not target.exists() and partial.exists()
    code = subprocess.run([*command, "--resume"], cwd=ROOT, env=env, check=False).returncode
    assert code == 1
    reference = tmp_path / "reference.csv"
    run("batch", str(routes), "-o", str(reference), *options)
    assert target.read_bytes() == reference.read_bytes()


@pytest.mark.needs_extra("dask")
def test_dask_local_cluster_gives_the_same_bytes(tmp_path: Path) -> None:
    import distributed

    routes = _many_routes(tmp_path, copies=2)
    local = tmp_path / "local.csv"
    run("batch", str(routes), "-o", str(local), "--jobs", "1", "--chunk-rows", "3")
    with distributed.LocalCluster(
        processes=False,
        n_workers=1,
        threads_per_worker=1,
        host="127.0.0.1",
        protocol="tcp://",  # the client connects as to a real scheduler: over TCP, on loopback
        dashboard_address=None,
    ) as cluster:
        target = tmp_path / "dask.csv"
        args = ["--scheduler", cluster.scheduler_address, "--chunk-rows", "3"]
        code, _, err = run("batch", str(routes), "-o", str(target), *args)
        assert code == 1, err
        assert f"{2 * MIXED_ROUTES} routes: 8 ok, 6 errors" in err
        assert target.read_bytes() == local.read_bytes()


@pytest.mark.needs_extra("dask")
def test_dask_scheduler_unreachable_is_one_line(
    mixed: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from vnav_cli.batch import runner

    monkeypatch.setattr(runner, "DASK_CONNECT_TIMEOUT_S", 0.5)
    code, _, err = run("batch", str(mixed), "--scheduler", "tcp://127.0.0.1:9")
    assert code == 2 and "cannot reach the Dask scheduler" in err and "Traceback" not in err


def test_rows_show_the_aircraft_defaults_flown(tmp_path: Path) -> None:
    routes = write(
        tmp_path / "routes.csv", "origin,destination,aircraft,weight_kg\nCYUL,CYVR,E190,45000\n"
    )
    code, out, err = run("batch", str(routes), "--jobs", "1", "--format", "json")
    assert code == 0, err
    row = json.loads(out.splitlines()[0])
    # pdb/E190/aircraft.yaml's defaults: 36,000 ft, M0.78 in climb; the plan's defaults: CI 0
    assert (row["cruise_altitude_ft"], row["climb_mach"], row["cost_index"]) == (36000, 0.78, 0)
    assert row["weight_kg"] == 45000 and row["low_ias_kt"] == 250  # numbers, given or flown


@pytest.mark.parametrize(
    ("routes", "options", "processes"),
    [
        (2, ["--jobs", "256"], 2),
        (1, ["--jobs", "8"], 1),
        (5, ["--jobs", "8", "--chunk-rows", "2"], 3),
        (6, ["--jobs", "8", "--optimize", "--steps", "none"], 6),
    ],
    ids=["two routes", "one route", "chunk rows", "optimize"],
)
def test_no_more_processes_than_chunks(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, routes: int, options: list[str], processes: int
) -> None:
    """--jobs 256 over 2 routes started 256 worker processes (each loading its PDB, pyproj and
    the airports: 41 s on 2 cores) for 2 chunks: the pool has no more processes than the
    routes make chunks, and the results are those of --jobs 1."""
    import concurrent.futures

    sizes = []
    real = concurrent.futures.ProcessPoolExecutor

    def recorded(*args: Any, **kwargs: Any) -> Any:
        sizes.append(kwargs["max_workers"])
        # (a pool of a few, whatever was asked: a regression must not fork 256 processes here)
        return real(*args, **{**kwargs, "max_workers": min(kwargs["max_workers"], 4)})

    monkeypatch.setattr(concurrent.futures, "ProcessPoolExecutor", recorded)
    body = "".join(["CYUL,CYYZ,E190,45000\n", "LFPG,LEMD,A320,70000\n"] * 3)
    text = "origin,destination,aircraft,weight_kg\n" + "".join(body.splitlines(True)[:routes])
    path = write(tmp_path / "routes.csv", text)
    code, out, err = run("batch", str(path), "-q", *options)
    assert sizes == [processes], (sizes, err)
    jobs = options.index("--jobs")
    alone = run("batch", str(path), "-q", *options[:jobs], "--jobs", "1", *options[jobs + 2 :])
    assert (code, out) == alone[:2], err
