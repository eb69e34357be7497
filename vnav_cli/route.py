"""Airports and great-circle (WGS84 geodesic) routes: legs, positions and equidistant waypoints.

Every geodesic computation goes through vnav_cli/geodesic.py (one `pyproj.Geod(ellps="WGS84")`,
whose answers to a command's first few problems are kept on disk). pyproj takes longitude first
and works in metres; this module converts to nautical miles (1852 m) the moment a value leaves
pyproj, so everything outside it is (lat, lon) in degrees and distances in nm.
Airports come from the `airportsdata` package, loaded on first use (never at import time).
"""

from __future__ import annotations

import bisect
import functools
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import numpy.typing as npt

from vnav_cli import geodesic
from vnav_cli.errors import RouteError

NM_M = 1852.0
# A distance this close outside the route is rounding, not a caller's mistake.
SLACK_NM = 1e-6
# Two consecutive points closer than this make a leg with no direction.
MIN_LEG_NM = 1e-6


@dataclass(frozen=True)
class Place:
    """A point of a route: an airport (code and name) or a bare latitude/longitude in degrees."""

    code: str | None
    name: str | None
    lat: float
    lon: float
    elevation_ft: float | None = None  # an airport's, from airportsdata; None for a bare point

    def label(self) -> str:
        """A short text for messages: the code, else the name, else 'lat,lon'."""
        if self.code:
            return self.code
        if self.name:
            return self.name
        return f"{self.lat:.4f},{self.lon:.4f}"


@functools.cache
def _airports_by_icao() -> dict[str, Any]:
    import airportsdata

    return airportsdata.load()


def all_airports() -> dict[str, Any]:
    """Every airport of airportsdata by ICAO code (loaded once, about 0.3 s)."""
    return _airports_by_icao()


@functools.cache
def _airports_by_iata() -> dict[str, Any]:
    import airportsdata

    return airportsdata.load("IATA")


_AIRPORTS_HEADER = '"icao","iata","name","city","subd","country","elevation","lat","lon"'


@functools.cache
def _airports_bytes() -> bytes | None:
    """The bytes of airportsdata's own airports.csv, or None if its layout is not the known one
    (its header, "\\n" line ends).

    Finding one line in them is about 20 times faster than `airportsdata.load()`, which builds a
    dict of all 28,000 airports, and several times faster than decoding the text and searching
    it with a regular expression: that matters for a command that must answer in a third of a
    second.
    """
    from importlib.resources import files

    try:
        data = files("airportsdata").joinpath("airports.csv").read_bytes()
    except (ModuleNotFoundError, OSError):
        return None
    return data if data.startswith(_AIRPORTS_HEADER.encode()) and b"\r" not in data else None


@functools.cache
def _airports_csv() -> str | None:
    """The text of airports.csv (as _airports_bytes), or None."""
    data = _airports_bytes()
    return None if data is None else data.decode("utf-8")


def _airport_line(data: bytes, key: str) -> str | None:
    """The first line of airports.csv whose ICAO (4 letters) or IATA (3) code is key."""
    code = key.encode("utf-8")
    if len(key) == 4:  # the line's first field; the header's is lower case
        at = data.find(b'\n"' + code + b'",')
        start = at + 1
    else:  # the second field: the first is a quoted ICAO code (or empty)
        at = data.find(b'","' + code + b'",')
        while at >= 0:
            start = data.rfind(b"\n", 0, at) + 1
            if data[start : start + 1] == b'"' and b'"' not in data[start + 1 : at]:
                break
            at = data.find(b'","' + code + b'",', at + 1)
    if at < 0:
        return None
    end = data.find(b"\n", start)
    return data[start : end if end >= 0 else len(data)].decode("utf-8")


#: After this many scans of airports.csv, index it whole: a batch looks up many airports.
_SCANS_BEFORE_INDEX = 3
_scans = [0]


@functools.cache
def _airport_index() -> dict[str, str]:
    """Every airport's line of airports.csv by ICAO and by IATA code (the first row wins, as a
    scan finds it); a line is parsed only when its airport is asked for."""
    text = _airports_csv()
    index: dict[str, str] = {}
    if text is None:
        return index
    lines = text.splitlines()
    for line in lines[1:]:
        # every line starts "ICAO","IATA", (codes hold no quotes or commas)
        icao, iata, _rest = line[1:].split('","', 2)
        index.setdefault(icao, line)
        if iata:
            index.setdefault("iata:" + iata, line)
    return index


def _scan_airport(key: str) -> dict[str, Any] | None:
    """Find one airport's row in airports.csv by ICAO (first column) or IATA (second) code."""
    _scans[0] += 1
    data = _airports_bytes()
    if data is None:
        by_code = _airports_by_icao() if len(key) == 4 else _airports_by_iata()
        return by_code.get(key)
    if _scans[0] > _SCANS_BEFORE_INDEX or _airport_index.cache_info().currsize:  # (built)
        line = _airport_index().get(key if len(key) == 4 else "iata:" + key)
    else:
        line = _airport_line(data, key)
    if line is None:
        return None
    import csv

    rows = list(csv.reader([data[: data.find(b"\n")].decode("utf-8"), line]))
    row = dict(zip(rows[0], rows[1], strict=False))
    return {
        "icao": row["icao"],
        "name": row["name"],
        "lat": row["lat"],
        "lon": row["lon"],
        "elevation": row.get("elevation", ""),
    }


# Scanning airports.csv costs milliseconds: a batch of flights asks for the same few airports.
@functools.lru_cache(maxsize=4096)
def find_airport(code: str) -> Place:
    """The airport of an ICAO (4 letters) or IATA (3 letters) code, case-insensitive."""
    key = code.strip().upper()
    entry = _scan_airport(key) if len(key) in (3, 4) and key.isalnum() else None
    if entry is None:
        shown = code if code.isprintable() else repr(code)[1:-1]
        raise RouteError(f"unknown airport '{shown}' (not an ICAO or IATA code in airportsdata)")
    return Place(
        code=entry["icao"] or key,
        name=entry["name"] or None,
        lat=float(entry["lat"]),
        lon=float(entry["lon"]),
        elevation_ft=_elevation_ft(entry.get("elevation", "")),
    )


def _elevation_ft(text: str) -> float | None:
    """airportsdata's elevation (ft) of an airport, None when it gives none."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if -2000.0 <= value <= 20000.0 else None


def inverse_nm(start: Place, end: Place) -> tuple[float, float]:
    """Geodesic distance (nm) and initial azimuth (degrees from true north) from start to end."""
    azimuth_deg, _, distance_m = geodesic.inverse(start.lon, start.lat, end.lon, end.lat)
    return distance_m / NM_M, azimuth_deg


def _check_place(place: Place, index: int) -> None:
    if not (math.isfinite(place.lat) and -90.0 <= place.lat <= 90.0):
        raise RouteError(f"point {index} ({place.label()}): latitude {place.lat} is not in -90..90")
    if not (math.isfinite(place.lon) and -180.0 <= place.lon <= 180.0):
        raise RouteError(
            f"point {index} ({place.label()}): longitude {place.lon} is not in -180..180"
        )


@dataclass(frozen=True)
class Route:
    """A route of geodesic legs through places (origin, via..., destination); distances in nm."""

    places: tuple[Place, ...]
    leg_lengths_nm: tuple[float, ...]
    leg_start_nm: tuple[float, ...]
    leg_azimuths_deg: tuple[float, ...]
    length_nm: float

    # A route is a key of the caches of a batch (its samples along the way, its places'
    # positions) some eight times a flight: its hash, of every place's fields, is made once.
    # It is not pickled: the hash of a text differs from one process to the next.
    def __hash__(self) -> int:
        cached: int | None = self.__dict__.get("_hash")
        if cached is None:
            legs = (self.leg_lengths_nm, self.leg_start_nm, self.leg_azimuths_deg)
            cached = hash((self.places, *legs, self.length_nm))
            object.__setattr__(self, "_hash", cached)
        return cached

    def __getstate__(self) -> dict[str, Any]:
        return {k: v for k, v in self.__dict__.items() if k != "_hash"}

    def _checked(self, distances_nm: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
        if distances_nm.size == 0:
            return distances_nm
        low, high = float(np.min(distances_nm)), float(np.max(distances_nm))
        if not (low >= -SLACK_NM and high <= self.length_nm + SLACK_NM):
            bad = low if not low >= -SLACK_NM else high
            raise RouteError(f"distance {bad} nm is outside the route (0..{self.length_nm:.3f} nm)")
        return np.clip(distances_nm, 0.0, self.length_nm)

    def position(self, distance_nm: float) -> tuple[float, float]:
        """(lat, lon) in degrees of the point distance_nm along the route from the origin."""
        if not (-SLACK_NM <= distance_nm <= self.length_nm + SLACK_NM):
            raise RouteError(
                f"distance {distance_nm} nm is outside the route (0..{self.length_nm:.3f} nm)"
            )
        if distance_nm >= self.length_nm:
            end = self.places[-1]
            return end.lat, end.lon
        distance_nm = max(distance_nm, 0.0)
        leg = bisect.bisect_right(self.leg_start_nm, distance_nm) - 1
        start = self.places[leg]
        along_m = (distance_nm - self.leg_start_nm[leg]) * NM_M
        if along_m == 0.0:
            return start.lat, start.lon
        lon, lat, _ = geodesic.forward(start.lon, start.lat, self.leg_azimuths_deg[leg], along_m)
        return float(lat), float(lon)

    def _forward(
        self, flat: npt.NDArray[np.float64]
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(lon, lat, back azimuth) of points along the route (checked distances, flat): the
        forward geodesic problem from each point's leg start, one call per leg."""
        lon, lat, back = (np.empty_like(flat) for _ in range(3))
        leg_of = np.searchsorted(np.asarray(self.leg_start_nm), flat, side="right") - 1
        leg_of = np.clip(leg_of, 0, len(self.places) - 2)
        for leg, start in enumerate(self.places[:-1]):
            on_leg = leg_of == leg
            count = int(np.count_nonzero(on_leg))
            if count == 0:
                continue
            lon[on_leg], lat[on_leg], back[on_leg] = geodesic.forward(
                np.full(count, start.lon),
                np.full(count, start.lat),
                np.full(count, self.leg_azimuths_deg[leg]),
                (flat[on_leg] - self.leg_start_nm[leg]) * NM_M,
            )
            # The leg's start point exactly, not the forward solution's last-bit rounding of it.
            at_start = on_leg & (flat == self.leg_start_nm[leg])
            lat[at_start], lon[at_start] = start.lat, start.lon
        return lon, lat, back

    def points(
        self, distances_nm: npt.ArrayLike
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(lat, lon, true track) arrays in degrees of the points distances_nm along the route
        (any shape), from one forward geodesic problem each. The track is the geodesic's
        azimuth there (0..360; a great circle's changes along it); at a via point, the next
        leg's."""
        requested = np.asarray(distances_nm, dtype=np.float64)
        flat = self._checked(requested.ravel())
        lon, lat, back = self._forward(flat)
        at_end = flat >= self.length_nm  # likewise the destination
        lat[at_end] = self.places[-1].lat
        lon[at_end] = self.places[-1].lon
        shape = requested.shape
        return lat.reshape(shape), lon.reshape(shape), np.mod(back + 180.0, 360.0).reshape(shape)

    def positions(
        self, distances_nm: npt.ArrayLike
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
        """(lat, lon) arrays in degrees of the points distances_nm along the route (any shape)."""
        lat, lon, _track = self.points(distances_nm)
        return lat, lon

    def track_deg(self, distances_nm: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """The true track (degrees, 0..360) at distances along the route (Route.points)."""
        return self.points(distances_nm)[2]

    def waypoints(self, spacing_nm: float) -> list[tuple[float, float, float]]:
        """(distance_nm, lat, lon) every spacing_nm from the origin, then the destination.

        The spacing runs over the whole route: a via point is passed, not added as a waypoint.
        """
        if not (math.isfinite(spacing_nm) and spacing_nm > 0.0):
            raise RouteError(f"waypoint spacing {spacing_nm} nm must be a positive number")
        # A remainder shorter than the slack is merged into the last interval, not kept as a
        # zero-length segment.
        count = max(1, math.ceil((self.length_nm - SLACK_NM) / spacing_nm))
        distances_nm = np.append(np.arange(count) * spacing_nm, self.length_nm)
        lat, lon = self.positions(distances_nm)
        return [
            (float(d), float(la), float(lo))
            for d, la, lo in zip(distances_nm, lat, lon, strict=True)
        ]


def build_route(places: Sequence[Place]) -> Route:
    """The geodesic route through places: origin, any via points, destination."""
    points = tuple(places)
    if len(points) < 2:
        raise RouteError(
            f"a route needs at least 2 points (origin and destination), got {len(points)}"
        )
    for index, place in enumerate(points):
        _check_place(place, index)
    lengths_nm: list[float] = []
    azimuths_deg: list[float] = []
    for index, (start, end) in enumerate(itertools.pairwise(points)):
        length_nm, azimuth_deg = inverse_nm(start, end)
        if length_nm < MIN_LEG_NM:
            raise RouteError(
                f"points {index} ({start.label()}) and {index + 1} ({end.label()}) are the same "
                "place; consecutive points of a route must differ"
            )
        lengths_nm.append(length_nm)
        azimuths_deg.append(azimuth_deg)
    starts_nm = [0.0]
    for length_nm in lengths_nm[:-1]:
        starts_nm.append(starts_nm[-1] + length_nm)
    return Route(
        places=points,
        leg_lengths_nm=tuple(lengths_nm),
        leg_start_nm=tuple(starts_nm),
        leg_azimuths_deg=tuple(azimuths_deg),
        length_nm=starts_nm[-1] + lengths_nm[-1],
    )


def positions_many(
    routes: Sequence[Route], distances_nm: Sequence[npt.ArrayLike]
) -> list[tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]]:
    """Route.positions for many routes at once: one geodesic call for all of them (points_many).
    An object that is not a Route but has `positions` (a test's flat route) is asked for its
    own."""
    if not all(isinstance(r, Route) for r in routes):
        return [
            r.positions(np.asarray(d, dtype=np.float64))
            for r, d in zip(routes, distances_nm, strict=True)
        ]
    return [(lat, lon) for lat, lon, _track in points_many(routes, distances_nm)]


Points = tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]


def points_many(routes: Sequence[Route], distances_nm: Sequence[npt.ArrayLike]) -> list[Points]:
    """Route.points for many routes at once: one geodesic call for all of them.

    The same numbers as calling each route's points (the same forward problem, point by point,
    and the same exact end points); for batch runs, where one call per flight would cost more
    than the flight's costing. An object that is not a Route but has `points` (a test's flat
    route) is asked for its own.
    """
    if not all(isinstance(r, Route) for r in routes):
        return [
            r.points(np.asarray(d, dtype=np.float64))
            for r, d in zip(routes, distances_nm, strict=True)
        ]
    flats = [
        route._checked(np.asarray(d, dtype=np.float64).ravel())
        for route, d in zip(routes, distances_nm, strict=True)
    ]
    if not flats:
        return []
    counts = [f.size for f in flats]
    flat = np.concatenate(flats)
    # every leg of every route in one table; a point's leg found within its own route's legs
    # (most batch routes have one leg, found without a search)
    first_leg = np.cumsum([0] + [len(r.places) - 1 for r in routes])
    leg = np.concatenate(
        [
            np.full(f.size, first_leg[k])
            if len(r.places) == 2
            else first_leg[k]
            + np.clip(
                np.searchsorted(np.asarray(r.leg_start_nm), f, side="right") - 1,
                0,
                len(r.places) - 2,
            )
            for k, (r, f) in enumerate(zip(routes, flats, strict=True))
        ]
    )
    starts = [p for r in routes for p in r.places[:-1]]
    lon0 = np.array([p.lon for p in starts])[leg]
    lat0 = np.array([p.lat for p in starts])[leg]
    azimuth = np.array([a for r in routes for a in r.leg_azimuths_deg])[leg]
    leg_start = np.array([d for r in routes for d in r.leg_start_nm])[leg]
    along_m = (flat - leg_start) * NM_M
    lon, lat, back = geodesic.forward(lon0, lat0, azimuth, along_m)
    lat, lon = np.array(lat), np.array(lon)
    at_start = along_m == 0.0  # a leg's start point exactly, as Route.positions gives it
    lat[at_start], lon[at_start] = lat0[at_start], lon0[at_start]
    ends = [r.places[-1] for r in routes]
    at_end = flat >= np.repeat([r.length_nm for r in routes], counts)  # likewise the destination
    lat[at_end] = np.repeat([p.lat for p in ends], counts)[at_end]
    lon[at_end] = np.repeat([p.lon for p in ends], counts)[at_end]
    cuts = np.cumsum(counts)[:-1]
    track = np.mod(np.asarray(back) + 180.0, 360.0)
    return list(zip(np.split(lat, cuts), np.split(lon, cuts), np.split(track, cuts), strict=True))
