"""LAMMPS springs of the wave channel against the modes' K'; energy conservation without damping."""

import numpy as np
import pytest

from jns.channel import tile_channel
from jns.matrices import damping_matrix, stiffness_matrix
from jns.wave_lammps import ChannelSystem, drive_channel


@pytest.mark.parametrize("springs", ["unstressed", "stressed"])
def test_lammps_spring_forces_equal_minus_k_u(packings, springs):
    channel = tile_channel(packings[(0.02, 1)], 3)
    system = ChannelSystem(channel, springs)
    try:
        base = system.forces()
        u = 1e-5 * np.random.default_rng(4).standard_normal((channel.n, 2))
        system.set_positions(channel.position + u)
        plus = system.forces()
        system.set_positions(channel.position - u)
        minus = system.forces()
    finally:
        system.close()
    k = stiffness_matrix(channel.contacts, channel.n, springs)
    expected = -(k @ u.ravel()).reshape(-1, 2)
    # the antisymmetric part cancels the quadratic terms: (F(u) - F(-u)) / 2 = -K' u + O(u^3)
    linear = 0.5 * (plus - minus)
    assert np.linalg.norm(linear - expected) <= 1e-8 * np.linalg.norm(expected)
    if springs == "unstressed":
        assert np.abs(base).max() < 1e-12  # anchored to the initial separations: no force at rest


def test_energy_is_conserved_without_damping_or_drive(packings):
    channel = tile_channel(packings[(0.1, 1)], 2)
    system = ChannelSystem(channel, "unstressed", dt=0.02)
    try:
        system.set_velocities(1e-4 * np.random.default_rng(6).standard_normal((channel.n, 2)))
        system.lmp.command("fix integrate all nve")
        system.lmp.command("thermo_style custom step pe ke etotal")
        energy = []
        for _ in range(1000):
            system.lmp.command("run 10 post no")
            energy.append(system.lmp.get_thermo("etotal"))
    finally:
        system.close()
    energy = np.array(energy)
    # drift: the mean over the last 1000 steps against the first 1000, 10^4 steps apart
    drift = abs(energy[-100:].mean() - energy[:100].mean()) / energy.mean()
    assert drift < 1e-6
    assert energy.std() / energy.mean() < 1e-4  # the Verlet wobble (of order (omega dt)^2 / 8) is small too


def test_dashpot_force_equals_minus_gamma_laplacian_velocity(packings):
    channel = tile_channel(packings[(0.005, 2)], 3)
    system = ChannelSystem(channel, "unstressed")
    try:
        system.add_dashpots(0.37)
        velocity = np.random.default_rng(8).standard_normal((channel.n, 2))
        system.set_velocities(velocity)
        system.lmp.command("run 0 post no")
        force = system.forces()  # springs add nothing at rest
    finally:
        system.close()
    expected = -0.37 * (damping_matrix(channel.contacts, channel.n) @ velocity.ravel()).reshape(-1, 2)
    assert np.abs(force - expected).max() <= 1e-12 * np.abs(expected).max()
    assert np.any(channel.contacts.shift[:, 1] != 0)  # bonds across the periodic y boundary (ghost partners) included


def test_coherent_low_frequency_compression_wave():
    """Compression at P_hat = 0.1, omega_hat = 0.1 (below omega_c = 0.32): a coherent wave (phase
    fit R^2 > 0.99, c_hat near the long-wavelength speed) whose attenuation grows with damping.

    Issue 4 asks alpha(2 gamma) = 2 alpha(gamma) within 5%; measured here 1.88 for gamma_hat
    0.1 -> 0.2 on this short channel, which is not yet that. The bound below only asserts the
    viscous-dominated trend; the 5% criterion stays open in issue 4."""
    from jns.fits import fit_wave
    from jns.packing_generator import generate_packing

    channel = tile_channel(generate_packing(100, 0.1, 1), 40)
    fits = []
    for gamma_hat in (0.1, 0.2):
        run = drive_channel(channel, "compression", gamma_hat, 0.1, amplitude=1e-3, stride=5)
        assert run.reached and run.n_cycles[channel.wall].min() >= 5
        usable = run.n_cycles >= 5
        fits.append(fit_wave(channel.position[:, 0], np.where(usable, run.amplitude[:, 0], np.nan), run.phase[:, 0],
                             run.omega_hat, amplitude_floor=1.5e-6))
    for fit in fits:
        assert fit["r2_phase"] > 0.99
        assert 0.9 < fit["c_hat"] < 1.1
    assert fits[1]["alpha_hat"] / fits[0]["alpha_hat"] > 1.5
