"""`vnav validate PLAN...`: the PDB method against the point-mass reference simulation."""

from __future__ import annotations

import time
from pathlib import Path

import click

from vnav_cli.cli.completion import complete_plan
from vnav_cli.cli.numbers import DecimalRange, plain_number, too_small
from vnav_cli.cli.paths import FilePath
from vnav_cli.cli.plan_input import plan_text, stdin_once
from vnav_cli.cli.progress import stderr_is_terminal
from vnav_cli.cli.stdout import output_file, stdout_if_dash
from vnav_cli.outputs import show


def _spacings(_ctx: click.Context, _param: click.Parameter, value: str | None) -> tuple[float, ...]:
    if not value:
        return ()
    numbers = tuple(plain_number(v) for v in value.split(","))
    if any(v is None for v in numbers):
        tiny = next(filter(None, map(too_small, value.split(","))), None)
        raise click.BadParameter(
            f"{tiny if tiny else repr(value)}; give spacings in nm in plain decimal separated by "
            "commas, each within 1..500 nm, e.g. 5,10,25,50,100"
        )
    out = tuple(v for v in numbers if v is not None)
    if any(not (1.0 <= v <= 500.0) for v in out):
        raise click.BadParameter(f"{value!r}: each spacing must be within 1..500 nm")
    twice = next((v for i, v in enumerate(out) if v in out[:i]), None)
    if twice is not None:
        raise click.BadParameter(f"{value!r}: {twice:g} is given twice; give each once")
    return out


@click.command()
@click.argument("plans", nargs=-1, required=True, shell_complete=complete_plan, callback=stdin_once)
@click.option(
    "-f",
    "--format",
    "fmt",
    type=click.Choice(["table", "csv"]),
    default="table",
    show_default=True,
    help="Output format.",
)
@click.option(
    "--spacing",
    callback=_spacings,
    metavar="NM,NM,...",
    help="Also cost at these waypoint spacings and print accuracy against engine time (in the "
    "table and the --report).",
)
@click.option(
    "--step",
    "step_s",
    type=DecimalRange(0.1, 60.0),
    default=4.0,
    show_default=True,
    help="Time step of the reference simulation (s).",
)
@click.option(
    "--reference",
    type=click.Choice(["vnav", "pybada"]),
    default="vnav",
    show_default=True,
    help="What to compare with: vnav's point-mass simulation of the PDB's aircraft model, or "
    "(a PDB built from BADA) pyBADA's own trajectory segments (needs vnav-cli[bada]).",
)
@click.option(
    "--bada-dir",
    metavar="DIR",
    help="For a PDB built from BADA: the BADA folder, if not where the build found it "
    "(aircraft.yaml build.bada.folder).",
)
@click.option(
    "--report",
    type=FilePath(dir_okay=False, path_type=Path),
    callback=output_file,
    help="Write the Markdown validation report (docs/validation.md) to this file.",
)
@click.option(
    "-o",
    "--output",
    type=FilePath(dir_okay=False, path_type=Path),
    callback=stdout_if_dash,
    help="Write the table or CSV to this file instead of standard output (`-`: standard output).",
)
@click.option(
    "--progress/--no-progress",
    default=None,
    help="A line on standard error as each plan starts, with the time left  "
    "[default: on a terminal]",
)
def validate(
    plans: tuple[str, ...],
    fmt: str,
    spacing: tuple[float, ...],
    step_s: float,
    reference: str,
    bada_dir: str | None,
    report: Path | None,
    output: Path | None,
    progress: bool | None,
) -> None:
    """Cost plans with the PDB method and with vnav's point-mass reference simulation.

    Prints, per phase and in total, fuel and time from both and their differences
    (PDB - reference) / reference. Needs the aircraft model: pip install 'vnav-cli[model]'
    (OpenAP) or 'vnav-cli[bada]' (a PDB built from BADA).

    \b
    Examples:
      vnav validate flightplans/e190-cyul-cyvr-4.yaml
      vnav validate flightplans/*.yaml --format csv -o validation.csv
      vnav validate flightplans/e190-cyul-cyvr-4.yaml --spacing 5,10,25,50,100
      vnav validate flightplans/*.yaml --spacing 5,10,25,50,100 --report docs/validation.md
      vnav validate j2m-egll-lirf.yaml --reference pybada
    """
    from vnav_cli.cli.stdout import emit
    from vnav_cli.outputs import refuse_inputs, same_file, write_text
    from vnav_cli.reference.compare import validate_plan_text
    from vnav_cli.report import validation as writers

    if spacing and fmt == "csv" and report is None:  # (its columns are the comparison's)
        raise click.UsageError(
            "--spacing: the spacing sweep is printed in the table format and written in the "
            "--report; --format csv holds the comparison rows only: give --report FILE too, "
            "or drop --format csv"
        )
    for target, what in ((output, "the output (-o)"), (report, "the report (--report)")):
        if target is not None:
            refuse_inputs(target, plans, what)
    if output is not None and report is not None and same_file(output, report):
        raise click.UsageError(  # one would be written over the other
            f"{show(report)}: --report and -o name the same file; give each its own file"
        )
    results = []
    show_progress = stderr_is_terminal() if progress is None else progress
    started = time.monotonic()
    for i, spec in enumerate(plans, 1):
        text, source = plan_text(spec)
        if show_progress:
            line = progress_line(i, len(plans), source, time.monotonic() - started)
            click.echo(show(line), err=True)
        results.append(validate_plan_text(text, source, spacing, step_s, reference, bada_dir))
    out = writers.to_csv(results) if fmt == "csv" else writers.to_table(results)
    if output is None:
        emit(out)
    else:
        write_text(output, out)
    if report is not None:
        command = "vnav validate " + _shown_plans(plans)
        if reference != "vnav":
            command += f" --reference {reference}"
        if spacing:
            command += " --spacing " + ",".join(f"{s:g}" for s in spacing)
        command += f" --report {report}"
        from vnav_cli.report.validation_report import to_markdown

        write_text(report, to_markdown(results, command))
        click.echo(show(f"wrote {report}"), err=True)


def progress_line(index: int, total: int, source: str, elapsed_s: float) -> str:
    """`[3/22] plan.yaml (41 s so far, about 4:30 left)`: the plan starting, and the time left
    from the mean of those done (a reference simulation takes seconds)."""
    line = f"[{index}/{total}] {source}"
    done = index - 1
    if done:
        left_s = elapsed_s / done * (total - done)
        minutes, seconds = divmod(int(left_s + 0.5), 60)
        line += f" ({elapsed_s:.0f} s so far, about {minutes}:{seconds:02d} left)"
    return line


def _shown_plans(plans: tuple[str, ...]) -> str:
    """The plans as a user would type them: `folder/*.yaml` when they are all of a folder's."""
    paths = [Path(p) for p in plans]
    folders = {p.parent for p in paths}
    if len(folders) == 1 and len(paths) > 1:
        folder = folders.pop()
        every = {q.name for q in folder.glob("*.yaml") if not q.name.startswith("baseline")}
        if every == {p.name for p in paths}:
            return f"{folder.as_posix()}/*.yaml"
    return " ".join(plans)
