"""Results of a batch as CSV or JSON Lines: the columns, the records, and the tally of routes.

Every record is one line that starts with its route's `row`, and routes come in input order, so
that an interrupted run leaves a file that `--resume` can continue (vnav_cli/batch/partial.py).
"""

from __future__ import annotations

import json
import math
import re
import unicodedata
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

FORMATS = ("csv", "json")
PARTIAL_SUFFIX = ".partial"
#: How many error reasons a summary keeps.
FIRST_ERRORS = 5
_CSV_ROW = re.compile(rb"(\d+),")
_JSON_ROW = re.compile(rb'\{"row": (\d+),')


def header(
    columns: Sequence[str], phases: bool, optimize: bool = False, fuel_planning: bool = False
) -> list[str]:
    """The output columns: the route's inputs, the plan values flown that the route file has no
    column for, its totals (or phase figures, or with `optimize` its optimum; with
    fuel_planning, the totals and the fuel plan's figures), status, error."""
    from vnav_cli.batch.costing import USED_COLUMNS
    from vnav_cli.report.writers import FUEL_PLAN_FIELDS, ROW_FIELDS, TOTAL_FIELDS

    figures: Sequence[tuple[str, Any]]
    if optimize:
        from vnav_cli.report.optimize import BATCH_FIELDS

        figures = BATCH_FIELDS
    else:
        figures = ROW_FIELDS if phases else TOTAL_FIELDS
        if fuel_planning and not phases:
            figures = TOTAL_FIELDS + FUEL_PLAN_FIELDS
    used = [key for key in USED_COLUMNS if key not in columns]
    return [
        "row", "name", "origin", "destination", *columns, *used, *(k for k, _ in figures),
        "status", "error", "warnings",
    ]  # fmt: skip


def record_text(text: str) -> str:
    """Text as a CSV record holds it: as given, but for what would end the record (a line
    break: every record is one line, which --resume reads), reach a terminal as a command (a
    control character) or not be UTF-8 (a lone surrogate), each escaped as Python writes it
    (\\n, \\x1b, \\u2028). A tab, a no-break space or any other character stays as it is; JSON
    Lines keeps a line break too, as json.dumps escapes it."""
    if text.isprintable():
        return text
    return "".join(repr(c)[1:-1] if _unsafe(c) else c for c in text)


def _unsafe(c: str) -> bool:
    """A control character other than a tab, a line or paragraph separator, or a lone
    surrogate (a byte a file's text could not decode: UTF-8 cannot hold it)."""
    if c in "\u2028\u2029":
        return True
    return c != "\t" and unicodedata.category(c) in ("Cc", "Cs")


def _json_line(record: dict[str, Any]) -> str:
    """One JSON record, on one line: json.dumps escapes the control characters below U+0020;
    those it leaves as they are (U+007F-U+009F) and the line and paragraph separators, which
    some readers take for line ends, are written as \\u escapes too."""
    return _json_escaped(json.dumps(record, ensure_ascii=False))


def _json_escaped(text: str) -> str:
    """JSON text with the characters of _unsafe, which json.dumps leaves raw above U+001F, as
    \\u escapes (the same JSON: only a string can hold them)."""
    if text.isprintable():
        return text
    return "".join(f"\\u{ord(c):04x}" if _unsafe(c) else c for c in text)


def _csv_cell(value: Any) -> Any:
    if value is None:
        return ""
    if isinstance(value, str):
        return record_text(value)
    if isinstance(value, bool | list | dict):  # (a YAML route file's list or mapping)
        return _json_escaped(json.dumps(value, ensure_ascii=False, separators=(",", ":")))
    return value


class CsvNumberCell(str):
    """A CSV route file's cell of a number key (row_plan.NUMBER_KEYS), as its text: a CSV cell
    is always text, which the plan reads as a number when it is a plain decimal one, so a JSON
    record gives it as that number. A YAML route file's value keeps its type: its quoted
    "45000" is text, which the plan refuses as one ('expected a number, got text 45000')."""

    __slots__ = ()


def _json_value(value: Any) -> Any:
    """A JSON record's value: a CSV route file's cell of a number key that is a plain decimal
    number (as the plan read it: "45000") is that number, not a string; other text (a YAML
    route file's "45000" too) is that text, as given (_json_line keeps the record one line)."""
    if not isinstance(value, str):
        return value
    if type(value) is CsvNumberCell:
        from vnav_cli.safe_yaml import decimal

        number = decimal(value)
        if number is not None and math.isfinite(number):
            return int(number) if number.is_integer() and abs(number) < 2**53 else number
    return value


def format_rows(rows: Iterable[dict[str, Any]], fmt: str) -> str:
    """The text of output rows: one CSV line, or one JSON object, per row."""
    if fmt == "json":
        return "".join(
            _json_line({k: _json_value(v) for k, v in row.items()}) + "\n" for row in rows
        )
    # The text csv.writer (minimal quoting, "\n" ends a line) writes, made here: it looks at
    # every character of every cell, numbers included, which took a fifth of a batch's output
    # time. Numbers are most cells, and written as str writes them, needing no quotes.
    lines = []
    for row in rows:
        cells = [
            repr(v)
            if type(v) is float
            else str(v)
            if type(v) is int
            else ""
            if v is None
            else _csv_text(v)
            for v in row.values()
        ]
        lines.append(",".join(cells) if len(cells) != 1 or cells[0] else '""')
    lines.append("")
    return "\n".join(lines) if len(lines) > 1 else ""


def _csv_text(value: Any) -> str:
    """A cell that is not a plain float or int as csv.writer writes it: in quotes when it holds
    a comma, a quote (doubled) or a line break."""
    cell = _csv_cell(value)
    text = cell if isinstance(cell, str) else str(cell)
    if '"' in text:
        return '"' + text.replace('"', '""') + '"'
    if "," in text or "\n" in text:
        return '"' + text + '"'
    return text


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

    def merge(self, other: Tally) -> None:
        """Count the routes another tally counted (after this one's)."""
        self.ok += other.ok
        self.errors += other.errors
        room = FIRST_ERRORS - len(self.first_errors)
        self.first_errors.extend(other.first_errors[: max(room, 0)])

    def count(self, row: int, status: str, error: str | None) -> None:
        """Count one route by its status."""
        if status == "ok":
            self.ok += 1
            return
        self.errors += 1
        if len(self.first_errors) < FIRST_ERRORS:
            self.first_errors.append((row, error or "error"))
