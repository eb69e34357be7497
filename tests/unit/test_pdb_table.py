"""Multilinear interpolation of PDB tables: properties (Hypothesis) and the range errors."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from tests.pdbfactory import TINY_GRIDS, make_table, tiny_value
from vnav_cli.errors import PdbError, PdbRangeError
from vnav_cli.pdb import TABLE_SPECS, Table

# No deadline: a table is built per example, and first calls can be slow on a loaded machine.
properties = settings(max_examples=60, deadline=None)


@st.composite
def grids(draw: st.DrawFn, min_axes: int = 1, max_axes: int = 5) -> tuple[np.ndarray, ...]:
    """Strictly increasing grids of 2 to 4 well-separated values per axis."""
    n_axes = draw(st.integers(min_axes, max_axes))
    out = []
    for _ in range(n_axes):
        start = draw(st.floats(-1e4, 1e4))
        steps = draw(st.lists(st.floats(0.01, 1e3), min_size=1, max_size=3))
        out.append(start + np.cumsum([0.0, *steps]))
    return tuple(out)


@st.composite
def tables(draw: st.DrawFn, min_axes: int = 1, max_axes: int = 5) -> Table:
    """A table of random values on a random grid, with two outputs."""
    g = draw(grids(min_axes, max_axes))
    shape = tuple(len(x) for x in g)
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    values = {"a": rng.uniform(-1e3, 1e3, shape), "b": rng.uniform(0, 10, shape)}
    axes = tuple(f"x{k}" for k in range(len(g)))
    return Table("t", axes, g, ("a", "b"), values)


@st.composite
def table_and_point(draw: st.DrawFn, min_axes: int = 1, max_axes: int = 5) -> tuple[Table, list]:
    """A table and a point inside its grid (the grid nodes and bounds included)."""
    table = draw(tables(min_axes, max_axes))
    point = []
    for g in table.grids:
        node = st.sampled_from([float(v) for v in g])
        point.append(draw(st.one_of(node, st.floats(float(g[0]), float(g[-1])))))
    return table, point


def cell_of(table: Table, point: list[float]) -> tuple[int, ...]:
    """Index of the lower corner of the cell that holds the point."""
    return tuple(
        min(int(np.searchsorted(g, x, side="right")) - 1, g.size - 2)
        for g, x in zip(table.grids, point, strict=True)
    )


@properties
@given(tables())
def test_equals_table_values_at_nodes(table: Table) -> None:
    for idx in itertools.islice(itertools.product(*(range(g.size) for g in table.grids)), 50):
        point = [float(g[i]) for g, i in zip(table.grids, idx, strict=True)]
        assert table.lookup("a", *point) == table.values["a"][idx]
        assert table.lookup_all(*point) == (table.values["a"][idx], table.values["b"][idx])


@properties
@given(table_and_point())
def test_lies_within_the_corner_values_of_the_cell(tp: tuple[Table, list]) -> None:
    table, point = tp
    low = cell_of(table, point)
    corners = table.values["a"][tuple(slice(i, i + 2) for i in low)]
    value = table.lookup("a", *point)
    slack = 1e-9 * max(1.0, float(np.abs(corners).max()))
    assert corners.min() - slack <= value <= corners.max() + slack


@properties
@given(table_and_point(), st.integers(0, 4), st.floats(-100, 100), st.floats(-100, 100))
def test_exactly_linear_along_an_axis(
    tp: tuple[Table, list], k: int, intercept: float, slope: float
) -> None:
    table, point = tp
    assume(k < len(table.axes))
    x = np.meshgrid(*table.grids, indexing="ij")[k]
    linear = Table("lin", table.axes, table.grids, ("y",), {"y": intercept + slope * x})
    expected = intercept + slope * point[k]
    scale = abs(intercept) + abs(slope) * max(abs(float(g)) for g in table.grids[k][[0, -1]])
    assert linear.lookup("y", *point) == pytest.approx(expected, rel=1e-12, abs=1e-12 * scale)


@properties
@given(table_and_point(), st.integers(0, 4), st.floats(0, 1), st.floats(0, 1))
def test_linear_along_an_axis_within_a_cell(
    tp: tuple[Table, list], k: int, s0: float, s: float
) -> None:
    table, point = tp
    assume(k < len(table.axes))
    g = table.grids[k]
    i = cell_of(table, point)[k]
    lo, hi = float(g[i]), float(g[i + 1])

    def at(x: float) -> float:
        return table.lookup("a", *point[:k], x, *point[k + 1 :])

    x0 = lo + s0 * (hi - lo)
    x = x0 + s * (hi - x0)
    expected = (1 - s) * at(x0) + s * at(hi)
    scale = float(np.abs(table.values["a"]).max())
    assert at(x) == pytest.approx(expected, rel=1e-9, abs=1e-9 * scale)


@properties
@given(grids(2, 2), st.lists(st.floats(-10, 10), min_size=4, max_size=4), st.data())
def test_multilinear_function_is_reproduced_everywhere(
    g: tuple[np.ndarray, ...], coef: list[float], data: st.DataObject
) -> None:
    a, b, c, d = coef

    def f(x: float | np.ndarray, y: float | np.ndarray) -> float | np.ndarray:
        return a + b * x + c * y + d * x * y

    table = Table("bilinear", ("x", "y"), g, ("z",), {"z": f(*np.meshgrid(*g, indexing="ij"))})
    x = data.draw(st.floats(float(g[0][0]), float(g[0][-1])))
    y = data.draw(st.floats(float(g[1][0]), float(g[1][-1])))
    # Rounding is relative to the size of the table's values, not to that of f(x, y).
    scale = float(np.abs(table.values["z"]).max())
    assert table.lookup("z", x, y) == pytest.approx(f(x, y), rel=1e-12, abs=1e-12 * scale)


def test_tiny_pdb_tables_reproduce_their_formulas_between_nodes() -> None:
    rng = np.random.default_rng(3)
    for name in TABLE_SPECS:
        for with_isa in (False, True):
            table = make_table(name, with_isa)
            for _ in range(20):
                point = {a: rng.uniform(*table.bounds(a)) for a in table.axes}
                got = table.lookup_all(*point.values())
                expected = [tiny_value(o, point) for o in table.outputs]
                assert got == pytest.approx(expected, rel=1e-12)


@properties
@given(tables(), st.integers(0, 2**32 - 1))
def test_scalar_path_equals_array_path(table: Table, seed: int) -> None:
    rng = np.random.default_rng(seed)
    # Nodes and bounds as well as random points: the edges are where two paths could disagree.
    n = 25 + 2 * max(g.size for g in table.grids)
    points = [
        np.concatenate([g, g[::-1], rng.uniform(g[0], g[-1], n - 2 * g.size)]) for g in table.grids
    ]
    array_a, array_b = table.lookup_all_array(*points)
    np.testing.assert_array_equal(table.lookup_array("a", *points), array_a)
    # Both paths do the same arithmetic in the same order, so they agree to the last bit.
    for i in range(n):
        point = [float(p[i]) for p in points]
        assert table.lookup("a", *point) == array_a[i]
        assert table.lookup("b", *point) == array_b[i]
        # every output at once (the engine's lookups of a flight alone), and a batch of one
        assert table.lookup_all(*point) == (array_a[i], array_b[i])
        alone, outside = table.lookup_each(*(np.array([x]) for x in point))
        assert outside is None
        assert (alone[0][0], alone[1][0]) == (array_a[i], array_b[i])


def test_array_path_broadcasts() -> None:
    table = make_table("cruise_mach")
    mach = np.array([0.70, 0.74, 0.78])[:, None]
    altitude = np.array([2000.0, 2500.0, 5000.0, 4000.0])[None, :]
    got = table.lookup_array("fuel_flow_kg_h", mach, 60000.0, 0.0, altitude)
    assert got.shape == (3, 4)
    for i, j in itertools.product(range(3), range(4)):
        point = (float(mach[i, 0]), 60000.0, 0.0, float(altitude[0, j]))
        assert got[i, j] == pytest.approx(table.lookup("fuel_flow_kg_h", *point), rel=1e-14)
    scalar = table.lookup_array("fuel_flow_kg_h", 0.74, 60000.0, 0.0, 2500.0)
    assert scalar.shape == ()


@properties
@given(table_and_point(2, 4), st.permutations(range(4)))
def test_order_of_axes_is_irrelevant(tp: tuple[Table, list], perm: list[int]) -> None:
    table, point = tp
    order = [k for k in perm if k < len(table.axes)]
    transposed = Table(
        "t",
        tuple(table.axes[k] for k in order),
        tuple(table.grids[k] for k in order),
        table.outputs,
        {o: np.transpose(v, order) for o, v in table.values.items()},
    )
    value = table.lookup("a", *point)
    again = transposed.lookup("a", *(point[k] for k in order))
    assert again == pytest.approx(value, rel=1e-12, abs=1e-9)


# --- out of range --------------------------------------------------------------------------------


def climb_ias() -> Table:
    return make_table("climb_ias")


def test_out_of_range_names_table_axis_value_and_grid() -> None:
    table = climb_ias()
    message = "climb_ias: altitude_ft 45000 is outside the table's grid 2000..5000"
    with pytest.raises(PdbRangeError) as err:
        table.lookup("fuel_kg", 250.0, 60000.0, 0.0, 45000.0)
    assert str(err.value) == message
    with pytest.raises(PdbRangeError) as err:
        table.lookup_all(250.0, 60000.0, 0.0, 45000.0)
    assert str(err.value) == message
    with pytest.raises(PdbRangeError) as err:
        table.lookup_array("fuel_kg", 250.0, 60000.0, 0.0, np.array([3000.0, 45000.0, 9e9]))
    assert str(err.value) == message
    with pytest.raises(PdbRangeError, match=r"^climb_ias: ias_kt 249.5 is outside .* 250..300$"):
        table.lookup_all_array([249.5], 60000.0, 0.0, 3000.0)


def test_out_of_range_is_a_pdb_error() -> None:
    assert issubclass(PdbRangeError, PdbError)


@pytest.mark.parametrize("axis", range(4))
def test_nan_is_out_of_range(axis: int) -> None:
    table = climb_ias()
    point = [280.0, 60000.0, 0.0, 3000.0]
    point[axis] = math.nan
    name = table.axes[axis]
    with pytest.raises(PdbRangeError, match=rf"^climb_ias: {name} nan is outside the table's grid"):
        table.lookup("fuel_kg", *point)
    with pytest.raises(PdbRangeError, match=rf"^climb_ias: {name} nan is outside"):
        table.lookup_array("fuel_kg", *point)


@pytest.mark.parametrize("end", [0, -1])
def test_rounding_beyond_a_bound_is_clamped_but_more_is_an_error(end: int) -> None:
    table = climb_ias()
    grid = TINY_GRIDS["weight_kg"]
    width = grid[-1] - grid[0]
    sign = 1 if end == -1 else -1
    at_bound = table.lookup("fuel_kg", 280.0, grid[end], 0.0, 3000.0)
    nudged = grid[end] + sign * 0.9e-9 * width
    assert table.lookup("fuel_kg", 280.0, nudged, 0.0, 3000.0) == at_bound
    assert table.lookup_array("fuel_kg", 280.0, nudged, 0.0, 3000.0) == at_bound
    beyond = grid[end] + sign * 1e-6 * width
    with pytest.raises(PdbRangeError):
        table.lookup("fuel_kg", 280.0, beyond, 0.0, 3000.0)
    with pytest.raises(PdbRangeError):
        table.lookup_array("fuel_kg", 280.0, beyond, 0.0, 3000.0)


# --- the model ------------------------------------------------------------------------------------


def test_table_specs_follow_the_format() -> None:
    assert list(TABLE_SPECS) == [
        "climb_ias",
        "climb_accel",
        "climb_mach",
        "cruise_mach",
        "descent_mach",
        "descent_decel",
        "descent_ias",
    ]
    speed = ("ias_kt", "weight_kg", "isa_dev_c", "altitude_ft")
    mach = ("mach", "weight_kg", "isa_dev_c", "altitude_ft")
    change = ("weight_kg", "ias_kt", "altitude_ft", "delta_ias_kt")
    band = ("fuel_kg", "distance_nm")
    assert {n: (s.axes, s.optional_axes, s.outputs) for n, s in TABLE_SPECS.items()} == {
        "climb_ias": (speed, (), band),
        "climb_accel": (change, ("isa_dev_c",), (*band, "altitude_gain_ft")),
        "climb_mach": (mach, (), band),
        "cruise_mach": (mach, (), ("fuel_flow_kg_h",)),
        "descent_mach": (mach, (), band),
        "descent_decel": (change, ("isa_dev_c",), (*band, "altitude_loss_ft")),
        "descent_ias": (speed, (), band),
    }


def test_bounds_has_axis_and_shape() -> None:
    table = make_table("climb_accel", with_isa=True)
    assert table.axes[-1] == "isa_dev_c"
    assert table.has_axis("isa_dev_c") and not make_table("climb_accel").has_axis("isa_dev_c")
    assert table.bounds("ias_kt") == (250.0, 300.0)
    assert table.shape == (3, 3, 3, 2, 3)
    with pytest.raises(KeyError, match="no axis 'mach'"):
        table.bounds("mach")


def test_misuse_is_reported() -> None:
    table = climb_ias()
    with pytest.raises(KeyError, match="climb_ias has no output 'fuel_lb'"):
        table.lookup("fuel_lb", 280.0, 60000.0, 0.0, 3000.0)
    with pytest.raises(KeyError, match="no output"):
        table.lookup_array("fuel_lb", 280.0, 60000.0, 0.0, 3000.0)
    with pytest.raises(TypeError, match="3 coordinates"):
        table.lookup("fuel_kg", 280.0, 60000.0, 0.0)
    with pytest.raises(TypeError, match="3 coordinates"):
        table.lookup_array("fuel_kg", 280.0, 60000.0, 0.0)


def test_tables_are_frozen() -> None:
    table = climb_ias()
    with pytest.raises(ValueError, match="read-only"):
        table.values["fuel_kg"][0, 0, 0, 0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        table.grids[0][0] = 1.0
    with pytest.raises(AttributeError):
        table.name = "x"  # type: ignore[misc]


def test_the_callers_arrays_are_left_writable() -> None:
    """The table freezes copies: the caller's arrays stay writable, and its own stay put."""
    grid = np.array([0.0, 1.0])
    values = np.array([1.0, 2.0])
    table = Table("t", ("x",), (grid,), ("y",), {"y": values})
    assert grid.flags.writeable and values.flags.writeable
    grid[0] = -1.0
    values[0] = 0.0
    assert list(grid) == [-1.0, 1.0] and list(values) == [0.0, 2.0]
    assert list(table.grids[0]) == [0.0, 1.0] and list(table.values["y"]) == [1.0, 2.0]
    assert table.lookup("y", 0.0) == 1.0


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"axes": ("weight_kg", "ias_kt", "isa_dev_c", "altitude_ft")}, "are not"),
        ({"outputs": ("distance_nm", "fuel_kg")}, "outputs"),
        ({"grids": None}, "must hold 2 or more increasing"),
        ({"values": "nan"}, "NaN or infinite"),
        ({"values": "shape"}, "has shape"),
    ],
)
def test_inconsistent_tables_are_refused(change: dict, message: str) -> None:
    t = climb_ias()
    fields = {"axes": t.axes, "grids": t.grids, "outputs": t.outputs, "values": dict(t.values)}
    if change.get("grids", 0) is None:
        fields["grids"] = (t.grids[0][::-1], *t.grids[1:])
    elif change.get("values") == "nan":
        v = t.values["fuel_kg"].copy()
        v[1, 1, 1, 1] = np.nan
        fields["values"]["fuel_kg"] = v
    elif change.get("values") == "shape":
        fields["values"]["fuel_kg"] = t.values["fuel_kg"][:2]
    else:
        fields.update(change)
    with pytest.raises(PdbError, match=message):
        Table("climb_ias", **fields)


def test_repr_is_short() -> None:
    assert repr(climb_ias()) == (
        "Table('climb_ias', axes=('ias_kt', 'weight_kg', 'isa_dev_c', 'altitude_ft'), "
        "grid 3x3x3x3, outputs=('fuel_kg', 'distance_nm'))"
    )


def test_lookup_all_masked_equals_the_array_path_and_flags_outside() -> None:
    """The batch path: same values as lookup_all_array, on and off nodes; outside is flagged."""
    from vnav_cli.pdb import load_pdb

    table = load_pdb("E190").climb_ias
    rng = np.random.default_rng(11)
    n = 400
    ias = rng.choice(table.grids[0], n)  # on nodes of this axis: it is skipped, not interpolated
    weight = rng.uniform(table.grids[1][0], table.grids[1][-1], n)
    isa = np.where(rng.random(n) < 0.5, 0.0, rng.uniform(-20, 20, n))
    alt = rng.choice(table.grids[3], n)
    got, outside = table.lookup_all_masked(ias, weight, isa, alt)
    want = table.lookup_all_array(ias, weight, isa, alt)
    assert not outside.any()
    for g, w in zip(got, want, strict=True):
        np.testing.assert_allclose(g, w, rtol=1e-12, atol=1e-12)
    weight[3], isa[5] = 1.0, float("nan")
    _got, outside = table.lookup_all_masked(ias, weight, isa, alt)
    assert list(np.flatnonzero(outside)) == [3, 5]
