"""The linear dynamics of a contact network: stiffness K' and damping Gamma' (kappa = gamma = 1).

Degrees of freedom are ordered particle by particle, dof = dim i + axis ((x_0, y_0, x_1, y_1,
...) in 2D; :mod:`jns.space`), the dimension that of the contacts' separations. Every contact
c = (i, j) with unit normal n (from i to j) adds a dim x dim block B_c as

    K'[ii] += B, K'[jj] += B, K'[ij] -= B, K'[ji] -= B,

so that -K' u is the linearised force. Spring models:

* ``unstressed`` (the paper's): springs anchored to the initial separations, B = n n^T.
* ``stressed``: the harmonic contact potential itself, rest length (D_i + D_j)/2, which adds the
  pre-stress term: B = n n^T - (f / r)(I - n n^T), f = delta the contact force.

Damping models (``dashpots``):

* ``full`` (the paper's): dashpots on the full relative velocity, B = I, so Gamma' = L (x) I_dim
  with L the graph Laplacian of the contact network (a contact with a disk's own image adds
  nothing).
* ``normal``: dashpots on the normal relative velocity only, B = n n^T: then Gamma' equals the
  unstressed K', and every mode has beta = gamma_hat omega_0^2 / 2 exactly (a control).
"""

from __future__ import annotations

import math

import numpy as np
import pymetis
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from jns.contacts import Contacts
from jns.errors import JnsError
from jns.space import dof, norm

SPRING_MODELS = ("unstressed", "stressed")
DASHPOT_MODELS = ("full", "normal")
# the largest contact damping of every command (the paper's largest is 0.25): beyond it the
# linearised QEP's backward error grows about linearly in gamma_hat (1e-10 at 100, 8e-9 at 1000
# on a 40-disk packing), and in a response solve the undamped part (the translations, Gamma'
# u = 0) drowns in the round-off of the damped part (negative line widths at 1e300)
GAMMA_HAT_MAX = 100.0


def check_gamma_hat(gamma_hat) -> None:
    """Refuse a contact damping that is not a finite number in [0, GAMMA_HAT_MAX]."""
    number = isinstance(gamma_hat, (int, float, np.number)) and not isinstance(gamma_hat, bool)
    if not (number and math.isfinite(gamma_hat) and gamma_hat >= 0):
        raise JnsError(f"gamma_hat must be a finite number >= 0, got {gamma_hat!r}")
    if gamma_hat > GAMMA_HAT_MAX:
        raise JnsError(
            f"gamma_hat = {gamma_hat:g} is above {GAMMA_HAT_MAX:g}, far beyond overdamping, where the "
            "solvers lose their precision"
        )


def check_springs(springs) -> None:
    """Refuse a spring model not in SPRING_MODELS."""
    if springs not in SPRING_MODELS:
        raise JnsError(f"unknown spring model {springs!r}: choose one of {', '.join(SPRING_MODELS)}")


def check_dashpots(dashpots) -> None:
    """Refuse a dashpot model not in DASHPOT_MODELS."""
    if dashpots not in DASHPOT_MODELS:
        raise JnsError(f"unknown dashpot model {dashpots!r}: choose one of {', '.join(DASHPOT_MODELS)}")


def assemble(contacts: Contacts, blocks: np.ndarray, n_particles: int) -> sp.csr_matrix:
    """The symmetric dim N x dim N matrix with contact blocks ``blocks`` (n_contacts, dim, dim)."""
    i, j = contacts.i.astype(np.int32), contacts.j.astype(np.int32)
    dim = blocks.shape[-1]
    # each contact's blocks at (i, i), (j, j) (+B) and (i, j), (j, i) (-B), dim x dim entries each
    shape = (4, len(i), dim, dim)
    axis = np.arange(dim, dtype=np.int32)
    rows = np.broadcast_to(dof(np.stack([i, j, i, j])[:, :, None, None], axis[:, None], dim), shape)
    cols = np.broadcast_to(dof(np.stack([i, j, j, i])[:, :, None, None], axis[None, :], dim), shape)
    signs = np.array([1.0, 1.0, -1.0, -1.0])[:, None, None, None]
    n_dof = dim * n_particles
    matrix = sp.coo_matrix(
        ((signs * blocks[None]).ravel(), (rows.ravel(), cols.ravel())), shape=(n_dof, n_dof)
    )
    return matrix.tocsr()


def stiffness_blocks(contacts: Contacts, springs: str = "unstressed") -> np.ndarray:
    """The spring block of each contact (n_contacts, dim, dim): n n^T (``unstressed``), or with
    the pre-stress term - (f / r)(I - n n^T) (``stressed``)."""
    check_springs(springs)
    n = contacts.normal
    nn = n[:, :, None] * n[:, None, :]
    if springs == "unstressed":
        return nn
    tension = (contacts.overlap / contacts.distance)[:, None, None]
    return nn - tension * (np.eye(contacts.dim) - nn)


def stiffness_matrix(contacts: Contacts, n_particles: int, springs: str = "unstressed") -> sp.csr_matrix:
    """K' (units of kappa): -K' u is the force of a small displacement field u."""
    return assemble(contacts, stiffness_blocks(contacts, springs), n_particles)


def damping_blocks(contacts: Contacts, dashpots: str = "full") -> np.ndarray:
    """The dashpot block of each contact: I (``full``) or n n^T (``normal``)."""
    check_dashpots(dashpots)
    if dashpots == "normal":
        n = contacts.normal
        return n[:, :, None] * n[:, None, :]
    return np.broadcast_to(np.eye(contacts.dim), (len(contacts), contacts.dim, contacts.dim))


def damping_matrix(contacts: Contacts, n_particles: int, dashpots: str = "full") -> sp.csr_matrix:
    """Gamma' (units of gamma): -Gamma' v is the dashpot force of velocities v (``full``: L (x) I_dim)."""
    return assemble(contacts, damping_blocks(contacts, dashpots), n_particles)


def damping_times(contacts: Contacts, u: np.ndarray, dashpots: str = "full") -> np.ndarray:
    """Gamma' u (:func:`damping_matrix`) for u (dim N, k), without assembling the matrix."""
    return blocks_times(contacts, None if dashpots == "full" else damping_blocks(contacts, dashpots), u)


def blocks_times(contacts: Contacts, blocks: np.ndarray | None, u: np.ndarray) -> np.ndarray:
    """``assemble(contacts, blocks, N) @ u`` for u (dim N, k), without assembling the matrix: each
    contact adds B (u_i - u_j) to particle i and subtracts it from j (``blocks`` None: every
    B the identity)."""
    dim = contacts.dim
    n, m = u.shape[0] // dim, len(contacts)
    # the signed incidence matrix: row c is +1 at particle i and -1 at particle j
    incidence = sp.csr_matrix(
        (
            np.tile([1.0, -1.0], m),
            np.stack([contacts.i, contacts.j], axis=1).ravel(),
            np.arange(0, 2 * m + 1, 2),
        ),
        shape=(m, n),
    )
    difference = (incidence @ u.reshape(n, -1)).reshape(m, dim, -1)  # u_i - u_j per contact
    if blocks is None:
        pair = difference
    else:  # sum_b B[:, :, b] (u_i - u_j)_b, term by term in the order of the axes
        pair = blocks[:, :, 0, None] * difference[:, None, 0]
        for b in range(1, dim):
            pair = pair + blocks[:, :, b, None] * difference[:, None, b]
    return (incidence.T @ pair.reshape(m, -1)).reshape(u.shape)


def rest_lengths(contacts: Contacts, springs: str = "unstressed") -> np.ndarray:
    """Spring rest lengths: the initial separations, or the contact diameters (D_i + D_j)/2."""
    if springs == "unstressed":
        return contacts.distance.copy()
    return contacts.distance + contacts.overlap


def spring_forces(position: np.ndarray, contacts: Contacts, rest_length: np.ndarray) -> np.ndarray:
    """Forces (N, dim) of linear springs on the contacts (fixed list and image shifts) at ``position``.

    F_i = sum_j kappa (r_ij - r0_ij) n_ij: the nonlinear forces whose Jacobian is -K'.
    """
    separation = position[contacts.j] + contacts.shift - position[contacts.i]
    distance = norm(separation)
    pair = ((distance - rest_length) / distance)[:, None] * separation  # force on i, toward j if stretched
    force = np.zeros_like(position, dtype=float)
    np.add.at(force, contacts.i, pair)
    np.add.at(force, contacts.j, -pair)
    return force


def translations(n_particles: int, dim: int = 2) -> np.ndarray:
    """Orthonormal rigid translations of N particles in ``dim`` dimensions, (dim N, dim)."""
    t = np.zeros((dim * n_particles, dim))
    for axis in range(dim):
        t[axis::dim, axis] = 1.0
    return t / np.sqrt(n_particles)


def spectral_norm(matrix: sp.spmatrix) -> float:
    """2-norm of a real symmetric matrix (its largest |eigenvalue|); above 400 rows by Lanczos,
    to about 1e-5 relative and from below (a loose tolerance: tiled channels have nearly
    degenerate top eigenvalues, on which a tight one converges slowly)."""
    if matrix.shape[0] <= 400:
        return float(np.abs(la.eigvalsh(matrix.toarray())).max())
    start = np.random.default_rng(0).standard_normal(matrix.shape[0])  # seeded: the same norm every run
    return float(abs(spla.eigsh(matrix, k=1, which="LM", return_eigenvectors=False, tol=1e-4, v0=start)[0]))


def nested_dissection_order(matrix: sp.spmatrix, dim: int = 2) -> np.ndarray:
    """A symmetric fill-reducing order of a dim N x dim N matrix in the particles' order (the
    pattern of K', Gamma' or their combinations): METIS's nested dissection of the particles'
    graph (an edge where a dim x dim block off the diagonal is not zero), each particle's
    components kept together. ``matrix[order][:, order]`` is the reordered matrix. On the contact
    networks of 2-d packings its factors have a few per cent fewer entries than SuperLU's
    minimum degree and factorise and solve about a quarter faster (bench/bench_modes.py)."""
    pattern = matrix.tocoo()
    n_particles = matrix.shape[0] // dim
    row, col = pattern.row // dim, pattern.col // dim
    off = row != col
    graph = sp.csr_matrix(
        (np.ones(int(off.sum()), dtype=np.int8), (row[off], col[off])),
        shape=(n_particles, n_particles),
    )
    graph = (graph + graph.T).tocsr()  # symmetric, duplicates summed
    graph.sort_indices()
    particles, _ = pymetis.nested_dissection(pymetis.CSRAdjacency(graph.indptr, graph.indices))
    particles = np.asarray(particles, dtype=np.int64)  # row i of the reordered matrix is particles[i]
    return dof(particles[:, None], np.arange(dim), dim).ravel()
