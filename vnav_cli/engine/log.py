"""The segment log: every band, speed change and cruise leg flown, as columns of rows.

Phases append blocks of rows as they fly them (a block is one step for every flight in a mask,
or a whole walk of bands); `rows()` gathers them flight by flight, in the order flown. A flight's
phases, its totals and its printed segments all come from these rows, so one flight's output
and a batch's come from the same place.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from vnav_cli.engine.result import PHASE_NAMES

PHASE = {name: code for code, name in enumerate(PHASE_NAMES)}

#: Row kinds: how a row's time is computed from its distance and speeds.
BAND, SPEED_CHANGE, CRUISE = 0, 1, 2

FLOAT_COLUMNS = (
    "speed0",  # the scheduled speed (kt or Mach); a speed change's initial IAS
    "speed1",  # a speed change's final IAS; otherwise the scheduled speed again
    "start_nm",
    "end_nm",
    "start_alt",
    "end_alt",
    "start_w",
    "fuel",
    "dist",  # the air distance: as looked up for a band (end_nm - start_nm in still air)
    "isa",
    "wind",  # the along-track wind flown, kt (positive a tailwind)
    "time",  # seconds; NaN until assemble.with_times computes it (rows timed as flown: theirs)
    "start_s",  # through a weather field, the time since 2,000 ft at the row's start; else NaN
)
INT_COLUMNS = ("flight", "phase", "schedule", "kind", "step")
COLUMNS = INT_COLUMNS + FLOAT_COLUMNS
_INT = frozenset(INT_COLUMNS)


@dataclass
class Rows:
    """Rows of the log, one array per column, grouped by flight in flown order."""

    cols: dict[str, np.ndarray]

    def __len__(self) -> int:
        return len(self.cols["flight"])

    def __getitem__(self, name: str) -> np.ndarray:
        return self.cols[name]

    def select(self, keep: np.ndarray) -> Rows:
        """The rows where `keep` is True (a boolean array) or at these indices."""
        return Rows({k: v[keep] for k, v in self.cols.items()})

    @staticmethod
    def concat(parts: list[Rows], grouped: bool = True) -> Rows:
        """Rows of several logs, regrouped by flight; within a flight, in the parts' order.

        grouped=False leaves them in the parts' order: for rows that will be concatenated
        again before anyone reads them by flight (the stable regrouping then gives the same).
        """
        parts = [p for p in parts if len(p)]
        if not parts:
            return empty_rows()
        if len(parts) == 1 and (not grouped or _grouped(parts[0].cols["flight"])):
            return parts[0]  # (a walk's or a run of legs' block is grouped already)
        cols = {k: np.concatenate([p.cols[k] for p in parts]) for k in COLUMNS}
        if not grouped:
            return Rows(cols)
        order = np.argsort(cols["flight"], kind="stable")
        return Rows({k: v[order] for k, v in cols.items()})


def _grouped(flight: np.ndarray) -> bool:
    """Whether rows are grouped by flight already (their flight numbers never decrease): the
    stable regrouping would leave them as they are."""
    return bool((flight[1:] >= flight[:-1]).all())


class Kept(NamedTuple):
    """Rows of which only some are kept (`keep`, True for those), selected when gathered."""

    rows: Rows
    keep: np.ndarray


def gather_kept(parts: list[Kept], flight_of: list[np.ndarray]) -> Rows:
    """The kept rows of several parts, renumbered by `flight_of` (for each part, its flight
    numbers -> the new ones, -1: left out) and grouped by the new number; within a flight, in
    the parts' order. Each part gives only its kept rows, one take a column, and they are put in
    order once: parts are often mostly rows not kept (the en-route rows of every flight, of
    which a pass of the TOD iteration keeps those of the flights it closed)."""
    taken: list[tuple[Rows, np.ndarray]] = []
    flights: list[np.ndarray] = []
    for p, f in zip(parts, flight_of, strict=True):
        if not len(p.rows):
            continue
        new = f[p.rows["flight"]]
        at = np.flatnonzero(p.keep & (new >= 0))
        if len(at):
            taken.append((p.rows, at))
            flights.append(new[at])
    if not taken:
        return empty_rows()
    flight = np.concatenate(flights) if len(flights) > 1 else flights[0]
    order = np.argsort(flight, kind="stable")
    cols = {"flight": flight[order]}
    for k in COLUMNS[1:]:
        pieces = [rows.cols[k].take(at) for rows, at in taken]
        cols[k] = (np.concatenate(pieces) if len(pieces) > 1 else pieces[0]).take(order)
    return Rows(cols)


def empty_rows() -> Rows:
    return Rows(
        {
            **{k: np.zeros(0, dtype=np.intp) for k in INT_COLUMNS},
            **{k: np.zeros(0) for k in FLOAT_COLUMNS},
        }
    )


class Log:
    """Blocks of rows appended as flights fly them."""

    def __init__(self) -> None:
        self._blocks: list[Rows | Kept] = []
        self._flight_of: np.ndarray | None = None  # (for_flights)

    def for_flights(self, rows: np.ndarray) -> Log:
        """This log, for a run of these of its flights alone (Run.subset): rows added through
        it are numbered by this log's flights (flight k of the run is rows[k]), in its blocks."""
        out = object.__new__(type(self))
        out._blocks = self._blocks
        out._flight_of = rows if self._flight_of is None else self._flight_of[rows]
        return out

    def add(self, mask: np.ndarray, **cols: Any) -> None:
        """Rows for the flights (and bands) where `mask` is True.

        `mask` is (flights,) for one step or (bands, flights) for a walk; a column is a scalar,
        a (flights,) array or an array of the mask's shape. Rows are kept flight by flight,
        then band by band.
        """
        if mask.ndim == 1:
            (flight,) = np.nonzero(mask)
            at = None
        else:
            flight, band = np.nonzero(mask.T)
            at = band * mask.shape[1] + flight  # (one take of the flat array, not a 2-D index)
        if not len(flight):
            return
        out = {"flight": flight if self._flight_of is None else self._flight_of[flight]}
        n = len(flight)
        for k in COLUMNS[1:]:
            v = cols[k] if k in cols else _DEFAULTS[k]
            ndim = (
                v.ndim
                if isinstance(v, np.ndarray)
                else 0
                if isinstance(v, int | float)
                else np.ndim(v)
            )
            if ndim == 0:
                # (np.empty and fill, not np.full: the same values, at a third of its cost on
                # the few rows of a flight alone)
                full = np.empty(n, dtype=np.intp if k in _INT else np.float64)
                full.fill(v)
                out[k] = full
            elif at is None or ndim == 1:
                out[k] = np.asarray(v)[flight]
            else:
                out[k] = np.asarray(v).take(at)
        self._blocks.append(Rows(out))

    def add_rows(self, rows: Rows) -> None:
        """Rows already made."""
        if len(rows):
            self._blocks.append(rows)

    def add_kept(self, rows: Rows, keep: np.ndarray) -> None:
        """Those of rows already made where `keep` is True (e.g. the cruise before a TOD),
        selected only when read."""
        if len(rows):
            self._blocks.append(Kept(rows, keep))

    def rows(self, grouped: bool = True) -> Rows:
        """The rows logged, grouped by flight (see Rows.concat)."""
        blocks = [b.rows.select(b.keep) if isinstance(b, Kept) else b for b in self._blocks]
        return Rows.concat(blocks, grouped)

    def kept(self, flights: np.ndarray) -> list[Kept]:
        """The rows logged, of the flights where `flights` is True, as parts for gather_kept
        (nothing copied)."""
        out = []
        for b in self._blocks:
            rows, keep = (b.rows, b.keep) if isinstance(b, Kept) else (b, None)
            mine = flights[rows["flight"]]
            out.append(Kept(rows, mine if keep is None else keep & mine))
        return out


_DEFAULTS: dict[str, Any] = {
    "step": -1,
    "time": np.nan,
    "start_s": np.nan,
    "kind": BAND,
    "wind": 0.0,
}


class Discard(Log):
    """A log that keeps nothing: for a descent flown only to estimate where the TOD lies."""

    def add(self, mask: np.ndarray, **cols: Any) -> None:
        return None
