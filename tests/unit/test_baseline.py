"""vnav_cli.baseline: tolerances, phase labels, and the file's round trip."""

from __future__ import annotations

from pathlib import Path
from types import MappingProxyType

import pytest

from vnav_cli.baseline import (
    PHASE_FIGURES,
    TOTAL_FIGURES,
    BaselineError,
    Entry,
    compare,
    read_baseline,
    to_text,
    write_baseline,
)


def entry(fuel_kg: float = 1000.0, phase_fuel_kg: float = 0.0, phases: str = "cruise") -> Entry:
    totals = dict.fromkeys(TOTAL_FIGURES, 100.0) | {"fuel_kg": fuel_kg}
    figures = dict.fromkeys(PHASE_FIGURES, 10.0) | {"fuel_kg": phase_fuel_kg}
    return Entry(
        "E190",
        MappingProxyType(totals),
        tuple((name, MappingProxyType(figures)) for name in phases.split()),
    )


@pytest.mark.parametrize(
    ("now_kg", "rtol_pct", "fails"),
    [
        (1000.0, 0.1, None),  # unchanged: not listed
        (1001.0, 0.1, False),  # exactly 0.1 %
        (1001.01, 0.1, True),
        (999.0, 0.1, False),
        (990.0, 0.1, True),
        (990.0, 1.0, False),
        (1000.1, 0.0, False),  # the 0.1 kg floor, whatever --rtol says
        (1000.11, 0.0, True),
    ],
)
def test_relative_tolerance_and_floor(now_kg: float, rtol_pct: float, fails: bool | None) -> None:
    differences = compare({"p.yaml": entry(1000.0)}, {"p.yaml": entry(now_kg)}, rtol_pct)
    if fails is None:
        assert differences == []
    else:
        (d,) = differences
        assert (d.plan, d.where, d.figure, d.fails) == ("p.yaml", "total", "fuel_kg", fails)
        assert d.change == pytest.approx(now_kg - 1000.0)
        assert d.change_pct == pytest.approx((now_kg - 1000.0) / 10.0)


def test_a_phase_of_zero_does_not_fail_on_rounding() -> None:
    (d,) = compare({"p": entry(phase_fuel_kg=0.0)}, {"p": entry(phase_fuel_kg=0.05)}, 0.1)
    assert (d.where, d.fails, d.change_pct) == ("cruise", False, None)
    (d,) = compare({"p": entry(phase_fuel_kg=0.0)}, {"p": entry(phase_fuel_kg=0.5)}, 0.1)
    assert d.fails


def test_a_phase_flown_twice_is_labelled_and_appearing_phases_fail() -> None:
    old = entry(phases="climb_ias cruise step_climb cruise descent_ias")
    assert list(old.labelled_phases()) == [
        "climb_ias", "cruise", "step_climb", "cruise#2", "descent_ias"
    ]  # fmt: skip
    new = entry(phases="climb_ias cruise step_climb cruise step_climb cruise descent_ias")
    differences = compare({"p": old}, {"p": new}, 0.1)
    assert [(d.where, d.note, d.fails) for d in differences] == [
        ("step_climb#2", "phase not in the baseline", True),
        ("cruise#3", "phase not in the baseline", True),
    ]
    differences = compare({"p": new}, {"p": old}, 0.1)
    assert [d.where for d in differences] == ["step_climb#2", "cruise#3"]
    assert all(d.note == "phase no longer flown" and d.fails for d in differences)


def test_plans_added_and_removed_fail_in_name_order() -> None:
    differences = compare({"b": entry(), "c": entry()}, {"a": entry(), "b": entry()}, 0.1)
    assert [(d.plan, d.note, d.fails) for d in differences] == [
        ("a", "plan not in the baseline", True),
        ("c", "plan in the baseline, not given", True),
    ]


@pytest.mark.parametrize("suffix", [".yaml", ".yml", ".json"])
def test_the_file_round_trips_byte_for_byte(tmp_path: Path, suffix: str) -> None:
    entries = {"z.yaml": entry(phases="cruise step_climb cruise"), "a.yaml": entry(-0.0)}
    path = tmp_path / f"baseline{suffix}"
    write_baseline(path, entries)
    read = read_baseline(path)
    assert list(read) == ["a.yaml", "z.yaml"]
    assert read == entries
    assert path.read_text() == to_text(read, suffix)
    assert "-0.0" not in path.read_text()
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no temporary file left


def test_an_unwritable_baseline_is_a_baseline_error(tmp_path: Path) -> None:
    with pytest.raises(BaselineError, match="cannot write the baseline"):
        write_baseline(tmp_path / "no-such-folder" / "baseline.yml", {})
    with pytest.raises(BaselineError, match=r"a baseline file name ends in \.yaml"):
        write_baseline(tmp_path / "baseline.txt", {})
