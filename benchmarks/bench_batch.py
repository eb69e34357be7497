"""Batch speed and memory: `vnav batch` end to end on generated route files of growing size.

Targets (issue "One costing engine"): at least 8,000 flights/s end to end for 10,000 routes and
10,000 flights/s for 100,000 on the 2-core machine, with memory flat in the number of routes.
The routes are generated free of error rows (the errors column says if any are left). Each size
runs `vnav batch --quiet` in a fresh process and reports flights per second (wall, start-up
included), the peak resident memory of the largest process of the run (ru_maxrss of
RUSAGE_CHILDREN, the main process or one worker) and the CPU time of all its processes (user
and system): other work on a shared machine slows a run's wall time far more than its CPU time,
which tells two versions' work apart when the wall times cannot.

    python benchmarks/bench_batch.py                   # 1,000, 10,000 and 100,000 routes
    python benchmarks/bench_batch.py --sizes 1000,10000 --jobs 2
    python benchmarks/bench_batch.py --wind            # each route in a constant wind too
    python benchmarks/bench_batch.py --weather         # every route through a gridded field
    python benchmarks/bench_batch.py --sizes 100000 --repeats 5   # median and range of 5 runs

On a shared machine one run can be 20 % off the next: --repeats N runs each size N times, in
turn, and prints the median and the slowest and fastest run.

With --weather every route flies through one field in the ERA5 layout (vnav_cli/weather/files.py:
an idealised jet stream on a 2-degree grid over the airports, 19 levels, hourly for 12 hours),
from a departure_time spread over two hours; target (issue "Winds and temperatures aloft"):
at least 5,000 flights/s for 100,000 routes.
"""

from __future__ import annotations

import argparse
import csv
import itertools
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# About sixty airports of North America, Europe and the Middle East (ICAO codes in airportsdata).
AIRPORTS = (
    "KATL", "KBOS", "KORD", "KDFW", "KDEN", "KDTW", "KEWR", "KIAH", "KJFK", "KLAS", "KLAX", "KMCO",
    "KMIA", "KMSP", "KPHL", "KPHX", "KSAN", "KSEA", "KSFO", "KSLC", "KSTL", "KBNA", "KAUS", "KMCI",
    "KCLT", "KPIT", "KIND", "CYUL", "CYYZ", "CYVR", "CYYC", "CYWG", "CYEG", "CYOW", "CYHZ", "MMMX",
    "MMUN", "EGLL", "EGKK", "EGCC", "EIDW", "LFPG", "LFMN", "EDDF", "EDDM", "EHAM", "EBBR", "LSZH",
    "LOWW", "LEMD", "LEBL", "LPPT", "LIRF", "LIMC", "EKCH", "ESSA", "ENGM", "EFHK", "EPWA", "LKPR",
    "LHBP", "LGAV", "LTFM", "OMDB",
)  # fmt: skip
AIRCRAFT = ("A320", "B738", "A333", "E190")
MIN_NM, MAX_NM = 200.0, 2500.0


def _pairs() -> list[tuple[str, str, float]]:
    """Every ordered airport pair 200-2,500 nm apart (great circle), with its distance."""
    from vnav_cli.route import find_airport, inverse_nm

    places = {code: find_airport(code) for code in AIRPORTS}
    pairs = []
    for a, b in itertools.permutations(AIRPORTS, 2):
        distance_nm, _ = inverse_nm(places[a], places[b])
        if MIN_NM <= distance_nm <= MAX_NM:
            pairs.append((a, b, distance_nm))
    return pairs


T0 = 1_797_325_200.0  # 2026-12-15T09:00:00Z


def write_field(path: Path) -> Path:
    """The benchmark's weather field, over every airport of the routes."""
    import numpy as np

    from vnav_cli.weather.files import ERA5_LEVELS_HPA, jet_stream, write_era5_netcdf

    levels = np.array([p for p in ERA5_LEVELS_HPA if p >= 150], dtype=np.float64)
    grid = jet_stream(
        T0 + 3600.0 * np.arange(12), np.arange(72.0, 7.9, -2.0), np.arange(-130.0, 62.0, 2.0),
        levels, core_lat_deg=45.0, drift_kt_per_h=3.0,
    )  # fmt: skip
    return write_era5_netcdf(path, grid, "vnav benchmark field")


def write_routes(
    path: Path, n: int, seed: int = 5, wind: bool = False, weather: bool = False
) -> None:
    """n routes between the airports, mixed aircraft, weights, altitudes and Mach numbers (and
    with `wind`, an along-track wind of -60..+60 kt each)."""
    from vnav_cli.pdb import load_pdb

    limits = {name: load_pdb(name).aircraft for name in AIRCRAFT}
    pairs = _pairs()
    rng = random.Random(seed)
    wind_rng = random.Random(seed + 1)  # the same routes with and without wind
    with path.open("w", encoding="utf-8", newline="") as stream:
        out = csv.writer(stream, lineterminator="\n")
        out.writerow(
            [
                "origin", "destination", "aircraft", "weight_kg", "cruise_altitude_ft",
                "cruise_mach", "waypoint_spacing_nm",
            ] + (["wind_component_kt"] if wind else []) + (["departure_time"] if weather else [])
        )  # fmt: skip
        for _ in range(n):
            origin, destination, distance_nm = rng.choice(pairs)
            name = rng.choice(AIRCRAFT)
            ac = limits[name]
            span = ac.mtow_kg - ac.oew_kg
            # enough fuel for the distance: a light E190 cannot fly 2,400 nm (the weight would
            # fall below its OEW), and a benchmark of error rows would measure the wrong thing
            low = ac.oew_kg + (0.35 + 0.35 * distance_nm / MAX_NM) * span
            weight_kg = round(rng.uniform(low, ac.mtow_kg - 0.05 * span))
            top_ft = min(float(ac.max_altitude_ft), 39000.0)
            altitude_ft = rng.randrange(28000, int(top_ft) + 1, 1000)
            mach = round(rng.uniform(0.72, min(float(ac.mmo) - 0.02, 0.80)), 2)
            row = [origin, destination, name, weight_kg, altitude_ft, mach, 25]
            # a headwind needs more fuel: the weights above leave room for 60 kt of it
            row += [round(wind_rng.uniform(-60.0, 60.0))] if wind else []
            if weather:  # departures every minute over two hours
                minute = wind_rng.randrange(120)
                row.append(f"2026-12-15T{9 + minute // 60:02d}:{minute % 60:02d}:00Z")
            out.writerow(row)


#: The environment of the measured runs: Python writes its bytecode, as it does for a user (with
#: PYTHONDONTWRITEBYTECODE set, as on this project's machines, every run would compile each
#: module changed since its .pyc was written: some 0.1 s that no user's second run pays).
USER_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}

# Runs one batch in a child of a fresh interpreter, so that RUSAGE_CHILDREN sees only that run:
# the peak RSS of its largest process, and the CPU time of all of them (user and system).
_MEASURE = """
import resource, subprocess, sys
subprocess.run(sys.argv[1:], check=False, stdout=subprocess.DEVNULL)
use = resource.getrusage(resource.RUSAGE_CHILDREN)
print(use.ru_maxrss, use.ru_utime + use.ru_stime)
"""


def run_batch(
    routes: Path, results: Path, jobs: int | None, weather: Path | None = None
) -> tuple[float, float, int, float]:
    """Wall time (s) of `vnav batch`, the peak RSS of its largest process (MiB), error rows,
    and the CPU time of all its processes (s): on a shared machine, other work slows the wall
    time of a run far more than its CPU time, which tells two versions' work apart better."""
    command = [sys.executable, "-m", "vnav_cli", "batch", str(routes), "-o", str(results)]
    command += ["--quiet"] + (["--jobs", str(jobs)] if jobs else [])
    command += ["--weather", str(weather)] if weather else []
    t0 = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-c", _MEASURE, *command],
        check=True,
        capture_output=True,
        text=True,
        env=USER_ENV,
    )
    wall_s = time.perf_counter() - t0
    rss_kib, cpu_s = done.stdout.split()[-2:]
    peak_mib = int(rss_kib) / 1024.0  # ru_maxrss is in KiB on Linux
    with results.open(encoding="utf-8", newline="") as stream:
        errors = sum(row["status"] != "ok" for row in csv.DictReader(stream))
    return wall_s, peak_mib, errors, float(cpu_s)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", default="1000,10000,100000", help="route counts, e.g. 1000")
    parser.add_argument("--jobs", type=int, default=None, help="vnav batch --jobs (default: CPUs)")
    parser.add_argument("--wind", action="store_true", help="give every route a constant wind")
    parser.add_argument("--weather", action="store_true", help="fly every route through a field")
    parser.add_argument("--repeats", type=int, default=1, help="runs of each size (default 1)")
    args = parser.parse_args()
    sizes = [int(s) for s in args.sizes.split(",") if s]
    repeats = max(1, args.repeats)
    print(
        f"{'routes':>8}  {'wall (s)':>9}  {'flights/s':>9}  {'peak RSS (MiB)':>14}  errors  "
        f"{'CPU (s)':>8}"
    )
    with tempfile.TemporaryDirectory(prefix="vnav-bench-") as tmp:
        field = write_field(Path(tmp) / "field.nc") if args.weather else None
        runs: dict[int, list[float]] = {n: [] for n in sizes}
        for n in sizes:
            write_routes(Path(tmp) / f"routes-{n}.csv", n, wind=args.wind, weather=args.weather)
        for _ in range(repeats):  # (the sizes in turn, so that a slow spell hits them all)
            for n in sizes:
                routes, results = Path(tmp) / f"routes-{n}.csv", Path(tmp) / f"results-{n}.csv"
                wall_s, peak_mib, errors, cpu_s = run_batch(routes, results, args.jobs, field)
                runs[n].append(n / wall_s)
                print(
                    f"{n:>8}  {wall_s:>9.2f}  {n / wall_s:>9.0f}  {peak_mib:>14.1f}  {errors:>6}  "
                    f"{cpu_s:>8.2f}"
                )
        if repeats > 1:
            for n in sizes:
                rates = runs[n]
                print(
                    f"{n:>8} routes, {repeats} runs: median {statistics.median(rates):.0f} "
                    f"flights/s, {min(rates):.0f}-{max(rates):.0f}"
                )
    if args.weather:
        print("target: >= 5,000 flights/s for 100,000 routes through a gridded field")
    else:
        print("target: >= 8,000 flights/s for 10,000 routes and >= 10,000 for 100,000, flat memory")


if __name__ == "__main__":
    main()
