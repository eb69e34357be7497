"""The YAML flight plan: a flat mapping parsed with line numbers and validated against the aircraft.

The YAML is composed into nodes with a safe loader that refuses anchors and aliases (so an alias
bomb fails at its first anchor) and the Python values are built here from those nodes, so every
key keeps its line and every error reads `FILE:LINE: KEY: what is wrong`. docs/flight-plan.md is
the user's description of the format; the rules below are the ones it lists.
"""

from __future__ import annotations

import bisect
import functools
import math
import operator
import os
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import MISSING, dataclass, field, fields, replace
from datetime import datetime
from pathlib import Path
from types import MappingProxyType
from typing import Any

from vnav_cli.errors import FlightPlanError, PdbError, encoding_hint
from vnav_cli.outputs import folder_name
from vnav_cli.overrides import COMMAND_LINE, Override, apply_overrides
from vnav_cli.pdb.aircraft import DEFAULT_KEYS
from vnav_cli.plan_check import _bounds, _Checker, _fmt, _limits_of, _Range, _what
from vnav_cli.plan_fields import (  # noqa: F401 - StepClimb, Reserves: FlightPlan's parts
    RESERVE_KEYS,
    STEP_CLIMB_FT,
    Reserves,
    StepClimb,
    _check_consecutive,
    _check_grids,
    _fuel_planning,
    _isa,
    _step_climbs,
    _wind,
)
from vnav_cli.plan_keys import (  # noqa: F401 - KEYS and the limits are this module's API too
    FIELDS,
    ISA_LIMIT_C,
    KEYS,
    MAX_COST_INDEX_KG_H,
    MIN_ALTITUDE_FT,
    MIN_IAS_KT,
    MIN_MACH,
    PLAN_KEYS,
    REQUIRED_KEYS,
    WIND_LIMIT_KT,
    Key,
    field_names,
    required_fields,
)
from vnav_cli.route import Place
from vnav_cli.safe_yaml import Node as _Node
from vnav_cli.safe_yaml import Rules, compose
from vnav_cli.safe_yaml import record_lines as _record_lines
from vnav_cli.weather.source import WeatherSource, parse_departure_time
from vnav_cli.wind import STILL_AIR, Wind

MAX_PLAN_BYTES = 1 << 20
#: How a plan file is read (vnav_cli/safe_yaml.py): a via list of more than 1,000 points, or a
#: plan of more than 20,000 values, is refused before it is built.
PLAN_YAML = Rules(FlightPlanError, "a flight plan")
#: The keys of `reserves:` (fuel planning, docs/flight-plan.md).
#: The keys that only a fuel plan (zfw_kg) reads.
FUEL_PLAN_KEYS = tuple(key for key, spec in PLAN_KEYS.items() if spec.together == "zfw_kg")
# Keys whose default comes from the PDB's aircraft defaults.
AIRCRAFT_DEFAULT_KEYS = DEFAULT_KEYS
DEFAULT_LOW_IAS_KT = 250.0
DEFAULT_SPACING_NM = 25.0
DEFAULT_TOLERANCE_NM = 0.1
_first = operator.itemgetter(0)
#: The required keys as a message lists them: `weight_kg (or zfw_kg, for a fuel plan)`.
_REQUIRED_SHOWN = ", ".join(
    f"{k} (or {PLAN_KEYS[k].instead}, for a fuel plan)" if PLAN_KEYS[k].instead else k
    for k in REQUIRED_KEYS
)


@dataclass(frozen=True)
class FlightPlan:
    """A validated flight plan, defaults resolved; `lines` maps key paths to 1-based lines.

    A plan that gives zfw_kg instead of weight_kg asks for a fuel plan (vnav_cli/fuel_plan.py):
    its weight_kg holds the ZFW until the fuel plan finds the weight at 2,000 ft.
    """

    name: str
    aircraft: str
    source: str
    origin: Place
    destination: Place
    via: tuple[Place, ...]
    weight_kg: float
    cruise_altitude_ft: float
    cruise_mach: float
    climb_ias_kt: float
    climb_mach: float
    descent_mach: float
    descent_ias_kt: float
    low_ias_kt: float
    isa_dev_c: float
    isa_profile: tuple[tuple[float, float], ...]
    step_climbs: tuple[StepClimb, ...]
    waypoint_spacing_nm: float
    cost_index_kg_h: float
    tolerance_nm: float
    wind: Wind = STILL_AIR
    weather: WeatherSource | None = None  # a gridded field of wind and temperature
    zfw_kg: float | None = None
    alternate: Place | None = None
    reserves: Reserves = Reserves()  # noqa: RUF009 - a frozen dataclass
    taxi_kg: float | None = None  # None: not given and no default in the PDB
    lines: Mapping[str, int] = field(
        default_factory=lambda: MappingProxyType({}), compare=False, hash=False, repr=False
    )
    #: Lines that are command-line options (vnav_cli/overrides.py), by what names them.
    labels: Mapping[int, str] = field(
        default_factory=lambda: MappingProxyType({}), compare=False, hash=False, repr=False
    )

    def isa_dev_at(self, distance_nm: float) -> float:
        """ISA deviation (C) at distance_nm along the route: linear between profile points."""
        profile = self.isa_profile
        if not profile:
            return self.isa_dev_c
        i = bisect.bisect_right(profile, distance_nm, key=_first)
        if i == 0:
            return profile[0][1]
        if i == len(profile):
            return profile[-1][1]
        (x0, y0), (x1, y1) = profile[i - 1], profile[i]
        return y0 + (y1 - y0) * (distance_nm - x0) / (x1 - x0)

    def places(self) -> tuple[Place, ...]:
        """The route's points: origin, via points, destination."""
        return (self.origin, *self.via, self.destination)

    def location(self, key: str) -> str:
        """`FILE:LINE` of a key path such as 'cruise_mach' or 'step_climbs[1].at_nm'."""
        path = key
        while path not in self.lines and ("." in path or "[" in path):
            path = re.sub(r"(\.[^.\[]*|\[\d+\])$", "", path)
        line = self.lines.get(path, self.lines.get("aircraft", 1))
        return self.labels.get(line) or f"{self.source}:{line}"

    def error(self, key: str, message: str) -> FlightPlanError:
        """A FlightPlanError reading `FILE:LINE: KEY: message` for a key path of this plan."""
        return FlightPlanError(f"{self.location(key)}: {key}: {message}")


_UNSET = object()
#: Every FlightPlan field in order, with its default (an empty read-only mapping for the two
#: made by a factory; _UNSET: none).
_PLAN_FIELDS: dict[str, Any] = {
    f.name: (
        f.default
        if f.default is not MISSING
        else MappingProxyType({})
        if f.default_factory is not MISSING
        else _UNSET
    )
    for f in fields(FlightPlan)
}
_PLAN_REQUIRED = frozenset(name for name, value in _PLAN_FIELDS.items() if value is _UNSET)


def made_plan(**values: Any) -> FlightPlan:
    """FlightPlan(**values), without the frozen dataclass's __init__ setting the fields one at
    a time: a tenth of its time (0.5 us against 5.2), for a batch's plans, one a route.
    FlightPlan checks nothing in __init__ and has no __post_init__, so the plan is the same:
    its fields in their order, those not given at their defaults."""
    state = dict(_PLAN_FIELDS)
    state.update(values)
    if len(state) != len(_PLAN_FIELDS) or not values.keys() >= _PLAN_REQUIRED:
        FlightPlan(**values)  # raises the TypeError that names the field
    plan = object.__new__(FlightPlan)
    object.__setattr__(plan, "__dict__", state)
    return plan


def replaced_plan(plan: FlightPlan, **changes: Any) -> FlightPlan:
    """dataclasses.replace(plan, **changes) as made_plan makes a plan, from a plan's fields
    rather than every field passed by name: 1 us against 4 (the optimizer makes one a
    candidate, some thousand a route)."""
    if not changes.keys() <= _PLAN_FIELDS.keys():
        replace(plan, **changes)  # raises the TypeError that names the field
    state = vars(plan).copy()
    state.update(changes)
    out = object.__new__(FlightPlan)
    object.__setattr__(out, "__dict__", state)
    return out


def _is_explicit_path(aircraft: str) -> bool:
    return "/" in aircraft or "\\" in aircraft or aircraft.startswith((".", "~"))


def pdb_folder(name_or_path: str) -> Path:
    """The folder of the PDB an aircraft value names: a path, or a name on the search path."""
    from vnav_cli.pdb.search import find_pdb

    # A bare name must come from the PDB search path, never from a file of that name here.
    return find_pdb(name_or_path, allow_path=_is_explicit_path(name_or_path))


def aircraft_folder(aircraft: str, source: str) -> Path:
    """The PDB folder of a plan's aircraft value, a path being relative to the plan's folder."""
    return pdb_folder(_aircraft_path(aircraft.strip(), source))


def _load_by_default(name_or_path: str) -> Any:
    from vnav_cli.pdb.search import load_folder

    return load_folder(pdb_folder(name_or_path))


def _aircraft_path(aircraft: str, source: str) -> str:
    """The name, or the explicit path with ~ expanded and relative to the plan's directory."""
    if not _is_explicit_path(aircraft):
        return aircraft
    return in_plan_folder(aircraft, source)


#: The folders of the names a pipe or standard input is read by (`<(gen)` is /dev/fd/63).
_PIPE_FOLDERS = frozenset({"/dev", "/dev/fd", "/proc/self/fd", "/proc/thread-self/fd"})
_PROCESS_FDS = re.compile(r"/proc/\d+/fd")


def is_piped(source: str) -> bool:
    """Whether `source` is standard input or a pipe (`vnav cost <(gen)` reads /dev/fd/63),
    whose name says nothing of the plan nor where it came from."""
    if source == "<stdin>":
        return True
    base = os.path.dirname(source)
    return base in _PIPE_FOLDERS or _PROCESS_FDS.fullmatch(base) is not None


def source_folder(source: str) -> str:
    """The folder that paths in the file named `source` are relative to: its own, or "" (the
    current folder) for standard input and a pipe."""
    return "" if is_piped(source) else os.path.dirname(source)


def in_plan_folder(path: str, source: str) -> str:
    """A path a plan gives, with ~ expanded and relative to the plan's directory. Joined as
    text, not through Path, so that './E190' keeps the './' that marks it a path."""
    expanded = os.path.expanduser(path)
    base = source_folder(source)
    if base and not os.path.isabs(expanded):
        return os.path.join(base, expanded)
    return expanded


def parse_plan(
    text: str,
    source: str,
    load_pdb: Callable[[str], Any] | None = None,
    overrides: Sequence[Override] = (),
) -> tuple[FlightPlan, Any]:
    """The validated plan in text (source names it in messages) and the PDB it flies, with
    the values of `overrides` (from the command line) in place of the file's."""
    if len(text) > MAX_PLAN_BYTES:
        raise FlightPlanError(f"{source}:1: larger than 1 MiB; is it a flight plan?")
    root = compose(text, source, PLAN_YAML) if text else None
    root, labels = apply_overrides(root, overrides, PLAN_YAML)
    return _plan_of_root(root, source, load_pdb, labels)


@functools.lru_cache(maxsize=64)
def _stem(source: str) -> str:
    """A plan's default name: its file name without the extension (a batch asks per row)."""
    return Path(source).stem


def _plan_of_root(
    root: _Node | None,
    source: str,
    load_pdb: Callable[[str], Any] | None,
    labels: Mapping[int, str] | None = None,
) -> tuple[FlightPlan, Any]:
    """The validated plan of a composed YAML document (parse_plan and plan_from_mapping)."""
    if root is None:
        raise FlightPlanError(f"{source}:1: empty flight plan; required: {_REQUIRED_SHOWN}")
    if not isinstance(root.value, dict):
        raise FlightPlanError(
            f"{source}:{root.line}: expected a mapping of keys to values ('key: value' lines), "
            f"got {_what(root.value)}"
        )
    lines: dict[str, int] = {}
    _record_lines(root, "", lines)
    check = _Checker(source, labels)
    given: dict[str, _Node] = root.value
    fuel_planning = "zfw_kg" in given
    if fuel_planning and "weight_kg" in given:
        check.fail(
            given["zfw_kg"].line,
            "zfw_kg",
            "give either weight_kg (the weight at 2,000 ft) or zfw_kg (a fuel plan finds the "
            "fuel), not both",
        )
    # a required key that another key given stands in for (weight_kg, for zfw_kg) is not needed
    required = tuple(k for k in REQUIRED_KEYS if PLAN_KEYS[k].instead not in given)
    check.keys(root, "", KEYS, required, _REQUIRED_SHOWN)
    if not fuel_planning:  # read by a fuel plan only: never dropped silently
        for key in FUEL_PLAN_KEYS:
            if key in given:
                check.fail(
                    given[key].line,
                    key,
                    "only a fuel plan uses it, and this plan gives weight_kg: give zfw_kg "
                    f"instead of weight_kg for a fuel plan, or leave {key} out",
                )

    aircraft = check.text(given["aircraft"], "aircraft", "a PDB name such as E190, or a path")
    aircraft_line = given["aircraft"].line
    try:
        pdb = (load_pdb or _load_by_default)(_aircraft_path(aircraft, source))
    except PdbError as exc:
        check.fail(aircraft_line, "aircraft", str(exc))
    info = pdb.aircraft
    defaults: Mapping[str, Any] = info.defaults or {}

    fallbacks: dict[str, str] = {}  # key -> the name of the value it fell back to

    def note(key: str) -> str:
        """How a value not in the plan was found, as messages mark it (empty: the plan's)."""
        if key in given:
            return ""
        if key in AIRCRAFT_DEFAULT_KEYS and defaults.get(key) is not None:
            return " (the aircraft's default)"
        return f" (from {fallbacks[key]})" if key in fallbacks else ""

    def value(key: str, allowed: _Range, fallback: tuple[float, str] | None = None) -> float:
        """The plan's value, else the aircraft's default, else the fallback (value, its name)."""
        if key in given:
            return check.number(given[key], key, allowed)
        if key in AIRCRAFT_DEFAULT_KEYS and defaults.get(key) is not None:
            default = _Node(defaults[key], aircraft_line)
            return check.number(default, key, allowed, note(key))
        if fallback is not None:
            fallbacks[key] = fallback[1]
            return check.number(_Node(fallback[0], aircraft_line), key, allowed, note(key))
        check.fail(
            aircraft_line,
            key,
            f"not given, and aircraft {aircraft} has no default; give {allowed.allowed()}",
        )

    name = None
    if "name" in given:
        name = check.text(given["name"], "name", "text naming the flight")
    origin = check.place(given["origin"], "origin")
    via_nodes = (
        check.items(given["via"], "via", "a list of points, e.g. [CYWG]") if "via" in given else []
    )
    via = tuple(check.place(item, f"via[{i}]") for i, item in enumerate(via_nodes))
    destination = check.place(given["destination"], "destination")
    if name is None:
        # A flight given on the command line, or by a pipe (whose file name says nothing:
        # /dev/fd/63 would be "63"), is named after its ends: `vnav cost CYUL CYVR ...` is
        # "CYUL-CYVR", a place given as a mapping its name or its coordinates.
        named_by_ends = source == COMMAND_LINE or is_piped(source)
        name = f"{origin.label()}-{destination.label()}" if named_by_ends else _stem(source)
    _check_consecutive(
        check, [given["origin"], *via_nodes, given["destination"]], (origin, *via, destination)
    )

    weight, altitude, mach, ias = _limits_of(info)
    weight_key = "zfw_kg" if fuel_planning else "weight_kg"
    weight_kg = check.number(given[weight_key], weight_key, weight)
    if weight_kg <= 0.0:
        check.fail(given[weight_key].line, weight_key, f"{_fmt(weight_kg)} is not above 0 kg")
    cruise_altitude_ft = value("cruise_altitude_ft", altitude)
    cruise_mach = value("cruise_mach", mach)
    climb_ias_kt = value("climb_ias_kt", ias)
    climb_mach = value("climb_mach", mach, (cruise_mach, "cruise_mach"))
    descent_mach = value("descent_mach", mach, (cruise_mach, "cruise_mach"))
    descent_ias_kt = value("descent_ias_kt", ias, (climb_ias_kt, "climb_ias_kt"))
    low_ias_kt = value("low_ias_kt", ias, (DEFAULT_LOW_IAS_KT, "the default"))
    # The PDB accelerates in climb and decelerates in descent at 10,000 ft, never the reverse.
    for key, ias_kt, phase in (
        ("climb_ias_kt", climb_ias_kt, "the climb accelerates"),
        ("descent_ias_kt", descent_ias_kt, "the descent decelerates"),
    ):
        if ias_kt < low_ias_kt:
            line = given[key].line if key in given else aircraft_line
            message = (
                f"{_fmt(ias_kt)}{note(key)} is below low_ias_kt {_fmt(low_ias_kt)}"
                f"{note('low_ias_kt')}; {phase} to it at 10,000 ft"
            )
            check.fail(line, key, message)
    isa_dev_c, isa_profile = _isa(check, given)
    plan = FlightPlan(
        name=name,
        aircraft=aircraft,
        source=source,
        origin=origin,
        destination=destination,
        via=via,
        weight_kg=weight_kg,
        cruise_altitude_ft=cruise_altitude_ft,
        cruise_mach=cruise_mach,
        climb_ias_kt=climb_ias_kt,
        climb_mach=climb_mach,
        descent_mach=descent_mach,
        descent_ias_kt=descent_ias_kt,
        low_ias_kt=low_ias_kt,
        isa_dev_c=isa_dev_c,
        isa_profile=isa_profile,
        step_climbs=_step_climbs(check, given, cruise_altitude_ft, altitude),
        waypoint_spacing_nm=value(
            "waypoint_spacing_nm",
            _bounds(PLAN_KEYS["waypoint_spacing_nm"]),
            (DEFAULT_SPACING_NM, "the default"),
        ),
        cost_index_kg_h=value("cost_index", _bounds(PLAN_KEYS["cost_index"]), (0.0, "the default")),
        tolerance_nm=value(
            "tolerance_nm",
            _bounds(PLAN_KEYS["tolerance_nm"]),
            (DEFAULT_TOLERANCE_NM, "the default"),
        ),
        wind=_wind(check, given),
        weather=_weather(check, given, source),
        **(_fuel_planning(check, given, destination, info, altitude) if fuel_planning else {}),
        lines=MappingProxyType(lines),
        labels=MappingProxyType(dict(labels or {})),
    )
    _check_grids(check, plan, pdb, given, aircraft_line)
    return plan, pdb


def _weather(check: _Checker, given: dict[str, _Node], source: str) -> WeatherSource | None:
    """The plan's gridded field and departure time: both or neither, and then no wind or ISA
    deviation of its own (the field gives them)."""
    node, when = given.get("weather"), given.get("departure_time")
    if node is None and when is None:
        return None
    if node is None or when is None:
        there, missing = (node, "departure_time") if when is None else (when, "weather")
        assert there is not None
        key = "weather" if when is None else "departure_time"
        check.fail(there.line, key, f"needs {missing} too: the field is flown from that time")
    for other in ("wind", "isa_dev_c"):
        if other in given:
            check.fail(
                given[other].line,
                other,
                "the plan gives a weather field, whose winds and temperatures are flown; give "
                "one or the other, not both",
            )
    file = check.text(node, "weather", "the path of a NetCDF or GRIB2 weather file")
    if folder_name(file) is not None:  # Path("field.nc/.") would read field.nc
        check.fail(node.line, "weather", f"{file!r} names a folder; give a NetCDF or GRIB2 file")
    value = when.value  # text in a file; a datetime from a mapping that YAML 1.1 loaded
    departure = parse_departure_time(
        value.isoformat()
        if isinstance(value, datetime)
        else check.text(when, "departure_time", "a date and time such as 2026-12-15T10:00:00Z")
    )
    if isinstance(departure, str):
        check.fail(when.line, "departure_time", departure)
    return WeatherSource(Path(in_plan_folder(file, source)), departure)


def check_against_route(plan: FlightPlan, route_length_nm: float) -> None:
    """Refuse step climbs and ISA profile points that do not lie on a route of route_length_nm."""
    # (the length cut to 0.1 nm, never rounded up: 1994 is outside a route of 1993.96 nm,
    # which 'outside the route (0..1994 nm)' contradicted)
    span = f"(0..{math.floor(route_length_nm * 10.0) / 10.0:.1f} nm)"
    for index, step in enumerate(plan.step_climbs):
        if not 0.0 < step.at_nm < route_length_nm:
            key = f"step_climbs[{index}].at_nm"
            raise plan.error(key, f"{_fmt(step.at_nm)} is outside the route {span}")
    for index, (at_nm, _) in enumerate(plan.isa_profile):
        if not 0.0 <= at_nm <= route_length_nm:
            key = f"isa_dev_c[{index}].at_nm"
            raise plan.error(key, f"{_fmt(at_nm)} is outside the route {span}")


def decode_plan(data: bytes, source: str) -> str:
    """The text of a plan's bytes: at most 1 MiB of UTF-8 (a byte order mark is dropped)."""
    if len(data) > MAX_PLAN_BYTES:
        raise FlightPlanError(f"{source}: larger than 1 MiB; is it a flight plan?")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise FlightPlanError(
            f"{source}:{line}: not UTF-8 text (byte {exc.start})"
            + (encoding_hint(data) or "; is it a flight plan?")
        ) from None


def read_plan_text(path: Path, source: str | None = None) -> str:
    """The text of the plan file at path, read no further than 1 MiB (the path may be a pipe or
    a device) and decoded; `source` names it in messages (default: the path)."""
    name = str(path) if source is None else source
    if name == "":  # Path("") is the current folder
        raise FlightPlanError("'': an empty file name; give a flight plan file")
    try:
        folder = path.is_dir()
    except (OSError, ValueError):  # (a name too long to look up: open() below says so)
        folder = False
    if folder:
        raise FlightPlanError(f"{name}: a folder, not a flight plan file")
    if (how := folder_name(name)) is not None:  # Path("plan.yaml/.") is Path("plan.yaml")
        raise FlightPlanError(f"{name}: {how}, which names a folder; give a plan file")
    try:
        with path.open("rb") as stream:
            data = stream.read(MAX_PLAN_BYTES + 1)
    except FileNotFoundError:
        raise FlightPlanError(f"{name}: no such flight plan file") from None
    except (OSError, ValueError) as exc:
        reason = getattr(exc, "strerror", None) or exc
        raise FlightPlanError(f"{name}: cannot read the flight plan: {reason}") from None
    return decode_plan(data, name)


def read_plan(path: Path, load_pdb: Callable[[str], Any] | None = None) -> tuple[FlightPlan, Any]:
    """The validated plan in the file at path (at most 1 MiB of UTF-8) and the PDB it flies."""
    return parse_plan(read_plan_text(path), str(path), load_pdb)


def compose_plan_yaml(text: str, source: str, rules: Rules = PLAN_YAML) -> Any:
    """YAML text read by the flight-plan rules as nodes (`.value`, `.line`), or None if empty."""
    return compose(text, source, rules)


def plan_from_mapping(
    mapping: Mapping[str, Any],
    source: str,
    line: int = 1,
    load_pdb: Callable[[str], Any] | None = None,
) -> tuple[FlightPlan, Any]:
    """The plan of a mapping of keys to values, validated as parse_plan validates a file.

    A value is a plain value (as YAML gives it: number, text, list, mapping), reported at
    `line` of `source`, or a node of compose_plan_yaml, reported at its own line.
    """
    return _plan_of_root(_as_node(dict(mapping), line), source, load_pdb)


def _as_node(value: Any, line: int) -> _Node:
    if isinstance(value, _Node):
        return value
    if isinstance(value, dict):
        return _Node({str(k): _as_node(v, line) for k, v in value.items()}, line)
    if isinstance(value, list | tuple):
        return _Node([_as_node(v, line) for v in value], line)
    return _Node(value, line)
