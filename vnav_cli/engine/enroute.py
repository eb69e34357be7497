"""The en-route part after the TOC: cruise waypoint by waypoint and step climbs at Climb Mach
(method.md section 5 steps 6-7), flown once, far enough for every top of descent the closing
passes try, and cut at each of them (`Enroute.cut`). A lookup that fails in it fails the flight
only if the part that fails is flown before the TOD, as a flight that descends earlier never
meets it. One leg of cruise is vnav_cli/engine/cruise.py's.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.engine.bands import walk
from vnav_cli.engine.cruise import cruise_leg, log_legs
from vnav_cli.engine.log import Log, Rows
from vnav_cli.engine.run import Run
from vnav_cli.engine.schedule import Schedule
from vnav_cli.engine.state import FlightState, Status
from vnav_cli.speeds import cruise_ias_cap_kt
from vnav_cli.wind import ground_speed_kt


class Enroute:
    """The cruise and step climbs after the TOC, flown on demand and cut at any TOD."""

    def __init__(self, run: Run, toc: FlightState, active: np.ndarray) -> None:
        inp = run.inputs
        self._main = run
        # Its own status: an error met here counts only if the flight gets that far.
        self._run = run.with_status(Status(run.m))
        self._toc = toc
        self._state = toc
        self._active = active.copy()
        self._leg_start_nm = toc.distance_nm.copy()
        before_toc = inp.step_at_nm <= toc.distance_nm[:, None]
        self._next = np.sum(before_toc, axis=1)
        self._first_step = self._next.copy()  # the first step after the TOC
        # the waypoint grid's origin when each step climb began (to go back to if it is dropped)
        self._leg_before = np.zeros(inp.step_at_nm.shape)
        self._n_steps = np.full(run.m, inp.step_at_nm.shape[1])  # steps not dropped
        for i, j in zip(*np.nonzero(before_toc & active[:, None]), strict=True):
            run.status.warn(
                int(i),
                f"step climb at {inp.step_at_nm[i, j]:g} nm skipped: it is before the top of "
                f"climb ({toc.distance_nm[i]:.1f} nm)",
            )
        self._error_nm = np.full(run.m, np.inf)  # where a flight's en-route part fails
        self._log = Log()
        self._rows: Rows | None = None

    def _fly_to(self, target_nm: np.ndarray) -> None:
        """Fly on until every active flight is at or past target_nm (or has failed)."""
        run, inp = self._run, self._run.inputs
        n_steps = inp.step_at_nm.shape[1]
        rows = np.arange(run.m)
        max_alt = float(run.pdb.aircraft.max_altitude_ft)
        st = self._state
        # the speed flown changes only with the altitude, and so does the TAS with one deviation
        # per flight
        fixed_tas = inp.isa.constant
        mach, shown, schedule = self._speed(st, self._active)
        tas = (
            atm.mach_to_tas_kt(
                mach, st.altitude_ft, run.isa_at(st.distance_nm, st.altitude_ft, None)
            )
            if fixed_tas
            else None
        )
        masks: list[np.ndarray] = []
        legs: list[dict[str, np.ndarray]] = []
        speeds: list[tuple[np.ndarray, np.ndarray]] = []
        while True:
            need = self._active & run.status.alive & (st.distance_nm < target_nm)
            if not need.any():
                break
            if n_steps:
                has_step = self._next < self._n_steps
                nxt = np.minimum(self._next, n_steps - 1)
                next_at = np.where(has_step, inp.step_at_nm[rows, nxt], np.inf)
                due = need & has_step & (st.distance_nm >= next_at - 1e-9)
            else:
                next_at, due = inp.length_nm, None
            if due is not None and due.any():
                log_legs(self._log, masks, legs, speeds)
                masks, legs, speeds = [], [], []
                target_alt = np.minimum(inp.step_altitude_ft[rows, nxt], max_alt)
                failures = run.status.n_failed
                st = step_climb(run, st, target_alt, due, self._log, self._next.copy())
                if run.status.n_failed != failures:  # the step climb went wrong
                    failed = due & ~run.status.alive
                    self._error_nm = np.where(failed, st.distance_nm, self._error_nm)
                self._leg_before[rows[due], nxt[due]] = self._leg_start_nm[due]
                self._next = np.where(due, self._next + 1, self._next)
                self._leg_start_nm = np.where(due, st.distance_nm, self._leg_start_nm)
                new_mach, new_shown, new_schedule = self._speed(st, due)
                mach = np.where(due, new_mach, mach)
                shown = np.where(due, new_shown, shown)
                schedule = np.where(due, new_schedule, schedule)
                if tas is not None:
                    tas = np.where(
                        due,
                        atm.mach_to_tas_kt(
                            mach, st.altitude_ft, run.isa_at(st.distance_nm, st.altitude_ft, None)
                        ),
                        tas,
                    )
                leg = need & ~due
            else:
                leg = need
            if leg.any():
                n_before = len(masks)
                st = self._legs(st, leg, next_at, mach, tas, masks, legs)
                speeds.extend([(shown, schedule)] * (len(masks) - n_before))
            self._state = st
        log_legs(self._log, masks, legs, speeds)
        self._rows = None

    def _speed(
        self, st: FlightState, mask: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Run.cruise_speed at the flights' altitudes; a Mach below the cruise table fails the
        flights in mask from here on."""
        run = self._run
        speed = run.cruise_speed(st.altitude_ft)
        failures = run.status.n_failed
        run.check_cruise_grid(speed[0], st.altitude_ft, mask & run.status.alive)
        if run.status.n_failed != failures:
            failed = mask & ~run.status.alive
            self._error_nm = np.where(failed, st.distance_nm, self._error_nm)
        return speed

    def _legs(
        self,
        st: FlightState,
        leg: np.ndarray,
        next_at: np.ndarray,
        mach: np.ndarray,
        tas: np.ndarray | None,
        masks: list[np.ndarray],
        legs: list[dict[str, np.ndarray]],
    ) -> FlightState:
        """Cruise the flights in `leg` waypoint by waypoint up to their next step climb or the
        route's end. Waypoints are equidistant from where this run of cruise started (the TOC
        or the end of a step climb); the leg before a step climb is whatever remains. Which
        legs a flight flies does not depend on its weight, so they are laid out first."""
        run, inp = self._run, self._run.inputs
        spacing, start = inp.spacing_nm, self._leg_start_nm
        d = st.distance_nm
        stop_nm = np.minimum(next_at, inp.length_nm)
        # Past the route's end (a step climb can end there), one leg at a time: only for the
        # TOD search.
        beyond = leg & (d >= stop_nm - 1e-9)
        k0 = np.floor((d - start) / spacing + 1e-9)  # the last waypoint at or before d
        n_legs = np.where(leg & ~beyond, np.ceil((stop_nm - d) / spacing) + 1.0, 0.0)
        j = np.arange(int(np.max(n_legs, initial=0.0)) + 1, dtype=np.float64)[:, None]
        ends = np.minimum(start + (k0 + j + 1.0) * spacing, stop_nm)
        starts = np.concatenate([d[None, :], ends[:-1]])
        valid = leg & ~beyond & (starts < stop_nm - 1e-9)
        ends = np.where(beyond, d + spacing, ends)
        valid[0] |= beyond
        status = run.status
        flow = gs = None  # the previous leg's fuel flow (the first leg of a run looks its own
        # up) and ground speed
        table = run.pdb.cruise_mach  # its axes: Mach, weight, ISA, altitude
        placed = None  # a single flight takes the scalar kernel, which needs no placing
        if run.m > 1:
            isa = table.place(2, inp.isa.isa_dev_c[:, 0]) if inp.isa.constant else None
            placed = (table.place(0, mach), isa, table.place(3, st.altitude_ft))
        # A wind the same everywhere (WindSampler.uniform): the ground speed of every leg is
        # known before they are flown (else leg by leg, in cruise_leg, which also fails a
        # flight the wind leaves no ground speed).
        legs_gs_kt = None
        if tas is not None and not inp.wind.calm and inp.wind.uniform:
            legs_gs_kt = ground_speed_kt(tas, inp.wind.along_kt, 0.0)
            if not (legs_gs_kt > 0.0).all():
                legs_gs_kt = None
        # A flight alone in still air with one deviation: the same loop on Python floats (the
        # same IEEE doubles as a batch's arrays, and so the same figures), at a fraction of the
        # cost of arrays of one.
        alone = run.in_floats
        legs_end: Any = ends
        mach_of: Any = mach
        tas_of: Any = tas
        if alone:
            st = _alone_in_numbers(st)
            legs_end, mach_of = ends[:, 0].tolist(), float(mach[0])
            tas_of = None if tas is None else float(tas[0])
        for k in range(int(np.count_nonzero(valid.any(axis=1)))):
            # (with no flight failed, every flight is alive: row k of valid has one at least)
            v = valid[k]
            if status.n_failed:
                v = v & status.alive
                if not v.any():
                    break
            failures = status.n_failed
            cols, st = cruise_leg(
                run, st, legs_end[k], v, mach_of, tas_of, flow, placed, gs, legs_gs_kt
            )
            flow, gs = cols.pop("flow"), cols.pop("gs")
            masks.append(v)
            legs.append(cols)
            if status.n_failed != failures:  # where this flight's en-route part went wrong
                failed = v & ~status.alive
                self._error_nm = np.where(failed, cols["end_nm"], self._error_nm)
        return _alone_in_arrays(st) if alone else st

    def drop_steps(self, mask: np.ndarray, from_step: np.ndarray) -> None:
        """Leave out step climbs `from_step` on, for the flights in mask: they cruise on at the
        altitude before it, from where it began."""
        rows = self._rows if self._rows is not None else self._log.rows()
        flight, step = rows["flight"], rows["step"]
        at = np.full(self._main.m, len(rows))
        hit = mask[flight] & (step == from_step[flight])
        np.minimum.at(at, flight[hit], np.flatnonzero(hit))
        drop = mask & (at < len(rows))
        if not drop.any():
            return
        keep = ~drop[flight] | (np.arange(len(rows)) < at[flight])
        p = np.minimum(at, len(rows) - 1)
        timed = self._toc.elapsed_s is not None
        back = FlightState(
            rows["start_nm"][p],
            rows["start_alt"][p],
            rows["start_w"][p],
            rows["start_s"][p] if timed else None,
        )
        self._state = self._state.where(drop, back)
        idx = np.flatnonzero(drop)
        self._leg_start_nm[idx] = self._leg_before[idx, from_step[idx]]
        self._next[idx] = self._n_steps[idx] = from_step[idx]
        for i in np.flatnonzero(drop & (self._error_nm >= back.distance_nm)):
            self._run.status.alive[i] = True  # what went wrong after the step is undone
            self._run.status.errors[i] = None
            self._error_nm[i] = np.inf
        self._log = Log()
        self._rows = rows.select(keep)
        self._log.add_rows(self._rows)

    def cut(
        self, tod_nm: np.ndarray, mask: np.ndarray, log: Log, status: Status
    ) -> tuple[FlightState, np.ndarray]:
        """The en-route part up to each flight's TOD (mask), appended to log; the TOD states,
        and how many step climbs (counted from the plan's first) each flight flew before it.

        A step climb that would not end before the TOD is left out, and the cruise goes on at
        the altitude before it. Flights outside mask stay at the TOC. What goes wrong before
        the TOD fails the flight in `status` (the pass's own).
        """
        self._fly_to(np.where(mask, tod_nm, -np.inf))
        # (a part that went wrong counts when the flight flies all of it before the TOD; a leg
        # the TOD cuts is flown again, as far as the TOD, under `status`)
        for i in np.flatnonzero(mask & (tod_nm >= self._error_nm - 1e-9)):
            status.fail(int(i), self._run.status.errors[i])  # type: ignore[arg-type]
        if self._rows is None:
            self._rows = self._log.rows()
        start = self._toc
        rows = self._rows
        flown = self._first_step.copy()
        if len(rows):
            flight, step = rows["flight"], rows["step"]
            flights = np.arange(self._main.m)
            first = np.searchsorted(flight, flights, side="left")
            last = np.searchsorted(flight, flights, side="right")
            included = rows["end_nm"] <= tod_nm[flight] + 1e-9
            cut = first + np.bincount(flight[included], minlength=self._main.m)
            has_cut = mask & (cut < last)
            r = np.minimum(cut, len(rows) - 1)
            # a step climb cut short is dropped whole: back to the first row of that step
            r = np.where(has_cut & (step[r] >= 0), _first_of_run(flight, step)[r], r)
            keep_to = np.where(has_cut, r, np.where(mask, last, first))
            kept = np.arange(len(rows)) < keep_to[flight]
            log.add_kept(rows, kept)
            steps = kept & (step >= 0)
            np.maximum.at(flown, flight[steps], step[steps] + 1)
            timed = self._toc.elapsed_s is not None
            at_cut = FlightState(
                rows["start_nm"][r],
                rows["start_alt"][r],
                rows["start_w"][r],
                rows["start_s"][r] if timed else None,
            )
            lr = np.maximum(last - 1, 0)
            end_w = rows["start_w"][lr] - rows["fuel"][lr]
            at_end = FlightState(
                rows["end_nm"][lr],
                rows["end_alt"][lr],
                end_w,
                rows["start_s"][lr] + rows["time"][lr] if timed else None,
            )
            start = start.where(mask & (last > first), at_end.where(has_cut, at_cut))
        partial = mask & (tod_nm > start.distance_nm + 1e-9)
        if not partial.any():
            return start, flown
        end_nm = np.where(partial, tod_nm, start.distance_nm)
        run = self._main.with_status(status)
        mach, shown, schedule = run.cruise_speed(start.altitude_ft)
        run.check_cruise_grid(mach, start.altitude_ft, partial)
        cols, end = cruise_leg(run, start, end_nm, partial, mach)
        del cols["flow"], cols["gs"]
        log_legs(log, [partial], [cols], [(shown, schedule)])
        return end, flown


def step_climb(
    run: Run,
    st: FlightState,
    target_ft: np.ndarray,
    due: np.ndarray,
    log: Log,
    step: np.ndarray | int = -1,
) -> FlightState:
    """A step climb of the flights in `due` at the climb schedule: the IAS a cruise holds there
    (the climb IAS, capped by VMO) up to its crossover with the climb Mach, then the climb
    Mach; its rows carry the step's number (`step`)."""
    inp = run.inputs
    vmo_kt = float(run.pdb.aircraft.vmo_kt)
    ias = cruise_ias_cap_kt(inp.climb_ias_kt, inp.low_climb_ias_kt, vmo_kt, st.altitude_ft)
    crossover_ft = run.crossover_ft(ias, inp.climb_mach, due)
    below = due & (st.altitude_ft < crossover_ft)
    to_ft = np.minimum(crossover_ft, target_ft)
    st = walk(run, run.pdb.climb_ias, "step_climb", Schedule.IAS, ias, st, to_ft, below, log, step)
    mach = inp.climb_mach
    return walk(
        run, run.pdb.climb_mach, "step_climb", Schedule.MACH, mach, st, target_ft, due, log, step
    )


def _first_of_run(flight: np.ndarray, step: np.ndarray) -> np.ndarray:
    """For every row, the index of the first row of its run of equal (flight, step)."""
    n = len(flight)
    if n == 0:
        return np.zeros(0, dtype=np.intp)
    starts = np.ones(n, dtype=bool)
    starts[1:] = (flight[1:] != flight[:-1]) | (step[1:] != step[:-1])
    return np.maximum.accumulate(np.where(starts, np.arange(n), 0))


def _alone_in_numbers(st: FlightState) -> FlightState:
    """A flight alone's state (arrays of one, no clock) as Python floats (Enroute._legs)."""
    numbers: Any = (float(st.distance_nm[0]), float(st.altitude_ft[0]), float(st.weight_kg[0]))
    return FlightState(*numbers)


def _alone_in_arrays(st: FlightState) -> FlightState:
    """_alone_in_numbers undone: arrays of one."""
    numbers: Any = (st.distance_nm, st.altitude_ft, st.weight_kg)
    return FlightState(*(np.array([x], dtype=np.float64) for x in numbers))
