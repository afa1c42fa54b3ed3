"""LAMMPS springs of the wave channel against the modes' K'; energy conservation without damping;
3D: a crystal's driven wave against the branch its integrator makes, and against the
frequency-domain solver on a disordered tile."""

from dataclasses import replace

import numpy as np
import pytest
from conftest import cubic_crystal

from jns.errors import JnsError
from jns.matrices import damping_matrix, stiffness_matrix
from jns.waves.channel import tile_channel
from jns.waves.lammps import ChannelSystem
from jns.waves.limits import STABLE_SHARE, drive_time_step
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
    appears: the ratio is 1.93 at omega_hat = 0.1, in both solvers). The drive is slow, so the
    step is dt dt_omega / omega_hat, 4.3 times the default dt (jns.waves.limits.drive_time_step),
    and the run still equals the frequency-domain steady state on its channel: alpha_hat and
    k_hat within 0.5% (measured 0.08% and 0.01%; 0.03% and 0.002% at the default dt, four times
    the steps)."""
    runs = [run_wave(tile_100, "compression", gamma_hat, 0.07).attrs for gamma_hat in (0.1, 0.2)]
    for attrs in runs:
        assert attrs["arrival"] == "front"
        assert attrs["r2_phase"] > 0.999 and attrs["r2_amplitude"] > 0.95
        assert 0.95 < attrs["c_hat"] < 1.1
        assert attrs["dt"] > 4 * PROTOCOL.dt
    assert runs[1]["alpha_hat"] / runs[0]["alpha_hat"] == pytest.approx(2, rel=0.05)
    steady = run_wave(tile_100, "compression", 0.1, 0.07, tiles=runs[0]["tiles"], solver="frequency").attrs
    for name in ("alpha_hat", "k_hat"):
        assert runs[0][name] == pytest.approx(steady[name], rel=0.005), name


def test_a_slow_drive_takes_longer_steps_up_to_half_the_stability_limit():
    dt, dt_omega = PROTOCOL.dt, PROTOCOL.dt_omega
    assert drive_time_step(dt_omega, dt, dt_omega, 1.0) == dt
    assert drive_time_step(2 * dt_omega, dt, dt_omega, 1.0) == dt  # fast drives: dt itself
    assert drive_time_step(dt_omega / 3, dt, dt_omega, 1.0) == pytest.approx(3 * dt)
    assert drive_time_step(1e-4, dt, dt_omega, 0.6) == pytest.approx(STABLE_SHARE * 0.6)
    assert drive_time_step(1e-4, 0.4, dt_omega, 0.6) == 0.4  # never below the dt asked for
    assert drive_time_step(1e-4, dt, 0.0, 0.6) == dt  # dt_omega = 0: dt at every frequency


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


@pytest.fixture(scope="module")
def tile_3d():
    """A jammed tile of 60 spheres at P_hat = 0.1 (a cube of side 4.4)."""
    from jns.packings.generator import generate_packing

    return generate_packing(60, 0.1, 1, dim=3)


@pytest.mark.parametrize("springs", ["unstressed", "stressed"])
def test_lammps_spring_and_dashpot_forces_in_3d_are_the_modes_matrices(tile_3d, springs):
    """3D: (F(u) - F(-u)) / 2 = -K' u and the dashpot force -gamma_hat Gamma' v in the 3 i + axis
    layout, bonds across both periodic sides (y and z: ghost partners) included."""
    channel = tile_channel(tile_3d, 3)
    rng = np.random.default_rng(4)
    u, velocity = 1e-5 * rng.standard_normal((channel.n, 3)), rng.standard_normal((channel.n, 3))
    system = ChannelSystem(channel, springs, gamma_hat=0.37)
    try:
        base = system.forces()
        system.set_positions(channel.position + u)
        plus = system.forces()
        system.set_positions(channel.position - u)
        minus = system.forces()
        system.set_positions(channel.position)
        system.set_velocities(velocity)
        system.lmp.command("run 0 post no")
        damped = system.forces() - base
    finally:
        system.close()
    expected = -(stiffness_matrix(channel.contacts, channel.n, springs) @ u.ravel()).reshape(-1, 3)
    assert np.linalg.norm(0.5 * (plus - minus) - expected) <= 1e-8 * np.linalg.norm(expected)
    drag = -0.37 * (damping_matrix(channel.contacts, channel.n) @ velocity.ravel()).reshape(-1, 3)
    assert np.abs(damped - drag).max() <= 1e-12 * np.abs(drag).max()
    assert all(np.any(channel.contacts.shift[:, axis] != 0) for axis in (1, 2))
    if springs == "unstressed":
        assert np.abs(base).max() < 1e-12


def _fitted_crystal_wave(channel, polarization, axis, gamma_hat, omega, drive=1e-3):
    """The LAMMPS run of ``channel`` driven along ``axis`` and its per-particle fit (Appendix B)."""
    from conftest import SC_STIFFNESS

    from jns.waves.fits import measure
    from jns.waves.lammps import drive_channel

    # the time gate moves with the undamped branch's group velocity D sin k / (2 omega)
    k = np.arccos(1 - omega**2 / SC_STIFFNESS[axis])
    speed = SC_STIFFNESS[axis] * np.sin(k) / (2 * omega)
    run = drive_channel(channel, polarization, gamma_hat, omega, amplitude=drive, expected_speed=speed)
    usable = run.n_cycles >= PROTOCOL.n_min
    fit, _ = measure(channel.position[:, 0], run.amplitude, run.phase, polarization, omega, drive, usable)
    return run, fit


@pytest.mark.parametrize("axis, polarization", [(0, "compression"), (1, "shear")])
def test_a_lammps_simple_cubic_channel_carries_the_damped_branch_its_integrator_makes(axis, polarization):
    """3D, the time domain: a channel of 40 tiles of a 3 x 3 x 3 simple cubic crystal, driven at
    omega_hat = 1 with gamma_hat = 0.2, carries the damped plane wave of its branch as velocity
    Verlet integrates it (conftest.simple_cubic_branch with the run's dt): the paper's fit gives
    its k and alpha to 0.3% (measured 0.04% and 0.14% at most: what is left is the start-up
    transient in windows of 7 to 13 periods), with no transverse motion. The continuous-time
    branch lies 0.3% away in k and 1.2% (compression) and 2.2% (shear) in alpha: the dashpots
    acting on the half-step velocity, a lag of dt / 2, stiffen the network by
    gamma_hat omega^2 G dt / 2, which the test resolves."""
    from conftest import SC_DIAMETER, simple_cubic_branch

    gamma_hat, omega = 0.2, 1.0
    channel = tile_channel(cubic_crystal(3, 3, diameter=SC_DIAMETER), 40)
    run, fit = _fitted_crystal_wave(channel, polarization, axis, gamma_hat, omega)
    q = simple_cubic_branch(axis, omega, gamma_hat, run.dt)
    assert run.arrival == "front" and fit["n_fit"] > 200
    assert fit["k_hat"] == pytest.approx(q.real, rel=0.003)
    assert fit["alpha_hat"] == pytest.approx(-q.imag, rel=0.003)
    assert fit["transverse_ratio"] < 1e-5
    continuous = simple_cubic_branch(axis, omega, gamma_hat)
    assert abs(fit["alpha_hat"] / -continuous.imag - 1) > 0.01


def test_a_lammps_drive_along_z_is_the_drive_along_y_turned():
    """The second shear polarization (axis 2): the crystal's displacements under a drive along
    z are those under a drive along y with y and z exchanged (its y <-> z symmetry), to the
    round-off of positions up to 18 d (1e-15 measured, on displacements of 1e-3)."""
    from conftest import SC_DIAMETER

    from jns.waves.lammps import drive_channel

    channel = tile_channel(cubic_crystal(3, 3, diameter=SC_DIAMETER), 6)
    runs = [
        drive_channel(channel, polarization, 0.2, 1.0, amplitude=1e-3, max_steps=400)
        for polarization in ("shear", 2)
    ]
    y_drive, z_drive = (run.displacement for run in runs)
    assert np.abs(y_drive[:, 1]).max() > 1e-4
    np.testing.assert_allclose(y_drive[:, [0, 2, 1]], z_drive, rtol=0, atol=1e-13)


def test_both_solvers_give_the_same_wave_on_a_3d_tile(tile_3d):
    """Compression at 1.9 omega_c (the 60-sphere tile, P_hat = 0.1, gamma_hat = 0.1) on one
    channel of 24 tiles: over the fit region of both, the LAMMPS amplitudes and phases equal
    the frequency-domain steady state within 1% (relative L2; measured 0.5%), and their
    coherent k_hat and alpha_hat agree within 3% (measured 0.3% and 1.6%), as in 2D."""
    steady = run_wave(tile_3d, "compression", 0.1, 0.6, tiles=24, solver="frequency")
    lammps = run_wave(tile_3d, "compression", 0.1, 0.6, tiles=24)
    assert lammps.amplitude.shape == (lammps.channel.n, 3) and lammps.attrs["arrival"] == "front"
    region = lammps.in_fit & steady.in_fit
    assert region.sum() > 100
    exact, measured = ((run.amplitude * np.exp(1j * run.phase))[region, 0] for run in (steady, lammps))
    assert np.linalg.norm(measured - exact) < 0.01 * np.linalg.norm(exact)
    for name in ("alpha_hat_coherent", "k_hat_coherent"):
        assert lammps.attrs[name] == pytest.approx(steady.attrs[name], rel=0.03), name
