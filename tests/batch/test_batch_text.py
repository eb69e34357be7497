"""A route's text (its name) in a batch's records: as given, one record a line.

Found by a hostile-input review: every character that is not printable was written as its
Python escape, so a name with a no-break space (text pasted from a web page) came out as the
text `Paris\\xa0CDG`, a tab as `\\t`, and a name holding a line break could not be told from
one holding the two characters backslash and n, even in JSON Lines, which can hold both.
"""

from __future__ import annotations

import csv
import io
import json
import unicodedata
from pathlib import Path

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

#: (a route's name, as CSV writes it when it is not as given: None)
NAMES = [
    ("Paris\xa0CDG", None),  # a no-break space
    ("tab\there", None),
    ("zero\u200bwidth", None),
    ("café ✈ 東京", None),
    ("a\nb", "a\\nb"),  # a line break would end the record
    ("a\\nb", None),  # a backslash and an n
    ("cr\rlf", "cr\\rlf"),
    ("esc\x1b[31mred", "esc\\x1b[31mred"),  # a terminal's command
    ("line\u2028sep", "line\\u2028sep"),
    ("del\x7f\x9bcsi", "del\\x7f\\x9bcsi"),
]


def _routes(tmp_path: Path) -> Path:
    path = tmp_path / "routes.csv"
    with path.open("w", encoding="utf-8", newline="") as stream:
        writer = csv.writer(stream, lineterminator="\n", quoting=csv.QUOTE_ALL)
        writer.writerow(["name", "origin", "destination", "aircraft", "weight_kg"])
        for name, _ in NAMES:
            writer.writerow([name, "CYUL", "CYYZ", "E190", "42000"])
    return path


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_json_lines_keep_each_name_as_given_one_record_a_line(tmp_path: Path, jobs: str) -> None:
    result = CliRunner().invoke(
        cli, ["batch", str(_routes(tmp_path)), "--format", "json", "-q", "-j", jobs]
    )
    assert result.exit_code == 0, result.stderr
    lines = result.stdout.split("\n")
    assert lines[-1] == "" and len(lines) == len(NAMES) + 1
    for line in lines[:-1]:  # no raw control character, line end or surrogate
        assert not {unicodedata.category(c) for c in line} & {"Cc", "Cs", "Zl", "Zp"}, line
    assert [json.loads(line)["name"] for line in lines[:-1]] == [name for name, _ in NAMES]
    assert all(json.loads(line)["status"] == "ok" for line in lines[:-1])


def test_csv_keeps_each_name_as_given_but_what_would_end_the_record(tmp_path: Path) -> None:
    out = tmp_path / "out.csv"
    result = CliRunner().invoke(cli, ["batch", str(_routes(tmp_path)), "-o", str(out), "-q"])
    assert result.exit_code == 0, result.stderr
    text = out.read_text(encoding="utf-8")
    assert text.count("\n") == len(NAMES) + 1 and "\r" not in text
    rows = list(csv.DictReader(io.StringIO(text, newline="")))
    assert [r["name"] for r in rows] == [written or name for name, written in NAMES]


def test_a_yaml_routes_list_in_a_csv_cell_is_one_line_too(tmp_path: Path) -> None:
    """A list or mapping of a YAML route file is written in its CSV cell as JSON text: the
    characters json.dumps leaves raw that some readers take for a line end, or a terminal for a
    command, are \\u escapes there too (found by a review: U+2028 and U+0085 reached the file)."""
    routes = tmp_path / "routes.yaml"
    routes.write_text(
        '- {origin: ["CY\\u2028UL", "a\\u0085b\\u009b"], destination: CYYZ, aircraft: E190, '
        "weight_kg: 42000}\n",
        encoding="utf-8",
    )
    out = tmp_path / "out.csv"
    result = CliRunner().invoke(cli, ["batch", str(routes), "-o", str(out), "-q", "-j", "1"])
    assert result.exit_code == 1, result.stderr  # (a list is no origin: an error row)
    text = out.read_text(encoding="utf-8")
    assert len(text.splitlines()) == 2 and text.count("\n") == 2
    assert not {unicodedata.category(c) for c in text if c != "\n"} & {"Cc", "Zl", "Zp"}
    (row,) = csv.DictReader(io.StringIO(text, newline=""))
    assert json.loads(row["origin"]) == ["CY\u2028UL", "a\u0085b\u009b"]
