"""The one YAML loader (vnav_cli/safe_yaml.py) under every file kind's rules: a tagged number
meets the plain-decimal rule as an untagged one does (plans, --set, baselines, aircraft.yaml
and route lists all read through it)."""

from __future__ import annotations

import pytest

from vnav_cli import baseline
from vnav_cli.batch.routes import BatchError
from vnav_cli.errors import VnavError
from vnav_cli.pdb import aircraft
from vnav_cli.safe_yaml import Rules, load

KINDS = [
    Rules(VnavError),
    baseline._YAML_RULES,
    aircraft._YAML_RULES,
    Rules(BatchError, "a route file"),
]


@pytest.mark.parametrize("rules", KINDS)
@pytest.mark.parametrize(
    "text", ['!!int "0323"', '!!int "5:23"', '!!float "3_23"', '!!int "0o503"', '!!float "0x143"']
)
def test_a_tagged_number_not_in_plain_decimal_is_refused(rules: Rules, text: str) -> None:
    with pytest.raises(VnavError, match=r"f\.yaml:1.*is not a"):
        load(f"fuel_kg: {text}\n", "f.yaml", rules)


@pytest.mark.parametrize("rules", KINDS)
@pytest.mark.parametrize(
    ("text", "value"),
    [('!!int "323"', 323), ('!!float "323"', 323.0), ('!!float "-3.23e2"', -323.0), ("323", 323)],
)
def test_a_tagged_number_in_plain_decimal_is_read(rules: Rules, text: str, value: float) -> None:
    got = load(f"fuel_kg: {text}\n", "f.yaml", rules)["fuel_kg"]
    assert got == value and type(got) is type(value)


@pytest.mark.parametrize("rules", KINDS)
@pytest.mark.parametrize("text", ["!!int 4.5e4", "!!int 31000.0", '!!int "4.5e4"', "!!int 3.1e4"])
def test_an_int_tag_on_a_number_that_is_not_an_integer_names_the_key(
    rules: Rules, text: str
) -> None:
    """Unquoted, `!!int 4.5e4` gave 'malformed YAML: '4.5e4' is not a valid !!int', without the
    key; quoted, the key was named. Both are refused alike."""
    with pytest.raises(
        VnavError, match=r"f\.yaml:1(:10)?: fuel_kg: '.*' is not an integer in plain"
    ):
        load(f"fuel_kg: {text}\n", "f.yaml", rules)


@pytest.mark.parametrize("rules", KINDS)
@pytest.mark.parametrize(("text", "value"), [("!!int 323", 323), ("!!float 4.5e4", 45000.0)])
def test_an_unquoted_tagged_number_in_plain_decimal_is_read(
    rules: Rules, text: str, value: float
) -> None:
    got = load(f"fuel_kg: {text}\n", "f.yaml", rules)["fuel_kg"]
    assert got == value and type(got) is type(value)


@pytest.mark.parametrize("rules", KINDS)
@pytest.mark.parametrize("text", ["1e-400", "-2.5E-330", "0.000001e-320", '!!float "1e-400"'])
def test_a_number_too_small_to_hold_is_refused_not_read_as_0(rules: Rules, text: str) -> None:
    """Found by a hostile-input review: `tolerance_nm: 1e-400` was read as 0 ('0 is below the
    minimum'), `isa_dev_c: 1e-400` as 0 without a word."""
    with pytest.raises(VnavError, match=r"f\.yaml:1.*smaller than any number vnav can hold"):
        load(f"fuel_kg: {text}\n", "f.yaml", rules)


@pytest.mark.parametrize("rules", KINDS)
@pytest.mark.parametrize(("text", "value"), [("0e5", 0.0), ("-0.0e-400", 0.0), ("1e-310", 1e-310)])
def test_zero_written_as_zero_and_a_tiny_number_are_read(
    rules: Rules, text: str, value: float
) -> None:
    assert load(f"fuel_kg: {text}\n", "f.yaml", rules)["fuel_kg"] == value


def test_strict_json_refuses_a_number_too_small_to_hold() -> None:
    from vnav_cli.strict_json import StrictJsonError, loads

    with pytest.raises(StrictJsonError, match="1e-400 is smaller than any number vnav can hold"):
        loads('{"isa_dev_c": 1e-400}', "is not JSON", finite=True)
    assert loads('{"a": 0e-400, "b": 1e-310}', "is not JSON", finite=True) == {
        "a": 0.0,
        "b": 1e-310,
    }


@pytest.mark.parametrize(
    ("text", "line"),
    [
        ('[\n {"a": 1,\n  "b": 2,\n  "a": 3}\n]', 4),
        ('[\n {"a": {"a": 1}},\n {"a": 2, "x": "a"}\n]', None),
        ('[\n {"a": 1},\n {"b": NaN}\n]', 3),
        ('[\n {"name": "NaN \\" Infinity", "x": [1, 2,\n 1e999]}\n]', 3),
        ('[{"a": "b"},\n{"c": 1e-400}]', 2),
        ('[{"a": "b", "c": {"d": 1, "e": [{"d": 2}],\n "d": 3}}]', 2),
        ('{"k": 1, "k2": {"k": 2},\n "\\u006b": 3}', 2),
        # in loads' order (a review found another problem's line named): a number when read, a
        # key given twice when its object closes, an inner object's before the outer one's
        ('[{"o": 1,\n "o": 2,\n "d": 3,\n "i": 1e-400}]', 4),
        ('[{"o": 1,\n "o": 2,\n "w": {"c": 5,\n"c": 6}}]', 4),
    ],
)
def test_strict_json_names_the_line_of_what_it_refuses(text: str, line: int | None) -> None:
    """json's hooks see values, not lines: the line is found by a scan of the tokens (a key
    given twice in one object, NaN or Infinity, a number a float cannot hold)."""
    from vnav_cli.strict_json import StrictJsonError, loads, problem_line

    assert problem_line(text, finite=True) == line
    if line is not None:
        with pytest.raises(StrictJsonError):
            loads(text, "is not JSON", finite=True)
