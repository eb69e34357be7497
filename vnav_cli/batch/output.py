"""Results of a batch as CSV or JSON Lines, written to `TARGET.partial` and renamed when complete.

Every record is one line that starts with its route's `row`, and routes come in input order, so
an interrupted run leaves a file that `--resume` can continue: it keeps the routes before the last
one it holds (that one may be cut short), checks the header, and appends the rest.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NoReturn, TextIO

from vnav_cli.batch.routes import BatchError

FORMATS = ("csv", "json")
PARTIAL_SUFFIX = ".partial"
#: How many error reasons a summary keeps.
FIRST_ERRORS = 5
_CSV_ROW = re.compile(rb"(\d+),")
_JSON_ROW = re.compile(rb'\{"row": (\d+),')


def header(columns: Sequence[str], phases: bool) -> list[str]:
    """The output columns: the route's inputs, its totals (or phase figures), status, error."""
    from vnav_cli.report.writers import ROW_FIELDS, TOTAL_FIELDS

    figures = ROW_FIELDS if phases else TOTAL_FIELDS
    return [
        "row", "name", "origin", "destination", *columns, *(k for k, _ in figures),
        "status", "error", "warnings",
    ]  # fmt: skip


def _one_line(text: str) -> str:
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


def _csv_cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, str):
        return _one_line(value)
    if isinstance(value, bool | list | dict):
        return json.dumps(value, ensure_ascii=False, separators=(",", ":"))
    return value


def _json_value(value: Any) -> Any:
    return _one_line(value) if isinstance(value, str) else value


def format_rows(rows: Iterable[dict[str, Any]], fmt: str) -> str:
    """The text of output rows: one CSV line, or one JSON object, per row."""
    if fmt == "json":
        return "".join(
            json.dumps({k: _json_value(v) for k, v in row.items()}, ensure_ascii=False) + "\n"
            for row in rows
        )
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerows([_csv_cell(v) for v in row.values()] for row in rows)
    return buf.getvalue()


def header_text(names: Sequence[str], fmt: str) -> str:
    """What a results file starts with: the CSV header line (JSON Lines has none)."""
    return format_rows([dict(zip(names, names, strict=True))], "csv") if fmt == "csv" else ""


@dataclass
class Tally:
    """Routes counted as ok and as errors, and the first few error reasons (row, message)."""

    ok: int = 0
    errors: int = 0
    first_errors: list[tuple[int, str]] = field(default_factory=list)

    def add(self, rows: Iterable[dict[str, Any]]) -> int:
        """Count the routes of output rows (a route's phases count once); how many routes."""
        last, routes = None, 0
        for row in rows:
            if row["row"] == last:
                continue
            last, routes = row["row"], routes + 1
            self.count(row["row"], row["status"], row["error"])
        return routes

    def count(self, row: int, status: str, error: str | None) -> None:
        """Count one route by its status."""
        if status == "ok":
            self.ok += 1
            return
        self.errors += 1
        if len(self.first_errors) < FIRST_ERRORS:
            self.first_errors.append((row, error or "error"))


class PartialFile:
    """A results file written at TARGET.partial and renamed over TARGET by `finish()`."""

    def __init__(self, target: Path, names: Sequence[str], fmt: str, resume: bool) -> None:
        self.target = target
        self.partial = target.with_name(target.name + PARTIAL_SUFFIX)
        self.fmt = fmt
        self.names = list(names)
        #: Routes already in the partial file (kept from an interrupted run), and their tally.
        self.done = 0
        self.tally = Tally()
        self.resumed = resume and self.partial.exists()
        try:
            if self.resumed:
                self._continue()
                self._stream: TextIO = self.partial.open("a", encoding="utf-8", newline="")
            else:
                self._stream = self.partial.open("w", encoding="utf-8", newline="")
                self._stream.write(header_text(self.names, fmt))
        except OSError as exc:
            raise BatchError(f"{self.partial}: cannot write: {exc.strerror or exc}") from None

    def _continue(self) -> None:
        """Keep the whole routes of the partial file, before the last one; check its header."""
        expected = header_text(self.names, self.fmt).encode("utf-8")
        index = self.names.index("status")
        pattern = _JSON_ROW if self.fmt == "json" else _CSV_ROW
        keep = offset = 0
        current: tuple[int, str, str | None] | None = None
        with self.partial.open("rb") as stream:
            if expected:
                first = stream.readline()
                if first != expected:
                    self._mismatch("its header is not this batch's")
                keep = offset = len(first)
            for line in stream:
                if not line.endswith(b"\n"):
                    break  # cut short by the interruption
                match = pattern.match(line)
                if match is None:
                    self._mismatch(f"a line does not start with a row number: {line[:40]!r}")
                row = int(match.group(1))
                if current is None or row != current[0]:
                    if row != self.done + (current is not None) + 1:
                        self._mismatch(f"row {row} follows row {self.done + 1}")
                    if current is not None:
                        self.tally.count(*current)
                        self.done += 1
                    keep = offset
                    current = (row, *self._status(line, index))
                offset += len(line)
        # The last route found may be missing phases or be cut short: it is costed again.
        with self.partial.open("r+b") as stream:
            stream.truncate(keep)

    def _status(self, line: bytes, index: int) -> tuple[str, str | None]:
        text = line.decode("utf-8", errors="replace")
        if self.fmt == "json":
            try:
                data = json.loads(text)
            except ValueError:
                self._mismatch("a line is not JSON")
            if list(data) != self.names:
                self._mismatch("its columns are not this batch's")
            return str(data["status"]), data["error"]
        cells = next(csv.reader([text]))
        if len(cells) != len(self.names):
            self._mismatch("a line has not this batch's columns")
        return cells[index], cells[index + 1] or None

    def _mismatch(self, why: str) -> NoReturn:
        raise BatchError(
            f"{self.partial}: cannot resume: {why}; run the same command as the interrupted run, "
            "or delete the file to start again"
        )

    def write(self, text: str) -> None:
        """Append text (whole records) and flush it to the file."""
        self._stream.write(text)
        self._stream.flush()

    def finish(self) -> None:
        """Sync the partial file to disk and rename it over the target, atomically."""
        self._stream.flush()
        os.fsync(self._stream.fileno())
        self._stream.close()
        os.replace(self.partial, self.target)

    def close(self) -> None:
        """Close without renaming: the partial file stays for --resume."""
        if not self._stream.closed:
            self._stream.close()
