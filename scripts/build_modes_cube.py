"""Snakemake script: every modes file into results/cubes/modes.nc."""

import sys

import xarray as xr

from jns.cubes import modes_cube
from jns.io import write_cube

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

runs = [xr.load_dataset(path) for path in snakemake.input]  # noqa: F821
cube = modes_cube(runs)
write_cube(cube, snakemake.output[0], dict(snakemake.config), "jns damped modes: every mode of every (packing, gamma_hat) run")  # noqa: F821
print(f"{cube.sizes.get('mode', 0)} modes from {len(runs)} runs", file=sys.stderr)
