"""Reader, checker and writer of the PDB folder format `vnav-pdb/1` (docs/pdb-format.md)."""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from vnav_cli.errors import PdbError
from vnav_cli.outputs import write_whole
from vnav_cli.pdb.aircraft import (  # noqa: F401 - the format's public names, kept here
    _LIMIT_KEYS,
    _TOP_KEYS,
    AIRCRAFT_FILE,
    FORMAT,
    MAX_AIRCRAFT_BYTES,
    AircraftInfo,
    _read_aircraft,
)
from vnav_cli.pdb.compressed import (
    GZIP_SUFFIX,
    PLAIN_SUFFIX,
    both_forms,
    encode_table_text,
    table_file,
    write_table_file,
)
from vnav_cli.pdb.table import OPTIONAL_TABLE_SPECS, TABLE_SPECS, Table, fmt_number
from vnav_cli.pdb.tables_csv import (  # noqa: F401 - MAX_TABLE_BYTES, _read_table re-exported
    MAX_TABLE_BYTES,
    _read_table,
    problem_count,
)


@dataclass(frozen=True, eq=False)
class Pdb:
    """A loaded Performance Database: the aircraft and its seven tables."""

    name: str
    path: Path
    aircraft: AircraftInfo
    climb_ias: Table
    climb_accel: Table
    climb_mach: Table
    cruise_mach: Table
    descent_mach: Table
    descent_decel: Table
    descent_ias: Table
    #: The optional holding table (fuel planning's reserves); None when the folder has none.
    holding: Table | None = None

    def tables(self) -> dict[str, Table]:
        """The seven tables by name, in the order of the format's specification."""
        return {name: getattr(self, name) for name in TABLE_SPECS}


def read_pdb(path: Path) -> Pdb:
    """Read and validate a PDB folder; PdbError names the first defect's file and line."""
    problems, pdb = _scan(Path(path))
    if pdb is None:
        raise PdbError(_one_line(problems, path))
    return pdb


def check_pdb(path: Path) -> list[str]:
    """Every problem of a PDB folder, one message each (empty when it is valid): what reading
    it finds, and the defaults no plan could fly (which reading leaves to the plans)."""
    problems, pdb = _scan(Path(path))
    if pdb is None:
        return problems
    from vnav_cli.plan_check import default_problems

    return [
        *default_problems(pdb.aircraft, str(Path(path) / AIRCRAFT_FILE)),
        *range_problems(pdb),
    ]


#: How far (kg) a fuel-planning weight may lie outside OEW..MTOW: the builder rounds its
#: weights from OEW to MTOW to whole kilograms.
_WEIGHT_ROUNDING_KG = 0.5


def range_problems(pdb: Pdb) -> list[str]:
    """What of a PDB that reads is out of the aircraft's own range (`vnav pdb check`): the
    fuel-planning weights (lto.weight_kg, holding's weight_kg) outside OEW..MTOW, and a
    limits.max_altitude_ft above the highest altitude of the cruise table, where a plan the
    limit allows would be refused as outside the table."""
    ac = pdb.aircraft
    yaml_file = pdb.path / AIRCRAFT_FILE
    oew, mtow = ac.oew_kg, ac.mtow_kg
    span = f"limits.oew_kg..mtow_kg, {fmt_number(oew)}..{fmt_number(mtow)} kg"
    out = []
    weights: list[tuple[str, tuple[float, ...]]] = []
    if ac.lto:
        weights.append((f"{yaml_file}: lto.weight_kg", tuple(ac.lto["weight_kg"])))
    if pdb.holding is not None:
        grid = pdb.holding.grids[pdb.holding.axes.index("weight_kg")]
        weights.append(
            (f"{table_file(pdb.path, 'holding')}: column weight_kg", tuple(float(w) for w in grid))
        )
    for where, values in weights:
        outside = [
            w for w in values if not oew - _WEIGHT_ROUNDING_KG <= w <= mtow + _WEIGHT_ROUNDING_KG
        ]
        if outside:
            shown = ", ".join(fmt_number(w) for w in outside[:3])
            more = f" and {len(outside) - 3} more" if len(outside) > 3 else ""
            out.append(
                f"{where}: {shown}{more} kg outside the aircraft's weights ({span}); fuel "
                "planning's weights run from OEW to MTOW"
            )
    cruise = pdb.cruise_mach
    top_ft = float(max(cruise.grids[cruise.axes.index("altitude_ft")]))
    if ac.max_altitude_ft > top_ft:
        out.append(
            f"{yaml_file}: limits.max_altitude_ft: {fmt_number(ac.max_altitude_ft)} is above the "
            f"highest altitude of {table_file(pdb.path, 'cruise_mach').name}, "
            f"{fmt_number(top_ft)} ft; a plan the limit allows higher would be refused as "
            "outside the table"
        )
    return out


def read_aircraft_yaml(path: Path) -> AircraftInfo:
    """Only the aircraft.yaml of a PDB folder (quick, for listings); PdbError if not valid."""
    path = Path(path)
    file = path if path.suffix in (".yaml", ".yml") else path / AIRCRAFT_FILE
    problems: list[str] = []
    info = _read_aircraft(file, problems)
    if info is None:
        raise PdbError(_one_line(problems, path))
    return info


def _one_line(problems: list[str], path: Path) -> str:
    """The first problem, and how many more there are."""
    if not problems:  # not expected: every defect found comes with a message
        return f"{path}: not a valid PDB"
    more = problem_count(problems) - 1  # (a line '... and N more' stands for N)
    if not more:
        return problems[0]
    noun = "problem" if more == 1 else "problems"
    return f"{problems[0]} (and {more} more {noun}; run `vnav pdb check {path}`)"


def _scan(path: Path) -> tuple[list[str], Pdb | None]:
    """Read everything that can be read, collecting problems rather than stopping at the first."""
    try:
        folder = path.is_dir()
        what = "is not a folder" if not folder and path.exists() else "no such PDB folder"
    except (OSError, ValueError) as exc:  # (a name too long to look up)
        folder, what = False, f"cannot be read: {getattr(exc, 'strerror', None) or exc}"
    if not folder:
        return [f"{path}: {what}"], None
    problems: list[str] = _unknown_files(path)
    aircraft = _read_aircraft(path / AIRCRAFT_FILE, problems)
    problems.extend(m for m in (both_forms(path, name) for name in TABLE_SPECS) if m)
    tables = {
        name: _read_table(table_file(path, name), name, spec, problems)
        for name, spec in TABLE_SPECS.items()
    }
    found = {name: t for name, t in tables.items() if t is not None}
    for name, spec in OPTIONAL_TABLE_SPECS.items():
        problems.extend(m for m in [both_forms(path, name)] if m)
        file = table_file(path, name)
        if file.exists() or file.is_symlink():
            found[name] = _read_table(file, name, spec, problems)  # type: ignore[assignment]
    if problems or aircraft is None or any(found.get(n) is None for n in TABLE_SPECS):
        return problems, None
    return [], Pdb(path.name, path, aircraft, **found)


#: The names a PDB folder may hold, as messages list them.
ALLOWED_FILES = (
    f"allowed: {AIRCRAFT_FILE} and TABLE.csv or TABLE.csv.gz for the tables "
    f"{', '.join(TABLE_SPECS)}, {', '.join(OPTIONAL_TABLE_SPECS)} (optional)"
)


def known_files() -> tuple[str, ...]:
    """The names a PDB folder may hold: aircraft.yaml and each table, plain or gzipped."""
    tables = [*TABLE_SPECS, *OPTIONAL_TABLE_SPECS]
    return (AIRCRAFT_FILE, *(f"{t}{s}" for t in tables for s in (PLAIN_SUFFIX, GZIP_SUFFIX)))


#: Name endings of the files a PDB is made of: an entry ending so that the format does not
#: know is a table or aircraft file misnamed.
_PDB_LIKE = (".csv", ".gz", ".yaml", ".yml")


def _unknown_files(path: Path) -> list[str]:
    """A message for each entry of the folder that looks like a file of the format but is not
    one (unknown_files)."""
    try:
        return [message for _, message in unknown_files(path)]
    except OSError as e:
        return [f"{path}: cannot be listed: {e.strerror or e}"]


def unknown_files(path: Path) -> list[tuple[str, str]]:
    """(name, message) of each entry of a PDB folder that looks like a file of the format but
    is not one (holdng.csv, climb_mach.CSV, aircraft.yml, a folder named holding): a misspelt
    table would otherwise be left out without a word. Other entries are not the PDB's and are
    left alone: hidden files (.DS_Store), a README, notes, a subfolder of sources."""
    known = known_files()
    problems = []
    for name in sorted(entry.name for entry in path.iterdir()):
        if name in known or name.startswith("."):
            continue
        close = difflib.get_close_matches(name, known, n=1, cutoff=0.6)
        if not close and not name.lower().endswith(_PDB_LIKE):
            continue
        hint = f"; did you mean {close[0]!r}?" if close else ""
        problems.append(
            (name, f"{path / name}: not a file of a PDB folder{hint} ({ALLOWED_FILES})")
        )
    return problems


# --- writer ----------------------------------------------------------------------------------


def write_pdb(
    path: Path, aircraft_yaml: dict, tables: Mapping[str, Table], compress: bool = False
) -> None:
    """Write a PDB folder: aircraft.yaml (format first, stable key order) and the seven CSVs
    (gzip-compressed, as name.csv.gz, when `compress`)."""
    path = Path(path)
    for key, table in tables.items():
        if table.name != key:
            raise PdbError(f"{path}: table {table.name!r} given as {key!r}")
    files = {name: encode_table(table, compress) for name, table in tables.items()}
    write_encoded_pdb(path, aircraft_yaml, files, compress)


def encode_table(table: Table, compress: bool) -> bytes:
    """The bytes of a table's file (see write_pdb): a builder's workers encode in parallel."""
    return encode_table_text(_table_text(table), compress)


def write_encoded_pdb(
    path: Path, aircraft_yaml: dict, files: Mapping[str, bytes], compressed: bool
) -> None:
    """Write a PDB folder from aircraft.yaml's mapping and the seven tables' encode_table bytes."""
    path = Path(path)
    missing = [n for n in TABLE_SPECS if n not in files]
    unknown = [n for n in files if n not in TABLE_SPECS and n not in OPTIONAL_TABLE_SPECS]
    if missing or unknown:
        raise PdbError(f"{path}: cannot write a PDB: missing tables {missing}, unknown {unknown}")
    path.mkdir(parents=True, exist_ok=True)
    # format first, then the documented keys in their documented order, then any others.
    text = aircraft_yaml_text(aircraft_yaml)
    write_whole(path / AIRCRAFT_FILE, text.encode("utf-8"))
    for name in files:
        write_table_file(path, name, files[name], compressed)


def aircraft_yaml_text(aircraft_yaml: dict) -> str:
    """aircraft.yaml's text as write_encoded_pdb writes it (format first, documented order)."""
    plain = _plain(aircraft_yaml)
    if not isinstance(plain, dict):
        raise PdbError("aircraft_yaml must be a mapping")
    doc = {"format": FORMAT, **_ordered(plain, _TOP_KEYS)}
    doc["format"] = FORMAT
    if isinstance(doc.get("limits"), dict):
        doc["limits"] = _ordered(doc["limits"], _LIMIT_KEYS)
    return yaml.dump(
        doc,
        Dumper=_NoAliasDumper,
        sort_keys=False,
        allow_unicode=True,
        default_flow_style=False,
        width=100,
    )


class _NoAliasDumper(yaml.SafeDumper):
    """A safe dumper that writes a value used twice out twice: the reader refuses aliases."""

    def ignore_aliases(self, data: object) -> bool:
        return True


def _ordered(mapping: dict, first: tuple[str, ...]) -> dict:
    """The known keys in their documented order, then any others as given."""
    return {**{k: mapping[k] for k in first if k in mapping}, **mapping}


def _plain(value: object) -> object:
    """Numpy scalars, tuples and paths as the plain types yaml.safe_dump accepts."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Path):
        return str(value)
    return value


def _table_text(table: Table) -> str:
    """One CSV: a comment naming the table, the header, then the rows in C order of the grid."""
    nodes = np.meshgrid(*table.grids, indexing="ij")
    columns = [n.ravel() for n in nodes] + [table.values[o].ravel() for o in table.outputs]
    # 15 significant digits keep every value within 1e-15 of itself, and read twice as fast as
    # the 17 of repr(): np.loadtxt, like strtod, takes a slow path for 16 digits or more.
    row_format = ",".join(["%.15g"] * len(columns))
    spec = {**TABLE_SPECS, **OPTIONAL_TABLE_SPECS}[table.name]
    out = [f"# {table.name}: {spec.description} ({FORMAT})", ",".join(table.axes + table.outputs)]
    out.extend(row_format % tuple(row) for row in np.column_stack(columns).tolist())
    return "\n".join(out) + "\n"
