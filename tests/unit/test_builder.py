"""The PDB builder: it reproduces the shipped tables and integrates accurately."""

from __future__ import annotations

import dataclasses
import itertools
from pathlib import Path

import numpy as np
import pytest

from vnav_cli import atmosphere as atm
from vnav_cli.model import builder, physics
from vnav_cli.pdb import load_pdb, read_pdb

pytestmark = pytest.mark.needs_extra("model")


@pytest.fixture(scope="module")
def e190() -> physics.AircraftModel:
    return physics.load_openap_model("E190")


_default_grid = builder.default_grid


def small_grid(model: physics.AircraftModel) -> builder.BuildGrid:
    g = _default_grid(model)
    return dataclasses.replace(
        g,
        ias_kt=(250.0, 290.0),
        mach=(0.72, 0.78),
        weight_kg=g.weight_kg[::3],
        isa_dev_c=(-20.0, 0.0, 20.0),
        band_altitude_ft=(2000.0, 10000.0, 30000.0),
        cruise_altitude_ft=(10000.0, 35000.0),
    )


def test_build_matches_the_shipped_pdb(e190: physics.AircraftModel) -> None:
    """The shipped E190 tables are what the builder makes now (no stale data in pdb/)."""
    grid = small_grid(e190)
    tables, _report = builder.build_tables(e190, grid)
    shipped = load_pdb("E190")
    for name, table in tables.items():
        ref = getattr(shipped, name)
        pts = np.meshgrid(*table.grids, indexing="ij")
        for out in table.outputs:
            got = ref.lookup_array(out, *pts)
            np.testing.assert_allclose(
                got, table.values[out], rtol=1e-5, atol=0.011, err_msg=f"{name}.{out}"
            )


def test_substeps_converged(e190: physics.AircraftModel) -> None:
    """Halving the integration step changes band fuel and distance by under 0.05 %."""
    grid = small_grid(e190)
    report = builder.BuildReport()
    coarse = builder._band_table(e190, "climb_ias", "ias", grid.ias_kt, grid, True, report, 20)
    fine = builder._band_table(e190, "climb_ias", "ias", grid.ias_kt, grid, True, report, 40)
    for out in coarse.outputs:
        np.testing.assert_allclose(coarse.values[out], fine.values[out], rtol=5e-4)


def test_build_writes_a_valid_pdb(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(builder, "default_grid", small_grid)
    steps: list[str] = []
    out, report = builder.build_pdb("E190", tmp_path / "E190", steps.append)
    assert steps[-1] == "writing" and len(steps) == 8
    pdb = read_pdb(out)
    assert pdb.aircraft.name == "E190"
    assert pdb.aircraft.mtow_kg == pytest.approx(50300)
    assert "GPL-3.0" in pdb.aircraft.license
    assert sum(report.cells.values()) > 0


def test_isa_deviation_uses_pressure_altitude(e190: physics.AircraftModel) -> None:
    """Warmer air at the same pressure altitude: higher TAS at the same IAS, so a longer band."""
    cold = builder._band_table(
        e190, "climb_ias", "ias", (250.0, 290.0), small_grid(e190), True, builder.BuildReport()
    )
    d = cold.values["distance_nm"][0, :, :, :]
    assert np.all(np.diff(d, axis=1) > 0)  # axis 1 here is isa_dev_c


def test_unknown_aircraft_is_a_model_error() -> None:
    from vnav_cli.errors import ModelError

    with pytest.raises(ModelError, match="ZZZZ"):
        physics.load_openap_model("ZZZZ")


def test_wave_drag_is_the_korn_and_lock_rise_by_hand(e190: physics.AircraftModel) -> None:
    """C_Dw at M0.80 and C_L 0.5 for the E190's wing (sweep 23 deg, t/c 0.12), worked by hand:
    M_dd = 0.95 / cos 23 - 0.12 / cos^2 23 - 0.5 / (10 cos^3 23) = 1.032042 - 0.141621
    - 0.064105 = 0.826316; M_cr = M_dd - (0.1 / 80)^(1/3) = 0.826316 - 0.107722 = 0.718594;
    C_Dw = 20 x (0.80 - 0.718594)^4 = 20 x 0.081406^4 = 0.00087832."""
    assert (e190.wing_sweep_deg, e190.wing_tc) == (23.0, 0.12)
    assert physics.wave_drag_coefficient(e190, 0.80, 0.5) == pytest.approx(0.00087832, rel=1e-4)
    assert physics.wave_drag_coefficient(e190, 0.70, 0.5) == 0.0  # below M_cr


def test_drag_is_openaps_with_its_wave_drag(e190: physics.AircraftModel) -> None:
    """vnav's drag equals OpenAP's own `Drag(wave_drag=True).clean` (its implementation of the
    same Gur et al. 2010 model, computed independently) in ISA, from M0.3 to M0.86."""
    import warnings

    from openap import Drag

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "wave drag is experimental"
        openap_drag = Drag("E190", wave_drag=True)
        mach = np.linspace(0.3, 0.86, 29)
        for altitude_ft, mass_kg in ((10000.0, 50000.0), (37000.0, 45000.0), (41000.0, 40000.0)):
            tas_kt = atm.mach_to_tas_kt(mach, altitude_ft, 0.0)
            ours = physics.drag_n(e190, mass_kg, tas_kt, altitude_ft, 0.0)
            theirs = openap_drag.clean(mass_kg, tas_kt, altitude_ft)
            np.testing.assert_allclose(ours, theirs, rtol=2e-3)


def test_the_fuel_per_mile_has_a_minimum_below_mmo() -> None:
    """With the drag rise, the level-flight fuel per nm of a typical cruise is least at a Mach
    below MMO, as airliners' maximum-range cruise is (M0.76-0.80 for the narrow bodies here,
    M0.80-0.82 for the A330), and no longer falls all the way to MMO."""
    for typecode, mass_kg, mrc in (
        ("A320", 65000.0, (0.77, 0.80)),
        ("A333", 200000.0, (0.79, 0.83)),
    ):
        model = physics.load_openap_model(typecode)
        mach = np.round(np.arange(0.70, model.mmo + 1e-9, 0.01), 2)
        tas_kt = atm.mach_to_tas_kt(mach, 37000.0, 0.0)
        kg_per_nm = physics.cruise_fuel_flow_kg_s(model, mass_kg, tas_kt, 37000.0, 0.0) / tas_kt
        best = mach[np.argmin(kg_per_nm)]
        assert mrc[0] <= best <= mrc[1] < model.mmo, typecode


@pytest.mark.parametrize("mmo", [0.62, 0.69, 0.705, 0.725, 0.785, 0.805, 0.82, 0.89])
def test_the_mach_grid_ends_at_mmo(e190: physics.AircraftModel, mmo: float) -> None:
    """Every 0.02 from M0.60, every 0.01 from M0.70, never a node above MMO, and MMO the last
    (an MMO of 0.785 got a node at 0.79, of 0.62 nodes up to 0.68)."""
    machs = builder.default_grid(dataclasses.replace(e190, mmo=mmo)).mach
    assert machs[-1] == mmo and max(machs) == mmo
    assert all(b > a for a, b in itertools.pairwise(machs))
    steps = {round(b - a, 3) for a, b in itertools.pairwise(machs) if b <= 0.70}
    assert steps <= {0.02, 0.01, 0.005}
    above = [round(b - a, 3) for a, b in itertools.pairwise(machs) if a >= 0.70]
    assert all(step <= 0.01 for step in above)


def test_the_wave_drag_takes_the_mach_number_at_the_real_temperature(
    e190: physics.AircraftModel,
) -> None:
    """At ISA+15 a TAS is a lower Mach number than in ISA: the drag rise is the true Mach's
    (the TAS over the speed of sound at ISA + 15 C), not the ISA Mach's."""
    altitude_ft, isa_dev_c, mass_kg = 37000.0, 15.0, 45000.0
    tas_kt = atm.mach_to_tas_kt(0.82, altitude_ft, isa_dev_c)  # M0.82 at ISA+15
    rho = atm.density_kg_m3(altitude_ft, isa_dev_c)
    qs = 0.5 * rho * (tas_kt * atm.KT_M_S) ** 2 * e190.wing_area_m2
    cl = mass_kg * atm.G0_M_S2 / qs
    by_hand = qs * (e190.cd0 + physics.wave_drag_coefficient(e190, 0.82, cl) + e190.k * cl * cl)
    assert physics.drag_n(e190, mass_kg, tas_kt, altitude_ft, isa_dev_c) == pytest.approx(
        by_hand, rel=1e-9
    )
    isa_mach = tas_kt / atm.speed_of_sound_kt(altitude_ft, 0.0)
    assert isa_mach > 0.84  # the ISA Mach of that TAS would have more wave drag
    assert physics.wave_drag_coefficient(e190, isa_mach, cl) > 1.5 * (
        physics.wave_drag_coefficient(e190, 0.82, cl)
    )
