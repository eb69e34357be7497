"""A binary cache of weather fields read, so that a command does not import xarray and decode a
NetCDF or GRIB2 file at every run (about 1.5 s of imports alone, in every batch worker).

A field is read from its file once (with every check of vnav_cli/weather/read.py); its arrays
are then kept as one .npz file in the cache folder of the PDBs (vnav_cli/pdb/cache.py: the same
location and the same VNAV_CACHE_DIR=off), under a key made of the file's bytes and vnav's
version, so an edited file never meets a stale entry whatever its size and modification time.
The cache is an optimisation only: when its folder cannot be written, or an entry cannot be
read or fails the reader's checks (every value finite, axes of one dimension), the file is
read again. Fields of more than MAX_CACHED_BYTES are not kept (a global GFS step is most of a
gigabyte decoded), and no more than KEEP_ENTRIES fields are: the least recently written or read go
(vnav_cli/cache_files.py).
Change _VERSION with any change to what vnav_cli/weather/read.py makes of a file.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np

from vnav_cli import __version__
from vnav_cli.cache_files import prune, touch
from vnav_cli.pdb.cache import cache_dir
from vnav_cli.weather.field import WeatherField

#: The arrays of a field, as WeatherField names them.
ARRAYS = (
    "time_s", "altitude_ft", "level_hpa", "lat_deg", "lon_deg", "east_kt", "north_kt",
    "isa_dev_c",
)  # fmt: skip
_CHUNK = 1 << 22
#: Fields kept: the largest (bytes of its arrays) and how many.
MAX_CACHED_BYTES = 256 << 20
KEEP_ENTRIES = 16
#: What read.py makes of a file: a new value for every change to it.
_VERSION = "weather-cache 8"  # 2: u, v, t units, bounds; 3: times; 4: axes units; 5: dims;
# 6: u, v, t without units refused; 7: a cyclic meridian once, a field across 180 not global;
# 8: a 32-bit global grid wraps, the reader (the name's suffix: NetCDF or GRIB2) in the key


def _key(path: Path) -> str:
    """A digest of a weather file's bytes, vnav's version and the reader's (_VERSION), and of
    which reader its name asks for: GRIB2 bytes named .nc are read (and refused) as NetCDF,
    cached or not (they were costed once the .grib2 had been read: a review)."""
    from vnav_cli.weather.read import GRIB_SUFFIXES

    kind = "grib2" if path.suffix.lower() in GRIB_SUFFIXES else "netcdf"
    h = hashlib.sha256(f"vnav {__version__} {_VERSION} {kind}\n".encode())
    with path.open("rb") as stream:
        while chunk := stream.read(_CHUNK):
            h.update(chunk)
    return h.hexdigest()[:32]


def load(path: Path, read: Callable[[Path], WeatherField]) -> WeatherField:
    """The field of a file: from the cache when it holds this exact file's field, else `read`
    (and kept for the next time)."""
    where = cache_dir()
    if where is None:
        return read(path)
    try:
        entry = where / f"weather-{_key(path)}.npz"
    except OSError:
        return read(path)  # (which says what is wrong with the file)
    cached = _from_cache(entry, str(path))
    if cached is not None:
        touch(entry)  # (used: the last to go)
        return cached
    field = read(path)
    _store(field, entry)
    return field


def _from_cache(entry: Path, source: str) -> WeatherField | None:
    if not entry.is_file():
        return None
    try:
        with np.load(entry, allow_pickle=False) as data:
            arrays = {name: np.asarray(data[name], dtype=np.float64) for name in ARRAYS}
        axes_ok = all(arrays[n].ndim == 1 for n in ARRAYS[:5])
        if not axes_ok or not all(np.isfinite(a).all() for a in arrays.values()):
            return None  # (not what the reader makes: read the file)
        return WeatherField(source=source, **arrays)
    except Exception:  # a damaged or foreign entry: read the file instead
        return None


def _store(field: WeatherField, entry: Path) -> None:
    arrays = {name: getattr(field, name) for name in ARRAYS}
    if sum(a.nbytes for a in arrays.values()) > MAX_CACHED_BYTES:
        return
    tmp = entry.with_name(f"{entry.stem}.{os.getpid()}.tmp.npz")
    with contextlib.suppress(OSError):
        entry.parent.mkdir(parents=True, exist_ok=True)
        np.savez(tmp, **arrays)
        os.replace(tmp, entry)  # atomic: a reader never sees half an entry
        prune(entry.parent, "weather-*.npz", KEEP_ENTRIES)
    with contextlib.suppress(OSError):
        tmp.unlink(missing_ok=True)
