"""alpha_hat, R^2 and k_hat L_tile / pi over a fine frequency grid (frequency domain, N = 400
tiles, P_hat = 0.02, gamma_hat = 0.05): where the tiling's Bragg conditions degrade the fits."""

import numpy as np

from jns.packings.generator import generate_packing
from jns.waves.run import run_wave

P_HAT, GAMMA_HAT = 0.02, 0.05
tile = generate_packing(400, P_HAT, 1)
length = float(tile.box[0])
print(f"L_tile {length:.3f}")
for polarization in ("compression", "shear"):
    for ratio in np.geomspace(0.2, 3, 28):
        a = run_wave(tile, polarization, GAMMA_HAT, ratio * P_HAT**0.5, solver="frequency").attrs
        print(
            f"{polarization:11s} omega/omega_c {ratio:5.2f}  kL/pi {a['k_hat'] * length / np.pi:6.3f}  "
            f"alpha {a['alpha_hat']:.4g}  R2 {a['r2_amplitude']:.3f} {a['r2_phase']:.3f}  c {a['c_hat']:.3f}"
        )
