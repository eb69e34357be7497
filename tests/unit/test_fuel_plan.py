"""Fuel planning (issue 13): the take-off weight, the reserves, the limits, the PDB figures."""

from __future__ import annotations

import csv
import io
import json
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli
from vnav_cli.co2 import CO2_KG_PER_FUEL_KG
from vnav_cli.costing import cost_plan_text
from vnav_cli.errors import FlightPlanError, PdbError, VnavError
from vnav_cli.fuel_plan import alternate_plan
from vnav_cli.pdb import read_pdb
from vnav_cli.pdb.search import load_pdb

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "flightplans" / "a320-lfpg-lemd-fuel-plan.yaml"


def plan_text(**keys: object) -> str:
    """A fuel-planning plan: A320 Paris - Madrid, alternate Barcelona, with `keys` over it."""
    base: dict[str, object] = {
        "aircraft": "A320",
        "origin": "LFPG",
        "destination": "LEMD",
        "alternate": "LEBL",
        "zfw_kg": 60000,
        "cruise_altitude_ft": 36000,
    }
    base.update(keys)
    return "\n".join(f"{k}: {json.dumps(v)}" for k, v in base.items() if v is not None) + "\n"


def fuel_plan(**keys: object):  # type: ignore[no-untyped-def]
    result = cost_plan_text(plan_text(**keys), "plan.yaml")
    assert result.fuel_plan is not None
    return result


def run(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, list(args))
    return result.exit_code, result.stdout, result.stderr


def test_fuel_on_board_at_the_destination_is_the_reserves_to_1_kg() -> None:
    for keys in ({}, {"reserves": {"extra_kg": 800}}, {"alternate": None, "zfw_kg": 52000}):
        fp = fuel_plan(**keys).fuel_plan
        assert abs(fp.fuel_on_board_at_destination_kg - fp.reserves_kg) < 1.0
        assert abs(fp.tow_kg - fp.trip_kg - fp.lw_kg) < 1e-6
        assert abs(fp.block_kg - (fp.tow_kg - fp.zfw_kg + fp.taxi_kg)) < 1.0
        assert 2 <= fp.iterations <= 8


def test_block_fuel_grows_with_payload_and_with_distance() -> None:
    blocks = [fuel_plan(zfw_kg=z).fuel_plan.block_kg for z in (50000, 54000, 58000, 62000)]
    assert blocks == sorted(blocks) and blocks[0] < blocks[-1] - 200
    far = [fuel_plan(destination=d, alternate=None).fuel_plan for d in ("LFML", "LEMD", "LPPT")]
    assert [f.block_kg for f in far] == sorted(f.block_kg for f in far)
    assert far[0].trip_kg < far[1].trip_kg < far[2].trip_kg


def test_a_5_percent_contingency_is_5_percent_of_trip() -> None:
    fp = fuel_plan().fuel_plan
    assert fp.contingency_kg == pytest.approx(0.05 * fp.trip_kg, abs=1e-6)
    ten = fuel_plan(reserves={"contingency_pct": 10}).fuel_plan
    assert ten.contingency_kg == pytest.approx(0.10 * ten.trip_kg, abs=1e-6)


def test_the_contingency_minimum_is_holding_at_the_destination() -> None:
    fp = fuel_plan(reserves={"contingency_pct": 0, "contingency_min_minutes": 5}).fuel_plan
    pdb = load_pdb("A320")
    flow = pdb.holding.lookup("fuel_flow_kg_h", fp.lw_kg, 1500.0 + 1998.0)  # LEMD 1,998 ft
    assert fp.contingency_kg == pytest.approx(flow * 5 / 60, rel=0.01)
    assert fp.contingency_min == pytest.approx(5.0, rel=0.01)


@pytest.mark.parametrize("minimum", [5.0, 120.0])
def test_the_contingency_minimum_shows_its_own_minutes(minimum: float) -> None:
    """When the minimum decides the contingency, its minutes are the minimum (they were its
    fuel over the flow at the landing weight: 4.99 min for 5, 115.5 for 120, as the weight
    falls while it holds; found by a hostile-input review)."""
    fp = fuel_plan(
        zfw_kg=50000, reserves={"contingency_pct": 0, "contingency_min_minutes": minimum}
    ).fuel_plan
    assert fp.contingency_min == minimum


def test_a_percentage_contingency_and_the_extra_fuel_show_the_minutes_they_hold_for() -> None:
    """Their minutes are those of holding at the destination from the landing weight, the
    weight falling as it burns, as the minimum's fuel is found: the fuel of that many minutes
    is their fuel again."""
    from vnav_cli.fuel_plan import _hold_kg

    fp = fuel_plan(reserves={"contingency_pct": 10, "extra_kg": 900}).fuel_plan
    pdb = load_pdb("A320")
    at_ft = 1500.0 + 1998.0  # LEMD 1,998 ft
    assert fp.contingency_kg == pytest.approx(0.10 * fp.trip_kg, abs=1e-6)
    for kg, minutes in ((fp.contingency_kg, fp.contingency_min), (900.0, fp.extra_min)):
        assert _hold_kg(pdb, minutes, at_ft, fp.lw_kg, False) == pytest.approx(kg, rel=1e-9)
        flow = pdb.holding.lookup("fuel_flow_kg_h", fp.lw_kg, at_ft)
        assert minutes > kg / flow * 60.0  # (the flow falls with the weight: more minutes)


@pytest.mark.parametrize(
    "reserves", [{"final_reserve_minutes": 0}, {"final_reserve_minutes": 0, "contingency_pct": 20}]
)
def test_a_zfw_at_the_oew_still_has_its_fuel_plan(reserves: dict[str, float]) -> None:
    """The solve tries landing weights just below the holding table's lowest weight (the
    OEW): the minutes shown for those trials raised a PdbRangeError where the plan costed
    before (found by a review of 82891cc)."""
    fp = fuel_plan(alternate=None, zfw_kg=42600, reserves=reserves).fuel_plan
    assert fp.contingency_min > 0.0 and fp.block_kg > fp.trip_kg


def test_an_alternate_beyond_the_aircrafts_reach_says_so_and_what_to_change() -> None:
    """Sydney as the alternate of Paris - Madrid: the diversion runs out of fuel. Its message
    named 'weight_kg 72938.2', which the plan does not give, and said nothing of what to do
    (found by a hostile-input review): it now says which flight, from what weight, and to
    choose a nearer alternate."""
    with pytest.raises(FlightPlanError) as info:
        cost_plan_text(plan_text(alternate="YSSY", zfw_kg=43000), "plan.yaml")
    message = str(info.value)
    assert message.startswith(
        "plan.yaml:4: alternate: the flight to the alternate, 9544.2 nm from the destination, "
        "cannot be flown: the weight falls to "
    ), message
    assert "below the aircraft's OEW" in message and "plan.yaml: the weight" not in message
    assert "weight_kg" not in message and ", cannot carry the fuel this route burns" in message
    assert message.endswith("; choose another alternate"), message
    # an alternate too near: the same advice holds (a review found 'choose a nearer' there)
    with pytest.raises(FlightPlanError) as info:
        cost_plan_text(plan_text(alternate="LETO"), "plan.yaml")
    # (the same distance twice, to a tenth: it said 6 nm, then a route of 5.5 nm)
    assert "5.5 nm from the destination, cannot be flown: the route of 5.5 nm " in str(info.value)
    assert str(info.value).endswith("; choose another alternate")


def test_the_final_reserve_is_30_minutes_holding_ending_at_zfw_plus_extra() -> None:
    fp = fuel_plan(reserves={"extra_kg": 0}).fuel_plan
    pdb = load_pdb("A320")
    flow = pdb.holding.lookup("fuel_flow_kg_h", 60000.0 + fp.final_reserve_kg / 2, 1500.0 + 12.0)
    assert fp.final_reserve_kg == pytest.approx(flow * 0.5, rel=0.002)  # LEBL: 12 ft


def test_an_mtow_limited_plan_fails_with_the_payload_to_cut() -> None:
    with pytest.raises(FlightPlanError) as info:
        cost_plan_text(plan_text(destination="OJAI", alternate=None, zfw_kg=64000), "plan.yaml")
    message = str(info.value)
    assert message.startswith("plan.yaml:4: zfw_kg: the take-off weight would be ")
    assert "above the aircraft's MTOW 78000 kg" in message
    cut = float(message.split("cut the payload by ")[1].split(" kg")[0])
    assert cut > 0
    # Cut as told, the plan fits: its take-off weight is MTOW, to within a few tens of kg (the
    # final reserve, held at ZFW + extra, shrinks a little with the payload).
    fits = fuel_plan(destination="OJAI", alternate=None, zfw_kg=64000 - cut).fuel_plan
    assert 78000 - 60 < fits.tow_kg <= 78000


def test_an_mtow_limited_plan_whose_fuel_at_the_mtows_zfw_is_above_the_tanks_says_so() -> None:
    """A320 KJFK-KLAX, alternate KSFO, at a ZFW of 60,000 kg: above the MTOW, and the ZFW that
    meets the MTOW (58,936 kg) still needs more fuel than the tanks hold. The message once told
    the user to cut the payload to that ZFW, which was then refused for the tank capacity."""
    text = plan_text(origin="KJFK", destination="KLAX", alternate="KSFO", zfw_kg=60000)
    with pytest.raises(FlightPlanError) as info:
        cost_plan_text(text, "plan.yaml")
    message = str(info.value)
    assert "above the aircraft's MTOW 78000 kg" in message
    assert "and the fuel it needs is above the tank capacity 19005 kg" in message
    assert "cut the payload by" not in message and "cut the fuel needed (" in message
    assert message.endswith("or the payload further")
    zfw = float(message.split("at a ZFW of ")[1].split(" kg")[0])
    block = float(message.split("the block fuel would still be about ")[1].split(" kg")[0])
    with pytest.raises(FlightPlanError) as info:  # as the message says: that ZFW fails too
        cost_plan_text(plan_text(origin="KJFK", destination="KLAX", alternate="KSFO",
                                 zfw_kg=zfw), "plan.yaml")  # fmt: skip
    said = str(info.value)
    assert "above the aircraft's tank capacity 19005 kg" in said
    got = float(said.split("the block fuel ")[1].split(" kg")[0])
    assert abs(got - block) < 50.0


def test_the_alternate_fuel_is_vnav_cost_of_that_leg_at_that_weight(tmp_path: Path) -> None:
    result = fuel_plan()
    fp = result.fuel_plan
    pdb = load_pdb("A320")
    from vnav_cli.plan import parse_plan

    plan, _ = parse_plan(plan_text(), "plan.yaml")
    derived = alternate_plan(pdb, plan, fp.lw_kg)
    leg = tmp_path / "leg.yaml"
    leg.write_text(
        f"aircraft: A320\norigin: LEMD\ndestination: LEBL\nweight_kg: {derived.weight_kg!r}\n"
        f"cruise_altitude_ft: {derived.cruise_altitude_ft:g}\n",
        encoding="utf-8",
    )
    code, out, err = run("cost", str(leg), "--format", "json")
    assert code == 0, err
    totals = json.loads(out)[0]["totals"]
    lto = pdb.aircraft.lto
    go_around = float(
        __import__("numpy").interp(fp.lw_kg, lto["weight_kg"], lto["takeoff_fuel_kg"])
    )
    landing = float(
        __import__("numpy").interp(
            totals["landing_weight_kg"], lto["weight_kg"], lto["approach_fuel_kg"]
        )
    )
    assert go_around + totals["fuel_kg"] + landing == pytest.approx(fp.alternate_kg, abs=0.02)
    assert fp.lw_kg - go_around == pytest.approx(derived.weight_kg)


def test_mlw_and_tank_capacity_are_checked(tmp_path: Path) -> None:
    with pytest.raises(FlightPlanError, match=r"landing weight \d+ kg is above the aircraft's MLW"):
        cost_plan_text(plan_text(zfw_kg=64000, reserves={"extra_kg": 3000}), "plan.yaml")
    pdb_dir = tmp_path / "A320"
    shutil.copytree(ROOT / "pdb" / "A320", pdb_dir)
    yaml = pdb_dir / "aircraft.yaml"
    yaml.write_text(
        yaml.read_text().replace("fuel_capacity_kg: 19005.0", "fuel_capacity_kg: 7000.0")
    )
    text = plan_text(aircraft=str(pdb_dir), zfw_kg=55000)
    with pytest.raises(FlightPlanError, match=r"above the aircraft's tank capacity 7000 kg by"):
        cost_plan_text(text, "plan.yaml")


def test_co2_is_3_16_times_fuel_in_every_output() -> None:
    code, out, _ = run("cost", str(SAMPLE), "--format", "json")
    flight = json.loads(out)[0]
    assert flight["totals"]["co2_kg"] == pytest.approx(3.16 * flight["totals"]["fuel_kg"], abs=0.02)
    for phase in flight["phases"]:
        assert phase["co2_kg"] == pytest.approx(CO2_KG_PER_FUEL_KG * phase["fuel_kg"], abs=0.02)
    items = {i["item"]: i for i in flight["fuel_plan"]["items"]}
    assert items["block"]["co2_kg"] == pytest.approx(3.16 * items["block"]["fuel_kg"], abs=0.2)
    code, out, _ = run("cost", str(SAMPLE))
    assert code == 0 and "CO2" in out and "fuel plan (alternate LEBL)" in out
    for item in ("taxi", "trip", "contingency", "alternate", "final reserve", "extra", "block"):
        assert f"\n{item} " in out
    code, out, _ = run("cost", str(SAMPLE), "--format", "csv", "--totals")
    (values,) = list(csv.DictReader(io.StringIO(out)))
    assert float(values["block_fuel_kg"]) == items["block"]["fuel_kg"]
    assert float(values["tow_kg"]) == flight["fuel_plan"]["tow_kg"]


@pytest.mark.parametrize(
    ("keys", "message"),
    [
        (
            {"weight_kg": 70000},
            "plan.yaml:5: zfw_kg: give either weight_kg (the weight at 2,000 ft) or zfw_kg",
        ),
        ({"alternate": "LEMD"}, "plan.yaml:4: alternate: LEMD is the destination"),
        ({"reserves": {"contingency_pct": 150}}, "reserves.contingency_pct: 150 is above the max"),
        (
            {"reserves": {"extra": 1}},
            "reserves.extra: unknown key 'extra'; did you mean 'extra_kg'?",
        ),
        ({"taxi_kg": -5}, "plan.yaml:7: taxi_kg: -5 is below the minimum 0 kg"),
        ({"zfw_kg": 30000}, "plan.yaml:5: zfw_kg: 30000 is below the aircraft's OEW 42600 kg"),
    ],
)
def test_bad_fuel_planning_keys_name_the_line_and_key(keys: dict, message: str) -> None:
    with pytest.raises(FlightPlanError) as info:
        cost_plan_text(plan_text(**keys), "plan.yaml")
    assert message in str(info.value)


def test_a_pdb_without_the_fuel_planning_figures(tmp_path: Path) -> None:
    pdb_dir = tmp_path / "A320"
    shutil.copytree(ROOT / "pdb" / "A320", pdb_dir)
    yaml = pdb_dir / "aircraft.yaml"
    text = yaml.read_text()
    start, end = text.index("lto:\n"), text.index("build:\n")
    yaml.write_text(text[:start] + text[end:])
    result = cost_plan_text(plan_text(aircraft=str(pdb_dir)), "plan.yaml")
    fp = result.fuel_plan
    assert fp.takeoff_kg == fp.approach_kg == 0.0 and not fp.lto
    assert any("cover 2,000 ft to 2,000 ft only" in w for w in result.warnings)
    bare = tmp_path / "bare" / "A320"  # a new folder: a PDB is read once per folder
    shutil.copytree(pdb_dir, bare)
    (bare / "holding.csv.gz").unlink()
    # (at the plan's zfw_kg, the key that asks for reserves: it named no line nor key, found
    # by a hostile-input review)
    with pytest.raises(VnavError, match=r"^plan\.yaml:\d+: zfw_kg: the PDB .* no holding table"):
        cost_plan_text(plan_text(aircraft=str(bare)), "plan.yaml")
    # and a plan with weight_kg still costs, with no fuel plan
    kept = {"zfw_kg": None, "alternate": None, "weight_kg": 70000}  # (an alternate: refused)
    plain = cost_plan_text(plan_text(aircraft=str(bare), **kept), "p")
    assert plain.fuel_plan is None


def test_pdb_check_checks_the_holding_table_and_the_lto_section(tmp_path: Path) -> None:
    import gzip

    pdb_dir = tmp_path / "E190"
    shutil.copytree(ROOT / "pdb" / "E190", pdb_dir)
    holding = gzip.decompress((pdb_dir / "holding.csv.gz").read_bytes()).decode()
    lines = holding.splitlines()
    lines[5] = ",".join([*lines[5].split(",")[:2], "-3", "200"])
    (pdb_dir / "holding.csv.gz").unlink()
    (pdb_dir / "holding.csv").write_text("\n".join(lines) + "\n")
    yaml = pdb_dir / "aircraft.yaml"
    yaml.write_text(yaml.read_text().replace("  takeoff_time_s:\n", "  takeoff_time_z:\n"))
    code, _, err = run("pdb", "check", str(pdb_dir))
    assert code == 2
    assert f"{pdb_dir}/holding.csv:6: column fuel_flow_kg_h: -3 is negative" in err
    assert "lto: unknown key 'takeoff_time_z'; did you mean 'takeoff_time_s'?" in err
    with pytest.raises(PdbError):
        read_pdb(pdb_dir)


def test_batch_writes_block_fuel_and_tow(tmp_path: Path) -> None:
    routes = tmp_path / "routes.csv"
    routes.write_text(
        "origin,destination,aircraft,zfw_kg,alternate,weight_kg\n"
        "LFPG,LEMD,A320,60000,LEBL,\n"
        "LFPG,LIRF,A320,,,70000\n"
    )
    out = tmp_path / "out.csv"
    code, _, err = run("batch", str(routes), "-o", str(out))
    assert code == 0, err
    header, first, second = out.read_text().splitlines()
    names = header.split(",")
    a = dict(zip(names, first.split(","), strict=True))
    b = dict(zip(names, second.split(","), strict=True))
    fp = fuel_plan().fuel_plan
    assert float(a["block_fuel_kg"]) == pytest.approx(fp.block_kg, abs=0.05)
    assert float(a["tow_kg"]) == pytest.approx(fp.tow_kg, abs=0.05)
    assert a["zfw_kg"] == "60000" and b["block_fuel_kg"] == "" and b["status"] == "ok"


@pytest.mark.needs_extra("model")
@pytest.mark.parametrize("aircraft", ["E190", "A321", "A333", "B738"])
def test_only_fuel_planning_rewrites_what_is_shipped(tmp_path: Path, aircraft: str) -> None:
    """`pdb build --only fuel-planning` on a shipped PDB stripped of its figures writes them back
    byte for byte (the shipped figures are the builder's), the seven tables untouched; the A321's,
    A333's and B738's tank capacities are the manufacturers' (vnav_cli/model/fuel_capacities.py),
    not OpenAP's."""
    pdb_dir = tmp_path / aircraft
    shutil.copytree(ROOT / "pdb" / aircraft, pdb_dir)
    shipped = (pdb_dir / "aircraft.yaml").read_text()
    (pdb_dir / "holding.csv.gz").unlink()
    start, end = shipped.index("lto:\n"), shipped.index("build:\n")
    (pdb_dir / "aircraft.yaml").write_text(shipped[:start] + shipped[end:])
    code, _out, err = run(
        "pdb",
        "build",
        "--aircraft",
        aircraft,
        "-o",
        str(pdb_dir),
        "--only",
        "fuel-planning",
        "--gzip",
    )
    assert code == 0, err
    assert (pdb_dir / "aircraft.yaml").read_text() == shipped
    assert (pdb_dir / "holding.csv.gz").read_bytes() == (
        ROOT / "pdb" / aircraft / "holding.csv.gz"
    ).read_bytes()
    for table in (ROOT / "pdb" / aircraft).glob("*.csv.gz"):
        assert (pdb_dir / table.name).read_bytes() == table.read_bytes()


def test_the_a321_tank_capacity_is_airbus_standard_figure() -> None:
    """The A321's usable fuel without additional centre tanks (Airbus A321 AC, 2-1-1), by
    engine; OpenAP's 30,030 L holds optional tanks. A type not in the table keeps OpenAP's."""
    from vnav_cli.model.fuel_capacities import manufacturer_capacity
    from vnav_cli.pdb.search import load_pdb

    cfm = manufacturer_capacity("A321", "CFM56-5B1")
    iae = manufacturer_capacity("A321", "V2533-A5")
    assert cfm is not None and cfm.litres == 24050.0 and "2-1-1" in cfm.source
    assert iae is not None and iae.litres == 23700.0
    assert manufacturer_capacity("A321", "LEAP-1A32") is None
    assert manufacturer_capacity("A320", "CFM56-5B4") is None
    assert load_pdb("A321").aircraft.fuel_capacity_kg == round(24050.0 * 0.785)
    assert load_pdb("A320").aircraft.fuel_capacity_kg == round(24210.0 * 0.785)


@pytest.mark.parametrize(
    ("typecode", "engine", "litres"),
    [
        ("A319", "V2524-A5", 24210.0),  # Airbus, All About the A320 Family (2009): basic
        ("A333", "Trent 772", 97530.0),  # Airbus A330 AC, 2-1-1: no centre tank
        ("B38M", "LEAP-1B", 25816.0),  # Boeing D6-38A004 Rev K, 2.1.2
        ("B738", "CFM56-7B26", 26024.0),  # Boeing D6-58325-7 Rev C, 2.1.3
        ("B752", "RB211-535E4", 42684.0),  # Boeing D6-58327 Rev H, 2.1.1
        ("B77W", "GE90-115B", 181283.0),  # Boeing D6-58329-2 Rev G, 2.1.1
        ("B789", "Trent 1000-K2", 126429.0),  # Boeing D6-58333 Rev Q, 2.1.2
    ],
)
def test_the_shipped_tank_capacities_are_the_manufacturers(
    typecode: str, engine: str, litres: float
) -> None:
    """The shipped PDB of each type with a manufacturer's figure carries it, at 0.785 kg/L, for
    the engine it ships with; its build note names the document."""
    from vnav_cli.model.fuel_capacities import manufacturer_capacity
    from vnav_cli.pdb.search import load_pdb

    found = manufacturer_capacity(typecode, engine)
    assert found is not None and found.litres == litres
    assert load_pdb(typecode).aircraft.fuel_capacity_kg == round(litres * 0.785)
    notes = (ROOT / "pdb" / typecode / "aircraft.yaml").read_text()
    assert f"engine: {engine}\n" in notes and f"{litres} L at 0.785 kg/L" in notes


def test_a_plan_that_cannot_be_flown_is_one_line_and_exit_2(tmp_path: Path) -> None:
    plan = tmp_path / "heavy.yaml"
    plan.write_text(plan_text(destination="OJAI", alternate=None, zfw_kg=64000))
    result = CliRunner().invoke(cli, ["cost", str(plan)])
    assert result.exit_code == 2 and result.stdout == ""
    (line,) = result.stderr.splitlines()
    assert line.startswith(f"Error: {plan}:4: zfw_kg: the take-off weight would be ")
    assert "Traceback" not in result.stderr


def test_the_engine_refuses_a_plan_whose_weight_is_still_its_zfw() -> None:
    """cost_flight of a zfw_kg plan (the Python API's way around its fuel plan) is an error
    that says how to cost it, not a flight from 2,000 ft at the ZFW."""
    import dataclasses

    from vnav_cli.costing import load_flight
    from vnav_cli.engine.api import cost_flight, cost_many

    path = Path(__file__).resolve().parents[2] / "flightplans" / "a320-lfpg-lemd-fuel-plan.yaml"
    plan, pdb, route = load_flight(path.read_text(encoding="utf-8"), str(path))
    with pytest.raises(FlightPlanError, match=r"zfw_kg: .* costed through its fuel plan"):
        cost_flight(pdb, plan, route)
    other = dataclasses.replace(plan, zfw_kg=None, weight_kg=70000.0)
    refused, costed = cost_many(pdb, [plan, other], [route, route])
    assert isinstance(refused, FlightPlanError) and costed.totals.fuel_kg > 0.0


def test_an_alternate_cruise_altitude_without_an_alternate_is_refused() -> None:
    """It was ignored: no alternate leg is planned without an alternate, so the key said
    nothing, silently. Refused, naming the key and what it needs."""
    text = plan_text(alternate=None, reserves={"alternate_cruise_altitude_ft": 25000})
    with pytest.raises(FlightPlanError) as caught:
        cost_plan_text(text, "plan.yaml")
    assert str(caught.value).startswith("plan.yaml:6: reserves.alternate_cruise_altitude_ft: ")
    assert "gives no alternate" in str(caught.value)
    fuel_plan(reserves={"alternate_cruise_altitude_ft": 25000})  # with one it is flown
