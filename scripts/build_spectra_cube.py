"""Snakemake script: the fitted lines of every spectrum file into results/cubes/spectra.nc."""

import sys

from jns.analysis.cubes import spectra_cube
from jns.io.reduction import cube_from_runs

sys.stderr = open(snakemake.log[0], "w")
cube_from_runs(
    snakemake.input,
    spectra_cube,
    snakemake.output[0],
    dict(snakemake.config),
    "jns spectra: fitted line centres, widths and attenuations of every spectrum"
    + (" of the imported packings" if snakemake.params.get("packings") == "imported" else ""),
    "spectra cube",
)
print(f"{len(snakemake.input)} spectra", file=sys.stderr)
