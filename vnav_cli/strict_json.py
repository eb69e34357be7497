"""JSON read strictly, for the files vnav reads as JSON (a baseline, a route file): Python's
reader takes a key given twice in an object (keeping the last, without a word) and NaN,
Infinity and -Infinity (which JSON does not have); here each is refused. Light: json only."""

from __future__ import annotations

import json
import math
import re
from typing import Any

from vnav_cli.outputs import show

#: What a number too small for a float is (it would read as 0): the smallest a float holds is
#: 5e-324 (a subnormal one; 2.2e-308 at full precision).
TOO_SMALL = (
    "smaller than any number vnav can hold (the smallest is about 5e-324) and would read as 0"
)


class StrictJsonError(ValueError):
    """JSON that Python's reader takes but no file of vnav's may hold: its message says what."""


def loads(text: str, constants: str, finite: bool = False) -> Any:
    """json.loads, refusing a key given twice and NaN or Infinity (`constants`: what follows
    the constant's name in the message), and a number smaller than a float holds (1e-400,
    which would read as 0); with `finite`, a number beyond a float (1e999) too.
    StrictJsonError for those; json's own errors (JSONDecodeError, RecursionError) as json
    raises them."""

    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for key, value in items:
            if key in out:
                raise StrictJsonError(f"{show(key)[:200]}: duplicate key; give each key once")
            out[key] = value
        return out

    def constant(name: str) -> float:
        raise StrictJsonError(f"{name} {constants}")

    def number(digits: str) -> float:
        value = float(digits)
        if finite and not math.isfinite(value):
            raise StrictJsonError(f"{digits[:40]} is beyond a float; give a finite number")
        if value == 0.0 and underflows(digits):
            raise StrictJsonError(f"{digits[:40]} is {TOO_SMALL}; give the number you mean")
        return value

    return json.loads(text, object_pairs_hook=pairs, parse_constant=constant, parse_float=number)


def underflows(digits: str) -> bool:
    """Whether a decimal number that reads as 0 was not written as 0 (1e-400): smaller than any
    float, it would be read as 0 without a word (found by a hostile-input review)."""
    mantissa = digits.replace("E", "e").split("e")[0]
    return any(c in "123456789" for c in mantissa)


#: The tokens of JSON text that Python's reader takes (its NaN and Infinity too); compiled
#: when first used (re keeps it), not by every command that imports this module.
_TOKEN = (
    r'"(?:[^"\\]|\\.)*"|[{}\[\]:,]|-?Infinity|NaN|true|false|null'
    r"|-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][-+]?\d+)?|\s+"
)


def problem_line(text: str, finite: bool = False) -> int | None:
    """The line of what `loads` refuses first in JSON text that Python's reader takes (a key
    given twice in one object, NaN or Infinity, a number a float cannot hold; `finite` as
    loads has it), None when none is found: json's hooks see the values, not where they are,
    and a route file or a baseline of thousands of lines should name the line. In loads' order:
    a constant or a number when it is read, a key given twice when its object closes (json
    gives an object's pairs to the hook then; its first duplicate, a review found a line of
    another problem named)."""
    # each open object's keys so far and the line of its first duplicate (None: a list)
    stack: list[tuple[set[str], list[int]] | None] = []
    expect_key = False
    for m in re.finditer(_TOKEN, text):
        token = m.group()
        first = token[0]
        if token.isspace():
            continue
        problem = False
        if first in "{[":
            stack.append((set(), []) if first == "{" else None)
            expect_key = first == "{"
        elif first in "}]":
            closed = stack.pop() if stack else None
            if closed is not None and closed[1]:
                return closed[1][0]
            expect_key = False
        elif first == ":":
            expect_key = False
        elif first == ",":
            expect_key = bool(stack) and stack[-1] is not None
        elif first == '"':
            top = stack[-1] if stack and expect_key else None
            if top is not None:
                keys, duplicates = top
                key = json.loads(token)
                if key in keys and not duplicates:
                    duplicates.append(text.count("\n", 0, m.start()) + 1)
                keys.add(key)
        elif token in ("NaN", "Infinity", "-Infinity"):
            problem = True
        elif (first == "-" or first.isdigit()) and any(c in token for c in ".eE"):
            value = float(token)  # (as json reads a number with a point or an exponent)
            problem = (finite and not math.isfinite(value)) or (value == 0.0 and underflows(token))
        if problem:
            return text.count("\n", 0, m.start()) + 1
    return None
