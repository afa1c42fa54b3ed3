"""Snakemake script: Fig. 3(a) and Fig. 4 from the modes cube."""

import sys

import xarray as xr

from jns.figures import outputs, save
from jns.figures.modes import gamma_panels_figure, spectrum_figure

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
cube = xr.load_dataset(snakemake.input.cube)  # noqa: F821
params = snakemake.params  # noqa: F821
save(spectrum_figure(cube, params.gamma_hat, params.pressures), outputs(snakemake.output, "spectrum"))  # noqa: F821
save(gamma_panels_figure(cube), outputs(snakemake.output, "gamma_panels"))  # noqa: F821
