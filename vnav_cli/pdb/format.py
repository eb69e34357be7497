"""Reader, checker and writer of the PDB folder format `vnav-pdb/1` (docs/pdb-format.md)."""

from __future__ import annotations

import difflib
import math
import re
import reprlib
import stat
from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from vnav_cli.errors import PdbError
from vnav_cli.pdb.table import TABLE_SPECS, Table, TableSpec
from vnav_cli.pdb.table import fmt_number as _n

FORMAT = "vnav-pdb/1"
AIRCRAFT_FILE = "aircraft.yaml"
_TEXT_KEYS = ("name", "description", "source", "license")
_TOP_KEYS = ("format", *_TEXT_KEYS, "limits", "defaults", "build")
_LIMIT_KEYS = ("mtow_kg", "oew_kg", "mlw_kg", "max_altitude_ft", "vmo_kt", "mmo")
_OPTIONAL_LIMITS = ("mlw_kg",)
_NONNEGATIVE = ("fuel_kg", "distance_nm", "fuel_flow_kg_h")
#: Largest aircraft.yaml and table file read (bytes): a bound on memory for a hostile folder.
MAX_AIRCRAFT_BYTES = 1 << 20
MAX_TABLE_BYTES = 64 << 20
_MAX_YAML_DEPTH = 50
# Past this many problems of a kind (bad cells, duplicate rows, holes) in one table, further
# ones are counted, not listed: a systematic error should not bury the rest of the report.
_MAX_LISTED = 20


@dataclass(frozen=True)
class AircraftInfo:
    """The aircraft.yaml of a PDB: identity, provenance, limits and plan defaults."""

    name: str
    description: str
    source: str
    license: str
    mtow_kg: float
    oew_kg: float
    mlw_kg: float | None
    max_altitude_ft: float
    vmo_kt: float
    mmo: float
    defaults: dict[str, float] = field(default_factory=dict)
    build: dict[str, object] = field(default_factory=dict)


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
    """Every problem of a PDB folder, one message each (empty when it is valid)."""
    return _scan(Path(path))[0]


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
    more = len(problems) - 1
    if not more:
        return problems[0]
    noun = "problem" if more == 1 else "problems"
    return f"{problems[0]} (and {more} more {noun}; run `vnav pdb check {path}`)"


def _scan(path: Path) -> tuple[list[str], Pdb | None]:
    """Read everything that can be read, collecting problems rather than stopping at the first."""
    if not path.is_dir():
        what = "is not a folder" if path.exists() else "no such PDB folder"
        return [f"{path}: {what}"], None
    problems: list[str] = []
    aircraft = _read_aircraft(path / AIRCRAFT_FILE, problems)
    tables = {
        name: _read_table(path / f"{name}.csv", name, spec, problems)
        for name, spec in TABLE_SPECS.items()
    }
    found = {name: t for name, t in tables.items() if t is not None}
    if problems or aircraft is None or len(found) != len(TABLE_SPECS):
        return problems, None
    return [], Pdb(path.name, path, aircraft, **found)


# --- aircraft.yaml ---------------------------------------------------------------------------


def _read_aircraft(file: Path, problems: list[str]) -> AircraftInfo | None:
    """Parse and check aircraft.yaml, appending a message per problem."""
    text = _read_text(
        file, MAX_AIRCRAFT_BYTES, f"missing (every PDB folder needs an {AIRCRAFT_FILE})", problems
    )
    if text is None:
        return None
    try:
        doc = _safe_load(text)
    except _DepthError as e:
        problems.append(f"{file}:{e.line}:{e.column}: not valid YAML: nested too deeply")
        return None
    except _AliasError as e:
        problems.append(
            f"{file}:{e.line}:{e.column}: YAML anchors and aliases (&name, *name) are not "
            "allowed in aircraft.yaml; write each value out"
        )
        return None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{file}:{mark.line + 1}:{mark.column + 1}" if mark else str(file)
        what = " ".join(str(getattr(e, "problem", None) or e).split())
        problems.append(f"{where}: not valid YAML: {what}")
        return None
    except RecursionError:
        problems.append(f"{file}:1:1: not valid YAML: nested too deeply")
        return None
    if not isinstance(doc, dict):
        kind = "nothing" if doc is None else f"a {type(doc).__name__}"
        problems.append(f"{file}:1:1: expected a mapping (format:, name:, limits: ...), got {kind}")
        return None
    at = _Marks(text)
    found: list[tuple[tuple[int, int], str]] = []

    def fail(key_path: tuple[str, ...], message: str, on_value: bool = True) -> None:
        found.append((at(key_path, on_value), message))

    fmt = doc.get("format")
    if fmt is None:
        fail((), f"missing key 'format' (the first line should be 'format: {FORMAT}')")
    elif fmt != FORMAT:
        fail(("format",), f"unsupported format {_show(fmt)}; this vnav reads {FORMAT}")
    for key in doc:
        if key not in _TOP_KEYS:
            fail((str(key),), f"unknown key {_show(key)}{_hint(key, _TOP_KEYS, 'keys')}", False)
    text_values = {}
    for key in _TEXT_KEYS:
        value = doc.get(key, "")
        if key == "name" and value in ("", None):
            fail((), "missing key 'name' (the aircraft's name, e.g. name: A320)")
        elif isinstance(value, (dict, list)):
            fail((key,), f"{key}: expected text, got a {type(value).__name__}")
        text_values[key] = "" if value is None else str(value)
    limits = _read_limits(doc, fail)
    defaults = _read_section(doc, "defaults", fail, numbers=True)
    build = _read_section(doc, "build", fail, numbers=False)
    # In file order, so that read_pdb's one message is the first defect.
    found.sort(key=lambda f: f[0])
    problems.extend(f"{file}:{line}:{column}: {message}" for (line, column), message in found)
    if found or limits is None:
        return None
    return AircraftInfo(
        name=text_values["name"],
        description=text_values["description"],
        source=text_values["source"],
        license=text_values["license"],
        mtow_kg=limits["mtow_kg"],
        oew_kg=limits["oew_kg"],
        mlw_kg=limits.get("mlw_kg"),
        max_altitude_ft=limits["max_altitude_ft"],
        vmo_kt=limits["vmo_kt"],
        mmo=limits["mmo"],
        defaults=defaults,
        build=build,
    )


def _read_limits(doc: dict[str, object], fail: Callable[..., None]) -> dict[str, float] | None:
    """The `limits:` section: positive numbers, OEW below MTOW (mlw_kg absent if not given)."""
    limits = doc.get("limits")
    if limits is None:
        fail((), f"missing key 'limits' (with {', '.join(_LIMIT_KEYS)})")
        return None
    if not isinstance(limits, dict):
        fail(("limits",), "limits: expected a mapping of limit: value lines")
        return None
    ok = True
    for key in limits:
        if key not in _LIMIT_KEYS:
            hint = _hint(key, _LIMIT_KEYS, "limits")
            fail(("limits", str(key)), f"limits: unknown key {_show(key)}{hint}", False)
            ok = False
    out: dict[str, float] = {}
    for key in _LIMIT_KEYS:
        value = limits.get(key)
        if value is None:
            if key not in _OPTIONAL_LIMITS:
                fail(("limits",), f"limits: missing key {key!r}", False)
                ok = False
        elif not _is_number(value) or not math.isfinite(value):
            fail(("limits", key), f"limits.{key}: {_show(value)} is not a number")
            ok = False
        elif not value > 0:
            fail(("limits", key), f"limits.{key}: {_n(value)} must be positive")
            ok = False
        else:
            out[key] = float(value)
    if not ok:
        return None
    mtow, oew, mlw = out["mtow_kg"], out["oew_kg"], out.get("mlw_kg")
    if oew >= mtow:
        fail(("limits", "oew_kg"), f"limits.oew_kg {_n(oew)} is not below mtow_kg {_n(mtow)}")
        return None
    if mlw is not None and not oew < mlw <= mtow:
        fail(("limits", "mlw_kg"), f"limits.mlw_kg {_n(mlw)} is not between oew_kg and mtow_kg")
        return None
    return out


def _read_section(
    doc: dict[str, object], key: str, fail: Callable[..., None], numbers: bool
) -> dict:
    """An optional mapping section (`defaults:` of numbers, or free-form `build:`)."""
    section = doc.get(key)
    if section is None:
        return {}
    if not isinstance(section, dict):
        fail((key,), f"{key}: expected a mapping of key: value lines")
        return {}
    if not numbers:
        return section
    out = {}
    for name, value in section.items():
        if not _is_number(value) or not math.isfinite(value):
            fail((key, str(name)), f"{key}.{_name(name)}: {_show(value)} is not a number")
        else:
            out[str(name)] = float(value)
    return out


def _is_number(value: object) -> bool:
    # YAML's true/false load as bool, a subclass of int: not a number for a limit.
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _hint(key: object, known: tuple[str, ...], what: str) -> str:
    """A did-you-mean for a misspelt key or column, else the list of the known ones."""
    close = difflib.get_close_matches(str(key)[:100], known, n=1)
    return f"; did you mean {close[0]!r}?" if close else f" (known {what}: {', '.join(known)})"


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxother = 60
_REPR.maxlevel = 2


def _show(value: object) -> str:
    """A value as a message shows it: repr, cut short, on one line (a file may hold anything)."""
    shown = _REPR.repr(value)
    return shown if shown.isprintable() else repr(shown)[1:-1]


def _name(key: object) -> str:
    """A key as a message shows it: as written when short and printable, else like _show."""
    text = str(key)
    return text if len(text) <= 60 and text.isprintable() else _show(text)


class _AliasError(Exception):
    def __init__(self, mark: yaml.Mark) -> None:
        super().__init__(mark)
        self.line, self.column = mark.line + 1, mark.column + 1


class _DepthError(_AliasError):
    pass


class _PlainLoader(yaml.SafeLoader):
    """A safe loader that also refuses anchors and aliases (an alias bomb) and deep nesting."""

    _depth = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None) is not None:
            raise _AliasError(event.start_mark)
        # Stopped here, with its line, rather than by a slow RecursionError far deeper.
        if self._depth > _MAX_YAML_DEPTH:
            raise _DepthError(event.start_mark)
        self._depth += 1
        try:
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


def _safe_load(text: str) -> object:
    loader = _PlainLoader(text)
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()


def _read_text(file: Path, limit_bytes: int, missing: str, problems: list[str]) -> str | None:
    """The UTF-8 text of a regular file of at most limit_bytes; None, reported, otherwise."""
    try:
        info = file.stat()
    except FileNotFoundError:
        problems.append(f"{file}: {missing}")
        return None
    except (OSError, ValueError) as e:
        problems.append(f"{file}: cannot be read: {getattr(e, 'strerror', None) or e}")
        return None
    if not stat.S_ISREG(info.st_mode):
        problems.append(f"{file}: not a regular file")
        return None
    too_big = f"larger than {limit_bytes >> 20} MiB, the most vnav reads of this file"
    if info.st_size > limit_bytes:
        problems.append(f"{file}: {too_big}")
        return None
    try:
        with file.open("rb") as stream:
            data = stream.read(limit_bytes + 1)
    except OSError as e:
        problems.append(f"{file}: cannot be read: {e.strerror or e}")
        return None
    if len(data) > limit_bytes:  # it grew since stat()
        problems.append(f"{file}: {too_big}")
        return None
    try:
        # utf-8-sig: spreadsheets often start a CSV export with a byte order mark.
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        problems.append(f"{file}:{line}: not UTF-8 text (byte {e.start} cannot be decoded)")
        return None


class _Marks:
    """Line and column of each key of aircraft.yaml, parsed only when a message needs one."""

    def __init__(self, text: str) -> None:
        self._text = text
        self._marks: dict[tuple[str, ...], tuple[yaml.Mark, yaml.Mark]] | None = None

    def __call__(self, key_path: tuple[str, ...], on_value: bool = True) -> tuple[int, int]:
        """Line and column of a key (or of its value); a missing key's parent stands in."""
        if self._marks is None:
            self._marks = {}
            _collect_marks(yaml.compose(self._text, Loader=yaml.SafeLoader), (), self._marks)
        for n in range(len(key_path), 0, -1):
            marks = self._marks.get(key_path[:n])
            if marks:
                mark = marks[1] if on_value and n == len(key_path) else marks[0]
                return mark.line + 1, mark.column + 1
        return 1, 1


def _collect_marks(
    node: yaml.Node | None,
    prefix: tuple[str, ...],
    marks: dict[tuple[str, ...], tuple[yaml.Mark, yaml.Mark]],
) -> None:
    """Record the start of each key and value of the top two levels of mappings."""
    if not isinstance(node, yaml.MappingNode) or len(prefix) > 1:
        return
    for key, value in node.value:
        path = (*prefix, str(key.value))
        marks.setdefault(path, (key.start_mark, value.start_mark))
        _collect_marks(value, path, marks)


# --- tables ----------------------------------------------------------------------------------


def _is_data(line: str) -> bool:
    s = line.strip()
    return bool(s) and s[0] != "#"


class _Source:
    """A table file's text, split into lines and rows only when a message needs line numbers."""

    def __init__(self, text: str, hline: int) -> None:
        self.text = text
        self._hline = hline
        self._lines: list[str] | None = None
        self._row_lines: list[int] | None = None

    @property
    def lines(self) -> list[str]:
        if self._lines is None:
            # Split on "\n" only, as np.loadtxt does, so that line numbers agree with it.
            self._lines = self.text.split("\n")
        return self._lines

    def row_line(self, row: int) -> int:
        """The line number of data row `row` (0 is the first row after the header)."""
        if self._row_lines is None:
            lines = self.lines
            self._row_lines = [i + 1 for i in range(self._hline, len(lines)) if _is_data(lines[i])]
        return self._row_lines[row]

    def set_row_lines(self, row_lines: list[int]) -> None:
        self._row_lines = row_lines


_NON_SPACE = re.compile(r"\S")


def _find_header(text: str) -> tuple[int, str, int] | None:
    """Line number and text of the first line that is not a comment, and where the next starts."""
    start, number = 0, 1
    while start < len(text):
        end = text.find("\n", start)
        end = len(text) if end < 0 else end
        if _is_data(text[start:end]):
            return number, text[start:end], end + 1
        start, number = end + 1, number + 1
    return None


def _loadtxt(source: Path | list[str], skiprows: int = 0) -> np.ndarray:
    """The rows of a CSV body as a 2-D float array; ValueError for anything but numbers."""
    return np.loadtxt(
        source,
        delimiter=",",
        comments=None,
        skiprows=skiprows,
        ndmin=2,
        dtype=np.float64,
        encoding="utf-8-sig",
    )


def _read_table(file: Path, name: str, spec: TableSpec, problems: list[str]) -> Table | None:
    """Parse and check one table file, appending a message per problem."""
    text = _read_text(file, MAX_TABLE_BYTES, f"missing table file ({spec.description})", problems)
    if text is None:
        return None
    found_header = _find_header(text)
    if found_header is None:
        columns = ",".join(spec.axes + spec.outputs)
        problems.append(f"{file}:1: empty file (expected a header row: {columns})")
        return None
    hline, header_text, body_start = found_header
    source = _Source(text, hline)
    n_before = len(problems)
    header = [c.strip() for c in header_text.split(",")]
    axes = _check_header(file, hline, header, spec, problems)
    header_ok = len(problems) == n_before
    # Comment lines after the header are rare: only then is the body filtered line by line.
    body = None
    if text.find("#", body_start) >= 0:
        body = [line for line in source.lines[hline:] if _is_data(line)]
        has_rows = bool(body)
    else:
        has_rows = _NON_SPACE.search(text, body_start) is not None
    if not has_rows:
        problems.append(f"{file}:{hline}: no data rows after the header")
        return None
    found: list[tuple[int, str]] = []
    try:
        # Fast path: one bulk conversion (np.loadtxt skips empty lines itself); the slow pass
        # below only runs to name the defects. Given the path, loadtxt decodes and splits in C,
        # faster than from the text already read.
        data = _loadtxt(file, skiprows=hline) if body is None else _loadtxt(body)
        if data.shape[1] != len(header):
            raise ValueError("row length differs from the header")
    except ValueError:
        data, row_lines = _parse_slowly(file, source.lines, hline, header, found)
        source.set_row_lines(row_lines)
    complete = not found
    _check_cells(file, source, header, data, found)
    # Stable sort: by line, then by column within a line, so the first message is the first defect.
    found.sort(key=lambda f: f[0])
    problems.extend(message for _, message in found[:_MAX_LISTED])
    if len(found) > _MAX_LISTED:
        problems.append(f"{file}: ... and {len(found) - _MAX_LISTED} more problems in its rows")
    if not header_ok or axes is None:
        return None
    axis_cols = [header.index(a) for a in axes]
    # Rows dropped by the slow pass, or non-finite axis values, would show up as bogus holes.
    if not complete or not np.all(np.isfinite(data[:, axis_cols])):
        return None
    placed = _place_rows(file, hline, header, axes, data, source, problems)
    if placed is None or len(problems) > n_before:
        return None
    grids, flat = placed
    shape = tuple(g.size for g in grids)
    values = {}
    for out in spec.outputs:
        v = np.empty(flat.size)
        v[flat] = data[:, header.index(out)]
        values[out] = v.reshape(shape)
    return Table(name, axes, grids, spec.outputs, values)


def _check_header(
    file: Path, hline: int, header: list[str], spec: TableSpec, problems: list[str]
) -> tuple[str, ...] | None:
    """Missing, unknown and duplicate columns; returns the table's axes in canonical order."""
    seen: dict[str, int] = {}
    for j, col in enumerate(header, start=1):
        if col in seen:
            problems.append(
                f"{file}:{hline}: column {col!r} appears twice (columns {seen[col]} and {j})"
            )
        elif not col:
            problems.append(f"{file}:{hline}: column {j} has no name")
        elif col not in spec.columns:
            hint = _hint(col, spec.columns, "columns")
            problems.append(f"{file}:{hline}: unknown column {col!r}{hint}")
        seen.setdefault(col, j)
    for col in spec.axes + spec.outputs:
        if col not in seen:
            problems.append(f"{file}:{hline}: missing column {col!r}")
    if not all(c in seen for c in spec.axes):
        return None
    return spec.axes + tuple(a for a in spec.optional_axes if a in seen)


def _parse_slowly(
    file: Path, lines: list[str], hline: int, header: list[str], found: list[tuple[int, str]]
) -> tuple[np.ndarray, list[int]]:
    """Line by line, naming every malformed row or cell; returns the rows that parse."""
    rows: list[list[float]] = []
    row_lines: list[int] = []
    split = [
        (i + 1, [c.strip() for c in lines[i].split(",")])
        for i in range(hline, len(lines))
        if _is_data(lines[i])
    ]
    if not split:
        return np.empty((0, len(header))), []
    typical, n_typical = Counter(len(cells) for _, cells in split).most_common(1)[0]
    header_wrong = typical != len(header) and 2 * n_typical > len(split)
    if header_wrong:
        # One message for the header rather than one per row when nearly every row disagrees.
        what = f"the header has {len(header)} columns but {n_typical} of the {len(split)} rows"
        found.append((hline, f"{file}:{hline}: {what} have {typical} cells"))
    for line, cells in split:
        if len(cells) != len(header):
            if not header_wrong:
                what = f"{len(cells)} cells, expected {len(header)} (one per column of the header)"
                found.append((line, f"{file}:{line}: {what}"))
            continue
        row = []
        for col, cell in zip(header, cells, strict=True):
            try:
                # float() also takes "1_000", which the fast path (np.loadtxt) refuses.
                if "_" in cell:
                    raise ValueError(cell)
                row.append(float(cell))
            except ValueError:
                what = "empty cell" if not cell else f"{cell!r} is not a number"
                found.append((line, f"{file}:{line}: column {col or '?'}: {what}"))
        if len(row) == len(header):
            rows.append(row)
            row_lines.append(line)
    return np.array(rows, dtype=np.float64).reshape(len(rows), len(header)), row_lines


def _check_cells(
    file: Path,
    source: _Source,
    header: list[str],
    data: np.ndarray,
    found: list[tuple[int, str]],
) -> None:
    """Non-finite cells anywhere; negative fuel, distance or fuel flow."""
    bad = ~np.isfinite(data)
    for j, col in enumerate(header):
        if col in _NONNEGATIVE:
            bad[:, j] |= data[:, j] < 0
    for r, j in np.argwhere(bad):
        line = source.row_line(int(r))
        cell = source.lines[line - 1].split(",")[j].strip()
        if math.isfinite(data[r, j]):
            what = f"{cell} is negative (fuel, distance and fuel flow cannot be)"
        else:
            what = f"{cell!r} is not a finite number"
        found.append((line, f"{file}:{line}: column {header[j]}: {what}"))


def _place_rows(
    file: Path,
    hline: int,
    header: list[str],
    axes: tuple[str, ...],
    data: np.ndarray,
    source: _Source,
    problems: list[str],
) -> tuple[tuple[np.ndarray, ...], np.ndarray] | None:
    """The grid the rows span and each row's flat index; None (reported) if not filled once."""
    n_before = len(problems)
    grids, index = [], []
    for axis in axes:
        grid, inverse = np.unique(data[:, header.index(axis)], return_inverse=True)
        if grid.size < 2:
            problems.append(
                f"{file}:{hline}: column {axis}: only one distinct value ({_n(grid[0])}); "
                "an axis needs at least 2"
            )
        grids.append(grid)
        index.append(inverse.ravel())
    if len(problems) > n_before:
        return None
    shape = tuple(g.size for g in grids)
    flat = np.ravel_multi_index(tuple(index), shape)
    counts = np.bincount(flat, minlength=math.prod(shape))

    def combination(cell: int) -> str:
        nodes = np.unravel_index(cell, shape)
        return ", ".join(f"{a}={_n(g[i])}" for a, g, i in zip(axes, grids, nodes, strict=True))

    if counts.max() > 1:
        cells, first = np.unique(flat, return_index=True)
        repeat = np.ones(flat.size, dtype=bool)
        repeat[first] = False
        repeats = np.flatnonzero(repeat)
        for r in repeats[:_MAX_LISTED]:
            cell = int(flat[r])
            earlier = source.row_line(int(first[np.searchsorted(cells, cell)]))
            problems.append(
                f"{file}:{source.row_line(int(r))}: duplicate row: {combination(cell)} "
                f"is also on line {earlier}"
            )
        if repeats.size > _MAX_LISTED:
            problems.append(f"{file}: ... and {repeats.size - _MAX_LISTED} more duplicate rows")
    holes = np.flatnonzero(counts == 0)
    if holes.size:
        _report_rare_values(file, axes, grids, index, source, problems)
        for cell in holes[:_MAX_LISTED]:
            problems.append(f"{file}: hole in the grid: no row for {combination(int(cell))}")
        if holes.size > _MAX_LISTED:
            problems.append(
                f"{file}: ... and {holes.size - _MAX_LISTED} more holes "
                f"({holes.size} of the grid's {counts.size} combinations have no row)"
            )
    if len(problems) > n_before:
        return None
    return tuple(grids), flat


def _report_rare_values(
    file: Path,
    axes: tuple[str, ...],
    grids: list[np.ndarray],
    index: list[np.ndarray],
    source: _Source,
    problems: list[str],
) -> None:
    """Name axis values on far fewer rows than the others: one mistyped value makes many holes."""
    for axis, grid, inverse in zip(axes, grids, index, strict=True):
        per_value = np.bincount(inverse)
        for node in np.flatnonzero(per_value * 2 <= per_value.max()):
            rows = np.flatnonzero(inverse == node)
            where = ", ".join(str(source.row_line(int(r))) for r in rows[:3])
            more = ", ..." if rows.size > 3 else ""
            line = source.row_line(int(rows[0]))
            problems.append(
                f"{file}:{line}: column {axis}: {_n(grid[node])} is on only {rows.size} row(s) "
                f"(line {where}{more}), other values on up to {per_value.max()}; a typo?"
            )


# --- writer ----------------------------------------------------------------------------------


def write_pdb(path: Path, aircraft_yaml: dict, tables: Mapping[str, Table]) -> None:
    """Write a PDB folder: aircraft.yaml (format first, stable key order) and the seven CSVs."""
    path = Path(path)
    missing = [n for n in TABLE_SPECS if n not in tables]
    unknown = [n for n in tables if n not in TABLE_SPECS]
    if missing or unknown:
        raise PdbError(f"{path}: cannot write a PDB: missing tables {missing}, unknown {unknown}")
    for key, table in tables.items():
        if table.name != key:
            raise PdbError(f"{path}: table {table.name!r} given as {key!r}")
    path.mkdir(parents=True, exist_ok=True)
    plain = _plain(aircraft_yaml)
    if not isinstance(plain, dict):
        raise PdbError(f"{path}: aircraft_yaml must be a mapping")
    # format first, then the documented keys in their documented order, then any others.
    doc = {"format": FORMAT, **_ordered(plain, _TOP_KEYS)}
    doc["format"] = FORMAT
    if isinstance(doc.get("limits"), dict):
        doc["limits"] = _ordered(doc["limits"], _LIMIT_KEYS)
    text = yaml.dump(
        doc,
        Dumper=_NoAliasDumper,
        sort_keys=False,
        allow_unicode=True,
        default_flow_style=False,
        width=100,
    )
    (path / AIRCRAFT_FILE).write_text(text, encoding="utf-8")
    for name in TABLE_SPECS:
        _write_table(path / f"{name}.csv", tables[name])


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


def _write_table(file: Path, table: Table) -> None:
    """One CSV: a comment naming the table, the header, then the rows in C order of the grid."""
    nodes = np.meshgrid(*table.grids, indexing="ij")
    columns = [n.ravel() for n in nodes] + [table.values[o].ravel() for o in table.outputs]
    # 15 significant digits keep every value within 1e-15 of itself, and read twice as fast as
    # the 17 of repr(): np.loadtxt, like strtod, takes a slow path for 16 digits or more.
    row_format = ",".join(["%.15g"] * len(columns))
    spec = TABLE_SPECS[table.name]
    out = [f"# {table.name}: {spec.description} ({FORMAT})", ",".join(table.axes + table.outputs)]
    out.extend(row_format % tuple(row) for row in np.column_stack(columns).tolist())
    file.write_text("\n".join(out) + "\n", encoding="utf-8")
