"""The gated on-the-fly DFT: exact single-tone projection, gates, whole periods, strided sampling."""

import numpy as np
import pytest

from jns.errors import JnsError
from jns.waves.dft import GatedDFT, drive_timing


def tone(x0, t, amplitude, k, omega, transverse=0.0):
    """u = A cos(omega t - k x0) along x, plus a transverse part."""
    u = np.zeros((len(x0), 2))
    u[:, 0] = amplitude * np.cos(omega * t - k * x0)
    u[:, 1] = transverse * np.sin(omega * t - k * x0)
    return u


def run(dft, steps, signal):
    for step in range(0, steps, dft.stride):
        dft.add(step, signal(step * dft.dt))


def test_pure_tone_gives_its_amplitude_and_phase():
    x0 = np.array([0.0, 3.0, 7.5])
    omega, dt, k = 0.3, 0.01, 0.4
    dft = GatedDFT(
        x0=x0, omega=omega, dt=dt, c0=1.0, trigger=1e-9, wall=np.array([True, False, False]), delay_periods=3
    )
    run(dft, 40 * dft.period_steps, lambda t: tone(x0, t, 2e-3, k, omega, transverse=5e-4))
    amplitude, phase = dft.amplitude_phase()
    # period_steps is rounded, so the projection frequency differs from omega by < 1e-3 relative
    np.testing.assert_allclose(amplitude[:, 0], 2e-3, rtol=2e-3)
    np.testing.assert_allclose(amplitude[:, 1], 5e-4, rtol=2e-3)
    np.testing.assert_allclose(np.angle(np.exp(1j * (phase[:, 0] + k * x0))), 0, atol=3e-3)
    assert np.all(dft.n_cycles[1:] < dft.n_cycles[0])  # the bulk waits for the gates


def test_time_motion_and_delay_gates():
    x0 = np.array([0.0, 50.0])
    omega, dt = 1.0, 0.05
    dft = GatedDFT(
        x0=x0, omega=omega, dt=dt, c0=1.0, trigger=1e-3, wall=np.array([True, False]), delay_periods=3
    )
    arrival = 50.0 / 1.2  # time gate of the second particle
    # it moves (above the trigger) from t = 10, before its time gate opens
    run(dft, 4000, lambda t: tone(x0, t, 1e-2 * (t > 10), 0.0, omega))
    assert dft.onset_step[0] == 0
    # the gates open together: the first step past the time gate where |u| exceeds the trigger
    steps = np.arange(int(np.floor(arrival / dt)) + 1, 4000)
    first_open = steps[np.abs(1e-2 * np.cos(omega * steps * dt)) > 1e-3][0]
    assert dft.open_step[1] == first_open
    expected_onset = first_open + 3 * dft.period_steps
    assert dft.onset_step[1] == expected_onset
    assert dft.n_cycles[1] == (4000 - dft.onset_step[1]) // dft.period_steps


def test_no_motion_means_no_window():
    x0 = np.array([5.0])
    dft = GatedDFT(x0=x0, omega=1.0, dt=0.05, c0=1.0, trigger=1e-6, wall=np.array([False]), delay_periods=3)
    run(dft, 3000, lambda t: np.zeros((1, 2)))
    assert dft.n_cycles[0] == 0 and np.isnan(dft.amplitude_phase()[0]).all()


def test_strided_sampling_equals_every_step_on_a_pure_tone():
    x0 = np.array([0.0, 2.0, 9.0])
    omega, dt = 2 * np.pi / (120 * 0.02), 0.02  # 120 steps per period
    signal = lambda t: tone(x0, t, 1e-3, 0.5, omega, transverse=2e-4)  # noqa: E731
    every = GatedDFT(
        x0=x0, omega=omega, dt=dt, c0=2.0, trigger=1e-8, wall=np.array([True, False, False]), delay_periods=3
    )
    strided = GatedDFT(
        x0=x0,
        omega=omega,
        dt=dt,
        c0=2.0,
        trigger=1e-8,
        wall=np.array([True, False, False]),
        delay_periods=3,
        stride=8,
    )
    run(every, 60 * 120, signal)
    run(strided, 60 * 120, signal)
    np.testing.assert_array_equal(every.n_cycles, strided.n_cycles)
    np.testing.assert_allclose(strided.coefficients(), every.coefficients(), rtol=1e-6)


def test_stride_must_divide_the_period():
    with pytest.raises(JnsError, match="not a multiple of the sampling stride"):
        GatedDFT(
            x0=np.zeros(1),
            omega=2 * np.pi / (100 * 0.01),
            dt=0.01,
            c0=1,
            trigger=1,
            wall=np.ones(1, bool),
            delay_periods=3,
            stride=7,
        )


@pytest.mark.parametrize("omega, dt_max", [(0.1, 0.05), (0.3, 0.05), (3.0, 0.05), (0.0123, 0.02)])
def test_drive_timing_makes_the_period_whole_steps_and_samples(omega, dt_max):
    dt, stride, period_steps = drive_timing(omega, dt_max)
    assert dt <= dt_max and period_steps % stride == 0
    assert period_steps * dt == pytest.approx(2 * np.pi / omega, rel=1e-14)
    assert period_steps // stride >= min(32, period_steps)


def test_a_repeated_step_is_accumulated_once():
    x0 = np.array([0.0])
    dft = GatedDFT(x0=x0, omega=1.0, dt=0.05, c0=1.0, trigger=1e-9, wall=np.array([True]), delay_periods=3)
    once = GatedDFT(x0=x0, omega=1.0, dt=0.05, c0=1.0, trigger=1e-9, wall=np.array([True]), delay_periods=3)
    for step in range(0, 10 * dft.period_steps):
        u = tone(x0, step * dft.dt, 1e-3, 0.0, 1.0)
        dft.add(step, u)
        if step % 100 == 0:
            dft.add(step, u)  # as LAMMPS calls back again at the start of each run
        once.add(step, u)
    np.testing.assert_array_equal(dft.coefficients(), once.coefficients())


def test_front_is_the_run_of_half_opened_bins_from_the_wall():
    x0 = np.repeat(np.arange(0.0, 20.0, 1.0), 4)  # 4 particles at each x
    dft = GatedDFT(x0=x0, omega=1.0, dt=0.05, c0=1.0, trigger=1.0, wall=x0 == 0, delay_periods=3)
    dft.onset_step[(x0 < 8) | (x0 == 15)] = 0  # opened up to x = 8, plus an isolated bin ahead
    assert dft.front(bin_width=2.0) == 8.0
    dft.onset_step[(x0 >= 8) & (x0 < 10) & (np.arange(x0.size) % 2 == 0)] = 0  # half of the next bin
    assert dft.front(bin_width=2.0) == 10.0
