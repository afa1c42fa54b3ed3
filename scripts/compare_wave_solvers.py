"""Snakemake script: the LAMMPS / frequency-domain cross-validation table and figure, from the
waves cube."""

import sys

from jns.analysis.cubes import open_waves
from jns.analysis.solvers import COHERENT_R2, SOLVER_AGREEMENT, compare_solvers
from jns.analysis.tables import write_table
from jns.figures import outputs, save
from jns.figures.wave_plots import solver_comparison_figure

sys.stderr = open(snakemake.log[0], "w")
table = compare_solvers(open_waves(snakemake.input.cube))
notes = (
    f"rel_diff = frequency / lammps - 1. Coherent: omega_hat < omega_c = P_hat^(1/2) and every R^2 of both "
    f"solvers above {COHERENT_R2}; there the solvers must agree within {SOLVER_AGREEMENT:.0%} (verdict agree). "
    "Elsewhere the differences are reported (see the README, 'Two wave solvers')."
)
write_table(
    table,
    snakemake.output.markdown,
    snakemake.output.csv,
    title="Wave solvers: LAMMPS against the frequency domain",
    notes=notes,
)
save(solver_comparison_figure(table), outputs(snakemake.output, "figure"))
counts = table.verdict.value_counts().to_dict()
print(f"{len(table)} runs compared: {counts}", file=sys.stderr)
