"""Route files of a batch (CSV streamed row by row, or a YAML list of plans) and the template.

A CSV file has one flight a row, with the flight-plan keys as column headers; a YAML file is a list
of flight-plan mappings. Each route keeps the values it gives (an empty CSV cell gives none, so the
template's value applies), its position `row` among the routes and its line in the file, which
error messages name.
"""

from __future__ import annotations

import contextlib
import csv
import difflib
import os
import re
import stat
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from vnav_cli.errors import EXIT_RESULT, FlightPlanError, VnavError, encoding_hint, one_line
from vnav_cli.outputs import reason, show

#: Keys that name a route rather than override the template; always shown in the results.
ROUTE_KEYS = ("name", "origin", "destination")
#: Plan keys that a CSV cell cannot hold (lists or mappings): a YAML route file can.
NOT_IN_CSV = ("step_climbs", "wind", "reserves")
#: CSV columns that give the simple form of a plan key a cell cannot hold: column -> (key, part)
CSV_ONLY = {"wind_component_kt": ("wind", "component_kt")}
#: A YAML route file is read whole; beyond this size, or this many values (about 20,000
#: routes: PyYAML builds some 40,000 values a second), a CSV file (streamed) is the way.
MAX_YAML_BYTES = 8 << 20
MAX_YAML_VALUES = 200_000


class BatchError(VnavError):
    """A route file or template that cannot be used at all (the batch does not start)."""


class RouteFileError(BatchError):
    """A route file that cannot be read on, part-way (a CSV line that breaks the CSV rules): the
    batch stops, and what it wrote cannot be resumed, since the file must change."""


class BatchWriteError(BatchError):
    """The results could not be written (full disk, file-size limit): the work ran."""

    exit_code = EXIT_RESULT


@dataclass(frozen=True, slots=True)
class RouteRow:
    """One route of a route file: its values by key, its position and line, or why it is unread.

    `given` holds text cells (CSV, empty cells left out) or plan nodes (YAML); `shown` holds the
    values to repeat in the results, as given.
    """

    row: int
    line: int
    given: dict[str, Any]
    shown: dict[str, Any]
    problem: str | None = None

    def __reduce__(self) -> tuple[Any, ...]:
        # Pickled as its fields: a batch sends thousands a chunk to its workers, and the
        # dataclass's own state functions take half as long again, in each process.
        return (RouteRow, (self.row, self.line, self.given, self.shown, self.problem))


@dataclass(frozen=True)
class Template:
    """The template plan: plain values by key and the line of each key in its file."""

    source: str | None = None
    values: dict[str, Any] = field(default_factory=dict)
    lines: dict[str, int] = field(default_factory=dict)
    #: Keys whose value no other column of a route replaces (row_plan.REPLACED_BY): the field
    #: of `--weather`, which every route flies (a route's own `weather` cell still names its
    #: field; its `isa_dev_c` or wind beside the field is an error, as in a plan).
    fixed: frozenset[str] = frozenset()


def _keys() -> tuple[str, ...]:
    from vnav_cli.plan import KEYS

    return KEYS


def unknown_key_hint(key: str, cut: bool = False) -> str:
    """`unknown key 'x'; did you mean 'y'?`, as flight-plan messages say it; `cut`: key is the
    start of a longer name (`unknown key 'xxx'...`: the ellipsis is no part of the name)."""
    keys = _keys()
    close = difflib.get_close_matches(key, keys, n=1)
    hint = f"did you mean '{close[0]}'?" if close else f"the keys are {', '.join(keys)}"
    return f"unknown key {key!r}{'...' if cut else ''}; {hint}"


def _read_text(path: Path, limit: int, what: str, source: str) -> str:
    try:
        with path.open("rb") as stream:
            data = stream.read(limit + 1)
    except FileNotFoundError:
        raise BatchError(f"{source}: no such {what}") from None
    except (OSError, ValueError) as exc:
        reason = getattr(exc, "strerror", None) or exc
        raise BatchError(f"{source}: cannot read the {what}: {reason}") from None
    _Text(source).see(data)  # (as a copy of a stream sees its first limit + 1 bytes)
    if len(data) > limit:
        raise BatchError(f"{source}: larger than {limit >> 20} MiB; use a CSV route file")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise BatchError(
            f"{source}:{line}: not UTF-8 text (byte {exc.start}){encoding_hint(data)}"
        ) from None


def _other_encoding(source: str, head: bytes) -> BatchError | None:
    """The error for a route file whose first bytes are the byte-order mark of another
    encoding than UTF-8 (UTF-16, Windows' "Unicode", or UTF-32), else None: its text would
    read as binary data (NUL bytes) or as bytes that are not UTF-8."""
    hint = encoding_hint(head)
    return BatchError(f"{source}:1: not UTF-8 text (byte 0){hint}") if hint else None


#: The first bytes of a route file that say whether its NUL bytes are text of another encoding
#: (errors.encoding_hint reads as many).
_HEAD_BYTES = 256


class _Text:
    """A route file's bytes seen block by block, as they are read or copied, whichever way the
    file comes (a regular file, a pipe, standard input): a NUL byte refuses it, naming its line
    (no CSV or YAML text holds one: it is binary data, or text of another encoding, which its
    first bytes may say); and the lines it has."""

    def __init__(self, source: str) -> None:
        self.source, self.head, self.line_ends, self.last = source, b"", 0, b""

    def see(self, block: bytes) -> None:
        if len(self.head) < _HEAD_BYTES:
            self.head += block[: _HEAD_BYTES - len(self.head)]
        at = block.find(b"\0")
        if at >= 0:
            other = _other_encoding(self.source, self.head)
            if other is not None:
                raise other
            line = self.line_ends + block.count(b"\n", 0, at) + 1
            raise BatchError(
                f"{self.source}:{line}: not a route file: it holds a NUL byte (binary data); "
                "give a CSV or YAML route file"
            )
        self.line_ends += block.count(b"\n")
        self.last = block[-1:] or self.last

    def lines(self) -> int:
        """The lines seen: their line ends, and a last line without one."""
        return self.line_ends + (self.last not in (b"", b"\n"))


def read_template(path: Path) -> Template:
    """The template plan at path: any plan keys (none required), checked for unknown keys."""
    from vnav_cli.plan import compose_plan_yaml, read_plan_text, source_folder
    from vnav_cli.safe_yaml import plain as _plain

    source = str(path)
    root = compose_plan_yaml(read_plan_text(path), source)
    if root is None:
        return Template(source=source)
    if not isinstance(root.value, dict):
        raise FlightPlanError(f"{source}:{root.line}: a template is a flight-plan mapping")
    keys = _keys()
    for key, node in root.value.items():
        if key not in keys:
            raise FlightPlanError(f"{source}:{node.line}: {key}: {unknown_key_hint(key)}")
    # The template's name names the template, not the routes: each route has its own.
    values = {key: _plain(node) for key, node in root.value.items() if key != "name"}
    folder = Path(source_folder(str(path)) or ".")  # a piped template's: the current one
    aircraft = values.get("aircraft")
    if isinstance(aircraft, str):
        values["aircraft"] = _relative_to(aircraft.strip(), folder)
    weather = values.get("weather")
    if isinstance(weather, str) and weather.strip():  # a file relative to the template's folder
        values["weather"] = _absolute(weather.strip(), folder)
    return Template(source, values, {key: node.line for key, node in root.value.items()})


def _relative_to(aircraft: str, folder: Path) -> str:
    """A PDB path of the template, made absolute from the template's folder; a name as it is."""
    if not ("/" in aircraft or "\\" in aircraft or aircraft.startswith((".", "~"))):
        return aircraft
    return _absolute(aircraft, folder)


def _absolute(path: str, folder: Path) -> str:
    """A path a template gives, with ~ expanded, made absolute from the template's folder."""
    expanded = os.path.expanduser(path)
    return expanded if os.path.isabs(expanded) else os.path.abspath(folder / expanded)


@contextlib.contextmanager
def readable(path: Path) -> Iterator[Path]:
    """A path to the route file that can be read more than once: path itself when it is a
    regular file; for a pipe (`vnav batch <(gen)`, /dev/stdin) or `-` (standard input), a
    temporary copy of what it streams, read once."""
    if str(path) == "-":
        with tempfile.TemporaryDirectory(prefix="vnav-routes-") as folder:
            yield _stdin_copy(Path(folder))
        return
    try:
        regular = stat.S_ISREG(path.stat().st_mode)
    except OSError as exc:
        raise BatchError(f"{show(path)}: cannot read the route file: {reason(exc)}") from None
    if regular:
        yield path
        return
    with tempfile.TemporaryDirectory(prefix="vnav-routes-") as folder:
        copy = Path(folder) / f"routes{path.suffix}"
        try:
            with path.open("rb") as stream, copy.open("wb") as out:
                _copy_text(stream, out, show(path), _kind_of(path) == "yaml")
        except OSError as exc:
            raise BatchError(f"{show(path)}: cannot read the route file: {reason(exc)}") from None
        yield copy


_COPY_BLOCK = 1 << 20
#: Blank bytes (spaces, tabs, line ends) a streamed route file may begin with: a CSV file's
#: first line is its header, and a YAML file holds at most MAX_YAML_BYTES, so no route file
#: has more; the stream is refused there, not read on (`yes ''` would never end).
MAX_LEADING_BLANK = MAX_YAML_BYTES
_BLANK = b" \t\r\n"
_BOM = b"\xef\xbb\xbf"


def _copy_text(stream: Any, out: Any, source: str, yaml: bool | None) -> bytes:
    """Copy a stream of route text to out, block by block, and give its first byte that is not
    blank (after a byte-order mark; b"" for none); `yaml`: whether it is a YAML route file
    (None: not known, YAML when that byte is `-`, `[` or `{`), which is read whole later, so at most
    MAX_YAML_BYTES of it are copied. Refused: a stream that holds a NUL byte (binary data, or a
    device such as /dev/zero, which would otherwise be copied until the disk is full), and one
    whose first MAX_LEADING_BLANK bytes are blank."""
    text, first, size = _Text(source), b"", 0  # (size: bytes before this block)
    while block := stream.read(_COPY_BLOCK):
        if not first:
            skip = len(_BOM) if size == 0 and block.startswith(_BOM) else 0
            first = block[skip:].lstrip(_BLANK)[:1]
            if yaml is None and first:
                yaml = first in (b"-", b"[", b"{")
        if yaml:  # (as a regular YAML file is read: its first MAX_YAML_BYTES + 1 bytes)
            block = block[: MAX_YAML_BYTES + 1 - size]
        text.see(block)
        size += len(block)
        if yaml and size > MAX_YAML_BYTES:
            raise BatchError(
                f"{source}: larger than {MAX_YAML_BYTES >> 20} MiB; use a CSV route file"
            )
        if not first and size > MAX_LEADING_BLANK:
            if yaml is False:  # as a CSV file whose first line is blank is refused
                raise BatchError(f"{source}:1: no header; the first line names the columns")
            raise BatchError(
                f"{source}:1: no route text in the first {MAX_LEADING_BLANK >> 20} MiB, "
                "only blank lines; a route file begins with its CSV header (its first line) "
                "or its YAML list of plans"
            )
        out.write(block)
    return first


def _stdin_copy(folder: Path) -> Path:
    """Standard input copied into folder: read as a YAML list of plans when its first
    character that is not blank is `-` or `[`, as JSON Lines when it is `{`, else as CSV."""
    import sys

    if sys.stdin is None:
        raise BatchError("<stdin>: standard input is closed; give a route file")
    copy = folder / "routes"
    try:
        with copy.open("wb") as out:
            first = _copy_text(sys.stdin.buffer, out, "<stdin>", None)
    except (OSError, ValueError) as exc:
        raise BatchError(f"<stdin>: cannot read the route file: {reason(exc)}") from None
    kind = ".yaml" if first in (b"-", b"[") else JSON_LINES_SUFFIX if first == b"{" else ".csv"
    return copy.rename(copy.with_suffix(kind))


#: The names of route files read whole as a list of plans (a JSON list is YAML), and of those
#: read as JSON Lines (one plan a line: one mapping of a YAML list each, _read_yaml). Any
#: other name is CSV.
YAML_SUFFIXES = (".yaml", ".yml", ".json")
JSON_LINES_SUFFIX = ".jsonl"


def _kind_of(path: Path) -> str:
    suffix = path.suffix.lower()
    return "yaml" if suffix in YAML_SUFFIXES or suffix == JSON_LINES_SUFFIX else "csv"


class RouteFile:
    """A route file opened for reading: its kind, the override columns, and its routes."""

    def __init__(self, path: Path, template: Template, source: str | None = None) -> None:
        self.path = path
        self.source = str(path) if source is None else source
        self.kind = _kind_of(path)
        self._yaml_rows: list[RouteRow] | None = None
        self._header: tuple[str, ...] = ()
        with self._open_bytes() as stream:
            other = _other_encoding(self.source, stream.read(4))
        if other is not None:
            raise other
        self._text = _Text(self.source)  # (a YAML file's bytes: seen as _read_yaml reads them)
        if self.kind == "csv":  # a NUL byte anywhere refuses it, as a copy of a pipe refuses it
            with self._open_bytes() as stream:
                for block in iter(lambda: stream.read(_COPY_BLOCK), b""):
                    self._text.see(block)
            self.columns = self._csv_header()
        else:
            self._yaml_rows = self._read_yaml()
            seen = dict.fromkeys(k for r in self._yaml_rows for k in r.shown)
            self.columns = tuple(k for k in _keys() if k in seen and k not in ROUTE_KEYS)
        given = set(self.columns) | set(template.values)
        if self.kind == "csv":
            for key in ("aircraft", "weight_kg"):
                if key not in given and not (key == "weight_kg" and "zfw_kg" in given):
                    raise BatchError(
                        f"{self.source}: no {key} column and no template giving it; add the "
                        f"column or --template PLAN.yaml"
                        + (" (or a zfw_kg column, for fuel plans)" if key == "weight_kg" else "")
                    )

    def _open(self) -> Any:
        # surrogateescape: a stray byte spoils its own row (an error row), not the batch.
        return self._opened(encoding="utf-8-sig", errors="surrogateescape", newline="")

    def _open_bytes(self) -> Any:
        return self._opened(mode="rb")

    def _opened(self, **how: Any) -> Any:
        try:
            return self.path.open(**how)
        except FileNotFoundError:
            raise BatchError(f"{self.source}: no such route file") from None
        except OSError as exc:
            raise BatchError(f"{self.source}: cannot read the route file: {exc.strerror}") from None

    def _csv_header(self) -> tuple[str, ...]:
        with self._open() as stream:
            try:
                header = next(csv.reader(stream, strict=True), None)
            except csv.Error as exc:
                raise BatchError(
                    f"{self.source}:1: cannot read the CSV header: {_csv_reason(exc)}"
                ) from None
        if not header or not any(cell.strip() for cell in header):
            raise BatchError(f"{self.source}:1: no header; the first line names the columns")
        names = [cell.strip() for cell in header]
        known = _keys() + tuple(CSV_ONLY)
        if any(_UNDECODED.search(name) for name in names):
            raise BatchError(
                f"{self.source}:1: not UTF-8 text (a byte of the header cannot be decoded)"
            )
        for index, name in enumerate(names):
            if not name:
                raise BatchError(f"{self.source}:1: column {index + 1} has no name")
            if name not in known:
                short, cut = name[:40], len(name) > 40
                shown = one_line(short) + ("..." if cut else "")
                raise BatchError(f"{self.source}:1: {shown}: {unknown_key_hint(short, cut)}")
            if name in NOT_IN_CSV:
                also = [c for c, (key, _) in CSV_ONLY.items() if key == name]
                column = f"a {also[0]} column, or " if also else ""
                raise BatchError(
                    f"{self.source}:1: {name}: a list or mapping, which a CSV cell cannot hold; "
                    f"give {column}{name} in the template, or use a YAML route file"
                )
            if names.index(name) != index:
                raise BatchError(f"{self.source}:1: {name}: the column appears twice")
        for key in ("origin", "destination"):
            if key not in names:
                raise BatchError(f"{self.source}:1: no {key} column; the header must name one")
        self._header = tuple(names)
        return tuple(n for n in names if n not in ROUTE_KEYS)

    def _read_yaml(self) -> list[RouteRow]:
        from vnav_cli.plan import compose_plan_yaml
        from vnav_cli.safe_yaml import Rules
        from vnav_cli.safe_yaml import plain as _plain

        too_many = "; use a CSV route file, read row by row"
        rules = Rules(BatchError, "a route file", max_nodes=MAX_YAML_VALUES, too_many=too_many)
        text = _read_text(self.path, MAX_YAML_BYTES, "route file", self.source)
        suffix = self.path.suffix.lower()
        # (a .json file of objects, not a list, is JSON Lines: what `vnav batch -o x.json` writes)
        if suffix in (".json", JSON_LINES_SUFFIX):
            from vnav_cli.batch.json_routes import json_lines_as_yaml, json_list_as_yaml

            if suffix == JSON_LINES_SUFFIX or text.lstrip().startswith("{"):
                text = json_lines_as_yaml(text, self.source)
            else:
                text = json_list_as_yaml(text, self.source)
        root = compose_plan_yaml(text, self.source, rules)
        if root is None or not isinstance(root.value, list):
            line = 1 if root is None else root.line
            raise BatchError(
                f"{self.source}:{line}: a YAML or JSON route file is a list of flight plans"
            )
        rows = []
        for index, item in enumerate(root.value, start=1):
            if isinstance(item.value, dict):
                shown = {key: _plain(node) for key, node in item.value.items()}
                rows.append(RouteRow(index, item.line, dict(item.value), shown))
            else:
                problem = f"{self.source}:{item.line}: expected a flight-plan mapping"
                rows.append(RouteRow(index, item.line, {}, {}, problem))
        return rows

    def count(self) -> int:
        """About how many routes the file holds (lines less the header), for a progress bar."""
        if self._yaml_rows is not None:
            return len(self._yaml_rows)
        return max(0, self._text.lines() - 1)  # (a CSV file's bytes, seen on opening it)

    def distinct(self, key: str) -> set[str]:
        """The distinct non-empty values routes give for a key, as text (a CSV file's cells read
        once more, without making routes of them; a fingerprint needs only a few keys)."""
        if self._yaml_rows is None and key not in self._header:
            return set()  # a CSV file without the column gives no value for it
        if self._yaml_rows is not None:
            values = (getattr(v, "value", v) for r in self.rows() for v in [r.given.get(key)])
            return {v for v in values if isinstance(v, str)}
        at = self._header.index(key)
        found: set[str] = set()
        with self._open() as stream:
            reader = csv.reader(stream, strict=True)
            next(reader, None)
            try:
                for cells in reader:
                    if len(cells) > at and cells[at].strip():
                        found.add(cells[at].strip())
            except csv.Error:
                pass  # rows() reports it, at its line
        return found

    def rows(self) -> Iterator[RouteRow]:
        """The routes in file order, read lazily."""
        if self._yaml_rows is not None:
            yield from self._yaml_rows
            return
        header = self._header
        with self._open() as stream:
            reader = csv.reader(stream, strict=True)
            row = 0
            previous_line = 0
            try:
                next(reader)
                previous_line = reader.line_num
                for cells in reader:
                    line, previous_line = previous_line + 1, reader.line_num
                    if not cells or (len(cells) == 1 and not cells[0].strip()):
                        continue  # a blank line is no route
                    row += 1
                    yield _csv_row(self.source, header, cells, row, line)
            except csv.Error as exc:
                where = f"{self.source}:{previous_line + 1}"
                raise RouteFileError(
                    f"{where}: cannot read the CSV file: {_csv_reason(exc)}"
                ) from None


#: What the csv module's strict errors mean for the one who wrote the file: a loose reader would
#: read `"CY"YZ` as CYYZ, and run a cell whose quote is never closed over every row after it.
_CSV_REASONS = {
    "unexpected end of data": (
        'a quoted cell that starts on this line is never closed (no closing ")'
    ),
    "',' expected after '\"'": (
        'a cell goes on after its closing "; quote the whole cell and write a " inside it as ""'
    ),
}


def _csv_reason(exc: csv.Error) -> str:
    limit = csv.field_size_limit()
    if str(exc) == f"field larger than field limit ({limit})":
        return f"a cell of more than {limit:,} characters (a quote that is never closed?)"
    return _CSV_REASONS.get(str(exc), str(exc))


#: What surrogateescape makes of a byte that is not UTF-8 (0x80-0xff: U+DC80-U+DCFF).
_UNDECODED = re.compile("[\udc80-\udcff]")


def _csv_row(
    source: str, header: tuple[str, ...], cells: list[str], row: int, line: int
) -> RouteRow:
    shown = {key: cell.strip() for key, cell in zip(header, cells, strict=False)}
    if len(cells) != len(header):
        problem = (
            f"{source}:{line}: {len(cells)} cells, the header has {len(header)}; "
            "give one cell per column (empty for the template's value)"
        )
        return RouteRow(row, line, {}, shown, problem)
    if not "".join(cells).isascii():
        for key, cell in shown.items():
            if _UNDECODED.search(cell):  # a byte the file's UTF-8 could not decode
                problem = f"{source}:{line}: {key}: not UTF-8 text (a byte cannot be decoded)"
                return RouteRow(row, line, {}, shown, problem)
    # (a row without an empty cell gives what it shows: one dict, pickled once to a worker)
    given = shown if all(shown.values()) else {k: v for k, v in shown.items() if v}
    return RouteRow(row, line, given, shown)
