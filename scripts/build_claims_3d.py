"""Snakemake script: results/3d/claims_3d.md and .csv, the paper's 2D claims asked again of a
3D study's cubes (jns.analysis.claims.three_d)."""

import sys

import pandas as pd
import xarray as xr

from jns.analysis.claims.three_d import claims_3d, claims_3d_markdown
from jns.analysis.cubes import cube_dim_or_exit, open_waves
from jns.analysis.wave_scaling import kept_runs
from jns.io.outputs import atomic_output

sys.stderr = open(snakemake.log[0], "w")
inputs, params, output = snakemake.input, snakemake.params, snakemake.output
waves, modes = open_waves(inputs.waves), xr.load_dataset(inputs.modes)
spectra = xr.load_dataset(inputs.spectra[0]) if inputs.spectra else None
if cube_dim_or_exit("claims 3D", waves, modes, spectra) != 3:
    for stream in (sys.stderr, sys.__stderr__):  # the log, and the console
        print("jns claims 3D: the 3D claims table reads a 3D study's cubes: these are 2D", file=stream)
    sys.exit(1)
runs = kept_runs(waves, params.solver, method="paper")
long = kept_runs(waves, params.solver, channel="long", method="paper")  # the untiled route, if any
table = claims_3d(
    runs,
    modes,
    pd.read_csv(inputs.packings),
    spectra,
    f"{params.solver}, paper fit",
    long,
    snakemake.config.get("long_channels"),
)
with atomic_output(output.csv) as tmp:
    table.to_csv(tmp, index=False)
with atomic_output(output.markdown) as tmp:
    tmp.write_text(claims_3d_markdown(table))
print(claims_3d_markdown(table).splitlines()[4], file=sys.stderr)  # the tally
