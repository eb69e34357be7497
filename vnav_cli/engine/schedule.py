"""Speed schedules: a flight segment is flown at a constant IAS or a constant Mach number."""

from __future__ import annotations

from enum import IntEnum

import numpy as np

from vnav_cli import atmosphere as atm


class Schedule(IntEnum):
    """How a scheduled speed is held; the value is what the segment log stores."""

    IAS = 0
    MACH = 1

    def tas_kt(
        self, speed: np.ndarray, altitude_ft: np.ndarray, isa_dev_c: np.ndarray
    ) -> np.ndarray:
        """TAS (kt) of this schedule's speed (kt or Mach) at pressure altitudes, arrays."""
        if self is Schedule.IAS:
            return atm.ias_to_tas_kt(speed, altitude_ft, isa_dev_c)
        return atm.mach_to_tas_kt(speed, altitude_ft, isa_dev_c)

    def label(self, speed: float) -> str:
        """How the speed is shown: `290 kt` or `M0.78`."""
        if self is Schedule.IAS:
            return f"{speed:g} kt"
        return "M" + f"{speed:.3f}".rstrip("0")


def tas_kt(
    schedule: np.ndarray, speed: np.ndarray, altitude_ft: np.ndarray, isa_dev_c: np.ndarray
) -> np.ndarray:
    """TAS (kt) of rows of mixed schedules (a Schedule value per row)."""
    out = np.empty(np.shape(speed))
    ias = schedule == Schedule.IAS
    if ias.any():
        out[ias] = Schedule.IAS.tas_kt(speed[ias], altitude_ft[ias], isa_dev_c[ias])
    if not ias.all():
        mach = ~ias
        out[mach] = Schedule.MACH.tas_kt(speed[mach], altitude_ft[mach], isa_dev_c[mach])
    return out
