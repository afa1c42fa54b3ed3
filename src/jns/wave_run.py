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

from jns.channel import POLARIZATIONS, Channel, channel_plan, tile_channel
from jns.coherent import Slabs, measure_fields, slab_fields, slab_width
from jns.packing import Packing, packing_fraction, pressure_hat
from jns.wave_frequency import steady_states
from jns.waves import (
    FIT_FRACTION,
    FLOOR,
    N_MIN,
    bragg_index,
    near_bragg,
    channel_length,
    check_stability,
    drive_amplitude,
    measure,
)


# no wave of these networks is this fast (compression: c_hat of about 1 and below); a faster
# fitted phase speed is a failed fit (shear phases mixed with compression), whose wavelength
# would ask for a needlessly long channel
MAX_PHASE_SPEED = 2.0


@dataclass
class WaveEstimate:
    """Frequency-domain estimates on a trial channel: wavenumber, attenuation, group velocity."""

    k_hat: float
    alpha_hat: float
    group_velocity: float

    @property
    def wavelength(self) -> float:
        return 2 * math.pi / self.k_hat


def estimate_waves(packing: Packing, polarizations, gamma_hat: float, omega_hat: float, springs: str,
                   relative_step: float = 0.05) -> dict[str, WaveEstimate]:
    """k_hat and alpha_hat from a frequency-domain solve on a channel of 10 wavelengths at c = 1
    (jns.wave_frequency), and the group velocity d omega / d k from two more at omega (1 +- step),
    for each of ``polarizations`` (one factorisation per frequency serves them all).

    Where the k fit fails or gives a phase speed above ``MAX_PHASE_SPEED``, k_hat falls back
    to omega_hat (c = 1); where the alpha fit fails, alpha_hat falls back to 0; and a group
    velocity outside [c/2, 2c] (c the phase speed: dispersion is noisy in the scattering
    regime) to c.
    """
    trial = tile_channel(packing, *channel_plan(packing, 10 * 2 * math.pi / omega_hat, min_tiles=4))
    x0 = trial.position[:, 0]

    def fits_at(omega):
        states = steady_states(trial, polarizations, gamma_hat, omega, amplitude=1.0, springs=springs)
        return {pol: measure(x0, state.amplitude, state.phase, pol, omega, 1.0, usable=x0 < state.absorber_start)[0]
                for pol, state in states.items()}

    at, up, down = (fits_at(omega_hat * factor) for factor in (1, 1 + relative_step, 1 - relative_step))
    estimates = {}
    for pol in polarizations:
        fit = at[pol]
        plausible = np.isfinite(fit["k_hat"]) and fit["k_hat"] * MAX_PHASE_SPEED > omega_hat
        k_hat = fit["k_hat"] if plausible else omega_hat
        alpha_hat = fit["alpha_hat"] if np.isfinite(fit["alpha_hat"]) and fit["alpha_hat"] > 0 else 0.0
        phase_speed = omega_hat / k_hat
        k_up, k_down = up[pol]["k_hat"], down[pol]["k_hat"]
        group = 2 * relative_step * omega_hat / (k_up - k_down) if k_up != k_down else np.nan
        if not (np.isfinite(group) and 0.5 * phase_speed <= group <= 2 * phase_speed):
            group = phase_speed
        estimates[pol] = WaveEstimate(float(k_hat), float(alpha_hat), float(group))
    return estimates


def plan_channel(packing: Packing, estimate: WaveEstimate) -> tuple[int, float | None]:
    """``--tiles auto``: a channel of :func:`jns.waves.channel_length` (whole tiles, or a long
    packing cut to it), as (tiles, length) for :func:`jns.channel.tile_channel`."""
    return channel_plan(packing, channel_length(estimate.wavelength, estimate.alpha_hat, 1.0))


@dataclass
class WaveResult:
    channel: Channel
    amplitude: np.ndarray
    phase: np.ndarray
    n_cycles: np.ndarray
    snapshot: np.ndarray
    in_fit: np.ndarray
    slabs: Slabs
    attrs: dict


def run_waves(packing: Packing, polarizations, gamma_hat: float, omega_hat: float, *, tiles="auto",
              springs: str = "unstressed", dt: float = 0.05, solver: str = "lammps", unwrap: str = "slabs",
              progress: Callable[[str], None] | None = None) -> dict[str, WaveResult]:
    """Drive channels tiled from ``packing`` along each of ``polarizations`` and fit their waves
    (request already validated).

    Each polarization gets the channel of its own plan (``--tiles auto``: shear waves are
    shorter than compression waves), the same for both solvers. The frequency solver factorises
    each distinct channel once, for all the polarizations that share it (all of them, with a
    fixed ``tiles``).
    """
    start = time.perf_counter()
    p_hat = pressure_hat(packing.contacts().overlap, packing.n)
    drive = drive_amplitude(p_hat)
    # the network's limits from two tiles: the same bulk network as any longer channel (to ~1e-5)
    dt_stable = check_stability(tile_channel(packing, 2), gamma_hat, omega_hat, dt if solver == "lammps" else None, springs)
    estimates = estimate_waves(packing, polarizations, gamma_hat, omega_hat, springs)
    plans = {pol: plan_channel(packing, estimate) if tiles == "auto" else (tiles, None)
             for pol, estimate in estimates.items()}
    channels = {plan: tile_channel(packing, *plan) for plan in dict.fromkeys(plans.values())}
    base = {"gamma_hat": gamma_hat, "omega_hat": omega_hat, "P_hat": p_hat,
            "P_hat_target": packing.attrs.get("P_hat_target", p_hat), "drive_amplitude": drive,
            "tiles_requested": str(tiles), "tile_length": float(packing.box[0]), "N_tile": packing.n,
            "aspect": float(packing.attrs.get("aspect", packing.box[0] / packing.box[1])),
            "N": packing.attrs.get("n_generated", packing.n), "phi": packing_fraction(packing.diameter, packing.box),
            "number_density": packing.n / float(packing.box[0] * packing.box[1]),
            "springs": springs, "solver": solver, "unwrap": unwrap, "dt_stable": dt_stable}
    fields = {}  # polarization -> (amplitude, phase, n_cycles, snapshot, usable, solver attrs)
    if solver == "lammps":
        from jns.wave_lammps import drive_channel

        for pol in polarizations:
            channel = channels[plans[pol]]
            if progress:
                progress(f"wave: {pol}, {_describe(channel)}")
            run = drive_channel(channel, pol, gamma_hat, omega_hat, amplitude=drive, dt_max=dt, springs=springs,
                                expected_speed=estimates[pol].group_velocity, progress=progress)
            fields[pol] = (run.amplitude, run.phase, run.n_cycles, run.displacement, run.n_cycles >= N_MIN,
                           {"dt": run.dt, "stride": run.stride, "steps": run.steps, "arrival": run.arrival,
                            "front": run.front, "front_speed": run.front_speed})
    else:
        for plan, channel in channels.items():
            sharing = [pol for pol in polarizations if plans[pol] == plan]
            if progress:
                progress(f"wave: {' and '.join(sharing)}, {_describe(channel)}")
            states = steady_states(channel, sharing, gamma_hat, omega_hat, amplitude=drive, springs=springs)
            for pol, state in states.items():
                fields[pol] = (state.amplitude, state.phase, np.full(channel.n, -1), state.displacement.real,
                               channel.position[:, 0] < state.absorber_start, {"absorber_start": state.absorber_start})
    results = {}
    for pol, (amplitude, phase, n_cycles, snapshot, usable, solver_attrs) in fields.items():
        channel, estimate = channels[plans[pol]], estimates[pol]
        fit, in_fit = measure(channel.position[:, 0], amplitude, phase, pol, omega_hat, drive, usable, unwrap)
        fit["bragg_index"] = bragg_index(fit["k_hat"], channel.tile_length, channel.tiles)
        fit["near_bragg"] = int(near_bragg(fit["bragg_index"]))
        slabs = coherent_slabs(channel.position[:, 0], amplitude, phase, usable, (estimate.k_hat, fit["k_hat"]))
        fit.update(slab_width=slabs.width,
                   **measure_fields(slabs, POLARIZATIONS[pol], omega_hat, FLOOR * drive, FIT_FRACTION))
        attrs = {"polarization": pol, **base, "tiles": channel.tiles, "channel_length": float(channel.box[0]),
                 "N_particles": channel.n, "estimated_k_hat": estimate.k_hat, "estimated_alpha_hat": estimate.alpha_hat,
                 "estimated_group_velocity": estimate.group_velocity, **solver_attrs, **fit,
                 "wall_seconds": time.perf_counter() - start}
        results[pol] = WaveResult(channel, amplitude, phase, n_cycles, snapshot, in_fit, slabs, attrs)
    return results


def coherent_slabs(x0: np.ndarray, amplitude: np.ndarray, phase: np.ndarray, usable: np.ndarray,
                   wavenumbers) -> Slabs:
    """The slab fields (:func:`jns.coherent.slab_fields`) of a run's per-particle amplitudes and
    phases, in slabs fine enough for the largest finite positive of ``wavenumbers`` (the
    estimate and the per-particle fit: the shorter wavelength is the safer one)."""
    k_hat = max((k for k in wavenumbers if np.isfinite(k) and k > 0), default=np.nan)
    return slab_fields(x0, amplitude * np.exp(1j * phase), slab_width(k_hat), usable)


def _describe(channel: Channel) -> str:
    layout = f"{channel.tiles} tiles" if channel.tiles > 1 else "one packing"
    return f"channel of {layout}, {channel.n} particles, length {channel.box[0]:.0f}"


def run_wave(packing: Packing, polarization: str, gamma_hat: float, omega_hat: float, **options) -> WaveResult:
    """:func:`run_waves` for one polarization."""
    return run_waves(packing, (polarization,), gamma_hat, omega_hat, **options)[polarization]
