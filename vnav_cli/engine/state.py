"""Where each flight of a batch is, and what has gone wrong or is worth a warning."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from vnav_cli.errors import VnavError


@dataclass(frozen=True)
class FlightState:
    """Along-track distance, pressure altitude and gross weight of every flight, and the time
    since 2,000 ft in a run that needs it (flights through a weather field, whose wind and
    temperature are taken where each flight is at the time it is there); else None."""

    distance_nm: np.ndarray
    altitude_ft: np.ndarray
    weight_kg: np.ndarray
    elapsed_s: np.ndarray | None = None

    def where(self, mask: np.ndarray, other: FlightState) -> FlightState:
        """`other` for the flights in mask, this state for the rest."""
        e0, e1 = self.elapsed_s, other.elapsed_s
        if (e0 is None) != (e1 is None):
            raise ValueError("FlightState.where: one state has a clock and the other none")
        return FlightState(
            np.where(mask, other.distance_nm, self.distance_nm),
            np.where(mask, other.altitude_ft, self.altitude_ft),
            np.where(mask, other.weight_kg, self.weight_kg),
            None if e0 is None or e1 is None else np.where(mask, e1, e0),
        )

    def take(self, rows: np.ndarray) -> FlightState:
        e = self.elapsed_s
        return FlightState(
            self.distance_nm[rows],
            self.altitude_ft[rows],
            self.weight_kg[rows],
            None if e is None else e[rows],
        )

    def put(self, rows: np.ndarray, other: FlightState) -> FlightState:
        """This state with `other`'s (a state of these rows' flights alone) at these rows."""
        e0, e1 = self.elapsed_s, other.elapsed_s
        if (e0 is None) != (e1 is None):
            raise ValueError("FlightState.put: one state has a clock and the other none")

        def merged(mine: np.ndarray, theirs: np.ndarray) -> np.ndarray:
            out = np.array(mine, dtype=np.float64)
            out[rows] = theirs
            return out

        return FlightState(
            merged(self.distance_nm, other.distance_nm),
            merged(self.altitude_ft, other.altitude_ft),
            merged(self.weight_kg, other.weight_kg),
            None if e0 is None or e1 is None else merged(e0, e1),
        )


class Status:
    """Per flight: the first error met (the flight is then dead) and the warnings, in order."""

    def __init__(self, m: int) -> None:
        self.alive = np.ones(m, dtype=bool)
        self.errors: list[VnavError | None] = [None] * m
        # (each flight's a shared empty tuple until its first warning: most never have one)
        self.warnings: list[Sequence[str]] = [()] * m
        self.n_failed = 0  # how many flights have failed (cheap to watch in a loop)

    def fail(self, i: int, error: VnavError) -> None:
        """Record a flight's error unless it already has one; it flies on, ignored."""
        if self.alive[i]:
            self.alive[i] = False
            self.errors[i] = error
            self.n_failed += 1

    def warn(self, i: int, message: str) -> None:
        """Record a warning once (a new list: a list taken before is left as it was)."""
        held = self.warnings[i]
        if message not in held:
            self.warnings[i] = [*held, message]

    def subset(self, rows: np.ndarray) -> Status:
        """The status of these flights (distinct rows, in order) alone, numbered 0.. in their
        order: what they fail or are warned of is this status's too, at their own numbers."""
        return _SubStatus(self, rows)


class _SubStatus(Status):
    """Status.subset: a view of some flights of a status, which failures and warnings reach.
    It has no errors or warnings of its own to read (AttributeError): read the status's."""

    def __init__(self, parent: Status, rows: np.ndarray) -> None:
        self._parent, self._rows = parent, rows
        self.alive = parent.alive[rows]
        self.n_failed = int(len(rows) - np.count_nonzero(self.alive))

    def fail(self, i: int, error: VnavError) -> None:
        if self.alive[i]:
            self.alive[i] = False
            self.n_failed += 1
            self._parent.fail(int(self._rows[i]), error)

    def warn(self, i: int, message: str) -> None:
        self._parent.warn(int(self._rows[i]), message)
