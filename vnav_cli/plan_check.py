"""Values of a flight plan read at their lines: a number in its range, a text, a list, a
mapping of known keys, a place; each failure is `FILE:LINE: KEY: what is wrong`, naming what is
allowed. plan.py reads a plan through them, and batch/row_plan.py a route file's row; the
aircraft's limits (OEW..MTOW, MMO, VMO, its ceiling) are ranges of them too.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, NoReturn

from vnav_cli.errors import FlightPlanError, RouteError
from vnav_cli.errors import one_line as _one_line
from vnav_cli.plan_keys import (
    FIELDS,
    MIN_ALTITUDE_FT,
    MIN_IAS_KT,
    MIN_MACH,
    PLAN_KEYS,
    Key,
    field_names,
    required_fields,
)
from vnav_cli.route import Place, find_airport
from vnav_cli.safe_yaml import Node as _Node

_MIN_ALTITUDE_FT, _MIN_MACH, _MIN_IAS_KT = MIN_ALTITUDE_FT, MIN_MACH, MIN_IAS_KT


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
        self,
        node: _Node,
        path: str,
        known: tuple[str, ...],
        required: tuple[str, ...],
        required_shown: str = "",
    ) -> None:
        """Refuse an unknown key (naming the closest known one) and a missing required one
        (listing them all: `required_shown`, else the keys)."""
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
                listed = required_shown or ", ".join(required)
                self.fail(node.line, f"{path}{key}", f"missing; required: {listed}")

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
