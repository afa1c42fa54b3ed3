"""Snakemake script: results/findings.md, the study's findings in words (jns.analysis.findings), from
results/claims.csv and the waves cube."""

import sys

import pandas as pd

from jns.analysis.cubes import open_waves
from jns.analysis.findings import findings_markdown
from jns.io.outputs import atomic_output

sys.stderr = open(snakemake.log[0], "w")
long = pd.read_csv(snakemake.input.claims, keep_default_na=False, na_values=[""])
text = findings_markdown(long, open_waves(snakemake.input.waves))
with atomic_output(snakemake.output[0]) as tmp:
    tmp.write_text(text)
