"""The engine's failure paths, through public behaviour only: `cost_plan_text`, `vnav cost` and
`vnav batch` (which costs its flights together, and must reach the same outcome for each).

The inputs are real plans on the shipped PDBs, found by search: routes due east of 45N 73W whose
length is tuned to a few hundredths of a nautical mile, weights that leave no fuel to spare, and a
step climb placed where it meets the top of descent.
"""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from pyproj import Geod

from vnav_cli.cli.main import cli
from vnav_cli.costing import cost_plan_text
from vnav_cli.errors import VnavError

GEOD = Geod(ellps="WGS84")
E190_OEW_KG = 27753.0
TOLERANCE_NM = 0.1  # the plans' default tolerance_nm


def due_east(length_nm: float, weight_kg: float = 43500.0) -> str:
    """An E190 plan from 45N 73W to the point length_nm due east of it (a geodesic); at the
    default weight it lands below the MLW on the short routes used here."""
    lon, lat, _ = GEOD.fwd(-73.0, 45.0, 90.0, length_nm * 1852.0)
    return (
        "aircraft: E190\n"
        "origin: {lat: 45.0, lon: -73.0}\n"
        f"destination: {{lat: {lat:.12f}, lon: {lon:.12f}}}\n"
        f"weight_kg: {weight_kg:g}\n"
    )


def cost_cli(tmp_path: Path, text: str) -> tuple[int, str, str, Path]:
    path = tmp_path / "plan.yaml"
    path.write_text(text, encoding="utf-8")
    result = CliRunner().invoke(cli, ["cost", str(path)])
    return result.exit_code, result.stdout, result.stderr, path


def batch_rows(tmp_path: Path, *texts: str) -> tuple[Path, list[dict[str, str]]]:
    """`vnav batch` of a YAML route file holding these plans, one after the other."""
    path = tmp_path / "routes.yaml"
    items = ["- " + text.rstrip("\n").replace("\n", "\n  ") for text in texts]
    path.write_text("\n".join(items) + "\n", encoding="utf-8")
    result = CliRunner().invoke(cli, ["batch", str(path), "--jobs", "1"])
    assert "Traceback" not in result.stderr, result.stderr
    return path, list(csv.DictReader(io.StringIO(result.stdout)))


# --- a descent that fits only from the estimated TOD weight: climb lower -------------------

# At 24,000 ft the climb and a descent from the TOD weight estimated up front fit in this route,
# but the descent from the (heavier) weight at the top of climb does not: there is no room to
# cruise, and the flight must climb 1,000 ft lower. (The routes where this happens at 24,000 ft
# are 156.925-156.975 nm long.) 0.1 nm longer, 24,000 ft fits.
NO_ROOM_NM = 156.95
ROOM_NM = 157.05


def test_no_room_to_cruise_after_the_estimate_fitted_climbs_lower() -> None:
    result = cost_plan_text(due_east(NO_ROOM_NM), "short.yaml")
    assert result.cruise_altitude_ft == 23000.0
    # one warning, for the altitude flown: the one of the altitude given up is withdrawn
    assert result.warnings == (
        "the route of 157.0 nm is too short for the planned cruise altitude 36000 ft: "
        "the flight climbs only to 23000 ft",
        "the cruise at 23000 ft flies 290 kt IAS, not M0.78: below their crossover it holds the "
        "climb IAS 290 kt",
    )
    assert NO_ROOM_NM - TOLERANCE_NM <= result.totals.distance_nm <= NO_ROOM_NM + 1e-6
    assert result.phases[-1].end_altitude_ft == 2000.0
    longer = cost_plan_text(due_east(ROOM_NM), "short.yaml")
    assert longer.cruise_altitude_ft == 24000.0
    assert longer.warnings == (
        "the route of 157.0 nm is too short for the planned cruise altitude 36000 ft: "
        "the flight climbs only to 24000 ft",
        "the cruise at 24000 ft flies 290 kt IAS, not M0.78: below their crossover it holds the "
        "climb IAS 290 kt",
    )


def test_a_batch_climbs_lower_at_the_same_length(tmp_path: Path) -> None:
    scalar = [cost_plan_text(due_east(d), "short.yaml") for d in (NO_ROOM_NM, ROOM_NM)]
    _path, rows = batch_rows(tmp_path, due_east(NO_ROOM_NM), due_east(ROOM_NM))
    assert [r["status"] for r in rows] == ["ok", "ok"]
    for row, result in zip(rows, scalar, strict=True):
        assert row["warnings"] == "; ".join(result.warnings)
        assert float(row["fuel_kg"]) == pytest.approx(result.totals.fuel_kg, abs=0.01)
        assert float(row["tod_nm"]) == pytest.approx(result.totals.tod_nm, abs=0.01)


def test_the_flight_never_runs_past_the_destination() -> None:
    """Over route lengths that cross many altitude changes: every segment ends on the route and
    the last one within the tolerance short of the destination."""
    for length_nm in np.arange(150.0, 320.0, 2.3):
        result = cost_plan_text(due_east(float(length_nm)), "short.yaml")
        ends = [s.end_nm for s in result.segments]
        assert ends == sorted(ends), length_nm
        assert ends[-1] <= length_nm + 1e-6, length_nm
        assert ends[-1] >= length_nm - TOLERANCE_NM, length_nm
        assert result.segments[0].start_nm == 0.0


# --- the top-of-descent iteration does not close -------------------------------------------

# A step climb from FL350 to FL390 that ends just past where the TOD falls: with the step the
# descent ends past the destination, without it short of it. The engine drops the step (and
# says so), which takes it a few passes; allowed only two, it reports that it did not close.
STEP_AT_THE_TOD = (
    "aircraft: A320\n"
    "origin: LFPG\n"
    "destination: LEMD\n"
    "weight_kg: 70000\n"
    "cruise_altitude_ft: 35000\n"
    "step_climbs: [{at_nm: 385, altitude_ft: 39000}]\n"
)
NOT_CLOSED = (
    "the top-of-descent iteration did not close on the destination within 0.1 nm after 2 passes"
)


def test_a_step_climb_at_the_tod_is_skipped() -> None:
    result = cost_plan_text(STEP_AT_THE_TOD, "steps.yaml")
    assert result.warnings == (
        "step climb at 385 nm skipped: it would not end before the top of descent",
    )


def test_a_tod_iteration_that_does_not_close_is_a_one_line_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import vnav_cli.engine.closing

    monkeypatch.setattr(vnav_cli.engine.closing, "MAX_TOD_ITERATIONS", 2)
    with pytest.raises(VnavError) as caught:
        cost_plan_text(STEP_AT_THE_TOD, "steps.yaml")
    assert str(caught.value) == f"steps.yaml: {NOT_CLOSED}"
    code, out, err, path = cost_cli(tmp_path, STEP_AT_THE_TOD)
    assert (code, out, err) == (2, "", f"Error: {path}: {NOT_CLOSED}\n")
    routes, rows = batch_rows(tmp_path, STEP_AT_THE_TOD)
    assert [(r["status"], r["error"]) for r in rows] == [("error", f"{routes}:1: {NOT_CLOSED}")]


# --- the weight falls below the OEW in cruise -----------------------------------------------

# Warm at the top of climb, cold for the rest of the way: the TOD weight estimated from the TOC
# conditions leaves room for the descent, the cruise actually flown burns more and reaches the OEW.
COLD_AFTER_THE_CLIMB = (
    "aircraft: E190\n"
    "origin: CYUL\n"
    "destination: CYVR\n"
    "isa_dev_c: [{at_nm: 0, isa_dev_c: 20}, {at_nm: 400, isa_dev_c: -20}]\n"
)
BELOW_OEW = re.compile(
    r"the weight falls to (\d+) kg, below the aircraft's OEW 27753 kg, before the flight ends: "
    r"weight_kg 35500 cannot carry the fuel this route burns \(at \d+ of 1994 nm it is already "
    r"\d+ kg of fuel short\)"
)


def _weight_it_fell_to(message: str, prefix: str) -> float:
    assert message.startswith(prefix), message
    match = BELOW_OEW.fullmatch(message[len(prefix) :])
    assert match, message
    return float(match.group(1))


def test_falling_below_the_oew_in_cruise_is_an_error(tmp_path: Path) -> None:
    plan = COLD_AFTER_THE_CLIMB + "weight_kg: 35500\n"
    with pytest.raises(VnavError) as caught:
        cost_plan_text(plan, "cold.yaml")
    fell_to = _weight_it_fell_to(str(caught.value), "cold.yaml: ")
    # caught at the first waypoint below the OEW: within one 25 nm leg's burn of it
    assert E190_OEW_KG - 150.0 < fell_to < E190_OEW_KG
    code, out, err, path = cost_cli(tmp_path, plan)
    assert code == 2 and out == "" and err.endswith("\n") and len(err.splitlines()) == 1
    assert _weight_it_fell_to(err.rstrip("\n"), f"Error: {path}: ") == fell_to
    routes, rows = batch_rows(tmp_path, plan)
    assert rows[0]["status"] == "error"
    assert _weight_it_fell_to(rows[0]["error"], f"{routes}:1: ") == fell_to
    # 600 kg more lands above the OEW, by less than the 600 kg
    heavier = cost_plan_text(COLD_AFTER_THE_CLIMB + "weight_kg: 36100\n", "cold.yaml")
    assert E190_OEW_KG < heavier.totals.landing_weight_kg < E190_OEW_KG + 600.0


# --- bugs found while writing the tests above (fixed with the one engine) ------------------


def test_no_flight_lands_below_the_oew() -> None:
    plan = "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 35669\n"
    try:
        result = cost_plan_text(plan, "light.yaml")
    except VnavError as exc:
        assert "below the aircraft's OEW" in str(exc)
    else:
        assert result.totals.landing_weight_kg >= E190_OEW_KG


def test_below_the_oew_in_the_descent_is_the_oew_error_where_it_happens() -> None:
    """A flight that reaches the OEW in its descent: the OEW error (not a PDB grid error), at a
    distance on the route and after the TOD (not in a pass that placed the TOD too late, nor in
    the first estimate of the TOD, which once gave "at 2 of 1994 nm")."""
    plan = (
        "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: {w}\n"
        "cruise_altitude_ft: 33000\nstep_climbs: [{{at_nm: 300, altitude_ft: 39000}}]\n"
    )
    with pytest.raises(VnavError, match="below the aircraft's OEW 27753 kg") as caught:
        cost_plan_text(plan.format(w=35300), "light.yaml")
    at = re.search(r"\(at (\d+) of 1994 nm", str(caught.value))
    assert at and 1890 < int(at.group(1)) <= 1994, str(caught.value)
    fine = cost_plan_text(plan.format(w=35400), "light.yaml")  # 100 kg more lands above it
    assert E190_OEW_KG < fine.totals.landing_weight_kg < E190_OEW_KG + 100.0


# --- a flight cruised lower than planned: its step climbs are warned about as flown ---------


@pytest.mark.parametrize(
    ("at_nm", "why"),
    [
        (150, "it is before the top of climb (150.1 nm)"),  # and before 37,000 ft's, at 157.7
        (152, "it would not end before the top of descent"),  # after 32,000 ft's TOC, 150.1
    ],
)
def test_a_lowered_flight_warns_of_each_step_climb_once_as_it_flew(at_nm: int, why: str) -> None:
    """A 274.5 nm route too short for FL370 is cruised at 32,000 ft: a step climb is warned
    about as the flight flown skipped it, once, not also as the climb to 37,000 ft tried first
    would have (found by a hostile-input review: two warnings naming two tops of climb, or two
    reasons for one step)."""
    plan = (
        "aircraft: E190\norigin: CYUL\ndestination: CYYZ\nweight_kg: 47000\n"
        f"cruise_altitude_ft: 37000\nstep_climbs: [{{at_nm: {at_nm}, altitude_ft: 39000}}]\n"
    )
    result = cost_plan_text(plan, "lowered.yaml")
    assert result.cruise_altitude_ft == 32000.0
    steps = [w for w in result.warnings if w.startswith("step climb")]
    assert steps == [f"step climb at {at_nm} nm skipped: {why}"]
    assert f"{result.totals.toc_nm:.1f}" == "150.1"
