"""One wave run of ``jns wave``: size the channel, solve (LAMMPS or frequency domain), measure.

Both solvers share the channel, the springs, the dashpots and the fits; only the source of the
per-particle amplitudes and phases differs.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from jns.channel import Channel, tile_channel
from jns.packing import Packing, pressure_hat
from jns.wave_frequency import steady_state
from jns.waves import (
    N_MIN,
    channel_length,
    check_stability,
    drive_amplitude,
    measure,
)


@dataclass
class WaveEstimate:
    """Frequency-domain estimates on a trial channel: wavenumber, attenuation, group velocity."""

    k_hat: float
    alpha_hat: float
    group_velocity: float

    @property
    def wavelength(self) -> float:
        return 2 * math.pi / self.k_hat


def estimate_wave(packing: Packing, polarization: str, gamma_hat: float, omega_hat: float, springs: str,
                  relative_step: float = 0.05) -> WaveEstimate:
    """k_hat and alpha_hat from a frequency-domain solve on a channel of 10 wavelengths at c = 1
    (jns.wave_frequency), and the group velocity d omega / d k from two more at omega (1 +- step).

    Where a fit fails, k_hat falls back to omega_hat (c = 1), alpha_hat to 0, and a group
    velocity outside [c/2, 2c] (c the phase speed: dispersion is noisy in the scattering regime)
    to c.
    """
    tile = float(packing.box[0])
    trial = tile_channel(packing, max(4, math.ceil(10 * 2 * math.pi / omega_hat / tile)))
    x0 = trial.position[:, 0]

    def fit_at(omega):
        state = steady_state(trial, polarization, gamma_hat, omega, amplitude=1.0, springs=springs)
        fit, _ = measure(x0, state.amplitude, state.phase, polarization, omega, 1.0, usable=x0 < state.absorber_start)
        return fit

    fit = fit_at(omega_hat)
    k_hat = fit["k_hat"] if np.isfinite(fit["k_hat"]) and fit["k_hat"] > 0 else omega_hat
    alpha_hat = fit["alpha_hat"] if np.isfinite(fit["alpha_hat"]) and fit["alpha_hat"] > 0 else 0.0
    phase_speed = omega_hat / k_hat
    k_up = fit_at(omega_hat * (1 + relative_step))["k_hat"]
    k_down = fit_at(omega_hat * (1 - relative_step))["k_hat"]
    group = 2 * relative_step * omega_hat / (k_up - k_down) if k_up != k_down else np.nan
    if not (np.isfinite(group) and 0.5 * phase_speed <= group <= 2 * phase_speed):
        group = phase_speed
    return WaveEstimate(float(k_hat), float(alpha_hat), float(group))


def plan_tiles(packing: Packing, estimate: WaveEstimate) -> int:
    """``--tiles auto``: enough tiles for :func:`jns.waves.channel_length`."""
    return max(2, math.ceil(channel_length(estimate.wavelength, estimate.alpha_hat, 1.0) / float(packing.box[0])))


@dataclass
class WaveResult:
    channel: Channel
    amplitude: np.ndarray
    phase: np.ndarray
    n_cycles: np.ndarray
    snapshot: np.ndarray
    in_fit: np.ndarray
    attrs: dict


def run_wave(packing: Packing, polarization: str, gamma_hat: float, omega_hat: float, *, tiles="auto",
             springs: str = "unstressed", dt: float = 0.05, solver: str = "lammps", unwrap: str = "slabs",
             progress: Callable[[str], None] | None = None) -> WaveResult:
    """Drive a channel tiled from ``packing`` and fit its wave (request already validated)."""
    start = time.perf_counter()
    p_hat = pressure_hat(packing.contacts().overlap, packing.n)
    drive = drive_amplitude(p_hat)
    # the network's limits from two tiles: the same bulk network as any longer channel (to ~1e-5)
    dt_stable = check_stability(tile_channel(packing, 2), gamma_hat, omega_hat, dt if solver == "lammps" else None, springs)
    estimate = estimate_wave(packing, polarization, gamma_hat, omega_hat, springs)
    n_tiles = plan_tiles(packing, estimate) if tiles == "auto" else tiles
    channel = tile_channel(packing, n_tiles)
    if progress:
        progress(f"wave: channel of {n_tiles} tiles, {channel.n} particles, length {channel.box[0]:.0f}")
    x0 = channel.position[:, 0]
    attrs = {"polarization": polarization, "gamma_hat": gamma_hat, "omega_hat": omega_hat, "P_hat": p_hat,
             "P_hat_target": packing.attrs.get("P_hat_target", p_hat), "drive_amplitude": drive, "tiles": n_tiles,
             "tiles_requested": str(tiles), "tile_length": channel.tile_length, "N_tile": packing.n,
             "N_particles": channel.n, "springs": springs, "solver": solver, "unwrap": unwrap, "dt_stable": dt_stable,
             "estimated_k_hat": estimate.k_hat, "estimated_alpha_hat": estimate.alpha_hat,
             "estimated_group_velocity": estimate.group_velocity}
    if solver == "lammps":
        from jns.wave_lammps import drive_channel

        run = drive_channel(channel, polarization, gamma_hat, omega_hat, amplitude=drive, dt_max=dt, springs=springs,
                            expected_speed=estimate.group_velocity, progress=progress)
        amplitude, phase, n_cycles, snapshot = run.amplitude, run.phase, run.n_cycles, run.displacement
        usable = n_cycles >= N_MIN
        attrs.update(dt=run.dt, stride=run.stride, steps=run.steps, arrival=run.arrival, front=run.front,
                     front_speed=run.front_speed)
    else:
        state = steady_state(channel, polarization, gamma_hat, omega_hat, amplitude=drive, springs=springs)
        amplitude, phase, snapshot = state.amplitude, state.phase, state.displacement.real
        n_cycles = np.full(channel.n, -1)
        usable = x0 < state.absorber_start
        attrs["absorber_start"] = state.absorber_start
    fit, in_fit = measure(x0, amplitude, phase, polarization, omega_hat, drive, usable, unwrap)
    attrs.update(fit)
    attrs["wall_seconds"] = time.perf_counter() - start
    return WaveResult(channel, amplitude, phase, n_cycles, snapshot, in_fit, attrs)
