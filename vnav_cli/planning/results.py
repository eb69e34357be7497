"""What a least-cost search found (Optimum per cost index, Optimization per plan), and what it
says when no candidate can be flown: the errors naming the --altitudes and --mach searched."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import VnavError
from vnav_cli.plan import FlightPlan
from vnav_cli.planning.candidates import (
    REASON_FIELD,
    REASON_IAS,
    REASON_LEVEL,
    REASON_MAX_ALTITUDE,
    REASON_MMO,
    REASON_PDB,
    REASON_VMO,
    Outcome,
    SearchGrid,
    eastbound,
    levels_ft,
)


@dataclass(frozen=True)
class Optimum:
    """The search's answer for one cost index."""

    cost_index_kg_h: float
    best: Outcome | None  # None: no candidate can be flown, or no cell of the grid
    best_result: FlightResult | None  # the best profile costed as `vnav cost` costs it
    given: FlightResult | VnavError  # the plan as given, at this cost index
    econ: dict[tuple[float, float], Outcome | None]  # best per (initial altitude, Mach)
    left_out: dict[str, int]  # reason -> how many candidates
    examples: dict[str, str]  # reason -> one engine message, where there is one
    n_candidates: int  # candidate profiles considered (costed or left out before)
    given_reason: str | None = None  # why the plan as given is itself left out, if it is

    @property
    def saving_kg(self) -> float | None:
        """The plan as given's cost less the optimum's."""
        if self.best_result is None or isinstance(self.given, VnavError):
            return None
        return self.given.totals.cost_kg - self.best_result.totals.cost_kg


@dataclass(frozen=True)
class Optimization:
    """The optimum of one plan at each cost index asked for, with what the search covered."""

    plan: FlightPlan
    grid: SearchGrid
    length_nm: float
    track_deg: float
    levels_ft: tuple[float, ...]
    optima: tuple[Optimum, ...]
    n_flights: int  # flights costed (each profile once across cost indexes)
    n_batches: int
    outcomes: tuple[Outcome, ...] = ()  # every profile costed, in the order costed

    def unflyable(self, pdb: Any = None) -> str | None:
        """`no candidate profile can be flown at CI ... kg/h (why)` for the first cost index
        at which none can (None: each has its optimum); with the plan's PDB, each reason that
        is one of the aircraft's limits gives the limit, and the PDB's failures give one
        engine message (`122 the PDB cannot fly it: the weight falls to ...`)."""
        op = self.unflown()
        if op is None:
            return None
        reasons = "; ".join(_reason_text(why, n, op, pdb) for why, n in op.left_out.items())
        return f"no candidate profile can be flown at CI {op.cost_index_kg_h:g} kg/h ({reasons})"

    def unflown(self) -> Optimum | None:
        """The first cost index's optimum that has none (None: each has its optimum)."""
        for op in self.optima:
            if op.best is None or op.best_result is None:
                return op
        return None


def _reason_text(why: str, n: int, op: Optimum, pdb: Any) -> str:
    """`11 Mach above VMO at this altitude (VMO 320 kt)`, `122 the PDB cannot fly it: ...`."""
    if (limit := _limit(why, pdb)) is not None:
        return f"{n} {why} ({limit})"
    if why in (REASON_PDB, REASON_FIELD) and op.examples.get(why):
        return f"{n} {why}: {op.examples[why]}"
    return f"{n} {why}"


def option_text(what: str, grid: SearchGrid) -> str:
    """The --altitudes or --mach option (`what`: "altitudes" or "machs") a grid was made of, as
    a message names it: `--altitudes FL290-FL410`, `--mach 0.78`."""
    if what == "altitudes":
        low, high = (f"FL{ft / 100.0:03.0f}" for ft in (grid.low_ft, grid.high_ft))
        return f"--altitudes {low}" + ("" if high == low else f"-{high}")
    low, high = (f"{m:g}" for m in (grid.machs[0], grid.machs[-1]))
    return f"--mach {low}" + ("" if high == low else f"-{high}")


def field_problem(plan: FlightPlan, route: Any) -> VnavError | None:
    """What keeps a plan through a weather field from being flown at all, whatever the
    profile (its file, the field's area or levels, the departure outside its times), as the
    plan's own error; None: nothing (or no field). Said before the search, so that it is not
    every candidate's `the PDB cannot fly it`."""
    if getattr(plan, "weather", None) is None:
        return None
    from vnav_cli.weather.along import uncovered_errors

    return uncovered_errors([plan], [route]).get(0)


def beyond_message(grid: SearchGrid, pdb: Any, track_deg: float) -> str | None:
    """The error when the aircraft cannot fly any candidate of the grid (beyond_aircraft),
    naming the options: `--altitudes FL450-FL500: every altitude is above ...: no candidate
    profile can be flown` (None: some candidate is left to cost)."""
    problems = beyond_aircraft(grid, pdb, track_deg)
    if not problems:
        return None
    said = "; ".join(f"{option_text(what, grid)}: {why}" for what, why in problems)
    return f"{said}: no candidate profile can be flown"


def unflyable_message(run: Optimization, pdb: Any = None) -> str | None:
    """The error when no candidate the search costed can be flown (Optimization.unflyable),
    naming the options it searched and what to do (None: each cost index has its optimum)."""
    unflyable = run.unflyable(pdb)
    if unflyable is None:
        return None
    options = f"{option_text('altitudes', run.grid)} {option_text('machs', run.grid)}"
    return f"{options}: {unflyable}; {unflyable_advice(run)}"


#: The reasons a candidate is left out before it is costed: the grid's own limits.
_BEFORE_COSTING = frozenset({REASON_MMO, REASON_VMO, REASON_MAX_ALTITUDE, REASON_LEVEL, REASON_IAS})


def unflyable_advice(run: Optimization, widen: str = "widen --altitudes or --mach") -> str:
    """What to do when no candidate can be flown: widen the grid, unless the plan as given
    cannot be flown either and every candidate costed (more than the plan's own profile) was
    one the engine could not fly (a weight that cannot carry the route's fuel: no altitude or
    Mach would help, as a rule). Candidates the grid's limits left out before costing (above
    VMO, say) leave the advice."""
    op = run.unflown()
    if op is None or not isinstance(op.given, VnavError):
        return widen
    costed = {why: n for why, n in op.left_out.items() if why not in _BEFORE_COSTING}
    # (the PDB's failures, or the field's: no altitude or Mach of a wider grid would help)
    if costed and set(costed) <= {REASON_PDB, REASON_FIELD} and sum(costed.values()) > 1:
        return "nor can the plan as given"
    return widen


def _limit(reason: str, pdb: Any) -> str | None:
    """The aircraft's limit behind a reason a candidate is left out (None: none, or no PDB)."""
    if pdb is None:
        return None
    info = pdb.aircraft
    if reason == REASON_MMO:
        return f"MMO M{float(info.mmo):g}"
    if reason == REASON_MAX_ALTITUDE:
        return f"{float(info.max_altitude_ft):,.0f} ft"
    if reason == REASON_VMO:
        return f"VMO {float(info.vmo_kt):g} kt"
    return None


def beyond_aircraft(grid: SearchGrid, pdb: Any, track_deg: float) -> list[tuple[str, str]]:
    """What rules out every candidate of the grid before any is costed, as (what of the grid:
    "altitudes" or "machs", why naming the limit): no level of the grid on the semicircular
    rule for the initial track, every level above the aircraft's maximum altitude, every Mach
    above its MMO (empty: some candidate is left to cost)."""
    info = pdb.aircraft
    out = []
    east = eastbound(track_deg)
    levels = levels_ft(grid, east)
    max_ft, mmo = float(info.max_altitude_ft), float(info.mmo)
    if not levels:
        way = "eastbound" if east else "westbound"
        out.append(
            ("altitudes", f"no semicircular flight level for the {way} initial track "
             f"({track_deg % 360.0:.0f} deg) in the range")
        )  # fmt: skip
    elif all(alt > max_ft + 1e-6 for alt in levels):
        out.append(
            ("altitudes", f"every altitude is above the {info.name}'s maximum altitude, "
             f"FL{max_ft / 100.0:03.0f} ({max_ft:,.0f} ft, max_altitude_ft of its PDB)")
        )  # fmt: skip
    if all(mach > mmo + 1e-9 for mach in grid.machs):
        out.append(
            ("machs", f"every Mach number is above the {info.name}'s MMO, M{mmo:g} (mmo of "
             "its PDB)")
        )  # fmt: skip
    return out
