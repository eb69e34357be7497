"""The result of costing a flight: segments, phases in flight order, totals and warnings."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

#: The phase names, in the order they can occur (cruise and step_climb alternate as flown).
PHASE_NAMES = (
    "climb_ias_250",
    "acceleration",
    "climb_ias",
    "climb_mach",
    "cruise",
    "step_climb",
    "descent_mach",
    "descent_ias",
    "deceleration",
    "descent_ias_250",
)


@dataclass(frozen=True, slots=True)
class Segment:
    """One band, partial band, speed change or cruise leg of the trajectory."""

    phase: str
    start_nm: float
    end_nm: float
    start_altitude_ft: float
    end_altitude_ft: float
    start_tas_kt: float
    end_tas_kt: float
    speed: str  # the scheduled speed, e.g. "250 kt" or "M0.78"
    start_weight_kg: float
    fuel_kg: float
    time_s: float
    isa_dev_c: float
    start_lat: float = float("nan")
    start_lon: float = float("nan")
    end_lat: float = float("nan")
    end_lon: float = float("nan")
    air_distance_nm: float = float("nan")  # distance through the air (the ground's in still air)
    mean_wind_kt: float = 0.0  # along-track wind, positive a tailwind

    @property
    def end_weight_kg(self) -> float:
        """Weight at the end of the segment."""
        return self.start_weight_kg - self.fuel_kg

    @property
    def distance_nm(self) -> float:
        """Horizontal distance flown over the ground."""
        return self.end_nm - self.start_nm


@dataclass(frozen=True, slots=True)
class Phase:
    """Consecutive segments of one phase, summed."""

    phase: str
    start_nm: float
    end_nm: float
    start_altitude_ft: float
    end_altitude_ft: float
    start_tas_kt: float
    end_tas_kt: float
    speed: str
    start_weight_kg: float
    end_weight_kg: float
    fuel_kg: float
    time_s: float
    n_segments: int
    start_lat: float
    start_lon: float
    end_lat: float
    end_lon: float
    air_distance_nm: float = float("nan")
    mean_wind_kt: float = 0.0  # the along-track wind, time-weighted mean

    @property
    def distance_nm(self) -> float:
        """Horizontal distance flown over the ground in the phase."""
        return self.end_nm - self.start_nm

    @property
    def time_min(self) -> float:
        """Time in the phase, minutes."""
        return self.time_s / 60.0


@dataclass(frozen=True, slots=True)
class Totals:
    """Whole-flight figures, from 2,000 ft after take-off to 2,000 ft before landing."""

    fuel_kg: float
    time_min: float
    cost_kg: float
    distance_nm: float
    landing_weight_kg: float
    toc_nm: float
    tod_nm: float
    air_distance_nm: float = float("nan")
    mean_wind_kt: float = 0.0  # the along-track wind, time-weighted mean (as OFPs print)


@dataclass(frozen=True)
class FlightResult:
    """Everything the engine computed for one flight plan."""

    name: str
    aircraft: str
    cruise_altitude_ft: float  # the first cruise altitude actually flown
    cost_index_kg_h: float
    segments: Sequence[Segment]  # a tuple, or the engine's view on its segment log
    phases: Sequence[Phase]  # a tuple, or the engine's view on its phase table
    totals: Totals
    warnings: tuple[str, ...]
    fuel_plan: Any = None  # a vnav_cli.fuel_plan.FuelPlan when the plan gave zfw_kg


class FlightFigures(NamedTuple):
    """A flight's figures without its segments and phases: what `cost_many(..., figures_only=
    True)` gives, at a fraction of a FlightResult's cost, for a search that costs a thousand
    candidate flights and reads a few figures of each. Each figure is its FlightResult's to the
    last bit (the same rows, the same reductions); `totals` is the record itself, so that
    `result.totals.fuel_kg` reads either."""

    name: str
    cruise_altitude_ft: float  # the first cruise altitude actually flown
    fuel_kg: float
    time_min: float
    toc_nm: float
    tod_nm: float
    warnings: tuple[str, ...]

    @property
    def totals(self) -> FlightFigures:
        return self
