"""`vnav check` with a baseline it cannot use: one line naming the file and the defect, exit 1."""

from __future__ import annotations

import copy
import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml
from click.testing import CliRunner

from vnav_cli.baseline import MAX_BASELINE_BYTES, PHASE_FIGURES, TOTAL_FIGURES
from vnav_cli.cli.main import cli
from vnav_cli.engine.result import PHASE_NAMES

ROOT = Path(__file__).resolve().parents[2]
PLAN = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
VALID: dict[str, Any] = {
    "format": "vnav-baseline/1",
    "plans": {
        "p.yaml": {
            "aircraft": "E190",
            "totals": dict.fromkeys(TOTAL_FIGURES, 1.0),
            "phases": [{"phase": "cruise", **dict.fromkeys(PHASE_FIGURES, 1.0)}],
        }
    },
}
REWRITE = "; rewrite it with --update"


def check(baseline: Path) -> tuple[int, str, str]:
    result = CliRunner().invoke(cli, ["check", str(PLAN), "--baseline", str(baseline)])
    return result.exit_code, result.stdout, result.stderr


def edited(edit: Callable[[dict[str, Any]], Any]) -> Any:
    doc = copy.deepcopy(VALID)
    return edit(doc) or doc


def _set(doc: dict[str, Any], path: str, value: Any) -> None:
    *parents, last = path.split("/")
    node: Any = doc
    for key in parents:
        node = node[int(key)] if isinstance(node, list) else node[key]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


def _drop(doc: dict[str, Any], path: str) -> None:
    *parents, last = path.split("/")
    node: Any = doc
    for key in parents:
        node = node[int(key)] if isinstance(node, list) else node[key]
    del node[last]


P = "plans/p.yaml"


@pytest.mark.parametrize("suffix", [".yml", ".json"])
def test_the_valid_document_is_read(tmp_path: Path, suffix: str) -> None:
    """The documents below differ from this one by their defect alone."""
    path = tmp_path / f"baseline{suffix}"
    path.write_text(json.dumps(VALID) if suffix == ".json" else yaml.safe_dump(VALID))
    code, out, err = check(path)
    assert (code, err) == (1, "")  # read, then compared: the plan is not in it
    assert "plan not in the baseline" in out and "plan in the baseline, not given" in out


@pytest.mark.parametrize(
    ("doc", "where", "message"),
    [
        ([VALID], "(top)", "expected a mapping with format: vnav-baseline/1 and plans:"),
        (edited(lambda d: _drop(d, "format")), "format", "expected vnav-baseline/1"),
        # (the key as written, and what a baseline holds: it said "['extra']: unknown keys")
        (edited(lambda d: _set(d, "extra", 1)), "extra",
         "unknown key; a baseline holds format and plans"),
        (edited(lambda d: _drop(d, "plans")), "plans",
         "missing: expected a mapping of plan file names to figures"),
        (edited(lambda d: _set(d, P, 3)), "plans.p.yaml",
         "expected aircraft:, totals: and phases: (and a fuel plan's fuel_plan:)"),
        (edited(lambda d: _drop(d, f"{P}/phases")), "plans.p.yaml",
         "expected aircraft:, totals: and phases: (and a fuel plan's fuel_plan:)"),
        (edited(lambda d: _set(d, f"{P}/aircraft", 190)), "plans.p.yaml.aircraft", "expected text"),
        (edited(lambda d: _set(d, f"{P}/fuel_plan", {"taxi_kg": 1.0})), "plans.p.yaml.fuel_plan",
         "expected exactly taxi_kg, trip_kg, contingency_kg, alternate_kg, final_reserve_kg, "
         "extra_kg, block_kg, tow_kg, lw_kg"),
        (edited(lambda d: _drop(d, f"{P}/totals/tod_nm")), "plans.p.yaml.totals",
         "expected exactly fuel_kg, time_min, cost_kg, distance_nm, toc_nm, tod_nm"),
        (edited(lambda d: _set(d, f"{P}/totals/fuel_kg", "x")), "plans.p.yaml.totals.fuel_kg",
         "expected a finite number"),
        (edited(lambda d: _set(d, f"{P}/totals/time_min", True)), "plans.p.yaml.totals.time_min",
         "expected a finite number"),
        (edited(lambda d: _set(d, f"{P}/totals/toc_nm", None)), "plans.p.yaml.totals.toc_nm",
         "expected a finite number"),
        (edited(lambda d: _set(d, f"{P}/phases", {"cruise": 1})), "plans.p.yaml.phases",
         "expected a list"),
        (edited(lambda d: _set(d, f"{P}/phases/0", 3)), "plans.p.yaml.phases[0]",
         "expected a mapping with phase: and its figures"),
        (edited(lambda d: _drop(d, f"{P}/phases/0/phase")), "plans.p.yaml.phases[0]",
         "expected a mapping with phase: and its figures"),
        (edited(lambda d: _set(d, f"{P}/phases/0/fuel_lb", 1.0)), "plans.p.yaml.phases[0]",
         "expected exactly fuel_kg, time_min, cost_kg, distance_nm"),
        (edited(lambda d: _set(d, f"{P}/phases/0/cost_kg", "1.0")),
         "plans.p.yaml.phases[0].cost_kg", "expected a finite number"),
    ],
)  # fmt: skip
@pytest.mark.parametrize("suffix", [".yml", ".json"])
def test_a_baseline_of_the_wrong_shape_names_the_place(
    tmp_path: Path, doc: Any, where: str, message: str, suffix: str
) -> None:
    path = tmp_path / f"baseline{suffix}"
    path.write_text(json.dumps(doc) if suffix == ".json" else yaml.safe_dump(doc))
    code, out, err = check(path)
    # A YAML baseline's message names the line of the key (JSON's reader gives no lines).
    place = f"{path}:{YAML_LINES[where]}" if suffix == ".yml" else f"{path}"
    assert (code, out, err) == (2, "", f"Error: {place}: {where}: {message}{REWRITE}\n")


#: The line of each place above in yaml.safe_dump's text of the broken document (keys sorted:
#: format, plans, p.yaml, aircraft, phases with its one phase on lines 6-10, then totals).
YAML_LINES = {
    "(top)": 1,
    "format": 1,  # missing: the document's first line
    "extra": 1,
    "plans": 1,  # missing: the document's first line
    "plans.p.yaml": 3,
    "plans.p.yaml.aircraft": 4,
    "plans.p.yaml.fuel_plan": 5,  # (sorted after aircraft, in the one document that has it)
    "plans.p.yaml.totals": 11,
    "plans.p.yaml.totals.fuel_kg": 14,
    "plans.p.yaml.totals.time_min": 15,
    "plans.p.yaml.totals.toc_nm": 16,
    "plans.p.yaml.phases": 5,
    "plans.p.yaml.phases[0]": 6,
    "plans.p.yaml.phases[0].cost_kg": 6,
}


@pytest.mark.parametrize(
    ("figure", "value", "what"),
    [
        ("totals/fuel_kg", -0.5, "a fuel in kg"),
        ("totals/time_min", -1, "a time in minutes"),
        ("totals/cost_kg", -2.0, "a cost in kg"),
        ("totals/distance_nm", -3.0, "a distance in nm"),
        ("totals/toc_nm", -4.0, "the top of climb's distance in nm"),
        ("totals/tod_nm", -5.0, "the top of descent's distance in nm"),
        ("phases/0/fuel_kg", -6.0, "a fuel in kg"),
        ("phases/0/time_min", -7.0, "a time in minutes"),
        ("phases/0/cost_kg", -8.0, "a cost in kg"),
        ("phases/0/distance_nm", -1e-9, "a distance in nm"),
        ("totals/fuel_kg", 1e300, "a fuel in kg"),
        ("phases/0/time_min", 1.5e9, "a time in minutes"),
        # (an integer of 400 digits overflowed float(): a traceback; found by a review)
        ("totals/distance_nm", int("9" * 400), "a distance in nm"),
        ("totals/cost_kg", 1000400000, "a cost in kg"),
    ],
)
@pytest.mark.parametrize("suffix", [".yml", ".json"])
def test_a_negative_or_absurd_figure_is_refused(
    tmp_path: Path, figure: str, value: float, what: str, suffix: str
) -> None:
    """Every figure is a fuel, time, cost or distance: none below 0 (it was compared as one),
    none above a billion (1e300 was read, and printed as a 300-digit baseline figure: found by
    a hostile-input review)."""
    doc = edited(lambda d: _set(d, f"{P}/{figure}", value))
    path = tmp_path / f"baseline{suffix}"
    path.write_text(json.dumps(doc) if suffix == ".json" else yaml.safe_dump(doc))
    code, out, err = check(path)
    where = "plans.p.yaml." + figure.replace("/0/", "[0].").replace("/", ".")
    lines = (
        dict(cost_kg=12, distance_nm=13, fuel_kg=14, time_min=15, toc_nm=16, tod_nm=17)
        if figure.startswith("totals")
        else dict(cost_kg=6, distance_nm=7, fuel_kg=8, time_min=10)
    )
    line = lines[figure.split("/")[-1]]
    place = f"{path}:{line}" if suffix == ".yml" else f"{path}"
    shown = repr(value) if len(repr(value)) <= 24 else f"{repr(value)[:12]}... (400 digits)"
    said = f"{shown} is below 0" if value < 0 else f"{shown} is above 1,000,000,000"
    message = f"{said}; allowed: a number from 0 to 1,000,000,000 ({what})"
    assert (code, out, err) == (2, "", f"Error: {place}: {where}: {message}{REWRITE}\n")


def test_zero_figures_are_read(tmp_path: Path) -> None:
    doc = edited(lambda d: _set(d, f"{P}/phases/0/distance_nm", 0))
    _set(doc, f"{P}/totals/cost_kg", -0.0)
    path = tmp_path / "baseline.yml"
    path.write_text(yaml.safe_dump(doc))
    code, out, err = check(path)
    assert (code, err) == (1, "")  # read, then compared: the plan is not in it
    assert "plan not in the baseline" in out


@pytest.mark.parametrize(
    ("name", "hint"),
    [
        ("cruize", "; did you mean 'cruise'?"),
        ("Cruise", "; did you mean 'cruise'?"),
        ("cruise#2", "; did you mean 'cruise'?"),  # a label of the report, not a stored name
        ("holding", ""),
    ],
)
@pytest.mark.parametrize("suffix", [".yml", ".json"])
def test_an_unknown_phase_name_is_a_bad_baseline(
    tmp_path: Path, name: str, hint: str, suffix: str
) -> None:
    """It was compared, as a phase no longer flown beside a phase not in the baseline (exit 1)."""
    doc = edited(lambda d: _set(d, f"{P}/phases/0/phase", name))
    path = tmp_path / f"baseline{suffix}"
    path.write_text(json.dumps(doc) if suffix == ".json" else yaml.safe_dump(doc))
    code, out, err = check(path)
    place = f"{path}:9" if suffix == ".yml" else f"{path}"
    phases = ", ".join(PHASE_NAMES)
    message = f"unknown phase {name!r}{hint} (the phases: {phases})"
    assert (code, out, err) == (
        2,
        "",
        f"Error: {place}: plans.p.yaml.phases[0].phase: {message}{REWRITE}\n",
    )


def test_an_infinite_figure_in_yaml(tmp_path: Path) -> None:
    path = tmp_path / "baseline.yaml"
    path.write_text(yaml.safe_dump(edited(lambda d: _set(d, f"{P}/totals/fuel_kg", 1e400))))
    assert ".inf" in path.read_text()
    code, out, err = check(path)
    assert (code, out) == (2, "")
    where = "plans.p.yaml.totals.fuel_kg"
    assert err == f"Error: {path}:14: {where}: expected a finite number{REWRITE}\n"


@pytest.mark.parametrize(
    ("name", "data", "message"),
    [
        ("baseline.yml", b"format: vnav-baseline/1\nplans:\n  \xe9.yaml: {}\n",
         "3: not UTF-8 text"),
        ("baseline.yml", b"format: vnav-baseline/1\nplans:\n  p.yaml: {aircraft: E190\n",
         "4: not valid YAML: expected ',' or '}', but got '<stream end>' (while parsing a flow "
         "mapping from line 3)"),
        ("baseline.yml", b"format: vnav-baseline/1\nplans: {\n  p.yaml: 1\n  q.yaml: 2}\n",
         "4: not valid YAML: expected ',' or '}', but got ':' (while parsing a flow mapping "
         "from line 2)"),
        ("baseline.json", b'{"format": "vnav-baseline/1",\n "plans": {,}}\n',
         "2: not valid JSON: Expecting property name enclosed in double quotes"),
        ("baseline.json", b'{"format": "vnav-baseline/1",\n "plans": {"p.yaml": -Infinity}}',
         "2: not valid JSON: -Infinity is not a number a baseline holds"),
        ("baseline.json", b"[" * 100_000, " not valid JSON: nested too deeply"),
    ],
)  # fmt: skip
def test_a_baseline_that_is_not_valid_text_names_the_file_and_line(
    tmp_path: Path, name: str, data: bytes, message: str
) -> None:
    path = tmp_path / name
    path.write_bytes(data)
    code, out, err = check(path)
    assert (code, out, err) == (2, "", f"Error: {path}:{message}\n")


def test_a_baseline_too_large_to_be_one(tmp_path: Path) -> None:
    path = tmp_path / "baseline.yml"
    with path.open("wb") as stream:
        stream.truncate(MAX_BASELINE_BYTES + 1)  # sparse: nothing is written
    code, out, err = check(path)
    assert (code, out, err) == (2, "", f"Error: {path}: larger than 16 MiB; not a baseline\n")


def test_a_baseline_that_cannot_be_opened(tmp_path: Path) -> None:
    path = tmp_path / "baseline.yml"
    os.symlink(path.name, path)  # a link to itself: ELOOP on open
    code, out, err = check(path)
    assert (code, out) == (2, "")
    assert err == f"Error: {path}: cannot read the baseline: Too many levels of symbolic links\n"
