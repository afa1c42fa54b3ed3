"""Coherent and diffuse fields: synthetic mixtures with known waves, exact crystal plane waves,
pooling over seeds."""

import numpy as np
import pytest
from conftest import triangular_crystal, waves_cube_of
from scipy.optimize import newton

from jns.space import POLARIZATIONS
from jns.waves.channel import tile_channel
from jns.waves.coherent import (
    dominance_region,
    measure_fields,
    pool_slabs,
    slab_fields,
    slab_width,
)
from jns.waves.fits import fit_wave, measure
from jns.waves.frequency import steady_states
from jns.waves.protocol import PROTOCOL

OMEGA = 0.3


def mixture(seed=0, length=400.0, width=40.0, density=0.9):
    """Particles uniform in a channel; a coherent shear wave (alpha_1, k_1), a slower-decaying
    coherent compressional wave converted at the wall (15% of it), and a diffuse field of random
    phase (half the shear wave's amplitude, decaying more slowly), as a rough wall makes them."""
    rng = np.random.default_rng(seed)
    n = int(density * length * width)
    x0 = np.sort(rng.uniform(0, length, n))
    alpha_1, k_1, alpha_2, k_2, alpha_d = 0.05, 0.8, 0.008, 0.33, 0.03
    u = np.zeros((n, 2), complex)
    u[:, 1] = np.exp(-(alpha_1 + 1j * k_1) * x0)
    u[:, 0] = 0.15 * np.exp(-(alpha_2 + 1j * k_2) * x0)
    diffuse = 0.5 * np.exp(-alpha_d * x0)[:, None] / np.sqrt(2)
    u += diffuse * (rng.standard_normal((n, 2)) + 1j * rng.standard_normal((n, 2)))
    return x0, u, dict(alpha_1=alpha_1, k_1=k_1, alpha_2=alpha_2, k_2=k_2, alpha_d=alpha_d)


def test_slab_fields_are_slab_means_and_rms_of_the_remainder():
    x0 = np.array([0.5, 1.0, 2.9, 3.1, 4.0, 7.0])
    u = np.array([[1, 2j], [3, 0], [2, 1], [1j, 1], [-1j, 1], [5, 5]], complex)
    slabs = slab_fields(x0, u, 3.0, usable=np.array([True, True, True, True, True, False]))
    assert slabs.count.tolist() == [3, 2]  # the unusable particle at x0 = 7 is left out
    assert slabs.coherent[0] == pytest.approx([2, (1 + 2j) / 3])
    assert slabs.x == pytest.approx([4.4 / 3, 3.55])
    assert slabs.diffuse_rms[0, 0] == pytest.approx(np.sqrt(2 / 3))
    assert slabs.diffuse_rms[1] == pytest.approx([1, 0])


def test_slab_widths_resolve_the_wavelength_and_nest():
    assert slab_width(0.1) == 3.0 and slab_width(np.nan) == 3.0
    for k in (0.6, 1.0, 3.0, 10.0):
        width = slab_width(k)
        assert width <= 2 * np.pi / k / 4 < 2 * width and (3.0 / width).is_integer()


def test_coherent_method_recovers_the_driven_wave_of_a_mixture():
    """The slab means isolate the shear wave where the per-particle (paper's) fit of the same
    field measures a mixture of the shear, converted and diffuse waves. One 40 d channel gives
    alpha_1 to a few percent (its statistical error: 1.5% to 6% over seeds 0 to 7); the field
    pooled over 64 seeds gives alpha_1 to 1% and k_1 to 0.1% (the error is statistical: 0.9%
    rms over pools of 8 seeds, 0.3% over pools of 64, bias below 0.3%; the complex
    least-squares fit of the field does no better than the weighted fits of ln|U| and phase)."""
    single, pooled = [], []
    for seed in range(64):
        x0, u, exact = mixture(seed)
        slabs = slab_fields(x0, u, slab_width(exact["k_1"]))
        if seed < 8:
            single.append(
                measure_fields(
                    slabs, POLARIZATIONS["shear"], OMEGA, floor=3e-4, fit_fraction=PROTOCOL.fit_fraction
                )
            )
        pooled.append(slabs)
    assert all(f["alpha_hat_coherent"] == pytest.approx(exact["alpha_1"], rel=0.07) for f in single)
    fields = measure_fields(
        pool_slabs(pooled), POLARIZATIONS["shear"], OMEGA, floor=3e-4, fit_fraction=PROTOCOL.fit_fraction
    )
    assert fields["alpha_hat_coherent"] == pytest.approx(exact["alpha_1"], rel=0.01)
    assert fields["k_hat_coherent"] == pytest.approx(exact["k_1"], rel=0.001)
    assert fields["ioffe_regel"] == pytest.approx(exact["k_1"] / exact["alpha_1"], rel=0.01)
    # the converted compressional wave, fitted where it stands above its noise
    assert fields["alpha_hat_converted"] == pytest.approx(exact["alpha_2"], rel=0.01)
    assert fields["k_hat_converted"] == pytest.approx(exact["k_2"], rel=0.01)
    assert fields["conversion_ratio"] == pytest.approx(0.15, rel=0.1)
    # the diffuse rms decays at its own rate (plus the coherent wave's spread within a slab)
    assert fields["alpha_hat_diffuse"] == pytest.approx(exact["alpha_d"], rel=0.1)
    paper = fit_wave(
        x0,
        np.abs(u[:, 1]),
        np.angle(u[:, 1]),
        OMEGA,
        amplitude_floor=3e-4,
        fit_fraction=PROTOCOL.fit_fraction,
    )
    # recorded: the paper's per-particle fit of one seed measures neither wave
    assert abs(paper["alpha_hat"] / exact["alpha_1"] - 1) > 0.2, paper  # measured: 28% low (seed 63)


def test_dominance_region_starts_past_the_wall_and_stops_at_the_first_failing_slab():
    x0, u, exact = mixture()
    slabs = slab_fields(x0, u, 3.0)
    region = dominance_region(slabs, 1)
    edges = slabs.lower_edge[region]
    assert edges.min() == 3.0 and np.all(np.diff(np.flatnonzero(region)) == 1)
    after = np.flatnonzero(region)[-1] + 1
    amplitude = np.abs(slabs.coherent[after])
    assert amplitude[1] <= 2 * amplitude[0] or amplitude[1] <= 3 * slabs.noise[after, 1]


def test_pooled_seeds_equal_one_field_of_all_their_particles():
    """Pooling slab statistics is exact: two halves of one field, on nested widths, give the
    statistics of the whole."""
    x0, u, _ = mixture(length=120.0)
    half = np.arange(len(x0)) % 2 == 0
    whole = slab_fields(x0, u, 3.0)
    pooled = pool_slabs([slab_fields(x0[half], u[half], 1.5), slab_fields(x0[~half], u[~half], 3.0)])
    assert pooled.width == 3.0 and np.array_equal(pooled.count, whole.count)
    assert np.allclose(pooled.coherent, whole.coherent, rtol=1e-12, atol=0)
    assert np.allclose(pooled.diffuse_rms, whole.diffuse_rms, rtol=1e-9)
    assert np.allclose(pooled.x, whole.x, rtol=1e-12)


def _crystal_branch(
    polarization: str, omega: float, gamma_hat: float, spacing: float, dashpots: str = "full"
) -> complex:
    """The complex wavenumber q = k - i alpha of the damped plane wave u ~ exp(i omega t - i q x)
    of a triangular lattice (rows along x, unit springs along the bonds, dashpots on the full
    relative velocity or, ``normal``, along the bonds only), for a wave along x:
    D(q) - omega^2 + i omega gamma_hat G(q) = 0, with G = D for normal dashpots."""

    def dispersion(q):
        near, far = 1 - np.cos(q * spacing), 1 - np.cos(q * spacing / 2)
        stiffness = 2 * near + far if polarization == "compression" else 3 * far
        damping = stiffness if dashpots == "normal" else 2 * near + 4 * far
        return stiffness - omega**2 + 1j * omega * gamma_hat * damping

    speed = spacing * (np.sqrt(9 / 8) if polarization == "compression" else np.sqrt(3 / 8))
    q = newton(dispersion, complex(omega / speed), tol=1e-14, maxiter=100)  # complex secant iteration
    assert abs(dispersion(q)) < 1e-12
    return q


@pytest.mark.parametrize("polarization", ["compression", "shear"])
def test_crystal_plane_waves_give_the_exact_attenuation_by_every_method(polarization):
    """A triangular crystal's channel carries an exact damped plane wave of its branch: the
    paper's, the coherent and the diffuse fits all give its alpha (and k) to 0.5%."""
    spacing, gamma_hat, omega = 0.98, 0.05, 0.3
    q = _crystal_branch(polarization, omega, gamma_hat, spacing)
    alpha, k = -q.imag, q.real
    crystal = triangular_crystal(rows=4, cols=12, spacing=spacing)
    channel = tile_channel(crystal, 30)
    state = steady_states(channel, (polarization,), gamma_hat, omega, amplitude=1e-3)[polarization]
    x0 = channel.position[:, 0]
    usable = (x0 < state.absorber_start) & ~channel.wall
    along = POLARIZATIONS[polarization]
    # 3 d slabs hold whole lattice columns (spacing 0.98: not exactly), so also the diffuse rms
    # of the within-slab phase spread decays as exp(-alpha x)
    slabs = slab_fields(x0, state.displacement, slab_width(k, widest=3 * spacing), usable)
    fields = measure_fields(
        slabs, along, omega, floor=PROTOCOL.floor * 1e-3, fit_fraction=PROTOCOL.fit_fraction
    )
    paper, _ = measure(x0, state.amplitude, state.phase, polarization, omega, 1e-3, usable)
    for name, value in (
        ("paper", paper["alpha_hat"]),
        ("coherent", fields["alpha_hat_coherent"]),
        ("diffuse", fields["alpha_hat_diffuse"]),
    ):
        assert value == pytest.approx(alpha, rel=0.005), name
    assert paper["k_hat"] == pytest.approx(k, rel=0.005)
    assert fields["k_hat_coherent"] == pytest.approx(k, rel=0.005)
    # no conversion: the lattice's polarizations decouple along x
    assert not fields["conversion_ratio"] > 1e-6


def test_cube_pools_the_coherent_field_over_seeds():
    """Two seeds in one cell: the cube's ensemble entry is the fit of their pooled slab
    fields, and kept_runs reads it as one run (seed 0); one seed alone has none."""
    from jns.analysis.wave_scaling import ENSEMBLE, ENSEMBLE_SEED, kept_runs

    runs, fields = [], []
    for seed in (1, 2, 3):
        x0, u, exact = mixture(seed)
        slabs = slab_fields(x0, u, slab_width(exact["k_1"]))
        attrs = measure_fields(
            slabs, POLARIZATIONS["shear"], OMEGA, floor=3e-4, fit_fraction=PROTOCOL.fit_fraction
        )
        p_hat = 0.1 if seed < 3 else 0.02  # seed 3 alone at another pressure
        runs.append(
            {
                **attrs,
                "polarization": "shear",
                "solver": "frequency",
                "N": 1600,
                "N_tile": 1600,
                "packing_seed": seed,
                "P_hat_target": p_hat,
                "P_hat": p_hat,
                "gamma_hat": 0.05,
                "omega_hat": OMEGA,
                "omega_over_omega_c": OMEGA / p_hat**0.5,
                "alpha_hat": 0.1,
                "k_hat": 0.8,
                "c_hat": OMEGA / 0.8,
                "r2_amplitude": 0.9,
                "r2_phase": 0.9,
                "transverse_ratio": 0.5,
                "n_fit": 100,
                "tiles": 10,
                "drive_amplitude": 1.0,
                "number_density": 0.9,
            }
        )
        fields.append(slabs)
    cube = waves_cube_of(runs, fields)
    pooled = measure_fields(
        pool_slabs(fields[:2]), POLARIZATIONS["shear"], OMEGA, floor=3e-4, fit_fraction=PROTOCOL.fit_fraction
    )
    ensemble = kept_runs(cube, "frequency", method=ENSEMBLE)
    assert (
        len(ensemble) == 1 and ensemble.seed.tolist() == [ENSEMBLE_SEED] and ensemble.P_hat.tolist() == [0.1]
    )
    assert ensemble.alpha_hat.iloc[0] == pooled["alpha_hat_coherent"]
    assert ensemble.alpha_hat.iloc[0] == pytest.approx(exact["alpha_1"], rel=0.05)
    cells = cube[["filtered_ensemble", "n_seeds_ensemble"]].to_dataframe().reset_index()
    assert cells[cells.filtered_ensemble == "one seed"].P_hat.tolist() == [0.02]
    assert cells.n_seeds_ensemble.max() == 2


@pytest.mark.parametrize("polarization", ["compression", "shear"])
def test_normal_dashpots_in_the_frequency_domain_give_the_crystal_branch_with_complex_stiffness(polarization):
    """Dashpots along the bonds only: the crystal's wave is the branch of the stiffness
    kappa (1 + i omega gamma_hat); its coherent alpha and k to 0.5%, and less attenuated than
    with the full dashpots (no tangential damping)."""
    spacing, gamma_hat, omega = 0.98, 0.05, 0.3
    q = _crystal_branch(polarization, omega, gamma_hat, spacing, "normal")
    crystal = triangular_crystal(rows=4, cols=12, spacing=spacing)
    channel = tile_channel(crystal, 30)
    state = steady_states(channel, (polarization,), gamma_hat, omega, amplitude=1e-3, dashpots="normal")
    state = state[polarization]
    x0 = channel.position[:, 0]
    usable = (x0 < state.absorber_start) & ~channel.wall
    slabs = slab_fields(x0, state.displacement, slab_width(q.real, widest=3 * spacing), usable)
    fields = measure_fields(
        slabs,
        POLARIZATIONS[polarization],
        omega,
        floor=PROTOCOL.floor * 1e-3,
        fit_fraction=PROTOCOL.fit_fraction,
    )
    assert fields["alpha_hat_coherent"] == pytest.approx(-q.imag, rel=0.005)
    assert fields["k_hat_coherent"] == pytest.approx(q.real, rel=0.005)
    assert -q.imag < -_crystal_branch(polarization, omega, gamma_hat, spacing).imag
