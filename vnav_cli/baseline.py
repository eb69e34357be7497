"""Baselines of costed flights for `vnav check`: their figures, their file, and what moved.

A baseline holds, per plan file name, the rounded figures of the flight and of each phase. It is
meant to be committed beside the plans and read in a diff, so it is written with sorted keys,
plans in name order, phases in flight order and one line per phase (YAML) or per figure (JSON).
"""

from __future__ import annotations

import functools
import json
import math
import os
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from vnav_cli import strict_json
from vnav_cli.engine.result import PHASE_NAMES
from vnav_cli.errors import EXIT_RESULT, VnavError, encoding_hint
from vnav_cli.outputs import reason, show, write_text
from vnav_cli.safe_yaml import Rules, compose, plain, record_lines

if TYPE_CHECKING:
    from vnav_cli.engine.result import FlightResult

FORMAT = "vnav-baseline/1"
SUFFIXES = (".yaml", ".yml", ".json")
MAX_BASELINE_BYTES = 16 << 20
DEFAULT_RTOL_PCT = 0.1
TOTAL_FIGURES = ("fuel_kg", "time_min", "cost_kg", "distance_nm", "toc_nm", "tod_nm")
PHASE_FIGURES = ("fuel_kg", "time_min", "cost_kg", "distance_nm")
#: A plan with zfw_kg's fuel plan (vnav_cli/fuel_plan.py's FuelPlan), each in kg: what a change
#: of taxi_kg, reserves or the alternate moves, and the 2,000 ft totals do not show.
FUEL_PLAN_FIGURES = (
    "taxi_kg", "trip_kg", "contingency_kg", "alternate_kg", "final_reserve_kg", "extra_kg",
    "block_kg", "tow_kg", "lw_kg",
)  # fmt: skip
#: Decimals each figure is stored with (the same as vnav cost's JSON).
DECIMALS: Mapping[str, int] = MappingProxyType(
    {"fuel_kg": 2, "time_min": 3, "cost_kg": 2, "distance_nm": 2, "toc_nm": 2, "tod_nm": 2}
    | dict.fromkeys(FUEL_PLAN_FIGURES, 2)
)
#: A move no larger than this is never a failure, whatever --rtol says: what vnav cost's table
#: shows is 0.1 kg, 0.01 min and 0.1 nm, so a figure near 0 cannot fail on rounding alone.
ABS_FLOOR: Mapping[str, float] = MappingProxyType(
    {"fuel_kg": 0.1, "time_min": 0.01, "cost_kg": 0.1, "distance_nm": 0.1, "toc_nm": 0.1,
     "tod_nm": 0.1} | dict.fromkeys(FUEL_PLAN_FIGURES, 0.1)
)  # fmt: skip
_HEADER = (
    "# vnav check baseline: the figures of the flight plans beside it, keyed by file name.\n"
    "# Rewrite it with `vnav check PLAN... --baseline FILE --update`, and review the diff.\n"
)


class BaselineError(VnavError):
    """A baseline file that cannot be read, written or is not valid."""


class BaselineWriteError(BaselineError):
    """The baseline could not be written (full disk): the check ran."""

    exit_code = EXIT_RESULT


@dataclass(frozen=True)
class Entry:
    """One plan's figures: the aircraft, the totals, and (phase, figures) in flight order."""

    aircraft: str
    totals: Mapping[str, float]
    phases: tuple[tuple[str, Mapping[str, float]], ...]
    fuel_plan: Mapping[str, float] | None = None  # a plan with zfw_kg's (FUEL_PLAN_FIGURES)

    def labelled_phases(self) -> dict[str, Mapping[str, float]]:
        """The phases by label: a phase flown again (cruise after a step climb) is 'cruise#2'."""
        seen: dict[str, int] = {}
        out: dict[str, Mapping[str, float]] = {}
        for name, figures in self.phases:
            seen[name] = seen.get(name, 0) + 1
            out[name if seen[name] == 1 else f"{name}#{seen[name]}"] = figures
        return out


@dataclass(frozen=True)
class Difference:
    """A figure that moved, or a plan or phase that appeared or disappeared."""

    plan: str
    where: str  # "total", a phase label, or "" for the plan itself
    figure: str  # a figure such as fuel_kg, "aircraft", or "" for a plan or phase
    baseline: float | str | None
    now: float | str | None
    fails: bool
    note: str

    @property
    def change(self) -> float | None:
        """now - baseline, for a figure."""
        if isinstance(self.baseline, float) and isinstance(self.now, float):
            return self.now - self.baseline
        return None

    @property
    def change_pct(self) -> float | None:
        """The change in % of the baseline (None for a baseline of 0)."""
        change = self.change
        if change is None or not isinstance(self.baseline, float) or self.baseline == 0.0:
            return None
        return 100.0 * change / abs(self.baseline)


def _round(value: float, figure: str) -> float:
    if not math.isfinite(value):  # never written: the next check would refuse the baseline
        raise BaselineError(f"{figure}: {float(value)!r} is not a finite number")
    return round(float(value), DECIMALS[figure]) + 0.0  # + 0.0 turns -0.0 into 0.0


def entry_of(result: FlightResult) -> Entry:
    """The baseline figures of a costed flight, rounded as they are stored."""
    t = result.totals
    totals = {f: _round(getattr(t, f), f) for f in TOTAL_FIGURES}
    phases = []
    for p in result.phases:
        cost_kg = p.fuel_kg + result.cost_index_kg_h * p.time_s / 3600.0
        raw = {"fuel_kg": p.fuel_kg, "time_min": p.time_min, "cost_kg": cost_kg}
        raw["distance_nm"] = p.distance_nm
        phases.append((p.phase, MappingProxyType({f: _round(raw[f], f) for f in PHASE_FIGURES})))
    fp = result.fuel_plan
    fuel_plan = None
    if fp is not None:
        fuel_plan = MappingProxyType({f: _round(getattr(fp, f), f) for f in FUEL_PLAN_FIGURES})
    return Entry(result.aircraft, MappingProxyType(totals), tuple(phases), fuel_plan)


# --- comparison ----------------------------------------------------------------------------------


def _figures(
    plan: str, where: str, old: Mapping[str, float], new: Mapping[str, float], rtol_pct: float
) -> list[Difference]:
    out = []
    for figure in old:
        a, b = old[figure], new[figure]
        if a == b:
            continue
        allowed = max(rtol_pct / 100.0 * abs(a), ABS_FLOOR[figure])
        # The factor keeps a move of exactly the allowed amount (0.1 kg in binary) within it.
        fails = abs(b - a) > allowed * (1.0 + 1e-9)
        note = "beyond tolerance" if fails else "within tolerance"
        out.append(Difference(plan, where, figure, a, b, fails, note))
    return out


#: Where a fuel plan's figures are, in a Difference (beside "total" and the phases' labels).
FUEL_PLAN = "fuel plan"


def compare(
    baseline: Mapping[str, Entry], current: Mapping[str, Entry], rtol_pct: float
) -> list[Difference]:
    """Every difference of the current figures from the baseline, plan by plan in name order."""
    out: list[Difference] = []
    for plan in sorted(set(baseline) | set(current)):
        if plan not in baseline:
            out.append(Difference(plan, "", "", None, None, True, "plan not in the baseline"))
            continue
        if plan not in current:
            note = "plan in the baseline, not given"
            out.append(Difference(plan, "", "", None, None, True, note))
            continue
        old, new = baseline[plan], current[plan]
        if old.aircraft != new.aircraft:
            out.append(
                Difference(plan, "", "aircraft", old.aircraft, new.aircraft, True, "other aircraft")
            )
        out.extend(_figures(plan, "total", old.totals, new.totals, rtol_pct))
        if old.fuel_plan is not None and new.fuel_plan is not None:
            out.extend(_figures(plan, FUEL_PLAN, old.fuel_plan, new.fuel_plan, rtol_pct))
        elif old.fuel_plan is not None or new.fuel_plan is not None:
            note = "fuel plan not in the baseline" if old.fuel_plan is None else "no fuel plan now"
            out.append(Difference(plan, FUEL_PLAN, "", None, None, True, note))
        old_phases, new_phases = old.labelled_phases(), new.labelled_phases()
        # Flight order: the current phases, then those no longer flown in the baseline's order.
        for label in [*new_phases, *(p for p in old_phases if p not in new_phases)]:
            if label not in old_phases:
                note = "phase not in the baseline"
                out.append(Difference(plan, label, "", None, None, True, note))
            elif label not in new_phases:
                note = "phase no longer flown"
                out.append(Difference(plan, label, "", None, None, True, note))
            else:
                out.extend(_figures(plan, label, old_phases[label], new_phases[label], rtol_pct))
    return out


# --- the file ------------------------------------------------------------------------------------


def _check_suffix(path: Path) -> str:
    suffix = path.suffix.lower()
    if suffix not in SUFFIXES:
        raise BaselineError(f"{path}: a baseline file name ends in {', '.join(SUFFIXES)}")
    return suffix


def to_text(entries: Mapping[str, Entry], suffix: str) -> str:
    """The baseline file's text (YAML for .yaml/.yml, JSON for .json), stable byte for byte."""
    plans = {
        name: {
            "aircraft": e.aircraft,
            "totals": {k: v + 0.0 for k, v in e.totals.items()},  # + 0.0: no -0.0
            "phases": [
                _Flow({"phase": phase, **{k: v + 0.0 for k, v in figures.items()}})
                for phase, figures in e.phases
            ],
            **(
                {}
                if e.fuel_plan is None
                else {"fuel_plan": {k: v + 0.0 for k, v in e.fuel_plan.items()}}
            ),
        }
        for name, e in sorted(entries.items())
    }
    doc = {"format": FORMAT, "plans": plans}
    if suffix == ".json":
        return json.dumps(doc, indent=2, sort_keys=True, ensure_ascii=False) + "\n"
    import yaml

    body = yaml.dump(
        doc,
        Dumper=_dumper(),
        sort_keys=True,
        allow_unicode=True,
        default_flow_style=False,
        width=200,
    )
    return _HEADER + body


def write_baseline(path: Path, entries: Mapping[str, Entry]) -> None:
    """Write the baseline file, replacing it at once so that a failure leaves the old one.

    Only a missing file or a vnav baseline is written: never a plan, a docker-compose.yml or a
    device that happens to be named.
    """
    text = to_text(entries, _check_suffix(path))
    check_replaceable(path)
    write_text(path, text, "cannot write the baseline", BaselineWriteError)


#: How a baseline file says what it is, in YAML or JSON.
_FORMAT_LINE = re.compile(
    rf"""^\s*["']?format["']?\s*:\s*["']?{re.escape(FORMAT)}["']?\s*,?\s*$""", re.M
)


def _says_baseline(text: str, path: Path) -> bool:
    """True when text is a document with format: vnav-baseline/1 (or has that line, if broken)."""
    try:
        is_json = path.suffix.lower() == ".json"
        doc = _parse_json(text, path) if is_json else _parse_yaml(text, path)[0]
    except BaselineError:
        return _FORMAT_LINE.search(text) is not None
    return isinstance(doc, dict) and doc.get("format") == FORMAT


def check_replaceable(path: Path) -> None:
    """BaselineError unless path is missing or holds a vnav baseline (`format: vnav-baseline/1`)."""
    if not os.path.lexists(path):
        return
    what = "not a regular file"
    if path.is_file():
        try:
            with path.open("rb") as stream:
                data = stream.read(MAX_BASELINE_BYTES + 1)
        except OSError as exc:
            raise BaselineError(f"{show(path)}: cannot read the baseline: {reason(exc)}") from None
        text = data.decode("utf-8", "replace")
        if len(data) <= MAX_BASELINE_BYTES and _says_baseline(text, path):
            return
        what = f"not a vnav baseline (no 'format: {FORMAT}' line)"
    raise BaselineError(
        f"{show(path)}: {what}; --update writes only a missing file or a baseline: give "
        "another --baseline"
    )


def read_baseline(path: Path) -> dict[str, Entry]:
    """The entries of a baseline file; BaselineError names the file and what is wrong."""
    suffix = _check_suffix(path)
    try:
        with path.open("rb") as stream:
            data = stream.read(MAX_BASELINE_BYTES + 1)
    except FileNotFoundError:
        raise BaselineError(
            f"{path}: no such baseline; write it with --update and commit it"
        ) from None
    except OSError as exc:
        raise BaselineError(f"{path}: cannot read the baseline: {exc.strerror or exc}") from None
    if len(data) > MAX_BASELINE_BYTES:
        raise BaselineError(f"{path}: larger than {MAX_BASELINE_BYTES >> 20} MiB; not a baseline")
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise BaselineError(f"{path}:{line}: not UTF-8 text{encoding_hint(data)}") from None
    if suffix == ".json":  # (json gives no lines: its messages name the key path, or a line)
        return _entries(_parse_json(text, path), path, None)
    doc, lines = _parse_yaml(text, path)
    return _entries(doc, path, lines)


def _parse_json(text: str, path: Path) -> Any:
    try:
        return strict_json.loads(text, "is not a number a baseline holds")
    except json.JSONDecodeError as exc:
        raise BaselineError(f"{path}:{exc.lineno}: not valid JSON: {exc.msg}") from None
    except ValueError as exc:  # NaN or Infinity, a key given twice, a number too small
        line = strict_json.problem_line(text)
        where = f"{path}:{line}" if line else f"{path}"
        raise BaselineError(f"{where}: not valid JSON: {exc}") from None
    except RecursionError:
        raise BaselineError(f"{path}: not valid JSON: nested too deeply") from None


#: How a YAML baseline is read (vnav_cli/safe_yaml.py): a duplicate plan key is refused, so that
#: a tampered first copy cannot hide behind a good second one.
_YAML_RULES = Rules(
    BaselineError,
    "a baseline",
    syntax="not valid YAML",
    max_nodes=2_000_000,
    max_items=100_000,
    key_example="fuel_kg, or a plan's file name",
)


def _parse_yaml(text: str, path: Path) -> tuple[Any, dict[str, int]]:
    """The document and the line of each key path in it ('plans.p.yaml.phases[0].fuel_kg')."""
    root = compose(text, str(path), _YAML_RULES)
    lines: dict[str, int] = {"": 1 if root is None else root.line}
    if root is not None:
        record_lines(root, "", lines)
    return (None if root is None else plain(root)), lines


def _entries(doc: Any, path: Path, lines: Mapping[str, int] | None) -> dict[str, Entry]:
    def fail(where: str, message: str, at: str | None = None) -> BaselineError:
        """The error of key path `where`, at the line of key path `at` (default: where itself;
        a path not in the file, such as a missing key, is at the document's first line)."""
        shown = where if where.isprintable() and len(where) < 200 else repr(where[:200])
        place = str(path)
        if lines is not None:
            line = lines.get(where if at is None else at, lines[""])
            place = f"{path}:{line}"
        return BaselineError(f"{place}: {shown}: {message}; rewrite it with --update")

    if not isinstance(doc, dict):
        raise fail("(top)", f"expected a mapping with format: {FORMAT} and plans:", at="")
    if doc.get("format") != FORMAT:
        raise fail("format", f"expected {FORMAT}", at="format" if "format" in doc else "")
    unknown = sorted(map(str, set(doc) - {"format", "plans"}))
    if unknown:
        what = "unknown key" if len(unknown) == 1 else "unknown keys"
        raise fail(", ".join(unknown), f"{what}; a baseline holds format and plans", at=unknown[0])
    if "plans" not in doc:
        raise fail("plans", "missing: expected a mapping of plan file names to figures", at="")
    plans = doc["plans"]
    if not isinstance(plans, dict):
        raise fail("plans", "expected a mapping of plan file names to figures")
    out: dict[str, Entry] = {}
    for name, item in plans.items():
        where = f"plans.{name}"
        if not isinstance(item, dict) or set(item) - {"fuel_plan"} != {
            "aircraft",
            "totals",
            "phases",
        }:
            raise fail(
                where, "expected aircraft:, totals: and phases: (and a fuel plan's fuel_plan:)"
            )
        if not isinstance(item["aircraft"], str):
            raise fail(f"{where}.aircraft", "expected text")
        totals = _numbers(item["totals"], TOTAL_FIGURES, f"{where}.totals", fail)
        if not isinstance(item["phases"], list):
            raise fail(f"{where}.phases", "expected a list")
        phases = []
        for i, phase in enumerate(item["phases"]):
            at = f"{where}.phases[{i}]"
            if not isinstance(phase, dict) or not isinstance(phase.get("phase"), str):
                raise fail(at, "expected a mapping with phase: and its figures")
            if phase["phase"] not in PHASE_NAMES:
                raise fail(f"{at}.phase", _unknown_phase(phase["phase"]))
            figures = {k: v for k, v in phase.items() if k != "phase"}
            phases.append((phase["phase"], _numbers(figures, PHASE_FIGURES, at, fail)))
        fuel_plan = None
        if "fuel_plan" in item:
            fuel_plan = _numbers(item["fuel_plan"], FUEL_PLAN_FIGURES, f"{where}.fuel_plan", fail)
        out[str(name)] = Entry(item["aircraft"], totals, tuple(phases), fuel_plan)
    return out


def _unknown_phase(name: str) -> str:
    """Why a phase name is refused: a misspelt one would read as a phase added and one removed."""
    import difflib

    close = difflib.get_close_matches(name, PHASE_NAMES, n=1, cutoff=0.6)
    hint = f"; did you mean '{close[0]}'?" if close else ""
    shown = show(name)[:60]
    return f"unknown phase {shown!r}{hint} (the phases: {', '.join(PHASE_NAMES)})"


def _numbers(
    value: Any, figures: Sequence[str], where: str, fail: Any
) -> MappingProxyType[str, float]:
    if not isinstance(value, dict) or set(value) != set(figures):
        raise fail(where, f"expected exactly {', '.join(figures)}")
    for figure in figures:
        x = value[figure]
        number = isinstance(x, int | float) and not isinstance(x, bool)
        if not number or (isinstance(x, float) and not math.isfinite(x)):
            raise fail(f"{where}.{figure}", "expected a finite number")
        # Every figure is a fuel, a time, a cost (fuel plus cost index, at least 0, times time),
        # a distance along the route or a fuel plan's weight: none can be below 0. (An integer
        # is compared as it is: 400 nines overflow a float.)
        if not 0 <= x <= MAX_FIGURE:
            allowed = f"allowed: a number from 0 to {MAX_FIGURE:,.0f} ({_WHAT[figure]})"
            what = f"{_number_text(x)} is " + ("below 0" if x < 0 else f"above {MAX_FIGURE:,.0f}")
            raise fail(f"{where}.{figure}", f"{what}; {allowed}")
    return MappingProxyType({f: float(value[f]) + 0.0 for f in figures})


def _number_text(x: float) -> str:
    """A figure as the file gives it, a long integer's first digits and its length."""
    text = repr(x)
    return text if len(text) <= 24 else f"{text[:12]}... ({len(text.lstrip('-'))} digits)"


#: The largest figure a baseline holds: a thousand times any flight's fuel (kg), time (min), cost
#: (kg, at the highest cost index) or distance (nm). A baseline edited to 1e300 was read, and
#: its 300-digit figure printed as the baseline's (found by a hostile-input review).
MAX_FIGURE = 1e9
#: What each figure is, for messages.
_WHAT: Mapping[str, str] = MappingProxyType(
    {"fuel_kg": "a fuel in kg", "time_min": "a time in minutes", "cost_kg": "a cost in kg",
     "distance_nm": "a distance in nm", "toc_nm": "the top of climb's distance in nm",
     "tod_nm": "the top of descent's distance in nm"}
    | dict.fromkeys(FUEL_PLAN_FIGURES, "a fuel plan's fuel in kg")
    | {"tow_kg": "a fuel plan's take-off weight in kg",
       "lw_kg": "a fuel plan's landing weight in kg"}
)  # fmt: skip


# --- YAML ----------------------------------------------------------------------------------------
# PyYAML is imported only when a baseline is read or written: `vnav --help` stays light.


class _Flow(dict):
    """A mapping written on one line: one phase per line reads as a table in a diff."""


@functools.cache
def _dumper() -> type:
    """A safe dumper that writes phases on one line each and never writes an alias."""
    import yaml

    class Dumper(yaml.SafeDumper):
        def ignore_aliases(self, data: Any) -> bool:
            return True

    def represent_flow(dumper: yaml.SafeDumper, data: _Flow) -> yaml.Node:
        return dumper.represent_mapping("tag:yaml.org,2002:map", data, flow_style=True)

    Dumper.add_representer(_Flow, represent_flow)
    return Dumper
