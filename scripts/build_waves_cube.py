"""Snakemake script: the attributes of every wave file into results/cubes/waves.nc."""

import sys

import xarray as xr

from jns.cubes import waves_cube
from jns.io import read_slabs, write_cube

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821


def attributes_and_slabs(path):
    with xr.open_dataset(path) as run:
        return dict(run.attrs), read_slabs(run.load())


runs, slabs = zip(*[attributes_and_slabs(path) for path in snakemake.input]) if snakemake.input else ((), ())  # noqa: F821
cube = waves_cube(list(runs), list(slabs))
write_cube(cube, snakemake.output[0], dict(snakemake.config), "jns wave runs: fitted attenuation, wavenumber and speed of every run")  # noqa: F821
kept = int((cube["filtered"] == "").sum()) if runs else 0
print(f"{len(runs)} runs, {kept} kept by the quality filters", file=sys.stderr)
