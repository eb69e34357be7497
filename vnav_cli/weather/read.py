"""Reading a weather field from the files producers write: ERA5 and GFS, NetCDF and GRIB2.

Layouts read (docs/weather.md says how to download each):

- ERA5 pressure levels from the Copernicus Climate Data Store, NetCDF: dimensions
  `valid_time`, `pressure_level` (hPa), `latitude` (descending), `longitude` (0..360 or
  -180..180), variables `u`, `v` (m/s) and `t` (K); the older CDS layout's `time` and `level`
  too. Read through xarray with netCDF4 or h5netcdf.
- GFS 0.25 degree GRIB2 from NOMADS (and ERA5 as GRIB): the `isobaricInhPa` messages of `u`,
  `v` and `t`, read through xarray with cfgrib (ecCodes); a file holding several forecast steps
  is a field in time.

xarray and its engines are the `weather` extra (`pip install 'vnav-cli[weather]'`), imported
only here, only when a plan or batch names a field. A field is read once per process.
"""

from __future__ import annotations

import logging
import threading
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from stat import S_ISREG
from typing import Any

import numpy as np

from vnav_cli import atmosphere as atm
from vnav_cli.atmosphere import KT_M_S
from vnav_cli.errors import AtmosphereError
from vnav_cli.outputs import read_as_input
from vnav_cli.weather.field import WeatherError, WeatherField, step_slack

#: The extra that reads fields, as the error messages name it.
EXTRA = "pip install 'vnav-cli[weather]'"
GRIB_SUFFIXES = (".grib", ".grib2", ".grb", ".grb2")
NETCDF_SUFFIXES = (".nc", ".nc4", ".netcdf", ".cdf")
#: Names of the pressure-level coordinate in the producers' files.
LEVEL_NAMES = ("pressure_level", "isobaricInhPa", "level", "plev")
#: The largest field read (grid nodes): a global hourly ERA5 day at 0.25 degrees on 37 levels is
#: 900 million nodes; ask the producer for the area, levels and hours the flights need.
MAX_NODES = 60_000_000

#: Fields kept read per process: a run nearly always flies one; a route file whose `weather`
#: column names a few must not read them again route after route.
KEEP_FIELDS = 3
_CACHE: dict[tuple[str, int, int], WeatherField] = {}


def read_field(path: Path) -> WeatherField:
    """The field in a file (read once per process, then kept while the file is unchanged; read
    once at all while its bytes are unchanged: vnav_cli/weather/cache.py)."""
    read_as_input(path)
    try:
        stat = path.stat()
    except OSError as exc:
        raise WeatherError(f"{path}: cannot read the weather file ({exc.strerror})") from None
    if not S_ISREG(stat.st_mode):  # a device or FIFO would be read for ever (its digest first)
        raise WeatherError(
            f"{path}: not a regular file; a weather field is read from a NetCDF or GRIB2 file"
        )
    _check_suffix(path)  # (before the caches: a .txt copy of a field is refused, cached or not)
    key = (str(path.resolve()), stat.st_mtime_ns, stat.st_size)
    field = _CACHE.get(key)
    if field is None:
        from vnav_cli.weather.cache import load

        field = load(path, _read)
        while len(_CACHE) >= KEEP_FIELDS:  # the least recently read goes first
            del _CACHE[next(iter(_CACHE))]
        _CACHE[key] = field
    else:  # most recently used last
        _CACHE[key] = _CACHE.pop(key)
    return field


def _check_suffix(path: Path) -> None:
    """WeatherError unless the file's name says NetCDF or GRIB2: the reader is chosen by it."""
    if path.suffix.lower() not in (*GRIB_SUFFIXES, *NETCDF_SUFFIXES):
        raise WeatherError(
            f"{path}: not a weather file vnav reads; expected NetCDF "
            f"({', '.join(NETCDF_SUFFIXES)}) or GRIB2 ({', '.join(GRIB_SUFFIXES)})"
        )


def _read(path: Path) -> WeatherField:
    try:
        import xarray as xr
    except ImportError:
        raise WeatherError(f"{path}: reading a weather field needs xarray: {EXTRA}") from None
    suffix = path.suffix.lower()
    if suffix in GRIB_SUFFIXES:
        engine = "cfgrib"
        kwargs: dict[str, Any] = {
            "backend_kwargs": {"indexpath": "", "filter_by_keys": {"typeOfLevel": "isobaricInhPa"}}
        }
    else:
        _check_suffix(path)
        engine, kwargs = _netcdf_engine(path), {}
    # The readers' own warnings (xarray's SerializationWarning of times it cannot decode,
    # cfgrib's) and log records (cfgrib's traceback of each corrupt message) are not printed:
    # what they warn of is checked here, and said in one line.
    with warnings.catch_warnings(), _readers_silent():
        warnings.simplefilter("ignore")
        try:
            dataset = xr.open_dataset(path, engine=engine, decode_timedelta=True, **kwargs)
        except ImportError as exc:
            raise WeatherError(f"{path}: {exc}; {EXTRA}") from None
        except (ValueError, OSError, KeyError, TypeError, RuntimeError, EOFError) as exc:
            reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise WeatherError(f"{path}: cannot read it as {engine} ({reason[:200]})") from None
        try:
            return _field(dataset, str(path))
        finally:
            dataset.close()


#: The loggers of the GRIB readers: cfgrib logs a corrupt message's traceback at ERROR, which
#: Python's last-resort handler prints on stderr when the program configured no logging.
READER_LOGGERS = ("cfgrib", "gribapi", "eccodes")
_silent_lock = threading.Lock()
_silent_depth = 0
_silent_levels: dict[str, int] = {}


@contextmanager
def _readers_silent() -> Iterator[None]:
    """The readers' loggers (and their children, which take their level) silent while a file is
    read, and as they were after; the outermost of nested or concurrent reads (threads of a Dask
    worker) restores them."""
    global _silent_depth
    with _silent_lock:
        if _silent_depth == 0:
            for name in READER_LOGGERS:
                logger = logging.getLogger(name)
                _silent_levels[name] = logger.level
                logger.setLevel(logging.CRITICAL + 1)
        _silent_depth += 1
    try:
        yield
    finally:
        with _silent_lock:
            _silent_depth -= 1
            if _silent_depth == 0:
                for name, level in _silent_levels.items():
                    logging.getLogger(name).setLevel(level)
                _silent_levels.clear()


def _netcdf_engine(path: Path) -> str:
    """netCDF4 if installed, else h5netcdf (a NetCDF 4 file is HDF5 underneath)."""
    for module, engine in (("netCDF4", "netcdf4"), ("h5netcdf", "h5netcdf")):
        try:
            __import__(module)
        except ImportError:
            continue
        return engine
    raise WeatherError(f"{path}: reading NetCDF needs netCDF4 or h5netcdf: {EXTRA}")


_UNITS = dict.fromkeys(("u", "v"), ("ms**-1", "ms-1", "m/s", "ms^-1", "m.s-1")) | {"t": ("k",)}
_BOUNDS = {"u": (-1000.0, 1000.0), "v": (-1000.0, 1000.0), "t": (150.0, 350.0)}
_READ_AS = "wind components u, v in m/s and temperature t in K"


#: The pressure levels' units, and how many of each make a hPa.
_LEVEL_UNITS = dict.fromkeys(
    ("hpa", "hectopascal", "hectopascals", "mbar", "millibar", "millibars", "mb"), 1.0
) | dict.fromkeys(("pa", "pascal", "pascals"), 100.0)
#: The units of the latitude and longitude axes (CF), and the values they may take.
_DEGREES = {
    "latitude": (("degrees_north", "degree_north", "degrees_n", "degree_n", "degreesn",
                  "degreen"), 90.0),
    "longitude": (("degrees_east", "degree_east", "degrees_e", "degree_e", "degreese",
                   "degreee"), 360.0),
}  # fmt: skip


def _degrees(ds: Any, name: str, source: str) -> np.ndarray:
    """The latitude or longitude axis in degrees: another unit (radians) or values beyond
    +-90 (latitude) or +-360 (longitude) are refused, not read as degrees."""
    values = np.asarray(ds[name].values, dtype=np.float64)
    units = str(ds[name].attrs.get("units", "degrees")).strip()
    allowed, bound = _DEGREES[name]
    if units.lower() not in (*allowed, "degrees", "degree", "deg"):
        raise WeatherError(f"{source}: the {name} axis is in {units[:40]!r}; vnav reads degrees")
    if np.isfinite(values).all() and not (np.abs(values) <= bound).all():
        raise WeatherError(
            f"{source}: the {name} axis runs {values.min():g}..{values.max():g}, beyond "
            f"-{bound:g}..{bound:g} degrees"
        )
    return values


def _field(ds: Any, source: str) -> WeatherField:
    """Normalise a producer's dataset onto the field's axes, units and orders."""
    missing = [v for v in ("u", "v", "t") if v not in ds.data_vars]
    if missing:
        found = ", ".join(sorted(str(v) for v in ds.data_vars)) or "none"
        raise WeatherError(
            f"{source}: no {', '.join(missing)} variable (wind components u, v in m/s and "
            f"temperature t in K on pressure levels); the file has: {found}"
        )
    ds = ds[["u", "v", "t"]]
    level = next((n for n in LEVEL_NAMES if n in ds.dims), None)
    if level is None:
        raise WeatherError(
            f"{source}: no pressure-level dimension ({', '.join(LEVEL_NAMES)}); dimensions: "
            f"{', '.join(str(d) for d in ds.dims)}"
        )
    ds = _time_dimension(ds, source)
    for name in ("latitude", "longitude"):
        if name not in ds.dims:
            raise WeatherError(f"{source}: no {name} dimension on a regular grid")
    extra = [d for d in ds.dims if d not in ("time", level, "latitude", "longitude")]
    for d in extra:
        if ds.sizes[d] != 1:
            raise WeatherError(
                f"{source}: a dimension {d} of {ds.sizes[d]} values (ensemble members or "
                "experiment versions); give a file with one"
            )
    ds = ds.isel({d: 0 for d in extra}).transpose("time", level, "latitude", "longitude")
    for name in ("u", "v", "t"):  # (a variable without one of them is not broadcast over it)
        if ds[name].dims != ("time", level, "latitude", "longitude"):
            raise WeatherError(
                f"{source}: {name} is on the dimensions ({', '.join(map(str, ds[name].dims))}); "
                f"vnav reads u, v and t each on (time, {level}, latitude, longitude)"
            )
    for name in (level, "latitude", "longitude"):  # (a bare dimension's values are 0, 1, 2, ...)
        if name not in ds.coords:
            raise WeatherError(f"{source}: the dimension {name} has no coordinate variable")
    nodes = int(np.prod([ds.sizes[d] for d in ds.dims]))
    if nodes > MAX_NODES:
        raise WeatherError(
            f"{source}: {nodes:,} grid nodes, more than {MAX_NODES:,}; ask for the area, levels "
            "and times the flights need (docs/weather.md)"
        )
    hpa = np.asarray(ds[level].values, dtype=np.float64)
    units = str(ds[level].attrs.get("units", "hPa")).strip()
    if units.lower() not in _LEVEL_UNITS:
        raise WeatherError(
            f"{source}: the pressure levels ({level}) are in {units[:40]!r}; vnav reads them in "
            "hPa (hPa, mbar, millibar) or Pa"
        )
    hpa = hpa / _LEVEL_UNITS[units.lower()]
    lat, lon = (_degrees(ds, name, source) for name in ("latitude", "longitude"))
    time_s = _times_s(ds["time"], source)
    try:
        altitude_ft = np.asarray(atm.pressure_altitude_ft(hpa * 100.0))
    except AtmosphereError:
        raise WeatherError(
            f"{source}: pressure levels {hpa.min():g}..{hpa.max():g} hPa are not all within "
            "the atmosphere model's range"
        ) from None
    u, v, t = (np.asarray(ds[n].values, dtype=np.float64) for n in ("u", "v", "t"))
    for name, values in (("u", u), ("v", v), ("t", t)):
        if not np.isfinite(values).all():
            raise WeatherError(f"{source}: {name} has missing values; ask for a field without gaps")
        # a unit other than the one read, or values no atmosphere has, is refused, not misread
        unit, (low, high) = str(ds[name].attrs.get("units", "")).strip(), _BOUNDS[name]
        if not unit:  # (a wind in knots is within any bound a wind in m/s is: never guessed)
            raise WeatherError(
                f"{source}: {name} has no units attribute; vnav reads {_READ_AS} (as ERA5 and "
                "GFS files say: 'm s**-1', 'K')"
            )
        if unit.lower().replace(" ", "") not in _UNITS[name]:
            raise WeatherError(f"{source}: {name} is in {unit!r}; vnav reads {_READ_AS}")
        if not (low <= values.min() and values.max() <= high):
            raise WeatherError(f"{source}: {name} is not within {low:g}..{high:g}; {_READ_AS}")
    isa_dev_c = t - np.asarray(atm.temperature_isa_k(altitude_ft))[None, :, None, None]
    lon, (u, v, isa_dev_c) = _one_meridian_once(lon, (u, v, isa_dev_c), source)
    origin = _lon_origin(lon)
    lon = np.mod(lon - origin, 360.0) + origin  # (in one turn from where the axis begins)
    # orders: time, altitude, latitude and longitude ascending
    orders = (
        np.argsort(time_s, kind="stable"),
        np.argsort(altitude_ft, kind="stable"),
        np.argsort(lat, kind="stable"),
        np.argsort(lon, kind="stable"),
    )
    arrays = []
    for values in (u / KT_M_S, v / KT_M_S, isa_dev_c):
        for axis, order in enumerate(orders):
            values = np.take(values, order, axis=axis)
        arrays.append(np.ascontiguousarray(values))
    return WeatherField(
        source=source,
        time_s=time_s[orders[0]],
        altitude_ft=altitude_ft[orders[1]],
        level_hpa=hpa[orders[1]],
        lat_deg=lat[orders[2]],
        lon_deg=lon[orders[3]],
        east_kt=arrays[0],
        north_kt=arrays[1],
        isa_dev_c=arrays[2],
    )


def _lon_origin(lon: np.ndarray) -> float:
    """Where the field's longitude axis begins once wrapped into one turn: its lowest value,
    unless it crosses 180 degrees (170..180 and -180..-170, as a regional field of the Pacific
    is written), where it begins after the widest gap between its meridians, so that the axis
    runs on through 180 (170..190) and has no gap of 340 degrees in it."""
    low = float(lon.min())
    turn = np.sort(np.mod(lon - low, 360.0))
    if turn.size < 2:
        return low
    gaps = np.diff(np.append(turn, turn[0] + 360.0))
    widest = int(np.argmax(gaps))
    if widest == turn.size - 1 or gaps[widest] - gaps.min() <= step_slack(gaps.min()):
        return low  # (the gap is at the seam already, or a global grid's every gap is a step)
    origin = low + float(turn[widest + 1])
    return origin - 360.0 if origin > 180.0 else origin


def _one_meridian_once(
    lon: np.ndarray, values: tuple[np.ndarray, ...], source: str
) -> tuple[np.ndarray, tuple[np.ndarray, ...]]:
    """A field's longitudes with one meridian given twice kept once, when its values are the
    same both times (arrays of time, level, latitude, longitude): a global field's first and
    last (-180 and 180, or 0 and 360: a cyclic column, as some tools write), or a regional
    field's 180 and -180 as it crosses 180 degrees (160..180 then -180..-160, which was refused
    as 'not strictly monotonic': a hostile-input review). With other values it is refused,
    naming both; more repeats are left to the field's own check, which refuses them."""
    if len(lon) < 3:
        return lon, values
    meridian = np.round(np.mod(lon, 360.0), 9) % 360.0
    _, first, counts = np.unique(meridian, return_index=True, return_counts=True)
    twice = np.flatnonzero(counts == 2)
    if len(twice) != 1 or counts.max() > 2:
        return lon, values
    i = int(first[twice[0]])
    j = int(np.flatnonzero(meridian == meridian[i])[1])
    if not all(np.allclose(a[..., i], a[..., j], rtol=0.0, atol=1e-9) for a in values):
        raise WeatherError(
            f"{source}: the longitudes {lon[i]:g} and {lon[j]:g} are the same meridian, with "
            "other values at each; give each meridian once"
        )
    keep = np.delete(np.arange(len(lon)), j)
    return lon[keep], tuple(a[..., keep] for a in values)


#: The times a field may hold (UTC, years): ERA5 begins in 1940; a time beyond these is a
#: misread unit (hours counted as seconds), not weather.
TIME_YEARS = (1900, 2200)
STANDARD_CALENDARS = ("standard", "gregorian", "proleptic_gregorian")


def _times_s(time: Any, source: str) -> np.ndarray:
    """The field's valid times as POSIX seconds: CF times in the standard calendar, decoded
    (numbers without units, text or another calendar's dates are refused, not guessed at)."""
    values = np.asarray(time.values)
    beyond = (
        f"{source}: the times run beyond the years {TIME_YEARS[0]}..{TIME_YEARS[1] - 1}; are "
        "the time units right?"
    )
    if values.dtype.kind != "M":
        calendar = str(time.encoding.get("calendar") or time.attrs.get("calendar") or "")
        if values.dtype.kind == "O" and calendar.lower() in STANDARD_CALENDARS:
            raise WeatherError(beyond)  # (dates beyond numpy's datetime64 are left as objects)
        if values.dtype.kind == "O" and calendar:
            found = f"dates in the calendar {calendar[:40]!r}"
        elif values.dtype.kind in "iufb":
            found = "plain numbers, without units"
        else:
            found = "text" if values.dtype.kind in "US" else f"values of type {values.dtype}"
        raise WeatherError(
            f"{source}: the times are {found}; vnav reads CF times in the standard calendar "
            "(numbers with units such as 'hours since 1900-01-01', as ERA5 and GFS write them)"
        )
    if np.isnat(values).any():
        raise WeatherError(f"{source}: the times have missing values; ask for a field without gaps")
    seconds = values.astype("datetime64[s]")
    low, high = (np.datetime64(f"{year}-01-01", "s") for year in TIME_YEARS)
    if not (low <= seconds.min() and seconds.max() < high):
        raise WeatherError(beyond)
    return seconds.astype(np.int64).astype(np.float64)


def _time_dimension(ds: Any, source: str) -> Any:
    """The dataset with one dimension `time` of valid times (a single time: of length 1)."""
    if "valid_time" in ds.dims:  # ERA5 from the CDS since 2024
        return ds.drop_vars("time", errors="ignore").rename({"valid_time": "time"})
    if "step" in ds.dims:  # GRIB forecast steps: valid_time = time + step
        if "time" in ds.dims:
            raise WeatherError(f"{source}: several forecast runs and steps; give one run")
        valid = ds["valid_time"] if "valid_time" in ds.coords else ds["time"] + ds["step"]
        ds = ds.assign_coords(step=valid.values).drop_vars(
            [c for c in ("time", "valid_time") if c in ds.coords]
        )
        return ds.rename({"step": "time"})
    if "time" in ds.dims:  # the older ERA5 layout
        return ds.drop_vars("valid_time", errors="ignore")
    for name in ("valid_time", "time"):  # one time, as a scalar coordinate
        if name in ds.coords:
            value = ds[name].values
            ds = ds.drop_vars([c for c in ("time", "valid_time", "step") if c in ds.coords])
            return ds.expand_dims(time=[value])
    raise WeatherError(f"{source}: no time (valid_time or time) coordinate")


def clear_cache() -> None:
    """Forget the field read (tests that rewrite a file in place)."""
    _CACHE.clear()
