"""`vnav cost PLAN.yaml [PLAN ...]`: cost flight plans; per-phase table, CSV, JSON, GeoJSON."""

from __future__ import annotations

import sys
from pathlib import Path

import click

#: Largest plan read from stdin (bytes); files are bounded by the plan reader.
MAX_STDIN_BYTES = 1 << 20


@click.command()
@click.argument("plans", nargs=-1, required=True)
@click.option(
    "-f",
    "--format",
    "fmt",
    type=click.Choice(["table", "csv", "json", "geojson"]),
    default="table",
    show_default=True,
    help="Output format.",
)
@click.option(
    "--segments", is_flag=True, help="Every band and waypoint segment instead of one row per phase."
)
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False, path_type=Path),
    help="Write to this file instead of standard output.",
)
def cost(plans: tuple[str, ...], fmt: str, segments: bool, output: Path | None) -> None:
    """Cost flight plans: fuel, time and cost (fuel + CI x time), phase by phase.

    PLANS are YAML flight plans (see docs/flight-plan.md); `-` reads one from standard input.

    \b
    Examples:
      vnav cost flightplans/cyul-cyvr-e190-4.yaml
      vnav cost flightplans/*.yaml --format csv -o results.csv
      vnav cost plan.yaml --format geojson > flight.geojson
    """
    from vnav_cli.costing import cost_plan_text
    from vnav_cli.report.writers import render

    results = []
    for spec in plans:
        if spec == "-":
            data = sys.stdin.buffer.read(MAX_STDIN_BYTES + 1)
            if len(data) > MAX_STDIN_BYTES:
                raise click.ClickException(f"<stdin>: plan larger than {MAX_STDIN_BYTES} bytes")
            text, source = _decode(data, "<stdin>"), "<stdin>"
        else:
            path = Path(spec)
            if not path.is_file():
                raise click.ClickException(f"{spec}: no such flight plan file")
            if path.stat().st_size > MAX_STDIN_BYTES:
                raise click.ClickException(
                    f"{spec}: plan larger than {MAX_STDIN_BYTES} bytes; flight plans are small"
                )
            text, source = _decode(path.read_bytes(), spec), spec
        result = cost_plan_text(text, source)
        results.append(result)
    out = render(results, fmt, segments)
    if output is None:
        click.echo(out, nl=False)
    else:
        output.write_text(out, encoding="utf-8")
    for r in results:
        for w in r.warnings:
            if fmt != "table" or output is not None:
                click.echo(f"warning: {r.name}: {w}", err=True)


def _decode(data: bytes, source: str) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise click.ClickException(
            f"{source}: not a text file (byte {exc.start} is not UTF-8)"
        ) from None
