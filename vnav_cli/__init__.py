"""vnav: flight cost of a whole vertical profile from a Performance Database (PDB)."""

__version__ = "0.1.0"
