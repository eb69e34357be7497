"""Winds aloft along a route: what a plan gives and the along- and cross-track parts flown.

A plan gives no wind (still air), a constant along-track component (`{component_kt: -40}`,
positive a tailwind), a constant vector (`{speed_kt: 80, from_deg: 270}`) or vectors at
altitudes (a profile, interpolated in altitude by its east and north components). A vector's
along- and cross-track parts follow the route's track, which changes along a great circle.

The ground speed is the TAS plus the along-track wind, with the crosswind's effect on the
heading (the aircraft crabs into it): GS = sqrt(TAS^2 - XW^2) + W_along. The engine and the
reference simulation both fly it from here; neither writes it again.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

#: Track samples along a route for a vector wind: about every this many nm (the track of a
#: 2,000 nm great circle turns by tens of degrees; between samples it is interpolated).
TRACK_SAMPLE_NM = 25.0


@dataclass(frozen=True)
class WindLevel:
    """A wind vector at an altitude: its speed and the direction it blows from (true)."""

    altitude_ft: float
    speed_kt: float
    from_deg: float

    def east_north_kt(self) -> tuple[float, float]:
        """The (east, north) components of the air's motion, kt."""
        rad = math.radians(self.from_deg)
        return -self.speed_kt * math.sin(rad), -self.speed_kt * math.cos(rad)


@dataclass(frozen=True)
class Wind:
    """A plan's wind: an along-track component, or vectors (one for all altitudes, or a
    profile of at least two altitudes)."""

    component_kt: float | None = None
    levels: tuple[WindLevel, ...] = ()

    @property
    def calm(self) -> bool:
        """Still air: no wind at all."""
        return not self.levels and not self.component_kt


STILL_AIR = Wind()


def ground_speed_kt(tas_kt: Any, along_kt: Any, cross_kt: Any) -> Any:
    """GS = sqrt(TAS^2 - XW^2) + W_along (kt), for floats or arrays; NaN where the crosswind
    is at least the TAS (no heading holds the track)."""
    with np.errstate(invalid="ignore"):
        return np.sqrt(tas_kt * tas_kt - cross_kt * cross_kt) + along_kt


def interp_rows(x: np.ndarray, y: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Row i of y (ascending nodes x[i], +inf padded, the last value repeated) at q[i]: linear
    between nodes, held before the first and after the last. Rows of one node give it."""
    n = x.shape[1]
    if n == 1:
        return y[:, 0]
    # (the array methods and no np.clip: on a flight or a few, numpy's dispatch is the cost)
    i = (x <= q[:, None]).sum(axis=1)
    rows = np.arange(len(i))
    j = np.minimum(np.maximum(i, 1), n - 1)
    k = j - 1
    x0, y0, x1, y1 = x[rows, k], y[rows, k], x[rows, j], y[rows, j]
    with np.errstate(invalid="ignore"):
        inside = y0 + (y1 - y0) * (q - x0) / (x1 - x0)
    count = np.isfinite(x).sum(axis=1)
    return np.where(i == 0, y[:, 0], np.where(i >= count, y[rows, -1], inside))


def padded(rows: Sequence[Sequence[tuple[float, float]]]) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) arrays for interp_rows from rows of (x, y) points (each non-empty, x ascending)."""
    n = max((len(r) for r in rows), default=1)
    x = np.full((len(rows), n), np.inf)
    y = np.zeros((len(rows), n))
    for i, r in enumerate(rows):
        xs, ys = zip(*r, strict=True)
        x[i, : len(r)] = xs
        y[i, :] = ys[-1]
        y[i, : len(r)] = ys
    return x, y


class WindSampler:
    """The along- and cross-track wind (kt) of many flights, each at its own distance along its
    route and pressure altitude."""

    def __init__(
        self, given: Sequence[Wind | None], routes: Sequence[Any], field: Any = None
    ) -> None:
        winds = [w or STILL_AIR for w in given]
        #: which flights fly in a wind (a vector of 0 kt is still air)
        self.windy = np.array(
            [bool(w.component_kt) or any(lv.speed_kt > 0.0 for lv in w.levels) for w in winds],
            dtype=bool,
        )
        #: the flights through a gridded field (vnav_cli.weather.along.FieldAlong), or None
        self.field = field
        if field is not None:
            self.windy[field.rows] = True
        self.calm = not self.windy.any()
        self.along_kt = np.array([w.component_kt or 0.0 for w in winds])
        vectors = [i for i, w in enumerate(winds) if w.levels]
        self._vectors = np.array(vectors, dtype=np.intp)
        #: each flight's wind is the same everywhere: still air or an along-track component,
        #: no crosswind (`along_kt`); the engine then finds its ground speeds ahead of time
        self.uniform = field is None and not vectors
        if not vectors:
            return
        levels = [winds[i].levels for i in vectors]
        east = [[(lv.altitude_ft, lv.east_north_kt()[0]) for lv in ls] for ls in levels]
        north = [[(lv.altitude_ft, lv.east_north_kt()[1]) for lv in ls] for ls in levels]
        self._alt_ft, self._east_kt = padded(east)
        _, self._north_kt = padded(north)
        tracks = []
        for i in vectors:
            route = routes[i]
            if route is None:
                raise ValueError("a wind vector needs the route: its parts follow the track")
            n = max(2, math.ceil(route.length_nm / TRACK_SAMPLE_NM) + 1)
            at_nm = np.linspace(0.0, route.length_nm, n)
            track = np.radians(route.track_deg(at_nm))
            tracks.append((at_nm, np.sin(track), np.cos(track)))
        self._track_nm, self._sin = padded([list(zip(a, s, strict=True)) for a, s, _ in tracks])
        _, self._cos = padded([list(zip(a, c, strict=True)) for a, _, c in tracks])

    @property
    def varies(self) -> np.ndarray:
        """Per flight: its wind changes along the route (a vector or a profile, or a field)."""
        out = np.zeros(len(self.along_kt), dtype=bool)
        out[self._vectors] = True
        if self.field is not None and len(self.field.rows):
            out[self.field.rows] = True
        return out

    def take(self, rows: np.ndarray, field: Any = None) -> WindSampler:
        """The sampler of these flights (repeats allowed); `field`: its field of them, taken
        already (shared with the ISA's)."""
        out = object.__new__(WindSampler)
        out.windy, out.along_kt = self.windy[rows], self.along_kt[rows]
        if field is None and self.field is not None:
            field = self.field.take(rows)
        out.field = field
        out.calm = not out.windy.any()
        out.uniform = self.uniform
        if not len(self._vectors):
            out._vectors = self._vectors
            return out
        where = np.full(len(self.along_kt), -1)
        where[self._vectors] = np.arange(len(self._vectors))
        picked = where[rows]
        keep = np.flatnonzero(picked >= 0)
        out._vectors = keep
        src = picked[keep]
        for name in ("_alt_ft", "_east_kt", "_north_kt", "_track_nm", "_sin", "_cos"):
            setattr(out, name, getattr(self, name)[src])
        return out

    def at(
        self,
        distance_nm: np.ndarray,
        altitude_ft: np.ndarray,
        elapsed_s: np.ndarray | None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """(along, cross) wind of every flight at its distance and altitude, kt; a flight
        through a field at the time since 2,000 ft (None: no flight flies a field)."""
        along = self.along_kt.copy()
        cross = np.zeros_like(along)
        v = self._vectors
        if len(v):
            alt = np.broadcast_to(altitude_ft, along.shape)[v]
            d = np.broadcast_to(distance_nm, along.shape)[v]
            east = interp_rows(self._alt_ft, self._east_kt, alt)
            north = interp_rows(self._alt_ft, self._north_kt, alt)
            sin = interp_rows(self._track_nm, self._sin, d)
            cos = interp_rows(self._track_nm, self._cos, d)
            norm = np.hypot(sin, cos)
            sin, cos = sin / norm, cos / norm
            along[v] += east * sin + north * cos
            cross[v] = east * cos - north * sin
        f = self.field
        if f is not None and len(f.rows):
            along[f.rows], cross[f.rows] = f.along_cross(distance_nm, altitude_ft, elapsed_s)
        return along, cross
