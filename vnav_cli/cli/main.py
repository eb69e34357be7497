"""The `vnav` command: a thin click layer over the core; vnav errors become one-line messages."""

from __future__ import annotations

import errno
import importlib
import sys
from typing import Any

import click

from vnav_cli.errors import VnavError, one_line

#: The commands and where they live: each module is imported only when its command runs (or
#: when `vnav --help` lists them), so that `vnav cost` loads nothing of batch, check or validate.
COMMANDS = {
    "pdb": "vnav_cli.cli.pdb_cmd:pdb",
    "cost": "vnav_cli.cli.cost_cmd:cost",
    "optimize": "vnav_cli.cli.optimize_cmd:optimize",
    "validate": "vnav_cli.cli.validate_cmd:validate",
    "check": "vnav_cli.cli.check_cmd:check",
    "batch": "vnav_cli.cli.batch_cmd:batch",
    "airports": "vnav_cli.cli.airports_cmd:airports",
    "schema": "vnav_cli.cli.schema_cmd:schema",
    "plot": "vnav_cli.cli.plot_cmd:plot",
}


#: Options never taken from a VNAV_ variable: what writes over files, and --help.
NOT_FROM_ENV = frozenset({"--update", "--force", "--resume", "--output", "--report", "--help"})


def _with_envvars(command: click.Command, path: str) -> None:
    """Give each option of the command (and of its subcommands) the variable VNAV_PATH_OPTION,
    named after its long option (`vnav batch --jobs`: VNAV_BATCH_JOBS), shown in --help; none
    for those of NOT_FROM_ENV."""
    for param in command.params:
        if not isinstance(param, click.Option) or param.hidden:
            continue
        longest = max(param.opts, key=len)
        if longest in NOT_FROM_ENV or param.envvar is not None:
            continue
        param.envvar = f"VNAV_{path}_{longest.lstrip('-')}".upper().replace("-", "_")
        param.show_envvar = True
        _hint_from_source(param)
    if isinstance(command, click.Group):
        for name, sub in command.commands.items():
            _with_envvars(sub, f"{path}_{name}")


def _hint_from_source(param: click.Option) -> None:
    """Name the option's variable beside a bad or missing value unless the value was typed on
    the command line: click names it there too, sending the user to a variable they never set
    (a missing value may be given by it)."""
    key = f"vnav-value-source-{id(param)}"
    consume_value = param.consume_value

    def consume_and_note(ctx: click.Context, opts: Any) -> Any:
        value, source = consume_value(ctx, opts)
        ctx.meta[key] = source
        return value, source

    def error_hint(ctx: click.Context | None) -> str:
        hint = click.Parameter.get_error_hint(param, ctx)
        source = None if ctx is None else ctx.meta.get(key)
        if source is not click.core.ParameterSource.COMMANDLINE:
            hint += f" (env var: '{param.envvar}')"
        return hint

    param.consume_value = consume_and_note  # type: ignore[method-assign]
    param.get_error_hint = error_hint  # type: ignore[method-assign]


def _refuse_repeats(command: click.Command) -> None:
    """Make the command refuse an option given twice (`--format json --format csv`,
    `--progress --no-progress`), which click would read as its last copy, silently: a key given
    twice in a file is refused too. Options that collect (multiple=True, counts) may repeat."""
    if getattr(command, "_vnav_refuses_repeats", False):
        return
    parse_args = command.parse_args

    def parse_once(ctx: click.Context, args: list[str]) -> list[str]:
        if not ctx.resilient_parsing:  # (completion parses partial command lines)
            _, _, order = command.make_parser(ctx).parse_args(args=list(args))
            seen: set[str | None] = set()
            for param in order:
                if not isinstance(param, click.Option) or param.multiple or param.count:
                    continue
                if param.name in seen:
                    names = " / ".join(param.opts + param.secondary_opts)
                    raise click.UsageError(
                        f"{names} is given twice; give it once (vnav never takes the last copy "
                        "of a value given twice)",
                        ctx,
                    )
                seen.add(param.name)
        return parse_args(ctx, args)

    command.parse_args = parse_once  # type: ignore[method-assign]
    command._vnav_refuses_repeats = True  # type: ignore[attr-defined]
    if isinstance(command, click.Group):
        for sub in command.commands.values():
            _refuse_repeats(sub)


class CommandInterrupted(Exception):  # noqa: N818 - not an error
    """Ctrl-C (`interrupted`, exit status 130) or SIGTERM (`terminated (SIGTERM)`, 143) during
    a command; its argument is the KeyboardInterrupt (cli/signals.py)."""


class VnavGroup(click.Group):
    """A click group that loads its commands lazily and turns every VnavError into
    `Error: message` and its exit status (2 for bad input, 1 for a result gone wrong)."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: click.Context, cmd_name: str) -> click.Command | None:
        target = COMMANDS.get(cmd_name)
        if target is None:
            return None
        module, _, attr = target.partition(":")
        command: click.Command = getattr(importlib.import_module(module), attr)
        _with_envvars(command, cmd_name)
        _refuse_repeats(command)
        return command

    def make_context(
        self,
        info_name: str | None,
        args: list[str],
        parent: click.Context | None = None,
        **extra: Any,
    ) -> click.Context:
        try:
            return super().make_context(info_name, args, parent, **extra)
        except click.exceptions.NoArgsIsHelpError:
            raise
        except click.UsageError as exc:  # (`vnav --bogus`)
            raise one_line_usage(exc) from None

    def invoke(self, ctx: click.Context) -> Any:
        from vnav_cli.cli.stdout import unsettled

        unsettled()
        try:
            return super().invoke(ctx)
        except VnavError as exc:
            error = click.ClickException(one_line(str(exc)))
            error.exit_code = exc.exit_code
            raise error from None
        except KeyboardInterrupt as exc:  # (or SIGTERM: signals.Terminated)
            raise CommandInterrupted(exc) from None  # click would print "Aborted!"
        except click.exceptions.NoArgsIsHelpError:  # (`vnav pdb`: its help, as it is)
            raise
        except click.UsageError as exc:
            raise one_line_usage(exc) from None
        except click.ClickException as exc:
            exc.message = one_line(exc.message)  # a file name may hold a newline
            raise
        except OSError as exc:
            # A write to standard output or standard error that failed (full disk, closed
            # pipe): an open() failure names its file and is a bug left unhandled.
            if exc.filename is not None or exc.errno not in _WRITE_ERRNOS:
                raise
            from vnav_cli.cli.stdout import ClosedPipe, flush_stdout, is_closed_pipe

            flush_stdout()
            if is_closed_pipe(exc):
                raise ClosedPipe from None
            raise click.ClickException(f"cannot write the output: {exc.strerror}") from None


def one_line_usage(exc: click.UsageError) -> click.ClickException:
    """A usage error (an unknown option, a bad option value) as one line, as every other error
    is, with the command's --help to look at: click would print the usage and a hint first,
    three more lines."""
    where = f" (see '{exc.ctx.command_path} --help')" if exc.ctx is not None else ""
    error = click.ClickException(one_line(exc.format_message()) + where)
    error.exit_code = exc.exit_code
    return error


def _version(ctx: click.Context, _param: click.Parameter, value: bool) -> None:
    if not value or ctx.resilient_parsing:
        return
    from vnav_cli.versions import version_text

    click.echo(version_text(), nl=False)
    ctx.exit()


@click.group(
    cls=VnavGroup,
    context_settings={"help_option_names": ["-h", "--help"]},
)
@click.option(
    "--version",
    is_flag=True,
    expose_value=False,
    is_eager=True,
    callback=_version,
    help="Show vnav's version, the shipped PDBs' build and the airportsdata release, and exit.",
)
def cli() -> None:
    """vnav: flight cost (fuel, time, cost index) of a whole vertical profile from a PDB.

    \b
    Examples:
      vnav cost flightplans/e190-cyul-cyvr-4.yaml
      vnav cost LFPG LIRF --aircraft A320 --weight-kg 70000
      vnav pdb list

    Every option can also be set by an environment variable VNAV_COMMAND_OPTION, e.g.
    VNAV_BATCH_JOBS=4 or VNAV_CHECK_RTOL=0.5 (each command's --help names them); an option on
    the command line wins over its variable. Completion: see the README
    (_VNAV_COMPLETE=bash_source vnav).

    \b
    Exit status, the same for every command:
      0    all good
      1    the work ran but its result is wrong: rows that failed in `batch`, figures
           that moved in `check`, no airport found by `airports`, a type that failed
           in `pdb build --all`, an output that could not be written
      2    bad usage or bad input: a missing file, an unknown option, an invalid
           plan, route file, baseline or PDB; in `cost` of several plans, any plan
           that could not be costed (the others are)
      130  interrupted (Ctrl-C)
      143  terminated (SIGTERM: kill, a service manager, a job scheduler)
    """


_WRITE_ERRNOS = (errno.ENOSPC, errno.EPIPE, errno.EFBIG, errno.EIO, errno.EBADF, errno.EDQUOT)


def main() -> None:
    """Entry point of the console script: Ctrl-C at any moment is `interrupted`, exit 130, and
    SIGTERM `terminated (SIGTERM)`, exit 143, each after the same cleanup (cli/signals.py)."""
    from vnav_cli.cli.signals import interruption, stop_status, stopped_by, terminate_as_interrupt
    from vnav_cli.cli.stdout import ClosedPipe, flush_stdout, settled_status

    code: int | str | None = 0
    try:
        # standalone_mode=False: click would turn Ctrl-C into "Aborted!" and exit status 1.
        with terminate_as_interrupt():
            returned = cli.main(prog_name="vnav", standalone_mode=False)
        code = returned if isinstance(returned, int) else 0
    except (KeyboardInterrupt, CommandInterrupted, click.exceptions.Abort) as exc:
        cause = exc.args[0] if isinstance(exc, CommandInterrupted) and exc.args else exc
        click.echo(stopped_by(cause), err=True)
        code = stop_status(cause)
    except RuntimeError as exc:  # a Ctrl-C that Python 3.11 wrapped (signals.interruption)
        if (stop := interruption(exc)) is None:
            raise
        click.echo(stopped_by(stop), err=True)
        code = stop_status(stop)
    except ClosedPipe:  # the reader of a pipe has what it wanted (`vnav pdb list | head -1`):
        code = settled_status()  # 0, unless the command had found a failure to report
    except click.ClickException as exc:
        exc.show()
        code = exc.exit_code
    except SystemExit as exc:
        code = exc.code
    # What a command printed may still be buffered: a failure to write it is an error.
    failed = flush_stdout()
    if failed is not None and code in (0, None):
        click.echo(f"Error: <stdout>: cannot write: {failed}", err=True)
        code = 1
    sys.exit(code)
