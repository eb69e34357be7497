"""Standard output as a file that can fail: closed, full (/dev/full) or a closed pipe.

click.echo writes nothing and says nothing when standard output is closed (`vnav cost >&-`), and
a full disk surfaces as a traceback or as Python's "Exception ignored" at exit: here each is a
one-line error and exit status 1. A pipe closed by its reader (`vnav pdb list | head -1`) is
what a pipe is for: the command ends quietly, with status 0 (ClosedPipe).
"""

from __future__ import annotations

import errno
import os
import sys
from pathlib import Path

import click

from vnav_cli.outputs import OutputError, is_special, reason, show

STDOUT = "<stdout>"
#: `-o -`: standard output, as for every command that takes -o.
DASH = "-"


class ClosedPipe(Exception):  # noqa: N818 - not an error: the reader has all it wants
    """Standard output is a pipe its reader closed: stop quietly, with the exit status the
    command had already settled on (`failing`), else 0."""


#: The exit status a command has settled on before it prints what it found (`failing`).
_settled = [0]


def failing(code: int) -> None:
    """Say that the command will end with this exit status (the highest said wins), before it
    prints the reasons: if the reader of a pipe goes meanwhile (`vnav pdb check X | head -1`),
    the command still ends with it, not with 0."""
    _settled[0] = max(_settled[0], code)


def settled_status() -> int:
    """The exit status the command said it would end with (`failing`), else 0."""
    return _settled[0]


def unsettled() -> None:
    """Forget what an earlier command said (`failing`): each command starts with 0 (a process
    that runs several, as tests do, must not end one with another's failure)."""
    _settled[0] = 0


def stdout_if_dash(_ctx: click.Context, param: click.Parameter, value: Path | None) -> Path | None:
    """A click callback: `-o -` is standard output (None), not a file named `-`; a file is
    checked as output_file checks it."""
    if value is not None and str(value) == DASH:
        return None
    return output_file(_ctx, param, value)


#: Formats one file name may hold (a name ending in .json takes JSON Lines or GeoJSON too).
_FAMILY = {"jsonl": "json", "geojson": "json"}


def output_format(
    ctx: click.Context, fmt: str, output: Path | None, by_suffix: dict[str, str]
) -> str:
    """The format to write: --format when given (on the command line or its variable), else the
    one the output file's name ends in (`-o totals.csv`: csv), else --format's default. A
    format given that a name ending of another kind means is refused (`--format csv -o
    out.json`; JSON, JSON Lines and GeoJSON are one kind): a file is never written in a format
    other than its name says (usage error, exit 2)."""
    suffix = output.suffix.lower() if output is not None else ""
    named = by_suffix.get(suffix)
    source = ctx.get_parameter_source("fmt")
    if source in (None, click.core.ParameterSource.DEFAULT):
        return named or fmt
    if named is not None and _FAMILY.get(named, named) != _FAMILY.get(fmt, fmt):
        hint = "'--format'"
        envvar = next((p.envvar for p in ctx.command.params if p.name == "fmt"), None)
        if source == click.core.ParameterSource.ENVIRONMENT and isinstance(envvar, str):
            hint = f"'--format' (from {envvar})"
        raise click.BadParameter(
            f"{fmt} output in {show(output)}, whose name says {named}: give a name that ends "
            f"in the format's suffix, or leave --format out to write {named}",
            param_hint=hint,
        )
    return fmt


def output_file(_ctx: click.Context, param: click.Parameter, value: Path | None) -> Path | None:
    """A click callback for an option naming a file vnav writes: a file in a folder that does
    not exist (or is not a folder), or in a PDB folder, is refused now, as the usage error it is
    (exit status 2), not after the work, when it could not be written (`-` is left to the
    command)."""
    if value is None or str(value) == DASH:
        return value
    folder = value.parent
    if not folder.is_dir():
        if folder.exists():
            problem = f"{show(folder)} is a file, not a folder; write the file elsewhere"
        else:
            problem = (
                f"its folder {show(folder)} does not exist; create it first, or write the "
                "file elsewhere"
            )
        raise click.BadParameter(f"{show(value)}: {problem}", param=param)
    from vnav_cli.pdb.format import AIRCRAFT_FILE

    if (folder / AIRCRAFT_FILE).is_file() and not is_special(value):
        # Any file of its own there, aircraft.yaml or a table, changes the PDB or breaks it.
        raise click.BadParameter(
            f"{show(value)}: {show(folder)} is a PDB folder (it holds {AIRCRAFT_FILE}), which only "
            "vnav pdb build writes; write the file elsewhere",
            param=param,
        )
    return value


def is_closed_pipe(exc: BaseException) -> bool:
    """True for the error a write to a pipe without a reader gives."""
    return isinstance(exc, OSError) and exc.errno == errno.EPIPE


def emit(text: str) -> None:
    """Write text to standard output now (flushed); OutputError when it cannot be written."""
    stream = sys.stdout
    if stream is None:
        raise OutputError(f"{STDOUT}: standard output is closed; give an output file with -o")
    try:
        # color=True: written as it is; click would drop what looks like a colour code (a name's
        # ESC [31m) when standard output is not a terminal, and `> out.csv` differ from -o.
        click.echo(text, nl=False, file=stream, color=True)
        stream.flush()
    except OSError as exc:
        _discard_stdout()
        if is_closed_pipe(exc):
            raise ClosedPipe from None
        raise OutputError(f"{STDOUT}: cannot write: {reason(exc)}") from None


def flush_stdout() -> str | None:
    """Flush standard output; the reason it failed (its pending output dropped), else None
    (also for a pipe its reader closed: nothing is wrong)."""
    stream = sys.stdout
    if stream is None:
        return None
    try:
        stream.flush()
    except OSError as exc:
        _discard_stdout()
        return None if is_closed_pipe(exc) else reason(exc)
    except ValueError:  # closed by the command
        return None
    return None


def _discard_stdout() -> None:
    """Point fd 1 at /dev/null, so that Python's own flush at exit does not fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):
        pass
