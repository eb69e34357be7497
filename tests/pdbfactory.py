"""A tiny synthetic PDB for tests: small grids, outputs from known multilinear formulas."""

from __future__ import annotations

import gzip
import shutil
from pathlib import Path

import numpy as np

from vnav_cli.pdb import TABLE_SPECS, Table, write_pdb

TINY_GRIDS: dict[str, tuple[float, ...]] = {
    "ias_kt": (250.0, 280.0, 300.0),
    "mach": (0.70, 0.78),
    "weight_kg": (50000.0, 60000.0, 70000.0),
    "isa_dev_c": (-10.0, 0.0, 15.0),
    "altitude_ft": (2000.0, 3000.0, 5000.0),
    "delta_ias_kt": (10.0, 30.0),
}

# Per output, a constant and one coefficient per axis: every output is positive on the grid.
_COEFFICIENTS: dict[str, tuple[float, dict[str, float]]] = {
    "fuel_kg": (40.0, {"ias_kt": 0.1, "mach": 50.0, "weight_kg": 0.001, "altitude_ft": -0.002}),
    "distance_nm": (3.0, {"ias_kt": 0.01, "mach": 4.0, "isa_dev_c": 0.02, "delta_ias_kt": 0.1}),
    "fuel_flow_kg_h": (900.0, {"mach": 1000.0, "weight_kg": 0.02, "isa_dev_c": 3.0}),
    "altitude_gain_ft": (100.0, {"delta_ias_kt": 10.0, "altitude_ft": 0.01}),
    "altitude_loss_ft": (150.0, {"delta_ias_kt": 12.0, "weight_kg": 0.001}),
}
# A cross term makes the outputs multilinear rather than linear: still reproduced exactly.
_CROSS = 1e-8

TINY_AIRCRAFT: dict[str, object] = {
    "format": "vnav-pdb/1",
    "name": "TINY",
    "description": "A synthetic aircraft for vnav's tests",
    "source": "tests/pdbfactory.py",
    "license": "MIT",
    "limits": {
        "mtow_kg": 78000,
        "oew_kg": 42600,
        "mlw_kg": 66000,
        "max_altitude_ft": 5000,  # the top of the tiny tables (vnav pdb check)
        "vmo_kt": 350,
        "mmo": 0.82,
    },
    "defaults": {"climb_ias_kt": 280, "cruise_mach": 0.78},
    "build": {"tool": "tests/pdbfactory.py", "bands_ft": 1000},
}


def tiny_value(output: str, coords: dict[str, float]) -> float:
    """The formula a tiny table's output follows at axis values `coords`."""
    const, coef = _COEFFICIENTS[output]
    value = const + sum(c * coords[a] for a, c in coef.items() if a in coords)
    if "weight_kg" in coords and "altitude_ft" in coords:
        value += _CROSS * coords["weight_kg"] * coords["altitude_ft"]
    return value


def make_table(name: str, with_isa: bool = False) -> Table:
    """One tiny table named as a PDB table; with_isa adds the optional isa_dev_c axis."""
    spec = TABLE_SPECS[name]
    axes = spec.axes + (spec.optional_axes if with_isa else ())
    grids = tuple(np.array(TINY_GRIDS[a]) for a in axes)
    mesh = dict(zip(axes, np.meshgrid(*grids, indexing="ij"), strict=True))
    values = {o: np.asarray(tiny_value(o, mesh), dtype=np.float64) for o in spec.outputs}
    return Table(name, axes, grids, spec.outputs, values)


def make_pdb_tables(with_isa: bool = False) -> dict[str, Table]:
    """The seven tiny tables; with_isa gives climb_accel and descent_decel an isa_dev_c axis."""
    return {name: make_table(name, with_isa) for name in TABLE_SPECS}


def write_tiny_pdb(parent: Path, name: str = "TINY", with_isa: bool = False) -> Path:
    """Write the tiny PDB as parent/name and return that folder."""
    folder = parent / name
    write_pdb(folder, {**TINY_AIRCRAFT, "name": name}, make_pdb_tables(with_isa))
    return folder


def plain_copy(source: Path, folder: Path) -> Path:
    """Copy a PDB folder (a shipped one, say) with every table as plain CSV, for tests that edit
    a table's text: the shipped tables are gzip-compressed (name.csv.gz)."""
    folder.mkdir(parents=True, exist_ok=True)
    for file in sorted(source.iterdir()):
        if file.name.endswith(".csv.gz"):
            (folder / file.name[: -len(".gz")]).write_bytes(gzip.decompress(file.read_bytes()))
        elif file.is_file():
            shutil.copy2(file, folder / file.name)
    return folder
