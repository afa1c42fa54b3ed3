"""Snakemake script: results/claims.md (one row per claim, every route side by side) and
results/claims.csv (the same in long form: one row per claim and route)."""

import sys

import pandas as pd
import xarray as xr

from jns.analysis.claims import claims_long, glance_table, summary_line
from jns.analysis.cubes import open_waves
from jns.io import atomic_output

sys.stderr = open(snakemake.log[0], "w")
inputs, params, output = snakemake.input, snakemake.params, snakemake.output
spectra = xr.load_dataset(inputs.spectra[0]) if inputs.spectra else None
long = claims_long(
    open_waves(inputs.waves),
    xr.load_dataset(inputs.modes),
    pd.read_csv(inputs.packings),
    list(params.solvers),
    dict(params.tile_sizes),
    dict(params.long_channels),
    spectra,
)
table = glance_table(long)
notes = """\
Measured from results/cubes/waves/, results/cubes/modes.nc and results/packings/summary.csv (jns.analysis.claims;
the claims and the paper's values: jns.paper_claims). Each cell: value +- one standard error where a fit gives
one (verdict). The headline is the frequency-domain steady state (LAMMPS where it is the only solver) with the
coherent fit: the slab-mean field where the driven wave dominates, i.e. the wave itself, free of the LAMMPS
start-up transient and of the wave the rough wall converts the drive into. The other columns are the paper's
own method (LAMMPS, per-particle fits), the other fits and solver, and the headline without the runs near a
Bragg condition of their tiling. Verdicts: a value is reproduced within 10%, or within 2 standard errors when
those are under 12.5% of it; inconclusive when the standard error is too large to tell; partly within 25%; a
bound or interval must hold by 2 standard errors; a small change must stay under the threshold given with its
claim; a crossover ratio claimed 1 is reproduced within a factor 2, partly within 4."""
with atomic_output(output.csv) as tmp:
    long.to_csv(tmp, index=False)
text = (
    f"# Claims of the paper, measured by jns\n\n{summary_line(long)}\n\n"
    + table.to_markdown(index=False)
    + f"\n\n{notes}\n"
)
with atomic_output(output.markdown) as tmp:
    tmp.write_text(text)
print(summary_line(long), file=sys.stderr)
