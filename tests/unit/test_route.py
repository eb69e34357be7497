"""Tests of vnav_cli.route: airports, geodesic leg lengths, positions and waypoints."""

from __future__ import annotations

import itertools
import os
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from pyproj import Geod

from vnav_cli.errors import RouteError
from vnav_cli.route import NM_M, Place, build_route, find_airport

# An independent Geod, so that the checks do not go through the code under test.
GEOD = Geod(ellps="WGS84")


def _inverse_nm(a: tuple[float, float], b: tuple[float, float]) -> float:
    return GEOD.inv(a[1], a[0], b[1], b[0])[2] / NM_M


def _point(lat: float, lon: float) -> Place:
    return Place(code=None, name=None, lat=lat, lon=lon)


# --- known values ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("origin", "destination", "low_nm", "high_nm"),
    [
        ("CYUL", "CYYZ", 268.0, 275.0),  # paper: 272 nm
        ("KLAX", "KMSP", 1300.0, 1340.0),  # paper: 1,324 nm
        ("CYUL", "CYVR", 1960.0, 2000.0),  # paper: about 2,000 nm
    ],
)
def test_the_papers_routes_have_the_papers_lengths(
    origin: str, destination: str, low_nm: float, high_nm: float
) -> None:
    route = build_route([find_airport(origin), find_airport(destination)])
    assert low_nm <= route.length_nm <= high_nm


def test_wellington_salamanca_is_geographiclibs_known_distance() -> None:
    # GeographicLib's documented example: 19,959,679.267 m on WGS84.
    route = build_route([_point(-41.32, 174.81), _point(40.96, -5.50)])
    assert route.length_nm * NM_M == pytest.approx(19_959_679.267, abs=1e-3)
    assert route.leg_azimuths_deg[0] == pytest.approx(161.06766999, abs=1e-6)


def test_legs_add_up_through_a_via_point() -> None:
    places = [find_airport("CYUL"), find_airport("CYWG"), find_airport("CYVR")]
    route = build_route(places)
    first = _inverse_nm((places[0].lat, places[0].lon), (places[1].lat, places[1].lon))
    second = _inverse_nm((places[1].lat, places[1].lon), (places[2].lat, places[2].lon))
    assert route.leg_lengths_nm == pytest.approx((first, second), abs=1e-9)
    assert route.leg_start_nm == pytest.approx((0.0, first), abs=1e-9)
    assert route.length_nm == pytest.approx(first + second, abs=1e-9)
    assert route.places == tuple(places)


# --- positions -------------------------------------------------------------------------------


def test_position_at_the_ends_is_the_origin_and_the_destination_exactly() -> None:
    origin, destination = find_airport("KLAX"), find_airport("KMSP")
    route = build_route([origin, destination])
    assert route.position(0.0) == (origin.lat, origin.lon)
    assert route.position(route.length_nm) == (destination.lat, destination.lon)
    lat, lon = route.positions(np.array([0.0, route.length_nm]))
    assert (lat[0], lon[0]) == (origin.lat, origin.lon)
    assert (lat[1], lon[1]) == (destination.lat, destination.lon)


def test_position_at_a_via_point_is_the_via_point() -> None:
    places = [find_airport("CYUL"), find_airport("CYWG"), find_airport("CYVR")]
    route = build_route(places)
    assert route.position(route.leg_start_nm[1]) == (places[1].lat, places[1].lon)
    lat, lon = route.positions(np.array(route.leg_start_nm))
    assert list(zip(lat, lon, strict=True)) == [(p.lat, p.lon) for p in places[:-1]]


def test_positions_match_position_and_keep_the_shape() -> None:
    route = build_route([find_airport("CYUL"), find_airport("CYWG"), find_airport("CYVR")])
    distances_nm = np.linspace(0.0, route.length_nm, 12).reshape(3, 4)
    lat, lon = route.positions(distances_nm)
    assert lat.shape == lon.shape == (3, 4)
    for d, la, lo in zip(distances_nm.ravel(), lat.ravel(), lon.ravel(), strict=True):
        assert route.position(float(d)) == pytest.approx((la, lo), abs=1e-9)


def test_positions_of_nothing_is_nothing() -> None:
    route = build_route([find_airport("CYUL"), find_airport("CYYZ")])
    lat, lon = route.positions(np.array([]))
    assert lat.shape == lon.shape == (0,)


@pytest.mark.parametrize("distance_nm", [-0.01, 1e6, float("nan"), float("inf")])
def test_a_distance_off_the_route_is_an_error(distance_nm: float) -> None:
    route = build_route([find_airport("CYUL"), find_airport("CYYZ")])
    with pytest.raises(RouteError, match="outside the route"):
        route.position(distance_nm)
    with pytest.raises(RouteError, match="outside the route"):
        route.positions(np.array([10.0, distance_nm]))


def test_a_distance_within_the_slack_is_clipped_to_the_route() -> None:
    origin, destination = find_airport("CYUL"), find_airport("CYYZ")
    route = build_route([origin, destination])
    assert route.position(-1e-7) == (origin.lat, origin.lon)
    assert route.position(route.length_nm + 1e-7) == (destination.lat, destination.lon)


# --- waypoints -------------------------------------------------------------------------------


def test_waypoints_include_both_ends_and_the_remainder_is_last() -> None:
    origin, destination = find_airport("CYUL"), find_airport("CYYZ")
    route = build_route([origin, destination])
    waypoints = route.waypoints(25.0)
    distances_nm = [d for d, _, _ in waypoints]
    count = int(route.length_nm // 25.0)
    assert distances_nm[:-1] == pytest.approx([25.0 * i for i in range(count + 1)])
    assert distances_nm[-1] == route.length_nm
    assert waypoints[0][1:] == (origin.lat, origin.lon)
    assert waypoints[-1][1:] == (destination.lat, destination.lon)
    assert 0.0 < distances_nm[-1] - distances_nm[-2] <= 25.0


def test_an_exact_multiple_of_the_spacing_has_no_empty_last_segment() -> None:
    route = build_route([find_airport("CYUL"), find_airport("CYYZ")])
    waypoints = route.waypoints(route.length_nm / 4.0)
    assert len(waypoints) == 5
    assert waypoints[-1][0] == route.length_nm


def test_a_spacing_longer_than_the_route_gives_the_two_ends() -> None:
    route = build_route([find_airport("CYUL"), find_airport("CYYZ")])
    assert [d for d, _, _ in route.waypoints(500.0)] == [0.0, route.length_nm]


@pytest.mark.parametrize("spacing_nm", [0.0, -25.0, float("nan"), float("inf")])
def test_a_spacing_that_is_not_positive_is_an_error(spacing_nm: float) -> None:
    route = build_route([find_airport("CYUL"), find_airport("CYYZ")])
    with pytest.raises(RouteError, match="spacing"):
        route.waypoints(spacing_nm)


# --- properties ------------------------------------------------------------------------------

latitudes = st.floats(-89.0, 89.0)
longitudes = st.floats(-180.0, 180.0)


@settings(max_examples=60, deadline=None)
@given(latitudes, longitudes, latitudes, longitudes, st.floats(25.0, 500.0))
def test_summed_waypoint_legs_equal_the_geodesic_distance(
    lat1: float, lon1: float, lat2: float, lon2: float, spacing_nm: float
) -> None:
    assume(_inverse_nm((lat1, lon1), (lat2, lon2)) > 1.0)
    route = build_route([_point(lat1, lon1), _point(lat2, lon2)])
    points = [(la, lo) for _, la, lo in route.waypoints(spacing_nm)]
    summed_nm = sum(_inverse_nm(a, b) for a, b in itertools.pairwise(points))
    assert summed_nm == pytest.approx(_inverse_nm(points[0], points[-1]), abs=1e-6)
    assert summed_nm == pytest.approx(route.length_nm, abs=1e-6)


@settings(max_examples=60, deadline=None)
@given(latitudes, longitudes, latitudes, longitudes, st.floats(0.0, 1.0))
def test_positions_lie_on_the_geodesic(
    lat1: float, lon1: float, lat2: float, lon2: float, fraction: float
) -> None:
    assume(_inverse_nm((lat1, lon1), (lat2, lon2)) > 1.0)
    route = build_route([_point(lat1, lon1), _point(lat2, lon2)])
    along_nm = fraction * route.length_nm
    lat, lon = route.position(along_nm)
    assert _inverse_nm((lat1, lon1), (lat, lon)) == pytest.approx(along_nm, abs=1e-6)
    assert _inverse_nm((lat, lon), (lat2, lon2)) == pytest.approx(
        route.length_nm - along_nm, abs=1e-6
    )


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(latitudes, longitudes), min_size=3, max_size=5), st.floats(5.0, 500.0))
def test_via_points_are_on_the_route_and_waypoints_climb_in_distance(
    points: list[tuple[float, float]], spacing_nm: float
) -> None:
    assume(all(_inverse_nm(a, b) > 1.0 for a, b in itertools.pairwise(points)))
    route = build_route([_point(lat, lon) for lat, lon in points])
    assert route.length_nm == pytest.approx(
        sum(_inverse_nm(a, b) for a, b in itertools.pairwise(points)), abs=1e-6
    )
    for start_nm, (lat, lon) in zip(route.leg_start_nm, points, strict=False):
        assert _inverse_nm(route.position(start_nm), (lat, lon)) < 1e-6
    distances_nm = [d for d, _, _ in route.waypoints(spacing_nm)]
    assert distances_nm[0] == 0.0
    assert distances_nm[-1] == route.length_nm
    assert all(b > a for a, b in itertools.pairwise(distances_nm))


# --- airports and errors ---------------------------------------------------------------------


@pytest.mark.parametrize(("icao", "iata"), [("CYUL", "YUL"), ("KLAX", "lax"), ("cyvr", "YVR")])
def test_iata_and_icao_give_the_same_place(icao: str, iata: str) -> None:
    assert find_airport(icao) == find_airport(iata)
    assert find_airport(icao).code == icao.upper()


def test_an_airport_has_its_name_and_coordinates() -> None:
    montreal = find_airport("CYUL")
    assert montreal.name is not None and "Trudeau" in montreal.name
    assert (montreal.lat, montreal.lon) == pytest.approx((45.47, -73.74), abs=0.01)


@pytest.mark.parametrize("code", ["ZZZZ", "QQ9", "CY", "CYULX", ""])
def test_an_unknown_airport_is_a_route_error(code: str) -> None:
    with pytest.raises(RouteError) as caught:
        find_airport(code)
    assert str(caught.value) == (
        f"unknown airport '{code}' (not an ICAO or IATA code in airportsdata)"
    )


def test_a_route_needs_two_points() -> None:
    with pytest.raises(RouteError, match="at least 2 points"):
        build_route([find_airport("CYUL")])


def test_consecutive_identical_points_are_an_error() -> None:
    montreal = find_airport("CYUL")
    with pytest.raises(RouteError, match="same place"):
        build_route([montreal, montreal, find_airport("CYYZ")])


def test_a_latitude_off_the_globe_is_an_error() -> None:
    with pytest.raises(RouteError, match="latitude"):
        build_route([_point(91.0, 0.0), _point(0.0, 0.0)])


def test_importing_the_module_loads_neither_pyproj_nor_airports() -> None:
    code = (
        "import sys, vnav_cli.route; "
        "sys.exit(int('pyproj' in sys.modules or 'airportsdata' in sys.modules))"
    )
    assert subprocess.run([sys.executable, "-c", code], check=False).returncode == 0


def test_fast_airport_scan_agrees_with_airportsdata() -> None:
    """find_airport scans airports.csv for speed; it must agree with airportsdata.load()."""
    import random

    import airportsdata

    from vnav_cli.route import find_airport as find

    icao = airportsdata.load()
    iata = airportsdata.load("IATA")
    rng = random.Random(7)
    for code in rng.sample(sorted(icao), 200):
        place = find(code)
        assert (place.lat, place.lon) == (float(icao[code]["lat"]), float(icao[code]["lon"]))
    for code in rng.sample(sorted(iata), 200):
        place = find(code)
        assert (place.lat, place.lon) == (float(iata[code]["lat"]), float(iata[code]["lon"]))


def test_positions_many_gives_each_routes_positions() -> None:
    """positions_many, on routes of one leg and of several mixed, gives Route.positions'
    numbers exactly (the points at leg starts and at the destination included)."""
    import random

    from vnav_cli.route import positions_many

    codes = ["KLAX", "KMSP", "KJFK", "CYUL", "CYVR", "EGLL", "LFPG", "LEMD", "OMDB"]
    pick, rng = random.Random(3), np.random.default_rng(3)
    routes, distances = [], []
    for _ in range(50):
        a, b, c = pick.sample(codes, 3)
        places = [find_airport(x) for x in ((a, b) if pick.random() < 0.5 else (a, c, b))]
        route = build_route(places)
        routes.append(route)
        inner = rng.uniform(0.0, route.length_nm, 6)
        distances.append(np.sort(np.r_[0.0, inner, route.leg_start_nm, route.length_nm]))
    for (lat, lon), route, d in zip(
        positions_many(routes, distances), routes, distances, strict=True
    ):
        want_lat, want_lon = route.positions(d)
        assert np.array_equal(lat, want_lat) and np.array_equal(lon, want_lon)


def test_a_route_pickled_into_another_process_is_the_same_key_there() -> None:
    """A route keeps its hash once made (it keys the batch's caches), but does not pickle it:
    a text's hash differs between processes, and a stale one would miss every cache there."""
    import pickle

    route = build_route((find_airport("CYUL"), find_airport("CYVR")))
    hash(route)  # made, and kept
    assert "_hash" not in pickle.loads(pickle.dumps(route)).__dict__
    code = (
        "import pickle, sys; r = pickle.loads(sys.stdin.buffer.read()); "
        "from vnav_cli.route import build_route, find_airport; "
        "s = build_route((find_airport('CYUL'), find_airport('CYVR'))); "
        "print(hash(r) == hash(s), {s: 'found'}.get(r))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code],
        input=pickle.dumps(route),
        capture_output=True,
        check=True,
        env={**os.environ, "PYTHONHASHSEED": "12345"},
    )
    assert out.stdout.decode().split() == ["True", "found"]
