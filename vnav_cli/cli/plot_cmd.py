"""`vnav plot PLAN... -o profile.png`: the vertical profile of flights as a picture."""

from __future__ import annotations

import sys
from pathlib import Path

import click

from vnav_cli.cli.paths import FilePath
from vnav_cli.cli.plan_options import plan_value_options, plans_argument
from vnav_cli.cli.stdout import stdout_if_dash
from vnav_cli.outputs import show

FORMATS = ("png", "svg")


@click.command()
@plans_argument
@click.option(
    "-o",
    "--output",
    type=FilePath(dir_okay=False, path_type=Path),
    required=True,
    callback=stdout_if_dash,
    help="The image file to write (`-`: standard output).",
)
@click.option(
    "-f",
    "--format",
    "fmt",
    type=click.Choice(FORMATS),
    help=(
        "Image format  [default: the -o file name's extension, .png or .svg (another one "
        "needs --format); png for a name without one, and on standard output]"
    ),
)
@plan_value_options
def plot(
    plans: tuple[str, ...],
    output: Path | None,
    fmt: str | None,
    aircraft: str | None,
    weight_kg: str | None,
    sets: tuple[str, ...],
) -> None:
    """Draw flights: altitude against distance, each phase in its colour, TOC, TOD and step
    climbs marked, weight and fuel used on the right; several plans are overlaid.

    Needs matplotlib: pip install 'vnav-cli[plot]'. PLAN, --aircraft, --weight-kg and --set
    are as in vnav cost.

    \b
    Examples:
      vnav plot flightplans/a320-lfpg-lemd-steps.yaml -o profile.png
      vnav plot flightplans/e190-cyul-cyvr-*.yaml -o e190.svg
      vnav plot LFPG LIRF --aircraft A320 --weight-kg 70000 -o - > profile.png
    """
    from vnav_cli.cli.plan_options import plan_source, plan_specs
    from vnav_cli.costing import cost_plan_text
    from vnav_cli.outputs import refuse_inputs, write_bytes
    from vnav_cli.report.plot import _matplotlib, plot_flights

    suffix = output.suffix.lower().lstrip(".") if output is not None else ""
    if fmt is None and suffix and suffix not in FORMATS:
        raise click.BadParameter(
            f"{show(output)}: vnav plot writes png or svg, not .{suffix}; name the file .png or "
            ".svg, or give --format",
            param_hint="'-o' / '--output'",
        )
    if fmt is not None and suffix in FORMATS and fmt != suffix:
        raise click.BadParameter(
            f"{show(output)}: --format {fmt}, but the file is named .{suffix}: give one of them",
            param_hint="'-o' / '--output'",
        )
    fmt = fmt or suffix or "png"
    if output is not None:
        refuse_inputs(output, plans, "the image (-o)")
    _matplotlib()  # a missing extra is said before any flight is costed
    specs = plan_specs(plans, aircraft, weight_kg, sets)
    results = [cost_plan_text(*plan_source(spec), spec.overrides) for spec in specs]
    image = plot_flights(results, fmt)
    if output is None:
        if sys.stdout is None:
            raise click.UsageError("standard output is closed; give an image file with -o")
        sys.stdout.flush()
        sys.stdout.buffer.write(image)
        sys.stdout.buffer.flush()
        return
    write_bytes(output, image)
