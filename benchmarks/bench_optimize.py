"""Optimisation speed: time per `vnav optimize` search for a few sample plans, and the wall
time of the command end to end.

Target (issue 12): the 2,000 nm E190 CYUL - CYVR flight with steps of 2,000 ft over
FL290-FL410 and Mach 0.72-0.82 by 0.01 in at most 1 s of wall time, end to end.

`vnav batch ROUTES --optimize`: routes a second over a list of 100 mixed routes (five aircraft),
end to end, with and without step climbs (issue 12 asks for at least 50 routes a second; a
list of 100 takes the process and pool start-up, about 0.5 s, into the rate, 20 could not
reach 50 a second even if costing took no time).

    python benchmarks/bench_optimize.py            # the default grid, one cost index
    python benchmarks/bench_optimize.py --quick    # fewer plans and runs
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from vnav_cli.plan import read_plan
from vnav_cli.planning.candidates import SearchGrid
from vnav_cli.planning.optimize import optimize
from vnav_cli.route import build_route

ROOT = Path(__file__).resolve().parents[1]
#: The environment of the measured runs: Python writes its bytecode, as it does for a user (with
#: PYTHONDONTWRITEBYTECODE set, as on this project's machines, every run would compile each
#: module changed since its .pyc was written).
USER_ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
TARGET = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"
PLANS = [
    "e190-cyul-cyvr-4.yaml",
    "a320-lfpg-lemd-steps.yaml",
    "a333-klax-kmsp-4.yaml",
    "b738-kjfk-kmia-steps.yaml",
    "a321-kjfk-klax.yaml",
]


def search_s(plan_path: Path, grid: SearchGrid, repeats: int) -> tuple[float, int, str]:
    """Best-of-`repeats` time (s) of one search (PDB loaded, route built), flights costed, and
    the optimum found."""
    plan, pdb = read_plan(plan_path)
    route = build_route(plan.places())
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        run = optimize(plan, pdb, route, grid, [plan.cost_index_kg_h])
        times.append(time.perf_counter() - t0)
    best = run.optima[0].best
    return min(times), run.n_flights, best.profile.label() if best else "none"


def cli_wall_s(plan_path: Path, repeats: int) -> list[float]:
    """Wall time of `python -m vnav_cli optimize PLAN` in a fresh process, each run, after one
    run not counted (which writes the bytecode)."""
    times = []
    for k in range(repeats + 1):
        t0 = time.perf_counter()
        subprocess.run(
            [sys.executable, "-m", "vnav_cli", "optimize", str(plan_path)],
            check=True,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            env=USER_ENV,
        )
        if k:
            times.append(time.perf_counter() - t0)
    return times


ROUTES = (
    ("CYUL", "CYVR", "E190", 45000),
    ("KLAX", "KMSP", "A333", 185000),
    ("LFPG", "LEMD", "A320", 70000),
    ("KJFK", "KMIA", "B738", 70000),
    ("EGLL", "LIRF", "A319", 60000),
)


def batch_routes_per_s(n: int, folder: Path, *options: str) -> float:
    """Routes a second of `vnav batch ROUTES --optimize` over n mixed routes, end to end."""
    routes = folder / "routes.csv"
    lines = ["origin,destination,aircraft,weight_kg"]
    for i in range(n):
        origin, destination, aircraft, weight_kg = ROUTES[i % len(ROUTES)]
        lines.append(f"{origin},{destination},{aircraft},{weight_kg - 500 * (i // len(ROUTES))}")
    routes.write_text("\n".join(lines) + "\n", encoding="utf-8")
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "vnav_cli", "batch", str(routes), "--optimize", "-q", *options],
        check=True,
        stdout=subprocess.DEVNULL,
        env=USER_ENV,
    )
    return n / (time.perf_counter() - t0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="two plans, one run each")
    args = parser.parse_args()
    repeats = 1 if args.quick else 3
    grid = SearchGrid()
    walls = cli_wall_s(TARGET, repeats)
    print(
        f"vnav optimize {TARGET.relative_to(ROOT)}, wall end to end: median "
        f"{statistics.median(walls):.2f} s, min {min(walls):.2f} s over {len(walls)} runs   "
        "(target <= 1 s)"
    )
    print("search time per optimisation (PDB loaded), default grid; then without step climbs:")
    for name in PLANS[:2] if args.quick else PLANS:
        for label, g in (("steps 2000", grid), ("no steps", replace(grid, step_ft=None))):
            seconds, flights, best = search_s(ROOT / "flightplans" / name, g, repeats)
            print(
                f"  {name:28s} {label:10s} {seconds:6.2f} s  {flights:5d} flights  "
                f"{seconds / flights * 1000:5.2f} ms/flight  best {best}"
            )
    with tempfile.TemporaryDirectory() as folder:
        for n, options in ((100, ("--steps", "none")), (100, ())):
            rate = batch_routes_per_s(n, Path(folder), *options)
            label = " ".join(options) or "steps 2000"
            print(
                f"vnav batch --optimize, {n} mixed routes, {label}: {rate:.1f} routes/s   "
                "(target >= 50 routes/s)"
            )


if __name__ == "__main__":
    main()
