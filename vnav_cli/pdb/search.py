"""Where PDBs are found: the folders of VNAV_PDB_PATH, in order, then the shipped folder.

A folder of your own comes first, so that a PDB you built or corrected (an A320 of your fleet)
takes the place of the shipped one of the same name; `vnav pdb list` shows both, and which wins.
"""

from __future__ import annotations

import contextlib
import functools
import importlib.resources
import importlib.util
import os
from dataclasses import dataclass
from pathlib import Path

from vnav_cli.errors import PdbError
from vnav_cli.pdb.buildable import build_hint
from vnav_cli.pdb.format import AIRCRAFT_FILE, Pdb

ENV_VAR = "VNAV_PDB_PATH"
_SHIPPED_PACKAGE = "vnav_cli.shipped_pdb"


@functools.cache
def shipped_pdb_dir() -> Path:
    """The folder of the open PDBs that ship with vnav (the repository's top-level pdb/), found
    once per process (an install does not move under it)."""
    try:
        folder = importlib.resources.files(_SHIPPED_PACKAGE)
    except ModuleNotFoundError:
        # Running from a source tree that was never installed: pdb/ sits beside vnav_cli/.
        return Path(__file__).resolve().parents[2] / "pdb"
    if isinstance(folder, Path):
        return folder
    # The folder has no __init__.py, so it may import as a namespace package (a MultiplexedPath).
    spec = importlib.util.find_spec(_SHIPPED_PACKAGE)
    locations = list(spec.submodule_search_locations or []) if spec else []
    return Path(locations[0]) if locations else Path(__file__).resolve().parents[2] / "pdb"


def search_path() -> list[Path]:
    """The folders searched for PDBs by name, in order: VNAV_PDB_PATH's, then the shipped one.

    A folder of VNAV_PDB_PATH that is not there is an error, not skipped: a misspelt folder
    would otherwise fly the shipped PDB of the same name in place of the user's own. So is a
    PDB folder itself (it holds aircraft.yaml), which would do the same.
    """
    folders = []
    for given in os.environ.get(ENV_VAR, "").split(os.pathsep):
        if not given:
            continue
        folder = Path(given).expanduser()
        if not folder.is_dir():
            what = "is not a folder" if folder.exists() else "no such folder"
            raise PdbError(
                f"{ENV_VAR}: {given}: {what}; give the folders that hold your PDBs, separated "
                f"by {os.pathsep!r} (or unset {ENV_VAR} to fly the shipped PDBs only)"
            )
        if (folder / AIRCRAFT_FILE).is_file():  # a PDB, not a folder of PDBs: its name would
            # find the shipped PDB of that name instead
            parent = str(folder.resolve().parent)  # (of `.` too, run inside the PDB)
            raise PdbError(
                f"{ENV_VAR}: {given}: is a PDB folder (it holds {AIRCRAFT_FILE}), not a folder "
                f"of PDBs; give the folder that holds it ({parent}), or the PDB's path as the "
                "aircraft"
            )
        folders.append(folder)
    return [*folders, shipped_pdb_dir()]


@dataclass(frozen=True)
class FoundPdb:
    """A PDB folder on the search path; `shadowed_by` is the folder of the same name that comes
    before it (and is used instead), None for the one a name finds."""

    name: str
    path: Path
    shipped: bool
    shadowed_by: Path | None = None


def all_pdbs() -> list[FoundPdb]:
    """Every PDB folder on the search path, by name, then in search-path order."""
    shipped = shipped_pdb_dir()
    found: list[FoundPdb] = []
    first: dict[str, Path] = {}
    for folder in search_path():
        if not folder.is_dir():  # (the shipped folder of an install without it)
            continue
        for sub in sorted(folder.iterdir()):
            if (sub / AIRCRAFT_FILE).is_file():
                found.append(FoundPdb(sub.name, sub, folder == shipped, first.get(sub.name)))
                first.setdefault(sub.name, sub)
    return sorted(found, key=lambda f: (f.name, f.shadowed_by is not None))


def list_pdbs() -> list[tuple[str, Path]]:
    """Every PDB a name finds, as (name, folder), by name; the first of two same names wins."""
    return [(f.name, f.path) for f in all_pdbs() if f.shadowed_by is None]


def _is_explicit_path(name_or_path: str) -> bool:
    # A backslash counts everywhere, as in flight plans: no aircraft name contains one.
    separators = {os.sep, "/", "\\", *([os.altsep] if os.altsep else [])}
    return name_or_path.startswith((".", "~")) or any(s in name_or_path for s in separators)


def find_pdb(name_or_path: str, allow_path: bool = True) -> Path:
    """The folder of a PDB given by name (on the search path) or, if allowed, by path."""
    if allow_path and _is_explicit_path(name_or_path):
        folder = Path(name_or_path).expanduser()
        if not folder.is_dir():
            what = "not a folder (a PDB is a folder)" if folder.exists() else "no such PDB folder"
            raise PdbError(f"{name_or_path}: {what}")
        return folder
    for folder in search_path():  # the first folder holding the name, as list_pdbs has it
        with contextlib.suppress(OSError):
            if (
                name_or_path in os.listdir(folder)
                and (folder / name_or_path / AIRCRAFT_FILE).is_file()
            ):
                return folder / name_or_path
    available = list_pdbs()
    # Aircraft types are often typed in lower case (a320): accept that when it is unambiguous.
    folded = [p for n, p in available if n.casefold() == name_or_path.casefold()]
    if len(folded) == 1:
        return folded[0]
    names = ", ".join(n for n, _ in available) or "none"
    where = os.pathsep.join(str(p) for p in search_path())
    raise PdbError(
        f"unknown aircraft {name_or_path!r}; available: {names} (search path: {where}; "
        f"add folders with {ENV_VAR}){build_hint(name_or_path)}"
    )


def load_pdb(name_or_path: str) -> Pdb:
    """The PDB of an aircraft name or folder, read once per process and folder."""
    return load_folder(find_pdb(name_or_path))


def load_folder(folder: Path) -> Pdb:
    """The PDB of a folder found by find_pdb, read once per process and folder."""
    return _read_cached(folder.resolve())


@functools.lru_cache(maxsize=16)
def _read_cached(folder: Path) -> Pdb:
    from vnav_cli.pdb import cache

    return cache.load(folder)
