"""`vnav schema plan`: the JSON Schema of a flight plan, for editors and CI linters."""

from __future__ import annotations

from pathlib import Path

import click

from vnav_cli.cli.paths import FilePath
from vnav_cli.cli.stdout import stdout_if_dash


@click.command()
@click.argument("what", type=click.Choice(["plan"]), metavar="plan")
@click.option(
    "-o",
    "--output",
    type=FilePath(dir_okay=False, path_type=Path),
    callback=stdout_if_dash,
    help="Write the schema to this file instead of standard output (`-`: standard output).",
)
def schema(what: str, output: Path | None) -> None:
    """Print the JSON Schema (draft 2020-12) of a flight plan file.

    Made from the table of keys vnav checks plans with; editors use it to complete and check
    plan keys (docs/flight-plan.md says how to set up VS Code). vnav checks the aircraft's
    limits on top of it.

    \b
    Examples:
      vnav schema plan
      vnav schema plan -o flightplan.schema.json
    """
    from vnav_cli.cli.stdout import emit
    from vnav_cli.outputs import write_text
    from vnav_cli.plan_schema import plan_schema_text

    text = plan_schema_text()
    if output is None:
        emit(text)
    else:
        write_text(output, text)
