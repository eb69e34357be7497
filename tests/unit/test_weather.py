"""Gridded weather fields: interpolation, the producers' file layouts, plans and costing.

The files are written in the tests in exactly the layouts their producers write
(vnav_cli/weather/files.py: the CDS's ERA5 NetCDF, NCEP's GFS GRIB2).
"""

from __future__ import annotations

import dataclasses
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from vnav_cli import atmosphere as atm
from vnav_cli.atmosphere import KT_M_S
from vnav_cli.costing import cost_plan_text
from vnav_cli.errors import VnavError
from vnav_cli.weather.field import WeatherError, WeatherField
from vnav_cli.weather.files import Grid, jet_stream, write_era5_netcdf, write_gfs_grib2
from vnav_cli.weather.read import clear_cache, read_field

pytestmark = pytest.mark.needs_extra("weather")

T0 = datetime(2026, 12, 15, 10, tzinfo=UTC).timestamp()
LEVELS_HPA = np.array([1000.0, 850.0, 700.0, 500.0, 400.0, 300.0, 250.0, 200.0, 150.0])


def _field(values: np.ndarray | None = None) -> WeatherField:
    """A small field with distinct values at every node (or the given ones)."""
    shape = (2, 3, 4, 5)
    rng = np.random.default_rng(7)
    v = rng.normal(size=shape) * 30.0 if values is None else values
    return WeatherField(
        source="f.nc",
        time_s=T0 + 3600.0 * np.arange(2),
        altitude_ft=np.array([10000.0, 20000.0, 35000.0]),
        level_hpa=np.array([697.0, 466.0, 238.0]),
        lat_deg=np.array([40.0, 41.0, 42.0, 43.0]),
        lon_deg=np.array([-80.0, -79.0, -78.0, -77.0, -76.0]),
        east_kt=v,
        north_kt=-v,
        isa_dev_c=v / 10.0,
    )


# --- interpolation ------------------------------------------------------------------------------


@given(st.integers(0, 1), st.integers(0, 2), st.integers(0, 3), st.integers(0, 4))
def test_exact_at_nodes(i: int, j: int, k: int, n: int) -> None:
    f = _field()
    east, north, isa = f.sample(f.time_s[i], f.altitude_ft[j], f.lat_deg[k], f.lon_deg[n])
    assert float(east) == pytest.approx(f.east_kt[i, j, k, n], abs=1e-9)
    assert float(north) == pytest.approx(f.north_kt[i, j, k, n], abs=1e-9)
    assert float(isa) == pytest.approx(f.isa_dev_c[i, j, k, n], abs=1e-9)


@given(
    st.floats(0.0, 1.0), st.floats(0.0, 1.0), st.floats(0.0, 1.0), st.floats(0.0, 1.0)
)  # fmt: skip
def test_bounded_by_the_grid(a: float, b: float, c: float, d: float) -> None:
    f = _field()
    east, _, _ = f.sample(
        f.time_s[0] + a * 3600.0, 10000.0 + b * 25000.0, 40.0 + 3.0 * c, -80.0 + 4.0 * d
    )
    assert f.east_kt.min() - 1e-9 <= float(east) <= f.east_kt.max() + 1e-9


@given(
    st.integers(3, 400),
    st.floats(0.01, 10.0),
    st.sampled_from([0.0, 1e-9, 1.5e-5, 0.1, 0.24, 0.3, 0.49]),
    st.integers(0, 2**32 - 1),
)
def test_a_cell_found_by_division_is_the_binary_searchs(
    nodes: int, step: float, jitter: float, seed: int
) -> None:
    """On an evenly spaced axis (or one a little off, as 32-bit coordinates are), a point's
    cell is found by division and corrected to the nodes: the same cell as searchsorted, at
    the nodes, a bit either side of them, beyond both ends and at infinities."""
    from vnav_cli.weather.field import _Grid

    rng = np.random.default_rng(seed)
    axis = -50.0 + step * (np.arange(nodes) + rng.uniform(-jitter, jitter, nodes))
    axis.sort()
    if not np.all(np.diff(axis) > 0.0):
        return
    grid = _Grid(axis, 1, False)
    span = axis[-1] - axis[0]
    q = np.concatenate(
        [
            rng.uniform(axis[0] - span, axis[-1] + span, 500),
            axis,
            np.nextafter(axis, np.inf),
            np.nextafter(axis, -np.inf),
            [np.inf, -np.inf],
        ]
    )
    assert (grid._lower_node(q) == grid.interior.searchsorted(q, side="right")).all()
    if jitter <= 0.1:  # (well within a quarter step of even: found by division)
        assert grid.step > 0.0


def test_linear_between_nodes_by_hand() -> None:
    """Half way in time and altitude, a quarter in latitude: the mean of the corners, weighted."""
    f = _field()
    east, _, _ = f.sample(T0 + 1800.0, 15000.0, 40.25, -80.0)
    v = f.east_kt
    lower = 0.75 * v[:, :2, 0, 0] + 0.25 * v[:, :2, 1, 0]
    assert float(east) == pytest.approx(lower.mean(), abs=1e-9)


def test_outside_names_what() -> None:
    f = _field()
    inside = (T0, 20000.0, 41.0, -78.0)
    assert f.outside(*(np.array([x]) for x in inside)) is None
    for point, what in (
        ((T0 - 60.0, 20000.0, 41.0, -78.0), "times"),
        ((T0, 40000.0, 41.0, -78.0), "levels"),
        ((T0, 20000.0, 45.0, -78.0), "area (latitude)"),
        ((T0, 20000.0, 41.0, -70.0), "area (longitude)"),
    ):
        message = f.outside(*(np.array([x]) for x in point))
        assert message is not None and f"the field's {what}" in message, message


def test_a_global_field_wraps_in_longitude() -> None:
    lon = np.arange(0.0, 360.0, 10.0)
    values = np.broadcast_to(np.cos(np.radians(lon)), (1, 2, 2, lon.size)).copy()
    f = WeatherField(
        "g.grib2", np.array([T0]), np.array([30000.0, 35000.0]), np.array([300.0, 238.0]),
        np.array([40.0, 50.0]), lon, values, values, values,
    )  # fmt: skip
    assert f.wraps
    east, _, _ = f.sample(T0, 30000.0, 45.0, np.array([-5.0, 355.0, 175.0]))
    between = 0.5 * (np.cos(np.radians(350.0)) + 1.0)
    assert east == pytest.approx([between, between, 0.5 * (np.cos(np.radians(170.0)) - 1.0)])
    # one time: it holds at every time
    assert f.outside(np.array([T0 + 86400.0]), np.array([32000.0]), np.array([45.0]),
                     np.array([-5.0])) is None  # fmt: skip


# --- the producers' files -----------------------------------------------------------------------


def _grid(times: int = 3, lon: np.ndarray | None = None, **jet: float) -> Grid:
    lat = np.arange(60.0, 29.9, -1.0)  # north to south, as both producers write it
    lons = np.arange(-100.0, -59.9, 1.0) if lon is None else lon
    return jet_stream(T0 + 3600.0 * np.arange(times), lat, lons, LEVELS_HPA, **jet)


@pytest.mark.parametrize("lon", [np.arange(-100.0, -59.9, 1.0), np.arange(0.0, 360.0, 1.0)])
def test_era5_netcdf_reads_as_written(tmp_path: Path, lon: np.ndarray) -> None:
    grid = _grid(lon=lon, drift_kt_per_h=6.0)
    f = read_field(write_era5_netcdf(tmp_path / "era5.nc", grid))
    assert list(f.lat_deg[:2]) == [30.0, 31.0]  # ascending now
    assert list(f.level_hpa[:2]) == [1000.0, 850.0]  # by ascending pressure altitude
    assert f.time_s[0] == T0 and len(f.time_s) == 3
    i_lat, i_lon, i_lev = 10, 5, 6  # 50 N, the 6th longitude, 250 hPa
    written = grid.u_m_s[1, i_lev, len(grid.lat_deg) - 1 - i_lat, i_lon] / KT_M_S
    lon_at = grid.lon_deg[i_lon]
    east, _, isa = f.sample(T0 + 3600.0, f.altitude_ft[i_lev], 40.0, lon_at)
    assert float(east) == pytest.approx(written, rel=1e-6)  # float32 in the file
    assert float(isa) == pytest.approx(5.0, abs=1e-4)  # t - ISA at the level's pressure alt
    assert f.wraps == (lon[0] == 0.0)


@pytest.mark.parametrize("lon", [np.arange(-180.0, 180.1, 2.5), np.arange(0.0, 360.1, 2.5)])
def test_a_global_field_that_gives_a_meridian_twice_reads_it_once(
    tmp_path: Path, lon: np.ndarray
) -> None:
    """-180..180 inclusive (or 0..360): the first and last columns are one meridian, as tools
    that add a cyclic point write it. It was refused as 'the longitude axis is not strictly
    monotonic' (found by a hostile-input review); it reads as the field without its last
    column, and the same meridian with other values is refused, naming it."""
    grid = _grid(lon=lon)
    f = read_field(write_era5_netcdf(tmp_path / "cyclic.nc", grid))
    cut = dataclasses.replace(grid, lon_deg=lon[:-1], u_m_s=grid.u_m_s[..., :-1],
                              v_m_s=grid.v_m_s[..., :-1], t_k=grid.t_k[..., :-1])  # fmt: skip
    once = read_field(write_era5_netcdf(tmp_path / "once.nc", cut))
    assert f.wraps and np.array_equal(f.lon_deg, once.lon_deg)
    for a, b in ((f.east_kt, once.east_kt), (f.north_kt, once.north_kt)):
        assert np.array_equal(a, b)
    assert np.array_equal(f.isa_dev_c, once.isa_dev_c)
    u = grid.u_m_s.copy()
    u[..., -1] += 1.0  # the meridian's values differ from its first column's
    other = dataclasses.replace(grid, u_m_s=u)
    with pytest.raises(WeatherError, match=r"the longitudes .* are the same meridian, with other"):
        read_field(write_era5_netcdf(tmp_path / "other.nc", other))
    # a regional field across 180 degrees that gives it twice (170..180 then -180..-170, as
    # docs/weather.md shows it) is not read as a global one (found by a review), and reads as
    # the same field with 180 once, 170..190 (it was refused as 'not strictly monotonic':
    # found by a hostile-input review)
    pacific = _grid(lon=np.array([170.0, 175.0, 180.0, -180.0, -175.0, -170.0]))
    twice = read_field(write_era5_netcdf(tmp_path / "pacific.nc", pacific))
    lon_once = np.array([170.0, 175.0, 180.0, -175.0, -170.0])
    once_grid = _grid(lon=lon_once)
    once_field = read_field(write_era5_netcdf(tmp_path / "pacific-once.nc", once_grid))
    assert list(twice.lon_deg) == [170.0, 175.0, 180.0, 185.0, 190.0] and not twice.wraps
    assert np.array_equal(twice.east_kt, once_field.east_kt)
    u = pacific.u_m_s.copy()
    u[..., 3] += 1.0
    with pytest.raises(WeatherError, match=r"the longitudes 180 and -180 are the same meridian"):
        read_field(write_era5_netcdf(tmp_path / "p2.nc", dataclasses.replace(pacific, u_m_s=u)))


@pytest.mark.parametrize("step", [0.1, 0.3, 0.703125, 0.28125, 0.3515625])
def test_a_global_field_of_32_bit_longitudes_wraps(tmp_path: Path, step: float) -> None:
    """0..359.7 every 0.3 degrees (or 0.1) stored as 32-bit floats: its steps differed by more
    than a global field's one step allows, and it was read as a regional field from 255.9 to
    -103.8 degrees, whose area a flight across its seam left (found by a hostile-input
    review). It wraps as the same field stored as 64-bit floats does, Gaussian grids' steps
    (0.703125: N128) too, which rounding the axis to 1e-4 degree broke (found by a review)."""
    import xarray as xr

    lon = np.round(np.arange(0.0, 360.0 - step / 2, step), 6)
    lat = np.array([46.0, 44.0])
    shape = (1, LEVELS_HPA.size, lat.size, lon.size)
    h = np.asarray(atm.pressure_altitude_ft(LEVELS_HPA * 100.0))[None, :, None, None]
    grid = Grid(
        np.array([T0]), LEVELS_HPA, lat, lon, np.full(shape, 10.0), np.full(shape, -5.0),
        np.asarray(atm.temperature_isa_k(h)) + np.zeros(shape),
    )  # fmt: skip
    wide = write_era5_netcdf(tmp_path / "g64.nc", grid)
    with xr.open_dataset(wide) as ds:
        ds.load().to_netcdf(tmp_path / "g32.nc", encoding={"longitude": {"dtype": "float32"}})
    with xr.open_dataset(tmp_path / "g32.nc") as ds:
        assert ds["longitude"].dtype == np.float32
    clear_cache()
    f64, f32 = read_field(wide), read_field(tmp_path / "g32.nc")
    assert f64.wraps and f32.wraps
    np.testing.assert_allclose(f32.lon_deg, f64.lon_deg, rtol=0.0, atol=2e-5)


@pytest.mark.parametrize("order", [1, -1])
def test_a_regional_field_across_180_degrees_is_not_read_as_global(
    tmp_path: Path, order: int
) -> None:
    """170, 175, 180, -175, -170 (a Pacific field as written): it was read as -175..180, a
    global field whose gap of 340 degrees was interpolated across, so that a flight at 0
    degrees flew its winds (found by a review). It reads as 170..190, which does not wrap,
    and a point outside it is outside the field's area."""
    lon = np.array([170.0, 175.0, 180.0, -175.0, -170.0])[::order]
    f = read_field(write_era5_netcdf(tmp_path / "pacific.nc", _grid(lon=lon)))
    assert list(f.lon_deg) == [170.0, 175.0, 180.0, 185.0, 190.0] and not f.wraps
    at = (np.array([T0]), np.array([30000.0]), np.array([45.0]))
    message = f.outside(*at, np.array([0.0]))
    assert message is not None and "the field's area (longitude)" in message
    assert f.outside(*at, np.array([-178.0])) is None
    west, east = (f.sample(T0, 30000.0, 45.0, np.array([x]))[0] for x in (-178.0, 182.0))
    assert np.array_equal(west, east)


def test_gfs_grib2_reads_as_written(tmp_path: Path) -> None:
    grid = _grid(times=2, lon=np.arange(0.0, 360.0, 1.0), isa_dev_c=-8.0)
    f = read_field(write_gfs_grib2(tmp_path / "gfs.t06z.pgrb2.0p25.f000.grib2", grid))
    assert f.wraps and len(f.time_s) == 2 and f.time_s[1] - f.time_s[0] == 3600.0
    assert sorted(f.level_hpa) == sorted(LEVELS_HPA)
    east, north, isa = f.sample(T0, float(atm.pressure_altitude_ft(25000.0)), 40.0, 260.0)
    k = list(grid.level_hpa).index(250.0)
    i_lat = list(grid.lat_deg).index(40.0)
    assert float(east) == pytest.approx(grid.u_m_s[0, k, i_lat, 260] / KT_M_S, abs=0.01)
    assert float(north) == pytest.approx(grid.v_m_s[0, k, i_lat, 260] / KT_M_S, abs=0.01)
    assert float(isa) == pytest.approx(-8.0, abs=0.01)


def test_files_that_are_not_fields(tmp_path: Path) -> None:
    clear_cache()
    text = tmp_path / "notes.txt"
    text.write_text("hello")
    with pytest.raises(WeatherError, match="NetCDF"):
        read_field(text)
    broken = tmp_path / "broken.nc"
    broken.write_bytes(b"CDF\x01 not really")
    with pytest.raises(WeatherError, match="cannot read it"):
        read_field(broken)
    with pytest.raises(WeatherError, match="cannot read the weather file"):
        read_field(tmp_path / "absent.nc")


def test_a_file_without_temperature(tmp_path: Path) -> None:
    import netCDF4

    path = tmp_path / "winds.nc"
    with netCDF4.Dataset(path, "w") as nc:
        for name in ("valid_time", "pressure_level", "latitude", "longitude"):
            nc.createDimension(name, 2)
            nc.createVariable(name, "f8", (name,))[:] = [0.0, 1.0]
        for name in ("u", "v"):
            nc.createVariable(name, "f4", ("valid_time", "pressure_level", "latitude",
                                           "longitude"))[:] = 1.0  # fmt: skip
    with pytest.raises(WeatherError, match="no t variable"):
        read_field(path)


def test_without_the_extra(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    import sys

    clear_cache()
    monkeypatch.setenv("VNAV_CACHE_DIR", "off")  # (a field cached needs no xarray)
    monkeypatch.setitem(sys.modules, "xarray", None)
    path = write_era5_netcdf(tmp_path / "era5.nc", _grid())
    with pytest.raises(WeatherError, match=r"pip install 'vnav-cli\[weather\]'"):
        read_field(path)


def test_a_file_not_named_as_a_field_is_refused_cached_or_not(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """A copy of a field named field.txt was refused as not a weather file vnav reads while the
    cache held none of its bytes, and read from the cache once it did (found by a hostile-input
    review): the same answer whatever the cache holds."""
    import shutil

    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    path = write_era5_netcdf(tmp_path / "era5.nc", _grid())
    clear_cache()
    read_field(path)  # (its bytes cached)
    assert list((tmp_path / "cache").glob("weather-*.npz"))
    other = tmp_path / "era5.txt"
    shutil.copyfile(path, other)
    for _ in range(2):
        clear_cache()
        with pytest.raises(WeatherError, match=r"era5\.txt: not a weather file vnav reads"):
            read_field(other)


def test_grib2_bytes_named_as_netcdf_are_refused_cached_or_not(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """A GFS GRIB2 file copied to gfs.nc was refused as NetCDF until the .grib2 had been read,
    and read from the cache of its bytes after (found by a review): the reader a name asks for
    is in the cache's key."""
    import shutil

    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    grib = write_gfs_grib2(tmp_path / "gfs.grib2", _grid(times=1, lon=np.arange(0.0, 360.0, 1.0)))
    copy = tmp_path / "gfs.nc"
    shutil.copyfile(grib, copy)
    for first in (copy, grib, copy):
        clear_cache()
        if first == copy:
            with pytest.raises(WeatherError, match=r"gfs\.nc: cannot read it as"):
                read_field(copy)
        else:
            assert read_field(grib).wraps


def test_a_field_is_read_once_and_never_stale(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    """The second reading of a file comes from the cache (the reader is not called), equal to
    the first; a file whose bytes change is read again; a damaged entry is read around."""
    from vnav_cli.weather import cache, read

    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    path = write_era5_netcdf(tmp_path / "era5.nc", _grid(drift_kt_per_h=2.0))
    clear_cache()
    first = read_field(path)
    entries = list((tmp_path / "cache").glob("weather-*.npz"))
    assert len(entries) == 1
    calls: list[Path] = []
    real = read._read
    monkeypatch.setattr(read, "_read", lambda p: calls.append(p) or real(p))
    clear_cache()
    again = read_field(path)
    assert calls == [] and again.source == str(path)
    for name in cache.ARRAYS:
        np.testing.assert_array_equal(getattr(again, name), getattr(first, name))
    write_era5_netcdf(path, _grid(drift_kt_per_h=3.0))  # same size, other winds
    clear_cache()
    changed = read_field(path)
    assert calls == [path] and not np.array_equal(changed.east_kt, first.east_kt)
    entries[0].write_bytes(b"PK\x03\x04 damaged")
    write_era5_netcdf(path, _grid(drift_kt_per_h=2.0))
    clear_cache()
    np.testing.assert_array_equal(read_field(path).east_kt, first.east_kt)
    assert calls == [path, path]
    with np.load(entries[0]) as data:  # an entry that is not what the reader makes
        arrays = {name: data[name] for name in cache.ARRAYS}
    arrays["east_kt"] = np.full_like(arrays["east_kt"], np.nan)
    with entries[0].open("wb") as stream:
        np.savez(stream, **arrays)
    clear_cache()
    np.testing.assert_array_equal(read_field(path).east_kt, first.east_kt)
    assert calls == [path, path, path]


@given(
    st.floats(-3600.0, 8000.0), st.floats(5000.0, 40000.0), st.floats(39.0, 44.0),
    st.floats(-82.0, -74.0),
)  # fmt: skip
def test_inside_is_where_outside_finds_nothing(t: float, h: float, y: float, x: float) -> None:
    f = _field()
    point = (np.array([T0 + t]), np.array([h]), np.array([y]), np.array([x]))
    assert bool(f.inside(*point)[0]) == (f.outside(*point) is None)


# --- plans and costing --------------------------------------------------------------------------

PLAN = """\
name: through a field
aircraft: E190
origin: CYUL
destination: CYYZ
weight_kg: 42000
cruise_altitude_ft: 33000
"""


def _cost(text: str, tmp_path: Path) -> object:
    plan = tmp_path / "plan.yaml"
    plan.write_text(text)
    return cost_plan_text(text, str(plan))


def _uniform(tmp_path: Path, east_kt: float, north_kt: float, isa_dev_c: float) -> Path:
    """A field with the same wind and deviation everywhere, for hours."""
    lat, lon = np.arange(50.0, 39.9, -1.0), np.arange(-82.0, -71.9, 1.0)
    shape = (3, LEVELS_HPA.size, lat.size, lon.size)
    h = np.asarray(atm.pressure_altitude_ft(LEVELS_HPA * 100.0))[None, :, None, None]
    grid = Grid(
        T0 + 3 * 3600.0 * np.arange(3), LEVELS_HPA, lat, lon,
        np.full(shape, east_kt * KT_M_S), np.full(shape, north_kt * KT_M_S),
        np.asarray(atm.temperature_isa_k(h)) + isa_dev_c + np.zeros(shape),
    )  # fmt: skip
    return write_era5_netcdf(tmp_path / f"uniform-{east_kt}-{north_kt}-{isa_dev_c}.nc", grid)


def _with(path: Path, when: str = "2026-12-15T10:00:00Z") -> str:
    return PLAN + f"weather: {path.name}\ndeparture_time: {when}\n"


def test_a_constant_field_equals_the_same_constant_wind(tmp_path: Path) -> None:
    """60 kt from 290 degrees and ISA+10 everywhere, as a field and as plan keys."""
    speed, from_deg = 60.0, 290.0
    east = -speed * np.sin(np.radians(from_deg))
    north = -speed * np.cos(np.radians(from_deg))
    field = _cost(_with(_uniform(tmp_path, east, north, 10.0)), tmp_path)
    keys = _cost(
        PLAN + f"wind: {{speed_kt: {speed}, from_deg: {from_deg}}}\nisa_dev_c: 10\n", tmp_path
    )
    assert field.totals.fuel_kg == pytest.approx(keys.totals.fuel_kg, rel=2e-6)  # float32 file
    assert field.totals.time_min == pytest.approx(keys.totals.time_min, rel=2e-6)
    assert field.totals.mean_wind_kt == pytest.approx(keys.totals.mean_wind_kt, abs=1e-3)


def test_a_field_at_the_pdbs_isa_limit_is_flown_and_one_beyond_is_the_fields_error(
    tmp_path: Path,
) -> None:
    """A field written at ISA+20 C (the E190 tables' last deviation) read 20.0000089 from its
    32-bit temperatures, and the flight was refused as 'climb_ias: isa_dev_c 20.0000089116 is
    outside the table's grid -20..20'; one at ISA+25 said the same, naming neither the field
    nor its temperature (found by a hostile-input review). The first is flown as isa_dev_c: 20
    is, the second is the error of the plan's weather: line."""
    at_limit = _cost(_with(_uniform(tmp_path, 0.0, 0.0, 20.0)), tmp_path)
    keys = _cost(PLAN + "isa_dev_c: 20\n", tmp_path)
    assert at_limit.totals.fuel_kg == pytest.approx(keys.totals.fuel_kg, rel=2e-6)
    with pytest.raises(VnavError) as caught:
        _cost(_with(_uniform(tmp_path, 0.0, 0.0, 25.0)), tmp_path)
    field = tmp_path / "uniform-0.0-0.0-25.0.nc"
    assert str(caught.value) == (
        f"{tmp_path / 'plan.yaml'}:7: weather: {field}: the field's temperature is ISA+25.0 C at "
        "2000 ft on the flight, outside the PDB's ISA deviations -20..20 C (climb_ias)"
    )
    # just beyond the edge, as many decimals as show it outside (20.001 read 'ISA+20.0 C': a
    # review)
    with pytest.raises(VnavError, match=r"ISA\+20\.001 C at 2000 ft on the flight, outside"):
        _cost(_with(_uniform(tmp_path, 0.0, 0.0, 20.001)), tmp_path)


def test_a_tailwind_field_lowers_fuel_and_time(tmp_path: Path) -> None:
    """CYUL to CYYZ flies south-west: a north-easterly is a tailwind."""
    still = _cost(_with(_uniform(tmp_path, 0.0, 0.0, 0.0)), tmp_path)
    tail = _cost(_with(_uniform(tmp_path, -40.0, -40.0, 0.0)), tmp_path)
    assert tail.totals.fuel_kg < still.totals.fuel_kg
    assert tail.totals.time_min < still.totals.time_min
    assert tail.totals.mean_wind_kt > 50.0


def test_the_field_changes_with_time(tmp_path: Path) -> None:
    """A jet that strengthens by the hour: a later departure meets more of it; the field is
    interpolated in time, not held at its first."""
    lat, lon = np.arange(50.0, 39.9, -0.5), np.arange(-82.0, -71.9, 0.5)
    grid = jet_stream(T0 + 3600.0 * np.arange(6), lat, lon, LEVELS_HPA, core_lat_deg=44.0,
                      drift_kt_per_h=20.0)  # fmt: skip
    path = write_era5_netcdf(tmp_path / "jet.nc", grid)
    early = _cost(_with(path), tmp_path)
    late = _cost(_with(path, "2026-12-15T13:30:00Z"), tmp_path)
    # a westerly: a headwind to CYYZ
    assert late.totals.mean_wind_kt < early.totals.mean_wind_kt - 20.0
    assert late.totals.fuel_kg > early.totals.fuel_kg


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"departure_time": "2026-12-15T03:00:00Z"}, "the field's times"),
        ({"departure_time": "2026-12-15T15:45:00Z"}, "the field's times: it lands at"),
        ({"destination": "KATL"}, "the field's area (latitude)"),
        ({"cruise_altitude_ft": 41000}, "the field's levels"),
    ],
)
def test_a_flight_outside_the_field(tmp_path: Path, change: dict, message: str) -> None:
    text = PLAN + "weather: f.nc\ndeparture_time: 2026-12-15T10:00:00Z\n"
    _uniform(tmp_path, 10.0, 0.0, 0.0).rename(tmp_path / "f.nc")
    for key, value in change.items():
        lines = [ln for ln in text.splitlines() if not ln.startswith(f"{key}:")]
        text = "\n".join([*lines, f"{key}: {value}"]) + "\n"
    levels = LEVELS_HPA[LEVELS_HPA >= 200.0] if "cruise_altitude_ft" in change else None
    if levels is not None:  # a field that stops at 200 hPa, below FL410 (178 hPa)
        grid = dataclasses.replace(_grid(), level_hpa=levels)
        grid = dataclasses.replace(
            grid, **{n: getattr(grid, n)[:, : len(levels)] for n in ("u_m_s", "v_m_s", "t_k")}
        )
        write_era5_netcdf(tmp_path / "f.nc", dataclasses.replace(
            grid, time_s=T0 + 3 * 3600.0 * np.arange(3)))  # fmt: skip
    clear_cache()
    with pytest.raises(VnavError, match=message.replace("(", r"\(").replace(")", r"\)")) as err:
        _cost(text, tmp_path)
    line = next(n for n, ln in enumerate(text.splitlines(), 1) if ln.startswith("weather:"))
    assert str(err.value).startswith(f"{tmp_path / 'plan.yaml'}:{line}: weather: ")


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ("weather: f.nc\n", "weather: needs departure_time too"),
        ("departure_time: 2026-12-15T10:00:00Z\n", "departure_time: needs weather too"),
        ("weather: f.nc\ndeparture_time: 2026-12-15 10:00\n", "has no time zone"),
        ("weather: f.nc\ndeparture_time: noon\n", "not an ISO 8601"),
        ("weather: f.nc\ndeparture_time: 2026-12-15T10:00Z\nwind: {component_kt: 5}\n",
         "wind: the plan gives a weather field"),
        ("weather: f.nc\ndeparture_time: 2026-12-15T10:00Z\nisa_dev_c: 5\n",
         "isa_dev_c: the plan gives a weather field"),
        ("weather: f.nc\ndeparture_time: 2026-12-15T10:00Z\n", "cannot read the weather file"),
    ],
)  # fmt: skip
def test_plan_keys_checked(tmp_path: Path, extra: str, message: str) -> None:
    with pytest.raises(VnavError, match=message) as err:
        _cost(PLAN + extra, tmp_path)
    assert str(err.value).startswith(str(tmp_path / "plan.yaml") + ":")


def test_a_field_of_one_time_holds(tmp_path: Path) -> None:
    """One forecast step: the same at every time, whenever the flight gets there; a uniform
    one equals the same constant wind and deviation."""
    lat, lon = np.arange(50.0, 39.9, -1.0), np.arange(-82.0, -71.9, 1.0)
    shape = (1, LEVELS_HPA.size, lat.size, lon.size)
    h = np.asarray(atm.pressure_altitude_ft(LEVELS_HPA * 100.0))[None, :, None, None]
    grid = Grid(
        np.array([T0 - 6 * 3600.0]), LEVELS_HPA, lat, lon, np.full(shape, 30.0 * KT_M_S),
        np.zeros(shape), np.asarray(atm.temperature_isa_k(h)) + 4.0 + np.zeros(shape),
    )  # fmt: skip
    path = write_era5_netcdf(tmp_path / "one-step.nc", grid)
    field = _cost(_with(path, "2026-12-15T18:00:00Z"), tmp_path)
    keys = _cost(PLAN + "wind: {speed_kt: 30, from_deg: 270}\nisa_dev_c: 4\n", tmp_path)
    assert field.totals.fuel_kg == pytest.approx(keys.totals.fuel_kg, rel=2e-6)
    assert field.totals.time_min == pytest.approx(keys.totals.time_min, rel=2e-6)


def test_a_fuel_plans_alternate_leaves_the_field_when_the_trip_arrives(tmp_path: Path) -> None:
    """Through a weather field, the diversion to the alternate is flown from the time the trip
    ends, not from the departure."""
    from types import SimpleNamespace

    from vnav_cli.fuel_plan import _alternate_plan
    from vnav_cli.plan import parse_plan

    path = _uniform(tmp_path, 10.0, 0.0, 0.0)
    text = (
        "aircraft: E190\norigin: CYUL\ndestination: CYYZ\nzfw_kg: 36000\nalternate: CYOW\n"
        f"weather: {path.name}\ndeparture_time: 2026-12-15T10:00:00Z\n"
    )
    plan, pdb = parse_plan(text, str(tmp_path / "plan.yaml"))
    trip = SimpleNamespace(totals=SimpleNamespace(time_min=52.5))
    diversion = _alternate_plan(pdb, plan, 38000.0, trip)
    assert diversion.weather.departure_s == plan.weather.departure_s + 52.5 * 60.0
    assert diversion.weather.path == plan.weather.path
    fp = _cost(text, tmp_path).fuel_plan
    assert fp is not None and fp.alternate_kg > 0.0  # the whole fuel plan flies the field


def _batch(tmp_path: Path, texts: list[str]) -> list[object]:
    """The plans (YAML texts, each its own file in tmp_path) costed in one batch."""
    from vnav_cli.costing import load_flight
    from vnav_cli.engine.api import cost_many

    loaded = []
    for k, text in enumerate(texts):
        path = tmp_path / f"plan-{k}.yaml"
        path.write_text(text)
        loaded.append(load_flight(text, str(path)))
    return cost_many(loaded[0][1], [p for p, _, _ in loaded], [r for _, _, r in loaded])


def test_each_flight_of_a_batch_is_checked_against_the_field_on_its_own_route(
    tmp_path: Path,
) -> None:
    """Routes of different lengths in one batch: the long one that leaves the field (Atlanta is
    south of it) is refused, the short one inside it is costed."""
    path = _uniform(tmp_path, 20.0, 0.0, 0.0)
    leaves = _with(path).replace("destination: CYYZ", "destination: KATL")
    inside = _with(path).replace("destination: CYYZ", "destination: CYOW")
    out, ok = _batch(tmp_path, [leaves, inside])
    assert isinstance(out, VnavError) and "the field's area (latitude)" in str(out)
    assert not isinstance(ok, VnavError)


def test_a_field_that_leaves_no_ground_speed_fails_its_flight_only(tmp_path: Path) -> None:
    """680 kt from the north at and above 300 hPa south of 45 N: the flight gets the error in
    its place (nothing raised, no NaN reaching its clock or position), and the flight beside it
    is costed exactly as alone."""
    lat, lon = np.arange(50.0, 39.9, -1.0), np.arange(-82.0, -71.9, 1.0)
    shape = (3, LEVELS_HPA.size, lat.size, lon.size)
    high_south = (LEVELS_HPA <= 300.0)[None, :, None, None] & (lat <= 45.0)[None, None, :, None]
    north = np.broadcast_to(np.where(high_south, -680.0 * KT_M_S, 0.0), shape).copy()
    h = np.asarray(atm.pressure_altitude_ft(LEVELS_HPA * 100.0))[None, :, None, None]
    grid = Grid(
        T0 + 3 * 3600.0 * np.arange(3), LEVELS_HPA, lat, lon, np.zeros(shape), north,
        np.asarray(atm.temperature_isa_k(h)) + np.zeros(shape),
    )  # fmt: skip
    gale = write_era5_netcdf(tmp_path / "gale.nc", grid)
    calm = _uniform(tmp_path, 0.0, 0.0, 0.0)
    for order in ((0, 1), (1, 0)):
        texts = [_with(gale), _with(calm)]
        got = _batch(tmp_path, [texts[k] for k in order])
        bad, good = (got[order.index(0)], got[order.index(1)])
        assert isinstance(bad, VnavError) and "leaves no ground speed" in str(bad), bad
        (alone,) = _batch(tmp_path, [_with(calm)])
        assert good.totals == alone.totals  # type: ignore[union-attr]


def test_flights_through_a_field_cost_in_a_batch_exactly_as_alone() -> None:
    """The sample field plan at other weights, altitudes, departures and with step climbs (one
    of them close to the TOD, which the closing passes drop), in one batch and each alone:
    the same figures to the last bit (each flight's clock is its own)."""
    from dataclasses import replace

    from vnav_cli.engine.api import cost_flight, cost_many
    from vnav_cli.plan import StepClimb, read_plan
    from vnav_cli.route import build_route

    root = Path(__file__).resolve().parents[2]
    base, pdb = read_plan(root / "flightplans" / "e190-cyul-cyvr-field.yaml")
    route = build_route(base.places())
    hour = 3600.0
    plans = [
        base,
        replace(base, weight_kg=41000.0, cruise_altitude_ft=31000.0),
        replace(base, weather=replace(base.weather, departure_s=base.weather.departure_s + hour)),
        replace(base, step_climbs=(StepClimb(900.0, 37000.0, 0),)),
        replace(base, step_climbs=(StepClimb(600.0, 37000.0, 0), StepClimb(1869.0, 39000.0, 0))),
    ]
    together = cost_many(pdb, plans, [route] * len(plans))
    for plan, got in zip(plans, together, strict=True):
        alone = cost_flight(pdb, plan, route)
        assert got.totals == alone.totals  # type: ignore[union-attr]
        assert got.warnings == alone.warnings  # type: ignore[union-attr]


@pytest.mark.parametrize(
    ("name", "units", "scale", "message"),
    [
        ("u", "knots", 1.0, "u is in 'knots'; vnav reads wind components u, v in m/s"),
        ("t", "degC", 1.0, "t is in 'degC'; vnav reads"),  # was read as kelvin
        ("t", None, 0.01, "t is not within 150..350; wind components u, v in m/s"),
        ("v", None, 1e6, "v is not within -1000..1000"),
        ("u", "-", 1.0, "u has no units attribute; vnav reads wind components u, v in m/s"),
        ("v", "", 1.0, "v has no units attribute"),
        ("t", " ", 1.0, "t has no units attribute"),
    ],
)
def test_a_variable_in_another_unit_or_beyond_any_atmosphere_is_refused(
    tmp_path: Path, name: str, units: str | None, scale: float, message: str
) -> None:
    import netCDF4

    clear_cache()
    path = _uniform(tmp_path, 20.0, 10.0, 0.0)
    with netCDF4.Dataset(path, "a") as nc:
        var = nc.variables[name]
        if units == "-":  # no units attribute at all (a wind in knots was read as m/s)
            var.delncattr("units")
        elif units is not None:
            var.units = units
        var[:] = np.asarray(var[:]) * scale + (1.0 if scale != 1.0 else 0.0)
    with pytest.raises(WeatherError, match=message.replace("(", r"\(").replace(".", r"\.")):
        read_field(path)


def test_a_flight_of_a_batch_is_sampled_only_where_it_moves(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A batch samples the field only for the flights that fly a band or leg: a short flight
    whose climb, cruise or descent is over while a long one's goes on is not sampled again at
    each of the long one's bands and legs. A batch of a 275 nm and an 80 nm flight sampled
    395 points against 357 for the two alone (the short one alone is a batch too: the
    altitudes it tries); now 347 against 340. The work is counted, not the time."""
    from vnav_cli.weather.field import WeatherField

    path = _uniform(tmp_path, 30.0, -10.0, 5.0)
    long_text = _with(path)
    short_text = long_text.replace("destination: CYYZ", "destination: CYOW")
    points = []
    sample = WeatherField.sample

    def counted(self: WeatherField, time_s: np.ndarray, *rest: np.ndarray) -> object:
        points.append(np.size(time_s))
        return sample(self, time_s, *rest)

    monkeypatch.setattr(WeatherField, "sample", counted)
    alone = []
    for text in (long_text, short_text):
        points.clear()
        _batch(tmp_path, [text])
        alone.append(sum(points))
    points.clear()
    together = _batch(tmp_path, [long_text, short_text])
    assert all(not isinstance(r, Exception) for r in together)
    assert sum(points) <= 1.05 * sum(alone), (sum(points), alone)


def test_a_large_batch_through_a_jet_stream_costs_every_flight_as_alone(tmp_path: Path) -> None:
    """40 flights of routes from 80 to 1,000 nm through a field that varies in place, height
    and time, costed as one batch: each costs to the last bit what it costs alone. A batch that
    large walks a climb or descent by the flights that fly it alone (engine/bands.py,
    COMPACT_MIN_FLIGHTS), and a flight whose phase is over keeps its last sample of the field:
    neither may change what any flight samples where it flies."""
    import random

    from vnav_cli.engine import bands

    grid = jet_stream(
        T0 - 3600.0 + 3600.0 * np.arange(8), np.arange(50.0, 29.9, -1.0),
        np.arange(-95.0, -64.9, 1.0), core_lat_deg=42.0, drift_kt_per_h=5.0,
    )  # fmt: skip
    path = write_era5_netcdf(tmp_path / "jet.nc", grid)
    airports = ["CYUL", "CYOW", "CYYZ", "KBOS", "KJFK", "KPHL", "KPIT", "KCLE", "KDTW", "KBUF"]
    rng = random.Random(3)
    texts = []
    while len(texts) < 40:
        a, b = rng.sample(airports, 2)
        minute = rng.randrange(0, 180)
        texts.append(
            f"name: flight {len(texts)}\naircraft: E190\norigin: {a}\ndestination: {b}\n"
            f"weight_kg: {rng.randrange(36000, 50000)}\n"
            f"cruise_altitude_ft: {rng.randrange(25000, 40000, 1000)}\n"
            f"cruise_mach: {rng.choice([0.74, 0.78])}\nweather: {path.name}\n"
            f"departure_time: 2026-12-15T{10 + minute // 60:02d}:{minute % 60:02d}:00Z\n"
        )
    assert len(texts) >= bands.COMPACT_MIN_FLIGHTS
    together = _batch(tmp_path, texts)
    assert sum(not isinstance(r, Exception) for r in together) >= 30
    for got, text in zip(together, texts, strict=True):
        (want,) = _batch(tmp_path, [text])
        if isinstance(want, Exception):
            assert type(got) is type(want) and str(got) == str(want)
        else:
            assert got == want
