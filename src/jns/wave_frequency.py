"""Frequency-domain steady state of a driven channel: one sparse complex linear solve.

The channel obeys M u'' + gamma_hat Gamma' u' + K' u = 0 on its free particles, the wall
moves as A sin(omega t) along the drive and the far end is fixed (M = I). At steady state
u(t) = Re(U exp(i omega t)), and the free particles' complex amplitudes solve

    (K' - omega^2 I + i omega (gamma_hat Gamma' + H))_ff U_f = -(K' + i omega gamma_hat Gamma')_fw U_w,

with U_w = -i A on the wall's drive component (A sin = Re(-i A exp(i omega t))). In the
convention of ``jns.dft`` (u = |U| cos(omega t + arg U)) the amplitude is |U| and the phase
arg U, so the same fits apply.

H is an absorbing layer over the last part of the channel: an on-site drag eta(x) (a dashpot
to the lab frame, absent in the physical model) rising as a cubic from 0 to ``eta_max`` over
``layer`` length. A drag absorbs at every frequency (its decay rate eta / 2c does not vanish
as omega -> 0, unlike the contact dashpots'), and a smooth rise over many wavelengths reflects
little. The far-end wave never returns to the fit region, as in a time-domain run stopped
before the reflection.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from jns.channel import POLARIZATIONS, Channel
from jns.matrices import assemble, stiffness_blocks

@dataclass
class SteadyState:
    """Complex displacement amplitudes U (N, 2) of every particle (wall and fixed end included)."""

    displacement: np.ndarray
    omega_hat: float
    absorber_start: float

    @property
    def amplitude(self) -> np.ndarray:
        return np.abs(self.displacement)

    @property
    def phase(self) -> np.ndarray:
        return np.angle(self.displacement)


def absorber_drag(x0: np.ndarray, length: float, layer: float, eta_max: float) -> np.ndarray:
    """The on-site drag eta(x0): 0 before ``length - layer``, then eta_max s^3, s in [0, 1]."""
    s = np.clip((x0 - (length - layer)) / layer, 0.0, 1.0) if layer > 0 else np.zeros_like(x0)
    return eta_max * s**3


def steady_states(channel: Channel, polarizations, gamma_hat: float, omega_hat: float, *, amplitude: float,
                  springs: str = "unstressed", layer: float | None = None,
                  eta_max: float | None = None) -> dict[str, SteadyState]:
    """Steady-state responses of ``channel`` to its wall driven at ``omega_hat`` along each of
    ``polarizations``: one factorisation serves them all (only the right-hand side differs).

    ``layer`` (default: a third of the channel) and ``eta_max`` (default 2 omega_hat, a decay
    length of about one wavelength at the layer's end) set the absorber; ``layer = 0`` gives
    the bare channel, reflections included.
    """
    n = channel.n
    length = float(channel.box[0])
    layer = length / 3 if layer is None else layer
    eta_max = 2.0 * omega_hat if eta_max is None else eta_max
    blocks = stiffness_blocks(channel.contacts, springs) + 1j * omega_hat * gamma_hat * np.eye(2)
    drag = np.repeat(absorber_drag(channel.position[:, 0], length, layer, eta_max), 2)
    dynamic = assemble(channel.contacts, blocks, n) + sp.diags(1j * omega_hat * drag - omega_hat**2)
    wall_dof = np.repeat(channel.wall, 2)
    free_dof = np.repeat(channel.free, 2)
    # the channel is long and thin: a symmetric minimum-degree ordering keeps the fill near banded
    solver = spla.splu(dynamic[free_dof][:, free_dof].tocsc(), permc_spec="MMD_AT_PLUS_A",
                       options={"SymmetricMode": True}, diag_pivot_thresh=0.01, panel_size=4)
    states = {}
    for polarization in polarizations:
        displacement = np.zeros(2 * n, dtype=complex)
        displacement[np.flatnonzero(wall_dof)[POLARIZATIONS[polarization]::2]] = -1j * amplitude
        displacement[free_dof] = solver.solve(-(dynamic @ displacement)[free_dof])
        states[polarization] = SteadyState(displacement.reshape(n, 2), float(omega_hat), length - layer)
    return states


def steady_state(channel: Channel, polarization: str, gamma_hat: float, omega_hat: float, **options) -> SteadyState:
    """:func:`steady_states` for one polarization."""
    return steady_states(channel, (polarization,), gamma_hat, omega_hat, **options)[polarization]
