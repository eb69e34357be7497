"""vnav's trip fuel against ICAO's fuel consumption by distance flown (the ICAO Carbon
Emissions Calculator Methodology's table): the comparison that `vnav validate --report` writes
into docs/validation.md, for two shipped types over three distances."""

from __future__ import annotations

import itertools
import textwrap
from collections.abc import Sequence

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
`vnav_cli/report/icao_comparison.py` interpolates linearly in between). The last column adds twice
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
