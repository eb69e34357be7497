"""vnav_cli.api, the Python API: the same figures and messages as the command line."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from vnav_cli import api
from vnav_cli.costing import cost_plan_text
from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import FlightPlanError, VnavError

ROOT = Path(__file__).resolve().parents[2]
PLANS = ROOT / "flightplans"
E190 = PLANS / "e190-cyul-cyvr-4.yaml"
FUEL_PLAN = PLANS / "a320-lfpg-lemd-fuel-plan.yaml"
BASE = {
    "aircraft": "E190",
    "origin": "CYUL",
    "destination": "CYVR",
    "weight_kg": 47000,
    "cruise_altitude_ft": 35000,
    "cruise_mach": 0.78,
}


def _alone(path: Path) -> FlightResult:
    return cost_plan_text(path.read_text(encoding="utf-8"), str(path))


def test_cost_of_a_file_is_vnav_costs() -> None:
    for path in (E190, FUEL_PLAN, PLANS / "b738-kjfk-kmia-steps.yaml"):
        got, want = api.cost(path), _alone(path)
        assert got.totals == want.totals
        assert list(got.phases) == list(want.phases)
        assert got.warnings == want.warnings
    assert api.cost(str(FUEL_PLAN)).fuel_plan == _alone(FUEL_PLAN).fuel_plan


def test_a_mapping_is_checked_and_costed_as_its_file() -> None:
    given = yaml.safe_load(E190.read_text(encoding="utf-8"))
    got, want = api.cost(given), api.cost(E190)
    assert got.totals == want.totals
    assert [p.fuel_kg for p in got.phases] == [p.fuel_kg for p in want.phases]


def test_numpy_numbers_are_the_numbers_they_print_as() -> None:
    as_numpy = {
        **BASE,
        "weight_kg": np.int64(47000),
        "cruise_mach": np.float32(0.78),
        "cruise_altitude_ft": np.float64(35000.0),
        "step_climbs": (
            {"at_nm": np.int32(900), "altitude_ft": np.int64(37000)},
        ),  # a tuple, as a list
    }
    plain = {**BASE, "step_climbs": [{"at_nm": 900, "altitude_ft": 37000}]}
    assert api.cost(as_numpy).totals == api.cost(plain).totals
    assert api.flight(as_numpy).plan.cruise_mach == 0.78


def test_cost_many_keeps_order_costs_each_as_alone_and_returns_errors_in_place() -> None:
    plans = [
        {**BASE, "cruise_mach": 0.76},
        FUEL_PLAN,
        {**BASE, "weight_kg": 60000},
        ROOT / "no-such-plan.yaml",
        api.flight(E190),
        {**BASE, "aircraft": "A320", "origin": "LFPG", "destination": "LEMD", "weight_kg": 64000},
        {**BASE, "destination": "CYUL"},
    ]
    got = api.cost_many(plans)
    assert len(got) == len(plans)
    for i in (0, 1, 4, 5):
        result = got[i]
        assert isinstance(result, FlightResult)
        assert result.totals == api.cost(plans[i]).totals
    assert isinstance(got[2], FlightPlanError)
    assert str(got[2]).startswith("plans[2]:1: weight_kg: ") and "MTOW" in str(got[2])
    assert isinstance(got[3], VnavError) and "no-such-plan.yaml" in str(got[3])
    assert isinstance(got[6], VnavError) and str(got[6]).startswith("plans[6]")
    assert api.cost_many([]) == []


def test_bad_plans_raise_vnav_errors_naming_the_key() -> None:
    with pytest.raises(FlightPlanError, match=r"^plan:1: bogus: unknown key 'bogus'"):
        api.cost({**BASE, "bogus": 1})
    with pytest.raises(FlightPlanError, match=r"^mine:1: weight_kg: .*got a value of Python type"):
        api.flight({**BASE, "weight_kg": np.array([47000, 48000])}, source="mine")
    with pytest.raises(FlightPlanError, match=r"weight_kg: nan is not a finite number"):
        api.cost({**BASE, "weight_kg": float("nan")})
    with pytest.raises(VnavError, match=re.escape(str(ROOT / "nope.yaml"))):
        api.cost(ROOT / "nope.yaml")
    for not_a_plan in (42, None, b"plan.yaml", ["CYUL"]):
        with pytest.raises(TypeError, match="a plan is a file's path, a mapping"):
            api.cost(not_a_plan)


def test_a_flight_that_cannot_be_flown_raises_its_engine_error_named() -> None:
    short = {**BASE, "weight_kg": 28500, "origin": "CYUL", "destination": "CYVR"}
    with pytest.raises(VnavError, match=r"^plan: the weight falls to \d+ kg, below"):
        api.cost(short)


def test_optimize_finds_no_worse_than_the_plan_and_checks_its_grid() -> None:
    grid = api.SearchGrid(low_ft=33000, high_ft=37000, machs=(0.76, 0.78), step_ft=None)
    run = api.optimize(E190, cost_index_kg_h=[0, 600], grid=grid)
    assert [o.cost_index_kg_h for o in run.optima] == [0.0, 600.0]
    for o in run.optima:
        assert o.best_result is not None and o.saving_kg is not None
        assert o.saving_kg >= 0.0
        assert o.best.profile.altitude_ft in (33000.0, 34000.0, 35000.0, 36000.0, 37000.0)
    assert api.optimize(E190, 0, grid).optima[0].best == run.optima[0].best
    bad_grids = {
        "high_ft is below low_ft": api.SearchGrid(low_ft=39000, high_ft=35000),
        "Mach 1.2 is outside 0.4..0.99": api.SearchGrid(machs=(0.78, 1.2)),
        "in increasing order": api.SearchGrid(machs=(0.78, 0.76)),
        "step_ft": api.SearchGrid(step_ft=1500.0),
        "flight_levels": api.SearchGrid(flight_levels="odd"),
        "semicircular": api.SearchGrid(flight_levels="semicircular", step_ft=1000.0),
        "finite": api.SearchGrid(min_step_nm=float("nan")),
        "is more than 2000 candidates": api.SearchGrid(low_ft=3000, high_ft=60000, machs=tuple(
            round(0.4 + 0.01 * k, 2) for k in range(40)
        )),
    }  # fmt: skip
    for message, bad in bad_grids.items():
        with pytest.raises(VnavError, match=f"^the search grid: .*{re.escape(message)}"):
            api.optimize(E190, 0, bad)
    for ci in (-1.0, float("inf"), float("nan"), 1e9):
        with pytest.raises(VnavError, match=r"^cost index \S+ is outside 0\.\.60000 kg/h"):
            api.optimize(E190, ci, grid)
    assert str(api.optimize(E190, -0.0, grid).optima[0].cost_index_kg_h) == "0.0"
    with pytest.raises(VnavError, match="30 is given twice; give each once"):
        api.optimize(E190, [30, 30], grid)


def test_the_default_grid_is_one_the_search_takes() -> None:
    assert api.SearchGrid().problem() is None


def test_the_examples_of_docs_python_api_run() -> None:
    text = (ROOT / "docs" / "python-api.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.DOTALL)
    assert len(blocks) == 3
    import contextlib
    import io
    import os

    here = os.getcwd()
    os.chdir(ROOT)  # (the examples name the sample plans from the project's folder)
    try:
        for block in blocks:
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                exec(compile(block, "docs/python-api.md", "exec"), {})
            assert out.getvalue().strip()
    finally:
        os.chdir(here)


def test_the_readme_example_prints_what_its_comment_says() -> None:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    (block,) = re.findall(r"```python\n(.*?)```", text, flags=re.DOTALL)
    said = re.search(r"# (\d+\.\d kg, \d+\.\d min) \.\.\.", block)
    assert said is not None
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(block, "README.md", "exec"), {})
    assert out.getvalue().splitlines()[0] == said.group(1)


def test_a_mapping_has_a_plan_files_bounds_and_key_rules() -> None:
    many = [{"lat": 45.0 + 0.001 * k, "lon": -80.0} for k in range(1001)]
    with pytest.raises(FlightPlanError, match=r"^plan:1: via: a list of more than 1,000 items"):
        api.flight({**BASE, "via": many})
    deep: list[object] = []
    for _ in range(30):
        deep = [deep]
    with pytest.raises(FlightPlanError, match="nested too deeply"):
        api.flight({**BASE, "via": deep})
    loop: dict[str, object] = {**BASE}
    loop["wind"] = loop  # a mapping that holds itself: no RecursionError
    with pytest.raises(FlightPlanError, match="nested too deeply"):
        api.flight(loop)
    with pytest.raises(FlightPlanError, match=r"^plan:1: 1: a key must be a name such as"):
        api.flight({**BASE, 1: 2})

    import enum

    class Key(str, enum.Enum):  # noqa: UP042 (the (str, Enum) of older code)
        WEIGHT = "weight_kg"

    as_enum = {k: v for k, v in BASE.items() if k != "weight_kg"} | {Key.WEIGHT: 47000}
    assert api.flight(as_enum).plan.weight_kg == 47000


def test_a_path_value_is_a_path_and_source_places_a_mappings_paths(tmp_path: Path) -> None:
    import os
    import shutil

    shutil.copytree(ROOT / "pdb" / "E190", tmp_path / "A320")  # an E190 in a folder named A320
    here = os.getcwd()
    os.chdir(tmp_path)
    try:
        assert api.flight({**BASE, "aircraft": Path("A320")}).pdb.aircraft.name == "E190"
        assert api.flight({**BASE, "aircraft": "A320", "weight_kg": 64000}).pdb.aircraft.name == (
            "A320"
        )  # (a name: the shipped PDB)
        (tmp_path / "runs").mkdir()
        shutil.copytree(ROOT / "pdb" / "E190", tmp_path / "runs" / "mine")
        got = api.flight({**BASE, "aircraft": "./mine"}, source="runs/study.yaml")
        assert got.pdb.aircraft.name == "E190" and got.plan.source == "runs/study.yaml"
    finally:
        os.chdir(here)
    with pytest.raises(TypeError, match="source names a mapping"):
        api.flight(E190, source="other")


def test_a_source_or_a_list_of_the_wrong_type_is_a_typeerror_naming_it() -> None:
    """api.flight(plan, source=5) raised posixpath's 'expected str, bytes or os.PathLike
    object, not int', and api.cost_many(None) "'NoneType' object is not iterable" (found by a
    hostile-input review): each names what it takes."""
    with pytest.raises(TypeError, match=r"^source is the name of a plan file \(text or a path\)"):
        api.flight(BASE, source=5)  # type: ignore[arg-type]
    # a path names it as text does (a review found 57201a7 refused it)
    assert api.flight(BASE, source=Path("study.yaml")).plan.source == "study.yaml"  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="source names a mapping"):
        api.flight(E190, source=5)  # type: ignore[arg-type]
    # an empty name named the plan '' (a hostile-input review)
    for empty in ("", "  "):
        with pytest.raises(TypeError, match="give a name, not empty text"):
            api.flight(BASE, source=empty)
    for wrong in (None, 5):
        with pytest.raises(
            TypeError, match=r"^cost_many takes a list of plans, not (NoneType|int)$"
        ):
            api.cost_many(wrong)  # type: ignore[arg-type]


def test_cost_many_takes_a_list_and_not_one_plan() -> None:
    for one in (str(E190), E190, BASE, api.flight(E190)):
        with pytest.raises(TypeError, match="cost_many takes a list of plans"):
            api.cost_many(one)
    got = api.cost_many(p for p in (E190, BASE))  # any iterable
    assert [r.totals for r in got] == [api.cost(E190).totals, api.cost(BASE).totals]  # type: ignore[union-attr]


def test_optimize_reads_numbers_as_vnav_optimize_does_and_says_when_nothing_flies() -> None:
    grid = api.SearchGrid(low_ft=35000, high_ft=36000, machs=(0.78,), step_ft=None)
    want = api.optimize(E190, [0.0, 600.0], grid).optima
    as_numpy = api.SearchGrid(
        low_ft=np.int64(35000),  # type: ignore[arg-type]
        high_ft=36000,
        machs=np.array([0.78]),  # type: ignore[arg-type]
        step_ft=None,
    )
    got = api.optimize(E190, np.array([0.0, 600.0]), as_numpy).optima
    assert [o.best.profile for o in got] == [o.best.profile for o in want]  # type: ignore[union-attr]
    for bad in (True, "600", [None], {0: 1}):
        with pytest.raises(VnavError, match="cost index: expected a number"):
            api.optimize(E190, bad, grid)
    with pytest.raises(TypeError, match="grid is a SearchGrid"):
        api.optimize(E190, 0, {"low_ft": 35000})  # type: ignore[arg-type]
    light = {**BASE, "weight_kg": 28500}
    with pytest.raises(VnavError, match=r"^plan: no candidate profile can be flown at CI 0 kg/h"):
        api.optimize(light, 0, grid)
