"""Snakemake script: the attributes of every wave file into results/cubes/waves.nc."""

import sys

from jns.cubes import waves_cube
from jns.errors import JnsError
from jns.io import provenance, reduce_runs, write_dataset

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821

try:
    cube = reduce_runs(snakemake.input, waves_cube, extract=lambda run: dict(run.attrs))  # noqa: F821
except JnsError as err:
    for stream in (sys.stderr, sys.__stderr__):  # the log, and the console
        print(f"jns waves cube: {err}", file=stream)
    sys.exit(1)
cube.attrs = provenance(dict(snakemake.config))  # noqa: F821
cube.attrs["title"] = "jns wave runs: fitted attenuation, wavenumber and speed of every run"
write_dataset(cube, snakemake.output[0])  # noqa: F821
kept = int((cube["filtered"] == "").sum()) if "filtered" in cube else 0
print(f"{len(snakemake.input)} runs, {kept} kept by the quality filters", file=sys.stderr)  # noqa: F821
