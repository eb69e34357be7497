"""The picture of flights (`vnav plot`): altitude against distance, each phase in its colour,
TOC, TOD and step climbs marked, the weight and the fuel used on axes of their own at the right;
several flights overlaid, each in its own line style.

Needs matplotlib (the `plot` extra), imported only here and only when a plot is drawn.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import Any

from vnav_cli.engine.result import FlightResult
from vnav_cli.errors import VnavError

FORMATS = ("png", "svg")
#: One colour a phase, the same in every plot (matplotlib's tab10 and tab20 palettes).
PHASE_COLOURS = {
    "climb_ias_250": "#9edae5",
    "acceleration": "#17becf",
    "climb_ias": "#1f77b4",
    "climb_mach": "#2ca02c",
    "cruise": "#7f7f7f",
    "step_climb": "#bcbd22",
    "descent_mach": "#ff7f0e",
    "descent_ias": "#d62728",
    "deceleration": "#9467bd",
    "descent_ias_250": "#e377c2",
}
LINE_STYLES = ("-", "--", ":", "-.")
WEIGHT_COLOUR = "#000000"
FUEL_COLOUR = "#8c564b"


class PlotError(VnavError):
    """A plot that cannot be drawn: matplotlib missing, an unknown format."""


def _literal(text: str) -> str:
    """Text drawn as written: matplotlib reads what lies between two `$` as mathematics (a
    plan named 'x_1 $^$ y' failed with a traceback, 'Fare $5 to $9' lost its dollars)."""
    return text.replace("$", r"\$")


def _matplotlib() -> Any:
    try:
        import matplotlib
    except ImportError:
        raise PlotError("vnav plot needs matplotlib: pip install 'vnav-cli[plot]'") from None
    matplotlib.use("Agg")  # files only: never a window, never a display
    from matplotlib.figure import Figure

    return Figure


def _profile(result: FlightResult) -> tuple[list[float], list[float], list[float], list[str]]:
    """Distance (nm), altitude (ft) and weight (kg) at each segment end, and each segment's
    phase."""
    segs = result.segments
    x = [segs[0].start_nm] + [s.end_nm for s in segs]
    alt = [segs[0].start_altitude_ft] + [s.end_altitude_ft for s in segs]
    weight = [segs[0].start_weight_kg] + [s.start_weight_kg - s.fuel_kg for s in segs]
    return x, alt, weight, [s.phase for s in segs]


def plot_flights(results: Sequence[FlightResult], fmt: str) -> bytes:
    """The image (PNG or SVG bytes) of the flights' vertical profiles."""
    if fmt not in FORMATS:
        raise PlotError(f"plot format {fmt!r}; allowed: {', '.join(FORMATS)}")
    Figure = _matplotlib()
    from matplotlib.lines import Line2D

    fig = Figure(figsize=(11.0, 5.8), dpi=110, layout="constrained")
    ax = fig.add_subplot()
    ax_weight = ax.twinx()
    ax_fuel = ax.twinx()
    ax_fuel.spines["right"].set_position(("axes", 1.115))
    seen: dict[str, None] = {}
    labelled = len(results) == 1  # overlaid flights: markers only, explained in the legend
    for index, r in enumerate(results):
        style = LINE_STYLES[index % len(LINE_STYLES)]
        x, alt, weight, phases = _profile(r)
        start = 0
        # one line a run of segments of one phase, each in the phase's colour
        for i in range(1, len(phases) + 1):
            if i == len(phases) or phases[i] != phases[start]:
                phase = phases[start]
                ax.plot(x[start : i + 1], alt[start : i + 1], style, lw=2.2,
                        color=PHASE_COLOURS.get(phase, "#000000"))  # fmt: skip
                seen.setdefault(phase)
                start = i
        t = r.totals
        toc_ft = r.cruise_altitude_ft
        ax.plot([t.toc_nm], [toc_ft], "^", color="#000000", ms=7)
        if labelled:
            ax.annotate("TOC", (t.toc_nm, toc_ft), textcoords="offset points", xytext=(-8, 8),
                        ha="right", fontsize=8)  # fmt: skip
        tod_ft = next((p.start_altitude_ft for p in r.phases if p.phase == "descent_mach"),
                      max(alt))  # fmt: skip
        ax.plot([t.tod_nm], [tod_ft], "v", color="#000000", ms=7)
        if labelled:
            ax.annotate("TOD", (t.tod_nm, tod_ft), textcoords="offset points", xytext=(8, 8),
                        ha="left", fontsize=8)  # fmt: skip
        for p in r.phases:
            if p.phase == "step_climb":
                ax.plot([p.start_nm], [p.start_altitude_ft], "s", color="#000000", ms=5)
                if labelled:
                    ax.annotate(f"step {p.end_altitude_ft:.0f} ft",
                                (p.start_nm, p.end_altitude_ft), textcoords="offset points",
                                xytext=(0, 8), ha="center", fontsize=8)  # fmt: skip
        ax_weight.plot(x, weight, style, lw=1.0, color=WEIGHT_COLOUR)
        ax_fuel.plot(x, [weight[0] - w for w in weight], style, lw=1.0, color=FUEL_COLOUR)
    ax.set_xlabel("distance from the origin (nm)")
    ax.set_ylabel("pressure altitude (ft)")
    top_ft = max(max(_profile(r)[1]) for r in results)
    ax.set_ylim(0, top_ft * 1.14)  # room for the TOC, TOD and step labels
    ax.set_xlim(left=0)
    ax.grid(True, lw=0.4, alpha=0.5)
    ax_weight.set_ylabel("weight (kg)", color=WEIGHT_COLOUR)
    ax_fuel.set_ylabel("fuel used (kg)", color=FUEL_COLOUR)
    ax_fuel.tick_params(axis="y", colors=FUEL_COLOUR)
    ax_fuel.set_ylim(bottom=0)
    handles = [Line2D([], [], color=PHASE_COLOURS.get(p, "#000000"), lw=2.2, label=p)
               for p in seen]  # fmt: skip
    handles += [
        Line2D([], [], color=WEIGHT_COLOUR, lw=1.0, label="weight (kg)"),
        Line2D([], [], color=FUEL_COLOUR, lw=1.0, label="fuel used (kg)"),
        Line2D([], [], color="#000000", ls="", marker="^", label="top of climb"),
        Line2D([], [], color="#000000", ls="", marker="v", label="top of descent"),
    ]
    if any(p.phase == "step_climb" for r in results for p in r.phases):
        handles.append(Line2D([], [], color="#000000", ls="", marker="s", label="step climb"))
    if len(results) > 1:
        handles += [
            Line2D([], [], color="#000000", ls=LINE_STYLES[i % len(LINE_STYLES)], lw=1.5,
                   label=_literal(f"{r.name} ({r.aircraft})"))
            for i, r in enumerate(results)
        ]  # fmt: skip
        title = "Vertical profiles"
    else:
        r = results[0]
        t = r.totals
        title = (
            f"{_literal(f'{r.name} ({r.aircraft})')}: fuel {t.fuel_kg:.0f} kg, time "
            f"{t.time_min:.0f} min, {t.distance_nm:.0f} nm"
        )
    ax.set_title(title, fontsize=11)
    fig.legend(handles=handles, loc="outside lower center", fontsize=7.5, ncols=6, frameon=False)
    buffer = io.BytesIO()
    # No date in the file and fixed SVG ids, so that the same flights give the same bytes; SVG
    # text stays text (searchable, selectable), not outlines.
    metadata = {"Date": None} if fmt == "svg" else {"Software": None}
    import matplotlib

    with matplotlib.rc_context({"svg.fonttype": "none", "svg.hashsalt": "vnav"}):
        fig.savefig(buffer, format=fmt, metadata=metadata)
    return buffer.getvalue()
