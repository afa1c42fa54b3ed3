"""jns' prediction for the paper's sand against published measurements: the comparison on runs of
a known law (so the matched gamma_hat, the ratio above f_c and the slopes are known exactly),
its rows in the claims table and its figure."""

import itertools
import math

import numpy as np
import pandas as pd
import pytest
import xarray as xr
from conftest import waves_cube_of

from jns.analysis import sediment as sd
from jns.analysis import sediment_data
from jns.analysis.claims import claims_long
from jns.analysis.physical import DB_PER_NEPER, Sediment, crossover_frequency
from jns.figures import plt
from jns.figures.wave_plots import physical_attenuation_figure

SAND = Sediment()
F_C = crossover_frequency(SAND)  # Hz
NEAR, FAR = 0.001, 0.1  # simulated P_hat: the sand's nearest, and another
GAMMAS = (0.001, 0.01, 0.1, 1.0)
RATIOS = (0.05, 0.1, 0.2, 0.5, 2.0, 4.0, 8.0, 16.0)  # omega_hat / omega_c; 16 omega_c < 1 at NEAR
B_EXP = 0.3  # the gamma_hat exponent above omega_c
MATCH = 0.01  # the gamma_hat the prefactor below is chosen to match


def omega_at(frequency: float) -> float:
    """omega_hat at ``frequency`` (Hz) for the sand's placement at NEAR."""
    return frequency / F_C * math.sqrt(NEAR)


def prefactors(match: float = MATCH) -> tuple[float, float]:
    """A of alpha_hat = A gamma omega^2 below omega_c, matching the measured magnitude below f_c
    at gamma_hat = ``match``; B of B gamma^B_EXP omega above."""
    below = sediment_data.BELOW
    f_g = math.sqrt(below.band_hz[0] * below.band_hz[1])
    a = float(below.law(f_g)) / (DB_PER_NEPER / SAND.diameter * match * omega_at(f_g) ** 2)
    return a, 0.05


def law_runs(a: float, b: float, seeds=(1, 2)) -> pd.DataFrame:
    """alpha_hat = a gamma omega^2 below omega_c, b gamma^B_EXP omega above, 1% noise per seed."""
    grid = itertools.product(("compression", "shear"), (NEAR, FAR), GAMMAS, RATIOS, seeds)
    runs = pd.DataFrame(grid, columns=["polarization", "P_hat", "gamma_hat", "omega_over_omega_c", "seed"])
    runs["N"] = 400
    runs["omega_hat"] = runs.omega_over_omega_c * np.sqrt(runs.P_hat)
    below = a * runs.gamma_hat * runs.omega_hat**2
    above = b * runs.gamma_hat**B_EXP * runs.omega_hat
    noise = np.exp(0.01 * np.random.default_rng(2).standard_normal(len(runs)))
    runs["alpha_hat"] = np.where(runs.omega_over_omega_c < 1, below, above) * noise
    return runs


def test_the_comparison_recovers_the_known_law():
    a, b = prefactors()
    curves = sd.prediction_curves(law_runs(a, b), SAND)
    assert set(curves.P_hat) == {NEAR}  # the sand's P_hat is 2e-6: the nearest simulated one
    assert set(curves.gamma_hat) == set(GAMMAS)
    undamped = law_runs(a, b).assign(gamma_hat=0.0, alpha_hat=1e-3)  # drawn, never matched
    found = sd.compare(sd.prediction_curves(pd.concat([law_runs(a, b), undamped]), SAND), SAND)
    assert 0.0 not in found.mismatch
    assert found == sd.compare(curves, SAND)
    assert found.gamma_match == pytest.approx(MATCH, rel=0.02)
    # predicted over measured below f_c scales as gamma_hat: 0.1 at a tenth of the match
    assert found.mismatch[0.001] == pytest.approx(0.1, rel=0.02)
    above = sediment_data.ABOVE_MAGNITUDE
    f_above = math.sqrt(above.band_hz[0] * above.band_hz[1])
    predicted = DB_PER_NEPER / SAND.diameter * b * MATCH**B_EXP * omega_at(f_above)
    assert found.predicted_above_db == pytest.approx(predicted, rel=0.02)
    assert found.above_ratio == pytest.approx(predicted / math.sqrt(np.prod(above.range_db_per_m)), rel=0.02)
    assert found.slope_below == pytest.approx(2, abs=0.01)
    assert found.slope_above == pytest.approx(1, abs=0.01)
    assert (found.measured_slope_below, found.measured_slope_above) == (1.80, 1.0)


def test_seeds_are_replicates():
    a, b = prefactors()
    # seed 2 attenuates twice as much below omega_c: it matches the measurement at half the gamma_hat
    runs = law_runs(a, b)
    runs.loc[(runs.seed == 2) & (runs.omega_over_omega_c < 1), "alpha_hat"] *= 2
    errors = sd.seed_errors(runs, SAND)
    assert errors["gamma_match"] == pytest.approx(np.std([MATCH, MATCH / 2], ddof=1) / np.sqrt(2), rel=0.05)
    assert errors["slope_below"] < 0.01  # both seeds' slopes are 2
    assert np.isnan(sd.seed_errors(runs[runs.seed == 1], SAND)["gamma_match"])  # one seed: no scatter


def test_a_match_outside_the_damping_grid_is_not_made_up():
    a, b = prefactors(match=10.0)  # the measurement needs gamma_hat = 10, beyond the grid's 1
    found = sd.compare(sd.prediction_curves(law_runs(a, b), SAND), SAND)
    assert math.isnan(found.gamma_match) and math.isnan(found.above_ratio)
    assert math.isnan(found.slope_below) and math.isnan(found.slope_above)
    assert max(found.mismatch.values()) == pytest.approx(0.1, rel=0.02)
    assert len(sd.matched_curve(sd.prediction_curves(law_runs(a, b), SAND), found.gamma_match)) == 0


def test_log_interpolation_helpers():
    assert sd.log_crossing([0.01, 0.1, 1.0], [-2.0, -1.0, 1.0]) == pytest.approx(10**-0.5)
    assert math.isnan(sd.log_crossing([0.01, 0.1], [1.0, 2.0]))
    assert sd.at_gamma([0.01, 1.0], [2.0, 4.0], 0.1) == pytest.approx(3.0)
    assert math.isnan(sd.at_gamma([0.01, 1.0], [2.0, 4.0], 10.0))


def test_the_reference_laws_stay_in_their_bands():
    zhou = sediment_data.ZHOU_2009
    assert zhou.law(1000.0) == pytest.approx(0.37)
    assert zhou.law(100.0) == pytest.approx(0.37 * 0.1**1.8)
    assert np.isnan(zhou.law(2000.0)) and np.isnan(zhou.law(20.0))
    for reference in sediment_data.REFERENCES:
        assert reference.citation and reference.band_hz[0] < reference.band_hz[1]
        assert reference.is_law or reference.range_db_per_m is not None or np.isfinite(reference.exponent)


def test_claims_rows_measure_the_headline_runs():
    a, b = prefactors()
    runs = law_runs(a, b)
    records = runs.assign(
        solver="lammps",
        packing_seed=runs.seed,
        P_hat_target=runs.P_hat,
        N_tile=runs.N,
        k_hat=runs.omega_hat / 0.5,
        c_hat=0.5,
        r2_amplitude=0.99,
        r2_phase=0.99,
        n_fit=100,
        tiles=10,
        transverse_ratio=0.1,
        phi=0.85,
        number_density=0.9,
    )
    long = claims_long(
        waves_cube_of(records.to_dict("records")),
        xr.Dataset(),
        pd.DataFrame({"P_hat": [], "phi": []}),
        solvers=["lammps"],
    )
    rows = long[long.id.str.startswith("sediment.")].set_index("id")
    assert set(rows.index) == {
        "sediment.gamma_match",
        "sediment.above_ratio",
        "sediment.slope_below",
        "sediment.slope_above",
    }
    assert (rows.route == "headline").all() and (rows.section == "jns").all()
    assert rows.loc["sediment.gamma_match", "value"] == pytest.approx(MATCH, rel=0.02)
    assert rows.loc["sediment.gamma_match", "verdict"] == "reproduced"  # 0.01 <= 0.1
    # slope 2 against the measured 1.80: off by 0.2, partly within 0.25
    assert rows.loc["sediment.slope_below", "verdict"] == "partly"
    assert rows.loc["sediment.slope_above", "verdict"] == "reproduced"
    assert np.isfinite(rows.loc["sediment.above_ratio", "value"])
    assert (rows.uncertainty > 0).all()  # two seeds: their scatter


def test_the_figure_draws_the_measurements_and_the_matched_curve():
    a, b = prefactors()
    fig = physical_attenuation_figure(law_runs(a, b), SAND)
    labels = [t.get_text() for legend in fig.legends for t in legend.get_texts()]
    for reference in sediment_data.REFERENCES:
        assert reference.label in labels
    matched = [t for t in labels if t.startswith("jns at matched")]
    assert matched and "0.01" in matched[0]
    ax = fig.axes[0]
    zhou = next(line for line in ax.get_lines() if line.get_label() == sediment_data.ZHOU_2009.label)
    f, alpha = zhou.get_data()
    assert f.min() == pytest.approx(50) and f.max() == pytest.approx(1000)
    assert alpha == pytest.approx(sediment_data.ZHOU_2009.law(f))
    plt.close(fig)
