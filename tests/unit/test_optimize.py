"""The optimizer (vnav_cli/planning/optimize.py): its search against exhaustive enumeration, the
constraints it keeps, and the sense checks of issue 12."""

from __future__ import annotations

import dataclasses
import functools
import itertools
import random
from pathlib import Path
from typing import Any

import pytest

from vnav_cli.costing import cost_plan_text, load_flight
from vnav_cli.engine.api import cost_many
from vnav_cli.engine.result import FlightResult
from vnav_cli.overrides import Override
from vnav_cli.planning.candidates import (
    REASON_IAS,
    REASON_LEVEL,
    REASON_MAX_ALTITUDE,
    REASON_MMO,
    REASON_STEP,
    REASON_TOC,
    REASON_VMO,
    Outcome,
    Profile,
    SearchGrid,
    cell_reason,
    eastbound,
    given_profile,
    judge,
    levels_ft,
    may_step,
    semicircular,
    step_points_nm,
)
from vnav_cli.planning.optimize import CLEAR_RISE_WINDOWS, optimize

ROOT = Path(__file__).resolve().parents[2]
PLANS = ROOT / "flightplans"
A333 = PLANS / "a333-klax-kmsp-4.yaml"  # 1,334 nm eastbound, 185 t: a step climb pays


@functools.cache
def flight(path: Path, *sets: tuple[str, str]) -> tuple[Any, Any, Any]:
    overrides = [Override(k, v, f"--set {k}={v}") for k, v in sets]
    return load_flight(path.read_text(encoding="utf-8"), str(path), overrides)


def cost_alone(path: Path, profile: Profile, ci: float) -> Any:
    """One profile costed as `vnav cost PLAN --set ...` costs it: text through the plan parser."""
    steps = ", ".join(f"{{at_nm: {at!r}, altitude_ft: {alt!r}}}" for at, alt in profile.steps)
    sets = {
        "cruise_altitude_ft": repr(profile.altitude_ft),
        "cruise_mach": repr(profile.mach),
        "step_climbs": f"[{steps}]",
        "cost_index": repr(ci),
    }
    overrides = [Override(k, v, f"--set {k}={v}") for k, v in sets.items()]
    try:
        return cost_plan_text(path.read_text(encoding="utf-8"), str(path), overrides)
    except Exception as exc:  # a VnavError: the candidate cannot be flown
        return exc


EXHAUSTIVE = [
    # (plan, grid, cost index kg/h, whether the optimum steps)
    (
        A333,
        SearchGrid(
            low_ft=35000.0,
            high_ft=39000.0,
            machs=(0.8, 0.82),
            step_ft=2000.0,
            min_step_nm=300.0,
            step_every_nm=300.0,
            flight_levels="semicircular",  # eastbound: FL350, 370, 390 (FL380 needs no step)
        ),
        1800.0,
        True,
    ),
    (  # a westerly jet stream profile, semicircular levels (eastbound: odd), steps of 4,000 ft
        PLANS / "a333-klax-kmsp-jetstream.yaml",
        SearchGrid(
            low_ft=31000.0,
            high_ft=41000.0,
            machs=(0.82,),
            step_ft=4000.0,
            min_step_nm=300.0,
            step_every_nm=300.0,
            flight_levels="semicircular",
        ),
        600.0,
        None,
    ),
]


@pytest.mark.parametrize(("path", "grid", "ci", "steps"), EXHAUSTIVE)
def test_the_search_agrees_exactly_with_exhaustive_enumeration_costed_one_by_one(
    path: Path, grid: SearchGrid, ci: float, steps: bool | None
) -> None:
    plan, pdb, route = flight(path)
    run = optimize(plan, pdb, route, grid, [ci])
    (op,) = run.optima
    # Exhaustive: every cell, every sequence of whole steps at the step points, each flight
    # costed alone through the plan parser, judged by the same rules.
    east = eastbound(run.track_deg)
    levels = set(levels_ft(grid, east))
    points = step_points_nm(grid, route.length_nm)
    feasible: list[tuple[float, Profile]] = []
    n_costed = 0
    assert grid.step_ft is not None

    def visit(profile: Profile) -> None:
        nonlocal n_costed
        result = cost_alone(path, profile, ci)
        n_costed += 1
        outcome = judge(result, profile, plan)
        if outcome.reason is not None:
            return
        feasible.append((result.totals.cost_kg, profile))
        last = profile.steps[-1][0] if profile.steps else -1e9
        for at in points:
            target = profile.final_altitude_ft + grid.step_ft
            if at >= last + grid.min_step_nm - 1e-6 and may_step(outcome, at, target, levels):
                visit(profile.with_step(at, target))

    for alt in sorted(levels):
        for mach in grid.machs:
            if cell_reason(plan, pdb, alt, mach) is None:
                visit(Profile(alt, mach))
    own = given_profile(plan)
    if grid.flight_levels == "any" or all(
        semicircular(a, east) for a in (own.altitude_ft, *(a for _, a in own.steps))
    ):
        visit(own)
    best_cost, best_profile = min(feasible)
    print(f"{n_costed} flights costed one by one, best {best_profile.label()}")
    assert n_costed > 15 and any(p.steps for _, p in feasible)
    assert op.best is not None and op.best_result is not None
    assert op.best.profile == best_profile
    assert op.best_result.totals.cost_kg == best_cost  # to the last bit
    if steps is not None:
        assert bool(best_profile.steps) == steps
    # and the ECON table's cells are the best of each cell
    for (alt, mach), cell in op.econ.items():
        in_cell = [c for c, p in feasible if p.cell == (alt, mach)]
        if cell is None:
            assert not in_cell
        else:
            assert cell.cost_kg(ci) == pytest.approx(min(in_cell), rel=1e-12)


def test_on_the_default_grid_no_sampled_candidate_costs_less_than_the_optimum() -> None:
    plan, pdb, route = flight(A333)
    grid = SearchGrid()
    ci = 600.0
    run = optimize(plan, pdb, route, grid, [ci])
    (op,) = run.optima
    assert op.best is not None and op.best_result is not None
    best = op.best_result.totals.cost_kg
    rng = random.Random(12)
    levels = levels_ft(grid, eastbound(run.track_deg))
    points = step_points_nm(grid, route.length_nm)
    samples = []
    for _ in range(200):
        alt, mach = rng.choice(levels[:10]), rng.choice(grid.machs)
        steps: list[tuple[float, float]] = []
        at = rng.choice(points[2:9]) if rng.random() < 0.7 else None
        while at is not None and at < points[-1] and alt + 2000.0 * (len(steps) + 1) <= 41000:
            steps.append((at, alt + 2000.0 * (len(steps) + 1)))
            nxt = [p for p in points if p >= at + grid.min_step_nm]
            at = rng.choice(nxt) if nxt and rng.random() < 0.5 else None
        samples.append(Profile(alt, mach, tuple(steps)))
    results = cost_many(pdb, [p.plan(plan, ci) for p in samples], [route] * len(samples))
    flown = 0
    for profile, result in zip(samples, results, strict=True):
        outcome = judge(result, profile, plan)
        if outcome.reason is None and cell_reason(plan, pdb, *profile.cell) is None:
            flown += 1
            assert best <= outcome.cost_kg(ci) + 1e-6, profile
    assert flown >= 40


def test_higher_cost_index_never_a_lower_best_mach_nor_a_longer_time() -> None:
    plan, pdb, route = flight(PLANS / "e190-cyul-cyvr-4.yaml")
    grid = SearchGrid()  # the default grid, step climbs included
    run = optimize(plan, pdb, route, grid, [0.0, 600.0, 3000.0, 10000.0])
    assert run.optima[0].best is not None and run.optima[0].best.profile.steps
    bests = [(op.best.profile.mach, op.best.time_min) for op in run.optima if op.best]
    assert len(bests) == 4
    for (m0, t0), (m1, t1) in itertools.pairwise(bests):
        assert m1 >= m0 and t1 <= t0 + 1e-9
    # the time and the Mach do move over this range (with the drag rise, the fuel is least
    # below MMO: M0.79 at CI 0, M0.82 from CI 3000 kg/h)
    assert bests[-1][1] < bests[0][1]
    assert bests[0][0] < bests[-1][0] == 0.82


def test_cost_index_0_gives_the_least_fuel_of_all_candidates() -> None:
    plan, pdb, route = flight(PLANS / "a320-lfpg-lemd-steps.yaml")
    run = optimize(plan, pdb, route, SearchGrid(step_every_nm=50.0), [0.0])
    (op,) = run.optima
    assert op.best is not None
    flown = [o for o in run.outcomes if o.reason is None]
    assert len(flown) > 50
    assert op.best.fuel_kg == min(o.fuel_kg for o in flown)


def test_a_heavy_aircraft_starts_no_higher_than_a_light_one() -> None:
    grid = SearchGrid(low_ft=25000.0, step_ft=None)
    altitudes = []
    for weight in ("140000", "170000", "200000"):
        plan, pdb, route = flight(A333, ("weight_kg", weight))
        (op,) = optimize(plan, pdb, route, grid, [0.0]).optima
        assert op.best is not None
        altitudes.append(op.best.profile.altitude_ft)
    assert altitudes == sorted(altitudes, reverse=True)
    assert altitudes[0] > altitudes[-1]


@pytest.mark.parametrize("name", sorted(p.name for p in PLANS.glob("*.yaml")))
def test_the_optimum_costs_no_more_than_the_sample_plan_as_given(name: str) -> None:
    plan, pdb, route = flight(PLANS / name)
    grid = SearchGrid(low_ft=35000.0, high_ft=37000.0, machs=(0.8, 0.82), step_ft=None)
    (op,) = optimize(plan, pdb, route, grid, [plan.cost_index_kg_h]).optima
    own = judge(op.given, given_profile(plan), plan)
    if own.reason is not None:  # the plan as given breaks a constraint (a climb too slow)
        assert own.reason == REASON_TOC, name
        return
    if op.given_reason is not None:  # or a limit of the grid's cells: the short A333 flights
        # cruise at FL270-FL300, below the crossover of M0.80, at an IAS
        assert op.given_reason == REASON_IAS, name
        assert (op.best is None) == all(v is None for v in op.econ.values())
        return
    assert op.best is not None and op.best_result is not None
    assert op.saving_kg is not None and op.saving_kg >= -1e-9
    assert op.best_result.totals.cost_kg == pytest.approx(op.best.cost_kg(plan.cost_index_kg_h))


def test_the_plan_as_given_is_held_to_the_limits_of_the_grids_cells() -> None:
    """The plan as given is a candidate only within the limits every cell is held to: a
    review found `best FL270 M0.8 (the plan as given)` for the short A333 flight, which flies
    300 kt IAS there (below the crossover), and an E190 plan at FL250 M0.82 (above VMO) chosen
    over a grid that left every cell out, where one cell more made it an error."""
    plan, pdb, route = flight(PLANS / "a333-cyul-cyyz-2.yaml")
    (op,) = optimize(plan, pdb, route, SearchGrid(low_ft=20000.0, high_ft=30000.0), [0.0]).optima
    assert op.given_reason == REASON_IAS
    assert op.best is not None and op.best.profile != given_profile(plan)
    plan, pdb, route = flight(
        PLANS / "e190-cyul-cyvr-4.yaml", ("cruise_altitude_ft", "25000"), ("cruise_mach", "0.82")
    )
    grid = SearchGrid(low_ft=41000.0, high_ft=41000.0, machs=(0.82,), step_ft=None)
    (op,) = optimize(plan, pdb, route, grid, [0.0]).optima
    assert op.given_reason == REASON_VMO and op.best is None


def test_constraints_on_every_profile_flown() -> None:
    plan, pdb, route = flight(A333)
    grid = SearchGrid(min_step_nm=300.0)
    run = optimize(plan, pdb, route, grid, [0.0])
    (op,) = run.optima
    info = pdb.aircraft
    own = given_profile(plan)
    flown = [o for o in run.outcomes if o.reason is None and o.profile != own]
    assert any(o.profile.steps for o in flown)
    for o in flown:
        p = o.profile
        alts = [p.altitude_ft, *(alt for _, alt in p.steps)]
        assert all(b - a == 2000.0 for a, b in itertools.pairwise(alts))  # up, whole
        assert max(alts) <= min(info.max_altitude_ft, grid.high_ft)
        ats = [at for at, _ in p.steps]
        assert all(b - a >= 300.0 - 1e-9 for a, b in itertools.pairwise(ats))
        assert all(o.toc_nm < at < o.tod_nm for at in ats)  # after the TOC, not in the descent
        assert p.mach <= info.mmo
    # the left-out candidates are counted with their reasons
    assert op.left_out[REASON_STEP] > 0 and op.left_out[REASON_TOC] > 0
    before = (REASON_IAS, REASON_MMO, REASON_VMO, REASON_MAX_ALTITUDE, REASON_LEVEL)
    n_before = sum(op.left_out.get(r, 0) for r in before)
    assert n_before > 0
    assert op.n_candidates == len({o.profile for o in run.outcomes}) + n_before


def test_a_slow_climb_is_left_out_by_the_engines_own_rate() -> None:
    profile = Profile(39000.0, 0.82)
    reasons = []
    for weight in ("150000", "200000"):
        plan, pdb, route = flight(A333, ("weight_kg", weight))
        (result,) = cost_many(pdb, [profile.plan(plan)], [route])
        outcome = judge(result, profile, plan)
        reasons.append(outcome.reason)
    assert reasons == [None, REASON_TOC]
    assert "ft/min" in outcome.detail


def test_speeds_outside_mmo_and_vmo_and_levels_above_the_maximum_are_left_out() -> None:
    plan, pdb, _ = flight(PLANS / "e190-cyul-cyvr-4.yaml")
    assert cell_reason(plan, pdb, 35000.0, 0.83) == REASON_MMO
    assert cell_reason(plan, pdb, 42000.0, 0.78) == REASON_MAX_ALTITUDE
    assert cell_reason(plan, pdb, 25000.0, 0.82) == REASON_VMO  # 364 kt IAS > VMO 320 kt
    assert cell_reason(plan, pdb, 29000.0, 0.8) == REASON_IAS
    assert cell_reason(plan, pdb, 37000.0, 0.78) is None


def test_semicircular_levels_by_initial_track() -> None:
    assert eastbound(53.0) and eastbound(0.0) and not eastbound(180.0) and not eastbound(295.0)
    east = [a for a in range(28000, 52000, 1000) if semicircular(a, True)]
    west = [a for a in range(28000, 52000, 1000) if semicircular(a, False)]
    assert east == [29000, 31000, 33000, 35000, 37000, 39000, 41000, 45000, 49000]
    assert west == [28000, 30000, 32000, 34000, 36000, 38000, 40000, 43000, 47000, 51000]
    # the A333 flies KLAX-KMSP eastbound: odd levels only, and steps of 2,000 ft stay on them
    plan, pdb, route = flight(A333)
    run = optimize(plan, pdb, route, SearchGrid(flight_levels="semicircular"), [0.0])
    (op,) = run.optima
    assert op.best is not None
    alts = [op.best.profile.altitude_ft, *(a for _, a in op.best.profile.steps)]
    assert all(semicircular(a, True) for a in alts)
    assert op.left_out[REASON_LEVEL] == 6 * len(SearchGrid().machs)  # the even levels


@pytest.mark.parametrize("name", ["e190-cyul-cyvr-headwind.yaml", "a333-klax-kmsp-jetstream.yaml"])
def test_wind_and_isa_stay_as_given(name: str) -> None:
    plan, pdb, route = flight(PLANS / name, ("isa_dev_c", "7"))
    grid = SearchGrid(low_ft=33000.0, machs=(0.82,), step_every_nm=300.0)
    (op,) = optimize(plan, pdb, route, grid, [900.0]).optima
    assert op.best is not None and op.best_result is not None
    best_plan = op.best.profile.plan(plan, 900.0)
    assert best_plan.wind == plan.wind and best_plan.isa_dev_c == 7.0
    # the wind counts: the same profile in still air costs differently
    calm = dataclasses.replace(
        best_plan, wind=dataclasses.replace(plan.wind, levels=(), component_kt=None)
    )
    (still,) = cost_many(pdb, [calm], [route])
    assert not isinstance(still, Exception)
    assert still.totals.time_min != op.best_result.totals.time_min


def test_outcome_cost_is_fuel_plus_ci_times_hours() -> None:
    o = Outcome(Profile(35000.0, 0.78), fuel_kg=1000.0, time_min=90.0)
    assert o.cost_kg(60.0) == 1090.0


def test_stopping_a_state_once_its_steps_cost_more_changes_nothing() -> None:
    """The search stops stepping from a prefix once a step there costs more two points in a
    row (grid.prune); on the default step points it finds what trying every point finds."""
    plan, pdb, route = flight(A333)
    grid = SearchGrid(machs=(0.78, 0.8, 0.82))
    cis = [0.0, 3000.0]
    pruned = optimize(plan, pdb, route, grid, cis)
    every = optimize(plan, pdb, route, dataclasses.replace(grid, prune=False), cis)
    assert pruned.n_flights < 0.8 * every.n_flights
    for a, b in zip(pruned.optima, every.optima, strict=True):
        assert a.best is not None and b.best is not None
        assert a.best.profile == b.best.profile and a.best.profile.steps
        assert {k: v and v.profile for k, v in a.econ.items()} == {
            k: v and v.profile for k, v in b.econ.items()
        }


@pytest.mark.parametrize(
    ("name", "ci"), [("e190-cyul-cyvr-headwind.yaml", 3000.0), ("e190-klax-kmsp-2.yaml", 0.0)]
)
def test_a_state_stops_at_the_first_clear_rise_and_finds_what_every_point_finds(
    name: str, ci: float
) -> None:
    """In air the same all along the route (still air or a wind component, one ISA deviation)
    a state takes no step after one whose cost rose clearly (more than CLEAR_RISE_WINDOWS
    closing windows): each step point is a stage of its own, so the rise is known before the
    next point. A smaller rise needs a second; the E190 in a headwind at CI 3000 has rises of
    0.13 kg followed by a lower cost, which must not stop it. The optimum and the ECON table
    are what trying every point gives."""
    plan, pdb, route = flight(PLANS / name)
    grid = SearchGrid(machs=(0.73, 0.76, 0.79))
    pruned = optimize(plan, pdb, route, grid, [ci])
    every = optimize(plan, pdb, route, dataclasses.replace(grid, prune=False), [ci])
    (a,), (b,) = pruned.optima, every.optima
    assert a.best is not None and b.best is not None and a.best.profile == b.best.profile
    assert {k: v and v.profile for k, v in a.econ.items()} == {
        k: v and v.profile for k, v in b.econ.items()
    }
    window_per_nm = plan.tolerance_nm / route.length_nm
    scans: dict[Any, list[Outcome]] = {}
    for o in pruned.outcomes:
        if o.profile.steps:
            scans.setdefault((o.profile.cell, o.profile.steps[:-1]), []).append(o)
    stopped = 0
    for outcomes in scans.values():
        flown = sorted(
            (o for o in outcomes if o.reason is None), key=lambda o: o.profile.steps[-1][0]
        )
        costs = [o.cost_kg(ci) for o in flown]
        for k in range(1, len(costs)):
            if costs[k] - costs[k - 1] > CLEAR_RISE_WINDOWS * window_per_nm * costs[k]:
                assert k == len(costs) - 1, "a step was tried after a clear rise"
                stopped += 1
    assert stopped > 20
    assert pruned.n_flights < 0.8 * every.n_flights


DOGLEG = """\
name: dogleg
aircraft: E190
origin: {lat: 10.0, lon: 0.0}
destination: {lat: 11.0, lon: 14.0}
via: [{lat: 10.0, lon: 9.0}, {lat: 10.5, lon: -3.0}]
weight_kg: 45000
cruise_altitude_ft: 33000
cruise_mach: 0.78
wind:
  - {altitude_ft: 30000, speed_kt: 0, from_deg: 270}
  - {altitude_ft: 41000, speed_kt: 200, from_deg: 270}
"""


def test_a_wind_that_changes_along_the_route_stops_a_state_only_after_two_rises() -> None:
    """East, west, then east again under a westerly that grows with altitude (found by a
    review): the higher level's gain changes sign with the track, and a step's cost rises for
    a point, then falls for many. Stopped at its first clear rise, the search chose a profile
    of 9,451 kg where one of 9,298 kg exists; where the wind or temperature changes along the
    route only two rises in a row stop a state, as before (9,331 kg: that heuristic is not exact
    either), and --every-step-point (prune=False) finds the best."""
    from vnav_cli.planning.optimize import uniform_along

    plan, pdb, route = load_flight(DOGLEG, "dogleg.yaml", [])
    assert not uniform_along(plan)
    grid = SearchGrid(machs=(0.78,))
    (pruned,) = optimize(plan, pdb, route, grid, [0.0]).optima
    (every,) = optimize(plan, pdb, route, dataclasses.replace(grid, prune=False), [0.0]).optima
    assert pruned.best is not None and every.best is not None
    assert pruned.best.cost_kg(0.0) < 9340.0
    assert every.best.cost_kg(0.0) == pytest.approx(9297.7, abs=0.1)
    assert every.best.cost_kg(0.0) <= pruned.best.cost_kg(0.0)


def test_the_air_is_the_same_all_along_only_in_still_air_or_a_component_and_one_deviation() -> None:
    from vnav_cli.planning.optimize import uniform_along

    plan, _, _ = flight(PLANS / "e190-cyul-cyvr-4.yaml")
    assert uniform_along(plan)
    assert uniform_along(flight(PLANS / "e190-cyul-cyvr-headwind.yaml")[0])  # a component
    assert not uniform_along(flight(PLANS / "a333-klax-kmsp-jetstream.yaml")[0])  # levels
    assert not uniform_along(flight(PLANS / "e190-cyul-cyvr-field.yaml")[0])
    assert not uniform_along(dataclasses.replace(plan, isa_profile=((0.0, 5.0), (900.0, -5.0))))


def test_a_fuel_plan_is_optimised_at_its_weight_at_2000_ft_not_its_zfw() -> None:
    """A plan that gives zfw_kg holds the ZFW where weight_kg stands: the optimizer must cost
    its trip at the weight at 2,000 ft its fuel plan finds (it once took the ZFW for it)."""
    path = PLANS / "a320-lfpg-lemd-fuel-plan.yaml"
    plan, pdb, route = flight(path)
    fp = cost_plan_text(path.read_text(encoding="utf-8"), str(path)).fuel_plan
    run = optimize(plan, pdb, route, SearchGrid(step_ft=None), [0.0])
    assert run.plan.zfw_kg is None
    assert run.plan.weight_kg == pytest.approx(fp.tow_kg - fp.takeoff_kg)
    assert run.plan.weight_kg > plan.zfw_kg + 3000.0  # the fuel on board, not the ZFW


@pytest.mark.parametrize("guess", ["as it is", "every stage", "only the first"])
def test_the_optimum_and_the_plan_as_given_are_costed_as_alone(
    monkeypatch: pytest.MonkeyPatch, guess: str
) -> None:
    """The plan as given and the optimum are costed with the stage guessed to be the last,
    and again when a later candidate beats the optimum as it stood (here when only the first
    stage is taken for the last: the optimum steps later): either way their results are those
    each gives costed alone, to the last bit, at the plan's own cost index and at another."""
    from vnav_cli.planning import optimize as search

    plan, pdb, route = flight(A333)
    grid = SearchGrid(machs=(0.78, 0.82))
    cis = [plan.cost_index_kg_h, 1800.0]
    asked: list[int] = []
    real_answer, real_guess = search._answer, search._likely_last
    seen: list[bool] = []

    def answer(asks: Any) -> Any:
        asked.extend(len(a.plans) for a in asks if not a.profiles)
        return real_answer(asks)

    def likely_last(*args: Any) -> bool:
        seen.append(True)
        if guess == "as it is":
            return real_guess(*args)
        return guess == "every stage" or len(seen) <= len(cis)

    with monkeypatch.context() as patch:
        patch.setattr(search, "_answer", answer)
        patch.setattr(search, "_likely_last", likely_last)
        got = optimize(plan, pdb, route, grid, cis)
    assert (guess == "only the first") == bool(asked)  # a round of their own
    for op in got.optima:
        assert op.best is not None and op.best_result is not None
        assert op.best.profile.steps
        ci = op.cost_index_kg_h
        (best,) = cost_many(pdb, [op.best.profile.plan(plan, ci)], [route])
        (given,) = cost_many(pdb, [dataclasses.replace(plan, cost_index_kg_h=ci)], [route])
        assert isinstance(best, FlightResult) and isinstance(op.given, FlightResult)
        assert op.best_result.totals == best.totals and op.best_result.warnings == best.warnings
        assert op.given.totals == given.totals and op.given.warnings == given.warnings
    assert [op.best and op.best.profile for op in got.optima] == [
        op.best and op.best.profile for op in optimize(plan, pdb, route, grid, cis).optima
    ]


def test_a_profiles_plan_is_the_plan_dataclasses_replace_makes() -> None:
    plan, _, _ = flight(A333)
    profile = Profile(37000.0, 0.8, ((600.0, 39000.0),))
    made = profile.plan(plan, 1800.0)
    assert made == dataclasses.replace(
        plan,
        cruise_altitude_ft=37000.0,
        cruise_mach=0.8,
        step_climbs=made.step_climbs,
        cost_index_kg_h=1800.0,
    )
    assert vars(made).keys() == vars(plan).keys() and made.lines is plan.lines
    assert [(s.at_nm, s.altitude_ft) for s in made.step_climbs] == [(600.0, 39000.0)]


def test_a_field_that_stops_below_an_altitude_is_the_reason_not_the_pdb(tmp_path: Path) -> None:
    """Through a field of levels up to 250 hPa (about FL340), the candidates above it were
    left out as 'the PDB cannot fly it' (found by a hostile-input review): the reason is the
    field's, with the engine's message as its example, and the PDB is blamed for none."""
    from datetime import UTC, datetime

    import numpy as np

    from vnav_cli.planning.candidates import REASON_FIELD, REASON_PDB
    from vnav_cli.planning.results import unflyable_message
    from vnav_cli.weather.files import ERA5_LEVELS_HPA, jet_stream, write_era5_netcdf

    start = datetime(2026, 12, 15, 9, tzinfo=UTC).timestamp()
    levels = np.array([p for p in ERA5_LEVELS_HPA if p >= 250], dtype=np.float64)
    grid = jet_stream(
        start + 3 * 3600.0 * np.arange(5), np.arange(65.0, 19.9, -1.0),
        np.arange(-140.0, -59.9, 1.0), levels, peak_kt=110.0, core_lat_deg=45.0,
    )  # fmt: skip
    write_era5_netcdf(tmp_path / "low.nc", grid)
    text = (PLANS / "e190-cyul-cyvr-field.yaml").read_text(encoding="utf-8")
    text = text.replace("weather/jet-2026-12-15-era5-layout.nc", "low.nc")
    text = text.replace("cruise_altitude_ft: 35000", "cruise_altitude_ft: 31000")
    (tmp_path / "p.yaml").write_text(text, encoding="utf-8")
    plan, pdb, route = load_flight(text, str(tmp_path / "p.yaml"), [])
    grid_ = SearchGrid(low_ft=31000, high_ft=37000, machs=(0.78,), step_ft=None)
    run = optimize(plan, pdb, route, grid_, [0.0])
    (op,) = run.optima
    assert op.best is not None and op.best.profile.altitude_ft <= 34000
    assert op.left_out.get(REASON_FIELD, 0) >= 3 and REASON_PDB not in op.left_out
    assert "the flight leaves the field's levels" in op.examples[REASON_FIELD]
    assert unflyable_message(run) is None


def test_when_no_candidate_lands_within_the_fields_times_the_advice_is_not_to_widen(
    tmp_path: Path,
) -> None:
    """Every candidate, and the plan as given, lands after the field's last time: no wider grid
    would help, and the advice said to widen it once such candidates were the field's, not the
    PDB's (found by a review of 2b9c366)."""
    from datetime import UTC, datetime

    import numpy as np

    from vnav_cli.planning.candidates import REASON_FIELD
    from vnav_cli.planning.results import unflyable_message
    from vnav_cli.weather.files import ERA5_LEVELS_HPA, jet_stream, write_era5_netcdf

    start = datetime(2026, 12, 15, 10, tzinfo=UTC).timestamp()
    levels = np.array([p for p in ERA5_LEVELS_HPA if p >= 150], dtype=np.float64)
    grid = jet_stream(
        start + 600.0 * np.arange(2), np.arange(50.0, 39.9, -1.0), np.arange(-82.0, -71.9, 1.0),
        levels, peak_kt=40.0, core_lat_deg=45.0,
    )  # fmt: skip
    write_era5_netcdf(tmp_path / "short.nc", grid)
    text = (
        "aircraft: E190\norigin: CYUL\ndestination: CYYZ\nweight_kg: 42000\n"
        "cruise_altitude_ft: 33000\nweather: short.nc\ndeparture_time: 2026-12-15T10:00:00Z\n"
    )
    plan, pdb, route = load_flight(text, str(tmp_path / "p.yaml"), [])
    run = optimize(plan, pdb, route, SearchGrid(machs=(0.76, 0.78), step_ft=None), [0.0])
    (op,) = run.optima
    assert op.best is None and REASON_FIELD in op.left_out
    assert set(op.left_out) - {REASON_FIELD} <= {REASON_LEVEL, REASON_IAS}  # (before costing)
    message = unflyable_message(run)
    assert message is not None and message.endswith("; nor can the plan as given"), message
