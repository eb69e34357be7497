"""`vnav cost PLAN.yaml [PLAN ...]`: cost flight plans; per-phase table, CSV, JSON, GeoJSON."""

from __future__ import annotations

from pathlib import Path

import click

from vnav_cli.cli.paths import FilePath
from vnav_cli.cli.plan_options import plan_value_options, plans_argument
from vnav_cli.cli.stdout import output_format, stdout_if_dash
from vnav_cli.outputs import show

#: The format a file's name ending means, when --format is not given.
_BY_SUFFIX = {".csv": "csv", ".json": "json", ".jsonl": "jsonl", ".geojson": "geojson"}


@click.command()
@plans_argument
@click.option(
    "-f",
    "--format",
    "fmt",
    type=click.Choice(["table", "csv", "json", "jsonl", "geojson"]),
    default="table",
    show_default=True,
    help="Output format: json is a list of flights (one plan: a list of one), jsonl one "
    "flight a line. Without it, -o FILE.csv, .json, .jsonl or .geojson writes that format.",
)
@click.option(
    "--totals",
    is_flag=True,
    help="csv, jsonl: one row of totals a flight (the totals columns of vnav batch), not its "
    "phases.",
)
@click.option(
    "--segments", is_flag=True, help="Every band and waypoint segment instead of one row per phase."
)
@click.option(
    "-o",
    "--output",
    type=FilePath(dir_okay=False, path_type=Path),
    callback=stdout_if_dash,
    help="Write to this file instead of standard output (`-`: standard output).",
)
@click.option(
    "--fail-fast",
    is_flag=True,
    help="Stop at the first plan that cannot be costed (default: cost the others, then exit 2).",
)
@plan_value_options
def cost(
    plans: tuple[str, ...],
    fmt: str,
    totals: bool,
    segments: bool,
    output: Path | None,
    fail_fast: bool,
    aircraft: str | None,
    weight_kg: str | None,
    sets: tuple[str, ...],
) -> None:
    """Cost flight plans: fuel, time and cost (fuel + CI x time), phase by phase.

    PLANS are YAML flight plans (see docs/flight-plan.md); `-` reads one from standard input.
    Two airports instead of plans cost a flight without a plan file; --aircraft, --weight-kg
    and --set KEY=VALUE give its values (and override a plan file's). Of several plans, each
    one that cannot be costed is reported on its own line and the others are costed; the exit
    status is then 2 (--fail-fast: stop at the first).

    \b
    Examples:
      vnav cost flightplans/e190-cyul-cyvr-4.yaml
      vnav cost flightplans/a320-lfpg-lemd-fuel-plan.yaml     # zfw_kg: a fuel plan
      vnav cost LFPG LIRF --aircraft A320 --weight-kg 70000 --set cruise_mach=0.79
      vnav cost flightplans/*.yaml --format csv --totals -o totals.csv
      vnav cost plan.yaml --set isa_dev_c=10 --format geojson > flight.geojson
    """
    from vnav_cli.cli.plan_options import plan_source, plan_specs
    from vnav_cli.cli.stdout import emit, failing
    from vnav_cli.costing import cost_plan_text
    from vnav_cli.errors import VnavError, one_line
    from vnav_cli.outputs import refuse_inputs, write_text
    from vnav_cli.report.writers import render

    fmt = output_format(click.get_current_context(), fmt, output, _BY_SUFFIX)
    if totals and (segments or fmt not in ("csv", "jsonl")):
        raise click.UsageError(
            "--totals is a csv or jsonl output of one row a flight, without --segments"
        )
    if output is not None:
        refuse_inputs(output, plans, "the output (-o)")
    specs = plan_specs(plans, aircraft, weight_kg, sets)
    results = []
    failed: list[VnavError] = []
    for spec in specs:
        try:
            results.append(cost_plan_text(*plan_source(spec), spec.overrides))
        except VnavError as exc:
            if fail_fast or len(specs) == 1:
                raise
            failing(exc.exit_code)
            click.echo(f"Error: {one_line(str(exc))}", err=True)
            failed.append(exc)
    out = render(results, fmt, segments, totals) if results or fmt != "table" else ""
    if output is None:
        emit(out)  # an empty list, table or header when every plan failed: the pipe's reader
    elif results:  # waits for it; -o's file is left as it was (an earlier run's results)
        write_text(output, out)
    for r in results:
        for w in r.warnings:
            if fmt != "table" or output is not None:
                click.echo(show(f"warning: {r.name}: {w}"), err=True)
    if failed:
        kept = "" if results or output is None else f"; {show(output)} is left as it was"
        click.echo(f"{len(failed)} of {len(specs)} plans could not be costed{kept}", err=True)
        raise SystemExit(max(exc.exit_code for exc in failed))
