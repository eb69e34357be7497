"""Reports of `vnav check` for CI systems: JSON, and JUnit XML (GitLab, Jenkins, GitHub test
reporters) with one testcase per plan and a failure that lists the figures that moved."""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from typing import Any
from xml.etree import ElementTree

from vnav_cli.baseline import DECIMALS, Difference
from vnav_cli.errors import one_line


def _plans(plans: Iterable[str], differences: Sequence[Difference]) -> list[str]:
    """Every plan a check is about: those given, and those only in the baseline (removed)."""
    return sorted(set(plans) | {d.plan for d in differences})


def _figure(d: Difference) -> dict[str, Any]:
    return {
        "phase": d.where or None,
        "figure": d.figure or None,
        "baseline": d.baseline,
        "now": d.now,
        "change": None if d.change is None else round(d.change, DECIMALS.get(d.figure, 6)),
        "change_pct": None if d.change_pct is None else round(d.change_pct, 4),
        "fails": d.fails,
        "note": d.note,
    }


def _status(mine: Sequence[Difference]) -> str:
    if any(d.fails for d in mine):
        return "failed"
    return "moved" if mine else "ok"


def to_json(
    plans: Iterable[str], differences: Sequence[Difference], baseline: str, rtol_pct: float
) -> str:
    """{"baseline", "rtol_pct", "failures", "plans": [{"plan", "status", "differences"}]}."""
    out = []
    for plan in _plans(plans, differences):
        mine = [d for d in differences if d.plan == plan]
        out.append(
            {"plan": plan, "status": _status(mine), "differences": [_figure(d) for d in mine]}
        )
    doc = {
        "baseline": baseline,
        "rtol_pct": rtol_pct,
        "failures": sum(1 for p in out if p["status"] == "failed"),
        "plans": out,
    }
    return json.dumps(doc, indent=2, ensure_ascii=False) + "\n"


def _line(d: Difference) -> str:
    where = f"{d.where} " if d.where else ""
    if d.change is None:
        return f"{where}{d.figure or ''}: {d.note} (baseline {d.baseline}, now {d.now})".strip()
    dec = DECIMALS.get(d.figure, 3)
    pct = "" if d.change_pct is None else f" ({d.change_pct:+.2f} %)"
    was, now = float(d.baseline or 0.0), float(d.now or 0.0)  # both numbers: there is a change
    return f"{where}{d.figure}: {was:.{dec}f} -> {now:.{dec}f}, {d.change:+.{dec}f}{pct}, {d.note}"


def to_junit(
    plans: Iterable[str], differences: Sequence[Difference], baseline: str, rtol_pct: float
) -> str:
    """JUnit XML: a testsuite `vnav check BASELINE`, one testcase per plan; a plan with a
    figure beyond tolerance (or added, removed, a phase gone) fails with every figure that moved
    in the failure's text; figures that moved within tolerance go to its system-out. File
    names are shown escaped (one_line): XML 1.0 cannot hold a control character, even escaped."""
    names = _plans(plans, differences)
    suite = ElementTree.Element(
        "testsuite", name=f"vnav check {one_line(baseline)}", tests=str(len(names)), errors="0"
    )
    failures = 0
    for plan in names:
        mine = [d for d in differences if d.plan == plan]
        case = ElementTree.SubElement(
            suite, "testcase", classname="vnav.check", name=one_line(plan)
        )
        failing = [d for d in mine if d.fails]
        if failing:
            failures += 1
            n, notes = len(failing), ", ".join(sorted({d.note for d in failing}))
            message = f"{n} difference{'s' if n != 1 else ''}: {notes} (--rtol {rtol_pct:g} %)"
            failure = ElementTree.SubElement(case, "failure", type="moved", message=message)
            failure.text = "\n".join(_line(d) for d in failing) + "\n"
        within = [d for d in mine if not d.fails]
        if within:
            out = ElementTree.SubElement(case, "system-out")
            out.text = "moved within tolerance:\n" + "\n".join(_line(d) for d in within) + "\n"
    suite.set("failures", str(failures))
    root = ElementTree.Element("testsuites", name="vnav check")
    root.append(suite)
    ElementTree.indent(root)
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        + ElementTree.tostring(root, encoding="unicode")
        + "\n"
    )
