"""A gridded field of wind and temperature on pressure levels, and its interpolation.

The field is held as plain arrays (no xarray: reading a file is `vnav_cli.weather.read`'s job,
costing with a field already read needs only numpy). Its four axes are time (POSIX seconds),
pressure altitude (ft, ascending: the levels' pressures through the ISA), latitude and
longitude (degrees, ascending); its values the east and north wind components (kt) and the
deviation from the ISA temperature at the level's pressure altitude (C), which is what the
PDB's tables and the atmosphere model take (method.md 3).

A point is interpolated linearly along each axis (quadrilinear). A point outside the field's
area, levels or times is an error naming which, never an extrapolation; a global field wraps
in longitude, and a field of a single time holds at every time.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime

import numpy as np

from vnav_cli.errors import VnavError

#: The axes, in the order of the value arrays.
AXES = ("time", "level", "latitude", "longitude")
#: 1 at the corners of a cell (16, in sample's order) on its upper longitude, else 0.
_UPPER_LON = np.arange(16, dtype=np.intp) & 1


class WeatherError(VnavError):
    """A weather field that cannot be read or does not cover a flight."""


def iso_time(time_s: float) -> str:
    """A POSIX time as ISO 8601 UTC, to the minute: 2026-12-15T10:00Z."""
    return datetime.fromtimestamp(time_s, UTC).strftime("%Y-%m-%dT%H:%MZ")


@dataclass(frozen=True)
class WeatherField:
    """Wind and temperature on a (time, level, latitude, longitude) grid."""

    source: str  # the file, for messages
    time_s: np.ndarray  # (T,) POSIX seconds, ascending
    altitude_ft: np.ndarray  # (L,) pressure altitudes of the levels, ascending
    level_hpa: np.ndarray  # (L,) the levels' pressures, same order
    lat_deg: np.ndarray  # (Y,) ascending
    lon_deg: np.ndarray  # (X,) ascending, within one turn
    east_kt: np.ndarray  # (T, L, Y, X)
    north_kt: np.ndarray
    isa_dev_c: np.ndarray

    def __post_init__(self) -> None:
        shape = (len(self.time_s), len(self.altitude_ft), len(self.lat_deg), len(self.lon_deg))
        for name in ("east_kt", "north_kt", "isa_dev_c"):
            if getattr(self, name).shape != shape:
                raise WeatherError(f"{self.source}: {name} is not on the field's {shape} grid")
        for axis, values in zip(AXES, self._axes(), strict=True):
            if values.size > 1 and not np.all(np.diff(values) > 0.0):
                raise WeatherError(f"{self.source}: the {axis} axis is not strictly monotonic")

    def _stacked(self) -> np.ndarray:
        """The three values of every node as rows, (3, nodes): one gather of all corners."""
        cached = self.__dict__.get("_stacked_values")
        if cached is None:
            cached = np.stack([self.east_kt.ravel(), self.north_kt.ravel(), self.isa_dev_c.ravel()])
            object.__setattr__(self, "_stacked_values", cached)
        return cached

    def _lon_wrapped(self) -> np.ndarray:
        """The longitudes, with the first again one turn on when the field is global."""
        cached = self.__dict__.get("_lon_wrapped_values")
        if cached is None:
            lon = self.lon_deg
            cached = np.append(lon, lon[0] + 360.0) if self.wraps else lon
            object.__setattr__(self, "_lon_wrapped_values", cached)
        return cached

    def _axes(self) -> tuple[np.ndarray, ...]:
        return self.time_s, self.altitude_ft, self.lat_deg, self.lon_deg

    @property
    def wraps(self) -> bool:
        """A global field in longitude: its last column is followed by its first, 360 on, a
        step of the grid's one step (a regional field across 180 degrees, 170..190 read as
        -175, -170, 170, 175, 180, ends a step short of its first too: its gap is no step)."""
        lon = self.lon_deg
        if lon.size < 2:
            return False
        step = lon[1] - lon[0]
        slack = step_slack(abs(step))
        if not np.allclose(np.diff(lon), step, rtol=0.0, atol=slack):
            return False
        return bool(abs(lon[-1] + step - (lon[0] + 360.0)) <= slack)

    def longitude(self, lon_deg: np.ndarray) -> np.ndarray:
        """Longitudes brought into the field's turn: lon0 <= x < lon0 + 360."""
        lon0 = float(self.lon_deg[0])
        offset = np.asarray(lon_deg, dtype=np.float64) - lon0
        # (np.mod leaves an offset within 0..360 as it is, a zero +0.0: the same bits without
        # its cost, a tenth of a sample's, when every point is in the turn, as nearly always)
        if not (offset.size and offset.min() >= 0.0 and offset.max() < 360.0):
            offset = np.mod(offset, 360.0)
        return lon0 + offset

    def outside(
        self, time_s: np.ndarray, altitude_ft: np.ndarray, lat_deg: np.ndarray, lon_deg: np.ndarray
    ) -> str | None:
        """What the first point outside the field is outside of (None: all are inside)."""
        for what, values, grid, show, bad in self._checks(time_s, altitude_ft, lat_deg, lon_deg):
            if bad.any():
                v = float(values.ravel()[np.flatnonzero(bad)[0]])
                lo, hi = float(grid[0]), float(grid[-1])
                span = (
                    f"{lo:.2f}..{hi:.2f} deg"
                    if what.endswith("(longitude)")
                    else (f"{show(lo)}..{show(hi)}")
                )
                leaves = f"{self.source}: the flight leaves the field's {what}"
                return f"{leaves}: {show(v)} is outside {span}"
        return None

    def inside(
        self, time_s: np.ndarray, altitude_ft: np.ndarray, lat_deg: np.ndarray, lon_deg: np.ndarray
    ) -> np.ndarray:
        """Which points (arrays of one shape) are inside the field (`outside` says why not)."""
        ok = np.ones(np.shape(time_s), dtype=bool)
        for *_, bad in self._checks(time_s, altitude_ft, lat_deg, lon_deg):
            ok &= ~bad
        return ok

    def _checks(
        self, time_s: np.ndarray, altitude_ft: np.ndarray, lat_deg: np.ndarray, lon_deg: np.ndarray
    ) -> list[tuple[str, np.ndarray, np.ndarray, Callable[[float], str], np.ndarray]]:
        """(what, the values, the grid, how to show a value, which are outside) of each axis."""
        t, h, y = (np.asarray(a, dtype=np.float64) for a in (time_s, altitude_ft, lat_deg))
        lon = np.asarray(lon_deg, dtype=np.float64)
        checks: list[tuple[str, np.ndarray, np.ndarray, Callable[[float], str]]] = [
            # (a field of one time, a single analysis or forecast step, holds at every time)
            ("times", t, self.time_s, iso_time),
            ("levels", h, self.altitude_ft, lambda v: f"{v:,.0f} ft"),
            ("area (latitude)", y, self.lat_deg, lambda v: f"{v:.2f} deg"),
        ]
        out = []
        for what, values, grid, show in checks:
            if what == "times" and self.time_s.size == 1:
                bad = np.zeros(values.shape, dtype=bool)
            else:
                bad = ~((values >= grid[0] - _slack(grid)) & (values <= grid[-1] + _slack(grid)))
            out.append((what, values, grid, show, bad))
        if self.wraps:
            bad = np.zeros(lon.shape, dtype=bool)
        else:
            bad = self.longitude(lon) > self.lon_deg[-1] + _slack(self.lon_deg)

        def show_lon(v: float) -> str:
            return f"{v:.2f} deg"

        out.append(("area (longitude)", lon, self.lon_deg, show_lon, bad))
        return out

    def sample(
        self, time_s: np.ndarray, altitude_ft: np.ndarray, lat_deg: np.ndarray, lon_deg: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(east wind kt, north wind kt, ISA deviation C) at points (arrays broadcast together).

        Points are clamped onto the grid: call `outside` first to refuse points beyond it.
        """
        t, h, y, x = np.broadcast_arrays(
            np.asarray(time_s, dtype=np.float64),
            np.asarray(altitude_ft, dtype=np.float64),
            np.asarray(lat_deg, dtype=np.float64),
            self.longitude(lon_deg),
        )
        shape, n = t.shape, t.size
        if not n:
            return np.zeros(shape), np.zeros(shape), np.zeros(shape)
        grids = self._grids()
        # each axis's lower node (the cell's first corner's flat index) and fraction
        flat: np.ndarray | int = 0
        fractions = []
        for grid, q in zip(grids, (t, h, y, x), strict=True):
            i, f = grid.cell(q.ravel())
            flat = flat + i * grid.stride
            fractions.append(f)
        lon_i = i
        index = self._corner_offsets()[:, None] + flat  # (16 corners, points) flat nodes
        if grids[3].wraps:  # the wrapped column is the first
            index += _UPPER_LON[:, None] * ((lon_i + 1) % self.lon_deg.size - lon_i - 1)
        # (3 values, 16 corners, points), reduced in pairs along each axis, the last (the
        # corners' fastest bit) first: v0 * (1 - f) + v1 * f, which is v0 exactly at f = 0
        values = self._stacked().take(index, axis=1)
        for f in reversed(fractions):
            pairs = values.reshape(3, -1, 2, n)
            values = pairs[:, :, 0] * (1.0 - f) + pairs[:, :, 1] * f
        east, north, isa = values.reshape(3, *shape)
        return east, north, isa

    def _grids(self) -> tuple[_Grid, ...]:
        """The four axes as `_Grid`s, made once: time, level, latitude, longitude (wrapped)."""
        cached = self.__dict__.get("_grid_axes")
        if cached is None:
            n_lon = self.lon_deg.size
            strides = (self.east_kt[0].size, self.east_kt[0, 0].size, n_lon, 1)
            axes = (*self._axes()[:3], self._lon_wrapped())
            wraps = (False, False, False, self._lon_wrapped().size > n_lon)
            cached = tuple(_Grid(g, s, w) for g, s, w in zip(axes, strides, wraps, strict=True))
            object.__setattr__(self, "_grid_axes", cached)
        return cached

    def _corner_offsets(self) -> np.ndarray:
        """(16,) flat offsets of a cell's corners from its lowest node, (t, h, y, x) bits in
        that order (the last fastest); an axis of one node adds nothing."""
        cached = self.__dict__.get("_corner_offset_values")
        if cached is None:
            steps = np.array([g.stride if g.nodes > 1 else 0 for g in self._grids()])
            bits = (np.arange(16)[:, None] >> np.arange(3, -1, -1)[None, :]) & 1
            cached = (bits @ steps).astype(np.intp)
            object.__setattr__(self, "_corner_offset_values", cached)
        return cached


class _Grid:
    """One axis of a field, with what finding a point's cell on it needs, computed once."""

    def __init__(self, nodes: np.ndarray, stride: int, wraps: bool) -> None:
        self.nodes = nodes.size
        self.stride = stride  # flat index step of a node on this axis
        self.wraps = wraps  # the last node is the first again (a global field's longitude)
        self.all = np.ascontiguousarray(nodes)
        self.interior = np.ascontiguousarray(nodes[1:-1])
        self.lower = np.ascontiguousarray(nodes[:-1])
        self.span = nodes[1:] - nodes[:-1]  # (each cell's width, as grid[i + 1] - grid[i])
        # An evenly spaced axis (time, latitude and longitude of ERA5 and GFS fields, their
        # 32-bit coordinates included): a point's cell is found by division, then corrected
        # to the nodes themselves, which no node a quarter of a step off the even spacing can
        # leave more than one cell wrong (a third of the time of searchsorted's binary search
        # on a 0.25 degree grid's 1,440 longitudes; the same cells).
        self.step = 0.0
        if self.nodes > 2:
            step = float(nodes[-1] - nodes[0]) / (self.nodes - 1)
            even = nodes[0] + step * np.arange(self.nodes)
            if step > 0.0 and float(np.max(np.abs(nodes - even))) <= 0.25 * step:
                self.step = step

    def cell(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Lower node index and fraction of q in the grid, clamped onto it (one node: 0, 0)."""
        if self.nodes == 1:
            return np.zeros(q.shape, dtype=np.intp), np.zeros(q.shape)
        # the interior nodes at or below q: the lower node of q's cell, clamped to the first
        # and last cells (NaN too, at the last, as searchsorted on the whole grid places it)
        i = self._lower_node(q)
        return i, np.minimum(np.maximum((q - self.lower[i]) / self.span[i], 0.0), 1.0)

    def _lower_node(self, q: np.ndarray) -> np.ndarray:
        """interior.searchsorted(q, side="right"): the lower node of each point's cell,
        clamped to the first and last cells. On an evenly spaced axis, by division and one
        correction each way (within a quarter step of even, the division is at most one cell
        off); a NaN then gets the first cell, not the last, and its fraction is NaN either
        way, as is what it interpolates."""
        if not self.step:
            return self.interior.searchsorted(q, side="right")
        last = self.nodes - 2
        guess = np.fmin(np.fmax(np.floor((q - self.all[0]) / self.step), 0.0), float(last))
        i = guess.astype(np.intp)
        i += (i < last) & (q >= self.all.take(i + 1))
        i -= (i > 0) & (q < self.all.take(i))
        return i


def step_slack(step: float) -> float:
    """How much two steps of a grid may differ and be one step: 1e-4 of it, or 1e-4 degree, as
    32-bit longitudes of a 0.1 or 0.3 degree grid are up to 1.5e-5 degree off near 360 (359.7
    is 359.70001220703125); a global field of them was read as a regional one with a seam at
    an arbitrary meridian (found by a hostile-input review)."""
    return max(1e-4 * step, 1e-4)


def _slack(grid: np.ndarray) -> float:
    """Round-off allowed beyond a grid's ends."""
    span = float(grid[-1] - grid[0]) if grid.size > 1 else abs(float(grid[0]))
    return 1e-9 * max(span, 1.0)
