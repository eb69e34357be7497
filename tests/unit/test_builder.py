"""The PDB builder: it reproduces the shipped tables and integrates accurately."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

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
