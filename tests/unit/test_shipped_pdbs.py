"""Physics sanity of every PDB that ships with vnav (they are data: check them like code)."""

from __future__ import annotations

import numpy as np
import pytest

from vnav_cli.pdb import check_pdb, list_pdbs, load_pdb

SHIPPED = [name for name, _path in list_pdbs()]


def test_the_required_pdbs_ship() -> None:
    assert {"A320", "B738", "A333", "E190"} <= set(SHIPPED)


@pytest.mark.parametrize("name", SHIPPED)
def test_valid(name: str) -> None:
    path = dict(list_pdbs())[name]
    assert check_pdb(path) == []
    ac = load_pdb(name).aircraft
    assert "GPL-3.0" in ac.license and "OpenAP" in ac.source


@pytest.mark.parametrize("name", SHIPPED)
@pytest.mark.parametrize("table", ["climb_ias", "climb_mach"])
def test_more_weight_never_burns_less_in_climb(name: str, table: str) -> None:
    fuel = getattr(load_pdb(name), table).values["fuel_kg"]
    assert np.all(np.diff(fuel, axis=1) >= -1e-9)  # axis 1 is weight_kg


@pytest.mark.parametrize("name", SHIPPED)
def test_cruise_fuel_flow_positive_and_rising_with_weight(name: str) -> None:
    ff = load_pdb(name).cruise_mach.values["fuel_flow_kg_h"]
    assert np.all(ff > 0)
    assert np.all(np.diff(ff, axis=1) >= -1e-9)


@pytest.mark.parametrize("name", SHIPPED)
def test_descent_bands_burn_far_less_than_climb_bands(name: str) -> None:
    p = load_pdb(name)
    for climb, descent in ((p.climb_ias, p.descent_ias), (p.climb_mach, p.descent_mach)):
        # the climb tables have a denser weight grid: compare on the descent table's nodes
        d = descent.values["fuel_kg"]
        c = climb.lookup_array("fuel_kg", *np.meshgrid(*descent.grids, indexing="ij"))
        assert np.all(d > 0) and np.all(c > 0)
        assert np.median(d / c) < 0.25
        assert np.all(d < c)


@pytest.mark.parametrize("name", SHIPPED)
def test_speed_changes(name: str) -> None:
    p = load_pdb(name)
    acc, dec = p.climb_accel, p.descent_decel
    moving = acc.grids[3] > 0  # delta_ias_kt axis
    assert np.all(acc.values["altitude_gain_ft"][:, :, :, moving] > 0)
    assert np.all(dec.values["altitude_loss_ft"][:, :, :, moving] > 0)
    assert np.all(acc.values["fuel_kg"][:, :, :, moving] > dec.values["fuel_kg"].min())
    still = ~moving
    for t in (acc, dec):
        for out in t.outputs:
            assert np.all(t.values[out][:, :, :, still] == 0)
    # a bigger speed change costs more fuel and distance
    for t in (acc, dec):
        assert np.all(np.diff(t.values["fuel_kg"], axis=3) > 0)
        assert np.all(np.diff(t.values["distance_nm"], axis=3) > 0)


@pytest.mark.parametrize("name", SHIPPED)
def test_band_distances_plausible(name: str) -> None:
    """A 1,000 ft band at 250 kt and mid weight near sea level: 1-4 nm climbing, 2-5 descending."""
    p = load_pdb(name)
    ac = p.aircraft
    w = 0.5 * (ac.oew_kg + ac.mtow_kg)
    climb_nm = p.climb_ias.lookup("distance_nm", 250.0, w, 0.0, 3000.0)
    descent_nm = p.descent_ias.lookup("distance_nm", 250.0, w, 0.0, 3000.0)
    assert 0.8 < climb_nm < 4.0
    assert 2.0 < descent_nm < 5.0
