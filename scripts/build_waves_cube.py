"""Snakemake script: the attributes and slab fields of every wave file into results/cubes/waves.nc."""

import sys

from jns.analysis.cubes import waves_cube
from jns.io import cube_from_runs, read_slabs

sys.stderr = open(snakemake.log[0], "w")


def reduce(runs):
    return waves_cube([attrs for attrs, _ in runs], [slabs for _, slabs in runs])


cube = cube_from_runs(
    snakemake.input,
    reduce,
    snakemake.output[0],
    dict(snakemake.config),
    "jns wave runs: fitted attenuation, wavenumber and speed of every run",
    "waves cube",
    extract=lambda run: (dict(run.attrs), read_slabs(run)),
)
kept = int((cube["filtered"] == "").sum()) if "filtered" in cube else 0
print(f"{len(snakemake.input)} runs, {kept} kept by the quality filters", file=sys.stderr)
