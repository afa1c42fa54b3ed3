"""The wave figures (from the waves cube): the solver cross-validation (issue 5)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.ticker import NullFormatter

from jns.figures import plt
from jns.solver_comparison import QUANTITIES
from jns.waves import SOLVER_AGREEMENT

LABELS = {"alpha_hat": r"$\hat\alpha$", "k_hat": r"$\hat k$", "c_hat": r"$\hat c$"}
MARKERS = {"compression": "o", "shear": "^"}


def solver_comparison_figure(table: pd.DataFrame):
    """Top: each quantity from the frequency solver against LAMMPS, with the identity line.
    Bottom: their relative difference against omega / omega_c, with the +-2% band of the
    coherent regime. Filled markers: coherent regime; open: scattering or poor fit."""
    fig, axes = plt.subplots(2, len(QUANTITIES), figsize=(3.4 * len(QUANTITIES), 6.4), layout="constrained",
                             squeeze=False)
    for column, name in enumerate(QUANTITIES):
        top, bottom = axes[0, column], axes[1, column]
        for polarization, marker in MARKERS.items():
            for coherent in (True, False):
                rows = table[(table.polarization == polarization) & ((table.regime == "coherent") == coherent)]
                if rows.empty:
                    continue
                style = dict(marker=marker, ls="none", ms=5, color="C0" if polarization == "compression" else "C3",
                             mfc=None if coherent else "none")
                label = f"{polarization}, {'coherent' if coherent else 'scattering or poor fit'}"
                top.plot(rows[f"{name}_lammps"], rows[f"{name}_frequency"], label=label, **style)
                bottom.plot(rows.omega_over_omega_c, 100 * rows[f"{name}_rel_diff"], **style)
        values = table[[f"{name}_lammps", f"{name}_frequency"]].to_numpy(dtype=float)
        values = values[np.isfinite(values) & (values > 0)]
        if values.size:
            span = np.array([values.min() / 1.5, values.max() * 1.5])
            top.loglog(span, span, "k-", lw=0.7)
        for axis in (top.xaxis, top.yaxis):
            axis.set_minor_formatter(NullFormatter())  # decade labels only: minor ones collide on short spans
        top.set_xlabel(f"{LABELS[name]}, LAMMPS")
        top.set_ylabel(f"{LABELS[name]}, frequency domain")
        bottom.axhspan(-100 * SOLVER_AGREEMENT, 100 * SOLVER_AGREEMENT, color="0.9")
        bottom.axhline(0, color="k", lw=0.7)
        bottom.axvline(1, color="k", ls="--", lw=0.7)
        bottom.set_xscale("log")
        bottom.set_xlabel(r"$\hat\omega / \hat\omega_c$")
        bottom.set_ylabel(f"{LABELS[name]}: frequency / LAMMPS - 1 (%)")
    axes[0, 0].legend(fontsize=7, frameon=False)
    fig.suptitle("wave solvers side by side (grey band: the 2% asked in the coherent regime)", fontsize=10)
    return fig
