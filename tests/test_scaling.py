"""Power-law fits used by the figures and the claims table."""

import numpy as np
import pytest

from jns.analysis.scaling import pooled_exponent, prefactor_fit


def test_pooled_exponent_recovers_a_shared_slope_under_different_prefactors():
    rng = np.random.default_rng(3)
    x = np.tile(np.geomspace(0.01, 1, 6), 3)
    group = np.repeat([0, 1, 2], 6)
    y = np.array([1.0, 7.0, 0.2])[group] * x**1.37 * np.exp(0.01 * rng.standard_normal(x.size))
    fit = pooled_exponent(x, y, group)
    assert fit.exponent == pytest.approx(1.37, abs=3 * fit.stderr) and 0 < fit.stderr < 0.02
    assert (fit.n_points, fit.n_groups) == (18, 3)


def test_pooled_exponent_drops_bad_points_and_single_point_groups():
    x = np.array([1.0, 2.0, 4.0, 1.0, 3.0, np.nan, -1.0])
    y = np.array([1.0, 4.0, 16.0, 5.0, 1.0, 1.0, 1.0])
    fit = pooled_exponent(x, y, [0, 0, 0, 1, 2, 2, 2])
    assert fit.exponent == pytest.approx(2.0) and (fit.n_points, fit.n_groups) == (3, 1)
    assert np.isnan(pooled_exponent([1.0], [1.0]).exponent)


def test_prefactor_fit_with_an_offset():
    p_hat = np.array([0.001, 0.01, 0.1])
    coefficient, stderr = prefactor_fit(p_hat, 0.34 + 1.55 * p_hat**0.5, 0.5, offset=0.34)
    assert coefficient == pytest.approx(1.55) and stderr < 1e-12
