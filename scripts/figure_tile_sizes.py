"""Snakemake script: alpha against omega / omega_c for each tile size, Bragg frequencies marked."""

import sys

import xarray as xr

from jns.figures import outputs, save
from jns.figures.waves import tile_size_figure
from jns.wave_analysis import kept_runs

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
params = snakemake.params  # noqa: F821
runs = kept_runs(xr.load_dataset(snakemake.input.cube), params.solver)  # noqa: F821
save(tile_size_figure(runs, params.p_hat, params.gamma_hat), outputs(snakemake.output))  # noqa: F821
