"""The keys of a flight plan: one table that the plan checker (vnav_cli/plan.py) reads its keys,
required keys and fixed ranges from, and that `vnav schema plan` turns into a JSON Schema.

Adding a key to plans is one entry here (and its reading in plan.py); docs/flight-plan.md
describes each key to users.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal

#: A cost index of 999 kg/min, the most an FMS takes: far above, cost would overflow to inf.
MAX_COST_INDEX_KG_H = 60_000.0
ISA_LIMIT_C = 60.0
#: The strongest wind a plan may give (kt): the strongest jet streams measured are near 250 kt.
WIND_LIMIT_KT = 300.0
#: The smallest values the aircraft-bounded keys take (their upper bounds are the aircraft's).
MIN_ALTITUDE_FT = 3000.0
MIN_MACH = 0.4
MIN_IAS_KT = 150.0

Kind = Literal["text", "number", "place", "places", "isa", "steps", "wind", "reserves"]
#: The aircraft limit that bounds a number (its PDB's aircraft.yaml): weight OEW..MTOW,
#: altitude to the maximum altitude, Mach to MMO, IAS to VMO.
Limit = Literal["", "weight", "altitude", "mach", "ias"]


@dataclass(frozen=True)
class Key:
    """One key: what kind of value it holds, what it means, and its bounds: fixed (low, high;
    None: open) or, with `limit`, those of the aircraft."""

    kind: Kind
    doc: str
    required: bool = False
    unit: str = ""
    low: float | None = None
    high: float | None = None
    limit: Limit = ""
    together: str = ""  # a key that must be given with this one
    above: bool = False  # low itself is not allowed (a step climb's at_nm is above 0)
    instead: str = ""  # a required key that this other key may replace (weight_kg, zfw_kg)


def _limited(doc: str, limit: Limit, unit: str, low: float) -> Key:
    return Key("number", doc, unit=unit, low=low, limit=limit)


PLAN_KEYS = MappingProxyType(
    {
        "name": Key("text", "Text naming the flight; default: the file name."),
        "aircraft": Key(
            "text", "A PDB name (vnav pdb list) such as E190, or a path to a PDB folder.", True
        ),
        "origin": Key("place", "An ICAO or IATA airport code, or {lat, lon}.", True),
        "destination": Key("place", "An ICAO or IATA airport code, or {lat, lon}.", True),
        "weight_kg": Key(
            "number", "Gross weight at 2,000 ft, from the aircraft's OEW to its MTOW; or "
            "zfw_kg instead, for a fuel plan.", True, "kg", 0.0, limit="weight",
            instead="zfw_kg",
        ),
        "via": Key("places", "Points flown through in order: airport codes or {lat, lon}."),
        "cruise_altitude_ft": _limited(
            "Initial cruise pressure altitude; default: the aircraft's.", "altitude", "ft",
            MIN_ALTITUDE_FT,
        ),
        "cruise_mach": _limited("Cruise Mach; default: the aircraft's.", "mach", "", MIN_MACH),
        "climb_ias_kt": _limited(
            "Climb IAS above 10,000 ft; default: the aircraft's.", "ias", "kt", MIN_IAS_KT
        ),
        "climb_mach": _limited(
            "Climb Mach; default: the aircraft's, else cruise_mach.", "mach", "", MIN_MACH
        ),
        "descent_mach": _limited(
            "Descent Mach; default: the aircraft's, else cruise_mach.", "mach", "", MIN_MACH
        ),
        "descent_ias_kt": _limited(
            "Descent IAS above 10,000 ft; default: the aircraft's, else climb_ias_kt.",
            "ias",
            "kt",
            MIN_IAS_KT,
        ),
        "low_ias_kt": _limited("IAS below 10,000 ft; default: 250.", "ias", "kt", MIN_IAS_KT),
        "isa_dev_c": Key(
            "isa", "ISA deviation: one value, or a profile of {at_nm, isa_dev_c} points.",
            unit="C", low=-ISA_LIMIT_C, high=ISA_LIMIT_C,
        ),
        "step_climbs": Key("steps", "Step climbs: {at_nm, altitude_ft (default: +2,000 ft)}."),
        "waypoint_spacing_nm": Key(
            "number", "Cruise waypoint spacing; default: 25.", unit="nm", low=1.0, high=500.0
        ),
        "cost_index": Key(
            "number", "Cost index (kg/h): cost = fuel + CI x time; default: 0.", unit="kg/h",
            low=0.0, high=MAX_COST_INDEX_KG_H,
        ),
        "tolerance_nm": Key(
            "number", "How close the descent must end to the destination; default: 0.1.",
            unit="nm", low=0.01, high=50.0,
        ),
        "wind": Key(
            "wind", "{component_kt} along the track, {speed_kt, from_deg}, or a list of "
            "{altitude_ft, speed_kt, from_deg}.",
        ),
        "weather": Key(
            "text", "A weather field, ERA5 NetCDF or GFS GRIB2, relative to the plan's folder; "
            "its winds and temperatures instead of wind and isa_dev_c.", together="departure_time",
        ),
        "departure_time": Key(
            "text", "When the flight leaves 2,000 ft, ISO 8601 with its time zone, e.g. "
            "2026-12-15T10:00:00Z.", together="weather",
        ),
        "zfw_kg": Key(
            "number", "Zero-fuel weight, instead of weight_kg: a fuel plan finds the fuel and "
            "the take-off weight.", unit="kg", low=0.0, limit="weight",
        ),
        "alternate": Key(
            "place", "The destination alternate of a fuel plan (zfw_kg).", together="zfw_kg"
        ),
        "reserves": Key(
            "reserves", "A fuel plan's reserves; defaults: ICAO Annex 6 and EASA (5 % "
            "contingency, at least 5 min, 30 min final reserve).", together="zfw_kg",
        ),
        "taxi_kg": Key(
            "number", "Taxi fuel of a fuel plan; default: the aircraft's.", unit="kg", low=0.0,
            high=10_000.0, together="zfw_kg",
        ),
    }
)  # fmt: skip

#: The fields of the mappings inside a plan, by what holds them.
FIELDS = MappingProxyType(
    {
        "place": {
            "lat": Key("number", "Latitude.", True, "degrees", -90.0, 90.0),
            "lon": Key("number", "Longitude.", True, "degrees", -180.0, 180.0),
            "name": Key("text", "Text naming the point."),
        },
        "isa_point": {
            "at_nm": Key("number", "Distance from the origin.", True, "nm", 0.0),
            "isa_dev_c": Key("number", "ISA deviation.", True, "C", -ISA_LIMIT_C, ISA_LIMIT_C),
        },
        "step": {
            "at_nm": Key(
                "number", "Distance from the origin (above 0).", True, "nm", 0.0, above=True
            ),
            "altitude_ft": _limited(
                "New cruise altitude; default: the previous + 2,000 ft.", "altitude", "ft",
                MIN_ALTITUDE_FT,
            ),
        },
        "reserves": {
            "contingency_pct": Key("number", "Contingency, a share of trip fuel.", unit="%",
                                   low=0.0, high=100.0),
            "contingency_min_minutes": Key("number", "Least contingency, at holding fuel flow.",
                                           unit="min", low=0.0, high=120.0),
            "final_reserve_minutes": Key("number", "Final reserve, holding.", unit="min",
                                         low=0.0, high=240.0),
            "alternate_cruise_altitude_ft": _limited(
                "Cruise altitude to the alternate.", "altitude", "ft", MIN_ALTITUDE_FT
            ),
            "extra_kg": Key("number", "Extra fuel.", unit="kg", low=0.0),
        },
        "wind_component": {
            "component_kt": Key(
                "number", "Along the track, + a tailwind.", True, "kt", -WIND_LIMIT_KT,
                WIND_LIMIT_KT,
            ),
        },
        "wind_vector": {
            "speed_kt": Key("number", "Wind speed.", True, "kt", 0.0, WIND_LIMIT_KT),
            "from_deg": Key("number", "Direction it blows from.", True, "degrees", 0.0, 360.0),
        },
        "wind_level": {
            "altitude_ft": Key("number", "Pressure altitude.", True, "ft", 0.0, 60000.0),
            "speed_kt": Key("number", "Wind speed.", True, "kt", 0.0, WIND_LIMIT_KT),
            "from_deg": Key("number", "Direction it blows from.", True, "degrees", 0.0, 360.0),
        },
    }
)  # fmt: skip

KEYS = tuple(PLAN_KEYS)
REQUIRED_KEYS = tuple(key for key, spec in PLAN_KEYS.items() if spec.required)


def field_names(table: str) -> tuple[str, ...]:
    """The keys of a FIELDS table, in order."""
    return tuple(FIELDS[table])


def required_fields(table: str) -> tuple[str, ...]:
    """The required keys of a FIELDS table, in order."""
    return tuple(key for key, spec in FIELDS[table].items() if spec.required)
