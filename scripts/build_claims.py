"""Snakemake script: results/claims.md (the paper's claims with their tally, jns' own findings, and
the paper's own inconsistencies: one row per claim, every route side by side) and results/claims.csv
(the same in long form: one row per claim and route)."""

import sys

import pandas as pd
import xarray as xr

from jns.analysis.claims import claims_long, claims_markdown
from jns.analysis.cubes import cube_dim_or_exit, open_waves
from jns.io.outputs import atomic_output

sys.stderr = open(snakemake.log[0], "w")
inputs, params, output = snakemake.input, snakemake.params, snakemake.output
spectra = xr.load_dataset(inputs.spectra[0]) if inputs.spectra else None
imported = open_waves(inputs.imported) if inputs.imported else None
waves, modes = open_waves(inputs.waves), xr.load_dataset(inputs.modes)
cube_dim_or_exit("claims", waves, modes, spectra, imported)  # one study's cubes
long = claims_long(
    waves,
    modes,
    pd.read_csv(inputs.packings),
    list(params.solvers),
    dict(params.tile_sizes),
    dict(params.long_channels),
    spectra,
    dict(params.zero_damping),
    imported,
    params.imported_name,
)
with atomic_output(output.csv) as tmp:
    long.to_csv(tmp, index=False)
with atomic_output(output.markdown) as tmp:
    tmp.write_text(claims_markdown(long))
print(claims_markdown(long).splitlines()[4], file=sys.stderr)  # the tally
