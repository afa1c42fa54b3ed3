"""The scaling measurements behind the figures and the claims table, on synthetic cubes with
known laws (so each measurement can be checked against the exponent that made the data)."""

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from jns.analysis import waves as wa
from jns.analysis.claims import claims_long, glance_table, interval_verdict, summary_line, value_verdict
from jns.analysis.cubes import waves_cube
from jns.paper_claims import CLAIMS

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
                        alpha = (
                            gamma_hat ** (b if polarization == "compression" else a) * omega_hat * pressure
                        )
                    alpha *= np.exp(0.01 * rng.standard_normal())
                    runs.append(
                        {
                            "polarization": polarization,
                            "solver": "lammps",
                            "N": 100,
                            "N_tile": 100,
                            "packing_seed": 1,
                            "P_hat_target": p_hat,
                            "P_hat": p_hat,
                            "gamma_hat": gamma_hat,
                            "omega_hat": omega_hat,
                            "alpha_hat": alpha,
                            "k_hat": omega_hat / c_hat,
                            "c_hat": c_hat,
                            "r2_amplitude": 0.99,
                            "r2_phase": 0.99,
                            "n_fit": 100,
                            "tiles": 10,
                            "transverse_ratio": 0.1 if ratio < 1 else 0.8,
                            "phi": 0.85,
                            "number_density": density,
                        }
                    )
    return wa.kept_runs(waves_cube(runs))


def all_fits(records: pd.DataFrame, coherent_scale: float = 1.0) -> pd.DataFrame:
    """Runs whose coherent and diffuse fits measure what the per-particle one does (alpha scaled
    by ``coherent_scale`` for the coherent fit)."""
    return records.assign(
        n_slabs_coherent=10,
        n_slabs_diffuse=10,
        alpha_hat_coherent=coherent_scale * records.alpha_hat,
        k_hat_coherent=records.k_hat,
        c_hat_coherent=records.c_hat,
        r2_amplitude_coherent=0.99,
        r2_phase_coherent=0.99,
        alpha_hat_diffuse=records.alpha_hat,
        ioffe_regel=records.k_hat / (coherent_scale * records.alpha_hat),
    )


def by_route(long: pd.DataFrame, route: str = "headline") -> pd.DataFrame:
    return long[long.route == route].set_index("id")


def test_exponents_and_moduli_of_known_laws_are_recovered():
    runs = synthetic_runs()
    for polarization in ("compression", "shear"):
        assert wa.gamma_exponent(runs, polarization, "below").exponent == pytest.approx(1, abs=0.03)
        assert wa.omega_exponent(runs, polarization, "below").exponent == pytest.approx(2, abs=0.05)
        assert wa.omega_exponent(runs, polarization, "above").exponent == pytest.approx(1, abs=0.05)
    assert wa.gamma_exponent(runs, "shear", "above").exponent == pytest.approx(0.5, abs=0.03)
    assert wa.gamma_exponent(runs, "compression", "above").exponent == pytest.approx(0.1, abs=0.03)
    assert wa.pressure_residual(runs).exponent == pytest.approx(0.25, abs=0.03)
    # alpha = gamma omega^2 P^(1/4) is alpha = gamma (omega / omega_c)^2 P^(5/4) at fixed omega / omega_c
    assert wa.pressure_residual(runs, frequency="omega_over_omega_c").exponent == pytest.approx(
        1.25, abs=0.03
    )
    fit = wa.moduli(runs)
    assert fit["G0"] == pytest.approx(0.7) and fit["B1_plus_G0"] == pytest.approx(1.5)
    assert fit["shear_exponent"].exponent == pytest.approx(0.5)
    assert wa.transverse_ratios(runs, "shear") == (pytest.approx(0.1), pytest.approx(0.8))


def test_claims_table_verdicts_follow_the_measurements():
    runs = synthetic_runs(a=0.5, b=0.1, g0=0.5)
    omega = np.geomspace(0.01, 3, 400)
    modes = xr.Dataset(
        {"omega_hat": ("mode", omega), "beta_hat": ("mode", 0.001 * np.minimum(omega**2, omega / 3))},
        coords={
            "P_hat": ("mode", np.full(400, 0.1)),
            "gamma_hat": ("mode", np.full(400, 0.001)),
            "N": ("mode", np.full(400, 400)),
            "seed": ("mode", np.full(400, 1)),
        },
    )
    packings = pd.DataFrame({"P_hat": [0.1, 0.02, 0.005, 0.1], "phi": [0.926, 0.857, 0.844, 0.926]})
    long = claims_long(
        runs_to_cube(runs),
        modes,
        packings,
        solvers=["lammps"],
        tile_sizes={"N": [100], "P_hat": 0.02, "gamma_hat": 0.01, "seed": 1},
    )
    table = by_route(long)
    verdict = table.verdict
    assert verdict["shear.alpha_gamma.above"] == "reproduced"  # a = 0.5 in (1/3, 1)
    assert verdict["shear.G0"] == "not reproduced"  # 0.5 against 0.723
    assert verdict["compression.B1_plus_G0"] == "reproduced"  # 1.5 against 1.55
    assert verdict["compression.pressure_residual"] == "reproduced"
    assert table.loc["modes.beta_exponent.below", "value"] == pytest.approx(2, abs=0.01)
    assert (long.verdict != "").all()
    # every claim has a headline measurement, and one row in the table at a glance
    glance = glance_table(long)
    expected = {c.id for c in CLAIMS if c.stage != "spectral"} - {
        "tiling.vs_long"
    }  # no spectra, no long channels
    assert len(glance) == len(glance.id.unique()) == len(expected)
    assert summary_line(long).startswith(f"{len(glance)} claims by the headline measurement: ")
    # the attenuation exponents also without the Bragg-flagged runs (none here: the same values)
    clean = by_route(long, "headline without Bragg-flagged runs")
    assert clean.loc["shear.alpha_gamma.above", "value"] == table.loc["shear.alpha_gamma.above", "value"]
    # the paper's method: the per-particle fits in LAMMPS
    paper = by_route(long, "LAMMPS, paper fit (the paper's method)")
    assert paper.loc["shear.alpha_gamma.above", "value"] == pytest.approx(0.5, abs=0.03)
    # one tile size only: nothing to compare
    assert table.loc["tiling.alpha_spread", "verdict"] == "not measured"


def runs_to_cube(runs: pd.DataFrame) -> xr.Dataset:
    records = runs.assign(solver="lammps", packing_seed=runs.seed, P_hat_target=runs.P_hat, N_tile=runs.N)
    return waves_cube(all_fits(records).to_dict("records"))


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


def test_speed_sensitivity_is_judged_in_the_low_damping_regime():
    """c_hat 2% faster at gamma_hat 0.1 than at 0.01 on every packing below omega_c, and 50%
    faster at gamma_hat 0.25 (outside the paper's low-damping regime, so left out); one cell 30%
    off: the median is 2%, the largest 30%."""
    runs = synthetic_runs()
    runs = pd.concat([runs, runs[runs.gamma_hat == 0.1].assign(gamma_hat=0.25)], ignore_index=True)
    runs["c_hat"] *= np.select([runs.gamma_hat == 0.1, runs.gamma_hat == 0.25], [1.02, 1.5], 1.0)
    below = runs[(runs.polarization == "shear") & (runs.omega_over_omega_c < 1)]
    odd = below.index[(below.gamma_hat == 0.1)][0]
    runs.loc[odd, "c_hat"] *= 1.3 / 1.02
    median, largest, cells = wa.speed_damping_sensitivity(runs, "shear")
    assert cells == len(PRESSURES) * 2  # two frequencies below omega_c per pressure
    assert median == pytest.approx(0.02 / (3.02 / 3), rel=1e-6)
    assert largest == pytest.approx(0.3 / 1.1, rel=1e-6)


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
    long = runs_to_cube(
        pd.concat(
            [
                runs.assign(alpha_hat=0.85 * runs.alpha_hat, aspect=146.0, N=100 * 146),
                runs.assign(alpha_hat=0.85 * runs.alpha_hat, aspect=73.0, N=400 * 73),
            ]
        )
    )
    both = xr.concat([cube, long], dim="channel")
    assert wa.kept_runs(both, channel="long").N.unique().tolist() == [100, 400]
    modes = xr.Dataset(
        {"omega_hat": ("mode", [0.1]), "beta_hat": ("mode", [1e-5])},
        coords={
            "P_hat": ("mode", [0.1]),
            "gamma_hat": ("mode", [0.001]),
            "N": ("mode", [400]),
            "seed": ("mode", [1]),
        },
    )
    study = {"N": [100, 400], "P_hat": 0.02, "gamma_hat": 0.03, "seed": 1}
    long_table = claims_long(
        both,
        modes,
        pd.DataFrame({"P_hat": [0.1], "phi": [0.9]}),
        solvers=["lammps"],
        tile_sizes=study,
        long_channels={**study, "length": 1700},
    )
    table = by_route(long_table)
    # tiles of N = 100 against their long packing: 1 / 0.85 - 1; N = 400: 1.1 / 0.85 - 1, the worst
    assert table.loc["tiling.vs_long", "value"] == pytest.approx(1.1 / 0.85 - 1)
    assert table.loc["tiling.vs_long", "verdict"] == "not reproduced"
    assert f"N = 100: {1 / 0.85 - 1:.3g}" in table.loc["tiling.vs_long", "basis"]
    # the same laws at every tile size: the same crossover; tiles of N = 400 attenuate 10% more on both sides
    assert table.loc["tiling.compression_crossover_spread", "value"] == pytest.approx(0.0, abs=1e-9)


def test_ioffe_regel_frequency_is_interpolated_where_k_over_alpha_falls_to_pi():
    """k / alpha = 10 (omega / omega_c)^-1 crosses pi at omega = (10 / pi) omega_c; a group that
    stays above it reports only the highest frequency still above."""
    p_hat, ratios = 0.01, np.array([0.5, 1.0, 2.0, 4.0])
    rows = [
        {
            "polarization": "shear",
            "N": 400,
            "seed": 1,
            "P_hat": p_hat,
            "gamma_hat": g,
            "omega_hat": r * 0.1,
            "ioffe_regel": scale / r,
        }
        for g, scale in ((0.01, 10.0), (0.1, 100.0))
        for r in ratios
    ]
    found = wa.ioffe_regel_frequencies(pd.DataFrame(rows)).set_index("gamma_hat")
    assert found.loc[0.01, "ratio"] == pytest.approx(10 / np.pi, rel=1e-9)  # log-log exact for a power law
    assert np.isnan(found.loc[0.1, "ratio"]) and found.loc[0.1, "highest_above"] == 4.0


def test_claims_table_reports_the_wave_claims_by_every_fit():
    """The coherent fit attenuates twice as much as the per-particle one here: a factor keeps
    exponents, so every route finds a = 0.5; the diffuse route measures no speed (no phase)."""
    runs = synthetic_runs()
    records = all_fits(
        runs.assign(solver="frequency", packing_seed=runs.seed, P_hat_target=runs.P_hat, N_tile=runs.N),
        coherent_scale=2.0,
    )
    records = pd.concat([records, records.assign(solver="lammps")])
    omega = np.geomspace(0.01, 3, 100)
    modes = xr.Dataset(
        {"omega_hat": ("mode", omega), "beta_hat": ("mode", 0.001 * omega**2)},
        coords={
            "P_hat": ("mode", np.full(100, 0.1)),
            "gamma_hat": ("mode", np.full(100, 0.001)),
            "N": ("mode", np.full(100, 400)),
            "seed": ("mode", np.full(100, 1)),
        },
    )
    long = claims_long(
        waves_cube(records.to_dict("records")),
        modes,
        pd.DataFrame({"P_hat": [0.1, 0.02], "phi": [0.93, 0.86]}),
    )
    shear_a = long[long.id == "shear.alpha_gamma.above"]
    assert set(shear_a.route) == {
        "headline",
        "LAMMPS, paper fit (the paper's method)",
        "frequency, paper fit",
        "LAMMPS, coherent fit",
        "frequency, diffuse fit",
        "headline without Bragg-flagged runs",
    }
    assert shear_a.value.to_numpy() == pytest.approx(0.5, abs=0.03)
    assert not ((long.id == "shear.G0") & (long.fit == "diffuse")).any()
    headline = by_route(long)
    assert (
        headline.loc["shear.ioffe_regel", "fit"] == "coherent"
        and headline.loc["shear.ioffe_regel", "verdict"]
    )
    diffuse = long[long.id == "shear.diffuse_gamma"]
    assert diffuse.fit.unique().tolist() == ["diffuse"]
    glance = glance_table(long).set_index("id")
    assert glance.loc["shear.diffuse_gamma", "headline route"] == "frequency, diffuse fit"


def test_seed_to_seed_scatter_sets_the_uncertainty_of_an_exponent():
    """Two seeds whose gamma exponents above omega_c differ (0.4 and 0.6): the pooled fit
    gives their mean, and its uncertainty is at least the seed-to-seed standard error (0.1)."""
    from jns.analysis.claims import Route, _wave_claims

    runs = pd.concat([synthetic_runs(a=0.4).assign(seed=1), synthetic_runs(a=0.6).assign(seed=2)])
    found = _wave_claims(runs, Route("headline", "lammps", "paper"))["shear.alpha_gamma.above"]
    assert found.value == pytest.approx(0.5, abs=0.02)
    assert found.stderr >= 0.1 - 1e-9 and "2 seeds" in found.basis
