"""Snakemake script: alpha against omega / omega_c for each tile size and long-channel width,
Bragg frequencies marked, and the same numbers as a table."""

import sys

from jns.analysis.cubes import open_waves
from jns.analysis.tables import write_table
from jns.analysis.wave_scaling import kept_runs, layout_table
from jns.figures import outputs, save
from jns.figures.wave_plots import tile_size_figure

sys.stderr = open(snakemake.log[0], "w")
params = snakemake.params
cube = open_waves(snakemake.input.cube)
tiled, long = kept_runs(cube, params.solver, "tiled"), kept_runs(cube, params.solver, "long")
save(tile_size_figure(tiled, params.p_hat, params.gamma_hat, long), outputs(snakemake.output, "figure"))
table = layout_table(tiled, long, params.p_hat, params.gamma_hat)
write_table(
    table,
    snakemake.output.markdown,
    snakemake.output.csv,
    title=f"alpha_hat of tiled and long channels at P_hat = {params.p_hat:g}, gamma_hat = {params.gamma_hat:g} "
    f"({params.solver})",
    notes="tiles N = n: channels tiled from a square packing of n disks (the paper's); long N = n: one packing "
    "in a long periodic box as wide as that tile, cut to the channel's length (no tiling). NaN: filtered "
    "or not run.",
)
print(f"{len(tiled)} tiled and {len(long)} long kept runs", file=sys.stderr)
