"""Frequency-domain steady state of a driven channel: one sparse complex linear system.

The channel obeys M u'' + gamma_hat Gamma' u' + K' u = 0 on its free particles, the wall
moves as A sin(omega t) along the drive and the far end is fixed (M = I). At steady state
u(t) = Re(U exp(i omega t)), and the free particles' complex amplitudes solve

    (K' - omega^2 I + i omega (gamma_hat Gamma' + H))_ff U_f = -(K' + i omega gamma_hat Gamma')_fw U_w,

with U_w = -i A on the wall's drive component, the axis of the polarization
(:func:`jns.space.polarization_axis`; A sin = Re(-i A exp(i omega t))). In the
convention of ``jns.waves.dft`` (u = |U| cos(omega t + arg U)) the amplitude is |U| and the phase
arg U, so the same fits apply.

H is an absorbing layer over the last part of the channel: an on-site drag eta(x) (a dashpot
to the lab frame, absent in the physical model) rising as a cubic from 0 to ``eta_max`` over
``layer`` length. A drag absorbs at every frequency (its decay rate eta / 2c does not vanish
as omega -> 0, unlike the contact dashpots'), and a smooth rise over many wavelengths reflects
little. The far-end wave never returns to the fit region, as in a time-domain run stopped
before the reflection.

A tiled channel's bulk tiles (between the wall's tile and the absorber) are all the same, so
:class:`TiledSolver` eliminates them one by one with a single shared factorisation and small
dense matrices; the tail (absorber and fixed end), whose tiles differ in their drag, is one
sparse LU that goes on eliminating tile after tile in one tile's order; any other channel gets
one sparse LU (:class:`GlobalSolver`). Both give the same U to round-off (tested).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from jns.errors import JnsError
from jns.matrices import assemble, damping_blocks, damping_times, stiffness_blocks
from jns.space import dof, polarization_axis
from jns.waves.channel import Channel, first_tiles


@dataclass
class SteadyState:
    """Complex displacement amplitudes U (N, dim) of every particle (wall and fixed end included)."""

    displacement: np.ndarray
    omega_hat: float
    absorber_start: float
    derivative: np.ndarray | None = None  # dU / d omega_hat (N, dim), when asked for

    @property
    def amplitude(self) -> np.ndarray:
        return np.abs(self.displacement)

    @property
    def phase(self) -> np.ndarray:
        return np.angle(self.displacement)


LAYOUTS = ("auto", "tiled", "global")


def absorber_drag(x0: np.ndarray, length: float, layer: float, eta_max: float) -> np.ndarray:
    """The on-site drag eta(x0): 0 before ``length - layer``, then eta_max s^3, s in [0, 1]."""
    s = np.clip((x0 - (length - layer)) / layer, 0.0, 1.0) if layer > 0 else np.zeros_like(x0)
    return eta_max * s**3


def steady_states(
    channel: Channel,
    polarizations,
    gamma_hat: float,
    omega_hat: float,
    *,
    amplitude: float,
    springs: str = "unstressed",
    layer: float | None = None,
    eta_max: float | None = None,
    derivative: bool = False,
    layout: str = "auto",
    dashpots: str = "full",
    shared: SharedEliminations | None = None,
) -> dict[str, SteadyState]:
    """Steady-state responses of ``channel`` to its wall driven at ``omega_hat`` along each of
    ``polarizations`` (names or axes: :func:`jns.space.polarization_axis`), by polarization: one
    factorisation serves them all (only the right-hand side differs).

    ``dashpots``: ``full`` (the paper's relative-velocity dashpots) or ``normal`` (along the
    contact normal only, the control of jns.matrices). ``layer`` (default: a third of the channel) and ``eta_max`` (default 2 omega_hat, a decay
    length of about one wavelength at the layer's end) set the absorber; ``layer = 0`` gives
    the bare channel, reflections included. ``layout``: ``auto`` solves channels with 3 bulk
    tiles or more (:func:`bulk_tiles`) tile by tile (:class:`TiledSolver`) and others by one
    sparse LU of the whole channel (:class:`GlobalSolver`); ``tiled`` or ``global`` asks for
    one of them (``tiled`` on a channel without 3 bulk tiles is an error). With ``derivative``, also dU / d omega_hat (the absorber moving
    with omega_hat when ``eta_max`` is its default) from the same factorisation: the solution
    of D(omega) U' = -(dD / d omega) U with U' = 0 on the wall and the fixed end, D the
    dynamical matrix. ``shared``: a :class:`SharedEliminations` that the tile-by-tile solves of
    successive calls on channels of one tiling at one drive share (the same U).
    """
    n, dim = channel.n, channel.dim
    length = float(channel.box[0])
    layer = length / 3 if layer is None else layer
    scaled = eta_max is None  # the default absorber scales with omega_hat
    eta_max = 2.0 * omega_hat if eta_max is None else eta_max
    drag = np.repeat(absorber_drag(channel.position[:, 0], length, layer, eta_max), dim)
    diagonal = 1j * omega_hat * drag - omega_hat**2
    prescribed = wall_drive(channel, polarizations, amplitude)
    if layout not in LAYOUTS:
        raise JnsError(f"unknown layout {layout!r}: choose one of {', '.join(LAYOUTS)}")
    # the contact part is K' + i omega gamma_hat Gamma'
    solver = channel_solver(channel, 1j * omega_hat * gamma_hat, diagonal, springs, dashpots, layout, shared)
    displacement = solver.solve(prescribed)
    slope = None
    if derivative:
        # dD / d omega: i gamma_hat Gamma' on the contacts, -2 omega + i d(omega eta) / d omega on the diagonal
        d_diagonal = (2j if scaled else 1j) * drag - 2 * omega_hat
        damped = damping_times(channel.contacts, displacement, dashpots)
        change = 1j * gamma_hat * damped + d_diagonal[:, None] * displacement
        slope = solver.solve(np.zeros_like(prescribed), -change)
    return {
        polarization: SteadyState(
            displacement[:, column].reshape(n, dim),
            float(omega_hat),
            length - layer,
            None if slope is None else slope[:, column].reshape(n, dim),
        )
        for column, polarization in enumerate(polarizations)
    }


def wall_drive(channel: Channel, polarizations, amplitude: float) -> np.ndarray:
    """The prescribed displacements (dim N, one column per polarization): -i ``amplitude`` on
    the wall particles' component along each polarization's axis, 0 elsewhere (the fixed end)."""
    prescribed = np.zeros((channel.dim * channel.n, len(polarizations)), dtype=complex)
    wall = np.flatnonzero(channel.wall)
    for column, polarization in enumerate(polarizations):
        prescribed[dof(wall, polarization_axis(polarization, channel.dim), channel.dim), column] = (
            -1j * amplitude
        )
    return prescribed


def channel_solver(
    channel: Channel,
    contact_factor: complex,
    diagonal: np.ndarray,
    springs: str,
    dashpots: str,
    layout: str,
    shared: SharedEliminations | None,
) -> TiledSolver | GlobalSolver:
    """The solver of ``layout`` (:func:`steady_states`) for the dynamical matrix K' +
    ``contact_factor`` Gamma' + diag(``diagonal``) of ``channel``."""
    bulk = bulk_tiles(channel, diagonal) if layout != "global" else 0
    if layout == "tiled" and not bulk:
        raise JnsError("the channel has fewer than 3 bulk tiles: it cannot be solved tile by tile")
    if not bulk:
        whole = contact_part(*contact_matrices(channel, springs, dashpots), contact_factor)
        return GlobalSolver(channel, whole, diagonal)
    # only the first three tiles and the tail enter: the rest is the first bulk tile's copies
    near, tail = (
        contact_part(*tiled_contact_matrices(channel, springs, dashpots, tiles), contact_factor)
        for tiles in ((0, 3), (bulk, channel.tiles))
    )
    return TiledSolver(channel, near, tail, diagonal, bulk, shared)


def contact_matrices(
    channel: Channel, springs: str, dashpots: str, particles: tuple[int, int] | None = None
) -> tuple[sp.csr_matrix, sp.csr_matrix]:
    """K' and Gamma' of ``channel`` (one sparsity pattern), assembled once per model and kept on
    the channel: the whole dim N x dim N matrices, or their rows and columns of the particles
    ``particles`` = (start, stop) only, from the contacts that touch them."""
    start, stop = particles or (0, channel.n)
    key = (springs, dashpots, start, stop)
    if key not in channel.matrices:
        contacts, whole = channel.contacts, (start, stop) == (0, channel.n)
        if not whole:
            i, j = contacts.i, contacts.j
            contacts = contacts.subset(((i >= start) & (i < stop)) | ((j >= start) & (j < stop)))
        # one assembly of K' + i Gamma': the parts sum separately, exactly as two assemblies would
        both = assemble(
            contacts, stiffness_blocks(contacts, springs) + 1j * damping_blocks(contacts, dashpots), channel.n
        )
        if not whole:
            dim = channel.dim
            both = both[dim * start : dim * stop][:, dim * start : dim * stop]
        channel.matrices[key] = tuple(
            sp.csr_matrix((part, both.indices, both.indptr), shape=both.shape)
            for part in (both.data.real, both.data.imag)
        )
    return channel.matrices[key]


def tiled_contact_matrices(
    channel: Channel, springs: str, dashpots: str, tiles: tuple[int, int]
) -> tuple[sp.csr_matrix, sp.csr_matrix]:
    """:func:`contact_matrices` on the rows and columns of the tiles ``tiles`` = (start, stop)
    of a channel of copies of one tile (:func:`repeats_one_tile`, at least 3 tiles), from the
    rows of its first three tiles' (:func:`tile_rows`) shifted tile by tile: no contact list
    or assembly of the channel. The same matrices, to the bit, when the tiles' contacts are
    copies (jns.waves.channel.tile_channel: tested)."""
    key = (springs, dashpots, "tiles", *tiles)
    if key not in channel.matrices:
        start, stop = tiles
        m = channel.dim * (channel.n // channel.tiles)
        rows, cols, data = [], [], []
        for t in range(start, stop):
            kind = 0 if t == 0 else 2 if t == channel.tiles - 1 else 1  # first, inner, last
            row, col, values = tile_rows(channel, springs, dashpots)[kind]
            rows.append(row + (t - start) * m)
            cols.append(col + (t - kind - start) * m)  # tile kind of the three is tile t here
            data.append(values)
        rows, cols, data = (np.concatenate(part) for part in (rows, cols, data))
        keep = (cols >= 0) & (cols < (stop - start) * m)  # the neighbours' columns outside
        size = (stop - start) * m
        indptr = np.concatenate([[0], np.cumsum(np.bincount(rows[keep], minlength=size))])
        indices = cols[keep].astype(np.int32)
        channel.matrices[key] = tuple(
            sp.csr_matrix((part, indices, indptr.astype(np.int32)), shape=(size, size))
            for part in (data[keep].real, data[keep].imag)
        )
    return channel.matrices[key]


def tile_rows(channel: Channel, springs: str, dashpots: str) -> list[tuple[np.ndarray, ...]]:
    """The entries (row in the tile, column in the first three tiles, K' + i Gamma') of the
    rows of the first tile, an inner one and the last of a channel of copies of one tile
    (:func:`repeats_one_tile`): those of tiles 0, 1 and 2 of its first three tiles
    (jns.waves.channel.first_tiles), in their order in the CSR rows of the general assembly."""
    key = (springs, dashpots, "tile rows")
    if key not in channel.matrices:
        three = first_tiles(channel, 3)
        stiffness, damping = contact_matrices(three, springs, dashpots)
        both = sp.csr_matrix((stiffness.data + 1j * damping.data, stiffness.indices, stiffness.indptr))
        m = channel.dim * (channel.n // channel.tiles)
        parts = []
        for kind in range(3):
            block = both[kind * m : (kind + 1) * m]
            parts.append((np.repeat(np.arange(m), np.diff(block.indptr)), block.indices, block.data))
        channel.matrices[key] = parts
    return channel.matrices[key]


def contact_part(stiffness: sp.csr_matrix, damping: sp.csr_matrix, factor: complex) -> sp.csr_matrix:
    """K' + ``factor`` Gamma' of :func:`contact_matrices`' pair (one pattern: no sparse addition)."""
    return sp.csr_matrix(
        (stiffness.data + factor * damping.data, stiffness.indices, stiffness.indptr), stiffness.shape
    )


def prescribed_identity(block: sp.csr_matrix, shift: np.ndarray, free: np.ndarray) -> sp.csr_matrix:
    """``block`` + diag(``shift``) on the free degrees of freedom, with the prescribed ones' rows
    and columns replaced by the identity's."""
    rows = np.repeat(np.arange(block.shape[0]), np.diff(block.indptr))
    keep = free[rows] & free[block.indices]
    indptr = np.concatenate([[0], np.cumsum(np.bincount(rows[keep], minlength=block.shape[0]))])
    masked = sp.csr_matrix((block.data[keep], block.indices[keep], indptr), block.shape)
    return (masked + sp.diags(np.where(free, shift, 1))).tocsr()


def factorise(matrix: sp.spmatrix, ordering: str = "MMD_AT_PLUS_A"):
    """The sparse LU of a complex symmetric dynamic matrix (SuperLU), its columns in SuperLU's
    ``ordering`` (``NATURAL``: as given)."""
    # long thin channels: a symmetric minimum-degree ordering keeps the fill near banded
    return spla.splu(
        matrix.tocsc(),
        permc_spec=ordering,
        options={"SymmetricMode": True},
        diag_pivot_thresh=0.01,
        panel_size=4,
    )


def elimination_sequence(lu) -> np.ndarray:
    """The degrees of freedom of a SuperLU factorisation in the order it eliminated them."""
    sequence = np.empty_like(lu.perm_c)
    sequence[lu.perm_c] = np.arange(len(sequence))
    return sequence


class OrderedLU:
    """The sparse LU of ``matrix`` eliminating its degrees of freedom in the sequence ``order``
    (first eliminated first), not in an ordering of SuperLU's own."""

    def __init__(self, matrix: sp.csr_matrix, order: np.ndarray):
        self.order = order
        self.lu = factorise(matrix[order][:, order], "NATURAL")

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        solution = np.empty_like(rhs, dtype=complex)
        solution[self.order] = self.lu.solve(np.ascontiguousarray(rhs[self.order]))
        return solution


def tile_order(tile: sp.csr_matrix, left: np.ndarray, right: np.ndarray) -> np.ndarray:
    """A tile's degrees of freedom in the sequence that eliminates a chain of such tiles one
    after the other with little fill: SuperLU's minimum degree on the tile's pattern with its
    edges ``left`` and ``right`` made cliques (the dense Schur complements a chain leaves there),
    the right edge last. Then eliminating tile t leaves only a dense update on the left edge
    of tile t + 1, as the bulk tiles' recursion does."""
    m = tile.shape[0]
    pattern = tile.tocoo()
    rows, cols = [pattern.row], [pattern.col]
    for edge in (left, right):
        edge_rows, edge_cols = np.meshgrid(edge, edge, indexing="ij")
        rows.append(edge_rows.ravel())
        cols.append(edge_cols.ravel())
    rows, cols = np.concatenate(rows), np.concatenate(cols)
    links = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), (m, m))
    links = ((links + links.T) != 0).astype(float)
    # the ordering depends on the pattern alone: any nonsingular values of it (diagonally dominant)
    sequence = elimination_sequence(factorise(links + sp.diags(np.asarray(links.sum(axis=1)).ravel() + 1)))
    on_right = np.zeros(m, dtype=bool)
    on_right[right] = True
    return np.concatenate([sequence[~on_right[sequence]], right])


class GlobalSolver:
    """One sparse LU of the channel's dynamical matrix ``contact_part`` + diag(diagonal) on its
    free degrees of freedom (``contact_part``: the contacts' K' + i omega gamma_hat Gamma')."""

    def __init__(self, channel: Channel, contact_part: sp.csr_matrix, diagonal: np.ndarray):
        self.dynamic = contact_part + sp.diags(diagonal)
        self.free = np.repeat(channel.free, channel.dim)
        self.lu = factorise(self.dynamic[self.free][:, self.free])

    def solve(self, prescribed: np.ndarray, source: np.ndarray | None = None) -> np.ndarray:
        """U (dim N, k) of D U = ``source`` (default 0) on the free degrees of freedom, U =
        ``prescribed`` (dim N, k) on the wall and the fixed end."""
        free = self.free
        displacement = prescribed.copy()
        rhs = -(self.dynamic @ prescribed)[free]
        if source is not None:
            rhs = rhs + source[free]
        displacement[free] = self.lu.solve(np.ascontiguousarray(rhs))
        return displacement


def bulk_tiles(channel: Channel, diagonal: np.ndarray) -> int:
    """The number b of leading tiles 0..b-1 that the tile-by-tile solver can take: a channel of
    T copies of one tile (:func:`repeats_one_tile`) whose tiles 1..b-1 are bulk (no absorber,
    no wall or fixed particle, the same shift on the diagonal) and whose wall and fixed
    particles have no contact across tiles; 0 if there are fewer than 3 such tiles or the
    channel is not tiled that way."""
    tiles = channel.tiles
    per_tile = channel.n // tiles
    if tiles < 4 or per_tile * tiles != channel.n or not repeats_one_tile(channel.contacts, per_tile, tiles):
        return 0
    i, j = channel.contacts.i, channel.contacts.j
    crossing = i // per_tile != j // per_tile
    if (channel.wall | channel.fixed)[np.concatenate([i[crossing], j[crossing]])].any():
        return 0
    shift = diagonal.reshape(tiles, channel.dim * per_tile)
    same = np.all(shift == shift[1], axis=1) & ~(channel.wall | channel.fixed).reshape(tiles, per_tile).any(
        axis=1
    )
    bulk = 1
    while bulk < tiles - 1 and same[bulk]:
        bulk += 1
    return bulk if bulk >= 3 else 0


def repeats_one_tile(contacts, per_tile: int, tiles: int) -> bool:
    """Whether ``contacts``, in their order (by i, then j: jns.contacts.touching), are those of a
    chain of ``tiles`` copies of one tile of ``per_tile`` particles (particle p of tile t
    numbered t ``per_tile`` + p): each inside a tile or between neighbours, some between them,
    and each tile's contacts inside it, to the next tile and to the previous one the same
    sequence of pairs (by the particles' places in their tiles) as every other tile's."""
    tile = contacts.i // per_tile
    place, other = contacts.i - tile * per_tile, contacts.j - tile * per_tile  # other: j from tile's start
    if np.any(np.diff(tile) < 0) or np.any(other < -per_tile) or np.any(other >= 2 * per_tile):
        return False
    # j in the same tile, the next one, the previous one: in tiles 0..T-1, 0..T-2, 1..T-1
    for low, first, copies in ((0, 0, tiles), (per_tile, 0, tiles - 1), (-per_tile, 1, tiles - 1)):
        chosen = (other >= low) & (other < low + per_tile)
        counts = np.bincount(tile[chosen] - first, minlength=copies)
        if len(counts) != copies or np.any(counts != counts[0]):
            return False
        pairs = (place[chosen] * per_tile + other[chosen] - low).reshape(copies, -1)
        if np.any(pairs != pairs[0]):
            return False
    return bool(np.any((other < 0) | (other >= per_tile)))


class TiledSolver:
    """:class:`GlobalSolver` for a channel whose tiles 1..b-1 are identical bulk tiles
    (b = ``bulk_tiles``, from :func:`bulk_tiles`), by block elimination from the wall.

    The matrix is block tridiagonal: A_0 (the wall's tile), the bulk A (tiles 1..b-1), then the
    tail (tiles b..T-1: the absorber and the fixed end) as one block; the coupling C between
    neighbouring tiles is the same everywhere, nonzero only between the right-edge degrees of
    freedom R of a tile and the left-edge ones L of the next. Eliminating tiles from the wall
    onwards gives Schur complements S_t = A_t - P_L E_t P_L^T with E_t = C_RL^T (S_{t-1}^{-1})_RR
    C_RL, a dense update on L only; by the Woodbury identity every bulk tile then needs only
    one sparse factorisation of A, shared by all of them, and small dense matrices. The tail,
    with its update, is one sparse LU that continues the same recursion: it eliminates the
    tail's tiles one after the other from the wall's side (:meth:`factorise_tail`), each tile's
    right edge last, so its fill stays that of a tile and a dense edge block per tile (cheaper
    than a minimum-degree ordering of the whole tail, and than an LU and a Z per tail tile:
    bench/bench_tail.py). The elimination depends on the matrix alone: every right-hand side
    reuses it.
    """

    def __init__(
        self,
        channel: Channel,
        near: sp.csr_matrix,
        tail: sp.csr_matrix,
        diagonal: np.ndarray,
        bulk_tiles: int,
        shared: SharedEliminations | None = None,
    ):
        """``near`` and ``tail``: the contact part (K' + i omega gamma_hat Gamma') on the rows and
        columns of tiles 0..2 and of tiles b..T-1 (b = ``bulk_tiles``). ``shared``: where the
        elimination of tiles 0..b-1 is kept for the next channel of the same tiling and drive."""
        tiles, bulk = channel.tiles, bulk_tiles
        self.bulk, self.n_dof = bulk, channel.dim * channel.n
        self.m = m = channel.dim * (channel.n // tiles)  # degrees of freedom per tile
        self.free = free = np.repeat(channel.free, channel.dim)
        inputs = (near, diagonal[: 2 * m], free[: 2 * m])
        if shared is None:
            self.bulk_part = BulkElimination(*inputs)
        else:
            self.bulk_part = shared.elimination(*inputs)
        update = self.bulk_part.extend(bulk)
        self.wall_block = near[:m][:, :m] + sp.diags(diagonal[:m])
        # the tail: S = A_tail - P_L E P_L^T, one sparse LU
        rows = slice(m * bulk, None)
        tail_matrix = prescribed_identity(tail, diagonal[rows], free[rows])
        left = self.bulk_part.left
        left_rows, left_cols = np.meshgrid(left, left, indexing="ij")
        size = tail_matrix.shape[0]
        tail_matrix = tail_matrix - sp.coo_matrix(
            (update.ravel(), (left_rows.ravel(), left_cols.ravel())), shape=(size, size)
        )
        self.tail_lu = self.factorise_tail(tail_matrix, self.bulk_part.tile_order)

    @staticmethod
    def factorise_tail(tail_matrix: sp.spmatrix, order: np.ndarray) -> OrderedLU:
        """The tail's LU, eliminated tile by tile from the wall's side, each tile in ``order``
        (:func:`tile_order`)."""
        m = len(order)
        starts = m * np.arange(tail_matrix.shape[0] // m)
        return OrderedLU(tail_matrix.tocsr(), (starts[:, None] + order).ravel())

    def solve(self, prescribed: np.ndarray, source: np.ndarray | None = None) -> np.ndarray:
        """U (dim N, k) of D U = ``source`` (default 0) on the free degrees of freedom, U =
        ``prescribed`` (dim N, k) on the wall (tile 0) and 0 on the fixed end."""
        m, bulk, free, part = self.m, self.bulk, self.free, self.bulk_part
        left, right, coupling_rl, kernels = part.left, part.right, part.coupling_rl, part.kernels
        g_ll, g_rl, g_lr = part.g_ll, part.g_rl, part.g_lr
        k = prescribed.shape[1]
        if source is not None:
            source = np.where(free[:, None], source, 0)
        # the wall's displacement moved to the right-hand side (only tile 0 holds prescribed values)
        rhs = -(self.wall_block @ prescribed[:m])
        if source is not None:
            rhs = rhs + source[:m]
        rhs[~free[:m]] = prescribed[:m][~free[:m]]
        q_first = part.first.solve(np.ascontiguousarray(rhs))
        # forward: the reduced right-hand side P_L^T r_t that tile t receives; with a source,
        # y_t = A^{-1} s_t adds to each bulk tile's solution
        reduced = -coupling_rl.T @ q_first[right]
        sigmas = {}
        if source is not None:  # every bulk tile's A^{-1} s_t in one solve
            stacked = (
                source[m : m * bulk].reshape(bulk - 1, m, k).transpose(1, 0, 2).reshape(m, (bulk - 1) * k)
            )
            own = part.bulk_lu.solve(np.ascontiguousarray(stacked)).reshape(m, bulk - 1, k).transpose(1, 0, 2)
        for t in range(1, bulk):
            if source is None:
                sigmas[t] = reduced + kernels[t] @ (g_ll @ reduced)  # S_t^{-1} P_L rho = Z_L sigma
                reduced = -coupling_rl.T @ (g_rl @ sigmas[t])
            else:
                sigmas[t] = reduced + kernels[t] @ (g_ll @ reduced + own[t - 1][left])
                reduced = -coupling_rl.T @ (g_rl @ sigmas[t] + own[t - 1][right])
        tail_rhs = np.zeros((self.n_dof - m * bulk, k), dtype=complex)
        if source is None:
            tail_rhs[left] = reduced
        else:
            tail_rhs += source[m * bulk :]
            tail_rhs[left] += reduced
        tail_solution = self.tail_lu.solve(tail_rhs)
        # back substitution towards the wall
        solution = np.empty((self.n_dof, k), dtype=complex)
        solution[m * bulk :] = tail_solution
        next_left = tail_solution[left]
        for t in range(bulk - 1, 0, -1):
            pushed = coupling_rl @ next_left
            x = part.z_left @ (sigmas[t] - kernels[t] @ (g_lr @ pushed)) - part.z_right @ pushed
            if source is not None:
                x += own[t - 1]
            solution[m * t : m * (t + 1)] = x
            next_left = x[left]
        solution[:m] = q_first - part.first.solve(part.right_edges @ (coupling_rl @ next_left))
        return solution


class BulkElimination:
    """The part of :class:`TiledSolver`'s elimination that tiles 0..2 alone decide: the LUs of
    A_0 and of the bulk A, Z = A^{-1} [P_L P_R], the updates E_t and kernels of bulk tiles
    t = 1, 2, ... (:meth:`extend`), and the order of a tile's elimination in the tail
    (:func:`tile_order`). Tiles 0..b-1 of any channel of the same tiling and drive
    are eliminated exactly alike, so the channels of one drive (a run's trial and run channels)
    can share one (:class:`SharedEliminations`): the same numbers as eliminating each alone.

    ``near``: the contact part on tiles 0..2; ``diagonal`` and ``free``: those of tiles 0 and 1.
    """

    def __init__(self, near: sp.csr_matrix, diagonal: np.ndarray, free: np.ndarray):
        self.inputs = (near, diagonal, free)
        m = len(diagonal) // 2  # the degrees of freedom of one tile (those of tiles 0 and 1 given)

        def diagonal_block(start: int, stop: int) -> sp.csr_matrix:
            """Tiles start..stop-1 of ``near``, with their shift and prescribed rows."""
            rows = slice(m * start, m * stop)
            return prescribed_identity(near[rows][:, rows], diagonal[rows], free[rows])

        coupling = near[m : 2 * m][:, 2 * m : 3 * m]  # C = A_12
        pattern = coupling.tocoo()
        self.right, self.left = right, left = np.unique(pattern.row), np.unique(pattern.col)
        self.coupling_rl = coupling[right][:, left].toarray()
        self.first = factorise(diagonal_block(0, 1))
        bulk_block = diagonal_block(1, 2)
        self.bulk_lu = factorise(bulk_block)
        self.tile_order = tile_order(bulk_block, left, right)  # the tail's tiles have this pattern
        edges = np.zeros((m, len(left) + len(right)), dtype=complex)
        edges[left, np.arange(len(left))] = 1
        edges[right, len(left) + np.arange(len(right))] = 1
        self.right_edges = edges[:, len(left) :]
        z = self.bulk_lu.solve(edges)
        self.z_left, self.z_right = z_left, z_right = z[:, : len(left)], z[:, len(left) :]
        self.g_ll, self.g_rl, self.g_lr = z_left[left], z_left[right], z_right[left]
        self.g_rr = z_right[right]
        edge_inverse = self.first.solve(self.right_edges)[right]  # W_0 = (S_0^{-1})_RR
        # updates[t]: the E_t that tile t receives; kernels[t]: E_t (I - G_LL E_t)^{-1}
        self.updates = {1: self.coupling_rl.T @ edge_inverse @ self.coupling_rl}
        self.kernels: dict[int, np.ndarray] = {}

    def extend(self, bulk: int) -> np.ndarray:
        """The kernels of tiles 1..``bulk``-1 (computed once), and the update E_bulk of the tile
        after them."""
        eye = np.eye(len(self.left))
        for t in range(len(self.kernels) + 1, bulk):
            update = self.updates[t]
            self.kernels[t] = np.linalg.solve((eye - self.g_ll @ update).T, update.T).T
            edge_inverse = self.g_rr + self.g_rl @ self.kernels[t] @ self.g_lr  # W_t = (S_t^{-1})_RR
            self.updates[t + 1] = self.coupling_rl.T @ edge_inverse @ self.coupling_rl
        return self.updates[bulk]

    def matches(self, near: sp.csr_matrix, diagonal: np.ndarray, free: np.ndarray) -> bool:
        """Whether the elimination is that of these inputs (the same numbers)."""
        own_near, own_diagonal, own_free = self.inputs
        return (
            own_near.shape == near.shape
            and all(
                np.array_equal(getattr(own_near, a), getattr(near, a)) for a in ("indptr", "indices", "data")
            )
            and np.array_equal(own_diagonal, diagonal)
            and np.array_equal(own_free, free)
        )


class SharedEliminations:
    """The latest :class:`BulkElimination`, for the next :class:`TiledSolver` of the same
    tiling and drive (``steady_states(..., shared=)``); another one replaces it, so memory
    stays that of one drive."""

    def __init__(self):
        self.latest: BulkElimination | None = None

    def elimination(self, near: sp.csr_matrix, diagonal: np.ndarray, free: np.ndarray) -> BulkElimination:
        if self.latest is None or not self.latest.matches(near, diagonal, free):
            self.latest = BulkElimination(near, diagonal, free)
        return self.latest


def steady_state(
    channel: Channel, polarization: str, gamma_hat: float, omega_hat: float, **options
) -> SteadyState:
    """:func:`steady_states` for one polarization."""
    return steady_states(channel, (polarization,), gamma_hat, omega_hat, **options)[polarization]
