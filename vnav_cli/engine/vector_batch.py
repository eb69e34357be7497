"""The vectorised costing method itself: the state arrays of a batch of flights and every phase
on them (see vnav_cli.engine.vector, whose cost_many is the entry point)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.engine.climb import SPEED_LIMIT_ALTITUDE_FT, START_ALTITUDE_FT
from vnav_cli.engine.context import ALT_EPS_FT, BAND_FT, MIN_USEFUL_ROC_FPM
from vnav_cli.engine.result import FlightResult
from vnav_cli.engine.vector_result import assemble, phase_positions
from vnav_cli.errors import VnavError
from vnav_cli.pdb.table import Table

_DESCENT_NM_PER_1000_FT = 3.2  # as in engine.flight: only places the first TOD guess
#: TOD passes done on arrays; the rare flight still open after them is finished by the scalar
#: engine (which goes on to MAX_TOD_ITERATIONS), so that one flight never holds up a batch.
VECTOR_TOD_ITERATIONS = 8


@dataclass
class _PhaseAcc:
    """Per-phase accumulators over the flights of a batch."""

    m: int
    present: np.ndarray = field(init=False)
    values: dict[str, np.ndarray] = field(init=False)

    def __post_init__(self) -> None:
        self.present = np.zeros(self.m, dtype=bool)
        names = (
            "start_nm",
            "end_nm",
            "start_alt",
            "end_alt",
            "start_tas",
            "end_tas",
            "start_w",
            "end_w",
            "fuel",
            "time",
            "nseg",
        )
        self.values = {k: np.zeros(self.m) for k in names}

    def add(
        self,
        mask: np.ndarray,
        start: dict[str, np.ndarray],
        end: dict[str, np.ndarray],
        fuel: np.ndarray,
        time_s: np.ndarray,
    ) -> None:
        """Append one segment to the flights in `mask`."""
        v = self.values
        first = mask & ~self.present
        for k in ("start_nm", "start_alt", "start_tas", "start_w"):
            v[k] = np.where(first, start[k], v[k])
        for k in ("end_nm", "end_alt", "end_tas", "end_w"):
            v[k] = np.where(mask, end[k], v[k])
        v["fuel"] = np.where(mask, v["fuel"] + fuel, v["fuel"])
        v["time"] = np.where(mask, v["time"] + time_s, v["time"])
        v["nseg"] = np.where(mask, v["nseg"] + 1, v["nseg"])
        self.present |= mask


class _Batch:
    """The flights of one vectorised run and their state arrays."""

    def __init__(self, pdb: Any, plans: list[Any], routes: list[Any]) -> None:
        self.pdb, self.plans, self.routes = pdb, plans, routes
        m = self.m = len(plans)

        def arr(attr: str) -> np.ndarray:
            return np.array([float(getattr(p, attr)) for p in plans])

        self.w0 = arr("weight_kg")
        self.cruise_alt = arr("cruise_altitude_ft")
        self.climb_ias, self.climb_mach = arr("climb_ias_kt"), arr("climb_mach")
        self.cruise_mach = arr("cruise_mach")
        self.descent_mach, self.descent_ias = arr("descent_mach"), arr("descent_ias_kt")
        self.low_climb = np.minimum(arr("low_ias_kt"), self.climb_ias)
        self.low_descent = np.minimum(arr("low_ias_kt"), self.descent_ias)
        self.isa = np.array([float(p.isa_dev_at(0.0)) for p in plans])
        self.spacing, self.tol = arr("waypoint_spacing_nm"), arr("tolerance_nm")
        self.ci = arr("cost_index_kg_h")
        self.length = np.array([float(r.length_nm) for r in routes])
        self.bad = np.zeros(m, dtype=bool)  # flights handed to the scalar engine
        self.short = np.zeros(m, dtype=bool)
        self.bad_other = np.zeros(m, dtype=bool)
        self.warnings: list[list[str]] = [[] for _ in range(m)]

    # --- lookups that flag instead of raising ---------------------------------------------

    def lookup(self, table: Table, coords: list[np.ndarray], mask: np.ndarray) -> tuple[Any, ...]:
        """Every output for every flight; a flight in `mask` outside the grid becomes bad."""
        full = [np.broadcast_to(np.asarray(x, dtype=float), (self.m,)) for x in coords]
        values, outside = table.lookup_all_masked(*full)
        self.bad |= mask & outside
        return values

    def speed_change(
        self,
        table: Table,
        w: np.ndarray,
        ias: np.ndarray,
        alt: float,
        delta: np.ndarray,
        mask: np.ndarray,
    ) -> tuple[Any, ...]:
        coords = [w, ias, np.full(self.m, alt), delta]
        if table.has_axis("isa_dev_c"):
            coords.append(self.isa)
        return self.lookup(table, coords, mask)

    def crossover(self, ias_kt: np.ndarray, mach: np.ndarray) -> np.ndarray:
        """Crossover altitudes; a flight whose pair has none in the atmosphere becomes bad."""
        try:
            return np.asarray(atm.crossover_altitude_ft(ias_kt, mach), dtype=float)
        except VnavError:
            out = np.full(self.m, SPEED_LIMIT_ALTITUDE_FT)
            for i in range(self.m):
                try:
                    out[i] = atm.crossover_altitude_ft(float(ias_kt[i]), float(mach[i]))
                except VnavError:
                    self.bad[i] = True
            return out

    # --- the band walker (engine.context.walk_bands on arrays) ---------------------------

    def walk(
        self,
        table: Table,
        acc: _PhaseAcc,
        schedule: str,
        speed: np.ndarray,
        st: dict[str, np.ndarray],
        to_alt: np.ndarray,
        active: np.ndarray,
        label: str,
        run: dict[str, np.ndarray],
    ) -> None:
        """Climb or descend every active flight to `to_alt`, band by band, in place."""
        to_tas = atm.ias_to_tas_kt if schedule == "ias" else atm.mach_to_tas_kt
        climbing = to_alt > st["alt"]
        isa = self.isa
        start_tas = to_tas(speed, st["alt"], isa)
        while True:
            alt = st["alt"]
            need = active & np.where(climbing, to_alt - alt > ALT_EPS_FT, alt - to_alt > ALT_EPS_FT)
            if not need.any():
                break
            lower = np.where(
                climbing,
                np.floor(alt / BAND_FT + 1e-9) * BAND_FT,
                np.ceil(alt / BAND_FT - 1e-9) * BAND_FT - BAND_FT,
            )
            end_alt = np.where(
                climbing, np.minimum(lower + BAND_FT, to_alt), np.maximum(lower, to_alt)
            )
            end_alt = np.where(need, end_alt, alt)
            fraction = np.abs(end_alt - alt) / BAND_FT
            fuel, dist = self.lookup(table, [speed, st["w"], isa, lower], need)
            fuel = np.where(need, fuel * fraction, 0.0)
            dist = np.where(need, dist * fraction, 0.0)
            mid_tas = to_tas(speed, 0.5 * (alt + end_alt), isa)
            time_s = np.where(need, dist / mid_tas * 3600.0, 0.0)
            end_tas = to_tas(speed, end_alt, isa)
            if climbing.any():
                self._warn_slow(
                    label, need & climbing & (time_s > 0.0), lower, alt, end_alt, time_s, st["w"]
                )
            start = {
                "start_nm": st["d"],
                "start_alt": alt,
                "start_tas": start_tas,
                "start_w": st["w"],
            }
            new_d = st["d"] + dist
            new_w = st["w"] - fuel
            end = {"end_nm": new_d, "end_alt": end_alt, "end_tas": end_tas, "end_w": new_w}
            acc.add(need, start, end, fuel, time_s)
            run["fuel"] = np.where(need, run["fuel"] + fuel, run["fuel"])
            run["time"] = np.where(need, run["time"] + time_s, run["time"])
            st["d"] = np.where(need, new_d, st["d"])
            st["w"] = np.where(need, new_w, st["w"])
            st["alt"] = np.where(need, end_alt, alt)
            start_tas = np.where(need, end_tas, start_tas)
        st["alt"] = np.where(active, to_alt, st["alt"])

    def _warn_slow(
        self,
        label: str,
        mask: np.ndarray,
        lower: np.ndarray,
        alt: np.ndarray,
        end_alt: np.ndarray,
        time_s: np.ndarray,
        w: np.ndarray,
    ) -> None:
        """The scalar engine's warning for a climb band slower than 300 ft/min."""
        with np.errstate(divide="ignore", invalid="ignore"):
            roc = (end_alt - alt) / (time_s / 60.0)
        for i in np.flatnonzero(mask & (roc < MIN_USEFUL_ROC_FPM)):
            message = (
                f"{label}: the climb through {lower[i]:.0f}-{lower[i] + BAND_FT:.0f} ft at "
                f"{w[i]:.0f} kg is only {roc[i]:.0f} ft/min: above the aircraft's "
                "climb capability at this weight and temperature"
            )
            if message not in self.warnings[i]:
                self.warnings[i].append(message)

    # --- phases ------------------------------------------------------------------------

    def climb(
        self, phases: dict[str, _PhaseAcc], run: dict[str, np.ndarray]
    ) -> dict[str, np.ndarray]:
        """Climb every flight from 2,000 ft to its cruise altitude (engine.climb.climb)."""
        pdb, m = self.pdb, self.m
        st = {"d": np.zeros(m), "alt": np.full(m, START_ALTITUDE_FT), "w": self.w0.copy()}
        everyone = np.ones(m, dtype=bool)
        top = self.cruise_alt
        self.walk(
            pdb.climb_ias,
            phases["climb_ias_250"],
            "ias",
            self.low_climb,
            st,
            np.minimum(SPEED_LIMIT_ALTITUDE_FT, top),
            everyone,
            "climb_ias_250",
            run,
        )
        above = top > SPEED_LIMIT_ALTITUDE_FT
        accel = above & (self.climb_ias > self.low_climb)
        if accel.any():
            fuel, dist, gain = self.speed_change(
                pdb.climb_accel,
                st["w"],
                self.low_climb,
                SPEED_LIMIT_ALTITUDE_FT,
                self.climb_ias - self.low_climb,
                accel,
            )
            end_alt = np.minimum(st["alt"] + gain, top)
            tas0 = atm.ias_to_tas_kt(self.low_climb, st["alt"], self.isa)
            tas1 = atm.ias_to_tas_kt(self.climb_ias, end_alt, self.isa)
            time_s = dist / (0.5 * (tas0 + tas1)) * 3600.0
            self._speed_change_phase(
                phases["acceleration"], accel, st, dist, end_alt, tas0, tas1, fuel, time_s, run
            )
        crossover = self.crossover(self.climb_ias, self.climb_mach)
        ias_part = above & (st["alt"] < crossover)
        self.walk(
            pdb.climb_ias,
            phases["climb_ias"],
            "ias",
            self.climb_ias,
            st,
            np.minimum(crossover, top),
            ias_part,
            "climb_ias",
            run,
        )
        mach_part = above & (st["alt"] < top)
        self.walk(
            pdb.climb_mach,
            phases["climb_mach"],
            "mach",
            self.climb_mach,
            st,
            top,
            mach_part,
            "climb_mach",
            run,
        )
        return st

    def _speed_change_phase(
        self,
        acc: _PhaseAcc,
        mask: np.ndarray,
        st: dict[str, np.ndarray],
        dist: np.ndarray,
        end_alt: np.ndarray,
        tas0: np.ndarray,
        tas1: np.ndarray,
        fuel: np.ndarray,
        time_s: np.ndarray,
        run: dict[str, np.ndarray],
        start_alt: np.ndarray | None = None,
    ) -> None:
        start = {
            "start_nm": st["d"],
            "start_alt": st["alt"] if start_alt is None else start_alt,
            "start_tas": tas0,
            "start_w": st["w"],
        }
        new_d, new_w = st["d"] + dist, st["w"] - fuel
        acc.add(
            mask,
            start,
            {"end_nm": new_d, "end_alt": end_alt, "end_tas": tas1, "end_w": new_w},
            fuel,
            time_s,
        )
        run["fuel"] = np.where(mask, run["fuel"] + fuel, run["fuel"])
        run["time"] = np.where(mask, run["time"] + time_s, run["time"])
        st["d"] = np.where(mask, new_d, st["d"])
        st["w"] = np.where(mask, new_w, st["w"])
        st["alt"] = np.where(mask, end_alt, st["alt"])

    def descend(
        self, tod: dict[str, np.ndarray], active: np.ndarray
    ) -> tuple[dict[str, _PhaseAcc], dict[str, np.ndarray], dict[str, np.ndarray]]:
        """Descend every active flight from its TOD to 2,000 ft (engine.descent.descend)."""
        pdb, m = self.pdb, self.m
        phases = {
            name: _PhaseAcc(m)
            for name in ("descent_mach", "descent_ias", "deceleration", "descent_ias_250")
        }
        run = {"fuel": np.zeros(m), "time": np.zeros(m)}
        st = {k: v.copy() for k, v in tod.items()}
        high = active & (st["alt"] > SPEED_LIMIT_ALTITUDE_FT)
        crossover = self.crossover(self.descent_ias, self.descent_mach)
        mach_part = high & (st["alt"] > crossover)
        self.walk(
            pdb.descent_mach,
            phases["descent_mach"],
            "mach",
            self.descent_mach,
            st,
            np.maximum(crossover, SPEED_LIMIT_ALTITUDE_FT),
            mach_part,
            "descent_mach",
            run,
        )
        decel = high & (self.descent_ias > self.low_descent)
        plain = high & ~decel
        delta = self.descent_ias - self.low_descent
        if decel.any():
            _f, _d, loss = self.speed_change(
                pdb.descent_decel, st["w"], self.descent_ias, SPEED_LIMIT_ALTITUDE_FT, delta, decel
            )
            start_alt = np.minimum(SPEED_LIMIT_ALTITUDE_FT + loss, st["alt"])
            self.walk(
                pdb.descent_ias,
                phases["descent_ias"],
                "ias",
                self.descent_ias,
                st,
                start_alt,
                decel,
                "descent_ias",
                run,
            )
            fuel, dist, _loss = self.speed_change(
                pdb.descent_decel, st["w"], self.descent_ias, SPEED_LIMIT_ALTITUDE_FT, delta, decel
            )
            tas0 = atm.ias_to_tas_kt(self.descent_ias, start_alt, self.isa)
            tas1 = atm.ias_to_tas_kt(self.low_descent, SPEED_LIMIT_ALTITUDE_FT, self.isa)
            time_s = dist / (0.5 * (tas0 + tas1)) * 3600.0
            self._speed_change_phase(
                phases["deceleration"],
                decel,
                st,
                dist,
                np.full(m, SPEED_LIMIT_ALTITUDE_FT),
                tas0,
                tas1,
                fuel,
                time_s,
                run,
                start_alt,
            )
        if plain.any():
            self.walk(
                pdb.descent_ias,
                phases["descent_ias"],
                "ias",
                self.descent_ias,
                st,
                np.full(m, SPEED_LIMIT_ALTITUDE_FT),
                plain,
                "descent_ias",
                run,
            )
        self.walk(
            pdb.descent_ias,
            phases["descent_ias_250"],
            "ias",
            self.low_descent,
            st,
            np.full(m, START_ALTITUDE_FT),
            active,
            "descent_ias_250",
            run,
        )
        return phases, st, run

    def cruise_table(
        self, toc: dict[str, np.ndarray], run0: np.ndarray, run0_t: np.ndarray
    ) -> dict[str, np.ndarray]:
        """Weights at every waypoint from the TOC to the route's end (engine.cruise.Enroute)."""
        table = self.pdb.cruise_mach
        alt, isa, mach = toc["alt"], self.isa, self.cruise_mach
        tas = atm.mach_to_tas_kt(mach, alt, isa)
        n_wp = int(np.max(np.ceil((self.length - toc["d"]) / self.spacing))) + 1
        n_wp = max(n_wp, 1)
        d = np.empty((n_wp + 1, self.m))
        w = np.empty_like(d)
        cf, ct = np.empty_like(d), np.empty_like(d)  # cruise-only running sums
        tf, tt = np.empty_like(d), np.empty_like(d)  # whole-flight running sums
        ff_at = np.empty_like(d)
        d[0], w[0], cf[0], ct[0], tf[0], tt[0] = toc["d"], toc["w"], 0.0, 0.0, run0, run0_t
        for k in range(n_wp):
            going = d[k] < self.length - 1e-9
            (ff,) = self.lookup(table, [mach, w[k], isa, alt], going & ~self.bad)
            ff_at[k] = ff
            end = np.minimum(toc["d"] + (k + 1) * self.spacing, self.length)
            end = np.where(going, end, d[k])
            time_s = (end - d[k]) / tas * 3600.0
            fuel = ff * time_s / 3600.0
            d[k + 1] = end
            w[k + 1] = w[k] - fuel
            cf[k + 1], ct[k + 1] = cf[k] + fuel, ct[k] + time_s
            tf[k + 1], tt[k + 1] = tf[k] + fuel, tt[k] + time_s
        (ff_last,) = self.lookup(table, [mach, w[n_wp], isa, alt], np.zeros(self.m, bool))
        ff_at[n_wp] = ff_last
        return {"d": d, "w": w, "cf": cf, "ct": ct, "tf": tf, "tt": tt, "ff": ff_at, "tas": tas}

    # --- the whole flight ----------------------------------------------------------------

    def climb_and_estimate(
        self,
    ) -> tuple[dict[str, _PhaseAcc], dict[str, np.ndarray], dict[str, np.ndarray], np.ndarray]:
        """The climb, and the first descent estimate that says whether the route is too short."""
        m = self.m
        climb_phases = {
            name: _PhaseAcc(m)
            for name in ("climb_ias_250", "acceleration", "climb_ias", "climb_mach")
        }
        run = {"fuel": np.zeros(m), "time": np.zeros(m)}
        toc = self.climb(climb_phases, run)
        everyone = np.ones(m, dtype=bool)
        tod_w = self._estimate_tod_weight(toc)
        _p, est_end, _r = self.descend({"d": np.zeros(m), "alt": toc["alt"], "w": tod_w}, everyone)
        # too short for its cruise altitude: cost_many tries again lower, as the scalar engine does
        self.bad_other = self.bad.copy()
        self.short = toc["d"] + est_end["d"] > self.length
        self.bad |= self.short
        return climb_phases, run, toc, est_end["d"]

    def run(self) -> list[FlightResult | None]:
        """Cost every flight; None where the scalar engine must take over."""
        m = self.m
        climb_phases, run, toc, est_end_d = self.climb_and_estimate()
        est_end = {"d": est_end_d}
        wp = self.cruise_table(toc, run["fuel"], run["time"])
        tod = np.maximum(self.length - est_end["d"] - 0.5 * self.tol, toc["d"])
        done = np.zeros(m, dtype=bool)
        final: dict[int, Any] = {}
        for _ in range(VECTOR_TOD_ITERATIONS):
            todo = ~done & ~self.bad
            if not todo.any():
                break
            state, cruise = self._cut(wp, toc, tod)
            phases, end, drun = self.descend(state, todo)
            error = end["d"] - self.length
            ok = todo & (error >= -self.tol) & (error <= 1e-6)
            if ok.any():
                self._keep(final, ok, state, cruise, phases, end, drun)
            done |= ok
            # no room to cruise even with the TOD at the TOC: the scalar engine climbs lower
            self.bad |= todo & ~ok & (error > 1e-6) & (state["d"] <= toc["d"] + 1e-9)
            tod = np.where(
                todo & ~ok, np.maximum(state["d"] - error - 0.5 * self.tol, toc["d"]), tod
            )
        self.bad |= ~done
        good = [i for i in range(m) if not self.bad[i]]
        positions = dict(zip(good, phase_positions(self, good, climb_phases, final), strict=True))
        return [
            None if self.bad[i] else assemble(self, i, climb_phases, toc, final, positions)
            for i in range(m)
        ]

    def _estimate_tod_weight(self, toc: dict[str, np.ndarray]) -> np.ndarray:
        """engine.flight._estimate_tod_weight_kg on arrays."""
        table, mach, alt, isa = self.pdb.cruise_mach, self.cruise_mach, toc["alt"], self.isa
        guess = (alt - START_ALTITUDE_FT) / BAND_FT * _DESCENT_NM_PER_1000_FT
        cruise_nm = self.length - toc["d"] - guess
        cruising = cruise_nm > 0.0
        hours = cruise_nm / atm.mach_to_tas_kt(mach, alt, isa)
        floor_kg = max(self.pdb.aircraft.oew_kg, table.bounds("weight_kg")[0])
        (ff,) = self.lookup(table, [mach, toc["w"], isa, alt], cruising)
        burn = ff * hours
        mid = np.maximum(toc["w"] - 0.5 * burn, floor_kg)
        (ff,) = self.lookup(table, [mach, mid, isa, alt], cruising)
        return np.where(cruising, np.maximum(toc["w"] - ff * hours, floor_kg), toc["w"])

    def _cut(
        self, wp: dict[str, np.ndarray], toc: dict[str, np.ndarray], tod: np.ndarray
    ) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
        """The state at each flight's TOD: full waypoint segments, then a partial one."""
        cols = np.arange(self.m)
        any_cruise = tod > toc["d"] + 1e-9
        # the last waypoint at or before the TOD (Enroute.until includes end <= tod + 1e-9)
        j = np.sum(wp["d"][1:] <= tod + 1e-9, axis=0)
        d_j, w_j = wp["d"][j, cols], wp["w"][j, cols]
        partial = any_cruise & (tod > d_j + 1e-9)
        time_s = (tod - d_j) / wp["tas"] * 3600.0
        fuel = wp["ff"][j, cols] * time_s / 3600.0
        fuel, time_s = np.where(partial, fuel, 0.0), np.where(partial, time_s, 0.0)
        end_d = np.where(partial, tod, d_j)
        state = {
            "d": np.where(any_cruise, end_d, toc["d"]),
            "alt": toc["alt"].copy(),
            "w": np.where(any_cruise, np.where(partial, w_j - fuel, w_j), toc["w"]),
        }
        nseg = np.where(any_cruise, j + partial, 0)
        cruise = {
            "present": nseg > 0,
            "nseg": nseg,
            "fuel": wp["cf"][j, cols] + fuel,
            "time": wp["ct"][j, cols] + time_s,
            "run_fuel": wp["tf"][j, cols] + fuel,
            "run_time": wp["tt"][j, cols] + time_s,
        }
        return state, cruise

    @staticmethod
    def _keep(
        final: dict[int, Any],
        ok: np.ndarray,
        state: dict[str, np.ndarray],
        cruise: dict[str, np.ndarray],
        phases: dict[str, _PhaseAcc],
        end: dict[str, np.ndarray],
        drun: dict[str, np.ndarray],
    ) -> None:
        """Remember the closing pass of the flights in `ok`."""
        for i in np.flatnonzero(ok):
            final[int(i)] = (
                {k: v[i] for k, v in state.items()},
                {k: v[i] for k, v in cruise.items()},
                {
                    name: (bool(acc.present[i]), {k: float(v[i]) for k, v in acc.values.items()})
                    for name, acc in phases.items()
                },
                {k: float(v[i]) for k, v in end.items()},
                {k: float(v[i]) for k, v in drun.items()},
            )
