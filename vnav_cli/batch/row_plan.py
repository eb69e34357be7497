"""The flight plan of one CSV row of a batch: the template's values and each aircraft's defaults
worked out once per chunk, each row checking and reading only its own cells.

`RowPlans.plan` gives exactly the plan (lines included) that plan_from_mapping gives for the row's
mapping (`mapping`), or None whenever a value is not one its quick checks accept: the caller
then takes that full path, which gives the plan or the message it always gave. So this module
never words an error; it only has to refuse everything the full path refuses.
"""

from __future__ import annotations

import contextlib
import itertools
import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from datetime import datetime
from types import MappingProxyType
from typing import Any

from vnav_cli.batch.routes import CSV_ONLY, RouteRow, Template
from vnav_cli.errors import FlightPlanError, PdbError, RouteError
from vnav_cli.plan import (
    AIRCRAFT_DEFAULT_KEYS,
    DEFAULT_LOW_IAS_KT,
    DEFAULT_SPACING_NM,
    DEFAULT_TOLERANCE_NM,
    FIELDS,
    FUEL_PLAN_KEYS,
    KEYS,
    PLAN_KEYS,
    REQUIRED_KEYS,
    FlightPlan,
    _aircraft_path,
    _as_node,
    _weather,
    made_plan,
)
from vnav_cli.plan_check import _bounds, _Checker, _limits_of, _Range
from vnav_cli.plan_fields import (
    _GRID_CHECKS,
    StepClimb,
    _fuel_planning,
    _grid_bounds_of,
    _isa,
    _step_climbs,
    _wind,
    same_place,
)
from vnav_cli.route import Place, find_airport
from vnav_cli.safe_yaml import decimal, number_problem
from vnav_cli.wind import STILL_AIR, Wind

#: Plan keys whose CSV cells are numbers (the others are text, or `via`).
NUMBER_KEYS = frozenset(
    {
        "weight_kg", "cruise_altitude_ft", "cruise_mach", "climb_ias_kt", "climb_mach",
        "descent_mach", "descent_ias_kt", "low_ias_kt", "isa_dev_c", "waypoint_spacing_nm",
        "cost_index", "tolerance_nm", "wind_component_kt", "zfw_kg", "taxi_kg",
    }
)  # fmt: skip
#: A template's key that a route's own value of another key replaces, rather than clash with:
#: a route's zfw_kg asks for a fuel plan whatever the template's weight_kg, a route's weather
#: field gives the winds and temperatures the template's wind and isa_dev_c would.
REPLACED_BY = {
    "weight_kg": ("zfw_kg",),
    "zfw_kg": ("weight_kg",),
    "wind": ("weather", "wind_component_kt"),
    "isa_dev_c": ("weather",),
    "weather": ("wind", "wind_component_kt", "isa_dev_c"),
    "departure_time": ("wind", "wind_component_kt", "isa_dev_c"),
}
#: The reserve that needs an alternate (the alternate leg's cruise altitude).
ALTERNATE_ALTITUDE = "alternate_cruise_altitude_ft"
_KNOWN = frozenset(KEYS)
_REQUIRED = tuple((key, PLAN_KEYS[key].instead) for key in REQUIRED_KEYS)
_ISA = _bounds(PLAN_KEYS["isa_dev_c"])
_ALONG = _bounds(FIELDS["wind_component"]["component_kt"])
_SPACING = _bounds(PLAN_KEYS["waypoint_spacing_nm"])
_COST_INDEX = _bounds(PLAN_KEYS["cost_index"])
_TOLERANCE = _bounds(PLAN_KEYS["tolerance_nm"])
_ISA_TABLES = ("climb_ias", "cruise_mach", "descent_ias")
_FUEL_KEYS = ("aircraft", "zfw_kg", "alternate", "reserves", "taxi_kg")
_WEATHER_KEYS = ("weather", "departure_time", "wind", "isa_dev_c")
_EMPTY: Mapping[int, str] = MappingProxyType({})
_DEFAULT_KEYS = frozenset(AIRCRAFT_DEFAULT_KEYS)
_REFUSED = object()
_NUMBERS_KEPT = 4096


def csv_value(key: str, text: str) -> Any:
    """A cell as the flight-plan rules read the same text in YAML: a plain decimal number is
    one, other number forms (045000, 1_000) are refused, and anything else is text."""
    if key in NUMBER_KEYS:
        number = decimal(text)
        if number is not None:
            return number
        problem = number_problem(text)
        if problem is not None:
            raise FlightPlanError(f"{key}: {problem}")
    if key == "via":
        return text.replace(";", " ").split()
    return text


def template_values(template: Template, given: Mapping[str, Any]) -> Iterator[tuple[str, Any]]:
    """The template's (key, value) items that a route giving the keys of `given` keeps: all but
    those a key it gives replaces (REPLACED_BY), unless fixed. The departure time is fixed
    whenever the field is (--weather): the field is flown from it, so a route's own wind or ISA
    deviation beside the field must not drop it (that clash is the route's error, not a
    missing departure_time)."""
    fixed = template.fixed
    if "weather" in fixed:
        fixed = fixed | {"departure_time"}
    for key, value in template.values.items():
        if key in fixed or not any(other in given for other in REPLACED_BY.get(key, ())):
            yield key, value


def mapping(row: RouteRow, template: Template, kind: str, name: str) -> dict[str, Any]:
    """The plan mapping of a route: the template's values that the route does not replace,
    the route's own (CSV cells read as csv_value reads them), and the name."""
    out = dict(template_values(template, row.given))
    if kind == "csv":
        for key, text in row.given.items():
            if key in CSV_ONLY:  # e.g. wind_component_kt: wind: {component_kt: ...}
                plan_key, part = CSV_ONLY[key]
                out[plan_key] = {part: csv_value(key, text)}
            else:
                out[key] = csv_value(key, text)
    else:
        out.update(row.given)
    out.setdefault("name", name)
    return _without_template_fuel_keys(out, row.given, template)


def _without_template_fuel_keys(
    m: dict[str, Any], given: Mapping[str, Any], template: Template
) -> dict[str, Any]:
    """m less the template's fuel-plan keys (alternate, reserves, taxi_kg) when the route is not
    a fuel plan: they are for the routes that give zfw_kg (docs/batch.md). The route's own are
    kept, for the plan check to refuse beside weight_kg. Likewise the template's
    reserves.alternate_cruise_altitude_ft is for the fuel plans that have an alternate: a route
    without one flies the template's other reserves (its own reserves giving the key without an
    alternate is refused, as in a plan file)."""
    if "zfw_kg" in m:
        if "alternate" not in m and "reserves" not in given:
            reserves = m.get("reserves")
            if (
                reserves is template.values.get("reserves")
                and isinstance(reserves, dict)
                and ALTERNATE_ALTITUDE in reserves
            ):
                m["reserves"] = {k: v for k, v in reserves.items() if k != ALTERNATE_ALTITUDE}
        return m
    for key in FUEL_PLAN_KEYS:
        if key in m and key not in given and m[key] is template.values.get(key):
            del m[key]
    return m


class _RefusedError(Exception):
    """A value the quick checks do not accept: the full checks take the row."""


def _number(value: Any, allowed: _Range) -> float:
    """value as _Checker.number reads it, else _RefusedError."""
    if type(value) is not float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise _RefusedError
        try:
            value = float(value)
        except OverflowError:
            raise _RefusedError from None
    if not math.isfinite(value) or value < allowed.low:
        raise _RefusedError
    if allowed.high is not None and value > allowed.high:
        raise _RefusedError
    return value + 0.0  # as _Checker.number: -0 is 0


def _text(value: Any) -> str:
    """value as _Checker.text reads it (stripped, not empty), else _RefusedError."""
    if not isinstance(value, str) or not value.strip():
        raise _RefusedError
    return value.strip()


def _paths(path: str, value: Any, out: list[str]) -> None:
    """The key paths below a plain value, as record_lines finds them in its nodes."""
    if isinstance(value, dict):
        for key, child in value.items():
            child_path = f"{path}.{key}"
            out.append(child_path)
            _paths(child_path, child, out)
    elif isinstance(value, list | tuple):
        for index, child in enumerate(value):
            child_path = f"{path}[{index}]"
            out.append(child_path)
            _paths(child_path, child, out)


def _span(
    bounds: Mapping[tuple[str, str], tuple[float, float]], names: tuple[str, ...], axis: str
) -> tuple[float, float]:
    """The values inside every one of the tables' grids along axis, as _check_grids allows them."""
    low, high = -math.inf, math.inf
    for name in names:
        span = bounds.get((name, axis))
        if span is not None:
            low, high = max(low, span[0] - 1e-9), min(high, span[1] + 1e-9)
    return low, high


@dataclass(frozen=True)
class _Aircraft:
    """What every plan of one aircraft value shares: its PDB, limits, defaults, grid spans."""

    pdb: Any
    info: Any
    defaults: Mapping[str, Any]
    limits: tuple[_Range, _Range, _Range, _Range]
    grids: tuple[tuple[str, float, float], ...] | None  # (plan field, low, high); None: no tables
    isa_span: tuple[float, float]
    #: The range of each number key but the weight (the aircraft's limits, or the plan's own).
    ranges: Mapping[str, _Range]
    #: The aircraft's default of each number key that has one, read as _number reads it (in
    #: the key's range), or _REFUSED: the same for every row of the aircraft, read once.
    default_numbers: Mapping[str, Any]


def _ranges(limits: tuple[_Range, _Range, _Range, _Range]) -> dict[str, _Range]:
    _, altitude, mach, ias = limits
    return {
        "cruise_altitude_ft": altitude, "cruise_mach": mach, "climb_ias_kt": ias,
        "descent_ias_kt": ias, "low_ias_kt": ias, "climb_mach": mach, "descent_mach": mach,
        "waypoint_spacing_nm": _SPACING, "cost_index": _COST_INDEX, "tolerance_nm": _TOLERANCE,
    }  # fmt: skip


def _default_numbers(defaults: Mapping[str, Any], ranges: Mapping[str, _Range]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, allowed in ranges.items():
        if key in _DEFAULT_KEYS and defaults.get(key) is not None:
            try:
                out[key] = _number(defaults[key], allowed)
            except _RefusedError:
                out[key] = _REFUSED
    return out


class RowPlans:
    """The plans of a chunk's CSV rows, what they share (template, aircraft) worked out once."""

    def __init__(self, template: Template, source: str, load_pdb: Callable[[str], Any]) -> None:
        self.template, self.source, self.load_pdb = template, source, load_pdb
        self._kept: dict[tuple[str, ...], tuple[tuple[str, Any], ...]] = {}
        self._aircraft: dict[str, _Aircraft | None] = {}
        self._places: dict[str, Place | None] = {}
        # results of the full checks of a template value, by its key (the template is fixed)
        self._template: dict[str, Any] = {}
        self._weather: dict[tuple[Any, ...], Any] = {}
        self._template_paths = {key: self._paths_of(key, v) for key, v in template.values.items()}
        # the numbers of the cells read so far, by their text (a chunk's altitudes, Mach numbers
        # and spacings come again and again): at most _NUMBERS_KEPT
        self._numbers: dict[str, float] = {}

    @staticmethod
    def _paths_of(key: str, value: Any) -> tuple[str, ...]:
        out: list[str] = []
        _paths(key, value, out)
        return tuple(out)

    def plan(self, row: RouteRow, name: str) -> tuple[FlightPlan, Any] | None:
        """(plan, PDB) of a CSV row as plan_from_mapping gives them, or None: take that path."""
        given = row.given
        m: dict[str, Any] = dict(self._kept_items(given))
        paths: list[str] = []
        for key, text in given.items():
            if key in NUMBER_KEYS:
                value: Any = self._numbers.get(text)
                if value is None:
                    value = decimal(text)
                    if value is None:
                        return None
                    if len(self._numbers) < _NUMBERS_KEPT:
                        self._numbers[text] = value
            elif key == "via":
                value = text.replace(";", " ").split()
                paths.extend(f"via[{i}]" for i in range(len(value)))
            else:
                value = text
            if key in CSV_ONLY:
                key, part = CSV_ONLY[key]
                value = {part: value}
                paths.append(f"{key}.{part}")
            m[key] = value
        m.setdefault("name", name)
        m = _without_template_fuel_keys(m, given, self.template)
        reserves = m.get("reserves")
        if reserves is not None and reserves is not self.template.values.get("reserves"):
            paths.extend(self._paths_of("reserves", reserves))  # the template's, less a key
        try:
            return self._plan(m, row.line, paths)
        except (_RefusedError, FlightPlanError):  # FlightPlanError: from the full check of a part
            return None

    def _kept_items(self, given: Mapping[str, Any]) -> tuple[tuple[str, Any], ...]:
        keys = tuple(given)
        kept = self._kept.get(keys)
        if kept is None:
            kept = tuple(template_values(self.template, given))
            self._kept[keys] = kept
        return kept

    def _plan(self, m: dict[str, Any], line: int, paths: list[str]) -> tuple[FlightPlan, Any]:
        if not _KNOWN.issuperset(m):
            raise _RefusedError
        fuel_planning = "zfw_kg" in m
        if fuel_planning and "weight_kg" in m:
            raise _RefusedError
        if not fuel_planning and any(key in m for key in FUEL_PLAN_KEYS):
            raise _RefusedError
        for key, instead in _REQUIRED:
            if key not in m and instead not in m:
                raise _RefusedError
        aircraft, name = _text(m["aircraft"]), _text(m["name"])
        ac = self._aircraft_of(aircraft)
        origin, destination = self._place(m["origin"], line), self._place(m["destination"], line)
        via: tuple[Place, ...] = ()
        if "via" in m:
            if not isinstance(m["via"], list | tuple):
                raise _RefusedError
            via = tuple(self._place(item, line) for item in m["via"])
        for a, b in itertools.pairwise((origin, *via, destination)):
            if same_place(a, b):
                raise _RefusedError

        weight, altitude = ac.limits[:2]
        ranges, default_numbers = ac.ranges, ac.default_numbers

        def value(key: str, fallback: float | None = None) -> float:
            """The plan's value, else the aircraft's default, else the fallback."""
            allowed = ranges[key]
            if key in m:
                return _number(m[key], allowed)
            default = default_numbers.get(key)
            if default is not None:
                if default is _REFUSED:
                    raise _RefusedError
                return default
            if fallback is None:
                raise _RefusedError
            return _number(fallback, allowed)

        weight_kg = _number(m["zfw_kg" if fuel_planning else "weight_kg"], weight)
        if weight_kg <= 0.0:
            raise _RefusedError
        cruise_altitude_ft = value("cruise_altitude_ft")
        cruise_mach = value("cruise_mach")
        climb_ias_kt = value("climb_ias_kt")
        descent_ias_kt = value("descent_ias_kt", climb_ias_kt)
        low_ias_kt = value("low_ias_kt", DEFAULT_LOW_IAS_KT)
        if climb_ias_kt < low_ias_kt or descent_ias_kt < low_ias_kt:
            raise _RefusedError
        steps: tuple[StepClimb, ...] = ()
        if "step_climbs" in m:
            nodes = {"step_climbs": _as_node(m["step_climbs"], line)}
            steps = _step_climbs(_Checker(self.source), nodes, cruise_altitude_ft, altitude)
        weather = None
        if "weather" in m or "departure_time" in m:
            weather = self._weather_of(m, line)
        fuel = {}
        if fuel_planning:
            nodes = {k: _as_node(m[k], line) for k in _FUEL_KEYS if k in m}
            fuel = _fuel_planning(_Checker(self.source), nodes, destination, ac.info, altitude)
        isa_dev_c, isa_profile = self._isa(m, line)
        lines = dict.fromkeys(m, line)
        if self._template_paths:
            for key in m:
                if key in self._template_paths and m[key] is self.template.values[key]:
                    lines.update(dict.fromkeys(self._template_paths[key], line))
        if paths:
            lines.update(dict.fromkeys(paths, line))
        plan = made_plan(
            name=name,
            aircraft=aircraft,
            source=self.source,
            origin=origin,
            destination=destination,
            via=via,
            weight_kg=weight_kg,
            cruise_altitude_ft=cruise_altitude_ft,
            cruise_mach=cruise_mach,
            climb_ias_kt=climb_ias_kt,
            climb_mach=value("climb_mach", cruise_mach),
            descent_mach=value("descent_mach", cruise_mach),
            descent_ias_kt=descent_ias_kt,
            low_ias_kt=low_ias_kt,
            isa_dev_c=isa_dev_c,
            isa_profile=isa_profile,
            step_climbs=steps,
            waypoint_spacing_nm=value("waypoint_spacing_nm", DEFAULT_SPACING_NM),
            cost_index_kg_h=value("cost_index", 0.0),
            tolerance_nm=value("tolerance_nm", DEFAULT_TOLERANCE_NM),
            wind=self._wind(m, line),
            weather=weather,
            **fuel,
            lines=MappingProxyType(lines),
            labels=_EMPTY,
        )
        self._check_grids(plan, ac, "isa_dev_c" in m)
        return plan, ac.pdb

    def _aircraft_of(self, aircraft: str) -> _Aircraft:
        if aircraft not in self._aircraft:
            found: _Aircraft | None = None
            with contextlib.suppress(PdbError):
                pdb = self.load_pdb(_aircraft_path(aircraft, self.source))
                info = pdb.aircraft
                bounds = _grid_bounds_of(pdb)
                grids, isa_span = None, (-math.inf, math.inf)
                if bounds is not None:
                    grids = tuple(
                        (key, *_span(bounds, names, axis)) for key, names, axis in _GRID_CHECKS
                    )
                    isa_span = _span(bounds, _ISA_TABLES, "isa_dev_c")
                defaults, limits = info.defaults or {}, _limits_of(info)
                ranges = _ranges(limits)
                found = _Aircraft(
                    pdb, info, defaults, limits, grids, isa_span, ranges,
                    _default_numbers(defaults, ranges),
                )  # fmt: skip
            self._aircraft[aircraft] = found
        found = self._aircraft[aircraft]
        if found is None:
            raise _RefusedError
        return found

    def _place(self, value: Any, line: int) -> Place:
        if not isinstance(value, str):  # a template's {lat, lon}: the full check
            return _Checker(self.source).place(_as_node(value, line), "origin")
        if value not in self._places:
            try:
                self._places[value] = find_airport(value)
            except RouteError:
                self._places[value] = None
        place = self._places[value]
        if place is None:
            raise _RefusedError
        return place

    def _isa(
        self, m: Mapping[str, Any], line: int
    ) -> tuple[float, tuple[tuple[float, float], ...]]:
        if "isa_dev_c" not in m:
            return 0.0, ()
        value = m["isa_dev_c"]
        if isinstance(value, list | tuple):
            return self._checked_template("isa_dev_c", value, line, _isa)
        return _number(value, _ISA), ()

    def _wind(self, m: Mapping[str, Any], line: int) -> Wind:
        if "wind" not in m:
            return STILL_AIR
        value = m["wind"]
        if type(value) is dict and len(value) == 1 and "component_kt" in value:
            return Wind(component_kt=_number(value["component_kt"], _ALONG))
        return self._checked_template("wind", value, line, _wind)

    def _checked_template(self, key: str, value: Any, line: int, read: Callable[..., Any]) -> Any:
        """A template value read by its full check, once (what it gives names no line)."""
        if value is not self.template.values.get(key):
            raise _RefusedError
        if key not in self._template:
            try:
                self._template[key] = read(_Checker(self.source), {key: _as_node(value, line)})
            except FlightPlanError:
                self._template[key] = _REFUSED
        if self._template[key] is _REFUSED:
            raise _RefusedError
        return self._template[key]

    def _weather_of(self, m: Mapping[str, Any], line: int) -> Any:
        """The weather source _weather reads, memoised by the values it reads."""
        memo: tuple[Any, ...] | None = tuple(
            (k, m[k] if k in ("weather", "departure_time") else None)
            for k in _WEATHER_KEYS
            if k in m
        )
        if not all(isinstance(v, str | datetime | None) for _, v in memo or ()):
            memo = None  # not a key for a dict: read it each time
        found: Any
        if memo is not None and memo in self._weather:
            found = self._weather[memo]
        else:
            nodes = {k: _as_node(m[k], line) for k in _WEATHER_KEYS if k in m}
            try:
                found = _weather(_Checker(self.source), nodes, self.source)
            except FlightPlanError:
                found = _REFUSED
            if memo is not None:
                self._weather[memo] = found
        if found is _REFUSED:
            raise _RefusedError
        return found

    @staticmethod
    def _check_grids(plan: FlightPlan, ac: _Aircraft, isa_given: bool) -> None:
        """Refuse a value outside the PDB's grids, as plan_fields._check_grids does."""
        if ac.grids is None:
            return
        for key, low, high in ac.grids:
            if not low <= getattr(plan, key) <= high:
                raise _RefusedError
        low, high = ac.isa_span
        if plan.isa_profile:
            if not all(low <= isa <= high for _, isa in plan.isa_profile):
                raise _RefusedError
        elif isa_given and not low <= plan.isa_dev_c <= high:
            raise _RefusedError
