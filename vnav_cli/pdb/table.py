"""PDB tables on a dense grid and their multilinear interpolation (no extrapolation)."""

from __future__ import annotations

from bisect import bisect_right
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, cast

import numpy as np

from vnav_cli.errors import PdbError, PdbRangeError


@dataclass(frozen=True)
class TableSpec:
    """The columns of one of the seven PDB tables, axes in canonical order."""

    axes: tuple[str, ...]
    outputs: tuple[str, ...]
    description: str
    optional_axes: tuple[str, ...] = ()

    @property
    def columns(self) -> tuple[str, ...]:
        """Every column a file of this table may hold: axes, optional axes, outputs."""
        return self.axes + self.optional_axes + self.outputs


_BAND = ("fuel_kg", "distance_nm")
_SPEED_BAND = ("ias_kt", "weight_kg", "isa_dev_c", "altitude_ft")
_MACH_BAND = ("mach", "weight_kg", "isa_dev_c", "altitude_ft")
_SPEED_CHANGE = ("weight_kg", "ias_kt", "altitude_ft", "delta_ias_kt")

# Read-only: the tables of the format are fixed (changing them means a new format number).
TABLE_SPECS: Mapping[str, TableSpec] = MappingProxyType(
    {
        "climb_ias": TableSpec(_SPEED_BAND, _BAND, "1,000 ft climb bands at constant IAS"),
        "climb_accel": TableSpec(
            _SPEED_CHANGE,
            ("fuel_kg", "distance_nm", "altitude_gain_ft"),
            "accelerations while climbing",
            optional_axes=("isa_dev_c",),
        ),
        "climb_mach": TableSpec(_MACH_BAND, _BAND, "1,000 ft climb bands at constant Mach"),
        "cruise_mach": TableSpec(_MACH_BAND, ("fuel_flow_kg_h",), "level flight fuel flow"),
        "descent_mach": TableSpec(_MACH_BAND, _BAND, "1,000 ft descent bands at constant Mach"),
        "descent_decel": TableSpec(
            _SPEED_CHANGE,
            ("fuel_kg", "distance_nm", "altitude_loss_ft"),
            "decelerations while descending",
            optional_axes=("isa_dev_c",),
        ),
        "descent_ias": TableSpec(_SPEED_BAND, _BAND, "1,000 ft descent bands at constant IAS"),
    }
)

#: The optional tables of vnav-pdb/1 (docs/pdb-format.md): a PDB without them still costs flights.
OPTIONAL_TABLE_SPECS: Mapping[str, TableSpec] = MappingProxyType(
    {
        "holding": TableSpec(
            ("weight_kg", "altitude_ft"),
            ("fuel_flow_kg_h", "ias_kt"),
            "holding fuel flow and speed",
        ),
    }
)

# A coordinate this far beyond a bound, relative to the axis' range, is rounding noise: clamp it.
_CLAMP_FRACTION = 1e-9
#: More rounding noise an axis may have, in its unit: a weather field's temperatures are stored
#: as 32-bit floats, a few 1e-6 K apart near 250 K, so that a field written at ISA+20 C gave
#: 20.0000035571, outside a grid that ends at 20 (found by a hostile-input review).
AXIS_TOLERANCE = {"isa_dev_c": 1e-4}


def fmt_number(x: float) -> str:
    """A number written compactly for a message: 45000, 0.82, 1013.25."""
    return f"{x:.12g}"


def _as_floats(values: np.ndarray) -> Sequence[float]:
    """A C-ordered float64 array's values, flat, indexed as Python floats without a copy."""
    view: Any = memoryview(values.ravel())  # type: ignore[arg-type]
    return cast(Sequence[float], view)


def _frozen(a: np.ndarray) -> np.ndarray:
    """The array, made read-only."""
    a.flags.writeable = False
    return a


class _Kernel:
    """What the lookups need, computed once per table: for the scalar kernel as plain Python
    lists and ints; for Table.place (the array path) its inner nodes, cell widths and offsets,
    as read-only arrays."""

    __slots__ = (
        "_flat",
        "_flat_all",
        "_values",
        "axes",
        "cell_offsets",
        "gaps",
        "grids",
        "inner",
        "last",
        "n",
        "name",
        "offsets",
        "strides",
        "tol",
    )

    def __init__(self, table: Table) -> None:
        self.name = table.name
        self.axes = table.axes
        self.n = len(table.axes)
        self.grids = tuple(g.tolist() for g in table.grids)
        self.last = tuple(len(g) - 2 for g in table.grids)
        self.tol = tuple(
            max(_CLAMP_FRACTION * float(g[-1] - g[0]), AXIS_TOLERANCE.get(axis, 0.0))
            for axis, g in zip(table.axes, table.grids, strict=True)
        )
        # for Table.place: the inner nodes (a point's cell is how many of them lie at or below
        # it: 0 .. size - 2, with no clipping), each cell's width and flat offset along its axis
        self.inner = tuple(g[1:-1] for g in table.grids)  # (views of the frozen grids)
        self.gaps = tuple(_frozen(g[1:] - g[:-1]) for g in table.grids)
        strides = [1] * self.n
        for k in range(self.n - 2, -1, -1):
            strides[k] = strides[k + 1] * table.grids[k + 1].size
        self.strides = tuple(strides)
        self.cell_offsets = tuple(
            _frozen(np.arange(g.size - 1, dtype=np.intp) * st)
            for g, st in zip(table.grids, strides, strict=True)
        )
        # Corner c of a cell has bit (n-1-k) set when it sits at the upper node of axis k.
        self.offsets = [
            sum(s for k, s in enumerate(strides) if c >> (self.n - 1 - k) & 1)
            for c in range(1 << self.n)
        ]
        self._values = table.values
        self._flat: dict[str, Sequence[float]] | None = None  # made on first use (see flat)
        self._flat_all: tuple[Sequence[float], ...] | None = None

    @property
    def flat(self) -> dict[str, Sequence[float]]:
        """Each output's values, flat (C order), indexed as Python floats: memoryviews of the
        arrays (making lists of whole tables would cost a `vnav cost` tens of milliseconds)."""
        if self._flat is None:
            self._flat = {o: _as_floats(v) for o, v in self._values.items()}
        return self._flat

    @property
    def flat_all(self) -> tuple[Sequence[float], ...]:
        """The flat values of every output, in the table's output order."""
        if self._flat_all is None:
            self._flat_all = tuple(self.flat.values())
        return self._flat_all

    def range_error(self, k: int, x: float) -> PdbRangeError:
        """The error for coordinate x of axis k outside the grid."""
        g = self.grids[k]
        return PdbRangeError(
            f"{self.name}: {self.axes[k]} {fmt_number(x)} is outside the table's grid "
            f"{fmt_number(g[0])}..{fmt_number(g[-1])}"
        )

    def bracket(self, coords: Sequence[float]) -> tuple[int, list[float]]:
        """Flat index of the enclosing cell's first corner and the fraction along each axis."""
        if len(coords) != self.n:
            raise TypeError(f"{self.name}: {len(coords)} coordinates for axes {self.axes}")
        grids, last, strides = self.grids, self.last, self.strides
        base = 0
        ts = []
        for k, x in enumerate(coords):
            g = grids[k]
            i = bisect_right(g, x) - 1
            if i < 0 or i > last[k]:
                i, x = self._edge(k, x)
            lo = g[i]
            # Division rather than a precomputed inverse: it makes t exactly 1.0 at the top node.
            ts.append((x - lo) / (g[i + 1] - lo))
            base += i * strides[k]
        return base, ts

    def _edge(self, k: int, x: float) -> tuple[int, float]:
        """Clamp a coordinate at or within rounding of a bound; raise beyond it or for NaN."""
        g = self.grids[k]
        if g[0] - self.tol[k] <= x < g[0]:
            return 0, g[0]
        if g[-1] <= x <= g[-1] + self.tol[k]:
            return self.last[k], g[-1]
        raise self.range_error(k, x)

    def _combine(self, f: Sequence[float], base: int, ts: list[float]) -> float:
        """Reduce the 2^n corners of the cell, last axis first (any number of axes)."""
        vals = [f[base + o] for o in self.offsets]
        h = len(vals)
        for t in reversed(ts):
            u = 1.0 - t
            h >>= 1
            for j in range(h):
                vals[j] = vals[2 * j] * u + vals[2 * j + 1] * t
        return vals[0]

    def all_at(
        self, coords: Sequence[float], flats: Sequence[Sequence[float]] | None = None
    ) -> list[float]:
        """Every output (or those of `flats`, flattened values) at one point, the cell found
        once. With 4 axes (most PDB tables) the reduction is unrolled, and its corners' offsets
        and the fractions' complements are found once for all outputs; it is _combine's
        arithmetic, operation for operation, and the array path's (Table.lookup_each), so that
        a point gives the same bits either way."""
        flats = self.flat_all if flats is None else flats
        base, ts = self.bracket(coords)
        if self.n != 4:
            return [self._combine(f, base, ts) for f in flats]
        s0, s1, s2, s3 = self.strides
        t0, t1, t2, t3 = ts
        u0, u1, u2, u3 = 1.0 - t0, 1.0 - t1, 1.0 - t2, 1.0 - t3
        b = base
        c, d = b + s2, b + s1
        e = d + s2
        B = b + s0
        C, D = B + s2, B + s1
        E = D + s2
        out = []
        if t3 == 0.0:
            # On a node of the last axis (a band's altitude always is): v0 * 1 + v1 * 0 is v0
            # exactly, and the upper corners of that axis need not be read (as the array path,
            # which leaves such an axis out)
            for f in flats:
                a0 = f[b] * u2 + f[c] * t2
                a1 = f[d] * u2 + f[e] * t2
                a2 = f[B] * u2 + f[C] * t2
                a3 = f[D] * u2 + f[E] * t2
                out.append((a0 * u1 + a1 * t1) * u0 + (a2 * u1 + a3 * t1) * t0)
            return out
        for f in flats:
            a0 = (f[b] * u3 + f[b + s3] * t3) * u2 + (f[c] * u3 + f[c + s3] * t3) * t2
            a1 = (f[d] * u3 + f[d + s3] * t3) * u2 + (f[e] * u3 + f[e + s3] * t3) * t2
            a2 = (f[B] * u3 + f[B + s3] * t3) * u2 + (f[C] * u3 + f[C + s3] * t3) * t2
            a3 = (f[D] * u3 + f[D + s3] * t3) * u2 + (f[E] * u3 + f[E + s3] * t3) * t2
            out.append((a0 * u1 + a1 * t1) * u0 + (a2 * u1 + a3 * t1) * t0)
        return out


class Placed:
    """Points of one axis placed in a table's grid (Table.place): the coordinates, the flat
    offset of each one's cell along the axis, its fraction in the cell (None: all on nodes) and
    which are outside the grid (None: none). Not to be changed once made (a plain class, not a
    frozen dataclass: a batch makes one for every band and leg, and a frozen dataclass's
    __init__ costs several times more)."""

    __slots__ = ("offset", "outside", "t", "x")

    def __init__(
        self,
        x: np.ndarray,
        offset: np.ndarray,
        t: np.ndarray | None,
        outside: np.ndarray | None,
    ) -> None:
        self.x, self.offset, self.t, self.outside = x, offset, t, outside

    def __getitem__(self, k: int) -> Placed:
        """Row k of points placed as a 2-D array (e.g. band k of a walk's bands x flights)."""
        return Placed(
            self.x[k],
            self.offset[k],
            None if self.t is None else self.t[k],
            None if self.outside is None else self.outside[k],
        )


@dataclass(frozen=True)
class _FastArray:
    """Precomputed for Table.lookup_all_masked."""

    flat: list[np.ndarray]  # each output's values, flattened in C order
    offsets: np.ndarray  # flat offset of each of the 2^n corners of a cell
    _lower_only: dict[int, np.ndarray] = field(default_factory=dict)

    def corners(self, on_node: int) -> np.ndarray:
        """The offsets of the corners at the lower node of every axis whose bit (1 << k) is
        set in `on_node`, in corner order: all the corners a point on those nodes needs."""
        got = self._lower_only.get(on_node)
        if got is None:
            n = len(self.offsets).bit_length() - 1
            keep = [
                c
                for c in range(len(self.offsets))
                if not any(on_node >> k & 1 and c >> (n - 1 - k) & 1 for k in range(n))
            ]
            got = self._lower_only[on_node] = self.offsets[keep]
        return got


@dataclass(frozen=True, eq=False)
class Table:
    """One PDB table: outputs on a dense grid of axis values, interpolated multilinearly."""

    name: str
    axes: tuple[str, ...]
    grids: tuple[np.ndarray, ...] = field(repr=False)
    outputs: tuple[str, ...]
    values: dict[str, np.ndarray] = field(repr=False)
    _kernel: _Kernel = field(init=False, repr=False)

    def __post_init__(self) -> None:
        """Check the shapes, freeze the arrays and precompute what the lookups need."""
        object.__setattr__(self, "axes", tuple(self.axes))
        object.__setattr__(self, "outputs", tuple(self.outputs))
        if set(self.values) != set(self.outputs):
            raise PdbError(f"{self.name}: values for {sorted(self.values)}, not {self.outputs}")
        # Copies, so that freezing them below cannot surprise the caller who owns the originals.
        grids = tuple(np.array(g, dtype=np.float64) for g in self.grids)
        values = {o: np.array(self.values[o], dtype=np.float64, order="C") for o in self.outputs}
        object.__setattr__(self, "grids", grids)
        object.__setattr__(self, "values", values)
        self._validate()
        for a in (*grids, *values.values()):
            a.flags.writeable = False
        object.__setattr__(self, "_kernel", _Kernel(self))

    def _validate(self) -> None:
        """Raise PdbError, naming the table, if the grid and the values do not fit together."""
        spec = TABLE_SPECS.get(self.name)
        if spec is not None:
            if self.axes not in (spec.axes, spec.axes + spec.optional_axes):
                raise PdbError(f"{self.name}: axes {self.axes} are not {spec.axes} (in this order)")
            if self.outputs != spec.outputs:
                raise PdbError(f"{self.name}: outputs {self.outputs} are not {spec.outputs}")
        if not self.axes or len(set(self.axes)) != len(self.axes):
            raise PdbError(f"{self.name}: axes {self.axes} must be distinct, and at least one")
        if len(self.grids) != len(self.axes):
            raise PdbError(f"{self.name}: {len(self.grids)} grids for {len(self.axes)} axes")
        for axis, g in zip(self.axes, self.grids, strict=True):
            if g.ndim != 1 or g.size < 2 or not np.all(np.isfinite(g)) or np.any(np.diff(g) <= 0):
                raise PdbError(
                    f"{self.name}: the grid of {axis} must hold 2 or more increasing finite values"
                )
        shape = self.shape
        for o, v in self.values.items():
            if v.shape != shape:
                raise PdbError(f"{self.name}: {o} has shape {v.shape}, the grid {shape}")
            if not np.all(np.isfinite(v)):
                raise PdbError(f"{self.name}: {o} holds a NaN or infinite value")

    def __repr__(self) -> str:
        shape = "x".join(str(g.size) for g in self.grids)
        return f"Table({self.name!r}, axes={self.axes}, grid {shape}, outputs={self.outputs})"

    @property
    def shape(self) -> tuple[int, ...]:
        """Number of grid values along each axis."""
        return tuple(g.size for g in self.grids)

    def has_axis(self, axis: str) -> bool:
        """Whether the table has this axis (e.g. the optional isa_dev_c of climb_accel)."""
        return axis in self.axes

    def bounds(self, axis: str) -> tuple[float, float]:
        """Smallest and largest grid value of an axis."""
        g = self.grids[self._axis_index(axis)]
        return float(g[0]), float(g[-1])

    def _axis_index(self, axis: str) -> int:
        try:
            return self.axes.index(axis)
        except ValueError:
            raise KeyError(f"{self.name} has no axis {axis!r}; its axes: {self.axes}") from None

    def _no_output(self, output: str) -> KeyError:
        return KeyError(f"{self.name} has no output {output!r}; its outputs: {self.outputs}")

    def lookup(self, output: str, *coords: float) -> float:
        """One output at one point, coordinates in axis order (the scalar fast path)."""
        if output not in self.values:
            raise self._no_output(output)
        kn = self._kernel
        return kn.all_at(coords, (kn.flat[output],))[0]

    def lookup_all(self, *coords: float) -> tuple[float, ...]:
        """Every output (in `outputs` order) at one point, sharing the cell search."""
        return tuple(self._kernel.all_at(coords))

    def lookup_array(self, output: str, *coords: object) -> np.ndarray:
        """One output at many points: coordinates are arrays broadcast against each other."""
        if output not in self.values:
            raise self._no_output(output)
        return self.lookup_all_array(*coords)[self.outputs.index(output)]

    def place(self, k: int, x: np.ndarray) -> Placed:
        """Points of axis k (an array of any shape) placed in the grid, for lookup_all_masked:
        a caller that looks up many times at the same speeds or altitudes places them once."""
        g = self.grids[k]
        kn = self._kernel
        lo, hi, tol = g[0], g[-1], kn.tol[k]
        x = np.asarray(x, dtype=np.float64)
        bad: np.ndarray | None = None
        if x.size and x.min() >= lo and x.max() <= hi:  # all inside: nothing to clamp (NaN isn't)
            clamped = x
        else:
            bad = ~((x >= lo - tol) & (x <= hi + tol))
            if bad.any():  # nearest bound
                clamped = np.minimum(np.maximum(np.where(np.isnan(x), lo, x), lo), hi)
            else:
                clamped, bad = np.minimum(np.maximum(x, lo), hi), None  # within the tolerance
        # (the methods, gathers from precomputed arrays and no out=: on the small arrays of a
        # batch, numpy's dispatch, and its scalar arguments, cost more than the work)
        i = kn.inner[k].searchsorted(clamped, side="right")  # (the top node: the last cell)
        lo_i = g[i]
        t = (clamped - lo_i) / kn.gaps[k][i]
        # every point on a node of this axis (band altitudes always are): v0 * 1 + v1 * 0 is v0
        # exactly, so the upper corners of this axis need not be read at all
        return Placed(x, kn.cell_offsets[k][i], t if np.count_nonzero(t) else None, bad)

    def lookup_point(self, point: Sequence[float]) -> list[float]:
        """Every output at one point (Python floats, axis order): lookup_each's single point,
        without arrays; a point outside the grid raises PdbRangeError (`clamped` brings it in)."""
        return self._kernel.all_at(point)

    def clamped(self, point: Sequence[float]) -> list[float]:
        """A point brought onto the grid, each coordinate to its nearest bound (NaN onto the
        first node), as lookup_each clamps a point outside it."""
        return [
            g[0] if x != x else min(max(x, g[0]), g[-1])
            for x, g in zip(point, self._kernel.grids, strict=True)
        ]

    def lookup_all_masked(
        self, *coords: np.ndarray | Placed
    ) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
        """Every output at many points (1-D arrays of one length), and which points were outside.

        A coordinate is an array, or the same placed in the grid by `place`. Points outside
        the grid (or NaN) are not an error here: they are clamped onto the grid and flagged, so
        that a caller costing many flights at once can set those flights aside and report them
        (`range_error` names the first bad axis). The arithmetic is the scalar kernel's,
        operation for operation, so a point gives the same bytes whether it is looked up alone
        or among many; a single point takes the scalar kernel itself, which is faster.
        """
        values, outside = self.lookup_each(*coords)
        if outside is None:
            first = coords[0]
            outside = np.zeros(len(first.x if isinstance(first, Placed) else first), dtype=bool)
        return values, outside

    def lookup_each(
        self, *coords: np.ndarray | Placed
    ) -> tuple[tuple[np.ndarray, ...], np.ndarray | None]:
        """lookup_all_masked, but None for which points were outside when none was (the
        engine's form: it looks up every band and leg of every flight)."""
        kn = self._kernel
        first = coords[0]
        n_pts = len(first.x if isinstance(first, Placed) else first)
        if n_pts == 1:
            point = [(c.x if isinstance(c, Placed) else c).item() for c in coords]
            off_grid = False
            try:
                values = kn.all_at(point)
            except PdbRangeError:  # clamped onto the grid, as below
                off_grid = True
                values = kn.all_at(self.clamped(point))
            single = tuple([np.array([v]) for v in values])
            return single, np.array([True]) if off_grid else None
        fast = self._fast_array()
        base: np.ndarray | None = None
        outside: np.ndarray | None = None
        ts: list[np.ndarray] = []
        on_node = 0
        for k, c in enumerate(coords):
            placed = c if isinstance(c, Placed) else self.place(k, c)
            # (new arrays, never in place: a Placed's offsets are the caller's, used again)
            base = placed.offset if base is None else base + placed.offset
            if placed.outside is not None:
                outside = placed.outside if outside is None else outside | placed.outside
            if placed.t is None:
                on_node |= 1 << k
            else:
                ts.append(placed.t)
        # corners x points: each reduction pairs whole rows (the last axis first, as _combine)
        assert base is not None
        idx = fast.corners(on_node)[:, None] + base[None, :]
        pairs = [(1.0 - t, t) for t in reversed(ts)]
        out = []
        for flat in fast.flat:
            vals = flat[idx]
            for u, t in pairs:
                vals = vals[0::2] * u + vals[1::2] * t
            out.append(vals[0])
        return tuple(out), outside

    def range_error(self, *coords: float) -> PdbRangeError:
        """The error for a point outside the grid: the first axis it leaves, as a lookup says."""
        try:
            self._kernel.bracket(list(coords))
        except PdbRangeError as exc:
            return exc
        raise ValueError(f"{self.name}: the point {coords} is inside the grid")

    def _fast_array(self) -> _FastArray:
        """The flattened values and corner offsets of lookup_all_masked, made on first use."""
        fast = self.__dict__.get("_fast")
        if fast is None:
            kn = self._kernel
            flat = [self.values[o].ravel() for o in self.outputs]
            fast = _FastArray(flat, np.array(kn.offsets, dtype=np.intp))
            object.__setattr__(self, "_fast", fast)
        return fast

    def lookup_all_array(self, *coords: object) -> tuple[np.ndarray, ...]:
        """Every output (in `outputs` order) at many points of any shape (broadcast); a point
        outside the grid raises PdbRangeError, as lookup does. The arithmetic is
        lookup_all_masked's (and so the scalar kernel's)."""
        if len(coords) != len(self.axes):
            raise TypeError(f"{self.name}: {len(coords)} coordinates for axes {self.axes}")
        xs = np.broadcast_arrays(*(np.asarray(c, dtype=np.float64) for c in coords))
        flat = [x.ravel() for x in xs]
        if not flat[0].size:
            return tuple(np.zeros(xs[0].shape) for _ in self.outputs)
        values, outside = self.lookup_all_masked(*flat)
        if outside.any():
            k = int(np.flatnonzero(outside)[0])
            raise self.range_error(*(float(x[k]) for x in flat))
        return tuple(v.reshape(xs[0].shape) for v in values)
