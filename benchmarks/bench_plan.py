"""Plan reading speed: a sample plan parsed and checked, and an alias bomb refused.

Target (formerly a timed unit test): a YAML alias bomb (nine levels of nine aliases, about 387
million nodes if expanded) refused in well under 0.5 s, because the loader stops at the first
anchor instead of expanding it.

    python benchmarks/bench_plan.py
"""

from __future__ import annotations

import statistics
import timeit
from pathlib import Path

from vnav_cli.errors import FlightPlanError
from vnav_cli.plan import parse_plan

ROOT = Path(__file__).resolve().parents[1]
PLAN = ROOT / "flightplans" / "e190-cyul-cyvr-4.yaml"


def alias_bomb() -> str:
    lines = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    for level in "bcdefghi":
        previous = chr(ord(level) - 1)
        lines.append(f"{level}: &{level} [" + ",".join([f"*{previous}"] * 9) + "]")
    return "\n".join(lines) + "\n"


def refuse(text: str) -> None:
    try:
        parse_plan(text, "bomb.yaml")
    except FlightPlanError:
        return
    raise SystemExit("the alias bomb was not refused")


def main() -> None:
    """Print the figures."""
    text = PLAN.read_text(encoding="utf-8")
    source = str(PLAN.relative_to(ROOT))
    parse_plan(text, source)  # warm: the PDB is read once per process
    runs = timeit.repeat(lambda: parse_plan(text, source), number=1, repeat=50)
    print(
        f"parse_plan {source}: best {min(runs) * 1e3:.3f} ms, "
        f"median {statistics.median(runs) * 1e3:.3f} ms over {len(runs)} runs"
    )
    bomb = alias_bomb()
    runs = timeit.repeat(lambda: refuse(bomb), number=1, repeat=20)
    print(
        f"alias bomb ({len(bomb)} bytes) refused: best {min(runs) * 1e3:.3f} ms, "
        f"worst {max(runs) * 1e3:.3f} ms over {len(runs)} runs   (target < 500 ms)"
    )


if __name__ == "__main__":
    main()
