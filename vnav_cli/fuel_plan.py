"""Fuel planning: from the zero-fuel weight and the reserves to block fuel and take-off weight.

Block fuel = taxi + trip + contingency + alternate + final reserve + extra (method.md 7). The trip
is the take-off and initial climb to 2,000 ft (the PDB's `lto:` figures), the engine's 2,000 ft to
2,000 ft costing, and the approach and landing from 2,000 ft. The alternate is a flight from the
destination to the alternate at the landing weight, costed by the same engine on a derived plan,
with the take-off figures standing for the missed approach and climb to 2,000 ft and the approach
figures for the landing there. Contingency is the larger of contingency_pct of the trip and
contingency_min_minutes holding 1,500 ft above the destination; the final reserve is
final_reserve_minutes holding 1,500 ft above the alternate (the destination without one), ending at
ZFW + extra. Holding fuel flows come from the PDB's holding table.

The take-off weight is found by a secant iteration on
    h(TOW) = ZFW + trip(TOW) + reserves(TOW) - TOW,
every plan of a batch at once (cost_many), until |h| < CONVERGED_KG: the fuel on board at the
destination is then the reserves to within 1 kg. Neither reads files nor prints.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from vnav_cli.engine.api import cost_many
from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import PdbRangeError, VnavError

#: Holding height above the airport of the final reserve and the contingency minimum (ft):
#: ICAO Annex 6 Part I (4.3.6.3 in the editions with fuel components) and EASA AMC1
#: CAT.OP.MPA.150(b)(a)(3), now the fuel schemes of CAT.OP.MPA.181 (docs/flight-plan.md).
HOLDING_HEIGHT_FT = 1500.0
#: |h(TOW)| at which the take-off weight counts as found (kg): the fuel on board at the
#: destination then equals the reserves to better than 1 kg.
CONVERGED_KG = 0.5
MAX_ITERATIONS = 25
#: Holding is integrated in steps of at most this many minutes (the weight falls as fuel burns).
_HOLD_STEP_MIN = 5.0


@dataclass(frozen=True)
class FuelPlan:
    """A fuel plan's figures (kg and minutes) and how it was found."""

    taxi_kg: float
    takeoff_kg: float  # take-off and climb to 2,000 ft (0 without lto figures)
    takeoff_min: float
    enroute_kg: float  # the engine's 2,000 ft to 2,000 ft
    enroute_min: float
    approach_kg: float  # approach and landing from 2,000 ft (0 without lto figures)
    approach_min: float
    contingency_kg: float
    contingency_min: float  # minutes of holding at the destination it stands for
    alternate_kg: float
    alternate_min: float
    final_reserve_kg: float
    final_reserve_min: float
    extra_kg: float
    extra_min: float  # minutes of holding at the destination it stands for
    zfw_kg: float
    tow_kg: float
    lw_kg: float
    iterations: int
    alternate: str | None  # the alternate's label, None without one
    lto: bool  # False: the PDB has no lto: figures, trip is 2,000 ft to 2,000 ft

    @property
    def trip_kg(self) -> float:
        """Take-off, 2,000 ft to 2,000 ft, approach."""
        return self.takeoff_kg + self.enroute_kg + self.approach_kg

    @property
    def trip_min(self) -> float:
        return self.takeoff_min + self.enroute_min + self.approach_min

    @property
    def reserves_kg(self) -> float:
        """What must be in the tanks on landing at the destination."""
        return self.contingency_kg + self.alternate_kg + self.final_reserve_kg + self.extra_kg

    @property
    def block_kg(self) -> float:
        return self.taxi_kg + self.trip_kg + self.reserves_kg

    @property
    def ramp_kg(self) -> float:
        """Weight at the gate: ZFW + block fuel."""
        return self.zfw_kg + self.block_kg

    @property
    def fuel_on_board_at_destination_kg(self) -> float:
        return self.tow_kg - self.trip_kg - self.zfw_kg

    def lines(self) -> list[tuple[str, float, float]]:
        """(item, fuel kg, minutes) in the order of an operational flight plan."""
        return [
            ("taxi", self.taxi_kg, math.nan),
            ("trip", self.trip_kg, self.trip_min),
            ("contingency", self.contingency_kg, self.contingency_min),
            ("alternate", self.alternate_kg, self.alternate_min),
            ("final_reserve", self.final_reserve_kg, self.final_reserve_min),
            ("extra", self.extra_kg, self.extra_min),
            ("block", self.block_kg, math.nan),
        ]


# --- the PDB's figures below 2,000 ft and in holding ---------------------------------------------


def _lto(pdb: Any, which: str, weight_kg: float) -> tuple[float, float]:
    """Fuel (kg) and time (min) of the take-off or approach at a weight (0, 0 without lto:)."""
    lto = pdb.aircraft.lto
    if not lto:
        return 0.0, 0.0
    w = lto["weight_kg"]
    fuel = float(np.interp(weight_kg, w, lto[f"{which}_fuel_kg"]))
    return fuel, float(np.interp(weight_kg, w, lto[f"{which}_time_s"])) / 60.0


def _holding_altitude_ft(place: Any) -> float:
    return (getattr(place, "elevation_ft", None) or 0.0) + HOLDING_HEIGHT_FT


def _hold_kg(pdb: Any, minutes: float, altitude_ft: float, weight_kg: float, ending: bool) -> float:
    """Fuel to hold `minutes` at altitude_ft, starting at weight_kg (ending: ending at it)."""
    if minutes <= 0.0:
        return 0.0
    n = max(1, math.ceil(minutes / _HOLD_STEP_MIN))
    dt_h = minutes / n / 60.0
    sign = 1.0 if ending else -1.0
    w = weight_kg
    for _ in range(n):  # midpoint steps, backward in time when ending at weight_kg
        half = _holding_flow(pdb, w, altitude_ft) * dt_h / 2.0
        w += sign * _holding_flow(pdb, w + sign * half, altitude_ft) * dt_h
    return abs(w - weight_kg)


def _hold_minutes(pdb: Any, fuel_kg: float, altitude_ft: float, weight_kg: float) -> float:
    """The minutes of holding at altitude_ft, starting at weight_kg, that burn fuel_kg: the
    inverse of _hold_kg (its steps, the weight falling as it burns), by Newton's steps from
    the fuel over the starting flow (the flow at the end weight is the derivative)."""
    if fuel_kg <= 0.0:
        return 0.0
    first = fuel_kg / _holding_flow(pdb, weight_kg, altitude_ft) * 60.0
    minutes = first
    try:
        for _ in range(_HOLD_NEWTON_STEPS):
            burnt = _hold_kg(pdb, minutes, altitude_ft, weight_kg, False)
            step = (fuel_kg - burnt) / _holding_flow(pdb, weight_kg - burnt, altitude_ft) * 60.0
            minutes += step
            if abs(step) < 1e-9 * max(1.0, minutes):
                break
    except PdbRangeError:  # the weight falls below the holding table (a trial of the solve
        return first  # near the OEW): the fuel over the starting flow, as it was shown before
    return minutes


#: Newton's steps at most for _hold_minutes (two or three reach a nanominute).
_HOLD_NEWTON_STEPS = 8


def _holding_flow(pdb: Any, weight_kg: float, altitude_ft: float) -> float:
    return pdb.holding.lookup("fuel_flow_kg_h", weight_kg, altitude_ft)


# --- the solve ---------------------------------------------------------------------------------


@dataclass
class _Solve:
    """One flight's secant iteration on the take-off weight."""

    plan: Any
    tow_kg: float
    points: list[tuple[float, float]] = dataclasses.field(default_factory=list)  # (TOW, h)
    done: bool = False
    at_mtow: bool = False


def _at_zfw(plan: Any, message: str) -> VnavError:
    """The error of a plan's zfw_kg (`FILE:LINE: zfw_kg: ...`), or of the plan (a plan made in
    Python without lines)."""
    error = getattr(plan, "error", None)
    return error("zfw_kg", message) if error is not None else VnavError(message)


def plan_many(
    pdb: Any, plans: Sequence[Any], routes: Sequence[Any], alternate_routes: Sequence[Any]
) -> list[FlightResult | VnavError]:
    """Fuel plans of many plans with zfw_kg, of one PDB (alternate_routes[i] None without an
    alternate); each result is the trip's FlightResult with its `fuel_plan`, or the error."""
    if pdb.holding is None:  # (named at each plan's zfw_kg: the key that asks for reserves)
        why = (
            f"the PDB {pdb.path} has no holding table (holding.csv), which the reserves need; "
            "give the PDB one (docs/pdb-format.md) or cost the flight from weight_kg"
        )
        return [_at_zfw(p, why) for p in plans]
    mtow = float(pdb.aircraft.mtow_kg)
    outcome: list[FlightResult | VnavError | None] = [None] * len(plans)
    # From MTOW: the heaviest flight never runs out of weight on the way (a light first guess
    # on a long route would fall below OEW), and the first step lands near the answer.
    solves = [_Solve(p, mtow, at_mtow=True) for p in plans]
    for i, p in enumerate(plans):  # the final reserve does not depend on the take-off weight
        try:
            _final_reserve_kg(pdb, p)
        except VnavError as exc:
            outcome[i] = exc
    for _iteration in range(MAX_ITERATIONS):
        active = [i for i, s in enumerate(solves) if not s.done and outcome[i] is None]
        if not active:
            break
        evaluated = _evaluate(pdb, [solves[i] for i in active], routes, alternate_routes, active)
        for i, got in zip(active, evaluated, strict=True):
            s = solves[i]
            if isinstance(got, VnavError):
                if s.tow_kg < mtow:
                    # A secant step too light for the route (the weight would fall below OEW
                    # on the way): halfway back to MTOW; an error at MTOW is the plan's.
                    s.tow_kg = min(mtow, (s.tow_kg + mtow) / 2.0)
                    s.at_mtow = s.tow_kg >= mtow
                    continue
                outcome[i] = got
                continue
            fuel_plan, result = got
            h = fuel_plan.zfw_kg + fuel_plan.trip_kg + fuel_plan.reserves_kg - s.tow_kg
            s.points.append((s.tow_kg, h))
            if abs(h) < CONVERGED_KG:
                s.done = True
                fp = dataclasses.replace(fuel_plan, iterations=len(s.points))
                outcome[i] = _checked(pdb, s.plan, fp, result)
                continue
            if s.at_mtow and h > 0:
                if len({x for x, _ in s.points}) >= 2:
                    outcome[i] = _above_mtow(pdb, s)
                    continue
                # One weight tried, MTOW: a second, lower one gives the slope the error needs.
                s.tow_kg, s.at_mtow = max(mtow - max(h, 100.0), float(s.plan.zfw_kg)), False
                continue
            s.tow_kg = max(_next_tow(s.points), float(s.plan.zfw_kg))
            s.at_mtow = s.tow_kg >= mtow
            if s.at_mtow:
                s.tow_kg = mtow
    for i, s in enumerate(solves):
        if outcome[i] is None:
            outcome[i] = s.plan.error(
                "zfw_kg", f"the fuel plan did not converge in {MAX_ITERATIONS} iterations"
            )
    return [r for r in outcome if r is not None]


def _next_tow(points: list[tuple[float, float]]) -> float:
    """Secant step on h(TOW) = 0; a fixed-point step (TOW + h) while there is one point or the
    last two have the same h."""
    (x1, h1) = points[-1]
    if len(points) < 2:
        return x1 + h1
    x0, h0 = points[-2]
    if h1 == h0:
        return x1 + h1
    return x1 - h1 * (x1 - x0) / (h1 - h0)


def _evaluate(
    pdb: Any,
    solves: list[_Solve],
    routes: Sequence[Any],
    alternate_routes: Sequence[Any],
    index: list[int],
) -> list[tuple[FuelPlan, FlightResult] | VnavError]:
    """The fuel plan of each flight at its current take-off weight: trips first, all at once,
    then the alternates at the landing weights the trips give, all at once."""
    takeoffs = [_lto(pdb, "takeoff", s.tow_kg) for s in solves]
    trip_plans = [
        dataclasses.replace(s.plan, weight_kg=s.tow_kg - to[0])
        for s, to in zip(solves, takeoffs, strict=True)
    ]
    trips = cost_many(pdb, trip_plans, [routes[i] for i in index])
    lws: list[float] = []
    for trip in trips:
        if isinstance(trip, VnavError):
            lws.append(math.nan)
            continue
        at_2000_kg = trip.totals.landing_weight_kg
        lws.append(at_2000_kg - _lto(pdb, "approach", at_2000_kg)[0])
    with_alternate = [
        k
        for k, (s, trip) in enumerate(zip(solves, trips, strict=True))
        if s.plan.alternate is not None and not isinstance(trip, VnavError)
    ]
    alternates: dict[int, FlightResult | VnavError] = {}
    diversions: dict[int, tuple[float, float]] = {}  # (its length, nm; its weight at 2,000 ft)
    if with_alternate:
        alt_plans = [_alternate_plan(pdb, solves[k].plan, lws[k], trips[k]) for k in with_alternate]
        alt_routes = [alternate_routes[index[k]] for k in with_alternate]
        alternates = dict(zip(with_alternate, cost_many(pdb, alt_plans, alt_routes), strict=True))
        diversions = {
            k: (float(r.length_nm), float(p.weight_kg))
            for k, p, r in zip(with_alternate, alt_plans, alt_routes, strict=True)
        }
    out: list[tuple[FuelPlan, FlightResult] | VnavError] = []
    for k, (s, trip) in enumerate(zip(solves, trips, strict=True)):
        if isinstance(trip, VnavError):
            out.append(trip)
            continue
        alternate = alternates.get(k)
        if isinstance(alternate, VnavError):
            # (its weight_kg is the diversion's own: the weight at 2,000 ft after the missed
            # approach, which the plan does not give; said so, with what to change)
            length_nm, from_kg = diversions[k]
            reason = re.sub(rf"^{re.escape(s.plan.source)}(:\d+)?: ", "", str(alternate))
            reason = reason.replace(
                f"weight_kg {from_kg:g} cannot carry",
                f"the weight it leaves at, {from_kg:.0f} kg, cannot carry",
            )
            out.append(
                s.plan.error(
                    "alternate",
                    # (to a tenth, as the engine's message names its route: 0.3 nm, not 0)
                    f"the flight to the alternate, {length_nm:.1f} nm from the destination, "
                    f"cannot be flown: {reason}; choose another alternate",
                )
            )
            continue
        out.append((_fuel_plan(pdb, s, takeoffs[k], trip, lws[k], alternate), trip))
    return out


def _alternate_plan(pdb: Any, plan: Any, lw_kg: float, trip: Any = None) -> Any:
    """The plan of the diversion: destination to alternate, from the weight at 2,000 ft after
    the missed approach (the take-off figures at the landing weight) and at the alternate's
    cruise altitude (the engine lowers it if the diversion is too short for it). Through a
    weather field, it leaves when the trip (`trip`, its result) arrives at 2,000 ft."""
    altitude = plan.reserves.alternate_cruise_altitude_ft
    if altitude is None:
        altitude = (pdb.aircraft.defaults or {}).get("cruise_altitude_ft", plan.cruise_altitude_ft)
    return dataclasses.replace(
        plan,
        name=f"{plan.name} alternate",
        origin=plan.destination,
        destination=plan.alternate,
        via=(),
        weight_kg=lw_kg - _lto(pdb, "takeoff", lw_kg)[0],
        cruise_altitude_ft=float(altitude),
        step_climbs=(),
        isa_profile=(),
        isa_dev_c=plan.isa_profile[-1][1] if plan.isa_profile else plan.isa_dev_c,
        zfw_kg=None,
        alternate=None,
        weather=_diversion_weather(plan, trip),
    )


def _diversion_weather(plan: Any, trip: Any) -> Any:
    """The plan's weather field, from the time the trip's profile ends (None: no field)."""
    if plan.weather is None or trip is None:
        return plan.weather
    elapsed_s = trip.totals.time_min * 60.0
    return dataclasses.replace(plan.weather, departure_s=plan.weather.departure_s + elapsed_s)


def alternate_plan(pdb: Any, plan: Any, lw_kg: float) -> Any:
    """The derived plan the alternate fuel is costed on (for tests and reports)."""
    return _alternate_plan(pdb, plan, lw_kg)


def _fuel_plan(
    pdb: Any,
    s: _Solve,
    takeoff: tuple[float, float],
    trip: FlightResult,
    lw_kg: float,
    alternate: FlightResult | None,
) -> FuelPlan:
    plan, reserves = s.plan, s.plan.reserves
    at_2000_kg = trip.totals.landing_weight_kg
    approach = _lto(pdb, "approach", at_2000_kg)
    trip_kg = takeoff[0] + trip.totals.fuel_kg + approach[0]
    destination_ft = _holding_altitude_ft(plan.destination)
    by_pct = reserves.contingency_pct / 100.0 * trip_kg
    by_time = _hold_kg(pdb, reserves.contingency_min_minutes, destination_ft, lw_kg, False)
    contingency_kg = max(by_pct, by_time)
    # (the minutes it stands for: the minimum itself when that decides, else the holding the
    # percentage's fuel gives, the weight falling as it burns, as the minimum's is found)
    contingency_min = (
        reserves.contingency_min_minutes
        if by_time >= by_pct
        else _hold_minutes(pdb, contingency_kg, destination_ft, lw_kg)
    )
    alternate_kg = alternate_min = 0.0
    if alternate is not None:
        go_around = _lto(pdb, "takeoff", lw_kg)
        at_alt_2000 = alternate.totals.landing_weight_kg
        landing = _lto(pdb, "approach", at_alt_2000)
        alternate_kg = go_around[0] + alternate.totals.fuel_kg + landing[0]
        alternate_min = go_around[1] + alternate.totals.time_min + landing[1]
    final_kg = _final_reserve_kg(pdb, plan)
    return FuelPlan(
        taxi_kg=plan.taxi_kg or 0.0,
        takeoff_kg=takeoff[0],
        takeoff_min=takeoff[1],
        enroute_kg=trip.totals.fuel_kg,
        enroute_min=trip.totals.time_min,
        approach_kg=approach[0],
        approach_min=approach[1],
        contingency_kg=contingency_kg,
        contingency_min=contingency_min,
        alternate_kg=alternate_kg,
        alternate_min=alternate_min,
        final_reserve_kg=final_kg,
        final_reserve_min=reserves.final_reserve_minutes,
        extra_kg=reserves.extra_kg,
        extra_min=_hold_minutes(pdb, reserves.extra_kg, destination_ft, lw_kg),
        zfw_kg=float(plan.zfw_kg),
        tow_kg=s.tow_kg,
        lw_kg=lw_kg,
        iterations=len(s.points) + 1,
        alternate=plan.alternate.label() if plan.alternate is not None else None,
        lto=bool(pdb.aircraft.lto),
    )


def _final_reserve_kg(pdb: Any, plan: Any) -> float:
    """The final reserve: final_reserve_minutes holding above the alternate (the destination
    without one), ending at ZFW + extra; the same at every take-off weight."""
    reserves = plan.reserves
    final_place = plan.alternate if plan.alternate is not None else plan.destination
    end_kg = float(plan.zfw_kg) + reserves.extra_kg
    try:
        return _hold_kg(
            pdb, reserves.final_reserve_minutes, _holding_altitude_ft(final_place), end_kg, True
        )
    except PdbRangeError as exc:
        # ZFW + extra near MTOW: the holding would begin above the table's heaviest weight
        table = pdb.holding
        heaviest = float(table.grids[table.axes.index("weight_kg")][-1])
        mtow = float(pdb.aircraft.mtow_kg)
        limit = f", the aircraft's MTOW {mtow:.0f} kg" if heaviest >= mtow else ""
        raise plan.error(
            "zfw_kg",
            f"ZFW {plan.zfw_kg:.0f} kg plus extra fuel {reserves.extra_kg:.0f} kg and the final "
            f"reserve's {reserves.final_reserve_minutes:g} min of holding weigh more than "
            f"{heaviest:.0f} kg, the heaviest weight of the PDB's holding table{limit} ({exc}): "
            "cut the payload or the extra fuel",
        ) from None


def _checked(pdb: Any, plan: Any, fp: FuelPlan, trip: FlightResult) -> FlightResult | VnavError:
    """The trip's result with its fuel plan, or the limit it breaks (MLW, tank capacity)."""
    info = pdb.aircraft
    if info.mlw_kg is not None and fp.lw_kg > info.mlw_kg + CONVERGED_KG:
        over = fp.lw_kg - info.mlw_kg
        return plan.error(
            "zfw_kg",
            f"the landing weight {fp.lw_kg:.0f} kg is above the aircraft's MLW "
            f"{info.mlw_kg:.0f} kg by {over:.0f} kg: cut the payload by {over:.0f} kg (to a "
            f"ZFW of {fp.zfw_kg - over:.0f} kg), or the reserves or extra fuel",
        )
    capacity = info.fuel_capacity_kg
    if capacity is not None and fp.block_kg > capacity + CONVERGED_KG:
        over = fp.block_kg - capacity
        return plan.error(
            "zfw_kg",
            f"the block fuel {fp.block_kg:.0f} kg is above the aircraft's tank capacity "
            f"{capacity:.0f} kg by {over:.0f} kg: cut the fuel by {over:.0f} kg (less extra "
            "fuel, a nearer alternate) or fly a shorter leg",
        )
    warnings = trip.warnings
    if not fp.lto:
        warnings = (
            *warnings,
            "the PDB has no lto: figures: trip fuel and time cover 2,000 ft to 2,000 ft only "
            "(no take-off, approach or landing)",
        )
    if plan.taxi_kg is None:
        warnings = (*warnings, "no taxi_kg in the plan or the PDB's defaults: taxi fuel 0 kg")
    return dataclasses.replace(trip, warnings=warnings, fuel_plan=fp)


def _above_mtow(pdb: Any, s: _Solve) -> VnavError:
    """The error of a plan whose fuel would take it above MTOW, with the payload to cut.

    At TOW = MTOW the fuel needed F leaves h = ZFW + F - MTOW > 0: a ZFW lower by h (F barely
    changing with it) fits. Fuel to cut: the TOW the plan would need, above MTOW, from the
    secant slope of h.
    """
    mtow = float(pdb.aircraft.mtow_kg)
    x1, h = s.points[-1]
    slope = 0.0  # d(fuel needed)/d(TOW), from the last two weights tried
    others = [(x, hx) for x, hx in s.points if x != x1]
    if others:
        x0, h0 = others[-1]
        slope = min(max((h - h0) / (x1 - x0) + 1.0, 0.0), 0.9)
    needed = mtow + h / (1.0 - slope)
    zfw = float(s.plan.zfw_kg)
    # At that lower ZFW the flight leaves at MTOW: its block fuel is MTOW less the ZFW, and the
    # taxi. Above the tank capacity, cutting the payload alone does not make the plan flyable.
    capacity = pdb.aircraft.fuel_capacity_kg
    block_kg = mtow - (zfw - h) + (s.plan.taxi_kg or 0.0)
    if capacity is not None and block_kg > capacity + CONVERGED_KG:
        return s.plan.error(
            "zfw_kg",
            f"the take-off weight would be {needed:.0f} kg, above the aircraft's MTOW "
            f"{mtow:.0f} kg by {needed - mtow:.0f} kg, and the fuel it needs is above the "
            f"tank capacity {capacity:.0f} kg: at a ZFW of {zfw - h:.0f} kg, which meets the "
            f"MTOW, the block fuel would still be about {block_kg:.0f} kg, "
            f"{block_kg - capacity:.0f} kg over it: cut the fuel needed (less extra fuel, a "
            "nearer alternate, a shorter leg), or the payload further",
        )
    return s.plan.error(
        "zfw_kg",
        f"the take-off weight would be {needed:.0f} kg, above the aircraft's MTOW {mtow:.0f} kg "
        f"by {needed - mtow:.0f} kg: cut the payload by {h:.0f} kg (to a ZFW of {zfw - h:.0f} "
        f"kg), or the fuel needed by {needed - mtow:.0f} kg (less extra fuel, a nearer "
        "alternate, a shorter leg)",
    )


def trip_weight_kg(pdb: Any, plan: Any, route: Any, alternate_route: Any) -> float:
    """The weight at 2,000 ft of a plan with zfw_kg, as its fuel plan finds it."""
    (result,) = plan_many(pdb, [plan], [route], [alternate_route])
    if isinstance(result, VnavError):
        raise result
    fp = result.fuel_plan
    return fp.tow_kg - fp.takeoff_kg
