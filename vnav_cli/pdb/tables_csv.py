"""The seven CSV tables of a PDB folder: a fast reader, and a checker naming file, line, column."""

from __future__ import annotations

import io
import math
import re
from collections import Counter
from pathlib import Path

import numpy as np

from vnav_cli.pdb.aircraft import _hint, _read_text, _show
from vnav_cli.pdb.compressed import is_compressed, read_gzip_text
from vnav_cli.pdb.table import Table, TableSpec
from vnav_cli.pdb.table import fmt_number as _n
from vnav_cli.safe_yaml import without_leading_zeros

#: The values a flight can use, per column (low, high; an axis' low is exclusive when it is 0,
#: as no weight, speed or Mach is): anything outside is a defect that `pdb check` names, such as
#: a negative weight or an acceleration gaining 1e7 ft. Wide on purpose: only the impossible.
_RANGES: dict[str, tuple[float, float]] = {
    "weight_kg": (0.0, 1_000_000.0),
    "ias_kt": (0.0, 1_000.0),
    "mach": (0.0, 1.0),
    "isa_dev_c": (-100.0, 100.0),
    "altitude_ft": (-2_000.0, 70_000.0),
    "delta_ias_kt": (0.0, 500.0),
    "fuel_kg": (0.0, 100_000.0),
    "distance_nm": (0.0, 2_000.0),
    "fuel_flow_kg_h": (0.0, 100_000.0),
    "altitude_gain_ft": (0.0, 10_000.0),
    "altitude_loss_ft": (0.0, 10_000.0),
}
_NONNEGATIVE = ("fuel_kg", "distance_nm", "fuel_flow_kg_h", "altitude_gain_ft", "altitude_loss_ft")
_POSITIVE = ("weight_kg", "ias_kt", "mach")
#: Two grid values closer than this (relative to the axis' largest magnitude) are one value
#: written twice, with float noise (250 and 250.0000000001, as spreadsheets export).
_NOISE = 1e-9
#: Largest table file read (bytes): a bound on memory for a hostile folder.
MAX_TABLE_BYTES = 64 << 20
# Past this many problems of a kind (bad cells, duplicate rows, holes) in one table, further
# ones are counted, not listed: a systematic error should not bury the rest of the report.
_MAX_LISTED = 20


class Unlisted(str):
    """The line that stands for the problems of a kind not listed (`stands_for` of them): a
    report's count of problems counts them, not the line (vnav pdb check)."""

    stands_for: int

    def __new__(cls, text: str, stands_for: int) -> Unlisted:
        line = super().__new__(cls, text)
        line.stands_for = stands_for
        return line

    def __reduce__(self) -> tuple[type[Unlisted], tuple[str, int]]:
        return (Unlisted, (str(self), self.stands_for))  # (pickled with its count)


def problem_count(problems: list[str]) -> int:
    """How many problems a report's lines stand for (an Unlisted line for its count)."""
    return sum(p.stands_for if isinstance(p, Unlisted) else 1 for p in problems)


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
#: A cell that starts with a leading zero (016.0676, -0220, 00): not a plain decimal number by the
#: rule of every file vnav reads (YAML 1.1 reads 0220 in a plan as octal 144), though np.loadtxt
#: and float() would read it. Only such a file takes the slow pass, which names each cell.
_LEADING_ZERO = re.compile(r"[-+]?0\d")
#: Where a cell with a leading zero starts, in the text of the rows (a row's first cell after
#: the newline before it): the search takes about 8 ms a MB, far less than the parsing.
_LEADING_ZERO_CELL = re.compile(r"[,\n][ \t]*[-+]?0\d")
#: A cell that may be a number too small for a float, which np.loadtxt reads as 0: below about
#: 2.5e-324, its exponent is -100 or lower, or 224 zeros or more follow its point (with an
#: exponent of -99 at most). Only such a file takes the slow pass, which names each.
_TINY_NUMBER = re.compile(r"[eE]-\d{3}|\.0{224}")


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


def _loadtxt(source: Path | io.StringIO | list[str], skiprows: int = 0) -> np.ndarray:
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
    read = read_gzip_text if is_compressed(file) else _read_text
    text = read(file, MAX_TABLE_BYTES, f"missing table file ({spec.description})", problems)
    if text is None:
        return None
    columns = ",".join(spec.axes + spec.outputs)
    if "\r" in text and "\n" not in text:  # (one line, to a reader of LF or CRLF ends)
        problems.append(
            f"{file}:1: its lines end in a carriage return alone (\\r, an old Mac text "
            f"format): save it with LF or CRLF line ends (a header row: {columns})"
        )
        return None
    found_header = _find_header(text)
    if found_header is None:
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
        # (A compressed table's text is already decompressed: read it from memory.)
        whole = io.StringIO(text) if is_compressed(file) else file
        if _LEADING_ZERO_CELL.search(text, body_start - 1):  # (from the header's newline)
            raise ValueError("a cell with a leading zero")
        if _TINY_NUMBER.search(text, body_start):
            raise ValueError("a number that may be too small to hold")
        if not text.isascii():  # a digit such as ١ or ４, which loadtxt reads (or a comment)
            raise ValueError("a character that is not ASCII")
        data = _loadtxt(whole, skiprows=hline) if body is None else _loadtxt(body)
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
        more = len(found) - _MAX_LISTED
        problems.append(Unlisted(f"{file}: ... and {more} more problems in its rows", more))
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
                f"{file}:{hline}: column {_show(col)} appears twice (columns {seen[col]} and {j})"
            )
        elif not col:
            problems.append(f"{file}:{hline}: column {j} has no name")
        elif col not in spec.columns:
            hint = _hint(col, spec.columns, "columns")
            problems.append(f"{file}:{hline}: unknown column {_show(col)}{hint}")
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
                # float() also takes "1_000", which the fast path (np.loadtxt) refuses, and ١٠٠٠.
                if "_" in cell or not cell.isascii():
                    raise ValueError(cell)
                row.append(float(cell))
            except ValueError:
                what = "empty cell" if not cell else f"{_show(cell)} is not a number"
                found.append((line, f"{file}:{line}: column {col or '?'}: {what}"))
                continue
            if row[-1] == 0.0:  # (1e-400 too, which a review found read as 0)
                from vnav_cli.strict_json import TOO_SMALL, underflows

                if underflows(cell):
                    row.pop()
                    what = f"{_show(cell)} is {TOO_SMALL}"
                    found.append((line, f"{file}:{line}: column {col or '?'}: {what}"))
                    continue
            plain = without_leading_zeros(cell) if _LEADING_ZERO.match(cell) else None
            if plain is not None:
                row.pop()
                what = f"{_show(cell)} is not a plain decimal number (a leading zero)"
                what += f"; write {plain}"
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
    """Non-finite cells anywhere; values outside what a flight can use (_RANGES)."""
    bad = ~np.isfinite(data)
    for j, col in enumerate(header):
        if col in _RANGES:
            low, high = _RANGES[col]
            column = data[:, j]
            below = column <= low if col in _POSITIVE else column < low
            bad[:, j] |= below | (column > high)
    for r, j in np.argwhere(bad):
        line = source.row_line(int(r))
        cell = _show(source.lines[line - 1].split(",")[j].strip())
        value, col = float(data[r, j]), header[j]
        low, high = _RANGES.get(col, (0.0, 0.0))
        if not math.isfinite(value):
            what = f"{cell} is not a finite number"
        elif value < 0 and col in _NONNEGATIVE:
            cannot = (
                "an altitude change"
                if col.startswith("altitude_")
                else "fuel, distance and fuel flow"
            )
            what = f"{_n(value)} is negative ({cannot} cannot be)"
        elif value <= low:
            bound = "above" if col in _POSITIVE else "at least"
            what = f"{_n(value)} is not a value a flight can use ({col} must be {bound} {_n(low)})"
        else:
            what = f"{_n(value)} is not a value a flight can use ({col} must be at most {_n(high)})"
        found.append((line, f"{file}:{line}: column {col}: {what}"))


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
    _report_noise(file, axes, grids, index, source, problems)
    shape = tuple(g.size for g in grids)
    if len(problems) == n_before and math.prod(shape) > 4 * len(data) + 1000:
        # Checked before anything of the grid's size is allocated (510 PiB, once).
        sizes = " x ".join(f"{g.size} {a}" for a, g in zip(axes, grids, strict=True))
        problems.append(
            f"{file}:{hline}: not a grid: the {len(data)} rows hold {sizes} distinct values, "
            f"{math.prod(shape):.3g} combinations; each axis value must be written the same way"
        )
    if len(problems) > n_before:
        return None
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
            more = int(repeats.size) - _MAX_LISTED
            problems.append(Unlisted(f"{file}: ... and {more} more duplicate rows", more))
    holes = np.flatnonzero(counts == 0)
    if holes.size:
        _report_rare_values(file, axes, grids, index, source, problems)
        for cell in holes[:_MAX_LISTED]:
            problems.append(f"{file}: hole in the grid: no row for {combination(int(cell))}")
        if holes.size > _MAX_LISTED:
            more = int(holes.size) - _MAX_LISTED
            problems.append(
                Unlisted(
                    f"{file}: ... and {more} more holes "
                    f"({holes.size} of the grid's {counts.size} combinations have no row)",
                    more,
                )
            )
    if len(problems) > n_before:
        return None
    return tuple(grids), flat


def _report_noise(
    file: Path,
    axes: tuple[str, ...],
    grids: list[np.ndarray],
    index: list[np.ndarray],
    source: _Source,
    problems: list[str],
) -> None:
    """Name axis values that differ from their neighbour only by float noise."""
    for axis, grid, inverse in zip(axes, grids, index, strict=True):
        scale = max(1.0, float(np.max(np.abs(grid))))
        for node in np.flatnonzero(np.diff(grid) <= _NOISE * scale)[:_MAX_LISTED]:
            a, b = float(grid[node]), float(grid[node + 1])
            line = source.row_line(int(np.flatnonzero(inverse == node + 1)[0]))
            problems.append(
                f"{file}:{line}: column {axis}: {b!r} and {a!r} differ only by float noise; "
                "write each grid value the same way on every row"
            )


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
