"""The WGS84 geodesic problems, solved by one pyproj `Geod(ellps="WGS84")`, with the answers of
a command's first few small problems kept on disk so that asking again needs no pyproj at all.

Importing pyproj takes about 0.1 s (its package loads PROJ and its CRS, transformer and network
modules), a quarter of what `vnav cost` of a plan took, to solve a handful of geodesics: pyproj's
geod module is loaded alone (_light_geod_class, some 15 ms), and for a command's first problems
not even that. The first MEMO_CALLS problems of a process of at most MEMO_POINTS points each are
kept in the cache folder of the PDBs (vnav_cli/pdb/cache.py: the same location, the same
VNAV_CACHE_DIR=off), one small file each, under a digest of the problem, its inputs' exact bytes
and the installed pyproj (the name, size and modification time of each file of its package and
of the libraries its wheel ships, the rule Python's own bytecode cache follows), so an entry
holds exactly what pyproj answers. A batch, or any longer job, asks pyproj for everything else.
The memo is an optimisation only: an entry that does not read back whole (its digest) is solved
again and written anew; no more than KEEP_ENTRIES are kept, the least recently written or read go
(vnav_cli/cache_files.py).
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import os
import threading
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from vnav_cli.cache_files import prune, touch

if TYPE_CHECKING:
    from pyproj import Geod

#: Problems kept: the first this many of a process, of at most this many points each.
MEMO_CALLS = 16
MEMO_POINTS = 256
KEEP_ENTRIES = 512
#: A new value for every change to what an entry holds.
_VERSION = "geodesic-memo 1"
_DIGEST_BYTES = 16
_calls = [0]


def memo_off() -> None:
    """Ask pyproj for every problem from now on, as after the first MEMO_CALLS: for a batch,
    whose problems are its routes', each asked once a process. Kept, they would be written
    (0.1 s of a worker's first chunk) only to push out the entries of the plans costed alone.
    It holds for the rest of the process (a Python session that costs a batch and then a plan
    asks pyproj for the plan too: slower by pyproj's import, never different)."""
    _calls[0] = max(_calls[0], MEMO_CALLS)


_GEOD: list[Geod] = []
#: The first solver is made under this lock: threads that ask at once would each load pyproj,
#: one of them finding it half-loaded (found by a review: 8 threads, "cannot import name").
_GEOD_LOCK = threading.Lock()


def _geod() -> Geod:
    if not _GEOD:
        with _GEOD_LOCK:
            if not _GEOD:
                _GEOD.append(_geod_class()(ellps="WGS84"))
    return _GEOD[0]


def _geod_class() -> type[Geod]:
    """pyproj's public Geod class (pyproj.geod.Geod), loaded by _light_geod_class where that
    works in a process of the vnav command's own (launch.COMMAND_PROCESS), else by importing the
    pyproj package as usual."""
    import sys

    from vnav_cli import launch

    if launch.COMMAND_PROCESS[0] and "pyproj" not in sys.modules:
        with contextlib.suppress(Exception):
            return _light_geod_class()
    from pyproj import Geod

    return Geod


def _light_geod_class() -> type[Geod]:
    """pyproj.geod.Geod, loaded without running the pyproj package's __init__ until something
    asks the package for more. The package's __init__ imports its CRS, transformer, database and
    network modules (60-80 ms on this project's machines, as much as the rest of a batch
    worker's start-up), none of which a geodesic needs; pyproj.geod and the six small modules it
    imports load in some 15 ms. The package module is made from pyproj's own spec and put in
    sys.modules with a module __getattr__ and __dir__ (PEP 562): the first name asked of it
    that it does not have yet (`pyproj.CRS`, `from pyproj import Transformer`,
    `pyproj.__version__`; or dir()) runs the real __init__ in it, which finds its submodules
    loaded, and then answers. So the package is pyproj's own, whole as soon as anyone looks,
    and `pyproj.Geod` is this class (a submodule imported directly before that, `import
    pyproj.transformer`, would find the package half-loaded: hence launch.COMMAND_PROCESS).
    What goes wrong on the way (another pyproj layout) drops every pyproj module it loaded
    and raises."""
    import importlib.util
    import sys

    spec = importlib.util.find_spec("pyproj")
    if spec is None or spec.loader is None or spec.submodule_search_locations is None:
        raise ImportError("pyproj is not a package here")
    loader = spec.loader
    package = importlib.util.module_from_spec(spec)

    lock = threading.Lock()

    def whole() -> None:
        with lock:  # (once, whichever thread asks first)
            if hasattr(package, "__getattr__"):
                delattr(package, "__getattr__")
                delattr(package, "__dir__")
                loader.exec_module(package)

    def complete(name: str) -> Any:
        whole()
        return getattr(package, name)

    def listed() -> list[str]:
        whole()
        return dir(package)

    setattr(package, "__getattr__", complete)  # noqa: B010 (a module's own, PEP 562)
    setattr(package, "__dir__", listed)  # noqa: B010
    before = set(sys.modules)
    sys.modules["pyproj"] = package
    try:
        from pyproj.geod import Geod as Light
    except BaseException:
        for name in set(sys.modules) - before:
            if name == "pyproj" or name.startswith("pyproj."):
                del sys.modules[name]
        raise
    return Light


def inverse(lon1: Any, lat1: Any, lon2: Any, lat2: Any) -> Any:
    """pyproj's `Geod.inv`: (azimuth 1 to 2, azimuth 2 to 1, distance in metres)."""
    if _calls[0] >= MEMO_CALLS:  # (a batch builds a route a row: no more than a call here)
        return _geod().inv(lon1, lat1, lon2, lat2)
    return _solve("inv", (lon1, lat1, lon2, lat2))


def forward(lon: Any, lat: Any, azimuth_deg: Any, distance_m: Any) -> Any:
    """pyproj's `Geod.fwd`: (longitude, latitude, back azimuth) of the end points."""
    if _calls[0] >= MEMO_CALLS:
        return _geod().fwd(lon, lat, azimuth_deg, distance_m)
    return _solve("fwd", (lon, lat, azimuth_deg, distance_m))


def _solve(problem: str, args: tuple[Any, ...]) -> Any:
    entry = _entry(problem, args)
    if entry is None:
        return getattr(_geod(), problem)(*args)
    path, scalar, count = entry
    known = _read(path, count)
    if known is not None:
        touch(path)  # (used: the last to go)
        return tuple(float(a[0]) for a in known) if scalar else known
    answer = getattr(_geod(), problem)(*args)
    _write(path, [np.asarray(a, dtype=np.float64).ravel() for a in answer])
    return answer


def _entry(problem: str, args: tuple[Any, ...]) -> tuple[Path, bool, int] | None:
    """The memo file of a problem, whether it is one of floats, and its point count; None when
    the memo is off or the problem is not one it keeps."""
    _calls[0] += 1
    scalar = all(type(a) is float for a in args)
    if not scalar and not all(isinstance(a, np.ndarray) and a.ndim == 1 for a in args):
        return None
    arrays = [np.ascontiguousarray(a, dtype=np.float64) for a in args]
    count = arrays[0].size
    if count > MEMO_POINTS or any(a.size != count for a in arrays):
        return None
    from vnav_cli.pdb.cache import cache_dir

    where, installed = cache_dir(), _pyproj_files()
    if where is None or installed is None:
        return None
    h = hashlib.blake2b(f"{_VERSION} {problem} {scalar}\n{installed}\n".encode(), digest_size=16)
    for a in arrays:
        h.update(a.tobytes())
    return where / "geodesic" / f"{h.hexdigest()}.bin", scalar, count


@functools.cache
def _pyproj_files() -> str | None:
    """What identifies the installed pyproj without importing it: each file of its package
    folder and of the folder of libraries beside it (pyproj.libs), with its size and
    modification time. None when it is not found."""
    import importlib.util

    with contextlib.suppress(ImportError, ValueError, OSError):
        spec = importlib.util.find_spec("pyproj")
        if spec is None or spec.origin is None:
            return None
        package = Path(spec.origin).parent
        lines = []
        for folder in (package, package.with_name("pyproj.libs")):
            if folder.is_dir():
                for entry in sorted(os.scandir(folder), key=lambda e: e.name):
                    if entry.is_file():
                        s = entry.stat()
                        lines.append(f"{entry.path}\t{s.st_size}\t{s.st_mtime_ns}")
        return "\n".join(lines)
    return None


def _read(path: Path, count: int) -> tuple[np.ndarray, ...] | None:
    """The three answer arrays of an entry, or None when it is missing or damaged."""
    try:
        data = path.read_bytes()
    except OSError:
        return None
    digest, body = data[:_DIGEST_BYTES], data[_DIGEST_BYTES:]
    if len(body) != 3 * 8 * count or hashlib.blake2b(body, digest_size=16).digest() != digest:
        return None
    values = np.frombuffer(body, dtype="<f8").astype(np.float64)
    return values[:count], values[count : 2 * count], values[2 * count :]


def _write(path: Path, answer: list[np.ndarray]) -> None:
    body = b"".join(a.astype("<f8").tobytes() for a in answer)
    tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp")
    with contextlib.suppress(OSError):
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_bytes(hashlib.blake2b(body, digest_size=16).digest() + body)
        os.replace(tmp, path)  # atomic: a reader never sees half an entry
        prune(path.parent, "*.bin", KEEP_ENTRIES)
    with contextlib.suppress(OSError):
        tmp.unlink(missing_ok=True)
