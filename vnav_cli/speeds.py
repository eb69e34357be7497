"""The speed rules every part of vnav flies by: 250 kt below 10,000 ft, VMO, and the indicated
speed a cruise flies below its crossover altitude.

Written once, for the costing engine (arrays) and the reference simulation (floats) alike.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from vnav_cli import atmosphere as atm

#: The speed limit of 250 kt IAS applies at and below this altitude (ft).
SPEED_LIMIT_ALTITUDE_FT = 10000.0


def cruise_ias_cap_kt(climb_ias_kt: Any, low_ias_kt: Any, vmo_kt: float, altitude_ft: Any) -> Any:
    """The highest IAS (kt) a cruise may fly at an altitude: the climb IAS, never above VMO,
    and the low-altitude IAS (250 kt) at or below 10,000 ft."""
    high = np.minimum(climb_ias_kt, vmo_kt)
    low = np.minimum(np.minimum(low_ias_kt, climb_ias_kt), vmo_kt)
    return np.where(np.asarray(altitude_ft) <= SPEED_LIMIT_ALTITUDE_FT, low, high)


def cruise_mach(
    cruise_mach_: Any, climb_ias_kt: Any, low_ias_kt: Any, vmo_kt: float, altitude_ft: Any
) -> tuple[Any, Any, Any]:
    """The Mach number a cruise flies at an altitude, the IAS cap there, and whether the cap
    holds it (below the crossover of the cap and the cruise Mach, an FMS flies the IAS).

    Above the crossover this is the plan's cruise Mach; below it, the Mach of the capped IAS.
    """
    cap_kt = cruise_ias_cap_kt(climb_ias_kt, low_ias_kt, vmo_kt, altitude_ft)
    cap_mach = atm.ias_to_mach(
        np.asarray(cap_kt, dtype=np.float64), np.asarray(altitude_ft, dtype=np.float64)
    )
    by_ias = cap_mach < cruise_mach_
    return np.where(by_ias, cap_mach, cruise_mach_), cap_kt, by_ias
