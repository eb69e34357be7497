"""Broken plans (tests/corpus/) and broken PDBs (made here from the shipped ones) through the CLI.

Every case must fail with a non-zero exit status, one line on stderr naming the place (file, and
line where there is one) and the reason, no traceback, and nothing on stdout.
"""

from __future__ import annotations

import gzip
import re
import shutil
from collections.abc import Callable
from pathlib import Path

import pytest
from click.testing import CliRunner

from tests.corpus_classes import class_of, corpus_files
from tests.pdbfactory import plain_copy
from vnav_cli.cli.main import cli
from vnav_cli.pdb import Table, check_pdb, read_pdb, write_pdb
from vnav_cli.pdb.format import ALLOWED_FILES

ROOT = Path(__file__).resolve().parents[2]
CORPUS = ROOT / "tests" / "corpus"
SHIPPED_E190 = ROOT / "pdb" / "E190"
GOOD = "aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 45000\n"

N = "is not a plain decimal number"
# Corpus file -> (line the message names, or None where there is no line; part of the reason).
PLAN_CASES: dict[str, tuple[int | None, str]] = {
    "absurd-altitude-1e6.yaml": (5, "cruise_altitude_ft: 1000000 is above the aircraft's max"),
    "absurd-altitude-minus-5000.yaml": (5, "cruise_altitude_ft: -5000 is below the minimum"),
    "absurd-cost-index-1e308.yaml": (5, "cost_index: 1e+308 is above the maximum 60000 kg/h"),
    "absurd-cost-index-negative.yaml": (5, "cost_index: -30 is below the minimum 0"),
    "absurd-ias-negative.yaml": (5, "climb_ias_kt: -250 is below the minimum 150 kt"),
    "absurd-isa-100.yaml": (5, "isa_dev_c: 100 is above the maximum 60 C"),
    "absurd-wind-component-400.yaml": (5, "wind.component_kt: -400 is below the minimum -300 kt"),
    "absurd-wind-direction-400.yaml": (5, "wind.from_deg: 400 is above the maximum 360 degrees"),
    "absurd-wind-levels-descending.yaml": (7, "wind[1].altitude_ft: 10000 is not above the"),
    "absurd-wind-stronger-than-aircraft.yaml": (None, "leaves no ground speed at a TAS of"),
    "wrong-type-wind-mixed-forms.yaml": (5, "wind: give either {component_kt}"),
    "wrong-type-wind-number.yaml": (5, "wind: expected {component_kt: -40}"),
    "wrong-type-wind-one-level.yaml": (5, "wind: a wind profile needs at least 2 altitudes"),
    "missing-wind-direction.yaml": (5, "wind.from_deg: missing; required: speed_kt, from_deg"),
    "nan-wind-component.yaml": (5, "wind.component_kt: nan is not a finite number"),
    "yaml11-wind-octal.yaml": (5, "wind.component_kt: '040' is not a plain decimal number"),
    "absurd-isa-profile-order.yaml": (7, "isa_dev_c[1].at_nm: 100 is not after"),
    "absurd-latitude.yaml": (3, "destination.lat: 91 is above the maximum 90"),
    "absurd-mach-0.yaml": (5, "cruise_mach: 0 is below the minimum 0.4"),
    "absurd-mach-3.yaml": (5, "cruise_mach: 3 is above the aircraft's MMO"),
    "absurd-route-too-short.yaml": (None, "is too short to climb from 2,000 ft and descend"),
    "absurd-same-place-antimeridian.yaml": (3, "destination: 45.0000,-180.0000 is the same place"),
    "absurd-same-place-pole.yaml": (3, "destination: 90.0000,120.0000 is the same place as"),
    "absurd-alternate-is-destination.yaml": (5, "alternate: 45.0000,-180.0000 is the destination"),
    "absurd-same-airports.yaml": (3, "destination: CYUL is the same place as origin"),
    "absurd-spacing-0.yaml": (5, "waypoint_spacing_nm: 0 is below the minimum 1 nm"),
    "absurd-step-descends.yaml": (7, "step_climbs[0].altitude_ft: 35000 is not above"),
    "absurd-step-outside-route.yaml": (6, "step_climbs[0].at_nm: 50000 is outside the route"),
    "absurd-tolerance-1e9.yaml": (5, "tolerance_nm: 1000000000 is above the maximum 50"),
    "absurd-weight-1e30.yaml": (4, "weight_kg: 1e+30 is above the aircraft's MTOW"),
    "absurd-weight-huge-int.yaml": (4, "is not a valid !!int"),
    "absurd-weight-negative.yaml": (4, "weight_kg: -45000 is below the aircraft's OEW"),
    "absurd-weight-zero.yaml": (4, "weight_kg: 0 is below the aircraft's OEW"),
    "aircraft-empty.yaml": (1, "aircraft: expected a PDB name such as E190, or a path, got empty"),
    # !!str is text, as '45000' is: it was read as the number 45000
    "wrong-type-str-tag-weight.yaml": (
        4,
        "weight_kg: expected a number from 27753 to 50300 kg, got text '45000'",
    ),
    "aircraft-path-missing.yaml": (1, "aircraft: tests/corpus/./no-such-pdb: no such PDB folder"),
    "alias-bomb.yaml": (1, "YAML anchors and aliases (&name, *name) are not allowed"),
    "alias-simple.yaml": (1, "YAML anchors and aliases (&name, *name) are not allowed"),
    "beyond-pdb-grid-hot-day.yaml": (5, "isa_dev_c: 45 is outside the PDB's climb_ias grid"),
    "binary-garbage.yaml": (1, "not UTF-8 text (byte 1)"),
    "binary-tag.yaml": (5, "unsupported YAML tag !!binary"),
    "control-character.yaml": (5, "malformed YAML: character #x0007 is not allowed"),
    "custom-tag.yaml": (5, "unsupported YAML tag !fast"),
    "deep-nesting.yaml": (5, "malformed YAML: nested too deeply"),
    "duplicate-key.yaml": (6, "cruise_mach: duplicate key (first given at line 5)"),
    "duplicate-key-nested.yaml": (3, "destination.lat: duplicate key (first given at line 3)"),
    "empty.yaml": (1, "empty flight plan; required: aircraft, origin"),
    "huge-via-list.yaml": (5, "a list of more than 1,000 items, the most vnav reads in a"),
    "ignored-alternate-with-weight.yaml": (5, "alternate: only a fuel plan uses it, and this"),
    "ignored-reserves-with-weight.yaml": (5, "reserves: only a fuel plan uses it, and this plan"),
    "ignored-taxi-with-weight.yaml": (5, "taxi_kg: only a fuel plan uses it, and this plan"),
    "inf-altitude.yaml": (5, "cruise_altitude_ft: inf is not a finite number"),
    "inf-step-at-nm.yaml": (6, "step_climbs[0].at_nm: inf is not a finite number"),
    "latin-1.yaml": (5, "not UTF-8 text"),
    "malformed-colon.yaml": (5, "malformed YAML: mapping values are not allowed here"),
    "malformed-flow.yaml": (3, "malformed YAML: expected ',' or ']'"),
    "malformed-indent.yaml": (6, "malformed YAML: mapping values are not allowed here"),
    "malformed-tab.yaml": (5, "malformed YAML: found character '\\t' that cannot start"),
    "minus-inf-isa.yaml": (5, "isa_dev_c: -inf is not a finite number"),
    "missing-aircraft.yaml": (1, "aircraft: missing; required"),
    "missing-lon.yaml": (3, "destination.lon: missing; required: lat, lon"),
    "missing-step-at-nm.yaml": (6, "step_climbs[0].at_nm: missing"),
    "missing-weight.yaml": (1, "weight_kg: missing; required"),
    "nan-mach.yaml": (5, "cruise_mach: nan is not a finite number"),
    "nan-weight.yaml": (4, "weight_kg: nan is not a finite number"),
    "nul-character.yaml": (5, "malformed YAML: character #x0000 is not allowed"),
    "only-comments.yaml": (1, "empty flight plan"),
    "only-spaces.yaml": (1, "empty flight plan"),
    "python-tag.yaml": (5, "unsupported YAML tag !!python/object/apply:os.system"),
    "top-level-list.yaml": (1, "expected a mapping of keys to values"),
    "top-level-text.yaml": (1, "expected a mapping of keys to values"),
    "two-documents.yaml": (5, "but found another document"),
    "unknown-aircraft.yaml": (1, "aircraft: unknown aircraft 'B999'; available: A20N, A319, A320"),
    "unknown-airport.yaml": (3, "destination: unknown airport 'ZZZZ'"),
    "unknown-key-nested.yaml": (6, "unknown key 'altitude'; did you mean 'altitude_ft'?"),
    "unknown-key-unprintable.yaml": (5, "bad\\nkey: unknown key 'bad\\nkey'"),
    "unknown-key.yaml": (5, "cruise_alt: unknown key 'cruise_alt'; did you mean"),
    "utf-16.yaml": (1, "not UTF-8 text (byte 0); it is UTF-16 text (its byte-order mark says so)"),
    "wrong-type-aircraft-list.yaml": (1, "aircraft: expected a PDB name such as E190"),
    "wrong-type-aircraft-number.yaml": (1, "aircraft: expected a PDB name such as E190"),
    "wrong-type-date-name.yaml": (6, "cruise_mach: expected a number from 0.4 to 0.82, got text"),
    "wrong-type-isa-text.yaml": (5, "isa_dev_c: expected a number from -60 to 60 C"),
    "wrong-type-key-number.yaml": (5, "1: a key must be a name such as cruise_mach"),
    "wrong-type-origin-number.yaml": (2, "origin: expected an ICAO or IATA airport code"),
    "wrong-type-step-climbs.yaml": (5, "step_climbs: expected a list of {at_nm, altitude_ft}"),
    "wrong-type-via.yaml": (5, "via: expected a list of points"),
    "wrong-type-weight-bool.yaml": (4, "weight_kg: expected a number from 27753 to 50300 kg"),
    "wrong-type-weight-list.yaml": (4, "got a list"),
    "wrong-type-weight-null.yaml": (4, "got no value (null)"),
    "wrong-type-weight-text.yaml": (4, "got text '45000'"),
    "yaml11-binary-isa.yaml": (
        5,
        f"isa_dev_c: '0b101' {N} (YAML 1.1 reads it as 5)",
    ),
    "yaml11-hex-mach.yaml": (
        5,
        f"cruise_mach: '0x1' {N} (YAML 1.1 reads it as 1)",
    ),
    "yaml11-leading-zero-not-octal.yaml": (4, f"weight_kg: '089000' {N}"),
    "yaml11-octal-altitude.yaml": (
        5,
        f"cruise_altitude_ft: '031000' {N} (YAML 1.1 reads it as 12800)",
    ),
    "yaml11-octal-step-at-nm.yaml": (
        6,
        f"step_climbs[0].at_nm: '0250' {N} (YAML 1.1 reads it as 168)",
    ),
    "yaml11-octal-weight.yaml": (
        4,
        f"weight_kg: '0130000' {N} (YAML 1.1 reads it as 45056)",
    ),
    "yaml11-sexagesimal-cost-index.yaml": (
        5,
        f"cost_index: '1:30' {N} (YAML 1.1 reads it as 90)",
    ),
    "yaml11-underscore-weight.yaml": (
        4,
        f"weight_kg: '45_000' {N} (YAML 1.1 reads it as 45000)",
    ),
    "zero-bytes.yaml": (1, "malformed YAML: character #x0000 is not allowed"),
}
# Baselines for `vnav check flightplans/e190-cyul-cyvr-4.yaml --baseline FILE`: (line, reason).
BASELINE_CASES: dict[str, tuple[int | None, str]] = {
    "duplicate-plan-key.json": (3, "e190-cyul-cyvr-4.yaml: duplicate key; give each key once"),
    "duplicate-plan-key.yml": (24, "plans.e190-cyul-cyvr-4.yaml: duplicate key (first given at"),
    "yaml11-octal-figure.yml": (19, f"totals.distance_nm: '01993' {N}"),
    # Value errors name the line, as a plan's do; a phase name or a figure no flight can have
    # is a bad baseline (status 2), not a phase that moved (status 1).
    "wrong-type-figure.yml": (19, "totals.distance_nm: expected a finite number"),
    "minus-inf-toc.yml": (22, "totals.toc_nm: expected a finite number"),
    "unknown-phase.yml": (
        12,
        "phases[4].phase: unknown phase 'cruize'; did you mean 'cruise'? (the phases: "
        "climb_ias_250, acceleration, climb_ias, climb_mach, cruise, step_climb,",
    ),
    "unknown-phase-no-hint.yml": (16, "phases[8].phase: unknown phase 'holding' (the phases: "),
    "absurd-negative-fuel.yml": (
        8,
        "phases[0].fuel_kg: -249.86 is below 0; allowed: a number from 0 to 1,000,000,000 (a fuel",
    ),
    "absurd-negative-time.yml": (21, "totals.time_min: -274.152 is below 0; allowed: a number"),
    "absurd-negative-distance.yml": (12, "phases[4].distance_nm: -1711.51 is below 0; allowed"),
}
# Route files for `vnav batch FILE`: (line, reason) of the one-line error, or, for a file whose
# routes are read (CSV), of its first error row.
ROUTE_CASES: dict[str, tuple[int, str]] = {
    "duplicate-key.yaml": (5, "weight_kg: duplicate key (first given at line 4)"),
    "huge-via.yaml": (5, "a list of more than 1,000 items, the most vnav reads in a route file"),
    "octal-weight-cell.csv": (
        2,
        f"weight_kg: '045000' {N} (YAML 1.1 reads it as 18944)",
    ),
    "octal-weight.yaml": (
        1,
        f"weight_kg: '045000' {N} (YAML 1.1 reads it as 18944)",
    ),
}


def run(args: list[str], stdin: bytes | None = None) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, args, input=stdin)
    return result.exit_code, result.stdout, result.stderr


def assert_one_line_error(
    code: int, out: str, err: str, prefix: str, reason: str, status: int = 2
) -> str:
    """The failure shape every bad input must have (status 2; 1 for an output that could not
    be written); returns the message."""
    assert code == status, (code, out, err)
    assert out == ""
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"Error: {prefix}"), (lines[0], prefix)
    assert reason in lines[0], (lines[0], reason)
    return lines[0]


def test_every_corpus_file_has_an_expectation_and_a_class() -> None:
    expected = [
        *PLAN_CASES,
        *(f"baselines/{name}" for name in BASELINE_CASES),
        *(f"routes/{name}" for name in ROUTE_CASES),
    ]
    assert corpus_files() == sorted(expected)
    assert [name for name in corpus_files() if class_of(name) is None] == []


@pytest.mark.parametrize("name", sorted(BASELINE_CASES))
def test_a_broken_baseline_fails_with_one_line(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    path = f"tests/corpus/baselines/{name}"
    line, reason = BASELINE_CASES[name]
    code, out, err = run(["check", "flightplans/e190-cyul-cyvr-4.yaml", "--baseline", path])
    where = f"{path}:{line}: " if line is not None else f"{path}: "
    assert_one_line_error(code, out, err, where, reason)


@pytest.mark.parametrize("name", sorted(ROUTE_CASES))
def test_a_broken_route_file_fails_naming_the_line(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(ROOT)
    path = f"tests/corpus/routes/{name}"
    line, reason = ROUTE_CASES[name]
    code, out, err = run(["batch", path, "--jobs", "1", "--quiet"])
    if name.endswith(".csv"):  # its routes are read: the route is an error row
        assert code == 1 and "Traceback" not in err
        assert f"row 1: {path}:{line}: {reason}" in err, err
        assert f"{path}:{line}: {reason}" in out
    else:
        assert_one_line_error(code, out, err, f"{path}:{line}: ", reason)


@pytest.mark.parametrize("name", sorted(PLAN_CASES))
@pytest.mark.parametrize("command", ["cost", "check"])
def test_a_broken_plan_fails_with_one_line(
    name: str, command: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(ROOT)  # so that the messages name tests/corpus/... as given
    path = f"tests/corpus/{name}"
    line, reason = PLAN_CASES[name]
    args = [command, path]
    if command == "check":
        args += ["--baseline", str(tmp_path / "baseline.yaml"), "--update"]
    code, out, err = run(args)
    where = f"{path}:{line}: " if line is not None else f"{path}: "
    assert_one_line_error(code, out, err, where, reason)
    assert not (tmp_path / "baseline.yaml").exists()


@pytest.mark.parametrize("via_stdin", [False, True])
def test_a_plan_over_one_mebibyte_is_refused_unread(tmp_path: Path, via_stdin: bool) -> None:
    data = (GOOD + "# padding\n" * 120_000).encode()
    assert len(data) > 1 << 20
    if via_stdin:
        code, out, err = run(["cost", "-"], stdin=data)
        assert_one_line_error(code, out, err, "<stdin>: ", "larger than 1 MiB")
    else:
        path = tmp_path / "huge.yaml"
        path.write_bytes(data)
        code, out, err = run(["cost", str(path)])
        assert_one_line_error(code, out, err, f"{path}: ", "larger than 1 MiB")


def test_a_missing_plan_a_folder_and_an_unwritable_output(tmp_path: Path) -> None:
    code, out, err = run(["cost", str(tmp_path / "none.yaml")])
    assert_one_line_error(code, out, err, f"{tmp_path / 'none.yaml'}: ", "no such flight plan")
    code, out, err = run(["cost", str(tmp_path)])
    assert_one_line_error(code, out, err, f"{tmp_path}: ", "a folder, not a flight plan file")
    plan = tmp_path / "plan.yaml"
    plan.write_text(GOOD)
    target = tmp_path / "no-such-dir" / "out.json"
    code, out, err = run(["cost", str(plan), "-o", str(target)])
    assert code == 2 and out == "" and "Traceback" not in err, (code, out, err)
    assert f"{target}: its folder {target.parent} does not exist" in err.splitlines()[-1]


# --- broken PDBs ----------------------------------------------------------------------------------

Edit = Callable[[Path], None]


def _lines(folder: Path, name: str) -> list[str]:
    return (folder / name).read_text(encoding="utf-8").split("\n")


def edit_line(name: str, number: int, change: Callable[[str], str | None]) -> Edit:
    """Replace line `number` (1-based) of a file by change(line); None deletes it."""

    def edit(folder: Path) -> None:
        lines = _lines(folder, name)
        new = change(lines[number - 1])
        lines[number - 1 : number] = [] if new is None else [new]
        _write(folder / name, "\n".join(lines))

    return edit


def set_cell(name: str, number: int, column: int, value: str) -> Edit:
    def change(line: str) -> str:
        cells = line.split(",")
        cells[column] = value
        return ",".join(cells)

    return edit_line(name, number, change)


def write(name: str, content: str | bytes) -> Edit:
    def edit(folder: Path) -> None:
        _write(folder / name, content)

    return edit


def yaml_replace(old: str, new: str) -> Edit:
    def edit(folder: Path) -> None:
        text = (folder / "aircraft.yaml").read_text(encoding="utf-8")
        assert old in text
        _write(folder / "aircraft.yaml", text.replace(old, new, 1))

    return edit


def remove(name: str) -> Edit:
    return lambda folder: (folder / name).unlink()


def replace_all(name: str, old: str, new: str) -> Edit:
    def edit(folder: Path) -> None:
        text = (folder / name).read_text(encoding="utf-8")
        assert old in text
        _write(folder / name, text.replace(old, new))

    return edit


def noisy_column(name: str, column: int) -> Edit:
    """Float noise on every row of one axis column, as a spreadsheet export can leave it."""

    def edit(folder: Path) -> None:
        lines = _lines(folder, name)
        for i in range(2, len(lines)):
            cells = lines[i].split(",")
            if len(cells) > column:
                cells[column] = repr(float(cells[column]) * (1 + 1e-13 * i))
                lines[i] = ",".join(cells)
        _write(folder / name, "\n".join(lines))

    return edit


def link_to(name: str, target: str) -> Edit:
    def edit(folder: Path) -> None:
        (folder / name).unlink()
        (folder / name).symlink_to(target)

    return edit


def sparse(name: str, size: int) -> Edit:
    def edit(folder: Path) -> None:
        (folder / name).unlink()
        with (folder / name).open("wb") as stream:
            stream.truncate(size)

    return edit


def rename(name: str, new: str) -> Edit:
    def edit(folder: Path) -> None:
        (folder / name).rename(folder / new)

    return edit


def make_folder(name: str) -> Edit:
    return lambda folder: (folder / name).mkdir()


def gzip_file(name: str) -> Edit:
    """Replace table file `name` by its gzip-compressed form, name.gz."""

    def edit(folder: Path) -> None:
        plain = folder / name
        (folder / f"{name}.gz").write_bytes(gzip.compress(plain.read_bytes()))
        plain.unlink()

    return edit


def then(*edits: Edit) -> Edit:
    def edit(folder: Path) -> None:
        for one in edits:
            one(folder)

    return edit


def prefix_cell(name: str, number: int, column: int, prefix: str) -> Edit:
    def change(line: str) -> str:
        cells = line.split(",")
        cells[column] = prefix + cells[column]
        return ",".join(cells)

    return edit_line(name, number, change)


def make_dir(name: str) -> Edit:
    def edit(folder: Path) -> None:
        (folder / name).unlink()
        (folder / name).mkdir()

    return edit


def _write(path: Path, content: str | bytes) -> None:
    path.unlink(missing_ok=True)
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")


BOMB = 'a: &a ["x","x","x","x","x","x","x","x","x"]\n' + "".join(
    f"{c}: &{c} [{','.join(['*' + p] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi", strict=True)
)
# Case -> (what to break, the file the first message names, its line, part of the reason). The
# line is a number, None where there is none, or the text that starts the line in the broken file.
PDB_CASES: dict[str, tuple[Edit, str, int | str | None, str]] = {
    "negative-weight-axis": (
        replace_all("climb_ias.csv", ",27753,", ",-27753,"),
        "climb_ias.csv",
        3,
        "column weight_kg: -27753 is not a value a flight can use (weight_kg must be above 0)",
    ),
    "absurd-altitude-gain": (
        set_cell("climb_accel.csv", 3, -1, "1e7"),
        "climb_accel.csv",
        3,
        "altitude_gain_ft: 10000000 is not a value a flight can use (altitude_gain_ft must be at",
    ),
    "number-too-small": (  # (read as 0 by np.loadtxt: found by a review)
        set_cell("cruise_mach.csv", 4, -1, "1e-400"),
        "cruise_mach.csv",
        4,
        "column fuel_flow_kg_h: '1e-400' is smaller than any number vnav can hold",
    ),
    "number-too-small-by-zeros": (  # (1e-350 written with 250 zeros: a review found it read)
        set_cell("cruise_mach.csv", 4, -1, "0." + "0" * 250 + "1e-99"),
        "cruise_mach.csv",
        4,
        "000000000000000000001e-99' is smaller than any number vnav can hold",
    ),
    "negative-altitude-gain": (
        set_cell("climb_accel.csv", 4, -1, "-300"),
        "climb_accel.csv",
        4,
        "column altitude_gain_ft: -300 is negative",
    ),
    "float-noise-axis": (
        set_cell("climb_ias.csv", 5, 0, "220.0000000001"),
        "climb_ias.csv",
        5,
        "column ias_kt: 220.0000000001 and 220.0 differ only by float noise",
    ),
    "full-noise": (
        noisy_column("climb_mach.csv", 1),
        "climb_mach.csv",
        None,
        "differ only by float noise; write each grid value the same way",
    ),
    "link-out": (
        link_to("climb_ias.csv", "/etc/passwd"),
        "climb_ias.csv",
        None,
        "a symbolic link to a file outside the PDB folder",
    ),
    "long-header": (
        write("climb_ias.csv", "root:x:0:0:root:/root:/bin/bash:" * 20 + "\n1\n"),
        "climb_ias.csv",
        1,
        "unknown column 'root:x:0:0:root:/root:/bin/...:x:0:0:root:/root:/bin/bash:' (known",
    ),
    "aircraft-yaml-duplicate-key": (
        yaml_replace("name: E190", "name: E190\nname: B738"),
        "aircraft.yaml",
        "name: B738",
        "name: duplicate key (first given at line",
    ),
    "lto-fuel-beyond-capacity": (  # (found by a hostile-input review: it was valid)
        yaml_replace("  - 199.17\n", "  - 20000\n"),
        "aircraft.yaml",
        "takeoff_fuel_kg:",
        "lto.takeoff_fuel_kg: 20000 kg is not below the aircraft's fuel capacity "
        "(limits.fuel_capacity_kg), 12680 kg",
    ),
    "default-misspelt-key": (
        yaml_replace("descent_mach: 0.78", "decent_mach: 0.78"),
        "aircraft.yaml",
        "decent_mach:",
        "defaults: unknown key 'decent_mach'; did you mean 'descent_mach'?",
    ),
    "limit-octal": (
        yaml_replace("vmo_kt: 320.0", "vmo_kt: 0320"),
        "aircraft.yaml",
        "vmo_kt:",
        "limits.vmo_kt: '0320' is not a plain decimal number (YAML 1.1 reads it as 208)",
    ),
    "hole": (edit_line("climb_ias.csv", 10, lambda _: None), "climb_ias.csv", None, "hole in the"),
    "duplicate-row": (
        edit_line("climb_ias.csv", 10, lambda line: f"{line}\n{line}"),
        "climb_ias.csv",
        11,
        "is also on line 10",
    ),
    "non-numeric-cell": (
        set_cell("climb_ias.csv", 10, 0, "abc"),
        "climb_ias.csv",
        10,
        "column ias_kt: 'abc' is not",
    ),
    "full-non-numeric-cell": (
        set_cell("climb_mach.csv", 5000, 2, "warm"),
        "climb_mach.csv",
        5000,
        "'warm' is not a",
    ),
    "thousands-separator": (
        set_cell("climb_ias.csv", 10, 1, "27_753"),
        "climb_ias.csv",
        10,
        "'27_753' is not a number",
    ),
    "empty-cell": (set_cell("climb_ias.csv", 10, 4, ""), "climb_ias.csv", 10, "empty cell"),
    # A leading zero is not a plain decimal number (the plans' rule; YAML 1.1 reads 0220 as
    # octal): np.loadtxt read it as the number it looks like.
    "leading-zero-cell": (
        set_cell("climb_ias.csv", 10, 4, "016.0676"),
        "climb_ias.csv",
        10,
        "column fuel_kg: '016.0676' is not a plain decimal number (a leading zero); write 16.0676",
    ),
    "leading-zero-axis-cell": (
        set_cell("climb_ias.csv", 3, 0, "0220"),
        "climb_ias.csv",
        3,
        "column ias_kt: '0220' is not a plain decimal number (a leading zero); write 220",
    ),
    "leading-zero-negative-cell": (
        set_cell("descent_ias.csv", 4, 2, " -010"),
        "descent_ias.csv",
        4,
        "column isa_dev_c: '-010' is not a plain decimal number (a leading zero); write -10",
    ),
    "leading-zero-gzipped-cell": (
        then(set_cell("cruise_mach.csv", 7, 4, "00"), gzip_file("cruise_mach.csv")),
        "cruise_mach.csv.gz",
        7,
        "column fuel_flow_kg_h: '00' is not a plain decimal number (a leading zero); write 0",
    ),
    "full-leading-zero-cell": (
        prefix_cell("climb_mach.csv", 4000, 1, "0"),
        "climb_mach.csv",
        4000,
        "is not a plain decimal number (a leading zero); write ",
    ),
    # Only the files of the format: a misspelt table was left out without a word.
    "misspelt-optional-table": (
        rename("holding.csv", "holdng.csv"),
        "holdng.csv",
        None,
        "not a file of a PDB folder; did you mean 'holding.csv'? (allowed: aircraft.yaml and "
        "TABLE.csv or TABLE.csv.gz for the tables climb_ias, climb_accel, climb_mach, "
        "cruise_mach, descent_mach, descent_decel, descent_ias, holding (optional))",
    ),
    "misspelt-gzipped-table": (
        then(gzip_file("holding.csv"), rename("holding.csv.gz", "holding.cvs.gz")),
        "holding.cvs.gz",
        None,
        "not a file of a PDB folder; did you mean 'holding.csv.gz'?",
    ),
    "misspelt-table": (
        rename("climb_mach.csv", "climb_mach.CSV"),
        "climb_mach.CSV",
        None,
        "not a file of a PDB folder; did you mean 'climb_mach.csv'?",
    ),
    "stray-table": (write("notes.csv", "by hand\n"), "notes.csv", None, "PDB folder (allowed"),
    "misnamed-aircraft-file": (
        rename("aircraft.yaml", "aircraft.yml"),
        "aircraft.yml",
        None,
        "not a file of a PDB folder; did you mean 'aircraft.yaml'?",
    ),
    "folder-named-as-a-table": (
        make_folder("holding"),
        "holding",
        None,
        "not a file of a PDB folder; did you mean 'holding.csv'?",
    ),
    "nan-cell": (
        set_cell("cruise_mach.csv", 7, 4, "nan"),
        "cruise_mach.csv",
        7,
        "'nan' is not a finite",
    ),
    "inf-cell": (
        set_cell("climb_ias.csv", 12, 5, "-inf"),
        "climb_ias.csv",
        12,
        "'-inf' is not a finite",
    ),
    "nan-axis-cell": (
        set_cell("climb_ias.csv", 12, 3, "NaN"),
        "climb_ias.csv",
        12,
        "'NaN' is not a finite",
    ),
    "negative-fuel": (
        set_cell("descent_ias.csv", 3, 4, "-1.5"),
        "descent_ias.csv",
        3,
        "-1.5 is negative",
    ),
    "short-row": (
        edit_line("climb_mach.csv", 5, lambda line: line.rsplit(",", 1)[0]),
        "climb_mach.csv",
        5,
        "5 cells, expected 6",
    ),
    "unknown-column": (
        edit_line("climb_ias.csv", 2, lambda line: line.replace("fuel_kg", "fuel_lb")),
        "climb_ias.csv",
        2,
        "unknown column 'fuel_lb'; did you mean 'fuel_kg'?",
    ),
    "header-only": (
        write("climb_ias.csv", "ias_kt,weight_kg,isa_dev_c,altitude_ft,fuel_kg,distance_nm\n"),
        "climb_ias.csv",
        1,
        "no data rows after the header",
    ),
    "empty-table": (write("descent_decel.csv", ""), "descent_decel.csv", 1, "empty file"),
    "missing-table": (remove("cruise_mach.csv"), "cruise_mach.csv", None, "missing table file"),
    "binary-table": (
        write("climb_accel.csv", bytes(range(128, 256)) * 8),
        "climb_accel.csv",
        1,
        "not UTF-8",
    ),
    "table-over-64-mib": (
        sparse("climb_ias.csv", (64 << 20) + 1),
        "climb_ias.csv",
        None,
        "larger than 64 MiB",
    ),
    "table-is-a-folder": (make_dir("climb_ias.csv"), "climb_ias.csv", None, "not a regular file"),
    "wrong-format-version": (
        yaml_replace("vnav-pdb/1", "vnav-pdb/2"),
        "aircraft.yaml",
        1,
        "unsupported format",
    ),
    "format-not-text": (
        yaml_replace("vnav-pdb/1", "[1, 2]"),
        "aircraft.yaml",
        1,
        "unsupported format [1, 2]",
    ),
    "missing-format": (
        yaml_replace("format: vnav-pdb/1\n", ""),
        "aircraft.yaml",
        1,
        "missing key 'format'",
    ),
    "aircraft-yaml-malformed": (
        yaml_replace("name: E190", "name: [E190"),
        "aircraft.yaml",
        "description:",
        "not valid YAML",
    ),
    "aircraft-yaml-alias-bomb": (
        yaml_replace("build:\n", BOMB + "build:\n"),
        "aircraft.yaml",
        "a: &a",
        "anchors and aliases",
    ),
    "aircraft-yaml-deep": (
        write("aircraft.yaml", "format: " + "[" * 5000 + "]" * 5000 + "\n"),
        "aircraft.yaml",
        1,
        "nested too deeply",
    ),
    "aircraft-yaml-python-tag": (
        yaml_replace("name: E190", "name: !!python/object/apply:os.system [echo owned]"),
        "aircraft.yaml",
        "name:",
        "unsupported YAML tag !!python/object/apply:os.system",
    ),
    "aircraft-yaml-binary": (
        write("aircraft.yaml", b"format: \xff\xfe\n"),
        "aircraft.yaml",
        1,
        "not UTF-8 text",
    ),
    "aircraft-yaml-empty": (write("aircraft.yaml", ""), "aircraft.yaml", 1, "got nothing"),
    "aircraft-yaml-list": (
        write("aircraft.yaml", "- format\n- name\n"),
        "aircraft.yaml",
        1,
        "got a list",
    ),
    "aircraft-yaml-over-1-mib": (
        yaml_replace("name: E190\n", "name: E190\n" + "# padding\n" * 110_000),
        "aircraft.yaml",
        None,
        "larger than 1 MiB",
    ),
    "aircraft-yaml-missing": (remove("aircraft.yaml"), "aircraft.yaml", None, "missing"),
    "limit-not-a-number": (
        yaml_replace("mmo: 0.82", "mmo: fast"),
        "aircraft.yaml",
        "mmo:",
        "limits.mmo: 'fast' is not",
    ),
    "limit-nan": (
        yaml_replace("mtow_kg: 50300.0", "mtow_kg: .nan"),
        "aircraft.yaml",
        "mtow_kg:",
        "nan is not a",
    ),
    "limit-negative": (
        yaml_replace("vmo_kt: 320.0", "vmo_kt: -320"),
        "aircraft.yaml",
        "vmo_kt:",
        "must be positive",
    ),
    "limit-mmo-supersonic": (  # (passed, and the plans flew the subsonic relations at M2.5)
        yaml_replace("mmo: 0.82", "mmo: 2.5"),
        "aircraft.yaml",
        "mmo:",
        "limits.mmo: 2.5 is not below 1",
    ),
    "limit-oew-above-mtow": (
        yaml_replace("oew_kg: 27753.0", "oew_kg: 60000"),
        "aircraft.yaml",
        "oew_kg:",
        "is not below",
    ),
    "limit-huge-text": (
        yaml_replace("mmo: 0.82", "mmo: " + "9x" * 5000),
        "aircraft.yaml",
        "mmo:",
        "9...9x9x",
    ),
    "default-infinite": (
        yaml_replace("cruise_mach: 0.78", "cruise_mach: .inf"),
        "aircraft.yaml",
        "cruise_mach:",
        "inf is not",
    ),
    "unknown-key": (
        yaml_replace("license:", "licence:"),
        "aircraft.yaml",
        "licence:",
        "did you mean 'license'?",
    ),
    "missing-limits": (
        yaml_replace("limits:", "limitz:"),
        "aircraft.yaml",
        1,
        "missing key 'limits'",
    ),
}


@pytest.fixture(scope="module")
def pdb_cases(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """One broken copy of the shipped E190 per case, on the first 3 values of each axis so that
    each reads fast; the full-* cases break a copy of the full PDB."""
    root = tmp_path_factory.mktemp("broken-pdbs")
    shipped = read_pdb(SHIPPED_E190)
    small = root / "small" / "E190"
    tables = {}
    for name, table in shipped.tables().items():
        cut = tuple(slice(0, 3) for _ in table.axes)
        grids = tuple(g[:3] for g in table.grids)
        values = {o: v[cut] for o, v in table.values.items()}
        tables[name] = Table(name, table.axes, grids, table.outputs, values)
    assert shipped.holding is not None
    tables["holding"] = shipped.holding  # (small already: 2 axes)
    write_pdb(small, {"name": "E190", "limits": {}}, tables)
    # (the shipped aircraft.yaml, with max_altitude_ft and the default cruise altitude at the
    # cut cruise table's top, which vnav pdb check asks)
    top_ft = max(tables["cruise_mach"].grids[tables["cruise_mach"].axes.index("altitude_ft")])
    text = (SHIPPED_E190 / "aircraft.yaml").read_text(encoding="utf-8")
    for key in ("max_altitude_ft: 41000.0", "cruise_altitude_ft: 36000.0"):
        text = text.replace(f"  {key}\n", f"  {key.split()[0]} {top_ft:.1f}\n")
    (small / "aircraft.yaml").write_text(text, encoding="utf-8")
    assert check_pdb(small) == []
    out = {}
    for case, (edit, *_rest) in PDB_CASES.items():
        folder = root / case / "E190"
        if case.startswith("full-"):
            plain_copy(SHIPPED_E190, folder)
        else:
            shutil.copytree(small, folder)
        edit(folder)
        (root / case / "plan.yaml").write_text(GOOD.replace("E190", "./E190", 1))
        out[case] = folder
    return out


def _where(folder: Path, file: str, line: int | str | None) -> str:
    place = folder / file
    if isinstance(line, str):
        text = place.read_text(encoding="utf-8").split("\n")
        line = next(i for i, t in enumerate(text, 1) if t.lstrip().startswith(line))
    return f"{place}:{line}:" if line is not None else f"{place}:"


@pytest.mark.parametrize("case", sorted(PDB_CASES))
def test_pdb_check_lists_the_problems_of_a_broken_pdb(
    case: str, pdb_cases: dict[str, Path]
) -> None:
    folder = pdb_cases[case]
    _edit, file, line, reason = PDB_CASES[case]
    code, out, err = run(["pdb", "check", str(folder)])
    assert code == 2 and out == "" and "Traceback" not in err, (code, out, err)
    # pdb check lists every problem, then counts them: here each problem names a file of the PDB.
    # (a line '... and N more problems in its rows' stands for N)
    *problems, summary = err.splitlines()
    more = [re.search(r": \.\.\. and (\d+) more ", p) for p in problems]
    count = sum(int(m[1]) if m else 1 for m in more)
    assert problems and summary == f"{folder}: {count} problem(s)"
    assert problems[0].startswith(_where(folder, file, line)), problems[0]
    assert reason in problems[0], problems[0]
    assert all(p.startswith(f"{folder}/") for p in problems), problems


@pytest.mark.parametrize("case", sorted(PDB_CASES))
def test_a_plan_on_a_broken_pdb_fails_with_one_line(case: str, pdb_cases: dict[str, Path]) -> None:
    folder = pdb_cases[case]
    _edit, file, line, reason = PDB_CASES[case]
    plan = folder.parent / "plan.yaml"
    code, out, err = run(["cost", str(plan)])
    message = assert_one_line_error(code, out, err, f"{plan}:1: aircraft: ", reason)
    assert _where(folder.resolve(), file, line) in message
    # Short whatever the file holds: at most an excerpt of a cell (paths and the fixed list of
    # the files allowed aside).
    short = message.replace(str(folder.parent.resolve()), "").replace(str(folder.parent), "")
    assert len(short.replace(ALLOWED_FILES, "")) < 300, message
