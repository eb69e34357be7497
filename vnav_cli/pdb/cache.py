"""A binary cache of parsed PDB tables, so that a command does not parse 200,000 CSV rows each run.

A PDB folder is read from its CSV files once (and validated, with every check of the format);
its tables (and its checked aircraft.yaml, as the text of Python literals) are then kept as one
.npz file in the user's cache folder, under a key made of the
content of the folder's files (a digest of each file's name and bytes) and vnav's version. An
entry holds three arrays: every table's grids and values end to end in one array of floats, the
layout that cuts them out again (JSON text) and the aircraft info: reading an .npz member costs
some 0.3 ms whatever its size, and an entry of an array per grid and output (66 of them) took
20 ms to read, most of a command's PDB. Any
change to any file gives a new key, so a stale entry is never used, even when an edited file
keeps its size and modification time (as `cp -p` or `tar x` can leave it). The cache is an
optimisation only: when its folder cannot be written, or an entry cannot be read, vnav reads the
CSV files.

Location: $VNAV_CACHE_DIR, else $XDG_CACHE_HOME/vnav, else ~/.cache/vnav; VNAV_CACHE_DIR=off
turns it off. At most KEEP_ENTRIES PDBs are kept: the least recently written or read go
(vnav_cli/cache_files.py).
"""

from __future__ import annotations

import ast
import contextlib
import dataclasses
import hashlib
import json
import math
import os
from pathlib import Path

import numpy as np

from vnav_cli import __version__
from vnav_cli.cache_files import prune, touch
from vnav_cli.pdb.aircraft import AircraftInfo
from vnav_cli.pdb.format import Pdb, read_aircraft_yaml, read_pdb
from vnav_cli.pdb.table import OPTIONAL_TABLE_SPECS, TABLE_SPECS, Table

ENV_VAR = "VNAV_CACHE_DIR"
#: Parsed PDBs kept (four times the shipped ones): the least recently written or read go.
KEEP_ENTRIES = 48
#: The name of a PDB entry: its 32-character key (weather entries are named weather-KEY).
_ENTRY_GLOB = "?" * 32 + ".npz"


def cache_dir() -> Path | None:
    """Where cached tables go, or None when caching is off."""
    env = os.environ.get(ENV_VAR)
    if env is not None:
        return None if env.strip().lower() in ("", "off", "0", "no") else Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "vnav"


def content_digest(folder: Path) -> str:
    """A digest of a PDB folder's content: each regular file's name, size and bytes."""
    h = hashlib.sha256(b"vnav-pdb content 1\n")
    for entry in sorted(folder.iterdir(), key=lambda p: p.name):
        if entry.is_file():
            with entry.open("rb") as stream:
                data = stream.read()
            h.update(f"{entry.name}\t{len(data)}\n".encode())
            h.update(data)
    return h.hexdigest()


#: The version of the rules a cached PDB was read by: bumped when the reader refuses what it
#: read before (4: a cell with a leading zero, an entry of the folder the format does not know;
#: 5: limits.mmo not below 1), so that an entry cached before is read, and refused, again.
_READER_RULES = 5


#: The layout of an entry: part of its key, so that an entry of another layout is never read
#: (2: the tables in one array of floats and a layout; 1: an array per grid and output).
_LAYOUT = 2


def _key(folder: Path) -> str:
    """A digest of everything a PDB's tables depend on: its files' content, the names of its
    other entries (a subfolder, which the reader refuses), the reader's rules, the entry's
    layout and vnav's version."""
    rules = f"vnav {__version__} pdb-cache {_READER_RULES} layout {_LAYOUT}\n"
    h = hashlib.sha256(rules.encode())
    h.update(content_digest(folder).encode())
    for entry in sorted(folder.iterdir(), key=lambda p: p.name):
        if not entry.is_file():
            h.update(f"not a file\t{entry.name}\n".encode())
    return h.hexdigest()[:32]


def load(folder: Path) -> Pdb:
    """The PDB of a folder: from the cache when it holds this exact folder's tables."""
    where = cache_dir()
    if where is None:
        return read_pdb(folder)
    try:
        entry = where / f"{_key(folder)}.npz"
    except OSError:
        return read_pdb(folder)
    cached = _from_cache(folder, entry)
    if cached is not None:
        touch(entry)  # (used: the last to go)
        return cached
    pdb = read_pdb(folder)
    _store(pdb, entry)
    return pdb


def _from_cache(folder: Path, entry: Path) -> Pdb | None:
    if not entry.is_file():
        return None
    try:
        with np.load(entry, allow_pickle=False) as data:
            layout = json.loads(str(data["layout"]))
            floats = data["floats"]
            # Parsing aircraft.yaml again would take longer than reading all the tables.
            info = str(data["aircraft/info"]) if "aircraft/info" in data else None
        tables = {}
        for name, axes, outputs, shape, at in layout["tables"]:
            grids = []
            for size in shape:
                grids.append(floats[at : at + size])
                at += size
            n = math.prod(shape)
            values = {
                o: floats[at + k * n : at + (k + 1) * n].reshape(shape)
                for k, o in enumerate(outputs)
            }
            tables[name] = Table(name, tuple(axes), tuple(grids), tuple(outputs), values)
        if [*TABLE_SPECS] != [n for n in tables if n not in OPTIONAL_TABLE_SPECS]:
            return None  # (an entry from another table set)
        aircraft = read_aircraft_yaml(folder) if info is None else _aircraft(info)
    except Exception:  # a damaged or foreign entry: read the CSV files instead
        return None
    return Pdb(folder.name, folder, aircraft, **tables)


def _store(pdb: Pdb, entry: Path) -> None:
    stored = dict(pdb.tables())
    if pdb.holding is not None:
        stored["holding"] = pdb.holding
    pieces: list[np.ndarray] = []
    layout: list[list[object]] = []  # (name, axes, outputs, shape, where its floats begin)
    at = 0
    for name, table in stored.items():
        shape = [int(g.size) for g in table.grids]
        layout.append([name, list(table.axes), list(table.outputs), shape, at])
        for part in (*table.grids, *(table.values[o] for o in table.outputs)):
            pieces.append(np.ravel(part))
            at += pieces[-1].size
    arrays: dict[str, np.ndarray] = {
        "layout": np.array(json.dumps({"tables": layout})),
        "floats": np.concatenate(pieces).astype(np.float64, copy=False),
    }
    info = _literals(pdb.aircraft)
    if info is not None:
        arrays["aircraft/info"] = np.array(info)
    tmp = entry.with_name(f"{entry.stem}.{os.getpid()}.tmp.npz")
    with contextlib.suppress(OSError):
        entry.parent.mkdir(parents=True, exist_ok=True)
        np.savez(tmp, **arrays)  # type: ignore[arg-type]
        os.replace(tmp, entry)  # atomic: a reader never sees half an entry
        prune(entry.parent, _ENTRY_GLOB, KEEP_ENTRIES)
    with contextlib.suppress(OSError):
        tmp.unlink(missing_ok=True)


def _literals(info: AircraftInfo) -> str | None:
    """The fields of the aircraft info as the text of Python literals, or None when a value is
    not one that reads back exactly (a date, say: the entry then keeps no info)."""
    text = repr(dataclasses.asdict(info))
    try:
        back = ast.literal_eval(text)
    except (ValueError, SyntaxError, MemoryError, RecursionError):
        return None
    return text if repr(back) == text else None


def _aircraft(text: str) -> AircraftInfo:
    return AircraftInfo(**ast.literal_eval(text))
