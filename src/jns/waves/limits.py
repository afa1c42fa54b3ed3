"""The limits of a wave run: the highest drive frequency, the stable time step, the memory of its
channel (the checks of a wave request: :class:`jns.requests.WaveRequest`)."""

from __future__ import annotations

import math
import os

from jns.errors import JnsError
from jns.matrices import damping_matrix, spectral_norm, stiffness_matrix
from jns.waves.channel import Channel
from jns.waves.protocol import MAX_PHASE_SPEED, channel_length

# a LAMMPS run whose drive period takes more steps than this (dt far below what the network
# needs: the protocol's dt resolves it) would run for at least n_min + n_delay such periods
MAX_PERIOD_STEPS = 10**7
# above every disk network's highest frequency: sqrt(lambda_max(K')) <= sqrt(2 z_max) (K' is at
# most the contact graph's Laplacian, pre-stress only lowers it), z_max < 10 contacts for these
# disk sizes (measured tops 2.3 to 2.5); below it, the channel's own top is checked (check_stability)
OMEGA_HAT_MAX = math.sqrt(2 * 10)
# below every highest frequency of the networks jns packing makes, for a drive planned before
# its packing exists: the two-tile channels of 3169 packings (N 10 to 400, P_hat 1e-5 to 0.5,
# up to 700 seeds, either spring model) measured 1.99 (2 of 710 at N = 10, P_hat 0.001) to
# 2.52, 2.15 or more from N = 20 and 2.28 from N = 100 (small tiles have more cut contacts)
BAND_TOP_FLOOR = 1.9
BYTES_PER_CHANNEL_PARTICLE = (
    2e3  # measured peak memory of wave runs per channel particle (jns.plan.memory_mb)
)
MAX_NODE_MEMORY = 2**40  # bytes: a config's runs must fit in a node this large (1 TiB)


def machine_memory() -> int:
    """This machine's physical memory in bytes."""
    return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")


def max_channel_particles(memory: float | None = None) -> int:
    """The largest channel a wave run may build in ``memory`` bytes (default: this machine's):
    half of it at the measured memory per particle."""
    memory = machine_memory() if memory is None else memory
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


def channel_particles(n_tile: float, tile_length: float, omega_hat: float, tiles) -> float:
    """The particles of the longest channel a wave run may build from a tile of ``n_tile``
    particles and length ``tile_length``: the trial channel of 10 wavelengths at c = 1
    (jns.waves.run.estimate_waves, at least 4 tiles) or the run's own (``tiles``, or --tiles
    auto's length at the fastest plausible phase speed), one tile more for the rounding."""
    wavelength = 2 * math.pi / omega_hat
    run = tiles * tile_length if tiles != "auto" else channel_length(MAX_PHASE_SPEED * wavelength, 0.0, 1.0)
    longest = max(10 * wavelength, 4 * tile_length, run) + tile_length
    return longest / tile_length * n_tile


def stable_time_step(omega_max: float, damping_rate: float) -> float:
    """The velocity-Verlet stability limit (2 / omega_max)(sqrt(1 + xi^2) - xi) of a damped
    oscillator of highest frequency ``omega_max``, xi = ``damping_rate`` / (2 omega_max) (the
    central-difference bound; damping_rate = gamma_hat lambda_max(Gamma'))."""
    xi = damping_rate / (2 * omega_max)
    return 2 / omega_max / (math.hypot(1, xi) + xi)  # 1 / (sqrt(1 + xi^2) + xi): no overflow


# the longest time step a low-frequency drive may take, as a share of the stability limit: the
# network's fast modes (the start-up transient's) stay well inside it
STABLE_SHARE = 0.5


def drive_time_step(omega_hat: float, dt: float, dt_omega: float, dt_stable: float) -> float:
    """The largest time step of a drive at ``omega_hat``: ``dt`` at ``dt_omega`` and above; below,
    the step of the same drive phase per step, dt dt_omega / omega_hat, up to
    :data:`STABLE_SHARE` of ``dt_stable`` (never below ``dt``). The time-stepped network differs
    from the continuous one by O(omega_hat dt) (docs/methods.md, "What the integrator solves"),
    so a slow drive is resolved as well with longer steps."""
    return max(dt, min(dt * dt_omega / omega_hat, STABLE_SHARE * dt_stable))


def network_limits(channel: Channel, gamma_hat: float, springs: str) -> tuple[float, float]:
    """(omega_max, dt_stable): the network's highest frequency sqrt(lambda_max(K')) and the
    :func:`stable_time_step` of its damping."""
    omega_max = math.sqrt(spectral_norm(stiffness_matrix(channel.contacts, channel.n, springs)))
    damping_rate = (
        gamma_hat * spectral_norm(damping_matrix(channel.contacts, channel.n)) if gamma_hat > 0 else 0.0
    )
    return omega_max, stable_time_step(omega_max, damping_rate)


def planned_limits(gamma_hat: float) -> tuple[float, float]:
    """(omega_max, dt_stable) that hold for every packing jns packing makes, before it exists:
    :data:`BAND_TOP_FLOOR` for the highest frequency (a drive below it propagates), and the
    stable time step of the fastest and most damped disk network (lambda_max of K' and of
    Gamma' at most OMEGA_HAT_MAX^2: the contact graph's Laplacian bound)."""
    return BAND_TOP_FLOOR, stable_time_step(OMEGA_HAT_MAX, gamma_hat * OMEGA_HAT_MAX**2)


def check_drive(
    gamma_hat: float, omega_hat: float, dt: float | None, limits: tuple[float, float], planned: bool = False
) -> float:
    """Refuse a drive at or above the highest frequency, or an unstable time step (``dt`` None:
    no time stepping), of ``limits`` (:func:`network_limits` of a channel, or ``planned``:
    :func:`planned_limits`, before the packing exists); the stable limit of dt."""
    omega_max, dt_stable = limits
    if omega_hat >= omega_max:
        if planned:
            raise JnsError(
                f"omega_hat {omega_hat:.4g} is at or above {omega_max:g}, below which every packing of "
                "jns packing propagates waves (BAND_TOP_FLOOR: the packing's own highest frequency, "
                "known once it exists, lies above): lower the ratio or set waves.omega_hat_max"
            )
        raise JnsError(
            f"omega_hat {omega_hat} is above the network's highest frequency {omega_max:.4g}: no wave propagates"
        )
    if dt is not None and dt >= dt_stable:
        if planned:
            raise JnsError(
                f"time step {dt} may be unstable at gamma_hat {gamma_hat}: below {dt_stable:.4g} it is "
                f"stable on every disk network (highest frequency at most {OMEGA_HAT_MAX:.3g})"
            )
        raise JnsError(
            f"time step {dt} is unstable for this network: it must be below {dt_stable:.4g} "
            f"(highest frequency {omega_max:.4g}, gamma_hat {gamma_hat})"
        )
    return dt_stable


def check_stability(
    channel: Channel,
    gamma_hat: float,
    omega_hat: float,
    dt: float | None,
    springs: str,
    limits: tuple[float, float] | None = None,
) -> float:
    """:func:`check_drive` on ``channel``'s limits (``limits``: its :func:`network_limits`, when
    known)."""
    return check_drive(gamma_hat, omega_hat, dt, limits or network_limits(channel, gamma_hat, springs))
