"""`vnav check PLAN... --baseline FILE`: cost plans and compare their figures with a baseline."""

from __future__ import annotations

import os
import re
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import click

from vnav_cli.baseline import ABS_FLOOR, DECIMALS, DEFAULT_RTOL_PCT, SUFFIXES, Difference
from vnav_cli.cli.completion import complete_plan
from vnav_cli.cli.numbers import DecimalRange
from vnav_cli.cli.paths import FilePath
from vnav_cli.cli.plan_input import stdin_once
from vnav_cli.cli.stdout import output_file, stdout_if_dash


def _baseline_path(ctx: click.Context, param: click.Parameter, value: Path) -> Path:
    if value.suffix.lower() not in SUFFIXES:
        raise click.BadParameter(f"{value}: the file name must end in {', '.join(SUFFIXES)}")
    output_file(ctx, param, value)  # (--update writes it: its folder must exist)
    return value


@click.command()
@click.argument("plans", nargs=-1, required=True, shell_complete=complete_plan, callback=stdin_once)
@click.option(
    "--baseline",
    "baseline_path",
    type=FilePath(dir_okay=False, path_type=Path),
    required=True,
    callback=_baseline_path,
    help="The baseline file, YAML (.yaml, .yml) or JSON (.json), committed beside the plans.",
)
@click.option(
    "--rtol",
    type=DecimalRange(min=0.0),
    default=DEFAULT_RTOL_PCT,
    show_default=True,
    metavar="PCT",
    help="Allowed move of each figure, in % of its baseline value "
    f"(and never less than {ABS_FLOOR['fuel_kg']:g} kg, {ABS_FLOOR['time_min']:g} min or "
    f"{ABS_FLOOR['distance_nm']:g} nm).",
)
@click.option("--update", is_flag=True, help="Rewrite the baseline from these plans (exit 0).")
@click.option(
    "-f",
    "--format",
    "fmt",
    type=click.Choice(["table", "json", "junit"]),
    default="table",
    show_default=True,
    help="The report: a table and a summary line; JSON; or JUnit XML (one testcase per plan) "
    "for the test reports of GitLab, Jenkins or GitHub.",
)
@click.option(
    "-o",
    "--output",
    type=FilePath(dir_okay=False, path_type=Path),
    callback=stdout_if_dash,
    help="Write the JSON or JUnit report to this file instead of standard output (`-`: "
    "standard output); a name ending in .json or .xml picks the --format.",
)
def check(
    plans: tuple[str, ...],
    baseline_path: Path,
    rtol: float,
    update: bool,
    fmt: str,
    output: Path | None,
) -> None:
    """Cost flight plans and compare their figures with a baseline, e.g. in CI.

    Each plan's fuel, time, cost, distance, top of climb and top of descent, for the whole
    flight and phase by phase (and a plan with zfw_kg's fuel plan), are compared with its entry
    in the baseline, keyed by the plan's file name (so a plan is a file: not standard input,
    nor a pipe such as <(gen)). A table shows what moved and by how much. Exit status 0 when
    every figure is within tolerance; 1 when one is not, when a phase or a fuel plan appears or
    disappears, or when a plan was added or removed since the baseline was written; 2 when a
    plan or the baseline cannot be read or is not valid. --update rewrites the baseline from
    the plans given instead (exit 0): review its diff, and commit it.

    \b
    Examples:
      vnav check flightplans/*.yaml --baseline flightplans/baseline.yml --update
      vnav check flightplans/*.yaml --baseline flightplans/baseline.yml
      vnav check flightplans/*.yaml --baseline flightplans/baseline.yml --rtol 0.5
      vnav check flightplans/*.yaml --baseline flightplans/baseline.yml --format junit -o report.xml
    """
    from vnav_cli.baseline import (
        BaselineError,
        check_replaceable,
        compare,
        entry_of,
        read_baseline,
        write_baseline,
    )
    from vnav_cli.cli.plan_input import plan_text
    from vnav_cli.costing import cost_plan_text
    from vnav_cli.errors import one_line
    from vnav_cli.outputs import refuse_inputs, same_file
    from vnav_cli.plan import is_piped

    if update and fmt != "table":
        raise click.UsageError("--format json|junit reports a check; --update writes the baseline")
    if output is not None:
        if update:
            raise click.UsageError("-o writes a check's report; --update writes the baseline")
        # (without --format, the report the file's name says: r.json, report.xml; a --format
        # given is written as given, whatever the name)
        source = click.get_current_context().get_parameter_source("fmt")
        if source in (None, click.core.ParameterSource.DEFAULT):
            fmt = {".json": "json", ".xml": "junit"}.get(output.suffix.lower(), fmt)
        if fmt == "table":
            raise click.UsageError(
                "-o writes a JSON or JUnit report: give --format json or junit, or a file name "
                "ending in .json or .xml"
            )
        refuse_inputs(output, (*plans, baseline_path), "the report (-o)")
    if update:
        check_replaceable(baseline_path)  # before any work: never a plan or another file
    keys: dict[str, str] = {}
    for spec in plans:
        if spec != "-" and same_file(spec, baseline_path):
            continue  # flightplans/*.y*ml may match the baseline itself
        if spec == "-" or is_piped(spec):  # /dev/fd/63 would be keyed "63", another run "62"
            what = "standard input" if spec == "-" else f"{one_line(spec)} ({_kind(spec)})"
            raise click.UsageError(
                f"{what}: check reads plan files, as a baseline keys plans by file name; "
                "save the plan to a file"
            )
        key = Path(spec).name
        if key in keys:
            raise click.UsageError(
                f"{keys[key]} and {spec} have the same file name; a baseline keys plans by it"
            )
        keys[key] = spec
    current = {key: entry_of(cost_plan_text(*plan_text(spec))) for key, spec in keys.items()}
    n = f"{len(current)} plan{'s' if len(current) != 1 else ''}"
    if update:
        unreadable: BaselineError | None = None
        try:
            before = read_baseline(baseline_path)
        except BaselineError as exc:
            before, unreadable = {}, exc  # absent or not valid: written afresh
        _refuse_dropping_plans_that_are_there(before, current, keys, baseline_path, unreadable)
        differences = compare(before, current, rtol) if before else []
        write_baseline(baseline_path, current)
        if differences:
            click.echo(_table(differences, update=True))
        click.echo(f"{baseline_path}: written, {n}")
        return
    differences = compare(read_baseline(baseline_path), current, rtol)
    failures = [d for d in differences if d.fails]
    if failures:
        from vnav_cli.cli.stdout import failing

        failing(1)
    if fmt != "table":
        from vnav_cli.cli.stdout import emit
        from vnav_cli.outputs import write_text
        from vnav_cli.report import check_report

        writer = check_report.to_json if fmt == "json" else check_report.to_junit
        report = writer(current, differences, str(baseline_path), rtol)
        if output is None:
            emit(report)
        else:
            write_text(output, report)
        if failures:
            raise SystemExit(1)
        return
    if differences:
        click.echo(_table(differences, update=False))
    tolerance = f"--rtol {rtol:g} %"
    if not differences:
        click.echo(f"{baseline_path}: {n}, every figure as in the baseline")
    elif not failures:
        moved = len(differences)
        click.echo(
            f"{baseline_path}: {n}, {moved} figure{'s' if moved != 1 else ''} moved, "
            f"all within tolerance ({tolerance})"
        )
    else:
        bad_plans = len({d.plan for d in failures})
        click.echo(
            f"{baseline_path}: {len(failures)} difference{'s' if len(failures) != 1 else ''} "
            f"beyond tolerance ({tolerance}) in {bad_plans} of "
            f"{len(set(current) | {d.plan for d in differences})} plans; if intended, rewrite "
            "the baseline with --update and commit it"
        )
        raise SystemExit(1)


def _refuse_dropping_plans_that_are_there(
    before: dict[str, Any],
    current: dict[str, Any],
    given: dict[str, str],
    baseline: Path,
    unreadable: Exception | None = None,
) -> None:
    """--update rewrites the baseline from the plans given: a plan of the baseline that is not
    given is dropped, as it should be when its file was deleted. One whose file is still there
    (beside a plan given, or the baseline) was most likely left off the command line (`vnav
    check one.yaml --update` dropped every other plan): refused, naming them, before writing.

    A baseline that is there but cannot be read (`unreadable`: a key given twice, a figure
    mistyped, a file cut short) is rewritten afresh; its plans are then the plan files there
    whose names its text holds, so that a flaw in it does not drop the plans it keeps."""
    folders = {Path(spec).parent for spec in given.values()} | {baseline.parent}
    names: Iterable[str] = before
    if unreadable is not None and os.path.lexists(baseline):
        names = _named_in(baseline, folders)
    there = sorted(
        name for name in names if name not in current and any((f / name).is_file() for f in folders)
    )
    if there:
        shown = ", ".join(there[:5]) + (f" and {len(there) - 5} more" if len(there) > 5 else "")
        why = ""
        if unreadable is not None:  # (its reader's advice, to rewrite it, is what is refused)
            said = str(unreadable).removesuffix("; rewrite it with --update")
            why = f" (it cannot be read, {said}; these are the plans its text names)"
        raise click.UsageError(
            f"--update would drop {len(there)} plan{'s' if len(there) != 1 else ''} of "
            f"{baseline} whose file is there but not given ({shown}){why}: give every plan "
            f"(e.g. {baseline.parent / '*.yaml'}), or move a plan's file away to drop it"
        )


def _kind(path: str) -> str:
    """What a plan argument that is no plan file is: a pipe (`<(gen)`) or a device (/dev/null)."""
    import stat

    try:
        mode = os.stat(path).st_mode
    except OSError:
        return "a pipe"
    return "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else "a pipe"


def _named_in(baseline: Path, folders: Iterable[Path]) -> list[str]:
    """The names of the files in these folders (a plan file may have any name) that the text of
    a baseline holds as a key, as YAML or JSON write it: `name:`, `'it''s.yaml':`,
    `"q\\"b.yaml":` (nothing when it cannot be read at all)."""
    import json

    from vnav_cli.baseline import MAX_BASELINE_BYTES

    try:
        with baseline.open("rb") as stream:
            text = stream.read(MAX_BASELINE_BYTES).decode("utf-8", "replace")
    except OSError:
        return []
    out = set()
    for folder in folders:
        try:
            names = [p.name for p in folder.iterdir() if p.is_file()]
        except OSError:
            continue
        for name in names:
            written = {
                name,
                json.dumps(name, ensure_ascii=False),
                "'" + name.replace("'", "''") + "'",
            }
            keys = "|".join(re.escape(w) for w in written)
            if re.search(rf"(^|[\s{{,])({keys})\s*:", text, re.M):
                out.add(name)
    return sorted(out)


# How a difference reads once --update has written the new figures.
_UPDATED = {
    "beyond tolerance": "was beyond tolerance",
    "plan not in the baseline": "plan added",
    "plan in the baseline, not given": "plan removed",
    "phase not in the baseline": "phase added",
    "phase no longer flown": "phase removed",
    "fuel plan not in the baseline": "fuel plan added",
    "no fuel plan now": "fuel plan removed",
}


def _table(differences: list[Difference], update: bool) -> str:
    """What moved, one row per figure, plan or phase."""
    from tabulate import tabulate

    from vnav_cli.errors import one_line

    rows = []
    for d in differences:
        dec = DECIMALS.get(d.figure)
        change, pct = d.change, d.change_pct
        note = _UPDATED.get(d.note, d.note) if update else d.note
        rows.append(
            [
                one_line(d.plan),  # (a file name's control characters escaped)
                d.where or "-",
                d.figure or "-",
                _show(d.baseline, dec),
                _show(d.now, dec),
                "" if change is None or dec is None else f"{change:+.{dec}f}",
                "" if pct is None else f"{pct:+.2f} %",
                note,
            ]
        )
    headers = ["plan", "phase", "figure", "baseline", "now", "change", "change %", "note"]
    return tabulate(
        rows,
        headers=headers,
        tablefmt="simple",
        disable_numparse=True,
        colalign=("left", "left", "left", "right", "right", "right", "right", "left"),
    )


def _show(value: float | str | None, decimals: int | None) -> str:
    if value is None:
        return "-"
    if isinstance(value, float) and decimals is not None:
        return f"{value:.{decimals}f}"
    return str(value)
