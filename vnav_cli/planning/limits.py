"""What an optimisation may be asked for: the rules of a search grid and of a cost index.

Written once for `vnav optimize`'s options (which name the option at fault) and for a
SearchGrid made in Python (`SearchGrid.problem`, the Python API). Light: no numpy.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from vnav_cli.plan_keys import MAX_COST_INDEX_KG_H

#: Initial cruise altitudes a search may start from, every 1,000 ft (ft).
ALTITUDE_LIMITS_FT = (3000.0, 60000.0)
#: Cruise Mach numbers a search may fly.
MACH_LIMITS = (0.4, 0.99)
#: Step climb sizes a search may take (None: no step climbs).
STEP_SIZES_FT = (None, 1000.0, 2000.0, 4000.0)
#: The least distance between two step climbs (nm) and the spacing of the step points (nm).
MIN_STEP_LIMITS_NM = (0.0, 5000.0)
STEP_EVERY_LIMITS_NM = (10.0, 1000.0)
FLIGHT_LEVELS = ("any", "semicircular")
#: The most initial altitude x Mach cells one optimisation may search (bounded work).
MAX_CELLS = 2000
SEMICIRCULAR_STEP = (
    "a step of 1,000 ft leaves the semicircular flight levels (a step from an odd level "
    "reaches an even one)"
)


def altitude_problem(altitude_ft: float) -> str | None:
    low, high = ALTITUDE_LIMITS_FT
    if not low <= altitude_ft <= high:  # (NaN too)
        return f"{_feet_text(altitude_ft)} ft is outside {low:,.0f}..{high:,.0f} ft"
    if altitude_ft % 1000.0:
        return f"{altitude_ft:.0f} ft is not a multiple of 1,000 ft"
    return None


def _feet_text(altitude_ft: float) -> str:
    """An altitude as a message shows it: `61000`; one too large for its digits to mean
    anything in 3 significant ones (`1e+23`, not the float's 99999999999999991611392)."""
    return f"{altitude_ft:.0f}" if abs(altitude_ft) < 1e9 else f"{altitude_ft:.3g}"


def mach_problem(mach: float) -> str | None:
    low, high = MACH_LIMITS
    return None if low <= mach <= high else f"Mach {mach:g} is outside {low:g}..{high:g}"


def cells_problem(low_ft: float, high_ft: float, n_machs: int) -> str | None:
    n_levels = int((high_ft - low_ft) // 1000.0) + 1
    if n_levels * n_machs > MAX_CELLS:
        return (
            f"{n_levels} altitudes x {n_machs} Mach numbers is more than {MAX_CELLS} "
            "candidates a plan"
        )
    return None


def cost_index_problem(ci: float, before: Sequence[float] = ()) -> str | None:
    """What is wrong with a cost index (kg/h) given after those `before` (None: nothing)."""
    if not 0.0 <= ci <= MAX_COST_INDEX_KG_H:  # (NaN too)
        return (
            f"{ci:.15g} is outside 0..{MAX_COST_INDEX_KG_H:g} kg/h (an Airbus CI in kg/min is "
            "x 60: CI 30 is 1800 kg/h)"
        )
    if ci in before:
        return f"{ci:.15g} is given twice; give each once"
    return None


def finite(*values: float) -> bool:
    return all(math.isfinite(v) for v in values)
