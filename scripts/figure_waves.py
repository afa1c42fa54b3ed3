"""Snakemake script: Figs. 5, 6, 9, 10, the sediment picture (by the config's fit) and the
coherent field's conversion and Ioffe-Regel ratios, from the waves cube."""

import sys

from jns.analysis.cubes import open_waves
from jns.analysis.physical import Sediment
from jns.analysis.wave_scaling import kept_runs, pooled_shears, without_dampings
from jns.figures import outputs, save
from jns.figures.wave_plots import (
    attenuation_collapse_figure,
    attenuation_vs_damping_figure,
    coherent_field_figure,
    physical_attenuation_figure,
    wave_speed_figure,
)

sys.stderr = open(snakemake.log[0], "w")
out, params = snakemake.output, snakemake.params
cube = open_waves(snakemake.input.cube)
# the study's grid: not the zero-damping study's runs (claims rows of their own); in 3D both
# shears drawn as one (their statistics pooled)
runs = pooled_shears(without_dampings(kept_runs(cube, params.solver, method=params.fit), params.undamped))
# the paper's method on top of the headline curves, where LAMMPS ran beside the frequency domain
overlay = pooled_shears(kept_runs(cube, "lammps", method=params.fit)) if params.solver != "lammps" else None
save(wave_speed_figure(runs), outputs(out, "speed"))
save(attenuation_vs_damping_figure(runs, params.p_hat, overlay), outputs(out, "damping"))
save(attenuation_collapse_figure(runs, "shear", overlay=overlay), outputs(out, "shear"))
save(
    attenuation_collapse_figure(runs, "compression", pressure_power=0.25, overlay=overlay),
    outputs(out, "compression"),
)
save(physical_attenuation_figure(runs, Sediment()), outputs(out, "sediment"))
coherent = pooled_shears(without_dampings(kept_runs(cube, params.solver, method="coherent"), params.undamped))
save(coherent_field_figure(coherent), outputs(out, "coherent"))
print(f"{len(runs)} kept {params.solver} runs by the {params.fit} fit", file=sys.stderr)
