"""`vnav pdb list|info|check|build`: find, inspect, validate and build Performance Databases."""

from __future__ import annotations

import contextlib
import time
from pathlib import Path
from typing import Any

import click

from vnav_cli.cli.completion import complete_pdb
from vnav_cli.cli.numbers import MAX_JOBS, WholeRange
from vnav_cli.cli.paths import FilePath
from vnav_cli.cli.progress import Progress, stderr_is_terminal
from vnav_cli.cli.tables import echo_rows, table_or_tsv
from vnav_cli.outputs import show


@click.group()
def pdb() -> None:
    """Performance Databases: list, inspect, check and build them.

    \b
    Examples:
      vnav pdb list
      vnav pdb info A320
      vnav pdb check ./my-pdb/B772
      vnav pdb build --model openap --aircraft A320 -o pdbs/A320
    """


@pdb.command("list")
@table_or_tsv
def list_cmd(fmt: str) -> None:
    """The PDBs on the search path: name, description, where from, folder.

    The search path is the folders in VNAV_PDB_PATH (separated by `:`), in order, then the
    PDBs shipped with vnav. A folder of the same name as one before it is listed too, marked
    as not used: a name finds the first.

    \b
    Examples:
      vnav pdb list
      VNAV_PDB_PATH=pdbs vnav pdb list --format tsv | cut -f1
    """
    from vnav_cli.pdb.format import read_aircraft_yaml
    from vnav_cli.pdb.search import ENV_VAR, all_pdbs

    rows = []
    for found in all_pdbs():
        try:
            description = read_aircraft_yaml(found.path).description
        except Exception as exc:  # a broken PDB on the path is still listed, with its defect
            description = f"(invalid: {exc})"
        used = "yes" if found.shadowed_by is None else f"no: {found.shadowed_by} comes first"
        source = "shipped" if found.shipped else ENV_VAR
        rows.append([found.name, show(description), source, used, show(found.path)])
    echo_rows(["name", "description", "from", "used", "folder"], rows, fmt)


@pdb.command("info")
@click.argument("name", shell_complete=complete_pdb)
def info_cmd(name: str) -> None:
    """Limits, grids, sizes and source of one PDB (a name on the search path or a folder).

    \b
    Example:
      vnav pdb info A333
    """
    from tabulate import tabulate

    from vnav_cli.pdb.compressed import table_file
    from vnav_cli.pdb.search import load_pdb

    p = load_pdb(name)
    ac = p.aircraft
    # (the PDB's own text, as `pdb list` shows it: on one line, control characters escaped)
    click.echo(f"{show(ac.name)}: {show(ac.description)}")
    click.echo(f"folder:  {show(p.path)}")
    click.echo(f"source:  {show(ac.source)}")
    click.echo(f"license: {show(ac.license)}")
    limits = [
        ("mtow_kg", ac.mtow_kg),
        ("oew_kg", ac.oew_kg),
        ("mlw_kg", ac.mlw_kg),
        ("max_altitude_ft", ac.max_altitude_ft),
        ("vmo_kt", ac.vmo_kt),
        ("mmo", ac.mmo),
        *([("fuel_capacity_kg", ac.fuel_capacity_kg)] if ac.fuel_capacity_kg else []),
    ]
    click.echo("\nlimits:")
    click.echo(tabulate(limits, tablefmt="plain"))
    if ac.defaults:
        click.echo("\nplan defaults:")
        click.echo(tabulate(sorted(ac.defaults.items()), tablefmt="plain"))
    if ac.lto:
        w = ac.lto["weight_kg"]
        click.echo(
            f"\nbelow 2,000 ft (lto:, {_fmt(w[0])}..{_fmt(w[-1])} kg): take-off "
            f"{_fmt(min(ac.lto['takeoff_fuel_kg']))}..{_fmt(max(ac.lto['takeoff_fuel_kg']))} kg, "
            f"approach {_fmt(min(ac.lto['approach_fuel_kg']))}.."
            f"{_fmt(max(ac.lto['approach_fuel_kg']))} kg"
        )
    else:
        click.echo("\nbelow 2,000 ft: no lto: figures (fuel plans cover 2,000 ft to 2,000 ft)")
    tables = dict(p.tables())
    if p.holding is not None:
        tables["holding"] = p.holding
    rows = []
    for tname, table in tables.items():
        n_rows = 1
        for g in table.grids:
            n_rows *= len(g)
        grids = "; ".join(
            f"{axis} {_fmt(g[0])}..{_fmt(g[-1])} ({len(g)})"
            for axis, g in zip(table.axes, table.grids, strict=True)
        )
        file = table_file(p.path, tname)
        size_kb = file.stat().st_size / 1024 if file.exists() else float("nan")
        rows.append((file.name, n_rows, f"{size_kb:.0f}", ", ".join(table.outputs), grids))
    click.echo("\ntables:")
    click.echo(
        tabulate(rows, headers=["table", "rows", "size (KiB)", "outputs", "axes: range (points)"])
    )


def _fmt(value: float) -> str:
    return f"{value:g}"


@pdb.command("check")
@click.argument("path", type=FilePath(path_type=Path))
def check_cmd(path: Path) -> None:
    """Validate a PDB folder: exit 0 when valid, 2 with every problem listed otherwise.

    \b
    Example:
      vnav pdb check pdb/A320
    """
    from vnav_cli.pdb.format import check_pdb
    from vnav_cli.pdb.tables_csv import problem_count

    problems = check_pdb(path)
    if problems:
        from vnav_cli.cli.stdout import failing

        failing(2)
        for problem in problems:
            click.echo(show(problem), err=True)
        click.echo(show(f"{path}: {problem_count(problems)} problem(s)"), err=True)
        raise SystemExit(2)
    click.echo(f"{path}: valid vnav-pdb/1")


def _refuse_with_list(ctx: click.Context) -> None:
    """UsageError for an option given on the command line beside --list, which would ignore it
    (`--list -o pdbs` writes nothing; `--list --model bada3` lists OpenAP's types)."""
    for param in ctx.command.params:
        if param.name == "list_types" or not isinstance(param, click.Option):
            continue
        if ctx.get_parameter_source(str(param.name)) is click.core.ParameterSource.COMMANDLINE:
            raise click.UsageError(
                f"{param.opts[-1]}: --list lists the buildable types and builds nothing; "
                "give one or the other"
            )


@pdb.command("build")
@click.option(
    "--model",
    "model_name",
    type=click.Choice(["openap", "bada3", "bada4"]),
    default="openap",
    show_default=True,
    help="Aircraft performance model to integrate: OpenAP, or BADA 3 / BADA 4 files read "
    "through pyBADA (needs vnav-cli[bada]).",
)
@click.option(
    "--aircraft",
    help="Aircraft type code, e.g. A320, B738, A333, E190; with BADA the model's name in the "
    "folder, e.g. J2M (BADA 3) or Dummy-TWIN (BADA 4).",
)
@click.option(
    "--bada-dir",
    metavar="DIR",
    help="With --model bada3/bada4: the folder of BADA files (docs/bada.md), or `pybada-demo` "
    "for the demo aircraft that ship inside pyBADA.",
)
@click.option(
    "--bada-version",
    metavar="RELEASE",
    help="With BADA: the release pyBADA is told (e.g. 4.2)  [default: the folder's name]",
)
@click.option(
    "--all",
    "build_all",
    is_flag=True,
    help="Every type of the model with the data a PDB needs, each into OUTPUT/TYPE.",
)
@click.option(
    "-o",
    "--output",
    "out_dir",
    type=FilePath(path_type=Path),
    help="Folder to write the PDB into (created); with --all, the folder of the PDB folders.",
)
@click.option(
    "--force",
    is_flag=True,
    help="Write over a PDB folder that exists (else it is refused), if it is a PDB of the same "
    "aircraft (its aircraft.yaml's name): another aircraft's PDB is never written over.",
)
@click.option(
    "--list",
    "list_types",
    is_flag=True,
    help="List the OpenAP types vnav can build, and which are on the search path, then exit.",
)
@click.option(
    "-j",
    "--jobs",
    type=WholeRange(min=1, max=MAX_JOBS),
    default=None,
    help="Processes to integrate tables on  [default: every core]",
)
@click.option("--gzip", "compress", is_flag=True, help="Write the tables as *.csv.gz.")
@click.option(
    "--only",
    type=click.Choice(["fuel-planning"]),
    default=None,
    help="Write only the fuel-planning figures (aircraft.yaml's lto:, taxi_kg, "
    "fuel_capacity_kg, and holding.csv) into an existing, valid PDB folder of the same aircraft; "
    "its tables stay as they are, and holding.csv keeps its form (gzipped or not).",
)
def build_cmd(
    model_name: str,
    aircraft: str | None,
    bada_dir: str | None,
    bada_version: str | None,
    build_all: bool,
    out_dir: Path,
    jobs: int | None,
    compress: bool,
    only: str | None,
    force: bool,
    list_types: bool,
) -> None:
    """Build a PDB by integrating an aircraft model band by band (OpenAP needs
    vnav-cli[model], BADA needs vnav-cli[bada]).

    Shows a progress bar on a terminal, else one line a table. An OUTPUT folder that is not
    empty is refused unless --force is given.

    \b
    Examples:
      vnav pdb build --list
      vnav pdb build --model openap --aircraft A320 -o pdbs/A320
      vnav pdb build --model openap --all -o pdbs --gzip
      vnav pdb build --model bada3 --bada-dir pybada-demo --aircraft J2M -o J2M
      vnav pdb build --model bada4 --bada-dir ~/bada/4.2 --aircraft A320-232 -o A320-232
      vnav pdb build --aircraft A320 -o pdb/A320 --only fuel-planning --gzip
    """
    if list_types:
        _refuse_with_list(click.get_current_context())
        _list_buildable()
        return
    if out_dir is None:
        raise click.UsageError("give the folder to write with -o/--output (or --list)")
    if str(out_dir) == "-":
        raise click.BadParameter(
            "a PDB is a folder of files: give a folder, not `-`", param_hint="-o"
        )
    from vnav_cli.errors import ModelError
    from vnav_cli.model import build_many
    from vnav_cli.pdb.buildable import NOT_BUILDABLE

    if build_all == (aircraft is not None):
        raise click.UsageError("give either --aircraft TYPE or --all")
    source = build_many.OPENAP
    if model_name == "openap":
        for value, flag in ((bada_dir, "--bada-dir"), (bada_version, "--bada-version")):
            if value is not None:
                raise click.UsageError(f"{flag} is for --model bada3 or bada4")
    else:
        if build_all:
            raise click.UsageError(f"--all is for --model openap; name a {model_name} aircraft")
        if bada_dir is None:
            raise click.UsageError(
                f"--model {model_name} needs --bada-dir DIR (a BADA folder, or pybada-demo)"
            )
        source = build_many.ModelSource(model_name, bada_dir, bada_version)
        aircraft = str(aircraft).upper() if model_name == "bada3" else str(aircraft)
    n_jobs = jobs or build_many.default_jobs()
    if build_all:
        out_dirs = build_many.build_sequence(build_many.buildable_types(), out_dir)
    elif model_name == "openap":
        out_dirs = {str(aircraft).upper(): out_dir}
    else:
        out_dirs = {str(aircraft): out_dir}
    if only is not None:  # into existing folders: nothing of theirs but these figures changes
        if model_name != "openap":
            raise click.UsageError("--only fuel-planning is for --model openap")
        from vnav_cli.model import fuel_figures
        from vnav_cli.model.physics import load_openap_model

        # Every folder is checked before any is written: a refusal leaves every file as it was.
        packed = {code: _refuse_partial_write(folder, code) for code, folder in out_dirs.items()}
        for code, folder in out_dirs.items():
            keep = packed[code]
            gzipped = compress if keep is None else keep
            fuel_figures.write_fuel_planning(folder, load_openap_model(code), gzipped)
            holding = "holding.csv.gz" if gzipped else "holding.csv"
            kept = "" if keep is None else ", as it was"
            click.echo(
                f"wrote the fuel-planning figures of {code} into {folder} "
                f"(aircraft.yaml, {holding}{kept})"
            )
        return
    if not force:
        build_many.refuse_existing(out_dirs.values())
    build_many.refuse_non_pdb(out_dirs.values())
    build_many.refuse_other_aircraft(out_dirs)
    if model_name == "openap":  # (a BADA model's name is not a type's: A320-232 may be the A320)
        build_many.refuse_misnamed_folders(out_dirs, _known_types(build_many))
    if build_all:
        for code, why in NOT_BUILDABLE.items():
            click.echo(f"skipped {code}: {why}", err=True)
    start = time.perf_counter()
    bar: Progress | None = None
    if stderr_is_terminal():
        bar = Progress(len(out_dirs) * build_many.TABLES, "tables")
    written: list[str] = []

    def progress(event: build_many.BuildEvent) -> None:
        where = f"[{event.done}/{event.total}] {event.typecode}"
        if event.failed is not None:
            line = f"[{event.done}/{event.total}] failed: {event.failed}"
            click.echo(line if bar is None else "\n" + line, err=True)  # below the bar
            return
        if event.report is None:
            if bar is not None:
                bar(event.done, f"{event.typecode} {event.table}")
            else:
                click.echo(f"{where} {event.table} ({event.elapsed_s:.1f} s)", err=True)
            return
        cells = sum(event.report.cells.values())
        beyond = sum(event.report.beyond_envelope.values())
        wrote = (
            f"wrote {event.written}: {cells} grid cells in 7 tables, {beyond} beyond the "
            "aircraft's envelope (tabulated at minimum rates; see build: in aircraft.yaml)"
        )
        if bar is None:
            click.echo(wrote)
        else:
            written.append(wrote)  # after the bar, which holds the terminal's line

    try:
        outcome = build_many.build_pdbs(out_dirs, n_jobs, compress, progress, source)
    finally:
        if bar is not None:
            bar.close()
    for wrote in written:
        click.echo(wrote)
    if not build_all and outcome.failed:
        raise ModelError(next(iter(outcome.failed.values())))
    n = len(outcome.built)
    jobs_noun = "job" if n_jobs == 1 else "jobs"
    summary = f"built {n} PDB{'' if n == 1 else 's'} in {time.perf_counter() - start:.1f} s on "
    summary += f"{n_jobs} {jobs_noun}"
    if outcome.failed:
        names = ", ".join(outcome.failed)
        click.echo(f"{summary}; {len(outcome.failed)} could not be built ({names}), see above")
        raise SystemExit(1)
    click.echo(summary)
    if model_name != "openap":
        _check_built(out_dir, str(aircraft))


def _known_types(build_many: Any) -> set[str]:
    """The aircraft type names a PDB folder could be taken for: the shipped PDBs' and every
    type OpenAP can build (when the model extra is installed)."""
    from vnav_cli.errors import ModelError
    from vnav_cli.pdb.search import shipped_pdb_dir

    known = {p.name for p in shipped_pdb_dir().iterdir() if p.is_dir()}
    with contextlib.suppress(ModelError):
        known.update(build_many.buildable_types())
    return known


def _refuse_partial_write(folder: Path, code: str) -> bool | None:
    """BuildRefusedError (exit 2, one line) for a folder that --only must not write into: one
    that is missing, not a valid PDB folder, or holds another aircraft than `code` (by its
    aircraft.yaml's name, or a folder named as another type); else whether its holding table
    is gzipped (None: it has none), the form the rewritten table keeps."""
    from vnav_cli.errors import PdbError
    from vnav_cli.model.build_many import BuildRefusedError
    from vnav_cli.pdb.buildable import OPENAP_TYPES
    from vnav_cli.pdb.compressed import is_compressed, table_file
    from vnav_cli.pdb.format import read_pdb

    where = f"-o/--output: {folder}"
    if not folder.is_dir():
        what = "is not a folder" if folder.exists() else "does not exist"
        raise BuildRefusedError(
            show(
                f"{where} {what}; --only fuel-planning writes into an existing PDB folder "
                "(build the PDB first, without --only)"
            )
        )
    try:
        found = read_pdb(folder)
    except PdbError as exc:
        raise BuildRefusedError(
            show(
                f"{where} is not a valid PDB folder, which --only fuel-planning would write into "
                f"partially: {exc}"
            )
        ) from None
    name = found.aircraft.name
    only_own = "--only fuel-planning writes an aircraft's figures into its own PDB folder only"
    if name.strip().upper() != code.upper():
        raise BuildRefusedError(
            show(
                f"{where} holds the {name} (the name in its aircraft.yaml), not the {code} of "
                f"--aircraft; {only_own}"
            )
        )
    if folder.name.upper() in OPENAP_TYPES and folder.name.upper() != code.upper():
        raise BuildRefusedError(
            show(
                f"{where} is named {folder.name}, not {code} as --aircraft and its aircraft.yaml "
                f"say; a PDB folder's name is its aircraft's name in plans: {only_own}"
            )
        )
    holding = table_file(folder, "holding")
    return is_compressed(holding) if holding.exists() else None


def _check_built(out_dir: Path, aircraft: str) -> None:
    """A BADA aircraft far from the jets the builder's grid is made for (a slow business jet)
    can give tables a flight cannot use: say so, exit 1."""
    from vnav_cli.pdb.format import check_pdb
    from vnav_cli.pdb.tables_csv import problem_count

    problems = check_pdb(out_dir)
    if problems:
        click.echo(
            show(
                f"{out_dir}: {aircraft} lies outside the builder's grid (IAS 220-340 kt, "
                f"accelerations up to 120 kt): {problem_count(problems)} problem(s) in its "
                "tables, the "
                f"first {problems[0]}; this PDB is not usable"
            ),
            err=True,
        )
        raise SystemExit(1)


def _list_buildable() -> None:
    """The types `vnav pdb build` can build, and where a PDB of each is on the search path."""
    from tabulate import tabulate

    from vnav_cli.pdb.buildable import NOT_BUILDABLE, OPENAP_TYPES, OPENAP_VERSION
    from vnav_cli.pdb.search import list_pdbs

    on_path = dict(list_pdbs())
    rows = [
        [code, f"openap {OPENAP_VERSION}", show(on_path.get(code, "-"))]
        for code in sorted(OPENAP_TYPES)
    ]
    headers = ["type", "model", "PDB on the search path"]
    click.echo(tabulate(rows, headers=headers, tablefmt="simple", disable_numparse=True))
    for code, why in sorted(NOT_BUILDABLE.items()):
        click.echo(f"not buildable: {code}, {why}")
