"""The one YAML loader of vnav: plans, route lists, baselines and aircraft.yaml all read through it.

It is PyYAML's safe loader with what could hurt or mislead refused, once for every file kind:

- anchors and aliases (an alias bomb), nesting deeper than 20 levels, and more nodes or longer
  lists than the file kind allows (work bounded before it is done, not after 80 s);
- a key given twice (the last copy would silently win);
- YAML 1.1 number forms that do not mean what they look like: 031000 (octal, 12,800), 0x1F,
  0b101, 1_000, 1:30 (base 60, 90); a number is written in plain decimal (31000, 0.78, 4.5e4),
  in YAML files and CSV cells alike;
- tags other than the plain ones (!!python/..., !!binary, !custom); a value tagged !!str is
  text, as if quoted, and one tagged !!int or !!float meets the plain-decimal rule as an
  untagged number does (`!!int "071000"` is refused, not read as octal).

Every value comes back as a `Node` with its 1-based line and column, so that messages name them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import yaml

from vnav_cli.errors import VnavError, encoding_hint, one_line


@dataclass(frozen=True)
class Node:
    """A YAML value (scalar, list of Node, or dict of str to Node), its 1-based line and column
    (a mapping's value: its key's line, so that a message names the line a reader looks for),
    and the column of its key."""

    value: Any
    line: int
    column: int = 1
    key_column: int = 1


@dataclass(frozen=True)
class Rules:
    """What one kind of file may hold, and how its messages read."""

    error: type[VnavError]
    what: str = "a flight plan"  # anchors are not allowed in <what>
    syntax: str = "malformed YAML"  # the words before a parser's message
    columns: bool = False  # name line:column, not only the line
    max_nodes: int = 20_000
    max_items: int = 1_000  # items of a list below the top level
    max_depth: int = 20
    key_example: str = "cruise_mach"  # a key must be a name such as <key_example>
    too_many: str = ""  # what to do instead, after "more than N values"


_TAG = "tag:yaml.org,2002:"
#: A number in plain decimal: the digits 0-9 (not ４ or ٣, which float() reads), no leading
#: zeros, no underscores, no base 60, no 0x/0o/0b.
_DECIMAL = re.compile(
    r"[-+]?(0|[1-9]\d*)(\.\d*)?([eE][-+]?\d+)?|[-+]?\.\d+([eE][-+]?\d+)?", re.ASCII
)
_INF_NAN = re.compile(r"[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN)")


def decimal(text: str) -> float | None:
    """The number a text writes in plain decimal, else None (not written as a number, or too
    small a number to hold: number_problem says so)."""
    if not _DECIMAL.fullmatch(text):
        return None
    number = float(text)
    if number == 0.0:
        from vnav_cli.strict_json import underflows  # (only a zero needs it)

        if underflows(text):
            return None
    return number


def number_problem(text: str) -> str | None:
    """Why text that YAML 1.1 or Python would read as a number, but not as the plain decimal
    number it seems to be, is refused (031000, 0x1F, 1_000, 1:30, 045000; 1e-400, which would
    read as 0), else None."""
    if _DECIMAL.fullmatch(text):
        return too_small_problem(text)
    if _INF_NAN.fullmatch(text) or not any(map(str.isdigit, text)):
        return None
    meant = _yaml11_value(text)
    if meant is None:
        try:
            float(text)
        except ValueError:
            return None  # text, such as a name: not a number at all
        reading = (
            "digits other than 0-9" if not text.isascii() else "a leading zero or an underscore"
        )
    else:
        reading = f"YAML 1.1 reads it as {meant}"
    example = f", e.g. {meant_plainly}" if (meant_plainly := without_leading_zeros(text)) else ""
    return (
        f"{text[:20]!r} is not a plain decimal number ({reading}); write the number you mean "
        f"in decimal digits without leading zeros{example}"
    )


def too_small_problem(text: str) -> str | None:
    """Why a plain decimal number too small for a float (1e-400, which would read as 0) is
    refused, else None (found by a hostile-input review)."""
    if not _DECIMAL.fullmatch(text) or float(text) != 0.0:
        return None
    from vnav_cli.strict_json import TOO_SMALL, underflows  # (only a zero needs it)

    return f"{text[:20]!r} is {TOO_SMALL}; write the number you mean" if underflows(text) else None


def without_leading_zeros(text: str) -> str | None:
    """The plain decimal form of a number written with leading zeros ('016.0676': '16.0676',
    '-045000': '-45000', '00': '0'), else None."""
    sign = text[0] if text[:1] in ("+", "-") else ""
    rest = text[len(sign) :].lstrip("0")
    if not rest or rest[0] in ".eE":
        rest = "0" + rest
    candidate = sign + rest
    return candidate if candidate != text and _DECIMAL.fullmatch(candidate) else None


def _yaml11_value(text: str) -> str | None:
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None
    return f"{value:g}" if isinstance(value, float) else str(value)


class _RefusedError(Exception):
    def __init__(self, mark: Any, message: str) -> None:
        super().__init__(message)
        self.line, self.column, self.message = mark.line + 1, mark.column + 1, message


class _Loader(yaml.SafeLoader):
    """A safe loader that stops at the first anchor, alias, deep nesting or excess of nodes."""

    rules: Rules

    def __init__(self, text: str, rules: Rules) -> None:
        super().__init__(text)
        self.rules, self.depth, self.nodes = rules, 0, 0
        #: The scalars tagged !!str in the file: text, whatever they look like.
        self.tagged_text: set[int] = set()

    def compose_scalar_node(self, anchor: Any) -> Any:
        explicit = self.peek_event().tag not in (None, "!")
        node = super().compose_scalar_node(anchor)
        if explicit and node.tag == _TAG + "str":
            self.tagged_text.add(id(node))
        return node

    def compose_node(self, parent: Any, index: Any) -> Any:
        event = self.peek_event()
        rules = self.rules
        if isinstance(event, yaml.AliasEvent) or getattr(event, "anchor", None) is not None:
            raise _RefusedError(
                event.start_mark,
                f"YAML anchors and aliases (&name, *name) are not allowed in {rules.what}; "
                "write each value out",
            )
        # Stopped here, with its line, rather than by a slow RecursionError far deeper.
        if self.depth > rules.max_depth:
            raise _RefusedError(event.start_mark, f"{rules.syntax}: nested too deeply")
        self.nodes += 1
        if self.nodes > rules.max_nodes:
            raise _RefusedError(
                event.start_mark,
                f"more than {rules.max_nodes:,} values, the most vnav reads in {rules.what}"
                f"{rules.too_many}",
            )
        if self.depth > 1 and isinstance(index, int) and index >= rules.max_items:
            raise _RefusedError(
                event.start_mark,
                f"a list of more than {rules.max_items:,} items, the most vnav reads in "
                f"{rules.what}",
            )
        self.depth += 1
        try:
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1


def compose(text: str, source: str, rules: Rules) -> Node | None:
    """The document in text as nodes (None when it is empty); rules.error names what is wrong."""
    loader: _Loader | None = None

    def fail(line: int, column: int, message: str) -> VnavError:
        where = f"{source}:{line}:{column}" if rules.columns else f"{source}:{line}"
        return rules.error(one_line(f"{where}: {message}"))

    try:
        loader = _Loader(text, rules)
        root = loader.get_single_node()
        return None if root is None else _build(root, loader, "")
    except _RefusedError as exc:
        raise fail(exc.line, exc.column, exc.message) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line, column = (mark.line + 1, mark.column + 1) if mark is not None else (1, 1)
        what = exc.problem or "cannot parse"
        if exc.context:
            since = f" from line {exc.context_mark.line + 1}" if exc.context_mark else ""
            what = f"{what} ({exc.context}{since})"
        raise fail(line, column, f"{rules.syntax}: {what}") from None
    except yaml.reader.ReaderError as exc:
        line = text.count("\n", 0, exc.position) + 1
        column = exc.position - (text.rfind("\n", 0, exc.position) + 1) + 1
        message = f"{rules.syntax}: character #x{exc.character:04x} is not allowed"
        if exc.character == 0:  # UTF-16 or UTF-32 text without a byte-order mark, most often
            message += encoding_hint(text[:256].encode("utf-8", "replace")) or " (binary data)"
        raise fail(line, column, message) from None
    except yaml.YAMLError as exc:
        raise fail(1, 1, f"{rules.syntax}: {' '.join(str(exc).split())}") from None
    except RecursionError:
        raise fail(1, 1, f"{rules.syntax}: nested too deeply") from None
    finally:
        if loader is not None:
            loader.dispose()


def load(text: str, source: str, rules: Rules) -> Any:
    """The document in text as plain Python values (dict, list, str, float, int, bool, None)."""
    root = compose(text, source, rules)
    return None if root is None else plain(root)


def plain(node: Node) -> Any:
    """The Python value of a node tree (its lines dropped)."""
    value = node.value
    if isinstance(value, dict):
        return {key: plain(child) for key, child in value.items()}
    if isinstance(value, list):
        return [plain(child) for child in value]
    return value


def _build(node: yaml.Node, loader: _Loader, path: str) -> Node:
    line, column = node.start_mark.line + 1, node.start_mark.column + 1
    if isinstance(node, yaml.ScalarNode):
        return Node(_scalar(node, loader, path), line, column)
    if isinstance(node, yaml.SequenceNode) and node.tag == _TAG + "seq":
        # Items of a top-level list (the plans of a route file) name their keys as a plan does.
        paths = [f"{path}[{i}]" if path else "" for i in range(len(node.value))]
        items = [_build(item, loader, at) for item, at in zip(node.value, paths, strict=True)]
        return Node(items, line, column)
    if isinstance(node, yaml.MappingNode) and node.tag == _TAG + "map":
        entries: dict[str, Node] = {}
        key_lines: dict[str, int] = {}
        for key_node, value_node in node.value:
            if not (isinstance(key_node, yaml.ScalarNode) and key_node.tag == _TAG + "str"):
                shown = key_node.value if isinstance(key_node, yaml.ScalarNode) else "?"
                example = loader.rules.key_example
                raise _RefusedError(
                    key_node.start_mark, f"{shown}: a key must be a name such as {example}"
                )
            key = key_node.value
            key_path = f"{path}.{key}" if path else key
            if key in entries:
                raise _RefusedError(
                    key_node.start_mark,
                    f"{key_path}: duplicate key (first given at line {key_lines[key]}); give "
                    "each key once",
                )
            key_lines[key] = key_node.start_mark.line + 1
            child = _build(value_node, loader, key_path)
            # A mapping value is reported at its key's line, where a reader looks for it.
            key_column = key_node.start_mark.column + 1
            entries[key] = Node(child.value, key_lines[key], child.column, key_column)
        return Node(entries, line, column)
    raise _RefusedError(node.start_mark, f"unsupported YAML tag {_short(node.tag)}")


def _scalar(node: yaml.ScalarNode, loader: _Loader, path: str) -> Any:
    tag = node.tag.removeprefix(_TAG)
    text = node.value
    try:
        if id(node) in loader.tagged_text:
            return text  # `!!str 45000` is text, as '45000' is
        if tag in ("int", "float", "str") and node.style is None:
            if _INF_NAN.fullmatch(text):
                return loader.construct_yaml_float(node)  # refused later as not finite
            problem = number_problem(text)
            if problem is not None:
                raise _RefusedError(node.start_mark, f"{path}: {problem}" if path else problem)
            number = decimal(text)
            if number is not None:
                # PyYAML reads 4.5e4 as text and 45000 as an int: both are the numbers written.
                # Only a tag makes an int of a text that is not an integer (`!!int 4.5e4`): that
                # is refused as the quoted form is, the key named.
                if tag != "int":
                    return number
                return _tagged_number(text, tag, node, loader, path)
        if tag == "str":
            return text
        if tag == "timestamp":  # a date is text here (e.g. a name), never a date object
            return text
        if tag == "null":
            return None
        if tag == "bool":
            return loader.construct_yaml_bool(node)
        if tag in ("int", "float"):  # quoted or tagged: !!int "5" and the like
            return _tagged_number(text, tag, node, loader, path)
    except (ValueError, KeyError, IndexError):  # e.g. !!bool maybe, or 5,000 digits
        raise _RefusedError(
            node.start_mark,
            f"malformed YAML: {text[:20]!r}{'...' if len(text) > 20 else ''} is not a valid "
            f"{_short(node.tag)}",
        ) from None
    raise _RefusedError(node.start_mark, f"unsupported YAML tag {_short(node.tag)}")


_INTEGER = re.compile(r"[-+]?(0|[1-9]\d*)", re.ASCII)


def _tagged_number(
    text: str, tag: str, node: yaml.ScalarNode, loader: _Loader, path: str
) -> float | int:
    """A scalar tagged !!int or !!float (`!!int "31000"`): the number it writes in plain
    decimal, by the same rule as an untagged one; YAML 1.1 would read `!!int "071000"` as
    octal (29,184) and `!!int "9:40:00"` in base 60, so such forms are refused here too."""
    if tag == "float" and _INF_NAN.fullmatch(text):
        return float(loader.construct_yaml_float(node))  # refused later as not finite
    number = decimal(text)
    if number is None or (tag == "int" and not _INTEGER.fullmatch(text)):
        problem = number_problem(text) or (
            f"{text[:20]!r} is not a{'n integer' if tag == 'int' else ' number'} in plain "
            "decimal digits"
        )
        raise _RefusedError(node.start_mark, f"{path}: {problem}" if path else problem)
    return int(text) if tag == "int" else number


def _short(tag: str) -> str:
    return tag.replace(_TAG, "!!") if tag.startswith(_TAG) else tag


def record_lines(node: Node, path: str, lines: dict[str, int]) -> None:
    """Record the line of every key path below node ('a.b', 'a[0].c') in lines."""
    if isinstance(node.value, dict):
        for key, child in node.value.items():
            child_path = f"{path}.{key}" if path else key
            lines[child_path] = child.line
            record_lines(child, child_path, lines)
    elif isinstance(node.value, list):
        for index, child in enumerate(node.value):
            lines[f"{path}[{index}]"] = child.line
            record_lines(child, f"{path}[{index}]", lines)
