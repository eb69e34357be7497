"""The results file of `vnav batch -o`: written at TARGET.partial, renamed over TARGET when done.

The partial file is locked while a run writes it, so that a second run with the same -o is
refused instead of interleaving its rows. Beside it, TARGET.partial.inputs records a fingerprint
of what the results depend on (route file, template, options, vnav version, PDB content);
`--resume` continues only a partial file of the same inputs, and checks that each route it keeps
is, cell for cell, the route of that row in the route file. A TARGET that is not a regular file
(/dev/null, a FIFO, /dev/stdout) is written directly: it is never replaced, and cannot resume.
"""

from __future__ import annotations

import contextlib
import csv
import errno
import json
import os
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any, NoReturn, TextIO, cast

from vnav_cli.batch.output import Tally, format_rows, header_text
from vnav_cli.batch.routes import BatchError, BatchWriteError
from vnav_cli.outputs import is_special, open_direct, publish, reason, show

PARTIAL_SUFFIX = ".partial"
INPUTS_SUFFIX = ".inputs"
_CSV_ROW = re.compile(rb"(\d+),")
_JSON_ROW = re.compile(rb'\{"row": (\d+),')

try:  # POSIX; elsewhere two runs are not kept apart
    import fcntl
except ImportError:  # pragma: no cover
    fcntl = None  # type: ignore[assignment]

#: The input cells of route `row` (1-based) as this run would write them, or None past the end.
Expected = Callable[[int], Mapping[str, Any] | None]


class PartialFile:
    """A results file written at TARGET.partial and renamed over TARGET by `finish()`."""

    def __init__(
        self,
        target: Path,
        names: Sequence[str],
        fmt: str,
        resume: bool,
        fingerprint: Mapping[str, Any],
        expected: Expected,
    ) -> None:
        self.target = target
        self.fmt = fmt
        self.names = list(names)
        #: Routes already in the partial file (kept from an interrupted run), and their tally.
        self.done = 0
        self.tally = Tally()
        self.direct = is_special(target)
        self.resumed = False
        self.inputs: Path | None = None
        if self.direct:
            if resume:
                raise BatchError(
                    f"{show(target)}: not a regular file, so no run left results to resume; "
                    "give --resume a results file"
                )
            self.partial = target
            self._stream = self._open_direct()
            return
        self.partial = target.with_name(target.name + PARTIAL_SUFFIX)
        self.inputs = target.with_name(self.partial.name + INPUTS_SUFFIX)
        existed = os.path.lexists(self.partial)
        if not (resume and existed):  # its record is written anew (before the partial file
            # is made: a refused run leaves none)
            self._refuse_unless_ours_inputs()
        fd = self._open_locked()
        try:
            self.resumed = resume and existed
            if self.resumed:
                self._check_fingerprint(fingerprint)
                self._continue(fd, expected)
            else:
                if existed:  # a file of the user's that only shares the name is not ours
                    self._refuse_unless_ours(fd)
                os.ftruncate(fd, 0)
                self._record(fingerprint)
            os.lseek(fd, 0, os.SEEK_END)
            self._stream = os.fdopen(fd, "w", encoding="utf-8", newline="")
        except BaseException:
            os.close(fd)
            raise
        if not self.resumed:
            self.write(header_text(self.names, fmt))

    # --- opening -------------------------------------------------------------------------------

    def _open_direct(self) -> TextIO:
        try:
            stream = cast(TextIO, open_direct(self.target, "w", encoding="utf-8", newline=""))
            stream.write(header_text(self.names, self.fmt))
        except OSError as exc:
            raise BatchWriteError(f"{show(self.target)}: cannot write: {reason(exc)}") from None
        return stream

    def _open_locked(self) -> int:
        """The partial file opened (created if need be) and locked, not yet truncated."""
        flags = os.O_RDWR | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0)
        try:
            fd = os.open(self.partial, flags, 0o666)
        except OSError as exc:
            if exc.errno == errno.ELOOP:  # O_NOFOLLOW: a link, whose target is not ours to write
                raise BatchError(
                    f"{show(self.partial)}: is a symbolic link; vnav batch writes its partial "
                    "results only into a file of its own: remove the link, or give another -o"
                ) from None
            raise BatchWriteError(f"{show(self.partial)}: cannot write: {reason(exc)}") from None
        if fcntl is None:
            return fd
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            # The run that held the lock may have renamed this file over the target meanwhile.
            if not os.path.samestat(os.fstat(fd), os.stat(self.partial)):
                raise BlockingIOError
        except OSError:
            os.close(fd)
            raise BatchError(
                f"{show(self.partial)}: another vnav batch is writing these results; wait for "
                "it to finish, or give another -o"
            ) from None
        return fd

    def _refuse_unless_ours(self, fd: int) -> None:
        """Refuse to write over a partial file that a vnav batch did not write (a file of the
        user's that happens to be named TARGET.partial): it is empty, or starts as vnav writes
        it (a header, or a record starting with its row, or the first bytes of one: a write
        cut short). Its inputs record is a JSON object with the fingerprint's keys
        (_refuse_unless_ours_inputs)."""
        with open(os.dup(fd), "rb") as stream:
            stream.seek(0)
            first = stream.readline(1 << 16)
        starts = (b"row,", b'{"row": ')
        cut = not first.endswith(b"\n") and any(s.startswith(first) for s in starts)
        if first and not first.startswith(starts) and not cut:  # (cut: a write cut short)
            self._not_ours(self.partial)

    def _refuse_unless_ours_inputs(self) -> None:
        """_refuse_unless_ours for the inputs record."""
        assert self.inputs is not None
        if not os.path.lexists(self.inputs):
            return
        try:
            with self.inputs.open("rb") as stream:
                text = stream.read(1 << 20)
            record = json.loads(text) if text.strip() else {}
        except (OSError, ValueError):
            self._not_ours(self.inputs)
        if not isinstance(record, dict) or (record and not {"vnav", "route_file"} <= set(record)):
            self._not_ours(self.inputs)

    def _not_ours(self, path: Path) -> NoReturn:
        raise BatchError(
            f"{show(path)}: not a file vnav batch wrote, and vnav batch -o {show(self.target)} "
            "keeps its partial results there: move it, or give another -o"
        )

    # --- the fingerprint -----------------------------------------------------------------------

    def _record(self, fingerprint: Mapping[str, Any]) -> None:
        assert self.inputs is not None
        text = json.dumps(dict(fingerprint), indent=1, sort_keys=True) + "\n"
        try:
            self.inputs.write_text(text, encoding="utf-8")
        except OSError as exc:
            raise BatchWriteError(f"{show(self.inputs)}: cannot write: {reason(exc)}") from None

    def _check_fingerprint(self, fingerprint: Mapping[str, Any]) -> None:
        assert self.inputs is not None
        try:
            with self.inputs.open("rb") as stream:
                recorded = json.loads(stream.read(1 << 20).decode("utf-8"))
        except FileNotFoundError:
            self._mismatch(f"there is no {self.inputs.name} saying what inputs it was made from")
        except (OSError, ValueError):
            self._mismatch(f"{self.inputs.name} cannot be read")
        if not isinstance(recorded, dict):
            self._mismatch(f"{self.inputs.name} cannot be read")
        for key, now in fingerprint.items():
            if recorded.get(key) != now:
                self._mismatch(f"{_WHAT.get(key, key)} changed since the interrupted run")
        for key in recorded:
            if key not in fingerprint:
                self._mismatch(f"{_WHAT.get(key, key)} changed since the interrupted run")

    # --- resuming ------------------------------------------------------------------------------

    def _continue(self, fd: int, expected: Expected) -> None:
        """Keep the whole routes of the partial file, before the last one; check each of them.

        A line that is not one vnav writes is refused naming the partial file and its line.
        """
        head = header_text(self.names, self.fmt).encode("utf-8")
        pattern = _JSON_ROW if self.fmt == "json" else _CSV_ROW
        keep = offset = 0
        number = 0  # the line's, in the partial file
        current: tuple[int, str, str | None] | None = None
        # (a route's one line, or with --phases its lines, one a phase: a line given again, or a
        # route's row again without phases, was taken for the route's next phase, and its route
        # written twice in the results: found by a hostile-input review)
        phases = "phase" in self.names
        previous = b""
        with open(os.dup(fd), "rb") as stream:
            stream.seek(0)
            if head:
                first = stream.readline()
                number = 1
                if first != head:
                    if first.endswith(b"\r\n"):  # (re-saved by an editor: every line so)
                        self._mismatch("the line ends in \\r\\n, which vnav does not write", 1)
                    self._mismatch("its header is not this batch's", 1)
                keep = offset = len(first)
            for line in stream:
                number += 1
                if not line.endswith(b"\n"):
                    break  # cut short by the interruption
                match = pattern.match(line)
                if match is None:
                    self._mismatch(
                        f"the line does not start with a row number: {line[:40]!r}", number
                    )
                if b"\r" in line:  # (vnav escapes line breaks in cells; it ends lines with \n)
                    self._mismatch("the line ends in \\r\\n, which vnav does not write", number)
                row = int(match.group(1))
                if current is not None and row == current[0] and (not phases or line == previous):
                    self._mismatch(f"row {row} is given twice", number)
                previous = line
                if current is None or row != current[0]:
                    if row != self.done + (current is not None) + 1:
                        self._mismatch(f"row {row} follows row {self.done + 1}", number)
                    if current is not None:
                        self.tally.count(*current)
                        self.done += 1
                    keep = offset
                    current = (row, *self._status(row, line, number))
                self._check_inputs(row, line, expected, number)
                offset += len(line)
        # The last route found may be missing phases or be cut short: it is costed again.
        os.ftruncate(fd, keep)

    def _cells(self, line: bytes, number: int) -> dict[str, Any]:
        text = line.decode("utf-8", errors="replace")
        if self.fmt == "json":
            try:
                data = json.loads(text)
            except ValueError:
                self._mismatch("the line is not JSON", number)
            if not isinstance(data, dict) or list(data) != self.names:
                self._mismatch("the line has not this batch's columns", number)
            return data
        try:
            cells = next(csv.reader([text], strict=True))
        except csv.Error:  # a quote not closed, a NUL byte
            self._mismatch("the line is not a CSV row", number)
        if len(cells) != len(self.names):
            self._mismatch(
                f"the line has {len(cells)} cells; this batch's rows have {len(self.names)}", number
            )
        return dict(zip(self.names, cells, strict=True))

    def _status(self, row: int, line: bytes, number: int) -> tuple[str, str | None]:
        cells = self._cells(line, number)
        status, error = cells["status"], cells["error"] or None
        # What vnav writes: ok without a reason, or error with one.
        if (status, error is None) not in (("ok", True), ("error", False)) or not isinstance(
            error, str | None
        ):
            self._mismatch(f"row {row}'s status and error are not those of a costed route", number)
        return status, error

    def _check_inputs(self, row: int, line: bytes, expected: Expected, number: int) -> None:
        inputs = expected(row)
        if inputs is None:
            self._mismatch(f"it holds row {row}, beyond the routes of the route file", number)
        kept = self._cells(line, number)
        # The inputs as written, then read back: the same types as the kept cells.
        padded = {**dict.fromkeys(self.names), **inputs}
        written = self._cells(format_rows([padded], self.fmt).encode("utf-8"), number)
        for key, value in inputs.items():
            # A cell the route leaves empty holds the value flown (the template's, a default).
            if value is not None and kept[key] != written[key]:
                self._mismatch(f"row {row}'s {key} is not the route file's", number)

    def _mismatch(self, why: str, line: int | None = None) -> NoReturn:
        where = show(self.partial) if line is None else f"{show(self.partial)}:{line}"
        raise BatchError(
            f"{where}: cannot resume: {why}; run the same command as the interrupted "
            "run, or delete the file to start again"
        )

    # --- writing -------------------------------------------------------------------------------

    def write(self, text: str) -> None:
        """Append text (whole records) and flush it to the file."""
        try:
            self._stream.write(text)
            self._stream.flush()
        except OSError as exc:
            raise BatchWriteError(f"{show(self.partial)}: cannot write: {reason(exc)}") from None

    def finish(self) -> None:
        """Sync the partial file to disk and rename it over the target, atomically."""
        try:
            self._stream.flush()
            if self.direct:
                self._stream.close()
                return
            os.fsync(self._stream.fileno())
            publish(self.partial, self.target)  # still locked: no run can start on it
        except OSError as exc:
            raise BatchWriteError(f"{show(self.partial)}: cannot write: {reason(exc)}") from None
        finally:
            self.close()
        if self.inputs is not None:
            with contextlib.suppress(OSError):
                self.inputs.unlink()

    def resumable(self) -> bool:
        """True when --resume can continue from what this run leaves: a partial file of its
        own (not a device or FIFO written directly) that begins with the whole header."""
        if self.direct:
            return False
        head = header_text(self.names, self.fmt).encode("utf-8")
        try:
            with open(self.partial, "rb") as stream:
                return stream.read(len(head)) == head
        except OSError:
            return False

    def discard(self) -> bool:
        """Close, and remove the partial file and its inputs record (still locked while they go:
        no other run can start on them); True when there was one (not a target written
        directly). For a run that --resume cannot continue, as one stopped by its route file."""
        if self.direct:
            self.close()
            return False
        for path in (self.partial, self.inputs):
            if path is not None:
                with contextlib.suppress(OSError):
                    path.unlink()
        self.close()
        return True

    def close(self) -> None:
        """Close without renaming: the partial file stays for --resume."""
        if not self._stream.closed:
            with contextlib.suppress(OSError):  # a full disk: what was written stays
                self._stream.close()


_WHAT = {
    "vnav": "the vnav version",
    "results": "what vnav writes in a results row (a newer vnav)",
    "format": "the output format",
    "phases": "--phases",
    "optimize": "--optimize or its options",
    "route_file": "the route file",
    "template": "the template",
    "pdbs": "the PDBs the routes fly",
}


def iter_expected(rows: Iterator[Mapping[str, Any]]) -> Expected:
    """An Expected over input cells in route order (asked for in increasing row numbers)."""
    cache: dict[int, Mapping[str, Any] | None] = {}
    count = 0

    def expected(row: int) -> Mapping[str, Any] | None:
        nonlocal count
        while count < row:
            count += 1
            cache.clear()
            cache[count] = next(rows, None)
        return cache.get(row)

    return expected
