"""`vnav batch` when something goes wrong: a bug on one route, and route files it cannot read."""

from __future__ import annotations

import contextlib
import csv
import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from vnav_cli.batch import costing
from vnav_cli.batch.routes import MAX_YAML_BYTES
from vnav_cli.cli.main import cli

ROUTES = """\
name,origin,destination,aircraft,weight_kg
first,CYUL,CYYZ,E190,45000
boom,LFPG,LEMD,A320,70000
last,KJFK,KMIA,B738,70000
"""


def run(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, list(args))
    return result.exit_code, result.stdout, result.stderr


def rows_of(text: str) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(text)))


@pytest.fixture
def routes(tmp_path: Path) -> Path:
    path = tmp_path / "routes.csv"
    path.write_text(ROUTES, encoding="utf-8")
    return path


def assert_only_boom_failed(routes: Path, message: str) -> None:
    """Run the batch: the `boom` row holds the message, the others are as in a run without it."""
    code, out, err = run("batch", str(routes), "--jobs", "1")
    assert code == 1
    rows = rows_of(out)
    assert [(r["name"], r["status"], r["error"]) for r in rows] == [
        ("first", "ok", ""),
        ("boom", "error", f"{routes}:3: {message}"),
        ("last", "ok", ""),
    ]
    assert rows[1]["fuel_kg"] == ""
    assert err.splitlines()[1:] == [f"  row 2: {routes}:3: {message}"]
    assert err.startswith("3 routes: 2 ok, 1 error (")
    assert "Traceback" not in err


def costed_without_boom(routes: Path) -> list[dict[str, str]]:
    _code, out, _err = run("batch", str(routes), "--jobs", "1")
    return [r for r in rows_of(out) if r["name"] != "boom"]


def test_a_bug_while_reading_one_route_gives_an_error_row(
    routes: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import vnav_cli.batch.costing

    expected = costed_without_boom(routes)
    original = vnav_cli.batch.costing.plan_from_mapping

    def plan_from_mapping(mapping: dict[str, Any], *args: Any, **kwargs: Any) -> Any:
        if mapping.get("name") == "boom":
            raise KeyError("cruise_mach")
        return original(mapping, *args, **kwargs)

    class RowPlans(vnav_cli.batch.costing.RowPlans):
        """The quick way to a CSV row's plan, with the same bug: the full checks then run."""

        def plan(self, row: Any, name: str) -> Any:
            if name == "boom":
                raise KeyError("cruise_mach")
            return super().plan(row, name)

    monkeypatch.setattr(vnav_cli.batch.costing, "plan_from_mapping", plan_from_mapping)
    monkeypatch.setattr(vnav_cli.batch.costing, "RowPlans", RowPlans)
    assert_only_boom_failed(routes, "internal error (KeyError: 'cruise_mach'); please report it")
    assert costed_without_boom(routes) == expected


def test_a_bug_while_costing_one_flight_gives_an_error_row(
    routes: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The batch costs its flights in groups: when a group raises, each flight is costed alone,
    and only the one that raises again gets the error."""
    # one aircraft: the three routes are one chunk's group (a chunk holds one aircraft's routes)
    routes.write_text(ROUTES.replace(",E190,45000", ",A320,65000").replace(",B738,", ",A320,"))
    expected = costed_without_boom(routes)
    original = costing._cost_plans
    calls: list[list[str]] = []

    def cost_plans(items: Sequence[tuple[Any, Any, Any]]) -> list[Any]:
        names = [plan.name for plan, _pdb, _route in items]
        calls.append(names)
        if "boom" in names:
            raise ZeroDivisionError("float division by zero")
        return original(items)

    monkeypatch.setattr(costing, "_cost_plans", cost_plans)
    assert_only_boom_failed(
        routes, "internal error (ZeroDivisionError: float division by zero); please report it"
    )
    assert calls == [["first", "boom", "last"], ["first"], ["boom"], ["last"]]
    assert costed_without_boom(routes) == expected


# --- YAML route files that cannot be read ---------------------------------------------------


@pytest.mark.parametrize(
    ("data", "line", "reason"),
    [
        (b"# routes\n\norigin: CYUL\ndestination: CYYZ\n", 3, "a YAML or JSON route file is a "
         "list of flight plans"),
        (b"", 1, "a YAML or JSON route file is a list of flight plans"),
        (b"# nothing yet\n", 1, "a YAML or JSON route file is a list of flight plans"),
        (b"- origin: CYUL\n  destination: CYYZ\n bad: indent\n", 3, "malformed YAML: expected "
         "<block end>, but found '<block mapping start>' (while parsing a block collection from "
         "line 1)"),
        (b"- {origin: CYUL, destination: CYYZ}\n- {origin: [CYUL, destination: CYYZ}\n", 2,
         "malformed YAML: expected ',' or ']', but got '}' (while parsing a flow sequence from "
         "line 2)"),
        (b"- origin: CYUL\n\tdestination: CYYZ\n", 2, "malformed YAML: found character '\\t' that "
         "cannot start any token (while scanning for the next token)"),
        (b"- origin: CYUL: CYYZ\n", 1, "malformed YAML: mapping values are not allowed here"),
        (b"- {origin: CYUL}\n- {origin: \x00}\n", 2, "not a route file: it holds a NUL byte "
         "(binary data); give a CSV or YAML route file"),
        (b"- {origin: CYUL}\n- {origin: \xe9}\n", 2, "not UTF-8 text (byte 28)"),
        (b"- origin: CYUL\n  destination: CYYZ\n  origin: KJFK\n", 3, "origin: duplicate key "
         "(first given at line 1); give each key once"),
        (b"- &first {origin: CYUL, destination: CYYZ}\n- *first\n", 1, "YAML anchors and aliases "
         "(&name, *name) are not allowed in a route file; write each value out"),
        (b"- !!python/object/apply:os.system [ls]\n", 1, "unsupported YAML tag "
         "!!python/object/apply:os.system"),
    ],
    ids=["mapping", "empty", "only-comments", "indent", "flow", "tab", "colon", "nul", "latin-1",
         "duplicate-key", "alias", "python-tag"],
)  # fmt: skip
def test_a_route_file_that_cannot_be_read_names_the_file_and_line(
    tmp_path: Path, data: bytes, line: int, reason: str
) -> None:
    path = tmp_path / "routes.yaml"
    path.write_bytes(data)
    code, out, err = run("batch", str(path), "--jobs", "1")
    assert (code, out, err) == (2, "", f"Error: {path}:{line}: {reason}\n")


def test_a_route_file_too_large_to_read_whole(tmp_path: Path) -> None:
    path = tmp_path / "routes.yml"
    path.write_bytes(b"#" * (MAX_YAML_BYTES + 1))  # (zeros, a sparse file's, are binary data)
    code, out, err = run("batch", str(path), "--jobs", "1")
    assert (code, out, err) == (2, "", f"Error: {path}: larger than 8 MiB; use a CSV route file\n")


def test_a_route_file_of_too_many_values_is_refused_at_the_bound(tmp_path: Path) -> None:
    # About 6 MB: one route with a via list of 3.3 million items took 80 s and 2.4 GB.
    path = tmp_path / "routes.yaml"
    path.write_text("- {a: 1, b: 2, c: 3}\n" * 28_600)  # 200,200 values
    code, out, err = run("batch", str(path), "--jobs", "1")
    assert (code, out) == (2, "")
    assert err.startswith(f"Error: {path}:") and "more than 200,000 values" in err, err
    assert "use a CSV route file" in err


@pytest.mark.parametrize(
    ("cells", "column"),
    [
        (b"caf\xe9,CYUL,CYVR,E190,45000", "name"),  # was costed, named 'caf\udce9'
        (b"x,CYUL,CYVR,E190\xff,45000", "aircraft"),
        (b"x,CYUL,CYVR,E190,45000\xe9", "weight_kg"),
    ],
)
def test_a_byte_that_is_not_utf8_makes_its_row_an_error_row_naming_the_cell(
    tmp_path: Path, cells: bytes, column: str
) -> None:
    """A Latin-1 name in a UTF-8 route file was costed as `ok`, its name written as the text
    `caf\\udce9`: read as something else, silently. The other rows are costed."""
    routes = tmp_path / "routes.csv"
    header = b"name,origin,destination,aircraft,weight_kg\n"
    routes.write_bytes(header + b"ok,CYUL,CYVR,E190,45000\n" + cells + b"\n")
    code, out, err = run("batch", str(routes), "-j", "1", "-q")
    assert code == 1 and "Traceback" not in err, err
    first, second = rows_of(out)
    assert first["status"] == "ok"
    assert second["status"] == "error"
    assert second["error"] == f"{routes}:3: {column}: not UTF-8 text (a byte cannot be decoded)"


HEAD = b"origin,destination,aircraft,weight_kg"
NUL_REFUSED = "not a route file: it holds a NUL byte (binary data); give a CSV or YAML route file"


@pytest.mark.parametrize("how", ["file", "stdin", "fifo"])
def test_binary_routes_are_refused_in_one_short_line(tmp_path: Path, how: str) -> None:
    """3,000 NUL bytes as a route file printed the 'unknown key' message with the whole header
    in it, twice (6 kB on one line); /dev/zero as the route file was copied into /tmp until the
    disk was full, and as standard input read into memory without end."""
    data = b"\0" * 3000
    path = tmp_path / "zero.csv"
    if how == "fifo":
        import os
        import threading

        os.mkfifo(path)
        threading.Thread(target=path.write_bytes, args=(data,), daemon=True).start()
        result = CliRunner().invoke(cli, ["batch", str(path), "-q", "-j", "1"])
    elif how == "stdin":
        result = CliRunner().invoke(cli, ["batch", "-", "-q", "-j", "1"], input=data)
    else:
        path.write_bytes(data)
        result = CliRunner().invoke(cli, ["batch", str(path), "-q", "-j", "1"])
    source = "<stdin>" if how == "stdin" else str(path)
    assert result.exit_code == 2 and "Traceback" not in result.stderr, result.stderr
    assert result.stderr == f"Error: {source}:1: {NUL_REFUSED}\n"


def test_a_nul_byte_after_the_first_block_of_a_stream_names_its_line(tmp_path: Path) -> None:
    good = b"origin,destination,aircraft,weight_kg\n" + b"CYUL,CYYZ,E190,45000\n" * 60_000
    result = CliRunner().invoke(cli, ["batch", "-", "-q", "-j", "1"], input=good + b"CY\0UL\n")
    assert result.exit_code == 2, result.stderr
    assert result.stderr == f"Error: <stdin>:60002: {NUL_REFUSED}\n"


def _route_file(tmp_path: Path, name: str, data: bytes, how: str) -> tuple[str, dict[str, Any]]:
    """(the route file argument, CliRunner.invoke's keywords) giving data as a regular file, a
    FIFO (as `<(cat rn.csv)` does) or standard input."""
    path = tmp_path / name
    if how == "stdin":
        return "-", {"input": data}
    if how == "fifo":
        import os
        import threading

        os.mkfifo(path)
        threading.Thread(target=_write_some, args=(path, data), daemon=True).start()
    else:
        path.write_bytes(data)
    return str(path), {}


@pytest.mark.parametrize("how", ["file", "fifo", "stdin"])
@pytest.mark.parametrize(
    ("name", "data", "line"),
    [
        ("rn.csv", HEAD + b"\nCYUL,CYVR,E190,45000\nCY\0UL,CYVR,E190,45000\n", 3),
        (
            "rn.csv",
            HEAD + b"\n" + b"CYUL,CYVR,E190,45000\n" * 60_000 + b"CYUL,CYVR,E190,4\x005000\n",
            60_002,
        ),
        ("rn.yaml", b"- {origin: CYUL}\n- {origin: CY\0UL}\n", 2),
    ],
    ids=["csv", "csv-far", "yaml"],
)
def test_a_nul_byte_refuses_the_route_file_whichever_way_it_comes(
    tmp_path: Path, how: str, name: str, data: bytes, line: int
) -> None:
    """`CY\\0UL,CYVR,...` on line 3 of rn.csv gave that row an error row when rn.csv was a
    regular file ('2 routes: 1 ok, 1 error', exit 1), and `vnav batch <(cat rn.csv)` refused the
    file (exit 2): the same bytes are refused, naming the line, whichever way they come."""
    argument, how_given = _route_file(tmp_path, name, data, how)
    result = CliRunner().invoke(cli, ["batch", argument, "-q", "-j", "1"], **how_given)
    source = "<stdin>" if how == "stdin" else argument
    assert (result.exit_code, result.stdout) == (2, ""), result.stderr
    assert result.stderr == f"Error: {source}:{line}: {NUL_REFUSED}\n"


@pytest.mark.parametrize("how", ["file", "fifo", "stdin"])
def test_a_yaml_route_file_too_large_is_refused_whichever_way_it_comes(
    tmp_path: Path, how: str
) -> None:
    """From standard input the message named vnav's temporary copy, not <stdin>, and a FIFO
    was copied whole first; a NUL byte past the first 8 MiB is not looked for, as in a file."""
    data = YAML_TEXT.encode() * (MAX_YAML_BYTES // len(YAML_TEXT) + 1) + b"\0"
    argument, how_given = _route_file(tmp_path, "routes.yaml", data, how)
    result = CliRunner().invoke(cli, ["batch", argument, "-q", "-j", "1"], **how_given)
    source = "<stdin>" if how == "stdin" else argument
    assert (result.exit_code, result.stdout) == (2, ""), result.stderr
    assert result.stderr == f"Error: {source}: larger than 8 MiB; use a CSV route file\n"


ROUTE_TEXT = "origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,45000\n"
YAML_TEXT = "- {origin: CYUL, destination: CYYZ, aircraft: E190, weight_kg: 45000}\n"

BLANK_REFUSED = (
    "no route text in the first 8 MiB, only blank lines; a route file begins with its CSV header "
    "(its first line) or its YAML list of plans"
)


class EndlessBlankLines(io.RawIOBase):
    """`yes ''` as standard input: blank lines without end, and how many bytes were read."""

    def __init__(self) -> None:
        self.read_bytes = 0

    def readable(self) -> bool:
        return True

    def readinto(self, buffer: Any) -> int:
        if self.read_bytes > 4 * MAX_YAML_BYTES:
            raise AssertionError("read on past the bound")
        buffer[:] = b"\n" * len(buffer)
        self.read_bytes += len(buffer)
        return len(buffer)


def test_endless_blank_standard_input_is_refused_at_a_bound_in_bounded_memory(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """`yes '' | head -c 300000000 | vnav batch - ...` took 235 s and 625 MB before 'no header'
    (what it read kept in one buffer, stripped again each block), an endless `yes ''` without
    end: the copy keeps only its first byte that is not blank, and refuses after 8 MiB."""
    import sys
    import tracemalloc

    from vnav_cli.batch import routes

    raw = EndlessBlankLines()
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BufferedReader(raw)))
    tracemalloc.start()
    try:
        with pytest.raises(routes.BatchError) as refused:
            routes._stdin_copy(tmp_path)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert str(refused.value) == f"<stdin>:1: {BLANK_REFUSED}"
    assert raw.read_bytes <= MAX_YAML_BYTES + 2 * routes._COPY_BLOCK
    assert peak < 4 * routes._COPY_BLOCK, peak  # a block or two, not what was read


@pytest.mark.parametrize("how", ["stdin", "fifo"])
def test_a_stream_of_only_blank_lines_is_refused_past_the_bound(tmp_path: Path, how: str) -> None:
    data = b"\n \r\n\t\n" * (MAX_YAML_BYTES // 5 + 1000)
    path = tmp_path / "blank.csv"
    if how == "fifo":
        import os
        import threading

        os.mkfifo(path)
        threading.Thread(target=_write_some, args=(path, data), daemon=True).start()
        result = CliRunner().invoke(cli, ["batch", str(path), "-q", "-j", "1"])
    else:
        result = CliRunner().invoke(cli, ["batch", "-", "-q", "-j", "1"], input=data)
    assert result.exit_code == 2, result.stderr
    if how == "stdin":  # CSV or YAML: not known
        assert result.stderr == f"Error: <stdin>:1: {BLANK_REFUSED}\n"
    else:  # a CSV file by its name: as a regular file whose first line is blank is refused
        assert result.stderr == f"Error: {path}:1: no header; the first line names the columns\n"


def _write_some(path: Path, data: bytes) -> None:
    """Write data to a FIFO, as far as its reader reads (it stops at the bound)."""
    with contextlib.suppress(BrokenPipeError), path.open("wb") as stream:
        stream.write(data)


@pytest.mark.parametrize(
    ("data", "kind"),
    [
        (b"\n \r\n  \n" * 20_000 + YAML_TEXT.encode(), "YAML"),
        (b"\xef\xbb\xbf\n\n" + YAML_TEXT.encode(), "YAML"),
        (b"\n" * 3 + ROUTE_TEXT.encode(), "CSV"),
        (b"\n" * 3, "CSV"),
    ],
    ids=["blank-then-yaml", "bom-then-yaml", "blank-then-csv", "only-blank"],
)
def test_standard_input_is_read_by_its_first_text_after_blank_lines(data: bytes, kind: str) -> None:
    result = CliRunner().invoke(cli, ["batch", "-", "-q", "-j", "1"], input=data)
    if kind == "YAML":
        assert result.exit_code == 0, result.stderr
        assert rows_of(result.stdout)[0]["status"] == "ok"
    else:  # a CSV file's first line is its header
        assert result.exit_code == 2
        assert result.stderr == (
            "Error: <stdin>:1: no header; the first line names the columns\n"
        ), result.stderr


@pytest.mark.parametrize("how", ["file", "stdin", "fifo"])
@pytest.mark.parametrize(
    ("kind", "encoding", "name"),
    [
        ("csv", "utf-16", "UTF-16"),  # Windows' "Unicode": little-endian, its mark first
        ("csv", "utf-16-be", "UTF-16"),
        ("csv", "utf-32", "UTF-32"),
        ("yaml", "utf-16", "UTF-16"),
        ("yaml", "utf-32", "UTF-32"),
    ],
)
def test_a_utf16_or_utf32_route_file_is_named_as_such(
    tmp_path: Path, how: str, kind: str, encoding: str, name: str
) -> None:
    """A route file saved as UTF-16 or UTF-32 (its byte-order mark first) was 'not a route file:
    it holds a NUL byte (binary data)' (a YAML file, 'not UTF-8 text (byte 0)' without more):
    it is said to be that text, to save as UTF-8, as a plan is (errors.encoding_hint)."""
    text = ROUTE_TEXT if kind == "csv" else YAML_TEXT
    data = text.encode(encoding)
    if encoding == "utf-16-be":
        data = b"\xfe\xff" + data
    path = tmp_path / f"routes.{kind}"
    args = ["-q", "-j", "1"]
    if how == "fifo":
        import os
        import threading

        os.mkfifo(path)
        threading.Thread(target=path.write_bytes, args=(data,), daemon=True).start()
        result = CliRunner().invoke(cli, ["batch", str(path), *args])
    elif how == "stdin":
        result = CliRunner().invoke(cli, ["batch", "-", *args], input=data)
    else:
        path.write_bytes(data)
        result = CliRunner().invoke(cli, ["batch", str(path), *args])
    source = "<stdin>" if how == "stdin" else str(path)
    assert result.exit_code == 2, result.stderr
    assert result.stderr == (
        f"Error: {source}:1: not UTF-8 text (byte 0); it is {name} text (its byte-order mark "
        "says so): save it as UTF-8\n"
    )


@pytest.mark.parametrize(
    ("header", "message"),
    [
        (HEAD + b",\x9cX\x01", "not UTF-8 text (a byte of the header cannot be decoded)"),
        (HEAD + b"," + b"x" * 300, "x" * 40 + "...: unknown key '" + "x" * 40 + "'...; "),
    ],
)
def test_a_header_the_file_cannot_mean_is_named_briefly(
    tmp_path: Path, header: bytes, message: str
) -> None:
    path = tmp_path / "routes.csv"
    path.write_bytes(header + b"\nCYUL,CYYZ,E190,45000,1\n")
    code, _, err = run("batch", str(path), "-q", "-j", "1")
    assert code == 2 and err.startswith(f"Error: {path}:1: {message}"), err
    assert len(err) < 600


BROKEN_LINES = {
    "quote": ('CYUL,"CYYZ,E190,45000', "a quoted cell that starts on this line is never closed"),
    "after quote": ('CYUL,"CY"YZ,E190,45000', 'a cell goes on after its closing "'),
    "huge cell": (
        "CYUL," + "x" * 200_000 + ",E190,45000",
        "a cell of more than 131,072 characters",
    ),
}


@pytest.mark.parametrize("jobs", ["1", "2"])
@pytest.mark.parametrize("broken", sorted(BROKEN_LINES))
def test_a_csv_error_part_way_leaves_no_partial_file(
    tmp_path: Path, broken: str, jobs: str
) -> None:
    """A line that breaks the CSV rules on line 2,002 of 3,001 stopped the batch with 'the
    results so far are in out.csv.partial (--resume)' and left the partial file and its inputs
    record: the file must change to get past the line, and --resume refuses a changed route
    file. They are removed now, and the message says to fix the file and run again; the -o
    target is left as it was."""
    line, reason = BROKEN_LINES[broken]
    rows = ["CYUL,CYYZ,E190,45000"] * 3000
    rows[2000] = line
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\n" + "\n".join(rows) + "\n")
    target = tmp_path / "out.csv"
    target.write_text("an earlier run's results\n")
    code, _, err = run("batch", str(routes), "-q", "-j", jobs, "-o", str(target))
    assert code == 2, err
    assert err.startswith(f"Error: {routes}:2002: cannot read the CSV file: {reason}"), err
    assert err.endswith("; fix it and run the batch again (the results so far are not kept)\n")
    assert len(err.splitlines()) == 1 and "resume" not in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv", "routes.csv"]
    assert target.read_text() == "an earlier run's results\n"


def test_a_csv_error_part_way_of_a_resumed_run_leaves_no_partial_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The run resumed from a partial file meets the line too: neither run could ever finish
    with this route file, so the partial file goes as well (not offered to --resume again)."""
    from tests.batch.test_batch_cli import _interrupt_after

    rows = ["CYUL,CYYZ,E190,45000"] * 40
    rows[30] = 'CYUL,"CYYZ,E190,45000'
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\n" + "\n".join(rows) + "\n")
    target = tmp_path / "out.csv"
    options = ["-q", "-j", "1", "--chunk-rows", "4", "-o", str(target)]
    with monkeypatch.context() as patch:
        _interrupt_after(patch, 3)
        code, _, err = run("batch", str(routes), *options)
    assert code == 130 and Path(f"{target}.partial").exists(), err
    code, _, err = run("batch", str(routes), *options, "--resume")
    assert code == 2 and err.startswith(f"Error: {routes}:32: cannot read the CSV file"), err
    assert "not kept" in err and "resume" not in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["routes.csv"]


@pytest.mark.parametrize("how", ["file", "stdin"])
@pytest.mark.parametrize(
    ("kind", "encoding"),
    [("csv", "utf-16-le"), ("csv", "utf-16-be"), ("csv", "utf-32-le"), ("yaml", "utf-16-le")],
)
def test_a_route_file_in_utf16_or_utf32_without_a_mark_is_named_as_such(
    tmp_path: Path, how: str, kind: str, encoding: str
) -> None:
    """Without a byte-order mark a CSV route file was 'it holds a NUL byte (binary data)': the
    NUL bytes beside every character say what it most likely is (errors.encoding_hint)."""
    data = (ROUTE_TEXT if kind == "csv" else YAML_TEXT).encode(encoding)
    args = ["-q", "-j", "1"]
    if how == "stdin":
        result = CliRunner().invoke(cli, ["batch", "-", *args], input=data)
    else:
        path = tmp_path / f"routes.{kind}"
        path.write_bytes(data)
        result = CliRunner().invoke(cli, ["batch", str(path), *args])
    assert result.exit_code == 2, result.stderr
    name = encoding[:6].upper()
    assert f"it looks like {name} text without a byte-order mark" in result.stderr
    assert "save it as UTF-8" in result.stderr and len(result.stderr.splitlines()) == 1
