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
from typing import Any, NoReturn

from vnav_cli.errors import FlightPlanError, PdbError, RouteError, encoding_hint
from vnav_cli.errors import one_line as _one_line
from vnav_cli.outputs import folder_name
from vnav_cli.overrides import COMMAND_LINE, Override, apply_overrides
from vnav_cli.pdb.aircraft import DEFAULT_KEYS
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
from vnav_cli.route import Place, find_airport
from vnav_cli.safe_yaml import Node as _Node
from vnav_cli.safe_yaml import Rules, compose
from vnav_cli.safe_yaml import record_lines as _record_lines
from vnav_cli.weather.source import WeatherSource, parse_departure_time
from vnav_cli.wind import STILL_AIR, Wind, WindLevel

MAX_PLAN_BYTES = 1 << 20
#: How a plan file is read (vnav_cli/safe_yaml.py): a via list of more than 1,000 points, or a
#: plan of more than 20,000 values, is refused before it is built.
PLAN_YAML = Rules(FlightPlanError, "a flight plan")
#: The keys of `reserves:` (fuel planning, docs/flight-plan.md).
RESERVE_KEYS = field_names("reserves")
#: The keys that only a fuel plan (zfw_kg) reads.
FUEL_PLAN_KEYS = tuple(key for key, spec in PLAN_KEYS.items() if spec.together == "zfw_kg")
# Keys whose default comes from the PDB's aircraft defaults.
AIRCRAFT_DEFAULT_KEYS = DEFAULT_KEYS
DEFAULT_LOW_IAS_KT = 250.0
DEFAULT_SPACING_NM = 25.0
DEFAULT_TOLERANCE_NM = 0.1
STEP_CLIMB_FT = 2000.0
_MIN_ALTITUDE_FT, _MIN_MACH, _MIN_IAS_KT = MIN_ALTITUDE_FT, MIN_MACH, MIN_IAS_KT
_first = operator.itemgetter(0)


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
    reserves: Reserves = Reserves()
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


# --- YAML with lines -----------------------------------------------------------------------------


def _fmt(x: float) -> str:
    if math.isfinite(x) and x == int(x) and abs(x) < 1e15:
        return str(int(x))
    return repr(float(x))


def _what(value: Any) -> str:
    if value is None:
        return "no value (null)"
    if isinstance(value, bool):
        return f"{str(value).lower()} (a yes/no value)"
    if isinstance(value, str):
        return f"text {value[:40]!r}"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, int | float):
        return f"the number {str(value)[:20]}"
    # (only a mapping made in Python holds other values: vnav_cli.api, plan_from_mapping)
    return f"a value of Python type {type(value).__name__}"


@dataclass(frozen=True)
class _Range:
    """Allowed values of a number: low..high (high None: no upper limit), with their names."""

    low: float
    low_name: str
    high: float | None
    high_name: str
    unit: str

    def allowed(self) -> str:
        unit = f" {self.unit}" if self.unit else ""
        if self.high is None:
            return f"a number of at least {_fmt(self.low)}{unit}"
        return f"a number from {_fmt(self.low)} to {_fmt(self.high)}{unit}"


@functools.lru_cache(maxsize=64)
def _fixed(low: float, high: float | None, unit: str) -> _Range:
    unit_text = f" {unit}" if unit else ""
    high_name = "" if high is None else f"the maximum {_fmt(high)}{unit_text}"
    return _Range(low, f"the minimum {_fmt(low)}{unit_text}", high, high_name, unit)


def _bounds(spec: Key) -> _Range:
    """The fixed range of a key of vnav_cli/plan_keys.py."""
    assert spec.low is not None and not spec.limit  # a table entry, not user input
    return _fixed(spec.low, spec.high, spec.unit)


class _Checker:
    """Reads typed, range-checked values out of the nodes; every failure names FILE:LINE: KEY."""

    def __init__(self, source: str, labels: Mapping[int, str] | None = None) -> None:
        self.source = source
        self.labels = labels or {}

    def fail(self, line: int, key: str, message: str) -> NoReturn:
        where = self.labels.get(line) or f"{self.source}:{line}"
        raise FlightPlanError(_one_line(f"{where}: {key}: {message}"))

    def keys(
        self, node: _Node, path: str, known: tuple[str, ...], required: tuple[str, ...]
    ) -> None:
        for key, child in sorted(node.value.items(), key=lambda item: item[1].line):
            if key not in known:
                import difflib

                close = difflib.get_close_matches(key, known, n=1)
                hint = (
                    f"did you mean '{close[0]}'?" if close else f"the keys are {', '.join(known)}"
                )
                shown = key if key.strip() else repr(key)
                self.fail(child.line, f"{path}{shown}", f"unknown key {key!r}; {hint}")
        for key in required:
            if key not in node.value:
                self.fail(node.line, f"{path}{key}", f"missing; required: {', '.join(required)}")

    def number(self, node: _Node, key: str, allowed: _Range, note: str = "") -> float:
        value = node.value
        if isinstance(value, bool) or not isinstance(value, int | float):
            self.fail(node.line, key, f"expected {allowed.allowed()}, got {_what(value)}")
        try:
            x = float(value)
        except OverflowError:
            self.fail(
                node.line, key, f"{str(value)[:20]}... is too large; allowed: {allowed.allowed()}"
            )
        if not math.isfinite(x):
            self.fail(
                node.line,
                key,
                f"{_fmt(x)}{note} is not a finite number; allowed: {allowed.allowed()}",
            )
        if x < allowed.low:
            self.fail(node.line, key, f"{_fmt(x)}{note} is below {allowed.low_name}")
        if allowed.high is not None and x > allowed.high:
            self.fail(node.line, key, f"{_fmt(x)}{note} is above {allowed.high_name}")
        return x + 0.0  # -0 is 0 (a cost index of -0.0 was printed "CI -0 kg/h")

    def text(self, node: _Node, key: str, what: str) -> str:
        if not isinstance(node.value, str) or not node.value.strip():
            got = "empty text" if isinstance(node.value, str) else _what(node.value)
            self.fail(node.line, key, f"expected {what}, got {got}")
        return node.value.strip()

    def items(self, node: _Node, key: str, what: str) -> list[_Node]:
        if not isinstance(node.value, list):
            self.fail(node.line, key, f"expected {what}, got {_what(node.value)}")
        return node.value

    def mapping(
        self, node: _Node, key: str, known: tuple[str, ...], required: tuple[str, ...]
    ) -> dict[str, _Node]:
        if not isinstance(node.value, dict):
            what = "a mapping {" + ", ".join(known) + "}"
            self.fail(node.line, key, f"expected {what}, got {_what(node.value)}")
        self.keys(node, f"{key}.", known, required)
        return node.value

    def place(self, node: _Node, key: str) -> Place:
        if isinstance(node.value, str):
            try:
                return find_airport(node.value)
            except RouteError as exc:
                self.fail(node.line, key, f"{exc}; give an airport code or {{lat: ..., lon: ...}}")
        if not isinstance(node.value, dict):
            what = "an ICAO or IATA airport code, or {lat: ..., lon: ...}"
            self.fail(node.line, key, f"expected {what}, got {_what(node.value)}")
        fields = FIELDS["place"]
        entries = self.mapping(node, key, field_names("place"), required_fields("place"))
        lat = self.number(entries["lat"], f"{key}.lat", _bounds(fields["lat"]))
        lon = self.number(entries["lon"], f"{key}.lon", _bounds(fields["lon"]))
        name = None
        if "name" in entries:
            name = self.text(entries["name"], f"{key}.name", "text naming the point")
        return Place(code=None, name=name, lat=lat, lon=lon)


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
        raise FlightPlanError(
            f"{source}:1: empty flight plan; required: {', '.join(REQUIRED_KEYS)}"
        )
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
    check.keys(root, "", KEYS, required)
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


_LIMITS_CACHE: dict[int, tuple[Any, tuple[_Range, _Range, _Range, _Range]]] = {}


def _limits_of(info: Any) -> tuple[_Range, _Range, _Range, _Range]:
    """_limits, computed once per aircraft (a batch validates thousands of plans of each)."""
    hit = _LIMITS_CACHE.get(id(info))
    if hit is None or hit[0] is not info:
        if len(_LIMITS_CACHE) > 64:
            _LIMITS_CACHE.clear()
        hit = (info, _limits(info))
        _LIMITS_CACHE[id(info)] = hit
    return hit[1]


def _limits(info: Any) -> tuple[_Range, _Range, _Range, _Range]:
    """The allowed weight, altitude, Mach and IAS ranges of the aircraft info of a PDB."""
    oew, mtow, max_ft = float(info.oew_kg), float(info.mtow_kg), float(info.max_altitude_ft)
    mmo, vmo = float(info.mmo), float(info.vmo_kt)
    return (
        _Range(
            oew, f"the aircraft's OEW {_fmt(oew)} kg",
            mtow, f"the aircraft's MTOW {_fmt(mtow)} kg", "kg",
        ),
        _Range(
            _MIN_ALTITUDE_FT, f"the minimum {_fmt(_MIN_ALTITUDE_FT)} ft",
            max_ft, f"the aircraft's maximum altitude {_fmt(max_ft)} ft", "ft",
        ),
        _Range(_MIN_MACH, f"the minimum {_MIN_MACH}", mmo, f"the aircraft's MMO {_fmt(mmo)}", ""),
        _Range(
            _MIN_IAS_KT, f"the minimum {_fmt(_MIN_IAS_KT)} kt",
            vmo, f"the aircraft's VMO {_fmt(vmo)} kt", "kt",
        ),
    )  # fmt: skip


def default_problems(info: Any, file: str) -> list[str]:
    """What of an aircraft.yaml's `defaults:` no plan could fly, one message each naming
    FILE: defaults.KEY: each default is checked as a plan's value of its key (`vnav pdb
    check`; a plan that leaves the key out is refused the same way, naming the default)."""
    by_limit = dict(zip(("weight", "altitude", "mach", "ias"), _limits_of(info), strict=True))
    check = _Checker(file, {0: file})
    out = []
    for key, value in (info.defaults or {}).items():
        spec = PLAN_KEYS[key]
        allowed = by_limit[spec.limit] if spec.limit else _bounds(spec)
        try:
            check.number(_Node(value, 0), f"defaults.{key}", allowed)
        except FlightPlanError as exc:
            out.append(str(exc))
    return out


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
    if path.is_dir():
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
