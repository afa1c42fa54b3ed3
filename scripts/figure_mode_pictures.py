"""Snakemake script: Fig. 3(b-e), single modes drawn on their packings."""

import sys

import xarray as xr

from jns.figures import outputs, save
from jns.figures.modes import choose_mode, mode_pictures_figure

sys.stderr = open(snakemake.log[0], "w")
inputs = snakemake.input
high = (xr.load_dataset(inputs.high_packing), xr.load_dataset(inputs.high_modes))
low = (xr.load_dataset(inputs.low_packing), xr.load_dataset(inputs.low_modes))
panels = []
for label, (packing, modes), kind in (
    ("(b) plane-wave-like", high, "lowest"),
    ("(c) near the transition", low, "transition"),
    ("(d) scattering", low, "scattering"),
    ("(e) plane-wave-like", low, "lowest"),
):
    panels.append((label, packing, modes, choose_mode(modes, kind, modes.attrs["P_hat_target"])))
save(mode_pictures_figure(panels), outputs(snakemake.output))
