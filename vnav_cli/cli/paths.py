"""File and folder names given on the command line.

An empty name (`-o ""`, `VNAV_COST_OUTPUT=` spelt out as an empty argument) is refused: Python
reads Path("") as the current folder, so `-o ""` failed as '.: cannot write' after the work,
`vnav batch -o ""` with a traceback, and `vnav pdb check ""` checked the current folder. A file
name that can only name a folder (`-o results/`, `-o results/.`) is refused too: Path("results/")
and Path("results/.") are Path("results") (vnav_cli.outputs.folder_name)."""

from __future__ import annotations

import os
from typing import Any

import click


class FilePath(click.Path):
    """click.Path that refuses an empty name instead of reading it as the current folder.

    `regular=True`: an existing file that is not a regular file (a device, FIFO or socket) is
    refused too, for a file read more than once or at random (a weather field: /dev/zero would
    be read for ever, a FIFO's open wait for a writer), before any work starts."""

    def __init__(self, *args: Any, regular: bool = False, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.regular = regular

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        if isinstance(value, str) and value == "":
            stream = "input" if self.exists else "output"
            dash = f" (or - for standard {stream})" if self.allow_dash else ""
            self.fail(f"an empty file name; give a {self._kind()}{dash}", param, ctx)
        if isinstance(value, str) and not self.dir_okay and value != "-":
            from vnav_cli.outputs import folder_name

            if (how := folder_name(value)) is not None:
                # pathlib drops the slash: `-o out/` (or `out/.`) would write a file named `out`
                self.fail(f"{value!r} {how}, which names a folder; give a file", param, ctx)
        converted = super().convert(value, param, ctx)
        if self.regular and value != "-":
            import stat

            try:
                mode = os.stat(value).st_mode
            except OSError:  # (missing: click.Path said so if it must exist)
                return converted
            if not stat.S_ISREG(mode) and not stat.S_ISDIR(mode):
                self.fail(
                    f"{value!r} is not a regular file (a device, FIFO or socket); give a file",
                    param,
                    ctx,
                )
        return converted

    def _kind(self) -> str:
        if not self.dir_okay:
            return "file"
        return "folder" if not self.file_okay else "file or folder"
