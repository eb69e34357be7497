"""`vnav plot`: a PNG or SVG of flights' vertical profiles (the plot extra), several overlaid."""

from __future__ import annotations

import struct
import sys
from pathlib import Path
from xml.etree import ElementTree

import pytest
from click.testing import CliRunner

from vnav_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
A320 = ROOT / "flightplans" / "a320-lfpg-lemd-steps.yaml"
E190 = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def run(*args: object) -> tuple[int, bytes, str]:
    result = CliRunner().invoke(cli, [str(a) for a in args])
    return result.exit_code, result.stdout_bytes, result.stderr


def _png_size(data: bytes) -> tuple[int, int]:
    assert data.startswith(PNG_SIGNATURE) and data[12:16] == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


@pytest.mark.needs_extra("plot")
def test_png_of_a_plan(tmp_path: Path) -> None:
    target = tmp_path / "profile.png"
    code, out, err = run("plot", A320, "-o", target)
    assert (code, out) == (0, b""), err
    data = target.read_bytes()
    assert _png_size(data) == (1210, 638)  # 11 x 5.8 in at 110 dpi
    assert data.endswith(b"IEND\xaeB`\x82")
    # the same flight, the same bytes
    again = tmp_path / "again.png"
    assert run("plot", A320, "-o", again)[0] == 0 and again.read_bytes() == data


@pytest.mark.needs_extra("plot")
def test_svg_overlays_several_plans_with_their_marks(tmp_path: Path) -> None:
    target = tmp_path / "profiles.svg"
    code, _out, err = run("plot", A320, E190, "-o", target)
    assert code == 0, err
    root = ElementTree.parse(target).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    texts = {"".join(t.itertext()) for t in root.iter("{http://www.w3.org/2000/svg}text")}
    assert {"A320 LFPG-LEMD warm, step climb (A320)", "E190 CYUL-CYVR flight 4 (E190)"} <= texts
    assert {"top of climb", "top of descent", "step climb", "cruise", "step_climb"} <= texts
    assert {"weight (kg)", "fuel used (kg)", "pressure altitude (ft)"} <= texts
    # --format wins over the file name's suffix
    other = tmp_path / "profile.img"
    assert run("plot", E190, "-o", other, "--format", "svg")[0] == 0
    assert other.read_bytes().lstrip().startswith(b"<?xml")


@pytest.mark.needs_extra("plot")
def test_one_plan_is_titled_and_labelled(tmp_path: Path) -> None:
    target = tmp_path / "one.svg"
    assert run("plot", A320, "-o", target)[0] == 0
    root = ElementTree.parse(target).getroot()
    texts = {"".join(t.itertext()) for t in root.iter("{http://www.w3.org/2000/svg}text")}
    assert "A320 LFPG-LEMD warm, step climb (A320): fuel 3957 kg, time 83 min, 574 nm" in texts
    assert {"TOC", "TOD", "step 37000 ft"} <= texts


@pytest.mark.needs_extra("plot")
def test_a_name_with_dollars_is_drawn_as_written(tmp_path: Path) -> None:
    """matplotlib reads what lies between two `$` as mathematics: a plan named 'x_1 $^$ y'
    failed with a traceback, and 'Fare $5 to $9' was drawn as 'Fare 5*to*9' (found by a
    hostile-input review). Both are drawn as written, alone and among several plans."""
    texts: set[str] = set()
    for k, name in enumerate(["x_1 $^$ y", "Fare $5 to $9"]):
        plan = tmp_path / f"p{k}.yaml"
        text = E190.read_text(encoding="utf-8").replace("name: E190 CYUL-CYVR flight 4", "")
        plan.write_text(text + f"name: '{name}'\n", encoding="utf-8")
        for group in ([plan], [plan, A320]):
            target = tmp_path / f"p{k}-{len(group)}.svg"
            code, _out, err = run("plot", *group, "-o", target)
            assert code == 0 and "Traceback" not in err, err
            root = ElementTree.parse(target).getroot()
            texts |= {"".join(t.itertext()) for t in root.iter("{http://www.w3.org/2000/svg}text")}
    assert "x_1 $^$ y (E190): fuel 9272 kg, time 274 min, 1994 nm" in texts
    assert {"x_1 $^$ y (E190)", "Fare $5 to $9 (E190)"} <= texts


@pytest.mark.needs_extra("plot")
def test_png_to_standard_output_and_without_a_plan_file() -> None:
    code, out, err = run("plot", "LFPG", "LIRF", "--aircraft", "A320", "--weight-kg", "70000",
                         "-o", "-")  # fmt: skip
    assert code == 0, err
    assert _png_size(out)[0] == 1210


@pytest.mark.needs_extra("plot")
def test_a_bad_plan_is_exit_2_and_writes_nothing(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("aircraft: E190\norigin: CYUL\ndestination: CYVR\nweight_kg: 47000\n"
                   "cruise_mach: 1.3\n", encoding="utf-8")  # fmt: skip
    target = tmp_path / "profile.png"
    code, out, err = run("plot", E190, bad, "-o", target)
    assert (code, out) == (2, b"")
    assert err == f"Error: {bad}:5: cruise_mach: 1.3 is above the aircraft's MMO 0.82\n"
    assert not target.exists()


def test_without_matplotlib_one_line_names_the_extra(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib fails
    code, out, err = run("plot", E190, "-o", tmp_path / "p.png")
    assert (code, out) == (2, b"")
    assert err == "Error: vnav plot needs matplotlib: pip install 'vnav-cli[plot]'\n"


def test_cost_never_imports_matplotlib() -> None:
    import subprocess

    code = (
        "import sys; from vnav_cli.cli.main import main; sys.argv = ['vnav', 'cost', "
        f"{str(E190)!r}, '-o', '/dev/null']\n"
        "try:\n    main()\nexcept SystemExit:\n    pass\n"
        "assert 'matplotlib' not in sys.modules, 'vnav cost imported matplotlib'"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
