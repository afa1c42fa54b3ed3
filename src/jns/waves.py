"""A wave run from request to result: validation, stability, channel length, measurement.

Conventions (d = m = kappa = 1): the wall's displacement amplitude is A = P_hat / 100 (the
paper's). The protocol of a run, its gates, filters and channel sizing, is one
:class:`Protocol` (``PROTOCOL``: the paper's); the solvers, the DFT and the fits receive it.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

from jns.channel import POLARIZATIONS, Channel
from jns.errors import JnsError
from jns.fits import UNWRAP_MODES, fit_region, fit_wave, transverse_ratio
from jns.matrices import SPRING_MODELS, damping_matrix, stiffness_matrix
from jns.modes import spectral_norm


@dataclass(frozen=True)
class Protocol:
    """The protocol of a driven wave run (Appendices A and B), thresholds relative to the wall's
    displacement amplitude A (the paper's absolute 1e-6 and 3e-7 at P_hat = 0.1, A = 1e-3, so
    that the filters mean the same at every pressure).

    trigger : the motion gate: a particle's DFT gate opens once |u| > trigger A.
    floor : the amplitude floor of the fits, floor A.
    n_min : particles with fewer whole periods in their DFT window are left out of the fits.
    n_delay : whole periods a particle's window waits after its gates open.
    arrival_fraction : a run ends when the wave has reached this fraction of the channel.
    fit_fraction : the fits keep the first this fraction of the x0 range above the floor.
    fit_wavelengths : ``--tiles auto``: the fit region spans this many wavelengths.
    dt : the largest time step (from the time-step convergence test, tests/test_wave_lammps.py).
    """

    trigger: float = 1e-3
    floor: float = 3e-4
    n_min: int = 5
    n_delay: int = 3
    arrival_fraction: float = 0.9
    fit_fraction: float = 0.5
    fit_wavelengths: float = 5
    dt: float = 0.05


PROTOCOL = Protocol()
SOLVERS = ("lammps", "frequency")
# Bragg reflection by the tiling: k L_tile / pi within this of a whole number m >= 1.
# From the frequency-domain scan of studies/bragg_band.py: near k L / pi = 1 the amplitude R^2
# falls to its minimum and alpha_hat stalls, and it dips again near 2.
BRAGG_BAND = 0.1
# cross-validation of the solvers: the coherent regime and the agreement asked there
COHERENT_R2 = 0.95
SOLVER_AGREEMENT = 0.02


# a LAMMPS run whose drive period takes more steps than this (dt far below what the network
# needs: the protocol's dt resolves it) would run for at least n_min + n_delay such periods
MAX_PERIOD_STEPS = 10**7
# contacts damped this hard relax 10^4 times slower than they oscillate: no wave to measure (the
# paper's range is 0.001 to 0.25)
GAMMA_HAT_MAX = 1e4
BYTES_PER_CHANNEL_PARTICLE = (
    2e3  # measured peak memory of wave runs per channel particle (jns.plan.memory_mb)
)
MAX_NODE_MEMORY = 2**40  # bytes: a config's runs must fit in a node this large (1 TiB)


def max_channel_particles(memory: float | None = None) -> int:
    """The largest channel a wave run may build in ``memory`` bytes (default: this machine's):
    half of it at the measured memory per particle."""
    memory = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") if memory is None else memory
    return int(0.5 * memory / BYTES_PER_CHANNEL_PARTICLE)


def check_channel_particles(particles: float, memory: float | None = None) -> None:
    """Refuse a channel of more particles than :func:`max_channel_particles` (``memory``)."""
    limit = max_channel_particles(memory)
    where = "this machine's memory" if memory is None else f"{memory / 2**30:.0f} GiB of memory"
    if not particles <= limit:
        raise JnsError(
            f"the channel would hold about {particles:.3g} particles, more than {where} allows "
            f"({limit:.3g}): raise omega_hat or lower the tiles"
        )


def check_run_size(packing, omega_hat: float, tiles) -> None:
    """Refuse a wave run whose longest channel would not fit in memory: the trial channel of
    10 wavelengths at c = 1 (jns.wave_run.estimate_waves, at least 4 tiles) or the run's own
    (``tiles``, or --tiles auto's length at the fastest plausible phase speed)."""
    from jns.wave_run import MAX_PHASE_SPEED

    tile = float(packing.box[0])
    wavelength = 2 * math.pi / omega_hat
    run = tiles * tile if tiles != "auto" else channel_length(MAX_PHASE_SPEED * wavelength, 0.0, 1.0)
    longest = max(10 * wavelength, 4 * tile, run) + tile
    check_channel_particles(longest / tile * packing.n)


def drive_amplitude(p_hat: float) -> float:
    return p_hat / 100


def validate_wave_request(
    polarization: str,
    gamma_hat: float,
    omega_hat: float,
    tiles,
    springs: str,
    dt: float,
    solver: str = "lammps",
    unwrap: str = "slabs",
) -> None:
    """One-line errors for requests that cannot make a wave run."""
    if polarization not in POLARIZATIONS:
        raise JnsError(f"unknown polarization {polarization!r}: choose compression or shear")
    if not math.isfinite(gamma_hat) or gamma_hat < 0 or gamma_hat > GAMMA_HAT_MAX:
        raise JnsError(f"gamma_hat must be >= 0 and at most {GAMMA_HAT_MAX:g}, got {gamma_hat}")
    if not math.isfinite(omega_hat) or omega_hat <= 0:
        raise JnsError(f"omega_hat must be > 0, got {omega_hat}")
    if tiles != "auto" and (isinstance(tiles, bool) or not isinstance(tiles, int) or tiles < 1):
        raise JnsError(f"tiles must be an integer >= 1 or 'auto', got {tiles!r}")
    if springs not in SPRING_MODELS:
        raise JnsError(f"unknown spring model {springs!r}: choose one of {', '.join(SPRING_MODELS)}")
    if not math.isfinite(dt) or dt <= 0:
        raise JnsError(f"the time step must be > 0, got {dt}")
    if solver == "lammps" and not 2 * math.pi / omega_hat / dt <= MAX_PERIOD_STEPS:
        raise JnsError(
            f"a drive period of omega_hat {omega_hat} at time step {dt} takes more than "
            f"{MAX_PERIOD_STEPS:.0e} steps: raise omega_hat or dt"
        )
    if unwrap not in UNWRAP_MODES:
        raise JnsError(f"unknown unwrap mode {unwrap!r}: choose slabs or particles")
    if solver not in SOLVERS:
        raise JnsError(f"unknown solver {solver!r}: choose lammps or frequency")


def network_limits(channel: Channel, gamma_hat: float, springs: str) -> tuple[float, float]:
    """(omega_max, dt_stable): the network's highest frequency sqrt(lambda_max(K')) and the
    velocity-Verlet stability limit (2 / omega_max)(sqrt(1 + xi^2) - xi) of a damped oscillator,
    xi = gamma_hat lambda_max(Gamma') / (2 omega_max) (the central-difference bound)."""
    omega_max = math.sqrt(spectral_norm(stiffness_matrix(channel.contacts, channel.n, springs)))
    damping_rate = (
        gamma_hat * spectral_norm(damping_matrix(channel.contacts, channel.n)) if gamma_hat > 0 else 0.0
    )
    xi = damping_rate / (2 * omega_max)
    return omega_max, 2 / omega_max / (math.hypot(1, xi) + xi)  # 1 / (sqrt(1 + xi^2) + xi): no overflow


def check_stability(
    channel: Channel,
    gamma_hat: float,
    omega_hat: float,
    dt: float | None,
    springs: str,
    limits: tuple[float, float] | None = None,
) -> float:
    """Refuse a drive above the network's highest frequency or an unstable time step (``dt``
    None: no time stepping); the stable limit of dt. ``limits``: the channel's
    :func:`network_limits`, when known."""
    omega_max, dt_stable = limits or network_limits(channel, gamma_hat, springs)
    if omega_hat >= omega_max:
        raise JnsError(
            f"omega_hat {omega_hat} is above the network's highest frequency {omega_max:.4g}: no wave propagates"
        )
    if dt is not None and dt >= dt_stable:
        raise JnsError(
            f"time step {dt} is unstable for this network: it must be below {dt_stable:.4g} "
            f"(highest frequency {omega_max:.4g}, gamma_hat {gamma_hat})"
        )
    return dt_stable


def channel_length(
    wavelength: float, alpha_hat: float, amplitude: float, protocol: Protocol = PROTOCOL
) -> float:
    """The channel length --tiles auto asks for, behind a front at the protocol's arrival
    fraction: the shorter of

    * n_min + n_delay periods of accumulation plus a fit region of fit_wavelengths wavelengths
      (the first fit_fraction of the usable range): about 20 wavelengths;
    * the same accumulation plus the whole decay of the amplitude to the floor.
    """
    p = protocol
    accumulate = (p.n_min + p.n_delay) * wavelength
    by_wavelengths = accumulate + p.fit_wavelengths * wavelength / p.fit_fraction
    by_decay = accumulate + (math.log(1 / p.floor) / alpha_hat if alpha_hat > 0 else math.inf)
    return min(by_wavelengths, by_decay) / p.arrival_fraction


def measure(
    x0: np.ndarray,
    amplitude: np.ndarray,
    phase: np.ndarray,
    polarization: str,
    omega_hat: float,
    drive: float,
    usable: np.ndarray | None = None,
    unwrap: str = "slabs",
    protocol: Protocol = PROTOCOL,
) -> tuple[dict, np.ndarray]:
    """The fits of Appendix B on the drive's component (the protocol's floor and fit fraction),
    and the transverse ratio; (results, fit-region mask). ``usable`` (e.g. n_cycles >= n_min)
    preselects the particles."""
    along = POLARIZATIONS[polarization]
    usable = np.ones(len(x0), bool) if usable is None else usable
    polarized = np.where(usable, amplitude[:, along], np.nan)
    fit = fit_wave(
        x0,
        polarized,
        phase[:, along],
        omega_hat,
        amplitude_floor=protocol.floor * drive,
        fit_fraction=protocol.fit_fraction,
        unwrap=unwrap,
    )
    keep = fit_region(x0, polarized, protocol.floor * drive, protocol.fit_fraction)
    fit["transverse_ratio"] = transverse_ratio(amplitude[:, along], amplitude[:, 1 - along], keep)
    return fit, keep


METHODS = ("paper", "coherent", "diffuse")
# per method: the attribute suffix of alpha_hat, k_hat, c_hat, r2_amplitude, r2_phase, and the
# count of what was fitted (particles, or slabs: jns.coherent)
METHOD_SUFFIX = {"paper": "", "coherent": "_coherent", "diffuse": "_diffuse"}
METHOD_COUNT = {"paper": "n_fit", "coherent": "n_slabs_coherent", "diffuse": "n_slabs_diffuse"}


def run_filter(attrs: dict, method: str = "paper") -> str:
    """Why a run's alpha_hat, k_hat and c_hat by ``method`` are unusable ('' if usable): the
    fit failed (fewer than 3 particles or slabs in its region), the wavenumber is not positive
    (no wave travels away from the wall; the diffuse field has none), the run ended at its step
    limit before the wave arrived, or the run has no such measurement (an older file)."""
    suffix, count = METHOD_SUFFIX[method], METHOD_COUNT[method]
    if count not in attrs:
        return "not measured"
    alpha, k = attrs.get(f"alpha_hat{suffix}", np.nan), attrs.get(f"k_hat{suffix}", np.nan)
    if attrs[count] < 3 or not (np.isfinite(alpha) and (method == "diffuse" or np.isfinite(k))):
        return "fit failed"
    if method != "diffuse" and k <= 0:
        return "k_hat <= 0"
    if attrs.get("arrival") == "step limit":
        return "step limit"
    return ""


def bragg_index(k_hat: float, tile_length: float, tiles: int) -> float:
    """k_hat L_tile / pi: a whole number m >= 1 is the m-th Bragg condition of the tiling; NaN
    for a channel of one tile (a cut long packing), which has no period along x."""
    return float(k_hat * tile_length / math.pi) if np.isfinite(k_hat) and tiles > 1 else np.nan


def near_bragg(index: float, band: float = BRAGG_BAND) -> bool:
    """Whether k L_tile / pi lies within ``band`` of a Bragg condition m >= 1."""
    return bool(np.isfinite(index) and index > 1 - band and abs(index - round(index)) < band)
