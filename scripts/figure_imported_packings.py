"""Snakemake script: the imported packings beside jns' own, from the packing summaries and the
modes cubes (jns.figures.imported)."""

import sys

import pandas as pd
import xarray as xr

from jns.figures import outputs, save
from jns.figures.imported import packings_figure

sys.stderr = open(snakemake.log[0], "w")
inputs = snakemake.input
modes = (
    [xr.load_dataset(path) for path in (inputs.modes, inputs.imported_modes)]
    if inputs.imported_modes
    else [None, None]
)
save(
    packings_figure(
        pd.read_csv(inputs.packings),
        pd.read_csv(inputs.imported_packings),
        *modes,
        name=snakemake.params.name,
    ),
    outputs(snakemake.output),
)
