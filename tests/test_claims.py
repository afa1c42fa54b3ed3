"""The scaling measurements behind the figures and the claims table, on synthetic cubes with
known laws (so each measurement can be checked against the exponent that made the data)."""

import numpy as np
import pandas as pd
import pytest
import xarray as xr
from conftest import waves_cube_of

from jns.analysis import wave_scaling as wa
from jns.analysis.claims import claims_long, glance_table, summary_line, verdict
from jns.analysis.claims.verdicts import (
    bound_verdict,
    exceeds_verdict,
    factor_verdict,
    interval_verdict,
    value_verdict,
)
from jns.paper_claims import BY_ID as CLAIMS_BY_ID
from jns.paper_claims import CLAIMS

PRESSURES, GAMMAS, RATIOS = (0.1, 0.02, 0.005), (0.001, 0.01, 0.03, 0.1), (0.15, 0.3, 0.6, 1.5, 2.0, 4.0)


def synthetic_runs(a=0.5, b=0.1, g0=0.7, b1_g0=1.5, q=0.25):
    """Fig. 10's laws: alpha = gamma P^q F(omega / omega_c) (compression; shear: q = 0, the full
    collapse), F = r^2 below omega_c, and gamma^(a or b) P^q (omega / omega_c) above; c^2 rho =
    G_0 P^(1/2) (shear), 0.34 + (B_1 + G_0) P^(1/2) (compression)."""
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
                    pressure = p_hat**q if polarization == "compression" else 1.0
                    if ratio < 1:
                        alpha = gamma_hat * ratio**2 * pressure
                    else:
                        alpha = gamma_hat ** (b if polarization == "compression" else a) * ratio * pressure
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
                            "omega_over_omega_c": ratio,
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
    return wa.kept_runs(waves_cube_of(runs))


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


def one_mode() -> xr.Dataset:
    """A modes cube of one mode (the tests of wave claims need a modes cube, not its claims)."""
    return xr.Dataset(
        {"omega_hat": ("mode", [0.1]), "beta_hat": ("mode", [1e-5])},
        coords={
            "P_hat": ("mode", [0.1]),
            "gamma_hat": ("mode", [0.001]),
            "N": ("mode", [400]),
            "seed": ("mode", [1]),
        },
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
    # Fig. 10's collapse: P^(1/4) at fixed omega / omega_c, so P^(1/4 - 1) at fixed omega
    assert wa.pressure_residual(runs, frequency="omega_over_omega_c").exponent == pytest.approx(
        0.25, abs=0.03
    )
    assert wa.pressure_residual(runs).exponent == pytest.approx(-0.75, abs=0.03)
    assert wa.pressure_residual(runs, "shear", "omega_over_omega_c").exponent == pytest.approx(0, abs=0.03)
    fit = wa.moduli(runs)
    assert fit["G0"] == pytest.approx(0.7) and fit["B1_plus_G0"] == pytest.approx(1.5)
    assert fit["shear_exponent"].exponent == pytest.approx(0.5)
    assert wa.regime_medians(runs, "shear", "transverse_ratio") == (pytest.approx(0.1), pytest.approx(0.8))


def test_moduli_take_speeds_from_coherent_phases_at_three_pressures_or_more():
    runs = synthetic_runs()
    lowest = runs.groupby(["polarization", "P_hat"]).omega_hat.transform("min") == runs.omega_hat
    # a phase fit that failed at the lowest frequency (R^2 0.01, a speed 20 times too high)
    scrambled = runs.assign(
        c_hat=np.where(lowest, 20 * runs.c_hat, runs.c_hat), r2_phase=np.where(lowest, 0.01, runs.r2_phase)
    )
    scrambled["modulus"] = scrambled.c_hat**2 * scrambled.number_density
    fit = wa.moduli(scrambled)
    assert fit["G0"] == pytest.approx(0.7) and fit["shear_exponent"].exponent == pytest.approx(0.5)
    two = sorted(set(runs.P_hat))[:2]
    fit = wa.moduli(runs[runs.P_hat.isin(two)])
    assert np.isnan(fit["G0"]) and np.isnan(fit["shear_exponent"].exponent) and np.isnan(fit["B1_plus_G0"])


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
    # no spectra, no long channels, no zero-damping study
    expected = {c.id for c in CLAIMS if c.stage not in ("spectral", "zero_damping")} - {"tiling.vs_long"}
    assert len(glance) == len(glance.id.unique()) == len(expected)
    # the tally counts the paper's claims only: not jns' findings, not the paper's inconsistencies
    paper = {c.id for c in CLAIMS if c.section == "paper"}
    assert set(glance_table(long, "paper").id) == paper
    assert summary_line(long).startswith(f"{len(paper)} claims of the paper by the headline measurement: ")
    assert table.loc["physical.f_c_hertz", "verdict"] == "reported"
    # Fig. 10's pressure residual reproduced, so the text's reading (one power of P off) is reported
    assert table.loc["compression.pressure_residual_text", "value"] == pytest.approx(-0.75, abs=0.03)
    # the attenuation exponents also without the Bragg-flagged runs (none here: the same values)
    clean = by_route(long, "headline without Bragg-flagged runs")
    assert clean.loc["shear.alpha_gamma.above", "value"] == table.loc["shear.alpha_gamma.above", "value"]
    # the synthetic laws hold on both sides: every new claim of the paper's laws is reproduced
    for claim_id in (
        "shear.pressure_residual",
        "compression.pressure_residual.above",
        "compression.crossover_exponent",
        "shear.crossover_gamma",
        "compression.modulus_exponent",
        "b_minus_a",
        "shear_over_compression.below",
    ):
        assert verdict[claim_id] == "reproduced", claim_id
    # one tile size only: nothing to compare
    assert table.loc["tiling.alpha_spread", "verdict"] == "not measured"


def runs_to_cube(runs: pd.DataFrame) -> xr.Dataset:
    records = runs.assign(solver="lammps", packing_seed=runs.seed, P_hat_target=runs.P_hat, N_tile=runs.N)
    return waves_cube_of(all_fits(records).to_dict("records"))


def test_verdict_rules():
    """Each rule on a measurement built to pass, to fail and to be inconclusive."""
    # a value (an exponent 1/4, reproduced within 0.1, partly within 0.25)
    assert value_verdict(0.3, 0.01, 0.25, 0.1, 0.25) == "reproduced"
    assert value_verdict(0.45, 0.01, 0.25, 0.1, 0.25) == "partly"
    assert value_verdict(0.9, 0.01, 0.25, 0.1, 0.25) == "not reproduced"
    assert value_verdict(0.5, 0.1, 0.25, 0.1, 0.25) == "inconclusive"  # 2 sigma reaches 0.35
    assert value_verdict(0.25, 0.2, 0.25, 0.1, 0.25) == "inconclusive"  # on the value, but too uncertain
    assert value_verdict(1.5, 0.1, 0.25, 0.1, 0.25) == "not reproduced"  # uncertain, and far off
    assert value_verdict(np.nan, 0.1, 0.25, 0.1, 0.25) == "not measured"
    # a bound "b - a <~ 0" (allowance 0.1)
    assert bound_verdict(-0.2, 0.02, 0.0, 0.1) == "reproduced"
    assert bound_verdict(0.05, 0.01, 0.0, 0.1) == "reproduced"  # <~: within the allowance
    assert bound_verdict(0.3, 0.05, 0.0, 0.1) == "not reproduced"
    assert bound_verdict(0.05, 0.1, 0.0, 0.1) == "inconclusive"
    # a lower bound
    assert exceeds_verdict(1.5, 0.1, 1.0) == "reproduced"
    assert exceeds_verdict(0.7, 0.1, 1.0) == "not reproduced"
    assert exceeds_verdict(1.1, 0.1, 1.0) == "inconclusive"
    # an interval
    assert interval_verdict(0.5, 0.05, 0.0, 1) == "reproduced"
    assert interval_verdict(0.95, 0.05, 0.0, 1) == "partly"
    assert interval_verdict(-0.2, 0.05, 0.0, 1) == "not reproduced"
    assert interval_verdict(0.5, 0.3, 0.0, 1) == "inconclusive"
    # about v, within a factor 2 (4: partly)
    assert factor_verdict(14.0, 10.0) == "reproduced"
    assert factor_verdict(3.0, 10.0) == "partly"
    assert factor_verdict(1.5, 10.0) == "not reproduced"
    assert verdict(("reported",), 2868.0, np.nan) == "reported"
    # a contrast across omega_c: the phase R^2 falls (0.9 below, 0.5 above), A_perp / A_par rises
    falling, rising = ("contrast", 0.9, 0.5), ("contrast", 0.3, 0.5)
    assert verdict(falling, 0.2, np.nan, extra=0.97) == "reproduced"
    assert verdict(falling, 0.7, np.nan, extra=0.97) == "partly"
    assert verdict(falling, 0.98, np.nan, extra=0.97) == "not reproduced"
    assert verdict(rising, 0.8, np.nan, extra=0.1) == "reproduced"
    assert verdict(rising, 0.05, np.nan, extra=0.1) == "not reproduced"
    assert verdict(rising, np.nan, np.nan, extra=0.1) == "not measured"
    # every rule of every claim is one the verdict knows, and can reproduce and fail
    for claim in CLAIMS:
        verdict(claim.rule, 1.0, 0.01, 0.1)


def test_rules_of_the_paper_can_pass():
    """No rule of the paper's claims can only fail: the paper's own value passes each one."""
    values = {"value": lambda r: r[1], "interval": lambda r: (r[1] + r[2]) / 2, "bound": lambda r: r[1] - 1}
    values |= {"exceeds": lambda r: r[1] + 1, "small": lambda r: 0.0, "factor": lambda r: r[1]}
    for claim in CLAIMS:
        kind = claim.rule[0]
        if kind in values:
            assert verdict(claim.rule, values[kind](claim.rule), 1e-3) == "reproduced", claim.id


def test_tile_sizes_are_judged_against_the_seed_scatter():
    """Tiles of N = 400 attenuate 20% more than N = 100 on every seed, and seed 2 5% more than
    seed 1 at every N: across N 0.2 / 1.1, across seeds 0.05 / 1.025, judged against the floor
    0.1; at 40% between seeds the same tile-size spread is within the seed scatter."""
    from jns.analysis.claims.measure import _tiling_claims

    runs = synthetic_runs()
    layouts = [
        runs.assign(N=n, seed=seed, alpha_hat=runs.alpha_hat * size * scale)
        for n, size in ((100, 1.0), (400, 1.2))
        for seed, scale in ((1, 1.0), (2, 1.05))
    ]
    at = wa.runs_at(pd.concat(layouts), 0.02, 0.03)
    found = wa.spreads(at.assign(value=at.alpha_hat), ["polarization", "omega_hat"])
    assert found["N"][0] == pytest.approx(0.2 / 1.1) and found["seed"][0] == pytest.approx(0.05 / 1.025)
    study = {"N": [100, 400], "P_hat": 0.02, "gamma_hat": 0.03, "seeds": [1, 2]}
    claims = _tiling_claims(pd.concat(layouts), pd.DataFrame(), study, None)
    assert claims["tiling.alpha_spread"].value == pytest.approx(0.2 / 1.1 / 0.1)
    rule = CLAIMS_BY_ID["tiling.alpha_spread"].rule
    assert verdict(rule, claims["tiling.alpha_spread"].value, np.nan) == "not reproduced"
    # the same laws at every size and seed: the omega exponents agree exactly
    assert claims["tiling.alpha_omega_spread.below"].value == pytest.approx(0.0, abs=0.2)
    wide = [
        frame.assign(alpha_hat=frame.alpha_hat * (1.4 if frame.seed.iloc[0] == 2 else 1)) for frame in layouts
    ]
    claims = _tiling_claims(pd.concat(wide), pd.DataFrame(), study, None)
    assert verdict(rule, claims["tiling.alpha_spread"].value, np.nan) == "reproduced"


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
    below_ratios, n = sum(r < 1 for r in RATIOS), len(GAMMAS)
    assert cells == len(PRESSURES) * below_ratios  # every frequency below omega_c of every pressure
    assert median == pytest.approx(0.02 / ((n - 1 + 1.02) / n), rel=1e-6)
    assert largest == pytest.approx(0.3 / ((n - 1 + 1.3) / n), rel=1e-6)


def bent_runs(p_hats, gammas, omega_x):
    """alpha = gamma omega^2 / omega_x below ``omega_x(p_hat, gamma)`` and gamma omega above it
    (continuous, bending at omega_x), on 13 frequencies from 0.1 to 10 omega_c."""
    rows = []
    for p_hat in p_hats:
        for gamma_hat in gammas:
            bend = omega_x(p_hat, gamma_hat)
            for ratio in np.geomspace(0.1, 10, 13):
                omega_hat = ratio * np.sqrt(p_hat)
                alpha = gamma_hat * (omega_hat**2 / bend if omega_hat < bend else omega_hat)
                rows.append(
                    {
                        "polarization": "compression",
                        "N": 400,
                        "seed": 1,
                        "P_hat": p_hat,
                        "gamma_hat": gamma_hat,
                        "omega_hat": omega_hat,
                        "omega_over_omega_c": ratio,
                        "alpha_hat": alpha,
                    }
                )
    return pd.DataFrame(rows)


def test_crossover_is_where_alpha_bends():
    """A bend at omega_c for every gamma_hat is found there (omega_x / omega_c = 1, no gamma_hat
    dependence, omega_x ~ P^(1/2)); a bend that moves as gamma^(b - 1), as the meeting point of
    A gamma omega^2 and B gamma^b omega does, is found where it is."""
    from jns.analysis.claims.measure import _crossover_claims

    p_hats, gammas = (0.1, 0.01, 0.001), (0.001, 0.01, 0.1)
    fixed = wa.wave_crossovers(bent_runs(p_hats, gammas, lambda p, g: np.sqrt(p)))
    assert len(fixed) == len(p_hats) * len(gammas)
    np.testing.assert_allclose(fixed.ratio, 1.0, rtol=0.03)  # the grid of trial breaks
    np.testing.assert_allclose(fixed.slope_below, 2.0, atol=0.05)
    np.testing.assert_allclose(fixed.slope_above, 1.0, atol=0.05)
    found = _crossover_claims(bent_runs(p_hats, gammas, lambda p, g: np.sqrt(p)), "synthetic")
    assert found["compression.crossover_gamma"].value == pytest.approx(0.0, abs=0.02)
    assert found["compression.crossover_exponent"].value == pytest.approx(0.5, abs=0.02)
    b = 0.9  # a mild move, so the bends stay on the frequency grid
    moving = wa.wave_crossovers(bent_runs(p_hats, gammas, lambda p, g: np.sqrt(p) * (g / 0.01) ** (b - 1)))
    np.testing.assert_allclose(moving.ratio, (moving.gamma_hat / 0.01) ** (b - 1), rtol=0.03)
    found = _crossover_claims(bent_runs(p_hats, gammas, lambda p, g: 0.3 * (g / 0.01) ** -0.5), "synthetic")
    assert found["compression.crossover_gamma"].value == pytest.approx(-0.5, abs=0.02)
    claim = "compression.crossover_gamma"
    assert verdict(CLAIMS_BY_ID[claim].rule, found[claim].value, found[claim].stderr) == "not reproduced"
    # one power law: no bend, so no crossover
    straight = wa.wave_crossovers(bent_runs(p_hats, gammas, lambda p, g: 1e3))
    assert straight.omega_x.isna().all()


def test_matched_ratios_of_polarizations_and_dampings():
    runs = synthetic_runs(a=0.5, b=0.1)
    below = wa.polarization_ratio(wa.regime(runs, "below"))
    assert len(below) == len(PRESSURES) * len(GAMMAS) * sum(r < 1 for r in RATIOS)
    # shear has no P^(1/4): shear / compression = P^(-1/4), within the 1% noise
    np.testing.assert_allclose(below.ratio, below.P_hat**-0.25, rtol=0.05)
    above = wa.damping_ratio(wa.regime(runs, "above"), 100.0)
    assert set(above.gamma_1) == {0.001} and set(above.gamma_2) == {0.1}
    shear = above[above.polarization == "shear"].ratio
    np.testing.assert_allclose(shear, 100**0.5, rtol=0.05)


def test_b_minus_a_is_seed_replicated():
    """Two seeds whose b - a differ (-0.4 and +0.4): the mean is 0, the seed scatter makes the
    claim b <~ a (b - a < 0.1) inconclusive, where one seed alone reproduces it."""
    from jns.analysis.claims import Route
    from jns.analysis.claims.measure import _wave_claims

    route = Route("headline", "lammps", "paper")
    one = _wave_claims(synthetic_runs(a=0.5, b=0.1), route)["b_minus_a"]
    assert one.value == pytest.approx(-0.4, abs=0.02)
    assert verdict(CLAIMS_BY_ID["b_minus_a"].rule, one.value, one.stderr) == "reproduced"
    two = pd.concat(
        [synthetic_runs(a=0.5, b=0.1).assign(seed=1), synthetic_runs(a=0.1, b=0.5).assign(seed=2)]
    )
    found = _wave_claims(two, route)["b_minus_a"]
    assert found.value == pytest.approx(0.0, abs=0.02) and found.stderr >= 0.4 - 1e-6
    assert verdict(CLAIMS_BY_ID["b_minus_a"].rule, found.value, found.stderr) == "inconclusive"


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
    modes = one_mode()
    study = {"N": [100, 400], "P_hat": 0.02, "gamma_hat": 0.03, "seeds": [1]}
    long_table = claims_long(
        both,
        modes,
        pd.DataFrame({"P_hat": [0.1], "phi": [0.9]}),
        solvers=["lammps"],
        tile_sizes=study,
        long_channels={**study, "length": 1700, "P_hat": [0.02], "gamma_hat": [0.03]},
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
        waves_cube_of(records.to_dict("records")),
        modes,
        pd.DataFrame({"P_hat": [0.1, 0.02], "phi": [0.93, 0.86]}),
    )
    shear_a = long[long.id == "shear.alpha_gamma.above"]
    # the paper's claim by the routes of its own quantity only (the per-particle fit)
    assert set(shear_a.route) == {
        "headline",
        "LAMMPS, paper fit (the paper's method)",
        "headline without Bragg-flagged runs",
        "headline, every gamma_hat and omega_hat",
    }
    assert set(shear_a.fit) == {"paper"} and (shear_a.section == "paper").all()
    assert shear_a.value.to_numpy() == pytest.approx(0.5, abs=0.03)
    # the coherent and diffuse fields: jns' twins of the claim
    coherent = long[long.id == "coherent.shear.alpha_gamma.above"]
    assert set(coherent.route) == {"frequency, coherent fit", "LAMMPS, coherent fit"}
    assert (coherent.section == "jns").all() and coherent.value.to_numpy() == pytest.approx(0.5, abs=0.03)
    assert set(long[long.id == "diffuse.shear.alpha_gamma.above"].route) == {"frequency, diffuse fit"}
    assert not (long.id == "diffuse.shear.G0").any()  # the diffuse field has no phase, so no speed
    headline = by_route(long, "frequency, coherent fit")
    assert (
        headline.loc["shear.ioffe_regel", "section"] == "jns" and headline.loc["shear.ioffe_regel", "verdict"]
    )
    diffuse = long[long.id == "shear.diffuse_gamma"]
    assert diffuse.fit.unique().tolist() == ["diffuse"]
    glance = glance_table(long).set_index("id")
    assert glance.loc["shear.diffuse_gamma", "headline route"] == "frequency, diffuse fit"
    assert glance.loc["shear.alpha_gamma.above", "headline route"] == "frequency, paper fit"


def test_seed_to_seed_scatter_sets_the_uncertainty_of_an_exponent():
    """Two seeds whose gamma exponents above omega_c differ (0.4 and 0.6): the pooled fit
    gives their mean, and its uncertainty is at least the seed-to-seed standard error (0.1)."""
    from jns.analysis.claims import Route
    from jns.analysis.claims.measure import _wave_claims

    runs = pd.concat([synthetic_runs(a=0.4).assign(seed=1), synthetic_runs(a=0.6).assign(seed=2)])
    found = _wave_claims(runs, Route("headline", "lammps", "paper"))["shear.alpha_gamma.above"]
    assert found.value == pytest.approx(0.5, abs=0.02)
    assert found.stderr >= 0.1 - 1e-9 and "2 seeds" in found.basis


def mode_table(p_hats, beta_over_gamma, participation):
    """Modes of each P_hat at gamma_hat = 0.001 on omega_hat in (0.01, 3): beta / gamma and the
    participation ratio as functions of (omega_hat, P_hat)."""
    omega = np.geomspace(0.01, 3, 300)
    p_hat = np.repeat(p_hats, omega.size)
    omega = np.tile(omega, len(p_hats))
    return xr.Dataset(
        {
            "omega_hat": ("mode", omega),
            "beta_hat": ("mode", 0.001 * beta_over_gamma(omega, p_hat)),
            "participation_ratio": ("mode", participation(omega, p_hat)),
        },
        coords={
            "P_hat": ("mode", p_hat),
            "gamma_hat": ("mode", np.full(omega.size, 0.001)),
            "N": ("mode", np.full(omega.size, 400)),
            "seed": ("mode", np.full(omega.size, 1)),
        },
    )


def test_modes_above_omega_c_collapse_and_localize():
    """beta / gamma = omega^(1/3) above omega_c at every P_hat: no spread between pressures; 30%
    more at the higher P_hat: a spread of 0.3 / 1.15. Participation 0.6 below omega_c, 0.2 above."""
    from jns.analysis import mode_scaling as ma

    same = mode_table(
        [0.1, 0.01],
        lambda w, p: np.where(w < np.sqrt(p), w**2 / np.sqrt(p) ** (5 / 3), w ** (1 / 3)),
        lambda w, p: np.where(w < np.sqrt(p), 0.6, 0.2),
    )
    spread, bins = ma.pressure_collapse(same)
    assert spread == pytest.approx(0.0, abs=1e-12) and bins > 5
    assert ma.median_by_band(same, "participation_ratio") == (pytest.approx(0.6), pytest.approx(0.2))
    apart = mode_table(
        [0.1, 0.01],
        lambda w, p: np.where(w < np.sqrt(p), w**2, w ** (1 / 3)) * np.where(p > 0.05, 1.3, 1.0),
        lambda w, p: np.full(w.size, 0.5),
    )
    assert ma.pressure_collapse(apart)[0] == pytest.approx(0.3 / 1.15)
    # two sizes, the second 30% above the first at every frequency: a spread of 0.3 / 1.15 across N
    sizes = xr.concat([same, same.assign(beta_hat=1.3 * same.beta_hat, N=same.N * 0 + 1600)], dim="mode")
    assert ma.size_agreement(sizes) == (
        pytest.approx(0.3 / 1.15),
        ma.binned_spread(sizes, "N", ("P_hat",))[1],
    )
    assert ma.size_agreement(same)[1] == 0  # one size: nothing to compare
    # beta / gamma 30% up at gamma_hat = 0.25: distorted beyond the low-damping regime
    damped = xr.concat(
        [same, same.assign(beta_hat=1.3 * 250 * same.beta_hat, gamma_hat=same.gamma_hat * 0 + 0.25)],
        dim="mode",
    )
    assert ma.mode_damping_change(damped, 0.25) == pytest.approx(0.3)
    assert ma.mode_damping_independence(damped) == pytest.approx(0.3)  # the two smallest: 0.001 and 0.25
    found = claims_long(xr.Dataset(), same, pd.DataFrame({"P_hat": [], "phi": []}), solvers=["frequency"])
    found = found.set_index("id")
    assert found.loc["modes.pressure_collapse", "verdict"] == "reproduced"
    assert found.loc["modes.participation", "value"] == pytest.approx(3.0)
    assert found.loc["modes.participation", "verdict"] == "reproduced"


def test_zero_damping_separates_scattering_from_the_tiling_and_stays_out_of_the_headline():
    """Without damping, tiles keep a tenth of their attenuation above omega_c and the untiled
    channel all of it; below omega_c neither keeps any (alpha ~ gamma). The gamma_hat = 0 runs
    never enter the paper's fits: the headline's gamma exponent is the grid's."""
    runs = synthetic_runs(a=0.5, b=0.1)
    smallest = runs[runs.gamma_hat == 0.001]

    def undamped(share_above: float) -> pd.DataFrame:
        share = np.where(smallest.omega_over_omega_c > 1, share_above, 1e-3)
        return smallest.assign(gamma_hat=0.0, alpha_hat=smallest.alpha_hat * share)

    tiled = runs_to_cube(pd.concat([runs, undamped(0.1)]))
    long = runs_to_cube(pd.concat([runs, undamped(1.0)]).assign(aspect=80.0, N=400 * 80))
    cube = xr.concat([tiled, long], dim="channel", join="outer")
    modes = xr.Dataset(
        {"omega_hat": ("mode", [0.1]), "beta_hat": ("mode", [1e-5])},
        coords={
            name: ("mode", [value])
            for name, value in (("P_hat", 0.1), ("gamma_hat", 0.001), ("N", 400), ("seed", 1))
        },
    )
    found = claims_long(
        cube,
        modes,
        pd.DataFrame({"P_hat": [0.1], "phi": [0.9]}),
        solvers=["lammps"],
        zero_damping={"gamma_hat": [0.0], "P_hat": list(PRESSURES), "seeds": [1]},
    )
    top = by_route(found)
    assert top.loc["zero_damping.tiled.above", "value"] == pytest.approx(0.1)
    assert top.loc["zero_damping.untiled.above", "value"] == pytest.approx(1.0)
    assert top.loc["zero_damping.untiled.above", "verdict"] == "reproduced"
    assert top.loc["zero_damping.tiled.below", "value"] == pytest.approx(1e-3)
    assert top.loc["shear.alpha_gamma.above", "value"] == pytest.approx(0.5, abs=0.03)
    # the untiled route measures the paper's claims on the long packings, beside the headline
    untiled = by_route(found, "untiled (one long packing)")
    assert untiled.loc["shear.alpha_gamma.above", "value"] == pytest.approx(0.5, abs=0.03)
    assert (untiled.section != "jns").all()


def test_the_modes_of_two_sizes_are_compared_in_the_claims_table():
    from jns.analysis import mode_scaling as ma

    one = mode_table([0.01], lambda w, p: w**2, lambda w, p: np.full(w.size, 0.5))
    two = xr.concat([one, one.assign(beta_hat=1.2 * one.beta_hat, N=one.N * 0 + 1600)], dim="mode")
    found = claims_long(xr.Dataset(), two, pd.DataFrame({"P_hat": [], "phi": []}), solvers=["frequency"])
    row = found.set_index("id").loc["modes.size_agreement"]
    assert row.value == pytest.approx(ma.size_agreement(two)[0]) == pytest.approx(0.2 / 1.1)
    assert row.verdict == "reproduced" and "N = 400, 1600" in row.basis


def test_speed_across_omega_c_compares_the_typical_speeds_of_both_sides():
    """c_hat 10% higher above omega_c on every packing and damping, one run above wildly off (a
    phase fit lost to scattering): the median change is 0.1, not the outlier's."""
    runs = synthetic_runs()
    runs["c_hat"] *= np.where(runs.omega_over_omega_c > 1, 1.1, 1.0)
    above = runs.index[(runs.polarization == "shear") & (runs.omega_over_omega_c > 1)]
    runs.loc[above[0], "c_hat"] *= 30
    median, largest, cells = wa.speed_frequency_change(runs, "shear")
    assert cells == len(PRESSURES) * len(GAMMAS)
    assert median == pytest.approx(0.1) and largest == pytest.approx(0.1)  # a median per side


def test_the_imported_packings_are_a_route_of_the_headline_rules_beside_jns_packings():
    """Imported packings' cube, other laws (a = 0.7): the route "the paper's packings" measures
    the headline's wave claims on it, a column beside the headline's, which stays jns' own."""
    runs = synthetic_runs(a=0.5)
    mine = synthetic_runs(a=0.7)
    # the authors' tiles: measured pressures, one per file, seed 1; frequency domain like the headline
    imported = runs_to_cube(
        mine.assign(P_hat=mine.P_hat * 1.2, omega_hat=mine.omega_hat * 1.2**0.5)
    ).assign_coords(solver=["frequency"])
    modes = one_mode()
    packings = pd.DataFrame({"P_hat": [0.1], "phi": [0.9]})
    cube = runs_to_cube(runs).assign_coords(solver=["frequency"])
    name = "the paper's packings"
    long = claims_long(cube, modes, packings, ["frequency"], imported=imported, imported_name=name)
    headline, theirs = by_route(long), by_route(long, name)
    assert headline.loc["shear.alpha_gamma.above", "value"] == pytest.approx(0.5, abs=0.03)
    assert theirs.loc["shear.alpha_gamma.above", "value"] == pytest.approx(0.7, abs=0.03)
    assert name in theirs.loc["shear.alpha_gamma.above", "basis"]
    # the paper's wave claims only, by the headline's rules: no packing, mode, tiling or coherent rows
    assert set(theirs.index) <= {c.id for c in CLAIMS if c.stage == "waves" and c.section != "jns"}
    assert set(theirs.solver) == {"frequency"} and set(theirs.fit) == {"paper"}
    glance = glance_table(long, "paper").set_index("id")
    assert glance.loc["shear.alpha_gamma.above", name].startswith("0.7")
    assert glance.loc["shear.alpha_gamma.above", "headline"].startswith("0.5")
    # without an imported cube, no such route
    assert name not in set(claims_long(cube, modes, packings, ["frequency"]).route)
