"""The PDB search path: shipped folder, VNAV_PDB_PATH, explicit paths, the load cache."""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import pytest
from click.testing import CliRunner

from tests.pdbfactory import write_tiny_pdb
from vnav_cli.cli.main import cli
from vnav_cli.errors import PdbError
from vnav_cli.pdb import find_pdb, list_pdbs, load_pdb, search
from vnav_cli.pdb.search import search_path, shipped_pdb_dir

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def shipped(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A stand-in for the shipped folder, holding A320 and B738, and an empty VNAV_PDB_PATH."""
    folder = tmp_path / "shipped"
    write_tiny_pdb(folder, "B738")
    write_tiny_pdb(folder, "A320")
    (folder / "not-a-pdb").mkdir()
    monkeypatch.setattr(search, "shipped_pdb_dir", lambda: folder)
    monkeypatch.delenv("VNAV_PDB_PATH", raising=False)
    search._read_cached.cache_clear()
    return folder


def test_shipped_dir_is_the_repositorys_pdb_folder() -> None:
    assert shipped_pdb_dir().resolve() == (REPO / "pdb").resolve()


def test_search_path_starts_with_the_shipped_folder(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("VNAV_PDB_PATH", raising=False)
    assert search_path() == [shipped_pdb_dir()]


def test_search_path_puts_vnav_pdb_path_first_in_order(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("HOME", str(tmp_path))
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    monkeypatch.setenv("VNAV_PDB_PATH", os.pathsep.join([str(tmp_path / "b"), "", "~/a"]))
    assert search_path() == [tmp_path / "b", tmp_path / "a", shipped_pdb_dir()]


@pytest.mark.parametrize("make", ["nothing", "file"])
def test_a_vnav_pdb_path_folder_that_is_not_there_is_an_error_not_skipped(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, make: str
) -> None:
    """VNAV_PDB_PATH=/data/pdb (for /data/pdbs) was skipped without a word, and a plan flying
    the user's own A320 flew the shipped one: now the folder is named, and nothing flies."""
    mine = tmp_path / "pdbs"
    if make == "file":
        mine.write_text("")
    monkeypatch.setenv("VNAV_PDB_PATH", str(mine))
    what = "is not a folder" if make == "file" else "no such folder"
    with pytest.raises(PdbError, match=rf"^VNAV_PDB_PATH: {re.escape(str(mine))}: {what}; "):
        find_pdb("A320")
    result = CliRunner().invoke(
        cli, ["cost", "LFPG", "LIRF", "--aircraft", "A320", "--weight-kg", "70000"]
    )
    assert result.exit_code == 2, result.output
    assert result.output.startswith("Error: --aircraft A320: aircraft: VNAV_PDB_PATH: ")
    assert f"VNAV_PDB_PATH: {mine}: {what}; " in result.output
    assert "Traceback" not in result.output


def test_a_vnav_pdb_path_folder_that_is_a_pdb_itself_is_an_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """VNAV_PDB_PATH=mine/E190 (for mine) was searched for mine/E190/E190, found nothing, and
    the plan flew the shipped E190 without a word (found by a hostile-input review)."""
    mine = tmp_path / "mine" / "E190"
    shutil.copytree(shipped_pdb_dir() / "E190", mine)
    monkeypatch.setenv("VNAV_PDB_PATH", str(mine))
    with pytest.raises(PdbError) as info:
        find_pdb("E190")
    assert str(info.value) == (
        f"VNAV_PDB_PATH: {mine}: is a PDB folder (it holds aircraft.yaml), not a folder of "
        f"PDBs; give the folder that holds it ({mine.parent}), or the PDB's path as the aircraft"
    )
    result = CliRunner().invoke(cli, ["pdb", "list"])
    assert result.exit_code == 2 and "is a PDB folder" in result.output, result.output
    monkeypatch.setenv("VNAV_PDB_PATH", str(mine.parent))
    assert find_pdb("E190") == mine


def test_list_pdbs_in_search_path_order_first_name_wins(
    shipped: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    mine, theirs = tmp_path / "mine", tmp_path / "theirs"
    write_tiny_pdb(mine, "E190")
    write_tiny_pdb(mine, "A320")  # takes the place of the shipped A320
    write_tiny_pdb(theirs, "E190")  # shadowed by mine
    monkeypatch.setenv("VNAV_PDB_PATH", os.pathsep.join([str(mine), str(theirs)]))
    assert list_pdbs() == [
        ("A320", mine / "A320"),
        ("B738", shipped / "B738"),
        ("E190", mine / "E190"),
    ]
    assert find_pdb("E190") == mine / "E190"
    assert find_pdb("A320") == mine / "A320"
    assert find_pdb("a320") == mine / "A320"
    # every folder is listed, the ones a name does not find with the one that comes first
    shadowed = {(f.name, f.path): f.shadowed_by for f in search.all_pdbs()}
    assert shadowed == {
        ("A320", mine / "A320"): None,
        ("A320", shipped / "A320"): mine / "A320",
        ("B738", shipped / "B738"): None,
        ("E190", mine / "E190"): None,
        ("E190", theirs / "E190"): mine / "E190",
    }


def test_find_by_name_accepts_other_case(shipped: Path) -> None:
    assert find_pdb("A320") == shipped / "A320"
    assert find_pdb("b738") == shipped / "B738"


@pytest.mark.parametrize("name", ["Z321", "not-a-pdb", "a3"])
def test_unknown_name_lists_what_is_available(shipped: Path, name: str) -> None:
    with pytest.raises(PdbError) as err:
        find_pdb(name)
    assert str(err.value) == (
        f"unknown aircraft '{name}'; available: A320, B738 "
        f"(search path: {shipped}; add folders with VNAV_PDB_PATH)"
    )


def test_explicit_paths(shipped: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    folder = write_tiny_pdb(tmp_path / "own", "MINE")
    assert find_pdb(str(folder)) == folder
    monkeypatch.chdir(tmp_path)
    assert find_pdb("./own/MINE") == Path("own/MINE")
    assert find_pdb("own/MINE") == Path("own/MINE")
    monkeypatch.setenv("HOME", str(tmp_path))
    assert find_pdb("~/own/MINE") == folder
    with pytest.raises(PdbError, match=r"^\./own/NOPE: no such PDB folder$"):
        find_pdb("./own/NOPE")
    with pytest.raises(PdbError, match=r"^own\\MINE: no such PDB folder$"):
        find_pdb("own\\MINE")


def test_paths_can_be_refused(shipped: Path, tmp_path: Path) -> None:
    folder = write_tiny_pdb(tmp_path / "own", "MINE")
    with pytest.raises(PdbError, match="unknown aircraft"):
        find_pdb(str(folder), allow_path=False)


def test_load_pdb_reads_once_per_folder(shipped: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    first = load_pdb("A320")
    assert first.name == "A320"
    assert first.aircraft.mtow_kg == 78000.0
    assert load_pdb("A320") is first
    monkeypatch.chdir(shipped)
    assert load_pdb("./A320") is first
    assert load_pdb("B738") is not first


def test_load_pdb_reports_an_invalid_pdb(shipped: Path) -> None:
    (shipped / "B738" / "climb_ias.csv").unlink()
    with pytest.raises(PdbError, match=r"climb_ias\.csv: missing table file"):
        load_pdb("B738")


def test_a_batch_with_a_vnav_pdb_path_folder_not_there_stops_before_any_route(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Every route of the batch failed with the same message, exit 1: it is the usage error of
    the whole run, exit 2, and no results file is written."""
    routes = tmp_path / "routes.csv"
    routes.write_text("origin,destination,aircraft,weight_kg\nCYUL,CYYZ,E190,45000\n")
    monkeypatch.setenv("VNAV_PDB_PATH", str(tmp_path / "pdbs"))
    out = tmp_path / "results.csv"
    result = CliRunner().invoke(cli, ["batch", str(routes), "-o", str(out), "-q"])
    assert result.exit_code == 2, result.output
    assert result.output.startswith(f"Error: VNAV_PDB_PATH: {tmp_path / 'pdbs'}: no such folder")
    assert not out.exists() and not list(tmp_path.glob("results.csv*"))


def test_a_name_finds_the_folder_list_pdbs_lists_first(
    shipped: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """find_pdb looks a name up folder by folder, without listing every PDB (which was most of
    the time of checking a plan made in Python): the folder it finds is the one list_pdbs
    gives the name, the first on the search path; a case-folded name and an entry that is not
    a PDB folder are as before."""
    first, second = tmp_path / "first", tmp_path / "second"
    write_tiny_pdb(second, "A320")
    write_tiny_pdb(second, "E190")
    first.mkdir()
    (first / "A320").mkdir()  # no aircraft file: not a PDB, skipped
    (first / "E190").write_text("a file, not a folder", encoding="utf-8")
    write_tiny_pdb(first, "B738")
    monkeypatch.setenv("VNAV_PDB_PATH", os.pathsep.join([str(first), str(second)]))
    listed = dict(list_pdbs())
    for name in ("A320", "B738", "E190"):
        assert find_pdb(name) == listed[name]
    assert find_pdb("B738") == first / "B738" and find_pdb("A320") == second / "A320"
    assert find_pdb("e190") == listed["E190"]  # (the case-folded name)
    with pytest.raises(PdbError, match="unknown aircraft 'A999'"):
        find_pdb("A999")
