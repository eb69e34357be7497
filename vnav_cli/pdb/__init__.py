"""The Performance Database: tables and their interpolation, the folder format, the search path."""

from vnav_cli.pdb.format import (
    AircraftInfo,
    Pdb,
    check_pdb,
    read_aircraft_yaml,
    read_pdb,
    write_pdb,
)
from vnav_cli.pdb.search import find_pdb, list_pdbs, load_pdb
from vnav_cli.pdb.table import TABLE_SPECS, Table

__all__ = [
    "TABLE_SPECS",
    "AircraftInfo",
    "Pdb",
    "Table",
    "check_pdb",
    "find_pdb",
    "list_pdbs",
    "load_pdb",
    "read_aircraft_yaml",
    "read_pdb",
    "write_pdb",
]
