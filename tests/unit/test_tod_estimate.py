"""The first TOD estimate (engine/closing.py): its first closing pass ends within the tolerance
for nearly every flight. Before the estimate was corrected for the weight at the TOD and flew
the step climbs, about half of the still-air flights and nearly none with step climbs closed
at the first pass; each miss is one more descent and en-route cut for its whole batch."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from vnav_cli.engine import closing
from vnav_cli.engine.api import cost_many
from vnav_cli.engine.result import FlightResult
from vnav_cli.plan import StepClimb, read_plan
from vnav_cli.route import build_route

ROOT = Path(__file__).resolve().parents[2]


def _first_pass_errors_nm(monkeypatch: pytest.MonkeyPatch, name: str, plans: Any) -> np.ndarray:
    """Cost the plans (variants of a sample plan) as one batch: where each first closing pass's
    descent ends, against the destination (nm; within the tolerance: -0.1..0)."""
    base, pdb = read_plan(ROOT / "flightplans" / name)
    route = build_route(base.places())
    errors: list[float] = []
    after_estimate = [False]
    descend = closing.descend

    def watched(run: Any, state: Any, mask: np.ndarray, log: Any) -> Any:
        end = descend(run, state, mask, log)
        if not isinstance(log, closing.Discard) and after_estimate[0]:
            errors.extend((end.distance_nm - run.inputs.length_nm)[mask].tolist())
        after_estimate[0] = isinstance(log, closing.Discard)
        return end

    monkeypatch.setattr(closing, "descend", watched)
    variants = plans(base)
    results = cost_many(pdb, variants, [route] * len(variants))
    assert all(isinstance(r, FlightResult) for r in results)
    return np.array(errors)


def _closed(errors_nm: np.ndarray) -> float:
    return float(np.mean((errors_nm >= -0.1) & (errors_nm <= 1e-6)))


def test_still_air_flights_close_at_the_first_pass(monkeypatch: pytest.MonkeyPatch) -> None:
    def plans(base: Any) -> list[Any]:
        return [
            replace(base, weight_kg=w, cruise_altitude_ft=a)
            for w in (38000.0, 41000.0, 44000.0, 47000.0, 50000.0)
            for a in (29000.0, 31000.0, 33000.0, 35000.0, 37000.0)
        ]

    errors = _first_pass_errors_nm(monkeypatch, "e190-cyul-cyvr-4.yaml", plans)
    assert len(errors) == 25
    assert _closed(errors) >= 0.9, np.round(errors, 3)


def test_flights_with_step_climbs_close_at_the_first_pass(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The estimate descends from the last step's altitude, after a cruise at each level and
    the step climbs between (it descended from the TOC altitude: 5-28 nm short)."""

    def plans(base: Any) -> list[Any]:
        return [
            replace(
                base,
                weight_kg=w,
                cruise_altitude_ft=33000.0,
                step_climbs=tuple(
                    StepClimb(at, 33000.0 + 2000.0 * (k + 1), 0) for k, at in enumerate(ats)
                ),
            )
            for w in (40000.0, 44000.0, 48000.0)
            for ats in ((500.0,), (900.0,), (1500.0,), (400.0, 1000.0), (700.0, 1400.0))
        ]

    errors = _first_pass_errors_nm(monkeypatch, "e190-cyul-cyvr-4.yaml", plans)
    assert len(errors) == 15
    assert _closed(errors) >= 0.9, np.round(errors, 3)


def test_flights_along_an_isa_profile_close_at_the_first_pass(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The A321 sample's deviation runs from -5 C to +8 C along the route: the estimate takes
    the descent where it is flown, not at the route's start (it ended 1.2 nm short)."""

    def plans(base: Any) -> list[Any]:
        return [replace(base, weight_kg=w) for w in (80000.0, 85000.0, 90000.0)]

    errors = _first_pass_errors_nm(monkeypatch, "a321-kjfk-klax.yaml", plans)
    assert _closed(errors) == 1.0, np.round(errors, 3)


class _Length:
    """A route of another length (its track and positions as the route's own)."""

    def __init__(self, route: Any, length_nm: float) -> None:
        self._route, self.length_nm = route, length_nm

    def __getattr__(self, name: str) -> Any:
        return getattr(self._route, name)


@pytest.mark.parametrize(("length_nm", "flown_ft"), [(317.0, 37000.0), (312.0, 36000.0)])
def test_a_route_that_fits_along_an_isa_profile_is_flown_at_its_altitude(
    length_nm: float, flown_ft: float
) -> None:
    """An ISA from +15 C at the origin to -10 C at 400 nm: the descent's length was estimated
    at the origin's deviation, 1.2 nm too long, and a 317 nm route that the engine closes at
    FL370 was flown at FL360 as "too short" for FL370. Now the estimate takes the descent where
    it is flown, and a route that fits only within FIT_SLACK_NM is tried all the same."""
    base, pdb = read_plan(ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml")
    plan = replace(base, cruise_altitude_ft=37000.0, isa_profile=((0.0, 15.0), (400.0, -10.0)))
    route = _Length(build_route(base.places()), length_nm)
    (result,) = cost_many(pdb, [plan], [route])
    assert isinstance(result, FlightResult)
    assert result.cruise_altitude_ft == flown_ft
    too_short = [w for w in result.warnings if "too short for the planned cruise" in w]
    assert bool(too_short) == (flown_ft < 37000.0)
