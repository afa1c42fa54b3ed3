"""Snakemake script: S(k, omega) maps, the spectral attenuation beside the driven waves' and the
damping share of the line widths (full and normal dashpots), and the mode-to-wave link table."""

import sys

import xarray as xr

from jns.analysis.cubes import cube_dim_or_exit, open_waves
from jns.analysis.line_widths import damping_split, lines, link_table
from jns.analysis.tables import write_table
from jns.analysis.wave_scaling import kept_runs
from jns.figures import outputs, save
from jns.figures.spectrum_plots import spectral_attenuation_figure, spectrum_map_figure

sys.stderr = open(snakemake.log[0], "w")
inputs, out, params = snakemake.input, snakemake.output, snakemake.params
cube, wave_cube, modes = xr.load_dataset(inputs.cube), open_waves(inputs.waves), xr.load_dataset(inputs.modes)
cube_dim_or_exit("spectra figures", cube, wave_cube, modes)
table = lines(cube)
waves = kept_runs(wave_cube, params.solver, method=params.fit)
link = link_table(waves, table, modes)
split = damping_split(table)
save(spectrum_map_figure([xr.load_dataset(path) for path in inputs.maps]), outputs(out, "map"))
save(spectral_attenuation_figure(table, link, split), outputs(out, "attenuation"))
write_table(
    link,
    out.markdown,
    out.csv,
    title="Attenuation three ways: driven waves, spectral lines, damped modes",
    notes=f"alpha_wave: {params.solver} runs, {params.fit} fit, of channels tiled from the packing of the "
    "spectra (same N, seed, P_hat), runs near a Bragg condition of the tiling left out. alpha_spectral: "
    "beta / v_g of the spectral lines (full dashpots), log-log interpolated at omega. alpha_modes: the median "
    "beta of the packing's damped modes within 10% of omega over the spectral group velocity there "
    "(jns.analysis.line_widths).",
)
print(f"{len(table)} lines, {len(link)} wave cells", file=sys.stderr)
