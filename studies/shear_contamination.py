"""Slab means (20 d) of the x and y amplitudes of one shear run of the default workflow, LAMMPS
against the frequency domain, and the coherence |<A e^(i phi)>| / <A> of y: where the drive's
own component stops dominating. Usage: shear_contamination.py [RUN NAME]"""

import sys
from pathlib import Path

import numpy as np
import xarray as xr

from jns.plan import run_path


def path(solver: str) -> Path:
    """The run's file (jns.plan's scheme): N = 400, P_hat = 0.02, gamma_hat = 0.1 at
    0.5 omega_c, seed 1 (in the default config's LAMMPS subset), or the run named on the command line."""
    run = {"solver": solver, "polarization": "shear", "N": 400, "P_hat": 0.02, "seed": 1}
    default = Path(run_path("wave", run | {"gamma_hat": 0.1, "ratio": 0.5}))
    return default.with_name(f"{sys.argv[1]}.nc") if len(sys.argv) > 1 else default


runs = {solver: xr.load_dataset(path(solver)) for solver in ("lammps", "frequency")}
for solver, run in runs.items():
    a = run.attrs
    fitted = run.x0.values[run.in_fit.values == 1]
    print(
        f"{solver:9s} alpha {a['alpha_hat']:.4g} k {a['k_hat']:.4g} R2 {a['r2_amplitude']:.3f}/{a['r2_phase']:.3f} "
        f"fit region to x0 = {fitted.max():.0f}"
    )
x0 = runs["lammps"].x0.values
edges = np.arange(0, x0.max(), 20)
slab = np.digitize(x0, edges)
print("  x0    A_y lammps  A_y freq   A_x lammps  A_x freq   y coherence (lammps)")
for b in range(1, len(edges)):
    m = slab == b
    row = [edges[b - 1]]
    for component in ("y", "x"):
        row += [
            float(np.nanmean(runs[s].amplitude.sel(component=component).values[m]))
            for s in ("lammps", "frequency")
        ]
    z = (runs["lammps"].amplitude * np.exp(1j * runs["lammps"].phase)).sel(component="y").values[m]
    coherence = abs(np.nanmean(z)) / np.nanmean(np.abs(z)) if np.isfinite(z).any() else np.nan
    print(f"{row[0]:5.0f}  {row[1]:.2e}   {row[2]:.2e}   {row[3]:.2e}   {row[4]:.2e}   {coherence:.2f}")
