"""What every phase needs: the PDB, the flights' inputs and status, and lookups that flag.

A lookup outside a table's grid, a weight below the OEW or a speed pair with no crossover
does not raise half way through an array: the flight it concerns is failed with the error a
user would read (`Status.fail`) and the others fly on.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.engine.inputs import FlightInputs
from vnav_cli.engine.schedule import Schedule
from vnav_cli.engine.state import Status
from vnav_cli.errors import FlightPlanError, VnavError
from vnav_cli.pdb.table import PdbRangeError, Placed, Table
from vnav_cli.speeds import SPEED_LIMIT_ALTITUDE_FT, cruise_mach
from vnav_cli.wind import ground_speed_kt

#: Altitudes closer than this are the same altitude (ft): float round-off, not a band.
ALT_EPS_FT = 1e-6
BAND_FT = 1000.0
START_ALTITUDE_FT = 2000.0  # the method starts and ends at 2,000 ft (method.md 5.1)
#: A flight alone in still air with one ISA deviation walks its bands and flies its cruise legs
#: on Python floats, in the loops that take a batch's arrays (bands.walk, Enroute._legs): the
#: same IEEE doubles, and so the same figures, without numpy's cost of arrays of one.
#: benchmarks/bench_small_paths.py turns it off to show what that saves.
ALONE_IN_FLOATS = True


@dataclass(frozen=True)
class Run:
    """The PDB and the flights being costed together (all of one aircraft)."""

    pdb: Any  # vnav_cli.pdb.format.Pdb
    inputs: FlightInputs
    status: Status

    @property
    def m(self) -> int:
        return self.inputs.m

    @property
    def oew_kg(self) -> float:
        return float(self.pdb.aircraft.oew_kg)

    @property
    def in_floats(self) -> bool:
        """A flight alone in still air with one ISA deviation (so no field, no clock): its band
        and cruise-leg loops run on Python floats (ALONE_IN_FLOATS)."""
        inp = self.inputs
        return self.m == 1 and inp.wind.calm and inp.isa.constant and ALONE_IN_FLOATS

    def with_status(self, status: Status) -> Run:
        return replace(self, status=status)

    def subset(self, rows: np.ndarray) -> Run:
        """These flights (distinct rows, in order) alone, numbered 0.. in their order; what
        they fail or are warned of is this run's status's too (Status.subset)."""
        return Run(self.pdb, self.inputs.take(rows), self.status.subset(rows))

    def cruise_speed(self, altitude_ft: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The Mach number each flight cruises at at this altitude, the speed shown (kt or
        Mach) and its Schedule: the cruise Mach, or below its crossover the capped IAS."""
        inp = self.inputs
        mach, cap_kt, by_ias = cruise_mach(
            inp.cruise_mach,
            inp.climb_ias_kt,
            inp.low_climb_ias_kt,
            float(self.pdb.aircraft.vmo_kt),
            altitude_ft,
        )
        shown = np.where(by_ias, cap_kt, mach)
        return mach, shown, np.where(by_ias, int(Schedule.IAS), int(Schedule.MACH))

    def check_cruise_grid(
        self, mach: np.ndarray, altitude_ft: np.ndarray, mask: np.ndarray
    ) -> None:
        """A cruise held at an IAS below the Mach numbers of the PDB's cruise table (a PDB
        built before its tables started at M0.32) fails with a message that says so."""
        grid = self.pdb.cruise_mach.grids[0]
        low = mask & (mach < grid[0] - 1e-9 * (grid[-1] - grid[0]))
        for i in np.flatnonzero(low):
            self.status.fail(
                int(i),
                VnavError(
                    f"{self.inputs.plans[i].source}: the cruise at {altitude_ft[i]:.0f} ft is "
                    f"below its crossover and flies an IAS, M{mach[i]:.3f}, below the Mach "
                    f"numbers of this PDB's cruise table ({grid[0]:g}..{grid[-1]:g}): rebuild "
                    "the PDB with `vnav pdb build` (its cruise tables start at M0.32) or plan "
                    "a higher cruise"
                ),
            )

    @property
    def timed(self) -> bool:
        """Some flights fly through a weather field: the states carry the time since 2,000 ft
        (FlightState.elapsed_s), at which the field is sampled."""
        return self.inputs.isa.field is not None

    def isa_at(
        self, distance_nm: np.ndarray, altitude_ft: np.ndarray, elapsed_s: np.ndarray | None
    ) -> np.ndarray:
        """The ISA deviation of every flight at its distance along the route and altitude (and,
        through a field, the time since 2,000 ft: FlightState.elapsed_s)."""
        return self.inputs.isa.at(distance_nm, altitude_ft, elapsed_s)

    def lookup(
        self, table: Table, coords: Sequence[np.ndarray | Placed], mask: np.ndarray
    ) -> tuple[Any, ...]:
        """Every output of a table for every flight; flights in mask outside the grid fail.
        A coordinate is an array or the same placed in the table's grid (Table.place); or
        every one a Python float, for a flight alone: its outputs are floats then."""
        if isinstance(coords[0], float):
            return self._lookup_one(table, coords, mask)
        values, outside = table.lookup_each(*coords)
        if outside is not None and outside.any():
            xs = [c.x if isinstance(c, Placed) else c for c in coords]
            for i in np.flatnonzero(mask & outside):
                point = [float(x[i]) for x in xs]
                self.status.fail(int(i), self._field_error(table, point, int(i)))
        return values

    def _field_error(self, table: Table, point: Sequence[float], i: int) -> VnavError:
        """The error of a point outside a table's grid: for a flight through a weather field
        whose temperature there is an ISA deviation the PDB does not reach, the field's, at the
        plan's weather line (it read 'climb_ias: isa_dev_c 24.9999854216 is outside the table's
        grid -20..20', naming neither the field nor that it was its temperature; a review)."""
        error = table.range_error(*point)
        field = self.inputs.isa.field
        if field is None or "isa_dev_c" not in table.axes or i not in set(field.rows.tolist()):
            return error
        k = table.axes.index("isa_dev_c")
        lo, hi = table.bounds("isa_dev_c")
        if lo <= point[k] <= hi:
            return error
        plan = self.inputs.plans[i]
        at = ""
        if "altitude_ft" in table.axes:
            at = f" at {point[table.axes.index('altitude_ft')]:.0f} ft"
        # (to as many decimals as show it outside: 20.001 read 'ISA+20.0 C, outside -20..20')
        digits = next((d for d in range(1, 7) if not lo <= round(point[k], d) <= hi), 7)
        return FlightPlanError(
            f"{plan.location('weather')}: weather: {plan.weather.path}: the field's temperature "
            f"is ISA{point[k]:+.{digits}f} C{at} on the flight, outside the PDB's ISA "
            f"deviations {lo:g}..{hi:g} C ({table.name})"
        )

    def _lookup_one(self, table: Table, point: Sequence[float], mask: np.ndarray) -> list[float]:
        """Run.lookup of a flight alone, at a point of Python floats (Table.lookup_each's single
        point: the scalar kernel, clamped onto the grid when outside, which fails the flight)."""
        try:
            return table.lookup_point(point)
        except PdbRangeError:
            if mask[0]:  # (a new error, as the array path makes: not one holding these frames)
                self.status.fail(0, table.range_error(*point))
            return table.lookup_point(table.clamped(point))

    def speed_change(
        self,
        table: Table,
        weight_kg: np.ndarray,
        ias_kt: np.ndarray,
        delta_ias_kt: np.ndarray,
        isa_dev_c: np.ndarray,
        mask: np.ndarray,
    ) -> tuple[Any, ...]:
        """A Climb acceleration or Deceleration row at 10,000 ft; the ISA axis is optional."""
        coords = [weight_kg, ias_kt, np.full(self.m, SPEED_LIMIT_ALTITUDE_FT), delta_ias_kt]
        if table.has_axis("isa_dev_c"):
            coords.append(isa_dev_c)
        return self.lookup(table, coords, mask)

    def check_weight(
        self, weight_kg: np.ndarray, distance_nm: np.ndarray, mask: np.ndarray
    ) -> None:
        """A weight below the OEW (after a band, leg or speed change): the plan's weight cannot
        carry the fuel the route burns. The message says how short the flight is at least."""
        oew_kg = self.oew_kg
        if isinstance(weight_kg, float):  # (a flight alone, on Python floats)
            if not weight_kg < oew_kg:
                return
            weight_kg, distance_nm = np.array([weight_kg]), np.array([distance_nm])
        elif weight_kg.size == 1:  # (a flight alone: a comparison costs a tenth of a reduction)
            if not weight_kg[0] < oew_kg:
                return
        elif not weight_kg.size or weight_kg.min() >= oew_kg:  # (one reduction, not two)
            return
        low = mask & (weight_kg < oew_kg)
        for i in np.flatnonzero(low):
            plan = self.inputs.plans[i]
            short_kg = self.oew_kg - float(weight_kg[i])
            fell_to = math.floor(weight_kg[i])  # never shown as equal to the OEW
            self.status.fail(
                int(i),
                VnavError(
                    f"{plan.source}: the weight falls to {fell_to:.0f} kg, below the "
                    f"aircraft's OEW {self.oew_kg:.0f} kg, before the flight ends: weight_kg "
                    f"{plan.weight_kg:g} cannot carry the fuel this route burns (at "
                    f"{distance_nm[i]:.0f} of {self.inputs.length_nm[i]:.0f} nm it is already "
                    f"{max(short_kg, 1.0):.0f} kg of fuel short)"
                ),
            )

    def over_ground(
        self,
        air_nm: np.ndarray,
        tas_kt: np.ndarray,
        distance_nm: np.ndarray,
        altitude_ft: np.ndarray,
        mask: np.ndarray,
        elapsed_s: np.ndarray | None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """(ground distance, along-track wind) of an air distance flown at tas_kt from a
        distance and altitude (and time, through a field); in still air the air distance
        itself. A flight in mask whose wind leaves no ground speed fails."""
        wind = self.inputs.wind
        if wind.calm:
            return air_nm, np.zeros_like(air_nm)
        along, cross = wind.at(distance_nm, altitude_ft, elapsed_s)
        gs = ground_speed_kt(tas_kt, along, cross)
        self.check_ground_speed(gs, tas_kt, along, cross, distance_nm, mask)
        return ground_nm(air_nm, gs, tas_kt, mask), along

    def check_ground_speed(
        self,
        gs_kt: np.ndarray,
        tas_kt: np.ndarray,
        along_kt: np.ndarray,
        cross_kt: np.ndarray,
        distance_nm: np.ndarray,
        mask: np.ndarray,
    ) -> None:
        """A wind that leaves no ground speed (a headwind or crosswind of at least the TAS)."""
        bad = mask & ~(gs_kt > 0.0)
        for i in np.flatnonzero(bad):
            self.status.fail(
                int(i),
                VnavError(
                    f"{self.inputs.plans[i].source}: at {distance_nm[i]:.0f} nm the wind "
                    f"({along_kt[i]:+.0f} kt along the track, {abs(cross_kt[i]):.0f} kt across "
                    f"it) leaves no ground speed at a TAS of {tas_kt[i]:.0f} kt"
                ),
            )

    def crossover_ft(self, ias_kt: np.ndarray, mach: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """Crossover altitudes; a flight in mask whose pair has none in the atmosphere fails."""
        safe_ias = np.where(mask, ias_kt, 250.0)
        safe_mach = np.where(mask, mach, 0.78)
        try:
            return np.asarray(atm.crossover_altitude_ft(safe_ias, safe_mach), dtype=float)
        except VnavError:
            out = np.full(self.m, SPEED_LIMIT_ALTITUDE_FT)
            for i in np.flatnonzero(mask):
                try:
                    out[i] = atm.crossover_altitude_ft(safe_ias[i : i + 1], safe_mach[i : i + 1])[0]
                except VnavError as exc:
                    self.status.fail(int(i), exc)
            return out


def ground_nm(
    air_nm: np.ndarray, gs_kt: np.ndarray, tas_kt: np.ndarray, mask: np.ndarray
) -> np.ndarray:
    """The ground distance of an air distance flown at tas_kt over the ground at gs_kt (in the
    same time). A flight outside mask covers its air distance, 0 where it does not fly, whatever
    the wind there; so does one without a ground speed, which has failed: a NaN ground speed
    must not reach its position."""
    return np.where(mask & (gs_kt > 0.0), air_nm * (gs_kt / tas_kt), air_nm)
