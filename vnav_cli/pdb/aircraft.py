"""The aircraft.yaml of a PDB folder: its reader and checker (docs/pdb-format.md)."""

from __future__ import annotations

import itertools
import math
import os
import reprlib
import stat
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from vnav_cli.errors import PdbError, encoding_hint
from vnav_cli.pdb.table import fmt_number as _n
from vnav_cli.safe_yaml import Node, Rules, compose, plain

FORMAT = "vnav-pdb/1"
AIRCRAFT_FILE = "aircraft.yaml"
_TEXT_KEYS = ("name", "description", "source", "license")
_TOP_KEYS = ("format", *_TEXT_KEYS, "limits", "defaults", "lto", "build")
_LIMIT_KEYS = (
    "mtow_kg", "oew_kg", "mlw_kg", "max_altitude_ft", "vmo_kt", "mmo", "fuel_capacity_kg",
)  # fmt: skip
_OPTIONAL_LIMITS = ("mlw_kg", "fuel_capacity_kg")
#: The optional `lto:` section (docs/pdb-format.md): what happens below 2,000 ft, per weight.
LTO_WEIGHT_KEY = "weight_kg"
LTO_FIGURES = (
    "takeoff_fuel_kg", "takeoff_time_s", "takeoff_distance_nm",
    "approach_fuel_kg", "approach_time_s", "approach_distance_nm",
)  # fmt: skip
_LTO_KEYS = (LTO_WEIGHT_KEY, *LTO_FIGURES)
#: The plan keys whose default an aircraft.yaml may give under `defaults:`.
DEFAULT_KEYS = (
    "cruise_altitude_ft", "cruise_mach", "climb_ias_kt", "climb_mach", "descent_mach",
    "descent_ias_kt", "taxi_kg",
)  # fmt: skip
#: Largest aircraft.yaml read (bytes): a bound on memory for a hostile folder.
MAX_AIRCRAFT_BYTES = 1 << 20
#: How aircraft.yaml is read (vnav_cli/safe_yaml.py): a key given twice is refused, not the
#: last copy taken, and no number is read in a YAML 1.1 form (031000 is not 12,800).
_YAML_RULES = Rules(
    PdbError, "aircraft.yaml", syntax="not valid YAML", columns=True, max_depth=50,
    key_example="mtow_kg",
)  # fmt: skip


@dataclass(frozen=True)
class AircraftInfo:
    """The aircraft.yaml of a PDB: identity, provenance, limits and plan defaults."""

    name: str
    description: str
    source: str
    license: str
    mtow_kg: float
    oew_kg: float
    mlw_kg: float | None
    max_altitude_ft: float
    vmo_kt: float
    mmo: float
    defaults: dict[str, float] = field(default_factory=dict)
    build: dict[str, object] = field(default_factory=dict)
    fuel_capacity_kg: float | None = None
    #: The `lto:` section: weight_kg and each of LTO_FIGURES as equally long tuples (empty:
    #: the PDB covers 2,000 ft to 2,000 ft only).
    lto: dict[str, tuple[float, ...]] = field(default_factory=dict)


# --- aircraft.yaml ---------------------------------------------------------------------------


def aircraft_name(file: Path) -> str | None:
    """The `name:` of an aircraft.yaml however broken the rest of it is (the aircraft a PDB
    folder holds, before a build writes over it), or None when it gives no name as text."""
    text = _read_text(file, MAX_AIRCRAFT_BYTES, "missing", [])
    if text is None:
        return None
    try:
        root = compose(text, str(file), _YAML_RULES)
    except PdbError:
        return None
    doc = None if root is None else plain(root)
    name = doc.get("name") if isinstance(doc, dict) else None
    if isinstance(name, dict | list) or name is None or not str(name).strip():
        return None
    return str(name).strip()


def _read_aircraft(file: Path, problems: list[str]) -> AircraftInfo | None:
    """Parse and check aircraft.yaml, appending a message per problem."""
    text = _read_text(
        file, MAX_AIRCRAFT_BYTES, f"missing (every PDB folder needs an {AIRCRAFT_FILE})", problems
    )
    if text is None:
        return None
    try:
        root = compose(text, str(file), _YAML_RULES)
    except PdbError as e:
        problems.append(str(e))
        return None
    doc = None if root is None else plain(root)
    if not isinstance(doc, dict):
        kind = "nothing" if doc is None else f"a {type(doc).__name__}"
        problems.append(f"{file}:1:1: expected a mapping (format:, name:, limits: ...), got {kind}")
        return None
    assert root is not None
    found: list[tuple[tuple[int, int], str]] = []

    def fail(key_path: tuple[str, ...], message: str, on_value: bool = True) -> None:
        found.append((_position(root, key_path, on_value), message))

    fmt = doc.get("format")
    if fmt is None:
        fail((), f"missing key 'format' (the first line should be 'format: {FORMAT}')")
    elif fmt != FORMAT:
        fail(("format",), f"unsupported format {_show(fmt)}; this vnav reads {FORMAT}")
    for key in doc:
        if key not in _TOP_KEYS:
            fail((str(key),), f"unknown key {_show(key)}{_hint(key, _TOP_KEYS, 'keys')}", False)
    text_values = {}
    for key in _TEXT_KEYS:
        value = doc.get(key, "")
        if key == "name" and value in ("", None):
            fail((), "missing key 'name' (the aircraft's name, e.g. name: A320)")
        elif isinstance(value, (dict, list)):
            fail((key,), f"{key}: expected text, got a {type(value).__name__}")
        elif isinstance(value, bool):  # (YAML's yes, no, on, off, true, false)
            got = f"{str(value).lower()} (a yes/no value)"
            fail((key,), f"{key}: expected text, got {got}; write the text in quotes")
        elif isinstance(value, int | float):
            fail((key,), f"{key}: expected text, got the number {value!r}; write it in quotes")
        text_values[key] = "" if value is None else str(value)
    limits = _read_limits(doc, fail)
    defaults = _read_section(doc, "defaults", fail, numbers=True, known=DEFAULT_KEYS)
    build = _read_section(doc, "build", fail, numbers=False)
    lto = _read_lto(doc, fail)
    if limits is not None and lto:
        _check_lto_fuel(lto, limits, fail)
    # In file order, so that read_pdb's one message is the first defect.
    found.sort(key=lambda f: f[0])
    problems.extend(f"{file}:{line}:{column}: {message}" for (line, column), message in found)
    if found or limits is None:
        return None
    return AircraftInfo(
        name=text_values["name"],
        description=text_values["description"],
        source=text_values["source"],
        license=text_values["license"],
        mtow_kg=limits["mtow_kg"],
        oew_kg=limits["oew_kg"],
        mlw_kg=limits.get("mlw_kg"),
        max_altitude_ft=limits["max_altitude_ft"],
        vmo_kt=limits["vmo_kt"],
        mmo=limits["mmo"],
        defaults=defaults,
        build=build,
        fuel_capacity_kg=limits.get("fuel_capacity_kg"),
        lto=lto,
    )


def _read_lto(doc: dict[str, object], fail: Callable[..., None]) -> dict[str, tuple[float, ...]]:
    """The optional `lto:` section: a list per key, weights increasing, figures not negative."""
    section = doc.get("lto")
    if section is None:
        return {}
    if not isinstance(section, dict):
        fail(("lto",), "lto: expected a mapping of key: [values] lines")
        return {}
    out: dict[str, tuple[float, ...]] = {}
    for key, values in section.items():
        if key not in _LTO_KEYS:
            fail(
                ("lto", str(key)),
                f"lto: unknown key {_show(key)}{_hint(key, _LTO_KEYS, 'lto keys')}",
                False,
            )
            continue
        if not isinstance(values, list) or not all(
            _is_number(v) and math.isfinite(v) and v >= 0 for v in values
        ):
            fail(("lto", key), f"lto.{key}: expected a list of numbers of at least 0")
            continue
        out[key] = tuple(float(v) for v in values)
    missing = [k for k in _LTO_KEYS if k not in out and k not in section]
    if missing:
        fail(
            ("lto",),
            f"lto: missing key {missing[0]!r} (the keys are {', '.join(_LTO_KEYS)})",
            False,
        )
        return {}
    if len(out) != len(_LTO_KEYS):
        return {}
    weights = out[LTO_WEIGHT_KEY]
    if len(weights) < 2 or any(b <= a for a, b in itertools.pairwise(weights)):
        fail(("lto", LTO_WEIGHT_KEY), "lto.weight_kg: expected at least 2 weights, increasing")
        return {}
    for key in LTO_FIGURES:
        if len(out[key]) != len(weights):
            fail(
                ("lto", key),
                f"lto.{key}: {len(out[key])} values, expected {len(weights)} (one per weight_kg)",
            )
            return {}
    return out


def _check_lto_fuel(
    lto: dict[str, tuple[float, ...]], limits: dict[str, float], fail: Callable[..., None]
) -> None:
    """The take-off and approach fuel below what the aircraft can carry (its fuel capacity,
    else MTOW less OEW): found by a hostile-input review, a take-off fuel of 20,000 kg on an
    E190 (capacity 12,680 kg) was valid, and its fuel plans' errors then named a ZFW below
    the OEW."""
    capacity = limits.get("fuel_capacity_kg")
    most, what = (
        (capacity, "fuel capacity (limits.fuel_capacity_kg)")
        if capacity is not None
        else (limits["mtow_kg"] - limits["oew_kg"], "MTOW less its OEW")
    )
    for key in ("takeoff_fuel_kg", "approach_fuel_kg"):
        high = max(lto[key])
        if high >= most:
            fail(
                ("lto", key),
                f"lto.{key}: {high:g} kg is not below the aircraft's {what}, {most:g} kg",
            )


def _read_limits(doc: dict[str, object], fail: Callable[..., None]) -> dict[str, float] | None:
    """The `limits:` section: positive numbers, OEW below MTOW (mlw_kg absent if not given)."""
    limits = doc.get("limits")
    if limits is None:
        fail((), f"missing key 'limits' (with {', '.join(_LIMIT_KEYS)})")
        return None
    if not isinstance(limits, dict):
        fail(("limits",), "limits: expected a mapping of limit: value lines")
        return None
    ok = True
    for key in limits:
        if key not in _LIMIT_KEYS:
            hint = _hint(key, _LIMIT_KEYS, "limits")
            fail(("limits", str(key)), f"limits: unknown key {_show(key)}{hint}", False)
            ok = False
    out: dict[str, float] = {}
    for key in _LIMIT_KEYS:
        value = limits.get(key)
        if value is None:
            if key not in _OPTIONAL_LIMITS:
                fail(("limits",), f"limits: missing key {key!r}", False)
                ok = False
        elif not _is_number(value) or not math.isfinite(value):
            fail(("limits", key), f"limits.{key}: {_show(value)} is not a number")
            ok = False
        elif not value > 0:
            fail(("limits", key), f"limits.{key}: {_n(value)} must be positive")
            ok = False
        else:
            out[key] = float(value)
    if not ok:
        return None
    if not out["mmo"] < 1.0:  # (a Mach the plans may fly up to; the conversions are subsonic)
        fail(
            ("limits", "mmo"),
            f"limits.mmo: {_n(out['mmo'])} is not below 1; vnav's speed conversions (the "
            "compressible pitot relations, vnav_cli/atmosphere.py) hold below Mach 1",
        )
        return None
    mtow, oew, mlw = out["mtow_kg"], out["oew_kg"], out.get("mlw_kg")
    if oew >= mtow:
        fail(("limits", "oew_kg"), f"limits.oew_kg {_n(oew)} is not below mtow_kg {_n(mtow)}")
        return None
    if mlw is not None and not oew < mlw <= mtow:
        fail(("limits", "mlw_kg"), f"limits.mlw_kg {_n(mlw)} is not between oew_kg and mtow_kg")
        return None
    return out


def _read_section(
    doc: dict[str, object],
    key: str,
    fail: Callable[..., None],
    numbers: bool,
    known: tuple[str, ...] = (),
) -> dict:
    """An optional mapping section (`defaults:` of known numbers, or free-form `build:`)."""
    section = doc.get(key)
    if section is None:
        return {}
    if not isinstance(section, dict):
        fail((key,), f"{key}: expected a mapping of key: value lines")
        return {}
    if not numbers:
        return section
    out = {}
    for name, value in section.items():
        if known and name not in known:
            # Ignored, a misspelt default (decent_mach) would silently fly another value.
            hint = _hint(name, known, "defaults")
            fail((key, str(name)), f"{key}: unknown key {_show(name)}{hint}", False)
        elif not _is_number(value) or not math.isfinite(value):
            fail((key, str(name)), f"{key}.{_name(name)}: {_show(value)} is not a number")
        else:
            out[str(name)] = float(value)
    return out


def _is_number(value: object) -> bool:
    # YAML's true/false load as bool, a subclass of int: not a number for a limit.
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _hint(key: object, known: tuple[str, ...], what: str) -> str:
    """A did-you-mean for a misspelt key or column, else the list of the known ones."""
    import difflib

    close = difflib.get_close_matches(str(key)[:100], known, n=1)
    return f"; did you mean {close[0]!r}?" if close else f" (known {what}: {', '.join(known)})"


_REPR = reprlib.Repr()
_REPR.maxstring = _REPR.maxother = 60
_REPR.maxlevel = 2


def _show(value: object) -> str:
    """A value as a message shows it: repr, cut short, on one line (a file may hold anything)."""
    shown = _REPR.repr(value)
    return shown if shown.isprintable() else repr(shown)[1:-1]


def _name(key: object) -> str:
    """A key as a message shows it: as written when short and printable, else like _show."""
    text = str(key)
    return text if len(text) <= 60 and text.isprintable() else _show(text)


def own_file(file: Path, missing: str, problems: list[str]) -> os.stat_result | None:
    """The stat of a regular file of the PDB folder's own (no link out of it); None, reported,
    when it is missing, unreadable, not a regular file, or a link out of the folder."""
    try:
        info = file.stat()
    except FileNotFoundError:
        problems.append(f"{file}: {missing}")
        return None
    except (OSError, ValueError) as e:
        problems.append(f"{file}: cannot be read: {getattr(e, 'strerror', None) or e}")
        return None
    if not stat.S_ISREG(info.st_mode):
        problems.append(f"{file}: not a regular file")
        return None
    if file.is_symlink() and not _inside(file):
        # A PDB is a folder of its own files: a link out of it could read /etc/passwd and quote it.
        problems.append(
            f"{file}: a symbolic link to a file outside the PDB folder; vnav reads only the "
            "folder's own files"
        )
        return None
    return info


def _read_text(file: Path, limit_bytes: int, missing: str, problems: list[str]) -> str | None:
    """The UTF-8 text of a regular file of at most limit_bytes; None, reported, otherwise."""
    info = own_file(file, missing, problems)
    if info is None:
        return None
    too_big = f"larger than {limit_bytes >> 20} MiB, the most vnav reads of this file"
    if info.st_size > limit_bytes:
        problems.append(f"{file}: {too_big}")
        return None
    try:
        with file.open("rb") as stream:
            data = stream.read(limit_bytes + 1)
    except OSError as e:
        problems.append(f"{file}: cannot be read: {e.strerror or e}")
        return None
    if len(data) > limit_bytes:  # it grew since stat()
        problems.append(f"{file}: {too_big}")
        return None
    try:
        # utf-8-sig: spreadsheets often start a CSV export with a byte order mark.
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        problems.append(
            f"{file}:{line}: not UTF-8 text (byte {e.start} cannot be decoded)"
            + encoding_hint(data)
        )
        return None


def _position(root: Node, key_path: tuple[str, ...], on_value: bool) -> tuple[int, int]:
    """Line and column of a key of aircraft.yaml (or of its value); a missing key's parent
    stands in."""
    node, best = root, (1, 1)
    for depth, key in enumerate(key_path, 1):
        if not isinstance(node.value, dict) or key not in node.value:
            return (node.line, node.key_column) if depth > 1 else best
        node = node.value[key]
        best = (node.line, node.column if on_value else node.key_column)
    return best


def _inside(file: Path) -> bool:
    """True when file (a symbolic link) resolves to a file inside its own folder."""
    try:
        return file.resolve(strict=True).is_relative_to(file.parent.resolve(strict=True))
    except (OSError, RuntimeError):
        return False
