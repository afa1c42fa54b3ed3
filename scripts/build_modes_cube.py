"""Snakemake script: every modes file into results/cubes/modes.nc."""

import sys

from jns.analysis.cubes import modes_cube
from jns.io.reduction import cube_from_runs

sys.stderr = open(snakemake.log[0], "w")
cube = cube_from_runs(
    snakemake.input,
    modes_cube,
    snakemake.output[0],
    dict(snakemake.config),
    "jns damped modes: every mode of every (packing, gamma_hat) run"
    + (" of the imported packings" if snakemake.params.get("packings") == "imported" else ""),
    "modes cube",
)
print(f"{cube.sizes.get('mode', 0)} modes from {len(snakemake.input)} runs", file=sys.stderr)
