"""The binary cache of parsed PDB tables: same tables, never stale, never required."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from tests.pdbfactory import plain_copy
from vnav_cli.errors import PdbError
from vnav_cli.pdb import cache, read_pdb

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def e190(tmp_path: Path) -> Path:
    folder = tmp_path / "E190"
    plain_copy(ROOT / "pdb" / "E190", folder)
    return folder


def same(a, b) -> None:  # type: ignore[no-untyped-def]
    assert a.aircraft == b.aircraft
    assert (a.holding is None) == (b.holding is None)
    tables = {**a.tables(), **({"holding": a.holding} if a.holding is not None else {})}
    for name, table in tables.items():
        other = b.holding if name == "holding" else b.tables()[name]
        assert table.axes == other.axes and table.outputs == other.outputs
        for g, h in zip(table.grids, other.grids, strict=True):
            np.testing.assert_array_equal(g, h)
        for out in table.outputs:
            np.testing.assert_array_equal(table.values[out], other.values[out])


def test_cached_tables_equal_the_csv(
    e190: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    first = cache.load(e190)  # reads the CSVs, writes the entry
    (entry,) = (tmp_path / "cache").glob("*.npz")
    with np.load(entry) as data:  # every table's floats in one array, and how to cut them
        assert sorted(data) == ["aircraft/info", "floats", "layout"]
    second = cache.load(e190)  # from the entry
    assert first.holding is not None  # (the optional table too)
    same(first, second)
    same(read_pdb(e190), second)
    assert repr(second.aircraft) == repr(read_pdb(e190).aircraft)  # types too (int, tuple)


def test_an_entry_without_the_aircraft_info_reads_aircraft_yaml(
    e190: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """An entry keeps no aircraft info when a value would not read back as it was."""
    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    with monkeypatch.context() as patch:
        patch.setattr(cache, "_literals", lambda info: None)
        first = cache.load(e190)
    (entry,) = (tmp_path / "cache").glob("*.npz")
    with np.load(entry) as data:
        assert "aircraft/info" not in data
    same(first, cache.load(e190))


def test_a_changed_file_is_never_served_stale(
    e190: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    cache.load(e190)
    csv = e190 / "cruise_mach.csv"
    lines = csv.read_text().splitlines()
    header_at = next(i for i, line in enumerate(lines) if line.startswith("mach,"))
    cells = lines[header_at + 1].split(",")
    cells[-1] = "1234.5"
    lines[header_at + 1] = ",".join(cells)
    csv.write_text("\n".join(lines) + "\n")
    os.utime(csv, ns=(1, 1))  # even with an old modification time: the size changed
    fresh = cache.load(e190)
    assert 1234.5 in fresh.cruise_mach.values["fuel_flow_kg_h"]


def test_an_edit_of_the_same_size_and_time_is_never_served_stale(
    e190: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # As `cp -p` or `tar x` can leave a file: other bytes, same size, same modification time.
    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    cache.load(e190)
    csv = e190 / "cruise_mach.csv"
    info = csv.stat()
    text = csv.read_text()
    row_end = text.index("\n", text.index("\nmach,") + 1)
    row_end = text.index("\n", row_end + 1)  # the end of the first data row
    last_digit = text[row_end - 1]
    assert last_digit.isdigit()
    edited = text[: row_end - 1] + str((int(last_digit) + 1) % 10) + text[row_end:]
    assert len(edited) == len(text) and edited != text
    csv.write_text(edited)
    os.utime(csv, ns=(info.st_atime_ns, info.st_mtime_ns))
    assert csv.stat().st_size == info.st_size and csv.stat().st_mtime_ns == info.st_mtime_ns
    same(cache.load(e190), read_pdb(e190))


def test_unwritable_or_off(e190: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("VNAV_CACHE_DIR", str(blocker / "cache"))
    same(cache.load(e190), read_pdb(e190))
    monkeypatch.setenv("VNAV_CACHE_DIR", "off")
    assert cache.cache_dir() is None
    same(cache.load(e190), read_pdb(e190))


def test_a_damaged_entry_falls_back_to_the_csv(
    e190: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    cache.load(e190)
    (entry,) = (tmp_path / "cache").glob("*.npz")
    entry.write_bytes(b"garbage")
    same(cache.load(e190), read_pdb(e190))


def test_the_cache_keeps_the_pdbs_last_written_or_read(
    e190: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """At most KEEP_ENTRIES parsed PDBs stay: writing one removes the least recently written or
    read, and never another cache's files (weather entries, geodesic answers) in the folder."""
    where = tmp_path / "cache"
    where.mkdir()
    monkeypatch.setenv("VNAV_CACHE_DIR", str(where))
    monkeypatch.setattr(cache, "KEEP_ENTRIES", 2)
    old = [where / f"{k:032x}.npz" for k in range(3)]
    for age, path in enumerate(old):
        path.write_bytes(b"an older PDB entry")
        os.utime(path, (1e9 + age, 1e9 + age))  # old[2] the most recent of them
    weather = where / f"weather-{0:032x}.npz"
    weather.write_bytes(b"a weather entry")
    os.utime(weather, (1e9, 1e9))
    os.utime(old[0], None)  # read just now: kept over old[1] and old[2]
    cache.load(e190)  # parses the CSVs and writes its entry
    kept = sorted(p.name for p in where.glob("*.npz"))
    (written,) = set(kept) - {old[0].name, weather.name}
    assert kept == sorted([old[0].name, written, weather.name])

    mine = where / written
    os.utime(mine, (1e9, 1e9))
    cache.load(e190)  # from its entry, which is marked as used
    assert mine.stat().st_mtime > 1e9 + 10


def _key_by_the_rules_before(folder: Path) -> str:
    """The key vnav gave a folder before the reader refused leading zeros and unknown entries."""
    import hashlib

    from vnav_cli import __version__

    h = hashlib.sha256(f"vnav {__version__} pdb-cache 3\n".encode())
    h.update(cache.content_digest(folder).encode())
    return h.hexdigest()[:32]


def test_an_entry_cached_by_a_laxer_reader_does_not_hide_a_leading_zero(
    e190: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A folder read before the rule (its tables cached) is read again, and refused."""
    where = tmp_path / "cache"
    monkeypatch.setenv("VNAV_CACHE_DIR", str(where))
    good = read_pdb(e190)
    csv = e190 / "cruise_mach.csv"
    text = csv.read_text()
    csv.write_text(text.replace("\n0.32,", "\n00.32,", 1))
    assert "\n00.32," in csv.read_text()
    # What the reader before the rule cached for the folder as it is now (0.32 read as 0.32).
    cache._store(good, where / f"{_key_by_the_rules_before(e190)}.npz")
    with pytest.raises(PdbError, match=r"cruise_mach.csv:\d+: column mach: '00.32' is not a plain"):
        cache.load(e190)


def test_an_entry_does_not_hide_a_subfolder_added_since(
    e190: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    cache.load(e190)
    (e190 / "holding").mkdir()
    with pytest.raises(PdbError, match=r"E190/holding: not a file of a PDB folder"):
        cache.load(e190)
