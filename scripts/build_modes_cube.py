"""Snakemake script: every modes file into results/cubes/modes.nc."""

import sys

from jns.cubes import modes_cube
from jns.errors import JnsError
from jns.io import provenance, reduce_runs, write_dataset

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

try:
    cube = reduce_runs(snakemake.input, modes_cube)  # noqa: F821
except JnsError as err:
    for stream in (sys.stderr, sys.__stderr__):  # the log, and the console
        print(f"jns modes cube: {err}", file=stream)
    sys.exit(1)
cube.attrs = provenance(dict(snakemake.config))  # noqa: F821
cube.attrs["title"] = "jns damped modes: every mode of every (packing, gamma_hat) run"
write_dataset(cube, snakemake.output[0])  # noqa: F821
print(f"{cube.sizes.get('mode', 0)} modes from {len(snakemake.input)} runs", file=sys.stderr)  # noqa: F821
