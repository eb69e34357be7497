"""Build one PDB or many on every core: each (aircraft, table) pair is one task of a process pool.

A table is integrated on all its grid cells at once with numpy (vnav_cli/model/builder.py), so
the unit of parallel work is the table, integrated, formatted and compressed by one worker:
seven per aircraft, the longest (the climbs) about a quarter of a build. A PDB is written as
soon as its seven tables are in. The tables are the same whatever the number of jobs: each is
computed by the same function on the same grid.
"""

from __future__ import annotations

import functools
import os
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path

from vnav_cli.errors import ModelError, VnavError
from vnav_cli.model import builder
from vnav_cli.model import physics as phy
from vnav_cli.outputs import show
from vnav_cli.pdb.buildable import NOT_BUILDABLE
from vnav_cli.pdb.table import TABLE_SPECS


@dataclass(frozen=True)
class BuildEvent:
    """Progress: a table integrated, a PDB written (`report` set) or a type failed (`failed`)."""

    done: int  # tasks finished so far, out of `total`
    total: int
    typecode: str
    table: str | None
    written: Path | None
    elapsed_s: float
    report: builder.BuildReport | None = None  # of the PDB written
    failed: str | None = None  # why this type could not be built


@dataclass(frozen=True)
class BuiltPdb:
    typecode: str
    path: Path
    report: builder.BuildReport


@dataclass(frozen=True)
class BuildOutcome:
    built: list[BuiltPdb]
    failed: dict[str, str]  # type code -> the one-line reason


ProgressFn = Callable[[BuildEvent], None]


def default_jobs() -> int:
    """Every core this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


@dataclass(frozen=True)
class ModelSource:
    """Where the aircraft models come from: OpenAP, or a BADA folder read through pyBADA.

    Small and frozen, so that it travels to the pool's workers, which load the model again."""

    family: str = "openap"  # openap, bada3 or bada4
    bada_dir: str | None = None  # a folder, or vnav_cli.model.bada.DEMO
    bada_version: str | None = None  # the BADA release pyBADA is told; default: the folder's

    def load(self, typecode: str) -> phy.Model:
        if self.family == "openap":
            return phy.load_openap_model(typecode)
        from vnav_cli.model import bada

        return bada.load_bada_model(
            self.family,  # type: ignore[arg-type]
            str(self.bada_dir),
            typecode,
            self.bada_version,
        )


OPENAP = ModelSource()


@functools.cache
def _model(typecode: str, source: ModelSource = OPENAP) -> phy.Model:
    return source.load(typecode)


def _build_task(
    typecode: str,
    name: str,
    grid: builder.BuildGrid,
    compress: bool,
    source: ModelSource = OPENAP,
) -> tuple[bytes, int, int]:
    """One table of one aircraft (run in a worker): its file's bytes and its cell counts.

    The worker also formats (and compresses) the table, so that writing is done in parallel too.
    """
    report = builder.BuildReport()
    try:
        table = builder.build_table(_model(typecode, source), grid, name, report)
    except VnavError as exc:
        raise ModelError(f"{typecode}: the {name} table cannot be built: {exc}") from None
    data = builder.encode_built_table(table, compress)
    return data, report.cells[name], report.beyond_envelope[name]


def build_pdbs(
    out_dirs: dict[str, Path],
    jobs: int,
    compress: bool = False,
    progress: ProgressFn | None = None,
    source: ModelSource = OPENAP,
) -> BuildOutcome:
    """Build the PDB of each type code of `out_dirs` (of `source`'s model: OpenAP by default)
    into its folder, on `jobs` processes.

    Every type is loaded first, so that an unknown one fails before any work is done. The grid
    is made here and handed to the workers, so they need nothing but their arguments. A type
    whose integration fails (a grid the model cannot fly) is reported in the outcome and
    nothing of it is written; the other types are still built.
    """
    start = time.perf_counter()
    models = {code: _model(code, source) for code in out_dirs}
    grids = {code: builder.default_grid(m) for code, m in models.items()}
    tasks = [(code, name) for code in out_dirs for name in TABLE_SPECS]
    files: dict[str, dict[str, bytes]] = {code: {} for code in out_dirs}
    reports = {code: builder.BuildReport() for code in out_dirs}
    built: list[BuiltPdb] = []
    failed: dict[str, str] = {}
    done = 0

    def event(
        code: str,
        table: str | None,
        written: Path | None = None,
        report: builder.BuildReport | None = None,
        why: str | None = None,
    ) -> None:
        if progress is not None:
            elapsed = time.perf_counter() - start
            progress(BuildEvent(done, len(tasks), code, table, written, elapsed, report, why))

    def finish(code: str, name: str, result: tuple[bytes, int, int] | ModelError) -> None:
        nonlocal done
        done += 1
        if code in failed:
            return
        if isinstance(result, ModelError):
            failed[code] = str(result)
            files.pop(code, None)
            cancel(code)
            event(code, name, why=str(result))
            return
        data, cells, beyond = result
        files[code][name] = data
        reports[code].cells[name] = cells
        reports[code].beyond_envelope[name] = beyond
        event(code, name)
        if len(files[code]) == len(TABLE_SPECS):
            write(code)

    def write(code: str) -> None:
        report = reports[code]
        # The counts in the order of the format, whatever order the tables came back in.
        report.cells = {n: report.cells[n] for n in TABLE_SPECS}
        report.beyond_envelope = {n: report.beyond_envelope[n] for n in TABLE_SPECS}
        builder.write_built_files(
            out_dirs[code], models[code], grids[code], files.pop(code), report, compress
        )
        built.append(BuiltPdb(code, out_dirs[code], report))
        event(code, None, out_dirs[code], report)

    pending: dict[Future[tuple[bytes, int, int]], tuple[str, str]] = {}

    def cancel(code: str) -> None:
        """The tasks of a failed type that have not started yet are dropped."""
        for future, (other, _name) in pending.items():
            if other == code:
                future.cancel()

    if jobs <= 1:
        for code, name in tasks:
            if code in failed:  # the rest of a failed type is not integrated
                finish(code, name, ModelError(failed[code]))
                continue
            try:
                result: tuple[bytes, int, int] | ModelError = _build_task(
                    code, name, grids[code], compress, source
                )
            except ModelError as exc:
                result = exc
            finish(code, name, result)
        return BuildOutcome(built, failed)
    # Longest tasks first, so that no core is left with a climb table at the end.
    order = sorted(tasks, key=lambda t: t[1] not in ("climb_ias", "climb_mach"))
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        for code, name in order:
            task = pool.submit(_build_task, code, name, grids[code], compress, source)
            pending[task] = (code, name)
        while pending:
            finished, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in finished:
                code, name = pending.pop(future)
                if future.cancelled():
                    result = ModelError(failed[code])
                else:
                    try:
                        result = future.result()
                    except ModelError as exc:
                        result = exc
                finish(code, name, result)
    return BuildOutcome(built, failed)


#: Tables a PDB has: the steps of a build's progress, per type.
TABLES = len(TABLE_SPECS)


def refuse_existing(out_dirs: Iterable[Path]) -> None:
    """BuildRefusedError when a folder to build into exists and is not empty: a build never
    writes over a PDB unless told to (--force)."""
    # (a file is not a folder at all: refuse_non_pdb says so, with or without --force)
    taken = [p for p in out_dirs if p.is_dir() and any(p.iterdir())]
    if taken:
        names = ", ".join(show(p) for p in taken[:5]) + (", ..." if len(taken) > 5 else "")
        verb = "exists and is" if len(taken) == 1 else "exist and are"
        raise BuildRefusedError(
            f"{names}: {verb} not an empty folder; vnav pdb build writes over a PDB only with "
            "--force"
        )


def refuse_non_pdb(out_dirs: Iterable[Path]) -> None:
    """BuildRefusedError, even with --force, for a folder to build into that is not a PDB's: a
    file, a folder without aircraft.yaml that holds other files than a PDB's (plans, notes:
    the PDB written beside them would not be a PDB folder), or a PDB folder holding a file
    `vnav pdb check` refuses (what the check leaves alone in a PDB folder, a README or hidden
    files, may stay)."""
    from vnav_cli.pdb.format import AIRCRAFT_FILE, known_files, unknown_files

    known = set(known_files())
    for path in out_dirs:
        if path.exists() and not path.is_dir():
            raise BuildRefusedError(f"{show(path)}: not a folder; give a folder for the PDB")
        if not path.is_dir():
            continue
        try:
            if (path / AIRCRAFT_FILE).is_file():
                others = [name for name, _ in unknown_files(path)]
            else:
                # (a PDB's files without aircraft.yaml: a build cut short, written over)
                names = [p.name for p in path.iterdir()]
                others = sorted(n for n in names if n not in known and not n.startswith("."))
        except OSError as exc:
            raise BuildRefusedError(f"{show(path)}: cannot be listed: {exc.strerror}") from None
        if others:
            raise BuildRefusedError(
                f"{show(path)}: holds {show(others[0])}, which is not a file of a PDB; vnav pdb "
                "build --force writes over a PDB folder only: give an empty or new folder"
            )


def refuse_other_aircraft(out_dirs: Mapping[str, Path]) -> None:
    """BuildRefusedError, even with --force, for a folder to build a type into whose
    aircraft.yaml names another aircraft, or none that can be read: --force rebuilds a PDB,
    it does not replace one aircraft's PDB with another's (`--aircraft A320 --force -o
    pdbs/E190` wrote the A320 over the E190, silently). Every folder is checked before any
    is written."""
    from vnav_cli.pdb.aircraft import aircraft_name
    from vnav_cli.pdb.format import AIRCRAFT_FILE

    remedy = "give an empty or new folder, or remove this one first"
    for code, path in out_dirs.items():
        file = path / AIRCRAFT_FILE
        if not file.is_file():
            continue
        held = aircraft_name(file)
        if held is None:
            raise BuildRefusedError(
                f"-o/--output: {show(path)}: its {AIRCRAFT_FILE} gives no aircraft name vnav "
                f"can read, so it may hold another aircraft's PDB than the {code}; --force "
                f"rebuilds a PDB folder of the same aircraft only: {remedy}"
            )
        if held.upper() != code.upper():
            raise BuildRefusedError(
                f"-o/--output: {show(path)} holds the {show(held)} PDB (the name in its "
                f"{AIRCRAFT_FILE}), not the {code}'s; --force rebuilds a PDB folder of the same "
                f"aircraft only: {remedy}"
            )


def refuse_misnamed_folders(out_dirs: Mapping[str, Path], known: Iterable[str]) -> None:
    """BuildRefusedError for a folder to build a type into that is named after another known
    aircraft type (`--aircraft A320 -o pdbs/E190`): a PDB folder's name is the aircraft's name
    in plans and on the command line, so plans naming the E190 on that search path would fly
    the A320, whose name only the output's summary line would show."""
    names = {name.upper() for name in known}
    for code, path in out_dirs.items():
        folder = path.name.upper()
        if folder != code.upper() and folder in names:
            raise BuildRefusedError(
                f"-o/--output: {show(path)}: a PDB folder's name is its aircraft's name in plans "
                f"and on the command line, and {path.name} is another aircraft type's; build "
                f"the {code} into a folder named {code} (or one no aircraft type is named)"
            )


class BuildRefusedError(VnavError):
    """An output folder of a build that holds files already (bad usage: exit status 2)."""


def buildable_types() -> list[str]:
    """Every OpenAP aircraft type with the full data a PDB needs (drag polar, engine, fuel),
    but those in NOT_BUILDABLE."""
    try:
        from openap import prop
    except ImportError as exc:
        raise ModelError("building PDBs needs OpenAP: pip install 'vnav-cli[model]'") from exc
    codes = []
    for code in prop.available_aircraft(use_synonym=False):
        if code.upper() in NOT_BUILDABLE:
            continue
        try:
            _model(code.upper())
        except (ModelError, TypeError, ValueError, KeyError):
            continue  # incomplete in OpenAP (no drag polar, or a missing value): not buildable
        codes.append(code.upper())
    return codes


def build_sequence(codes: Sequence[str], out_dir: Path) -> dict[str, Path]:
    """The folder of each type code under `out_dir` (named after the code)."""
    return {code.upper(): out_dir / code.upper() for code in codes}
