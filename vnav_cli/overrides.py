"""Plan values given on the command line (`--set KEY=VALUE`, `--aircraft`, airports as arguments).

Each value is read by the flight plan's own YAML rules and then checked with the plan, so that a
wrong value reads as it would in a file, the option standing where a file gives `FILE:LINE`:
`--set cruise_mach=1.3: cruise_mach: 1.3 is above the aircraft's MMO 0.82`.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

from vnav_cli.errors import FlightPlanError, one_line
from vnav_cli.safe_yaml import Node, Rules, compose

#: What messages call a flight given wholly on the command line (no plan file).
COMMAND_LINE = "<command line>"
#: The line of the root of a command-line plan; overrides take lines -1, -2, ...: a file's
#: lines start at 1, so that a line says which option a message is about.
ROOT_LINE = 0


@dataclass(frozen=True)
class Override:
    """A plan key's value from the command line, and how messages name where it was given."""

    key: str
    text: str
    label: str


def parse_set(pair: str) -> Override:
    """`--set KEY=VALUE` as an Override; FlightPlanError when it is not KEY=VALUE."""
    key, equals, text = pair.partition("=")
    if not equals or not key.strip():
        raise FlightPlanError(
            one_line(f"--set {pair}: expected KEY=VALUE with a plan key, e.g. cruise_mach=0.79")
        )
    return Override(key.strip(), text, f"--set {pair}")


def _relined(node: Node, line: int) -> Node:
    value = node.value
    if isinstance(value, dict):
        value = {k: _relined(v, line) for k, v in value.items()}
    elif isinstance(value, list):
        value = [_relined(v, line) for v in value]
    return replace(node, value=value, line=line)


#: A `#` at the start of a value or after a space: YAML's comment, which drops the rest.
_COMMENT = re.compile(r"(^|\s)#")


def _value_node(override: Override, line: int, rules: Rules) -> Node:
    """The override's text read as a YAML value (a number, text, list or mapping).

    What YAML would drop or fold without a word is refused: a comment (`--set 'name=Flight
    #12'` named the flight 'Flight'), a line break (folded into a space). A quoted value, a
    list or a mapping is read as YAML reads it."""
    text, key = override.text, override.key
    if "\n" in text or "\r" in text:
        raise FlightPlanError(
            one_line(f"{override.label}: {key}: a line break in a value; give it on one line")
        )
    if not text.lstrip().startswith(("'", '"', "[", "{")) and _COMMENT.search(text):
        form = f"--set '{key}=\"...\"'" if override.label.startswith("--set ") else "quotes"
        raise FlightPlanError(
            one_line(
                f"{override.label}: {key}: a # at the start of a value or after a space starts "
                f"a YAML comment, which would drop the rest of it; quote the value ({form})"
            )
        )
    try:
        node = compose(override.text, override.label, rules)
    except FlightPlanError as exc:
        # The value is one line: the option names the place, not its line 1.
        message = str(exc).removeprefix(f"{one_line(override.label)}:1:")
        raise FlightPlanError(one_line(f"{override.label}:{message}")) from None
    if node is None:
        # (--set KEY= names the form; --weight-kg '' and the like, their own option)
        form = "KEY=VALUE" if override.label.startswith("--set ") else "a value"
        raise FlightPlanError(one_line(f"{override.label}: {override.key}: no value; give {form}"))
    return _relined(node, line)


def apply_overrides(
    root: Node | None, overrides: Sequence[Override], rules: Rules
) -> tuple[Node | None, Mapping[int, str]]:
    """root (a plan file's, or None for none) with the overrides' values in place of its own,
    and the labels of the lines that name options rather than lines of a file."""
    if not overrides:
        return root, {}
    labels: dict[int, str] = {}
    if root is None:
        root = Node({}, ROOT_LINE)
        labels[ROOT_LINE] = COMMAND_LINE
    if not isinstance(root.value, dict):
        return root, labels  # the plan's own check says what is wrong with it
    values = dict(root.value)
    for index, override in enumerate(overrides):
        line = -(index + 1)
        labels[line] = override.label
        values[override.key] = _value_node(override, line, rules)
    return replace(root, value=values), labels
