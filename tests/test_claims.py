"""The scaling measurements behind the figures and the claims table, on synthetic cubes with
known laws (so each measurement can be checked against the exponent that made the data)."""

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from jns import wave_analysis as wa
from jns.claims import claims_table, interval_verdict, value_verdict
from jns.cubes import waves_cube

PRESSURES, GAMMAS, RATIOS = (0.1, 0.02, 0.005), (0.01, 0.03, 0.1), (0.3, 0.6, 2.0, 4.0)


def synthetic_runs(a=0.5, b=0.1, g0=0.7, b1_g0=1.5):
    """alpha = gamma omega^2 P^(1/4) (compression) or gamma omega^2 (shear) below omega_c and
    gamma^(a or b) omega above; c^2 rho = G_0 P^(1/2) (shear), 0.34 + (B_1 + G_0) P^(1/2)."""
    rng = np.random.default_rng(0)
    runs = []
    for polarization in ("compression", "shear"):
        for p_hat in PRESSURES:
            modulus = 0.34 + b1_g0 * p_hat**0.5 if polarization == "compression" else g0 * p_hat**0.5
            density = 0.9
            c_hat = np.sqrt(modulus / density)
            for gamma_hat in GAMMAS:
                for ratio in RATIOS:
                    omega_hat = ratio * p_hat**0.5
                    pressure = p_hat**0.25 if polarization == "compression" else 1.0
                    if ratio < 1:
                        alpha = gamma_hat * omega_hat**2 * pressure
                    else:
                        alpha = gamma_hat ** (b if polarization == "compression" else a) * omega_hat * pressure
                    alpha *= np.exp(0.01 * rng.standard_normal())
                    runs.append({"polarization": polarization, "solver": "lammps", "N": 100, "N_tile": 100,
                                 "packing_seed": 1, "P_hat_target": p_hat, "P_hat": p_hat, "gamma_hat": gamma_hat,
                                 "omega_hat": omega_hat, "alpha_hat": alpha, "k_hat": omega_hat / c_hat, "c_hat": c_hat,
                                 "r2_amplitude": 0.99, "r2_phase": 0.99, "n_fit": 100, "tiles": 10,
                                 "transverse_ratio": 0.1 if ratio < 1 else 0.8, "phi": 0.85, "number_density": density})
    return wa.kept_runs(waves_cube(runs))


def test_exponents_and_moduli_of_known_laws_are_recovered():
    runs = synthetic_runs()
    for polarization in ("compression", "shear"):
        assert wa.gamma_exponent(runs, polarization, "below").exponent == pytest.approx(1, abs=0.03)
        assert wa.omega_exponent(runs, polarization, "below").exponent == pytest.approx(2, abs=0.05)
        assert wa.omega_exponent(runs, polarization, "above").exponent == pytest.approx(1, abs=0.05)
    assert wa.gamma_exponent(runs, "shear", "above").exponent == pytest.approx(0.5, abs=0.03)
    assert wa.gamma_exponent(runs, "compression", "above").exponent == pytest.approx(0.1, abs=0.03)
    assert wa.pressure_residual(runs).exponent == pytest.approx(0.25, abs=0.03)
    fit = wa.moduli(runs)
    assert fit["G0"] == pytest.approx(0.7) and fit["B1_plus_G0"] == pytest.approx(1.5)
    assert fit["shear_exponent"].exponent == pytest.approx(0.5)
    assert wa.transverse_ratios(runs, "shear") == (pytest.approx(0.1), pytest.approx(0.8))


def test_claims_table_verdicts_follow_the_measurements():
    runs = synthetic_runs(a=0.5, b=0.1, g0=0.5)
    omega = np.geomspace(0.01, 3, 400)
    modes = xr.Dataset({"omega_hat": ("mode", omega), "beta_hat": ("mode", 0.001 * np.minimum(omega**2, omega / 3))},
                       coords={"P_hat": ("mode", np.full(400, 0.1)), "gamma_hat": ("mode", np.full(400, 0.001)),
                               "N": ("mode", np.full(400, 400)), "seed": ("mode", np.full(400, 1))})
    packings = pd.DataFrame({"P_hat": [0.1, 0.02, 0.005, 0.1], "phi": [0.926, 0.857, 0.844, 0.926]})
    table = claims_table(runs_to_cube(runs), modes, packings,
                         tile_sizes={"N": [100], "P_hat": 0.02, "gamma_hat": 0.01, "seed": 1}).set_index("claim")
    verdict = table.verdict
    assert verdict["shear: exponent of alpha in gamma_hat above omega_c"] == "reproduced"  # a = 0.5 in (1/3, 1)
    assert verdict["shear modulus G_0 / kappa (c^2 phi F = G_0 P^(1/2))"] == "not reproduced"  # 0.5 against 0.723
    assert verdict["(B_1 + G_0) / kappa with B_0 = 0.34 fixed"] == "reproduced"  # 1.5 against 1.55
    assert verdict["compression: exponent of P_hat in alpha / (gamma omega^2) below omega_c"] == "reproduced"
    assert table.loc["modes: exponent of beta/gamma in omega below omega_c", "measured"] == pytest.approx(2, abs=0.01)
    assert (table.verdict != "").all() and len(table) > 25
    # the attenuation exponents twice (no run is near a Bragg condition here: the same values)
    doubled = table.loc["shear: exponent of alpha in gamma_hat above omega_c [Bragg-flagged runs excluded]"]
    assert doubled.measured == table.loc["shear: exponent of alpha in gamma_hat above omega_c", "measured"]
    # one tile size only: nothing to compare
    assert table.loc["tile sizes N = 100 agree (median relative spread of alpha_hat across N)", "verdict"] == "not measured"


def runs_to_cube(runs: pd.DataFrame) -> xr.Dataset:
    records = runs.assign(solver="lammps", packing_seed=runs.seed, P_hat_target=runs.P_hat, N_tile=runs.N)
    return waves_cube(records.to_dict("records"))


def test_verdict_rules():
    assert value_verdict(1.05, np.nan, 1.0) == "reproduced"
    assert value_verdict(1.2, 0.01, 1.0) == "partly"
    assert value_verdict(1.2, 0.15, 1.0) == "inconclusive"
    assert value_verdict(1.1, 0.06, 1.0) == "reproduced"  # 2 sigma = 12%
    assert value_verdict(2.0, 0.1, 1.0) == "not reproduced"
    assert interval_verdict(0.5, 0.05, 1 / 3, 1) == "reproduced"
    assert interval_verdict(0.95, 0.05, 1 / 3, 1) == "partly"
    assert interval_verdict(-0.2, 0.05, 1 / 3, 1) == "not reproduced"
    assert interval_verdict(0.0, 0.3, 1 / 3, 1) == "inconclusive"


def test_tile_size_spread_compares_alpha_across_tile_sizes():
    runs = synthetic_runs()
    other = runs.assign(N=400, alpha_hat=1.2 * runs.alpha_hat)
    spread = wa.tile_size_spread(pd.concat([runs, other]), 0.02, 0.03)
    assert len(spread) == 2 * len(RATIOS) and (spread.sizes == 2).all()
    assert spread.spread.to_numpy() == pytest.approx(0.2 / 1.1)


def test_crossover_is_where_the_two_laws_meet():
    """alpha = gamma omega^2 P^(1/4) below omega_c and gamma^b omega P^(1/4) above (compression)
    meet at omega_x = gamma^(b - 1), within the 1% noise of the synthetic runs."""
    b = 0.1
    crossovers = wa.wave_crossovers(synthetic_runs(b=b))
    compression = crossovers[crossovers.polarization == "compression"]
    assert len(compression) == len(PRESSURES) * len(GAMMAS)
    np.testing.assert_allclose(compression.omega_x, compression.gamma_hat ** (b - 1), rtol=0.02)
    np.testing.assert_allclose(compression.ratio, compression.omega_x / np.sqrt(compression.P_hat))


def test_long_channels_are_compared_with_the_tiles_of_their_width():
    runs = synthetic_runs()
    cube = runs_to_cube(pd.concat([runs, runs.assign(N=400, alpha_hat=1.1 * runs.alpha_hat)]))
    long = runs_to_cube(pd.concat([runs.assign(alpha_hat=0.85 * runs.alpha_hat, aspect=146.0, N=100 * 146),
                                   runs.assign(alpha_hat=0.85 * runs.alpha_hat, aspect=73.0, N=400 * 73)]))
    both = xr.concat([cube, long], dim="channel")
    assert wa.kept_runs(both, channel="long").N.unique().tolist() == [100, 400]
    modes = xr.Dataset({"omega_hat": ("mode", [0.1]), "beta_hat": ("mode", [1e-5])},
                       coords={"P_hat": ("mode", [0.1]), "gamma_hat": ("mode", [0.001]), "N": ("mode", [400]),
                               "seed": ("mode", [1])})
    study = {"N": [100, 400], "P_hat": 0.02, "gamma_hat": 0.03, "seed": 1}
    table = claims_table(both, modes, pd.DataFrame({"P_hat": [0.1], "phi": [0.9]}), tile_sizes=study,
                         long_channels={**study, "length": 1700}).set_index("claim")
    tiled_vs_long = table.loc["tiles of N = 100 against one long packing of the same width (median |alpha_tiled / "
                              "alpha_long - 1|)"]
    assert tiled_vs_long.measured == pytest.approx(1 / 0.85 - 1) and tiled_vs_long.verdict == "partly"
    widths = table.loc["long channels as wide as tiles of N = 100, 400 agree (median relative spread of alpha_hat "
                       "across N) [one long packing each: no tiling]"]
    assert widths.measured == pytest.approx(0.0, abs=1e-12) and widths.verdict == "reproduced"
    # the same laws at every width: the same crossover; tiles of N = 400 attenuate 10% more on both sides
    crossover = table.loc["compression: crossover omega_x / omega_c the same for tile sizes N = 100, 400 (relative "
                          "spread across N)"]
    assert crossover.measured == pytest.approx(0.0, abs=1e-9)


def test_ioffe_regel_frequency_is_interpolated_where_k_over_alpha_falls_to_pi():
    """k / alpha = 10 (omega / omega_c)^-1 crosses pi at omega = (10 / pi) omega_c; a group that
    stays above it reports only the highest frequency still above."""
    p_hat, ratios = 0.01, np.array([0.5, 1.0, 2.0, 4.0])
    rows = [{"polarization": "shear", "N": 400, "seed": 1, "P_hat": p_hat, "gamma_hat": g, "omega_hat": r * 0.1,
             "ioffe_regel": scale / r} for g, scale in ((0.01, 10.0), (0.1, 100.0)) for r in ratios]
    found = wa.ioffe_regel_frequencies(pd.DataFrame(rows)).set_index("gamma_hat")
    assert found.loc[0.01, "ratio"] == pytest.approx(10 / np.pi, rel=1e-9)  # log-log exact for a power law
    assert np.isnan(found.loc[0.1, "ratio"]) and found.loc[0.1, "highest_above"] == 4.0


def test_claims_table_reports_the_wave_claims_by_every_fit():
    runs = synthetic_runs()
    records = runs.assign(solver="lammps", packing_seed=runs.seed, P_hat_target=runs.P_hat, N_tile=runs.N,
                          n_slabs_coherent=10, n_slabs_diffuse=10, alpha_hat_coherent=2 * runs.alpha_hat,
                          k_hat_coherent=runs.k_hat, c_hat_coherent=runs.c_hat, alpha_hat_diffuse=runs.alpha_hat,
                          ioffe_regel=runs.k_hat / (2 * runs.alpha_hat))
    omega = np.geomspace(0.01, 3, 100)
    modes = xr.Dataset({"omega_hat": ("mode", omega), "beta_hat": ("mode", 0.001 * omega**2)},
                       coords={"P_hat": ("mode", np.full(100, 0.1)), "gamma_hat": ("mode", np.full(100, 0.001)),
                               "N": ("mode", np.full(100, 400)), "seed": ("mode", np.full(100, 1))})
    table = claims_table(waves_cube(records.to_dict("records")), modes,
                         pd.DataFrame({"P_hat": [0.1, 0.02], "phi": [0.93, 0.86]})).set_index("claim")
    claim = "shear: exponent of alpha in gamma_hat above omega_c"
    for suffix in ("", " [coherent fit]", " [diffuse fit]"):
        assert table.loc[claim + suffix, "measured"] == pytest.approx(0.5, abs=0.03)  # a factor 2 keeps exponents
    assert "shear modulus G_0 / kappa (c^2 phi F = G_0 P^(1/2)) [diffuse fit]" not in table.index  # no phase
    assert table.loc["shear: Ioffe-Regel frequency omega_IR / omega_c (coherent k / alpha falls to 3.14; median over "
                     "P_hat)", "verdict"] != ""
