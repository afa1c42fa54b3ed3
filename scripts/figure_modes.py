"""Snakemake script: Fig. 3(a) and Fig. 4 from the modes cube."""

import sys

import xarray as xr

from jns.figures import outputs, save
from jns.figures.mode_plots import gamma_panels_figure, spectrum_figure

sys.stderr = open(snakemake.log[0], "w")
cube = xr.load_dataset(snakemake.input.cube)
params = snakemake.params
save(
    spectrum_figure(cube, params.gamma_hat, params.pressures, params.picture),
    outputs(snakemake.output, "spectrum"),
)
save(gamma_panels_figure(cube), outputs(snakemake.output, "gamma_panels"))
