"""Files vnav writes: never an input, atomic when regular, written straight through otherwise.

Every output named by a user goes through here (`cost -o`, the baseline of `check --update`, the
results of `batch -o`), so that one rule holds for all: a regular file (or a missing one) is
written to a temporary file beside it and renamed over it, keeping the old file's mode (or the
umask's for a new file), so that a full disk or an interruption leaves the previous content; a
device, FIFO or terminal (/dev/null) is written directly, never replaced, and a name of one of
the process's own descriptors (/dev/stdout, /dev/fd/N) through that descriptor, as the shell
opened it (appending to a file, a pipe); a symbolic link is written through (the file it leads
to is replaced, the link stays); and an output that is one of the command's inputs is refused
before anything is written.
"""

from __future__ import annotations

import contextlib
import os
import stat
from collections.abc import Iterable
from pathlib import Path
from typing import IO, Any

from vnav_cli.errors import EXIT_RESULT, VnavError, one_line

#: The characters that end a folder's name (os.altsep is None on POSIX).
_SEPARATORS = tuple(sep for sep in (os.sep, os.altsep) if sep)


def folder_name(name: str) -> str | None:
    """Why a file name given as text can only name a folder ("ends in a slash": `out/`; "ends
    in . or ..": `out/.`, `.`), else None. pathlib drops a trailing slash and `/.`
    (Path("out/.") is Path("out")), so such a name, read as a file, would be another file's:
    the one rule for every file name vnav reads or writes (cli/paths.FilePath, plan files)."""
    if name.endswith(_SEPARATORS):
        return "ends in a slash"
    last = name
    for sep in _SEPARATORS:
        last = last.rsplit(sep, 1)[-1]
    return "ends in . or .." if last in (".", "..") else None


class OutputError(VnavError):
    """An output that cannot be written (full disk, closed standard output): the work ran."""

    exit_code = EXIT_RESULT


class OutputRefusedError(OutputError):
    """An output that must not be written (one of the command's inputs): bad usage."""

    exit_code = VnavError.exit_code


def show(path: object) -> str:
    """A path (or any name) as a message shows it: on one line, unprintable characters escaped."""
    return one_line(str(path))


def reason(exc: BaseException) -> str:
    """The short reason of an OSError (`No space left on device`), else the error's text."""
    return str(getattr(exc, "strerror", None) or exc)


def is_special(path: Path) -> bool:
    """True when path exists and is not a regular file (a device, FIFO, socket or terminal),
    or names one of this process's open descriptors (descriptor_of: /dev/stdout)."""
    if descriptor_of(path) is not None:
        return True
    try:
        mode = path.stat().st_mode
    except (OSError, ValueError):
        return False
    return not stat.S_ISREG(mode) and not stat.S_ISDIR(mode)


#: The names of this process's own descriptors: /dev/fd/N and /proc/self/fd/N.
_DESCRIPTORS = ("/dev/fd/", "/proc/self/fd/")
_NAMED_DESCRIPTORS = {"/dev/stdin": 0, "/dev/stdout": 1, "/dev/stderr": 2}


def descriptor_of(path: Path | str) -> int | None:
    """The descriptor of this process that a path names (/dev/stdout: 1, /dev/fd/3: 3, or a link
    to one of them), else None. Such an output is the stream the shell opened for the command
    (a file it appends to, a pipe, a terminal): it is written through that descriptor, never
    opened again (which would truncate a file appended to) nor replaced (open_direct)."""
    name = os.path.abspath(str(path))
    for _ in range(8):  # (a link to a link to /dev/stdout; /dev/stdout is itself one)
        if name in _NAMED_DESCRIPTORS:
            return _NAMED_DESCRIPTORS[name]
        for prefix in (*_DESCRIPTORS, f"/proc/{os.getpid()}/fd/"):
            if name.startswith(prefix) and name[len(prefix) :].isdigit():
                return int(name[len(prefix) :])
        if not os.path.islink(name):
            return None
        try:
            target = os.readlink(name)
        except OSError:
            return None
        name = os.path.abspath(os.path.join(os.path.dirname(name), target))
    return None


def open_direct(path: Path, mode: str, **options: Any) -> IO[Any]:
    """A special output (is_special) opened to be written: a descriptor's name through that
    descriptor, as the shell opened it (appending, or a pipe), else the path itself."""
    fd = descriptor_of(path)
    if fd is not None:
        return os.fdopen(os.dup(fd), mode, **options)
    return path.open(mode, **options)


def same_file(a: Path | str, b: Path | str) -> bool:
    """True when a and b name the same file (the same inode, or the same resolved path)."""
    try:
        if os.path.samefile(a, b):
            return True
    except (OSError, ValueError):
        pass
    try:
        return Path(a).resolve() == Path(b).resolve()
    except (OSError, RuntimeError, ValueError):
        return False


#: Files this process read as inputs that no command line names (the weather field a plan
#: names): write_text and write_bytes refuse to write over them, as over a plan.
_READ_INPUTS: set[Path] = set()


def read_as_input(path: Path) -> None:
    """Note that path is read as an input, so that no output of this process replaces it."""
    _READ_INPUTS.add(path)


def refuse_inputs(output: Path, inputs: Iterable[Path | str], what: str = "the output") -> None:
    """OutputRefusedError when output is one of the inputs (a file the command reads): `-`,
    standard input, is the file the shell opened for it (`vnav cost - -o p.yaml < p.yaml`)."""
    for given in inputs:
        if str(given) == "-" and _stdin_is(output):
            raise OutputRefusedError(
                f"{show(output)}: {what} is also an input (standard input reads it); vnav "
                "never writes over a file it reads: choose another output file"
            )
        if str(given) != "-" and same_file(output, given):
            raise OutputRefusedError(
                f"{show(output)}: {what} is also an input ({show(given)}); vnav never writes "
                "over a file it reads: choose another output file"
            )


def _stdin_is(path: Path) -> bool:
    """Whether standard input is a regular file, and path that file (the same inode)."""
    try:
        given = os.fstat(0)
        if not stat.S_ISREG(given.st_mode):
            return False
        out = os.stat(path)
    except (OSError, ValueError):
        return False
    return (given.st_dev, given.st_ino) == (out.st_dev, out.st_ino)


def through_links(path: Path) -> Path:
    """The file a symbolic link leads to, which is written (the link stays a link), else path;
    a name of one of this process's descriptors (/dev/stdout) stays as it is (open_direct)."""
    if descriptor_of(path) is not None:
        return path
    return Path(os.path.realpath(path)) if os.path.islink(path) else path


def _mode_for(path: Path) -> int:
    """The permission bits a rewritten file keeps: the old file's, else 0o666 less the umask."""
    try:
        return stat.S_IMODE(path.stat().st_mode)
    except (OSError, ValueError):
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def temporary_beside(path: Path) -> tuple[Path, int]:
    """A new, exclusive file beside path (same folder, so that a rename is atomic) and its fd."""
    import secrets

    folder = path.parent if str(path.parent) else Path(".")
    while True:
        tmp = folder / f".{path.name}.{secrets.token_hex(4)}.tmp"
        try:
            return tmp, os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        except FileExistsError:
            continue


def publish(tmp: Path, path: Path) -> None:
    """Rename tmp over path, giving tmp the mode path has (or a new file's) first."""
    os.chmod(tmp, _mode_for(path))
    os.replace(tmp, path)


def write_text(
    path: Path, text: str, what: str = "cannot write", error: type[VnavError] = OutputError
) -> None:
    """Write text to path: atomically if it is (or will be) a regular file, else directly.

    `error` (OutputError) names the file and the reason (`No space left on device`); the old
    content of a regular file is then intact.
    """
    write_bytes(path, text.encode("utf-8"), what, error)


def write_bytes(
    path: Path, data: bytes, what: str = "cannot write", error: type[VnavError] = OutputError
) -> None:
    """Write bytes (an image) to path as write_text writes text."""
    refuse_inputs(path, tuple(_READ_INPUTS))
    shown, path = path, through_links(path)
    try:
        if is_special(path):
            with open_direct(path, "wb") as stream:
                stream.write(data)
            return
        write_whole(path, data)
    except OSError as exc:
        raise error(f"{show(shown)}: {what}: {reason(exc)}") from None


def write_whole(path: Path, data: bytes) -> None:
    """Write bytes to a regular file whole or not at all: into a new file beside it, renamed
    over it once written (OSError as it comes: a full disk, a file size limit, ...; the old
    content, if any, is then intact)."""
    tmp, fd = temporary_beside(path)
    try:
        with os.fdopen(fd, "wb") as stream:
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        publish(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
