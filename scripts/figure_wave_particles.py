"""Snakemake script: Figs. 7 and 8 from per-run wave files (below and above omega_c)."""

import sys

import xarray as xr

from jns.figures import outputs, plt, save
from jns.figures.wave_plots import particle_figure
from jns.laws import omega_c

sys.stderr = open(snakemake.log[0], "w")
for polarization in ("compression", "shear"):
    paths = list(snakemake.input.get(polarization, []))
    runs = [xr.load_dataset(path) for path in paths]
    labels = [
        f"P = {r.attrs['P_hat_target']:g}, gamma = {r.attrs['gamma_hat']:g}, "
        f"omega = {r.attrs['omega_hat']:.3g} ({r.attrs['omega_hat'] / omega_c(r.attrs['P_hat_target']):.2g} omega_c)"
        for r in runs
    ]
    figure = particle_figure(runs, labels, polarization) if runs else plt.figure()
    save(figure, outputs(snakemake.output, polarization))
