"""The parts of a flight plan that hold more than one value, each checked at its lines: step
climbs, an ISA profile, a wind, the fuel-planning keys (zfw_kg, alternate, reserves, taxi), the
points of the route, and the speeds and deviations a PDB's grids must hold. plan.py reads a
plan with them, and batch/row_plan.py a route file's row.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from vnav_cli.plan_check import _bounds, _Checker, _fixed, _fmt, _limits_of, _Range, _what
from vnav_cli.plan_keys import FIELDS, PLAN_KEYS, field_names, required_fields
from vnav_cli.route import Place
from vnav_cli.safe_yaml import Node as _Node
from vnav_cli.wind import STILL_AIR, Wind, WindLevel

if TYPE_CHECKING:
    from vnav_cli.plan import FlightPlan

#: The keys of `reserves:` (fuel planning, docs/flight-plan.md).
RESERVE_KEYS = field_names("reserves")
STEP_CLIMB_FT = 2000.0


@dataclass(frozen=True)
class StepClimb:
    """A planned step climb: at at_nm from the origin, climb to altitude_ft; line in the plan."""

    at_nm: float
    altitude_ft: float
    line: int


@dataclass(frozen=True)
class Reserves:
    """The reserve policy of a fuel plan (defaults: ICAO Annex 6 Part I and EASA, as
    docs/flight-plan.md cites them); alternate_cruise_altitude_ft None: the aircraft's."""

    contingency_pct: float = 5.0
    contingency_min_minutes: float = 5.0
    final_reserve_minutes: float = 30.0
    alternate_cruise_altitude_ft: float | None = None
    extra_kg: float = 0.0


def _fuel_planning(
    check: _Checker, given: dict[str, _Node], destination: Place, info: Any, altitude: _Range
) -> dict[str, Any]:
    """The fuel-planning fields of a plan that gives zfw_kg: zfw, alternate, reserves, taxi."""
    out: dict[str, Any] = {"zfw_kg": check.number(given["zfw_kg"], "zfw_kg", _limits_of(info)[0])}
    if "alternate" in given:
        alternate = check.place(given["alternate"], "alternate")
        if same_place(alternate, destination):
            check.fail(
                given["alternate"].line,
                "alternate",
                f"{alternate.label()} is the destination; an alternate is another airport",
            )
        out["alternate"] = alternate
    if "reserves" in given:
        entries = check.mapping(given["reserves"], "reserves", RESERVE_KEYS, ())
        if "alternate_cruise_altitude_ft" in entries and "alternate" not in given:
            check.fail(  # it was ignored: no alternate leg is planned without one
                entries["alternate_cruise_altitude_ft"].line,
                "reserves.alternate_cruise_altitude_ft",
                "the plan gives no alternate, whose cruise altitude this is; give alternate "
                "(an airport) or leave the key out",
            )
        fields = FIELDS["reserves"]
        allowed = {
            key: altitude if spec.limit == "altitude" else _bounds(spec)
            for key, spec in fields.items()
        }
        allowed["extra_kg"] = _fixed(0.0, float(info.mtow_kg), "kg")  # at most the MTOW
        out["reserves"] = Reserves(
            **{
                key: check.number(node, f"reserves.{key}", allowed[key])
                for key, node in entries.items()
            }
        )
    taxi = _bounds(PLAN_KEYS["taxi_kg"])
    if "taxi_kg" in given:
        out["taxi_kg"] = check.number(given["taxi_kg"], "taxi_kg", taxi)
    elif (info.defaults or {}).get("taxi_kg") is not None:
        node = _Node(info.defaults["taxi_kg"], given["aircraft"].line)
        out["taxi_kg"] = check.number(node, "taxi_kg", taxi, " (the aircraft's default)")
    return out


#: (plan field, PDB tables whose grid must hold it, the tables' axis)
_GRID_CHECKS = (
    ("climb_ias_kt", ("climb_ias",), "ias_kt"),
    ("low_ias_kt", ("climb_ias", "descent_ias"), "ias_kt"),
    ("descent_ias_kt", ("descent_ias",), "ias_kt"),
    ("climb_mach", ("climb_mach",), "mach"),
    ("cruise_mach", ("cruise_mach",), "mach"),
    ("descent_mach", ("descent_mach",), "mach"),
)


_GRID_CACHE: dict[int, tuple[Any, dict[tuple[str, str], tuple[float, float]] | None]] = {}


def _grid_bounds_of(pdb: Any) -> dict[tuple[str, str], tuple[float, float]] | None:
    """(table, axis) -> grid bounds of a PDB, computed once per PDB; None without tables."""
    hit = _GRID_CACHE.get(id(pdb))
    if hit is None or hit[0] is not pdb:
        tables = getattr(pdb, "tables", None)
        found: dict[tuple[str, str], tuple[float, float]] | None = None
        if callable(tables):
            found = {
                (name, axis): table.bounds(axis)
                for name, table in tables().items()
                for axis in table.axes
            }
        if len(_GRID_CACHE) > 64:
            _GRID_CACHE.clear()
        hit = (pdb, found)
        _GRID_CACHE[id(pdb)] = hit
    return hit[1]


def _check_grids(
    check: _Checker, plan: FlightPlan, pdb: Any, given: dict[str, _Node], aircraft_line: int
) -> None:
    """Speeds and ISA deviations inside the PDB's grids: an error at the plan's line, not later.

    The aircraft's limits (VMO, MMO) can be wider than what its tables cover; the engine would
    stop at the first lookup outside a table, naming the table but not the plan's line.
    """
    bounds = _grid_bounds_of(pdb)
    if bounds is None:
        return  # a stand-in PDB without tables (tests of the plan format alone)

    def within(key: str, value: float, names: tuple[str, ...], axis: str, line: int) -> None:
        for name in names:
            span = bounds.get((name, axis))
            if span is None:
                continue
            lo, hi = span
            if not lo - 1e-9 <= value <= hi + 1e-9:
                check.fail(
                    line,
                    key,
                    f"{_fmt(value)} is outside the PDB's {name} grid of {axis} "
                    f"{_fmt(lo)}..{_fmt(hi)}",
                )

    for key, names, axis in _GRID_CHECKS:
        line = given[key].line if key in given else aircraft_line
        within(key, float(getattr(plan, key)), names, axis, line)
    isa_tables = ("climb_ias", "cruise_mach", "descent_ias")
    node = given.get("isa_dev_c")
    if plan.isa_profile and node is not None and isinstance(node.value, list):
        for index, (_at, isa) in enumerate(plan.isa_profile):
            item = node.value[index]
            line = item.value["isa_dev_c"].line if isinstance(item.value, dict) else item.line
            within(f"isa_dev_c[{index}].isa_dev_c", isa, isa_tables, "isa_dev_c", line)
    elif node is not None:
        within("isa_dev_c", plan.isa_dev_c, isa_tables, "isa_dev_c", node.line)


def same_place(a: Place, b: Place) -> bool:
    """True when a and b are one place: the same coordinates, or longitudes 360 degrees apart
    (180 and -180), or the same pole at any longitude (the route would have a leg of 0 nm)."""
    if a.lat != b.lat:
        return False
    return abs(a.lat) == 90.0 or a.lon == b.lon or abs(a.lon - b.lon) == 360.0


def _check_consecutive(check: _Checker, nodes: list[_Node], points: tuple[Place, ...]) -> None:
    paths = ["origin", *(f"via[{i}]" for i in range(len(points) - 2)), "destination"]
    for i in range(1, len(points)):
        if same_place(points[i], points[i - 1]):
            same = f"{points[i].label()} is the same place as {paths[i - 1]}"
            message = f"{same}; consecutive points must differ"
            check.fail(nodes[i].line, paths[i], message)


def _isa(check: _Checker, given: dict[str, _Node]) -> tuple[float, tuple[tuple[float, float], ...]]:
    isa = _bounds(PLAN_KEYS["isa_dev_c"])
    node = given.get("isa_dev_c")
    if node is None:
        return 0.0, ()
    if not isinstance(node.value, list):
        if isinstance(node.value, bool) or not isinstance(node.value, int | float):
            what = f"{isa.allowed()}, or a list of {{at_nm, isa_dev_c}} points"
            check.fail(node.line, "isa_dev_c", f"expected {what}, got {_what(node.value)}")
        return check.number(node, "isa_dev_c", isa), ()
    if not node.value:
        check.fail(node.line, "isa_dev_c", "empty list; give at least one {at_nm, isa_dev_c} point")
    profile: list[tuple[float, float]] = []
    for index, item in enumerate(node.value):
        path = f"isa_dev_c[{index}]"
        point = check.mapping(item, path, field_names("isa_point"), required_fields("isa_point"))
        at_nm = check.number(point["at_nm"], f"{path}.at_nm", _bounds(FIELDS["isa_point"]["at_nm"]))
        if profile and at_nm <= profile[-1][0]:
            message = (
                f"{_fmt(at_nm)} is not after the previous point's {_fmt(profile[-1][0])} nm; "
                "points must be in increasing at_nm order"
            )
            check.fail(point["at_nm"].line, f"{path}.at_nm", message)
        isa_dev_c = _bounds(FIELDS["isa_point"]["isa_dev_c"])
        profile.append((at_nm, check.number(point["isa_dev_c"], f"{path}.isa_dev_c", isa_dev_c)))
    return profile[0][1], tuple(profile)


_WIND_FORMS = (
    "{component_kt: -40} (along the track, + a tailwind), {speed_kt: 80, from_deg: 270}, or a "
    "list of {altitude_ft, speed_kt, from_deg}"
)


def _wind(check: _Checker, given: dict[str, _Node]) -> Wind:
    """The plan's wind: an along-track component, a vector, or vectors at altitudes."""
    node = given.get("wind")
    if node is None:
        return STILL_AIR
    vector, level_fields = FIELDS["wind_vector"], FIELDS["wind_level"]
    if isinstance(node.value, dict):
        mixed = "component_kt" in node.value and {"speed_kt", "from_deg"} & set(node.value)
        if mixed:
            check.fail(
                node.line,
                "wind",
                "give either {component_kt} (along the track) or {speed_kt, from_deg} (a "
                "vector), not both",
            )
        if "component_kt" in node.value:
            entries = check.mapping(
                node, "wind", field_names("wind_component"), required_fields("wind_component")
            )
            along = _bounds(FIELDS["wind_component"]["component_kt"])
            return Wind(
                component_kt=check.number(entries["component_kt"], "wind.component_kt", along)
            )
        entries = check.mapping(
            node, "wind", field_names("wind_vector"), required_fields("wind_vector")
        )
        level = WindLevel(
            0.0,
            check.number(entries["speed_kt"], "wind.speed_kt", _bounds(vector["speed_kt"])),
            check.number(entries["from_deg"], "wind.from_deg", _bounds(vector["from_deg"])),
        )
        return Wind(levels=(level,))
    if not isinstance(node.value, list):
        check.fail(node.line, "wind", f"expected {_WIND_FORMS}, got {_what(node.value)}")
    if len(node.value) < 2:
        check.fail(
            node.line,
            "wind",
            "a wind profile needs at least 2 altitudes; give {speed_kt, from_deg} for one wind "
            "at every altitude",
        )
    levels: list[WindLevel] = []
    for index, item in enumerate(node.value):
        path = f"wind[{index}]"
        point = check.mapping(item, path, field_names("wind_level"), required_fields("wind_level"))
        level = WindLevel(
            *(
                check.number(point[key], f"{path}.{key}", _bounds(level_fields[key]))
                for key in ("altitude_ft", "speed_kt", "from_deg")
            )
        )
        if levels and level.altitude_ft <= levels[-1].altitude_ft:
            check.fail(
                point["altitude_ft"].line,
                f"{path}.altitude_ft",
                f"{_fmt(level.altitude_ft)} is not above the previous point's "
                f"{_fmt(levels[-1].altitude_ft)} ft; points must be in increasing altitude order",
            )
        levels.append(level)
    return Wind(levels=tuple(levels))


def _step_climbs(
    check: _Checker, given: dict[str, _Node], cruise_altitude_ft: float, altitude: _Range
) -> tuple[StepClimb, ...]:
    node = given.get("step_climbs")
    if node is None:
        return ()
    items = check.items(node, "step_climbs", "a list of {at_nm, altitude_ft} step climbs")
    steps: list[StepClimb] = []
    previous_ft = cruise_altitude_ft
    for index, item in enumerate(items):
        path = f"step_climbs[{index}]"
        step = check.mapping(item, path, field_names("step"), required_fields("step"))
        at_node = step["at_nm"]
        at_nm = check.number(at_node, f"{path}.at_nm", _bounds(FIELDS["step"]["at_nm"]))
        if at_nm == 0.0:
            check.fail(
                at_node.line, f"{path}.at_nm", "0 is not after the origin; allowed: above 0 nm"
            )
        if steps and at_nm <= steps[-1].at_nm:
            message = (
                f"{_fmt(at_nm)} is not after the previous step climb's {_fmt(steps[-1].at_nm)} nm; "
                "step climbs must be in increasing at_nm order"
            )
            check.fail(at_node.line, f"{path}.at_nm", message)
        if "altitude_ft" in step:
            altitude_node, note = step["altitude_ft"], ""
        else:
            altitude_node = _Node(previous_ft + STEP_CLIMB_FT, item.line)
            note = f" (the default: previous altitude {_fmt(previous_ft)} + {_fmt(STEP_CLIMB_FT)})"
        altitude_ft = check.number(altitude_node, f"{path}.altitude_ft", altitude, note)
        if altitude_ft <= previous_ft:
            message = (
                f"{_fmt(altitude_ft)} is not above the previous cruise altitude "
                f"{_fmt(previous_ft)} ft; a step climb must climb"
            )
            check.fail(altitude_node.line, f"{path}.altitude_ft", message)
        steps.append(StepClimb(at_nm=at_nm, altitude_ft=altitude_ft, line=item.line))
        previous_ft = altitude_ft
    return tuple(steps)
