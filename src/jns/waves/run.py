"""Wave runs of ``jns wave``: size the channel, solve (LAMMPS or frequency domain), measure.

Both solvers share the channel, the springs, the dashpots and the fits; only the source of the
per-particle amplitudes and phases differs. A sweep of one packing (:func:`run_sweep`) builds
its channels as the first tiles of the longest, and shares each drive's elimination of them
(:class:`ChannelCache`).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field, replace

import numpy as np

from jns import space
from jns.packings.physics import Packing, packing_fraction, packing_record
from jns.waves.channel import Channel, first_tiles, packing_period, plan_for_length, tile_channel
from jns.waves.coherent import Slabs, measure_fields, slab_fields, slab_width
from jns.waves.fits import measure, measured_k
from jns.waves.frequency import SharedEliminations, SteadyState, steady_states
from jns.waves.limits import check_stability, drive_time_step, network_limits
from jns.waves.protocol import MAX_PHASE_SPEED, PROTOCOL, Protocol, channel_length, drive_amplitude
from jns.waves.quality import bragg_index, near_bragg


@dataclass(frozen=True)
class Settings:
    """The choices of a wave run (``jns wave``'s options): ``tiles`` (a whole number, or "auto":
    :func:`plan_for_wave`), ``springs`` and ``dashpots`` (:data:`jns.matrices.SPRING_MODELS`,
    :data:`jns.matrices.DASHPOT_MODELS`), ``solver`` (lammps or frequency), ``unwrap``
    (:data:`jns.waves.fits.UNWRAP_MODES`) and the ``protocol``."""

    tiles: int | str = "auto"
    springs: str = "unstressed"
    dashpots: str = "full"
    solver: str = "lammps"
    unwrap: str = "slabs"
    protocol: Protocol = PROTOCOL

    @property
    def dt(self) -> float | None:
        """The largest time step of the run at omega_hat >= the protocol's dt_omega (slower drives
        step longer: :func:`jns.waves.limits.drive_time_step`); None: the frequency solver takes none."""
        return self.protocol.dt if self.solver == "lammps" else None


@dataclass(frozen=True)
class Drive:
    """The drive of a run: the contact damping, the frequency and the wall's displacement
    amplitude A (:func:`jns.waves.protocol.drive_amplitude`)."""

    gamma_hat: float
    omega_hat: float
    amplitude: float


@dataclass
class WaveEstimate:
    """Frequency-domain estimates on a trial channel: wavenumber, attenuation, group velocity."""

    k_hat: float
    alpha_hat: float
    group_velocity: float

    @property
    def wavelength(self) -> float:
        return 2 * math.pi / self.k_hat


class ChannelCache:
    """The channels of one packing by plan (tiles, length), for the runs of a sweep.

    A channel of whole tiles is the first tiles of the longest one built so far
    (:func:`jns.waves.channel.first_tiles`: the same channel, without a contact search); the
    ``keep`` channels asked for last are kept (a sweep asks for the same trial and run
    channels at neighbouring drives), the network's limits (two tiles) by gamma_hat and the
    packing's record (:func:`jns.packings.physics.packing_record`). The
    frequency solves of one drive share the elimination of their channels' common first tiles
    (``eliminations``: :class:`jns.waves.frequency.SharedEliminations`).
    """

    def __init__(self, packing: Packing, keep: int = 4):
        self.packing, self.keep = packing, keep
        self.longest: Channel | None = None
        self.recent: dict[tuple, Channel] = {}
        self.limits: dict[tuple, tuple[float, float]] = {}
        self.eliminations = SharedEliminations()
        self.record = packing_record(packing)

    def check_stability(self, gamma_hat: float, omega_hat: float, dt: float | None, springs: str) -> float:
        """:func:`jns.waves.limits.check_stability` on two tiles: the same bulk network as any longer
        channel (to ~1e-5); on a packing made of copies of a block along x, two blocks
        (:func:`jns.waves.channel.packing_period`: the same network, not two copies of it all)."""
        period = packing_period(self.packing)
        two_tiles = self.channel((1, 2 * period) if 2 * period <= self.packing.box[0] else (2, None))
        if (gamma_hat, springs) not in self.limits:
            self.limits[gamma_hat, springs] = network_limits(two_tiles, gamma_hat, springs)
        return check_stability(two_tiles, gamma_hat, omega_hat, dt, springs, self.limits[gamma_hat, springs])

    def channel(self, plan: tuple[int, float | None]) -> Channel:
        tiles, length = plan
        channel = self.recent.pop(plan, None)
        if channel is None and length is not None:  # cut from a long packing
            channel = tile_channel(self.packing, tiles, length)
        elif channel is None:
            if self.longest is None or self.longest.tiles < tiles:
                self.longest = tile_channel(self.packing, tiles)
            channel = self.longest if tiles == self.longest.tiles else first_tiles(self.longest, tiles)
        self.recent[plan] = channel
        while len(self.recent) > self.keep:
            del self.recent[next(iter(self.recent))]
        return channel


def estimate_waves(
    packing: Packing,
    polarizations,
    gamma_hat: float,
    omega_hat: float,
    settings: Settings = Settings(),
    *,
    group_velocity: str | None = None,
    cache: ChannelCache | None = None,
) -> dict[str, WaveEstimate]:
    """k_hat and alpha_hat from a frequency-domain solve on a channel of 10 wavelengths at c = 1
    (jns.waves.frequency), and the group velocity d omega / d k, for each of ``polarizations``
    (one factorisation per frequency serves them all), with the settings' springs, dashpots and
    protocol. ``group_velocity`` (default: secant for the LAMMPS solver, tangent for the
    frequency solver):

    * ``secant``: 2 delta omega / (k(omega + delta omega) - k(omega - delta omega)) from two
      more solves, delta = 0.05 (smooth over the scattering regime's noisy dispersion: the
      LAMMPS runs' time gate moves with it);
    * ``tangent``: the same with delta = 1e-3 from the one factorisation, the phases
      phi +- delta omega d phi / d omega (d phi / d omega = Im(U' / U), U' = dU / d omega) fitted
      over the particles of the fit at omega: the local slope of the fitted k (the frequency
      solver only records it).

    Where the k fit fails or gives a phase speed above ``MAX_PHASE_SPEED``, k_hat falls back
    to omega_hat (c = 1); where the alpha fit fails, alpha_hat falls back to 0; and a group
    velocity outside [c/2, 2c] (c the phase speed: dispersion is noisy in the scattering
    regime) to c.
    """
    cache = cache or ChannelCache(packing)
    trial = cache.channel(plan_for_length(packing, 10 * 2 * math.pi / omega_hat, min_tiles=4))
    if group_velocity is None:
        group_velocity = "secant" if settings.solver == "lammps" else "tangent"
    tangent = group_velocity == "tangent"
    relative_step = 1e-3 if tangent else 0.05

    def fits_at(omega, derivative=False):
        return trial_fits(trial, polarizations, gamma_hat, omega, settings, cache, derivative)

    states, at = fits_at(omega_hat, derivative=tangent)
    if tangent:
        x0 = trial.position[:, 0]
        k_shifted = {
            pol: tangent_wavenumbers(x0, state, at[pol][1], pol, relative_step * omega_hat)
            for pol, state in states.items()
        }
    else:
        up, down = (fits_at(omega_hat * factor)[1] for factor in (1 + relative_step, 1 - relative_step))
        k_shifted = {pol: [up[pol][0]["k_hat"], down[pol][0]["k_hat"]] for pol in polarizations}
    return {
        pol: plausible_estimate(at[pol][0], k_shifted[pol], omega_hat, relative_step) for pol in polarizations
    }


def trial_fits(
    trial: Channel,
    polarizations,
    gamma_hat: float,
    omega: float,
    settings: Settings,
    cache: ChannelCache,
    derivative: bool = False,
) -> tuple[dict[str, SteadyState], dict[str, tuple[dict, np.ndarray]]]:
    """The steady states of ``trial`` driven at ``omega`` (unit amplitude, ``derivative``: with
    dU / d omega) and their fits (:func:`jns.waves.fits.measure`) over the particles before
    the absorber, as (states, (fit, fit region)) by polarization."""
    states = steady_states(
        trial,
        polarizations,
        gamma_hat,
        omega,
        amplitude=1.0,
        springs=settings.springs,
        derivative=derivative,
        dashpots=settings.dashpots,
        shared=cache.eliminations,
    )
    x0 = trial.position[:, 0]
    return states, {
        pol: measure(
            x0,
            state.amplitude,
            state.phase,
            pol,
            omega,
            1.0,
            x0 < state.absorber_start,
            protocol=settings.protocol,
        )
        for pol, state in states.items()
    }


def tangent_wavenumbers(
    x0: np.ndarray, state: SteadyState, keep: np.ndarray, polarization, step: float
) -> list[float]:
    """k_hat at omega +- ``step`` to first order: the fit over ``keep`` (the fit region at omega,
    whose amplitudes the shifted fits keep) of the phases phi +- step d phi / d omega, with
    d phi / d omega = Im(U' / U) from the state's derivative U'."""
    slope = np.imag(
        np.divide(
            state.derivative,
            state.displacement,
            out=np.zeros_like(state.derivative),
            where=state.displacement != 0,
        )
    )  # d phi / d omega
    return [
        measured_k(x0, state.amplitude, state.phase + sign * step * slope, keep, polarization)
        for sign in (1, -1)
    ]


def plausible_estimate(fit: dict, k_shifted, omega_hat: float, relative_step: float) -> WaveEstimate:
    """The :class:`WaveEstimate` of a trial ``fit`` and its k_hat at omega (1 +- relative_step)
    (``k_shifted``), with the fallbacks of :func:`estimate_waves`."""
    plausible = np.isfinite(fit["k_hat"]) and fit["k_hat"] * MAX_PHASE_SPEED > omega_hat
    k_hat = fit["k_hat"] if plausible else omega_hat
    alpha_hat = fit["alpha_hat"] if np.isfinite(fit["alpha_hat"]) and fit["alpha_hat"] > 0 else 0.0
    phase_speed = omega_hat / k_hat
    k_up, k_down = k_shifted
    group = 2 * relative_step * omega_hat / (k_up - k_down) if k_up != k_down else np.nan
    if not (np.isfinite(group) and 0.5 * phase_speed <= group <= 2 * phase_speed):
        group = phase_speed
    return WaveEstimate(float(k_hat), float(alpha_hat), float(group))


def plan_for_wave(
    packing: Packing, estimate: WaveEstimate, protocol: Protocol = PROTOCOL
) -> tuple[int, float | None]:
    """``--tiles auto``: the channel of the wave ``estimate``, of
    :func:`jns.waves.protocol.channel_length` (:func:`jns.waves.channel.plan_for_length`: whole
    tiles, or a long packing cut to it), as (tiles, length) for
    :func:`jns.waves.channel.tile_channel`."""
    return plan_for_length(packing, channel_length(estimate.wavelength, estimate.alpha_hat, 1.0, protocol))


@dataclass
class Response:
    """What either solver gives for one polarization: per-particle amplitudes and phases (N, dim),
    DFT periods per particle (-1 for the steady state), the displacement snapshot, the particles
    usable in the fits, and the solver's own run attributes."""

    amplitude: np.ndarray
    phase: np.ndarray
    n_cycles: np.ndarray
    snapshot: np.ndarray
    usable: np.ndarray
    attrs: dict = field(default_factory=dict)


def lammps_response(run, protocol: Protocol) -> Response:
    """The :class:`Response` of a :class:`jns.waves.lammps.DrivenRun`: particles with at least
    the protocol's n_min whole periods are usable."""
    return Response(
        run.amplitude,
        run.phase,
        run.n_cycles,
        run.displacement,
        run.n_cycles >= protocol.n_min,
        {
            "dt": run.dt,
            "stride": run.stride,
            "steps": run.steps,
            "arrival": run.arrival,
            "front": run.front,
            "front_speed": run.front_speed,
        },
    )


def steady_state_response(state, channel: Channel) -> Response:
    """The :class:`Response` of a :class:`jns.waves.frequency.SteadyState`: particles before the
    absorber are usable."""
    return Response(
        state.amplitude,
        state.phase,
        np.full(channel.n, -1),
        state.displacement.real,
        channel.position[:, 0] < state.absorber_start,
        {"absorber_start": state.absorber_start},
    )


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


def run_waves(
    packing: Packing,
    polarizations,
    gamma_hat: float,
    omega_hat: float,
    settings: Settings = Settings(),
    *,
    progress: Callable[[str], None] | None = None,
    cache: ChannelCache | None = None,
) -> dict[str, WaveResult]:
    """Drive channels tiled from ``packing`` along each of ``polarizations`` and fit their waves
    (request already validated; either solver takes a 2D or a 3D packing).

    Each polarization gets the channel of its own plan (``--tiles auto``: shear waves are
    shorter than compression waves), the same for both solvers. The frequency solver factorises
    each distinct channel once, for all the polarizations that share it (all of them, with a
    fixed ``tiles``). ``cache`` (a sweep's) gives the channels; the results do not depend on it.
    The settings' ``protocol`` sets the gates, filters, channel sizing and the largest time step.
    """
    start = time.perf_counter()
    cache = cache or ChannelCache(packing)
    drive = Drive(gamma_hat, omega_hat, drive_amplitude(cache.record["P_hat"]))
    dt_stable = cache.check_stability(gamma_hat, omega_hat, settings.dt, settings.springs)
    estimates = estimate_waves(packing, polarizations, gamma_hat, omega_hat, settings, cache=cache)
    plans = {
        pol: plan_for_wave(packing, estimate, settings.protocol)
        if settings.tiles == "auto"
        else (settings.tiles, None)
        for pol, estimate in estimates.items()
    }
    channels = {plan: cache.channel(plan) for plan in dict.fromkeys(plans.values())}
    base = run_record(packing, cache.record, drive, settings, dt_stable)
    if settings.solver == "lammps":
        by_polarization = {pol: channels[plan] for pol, plan in plans.items()}
        protocol = settings.protocol
        step = drive_time_step(omega_hat, protocol.dt, protocol.dt_omega, dt_stable)
        timed = replace(settings, protocol=replace(protocol, dt=step))
        responses = lammps_responses(by_polarization, drive, timed, estimates, progress)
    else:
        responses = steady_state_responses(channels, plans, drive, settings, cache, progress)
    results = {}
    for pol, response in responses.items():
        channel, estimate = channels[plans[pol]], estimates[pol]
        fit, in_fit, slabs = measure_response(
            response, channel, pol, estimate, drive, settings, base["x_period"]
        )
        attrs = {
            "polarization": pol,
            **base,
            "tiles": channel.tiles,
            "channel_length": float(channel.box[0]),
            "N_particles": channel.n,
            "estimated_k_hat": estimate.k_hat,
            "estimated_alpha_hat": estimate.alpha_hat,
            "estimated_group_velocity": estimate.group_velocity,
            **response.attrs,
            **fit,
            "wall_seconds": time.perf_counter() - start,
        }
        results[pol] = WaveResult(
            channel,
            response.amplitude,
            response.phase,
            response.n_cycles,
            response.snapshot,
            in_fit,
            slabs,
            attrs,
        )
    return results


def run_record(packing: Packing, record: dict, drive: Drive, settings: Settings, dt_stable: float) -> dict:
    """The attributes every run of one ``drive`` of ``packing`` shares: the drive, the packing
    (``record``: :func:`jns.packings.physics.packing_record`; its tiling, phi and number
    density), the settings and the stable time step."""
    return {
        "gamma_hat": drive.gamma_hat,
        "omega_hat": drive.omega_hat,
        **record,
        "drive_amplitude": drive.amplitude,
        "tiles_requested": str(settings.tiles),
        "tile_length": float(packing.box[0]),
        "x_period": packing_period(packing),
        "N_tile": packing.n,
        "aspect": float(packing.attrs.get("aspect", packing.box[0] / packing.box[1])),
        "phi": packing_fraction(packing.diameter, packing.box),
        "number_density": packing.n / space.periodic(packing.box).volume,
        "springs": settings.springs,
        "dashpots": settings.dashpots,
        "solver": settings.solver,
        "unwrap": settings.unwrap,
        "dt_stable": dt_stable,
    }


def lammps_responses(
    channels: dict[str, Channel],
    drive: Drive,
    settings: Settings,
    estimates: dict[str, WaveEstimate],
    progress: Callable[[str], None] | None,
) -> dict[str, Response]:
    """The :class:`Response` of each polarization from its LAMMPS run on its channel
    (``channels`` by polarization), the time gate moving at its estimated group velocity."""
    from jns.waves.lammps import drive_channel

    responses = {}
    for pol, channel in channels.items():
        if progress:
            progress(f"wave: {pol}, {_describe(channel)}")
        run = drive_channel(
            channel,
            pol,
            drive.gamma_hat,
            drive.omega_hat,
            amplitude=drive.amplitude,
            protocol=settings.protocol,
            springs=settings.springs,
            expected_speed=estimates[pol].group_velocity,
            progress=progress,
        )
        responses[pol] = lammps_response(run, settings.protocol)
    return responses


def steady_state_responses(
    channels: dict[tuple, Channel],
    plans: dict,
    drive: Drive,
    settings: Settings,
    cache: ChannelCache,
    progress: Callable[[str], None] | None,
) -> dict[str, Response]:
    """The :class:`Response` of each polarization of ``plans`` from the steady state of its
    channel (``channels`` by plan): one factorisation per channel, for all the polarizations
    that share it, the drives' eliminations shared through ``cache``."""
    responses = {}
    for plan, channel in channels.items():
        sharing = [pol for pol in plans if plans[pol] == plan]
        if progress:
            progress(f"wave: {' and '.join(map(str, sharing))}, {_describe(channel)}")
        states = steady_states(
            channel,
            sharing,
            drive.gamma_hat,
            drive.omega_hat,
            amplitude=drive.amplitude,
            springs=settings.springs,
            dashpots=settings.dashpots,
            shared=cache.eliminations,
        )
        for pol, state in states.items():
            responses[pol] = steady_state_response(state, channel)
    return responses


def measure_response(
    response: Response,
    channel: Channel,
    polarization,
    estimate: WaveEstimate,
    drive: Drive,
    settings: Settings,
    period: float,
) -> tuple[dict, np.ndarray, Slabs]:
    """Every fit of one run's ``response`` on ``channel`` (the per-particle fits, where their
    region ends, the Bragg index of the channel's ``period`` along x, the coherent, diffuse
    and converted fields), its fit region and its slab fields."""
    x0, amplitude, phase, usable = channel.position[:, 0], response.amplitude, response.phase, response.usable
    omega_hat, protocol = drive.omega_hat, settings.protocol
    fit, in_fit = measure(
        x0, amplitude, phase, polarization, omega_hat, drive.amplitude, usable, settings.unwrap, protocol
    )
    # where the per-particle fit region ends: on a long packing tiled to reach the channel's
    # length (or made of copies of a block), a region past one copy measures a tiling
    # (jns.waves.quality.run_filter)
    fit["fit_end"] = float(x0[in_fit].max()) if in_fit.any() else math.nan
    # the channel's period: its tile, or the packing's own block (an imported tiling)
    fit["bragg_index"] = bragg_index(float(fit["k_hat"]), period, float(channel.box[0]) / period)
    fit["near_bragg"] = int(near_bragg(fit["bragg_index"]))
    slabs = coherent_slabs(x0, amplitude, phase, usable, (estimate.k_hat, fit["k_hat"]))
    along = space.polarization_axis(polarization, channel.dim)
    fit.update(
        slab_width=slabs.width,
        **measure_fields(slabs, along, omega_hat, protocol.floor * drive.amplitude, protocol.fit_fraction),
    )
    return fit, in_fit, slabs


def coherent_slabs(
    x0: np.ndarray, amplitude: np.ndarray, phase: np.ndarray, usable: np.ndarray, wavenumbers
) -> Slabs:
    """The slab fields (:func:`jns.waves.coherent.slab_fields`) of a run's per-particle amplitudes and
    phases, in slabs fine enough for the largest finite positive of ``wavenumbers`` (the
    estimate and the per-particle fit: the shorter wavelength is the safer one)."""
    k_hat = max((k for k in wavenumbers if np.isfinite(k) and k > 0), default=np.nan)
    return slab_fields(x0, amplitude * np.exp(1j * phase), slab_width(k_hat), usable)


def _describe(channel: Channel) -> str:
    layout = f"{channel.tiles} tiles" if channel.tiles > 1 else "one packing"
    return f"channel of {layout}, {channel.n} particles, length {channel.box[0]:.0f}"


def run_sweep(
    packing: Packing,
    polarizations,
    drives,
    settings: Settings = Settings(),
    *,
    progress: Callable[[str], None] | None = None,
) -> Iterator[tuple[int, dict[str, WaveResult]]]:
    """:func:`run_waves` for each (gamma_hat, omega_hat) of ``drives``, sharing one
    :class:`ChannelCache` (the same results as separate runs): (index in ``drives``, results),
    the lowest omega_hat (the longest channels) first, so that the first channels built serve
    the later ones. Every drive's stability is checked before the first run."""
    cache = ChannelCache(packing)
    for gamma_hat, omega_hat in drives:
        cache.check_stability(gamma_hat, omega_hat, settings.dt, settings.springs)
    for index in sorted(range(len(drives)), key=lambda i: (drives[i][1], drives[i][0])):
        yield (
            index,
            run_waves(packing, polarizations, *drives[index], settings, progress=progress, cache=cache),
        )


def run_wave(
    packing: Packing, polarization: str, gamma_hat: float, omega_hat: float, **options
) -> WaveResult:
    """:func:`run_waves` for one polarization, with ``options`` the fields of :class:`Settings`."""
    return run_waves(packing, (polarization,), gamma_hat, omega_hat, Settings(**options))[polarization]
