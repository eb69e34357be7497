"""The JSON Schema (draft 2020-12) of a flight plan, made from the table of keys the plan
checker uses (vnav_cli/plan_keys.py), so that an editor completes and checks the same keys.

The schema checks what can be checked without the aircraft: keys, types, forms and the fixed
ranges. The aircraft's limits (MTOW, MMO, VMO, maximum altitude) and the route's length are
checked by vnav itself (`vnav cost`), with the line of the value.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any

from vnav_cli.plan_keys import FIELDS, PLAN_KEYS, Key

SCHEMA_ID = "urn:vnav-cli:flight-plan"
_LIMITS = {
    "weight": "the aircraft's OEW to MTOW",
    "altitude": "up to the aircraft's maximum altitude",
    "mach": "up to the aircraft's MMO",
    "ias": "up to the aircraft's VMO",
}
#: An airport code as a plan gives it (ICAO, 4 characters, or IATA, 3; any case).
AIRPORT_CODE = r"^\s*[A-Za-z0-9]{3,4}\s*$"


def _describe(spec: Key) -> str:
    text = spec.doc
    if spec.unit:
        text += f" ({spec.unit})"
    if spec.limit:
        text += f" Allowed: {_LIMITS[spec.limit]}."
    return text


def _number(spec: Key) -> dict[str, Any]:
    out: dict[str, Any] = {"type": "number"}
    if spec.low is not None:
        # a weight is above 0 (the checker says so before the aircraft's OEW), as a step
        # climb's at_nm is (the checker refuses 0: "not after the origin")
        above = spec.limit == "weight" or spec.above
        out["exclusiveMinimum" if above else "minimum"] = spec.low
    if spec.high is not None:
        out["maximum"] = spec.high
    return out


def _mapping(fields: Mapping[str, Key]) -> dict[str, Any]:
    out: dict[str, Any] = {
        "type": "object",
        "properties": {key: _value(spec) for key, spec in fields.items()},
        "additionalProperties": False,
    }
    needed = [key for key, spec in fields.items() if spec.required and not spec.instead]
    if needed:
        out["required"] = needed
    either = [(key, spec.instead) for key, spec in fields.items() if spec.required and spec.instead]
    if either:  # exactly one of a required key and the key that may replace it
        out["allOf"] = [{"oneOf": [{"required": [a]}, {"required": [b]}]} for a, b in either]
    pairs = {key: [spec.together] for key, spec in fields.items() if spec.together}
    if pairs:
        out["dependentRequired"] = pairs
    return out


def _place() -> dict[str, Any]:
    return {"oneOf": [{"type": "string", "pattern": AIRPORT_CODE}, _mapping(FIELDS["place"])]}


def _shape(spec: Key) -> dict[str, Any]:
    """The schema of a value of each kind of key (its description apart)."""
    if spec.kind == "text":
        return {"type": "string", "minLength": 1, "pattern": r"\S"}
    if spec.kind == "number":
        return _number(spec)
    if spec.kind == "place":
        return _place()
    if spec.kind == "places":
        return {"type": "array", "items": _place()}
    if spec.kind == "isa":
        profile = {"type": "array", "minItems": 1, "items": _mapping(FIELDS["isa_point"])}
        return {"oneOf": [_number(spec), profile]}
    if spec.kind == "steps":
        return {"type": "array", "items": _mapping(FIELDS["step"])}
    if spec.kind == "wind":
        levels = {"type": "array", "minItems": 2, "items": _mapping(FIELDS["wind_level"])}
        forms = [_mapping(FIELDS["wind_component"]), _mapping(FIELDS["wind_vector"]), levels]
        return {"oneOf": forms}
    if spec.kind == "reserves":
        return _mapping(FIELDS["reserves"])
    raise ValueError(f"no schema for a key of kind {spec.kind!r}")  # a new kind in plan_keys


def _value(spec: Key) -> dict[str, Any]:
    return {"description": _describe(spec), **_shape(spec)}


def plan_schema() -> dict[str, Any]:
    """The JSON Schema of a flight plan file."""
    out = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": "vnav flight plan",
        "description": "A vnav flight plan (docs/flight-plan.md); vnav checks the aircraft's "
        "limits on top of this schema.",
    }
    out.update(_mapping(PLAN_KEYS))
    return out


def plan_schema_text() -> str:
    """The schema as `vnav schema plan` prints it: indented JSON, keys in table order."""
    return json.dumps(plan_schema(), indent=2, ensure_ascii=False) + "\n"
