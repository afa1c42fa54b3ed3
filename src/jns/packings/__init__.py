"""Jammed disk packings: their static physics and their generation (FIRE in LAMMPS, Newton)."""
