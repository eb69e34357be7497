"""Tests of vnav_cli.geodesic: pyproj's answers, kept on disk for a command's first problems."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from pyproj import Geod

from vnav_cli import geodesic

GEOD = Geod(ellps="WGS84")
ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def memo(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> Path:
    monkeypatch.setenv("VNAV_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.setattr(geodesic, "_calls", [0])
    return tmp_path / "cache" / "geodesic"


def _entries(folder: Path) -> list[Path]:
    return sorted(folder.glob("*.bin")) if folder.is_dir() else []


def _without_pyproj(monkeypatch: pytest.MonkeyPatch) -> None:
    def no_pyproj() -> None:
        raise AssertionError("pyproj asked")

    monkeypatch.setattr(geodesic, "_geod", no_pyproj)


def test_an_answer_kept_is_pyprojs_bit_for_bit(memo: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    lon = np.array([-73.74, -73.74, 10.0])
    lat = np.array([45.47, 45.47, -30.0])
    az = np.array([290.0, 290.0, 45.0])
    dist = np.array([0.0, 1.234e6, 5e5])
    expected_fwd = GEOD.fwd(lon, lat, az, dist)
    expected_inv = GEOD.inv(-73.74, 45.47, -123.18, 49.19)
    first = geodesic.forward(lon, lat, az, dist), geodesic.inverse(-73.74, 45.47, -123.18, 49.19)
    assert len(_entries(memo)) == 2
    _without_pyproj(monkeypatch)
    again = geodesic.forward(lon, lat, az, dist), geodesic.inverse(-73.74, 45.47, -123.18, 49.19)
    for answer in (first, again):
        assert [a.tobytes() for a in answer[0]] == [a.tobytes() for a in expected_fwd]
        assert answer[1] == expected_inv
        assert all(type(v) is float for v in answer[1])


def test_a_damaged_entry_is_solved_again_and_written_anew(memo: Path) -> None:
    expected = GEOD.inv(2.55, 49.01, 12.25, 41.8)
    geodesic.inverse(2.55, 49.01, 12.25, 41.8)
    (entry,) = _entries(memo)
    for damaged in (b"", entry.read_bytes()[:-3], b"\xff" + entry.read_bytes()[1:]):
        entry.write_bytes(damaged)
        assert geodesic.inverse(2.55, 49.01, 12.25, 41.8) == expected
        assert geodesic._read(entry, 1) is not None


def test_only_a_processs_first_small_problems_are_kept(
    memo: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    big = np.zeros(geodesic.MEMO_POINTS + 1)
    geodesic.forward(big, big, big, big)
    assert _entries(memo) == []
    for k in range(geodesic.MEMO_CALLS + 5):
        geodesic.inverse(0.0, 0.0, 1.0, float(k))
    assert len(_entries(memo)) == geodesic.MEMO_CALLS - 1


def test_no_more_than_keep_entries_are_kept(memo: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(geodesic, "KEEP_ENTRIES", 3)
    for k in range(6):
        geodesic.inverse(0.0, 0.0, 1.0, float(k))
    assert len(_entries(memo)) == 3


def test_the_memo_is_off_with_the_cache(memo: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("VNAV_CACHE_DIR", "off")
    assert geodesic.inverse(0.0, 0.0, 1.0, 1.0) == GEOD.inv(0.0, 0.0, 1.0, 1.0)
    assert not memo.parent.exists()


def test_a_plan_costed_before_imports_no_pyproj(tmp_path: Path) -> None:
    run = (
        "import sys; from vnav_cli.launch import main; sys.argv[1:] = ['cost', sys.argv[1]]\n"
        "try:\n    main()\nexcept SystemExit:\n    pass\n"
        "sys.stderr.write('pyproj' if 'pyproj' in sys.modules else 'none')\n"
    )
    env = dict(os.environ, VNAV_CACHE_DIR=str(tmp_path / "cache"), PYTHONPATH=str(ROOT))
    plan = str(ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml")
    outputs = [
        subprocess.run(
            [sys.executable, "-c", run, plan], env=env, capture_output=True, text=True, check=True
        )
        for _ in range(2)
    ]
    assert [o.stderr for o in outputs] == ["pyproj", "none"]
    assert outputs[0].stdout == outputs[1].stdout


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_a_batch_keeps_none_of_its_routes(tmp_path: Path, jobs: str) -> None:
    """A batch's routes are its own, asked once a process: its workers (and the command, at
    --jobs 1) ask pyproj, and leave the memo to the plans costed alone."""
    routes = tmp_path / "routes.csv"
    pairs = ["CYUL,CYVR", "KJFK,KORD", "EGLL,LIRF", "LFPG,LEMD", "KLAX,KMSP"]
    routes.write_text(
        "origin,destination,aircraft,weight_kg\n"
        + "".join(f"{pair},A320,{60000 + 100 * k}\n" for k, pair in enumerate(pairs)),
        encoding="utf-8",
    )
    env = dict(os.environ, VNAV_CACHE_DIR=str(tmp_path / "cache"), PYTHONPATH=str(ROOT))
    command = [sys.executable, "-m", "vnav_cli", "batch", str(routes), "-q", "--jobs", jobs]
    subprocess.run([*command, "-o", str(tmp_path / "out.csv")], env=env, check=True)
    assert _entries(tmp_path / "cache" / "geodesic") == []
    assert (tmp_path / "out.csv").read_text(encoding="utf-8").count(",ok,") == len(pairs)


def _python(code: str) -> subprocess.CompletedProcess[str]:
    """Python code run in a fresh interpreter (nothing of pyproj loaded), this project first."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    )


_LIGHT = """
import sys
from vnav_cli import geodesic, launch
launch.COMMAND_PROCESS[0] = True  # (as launch.main sets it)
geod = geodesic._geod()
light = "pyproj.crs" not in sys.modules and "pyproj.transformer" not in sys.modules
answer = geod.inv(-73.74, 45.47, -123.18, 49.19)
import pyproj
from pyproj import Transformer
print(light, answer == {expected!r}, pyproj.Geod is type(geod), pyproj.geod.Geod is type(geod),
      pyproj.__version__ == {version!r}, "CRS" in dir(pyproj), pyproj.CRS("EPSG:4326").name,
      Transformer.from_crs(4326, 3857).transform(0, 0) == (0.0, 0.0), hasattr(pyproj, "nothing"))
"""


def test_the_command_loads_pyprojs_geod_alone_and_leaves_the_package_whole() -> None:
    """In the command's own process pyproj.geod is loaded without the package's CRS and
    transformer modules (60-80 ms); the package is whole as soon as anything asks it for more,
    and its Geod is the one used."""
    import pyproj

    code = _LIGHT.format(
        expected=GEOD.inv(-73.74, 45.47, -123.18, 49.19), version=pyproj.__version__
    )
    out = _python(code)
    assert out.stdout.split() == ["True"] * 6 + ["WGS", "84", "True", "False"]


def test_a_pyproj_the_light_load_fails_on_is_imported_as_usual() -> None:
    """Whatever goes wrong loading pyproj.geod alone (another pyproj layout), the modules it
    loaded go and the package is imported whole."""
    code = (
        "import builtins, sys\n"
        "real = builtins.__import__\n"
        "failed = []\n"
        "def once(name, *args, **kwargs):\n"
        "    if name == 'pyproj.geod' and not failed:\n"
        "        failed.append(name)\n"
        "        raise ImportError('another layout')\n"
        "    return real(name, *args, **kwargs)\n"
        "builtins.__import__ = once\n"
        "from vnav_cli import geodesic, launch\n"
        "launch.COMMAND_PROCESS[0] = True\n"
        "geod = geodesic._geod()\n"
        "builtins.__import__ = real\n"
        "import pyproj\n"
        "print(bool(failed), 'pyproj.crs' in sys.modules, pyproj.Geod is type(geod),\n"
        "      geod.inv(2.55, 49.01, 12.25, 41.8)[2] > 0)\n"
    )
    out = _python(code)
    assert out.stdout.split() == ["True"] * 4


def test_a_process_not_the_commands_imports_pyproj_whole() -> None:
    """The Python API (someone's notebook, a Dask worker) imports pyproj as usual: code of
    theirs may import a pyproj submodule directly, which a half-loaded package would not
    survive."""
    code = (
        "import sys\n"
        "from vnav_cli import geodesic\n"
        "geodesic._geod()\n"
        "light = 'pyproj.transformer' not in sys.modules\n"
        "from pyproj.transformer import Transformer\n"
        "print(light, Transformer.from_crs(4326, 3857).transform(0, 0) == (0.0, 0.0))\n"
    )
    out = _python(code)
    assert out.stdout.split() == ["False", "True"]


def test_threads_that_ask_at_once_share_one_light_load() -> None:
    """A review found 8 threads of a command's process asking for their first geodesic at once
    failing 1 run in 5 ('cannot import name Geod', a partially initialized pyproj.proj)."""
    code = (
        "import threading\n"
        "from vnav_cli import geodesic, launch\n"
        "launch.COMMAND_PROCESS[0] = True\n"
        "geodesic.memo_off()\n"
        "out = []\n"
        "gate = threading.Barrier(8)\n"
        "def ask():\n"
        "    gate.wait()\n"
        "    try:\n"
        "        out.append(round(geodesic.inverse(2.55, 49.01, 12.25, 41.8)[2]))\n"
        "    except BaseException as exc:\n"
        "        out.append(repr(exc))\n"
        "threads = [threading.Thread(target=ask) for _ in range(8)]\n"
        "[t.start() for t in threads]\n"
        "[t.join() for t in threads]\n"
        "import pyproj\n"
        "print(sorted(set(map(str, out))), pyproj.CRS('EPSG:4326').name)\n"
    )
    expected = round(GEOD.inv(2.55, 49.01, 12.25, 41.8)[2])
    for _ in range(4):
        out = _python(code)
        assert out.stdout.strip() == f"['{expected}'] WGS 84", out.stdout
