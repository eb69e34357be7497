"""`vnav pdb list|info|check|build` through click's CliRunner."""

from __future__ import annotations

import gzip
import re
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from tests.pdbfactory import plain_copy
from vnav_cli.cli.main import cli
from vnav_cli.pdb import TABLE_SPECS

ROOT = Path(__file__).resolve().parents[2]


def run(*args: str, env: dict[str, str] | None = None) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, list(args), env=env)
    return result.exit_code, result.stdout, result.stderr


def test_list_is_an_aligned_table_names_first() -> None:
    code, out, _ = run("pdb", "list", env={"VNAV_PDB_PATH": ""})
    assert code == 0
    head, rule, *rows = out.splitlines()
    assert head.split() == ["name", "description", "from", "used", "folder"]
    names = [line.split()[0] for line in rows]
    assert {"A320", "B738", "A333", "E190"} <= set(names)
    # aligned: every row's folder starts in the header's column
    column = head.index("folder")
    assert all(row[column - 2 : column] == "  " and row[column] == "/" for row in rows)
    assert "\t" not in out and set(rule) == {"-", " "}


def test_list_tsv(tmp_path: Path) -> None:
    plain_copy(ROOT / "pdb" / "E190", tmp_path / "MYE190")
    code, out, _ = run("pdb", "list", "--format", "tsv", env={"VNAV_PDB_PATH": str(tmp_path)})
    assert code == 0
    lines = [line.split("\t") for line in out.splitlines()]
    assert lines[0] == ["name", "description", "from", "used", "folder"]
    assert all(len(cells) == 5 for cells in lines)
    mine = next(cells for cells in lines if cells[0] == "MYE190")
    assert mine[2:] == ["VNAV_PDB_PATH", "yes", str(tmp_path / "MYE190")]


def test_a_folder_on_vnav_pdb_path_wins_over_the_shipped_pdb(tmp_path: Path) -> None:
    plain_copy(ROOT / "pdb" / "E190", tmp_path / "E190")
    env = {"VNAV_PDB_PATH": str(tmp_path)}
    code, out, _ = run("pdb", "list", "--format", "tsv", env=env)
    assert code == 0
    e190 = [line.split("\t") for line in out.splitlines() if line.startswith("E190\t")]
    assert [cells[2:4] for cells in e190] == [
        ["VNAV_PDB_PATH", "yes"],
        ["shipped", f"no: {tmp_path / 'E190'} comes first"],
    ]
    code, out, _ = run("pdb", "info", "E190", env=env)
    assert code == 0 and f"folder:  {tmp_path / 'E190'}" in out


def test_info() -> None:
    code, out, _ = run("pdb", "info", "A333")
    assert code == 0
    assert "mtow_kg" in out and "242000" in out
    assert "climb_accel" in out and "GPL-3.0" in out and "size (KiB)" in out


def test_info_unknown_name() -> None:
    code, _, err = run("pdb", "info", "B999")
    assert code == 2 and "B999" in err and "A320" in err and "Traceback" not in err


def test_check_valid_and_broken(tmp_path: Path) -> None:
    code, out, _ = run("pdb", "check", str(ROOT / "pdb" / "B738"))
    assert code == 0 and "valid" in out
    bad = tmp_path / "B738"
    plain_copy(ROOT / "pdb" / "B738", bad)
    lines = (bad / "climb_ias.csv").read_text().splitlines()
    lines[4] = "abc," + lines[4].split(",", 1)[1]
    (bad / "climb_ias.csv").write_text("\n".join(lines) + "\n")
    cruise = (bad / "cruise_mach.csv").read_text().splitlines()
    del cruise[7]
    (bad / "cruise_mach.csv").write_text("\n".join(cruise) + "\n")
    (bad / "descent_ias.csv").unlink()
    code, _, err = run("pdb", "check", str(bad))
    assert code == 2
    assert "climb_ias.csv:5: column ias_kt: 'abc' is not a number" in err
    assert "hole in the grid" in err
    assert "descent_ias.csv" in err
    assert "3 problem(s)" in err


def test_check_counts_the_problems_it_does_not_list(tmp_path: Path) -> None:
    """Found by a hostile-input review: 20 problems listed and '... and 148 more problems in
    its rows', then '21 problem(s)' (the line that stands for 148 counted as one)."""
    bad = tmp_path / "B738"
    plain_copy(ROOT / "pdb" / "B738", bad)
    lines = (bad / "holding.csv").read_text().splitlines()
    header = lines.index(next(line for line in lines if line.startswith("weight_kg")))
    rows = [k for k in range(header + 1, len(lines)) if lines[k] and not lines[k].startswith("#")]
    for k in rows[:30]:
        head, ias = lines[k].rsplit(",", 1)
        lines[k] = f"{head},-{ias}"  # a negative IAS
    (bad / "holding.csv").write_text("\n".join(lines) + "\n")
    code, _, err = run("pdb", "check", str(bad))
    *listed, more, summary = err.splitlines()
    assert code == 2 and len(listed) == 20, err
    assert more.endswith(": ... and 10 more problems in its rows"), err
    assert summary == f"{bad}: 30 problem(s)"
    import pickle  # (the count survives a process pool's pickling)

    from vnav_cli.pdb.tables_csv import Unlisted, problem_count

    assert problem_count(pickle.loads(pickle.dumps([Unlisted("x", 10), "y"]))) == 11
    # a plan on it says as much in its one line (a review found '(and 20 more problems')
    code, _, err = run("cost", "LFPG", "LIRF", "--aircraft", str(bad), "--weight-kg", "60000")
    assert code == 2 and "(and 29 more problems; run `vnav pdb check" in err, err


@pytest.fixture
def small_grid(monkeypatch: pytest.MonkeyPatch) -> None:
    """Build on a coarse grid: the tests check the command, not the tables."""
    import dataclasses

    from vnav_cli.model import builder

    original = builder.default_grid

    def small(model):  # type: ignore[no-untyped-def]
        g = original(model)
        return dataclasses.replace(
            g,
            ias_kt=(250.0, 290.0),
            mach=(0.72, 0.78),
            cruise_mach=(0.4, 0.78),
            weight_kg=g.weight_kg[::7],
            climb_weight_kg=g.climb_weight_kg[::21],
            cruise_weight_kg=g.cruise_weight_kg[::21],
            isa_dev_c=(-20.0, 20.0),
            band_altitude_ft=(2000.0, 10000.0, 30000.0),
            cruise_altitude_ft=(10000.0, 35000.0),
            accel_ias_kt=(250.0, 290.0),
            decel_ias_kt=(250.0, 290.0),
            delta_ias_kt=(0.0, 40.0),
        )

    monkeypatch.setattr(builder, "default_grid", small)


@pytest.mark.needs_extra("model")
def test_check_refuses_defaults_no_plan_could_fly(tmp_path: Path) -> None:
    """`defaults.taxi_kg: -100` or a default cruise Mach above MMO passed `vnav pdb check`,
    and every plan that left the key out was then refused for it: the check now says so, as a
    plan's value of the key is checked. Reading the PDB still leaves it to the plans: a plan
    that gives the key flies."""
    folder = tmp_path / "E190"
    shutil.copytree(ROOT / "pdb" / "E190", folder)
    text = (folder / "aircraft.yaml").read_text(encoding="utf-8")
    text = text.replace("  taxi_kg: 132.6", "  taxi_kg: -100")
    text = text.replace("  cruise_mach: 0.78", "  cruise_mach: 0.95")
    (folder / "aircraft.yaml").write_text(text, encoding="utf-8")
    code, out, err = run("pdb", "check", str(folder))
    assert code == 2, out
    assert (
        f"{folder / 'aircraft.yaml'}: defaults.cruise_mach: 0.95 is above the aircraft's MMO" in err
    )
    assert "defaults.taxi_kg: -100 is below the minimum 0 kg" in err
    plan = tmp_path / "p.yaml"
    plan.write_text(
        f"aircraft: {folder}\norigin: CYUL\ndestination: CYYZ\nweight_kg: 45000\n"
        "cruise_mach: 0.78\n",
        encoding="utf-8",
    )
    code, out, err = run("cost", str(plan))
    assert code == 0, err


def test_build_small(tmp_path: Path, small_grid: None) -> None:
    out_dir = tmp_path / "B738"
    code, out, err = run(
        "pdb", "build", "--model", "openap", "--aircraft", "B738", "-o", str(out_dir)
    )
    assert code == 0, err
    lines = err.splitlines()
    assert len(lines) == 7 and lines[0].startswith("[1/7] B738 ") and lines[-1].startswith("[7/7]")
    assert {line.split()[2] for line in lines} == set(TABLE_SPECS)
    assert out.startswith(f"wrote {out_dir}: ")
    assert re.search(r"^built 1 PDB in \d+\.\d s on \d+ jobs?$", out, re.MULTILINE), out
    code, out, _ = run("pdb", "check", str(out_dir))
    assert code == 0


@pytest.mark.needs_extra("model")
def test_build_is_the_same_on_one_job_or_two_and_gzipped(tmp_path: Path, small_grid: None) -> None:
    for jobs, gz in (("1", []), ("2", []), ("2", ["--gzip"])):
        out_dir = tmp_path / f"E190-{jobs}{''.join(gz)}"
        args = ["pdb", "build", "--aircraft", "E190", "-o", str(out_dir), "--jobs", jobs, *gz]
        code, out, err = run(*args)
        assert code == 0, err
        assert out.rstrip().endswith(f"on {jobs} job{'s' if jobs == '2' else ''}")
    one, two, packed = (tmp_path / n for n in ("E190-1", "E190-2", "E190-2--gzip"))
    assert (one / "aircraft.yaml").read_bytes() == (two / "aircraft.yaml").read_bytes()
    assert (one / "aircraft.yaml").read_bytes() == (packed / "aircraft.yaml").read_bytes()
    for name in TABLE_SPECS:
        data = (one / f"{name}.csv").read_bytes()
        assert data == (two / f"{name}.csv").read_bytes()
        assert data == gzip.decompress((packed / f"{name}.csv.gz").read_bytes())
    assert not list(packed.glob("*.csv"))


@pytest.mark.needs_extra("model")
def test_build_all(tmp_path: Path, small_grid: None, monkeypatch: pytest.MonkeyPatch) -> None:
    """--all builds every buildable type (two here: the full list is checked against OpenAP in
    tests/unit/test_buildable.py) into OUTPUT/TYPE, gzipped."""
    from vnav_cli.model import build_many

    monkeypatch.setattr(build_many, "buildable_types", lambda: ["E190", "A320"])
    code, out, err = run(
        "pdb", "build", "--model", "openap", "--all", "-o", str(tmp_path), "--gzip"
    )
    assert code == 0, err
    assert err.splitlines()[-1].startswith("[14/14] ")
    assert re.search(r"^built 2 PDBs in \d+\.\d s on \d+ jobs?$", out, re.MULTILINE), out
    for name in ("E190", "A320"):
        assert f"wrote {tmp_path / name}: " in out
        code, _, _ = run("pdb", "check", str(tmp_path / name))
        assert code == 0
        assert (
            len(list((tmp_path / name).glob("*.csv.gz"))) == 8
        )  # the seven tables and the holding table


@pytest.mark.needs_extra("model")
def test_build_all_goes_on_past_a_type_that_fails(
    tmp_path: Path, small_grid: None, monkeypatch: pytest.MonkeyPatch
) -> None:
    from vnav_cli.errors import AtmosphereError
    from vnav_cli.model import build_many, builder

    real = builder.build_table

    def failing(model, grid, name, report):  # type: ignore[no-untyped-def]
        if model.typecode == "A320" and name == "climb_accel":
            raise AtmosphereError("altitude -2004 ft is outside the atmosphere model's range")
        return real(model, grid, name, report)

    monkeypatch.setattr(builder, "build_table", failing)
    monkeypatch.setattr(build_many, "buildable_types", lambda: ["A320", "E190"])
    code, out, err = run("pdb", "build", "--all", "-o", str(tmp_path), "--jobs", "1")
    assert code == 1
    assert (
        "failed: A320: the climb_accel table cannot be built: altitude -2004 ft is outside the "
        "atmosphere model's range" in err
    )
    assert "Traceback" not in err
    assert out.splitlines()[-1].endswith("; 1 could not be built (A320), see above")
    assert not (tmp_path / "A320").exists()
    assert run("pdb", "check", str(tmp_path / "E190"))[0] == 0
    code, _, err = run("pdb", "build", "--aircraft", "A320", "-o", str(tmp_path / "x"), "-j", "1")
    assert code == 2  # the one type asked for cannot be built: bad input, as a bad plan is
    assert err.splitlines()[-1] == (
        "Error: A320: the climb_accel table cannot be built: altitude -2004 ft is outside the "
        "atmosphere model's range"
    )


def test_build_needs_one_aircraft_or_all(tmp_path: Path) -> None:
    code, _, err = run("pdb", "build", "-o", str(tmp_path / "x"))
    assert code == 2 and "give either --aircraft TYPE or --all" in err
    code, _, err = run("pdb", "build", "--all", "--aircraft", "A320", "-o", str(tmp_path / "x"))
    assert code == 2 and "give either --aircraft TYPE or --all" in err


@pytest.mark.needs_extra("model")
def test_build_unknown_aircraft(tmp_path: Path) -> None:
    code, _, err = run("pdb", "build", "--aircraft", "ZZZZ", "-o", str(tmp_path / "x"))
    assert code == 2 and "ZZZZ" in err and "Traceback" not in err


def test_build_list_names_the_buildable_types_without_the_model() -> None:
    code, out, err = run("pdb", "build", "--list", env={"VNAV_PDB_PATH": ""})
    assert code == 0, err
    head, _rule, *rows = out.splitlines()
    assert head.split()[:2] == ["type", "model"]
    table = {row.split()[0]: row.split()[1:] for row in rows if not row.startswith("not ")}
    assert table["A320"] == ["openap", "2.6.2", str(ROOT / "pdb" / "A320")]
    assert table["B772"] == ["openap", "2.6.2", "-"]  # buildable, not shipped
    assert out.splitlines()[-1].startswith("not buildable: C550, ")


@pytest.mark.parametrize("all_types", [False, True])
def test_build_refuses_to_write_over_a_folder_without_force(
    tmp_path: Path, all_types: bool, monkeypatch: pytest.MonkeyPatch
) -> None:
    from vnav_cli.model import build_many

    monkeypatch.setattr(build_many, "buildable_types", lambda: ["E190", "A320"])
    kept = tmp_path / "E190" / "aircraft.yaml"
    kept.parent.mkdir()
    kept.write_text("mine\n", encoding="utf-8")
    which = ["--all", "-o", str(tmp_path)] if all_types else ["--aircraft", "E190"]
    if not all_types:
        which += ["-o", str(tmp_path / "E190")]
    code, out, err = run("pdb", "build", *which)
    assert (code, out) == (2, "")
    assert err == (
        f"Error: {tmp_path / 'E190'}: exists and is not an empty folder; vnav pdb build writes "
        "over a PDB only with --force\n"
    )
    assert kept.read_text(encoding="utf-8") == "mine\n"


@pytest.mark.needs_extra("model")
def test_build_force_writes_over_a_pdb(tmp_path: Path, small_grid: None) -> None:
    out_dir = tmp_path / "E190"
    out_dir.mkdir()
    (out_dir / "climb_ias.csv.gz").write_bytes(b"old")
    code, _out, err = run("pdb", "build", "--aircraft", "E190", "-o", str(out_dir), "--force")
    assert code == 0, err
    assert not (out_dir / "climb_ias.csv.gz").exists()  # the plain table took its place
    assert run("pdb", "check", str(out_dir))[0] == 0


@pytest.mark.needs_extra("model")
@pytest.mark.parametrize(
    ("code", "said"),
    [
        ("A21N", "Drag polar for a21n not available"),
        ("GLF6", "a value vnav needs is missing from OpenAP's data (TypeError: "),
    ],
)
def test_a_type_openap_cannot_model_is_one_explained_line(
    tmp_path: Path, code: str, said: str
) -> None:
    status, out, err = run("pdb", "build", "--aircraft", code, "-o", str(tmp_path / code))
    assert (status, out) == (2, "")
    assert err.startswith(f"Error: OpenAP has no complete model of aircraft {code!r}: {said}")
    assert err.endswith(
        "; vnav builds only from OpenAP's own data of a type, never a similar type's (see vnav "
        "pdb build --list)\n"
    )
    assert "use_synonym" not in err and len(err.splitlines()) == 1


@pytest.mark.parametrize("stray", ["myplan.yaml", "notes.txt"])
def test_build_force_writes_over_a_pdb_folder_only(tmp_path: Path, stray: str) -> None:
    """`vnav pdb build --aircraft E190 -o flights --force`, flights/ holding plans and no PDB,
    wrote a PDB beside them, exit 0: a PDB that `vnav pdb check` refuses (the plans are not
    files of a PDB folder), and the folder no longer what it was. --force is for a PDB."""
    folder = tmp_path / "flights"
    folder.mkdir()
    (folder / stray).write_text("keep\n")
    code, out, err = run("pdb", "build", "--aircraft", "E190", "-o", str(folder), "--force")
    assert code == 2 and "Traceback" not in err, (out, err)
    assert err.splitlines() == [
        f"Error: {folder}: holds {stray}, which is not a file of a PDB; vnav pdb build --force "
        "writes over a PDB folder only: give an empty or new folder"
    ]
    assert [p.name for p in folder.iterdir()] == [stray]


def test_build_force_refuses_a_file(tmp_path: Path) -> None:
    target = tmp_path / "E190"
    target.write_text("not a folder\n")
    code, _, err = run("pdb", "build", "--aircraft", "E190", "-o", str(target), "--force")
    assert code == 2 and "not a folder" in err, err
    assert target.read_text() == "not a folder\n"


def test_build_force_rebuilds_a_pdb_folder_that_holds_a_readme(tmp_path: Path) -> None:
    """A PDB folder may hold a README and hidden files (`vnav pdb check` leaves them alone), so
    --force rebuilds it and leaves them; a misnamed table beside aircraft.yaml is refused."""
    # (the shipped PDB as the folder to rebuild: a build of its own took 8 s of the suite)
    folder = shutil.copytree(ROOT / "pdb" / "E190", tmp_path / "E190")
    (folder / "README.md").write_text("our notes\n")
    (folder / ".DS_Store").write_text("")
    code, out, err = run("pdb", "build", "--aircraft", "E190", "-o", str(folder), "--force")
    assert code == 0, (out, err)
    assert (folder / "README.md").read_text() == "our notes\n"
    (folder / "holdng.csv").write_text("x\n")
    code, out, err = run("pdb", "build", "--aircraft", "E190", "-o", str(folder), "--force")
    assert code == 2 and "holds holdng.csv" in err and "Traceback" not in err, (out, err)


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir()) if p.is_file()}


def _refused_a320_force_build(folder: Path) -> list[str]:
    """`vnav pdb build --aircraft A320 --force -o FOLDER`, checked to be a usage error that
    leaves every file of FOLDER as it was: its error lines."""
    before = _snapshot(folder)
    code, out, err = run(
        "pdb", "build", "--aircraft", "A320", "-o", str(folder), "--force", "-j", "1"
    )
    assert (code, out) == (2, ""), err
    assert _snapshot(folder) == before
    return err.splitlines()


@pytest.mark.parametrize("folder_name", ["mine", "A320"])
def test_build_force_refuses_another_aircraft_s_pdb(
    tmp_path: Path, small_grid: None, folder_name: str
) -> None:
    """`vnav pdb build --aircraft A320 --force -o FOLDER`, FOLDER a copy of the E190's PDB,
    wrote the A320 over it, exit 0: --force rebuilds a PDB, of the aircraft it holds only."""
    folder = tmp_path / folder_name
    shutil.copytree(ROOT / "pdb" / "E190", folder)
    assert _refused_a320_force_build(folder) == [
        f"Error: -o/--output: {folder} holds the E190 PDB (the name in its aircraft.yaml), not "
        "the A320's; --force rebuilds a PDB folder of the same aircraft only: give an empty or "
        "new folder, or remove this one first"
    ]


@pytest.mark.parametrize(
    "text",
    ["format: vnav-pdb/1\ndescription: no name\n", "name: [E190]\n", "name: ''\n", "{{{\n"],
    ids=["no-name", "list", "empty", "not-yaml"],
)
def test_build_force_refuses_a_pdb_whose_aircraft_is_unknown(
    tmp_path: Path, small_grid: None, text: str
) -> None:
    folder = tmp_path / "A320"
    shutil.copytree(ROOT / "pdb" / "E190", folder)
    (folder / "aircraft.yaml").write_text(text, encoding="utf-8")
    assert _refused_a320_force_build(folder) == [
        f"Error: -o/--output: {folder}: its aircraft.yaml gives no aircraft name vnav can read, "
        "so it may hold another aircraft's PDB than the A320; --force rebuilds a PDB folder of "
        "the same aircraft only: give an empty or new folder, or remove this one first"
    ]


@pytest.mark.needs_extra("model")
def test_build_all_force_refuses_before_building_any(tmp_path: Path) -> None:
    """With --all, each OUTPUT/TYPE is checked before any type is built."""
    shutil.copytree(ROOT / "pdb" / "E190", tmp_path / "A320")
    before = _snapshot(tmp_path / "A320")
    code, _out, err = run("pdb", "build", "--all", "-o", str(tmp_path), "--force")
    assert code == 2 and "Traceback" not in err
    assert err.splitlines()[-1].startswith(
        f"Error: -o/--output: {tmp_path / 'A320'} holds the E190 PDB"
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["A320"]
    assert _snapshot(tmp_path / "A320") == before


def test_build_force_rebuilds_the_same_aircraft_whatever_the_case_of_its_name(
    tmp_path: Path,
) -> None:
    from vnav_cli.model.build_many import refuse_other_aircraft

    folder = plain_copy(ROOT / "pdb" / "E190", tmp_path / "study")
    yaml_path = folder / "aircraft.yaml"
    yaml_path.write_text(
        yaml_path.read_text(encoding="utf-8").replace("name: E190", "name: e190 "),
        encoding="utf-8",
    )
    refuse_other_aircraft({"E190": folder})  # no refusal
    refuse_other_aircraft({"E190": tmp_path / "new"})  # a new folder: nothing to refuse


def test_info_shows_a_pdb_s_own_text_with_control_characters_escaped(tmp_path: Path) -> None:
    """An aircraft.yaml's description, source and license are the PDB author's text: a terminal
    escape or a line break in them is shown escaped, on one line, as `pdb list` shows it."""
    folder = plain_copy(ROOT / "pdb" / "E190", tmp_path / "E190")
    yaml_path = folder / "aircraft.yaml"
    text = yaml_path.read_text(encoding="utf-8")
    for key in ("description", "source", "license"):
        text = re.sub(
            rf"^{key}:.*$", f'{key}: "x\\\\e[31m{key}\\\\e[0m\\\\ny"', text, count=1, flags=re.M
        )
    yaml_path.write_text(text, encoding="utf-8")
    code, out, err = run("pdb", "info", str(folder))
    assert code == 0, err
    assert "\x1b" not in out
    for key in ("description", "source", "license"):
        assert f"x\\x1b[31m{key}\\x1b[0m\\ny" in out, out


def test_a_file_given_as_a_pdb_folder_is_called_a_file(tmp_path: Path) -> None:
    """`pdb build -o FILE` said 'exists and is not an empty folder', `pdb info FILE` 'no such
    PDB folder' (found by a hostile-input review): each now says it is not a folder."""
    file = tmp_path / "notes.txt"
    file.write_text("mine\n", encoding="utf-8")
    code, out, err = run("pdb", "build", "--aircraft", "E190", "-o", str(file))
    assert (code, out, err) == (2, "", f"Error: {file}: not a folder; give a folder for the PDB\n")
    code, out, err = run("pdb", "info", str(file))
    assert (code, out) == (2, "") and err == f"Error: {file}: not a folder (a PDB is a folder)\n"
    assert file.read_text(encoding="utf-8") == "mine\n"
