"""Hypothesis: any plan, text, bytes or PDB query either works or raises a VnavError, nothing else.

Unlike tests/unit/test_plan.py, which parses against a fake aircraft, these cost whole flights on
the shipped PDBs, so that the route, the engine and the lookups are exercised too.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from vnav_cli.costing import cost_plan_text
from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import PdbError, PdbRangeError, VnavError
from vnav_cli.pdb import find_pdb, load_pdb
from vnav_cli.pdb.table import AXIS_TOLERANCE
from vnav_cli.plan import KEYS, decode_plan

SOURCE = "random.yaml"
SETTINGS = settings(
    max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)  # fmt: skip

scalars = (
    st.none()
    | st.booleans()
    | st.integers(-(10**30), 10**30)
    | st.floats(allow_nan=True, allow_infinity=True)
    | st.text(max_size=12)
)
anything = st.recursive(
    scalars,
    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=6), inner),
    max_leaves=6,
)
floats = st.floats(-1e6, 1e6) | st.sampled_from([0.0, -5000.0, 1e30, math.nan, math.inf])
place = st.sampled_from(["CYUL", "CYVR", "KLAX", "KMSP", "LFPG", "YYZ", "ZZZZ", ""]) | (
    st.fixed_dictionaries({"lat": st.floats(-95, 95), "lon": st.floats(-185, 185)})
)
point = st.fixed_dictionaries({"at_nm": st.floats(-10, 3000), "isa_dev_c": st.floats(-70, 70)})
step = st.fixed_dictionaries({"at_nm": st.floats(-10, 3000)}, optional={"altitude_ft": floats})
level = st.fixed_dictionaries(
    {"altitude_ft": st.floats(-100, 50_000), "speed_kt": floats, "from_deg": st.floats(-10, 400)}
)
wind = (
    st.fixed_dictionaries({"component_kt": st.floats(-400, 400) | floats})
    | st.fixed_dictionaries({"speed_kt": st.floats(-10, 400), "from_deg": st.floats(-10, 400)})
    | st.lists(level, max_size=3)
)
PLAUSIBLE: dict[str, st.SearchStrategy[Any]] = {
    "name": st.text(max_size=20),
    "aircraft": st.sampled_from(["E190", "A320", "B738", "A333", "a320", "B999", "./no-pdb", "~"]),
    "origin": place,
    "destination": place,
    "weight_kg": st.floats(20_000, 250_000) | floats,
    "via": st.lists(place, max_size=2),
    "cruise_altitude_ft": st.floats(2000, 45_000) | floats,
    "cruise_mach": st.floats(0.3, 0.9),
    "climb_mach": st.floats(0.3, 0.9),
    "descent_mach": st.floats(0.3, 0.9),
    "climb_ias_kt": st.floats(140, 360),
    "descent_ias_kt": st.floats(140, 360),
    "low_ias_kt": st.floats(140, 360),
    "isa_dev_c": st.floats(-70, 70) | st.lists(point, max_size=3),
    "step_climbs": st.lists(step, max_size=3),
    "waypoint_spacing_nm": st.floats(0, 600),
    "cost_index": st.floats(-10, 200),
    "tolerance_nm": st.floats(0, 60),
    "wind": wind,
    "weather": st.sampled_from(["missing.nc", "gfs.grib2", "notes.txt", ""]),
    "departure_time": st.sampled_from(["2026-12-15T10:00:00Z", "2026-12-15 10:00", "noon"]),
    "zfw_kg": st.floats(20_000, 250_000) | floats,
    "alternate": place,
    "reserves": st.fixed_dictionaries(
        {},
        optional={
            "contingency_pct": st.floats(-5, 120),
            "contingency_min_minutes": st.floats(-5, 200),
            "final_reserve_minutes": st.floats(-5, 300),
            "alternate_cruise_altitude_ft": floats,
            "extra_kg": floats,
        },
    ),
    "taxi_kg": st.floats(-100, 20_000),
}
VALID = {"aircraft": "E190", "origin": "CYUL", "destination": "CYYZ", "weight_kg": 45000}


@st.composite
def plans(draw: st.DrawFn) -> dict[str, Any]:
    """A valid plan with some keys set to plausible, wrong or unknown values, or left out."""
    plan: dict[str, Any] = dict(VALID)
    for key in draw(st.lists(st.sampled_from(KEYS), max_size=8, unique=True)):
        roll = draw(st.integers(0, 9))
        if roll == 0:
            plan.pop(key, None)
        else:
            plan[key] = draw(anything if roll == 1 else PLAUSIBLE[key])
    if draw(st.integers(0, 9)) == 0:
        plan[draw(st.text(max_size=12))] = draw(anything)
    return plan


def _costs_or_vnav_error(text: str) -> FlightResult | None:
    try:
        result = cost_plan_text(text, SOURCE)
    except VnavError as exc:
        message = str(exc)
        assert "\n" not in message and message.startswith(SOURCE), message
        event(type(exc).__name__)  # --hypothesis-show-statistics shows how many of each
        return None
    assert result.totals.fuel_kg > 0 and math.isfinite(result.totals.cost_kg)
    event("costed")
    return result


@SETTINGS
@given(plans())
def test_a_random_plan_costs_or_is_a_vnav_error(plan: dict[str, Any]) -> None:
    _costs_or_vnav_error(yaml.safe_dump(plan, allow_unicode=True))


# Lines that make YAML of many shapes, good and bad, when shuffled together.
FRAGMENTS = [
    "aircraft: E190", "aircraft: A320", "origin: CYUL", "destination: CYYZ", "weight_kg: 45000",
    "weight_kg: 7e4", "cruise_mach: .nan", "cruise_altitude_ft: .inf", "isa_dev_c:",
    "  - {at_nm: 0, isa_dev_c: 5}", "step_climbs:", "  - at_nm: 100", "    altitude_ft: 39000",
    "via: [CYYZ", "via: [YOW]", "&a x: 1", "y: *a", "? [a]", ": :", "\t- x", "- item", "---",
    "!!python/object/apply:os.system [ls]", "name: !!binary aGk=", '"key\\n": 1', "{a: [b, {c",
    "'unterminated", "# a comment", "", "cost_index: -1", "aircraft: ./E190", "low_ias_kt: 400",
]  # fmt: skip


@SETTINGS
@given(
    st.lists(st.sampled_from(FRAGMENTS), max_size=10) | st.lists(st.text(max_size=20), max_size=4)
)
def test_random_yaml_text_costs_or_is_a_vnav_error(lines: list[str]) -> None:
    _costs_or_vnav_error("\n".join(lines) + "\n")


@SETTINGS
@given(st.binary(max_size=200))
def test_random_bytes_cost_or_are_a_vnav_error(data: bytes) -> None:
    try:
        text = decode_plan(data, SOURCE)
    except VnavError as exc:
        assert str(exc).startswith(SOURCE) and "\n" not in str(exc)
        return
    _costs_or_vnav_error(text)


# --- PDB queries ---------------------------------------------------------------------------------

E190 = load_pdb("E190")

TABLES = E190.tables()


@st.composite
def queries(draw: st.DrawFn) -> tuple[str, list[float], bool]:
    """A table, one coordinate per axis (in range, at a bound, beyond, NaN or infinite), and
    whether the point is inside the grid."""
    name = draw(st.sampled_from(sorted(TABLES)))
    table = TABLES[name]
    coords, inside = [], True
    for axis in table.axes:
        lo, hi = table.bounds(axis)
        span = hi - lo
        kind = draw(st.integers(0, 5))
        if kind <= 2:
            x = draw(st.floats(lo, hi))
        elif kind == 3:
            x = draw(st.sampled_from([lo, hi]))
        else:
            # (beyond the rounding a bound takes: 1e-9 of the span, or the axis's own, 1e-4 C of
            # ISA deviation, for a weather field's 32-bit temperatures)
            beyond = max(1e-6 * span, 2.0 * AXIS_TOLERANCE.get(axis, 0.0))
            x = draw(
                st.floats(hi + beyond, hi + 10 * span)
                | st.floats(lo - 10 * span, lo - beyond)
                | st.sampled_from([math.nan, math.inf, -math.inf])
            )
            inside = False
        coords.append(x)
    return name, coords, inside


@settings(max_examples=400, deadline=None)
@given(queries())
def test_a_lookup_returns_a_number_in_the_tables_range_or_raises_a_range_error(
    query: tuple[str, list[float], bool],
) -> None:
    name, coords, inside = query
    table = TABLES[name]
    for output in table.outputs:
        values = table.values[output]
        try:
            scalar = table.lookup(output, *coords)
            array = table.lookup_array(output, *(np.array([c, c]) for c in coords))
        except PdbRangeError as exc:
            assert not inside and str(exc).startswith(f"{name}: ")
            continue
        assert inside
        # (within round-off: v0 * (1 - t) + v1 * t can pass the larger of the two by an ulp,
        # 92.73222000000001 against a largest value of 92.73222; as test_pdb_table allows)
        slack = 1e-9 * max(1.0, float(np.abs(values).max()))
        assert math.isfinite(scalar)
        assert values.min() - slack <= scalar <= values.max() + slack
        assert array.tolist() == pytest.approx([scalar, scalar], rel=1e-12, abs=1e-9)
    try:
        every = table.lookup_all(*coords)
    except PdbRangeError:
        assert not inside
    else:
        assert inside and len(every) == len(table.outputs)


@settings(max_examples=100, deadline=None)
@given(st.text(alphabet="aAeE019./~-_ ", max_size=8))
def test_a_random_aircraft_name_finds_a_pdb_or_is_a_pdb_error(name: str) -> None:
    try:
        find_pdb(name, allow_path=False)
    except PdbError as exc:
        assert "\n" not in str(exc)
