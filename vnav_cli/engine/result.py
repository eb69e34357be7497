"""The result of costing a flight: segments, phases in flight order, totals and warnings."""

from __future__ import annotations

from dataclasses import dataclass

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

    @property
    def end_weight_kg(self) -> float:
        """Weight at the end of the segment."""
        return self.start_weight_kg - self.fuel_kg

    @property
    def distance_nm(self) -> float:
        """Horizontal (still-air) distance flown."""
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

    @property
    def distance_nm(self) -> float:
        """Horizontal distance flown in the phase."""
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


@dataclass(frozen=True)
class FlightResult:
    """Everything the engine computed for one flight plan."""

    name: str
    aircraft: str
    cruise_altitude_ft: float  # the first cruise altitude actually flown
    cost_index_kg_h: float
    segments: tuple[Segment, ...]
    phases: tuple[Phase, ...]
    totals: Totals
    warnings: tuple[str, ...]


def summarize_phases(segments: tuple[Segment, ...]) -> tuple[Phase, ...]:
    """Group consecutive segments of the same phase into phases, in flight order."""
    phases: list[Phase] = []
    group: list[Segment] = []

    def close() -> None:
        first, last = group[0], group[-1]
        phases.append(
            Phase(
                phase=first.phase,
                start_nm=first.start_nm,
                end_nm=last.end_nm,
                start_altitude_ft=first.start_altitude_ft,
                end_altitude_ft=last.end_altitude_ft,
                start_tas_kt=first.start_tas_kt,
                end_tas_kt=last.end_tas_kt,
                speed=first.speed if first.speed == last.speed else f"{first.speed}-{last.speed}",
                start_weight_kg=first.start_weight_kg,
                end_weight_kg=last.end_weight_kg,
                fuel_kg=sum(s.fuel_kg for s in group),
                time_s=sum(s.time_s for s in group),
                n_segments=len(group),
                start_lat=first.start_lat,
                start_lon=first.start_lon,
                end_lat=last.end_lat,
                end_lon=last.end_lon,
            )
        )

    for seg in segments:
        if group and seg.phase != group[-1].phase:
            close()
            group = []
        group.append(seg)
    if group:
        close()
    return tuple(phases)


def with_positions(
    segments: list[Segment], lats: list[float], lons: list[float]
) -> tuple[Segment, ...]:
    """Attach lat/lon to segments from positions at [start_0, end_0, end_1, ...]."""
    return tuple(
        Segment(
            s.phase,
            s.start_nm,
            s.end_nm,
            s.start_altitude_ft,
            s.end_altitude_ft,
            s.start_tas_kt,
            s.end_tas_kt,
            s.speed,
            s.start_weight_kg,
            s.fuel_kg,
            s.time_s,
            s.isa_dev_c,
            lats[i],
            lons[i],
            lats[i + 1],
            lons[i + 1],
        )
        for i, s in enumerate(segments)
    )
