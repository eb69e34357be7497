"""The one rule for how many files a cache keeps: the most recently written or used go last.

vnav's caches (parsed PDBs, vnav_cli/pdb/cache.py; weather fields, vnav_cli/weather/cache.py;
geodesic answers, vnav_cli/geodesic.py) share a folder and write one file an entry, atomically.
After writing one, each keeps no more than its own number of entries: the files of its name
pattern whose modification time is oldest are removed (a cache marks an entry it reads as used by
touching it). Nothing here fails: a file that cannot be read or removed is left alone.
"""

from __future__ import annotations

import contextlib
import fnmatch
import os
from pathlib import Path


def prune(folder: Path, pattern: str, keep: int) -> None:
    """Remove all but the `keep` most recently written or used files of `folder` that match
    the glob `pattern`.

    The names are listed first and only a folder over the limit has its entries' times read:
    a write of one entry used to stat them all (7.5 ms for 371 geodesic entries, 0.5 ms to
    list them), and the first run of a plan writes a dozen. (Once a cache is full, each write
    still reads them all, to find the oldest.)"""
    try:
        with os.scandir(folder) as listing:
            matching = [e.path for e in listing if fnmatch.fnmatchcase(e.name, pattern)]
    except OSError:
        return
    if len(matching) <= keep:
        return
    entries = []
    for name in matching:
        path = Path(name)
        with contextlib.suppress(OSError):
            entries.append((path.stat().st_mtime_ns, path))
    for _mtime, path in sorted(entries, reverse=True)[keep:]:
        with contextlib.suppress(OSError):
            path.unlink()


def touch(path: Path) -> None:
    """Mark an entry as just used (its modification time now), so that prune keeps it longer."""
    with contextlib.suppress(OSError):
        os.utime(path)
