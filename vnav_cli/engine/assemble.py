"""From the segment log to FlightResults: times, slow-climb warnings, phases, totals, positions.

Everything here is computed from the rows of the log at once, for all flights: the phases are
runs of rows of one name (reduced with np.add.reduceat), the totals are reductions of a
flight's rows, and the printed segments are the rows themselves (made into Segment objects only
when someone reads them).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from vnav_cli.engine.bands import band_time_s
from vnav_cli.engine.log import BAND, PHASE, SPEED_CHANGE, Rows
from vnav_cli.engine.result import (
    PHASE_NAMES,
    FlightFigures,
    FlightResult,
    Phase,
    Segment,
    Totals,
)
from vnav_cli.engine.run import BAND_FT
from vnav_cli.engine.schedule import Schedule, tas_kt
from vnav_cli.engine.state import Status
from vnav_cli.speeds import SPEED_LIMIT_ALTITUDE_FT

#: A climb band flown slower than this is beyond the aircraft's climb capability (ft/min).
MIN_USEFUL_ROC_FPM = 300.0


def _phases(*names: str) -> np.ndarray:
    """Which phase codes are among these names: a row's `_phases(...)[phase]` (one gather,
    where np.isin compares every row with each code)."""
    out = np.zeros(len(PHASE_NAMES), dtype=bool)
    out[[PHASE[n] for n in names]] = True
    return out


_CLIMBS = _phases("climb_ias_250", "climb_ias", "climb_mach", "step_climb")
_CLIMB_PHASES = _phases("climb_ias_250", "acceleration", "climb_ias", "climb_mach")
_DESCENTS = _phases("descent_mach", "descent_ias", "deceleration", "descent_ias_250")


def with_times(rows: Rows) -> Rows:
    """The rows with their time (method.md eq. 5).

    A band's time is its distance over the TAS at the middle of the part flown, a speed
    change's over the mean of its initial and final TAS (method.md 5.2); a cruise leg carries
    its time, which its fuel needed. Rows timed already keep theirs: a climb timed for its
    warnings, and the bands and speed changes flown in a wind or through a field, timed as they
    were flown (bands.walk, bands.change_speed) by the same formulas on the same TAS.
    """
    c = rows.cols
    kind = c["kind"]
    untimed = np.isnan(c["time"])
    if not untimed.any():
        return rows
    time_s = c["time"].copy()
    kind = np.where(untimed, kind, -1)
    band = np.flatnonzero(kind == BAND)
    change = np.flatnonzero(kind == SPEED_CHANGE)
    # Every TAS needed, found at once: each band's at its mid-altitude, each speed change's at
    # its start and at its end (start_tas_kt, end_tas_kt)
    nb, nc = len(band), len(change)
    at = np.concatenate([band, change, change])
    mid = 0.5 * (c["start_alt"][band] + c["end_alt"][band])
    altitude = np.concatenate([mid, c["start_alt"][change], c["end_alt"][change]])
    speed = np.concatenate([c["speed0"][band], c["speed0"][change], c["speed1"][change]])
    tas = tas_kt(c["schedule"][at], speed, altitude, c["isa"][at])
    time_s[band] = band_time_s(c["dist"][band], tas[:nb])
    mean_tas = 0.5 * (tas[nb : nb + nc] + tas[nb + nc :])
    time_s[change] = band_time_s(c["dist"][change], mean_tas)
    return Rows({**c, "time": time_s})


def start_tas_kt(c: dict[str, np.ndarray], at: np.ndarray) -> np.ndarray:
    """The TAS at the start of the rows `at` (indices) of a log's columns."""
    return tas_kt(c["schedule"][at], c["speed0"][at], c["start_alt"][at], c["isa"][at])


def end_tas_kt(c: dict[str, np.ndarray], at: np.ndarray) -> np.ndarray:
    """The TAS at the end of the rows `at` (indices) of a log's columns."""
    return tas_kt(c["schedule"][at], c["speed1"][at], c["end_alt"][at], c["isa"][at])


class SlowBand(NamedTuple):
    """A climb band flown slower than MIN_USEFUL_ROC_FPM (its phase code and step number)."""

    phase: int
    step: int
    start_ft: float
    end_ft: float
    weight_kg: float
    rate_fpm: float


def slow_bands(rows: Rows, m: int) -> list[list[SlowBand]]:
    """Each of m flights' climb bands slower than MIN_USEFUL_ROC_FPM, in the rows' order."""
    out: list[list[SlowBand]] = [[] for _ in range(m)]
    c = rows.cols
    at = np.flatnonzero(_CLIMBS[c["phase"]] & (c["kind"] == BAND) & (c["time"] > 0.0))
    roc = (c["end_alt"][at] - c["start_alt"][at]) / (c["time"][at] / 60.0)
    slow = roc < MIN_USEFUL_ROC_FPM
    if not slow.any():
        return out
    rs = at[slow]
    # (read as lists: Python floats format several times faster than numpy scalars)
    for i, *band in zip(
        *(c[k][rs].tolist() for k in ("flight", "phase", "step", "start_alt", "end_alt")),
        c["start_w"][rs].tolist(),
        roc[slow].tolist(),
        strict=True,
    ):
        out[i].append(SlowBand(*band))
    return out


def slow_climb_warnings(items: Sequence[str | SlowBand]) -> list[str]:
    """A flight's warnings (`items`: texts, and its slow climb bands in the order flown), with
    each run of slow bands one after the other (one phase, of one step climb, each beginning
    where the one before ends) as one warning that names its altitudes, weights and rates: a
    heavy aircraft near its ceiling has a dozen such bands, and a warning for each said the
    same thing a dozen times."""
    out: list[str] = []
    run: list[SlowBand] = []
    for item in [*items, ""]:
        if (
            run
            and isinstance(item, SlowBand)
            and (item.phase, item.step) == (run[-1].phase, run[-1].step)
            and abs(item.start_ft - run[-1].end_ft) <= 1e-6
        ):
            run.append(item)
            continue
        if run:
            out.append(_slow_run(run))
            run = []
        if isinstance(item, SlowBand):
            run = [item]
        elif item:
            out.append(item)
    return out


def _slow_run(run: Sequence[SlowBand]) -> str:
    first, last = run[0], run[-1]
    lower = math.floor(first.start_ft / BAND_FT + 1e-9) * BAND_FT
    upper = math.floor(last.start_ft / BAND_FT + 1e-9) * BAND_FT + BAND_FT
    weight = f"{first.weight_kg:.0f}"
    rates = [b.rate_fpm for b in run]
    rate = f"{min(rates):.0f}"
    if len(run) > 1:
        if f"{last.weight_kg:.0f}" != weight:
            weight = f"{weight}-{last.weight_kg:.0f}"
        if f"{max(rates):.0f}" != rate:
            rate = f"{rate} to {max(rates):.0f}"
    these = "these weights and temperatures" if len(run) > 1 else "this weight and temperature"
    return (
        f"{PHASE_NAMES[first.phase]}: the climb through {lower:.0f}-{upper:.0f} ft at {weight} "
        f"kg is only {rate} ft/min: above the aircraft's climb capability at {these}"
    )


def warn_slow_climbs(rows: Rows, status: Status) -> None:
    """The warnings for climb bands slower than 300 ft/min (slow_climb_warnings)."""
    for i, bands in enumerate(slow_bands(rows, len(status.warnings))):
        for text in slow_climb_warnings(bands) if bands else ():
            status.warn(i, text)


#: A step climb that begins this much (nm) after its planned point began late (the warning
#: shows a tenth of a nm).
_LATE_STEP_NM = 0.05


def warn_skipped_steps(rows: Rows, inputs: Any, status: Status) -> None:
    """Warn about planned step climbs after the TOC that a closed flight did not fly, and about
    those it flew later than planned: a step whose point lies within the step climb before it
    begins where that one ends."""
    if not np.isfinite(inputs.step_at_nm).any():  # (no flight plans a step climb)
        return
    c = rows.cols
    f, phase, step = c["flight"], c["phase"], c["step"]
    at_nm = inputs.step_at_nm  # (flights x steps; +inf past a flight's last)
    flown = np.zeros(at_nm.shape, dtype=bool)
    in_step = step >= 0
    flown[f[in_step], step[in_step]] = True
    began_nm = np.full(at_nm.shape, np.inf)
    np.minimum.at(began_nm, (f[in_step], step[in_step]), c["start_nm"][in_step])
    is_climb = _CLIMB_PHASES[phase]
    toc_nm = np.zeros(inputs.m)
    np.maximum.at(toc_nm, f[is_climb], c["end_nm"][is_climb])
    skipped = np.isfinite(at_nm) & (at_nm > toc_nm[:, None]) & ~flown
    late = flown & (began_nm > at_nm + _LATE_STEP_NM)
    # (in flight order, then step order, as the warnings of a flight alone are)
    for k, j in zip(*np.nonzero(skipped | late), strict=True):
        at = float(at_nm[k, j])
        if skipped[k, j]:
            text = f"step climb at {at:g} nm skipped: it would not end before the top of descent"
        else:
            text = (
                f"step climb at {at:g} nm begins at {began_nm[k, j]:.1f} nm, where the step "
                "climb before it ends"
            )
        status.warn(int(k), text)


def warn_ias_cruise(rows: Rows, inputs: Any, vmo_kt: float, status: Status) -> None:
    """Say what speed a cruise below its crossover flew (Run.cruise_speed), once per altitude."""
    c = rows.cols
    held = np.flatnonzero((c["phase"] == PHASE["cruise"]) & (c["schedule"] == int(Schedule.IAS)))
    if len(held) > 1:  # the first row of each run of one flight at one altitude (a leg each)
        f, a = c["flight"][held], c["start_alt"][held]
        held = held[np.r_[True, (f[1:] != f[:-1]) | (a[1:] != a[:-1])]]
    seen: set[tuple[int, float]] = set()
    for r in held.tolist():
        i, alt = int(c["flight"][r]), float(c["start_alt"][r])
        if (i, alt) in seen:
            continue
        seen.add((i, alt))
        ias = float(c["speed0"][r])
        mach = float(inputs.cruise_mach[i])
        if alt <= SPEED_LIMIT_ALTITUDE_FT and ias < min(float(inputs.climb_ias_kt[i]), vmo_kt):
            why = f"the {ias:g} kt limit at and below 10,000 ft"
        elif ias >= vmo_kt:
            why = f"VMO {vmo_kt:g} kt"
        else:
            why = f"the climb IAS {ias:g} kt"
        status.warn(
            i,
            f"the cruise at {alt:.0f} ft flies {ias:g} kt IAS, not M{mach:g}: below their "
            f"crossover it holds {why}",
        )


class _Reduced(NamedTuple):
    """Per flight of a closed batch's rows (grouped by flight): its first and last row, and the
    figures its totals are made of (np.add.reduceat over its rows, as lists of floats)."""

    first: np.ndarray
    last: np.ndarray
    fuel_kg: list[float]
    time_s: list[float]
    landing_kg: list[float]
    toc_nm: list[float]
    tod_nm: list[float]


def _reduced(rows: Rows, m: int) -> _Reduced:
    c = rows.cols
    f, phase = c["flight"], c["phase"]
    flights = np.arange(m)
    first = np.searchsorted(f, flights, side="left")
    last = np.searchsorted(f, flights, side="right") - 1
    end_w = c["start_w"][last] - c["fuel"][last]
    # (every flight has rows: a reduction of each flight's; the TOC is 0 without a climb, the
    # TOD the end without a descent)
    climb_end_nm = np.where(_CLIMB_PHASES[phase], c["end_nm"], -np.inf)
    toc_nm = np.maximum(np.maximum.reduceat(climb_end_nm, first), 0.0)
    descent_start_nm = np.where(_DESCENTS[phase], c["start_nm"], np.inf)
    tod_nm = np.minimum(np.minimum.reduceat(descent_start_nm, first), c["end_nm"][last])
    return _Reduced(
        first,
        last,
        np.add.reduceat(c["fuel"], first).tolist(),
        np.add.reduceat(c["time"], first).tolist(),
        end_w.tolist(),
        toc_nm.tolist(),
        tod_nm.tolist(),
    )


class _Limits:
    """The aircraft's MLW and tank capacity (when its PDB gives them), and the warnings of a
    flight that lands above the one or burns more than the other."""

    def __init__(self, aircraft: Any) -> None:
        self.mlw_kg = getattr(aircraft, "mlw_kg", None)
        self.capacity_kg = getattr(aircraft, "fuel_capacity_kg", None)

    def notes(self, warnings: Sequence[str], landing_kg: float, fuel_kg: float) -> tuple[str, ...]:
        notes = tuple(warnings)
        if self.mlw_kg is not None and landing_kg > self.mlw_kg:
            notes += (
                f"the landing weight {landing_kg:.0f} kg (at 2,000 ft) is above "
                f"the aircraft's MLW {self.mlw_kg:.0f} kg",
            )
        if self.capacity_kg is not None and fuel_kg > self.capacity_kg:
            notes += (
                f"the trip fuel {fuel_kg:.0f} kg is above the aircraft's tank capacity "
                f"{self.capacity_kg:.0f} kg: the flight cannot be flown without a fuel stop",
            )
        return notes


def results(
    rows: Rows,
    inputs: Any,
    routes: Sequence[Any],
    aircraft: Any,
    warnings: Sequence[Sequence[str]],
) -> list[FlightResult]:
    """One FlightResult per flight of `inputs`, every one of which has rows (closed flights).

    The totals are made here; the phases (with their positions, one geodesic call for all the
    flights) when the first flight's phases are read, as a batch that writes totals never does.
    A landing weight above the aircraft's MLW, and a trip fuel above its tank capacity (when
    its PDB gives them), are warned about.
    """
    c = rows.cols
    m = inputs.m
    r = _reduced(rows, m)
    air_l = np.add.reduceat(c["dist"], r.first).tolist()
    wind_l = _mean_wind_kt(c, r.first, np.array(r.time_s)).tolist()
    table = _PhaseTable(rows, inputs.length_nm, routes, r.first)
    limits = _Limits(aircraft)
    name = str(aircraft.name)
    ci_all = inputs.cost_index_kg_h.tolist()
    dist_l = (c["end_nm"][r.last] - c["start_nm"][r.first]).tolist()
    first_l, last_l = r.first.tolist(), r.last.tolist()
    length_l = inputs.length_nm.tolist()
    altitude_l = inputs.cruise_altitude_ft.tolist()
    out = []
    for i in range(m):
        ci, fuel_kg, time_s = ci_all[i], r.fuel_kg[i], r.time_s[i]
        totals = Totals(
            fuel_kg=fuel_kg,
            time_min=time_s / 60.0,
            cost_kg=fuel_kg + ci * time_s / 3600.0,
            distance_nm=dist_l[i],
            landing_weight_kg=r.landing_kg[i],
            toc_nm=r.toc_nm[i],
            tod_nm=r.tod_nm[i],
            air_distance_nm=air_l[i],
            mean_wind_kt=wind_l[i],
        )
        out.append(
            FlightResult(
                name=inputs.plans[i].name,
                aircraft=name,
                cruise_altitude_ft=altitude_l[i],
                cost_index_kg_h=ci,
                segments=SegmentView(rows, first_l[i], last_l[i] + 1, routes[i], length_l[i]),
                phases=PhaseView(table, i),
                totals=totals,
                warnings=limits.notes(warnings[i], r.landing_kg[i], fuel_kg),
            )
        )
    return out


def figures(
    rows: Rows, inputs: Any, aircraft: Any, warnings: Sequence[Sequence[str]]
) -> list[FlightFigures]:
    """results()'s figures alone, one FlightFigures per flight: each its FlightResult's."""
    r = _reduced(rows, inputs.m)
    limits = _Limits(aircraft)
    return [
        FlightFigures(plan.name, altitude_ft, fuel_kg, time_s / 60.0, toc, tod, notes)
        for plan, altitude_ft, fuel_kg, time_s, toc, tod, notes in zip(
            inputs.plans,
            inputs.cruise_altitude_ft.tolist(),
            r.fuel_kg,
            r.time_s,
            r.toc_nm,
            r.tod_nm,
            map(limits.notes, warnings, r.landing_kg, r.fuel_kg),
            strict=True,
        )
    ]


def _mean_wind_kt(c: dict[str, np.ndarray], starts: np.ndarray, time_s: np.ndarray) -> np.ndarray:
    """The time-weighted mean along-track wind of runs of rows starting at `starts`."""
    flown = np.add.reduceat(c["wind"] * c["time"], starts)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(time_s > 0.0, flown / np.where(time_s > 0.0, time_s, 1.0), 0.0)


class _PhaseTable:
    """Every flight's phases (runs of rows of one name), made on first read, for all at once."""

    def __init__(
        self, rows: Rows, length_nm: np.ndarray, routes: Sequence[Any], first: np.ndarray
    ) -> None:
        self._args = (rows, length_nm, routes, first)
        self._phases: list[tuple[Phase, ...]] | None = None

    def of(self, i: int) -> tuple[Phase, ...]:
        if self._phases is None:
            self._phases = self._make()
        return self._phases[i]

    def _make(self) -> list[tuple[Phase, ...]]:
        from vnav_cli.route import positions_many

        rows, length_nm, routes, first = self._args
        c = rows.cols
        f, phase = c["flight"], c["phase"]
        n, m = len(f), len(first)
        starts = np.flatnonzero(np.r_[True, (f[1:] != f[:-1]) | (phase[1:] != phase[:-1])])
        ends = np.r_[starts[1:], n] - 1
        runs_of = np.searchsorted(f[starts], np.arange(m + 1), side="left").tolist()
        # every phase boundary of every flight, positioned in one geodesic call
        cut = np.split(c["end_nm"][ends], runs_of[1:-1])
        bounds = [
            np.clip(np.r_[c["start_nm"][first[i]], cut[i]], 0.0, length_nm[i]) for i in range(m)
        ]
        positions = positions_many(routes, bounds)
        labels_a = _labels({k: v[starts] for k, v in c.items()})
        labels_b = _labels({k: v[ends] for k, v in c.items()})
        # per phase (run of rows), in the order of Phase's fields: cheap to index in the loop
        fields = [
            [PHASE_NAMES[p] for p in phase[starts].tolist()],
            c["start_nm"][starts].tolist(),
            c["end_nm"][ends].tolist(),
            c["start_alt"][starts].tolist(),
            c["end_alt"][ends].tolist(),
            start_tas_kt(c, starts).tolist(),
            end_tas_kt(c, ends).tolist(),
            [a if a == b else f"{a}-{b}" for a, b in zip(labels_a, labels_b, strict=True)],
            c["start_w"][starts].tolist(),
            (c["start_w"] - c["fuel"])[ends].tolist(),
            np.add.reduceat(c["fuel"], starts).tolist(),
            np.add.reduceat(c["time"], starts).tolist(),
            (ends - starts + 1).tolist(),
        ]
        air = np.add.reduceat(c["dist"], starts).tolist()
        wind = _mean_wind_kt(c, starts, np.add.reduceat(c["time"], starts)).tolist()
        per_run = list(zip(*fields, strict=True))
        out = []
        for i in range(m):
            lats, lons = (v.tolist() for v in positions[i])
            out.append(
                tuple(
                    Phase(*per_run[r], lats[k], lons[k], lats[k + 1], lons[k + 1], air[r], wind[r])  # type: ignore[call-arg]
                    for k, r in enumerate(range(runs_of[i], runs_of[i + 1]))
                )
            )
        return out


class PhaseView(Sequence[Phase]):
    """One flight's phases, from the table of its batch (made when first read)."""

    def __init__(self, table: _PhaseTable, i: int) -> None:
        self._table, self._i = table, i

    def __len__(self) -> int:
        return len(self._table.of(self._i))

    def __getitem__(self, index: Any) -> Any:
        return self._table.of(self._i)[index]

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Sequence) and tuple(self) == tuple(other)

    __hash__ = None  # type: ignore[assignment]


def _labels(c: dict[str, np.ndarray]) -> list[str]:
    """Every row's speed as printed: `290 kt`, `M0.78` or `250 kt-290 kt`."""
    cache: dict[tuple[int, int, float, float], str] = {}
    out = []
    for key in zip(
        c["kind"].tolist(),
        c["schedule"].tolist(),
        c["speed0"].tolist(),
        c["speed1"].tolist(),
        strict=True,
    ):
        label = cache.get(key)
        if label is None:
            kind, sched, s0, s1 = key
            if kind == SPEED_CHANGE:
                label = f"{Schedule.IAS.label(s0)}-{Schedule.IAS.label(s1)}"
            else:
                label = Schedule(sched).label(s0)
            cache[key] = label
        out.append(label)
    return out


class SegmentView(Sequence[Segment]):
    """One flight's rows of the log as Segment objects, made (with positions) when first read."""

    def __init__(self, rows: Rows, lo: int, hi: int, route: Any, length_nm: float) -> None:
        self._args = (rows, lo, hi, route, length_nm)
        self._segments: tuple[Segment, ...] | None = None

    def _all(self) -> tuple[Segment, ...]:
        if self._segments is None:
            rows, lo, hi, route, length_nm = self._args
            labels = _labels({k: v[lo:hi] for k, v in rows.cols.items()})
            at = np.arange(lo, hi)
            c = {k: v[lo:hi].tolist() for k, v in rows.cols.items()}
            c["start_tas"] = start_tas_kt(rows.cols, at).tolist()
            c["end_tas"] = end_tas_kt(rows.cols, at).tolist()
            bounds = np.clip(np.r_[c["start_nm"][:1], c["end_nm"]], 0.0, length_nm)
            lats, lons = route.positions(bounds)
            lats, lons = lats.tolist(), lons.tolist()
            self._segments = tuple(
                Segment(
                    PHASE_NAMES[c["phase"][k]],
                    c["start_nm"][k],
                    c["end_nm"][k],
                    c["start_alt"][k],
                    c["end_alt"][k],
                    c["start_tas"][k],
                    c["end_tas"][k],
                    labels[k],
                    c["start_w"][k],
                    c["fuel"][k],
                    c["time"][k],
                    c["isa"][k],
                    lats[k],
                    lons[k],
                    lats[k + 1],
                    lons[k + 1],
                    c["dist"][k],
                    c["wind"][k],
                )
                for k in range(hi - lo)
            )
        return self._segments

    def __len__(self) -> int:
        return self._args[2] - self._args[1]

    def __getitem__(self, index: Any) -> Any:
        return self._all()[index]

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Sequence) and tuple(self) == tuple(other)

    __hash__ = None  # type: ignore[assignment]
