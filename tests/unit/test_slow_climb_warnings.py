"""The warning for climb bands slower than 300 ft/min: one for each run of them in one phase,
naming the run's altitudes, weights and rates, as the segments flown show them."""

from __future__ import annotations

import re
from pathlib import Path

from vnav_cli.costing import cost_plan_text
from vnav_cli.overrides import Override
from vnav_cli.planning.candidates import REASON_TOC, Profile, judge

ROOT = Path(__file__).resolve().parents[2]
A333 = ROOT / "flightplans" / "a333-klax-kmsp-5.yaml"  # climbs slowly near FL300 as it is
SLOW = re.compile(r"(?P<phase>[a-z_0-9]+): the climb through (?P<lo>\d+)-(?P<hi>\d+) ft at ")


def _cost(**sets: str) -> object:
    overrides = [Override(k, v, f"--set {k}={v}") for k, v in sets.items()]
    return cost_plan_text(A333.read_text(encoding="utf-8"), str(A333), overrides)


def _runs(result: object) -> list[tuple[str, float, float, float, float]]:
    """Each run of slow climb bands in the segments: (phase, lowest band's lower edge, highest
    band's upper edge, slowest and fastest rate ft/min)."""
    runs: list[list[object]] = []
    previous = None
    for k, s in enumerate(result.segments):  # type: ignore[attr-defined]
        climbing = s.phase.startswith("climb_") or s.phase == "step_climb"
        if not climbing or s.time_s <= 0.0 or s.end_altitude_ft <= s.start_altitude_ft:
            continue
        rate = (s.end_altitude_ft - s.start_altitude_ft) / (s.time_s / 60.0)
        if rate >= 300.0:
            continue
        lower = (s.start_altitude_ft + 1e-6) // 1000.0 * 1000.0
        if previous == (k - 1, s.phase):
            run = runs[-1]
            run[2], run[3], run[4] = lower + 1000.0, min(run[3], rate), max(run[4], rate)
        else:
            runs.append([s.phase, lower, lower + 1000.0, rate, rate])
        previous = (k, s.phase)
    return [tuple(r) for r in runs]  # type: ignore[misc]


def test_a_heavy_climb_near_the_ceiling_says_so_once_a_phase() -> None:
    result = _cost(weight_kg="225000", cruise_altitude_ft="39000")
    slow = [w for w in result.warnings if SLOW.match(w)]  # type: ignore[attr-defined]
    runs = _runs(result)
    assert len(runs) >= 2 and len(slow) == len(runs)  # (a dozen bands, two phases)
    for warning, (phase, lo, hi, least_fpm, most_fpm) in zip(slow, runs, strict=True):
        m = SLOW.match(warning)
        assert m is not None and m["phase"] == phase
        assert (float(m["lo"]), float(m["hi"])) == (lo, hi) and hi - lo > 1000.0
        assert f"is only {least_fpm:.0f} to {most_fpm:.0f} ft/min" in warning
        assert warning.endswith("at these weights and temperatures")
    # the optimizer leaves such a profile out for its slow climb to the top of climb
    outcome = judge(result, Profile(39000.0, 0.82), _plan())  # type: ignore[arg-type]
    assert outcome.reason == REASON_TOC


def test_a_single_slow_band_keeps_its_own_words() -> None:
    result = _cost()
    (slow,) = [w for w in result.warnings if SLOW.match(w)]  # type: ignore[attr-defined]
    (run,) = _runs(result)
    assert run[2] - run[1] == 1000.0
    assert slow.endswith(
        f"is only {run[3]:.0f} ft/min: above the aircraft's climb capability "
        "at this weight and temperature"
    )


def _plan() -> object:
    from vnav_cli.plan import read_plan

    return read_plan(A333)[0]


def test_a_flight_cruised_lower_names_each_slow_band_once() -> None:
    """A route too short for the planned altitude is flown at lower ones too: the climbs to
    them share the planned climb's lower bands, which are warned about once, as at the planned
    altitude (a climb in still air does not depend on the destination)."""
    planned = _cost(weight_kg="225000", cruise_altitude_ft="39000")
    lower = _cost(weight_kg="225000", cruise_altitude_ft="39000", destination="KPHX")
    assert lower.cruise_altitude_ft < 39000.0  # type: ignore[attr-defined]
    slow = [w for w in lower.warnings if SLOW.match(w)]  # type: ignore[attr-defined]
    assert slow == [w for w in planned.warnings if SLOW.match(w)]  # type: ignore[attr-defined]
    spans = [(m["phase"], float(m["lo"]), float(m["hi"])) for m in map(SLOW.match, slow) if m]
    for k, (phase, lo, hi) in enumerate(spans):  # no band in two warnings of one phase
        assert all(p != phase or h <= lo or low >= hi for p, low, h in spans[k + 1 :])
