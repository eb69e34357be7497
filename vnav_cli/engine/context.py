"""What every phase needs: the PDB tables, the plan's speeds and ISA deviation, and the band walker.

The band walker is the heart of the method (method.md sections 5.1-5.4 and 5.8): it walks a climb
or descent between two altitudes band by band, looking each 1,000 ft band up in a table and
taking the fraction (A1 - A0) / 1000 of a band that is only partly flown (paper eq. 7). The
weight is updated after every band or partial band.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from vnav_cli import atmosphere as atm
from vnav_cli.engine.result import Segment
from vnav_cli.errors import VnavError
from vnav_cli.pdb.table import Table

#: Altitudes closer than this are the same altitude (ft): float round-off, not a band.
ALT_EPS_FT = 1e-6
BAND_FT = 1000.0
#: A climb band flown slower than this is beyond the aircraft's climb capability (ft/min).
MIN_USEFUL_ROC_FPM = 300.0


@dataclass
class State:
    """Where the aircraft is: along-track distance, altitude and gross weight."""

    distance_nm: float
    altitude_ft: float
    weight_kg: float


@dataclass
class FlightContext:
    """The loaded PDB and the plan's schedule, shared by the phase functions of one flight."""

    pdb: Any  # vnav_cli.pdb.format.Pdb
    plan: Any  # vnav_cli.plan.FlightPlan
    warnings: list[str] = field(default_factory=list)

    def isa_at(self, distance_nm: float) -> float:
        """ISA deviation (C) at an along-track distance."""
        return float(self.plan.isa_dev_at(distance_nm))

    def warn(self, message: str) -> None:
        """Record a warning once."""
        if message not in self.warnings:
            self.warnings.append(message)


def speed_label(schedule: str, speed: float) -> str:
    """How a scheduled speed is shown: `290 kt` or `M0.78`."""
    return f"{speed:g} kt" if schedule == "ias" else "M" + f"{speed:.3f}".rstrip("0")


def tas_kt(schedule: str, speed: float, altitude_ft: float, isa_dev_c: float) -> float:
    """TAS of an IAS (kt) or Mach schedule at an altitude."""
    if schedule == "ias":
        return atm.ias_to_tas_kt(speed, altitude_ft, isa_dev_c)
    return atm.mach_to_tas_kt(speed, altitude_ft, isa_dev_c)


def walk_bands(
    ctx: FlightContext,
    table: Table,
    phase: str,
    schedule: str,
    speed: float,
    state: State,
    to_altitude_ft: float,
    out: list[Segment],
) -> State:
    """Climb or descend from the state's altitude to `to_altitude_ft`, band by band.

    Table rows are 1,000 ft bands named by their LOWER edge. A climb from A0 inside band
    [L, L + 1000] to A1 costs (A1 - A0) / 1000 of that band; a descent likewise. The band's
    time is its distance over the TAS at the middle of the part flown (method.md eq. 5).
    """
    climbing = to_altitude_ft > state.altitude_ft
    label = speed_label(schedule, speed)
    lookup = table.lookup_all
    isa_at = ctx.plan.isa_dev_at
    to_tas = atm.ias_to_tas_kt if schedule == "ias" else atm.mach_to_tas_kt
    d_nm, alt, w = state.distance_nm, state.altitude_ft, state.weight_kg
    oew_kg = float(ctx.pdb.aircraft.oew_kg)
    isa = isa_at(d_nm)
    start_tas = to_tas(speed, alt, isa)
    while (to_altitude_ft - alt > ALT_EPS_FT) if climbing else (alt - to_altitude_ft > ALT_EPS_FT):
        if climbing:
            lower = math.floor(alt / BAND_FT + 1e-9) * BAND_FT
            end_alt = min(lower + BAND_FT, to_altitude_ft)
        else:
            lower = math.ceil(alt / BAND_FT - 1e-9) * BAND_FT - BAND_FT
            end_alt = max(lower, to_altitude_ft)
        fraction = abs(end_alt - alt) / BAND_FT
        if w < oew_kg:
            check_weight(ctx, w)
        fuel_kg, dist_nm = lookup(speed, w, isa, lower)
        fuel_kg *= fraction
        dist_nm *= fraction
        mid_tas = to_tas(speed, 0.5 * (alt + end_alt), isa)
        time_s = dist_nm / mid_tas * 3600.0
        if climbing and time_s > 0.0:
            roc_fpm = (end_alt - alt) / (time_s / 60.0)
            if roc_fpm < MIN_USEFUL_ROC_FPM:
                ctx.warn(
                    f"{phase}: the climb through {lower:.0f}-{lower + BAND_FT:.0f} ft at "
                    f"{w:.0f} kg is only {roc_fpm:.0f} ft/min: above the aircraft's "
                    "climb capability at this weight and temperature"
                )
        end_tas = to_tas(speed, end_alt, isa)
        out.append(
            Segment(
                phase,
                d_nm,
                d_nm + dist_nm,
                alt,
                end_alt,
                start_tas,
                end_tas,
                label,
                w,
                fuel_kg,
                time_s,
                isa,
            )
        )
        d_nm += dist_nm
        w -= fuel_kg
        alt = end_alt
        next_isa = isa_at(d_nm)
        start_tas = end_tas if next_isa == isa else to_tas(speed, alt, next_isa)
        isa = next_isa
    return State(d_nm, to_altitude_ft, w)


def check_weight(ctx: FlightContext, weight_kg: float) -> None:
    """A weight below the OEW means the plan's weight cannot carry the fuel the route burns."""
    oew_kg = float(ctx.pdb.aircraft.oew_kg)
    if weight_kg < oew_kg:
        raise VnavError(
            f"{ctx.plan.source}: the weight falls to {weight_kg:.0f} kg, below the aircraft's "
            f"OEW {oew_kg:.0f} kg, before the flight ends: weight_kg {ctx.plan.weight_kg:g} "
            "cannot carry the fuel this route burns"
        )


def speed_change_lookup(
    table: Table,
    weight_kg: float,
    ias_kt: float,
    altitude_ft: float,
    delta_ias_kt: float,
    isa_dev_c: float,
) -> tuple[float, ...]:
    """Look up an acceleration/deceleration row; the ISA axis is optional in the format."""
    if table.has_axis("isa_dev_c"):
        return table.lookup_all(weight_kg, ias_kt, altitude_ft, delta_ias_kt, isa_dev_c)
    return table.lookup_all(weight_kg, ias_kt, altitude_ft, delta_ias_kt)
