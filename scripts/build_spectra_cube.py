"""Snakemake script: the fitted lines of every spectrum file into results/cubes/spectra.nc."""

import sys

import xarray as xr

from jns.cubes import spectra_cube
from jns.io import write_cube

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
runs = [xr.load_dataset(path) for path in snakemake.input]  # noqa: F821
cube = spectra_cube(runs)
write_cube(cube, snakemake.output[0], dict(snakemake.config), "jns spectra: fitted line centres, widths and attenuations of every spectrum")  # noqa: F821
print(f"{len(runs)} spectra", file=sys.stderr)
