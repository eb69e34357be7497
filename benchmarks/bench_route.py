"""Route speed: positions along a route with a via point, as the engine asks for them.

Target (formerly a timed unit test): the 200 positions of a flight's segment boundaries along
CYUL - CYWG - CYVR in well under 1 ms.

    python benchmarks/bench_route.py
"""

from __future__ import annotations

import functools
import statistics
import timeit

import numpy as np

from vnav_cli.route import build_route, find_airport

CODES = ("CYUL", "CYWG", "CYVR")


def main() -> None:
    """Print the figures."""
    places = [find_airport(code) for code in CODES]
    route = build_route(places)
    print(f"route {' - '.join(CODES)}: {route.length_nm:.1f} nm")
    print(f"{'positions':>10}  {'best (ms)':>10}  {'median (ms)':>11}  {'us/point':>9}")
    for n in (200, 2_000, 20_000):
        distances_nm = np.linspace(0.0, route.length_nm, n)
        route.positions(distances_nm)  # warm: the geodesic object and the arrays
        runs = timeit.repeat(functools.partial(route.positions, distances_nm), number=1, repeat=20)
        best, median = min(runs), statistics.median(runs)
        print(f"{n:>10,}  {best * 1e3:>10.3f}  {median * 1e3:>11.3f}  {best / n * 1e6:>9.3f}")
    print("target: 200 positions in well under 1 ms (best of 20)")


if __name__ == "__main__":
    main()
