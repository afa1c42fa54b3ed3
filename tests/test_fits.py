"""Fits of attenuation and wavenumber, with the quality filters of Appendix B."""

import numpy as np
import pytest

from jns.waves.fits import fit_region, fit_wave, transverse_ratio, unwrapped_phase


def synthetic(alpha=0.02, k=0.7, n=600, length=200.0, noise=0.0, seed=0):
    rng = np.random.default_rng(seed)
    x0 = rng.uniform(0, length, n)  # unsorted on purpose
    amplitude = 1e-3 * np.exp(-alpha * x0) * np.exp(noise * rng.standard_normal(n))
    phase = np.angle(np.exp(1j * (0.3 - k * x0 + noise * rng.standard_normal(n))))  # wrapped to (-pi, pi]
    return x0, amplitude, phase


def test_exact_plane_wave_is_recovered():
    x0, amplitude, phase = synthetic()
    fit = fit_wave(x0, amplitude, phase, omega=0.35, amplitude_floor=0.0, fit_fraction=0.5)
    assert np.isclose(fit["alpha_hat"], 0.02, rtol=1e-10)
    assert np.isclose(fit["k_hat"], 0.7, rtol=1e-10)
    assert np.isclose(fit["c_hat"], 0.5, rtol=1e-10)
    assert fit["r2_amplitude"] > 1 - 1e-12 and fit["r2_phase"] > 1 - 1e-12


def test_noisy_wave_gives_lower_r2_but_close_values():
    x0, amplitude, phase = synthetic(noise=0.05)
    fit = fit_wave(x0, amplitude, phase, omega=0.35, amplitude_floor=0.0, fit_fraction=0.5)
    assert abs(fit["alpha_hat"] - 0.02) < 0.002 and abs(fit["k_hat"] - 0.7) < 0.005
    assert 0.5 < fit["r2_amplitude"] < 0.999


def test_floor_then_first_half_of_the_surviving_range():
    x0, amplitude, phase = synthetic(alpha=0.05)
    floor = 1e-3 * np.exp(-0.05 * 100.0)  # survivors reach x0 = 100, so the fit keeps x0 <= ~50
    keep = fit_region(x0, amplitude, floor, 0.5)
    assert x0[keep].max() <= 0.5 * 100.0 + 1e-9 and x0[keep].max() > 45
    assert fit_wave(x0, amplitude, phase, 0.35, floor, 0.5)["n_fit"] == keep.sum()


def test_unwrapping_sorts_and_removes_jumps():
    x0, _, phase = synthetic(k=2.0, n=2000)
    x_sorted, phi = unwrapped_phase(x0, phase)
    assert np.all(np.diff(x_sorted) >= 0)
    assert np.abs(np.diff(phi)).max() < np.pi


def test_too_few_particles_give_nan():
    fit = fit_wave(np.array([1.0, 2.0]), np.array([1e-3, 1e-3]), np.zeros(2), 0.3, 0.0, 0.5)
    assert np.isnan(fit["alpha_hat"]) and fit["n_fit"] < 3


def test_transverse_ratio():
    keep = np.array([True, True, False])
    assert np.isclose(transverse_ratio(np.array([2.0, 2.0, 1.0]), np.array([1.0, 1.0, 9.0]), keep), 0.5)


def test_slab_unwrapping_survives_a_phase_scatter_that_breaks_particle_unwrapping():
    rng = np.random.default_rng(3)
    x0 = rng.uniform(0, 200, 4000)  # 20 particles per unit length, as across a channel
    k = 0.3
    phase = -k * x0 + rng.normal(0, 1.0, x0.size)  # a scatter of 1 rad between neighbours
    amplitude = np.full(x0.size, 1e-3)
    slabs = fit_wave(x0, amplitude, phase, 0.15, 0.0, fit_fraction=1.0, unwrap="slabs")
    particles = fit_wave(x0, amplitude, phase, 0.15, 0.0, fit_fraction=1.0, unwrap="particles")
    assert slabs["k_hat"] == pytest.approx(k, rel=0.01)
    assert abs(particles["k_hat"] - k) > 0.1 * k


def test_linear_fit_is_numpy_least_squares():
    """Slope, intercept and R^2 against np.polyfit (weights: inverse variances, polyfit's w
    their square roots), and an exact line."""
    from jns.waves.fits import linear_fit

    rng = np.random.default_rng(3)
    x = rng.uniform(0, 300, 500)
    y = 0.4 - 0.013 * x + 0.2 * rng.standard_normal(500)
    weight = rng.uniform(0.5, 2.0, 500)
    for w in (None, weight):
        slope, intercept, r2 = linear_fit(x, y, w)
        ones = np.ones_like(x) if w is None else w
        expected = np.polyfit(x, y, 1, w=np.sqrt(ones))
        np.testing.assert_allclose([slope, intercept], expected, rtol=1e-10)
        residual = y - np.polyval(expected, x)
        mean = np.sum(ones * y) / np.sum(ones)
        assert r2 == pytest.approx(1 - np.sum(ones * residual**2) / np.sum(ones * (y - mean) ** 2), rel=1e-10)
    assert linear_fit(x, 2.0 - 0.5 * x) == pytest.approx((-0.5, 2.0, 1.0), rel=1e-12)
    assert np.isnan(linear_fit(np.full(5, 3.0), np.arange(5.0))[0])


def test_measure_reports_the_particle_unwrapped_phase_r2_beside_the_slab_fit():
    """The paper's phase coherence (phases unwrapped particle by particle): 1 for a clean wave,
    far below the slab-unwrapped R^2 once neighbours' phases scatter by a radian."""
    from jns.waves.fits import measure

    rng = np.random.default_rng(4)
    x0 = rng.uniform(0, 200, 4000)
    amplitude = np.zeros((x0.size, 2))
    amplitude[:, 0] = 1e-3
    results = {}
    for scatter in (0.0, 1.0):
        phase = np.zeros((x0.size, 2))
        phase[:, 0] = -0.3 * x0 + rng.normal(0, scatter, x0.size) if scatter else -0.3 * x0
        results[scatter], _ = measure(x0, amplitude, phase, "compression", 0.15, drive=1e-3)
    assert results[0.0]["r2_phase_particles"] == pytest.approx(1.0, abs=1e-12)
    noisy = results[1.0]
    assert noisy["r2_phase"] > 0.5 and noisy["r2_phase_particles"] < noisy["r2_phase"] - 0.2
