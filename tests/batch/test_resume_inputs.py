"""--resume continues only the run that left the partial file: same inputs, same rows."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from tests.batch.test_batch_cli import MIXED, _interrupt_after, _many_routes, write
from tests.pdbfactory import plain_copy
from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
OPTIONS = ("--jobs", "1", "--chunk-rows", "4", "--quiet")


def run(*args: object) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture
def interrupted(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> tuple[Path, Path, Path]:
    """(routes, template, target) of a run interrupted after 5 chunks of 4 routes (chunks of
    one aircraft each: the first routes are then written)."""
    routes = _many_routes(tmp_path)
    template = write(tmp_path / "template.yaml", "cost_index: 30\n")
    target = tmp_path / "results.csv"
    with monkeypatch.context() as patch:
        _interrupt_after(patch, 5)
        code, _, _ = run("batch", routes, "-t", template, "-o", target, *OPTIONS)
    assert code == 130 and Path(f"{target}.partial").exists()
    assert Path(f"{target}.partial.inputs").exists()
    return routes, template, target


def resume(routes: Path, template: Path, target: Path, *extra: object) -> tuple[int, str]:
    code, _, err = run("batch", routes, "-t", template, "-o", target, "--resume", *OPTIONS, *extra)
    return code, err


def test_the_same_inputs_resume(interrupted: tuple[Path, Path, Path]) -> None:
    routes, template, target = interrupted
    code, err = resume(routes, template, target)
    assert code == 1 and "kept from the interrupted run" in err
    assert not Path(f"{target}.partial.inputs").exists()


@pytest.mark.parametrize(
    ("change", "why"),
    [
        ("template", "the template changed"),
        ("routes", "the route file changed"),
        ("other routes", "the route file changed"),
        ("shorter routes", "the route file changed"),
        ("phases", "--phases changed"),
    ],
)
def test_other_inputs_are_refused(
    interrupted: tuple[Path, Path, Path],
    tmp_path: Path,
    change: str,
    why: str,
) -> None:
    routes, template, target = interrupted
    partial = Path(f"{target}.partial")
    kept = partial.read_bytes()
    extra: list[str] = []
    if change == "template":
        template.write_text("cost_index: 45\n")  # 1,999 rows would keep the old cost index
    elif change == "routes":
        routes.write_text(routes.read_text().replace("70000", "70001", 1))
    elif change == "other routes":
        routes = write(tmp_path / "other.csv", MIXED)
    elif change == "shorter routes":  # the partial would hold more routes than the file
        routes.write_text("\n".join(routes.read_text().split("\n")[:3]) + "\n")
    else:
        extra = ["--phases"]
    code, err = resume(routes, template, target, *extra)
    assert code == 2 and f"cannot resume: {why}" in err, err
    assert "Traceback" not in err and len(err.splitlines()) == 1
    assert partial.read_bytes() == kept and not target.exists()


def test_an_edited_pdb_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    pdb = tmp_path / "pdbs" / "E190"
    plain_copy(ROOT / "pdb" / "E190", pdb)
    routes = _many_routes(tmp_path)
    routes.write_text(routes.read_text().replace(",E190,", ",./pdbs/E190,"))
    template = write(tmp_path / "template.yaml", "cost_index: 30\n")
    target = tmp_path / "results.csv"
    with monkeypatch.context() as patch:
        _interrupt_after(patch, 5)
        code, _, _ = run("batch", routes, "-t", template, "-o", target, *OPTIONS)
    assert code == 130
    table = pdb / "cruise_mach.csv"
    table.write_text(table.read_text().replace("1386.297", "1386.298", 1))
    code, err = resume(routes, template, target)
    assert code == 2 and "cannot resume: the PDBs the routes fly changed" in err, err


def test_an_edited_kept_row_is_refused(interrupted: tuple[Path, Path, Path]) -> None:
    routes, template, target = interrupted
    partial = Path(f"{target}.partial")
    lines = partial.read_text().split("\n")
    lines[2] = lines[2].replace("LFPG", "LFPO", 1)
    partial.write_text("\n".join(lines))
    code, err = resume(routes, template, target)
    assert code == 2 and "cannot resume: row 2's name is not the route file's" in err, err


def test_a_partial_without_its_inputs_record_is_refused(
    interrupted: tuple[Path, Path, Path],
) -> None:
    routes, template, target = interrupted
    Path(f"{target}.partial.inputs").unlink()
    code, err = resume(routes, template, target)
    assert code == 2 and "there is no results.csv.partial.inputs" in err


@pytest.mark.parametrize(
    ("status", "error"),
    [("bogus", ""), ("error", ""), ("ok", "made up"), ("OK", "")],
)
def test_a_kept_row_with_a_status_vnav_does_not_write_is_refused(
    interrupted: tuple[Path, Path, Path], status: str, error: str
) -> None:
    """A kept row whose status was edited to `bogus` (or `error` without a reason) was resumed,
    kept in the final file and counted in the summary as `row 2: error`."""
    import csv
    import io

    routes, template, target = interrupted
    partial = Path(f"{target}.partial")
    text = partial.read_text()
    rows = list(csv.reader(io.StringIO(text)))
    names = rows[0]
    assert rows[2][names.index("status")] == "ok"
    rows[2][names.index("status")] = status
    rows[2][names.index("error")] = error
    edited = io.StringIO()
    csv.writer(edited, lineterminator="\n").writerows(rows)
    partial.write_text(edited.getvalue())
    code, err = resume(routes, template, target)
    assert code == 2 and "cannot resume: row 2's status and error are not" in err, err
    assert not target.exists()


@pytest.mark.parametrize(
    ("edit", "why"),
    [
        (lambda line: b"garbage", "the line does not start with a row number: b'garbage\\n'"),
        (lambda line: b"", "the line does not start with a row number: b'\\n'"),
        (lambda line: line.split(b",", 1)[0] + b',"CYUL', "the line is not a CSV row"),
        (lambda line: line.split(b",", 1)[0] + b",x", "the line has 2 cells; this batch's rows"),
        (lambda line: line + b"\r", "the line ends in \\r\\n, which vnav does not write"),
        (lambda line: line.replace(b"3,", b"4,", 1), "row 4 follows row 2"),
    ],
    ids=["garbage", "blank", "quote", "cells", "crlf", "order"],
)
def test_a_malformed_line_is_named_by_its_line(
    interrupted: tuple[Path, Path, Path], edit: Any, why: str
) -> None:
    """A malformed line of the partial file was named without its line ('results.csv.partial:
    cannot resume: a line has not this batch's columns'; an unclosed quote read as cells), a
    line ending in \\r\\n resumed: each names the partial file and the line."""
    routes, template, target = interrupted
    partial = Path(f"{target}.partial")
    lines = partial.read_bytes().split(b"\n")
    assert len(lines) > 5 and lines[3].startswith(b"3,")
    lines[3] = edit(lines[3])
    partial.write_bytes(b"\n".join(lines))
    code, err = resume(routes, template, target)
    assert code == 2 and err.startswith(f"Error: {partial}:4: cannot resume: {why}"), err
    assert len(err.splitlines()) == 1 and not target.exists()


@pytest.mark.parametrize("at", [1, 3])
def test_a_row_given_twice_is_refused(interrupted: tuple[Path, Path, Path], at: int) -> None:
    """A kept row's line given again (row 49 twice, as an editor's copy makes it) was taken for
    that route's next line: the resume exited 0 with the route twice in the results, one line
    more than an uninterrupted run (found by a hostile-input review)."""
    routes, template, target = interrupted
    partial = Path(f"{target}.partial")
    lines = partial.read_bytes().split(b"\n")
    assert len(lines) > 5 and lines[at].startswith(f"{at},".encode())
    lines.insert(at + 1, lines[at])
    partial.write_bytes(b"\n".join(lines))
    code, err = resume(routes, template, target)
    want = f"Error: {partial}:{at + 2}: cannot resume: row {at} is given twice"
    assert code == 2 and err.startswith(want), err
    assert len(err.splitlines()) == 1 and not target.exists()


def test_a_malformed_json_line_is_named_by_its_line(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    routes = _many_routes(tmp_path)
    target = tmp_path / "results.jsonl"
    with monkeypatch.context() as patch:
        _interrupt_after(patch, 5)
        code, _, _ = run("batch", routes, "-o", target, *OPTIONS)
    assert code == 130
    partial = Path(f"{target}.partial")
    lines = partial.read_bytes().split(b"\n")
    lines[2] = b'{"row": 3, "name": broken'
    partial.write_bytes(b"\n".join(lines))
    code, _, err = run("batch", routes, "-o", target, "--resume", *OPTIONS)
    assert code == 2 and err.startswith(f"Error: {partial}:3: cannot resume: the line is not JSON")


def test_a_partial_file_re_saved_with_windows_line_ends_says_so(
    interrupted: tuple[Path, Path, Path],
) -> None:
    """A partial file an editor re-saved with \\r\\n after every line said 'its header is not
    this batch's' (the header is the first line it compares), not what is wrong."""
    routes, template, target = interrupted
    partial = Path(f"{target}.partial")
    partial.write_bytes(partial.read_bytes().replace(b"\n", b"\r\n"))
    code, err = resume(routes, template, target)
    why = "cannot resume: the line ends in \\r\\n, which vnav does not write"
    assert code == 2 and err.startswith(f"Error: {partial}:1: {why}"), err
    assert len(err.splitlines()) == 1 and not target.exists()


@pytest.mark.parametrize(
    ("suffix", "content"),
    [
        (".partial", "my notes, not results\n"),
        (".partial", "name,origin\nx,CYUL\n"),
        (".partial.inputs", "not JSON\n"),
        (".partial.inputs", '{"mine": 1}\n'),
    ],
)
def test_a_file_of_the_users_named_as_the_partial_results_is_left_alone(
    tmp_path: Path, suffix: str, content: str
) -> None:
    """vnav batch -o results.csv kept its partial results in results.csv.partial (and its
    inputs record beside it) whatever was there: a file of the user's of that name was
    overwritten, then removed (found by a hostile-input review). Now only one vnav wrote (or an
    empty one) is; another is refused, unchanged, and no file is made."""
    routes = _many_routes(tmp_path)
    target = tmp_path / "results.csv"
    theirs = tmp_path / f"results.csv{suffix}"
    theirs.write_text(content, encoding="utf-8")
    before = sorted(p.name for p in tmp_path.iterdir())
    code, out, err = run("batch", routes, "-o", target, *OPTIONS)
    assert code == 2 and out == "", err
    assert err == (
        f"Error: {theirs}: not a file vnav batch wrote, and vnav batch -o {target} keeps its "
        "partial results there: move it, or give another -o\n"
    )
    assert theirs.read_text(encoding="utf-8") == content
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_resume_without_partial_results_leaves_a_users_inputs_record_alone(
    tmp_path: Path,
) -> None:
    """--resume with no partial file starts afresh: it wrote its inputs record over a file
    of the user's of that name, then removed it (found by a review)."""
    routes = _many_routes(tmp_path)
    target = tmp_path / "results.csv"
    theirs = tmp_path / "results.csv.partial.inputs"
    theirs.write_text("mine\n", encoding="utf-8")
    code, _, err = run("batch", routes, "-o", target, "--resume", *OPTIONS)
    assert code == 2 and "results.csv.partial.inputs: not a file vnav batch wrote" in err, err
    assert theirs.read_text(encoding="utf-8") == "mine\n" and not target.exists()
    assert not Path(f"{target}.partial").exists()


@pytest.mark.parametrize("first", [b"ro", b"row,na", b'{"ro', b'{"row": 1'])
def test_a_partial_file_vnav_cut_short_in_its_first_line_is_started_afresh(
    tmp_path: Path, first: bytes
) -> None:
    """A write cut short (a full disk) can leave only the first bytes of the header or of the
    first record: such a file is vnav's, and a new run starts it afresh."""
    routes = _many_routes(tmp_path)
    target = tmp_path / "results.csv"
    Path(f"{target}.partial").write_bytes(first)
    code, _, err = run("batch", routes, "-o", target, *OPTIONS)
    assert code == 1 and f"results in {target}" in err, err  # (the routes' error rows: 1)
    assert target.exists() and not Path(f"{target}.partial").exists()


def test_the_partial_results_of_an_interrupted_run_are_replaced_by_a_new_run(
    interrupted: tuple[Path, Path, Path],
) -> None:
    routes, template, target = interrupted
    code, _, err = run("batch", routes, "-t", template, "-o", target, *OPTIONS)
    assert code == 1 and f"results in {target}" in err, err  # (the routes' error rows: 1)
    assert target.exists() and not Path(f"{target}.partial").exists()
    assert not Path(f"{target}.partial.inputs").exists()
