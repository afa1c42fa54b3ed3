"""alpha_hat against gamma_hat below omega_c (compression, P_hat = 0.02, N = 100 tiles,
frequency domain), on the --tiles auto channel and on one twice as long: the ratio per doubling
of gamma_hat is 2 where alpha is linear in gamma."""

from jns.packings.generator import generate_packing
from jns.waves.run import estimate_waves, plan_for_wave, run_wave

P_HAT = 0.02
tile = generate_packing(100, P_HAT, 1)
for ratio in (0.5, 0.25):
    omega_hat = ratio * P_HAT**0.5
    previous = None
    for gamma_hat in (0.0125, 0.025, 0.05, 0.1, 0.2):
        tiles, _ = plan_for_wave(
            tile, estimate_waves(tile, ("compression",), gamma_hat, omega_hat)["compression"]
        )
        alphas = [
            run_wave(tile, "compression", gamma_hat, omega_hat, tiles=t, solver="frequency").attrs[
                "alpha_hat"
            ]
            for t in (tiles, 2 * tiles)
        ]
        doubling = f"  x{alphas[0] / previous:.3f} per doubling" if previous else ""
        print(
            f"omega/omega_c {ratio}  gamma_hat {gamma_hat:<7g} alpha {alphas[0]:.5f} ({tiles} tiles), "
            f"{alphas[1]:.5f} ({2 * tiles} tiles){doubling}"
        )
        previous = alphas[0]
