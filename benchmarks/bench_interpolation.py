"""Lookups per second of a realistic PDB table, and the time to read a PDB of seven of them.

Run as `python benchmarks/bench_interpolation.py`; it prints a small table of figures.
"""

from __future__ import annotations

import functools
import sys
import tempfile
import time
import timeit
from collections.abc import Callable
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from vnav_cli.pdb import TABLE_SPECS, Table, read_pdb, write_pdb

# 12 speeds x 8 weights x 5 ISA deviations x 40 altitudes = 19,200 rows, as the shipped tables.
SPEEDS = {"ias_kt": np.linspace(220.0, 340.0, 12), "mach": np.linspace(0.60, 0.82, 12)}
WEIGHT_KG = np.linspace(45000.0, 78000.0, 8)
ISA_DEV_C = np.array([-20.0, -10.0, 0.0, 10.0, 20.0])
ALTITUDE_FT = np.arange(40) * 1000.0 + 1000.0
SPEED_CHANGE = {  # a grid of the same size (19,200 nodes) for the acceleration tables
    "weight_kg": WEIGHT_KG,
    "ias_kt": np.linspace(220.0, 340.0, 12),
    "altitude_ft": np.arange(40) * 1000.0,
    "delta_ias_kt": np.linspace(10.0, 50.0, 5),
}


def smooth(grids: tuple[np.ndarray, ...], k: float) -> np.ndarray:
    """Synthetic smooth, positive data of the right order of magnitude."""
    x = [
        (m - g[0]) / (g[-1] - g[0])
        for m, g in zip(np.meshgrid(*grids, indexing="ij"), grids, strict=True)
    ]
    return k * (1.0 + 0.5 * x[0] + 0.3 * x[1] ** 2 + 0.1 * np.sin(3 * x[2]) + 0.2 * x[3] * x[0])


def make_table(name: str) -> Table:
    """A 12x8x5x40-sized table for each of the seven PDB tables."""
    spec = TABLE_SPECS[name]
    if spec.axes[0] == "weight_kg":
        grids = tuple(SPEED_CHANGE[a] for a in spec.axes)
    else:
        grids = (SPEEDS[spec.axes[0]], WEIGHT_KG, ISA_DEV_C, ALTITUDE_FT)
    values = {o: smooth(grids, 10.0 * (i + 1)) for i, o in enumerate(spec.outputs)}
    return Table(name, spec.axes, grids, spec.outputs, values)


def per_second(run: Callable[[], object], calls: int, repeat: int = 5) -> float:
    """Calls per second of `run` (which makes `calls` calls), best of `repeat`."""
    return calls / min(timeit.repeat(run, number=1, repeat=repeat))


def main() -> None:
    """Print the figures."""
    table = make_table("climb_ias")
    rng = np.random.default_rng(0)
    bounds = [table.bounds(a) for a in table.axes]
    n_scalar = 20_000
    points = [tuple(float(rng.uniform(lo, hi)) for lo, hi in bounds) for _ in range(n_scalar)]
    lookup, lookup_all = table.lookup, table.lookup_all

    def scalar() -> None:
        for p in points:
            lookup("fuel_kg", *p)

    def scalar_all() -> None:
        for p in points:
            lookup_all(*p)

    rows = [
        ("lookup (scalar, 1 output)", per_second(scalar, n_scalar)),
        ("lookup_all (scalar, 2 outputs)", per_second(scalar_all, n_scalar)),
    ]
    for n in (100_000, 1_000_000):
        coords = [rng.uniform(lo, hi, n) for lo, hi in bounds]
        one = functools.partial(table.lookup_array, "fuel_kg", *coords)
        every = functools.partial(table.lookup_all_array, *coords)
        rows.append((f"lookup_array ({n:,} points)", per_second(one, n)))
        rows.append((f"lookup_all_array ({n:,} points)", per_second(every, n)))

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "BENCH"
        limits = {"mtow_kg": 78000, "oew_kg": 42600, "max_altitude_ft": 41000, "vmo_kt": 350}
        aircraft = {"name": "BENCH", "limits": {**limits, "mmo": 0.82}}
        tables = {name: make_table(name) for name in TABLE_SPECS}
        start = time.perf_counter()
        write_pdb(folder, aircraft, tables)
        write_s = time.perf_counter() - start
        size_mb = sum(f.stat().st_size for f in folder.iterdir()) / 1e6
        read_s = min(timeit.repeat(lambda: read_pdb(folder), number=1, repeat=5))

    width = max(len(name) for name, _ in rows)
    nodes = table.values["fuel_kg"].size
    print(f"table {table.name}: {'x'.join(map(str, table.shape))} = {nodes:,} nodes")
    print(f"{'path':<{width}}  lookups/s    us/lookup")
    for name, rate in rows:
        print(f"{name:<{width}}  {rate:>11,.0f}  {1e6 / rate:>9.3f}")
    print()
    print(f"PDB of 7 tables x {nodes:,} rows ({size_mb:.1f} MB of CSV):")
    print(f"  read_pdb   {read_s * 1e3:7.1f} ms (best of 5)")
    print(f"  write_pdb  {write_s * 1e3:7.1f} ms")


if __name__ == "__main__":
    main()
