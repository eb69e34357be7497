"""A flight at one cruise altitude: climb, first TOD estimate, and the passes that close on the
destination (method.md section 5 steps 5 and 9), on arrays of flights.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from vnav_cli.engine.assemble import with_times
from vnav_cli.engine.climb import climb
from vnav_cli.engine.cruise import cruise_leg
from vnav_cli.engine.descent import descend
from vnav_cli.engine.enroute import Enroute, step_climb
from vnav_cli.engine.log import Discard, Kept, Log, Rows
from vnav_cli.engine.run import BAND_FT, START_ALTITUDE_FT, Run
from vnav_cli.engine.state import FlightState, Status
from vnav_cli.errors import VnavError

MAX_TOD_ITERATIONS = 30
#: A route whose climb and estimated descent need up to this much more than its length (nm)
#: is tried at the altitude all the same: the estimate is off by 0.1-0.5 nm (more along an ISA
#: profile or in a wind), and a route it wrongly judged too short would be flown lower. One
#: that does not fit ends its first pass with no room (a TOD at the TOC), as before.
FIT_SLACK_NM = 1.0
#: A rough descent gradient (nm per 1,000 ft): the first guess of the cruise length, of where a
#: descent is flown and of which step climbs end before it.
_DESCENT_NM_PER_1000_FT = 3.2
#: A rough step climb length (nm per 1,000 ft), only to guess which steps end before the TOD
#: (a heavy aircraft near its ceiling climbs a 2,000 ft step at 500-1,000 ft/min: 15-30 nm).
_STEP_CLIMB_NM_PER_1000_FT = 10.0
#: How the descent's length grows with the TOD weight, d ln(distance) / d ln(weight): 0.18 to
#: 0.56 over the batch benchmark's flights of the shipped PDBs (A320, A333, B738, E190), median
#: 0.37. Only for the first TOD estimate, which the closing passes correct.
_DESCENT_WEIGHT_ELASTICITY = 0.37


@dataclass
class Attempt:
    """What flying at one cruise altitude gave, per flight.

    `fits`: the climb and the estimated descent fit in the route; `closed`: a closing pass
    ended within the tolerance (its rows are in `rows`); `no_room`: even a TOD at the TOC ends
    past the destination. A flight that is none of these has failed (run.status says why).
    """

    climb_rows: Rows  # in flown order, not grouped by flight
    #: climb, cruise and descent rows, of which those of the closed flights' closing passes
    #: are kept (in flown order; log.gather_kept selects them once, at the end)
    parts: list[Kept]
    fits: np.ndarray
    closed: np.ndarray
    no_room: np.ndarray
    needed_nm: np.ndarray  # climb + estimated descent distance
    enroute_warnings: list[Sequence[str]]  # of the en-route part (step climbs before TOC)


def fly(run: Run) -> Attempt:
    """Cost every flight at its input cruise altitude."""
    inp = run.inputs
    climb_log = Log()
    toc = climb(run, inp.cruise_altitude_ft, climb_log)
    # (timed once: its warnings read the times; in flown order, as the final gather regroups)
    climb_rows = with_times(climb_log.rows(grouped=False))
    # The first TOD: a descent from an estimated TOD weight and altitude (after the step climbs
    # that seem to be flown), as much as the route leaves after it. Only a guess of where the
    # TOD lies: what goes wrong in it (a weight below the OEW from a floored estimate) is found,
    # at its real place, by the descents that close the flight.
    flown = _steps_before_descent(run, toc)
    est = _estimate_descent(run, toc, flown)
    # Does the route fit this cruise altitude: the climb and the descent from it fit in it, to
    # within FIT_SLACK_NM (the closing passes decide a route that fits only as estimated). A
    # descent from a step's altitude is longer: a route that fits it fits the TOC altitude's.
    needed = toc.distance_nm + est.descent_nm
    room_nm = inp.length_nm + FIT_SLACK_NM
    recheck = flown.any(axis=1) & ~(needed <= room_nm)
    if recheck.any():
        from_toc = _estimate_descent(run, toc, np.zeros_like(flown), recheck)
        needed = np.where(recheck, toc.distance_nm + from_toc.descent_nm, needed)
    fits = run.status.alive & (needed <= room_nm)
    before = list(run.status.warnings)  # (Status.warn makes a new list: these stay as they are)
    enroute = Enroute(run, toc, fits)
    enroute_warnings = [w[len(b) :] for w, b in zip(run.status.warnings, before, strict=True)]
    closed, no_room, passes = _close(run, enroute, toc, est.corrected_nm(), fits)
    return Attempt(
        climb_rows,
        [Kept(climb_rows, closed[climb_rows["flight"]]), *passes],
        fits,
        closed,
        no_room,
        needed,
        enroute_warnings,
    )


def _steps_before_descent(run: Run, toc: FlightState) -> np.ndarray:
    """Which step climbs (flights x steps) seem to be flown: those after the TOC that leave
    room for a rough step climb and a rough descent from its altitude after them."""
    inp = run.inputs
    step_ft = _step_ft(run)
    below_ft = np.concatenate([toc.altitude_ft[:, None], step_ft[:, :-1]], axis=1)
    climb_nm = np.maximum(step_ft - below_ft, 0.0) / BAND_FT * _STEP_CLIMB_NM_PER_1000_FT
    room_nm = inp.length_nm[:, None] - _rough_descent_nm(step_ft)
    after_toc = inp.step_at_nm > toc.distance_nm[:, None]
    ends_in_time = inp.step_at_nm + climb_nm < room_nm
    # (in order, as the engine flies them: none after the first that does not end in time)
    return after_toc & np.logical_and.accumulate(ends_in_time | ~after_toc, axis=1)


def _step_ft(run: Run) -> np.ndarray:
    """The altitude each step climb climbs to (flights x steps): never above the maximum."""
    return np.minimum(run.inputs.step_altitude_ft, float(run.pdb.aircraft.max_altitude_ft))


def _rough_descent_nm(altitude_ft: np.ndarray) -> np.ndarray:
    return (altitude_ft - START_ALTITUDE_FT) / BAND_FT * _DESCENT_NM_PER_1000_FT


@dataclass
class _Estimate:
    """A first descent, from an estimated TOD weight: where a rough descent begins."""

    descent_nm: np.ndarray
    rough_nm: np.ndarray  # the rough descent the weight was estimated for
    tod_kg: np.ndarray
    kg_per_nm: np.ndarray  # fuel per ground nm as the cruise ends (its last piece's flow / GS)

    def corrected_nm(self) -> np.ndarray:
        """The descent corrected for the weight it really begins at: the cruise ends where this
        descent begins, not where the rough one did, and the descent's length follows the
        weight by its elasticity. The first closing pass then ends within the tolerance for
        nearly every flight (half of them without the correction)."""
        again_kg = self.tod_kg + self.kg_per_nm * (self.descent_nm - self.rough_nm)
        return self.descent_nm * (1.0 + _DESCENT_WEIGHT_ELASTICITY * (again_kg / self.tod_kg - 1.0))


def _estimate_descent(
    run: Run, toc: FlightState, flown: np.ndarray, mask: np.ndarray | None = None
) -> _Estimate:
    """A descent from the TOC altitude, or from the highest step in flown, at the weight estimated
    for a rough descent from there (the flights in mask; by default all alive ones)."""
    inp, m = run.inputs, run.m
    active = run.status.alive.copy() if mask is None else run.status.alive & mask
    top_ft = toc.altitude_ft
    if flown.any():
        top_ft = np.maximum(top_ft, np.where(flown, _step_ft(run), -np.inf).max(axis=1))
    rough_nm = _rough_descent_nm(top_ft)
    # In still air and one ISA deviation the descent starts anywhere (at 0); in a wind or an
    # ISA that changes along the route, about where it is flown.
    from_nm = np.zeros(m)
    if not (inp.wind.calm and inp.isa.constant):
        placed = inp.wind.windy | inp.isa.varies
        from_nm = np.where(placed, np.clip(inp.length_nm - rough_nm, 0.0, None), 0.0)
    at_tod, kg_per_nm = _estimate_tod(run, toc, flown, inp.length_nm - rough_nm)
    start = FlightState(from_nm, top_ft, at_tod.weight_kg, at_tod.elapsed_s)
    end = descend(run.with_status(Status(m)), start, active, Discard())
    return _Estimate(end.distance_nm - from_nm, rough_nm, at_tod.weight_kg, kg_per_nm)


def _estimate_tod(
    run: Run, toc: FlightState, flown: np.ndarray, tod_nm: np.ndarray
) -> tuple[FlightState, np.ndarray]:
    """A guess of the state at a TOD at tod_nm (its weight, and through a field its time), and
    the fuel per ground nm as the cruise ends: from the TOC a cruise at the TOC altitude and,
    after each step climb in flown, at the step's, each at the flow of its mid-point weight."""
    alive = run.status.alive
    # a guess: what goes wrong in it is found, at its real place, by the cruise and descents
    run = run.with_status(Status(run.m))
    st = toc
    step_ft = _step_ft(run)
    for j in np.flatnonzero(flown.any(axis=0)):
        due = flown[:, j]
        at_nm = np.maximum(run.inputs.step_at_nm[:, j], st.distance_nm)
        st, _kg_per_nm = _cruise_estimate(run, alive & due, st, at_nm)
        st = step_climb(run, st, step_ft[:, j], due, Discard())
    return _cruise_estimate(run, alive, st, tod_nm)


#: In a wind or an ISA that change along the route, the cruise of a TOD estimate is taken in
#: pieces of at most this length (nm), each at the wind and deviation of its mid-point.
_ESTIMATE_PIECE_NM = 250.0


def _cruise_estimate(
    run: Run, mask: np.ndarray, st: FlightState, to_nm: np.ndarray
) -> tuple[FlightState, np.ndarray]:
    """A cruise of the flights in mask from st to to_nm at st's altitude (_cruise_piece), in
    pieces where the wind or the ISA deviation changes along the route, and the fuel of its
    end, per ground nm. The others stay at st."""
    inp = run.inputs
    if inp.wind.uniform and inp.isa.constant:
        return _cruise_piece(run, mask, st, to_nm)[:2]
    varies = inp.wind.varies | inp.isa.varies
    if not varies.any():
        return _cruise_piece(run, mask, st, to_nm)[:2]
    from_nm = st.distance_nm
    length_nm = np.where(mask, np.maximum(to_nm - from_nm, 0.0), 0.0)
    n = np.where(varies, np.maximum(np.ceil(length_nm / _ESTIMATE_PIECE_NM), 1.0), 1.0)
    kg_per_nm = np.zeros(run.m)
    gs_kt = None  # the piece before's ground speed (through a field, it places the mid-time)
    for k in range(int(n.max(initial=1.0))):
        go = mask & (k < n)
        end_nm = np.where(k + 1 >= n, to_nm, from_nm + length_nm * ((k + 1) / n))
        st, last, gs_kt = _cruise_piece(run, go, st, end_nm, gs_kt)
        kg_per_nm = np.where(go, last, kg_per_nm)
    return st, kg_per_nm


def _cruise_piece(
    run: Run,
    mask: np.ndarray,
    st: FlightState,
    to_nm: np.ndarray,
    gs_estimate_kt: np.ndarray | None = None,
) -> tuple[FlightState, np.ndarray, np.ndarray]:
    """A cruise of the flights in mask from st to to_nm at st's altitude as one cruise leg
    (cruise.cruise_leg: the flow at its mid-point weight, the ISA deviation and wind there;
    gs_estimate_kt as cruise_leg's), its weight held at the PDB's lowest, its fuel per ground
    nm and its ground speed. The others stay at st (their to_nm may be +inf). run's status is
    the estimate's own: what fails in it is ignored."""
    mach, _shown, _schedule = run.cruise_speed(st.altitude_ft)
    cruising = mask & (to_nm > st.distance_nm)
    end_nm = np.where(cruising, to_nm, st.distance_nm)
    if gs_estimate_kt is not None:  # (a flight the piece before left no ground speed has
        # failed there; 1 kt only keeps its mid-time finite, as the estimate ignores it)
        gs_estimate_kt = np.where(gs_estimate_kt > 0.0, gs_estimate_kt, 1.0)
    cols, end = cruise_leg(run, st, end_nm, cruising, mach, gs_estimate_kt=gs_estimate_kt)
    floor_kg = max(run.oew_kg, float(run.pdb.cruise_mach.bounds("weight_kg")[0]))
    weight_kg = np.where(cruising, np.maximum(end.weight_kg, floor_kg), st.weight_kg)
    at_end = FlightState(end.distance_nm, st.altitude_ft, weight_kg, end.elapsed_s)
    return at_end, np.where(cruising, cols["flow"] / cols["gs"], 0.0), cols["gs"]


def _close(
    run: Run, enroute: Enroute, toc: FlightState, estimate_nm: np.ndarray, active: np.ndarray
) -> tuple[np.ndarray, np.ndarray, list[Kept]]:
    """Move each TOD until its descent ends within the tolerance short of the destination.

    The descent is recomputed from each new TOD weight and altitude (method.md 5.9). The target
    is the middle of the tolerance window. From the corrected first estimate (_Estimate) the
    first pass closes nearly every flight; a step climb the TOD moves across takes more.
    """
    inp, status = run.inputs, run.status
    tol, length = inp.tolerance_nm, inp.length_nm
    tod = np.maximum(length - estimate_nm - 0.5 * tol, toc.distance_nm)
    open_ = active & status.alive
    closed = np.zeros(run.m, dtype=bool)
    no_room = np.zeros(run.m, dtype=bool)
    kept: list[Kept] = []
    last_flown = np.full(run.m, -1)
    pending: list[VnavError | None] = [None] * run.m  # what went wrong in a flight's last pass
    last_error = np.zeros(run.m)
    for _ in range(MAX_TOD_ITERATIONS):
        if not open_.any():
            break
        log = Log()
        # What goes wrong in a pass (a weight below the OEW past a TOD placed too late)
        # fails the flight only if that pass is the one that closes it.
        this_pass = run.with_status(Status(run.m))
        cruising = open_ & (tod > toc.distance_nm + 1e-9)
        cut_state, flown = enroute.cut(tod, cruising, log, this_pass.status)
        tod_state = toc.where(cruising, cut_state)
        end = descend(this_pass, tod_state, open_, log)
        error_nm = end.distance_nm - length  # > 0: past the destination
        ok = open_ & status.alive & (error_nm >= -tol) & (error_nm <= 1e-6)
        went_wrong = open_ & ~this_pass.status.alive
        for i in np.flatnonzero(went_wrong):
            pending[i] = this_pass.status.errors[i]
            if ok[i]:
                status.fail(int(i), pending[i])  # type: ignore[arg-type]
        ok &= ~went_wrong
        for i in np.flatnonzero(open_ & ~went_wrong):
            pending[i] = None
        past = open_ & status.alive & ~ok & (error_nm > 1e-6)
        stuck = past & (tod_state.distance_nm <= toc.distance_nm + 1e-9)
        if ok.any():
            kept.extend(log.kept(ok))
        closed |= ok
        no_room |= stuck
        open_ &= status.alive & ~ok & ~stuck
        # A step climb so near the TOD that with it the descent ends past the destination
        # and without it short of it: no TOD closes around it, so it is left out (and warned
        # about as skipped) rather than flown one pass and dropped the next.
        short = error_nm < -tol
        toggles = (
            open_
            & (last_flown >= 0)
            & (
                ((flown > last_flown) & past & (last_error < -tol))
                | ((flown < last_flown) & short & (last_error > 1e-6))
            )
        )
        if toggles.any():
            enroute.drop_steps(toggles, np.minimum(flown, last_flown))
        last_flown = np.where(open_, flown, last_flown)
        last_error = np.where(open_, error_nm, last_error)
        tod = np.where(
            open_, np.maximum(tod_state.distance_nm - error_nm - 0.5 * tol, toc.distance_nm), tod
        )
    for i in np.flatnonzero(open_ & status.alive):
        status.fail(
            int(i),
            pending[i]
            or VnavError(
                f"{inp.plans[i].source}: the top-of-descent iteration did not close on the "
                f"destination within {tol[i]:g} nm after {MAX_TOD_ITERATIONS} passes"
            ),
        )
    return closed, no_room, kept
