"""Frequency-domain steady state of a driven channel: one sparse complex linear system.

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

A tiled channel's bulk tiles (between the wall's tile and the absorber) are all the same, so
:func:`solve_tiled` eliminates them one by one with a single shared factorisation and small
dense matrices, and factorises only the tail (absorber and fixed end) as a whole; any other
channel gets one sparse LU (:func:`solve_global`). Both give the same U to round-off (tested).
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
    the bare channel, reflections included. Channels with 3 bulk tiles or more are solved tile
    by tile (:func:`solve_tiled`), others by one sparse LU of the whole channel
    (:func:`solve_global`).
    """
    n = channel.n
    length = float(channel.box[0])
    layer = length / 3 if layer is None else layer
    eta_max = 2.0 * omega_hat if eta_max is None else eta_max
    blocks = stiffness_blocks(channel.contacts, springs) + 1j * omega_hat * gamma_hat * np.eye(2)
    drag = np.repeat(absorber_drag(channel.position[:, 0], length, layer, eta_max), 2)
    diagonal = 1j * omega_hat * drag - omega_hat**2
    wall_dof = np.repeat(channel.wall, 2)
    prescribed = np.zeros((2 * n, len(polarizations)), dtype=complex)
    for column, polarization in enumerate(polarizations):
        prescribed[np.flatnonzero(wall_dof)[POLARIZATIONS[polarization]::2], column] = -1j * amplitude
    bulk = _bulk_tiles(channel, diagonal)
    if bulk:
        displacement = solve_tiled(channel, blocks, diagonal, prescribed, bulk)
    else:
        displacement = solve_global(channel, blocks, diagonal, prescribed)
    return {polarization: SteadyState(displacement[:, column].reshape(n, 2), float(omega_hat), length - layer)
            for column, polarization in enumerate(polarizations)}


def factorise(matrix: sp.spmatrix):
    """The sparse LU of a complex symmetric dynamic matrix (SuperLU)."""
    # long thin channels: a symmetric minimum-degree ordering keeps the fill near banded
    return spla.splu(matrix.tocsc(), permc_spec="MMD_AT_PLUS_A", options={"SymmetricMode": True},
                     diag_pivot_thresh=0.01, panel_size=4)


def solve_global(channel: Channel, blocks: np.ndarray, diagonal: np.ndarray, prescribed: np.ndarray) -> np.ndarray:
    """U (2N, k) of (assemble(blocks) + diag(diagonal)) U = 0 on the free degrees of freedom,
    U = ``prescribed`` (2N, k) on the wall and the fixed end: one sparse LU of the channel."""
    dynamic = assemble(channel.contacts, blocks, channel.n) + sp.diags(diagonal)
    free = np.repeat(channel.free, 2)
    solver = factorise(dynamic[free][:, free])
    displacement = prescribed.copy()
    displacement[free] = solver.solve(np.ascontiguousarray(-(dynamic @ prescribed)[free]))
    return displacement


def _bulk_tiles(channel: Channel, diagonal: np.ndarray) -> int:
    """The number b of leading tiles 0..b-1 that the tile-by-tile solver can take: a channel of
    T identical tiles, each coupled only to its neighbours, whose tiles 1..b-1 are bulk (no
    absorber, no wall or fixed particle, the same shift on the diagonal); 0 if there are fewer
    than 3 such tiles or the channel is not tiled that way."""
    tiles = channel.tiles
    per_tile = channel.n // tiles
    if tiles < 4 or per_tile * tiles != channel.n:
        return 0
    tile_i, tile_j = channel.contacts.i // per_tile, channel.contacts.j // per_tile
    low, high = np.minimum(tile_i, tile_j), np.maximum(tile_i, tile_j)
    inside = np.bincount(low[low == high], minlength=tiles)
    across = np.bincount(low[high > low], minlength=tiles)[:-1]
    if np.any(high - low > 1) or np.any(inside != inside[0]) or np.any(across != across[0]) or across[0] == 0:
        return 0
    crossing = np.concatenate([channel.contacts.i[high > low], channel.contacts.j[high > low]])
    if (channel.wall | channel.fixed)[crossing].any():
        return 0
    shift = diagonal.reshape(tiles, 2 * per_tile)
    same = np.all(shift == shift[1], axis=1) & ~(channel.wall | channel.fixed).reshape(tiles, per_tile).any(axis=1)
    bulk = 1
    while bulk < tiles - 1 and same[bulk]:
        bulk += 1
    return bulk if bulk >= 3 else 0


def solve_tiled(channel: Channel, blocks: np.ndarray, diagonal: np.ndarray, prescribed: np.ndarray,
                bulk_tiles: int) -> np.ndarray:
    """:func:`solve_global` for a channel whose tiles 1..b-1 are identical bulk tiles
    (b = ``bulk_tiles``, from :func:`_bulk_tiles`), by block elimination from the wall.

    The matrix is block tridiagonal: A_0 (the wall's tile), the bulk A (tiles 1..b-1), then the
    tail (tiles b..T-1: the absorber and the fixed end) as one block; the coupling C between
    neighbouring tiles is the same everywhere, nonzero only between the right-edge degrees of
    freedom R of a tile and the left-edge ones L of the next. Eliminating tiles from the wall
    onwards gives Schur complements S_t = A_t - P_L E_t P_L^T with E_t = C_RL^T (S_{t-1}^{-1})_RR
    C_RL, a dense update on L only; by the Woodbury identity every bulk tile then needs only
    one sparse factorisation of A, shared by all of them, and small dense matrices. The tail,
    with its update, is one sparse LU.
    """
    tiles, bulk = channel.tiles, bulk_tiles
    m = 2 * (channel.n // tiles)
    k = prescribed.shape[1]
    tile_i, tile_j = channel.contacts.i // (m // 2), channel.contacts.j // (m // 2)
    free = np.repeat(channel.free, 2)

    def assembled(touching: np.ndarray) -> sp.csr_matrix:
        return assemble(channel.contacts.subset(touching), blocks[touching], channel.n).tocsr()

    def diagonal_block(assembled_matrix: sp.csr_matrix, start: int, stop: int) -> sp.csr_matrix:
        """The block of tiles start..stop-1, its diagonal shift added, prescribed rows and
        columns replaced by the identity's."""
        rows = slice(m * start, m * stop)
        block = assembled_matrix[rows][:, rows] + sp.diags(diagonal[rows])
        keep = sp.diags(free[rows].astype(float))
        return (keep @ block @ keep + sp.diags((~free[rows]).astype(float))).tocsr()

    # tiles 0, 1 and 2 with every contact touching them: A_0, the bulk A = A_1, C = A_12
    near = assembled((tile_i <= 2) | (tile_j <= 2))
    coupling = near[m:2 * m][:, 2 * m:3 * m]
    pattern = coupling.tocoo()
    right, left = np.unique(pattern.row), np.unique(pattern.col)
    coupling_rl = coupling[right][:, left].toarray()
    first = factorise(diagonal_block(near, 0, 1))
    bulk_lu = factorise(diagonal_block(near, 1, 2))
    edges = np.zeros((m, len(left) + len(right)), dtype=complex)
    edges[left, np.arange(len(left))] = 1
    edges[right, len(left) + np.arange(len(right))] = 1
    z = bulk_lu.solve(edges)  # A^{-1} [P_L P_R]
    z_left, z_right = z[:, :len(left)], z[:, len(left):]
    g_ll, g_rl, g_lr, g_rr = z_left[left], z_left[right], z_right[left], z_right[right]

    # the wall's displacement moved to the right-hand side (only tile 0 holds prescribed values)
    rhs = -((near[:m][:, :m] + sp.diags(diagonal[:m])) @ prescribed[:m])
    rhs[~free[:m]] = prescribed[:m][~free[:m]]
    q_first = first.solve(np.ascontiguousarray(rhs))
    # forward: the update E_t and reduced right-hand side P_L^T r_t that tile t receives
    edge_inverse = first.solve(edges[:, len(left):])[right]  # W_0 = (S_0^{-1})_RR
    update, reduced = coupling_rl.T @ edge_inverse @ coupling_rl, -coupling_rl.T @ q_first[right]
    kernels, sigmas = {}, {}
    for t in range(1, bulk):
        kernels[t] = np.linalg.solve((np.eye(len(left)) - g_ll @ update).T, update.T).T  # E (I - G_LL E)^{-1}
        sigmas[t] = reduced + kernels[t] @ (g_ll @ reduced)  # S_t^{-1} P_L rho = Z_L sigma
        edge_inverse = g_rr + g_rl @ kernels[t] @ g_lr  # W_t = (S_t^{-1})_RR
        update, reduced = coupling_rl.T @ edge_inverse @ coupling_rl, -coupling_rl.T @ (g_rl @ sigmas[t])
    # the tail: S = A_tail - P_L E P_L^T, one sparse LU
    tail_matrix = diagonal_block(assembled((tile_i >= bulk) | (tile_j >= bulk)), bulk, tiles)
    rows, cols = np.meshgrid(left, left, indexing="ij")
    size = tail_matrix.shape[0]
    tail_matrix = tail_matrix - sp.coo_matrix((update.ravel(), (rows.ravel(), cols.ravel())), shape=(size, size))
    tail_rhs = np.zeros((size, k), dtype=complex)
    tail_rhs[left] = reduced
    tail_solution = factorise(tail_matrix).solve(tail_rhs)
    # back substitution towards the wall
    solution = np.empty((2 * channel.n, k), dtype=complex)
    solution[m * bulk:] = tail_solution
    next_left = tail_solution[left]
    for t in range(bulk - 1, 0, -1):
        pushed = coupling_rl @ next_left
        x = z_left @ (sigmas[t] - kernels[t] @ (g_lr @ pushed)) - z_right @ pushed
        solution[m * t:m * (t + 1)] = x
        next_left = x[left]
    solution[:m] = q_first - first.solve(edges[:, len(left):] @ (coupling_rl @ next_left))
    return solution


def steady_state(channel: Channel, polarization: str, gamma_hat: float, omega_hat: float, **options) -> SteadyState:
    """:func:`steady_states` for one polarization."""
    return steady_states(channel, (polarization,), gamma_hat, omega_hat, **options)[polarization]
