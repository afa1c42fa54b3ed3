"""LAMMPS springs of the wave channel against the modes' K'; energy conservation without damping."""

from dataclasses import replace

import numpy as np
import pytest

from jns.errors import JnsError
from jns.matrices import damping_matrix, stiffness_matrix
from jns.waves.channel import tile_channel
from jns.waves.lammps import ChannelSystem
from jns.waves.protocol import PROTOCOL
from jns.waves.run import estimate_waves, plan_for_wave, run_wave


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
    system = ChannelSystem(channel, "unstressed", gamma_hat=0.37)
    try:
        velocity = np.random.default_rng(8).standard_normal((channel.n, 2))
        system.set_velocities(velocity)
        system.lmp.command("run 0 post no")
        force = system.forces()  # springs add nothing at rest
    finally:
        system.close()
    expected = -0.37 * (damping_matrix(channel.contacts, channel.n) @ velocity.ravel()).reshape(-1, 2)
    assert np.abs(force - expected).max() <= 1e-12 * np.abs(expected).max()
    assert np.any(
        channel.contacts.shift[:, 1] != 0
    )  # bonds across the periodic y boundary (ghost partners) included


@pytest.fixture(scope="module")
def tile_100():
    from jns.packings.generator import generate_packing

    return generate_packing(100, 0.1, 1)


def test_coherent_low_frequency_compression_wave(tile_100):
    """Compression at P_hat = 0.1, omega_hat = 0.07 (0.22 omega_c): both fits near R^2 = 1, and
    doubling gamma_hat doubles alpha_hat within 5% (closer to omega_c a gamma-independent part
    appears: the ratio is 1.93 at omega_hat = 0.1, in both solvers)."""
    runs = [run_wave(tile_100, "compression", gamma_hat, 0.07).attrs for gamma_hat in (0.1, 0.2)]
    for attrs in runs:
        assert attrs["arrival"] == "front"
        assert attrs["r2_phase"] > 0.999 and attrs["r2_amplitude"] > 0.95
        assert 0.95 < attrs["c_hat"] < 1.1
    assert runs[1]["alpha_hat"] / runs[0]["alpha_hat"] == pytest.approx(2, rel=0.05)


@pytest.fixture(scope="module")
def time_step_pair(tile_100):
    """A representative run near omega_c (compression, P_hat = 0.1, omega_hat = 0.3, gamma_hat
    = 0.1) at the default time step and at half of it, on a channel twice the --tiles auto
    length (so that the particles near the wall accumulate 20 periods and more), and its
    frequency-domain steady state."""
    tiles = (
        2 * plan_for_wave(tile_100, estimate_waves(tile_100, ("compression",), 0.1, 0.3)["compression"])[0]
    )
    runs = {
        dt: run_wave(tile_100, "compression", 0.1, 0.3, tiles=tiles, protocol=replace(PROTOCOL, dt=dt))
        for dt in (PROTOCOL.dt, PROTOCOL.dt / 2)
    }
    steady = run_wave(tile_100, "compression", 0.1, 0.3, tiles=tiles, solver="frequency")
    return runs, steady


def test_halving_the_default_time_step_changes_alpha_and_c_by_under_one_percent(time_step_pair):
    runs, _ = time_step_pair
    coarse, fine = (runs[dt].attrs for dt in (PROTOCOL.dt, PROTOCOL.dt / 2))
    assert coarse["dt"] <= PROTOCOL.dt and fine["dt"] <= PROTOCOL.dt / 2
    assert coarse["alpha_hat"] == pytest.approx(fine["alpha_hat"], rel=0.01)
    assert coarse["c_hat"] == pytest.approx(fine["c_hat"], rel=0.01)


def test_lammps_steady_state_equals_the_frequency_domain_solution(time_step_pair):
    """In the fit region, where the DFT windows span at least 20 periods, the LAMMPS amplitudes
    and phases equal the frequency-domain steady state to 1% (relative L2), and closer at half
    the time step. (With the 5 to 12 periods of an auto-length run the difference is about 1%,
    from the start-up transient left in the short windows.)"""
    runs, steady = time_step_pair
    along = 0
    exact = steady.amplitude[:, along] * np.exp(1j * steady.phase[:, along])
    errors = []
    for dt in (PROTOCOL.dt, PROTOCOL.dt / 2):
        run = runs[dt]
        region = run.in_fit & (run.n_cycles >= 20)
        assert region.sum() > 500
        measured = run.amplitude[region, along] * np.exp(1j * run.phase[region, along])
        errors.append(np.linalg.norm(measured - exact[region]) / np.linalg.norm(exact[region]))
    assert errors[0] < 0.01
    assert errors[1] < errors[0]


def test_unstable_time_step_and_drive_above_the_band_are_refused(tile_100):
    with pytest.raises(JnsError, match="time step 1.5 is unstable"):
        run_wave(tile_100, "compression", 0.1, 0.3, tiles=4, protocol=replace(PROTOCOL, dt=1.5))
    with pytest.raises(JnsError, match="above the network's highest frequency"):
        run_wave(tile_100, "shear", 0.1, 4.0, tiles=4, solver="frequency")


def test_both_solvers_give_the_same_coherent_shear_wave(packings):
    """Shear at 0.8 omega_c (N = 400 tile, P_hat = 0.02, gamma_hat = 0.05), on the same
    channel: over the coherent fit region the LAMMPS coherent field equals the frequency-domain
    steady state within 1% (relative L2; measured 0.2%, and 0.4% at 1.5 omega_c: the gates open
    N_DELAY periods after the front at the group velocity, so the start-up transient has left
    the windows there), and their coherent alpha_hat and k_hat agree within 3%."""
    tile = packings[(0.02, 1)]
    omega_hat = 0.8 * 0.02**0.5
    steady = run_wave(tile, "shear", 0.05, omega_hat, solver="frequency")
    lammps = run_wave(tile, "shear", 0.05, omega_hat, tiles=steady.attrs["tiles"])
    assert lammps.slabs.width == steady.slabs.width and lammps.attrs["n_slabs_coherent"] >= 3
    start, end = steady.attrs["coherent_fit_start"], steady.attrs["coherent_fit_end"]
    n = min(len(steady.slabs.count), len(lammps.slabs.count))  # LAMMPS: only as far as the wave got
    region = (steady.slabs.lower_edge[:n] >= start) & (steady.slabs.lower_edge[:n] < end)
    assert region.sum() >= 3
    exact, measured = steady.slabs.coherent[:n][region, 1], lammps.slabs.coherent[:n][region, 1]
    assert np.linalg.norm(measured - exact) < 0.01 * np.linalg.norm(exact)
    for name in ("alpha_hat_coherent", "k_hat_coherent"):
        assert lammps.attrs[name] == pytest.approx(steady.attrs[name], rel=0.03), name


def test_an_error_inside_the_dft_callback_stops_the_run_and_is_raised(packings, monkeypatch):
    """ctypes drops what a fix-external callback raises; drive_channel keeps it and raises it."""
    from jns.waves.dft import GatedDFT
    from jns.waves.lammps import drive_channel

    calls = []

    def broken(self, step, u):
        calls.append(step)
        raise ZeroDivisionError("in the callback")

    monkeypatch.setattr(GatedDFT, "add", broken)
    with pytest.raises(ZeroDivisionError, match="in the callback"):
        drive_channel(
            tile_channel(packings[(0.1, 1)], 2), "compression", 0.1, 0.5, amplitude=1e-3, max_steps=10**6
        )
    assert len(calls) == 1  # LAMMPS stopped at once, not at the end of the run
