"""Writers of `vnav validate` results: a console table, the CSV contract, the Markdown report."""

from __future__ import annotations

import csv
import io
import itertools
import platform
import re
import textwrap
from collections.abc import Sequence
from datetime import date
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


#: The characters Markdown reads as markup in a plan's name, its aircraft or its file name: a
#: name "A|B" split its row of the report's totals in two cells (a hostile-input review).
_MARKUP = str.maketrans({c: "\\" + c for c in "\\`*_[]<>|&~#"})


def _md(text: str) -> str:
    """Text of a plan (its name, aircraft, file name) as a Markdown report shows it: one line,
    every markup character escaped."""
    return one_line(text).translate(_MARKUP)


def _code(text: str) -> str:
    """A file name as a Markdown code span, fenced by one more backtick than it holds."""
    text = one_line(text)
    fence = "`" * (max((len(run) for run in re.findall("`+", text)), default=0) + 1)
    pad = " " if text.startswith("`") or text.endswith("`") else ""
    return f"{fence}{pad}{text}{pad}{fence}"


def _phase_section(v: Validation) -> list[str]:
    """A flight's heading and per-phase table in a Markdown report."""
    from tabulate import tabulate

    return [
        f"### {_md(v.plan)}\n",
        f"{_code(v.source)}, {_md(v.aircraft)}, {v.distance_nm:.1f} nm.\n",
        tabulate(_table_rows(v), headers=HEADERS, tablefmt="github", disable_numparse=True) + "\n",
    ]


def _total_cells(v: Validation) -> list[str]:
    """A flight's row of a report's totals table, up to its run times."""
    return [
        _md(v.plan),
        _md(v.aircraft),
        f"{v.distance_nm:.0f}",
        f"{v.total.fuel_pdb_kg:.1f}",
        f"{v.total.fuel_ref_kg:.1f}",
        f"{v.total.fuel_diff_pct:+.3f}",
        f"{v.total.time_pdb_min:.2f}",
        f"{v.total.time_ref_min:.2f}",
        f"{v.total.time_diff_pct:+.3f}",
        f"{max(abs(c.fuel_diff_pct) for c in v.phases):.2f}",
    ]


def _total_headers(ref: str) -> list[str]:
    """The headers of _total_cells, the reference named `ref`."""
    return [
        "flight",
        "aircraft",
        "distance (nm)",
        "fuel PDB (kg)",
        f"fuel {ref} (kg)",
        "fuel diff (%)",
        "time PDB (min)",
        f"time {ref} (min)",
        "time diff (%)",
        "worst phase fuel diff (%)",
    ]


def to_markdown(results: Sequence[Validation], command: str) -> str:
    """The paper-style validation report (docs/validation.md)."""
    from tabulate import tabulate

    out: list[str] = []
    add = out.append
    if results and all(v.reference_kind == "pybada" for v in results):
        return _pybada_markdown(results, command)
    add("# Validation: the PDB method against vnav's point-mass reference simulation\n")
    add(
        f"Generated by `{command}` on {date.today().isoformat()} "
        f"(Python {platform.python_version()}, {platform.machine()}); do not edit by hand.\n"
    )
    add(
        "The paper that defines the method (Murrieta-Mendoza & Botez, ASME IMECE2014-37568) "
        "found its PDB costing 1.49-3.17 % above a full dynamic model in fuel for its Aircraft A "
        "and 0.92-1.04 % for Aircraft B, with time within 1 %. vnav's targets on every sample "
        "flight, at 25 nm waypoint spacing: total fuel within 0.5 % and total time within 0.3 % "
        "of the reference, each phase's fuel within 2 %.\n"
    )
    add(
        "The reference (`vnav_cli/reference/simulate.py`) flies the same schedule along the same "
        "route with the same aircraft model (OpenAP data, `vnav_cli/model/physics.py`) by "
        "time-stepping the point-mass equations (RK2, weight updated every step, the last step "
        "of each phase landing exactly on its altitude, speed or distance; the top of descent "
        "placed so that the descent ends at the destination within 0.01 nm). It never reads the "
        "PDB. Differences are (PDB - reference) / reference.\n"
    )
    add("## Totals\n")
    rows = [
        [*_total_cells(v), f"{v.engine_ms:.2f}", f"{v.reference_s:.2f}", f"{v.speed_ratio:.0f}"]
        for v in results
    ]
    add(
        tabulate(
            rows,
            headers=[*_total_headers("ref"), "engine (ms)", "reference (s)", "ratio"],
            tablefmt="github",
            disable_numparse=True,
        )
        + "\n"
    )
    fuel = [abs(v.total.fuel_diff_pct) for v in results]
    tdiff = [abs(v.total.time_diff_pct) for v in results]
    worst_phase = max(abs(c.fuel_diff_pct) for v in results for c in v.phases)
    add(
        f"Over these {len(results)} flights: total fuel differs by {min(fuel):.3f}-"
        f"{max(fuel):.3f} % (target 0.5 %), total time by {min(tdiff):.3f}-{max(tdiff):.3f} % "
        f"(target 0.3 %), and the worst single phase by {worst_phase:.2f} % (target 2 %).\n"
    )
    add("## Per phase\n")
    for v in results:
        out.extend(_phase_section(v))
        if v.spacing:
            add("Waypoint spacing against accuracy and engine time:\n")
            add(
                tabulate(
                    _spacing_rows(v),
                    headers=SPACING_HEADERS,
                    tablefmt="github",
                    disable_numparse=True,
                )
                + "\n"
            )
    add(lto_comparison_markdown())
    add(DISCUSSION)
    return "\n".join(out)


def _pybada_markdown(results: Sequence[Validation], command: str) -> str:
    """The validation report of BADA-built PDBs against pyBADA (docs/validation-bada.md)."""
    from tabulate import tabulate

    from vnav_cli.model.bada import pybada_version
    from vnav_cli.reference import pybada_flight as pf
    from vnav_cli.reference.simulate import CLOSE_NM

    out: list[str] = []
    add = out.append
    add("# Validation: BADA-built PDBs against pyBADA's own trajectory segments\n")
    add(
        f"Generated by `{command}` on {date.today().isoformat()} "
        f"(Python {platform.python_version()}, {platform.machine()}, pyBADA "
        f"{pybada_version()}); do not edit by hand.\n"
    )
    add(
        "Each PDB was built by `vnav pdb build --model bada3|bada4` from BADA files read through "
        "EUROCONTROL's pyBADA (docs/bada.md). The reference is pyBADA itself: its trajectory "
        "segments (`trajectorySegments.constantSpeedRating` for climbs and descents, `accDec` "
        "for the acceleration and the deceleration, `constantSpeedLevel` for the cruise; "
        "clean configuration) fly the same schedule as the PDB method, driven by the code of "
        "vnav's own reference simulation (`vnav_cli/reference/pybada_flight.py`), in steps of "
        f"{pf.HP_STEP_FT:g} ft, {pf.SPEED_STEP_KT:g} kt and {pf.CRUISE_STEP_NM:g} nm, the top "
        f"of descent placed so that the descent ends at the destination within {CLOSE_NM:g} "
        "nm. It never reads the PDB. Differences are (PDB - pyBADA) / pyBADA. The aircraft are "
        "the demo aircraft that ship inside pyBADA, not real types: these figures measure "
        "vnav's tables against pyBADA's integration, not either against an aircraft.\n"
    )
    add("## Totals, and vnav's engine time next to pyBADA's on the same flights\n")
    rows = [
        [
            *_total_cells(v),
            f"{v.engine_ms:.2f}",
            f"{v.reference.one_pass_s:.2f}",
            f"{v.reference_s:.2f}",
            f"{v.reference.one_pass_s * 1000.0 / v.engine_ms:.0f}",
        ]
        for v in results
    ]
    headers = [
        *_total_headers("pyBADA"),
        "vnav engine (ms)",
        "pyBADA one pass (s)",
        "pyBADA all passes (s)",
        "ratio (one pass)",
    ]
    add(tabulate(rows, headers=headers, tablefmt="github", disable_numparse=True) + "\n")
    add(
        "vnav engine: the mean wall time of one `cost_flight` call on the loaded PDB (the "
        "whole flight, its top of descent placed). pyBADA one pass: the wall time of pyBADA's "
        "segments flying the flight once (climb, cruise, descent); all passes: with the passes "
        "that moved the top of descent until the descent ended at the destination. "
        "`benchmarks/bench_bada.py` prints the same figures.\n"
    )
    add("## Per phase\n")
    for v in results:
        out.extend(_phase_section(v))
    add(BADA_DISCUSSION)
    return "\n".join(out)


BADA_DISCUSSION = """## Reading the figures

- **The same model on both sides.** vnav evaluates the BADA equations with numpy from the
  coefficients pyBADA read (`vnav_cli/model/bada.py`; tests/unit/test_bada.py checks drag,
  thrust and fuel flow against pyBADA's scalar functions to 1e-4 and the rate of climb against
  pyBADA's ROCD and energy share factor), so what remains is the cost of the tables:
  interpolation between grid points and the band-by-band weight update.
- **Deceleration of a BADA 4 aircraft.** pyBADA's `accDec` takes the fuel flow of an idle
  descent from the general fuel coefficient at idle thrust, CF(CT_idle), which for Dummy-TWIN is
  about 5 % above the idle coefficient CF_idle that its `constantSpeedRating` (and vnav, in every
  idle phase) uses; the deceleration rows differ by that, a few tenths of a kilogram.
- **Time of the 250 kt climb.** The tables give a band's time as its distance over the TAS at
  the band's middle; pyBADA integrates the time. The difference, under 1 % of a two-minute
  phase, is the table method's, as in docs/validation.md.
"""


#: (aircraft, seats) of the comparison with ICAO's fuel-by-distance tables: the seats are
#: OpenAP's `pax.max`, filled to 80 % at ICAO's 100 kg per passenger with baggage.
ICAO_COMPARISON = (("A320", 180), ("E190", 114))
ICAO_DISTANCES_NM = (500.0, 1000.0, 2000.0)
#: ICAO's fuel consumption by distance flown (kg, distances in nm), LTO cycle included: the
#: table of Appendix C of the ICAO Carbon Emissions Calculator Methodology (a modified CORINAIR
#: table), rows 320 (A320) and E90 (Embraer 190) up to 2,000 nm, as transcribed in
#: AOSSIE-Org/CarbonFootprint-API, raw_data/flights.json (commit
#: 8d6f9ae0088a990f7d5376269f7102fd3ace707b); two other public repositories hold the same
#: numbers, one citing the methodology's version 10 (2017), the other its version 9
#: (docs/validation.md). The methodology's PDF was not read: the stored copies found give its
#: first pages only.
ICAO_FUEL_BY_DISTANCE_KG: dict[str, tuple[tuple[float, float], ...]] = {
    "A320": (
        (125.0, 1672.0), (250.0, 3430.0), (500.0, 4585.0), (750.0, 6212.0),
        (1000.0, 7772.0), (1500.0, 10766.0), (2000.0, 13648.0),
    ),
    "E190": (
        (125.0, 1338.0), (250.0, 2688.0), (500.0, 3567.0), (750.0, 4695.0),
        (1000.0, 5778.0), (1500.0, 7871.0), (2000.0, 9913.0),
    ),
}  # fmt: skip


def icao_fuel_kg(aircraft: str, distance_nm: float) -> float:
    """ICAO's fuel for distance_nm, linear between the table's distances (the comparison's
    distances are tabulated ones, so no interpolation happens there)."""
    rows = ICAO_FUEL_BY_DISTANCE_KG[aircraft]
    if not rows[0][0] <= distance_nm <= rows[-1][0]:
        raise ValueError(f"{distance_nm} nm is outside ICAO's table for the {aircraft}")
    for (d0, f0), (d1, f1) in itertools.pairwise(rows):
        if distance_nm <= d1:
            return f0 + (f1 - f0) * (distance_nm - d0) / (d1 - d0)
    raise AssertionError("unreachable")


def lto_trip_fuel_kg(aircraft: str, seats: int, distance_nm: float) -> tuple[float, float, float]:
    """Trip fuel of a fuel plan over distance_nm (along the equator, still air, ISA, the
    aircraft's default speeds and altitude) at ZFW = OEW + 80 % of the seats x 100 kg, and its
    take-off and approach parts (kg)."""
    from vnav_cli.costing import cost_plan_text
    from vnav_cli.pdb.search import load_pdb
    from vnav_cli.route import Place, build_route

    zfw_kg = load_pdb(aircraft).aircraft.oew_kg + 0.8 * seats * 100.0
    lon = distance_nm / 60.0
    lon *= (
        distance_nm
        / build_route((Place(None, None, 0.0, 0.0), Place(None, None, 0.0, lon))).length_nm
    )
    text = (
        f"aircraft: {aircraft}\norigin: {{lat: 0, lon: 0}}\ndestination: {{lat: 0, lon: {lon!r}}}\n"
        f"zfw_kg: {zfw_kg!r}\n"
    )
    fp = cost_plan_text(text, f"{aircraft} {distance_nm:.0f} nm").fuel_plan
    return fp.trip_kg, fp.takeoff_kg, fp.approach_kg


def lto_comparison_markdown() -> str:
    """The section comparing trip fuel with the LTO figures to ICAO's fuel-by-distance tables."""
    from tabulate import tabulate

    from vnav_cli.pdb.search import load_pdb

    rows = []
    figures: dict[str, dict[float, tuple[float, float, float, float]]] = {}
    for aircraft, seats in ICAO_COMPARISON:
        taxi_kg = load_pdb(aircraft).aircraft.defaults.get("taxi_kg") or 0.0
        for distance_nm in ICAO_DISTANCES_NM:
            trip, takeoff, approach = lto_trip_fuel_kg(aircraft, seats, distance_nm)
            icao = icao_fuel_kg(aircraft, distance_nm)
            figures.setdefault(aircraft, {})[distance_nm] = (trip, takeoff, approach, icao)
            rows.append(
                [aircraft, f"{distance_nm:.0f}", f"{trip:.0f}", f"{takeoff:.0f}",
                 f"{approach:.0f}", f"{icao:.0f}", f"{trip / icao:.3f}",
                 f"{(trip + 2 * taxi_kg) / icao:.3f}"]
            )  # fmt: skip
    table = tabulate(
        rows,
        headers=[
            "aircraft", "distance (nm)", "vnav trip fuel (kg)", "of which take-off (kg)",
            "of which approach (kg)", "ICAO table (kg)", "vnav / ICAO",
            "(vnav + 2 x taxi) / ICAO",
        ],
        tablefmt="github",
        disable_numparse=True,
    )  # fmt: skip
    return (
        LTO_COMPARISON_TEXT
        + f"\n{table}\n\n"
        + _lto_discussion(figures)
        + LTO_COMPARISON_DISCUSSION
    )


def _percent_range(values: Sequence[float]) -> str:
    """`73-79 %` (or `84 %` when they round alike) of fractions."""
    low, high = (f"{100.0 * v:.0f}" for v in (min(values), max(values)))
    return f"{low} %" if low == high else f"{low}-{high} %"


def _lto_discussion(figures: dict[str, dict[float, tuple[float, float, float, float]]]) -> str:
    """The discussion's figures, from the table's own (trip, take-off, approach, ICAO) per
    aircraft and distance: the ratios at each distance, the marginal fuel from 1,000 to 2,000
    nm and what it leaves at zero distance."""
    at = {d: [f[d][0] / f[d][3] for f in figures.values()] for d in ICAO_DISTANCES_NM}
    ratios = (
        ", ".join(f"{_percent_range(at[d])} at {d:,.0f} nm" for d in ICAO_DISTANCES_NM[:-1])
        + f" and {_percent_range(at[ICAO_DISTANCES_NM[-1]])} at {ICAO_DISTANCES_NM[-1]:,.0f} nm"
    )
    slopes, fixed = [], []
    for aircraft, f in figures.items():
        vnav = (f[2000.0][0] - f[1000.0][0]) / 1000.0
        icao = (f[2000.0][3] - f[1000.0][3]) / 1000.0
        slopes.append(
            f"{100.0 * (vnav / icao - 1.0):.0f} % above for the {aircraft} ({vnav:.3f} against "
            f"{icao:.3f} kg/nm)"
        )
        fixed.append((aircraft, f[1000.0][3] - 1000.0 * icao, f[1000.0][0] - 1000.0 * vnav))
    lto = [v[1] + v[2] for f in figures.values() for v in f.values()]
    icao_fixed = " and ".join(f"{10 * round(k / 10):,.0f} kg ({a})" for a, k, _ in fixed)
    vnav_fixed = " and ".join(f"{10 * round(v / 10):,.0f}" for _, _, v in fixed)
    text = (
        f"vnav's trip fuel is, of ICAO's, {ratios}. The marginal fuel from 1,000 to 2,000 nm, "
        f"where the cruise dominates, is {' and '.join(slopes)}: the gap at short distances is "
        f"a fixed part. Extended to zero distance, ICAO's 1,000-2,000 nm slope leaves about "
        f"{icao_fixed} that do not grow with distance, vnav's about {vnav_fixed} kg (of the "
        f"order of its take-off and approach fuel together, {min(lto):.0f}-{max(lto):.0f} kg)."
    )
    return textwrap.fill(text, width=96, break_on_hyphens=False) + "\n"


LTO_COMPARISON_TEXT = """\
## Trip fuel with take-off and landing, against ICAO's fuel-by-distance tables

A fuel plan's trip runs from brake release to touchdown: the PDB's `lto:` figures below 2,000 ft
plus the costed profile above. The ICAO Carbon Emissions Calculator Methodology tabulates the
fuel of a flight by the distance flown, landing and take-off cycle included, in its Appendix C
(a CORINAIR fuel table with regional jets added), which makes it the natural check. vnav's
figures below are for a great-circle flight in still air and ISA at the aircraft's default
speeds and cruise altitude, at a zero-fuel weight of OEW + 80 % of OpenAP's maximum seats at
100 kg a passenger (ICAO's passenger mass).

**Where ICAO's figures come from.** The methodology's PDF itself could not be read: the stored
copies found (version 3 on scribd, version 7 on fdocuments.us, version 10 on info.5y1.org) give
its first pages only, not the appendix. The rows below, ICAO's codes 320 (A320) and E90
(Embraer 190), are taken from the table as transcribed in
`AOSSIE-Org/CarbonFootprint-API`, `raw_data/flights.json` (commit 8d6f9ae0): for the 320,
1,672 / 3,430 / 4,585 / 6,212 / 7,772 / 10,766 / 13,648 kg at 125 / 250 / 500 / 750 / 1,000 /
1,500 / 2,000 nm; for the E90, 1,338 / 2,688 / 3,567 / 4,695 / 5,778 / 7,871 / 9,913 kg. Two
other public repositories hold the same numbers: the 320 row in one that names the
methodology's version 10 (2017) as its source, both rows in one that names version 9. Which
later version (11 to 13) still prints these rows was not checked. The three distances compared
are tabulated ones, so no interpolation is involved (`icao_fuel_kg` in
`vnav_cli/report/validation.py` interpolates linearly in between). The last column adds twice
the PDB's `taxi_kg` (13 min at idle each way): ICAO's reference LTO cycle counts 26 minutes of
taxi and ground idle, and vnav's trip counts none.
"""

LTO_COMPARISON_DISCUSSION = """\
ICAO's table is a fleet average built on CORINAIR's fuel figures (the EMEP/CORINAIR guidebook's
air traffic chapter, whose LTO cycle is the part below 1,000 m,
https://docslib.org/doc/3996266/b851-1-air-traffic-activities-080501-080504-om080501-to-the-unece1;
its aircraft list maps the code 320 to the A320-111,
https://docslib.org/doc/6629993/b851-vs-2-3-spreadsheet-1), for no stated weight; vnav's is one
flight at one weight on OpenAP's model of today's variant. A ratio near 1
at long range and below 1 at short range is what that difference predicts; a closer match is
not to be expected. tests/validation/test_icao_fuel_by_distance.py recomputes these ratios and
keeps vnav / ICAO within 0.70-1.05 at each distance and the 1,000-2,000 nm marginal ratio
within 0.95-1.25.
"""

DISCUSSION = """## Where the remaining error comes from

- **Cruise, weight update every waypoint.** The paper traces most of its error to updating the
  weight only every 25 nm: its Cruise Mach lookup takes the weight at the start of each segment,
  so every segment burns a little more than with the weight updated continuously, an error that
  grows with the spacing (in vnav, +0.03 % at 5 nm to +0.25 % at 100 nm and +1.1 % at 500 nm on
  the E190 flights). vnav takes the fuel flow at the mid-segment weight instead, estimated from
  the start-weight flow (a second-order update, two lookups a segment), which leaves an error of
  the order of the spacing squared: the spacing tables above show the fuel no longer moving with
  the spacing, so a coarse spacing costs no accuracy, only the segment output.
- **Climb near the ceiling: interpolation in weight.** A band's fuel grows sharply with weight as
  the rate of climb tends to zero, so linear interpolation between weights overestimates it. With
  8 weights from OEW to MTOW the A330-300's heavy climbs came out up to 3 % high (and the short
  cruise that follows absorbed the longer climb distance, 21 % off on a one-minute cruise). The
  builder now tabulates the climb tables on 22 weights (`CLIMB_WEIGHT_POINTS` in
  `vnav_cli/model/builder.py`). The cruise table has 22 weights too (`CRUISE_WEIGHT_POINTS`):
  level-flight fuel flow is convex in weight (induced drag goes as its square), and with 8
  weights every sample cruise came out 0.03-0.04 % high, whatever the spacing (B789 KSFO-PHNL:
  +9 kg). Weights bunched towards MTOW were tried and did worse for mid-weight flights. The
  other tables keep 8 weights, where the functions are nearly linear.
- **The drag rise: interpolation in Mach.** Above the critical Mach (about M0.72 at a cruise lift
  coefficient) the wave drag grows as (M - Mcr)^4 (Gur, Mason & Schetz 2010, the model in
  `vnav_cli/model/physics.py`), so the fuel flow is convex in Mach there. With Mach nodes every
  0.02 the flights between two nodes came out up to 0.14 % high (A359 LFPG-KJFK at M0.85,
  between 0.84 and 0.86); the builder now puts a node every 0.01 from M0.70 to MMO, and every
  sample flight is within 0.05 % again (B738 KJFK-KMIA, at M0.785 between two nodes, the most).
- **Closing on the destination.** The PDB method stops iterating the top of descent as soon as the
  descent ends within the plan's tolerance short of the destination (default 0.1 nm, down from
  0.5 nm for this reason), while the reference closes to 0.01 nm; on a short cruise that gap is a
  visible share of the phase.
- **Band times.** A band's time is its distance over the TAS at mid-band (paper eq. 5), the
  acceleration's over the mean of its initial and final TAS: second-order accurate, visible as
  the -0.2 to -0.4 % time differences of the 250 kt bands, where the TAS changes most per band.
- **What is the same in both.** Both use the same forces, thrust and fuel-flow model, the same
  energy share while changing speed (0.3 to altitude, BADA 3's value) and the same ISA
  pressure-altitude convention, so these numbers measure the cost of the tables and of the
  method's discretisation, not model error. How good OpenAP is for the real aircraft is a
  separate question that this comparison does not answer.
- **BADA aircraft.** PDBs built from BADA through pyBADA (`vnav pdb build --model bada3|bada4`)
  are compared with pyBADA's own trajectory segments flying the same schedule in
  [validation-bada.md](validation-bada.md) (`vnav validate --reference pybada`), with vnav's
  engine time next to pyBADA's on the same flights.
"""
