"""A weather field sampled along many flights at once: where each is, at the time it is there.

The engine asks for the wind and the ISA deviation of every flight at its distance along its
route, its pressure altitude and the time since it left 2,000 ft (vnav_cli/wind.py,
vnav_cli/engine/inputs.py; the engine's states carry that time through a field); this answers
from the field at the flight's position there and at its departure time plus that. The
position comes from route samples every TRACK_SAMPLE_NM (latitude, longitude unwrapped across
the antimeridian, and the track), interpolated in distance.

A band takes the field as it begins (at its mid-altitude), and a cruise leg at its middle, at
the time it is there: its start plus half its length at the ground speed of the leg before
(the first leg of a run: at the ground speed found at a first guess of that time). A band
lasts about a minute and a leg a few; ERA5 is hourly and GFS 3-hourly. `docs/weather.md`
shows the effect against the reference simulation, which flies the field continuously at its
own time.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from vnav_cli.errors import VnavError
from vnav_cli.route import points_many
from vnav_cli.wind import TRACK_SAMPLE_NM

if TYPE_CHECKING:
    from vnav_cli.weather.field import WeatherField

# The field and its readers are imported by the functions that meet a plan with a field: a
# flight in still air or a wind profile (vnav cost of most plans) needs neither.

#: The lowest altitude flown (ft): the method starts and ends at 2,000 ft (method.md 5.1).
LOWEST_FT = 2000.0
#: A route's samples: distance nm, latitude, longitude (unwrapped), track rad (route_samples).
Samples = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


class FieldAlong:
    """Fields along the routes of some flights of a batch (`rows`), each from its departure."""

    def __init__(
        self,
        m: int,
        rows: np.ndarray,
        fields: Sequence[WeatherField],
        departure_s: np.ndarray,
        routes: Sequence[Any],
    ) -> None:
        self.m = m  # flights in the batch
        self.rows = rows  # the batch rows these are, ascending
        self.fields = list(fields)  # the field of each row
        self.departure_s = departure_s
        samples = routes_samples(routes)
        #: (flights, samples, 4): latitude, longitude, sin and cos of the track side by side,
        #: so that a flight's place is read from its route in one gather per end of its cell
        self._place = _padded_places(routes, samples)
        # the samples are evenly spaced along each route: a distance's cell is found by division
        self._step_nm = np.array([s[0][1] for s in samples])
        self._last_cell = np.array([len(s[0]) - 2 for s in samples])

    def take(self, rows: np.ndarray) -> FieldAlong:
        """These batch rows (repeats allowed) of the flights here, renumbered 0.. in order."""
        where = np.full(self.m, -1)
        where[self.rows] = np.arange(len(self.rows))
        picked = where[rows]
        keep = np.flatnonzero(picked >= 0)
        src = picked[keep]
        out = object.__new__(FieldAlong)
        out.m, out.rows = len(rows), keep
        out.fields = [self.fields[i] for i in src]
        out.departure_s = self.departure_s[src]
        for name in (
            "_place", "_step_nm", "_last_cell",
        ):  # fmt: skip
            setattr(out, name, getattr(self, name)[src])
        return out

    def _on_route(self, d: np.ndarray, which: np.ndarray | None = None) -> list[np.ndarray]:
        """(latitude, longitude, sin and cos of the track) of these flights (`which`, None:
        all) at their distances d: linear between route samples, held before the first and
        after the last (as interp_rows, on the evenly spaced samples)."""
        step, last = self._step_nm, self._last_cell
        rows = np.arange(len(d)) if which is None else which
        if which is not None:
            step, last = step[which], last[which]
        x = d / step
        i = np.minimum(np.maximum(np.floor(x), 0.0), last).astype(np.intp)
        f = np.minimum(np.maximum(x - i, 0.0), 1.0)[:, None]
        place = self._place.reshape(-1, 4)
        lower = rows * self._place.shape[1] + i
        y = place.take(lower, axis=0) * (1.0 - f) + place.take(lower + 1, axis=0) * f
        return [y[:, k] for k in range(4)]

    def _groups(self) -> list[tuple[WeatherField, np.ndarray]]:
        """The distinct fields and the rows of each (a run nearly always has one), found once
        per sampler, not at every sample."""
        groups = self.__dict__.get("_field_groups")
        if groups is None:
            groups = self.__dict__["_field_groups"] = _groups(self.fields)
        return groups

    def _mine(self, values: Any) -> np.ndarray:
        """These flights' values of a batch array (or of a number for all), a copy."""
        values = np.asarray(values, dtype=np.float64)
        if values.shape != (self.m,):
            values = np.broadcast_to(values, (self.m,))
        if len(self.rows) == self.m:  # (every flight of the batch: the rows are 0..m-1)
            return np.array(values)
        return values[self.rows]

    def sample(
        self, distance_nm: np.ndarray, altitude_ft: np.ndarray, elapsed_s: Any
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(east kt, north kt, ISA deviation C) of these flights, from the batch's arrays (or
        numbers for all): at their distances, altitudes and times since 2,000 ft."""
        east, north, isa = self._at(distance_nm, altitude_ft, elapsed_s)[:3]
        return east, north, isa

    def track(self, distance_nm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(sin, cos) of these flights' tracks at their distances (batch arrays)."""
        d = self._mine(distance_nm)
        _lat, _lon, sin, cos = self._on_route(d)
        norm = np.hypot(sin, cos)
        return sin / norm, cos / norm

    def along_cross(
        self, distance_nm: np.ndarray, altitude_ft: np.ndarray, elapsed_s: Any
    ) -> tuple[np.ndarray, np.ndarray]:
        """(along-track, cross-track) wind kt of these flights (batch arrays)."""
        along, cross = self._at(distance_nm, altitude_ft, elapsed_s)[5:]
        return along, cross

    def _at(self, distance_nm: Any, altitude_ft: Any, elapsed_s: Any) -> tuple[np.ndarray, ...]:
        """(east, north, ISA deviation, sin and cos of the track, along- and cross-track wind)
        of these flights. The last
        call's answer is kept, with copies of its arguments: a band or a leg asks for its wind
        and its temperature at the same place, and the flights that did not move since (their
        climb, cruise or descent over while others' goes on) keep their answer, which is the
        one a new sample would give them (each point is sampled on its own)."""
        if elapsed_s is None:
            raise TypeError("a weather field is sampled at a time: give elapsed_s")
        d, h, e = self._mine(distance_nm), self._mine(altitude_ft), self._mine(elapsed_s)
        last = getattr(self, "_last", None)
        if last is None:
            out = self._sampled(None, d, h, e)
        else:
            ld, lh, le = last[0]
            if ((d == ld) & (h == lh) & (e == le)).all():  # (as np.array_equal of each)
                return last[1]
            # (the same bits: a point whose inputs are not exactly those of its answer is
            # sampled again)
            same = _bits_equal(d, ld) & _bits_equal(h, lh) & _bits_equal(e, le)
            moved = np.flatnonzero(~same)
            if len(moved) == len(d):  # (all of them: sampled as the first time)
                out = self._sampled(None, d, h, e)
            else:
                new = self._sampled(moved, d[moved], h[moved], e[moved])
                out = tuple(a.copy() for a in last[1])
                for a, b in zip(out, new, strict=True):
                    a[moved] = b
        self._last = ((d, h, e), out)
        return out

    def _sampled(
        self, which: np.ndarray | None, d: np.ndarray, h: np.ndarray, e: np.ndarray
    ) -> tuple[np.ndarray, ...]:
        """`_at` of these flights (`which`, None: all) at their d, h and e."""
        lat, lon, sin, cos = self._on_route(d, which)
        time_s = (self.departure_s if which is None else self.departure_s[which]) + e
        east, north, isa = (np.empty(len(d)) for _ in range(3))
        for field, on in self._groups():
            if len(on) == len(self.rows):  # (nearly always: every flight flies one field)
                east[:], north[:], isa[:] = field.sample(time_s, h, lat, lon)
                continue
            if which is not None:
                on = np.flatnonzero(np.isin(which, on))
            east[on], north[on], isa[on] = field.sample(time_s[on], h[on], lat[on], lon[on])
        norm = np.hypot(sin, cos)
        sin, cos = sin / norm, cos / norm
        return east, north, isa, sin, cos, east * sin + north * cos, east * cos - north * sin


def _padded_places(routes: Sequence[Any], samples: Sequence[Samples]) -> np.ndarray:
    """The routes' places (`_place_rows` of their samples) as rows, padded as
    vnav_cli.wind.padded pads them: the last sample repeated."""
    places = [
        p if (p := _places.get(r)) is not None else _place_rows(s)
        for r, s in zip(routes, samples, strict=True)
    ]
    n = max((len(p) for p in places), default=1)
    out = np.empty((len(places), n, 4))
    for row, p in zip(out, places, strict=True):
        row[: len(p)] = p
        row[len(p) :] = p[-1]
    return out


#: Route samples kept (a batch flies a route many times: its altitude search, a fuel plan's
#: trials), the least recently made go first.
KEEP_SAMPLES = 4096
_samples: OrderedDict[Any, Samples] = OrderedDict()
#: The same routes' `_place_rows`, made with their samples and removed with them.
_places: dict[Any, np.ndarray] = {}


def _place_rows(samples: Samples) -> np.ndarray:
    """A route's samples as the engine reads them, (samples, 4): latitude, longitude, sin and
    cos of the track."""
    _at_nm, lat, lon, track = samples
    return np.stack([lat, lon, np.sin(track), np.cos(track)], axis=-1)


def route_samples(route: Any) -> Samples:
    """(distance nm, latitude, longitude unwrapped across the antimeridian, track rad) every
    TRACK_SAMPLE_NM along a route, found once per route."""
    return routes_samples([route])[0]


def routes_samples(routes: Sequence[Any]) -> list[Samples]:
    """route_samples of each route; those not kept already from one geodesic call for them all
    (route.points_many)."""
    new = [r for r in dict.fromkeys(routes) if r not in _samples]
    made: dict[Any, Samples] = {}
    if new:
        ats = [
            np.linspace(0.0, r.length_nm, max(2, math.ceil(r.length_nm / TRACK_SAMPLE_NM) + 1))
            for r in new
        ]
        for r, at_nm, (lat, lon, track_deg) in zip(new, ats, points_many(new, ats), strict=True):
            made[r] = _samples[r] = samples = (
                at_nm,
                lat,
                np.unwrap(lon, period=360.0),
                np.radians(track_deg),
            )
            _places[r] = _place_rows(samples)
        while len(_samples) > KEEP_SAMPLES:
            del _places[_samples.popitem(last=False)[0]]
    return [made[r] if r in made else _samples[r] for r in routes]


def fields_along(plans: Sequence[Any], routes: Sequence[Any]) -> FieldAlong | None:
    """The fields of the plans that give one, along their routes (None: no plan does)."""
    rows = [i for i, p in enumerate(plans) if getattr(p, "weather", None) is not None]
    if not rows:
        return None
    return FieldAlong(
        len(plans),
        np.array(rows, dtype=np.intp),
        _fields([plans[i].weather.path for i in rows]),
        np.array([plans[i].weather.departure_s for i in rows]),
        [routes[i] for i in rows],
    )


def _fields(paths: Sequence[Any]) -> list[WeatherField]:
    """The field of each path, each file looked at once."""
    from vnav_cli.weather.read import read_field

    read = {path: read_field(path) for path in dict.fromkeys(paths)}
    return [read[path] for path in paths]


def field_along(plan: Any, route: Any) -> FieldAlong | None:
    """One plan's field along its route (None: the plan gives no field)."""
    if getattr(plan, "weather", None) is None:
        return None
    return fields_along([plan], [route])


def _bits_equal(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Which elements of two float64 arrays of one shape are the same bits (-0.0 is not 0.0,
    a NaN is the same NaN)."""
    return a.view(np.int64) == b.view(np.int64)


def _groups(fields: Sequence[WeatherField]) -> list[tuple[WeatherField, np.ndarray]]:
    """The distinct fields and the rows of each (a run nearly always has one)."""
    ids = np.array([id(f) for f in fields])
    out = []
    for key in dict.fromkeys(ids.tolist()):
        on = np.flatnonzero(ids == key)
        out.append((fields[int(on[0])], on))
    return out


CostFn = Callable[[Sequence[Any], Sequence[Any]], list[Any]]


def cost_through_fields(cost: CostFn, plans: Sequence[Any], routes: Sequence[Any]) -> list[Any]:
    """Cost plans with `cost(plans, routes)`; a plan through a field that its route leaves
    (its area or levels), that departs outside its times or lands after them gets the error."""
    outcome: list[Any] = [None] * len(plans)
    for i, exc in uncovered_errors(plans, routes).items():
        outcome[i] = exc
    todo = [i for i, o in enumerate(outcome) if o is None]
    results = cost([plans[i] for i in todo], [routes[i] for i in todo]) if todo else []
    fields: dict[Any, WeatherField] = {}  # (read_field looks at the file at every call)
    for i, result in zip(todo, results, strict=True):
        plan = plans[i]
        if plan.weather is not None and not isinstance(result, VnavError):
            from vnav_cli.weather.field import WeatherError
            from vnav_cli.weather.read import read_field

            path = plan.weather.path
            field = fields.get(path) or fields.setdefault(path, read_field(path))
            problem = _late(plan, field, result.totals.time_min * 60.0)
            if problem is not None:
                result = _in_plan(WeatherError(problem), plan)
        outcome[i] = result
    return outcome


def uncovered_errors(plans: Sequence[Any], routes: Sequence[Any]) -> dict[int, VnavError]:
    """The error of each plan through a field that its file cannot give, or that leaves the
    field's area or levels, or departs outside its times, as the plan's own (`FILE:LINE:
    weather: ...`), by position; plans without a field have none."""
    return {i: _in_plan(exc, plans[i]) for i, exc in _uncovered(plans, routes).items()}


def _uncovered(plans: Sequence[Any], routes: Sequence[Any]) -> dict[int, VnavError]:
    """The error of each plan through a field that its file cannot give, or that leaves the
    field's area, levels or times (by row); all of a field's flights are checked at once."""
    out: dict[int, VnavError] = {}
    by_path: dict[Any, list[int]] = {}
    for i, plan in enumerate(plans):
        if plan.weather is not None:
            by_path.setdefault(plan.weather.path, []).append(i)
    for path, rows in by_path.items():
        from vnav_cli.weather.field import WeatherError
        from vnav_cli.weather.read import read_field

        try:
            field = read_field(path)
        except VnavError as exc:
            out.update(dict.fromkeys(rows, exc))
            continue
        ok = _covered(field, [plans[i] for i in rows], [routes[i] for i in rows])
        for i in np.asarray(rows)[~ok].tolist():  # its message, as a flight checked alone reads it
            try:
                _check_cover(field, plans[i], routes[i])
            except WeatherError as exc:
                out[i] = exc
    return out


def _covered(field: WeatherField, plans: Sequence[Any], routes: Sequence[Any]) -> np.ndarray:
    """Which flights find all their `_cover_points` in the field, checked for all at once: each
    axis is checked on its own (WeatherField.inside), so a flight's route samples are checked
    at its departure time and highest altitude, and its first sample at 2,000 ft too (its
    second at its highest altitude is one of its route samples)."""
    samples = routes_samples(routes)  # (every route in one call)
    counts = np.array([len(s[0]) for s in samples])
    starts = np.cumsum(counts) - counts
    lat = np.concatenate([s[1] for s in samples])
    lon = np.concatenate([s[2] for s in samples])
    departure_s = np.array([p.weather.departure_s for p in plans], dtype=np.float64)
    top_ft = np.array([_top_ft(p) for p in plans], dtype=np.float64)
    inside = field.inside(np.repeat(departure_s, counts), np.repeat(top_ft, counts), lat, lon)
    ok = np.logical_and.reduceat(inside, starts)
    low_ft = np.full(len(plans), LOWEST_FT)
    return ok & field.inside(departure_s, low_ft, lat[starts], lon[starts])


def _top_ft(plan: Any) -> Any:
    """A flight's highest altitude: its cruise altitude or its highest step climb."""
    return max([plan.cruise_altitude_ft, *(s.altitude_ft for s in plan.step_climbs)])


def _cover_points(plan: Any, samples: Samples) -> tuple[np.ndarray, ...]:
    """(time, altitude, latitude, longitude) of the points a flight must find in its field:
    its route samples at its highest altitude, and its first two at 2,000 ft, at departure."""
    at_nm, lat, lon, _track = samples
    top_ft = _top_ft(plan)
    alts = np.r_[np.full(len(at_nm), top_ft), LOWEST_FT, top_ft]
    return (
        np.full(len(alts), plan.weather.departure_s),
        alts,
        np.r_[lat, lat[:2]],
        np.r_[lon, lon[:2]],
    )


def _check_cover(field: WeatherField, plan: Any, route: Any) -> None:
    """Refuse a flight that leaves the field's area or levels, or departs outside its times:
    its route samples first, then its first two at 2,000 ft and at its highest altitude."""
    points = _cover_points(plan, route_samples(route))
    problem = field.outside(*(p[:-2] for p in points)) or field.outside(*(p[-2:] for p in points))
    if problem is not None:
        from vnav_cli.weather.field import WeatherError

        raise WeatherError(problem)


def _late(plan: Any, field: WeatherField, flight_time_s: float) -> str | None:
    """The flight lands after the field's last time (a field of one time holds at any time)."""
    if field.time_s.size == 1:
        return None
    landing_s = plan.weather.departure_s + flight_time_s
    if landing_s <= field.time_s[-1] + 1e-6:
        return None
    from vnav_cli.weather.field import iso_time

    return (
        f"{field.source}: the flight leaves the field's times: it lands at {iso_time(landing_s)}, "
        f"after the field's last time {iso_time(float(field.time_s[-1]))}"
    )


def _in_plan(exc: VnavError, plan: Any) -> VnavError:
    """The error with the plan's weather line in front, as other plan errors read."""
    return type(exc)(f"{plan.location('weather')}: weather: {exc}")
