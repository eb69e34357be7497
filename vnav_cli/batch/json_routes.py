"""JSON route files (docs/batch.md): a JSON list of plans, or JSON Lines (one plan a line),
read as JSON first, strictly (vnav_cli/strict_json.py), then given to the YAML reader of route
files as the YAML list they are, their lines kept, so that YAML reads each value as JSON does."""

from __future__ import annotations

import json
import re
from typing import Any

from vnav_cli import strict_json
from vnav_cli.batch.routes import BatchError


def json_lines_as_yaml(text: str, source: str) -> str:
    """JSON Lines as the YAML list it means, each line an item on its own line (`- {...}`).

    Each line is read as JSON first and written again as YAML reads JSON the same way: a
    character beyond U+FFFF as itself (JSON's surrogate pair escape would be two lone
    surrogates in YAML), a character YAML does not take as it is (a line or paragraph
    separator, which it would read as a line break; a C1 control) as an escape. A line that is
    not one JSON value is refused here, naming it (the YAML reader would run on into the next
    lines, and name the end of the file), as is a key given twice (which JSON readers take the
    last of, silently), NaN, Infinity and a number beyond a float (no JSON numbers)."""
    lines = text.split("\n")
    out = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            out.append("")  # (a tab, which YAML refuses there)
            continue
        try:
            value = _json_value(line)
        except strict_json.StrictJsonError as exc:
            raise BatchError(f"{source}:{number}: {exc}") from None
        except (ValueError, RecursionError) as exc:  # (RecursionError: nested too deep)
            if _one_object(text):
                raise BatchError(
                    f"{source}:1: one JSON object over several lines; a JSON route file is "
                    "a list of flight plans ([{...}, ...]) or JSON Lines (one plan a line)"
                ) from None
            why = (
                f"{exc.msg} at column {exc.colno}"
                if isinstance(exc, json.JSONDecodeError)
                else "nested too deep"
            )
            raise BatchError(
                f"{source}:{number}: not a line of JSON Lines: {why}; give one JSON object, "
                "a flight plan, a line"
            ) from None
        out.append("- " + _yaml_safe(json.dumps(value, ensure_ascii=False)))
    return "\n".join(out)


#: A JSON string's surrogate pair escape (a backslash, ud83d, a backslash, ude00), not one
#: that follows an escaped backslash (an even run of backslashes before it is kept).
_SURROGATE_PAIR = re.compile(
    r"(?<!\\)((?:\\\\)*)" r"\\u(d[89ab][0-9a-f]{2})\\u(d[c-f][0-9a-f]{2})", re.IGNORECASE
)


def json_list_as_yaml(text: str, source: str) -> str:
    """A JSON route file's text as YAML reads JSON the same way, its lines kept: read as JSON
    first (refused, naming the line, when it is not: a key given twice, NaN, Infinity or a
    number beyond a float too), then each tab, JSON's whitespace but not YAML's in a flow,
    a space, each character YAML does not take as it is inside a string (a line or paragraph
    separator, which it reads as a line break; a control) escaped, and each surrogate pair
    escape the character it means. (Outside its strings, valid JSON holds only spaces, tabs
    and line ends; inside them, no raw tab or line end.)"""
    try:
        _json_value(text)
    except strict_json.StrictJsonError as exc:
        line = strict_json.problem_line(text, finite=True)
        raise BatchError(f"{source}:{line}: {exc}" if line else f"{source}: {exc}") from None
    except (ValueError, RecursionError) as exc:
        if isinstance(exc, json.JSONDecodeError):
            where, why = f"{exc.lineno}", f"{exc.msg} at column {exc.colno}"
        else:
            where, why = "1", "nested too deep"
        raise BatchError(f"{source}:{where}: not JSON: {why}") from None
    return _joined_surrogates(_yaml_safe(text.replace("\t", " "), keep="\n\r"))


def _yaml_escape(c: str) -> str:
    return f"\\u{ord(c):04x}" if ord(c) < 0x10000 else f"\\U{ord(c):08x}"


def _joined_surrogates(text: str) -> str:
    """JSON text with each surrogate pair escape as the one character it means, escaped as
    YAML escapes it (the YAML reader would read two lone surrogates)."""
    if "\\u" not in text:
        return text

    def joined(m: re.Match[str]) -> str:
        high, low = int(m[2], 16), int(m[3], 16)
        return f"{m[1]}\\U{0x10000 + ((high - 0xD800) << 10) + (low - 0xDC00):08x}"

    return _SURROGATE_PAIR.sub(joined, text)


def _json_value(text: str) -> Any:
    return strict_json.loads(text, "is no JSON number; give a finite number", finite=True)


def _yaml_safe(text: str, keep: str = "") -> str:
    """JSON text with each character YAML would not read as it is, inside a string, escaped
    (but those of `keep`: a list's line ends)."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() or c in keep else _yaml_escape(c) for c in text)


def _one_object(text: str) -> bool:
    """Whether JSON text is one object (a plan written over several lines)."""
    try:
        return isinstance(json.loads(text), dict)
    except (ValueError, RecursionError):
        return False
