"""Compression alpha_hat over a fine frequency grid (frequency domain, P_hat = 0.02,
gamma_hat = 0.05) on channels tiled from square packings of N = 100, 400 and 1600 disks and on
channels cut from one long packing as wide as the N = 100 and N = 400 tiles (the default
config's long-channel study; its packings are read from results/packings when the workflow
made them), with each layout's crossover omega_x / omega_c (jns.analysis.wave_scaling.wave_crossovers)."""

from pathlib import Path

import numpy as np
import pandas as pd

from jns.analysis.wave_scaling import wave_crossovers
from jns.io import read_packing
from jns.packings.generator import generate_packing
from jns.plan import long_aspect, packing_path
from jns.waves.run import run_wave

P_HAT, GAMMA_HAT, SEED, LENGTH = 0.02, 0.05, 1, 1700
RATIOS = np.geomspace(0.3, 3, 16)


def packing(n, aspect=1):
    path = Path(packing_path(n, P_HAT, SEED, aspect))
    return (
        read_packing(path)
        if path.exists()
        else generate_packing(n * aspect, P_HAT, SEED, aspect=float(aspect))
    )


layouts = {f"tiles N = {n}": packing(n) for n in (100, 400, 1600)}
layouts.update({f"long N = {n}": packing(n, long_aspect(n, P_HAT, LENGTH)) for n in (100, 400)})
rows = []
for name, source in layouts.items():
    for ratio in RATIOS:
        a = run_wave(source, "compression", GAMMA_HAT, ratio * P_HAT**0.5, solver="frequency").attrs
        rows.append(
            {
                "layout": name,
                "P_hat": P_HAT,
                "omega_hat": a["omega_hat"],
                "omega_over_omega_c": ratio,
                "alpha_hat": a["alpha_hat"],
                "r2_amplitude": a["r2_amplitude"],
                "bragg_index": a["bragg_index"],
            }
        )
table = pd.DataFrame(rows)
pd.set_option("display.width", 200)
print(table.pivot(index="omega_over_omega_c", columns="layout", values="alpha_hat").round(5).to_string())
print(table.pivot(index="omega_over_omega_c", columns="layout", values="bragg_index").round(2).to_string())
print(table.pivot(index="omega_over_omega_c", columns="layout", values="r2_amplitude").round(3).to_string())
crossovers = wave_crossovers(table[table.alpha_hat > 0], by=("layout", "P_hat"))
print(crossovers[["layout", "ratio"]].rename(columns={"ratio": "omega_x / omega_c"}).to_string(index=False))
