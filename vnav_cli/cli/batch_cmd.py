"""`vnav batch ROUTES`: cost a file of routes into one results file, errors in their row."""

from __future__ import annotations

import dataclasses
import os
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

import click

# A light import (no numpy, no tables): `vnav --help` loads this module.
from vnav_cli.batch.output import FORMATS
from vnav_cli.cli.numbers import MAX_JOBS, WholeRange
from vnav_cli.cli.paths import FilePath
from vnav_cli.cli.progress import Progress, stderr_is_terminal
from vnav_cli.cli.search_options import (
    cost_index_option,
    option_named,
    search_grid,
    search_options,
)
from vnav_cli.cli.search_options import given as given_option
from vnav_cli.cli.signals import (
    cleanup_uninterrupted,
    stop_status,
    stopped_by,
    terminate_as_interrupt,
)
from vnav_cli.cli.stdout import output_format, stdout_if_dash
from vnav_cli.outputs import show

if TYPE_CHECKING:
    from vnav_cli.batch.output import Tally
    from vnav_cli.batch.partial import PartialFile


@click.command()
@click.argument(
    "routes", type=FilePath(exists=True, dir_okay=False, allow_dash=True, path_type=Path)
)
@click.option(
    "-t",
    "--template",
    "template_path",
    type=FilePath(exists=True, dir_okay=False, path_type=Path),
    help="A flight plan (YAML) whose values every route takes unless it gives its own.",
)
@click.option(
    "-o",
    "--output",
    type=FilePath(dir_okay=False, path_type=Path),
    callback=stdout_if_dash,
    help="Write the results here (through OUTPUT.partial, renamed when complete); "
    "default (and `-`): standard output.",
)
@click.option(
    "-f",
    "--format",
    "fmt",
    type=click.Choice(FORMATS),
    default="csv",
    show_default=True,
    help="CSV, or JSON Lines (one object per line, the CSV's columns as keys). Without it, "
    "-o FILE.json or .jsonl writes JSON Lines, any other name CSV.",
)
@click.option(
    "-j",
    "--jobs",
    type=WholeRange(min=1, max=MAX_JOBS),
    help="Processes costing routes; 1 costs in this process; never more than the routes make "
    "chunks (--jobs 256 over 2 routes starts 2).  [default: the number of CPUs]",
)
@click.option(
    "--scheduler",
    metavar="ADDRESS",
    callback=lambda _ctx, _param, value: _scheduler_address(value),
    help="Cost on a Dask cluster instead, e.g. tcp://scheduler.example:8786 (dask extra).",
)
@click.option(
    "--weather",
    "weather_path",
    type=FilePath(exists=True, dir_okay=False, path_type=Path, regular=True),
    help="A weather field (ERA5 NetCDF, GFS GRIB2; weather extra) every route flies, from its "
    "departure_time column. See docs/weather.md.",
)
@click.option("--phases", is_flag=True, help="One row per phase of each flight, not per flight.")
@click.option(
    "--resume",
    is_flag=True,
    help="Continue the interrupted run that left OUTPUT.partial, without costing its routes again.",
)
@click.option(
    "-q", "--quiet", is_flag=True, help="No progress bar, and no summary when every route costed."
)
@click.option(
    "--optimize",
    is_flag=True,
    help="Optimise each route as `vnav optimize` does (initial altitude, Mach, step climbs of "
    "least cost) and write its optimum: best_altitude_ft, best_mach, best_step_climbs, ...",
)
@cost_index_option(many=False)
@search_options
@click.option(
    "--chunk-rows", type=WholeRange(min=1), hidden=True,
    help="Routes per chunk handed to a worker (default: from the route count and the workers).",
)  # fmt: skip
def batch(**options: Any) -> None:
    """Cost every route of a route file: one results row per flight, in the file's order.

    ROUTES (`-`: standard input) is a CSV file with one flight a row, an `origin` and a
    `destination` column and any flight-plan key as a further column (an empty cell takes the
    template's value), or a YAML file holding a list of flight plans (a JSON one named .json, or
    JSON Lines named .jsonl: one plan a line). See docs/batch.md. A
    route that cannot be costed gets an error row and the batch goes on. Exit status: 0 when
    every route was costed; 1 when some have an error row, or the results could not be
    written; 2 when the batch cannot start (an input it cannot use: a route file without an
    origin column, a bad template, a --scheduler it cannot reach) or stops part-way on one (a
    route file line that cannot be read as CSV, a worker that failed); 130 interrupted
    (Ctrl-C); 143 terminated (SIGTERM).

    \b
    Examples:
      vnav batch routes.csv --template flightplans/a320-lfpg-lemd-steps.yaml -o results.csv
      vnav batch routes.csv -o results.csv --resume          # after an interruption
      vnav batch routes.yaml --phases --format json -o phases.jsonl
      vnav batch routes.csv -o results.csv --scheduler tcp://scheduler.example:8786
      vnav batch departures.csv --weather era5.nc -o results.csv   # a departure_time column
      vnav batch routes.csv --optimize --ci 1800 --steps none -o optima.csv
    """
    # SIGTERM (`kill`, a service manager, a job scheduler) stops a batch as Ctrl-C does, as it
    # stops every command (cli/signals.py; here too when vnav is called in-process).
    with terminate_as_interrupt():
        _batch(**options)


def _batch(
    routes: Path,
    template_path: Path | None,
    output: Path | None,
    fmt: str,
    jobs: int | None,
    scheduler: str | None,
    weather_path: Path | None,
    phases: bool,
    resume: bool,
    quiet: bool,
    chunk_rows: int | None,
    optimize: bool,
    cost_indexes: list[float] | None,
    **search: Any,
) -> None:
    from vnav_cli.batch.costing import BatchJob, input_cells
    from vnav_cli.batch.fingerprint import fingerprint
    from vnav_cli.batch.output import Tally, header, header_text
    from vnav_cli.batch.partial import INPUTS_SUFFIX, PARTIAL_SUFFIX, PartialFile, iter_expected
    from vnav_cli.batch.routes import (
        BatchError,
        RouteFile,
        RouteFileError,
        Template,
        read_template,
        readable,
    )
    from vnav_cli.batch.runner import Plan, dask_connection, run
    from vnav_cli.cli.stdout import emit, failing
    from vnav_cli.outputs import refuse_inputs, through_links

    if resume and output is None:
        raise click.UsageError("--resume continues a results file: give it with -o")
    ctx = click.get_current_context()
    fmt = output_format(ctx, fmt, output, {".csv": "csv", ".json": "json", ".jsonl": "json"})
    from vnav_cli.pdb.search import search_path

    search_path()  # a VNAV_PDB_PATH folder that is not there: an error now, not in every row
    # (an option given on the command line, or by its VNAV_ variable, which is named: it was
    # dropped without a word)
    given = [name for name in ("cost_indexes", *search) if given_option(ctx, name)]
    if given and not optimize:
        # (the option as the user wrote it: --mach, not its parameter's name, mach_bounds)
        raise click.UsageError(f"{option_named(ctx, given[0])} is an option of --optimize")
    if optimize and phases:
        raise click.UsageError("--optimize writes one row a route: it does not take --phases")
    optimizing = None
    if optimize:
        grid = search_grid(**search)
        optimizing = (grid, cost_indexes[0] if cost_indexes else None)
    inputs = [routes, *(p for p in (template_path, weather_path) if p is not None)]
    from vnav_cli.cli.plan_input import stdin_twice

    if (twice := stdin_twice(inputs)) is not None:  # (`- -t /dev/stdin`: found by a review)
        raise click.UsageError(f"ROUTES, -t and --weather: {twice}")
    if output is not None:
        output = through_links(output)  # its partial file beside the file a link leads to
        refuse_inputs(output, inputs, "the output (-o)")
        partial = output.with_name(output.name + PARTIAL_SUFFIX)
        refuse_inputs(partial, inputs, "the partial results file")
        refuse_inputs(partial.with_name(partial.name + INPUTS_SUFFIX), inputs, "the inputs record")
    template = read_template(template_path) if template_path is not None else Template()
    if weather_path is not None:  # as if the template gave it (a route's own weather cell
        # wins), in place of the template's wind and ISA deviation, which the field gives; a
        # route's own wind or ISA deviation beside it is an error row (Template.fixed)
        others = {k: v for k, v in template.values.items() if k not in ("wind", "isa_dev_c")}
        values = {**others, "weather": os.path.abspath(weather_path)}
        template = dataclasses.replace(template, values=values, fixed=frozenset({"weather"}))
    # A pipe (`vnav batch <(gen)`) is read once, into a copy removed when the command ends.
    local = click.get_current_context().with_resource(readable(routes))
    source = "<stdin>" if str(routes) == "-" else str(routes)
    route_file = RouteFile(local, template, source)
    if output is not None:  # and the weather files the template and the routes name
        from vnav_cli.batch.fingerprint import weather_paths

        inputs.extend(weather_paths(route_file, template).values())
        refuse_inputs(output, inputs, "the output (-o)")
        refuse_inputs(partial, inputs, "the partial results file")
    if scheduler is None and "weather" not in route_file.columns:
        _check_run_field(template, weather_path is not None)
    fuel_planning = "zfw_kg" in route_file.columns or "zfw_kg" in template.values
    job = BatchJob(
        source,
        route_file.kind,
        route_file.columns,
        template,
        phases,
        optimize=optimizing,
        fuel_planning=fuel_planning and optimizing is None,
    )
    names = header(route_file.columns, phases, optimize, fuel_planning and optimizing is None)
    plan = Plan(jobs=jobs or os.cpu_count() or 1, scheduler=scheduler, chunk_rows=chunk_rows)
    total = route_file.count()

    # The cluster is reached before anything is written: a wrong --scheduler leaves no partial
    # file (nor a header on standard output), and touches no partial file left to --resume.
    client = None if scheduler is None else ctx.with_resource(dask_connection(scheduler))
    sink: PartialFile | None = None
    skip, tally = 0, Tally()
    if output is not None:
        expected = iter_expected(input_cells(row, job) for row in route_file.rows())
        options = None
        if optimizing is not None:
            import json
            from dataclasses import asdict

            # (as the inputs record reads back: JSON, tuples as lists)
            options = json.loads(
                json.dumps({"grid": asdict(optimizing[0]), "cost_index_kg_h": optimizing[1]})
            )
        inputs_of = fingerprint(route_file, template, template_path, fmt, phases, options)
        sink = PartialFile(output, names, fmt, resume, inputs_of, expected)
        skip, tally = sink.done, sink.tally
    else:
        emit(header_text(names, fmt))

    def write(text: str) -> None:
        if sink is not None:
            sink.write(text)
            return
        if tally.errors:  # (a pipe whose reader goes: exit status 1 all the same)
            failing(1)
        emit(text)

    bar = None
    if not quiet and stderr_is_terminal():
        bar = Progress(total, "routes", skip, rate_unit="flights/s")
    started = time.monotonic()
    try:
        run(route_file.rows(), job, fmt, write, plan, skip, tally, bar, total, client)
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM (signals.Terminated)
        # Stopping takes well under a second (the workers are terminated): a second Ctrl-C, or
        # the one a terminal sends to the whole process group, must not interrupt the cleanup
        # (and the handlers are as they were after it: vnav may run in a program's process).
        with cleanup_uninterrupted():
            _stop(sink, bar)
            where = ""
            if sink is not None and sink.resumable():
                where = f"; continue with --resume (kept in {sink.partial})"
            click.echo(show(f"{stopped_by(exc)}{where}"), err=True)
        sys.exit(stop_status(exc))
    except RouteFileError as exc:  # a CSV line part-way through that cannot be read
        # The route file must change before a run can get past it, and --resume continues only
        # the run of an unchanged one: the partial file could never be continued.
        if bar is not None:
            bar.close()
        removed = ""
        if sink is not None and sink.discard():
            removed = "; fix it and run the batch again (the results so far are not kept)"
        raise type(exc)(f"{exc}{removed}") from None
    except BatchError as exc:
        _stop(sink, bar)
        # Only a partial file of this run's that --resume can continue is worth naming: not
        # an -o written directly (/dev/full, a FIFO), nor one whose header was never written.
        kept = ""
        if sink is not None and sink.resumable():
            kept = f"; the results so far are in {sink.partial} (--resume)"
        raise type(exc)(f"{exc}{kept}") from None
    except BaseException:
        _stop(sink, bar)
        raise
    if bar is not None:
        bar.close()
    if sink is not None:
        sink.finish()
    elapsed = time.monotonic() - started
    if tally.errors:  # (before the summary: its reader may be gone, 2>&1 | head)
        failing(1)
    if tally.errors or not quiet:
        _summary(tally, skip, elapsed, output, "routes" if optimize else "flights")
    if tally.errors:
        sys.exit(1)


def _scheduler_address(value: str | None) -> str | None:
    """--scheduler, refused at once when it is no Dask address (before the routes are read), in
    the one line of its BatchError."""
    if value is not None:
        from vnav_cli.batch.runner import scheduler_host_port

        scheduler_host_port(value)
    return value


def _stop(sink: PartialFile | None, bar: Progress | None) -> None:
    if bar is not None:
        bar.close()
    if sink is not None:
        sink.close()


def _summary(
    tally: Tally, skip: int, elapsed_s: float, output: Path | None, what: str = "flights"
) -> None:
    total = tally.ok + tally.errors
    costed = total - skip
    errors = f"{tally.errors} error{'s' if tally.errors != 1 else ''}"
    rate = f", {costed / elapsed_s:,.1f} {what}/s" if elapsed_s > 0 and costed else ""
    if what == "flights":
        rate = f", {costed / elapsed_s:,.0f} flights/s" if elapsed_s > 0 and costed else ""
    routes = f"{total} route{'s' if total != 1 else ''}"
    line = f"{routes}: {tally.ok} ok, {errors} ({costed} costed in {elapsed_s:.1f} s{rate})"
    if skip:
        line += f"; {skip} kept from the interrupted run"
    if output is not None:
        line += f"; results in {output}"
    click.echo(show(line), err=True)
    for row, message in tally.first_errors:
        click.echo(show(f"  row {row}: {message}"), err=True)
    more = tally.errors - len(tally.first_errors)
    if more > 0:
        click.echo(f"  ... and {more} more (see the error column)", err=True)


def _check_run_field(template: Any, given: bool) -> None:
    """The weather field of the whole run (--weather, `given`, or the template's), read now
    when every route flies it (the caller's part: no route names its own field, in a weather
    column, and no Dask cluster, whose workers read it, not this process): a file that cannot
    be read (not NetCDF or GRIB2, damaged, no weather extra) is bad input, exit status 2 and
    no results, not an error row for every route. Read here, it is kept for a pool's workers,
    which this process forks after. A blank value is the plan check's to refuse, in each row."""
    path = template.values.get("weather")
    if not isinstance(path, str) or not path.strip():
        return
    from vnav_cli.errors import VnavError
    from vnav_cli.weather.read import read_field

    try:
        read_field(Path(path))
    except VnavError as exc:
        if given:
            raise VnavError(f"--weather: {exc}") from None
        line = template.lines.get("weather")
        place = template.source if line is None else f"{template.source}:{line}"
        raise VnavError(f"{place}: weather: {exc}") from None
