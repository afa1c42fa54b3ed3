"""Snakemake script: results/claims.{md,csv}, the paper's claims beside jns' measurements."""

import sys

import pandas as pd
import xarray as xr

from jns.claims import claims_table
from jns.tables import write_table

sys.stderr = open(snakemake.log[0], "w")  # noqa: F821
inputs = snakemake.input  # noqa: F821
table = claims_table(xr.load_dataset(inputs.waves), xr.load_dataset(inputs.modes), pd.read_csv(inputs.packings),
                     snakemake.params.solver, dict(snakemake.params.tile_sizes))  # noqa: F821
notes = ("Measured from results/cubes/waves.nc (solver: " + snakemake.params.solver + "), results/cubes/modes.nc and "  # noqa: F821
         "results/packings/summary.csv; uncertainty: one standard error where a fit gives one. Verdicts: see "
         "jns.claims (within 2 standard errors or 10%: reproduced; within 25%: partly; bounds must hold by 2 standard "
         "errors).")
write_table(table, snakemake.output.markdown, snakemake.output.csv, title="Claims of the paper, measured by jns",  # noqa: F821
            notes=notes)
print(table.verdict.value_counts().to_dict(), file=sys.stderr)
