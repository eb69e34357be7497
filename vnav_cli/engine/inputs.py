"""The plans of a batch as arrays, built once: the engine's only loop over plans."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields, replace
from operator import attrgetter
from typing import Any

import numpy as np

from vnav_cli.weather.along import FieldAlong, fields_along
from vnav_cli.wind import WindSampler, interp_rows, padded


@dataclass(frozen=True)
class IsaSampler:
    """ISA deviation (C) along each flight's route: a constant or a profile, on flat arrays.

    Row i holds flight i's profile points (`at_nm` ascending, `isa_dev_c`), padded with +inf
    distances and the last value; a constant is a profile of one point. Between points the
    deviation is linear; before the first and after the last it is held (FlightPlan.isa_dev_at).
    """

    at_nm: np.ndarray  # (flights, points)
    isa_dev_c: np.ndarray  # (flights, points)
    field: FieldAlong | None = None  # flights through a gridded field: its temperatures

    @property
    def constant(self) -> bool:
        """Every flight has one deviation for its whole route (and at every altitude)."""
        return self.at_nm.shape[1] == 1 and self.field is None

    @property
    def varies(self) -> np.ndarray:
        """Per flight: its deviation changes along the route (a profile, or a field)."""
        out = np.isfinite(self.at_nm[:, 1:]).any(axis=1)
        if self.field is not None and len(self.field.rows):
            out[self.field.rows] = True
        return out

    def at(
        self,
        distance_nm: np.ndarray,
        altitude_ft: np.ndarray,
        elapsed_s: np.ndarray | None,
    ) -> np.ndarray:
        """The deviation of each flight at its distance along the route and its altitude; a
        flight through a field at the time since 2,000 ft (None: no flight flies a field)."""
        out = interp_rows(self.at_nm, self.isa_dev_c, distance_nm)
        f = self.field
        if f is not None and len(f.rows):
            out = np.array(out)
            out[f.rows] = f.sample(distance_nm, altitude_ft, elapsed_s)[2]
        return out

    def take(self, rows: np.ndarray, field: FieldAlong | None = None) -> IsaSampler:
        """These rows; `field`: this sampler's field of them, taken already (shared with the
        wind's, so that a place's wind and temperature are sampled once)."""
        if field is None and self.field is not None:
            field = self.field.take(rows)
        return IsaSampler(self.at_nm[rows], self.isa_dev_c[rows], field)


@dataclass(frozen=True)
class FlightInputs:
    """One row per flight: the plan's figures, its route length, its steps, ISA and wind."""

    plans: tuple[Any, ...]  # the FlightPlans, for names and messages
    length_nm: np.ndarray
    weight_kg: np.ndarray
    cruise_altitude_ft: np.ndarray
    cruise_mach: np.ndarray
    climb_ias_kt: np.ndarray
    climb_mach: np.ndarray
    descent_mach: np.ndarray
    descent_ias_kt: np.ndarray
    low_climb_ias_kt: np.ndarray  # 250 kt below 10,000 ft, or the climb IAS if lower
    low_descent_ias_kt: np.ndarray
    spacing_nm: np.ndarray
    tolerance_nm: np.ndarray
    cost_index_kg_h: np.ndarray
    step_at_nm: np.ndarray  # (flights, steps), +inf padded
    step_altitude_ft: np.ndarray  # (flights, steps)
    isa: IsaSampler
    wind: WindSampler

    @property
    def m(self) -> int:
        return len(self.plans)

    def take(self, rows: np.ndarray, **arrays: np.ndarray) -> FlightInputs:
        """These rows (repeats allowed), with some arrays replaced (e.g. cruise_altitude_ft)."""
        out: dict[str, Any] = {}
        field = None if self.isa.field is None else self.isa.field.take(rows)
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "plans":
                out[f.name] = tuple(value[i] for i in rows)
            elif f.name in ("isa", "wind"):
                out[f.name] = value.take(rows, field)
            else:
                out[f.name] = value[rows]
        out.update(arrays)
        return replace(self, **out)


#: The plan figures the engine reads, each as an array of all flights.
_FIGURES = (
    "weight_kg", "cruise_altitude_ft", "cruise_mach", "climb_ias_kt", "climb_mach",
    "descent_mach", "descent_ias_kt", "low_ias_kt", "waypoint_spacing_nm", "tolerance_nm",
    "cost_index_kg_h",
)  # fmt: skip
_figures = attrgetter(*_FIGURES)


def flight_inputs(
    plans: Sequence[Any],
    routes: Sequence[Any],
) -> FlightInputs:
    """Arrays of the plans' figures (FlightPlan objects) and their routes' lengths."""
    # (one pass over the plans for every figure: one row of figures a plan)
    table = np.array([_figures(p) for p in plans], dtype=np.float64).reshape(-1, len(_FIGURES))
    figure = dict(zip(_FIGURES, table.T, strict=True))
    low = figure["low_ias_kt"]
    climb_ias, descent_ias = figure["climb_ias_kt"], figure["descent_ias_kt"]
    n_steps = max((len(p.step_climbs) for p in plans), default=0)
    step_at = np.full((len(plans), n_steps), np.inf)
    step_alt = np.zeros((len(plans), n_steps))
    if n_steps:
        for i, p in enumerate(plans):
            for j, s in enumerate(p.step_climbs):
                step_at[i, j], step_alt[i, j] = s.at_nm, s.altitude_ft
    # a constant deviation is a profile of one point
    profiles = [getattr(p, "isa_profile", ()) for p in plans]
    if any(profiles):
        one = [((0.0, float(p.isa_dev_at(0.0))),) for p in plans]
        at, isa = padded([pr or o for pr, o in zip(profiles, one, strict=True)])
    else:
        at = np.zeros((len(plans), 1))
        isa = np.array([float(p.isa_dev_at(0.0)) for p in plans]).reshape(-1, 1)
    field = fields_along(plans, routes)
    return FlightInputs(
        plans=tuple(plans),
        length_nm=np.array([float(r.length_nm) for r in routes], dtype=np.float64),
        weight_kg=figure["weight_kg"],
        cruise_altitude_ft=figure["cruise_altitude_ft"],
        cruise_mach=figure["cruise_mach"],
        climb_ias_kt=climb_ias,
        climb_mach=figure["climb_mach"],
        descent_mach=figure["descent_mach"],
        descent_ias_kt=descent_ias,
        low_climb_ias_kt=np.minimum(low, climb_ias),
        low_descent_ias_kt=np.minimum(low, descent_ias),
        spacing_nm=figure["waypoint_spacing_nm"],
        tolerance_nm=figure["tolerance_nm"],
        cost_index_kg_h=figure["cost_index_kg_h"],
        step_at_nm=step_at,
        step_altitude_ft=step_alt,
        isa=IsaSampler(at, isa, field),
        wind=WindSampler([getattr(p, "wind", None) for p in plans], routes, field),
    )
