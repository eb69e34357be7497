"""`vnav optimize PLAN...`: the cruise altitude, Mach and step climbs of least cost for a CI."""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

import click

from vnav_cli.cli.paths import FilePath
from vnav_cli.cli.plan_options import plan_value_options, plans_argument
from vnav_cli.cli.search_options import (
    cost_index_option,
    search_grid,
    search_options,
    with_sources,
)
from vnav_cli.cli.stdout import output_file


@click.command()
@plans_argument
@cost_index_option(many=True)
@search_options
@click.option(
    "-f",
    "--format",
    "fmt",
    type=click.Choice(["table", "csv", "json"]),
    default="table",
    show_default=True,
    help="table: the report; csv: a row per plan and cost index (with --econ a row per "
    "initial altitude and Mach); json: a list of plans with everything.",
)
@click.option("--econ", is_flag=True, help="csv: the ECON table's rows instead of the optima.")
@click.option(
    "-o",
    "--output",
    "best_output",
    type=FilePath(dir_okay=False, path_type=Path),
    callback=output_file,
    help="Write the best profile as a flight plan (YAML) that `vnav cost` reproduces; one plan "
    "and one cost index only (`-`: standard output, instead of the report).",
)
@plan_value_options
def optimize(
    plans: tuple[str, ...],
    cost_indexes: list[float] | None,
    fmt: str,
    econ: bool,
    best_output: Path | None,
    aircraft: str | None,
    weight_kg: str | None,
    sets: tuple[str, ...],
    **search: Any,
) -> None:
    """Find the initial cruise altitude, cruise Mach and step climbs of least cost.

    cost = fuel + CI x time, with the cost index CI in kg/h (an Airbus FMS's CI is in kg/min:
    x 60). Everything else of each plan (aircraft, route, weight, climb and descent speeds,
    ISA deviation, wind) stays as given. Prints the best profile, the plan as given and what
    the optimum saves, the candidates left out and why, and the ECON table: the best cost at
    each initial altitude and Mach. With several --ci values, how the optimum moves with it.
    Of several plans, each one that cannot be optimised is reported on its own line and the
    others are optimised; the exit status is then 2.

    \b
    Examples:
      vnav optimize flightplans/e190-cyul-cyvr-4.yaml
      vnav optimize flightplans/a333-klax-kmsp-4.yaml --ci 0,1800,6000
      vnav optimize LFPG LEMD --aircraft A320 --weight-kg 70000 --flight-levels semicircular
      vnav optimize plan.yaml --ci 1800 --steps none -o best.yaml && vnav cost best.yaml
    """
    from vnav_cli.cli.plan_options import plan_source, plan_specs
    from vnav_cli.cli.stdout import emit, failing
    from vnav_cli.costing import load_flight, named
    from vnav_cli.errors import VnavError, one_line
    from vnav_cli.outputs import refuse_inputs, show, write_text
    from vnav_cli.planning.optimize import optimize as run_search
    from vnav_cli.planning.results import beyond_message, field_problem, unflyable_message
    from vnav_cli.report.optimize import costed_text, render_csv, render_json, render_table

    if econ and fmt != "csv":
        raise click.UsageError("--econ is a csv output (--format csv)")
    grid = search_grid(**search)
    specs = plan_specs(plans, aircraft, weight_kg, sets)
    to_stdout = best_output is not None and str(best_output) == "-"
    ctx = click.get_current_context()
    if to_stdout and ctx.get_parameter_source("fmt") == click.core.ParameterSource.COMMANDLINE:
        # (-o - prints the best profile's YAML instead of the report: a format would be lost)
        raise click.UsageError(
            f"-o - writes the best profile (YAML) instead of the report: it takes no --format "
            f"{fmt}; give -o FILE to have both"
        )
    if best_output is not None and not to_stdout:
        refuse_inputs(best_output, plans, "the output (-o)")
    n_ci = 1 if cost_indexes is None else len(cost_indexes)
    if best_output is not None and (len(specs) != 1 or n_ci != 1):
        raise click.UsageError(
            "-o writes one best profile: give one plan and at most one --ci value"
        )

    def optimized(spec: Any) -> Any:
        source_text, source = plan_source(spec)
        plan, pdb, route = load_flight(source_text, source, spec.overrides)
        cis = [plan.cost_index_kg_h] if cost_indexes is None else cost_indexes
        # A grid the aircraft cannot fly at all is an error before any flight is costed.
        track_deg = float(route.track_deg([0.0])[0])
        if (beyond := beyond_message(grid, pdb, track_deg)) is not None:
            raise VnavError(f"{source}: {with_sources(ctx, beyond)}")
        if (problem := field_problem(plan, route)) is not None:
            raise named(problem, source, spec.overrides)
        started = time.perf_counter()
        try:
            run = run_search(plan, pdb, route, grid, cis, _progress(plan.name))
        except VnavError as exc:
            raise named(exc, source, spec.overrides) from None
        _clear_progress()
        click.echo(
            show(
                f"{plan.name}: {costed_text(run.n_flights, run.n_batches)}, "
                f"{time.perf_counter() - started:.2f} s"
            ),
            err=True,
        )
        if (unflyable := unflyable_message(run, pdb)) is not None:
            raise VnavError(f"{source}: {with_sources(ctx, unflyable)}")
        return run

    # Of several plans, one that cannot be optimised is reported on its own line and the others
    # are optimised (as vnav cost does): the exit status is then its error's.
    runs = []
    failed: list[VnavError] = []
    for spec in specs:
        try:
            runs.append(optimized(spec))
        except VnavError as exc:
            if len(specs) == 1:
                raise
            _clear_progress()
            failing(exc.exit_code)
            click.echo(f"Error: {one_line(str(exc))}", err=True)
            failed.append(exc)
    if best_output is not None:
        _write_best(runs[0], None if to_stdout else best_output, write_text, emit)
        if to_stdout:
            return
    if fmt == "json":
        text = render_json(runs)
    elif fmt == "csv":
        text = render_csv(runs, econ)
    else:
        text = render_table(runs)
    emit(text)
    if failed:
        click.echo(f"{len(failed)} of {len(specs)} plans could not be optimised", err=True)
        raise SystemExit(max(exc.exit_code for exc in failed))


def _write_best(run: Any, output: Path | None, write_text: Any, emit: Any) -> None:
    from vnav_cli.planning.plan_yaml import plan_yaml

    (op,) = run.optima
    plan = op.best.profile.plan(run.plan, op.cost_index_kg_h)
    t = op.best_result.totals
    comment = (
        f"The least-cost profile of {run.plan.source} at cost index {op.cost_index_kg_h:g} kg/h "
        f"found by vnav optimize:\nfuel {t.fuel_kg:.1f} kg, time {t.time_min:.2f} min, cost "
        f"{t.cost_kg:.1f} kg; `vnav cost` of this file gives the same."
    )
    text = plan_yaml(plan, comment)
    if output is None:
        emit(text)
    else:
        write_text(output, text)


_shown = False


def _progress(name: str) -> Any:
    """A progress callback writing `\\r`-updated lines to standard error when it is a terminal."""
    from vnav_cli.outputs import show

    interactive = sys.stderr is not None and sys.stderr.isatty()

    def report(ci: float, done: int, total: int) -> None:
        global _shown
        if interactive and total:
            click.echo(
                f"\r{show(name)}: CI {ci:g} kg/h: step point {done} of {total}", nl=False, err=True
            )
            _shown = True

    return report


def _clear_progress() -> None:
    global _shown
    if _shown:
        click.echo("\r\033[K", nl=False, err=True)
        _shown = False
