"""Snakemake script: Fig. 3(b-e), single modes drawn on their packings."""

import sys

import xarray as xr

from jns.figures import outputs, save
from jns.figures.mode_plots import PICTURES, choose_mode, mode_pictures_figure

sys.stderr = open(snakemake.log[0], "w")
inputs = snakemake.input
runs = {
    "high": (xr.load_dataset(inputs.high_packing), xr.load_dataset(inputs.high_modes)),
    "low": (xr.load_dataset(inputs.low_packing), xr.load_dataset(inputs.low_modes)),
}
panels = []
for letter, which, kind, name in PICTURES:
    packing, modes = runs[which]
    index = choose_mode(modes, kind, modes.attrs["P_hat_target"])
    panels.append((f"({letter}) {name}", packing, modes, index))
save(mode_pictures_figure(panels), outputs(snakemake.output))
