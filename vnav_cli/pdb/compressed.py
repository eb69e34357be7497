"""Gzip-compressed tables: `climb_ias.csv.gz` read as `climb_ias.csv` (an addition to vnav-pdb/1).

A table may be stored either way, not both: a folder holding `X.csv` and `X.csv.gz` is refused,
since vnav could not tell which one the user meant. The compressed text is bounded like a plain
table's (MAX_TABLE_BYTES once decompressed), so a small hostile file cannot fill the memory.
"""

from __future__ import annotations

import gzip
import zlib
from pathlib import Path

from vnav_cli.errors import encoding_hint
from vnav_cli.outputs import write_whole
from vnav_cli.pdb.aircraft import own_file

PLAIN_SUFFIX = ".csv"
GZIP_SUFFIX = ".csv.gz"


def table_file(folder: Path, name: str) -> Path:
    """The file of table `name`: name.csv, else name.csv.gz if only that one exists."""
    plain = folder / f"{name}{PLAIN_SUFFIX}"
    packed = folder / f"{name}{GZIP_SUFFIX}"
    if not plain.exists() and packed.exists():
        return packed
    return plain


def both_forms(folder: Path, name: str) -> str | None:
    """A message when table `name` is in the folder both plain and compressed, else None."""
    packed = folder / f"{name}{GZIP_SUFFIX}"
    if (folder / f"{name}{PLAIN_SUFFIX}").exists() and packed.exists():
        return f"{packed}: {name}{PLAIN_SUFFIX} is in the folder too; keep only one of the two"
    return None


def is_compressed(file: Path) -> bool:
    return file.name.endswith(GZIP_SUFFIX)


def read_gzip_text(file: Path, limit_bytes: int, missing: str, problems: list[str]) -> str | None:
    """The UTF-8 text of a gzip file, at most limit_bytes once decompressed; None, reported."""
    if own_file(file, missing, problems) is None:
        return None
    too_big = f"larger than {limit_bytes >> 20} MiB decompressed, the most vnav reads of a table"
    try:
        with gzip.open(file, "rb") as stream:
            data = stream.read(limit_bytes + 1)
    except (gzip.BadGzipFile, EOFError, zlib.error) as e:
        problems.append(f"{file}: not a valid gzip file ({e or 'truncated'})")
        return None
    except OSError as e:
        problems.append(f"{file}: cannot be read: {e.strerror or e}")
        return None
    if len(data) > limit_bytes:
        problems.append(f"{file}: {too_big}")
        return None
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        problems.append(
            f"{file}:{line}: not UTF-8 text once decompressed (byte {e.start} cannot be decoded)"
            + encoding_hint(data)
        )
        return None


def encode_table_text(text: str, compress: bool) -> bytes:
    """A table file's bytes: its UTF-8 text, gzip-compressed when `compress`.

    The gzip stream carries no file name or time stamp, so the same table gives the same bytes.
    """
    data = text.encode("utf-8")
    return gzip.compress(data, compresslevel=9, mtime=0) if compress else data


def write_table_file(folder: Path, name: str, data: bytes, compressed: bool) -> Path:
    """Write a table's encoded bytes as name.csv(.gz), removing the other form if present."""
    plain = folder / f"{name}{PLAIN_SUFFIX}"
    packed = folder / f"{name}{GZIP_SUFFIX}"
    target, other = (packed, plain) if compressed else (plain, packed)
    write_whole(target, data)  # (whole or not at all: a PDB written into keeps its table)
    other.unlink(missing_ok=True)
    return target
