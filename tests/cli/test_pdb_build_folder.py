"""`vnav pdb build --only fuel-planning` writes into its own aircraft's valid PDB folder only,
keeping the holding table's compression form; `vnav pdb check` flags the fuel-planning weights
outside OEW..MTOW and a max_altitude_ft above the cruise table. Every test works on copies of
the shipped PDBs in tmp_path."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from tests.pdbfactory import plain_copy
from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]


def run(*args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, list(args))
    return result.exit_code, result.stdout, result.stderr


def snapshot(folder: Path) -> dict[str, bytes]:
    """Every file of a folder and its bytes: what a refused build must leave as it was."""
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def only_fuel_planning(aircraft: str, folder: Path, *more: str) -> tuple[int, str, str]:
    return run(
        "pdb", "build", "--aircraft", aircraft, "-o", str(folder), "--only", "fuel-planning", *more
    )


def assert_refused(code: int, out: str, err: str, *parts: str) -> None:
    assert code == 2, (code, out, err)
    assert out == "" and "Traceback" not in err
    assert err.count("\n") == 1 and err.startswith("Error: -o/--output: "), err
    for part in parts:
        assert part in err, err


# --- --only fuel-planning: whose folder -----------------------------------------------------------


@pytest.mark.needs_extra("model")
def test_only_refuses_the_folder_of_another_aircraft(tmp_path: Path) -> None:
    """An A320's figures were written into a copy of the E190's folder, silently."""
    folder = tmp_path / "my-e190"
    shutil.copytree(ROOT / "pdb" / "E190", folder)
    before = snapshot(folder)
    code, out, err = only_fuel_planning("A320", folder)
    assert_refused(code, out, err, str(folder), "holds the E190", "A320", "--aircraft")
    assert snapshot(folder) == before


@pytest.mark.needs_extra("model")
def test_only_refuses_a_folder_named_as_another_type(tmp_path: Path) -> None:
    """A copy of the A320 in a folder named E190: plans name it E190, so the A320's figures
    do not go in either."""
    folder = tmp_path / "E190"
    shutil.copytree(ROOT / "pdb" / "A320", folder)
    before = snapshot(folder)
    code, out, err = only_fuel_planning("A320", folder)
    assert_refused(code, out, err, str(folder), "is named E190", "--aircraft")
    assert snapshot(folder) == before


@pytest.mark.needs_extra("model")
def test_only_takes_the_aircraft_case_insensitively_and_any_folder_name(tmp_path: Path) -> None:
    folder = tmp_path / "a320-study"
    shutil.copytree(ROOT / "pdb" / "A320", folder)
    code, _out, err = only_fuel_planning("a320", folder, "--gzip")
    assert code == 0, err
    assert snapshot(folder) == snapshot(ROOT / "pdb" / "A320")  # the builder's figures


@pytest.mark.needs_extra("model")
@pytest.mark.parametrize(
    ("damage", "says"),
    [
        (lambda f: (f / "cruise_mach.csv").unlink(), "cruise_mach.csv: missing table file"),
        (
            lambda f: (f / "climb_ias.csv").write_text("ias_kt,fuel_kg\n1,2\n"),
            "climb_ias.csv:",
        ),
        (lambda f: (f / "holdng.csv").write_text("x\n"), "did you mean 'holding.csv'?"),
        (
            lambda f: (f / "holding.csv.gz").write_bytes(b"not gzip"),
            "holding.csv.gz: holding.csv is in the folder too",
        ),
    ],
    ids=["missing-table", "broken-table", "misspelt-file", "both-holding-forms"],
)
def test_only_refuses_a_folder_that_is_not_a_valid_pdb(
    tmp_path: Path, damage: object, says: str
) -> None:
    folder = plain_copy(ROOT / "pdb" / "A320", tmp_path / "A320")
    damage(folder)  # type: ignore[operator]
    before = snapshot(folder)
    code, out, err = only_fuel_planning("A320", folder)
    assert_refused(code, out, err, f"{folder} is not a valid PDB folder", "--only", says)
    assert snapshot(folder) == before


@pytest.mark.needs_extra("model")
def test_only_refuses_a_folder_of_notes_and_a_missing_folder(tmp_path: Path) -> None:
    notes = tmp_path / "A320"
    notes.mkdir()
    (notes / "plan.yaml").write_text("aircraft: A320\n")
    code, out, err = only_fuel_planning("A320", notes)
    assert_refused(code, out, err, f"{notes} is not a valid PDB folder", "aircraft.yaml")
    assert snapshot(notes) == {"plan.yaml": b"aircraft: A320\n"}
    missing = tmp_path / "nothing" / "A320"
    code, out, err = only_fuel_planning("A320", missing)
    assert_refused(code, out, err, f"{missing} does not exist")
    assert not missing.exists()


@pytest.mark.needs_extra("model")
def test_only_with_all_checks_every_folder_before_writing_any(tmp_path: Path) -> None:
    """--all --only into a folder of PDB folders: one folder that does not fit refuses the lot,
    and none is written."""
    for code in ("A320", "E190"):
        shutil.copytree(ROOT / "pdb" / code, tmp_path / code)
    before = {code: snapshot(tmp_path / code) for code in ("A320", "E190")}
    code, out, err = run("pdb", "build", "--all", "-o", str(tmp_path), "--only", "fuel-planning")
    assert_refused(code, out, err, "does not exist")
    assert {code: snapshot(tmp_path / code) for code in ("A320", "E190")} == before


# --- --only fuel-planning: the holding table keeps its form ---------------------------------------


@pytest.mark.needs_extra("model")
def test_only_keeps_a_gzipped_holding_table_gzipped(tmp_path: Path) -> None:
    """Without --gzip, the rebuild replaced holding.csv.gz by holding.csv."""
    folder = tmp_path / "A320"
    shutil.copytree(ROOT / "pdb" / "A320", folder)
    code, out, err = only_fuel_planning("A320", folder)
    assert code == 0, err
    assert not (folder / "holding.csv").exists()
    assert snapshot(folder) == snapshot(ROOT / "pdb" / "A320")
    assert "holding.csv.gz, as it was" in out


@pytest.mark.needs_extra("model")
def test_only_keeps_a_plain_holding_table_plain(tmp_path: Path) -> None:
    import gzip

    folder = plain_copy(ROOT / "pdb" / "A320", tmp_path / "A320")
    code, out, err = only_fuel_planning("A320", folder, "--gzip")
    assert code == 0, err
    assert not (folder / "holding.csv.gz").exists()
    shipped = gzip.decompress((ROOT / "pdb" / "A320" / "holding.csv.gz").read_bytes())
    assert (folder / "holding.csv").read_bytes() == shipped
    assert "holding.csv, as it was" in out


@pytest.mark.needs_extra("model")
def test_only_writes_a_new_holding_table_as_gzip_says(tmp_path: Path) -> None:
    folder = tmp_path / "A320"
    shutil.copytree(ROOT / "pdb" / "A320", folder)
    (folder / "holding.csv.gz").unlink()
    code, out, err = only_fuel_planning("A320", folder)
    assert code == 0, err
    assert out.endswith("(aircraft.yaml, holding.csv)\n")
    assert (folder / "holding.csv").is_file() and not (folder / "holding.csv.gz").exists()


# --- vnav pdb check: the aircraft's own ranges ----------------------------------------------------


def edit_limits(folder: Path, **limits: float) -> None:
    file = folder / "aircraft.yaml"
    lines = file.read_text(encoding="utf-8").splitlines(keepends=True)
    for i, line in enumerate(lines):
        key = line.strip().split(":")[0]
        if line.startswith("  ") and key in limits:
            lines[i] = f"  {key}: {limits.pop(key)}\n"
    assert not limits
    file.write_text("".join(lines), encoding="utf-8")


def check(folder: Path) -> tuple[int, list[str]]:
    code, out, err = run("pdb", "check", str(folder))
    assert "Traceback" not in err
    *problems, summary = err.splitlines() or [""]
    if code:
        assert out == "" and summary == f"{folder}: {len(problems)} problem(s)", err
    return code, problems


def test_check_flags_fuel_planning_weights_below_oew(tmp_path: Path) -> None:
    folder = tmp_path / "E190"
    shutil.copytree(ROOT / "pdb" / "E190", folder)
    assert check(folder) == (0, [])
    edit_limits(folder, oew_kg=31000.0)  # the lto's and holding's lowest weights: 27753, 30974
    code, problems = check(folder)
    assert code == 2
    assert problems == [
        f"{folder / 'aircraft.yaml'}: lto.weight_kg: 27753 kg outside the aircraft's weights "
        "(limits.oew_kg..mtow_kg, 31000..50300 kg); fuel planning's weights run from OEW to MTOW",
        f"{folder / 'holding.csv.gz'}: column weight_kg: 27753, 30974 kg outside the aircraft's "
        "weights (limits.oew_kg..mtow_kg, 31000..50300 kg); fuel planning's weights run from OEW "
        "to MTOW",
    ]


def test_check_flags_lto_weights_above_mtow(tmp_path: Path) -> None:
    folder = tmp_path / "E190"
    shutil.copytree(ROOT / "pdb" / "E190", folder)
    (folder / "holding.csv.gz").unlink()  # (only the lto: section, then)
    edit_limits(folder, mtow_kg=44000.0, mlw_kg=43000.0)
    code, problems = check(folder)
    assert code == 2
    (problem,) = problems
    assert problem.startswith(
        f"{folder / 'aircraft.yaml'}: lto.weight_kg: 44663, 50300 kg outside the aircraft's "
        "weights (limits.oew_kg..mtow_kg, 27753..44000 kg)"
    )


def test_check_flags_a_max_altitude_above_the_cruise_table(tmp_path: Path) -> None:
    folder = tmp_path / "E190"
    shutil.copytree(ROOT / "pdb" / "E190", folder)
    edit_limits(folder, max_altitude_ft=41000.0)  # the cruise table's top: fine
    assert check(folder) == (0, [])
    edit_limits(folder, max_altitude_ft=45000.0)
    code, problems = check(folder)
    assert code == 2
    assert problems == [
        f"{folder / 'aircraft.yaml'}: limits.max_altitude_ft: 45000 is above the highest "
        "altitude of cruise_mach.csv.gz, 41000 ft; a plan the limit allows higher would be "
        "refused as outside the table"
    ]


@pytest.mark.needs_extra("model")
@pytest.mark.parametrize("folder", ["E190", "b738", "A333"])
def test_a_build_into_a_folder_named_after_another_type_is_refused(
    tmp_path: Path, folder: str
) -> None:
    """`pdb build --aircraft A320 -o pdbs/E190` built the A320 into a new folder named E190:
    plans naming the E190 on that search path flew the A320 (only the summary's '(A320)'
    said so). Refused before any work, nothing written."""
    target = tmp_path / folder
    code, _, err = run("pdb", "build", "--aircraft", "A320", "-o", str(target))
    assert code == 2 and "Traceback" not in err, err
    assert f"{folder} is another aircraft type's; build the A320 into a folder named A320" in err
    assert not target.exists()


def test_a_folder_named_after_the_type_or_no_type_may_be_built_into() -> None:
    from vnav_cli.model.build_many import BuildRefusedError, refuse_misnamed_folders

    known = {"A320", "E190", "B738"}
    for name in ("A320", "a320", "A320-tuned", "my-pdb"):
        refuse_misnamed_folders({"A320": Path("pdbs") / name}, known)  # no error
    with pytest.raises(BuildRefusedError, match="E190 is another aircraft type's"):
        refuse_misnamed_folders({"A320": Path("pdbs") / "E190"}, known)


@pytest.mark.needs_extra("model")
def test_only_that_cannot_write_leaves_the_pdb_whole(tmp_path: Path) -> None:
    """--only fuel-planning wrote holding.csv and aircraft.yaml in place: a write cut short (a
    full disk, a file size limit, a Ctrl-C) left aircraft.yaml cut at 2,048 bytes, a PDB that no
    command could read any more (found by a hostile-input review). Each file is now written
    whole or not at all, and the error names the folder: exit 1, every file as it was."""
    import os
    import resource
    import subprocess
    import sys

    folder = tmp_path / "A320"
    shutil.copytree(ROOT / "pdb" / "A320", folder)
    before = snapshot(folder)
    assert len(before["aircraft.yaml"]) > 2048  # (the limit below cuts it)

    def limited() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (2048, 2048))

    command = [sys.executable, "-m", "vnav_cli", "pdb", "build", "--aircraft", "A320", "-o",
               str(folder), "--only", "fuel-planning", "--jobs", "1"]  # fmt: skip
    done = subprocess.run(
        command, capture_output=True, text=True, preexec_fn=limited, cwd=tmp_path,
        env={**os.environ, "VNAV_CACHE_DIR": "off"},
    )  # fmt: skip
    assert done.returncode == 1, (done.stdout, done.stderr)
    assert "Traceback" not in done.stderr and done.stderr.count("\n") == 1, done.stderr
    assert f"{folder}: cannot write the fuel-planning figures: " in done.stderr
    assert snapshot(folder) == before  # (and no temporary file left beside them)
    assert run("pdb", "check", str(folder))[0] == 0
