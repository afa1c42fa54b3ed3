"""Jammed packings of disks or spheres: their static physics and their generation (FIRE in LAMMPS, Newton)."""
