"""The `vnav` command: a thin click layer over the core; vnav errors become one-line messages."""

from __future__ import annotations

import sys
from typing import Any

import click

from vnav_cli import __version__
from vnav_cli.errors import VnavError


class VnavGroup(click.Group):
    """A click group that turns every VnavError into `Error: message` and exit status 1."""

    def invoke(self, ctx: click.Context) -> Any:
        try:
            return super().invoke(ctx)
        except VnavError as exc:
            raise click.ClickException(str(exc)) from None


@click.group(cls=VnavGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="vnav")
def cli() -> None:
    """vnav: flight cost (fuel, time, cost index) of a whole vertical profile from a PDB.

    \b
    Example:
      vnav cost flightplans/e190-cyul-cyvr-4.yaml
      vnav pdb list
    """


def _register() -> None:
    # Imported here, not at the top, so that the command modules stay independent of each other.
    from vnav_cli.cli import batch_cmd, check_cmd, cost_cmd, pdb_cmd, validate_cmd

    cli.add_command(pdb_cmd.pdb)
    cli.add_command(cost_cmd.cost)
    cli.add_command(validate_cmd.validate)
    cli.add_command(check_cmd.check)
    cli.add_command(batch_cmd.batch)


_register()


def main() -> None:
    """Entry point of the console script."""
    try:
        cli(prog_name="vnav")
    except KeyboardInterrupt:  # pragma: no cover - interactive only
        click.echo("interrupted", err=True)
        sys.exit(130)
