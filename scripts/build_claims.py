"""Snakemake script: results/claims.{md,csv}, the paper's claims beside jns' measurements."""

import sys

import pandas as pd
import xarray as xr

from jns.claims import claims_table
from jns.tables import write_table

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
inputs = snakemake.input  # noqa: F821
table = claims_table(xr.load_dataset(inputs.waves), xr.load_dataset(inputs.modes), pd.read_csv(inputs.packings),
                     snakemake.params.solver, dict(snakemake.params.tile_sizes),  # noqa: F821
                     dict(snakemake.params.long_channels))  # noqa: F821
notes = ("Measured from results/cubes/waves.nc (solver: " + snakemake.params.solver + "), results/cubes/modes.nc and "  # noqa: F821
         "results/packings/summary.csv; uncertainty: one standard error where a fit gives one. Verdicts (jns.claims): "
         "a value is reproduced within 10%, or within 2 standard errors when those are under 12.5% of it; inconclusive "
         "when the standard error is too large to tell; partly within 25%; a bound or interval must hold by 2 standard "
         "errors; a small change must stay under the threshold given with its claim.")
write_table(table, snakemake.output.markdown, snakemake.output.csv, title="Claims of the paper, measured by jns",  # noqa: F821
            notes=notes)
print(table.verdict.value_counts().to_dict(), file=sys.stderr)
