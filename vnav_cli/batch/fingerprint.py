"""What the results of a batch depend on, recorded with a partial file so that --resume can tell.

The route file and template by content, the output options, vnav's version and the content of
every PDB and weather field the routes and the template name: a change to any of them changes
some result.
"""

from __future__ import annotations

import hashlib
import stat
from pathlib import Path
from typing import Any

from vnav_cli import __version__
from vnav_cli.batch.routes import RouteFile, Template
from vnav_cli.errors import VnavError


def file_digest(path: Path) -> str:
    """The SHA-256 of a file's bytes, read in blocks; OSError for what is not a regular file
    (a device such as /dev/zero would be read for ever, a FIFO's bytes taken from its reader)."""
    if not stat.S_ISREG(path.stat().st_mode):  # (before opening: a FIFO's open waits)
        raise OSError(f"{path}: not a regular file")
    h = hashlib.sha256()
    with path.open("rb") as stream:
        for block in iter(lambda: stream.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


#: What a results row holds for the same inputs, by version: a resumed run refuses a partial
#: file written by rules older than this one's, whose rows the new ones would not match (2: a
#: route without a name is named by its airports' ICAO codes, not by its cells: a review found
#: an older partial file refused as 'row N's name is not the route file's').
RESULTS = 2


def fingerprint(
    route_file: RouteFile,
    template: Template,
    template_path: Path | None,
    fmt: str,
    phases: bool,
    optimize: dict[str, Any] | None = None,
) -> dict[str, Any]:
    """The fingerprint of a batch's inputs, as JSON-ready values (`optimize`: the options of
    `--optimize`, when given)."""
    extra = {} if optimize is None else {"optimize": optimize}
    return {
        **extra,
        "vnav": __version__,
        "results": RESULTS,
        "format": fmt,
        "phases": phases,
        "route_file": file_digest(route_file.path),
        "template": None if template_path is None else _template_digest(template_path, template),
        "pdbs": _pdb_digests(route_file, template),
        "weather": _weather_digests(route_file, template),
    }


def _template_digest(path: Path, template: Template) -> str:
    """The template file's digest; for a template read from a pipe (`-t <(gen)`), which cannot
    be read again, the digest of the values read from it."""
    try:
        return file_digest(path)
    except OSError:
        import json

        text = json.dumps(template.values, sort_keys=True, default=repr)
        return "values " + hashlib.sha256(text.encode()).hexdigest()


def weather_paths(route_file: RouteFile, template: Template) -> dict[str, Path]:
    """Every weather file the template (or --weather) and the routes name, by the name given,
    found as costing finds it (plan.in_plan_folder: relative to the route file's folder, or to
    the current one for standard input and a pipe, plan.source_folder; the template's and
    --weather's are absolute already)."""
    from vnav_cli.plan import in_plan_folder

    names = set(route_file.distinct("weather"))
    value = template.values.get("weather")
    if isinstance(value, str):
        names.add(value)
    source = route_file.source
    return {name: Path(in_plan_folder(name.strip(), source)) for name in sorted(names)}


def _weather_digests(route_file: RouteFile, template: Template) -> dict[str, str]:
    """The content of every weather file the template (or --weather) and the routes name."""
    out: dict[str, str] = {}
    for name, path in weather_paths(route_file, template).items():
        try:
            out[name] = file_digest(path)
        except OSError:
            out[name] = "not found"  # its routes are error rows, as they were
    return out


def _aircraft_values(route_file: RouteFile, template: Template) -> dict[str, str]:
    """Each distinct aircraft value and the file it is relative to (the template's is absolute)."""
    found: dict[str, str] = {}
    value = template.values.get("aircraft")
    if isinstance(value, str):
        found[value] = template.source or ""
    for given in sorted(route_file.distinct("aircraft")):
        found.setdefault(given, "route")
    return found


def _pdb_digests(route_file: RouteFile, template: Template) -> dict[str, str]:
    from vnav_cli.pdb.cache import content_digest
    from vnav_cli.plan import aircraft_folder

    out: dict[str, str] = {}
    for aircraft, relative_to in _aircraft_values(route_file, template).items():
        source = route_file.source if relative_to == "route" else relative_to
        try:
            out[aircraft] = content_digest(aircraft_folder(aircraft, source))
        except (VnavError, OSError):
            out[aircraft] = "not found"  # its routes are error rows, as they were
    return out
