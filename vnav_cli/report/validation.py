"""Writers of `vnav validate` results: a console table and the CSV contract (the Markdown
report is report/validation_report.py's)."""

from __future__ import annotations

import csv
import io
from collections.abc import Sequence
from typing import Any

from vnav_cli.errors import one_line
from vnav_cli.reference.compare import PhaseComparison, Validation
from vnav_cli.report.figures import shown

CSV_COLUMNS = (
    "plan",
    "phase",
    "fuel_pdb_kg",
    "fuel_ref_kg",
    "fuel_diff_pct",
    "time_pdb_min",
    "time_ref_min",
    "time_diff_pct",
)


def _row(plan: str, c: PhaseComparison) -> list[Any]:
    return [
        plan,
        c.phase,
        round(c.fuel_pdb_kg, 2),
        round(c.fuel_ref_kg, 2),
        round(c.fuel_diff_pct, 3),
        round(c.time_pdb_min, 3),
        round(c.time_ref_min, 3),
        round(c.time_diff_pct, 3),
    ]


def to_csv(results: Sequence[Validation]) -> str:
    """Exactly the columns plan,phase,fuel_pdb_kg,...,time_diff_pct; a `total` row per plan."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_COLUMNS)
    for v in results:
        for c in v.phases:
            w.writerow(_row(v.plan, c))
        w.writerow(_row(v.plan, v.total))
    return buf.getvalue()


def _table_rows(v: Validation) -> list[list[str]]:
    rows = []
    for c in (*v.phases, v.total):
        rows.append(
            [
                c.phase,
                shown(c.fuel_pdb_kg, "fuel_kg"),
                shown(c.fuel_ref_kg, "fuel_kg"),
                shown(c.fuel_diff_kg, "fuel_kg", signed=True),
                shown(c.fuel_diff_pct, "pct"),
                shown(c.time_pdb_min, "time_min"),
                shown(c.time_ref_min, "time_min"),
                shown(c.time_diff_min, "time_min", signed=True),
                shown(c.time_diff_pct, "pct"),
            ]
        )
    return rows


HEADERS = [
    "phase",
    "fuel PDB (kg)",
    "fuel ref (kg)",
    "diff (kg)",
    "diff (%)",
    "time PDB (min)",
    "time ref (min)",
    "diff (min)",
    "diff (%)",
]
SPACING_HEADERS = [
    "spacing (nm)",
    "segments",
    "fuel PDB (kg)",
    "fuel diff (%)",
    "time diff (%)",
    "engine (ms)",
]


def _spacing_rows(v: Validation) -> list[list[str]]:
    return [
        [
            f"{p.spacing_nm:g}",
            str(p.segments),
            f"{p.fuel_pdb_kg:.1f}",
            f"{p.fuel_diff_pct:+.3f}",
            f"{p.time_diff_pct:+.3f}",
            f"{p.engine_ms:.2f}",
        ]
        for p in v.spacing
    ]


def _reference_label(v: Validation) -> str:
    if v.reference_kind == "pybada":
        from vnav_cli.reference import pybada_flight as pf

        return (
            f"pyBADA reference ({pf.HP_STEP_FT:g} ft, {pf.SPEED_STEP_KT:g} kt, "
            f"{pf.CRUISE_STEP_NM:g} nm steps)"
        )
    return f"reference (step {v.reference_step_s:g} s)"


def to_table(results: Sequence[Validation]) -> str:
    """Per plan: phases and total by both methods, then the spacing trade-off if asked for."""
    from tabulate import tabulate

    blocks = []
    for v in results:
        head = (
            f"{one_line(v.plan)} ({v.aircraft}, {v.distance_nm:.0f} nm): PDB engine "
            f"{v.engine_ms:.2f} ms, "
            f"{_reference_label(v)} {v.reference_s:.2f} s, {v.speed_ratio:.0f}x faster"
        )
        text = (
            head
            + "\n"
            + tabulate(
                _table_rows(v),
                headers=HEADERS,
                disable_numparse=True,
                colalign=("left",) + ("right",) * 8,
            )
        )
        if v.spacing:
            text += "\n\nwaypoint spacing against accuracy:\n" + tabulate(
                _spacing_rows(v),
                headers=SPACING_HEADERS,
                disable_numparse=True,
                colalign=("right",) * 6,
            )
        blocks.append(text)
    return "\n\n".join(blocks) + "\n"
