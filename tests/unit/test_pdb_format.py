"""The PDB folder format: round trip, and a precise message for every defect."""

from __future__ import annotations

import re
import shutil
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import yaml

from tests.pdbfactory import TINY_AIRCRAFT, make_pdb_tables, write_tiny_pdb
from vnav_cli.errors import PdbError
from vnav_cli.pdb import TABLE_SPECS, check_pdb, read_aircraft_yaml, read_pdb, write_pdb

# Lines of a written table: 1 is the "# table" comment, 2 the header, 3 onwards the rows.
HEADER_LINE = 2
FIRST_ROW_LINE = 3


@pytest.fixture(scope="module")
def tiny_master(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_tiny_pdb(tmp_path_factory.mktemp("master"))


@pytest.fixture
def tiny(tiny_master: Path, tmp_path: Path) -> Path:
    """A fresh copy of the tiny PDB that a test may damage."""
    return Path(shutil.copytree(tiny_master, tmp_path / "TINY"))


def read_lines(file: Path) -> list[str]:
    return file.read_text().splitlines()


def write_lines(file: Path, lines: list[str]) -> None:
    file.write_text("\n".join(lines) + "\n")


def edit_cell(folder: Path, table: str, line: int, column: str, text: str) -> None:
    """Replace one cell of a table file, found by line number and column name."""
    file = folder / f"{table}.csv"
    lines = read_lines(file)
    j = lines[HEADER_LINE - 1].split(",").index(column)
    cells = lines[line - 1].split(",")
    cells[j] = text
    lines[line - 1] = ",".join(cells)
    write_lines(file, lines)


def edit_yaml(folder: Path, change: Callable[[dict], None]) -> None:
    doc = yaml.safe_load((folder / "aircraft.yaml").read_text())
    change(doc)
    (folder / "aircraft.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))


def assert_tables_equal(a: dict, b: dict) -> None:
    """Same tables; values within the 15 significant digits that write_pdb keeps."""
    assert a.keys() == b.keys()
    for name in a:
        ta, tb = a[name], b[name]
        assert (ta.name, ta.axes, ta.outputs) == (tb.name, tb.axes, tb.outputs)
        for ga, gb in zip(ta.grids, tb.grids, strict=True):
            np.testing.assert_array_equal(ga, gb)
        for o in ta.outputs:
            np.testing.assert_allclose(ta.values[o], tb.values[o], rtol=1e-14, atol=0)


# --- round trip --------------------------------------------------------------------------------


@pytest.mark.parametrize("with_isa", [False, True])
def test_round_trip(tmp_path: Path, with_isa: bool) -> None:
    tables = make_pdb_tables(with_isa)
    folder = write_tiny_pdb(tmp_path, with_isa=with_isa)
    pdb = read_pdb(folder)
    assert_tables_equal(pdb.tables(), tables)
    assert pdb.name == "TINY"
    assert pdb.path == folder
    assert pdb.climb_accel.has_axis("isa_dev_c") is with_isa


def test_round_trip_of_awkward_floats(tmp_path: Path) -> None:
    tables = make_pdb_tables()
    t = tables["cruise_mach"]
    rng = np.random.default_rng(1)
    noisy = {"fuel_flow_kg_h": t.values["fuel_flow_kg_h"] * (1 + rng.random(t.shape) / 3)}
    tables["cruise_mach"] = type(t)(t.name, t.axes, t.grids, t.outputs, noisy)
    write_pdb(tmp_path / "X", TINY_AIRCRAFT, tables)
    assert_tables_equal(read_pdb(tmp_path / "X").tables(), tables)


def test_aircraft_info_is_read(tiny: Path) -> None:
    info = read_pdb(tiny).aircraft
    assert (info.name, info.license, info.source) == ("TINY", "MIT", "tests/pdbfactory.py")
    assert (info.mtow_kg, info.oew_kg, info.mlw_kg) == (78000.0, 42600.0, 66000.0)
    assert (info.max_altitude_ft, info.vmo_kt, info.mmo) == (5000.0, 350.0, 0.82)
    assert info.defaults == {"climb_ias_kt": 280.0, "cruise_mach": 0.78}
    assert info.build == {"tool": "tests/pdbfactory.py", "bands_ft": 1000}


def test_read_aircraft_yaml_alone(tiny: Path) -> None:
    (tiny / "climb_ias.csv").unlink()  # the tables are not read
    assert read_aircraft_yaml(tiny) == read_aircraft_yaml(tiny / "aircraft.yaml")
    assert read_aircraft_yaml(tiny).name == "TINY"
    edit_yaml(tiny, lambda d: d.update(format="vnav-pdb/2", limts=1))
    with pytest.raises(PdbError, match=r"unsupported format .* \(and 1 more problem; run"):
        read_aircraft_yaml(tiny)


def test_optional_sections_may_be_absent(tiny: Path) -> None:
    def drop(doc: dict) -> None:
        del doc["defaults"], doc["build"], doc["limits"]["mlw_kg"], doc["description"]

    edit_yaml(tiny, drop)
    info = read_pdb(tiny).aircraft
    assert (info.defaults, info.build, info.mlw_kg, info.description) == ({}, {}, None, "")


def test_aircraft_yaml_is_written_format_first_in_documented_order(tmp_path: Path) -> None:
    shuffled = dict(reversed(list(TINY_AIRCRAFT.items())))
    shuffled["limits"] = dict(reversed(list(TINY_AIRCRAFT["limits"].items())))  # type: ignore[union-attr]
    del shuffled["format"]
    write_pdb(tmp_path / "X", shuffled, make_pdb_tables())
    lines = read_lines(tmp_path / "X" / "aircraft.yaml")
    keys = [line.split(":")[0] for line in lines if not line.startswith(" ")]
    assert keys == [
        "format",
        "name",
        "description",
        "source",
        "license",
        "limits",
        "defaults",
        "build",
    ]
    assert lines[0] == "format: vnav-pdb/1"
    limits = [line.split(":")[0].strip() for line in lines if line.startswith("  ")][:6]
    assert limits == ["mtow_kg", "oew_kg", "mlw_kg", "max_altitude_ft", "vmo_kt", "mmo"]


def test_written_table_header_and_c_order(tiny: Path) -> None:
    lines = read_lines(tiny / "climb_ias.csv")
    assert lines[0].startswith("# climb_ias")
    assert lines[1] == "ias_kt,weight_kg,isa_dev_c,altitude_ft,fuel_kg,distance_nm"
    assert lines[2].startswith("250,50000,-10,2000,")
    assert lines[3].startswith("250,50000,-10,3000,")  # the last axis varies fastest


def test_columns_and_rows_in_any_order_with_comments_and_crlf(tiny: Path) -> None:
    expected = read_pdb(tiny).tables()
    file = tiny / "climb_ias.csv"
    lines = read_lines(file)
    rows = [line.split(",") for line in lines[1:]]
    order = [5, 3, 0, 4, 2, 1]
    rng = np.random.default_rng(7)
    body = [",".join(r[j] for j in order) for r in rows[1:]]
    body = [body[i] for i in rng.permutation(len(body))]
    header = ",".join(rows[0][j] for j in order)
    text = ["# my own comment", "", header, "", *body[:10], "   # indented comment", *body[10:]]
    file.write_bytes(("\r\n".join(text) + "\r\n").encode())
    assert_tables_equal(read_pdb(tiny).tables(), expected)


@pytest.mark.parametrize(
    "edit",
    [
        pytest.param(lambda ls: ls[1:], id="byte order mark"),
        pytest.param(lambda ls: [ls[1], ls[2], "", "   ", "\t", *ls[3:], ""], id="blank lines"),
        pytest.param(lambda ls: [ls[1], *ls[2:5], " # a comment", *ls[5:]], id="comment"),
    ],
)
def test_byte_order_mark_blank_and_comment_lines(tiny: Path, edit: Callable) -> None:
    expected = read_pdb(tiny).tables()
    file = tiny / "descent_mach.csv"
    text = "\n".join(edit(read_lines(file))) + "\n"
    file.write_bytes(b"\xef\xbb\xbf" + text.encode())
    assert_tables_equal(read_pdb(tiny).tables(), expected)


# --- defects: each one named by file, line and column ------------------------------------------


def first_problem(folder: Path) -> str:
    with pytest.raises(PdbError) as err:
        read_pdb(folder)
    message = str(err.value)
    assert "\n" not in message
    return message


def test_folder_missing(tmp_path: Path) -> None:
    assert first_problem(tmp_path / "NOPE") == f"{tmp_path / 'NOPE'}: no such PDB folder"


def test_aircraft_yaml_missing(tiny: Path) -> None:
    (tiny / "aircraft.yaml").unlink()
    assert first_problem(tiny).startswith(f"{tiny / 'aircraft.yaml'}: missing")


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("format: vnav-pdb/1\nname: [A320\n", r"aircraft\.yaml:3:1: not valid YAML: "),
        ("format: vnav-pdb/1\n\tname: A320\n", r"aircraft\.yaml:2:1: not valid YAML: "),
        ("- format\n- name\n", r"aircraft\.yaml:1:1: expected a mapping .*, got a list$"),
        ("", r"aircraft\.yaml:1:1: expected a mapping .*, got nothing$"),
    ],
)
def test_aircraft_yaml_unparseable(tiny: Path, text: str, expected: str) -> None:
    (tiny / "aircraft.yaml").write_text(text)
    assert re.search(expected, first_problem(tiny))


def test_aircraft_yaml_wrong_format_names_the_value(tiny: Path) -> None:
    edit_yaml(tiny, lambda d: d.update(format="vnav-pdb/2"))
    assert first_problem(tiny) == (
        f"{tiny / 'aircraft.yaml'}:1:9: unsupported format 'vnav-pdb/2'; this vnav reads vnav-pdb/1"
    )


@pytest.mark.parametrize(
    ("word", "got"),
    [
        ("yes", "true (a yes/no value); write the text in quotes"),
        ("190", "the number 190; write it in quotes"),
        ("1e3", "the number 1000.0; write it in quotes"),
    ],
)
def test_aircraft_yaml_name_that_yaml_reads_as_no_text_is_refused(
    tiny: Path, word: str, got: str
) -> None:
    """`name: yes` was shown as the aircraft 'True', `name: 1e3` as '1000.0', and vnav pdb
    check said the PDB was valid (found by a hostile-input review); a plan refuses such a
    name. In quotes, it is the text given."""
    file = tiny / "aircraft.yaml"
    text = file.read_text()
    name_line = next(line for line in text.splitlines() if line.startswith("name:"))
    file.write_text(text.replace(name_line, f"name: {word}"))
    line = line_of(file, "name:")
    assert first_problem(tiny) == f"{file}:{line}:7: name: expected text, got {got}"
    file.write_text(text.replace(name_line, f'name: "{word}"'))
    assert read_pdb(tiny).aircraft.name == word


def test_aircraft_yaml_missing_format(tiny: Path) -> None:
    edit_yaml(tiny, lambda d: d.pop("format"))
    assert first_problem(tiny).startswith(f"{tiny / 'aircraft.yaml'}:1:1: missing key 'format'")


def line_of(file: Path, prefix: str) -> int:
    return next(i for i, line in enumerate(read_lines(file), 1) if line.strip().startswith(prefix))


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("mtow_kg", "78 t", "limits.mtow_kg: '78 t' is not a number"),
        ("mtow_kg", True, "limits.mtow_kg: True is not a number"),
        ("vmo_kt", 0, "limits.vmo_kt: 0 must be positive"),
        ("mmo", -0.8, "limits.mmo: -0.8 must be positive"),
        ("oew_kg", 78000, "limits.oew_kg 78000 is not below mtow_kg 78000"),
        ("mlw_kg", 80000, "limits.mlw_kg 80000 is not between oew_kg and mtow_kg"),
    ],
)
def test_bad_limit_names_line_and_column(tiny: Path, key: str, value: object, message: str) -> None:
    edit_yaml(tiny, lambda d: d["limits"].update({key: value}))
    file = tiny / "aircraft.yaml"
    line = line_of(file, f"{key}:")
    assert re.fullmatch(
        rf"{re.escape(str(file))}:{line}:\d+: {re.escape(message)}", first_problem(tiny)
    )


def test_missing_limit_is_reported_at_limits(tiny: Path) -> None:
    edit_yaml(tiny, lambda d: d["limits"].pop("vmo_kt"))
    file = tiny / "aircraft.yaml"
    assert (
        first_problem(tiny) == f"{file}:{line_of(file, 'limits:')}:1: limits: missing key 'vmo_kt'"
    )


def test_missing_limits_section(tiny: Path) -> None:
    edit_yaml(tiny, lambda d: d.pop("limits"))
    assert "missing key 'limits'" in first_problem(tiny)


def test_unknown_top_level_key_suggests_the_right_one(tiny: Path) -> None:
    edit_yaml(tiny, lambda d: d.update(limts=1))
    file = tiny / "aircraft.yaml"
    assert first_problem(tiny) == (
        f"{file}:{line_of(file, 'limts:')}:1: unknown key 'limts'; did you mean 'limits'?"
    )


def test_non_numeric_default(tiny: Path) -> None:
    edit_yaml(tiny, lambda d: d["defaults"].update(cruise_mach="fast"))
    file = tiny / "aircraft.yaml"
    line = line_of(file, "cruise_mach:")
    assert first_problem(tiny) == f"{file}:{line}:16: defaults.cruise_mach: 'fast' is not a number"


def test_table_file_missing(tiny: Path) -> None:
    (tiny / "cruise_mach.csv").unlink()
    assert first_problem(tiny).startswith(f"{tiny / 'cruise_mach.csv'}: missing table file")


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n"])
def test_empty_table_file(tiny: Path, text: str) -> None:
    (tiny / "climb_mach.csv").write_text(text)
    assert first_problem(tiny).startswith(f"{tiny / 'climb_mach.csv'}:1: empty file")


@pytest.mark.parametrize("comment", [True, False])
def test_a_table_with_carriage_returns_alone_for_line_ends_says_so(
    tiny: Path, comment: bool
) -> None:
    """A table saved with CR line ends (an old Mac format) was 'empty file' (found by a
    hostile-input review), or without a comment line before its header a problem a column
    (found by a review): it is one line of text to vnav's reader, and the message says why."""
    file = tiny / "climb_mach.csv"
    lines = file.read_bytes().replace(b"\r\n", b"\n").split(b"\n")
    kept = [line for line in lines if comment or not line.startswith(b"#")]
    file.write_bytes(b"\r".join(kept))
    (problem,) = check_pdb(tiny)
    assert problem.startswith(
        f"{file}:1: its lines end in a carriage return alone (\\r, an old Mac text format): "
        "save it with LF or CRLF line ends"
    )


@pytest.mark.parametrize("after", [[], ["", "  "], ["# no rows yet", ""]])
def test_header_without_rows(tiny: Path, after: list[str]) -> None:
    file = tiny / "climb_mach.csv"
    write_lines(file, read_lines(file)[:HEADER_LINE] + after)
    assert first_problem(tiny) == f"{file}:{HEADER_LINE}: no data rows after the header"


def rename_column(folder: Path, table: str, old: str, new: str) -> Path:
    file = folder / f"{table}.csv"
    lines = read_lines(file)
    lines[HEADER_LINE - 1] = ",".join(
        new if c == old else c for c in lines[HEADER_LINE - 1].split(",")
    )
    write_lines(file, lines)
    return file


def test_unknown_and_missing_column(tiny: Path) -> None:
    file = rename_column(tiny, "climb_ias", "fuel_kg", "fuel_lb")
    problems = check_pdb(tiny)
    assert problems == [
        f"{file}:2: unknown column 'fuel_lb'; did you mean 'fuel_kg'?",
        f"{file}:2: missing column 'fuel_kg'",
    ]


def test_duplicate_column(tiny: Path) -> None:
    file = rename_column(tiny, "descent_ias", "distance_nm", "fuel_kg")
    assert first_problem(tiny).startswith(
        f"{file}:2: column 'fuel_kg' appears twice (columns 5 and 6)"
    )


def test_optional_axis_absent_is_fine_but_unknown_axis_is_not(tiny: Path) -> None:
    file = rename_column(tiny, "climb_mach", "isa_dev_c", "isa_dev_k")
    assert first_problem(tiny).startswith(f"{file}:2: unknown column 'isa_dev_k'")


def test_wrong_number_of_cells(tiny: Path) -> None:
    file = tiny / "climb_ias.csv"
    lines = read_lines(file)
    lines[6] += ",1"
    lines[9] = lines[9].rsplit(",", 1)[0]
    write_lines(file, lines)
    assert check_pdb(tiny) == [
        f"{file}:7: 7 cells, expected 6 (one per column of the header)",
        f"{file}:10: 5 cells, expected 6 (one per column of the header)",
    ]


@pytest.mark.parametrize(
    ("text", "what"),
    [
        ("abc", "'abc' is not a number"),
        ("1_000", "'1_000' is not a number"),
        ("12kg", "'12kg' is not a number"),
        ("", "empty cell"),
        ("nan", "'nan' is not a finite number"),
        ("inf", "'inf' is not a finite number"),
        ("-Infinity", "'-Infinity' is not a finite number"),
    ],
)
def test_bad_cell_names_line_and_column(tiny: Path, text: str, what: str) -> None:
    edit_cell(tiny, "climb_ias", 17, "fuel_kg", text)
    assert first_problem(tiny) == f"{tiny / 'climb_ias.csv'}:17: column fuel_kg: {what}"


def test_bad_axis_cell(tiny: Path) -> None:
    edit_cell(tiny, "descent_mach", 5, "mach", "M.78")
    assert (
        first_problem(tiny) == f"{tiny / 'descent_mach.csv'}:5: column mach: 'M.78' is not a number"
    )


@pytest.mark.parametrize(
    ("table", "column"),
    [("climb_ias", "fuel_kg"), ("descent_ias", "distance_nm"), ("cruise_mach", "fuel_flow_kg_h")],
)
def test_negative_fuel_distance_or_fuel_flow(tiny: Path, table: str, column: str) -> None:
    edit_cell(tiny, table, 8, column, "-1.5")
    assert first_problem(tiny) == (
        f"{tiny / (table + '.csv')}:8: column {column}: -1.5 is negative "
        "(fuel, distance and fuel flow cannot be)"
    )


def test_a_negative_or_absurd_altitude_gain_is_refused(tiny: Path) -> None:
    # An acceleration "while climbing" that descends, or gains 1e7 ft, is no value a flight uses.
    for value, reason in (("-20", "-20 is negative"), ("1e7", "must be at most 10000")):
        edit_cell(tiny, "climb_accel", 8, "altitude_gain_ft", value)
        (problem,) = check_pdb(tiny)
        assert problem.startswith(f"{tiny / 'climb_accel.csv'}:8: column altitude_gain_ft: ")
        assert reason in problem


def combination(line: str, axes: tuple[str, ...]) -> str:
    return ", ".join(f"{a}={v}" for a, v in zip(axes, line.split(","), strict=False))


def test_duplicate_row_names_both_lines(tiny: Path) -> None:
    file = tiny / "climb_ias.csv"
    lines = read_lines(file)
    axes = TABLE_SPECS["climb_ias"].axes
    lost = combination(lines[20], axes)
    lines[20] = lines[5]  # line 21 now repeats line 6, and line 21's combination is lost
    write_lines(file, lines)
    assert check_pdb(tiny) == [
        f"{file}:21: duplicate row: {combination(lines[5], axes)} is also on line 6",
        f"{file}: hole in the grid: no row for {lost}",
    ]


def test_hole_names_the_missing_combination(tiny: Path) -> None:
    file = tiny / "climb_mach.csv"
    lines = read_lines(file)
    mach, weight, isa, alt = lines[12].split(",")[:4]
    del lines[12]
    write_lines(file, lines)
    assert first_problem(tiny) == (
        f"{file}: hole in the grid: no row for mach={mach}, weight_kg={weight}, "
        f"isa_dev_c={isa}, altitude_ft={alt}"
    )


def test_mistyped_axis_value_is_pointed_at(tiny: Path) -> None:
    edit_cell(tiny, "climb_ias", 9, "altitude_ft", "2001")
    problems = check_pdb(tiny)
    file = tiny / "climb_ias.csv"
    assert problems[0] == (
        f"{file}:9: column altitude_ft: 2001 is on only 1 row(s) (line 9), "
        "other values on up to 27; a typo?"
    )
    # 3x3x3x4 combinations now, for 81 rows: 27 holes, 20 of them listed.
    assert sum("hole in the grid" in p for p in problems) == 20
    assert problems[-1] == (
        f"{file}: ... and 7 more holes (27 of the grid's 108 combinations have no row)"
    )


def test_axis_with_a_single_value(tiny: Path) -> None:
    file = tiny / "climb_ias.csv"
    lines = read_lines(file)
    j = lines[HEADER_LINE - 1].split(",").index("isa_dev_c")
    kept = [line for line in lines[FIRST_ROW_LINE - 1 :] if line.split(",")[j] == "0"]
    write_lines(file, lines[: FIRST_ROW_LINE - 1] + kept)
    assert first_problem(tiny) == (
        f"{file}:2: column isa_dev_c: only one distinct value (0); an axis needs at least 2"
    )


# --- several problems at once ------------------------------------------------------------------


def test_check_pdb_of_a_valid_pdb_is_empty(tiny: Path) -> None:
    assert check_pdb(tiny) == []


def test_check_lists_every_problem_and_read_names_the_first(tiny: Path) -> None:
    edit_yaml(tiny, lambda d: d["limits"].update(vmo_kt="fast"))
    edit_cell(tiny, "climb_ias", 9, "distance_nm", "x")
    edit_cell(tiny, "climb_ias", 4, "fuel_kg", "-3")
    (tiny / "descent_ias.csv").unlink()
    problems = check_pdb(tiny)
    assert len(problems) == 4
    assert problems[0].startswith(f"{tiny / 'aircraft.yaml'}:")
    assert problems[1].startswith(f"{tiny / 'climb_ias.csv'}:4: column fuel_kg:")  # line order
    assert problems[2].startswith(f"{tiny / 'climb_ias.csv'}:9: column distance_nm:")
    assert problems[3].startswith(f"{tiny / 'descent_ias.csv'}: missing table file")
    assert first_problem(tiny) == (
        f"{problems[0]} (and 3 more problems; run `vnav pdb check {tiny}`)"
    )


def test_one_more_problem_is_singular(tiny: Path) -> None:
    edit_cell(tiny, "climb_ias", 9, "distance_nm", "x")
    edit_cell(tiny, "climb_ias", 10, "distance_nm", "y")
    assert first_problem(tiny).endswith(f"(and 1 more problem; run `vnav pdb check {tiny}`)")


def test_many_holes_are_counted_not_listed(tiny: Path) -> None:
    file = tiny / "climb_ias.csv"
    lines = read_lines(file)
    write_lines(file, lines[: FIRST_ROW_LINE - 1] + lines[FIRST_ROW_LINE - 1 :: 2])
    problems = check_pdb(tiny)
    holes = [p for p in problems if "hole in the grid" in p]
    assert len(holes) == 20
    assert (
        problems[-1]
        == f"{file}: ... and 20 more holes (40 of the grid's 81 combinations have no row)"
    )


def test_write_pdb_refuses_an_incomplete_set_of_tables(tmp_path: Path) -> None:
    tables = make_pdb_tables()
    del tables["cruise_mach"]
    with pytest.raises(PdbError, match="missing tables \\['cruise_mach'\\]"):
        write_pdb(tmp_path / "X", TINY_AIRCRAFT, tables)
    assert set(TABLE_SPECS) - set(tables) == {"cruise_mach"}


def test_entries_that_are_not_the_pdbs_are_left_alone(tmp_path: Path) -> None:
    """A README, a hidden file (.DS_Store) or a folder of sources beside the tables is not a
    file of the format to refuse: only what looks like a table or aircraft file misnamed is."""
    from vnav_cli.pdb.format import check_pdb

    folder = tmp_path / "E190"
    shutil.copytree(Path(__file__).parents[2] / "pdb" / "E190", folder)
    (folder / "README.md").write_text("built for a study\n", encoding="utf-8")
    (folder / ".DS_Store").write_bytes(b"\x00\x01")
    (folder / "sources").mkdir()
    assert check_pdb(folder) == []
    (folder / "holding.CSV").write_text("x\n", encoding="utf-8")
    (problem,) = check_pdb(folder)
    assert "holding.CSV: not a file of a PDB folder; did you mean 'holding.csv'?" in problem
