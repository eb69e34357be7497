"""Tests of vnav_cli.plan: parsing, defaults and the FILE:LINE: KEY: validation messages."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from vnav_cli.errors import FlightPlanError, PdbError
from vnav_cli.plan import KEYS, FlightPlan, StepClimb, check_against_route, parse_plan, read_plan
from vnav_cli.route import find_airport

SOURCE = "flightplans/test.yaml"
E190_DEFAULTS = {
    "climb_ias_kt": 290.0,
    "cruise_mach": 0.78,
    "cruise_altitude_ft": 37000.0,
    "descent_mach": 0.77,
}


@dataclass(frozen=True)
class FakeAircraft:
    name: str = "E190"
    description: str = "a fake E190 for tests"
    mtow_kg: float = 51800.0
    oew_kg: float = 28000.0
    mlw_kg: float | None = None
    max_altitude_ft: float = 41000.0
    vmo_kt: float = 320.0
    mmo: float = 0.82
    defaults: dict[str, float] = field(default_factory=lambda: dict(E190_DEFAULTS))


@dataclass(frozen=True)
class FakePdb:
    aircraft: FakeAircraft


class FakeLoader:
    """Loads the fake E190 for the name 'E190' or any path; records what it was asked for."""

    def __init__(self, aircraft: FakeAircraft | None = None) -> None:
        self.pdb = FakePdb(aircraft or FakeAircraft())
        self.asked: list[str] = []

    def __call__(self, name_or_path: str) -> FakePdb:
        self.asked.append(name_or_path)
        if name_or_path != "E190" and "/" not in name_or_path:
            raise PdbError(f"unknown aircraft {name_or_path!r}; available: E190")
        return self.pdb


BASE = "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"

FULL = """\
name: CYUL-CYVR E190 flight 4
aircraft: E190
origin: yul
destination: {lat: 49.19, lon: -123.18, name: Vancouver}
weight_kg: 45000
via: [CYWG, {lat: 50.0, lon: -110.0}]
cruise_altitude_ft: 35000
cruise_mach: 0.78
climb_ias_kt: 290
climb_mach: 0.76
descent_mach: 0.79
descent_ias_kt: 280
low_ias_kt: 240
isa_dev_c: [{at_nm: 0, isa_dev_c: 5}, {at_nm: 1200, isa_dev_c: -3}]
step_climbs:
  - {at_nm: 600, altitude_ft: 39000}
  - at_nm: 1200
waypoint_spacing_nm: 10
cost_index: 30
tolerance_nm: 0.2
"""


def parse(text: str, source: str = SOURCE, loader: FakeLoader | None = None) -> FlightPlan:
    return parse_plan(text, source, loader or FakeLoader())[0]


def error_of(text: str, source: str = SOURCE, loader: FakeLoader | None = None) -> str:
    with pytest.raises(FlightPlanError) as caught:
        parse(text, source, loader)
    message = str(caught.value)
    assert "\n" not in message
    return message


# --- valid plans -----------------------------------------------------------------------------


def test_a_full_plan_parses_with_every_field() -> None:
    loader = FakeLoader()
    plan, pdb = parse_plan(FULL, SOURCE, loader)
    assert pdb is loader.pdb
    assert loader.asked == ["E190"]
    assert plan.name == "CYUL-CYVR E190 flight 4"
    assert plan.aircraft == "E190"
    assert plan.source == SOURCE
    assert plan.origin == find_airport("CYUL")
    assert (plan.destination.code, plan.destination.name) == (None, "Vancouver")
    assert (plan.destination.lat, plan.destination.lon) == (49.19, -123.18)
    assert plan.via[0] == find_airport("CYWG")
    assert (plan.via[1].lat, plan.via[1].lon, plan.via[1].name) == (50.0, -110.0, None)
    assert plan.places() == (plan.origin, *plan.via, plan.destination)
    assert plan.weight_kg == 45000.0
    assert plan.cruise_altitude_ft == 35000.0
    assert plan.cruise_mach == 0.78
    assert plan.climb_ias_kt == 290.0
    assert plan.climb_mach == 0.76
    assert plan.descent_mach == 0.79
    assert plan.descent_ias_kt == 280.0
    assert plan.low_ias_kt == 240.0
    assert plan.isa_dev_c == 5.0
    assert plan.isa_profile == ((0.0, 5.0), (1200.0, -3.0))
    assert plan.step_climbs == (
        StepClimb(at_nm=600.0, altitude_ft=39000.0, line=16),
        StepClimb(at_nm=1200.0, altitude_ft=41000.0, line=17),
    )
    assert plan.waypoint_spacing_nm == 10.0
    assert plan.cost_index_kg_h == 30.0
    assert plan.tolerance_nm == 0.2
    assert plan.lines["cruise_mach"] == 8
    assert plan.lines["step_climbs[1].at_nm"] == 17
    assert plan.lines["destination.lat"] == 4
    assert all(isinstance(getattr(plan, f), float) for f in ("weight_kg", "climb_ias_kt"))


def test_defaults_come_from_the_aircraft_then_from_vnav() -> None:
    plan = parse(BASE)
    assert plan.name == "test"
    assert plan.via == ()
    assert plan.cruise_altitude_ft == 37000.0
    assert plan.cruise_mach == 0.78
    assert plan.climb_ias_kt == 290.0
    assert plan.climb_mach == 0.78  # no aircraft default: the cruise Mach
    assert plan.descent_mach == 0.77
    assert plan.descent_ias_kt == 290.0  # no aircraft default: the climb IAS
    assert plan.low_ias_kt == 250.0
    assert plan.isa_dev_c == 0.0
    assert plan.isa_profile == ()
    assert plan.step_climbs == ()
    assert plan.waypoint_spacing_nm == 25.0
    assert plan.cost_index_kg_h == 0.0
    assert plan.tolerance_nm == 0.1


@pytest.mark.parametrize(
    "source", ["<stdin>", "/dev/fd/63", "/dev/stdin", "/proc/self/fd/0", "/proc/4242/fd/11"]
)
def test_a_plan_read_from_a_pipe_is_named_by_its_route(source: str) -> None:
    # /dev/fd/63 (`vnav cost <(gen)`) was named "63", standard input "stdin".
    assert parse(BASE, source=source).name == "CYUL-CYVR"
    ended = BASE.replace("destination: CYVR", "destination: {lat: 49.19, lon: -123.18}")
    assert parse(ended, source=source).name == "CYUL-49.1900,-123.1800"
    assert parse(f"name: mine\n{BASE}", source=source).name == "mine"


@pytest.mark.parametrize("source", ["flightplans/63.yaml", "/dev/shm/plans/63.yaml", "63"])
def test_a_plan_file_is_named_by_its_file_name(source: str) -> None:
    assert parse(BASE, source=source).name == "63"


def test_an_unquoted_exponent_is_a_number() -> None:
    # YAML 1.1 reads 4.5e4 as text; written unquoted it is meant as a number.
    assert parse(BASE.replace("45000", "4.5e4")).weight_kg == 45000.0


def test_a_plan_is_immutable_and_hashable() -> None:
    plan = parse(FULL)
    with pytest.raises(TypeError):
        plan.lines["name"] = 2  # type: ignore[index]
    assert hash(plan) == hash(parse(FULL))


def test_an_explicit_aircraft_path_is_relative_to_the_plan() -> None:
    loader = FakeLoader()
    parse(BASE.replace("E190", "./pdbs/E190"), loader=loader)
    parse(BASE.replace("E190", "../pdbs/E190"), source="<stdin>", loader=loader)
    parse(BASE.replace("E190", "/opt/pdbs/E190"), loader=loader)
    assert loader.asked == ["flightplans/./pdbs/E190", "../pdbs/E190", "/opt/pdbs/E190"]


def test_a_constant_isa_deviation() -> None:
    plan = parse(BASE + "isa_dev_c: -7.5\n")
    assert (plan.isa_dev_c, plan.isa_profile) == (-7.5, ())
    assert plan.isa_dev_at(0.0) == plan.isa_dev_at(1500.0) == -7.5


@pytest.mark.parametrize(
    ("distance_nm", "isa_dev_c"),
    [(-5.0, 5.0), (0.0, 5.0), (300.0, 3.0), (600.0, 1.0), (1200.0, -3.0), (1500.0, 0.0),
     (1800.0, 3.0), (5000.0, 3.0)],
)  # fmt: skip
def test_isa_profile_is_linear_between_points_and_constant_beyond(
    distance_nm: float, isa_dev_c: float
) -> None:
    plan = parse(
        BASE + "isa_dev_c: [{at_nm: 0, isa_dev_c: 5}, {at_nm: 1200, isa_dev_c: -3},"
        " {at_nm: 1800, isa_dev_c: 3}]\n"
    )
    assert plan.isa_dev_at(distance_nm) == pytest.approx(isa_dev_c)


def test_a_single_profile_point_is_constant() -> None:
    plan = parse(BASE + "isa_dev_c: [{at_nm: 100, isa_dev_c: 12}]\n")
    assert plan.isa_dev_c == 12.0
    assert plan.isa_dev_at(0.0) == plan.isa_dev_at(900.0) == 12.0


# --- errors: FILE:LINE: KEY: -----------------------------------------------------------------

ERRORS = [
    # (extra or replacement text, line, key, fragment of the message)
    ("cruise_mach: 1.3", 5, "cruise_mach", "1.3 is above the aircraft's MMO 0.82"),
    ("cruise_mach: 0.3", 5, "cruise_mach", "0.3 is below the minimum 0.4"),
    ("climb_mach: 0.9", 5, "climb_mach", "0.9 is above the aircraft's MMO 0.82"),
    ("descent_mach: 0.2", 5, "descent_mach", "is below the minimum 0.4"),
    ("climb_ias_kt: 400", 5, "climb_ias_kt", "400 is above the aircraft's VMO 320 kt"),
    ("descent_ias_kt: 100", 5, "descent_ias_kt", "100 is below the minimum 150 kt"),
    ("low_ias_kt: 140", 5, "low_ias_kt", "140 is below the minimum 150 kt"),
    ("climb_ias_kt: 240", 5, "climb_ias_kt", "240 is below low_ias_kt 250"),
    ("descent_ias_kt: 245", 5, "descent_ias_kt", "245 is below low_ias_kt 250"),
    ("cruise_altitude_ft: 45000", 5, "cruise_altitude_ft",
     "45000 is above the aircraft's maximum altitude 41000 ft"),
    ("cruise_altitude_ft: 2000", 5, "cruise_altitude_ft", "2000 is below the minimum 3000 ft"),
    ("cruise_mach: '0.78'", 5, "cruise_mach", "got text '0.78'"),
    ("cruise_mach: true", 5, "cruise_mach", "got true (a yes/no value)"),
    ("cruise_mach:", 5, "cruise_mach", "got no value (null)"),
    ("cruise_mach: [0.78]", 5, "cruise_mach", "got a list"),
    ("cruise_mach: .nan", 5, "cruise_mach", "nan is not a finite number"),
    ("cruise_mach: .inf", 5, "cruise_mach", "inf is not a finite number"),
    ("cruise_mach: 1.0e+999", 5, "cruise_mach", "inf is not a finite number"),
    ("cruise_altitude: 37000", 5, "cruise_altitude",
     "unknown key 'cruise_altitude'; did you mean 'cruise_altitude_ft'?"),
    ("zzz: 1", 5, "zzz", "unknown key 'zzz'; the keys are name, aircraft,"),
    ("isa_dev_c: 70", 5, "isa_dev_c", "70 is above the maximum 60 C"),
    ("isa_dev_c: -61", 5, "isa_dev_c", "-61 is below the minimum -60 C"),
    ("isa_dev_c: warm", 5, "isa_dev_c", "or a list of {at_nm, isa_dev_c} points, got text"),
    ("isa_dev_c: []", 5, "isa_dev_c", "empty list"),
    ("isa_dev_c: [{at_nm: 100, isa_dev_c: 5}, {at_nm: 50, isa_dev_c: 3}]", 5,
     "isa_dev_c[1].at_nm", "50 is not after the previous point's 100 nm"),
    ("isa_dev_c: [{at_nm: -1, isa_dev_c: 5}]", 5, "isa_dev_c[0].at_nm", "below the minimum 0 nm"),
    ("isa_dev_c:\n  - {at_nm: 0}", 6, "isa_dev_c[0].isa_dev_c", "missing"),
    ("isa_dev_c: [{at_nm: 0, isa_dev_c: 99}]", 5, "isa_dev_c[0].isa_dev_c", "above the maximum 60"),
    ("waypoint_spacing_nm: 0.5", 5, "waypoint_spacing_nm", "0.5 is below the minimum 1 nm"),
    ("waypoint_spacing_nm: 600", 5, "waypoint_spacing_nm", "600 is above the maximum 500 nm"),
    ("waypoint_spacing_nm: 0", 5, "waypoint_spacing_nm", "0 is below the minimum 1 nm"),
    ("tolerance_nm: 0.001", 5, "tolerance_nm", "0.001 is below the minimum 0.01 nm"),
    ("tolerance_nm: 51", 5, "tolerance_nm", "51 is above the maximum 50 nm"),
    ("cost_index: -1", 5, "cost_index", "-1 is below the minimum 0 kg/h"),
    ("step_climbs: [{at_nm: 600, altitude_ft: 37000}]", 5, "step_climbs[0].altitude_ft",
     "37000 is not above the previous cruise altitude 37000 ft"),
    ("step_climbs: [{at_nm: 600}, {at_nm: 500}]", 5, "step_climbs[1].at_nm",
     "500 is not after the previous step climb's 600 nm"),
    ("step_climbs:\n  - at_nm: 600\n    altitude_ft: 43000", 7, "step_climbs[0].altitude_ft",
     "43000 is above the aircraft's maximum altitude 41000 ft"),
    ("cruise_altitude_ft: 41000\nstep_climbs:\n  - {at_nm: 600}", 7,
     "step_climbs[0].altitude_ft",
     "43000 (the default: previous altitude 41000 + 2000) is above the aircraft's maximum"),
    ("step_climbs: [{at_nm: 0}]", 5, "step_climbs[0].at_nm", "0 is not after the origin"),
    ("step_climbs: [{altitude_ft: 39000}]", 5, "step_climbs[0].at_nm", "missing"),
    ("step_climbs: [{at_nm: 600, altitude: 39000}]", 5, "step_climbs[0].altitude",
     "did you mean 'altitude_ft'?"),
    ("step_climbs: {at_nm: 600}", 5, "step_climbs", "expected a list of"),
    ("step_climbs: [600]", 5, "step_climbs[0]", "expected a mapping {at_nm, altitude_ft}"),
    ("via: CYWG", 5, "via", "expected a list of points"),
    ("via: [CYWG, ZZZZ]", 5, "via[1]",
     "unknown airport 'ZZZZ' (not an ICAO or IATA code in airportsdata)"),
    ("via: [CYUL]", 5, "via[0]", "CYUL is the same place as origin"),
    ("via:\n  - {lat: 95, lon: 0}", 6, "via[0].lat", "95 is above the maximum 90 degrees"),
    ("via:\n  - {lat: 45}", 6, "via[0].lon", "missing"),
    ("via:\n  - {lat: 45, lon: 10, nme: x}", 6, "via[0].nme", "did you mean 'name'?"),
    ("name: 42", 5, "name", "expected text naming the flight, got the number 42"),
    ("name: ''", 5, "name", "got empty text"),
    ("origin: CYVR", 5, "origin", "duplicate key (first given at line 2)"),
]  # fmt: skip


@pytest.mark.parametrize(("extra", "line", "key", "fragment"), ERRORS)
def test_each_error_names_file_line_and_key(extra: str, line: int, key: str, fragment: str) -> None:
    message = error_of(BASE + extra + "\n")
    assert message.startswith(f"{SOURCE}:{line}: {key}: "), message
    assert fragment in message


REPLACED = [
    # (text to replace in BASE, its replacement, line, key, fragment)
    ("weight_kg: 45000", "weight_kg: 60000", 4, "weight_kg",
     "60000 is above the aircraft's MTOW 51800 kg"),
    ("weight_kg: 45000", "weight_kg: 10000", 4, "weight_kg",
     "10000 is below the aircraft's OEW 28000 kg"),
    ("weight_kg: 45000", "weight_kg: -5", 4, "weight_kg", "-5 is below the aircraft's OEW"),
    ("weight_kg: 45000", "weight_kg: '45000'", 4, "weight_kg", "got text '45000'"),
    ("weight_kg: 45000", "weight_kg: yes", 4, "weight_kg", "got true (a yes/no value)"),
    ("weight_kg: 45000", "weight_kg: " + "9" * 400, 4, "weight_kg", "is too large"),
    ("weight_kg: 45000\n", "", 1, "weight_kg", "missing; required: aircraft, origin"),
    ("origin: CYUL", "origin: XXXX", 2, "origin",
     "unknown airport 'XXXX' (not an ICAO or IATA code in airportsdata)"),
    ("origin: CYUL", "origin: 42", 2, "origin", "expected an ICAO or IATA airport code"),
    ("origin: CYUL", "origin: {lat: 45.47, lon: -200}", 2, "origin.lon",
     "-200 is below the minimum -180 degrees"),
    ("destination: CYVR", "destination: YUL", 3, "destination",
     "CYUL is the same place as origin"),
    ("aircraft: E190", "aircraft: A999", 1, "aircraft", "unknown aircraft 'A999'; available: E190"),
    ("aircraft: E190", "aircraft: 190", 1, "aircraft", "got the number 190"),
]  # fmt: skip


@pytest.mark.parametrize(("old", "new", "line", "key", "fragment"), REPLACED)
def test_each_error_in_a_required_key_names_file_line_and_key(
    old: str, new: str, line: int, key: str, fragment: str
) -> None:
    message = error_of(BASE.replace(old, new))
    assert message.startswith(f"{SOURCE}:{line}: {key}: "), message
    assert fragment in message


def test_an_aircraft_default_outside_the_limits_is_reported_at_the_aircraft_line() -> None:
    aircraft = FakeAircraft(defaults={**E190_DEFAULTS, "cruise_mach": 0.85})
    message = error_of(BASE, loader=FakeLoader(aircraft))
    assert message == (
        f"{SOURCE}:1: cruise_mach: 0.85 (the aircraft's default) is above the aircraft's MMO 0.82"
    )


def test_a_speed_below_low_ias_says_where_each_value_not_given_came_from() -> None:
    """`climb_ias_kt: 290 is below low_ias_kt 300` named a value the plan never gave without
    saying it was the aircraft's default (as the limit checks do); the descent IAS, with no
    aircraft default here, comes from the climb IAS, and the low IAS may be vnav's own."""
    message = error_of(BASE + "low_ias_kt: 300\n", loader=FakeLoader(FakeAircraft()))
    assert message == (
        f"{SOURCE}:1: climb_ias_kt: 290 (the aircraft's default) is below low_ias_kt 300; the "
        "climb accelerates to it at 10,000 ft"
    )
    message = error_of(BASE + "climb_ias_kt: 240\n", loader=FakeLoader(FakeAircraft()))
    assert message == (
        f"{SOURCE}:5: climb_ias_kt: 240 is below low_ias_kt 250 (from the default); the climb "
        "accelerates to it at 10,000 ft"
    )
    aircraft = FakeAircraft(defaults={**E190_DEFAULTS, "climb_ias_kt": 260.0})
    message = error_of(BASE + "low_ias_kt: 270\n", loader=FakeLoader(aircraft))
    assert "climb_ias_kt: 260 (the aircraft's default) is below low_ias_kt 270;" in message


def test_a_value_with_no_default_must_be_given() -> None:
    message = error_of(BASE, loader=FakeLoader(FakeAircraft(defaults={})))
    assert message.startswith(f"{SOURCE}:1: cruise_altitude_ft: not given, and aircraft E190 ")


@pytest.mark.parametrize(
    ("text", "line", "fragment"),
    [
        ("", 1, "empty flight plan"),
        ("# only a comment\n", 1, "empty flight plan"),
        ("- CYUL\n- CYVR\n", 1, "expected a mapping of keys to values"),
        ("just text\n", 1, "lines), got text 'just text'"),
        ("aircraft: E190\norigin: CYUL\n  bad: indent\n", 3, "malformed YAML"),
        ("aircraft: E190\norigin: [CYUL\n", 3, "malformed YAML"),
        ("aircraft: E190\n---\norigin: CYUL\n", 2, "malformed YAML"),
        ("aircraft: E190\nname: \x01\n", 2, "malformed YAML: character #x0001"),
        ("aircraft: E190\nname: !!python/object:os.system ls\n", 2, "unsupported YAML tag"),
        ("aircraft: E190\n[1]: x\n", 2, "a key must be a name"),
        ("[" * 5000, 1, "nested too deeply"),
        ("aircraft: &e E190\norigin: *e\n", 1, "anchors and aliases"),
    ],
)
def test_malformed_files_name_the_line(text: str, line: int, fragment: str) -> None:
    message = error_of(text)
    assert message.startswith(f"{SOURCE}:{line}: "), message
    assert fragment in message


def test_an_alias_bomb_is_refused_at_its_first_anchor() -> None:
    """Refused before any alias is expanded (how fast: benchmarks/bench_plan.py)."""
    bomb = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for level in "bcdefghi":
        previous = chr(ord(level) - 1)
        bomb.append(f"{level}: &{level} [" + ",".join([f"*{previous}"] * 9) + "]")
    message = error_of("\n".join(bomb) + "\n")
    assert message == (
        f"{SOURCE}:1: YAML anchors and aliases (&name, *name) are not allowed in a flight plan; "
        "write each value out"
    )


# --- the route -------------------------------------------------------------------------------


def test_step_climbs_and_isa_points_must_lie_on_the_route() -> None:
    plan = parse(
        BASE + "step_climbs:\n  - {at_nm: 600}\n  - {at_nm: 2500}\n"
        "isa_dev_c: [{at_nm: 0, isa_dev_c: 5}, {at_nm: 2100, isa_dev_c: 0}]\n"
    )
    with pytest.raises(FlightPlanError) as caught:
        check_against_route(plan, 1960.2)
    assert str(caught.value) == (
        f"{SOURCE}:7: step_climbs[1].at_nm: 2500 is outside the route (0..1960.2 nm)"
    )
    check_against_route(parse(BASE + "isa_dev_c: [{at_nm: 2100, isa_dev_c: 0}]\n"), 3000.0)
    with pytest.raises(FlightPlanError) as caught:
        check_against_route(plan, 2400.0)
    assert str(caught.value).startswith(f"{SOURCE}:7: step_climbs[1].at_nm: 2500 is outside")
    plan_isa = parse(BASE + "isa_dev_c: [{at_nm: 0, isa_dev_c: 5}, {at_nm: 2100, isa_dev_c: 0}]\n")
    with pytest.raises(FlightPlanError) as caught:
        check_against_route(plan_isa, 2000.0)
    assert str(caught.value) == (
        f"{SOURCE}:5: isa_dev_c[1].at_nm: 2100 is outside the route (0..2000.0 nm)"
    )
    # a point just beyond a route that rounds to it was 'outside the route (0..1994 nm)' (found
    # by a hostile-input review)
    with pytest.raises(FlightPlanError, match=r"1994 is outside the route \(0\.\.1993\.9 nm\)"):
        check_against_route(parse(BASE + "isa_dev_c: [{at_nm: 1994, isa_dev_c: 5}]\n"), 1993.96)


def test_a_plan_builds_its_own_errors_at_a_key() -> None:
    plan = parse(FULL)
    assert str(plan.error("cruise_mach", "too fast")) == f"{SOURCE}:8: cruise_mach: too fast"
    assert plan.location("step_climbs[1].altitude_ft") == f"{SOURCE}:17"
    assert parse(BASE).location("cruise_mach") == f"{SOURCE}:1"  # a default: the aircraft line


# --- files -----------------------------------------------------------------------------------


def test_read_plan_reads_a_file_and_names_the_flight_after_it(tmp_path: Path) -> None:
    path = tmp_path / "yul-yvr.yaml"
    path.write_text(BASE + "cruise_mach: 1.3\n", encoding="utf-8")
    with pytest.raises(FlightPlanError, match=rf"^{path}:5: cruise_mach: 1\.3 is above"):
        read_plan(path, FakeLoader())
    path.write_text(BASE, encoding="utf-8")
    plan, _ = read_plan(path, FakeLoader())
    assert (plan.name, plan.source) == ("yul-yvr", str(path))


def test_read_plan_refuses_a_file_over_one_mebibyte(tmp_path: Path) -> None:
    path = tmp_path / "big.yaml"
    path.write_text(BASE + "#" * (1 << 20), encoding="utf-8")
    with pytest.raises(FlightPlanError, match="larger than 1 MiB"):
        read_plan(path, FakeLoader())


def test_read_plan_reports_a_missing_file_and_bad_text(tmp_path: Path) -> None:
    # (as `vnav cost` says it: the command line reads a plan file through read_plan_text)
    with pytest.raises(FlightPlanError, match=r"missing.yaml: no such flight plan file$"):
        read_plan(tmp_path / "missing.yaml", FakeLoader())
    with pytest.raises(FlightPlanError, match=r": a folder, not a flight plan file$"):
        read_plan(tmp_path, FakeLoader())
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"aircraft: E190\nname: caf\xe9\n")
    with pytest.raises(FlightPlanError, match=rf"^{path}:2: not UTF-8 text"):
        read_plan(path, FakeLoader())


# --- properties ------------------------------------------------------------------------------

scalars = st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=8)
values = st.recursive(
    scalars,
    lambda inner: (
        st.lists(inner, max_size=3) | st.dictionaries(st.text(max_size=8), inner, max_size=3)
    ),
    max_leaves=8,
)


def mostly(strategy: st.SearchStrategy[Any]) -> st.SearchStrategy[Any]:
    """The strategy nine times in ten, any YAML value the tenth."""
    return st.integers(0, 9).flatmap(lambda i: values if i == 0 else strategy)


mach = st.floats(0.3, 0.9)
ias_kt = st.floats(140.0, 340.0)
altitude_ft = st.floats(2000.0, 45000.0)
isa_points = st.fixed_dictionaries(
    {"at_nm": st.floats(-10.0, 3000.0), "isa_dev_c": st.integers(-70, 70)}
)
steps = st.fixed_dictionaries(
    {"at_nm": st.floats(-10, 3000)}, optional={"altitude_ft": altitude_ft}
)
plausible = {
    "name": mostly(st.text(min_size=1, max_size=20)),
    "aircraft": mostly(st.sampled_from(["E190", "E190", "E190", "A999", "./pdbs/E190"])),
    "origin": mostly(st.sampled_from(["CYUL", "YYZ", "ZZZZ", "KLAX"])),
    "destination": mostly(st.sampled_from(["CYVR", "LAX", "CYUL", "KMSP"])),
    "weight_kg": mostly(st.floats(20000.0, 60000.0)),
    "via": mostly(st.lists(st.sampled_from(["CYWG", "YYC", "KORD"]), max_size=2)),
    "cruise_altitude_ft": mostly(altitude_ft),
    "cruise_mach": mostly(mach),
    "climb_mach": mostly(mach),
    "descent_mach": mostly(mach),
    "climb_ias_kt": mostly(ias_kt),
    "descent_ias_kt": mostly(ias_kt),
    "low_ias_kt": mostly(ias_kt),
    "isa_dev_c": mostly(st.floats(-70.0, 70.0) | st.lists(isa_points, max_size=3)),
    "step_climbs": mostly(st.lists(steps, max_size=3)),
    "waypoint_spacing_nm": mostly(st.floats(0.0, 600.0)),
    "cost_index": mostly(st.floats(-10.0, 100.0)),
    "tolerance_nm": mostly(st.floats(0.0, 60.0)),
}


@st.composite
def plans(draw: st.DrawFn) -> dict[str, Any]:
    """Mostly plausible plans with now and then a wrong key, a wrong value or a missing key."""
    keys = draw(st.lists(st.sampled_from(KEYS), max_size=12, unique=True))
    if draw(st.integers(0, 9)) == 0:
        keys.append(draw(st.text(max_size=10)))
    plan: dict[str, Any] = {}
    for key in ["aircraft", "origin", "destination", "weight_kg", *keys]:
        if draw(st.integers(0, 19)) > 0:
            plan[key] = draw(plausible.get(key, values))
    return plan


@settings(max_examples=300, deadline=None)
@given(plans())
def test_a_random_mapping_parses_or_is_a_flight_plan_error(mapping: dict[str, Any]) -> None:
    text = yaml.safe_dump(mapping, allow_unicode=True)
    try:
        plan = parse(text)
    except FlightPlanError as exc:
        assert str(exc).startswith(f"{SOURCE}:")
        assert "\n" not in str(exc)
    else:
        assert plan.weight_kg == mapping["weight_kg"]


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=60))
def test_random_text_parses_or_is_a_flight_plan_error(text: str) -> None:
    try:
        parse(text)
    except FlightPlanError as exc:
        assert "\n" not in str(exc)


def test_unprintable_text_is_escaped_so_that_the_message_stays_one_line() -> None:
    message = error_of(BASE + '"bad\\nkey": 1\n')
    assert message.startswith(f"{SOURCE}:5: bad\\nkey: unknown key 'bad\\nkey'; ")
    message = error_of(BASE.replace("origin: CYUL", 'origin: "CY\\nUL"'))
    assert message.startswith(f"{SOURCE}:2: origin: unknown airport 'CY\\nUL' (not an ICAO")


def test_speeds_and_isa_outside_the_pdb_grids_name_the_line() -> None:
    """The real E190 PDB: limits allow ISA +-60 C and IAS up to VMO, its tables less."""
    from vnav_cli.errors import FlightPlanError as Error

    base = "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"
    cases = {
        "isa_dev_c: 45\n": "plan.yaml:5: isa_dev_c: 45 is outside the PDB's climb_ias grid",
        "low_ias_kt: 210\nclimb_ias_kt: 290\n": "plan.yaml:5: low_ias_kt: 210 is outside",
        "isa_dev_c:\n  - {at_nm: 0, isa_dev_c: 5}\n  - {at_nm: 100, isa_dev_c: -35}\n": (
            "plan.yaml:7: isa_dev_c[1].isa_dev_c: -35 is outside the PDB's climb_ias grid"
        ),
    }
    for extra, message in cases.items():
        with pytest.raises(Error) as info:
            parse_plan(base + extra, "plan.yaml")
        assert str(info.value).startswith(message), str(info.value)


def test_made_plan_is_the_plan_flightplan_makes() -> None:
    """made_plan (the batch's quick constructor) gives the same plan as FlightPlan(...): equal,
    the same fields in the same order, defaults where not given; a missing or unknown field is
    the same TypeError."""
    import dataclasses

    from vnav_cli.plan import made_plan

    plan, _ = read_plan(Path(__file__).parents[2] / "flightplans" / "a320-lfpg-lemd-fuel-plan.yaml")
    given = {f.name: getattr(plan, f.name) for f in dataclasses.fields(FlightPlan)}
    for drop in ((), ("lines", "labels", "wind", "reserves", "taxi_kg")):
        values = {k: v for k, v in given.items() if k not in drop}
        made, expected = made_plan(**values), FlightPlan(**values)
        assert made == expected and repr(made) == repr(expected)
        assert list(vars(made)) == list(vars(expected)) == list(given)
        assert dict(made.lines) == dict(expected.lines)
    with pytest.raises(TypeError, match="missing"):
        made_plan(**{k: v for k, v in given.items() if k != "cruise_mach"})
    with pytest.raises(TypeError, match="unexpected keyword argument 'mach'"):
        made_plan(**given, mach=0.78)


def test_replaced_plan_is_the_plan_dataclasses_replace_makes() -> None:
    """replaced_plan (the optimizer's quick replace) gives what dataclasses.replace gives: equal,
    the same fields in the same order, the plan it was made from unchanged; an unknown field is
    replace's TypeError."""
    import dataclasses

    from vnav_cli.plan import StepClimb, replaced_plan

    plan, _ = read_plan(Path(__file__).parents[2] / "flightplans" / "a320-lfpg-lemd-fuel-plan.yaml")
    before = dict(vars(plan))
    changes = {
        "cruise_altitude_ft": 37000.0,
        "cruise_mach": 0.8,
        "step_climbs": (StepClimb(300.0, 39000.0, 0),),
        "cost_index_kg_h": 600.0,
    }
    made, expected = replaced_plan(plan, **changes), dataclasses.replace(plan, **changes)
    assert made == expected and repr(made) == repr(expected)
    assert list(vars(made)) == list(vars(expected))
    assert vars(plan) == before and made is not plan
    with pytest.raises(TypeError, match="mach"):
        replaced_plan(plan, mach=0.78)
