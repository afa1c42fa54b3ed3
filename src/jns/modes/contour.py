"""Contour-integral modes (block Sakurai-Sugiura Rayleigh-Ritz, sliced); see :mod:`jns.modes.qep`."""

from __future__ import annotations

import functools
import math
import multiprocessing
import os
import time
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor
from dataclasses import dataclass
from functools import partial

import numpy as np
import scipy.linalg as la
import scipy.linalg.blas as blas
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from threadpoolctl import threadpool_limits

from jns.errors import JnsError
from jns.matrices import nested_dissection_order, spectral_norm, translations
from jns.modes.qep import (
    Modes,
    backward_errors,
    check_dimension,
    check_no_extra_zero_modes,
    one_per_pair,
    participation_ratio,
    vector_bytes,
)

MEMORY_FRACTION = 0.5  # a modes solve refuses to plan for more than this share of the machine's memory
REPORTED_HEIGHT = 0.8  # an upper slice reports eigenvalues up to this fraction of its ellipse's half-height
MIN_PROBES = (
    12  # block size at least the multiplicity of a degenerate eigenvalue (12 in a triangular crystal)
)
# an upper slice's ellipse is this much narrower than tall (unless the damping asks for more):
# for eigenvalues along a line, a flat ellipse's filter falls faster outside it per node
ELLIPSE_ASPECT = 0.3
# the filter's tail is resolved to this much below the backward error it could leave
TAIL_MARGIN = 100.0
COLUMN_MARGIN = 1.15  # filtered columns per eigenvector the filter resolves (tail included)
REFINEMENTS = 3  # rounds of inverse iteration for the Ritz pairs a filter pass leaves short
# a Ritz pair in the band with a backward error between the tolerance and this is an eigenpair
# not yet converged (spurious Ritz values of the projected QEP lie far above)
NEAR_ERROR = 1e-4
# a slice whose subspace exceeds this share of the deflated space costs about what the dense
# solver does, and a subspace close to the whole space (0.97 and more, seen) no longer resolves
# its band: its pairs stop converging
DENSE_SHARE = 0.8
# a window holding more than this share of the modes is the dense solver's: the contour solver's
# cost grows with the slices (120 modes each), a whole spectrum of them costs far more than dense
WINDOW_SHARE = 0.25
# the lowest slice's rectangle is at least this much as tall as wide: a narrower one needs a node
# count that grows as the inverse of its height (a window of omega_max = 1e-6 asked for 1e5)
MIN_RECTANGLE_ASPECT = 0.02


class ContourIncomplete(JnsError):
    """A contour solve that cannot resolve its window: too wide for the filter, or eigenpairs in
    the band that did not converge. :func:`jns.modes.solve.solve_modes` then uses the dense
    solver where it can."""


def memory_limit() -> int:
    """Bytes a modes solve (contour, or dense: :func:`jns.modes.qep.dense_bytes`) may plan to
    use: :data:`MEMORY_FRACTION` of the machine's memory,
    or ``JNS_MEMORY_GIB`` GiB if that is set (a batch job's share of a node, say)."""
    if os.environ.get("JNS_MEMORY_GIB"):
        try:
            return int(float(os.environ["JNS_MEMORY_GIB"]) * 2**30)
        except ValueError:
            raise JnsError(
                f"JNS_MEMORY_GIB must be a number of GiB, got {os.environ['JNS_MEMORY_GIB']!r}"
            ) from None
    return int(MEMORY_FRACTION * os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))


def stiffness_count(stiffness, omega_squared: float, permc_spec: str = "MMD_AT_PLUS_A") -> int:
    """The number of eigenvalues of K' below ``omega_squared`` (Sylvester's law of inertia).

    K' - omega^2 I is factorised with a symmetric ordering (``permc_spec``: "NATURAL" for a K'
    already in a fill-reducing order) and diagonal pivots, so that P (K' - omega^2 I) P^T =
    L D L^T with U = D L^T: the count is that of negative diagonal entries of U. A shift on an
    eigenvalue (a zero pivot) is nudged up by 1e-12 relative.
    """
    identity = sp.identity(stiffness.shape[0], format="csc")
    for shift in (omega_squared, omega_squared + 1e-12 * max(abs(omega_squared), 1e-300)):
        with threadpool_limits(1):  # SuperLU's supernodes are small: see :func:`contour_modes`
            lu = spla.splu(
                (stiffness - shift * identity).tocsc(),
                permc_spec=permc_spec,
                diag_pivot_thresh=0.0,
                options={"SymmetricMode": True},
            )
        diagonal = lu.U.diagonal()
        if np.array_equal(lu.perm_r, lu.perm_c) and np.all(diagonal != 0):
            return int((diagonal.real < 0).sum())
    raise RuntimeError(f"no symmetric factorisation of K' - {omega_squared:g} I for its inertia")


@dataclass(frozen=True)
class Ellipse:
    """A contour: |(Re z - Re c) / a|^2 + |(Im z - Im c) / b|^2 = 1, traversed counterclockwise.
    One whose centre c is real is its own mirror image in the real axis (``symmetric``): it is
    filtered in real arithmetic on its upper half. Any other is filtered alone, in complex
    arithmetic: its mirror image holds only the conjugates of its eigenvalues."""

    center: complex
    a: float
    b: float
    n_nodes: int

    @property
    def symmetric(self) -> bool:
        return self.center.imag == 0

    @property
    def radius(self) -> float:
        return max(self.a, self.b)

    @property
    def top(self) -> float:
        return self.center.imag + self.b

    def contains(self, z: np.ndarray) -> np.ndarray:
        """z inside the ellipse."""
        c = self.center
        return ((z.real - c.real) / self.a) ** 2 + ((z.imag - c.imag) / self.b) ** 2 < 1

    def quadrature(self):
        """Trapezoidal nodes and weights of (1/2 pi i) oint f dz on the ellipse (``n_nodes`` of
        them; only the upper half when it is symmetric: for f(conj z) = conj f(z) the integral
        is then 2 Re of the sum)."""
        n_nodes = self.n_nodes
        theta = 2 * np.pi * (np.arange(n_nodes) + 0.5) / n_nodes
        if self.symmetric:
            theta = theta[theta < np.pi]
        z = self.center + self.a * np.cos(theta) + 1j * self.b * np.sin(theta)
        dz = -self.a * np.sin(theta) + 1j * self.b * np.cos(theta)  # d z / d theta
        return z, dz / (1j * n_nodes)


_gauss_legendre = functools.lru_cache(maxsize=16)(np.polynomial.legendre.leggauss)  # O(n^2) in its count


@dataclass(frozen=True)
class Rectangle:
    """The lowest slice's contour: Re z in [left, right], |Im z| <= half_height, traversed
    counterclockwise; it holds the real eigenvalues, which spread over gamma_hat ||Gamma'||."""

    left: float
    right: float
    half_height: float
    nodes_per_side: int
    max_spacing: float
    symmetric = True  # its own mirror image: filtered in real arithmetic on its upper half

    @property
    def center(self) -> complex:
        return complex(0.5 * (self.left + self.right), 0.0)

    @property
    def radius(self) -> float:
        return math.hypot(0.5 * (self.right - self.left), self.half_height)

    @property
    def top(self) -> float:
        return self.half_height

    def contains(self, z: np.ndarray) -> np.ndarray:
        return (z.real > self.left) & (z.real < self.right) & (np.abs(z.imag) < self.half_height)

    def quadrature(self):
        """Gauss-Legendre nodes and weights of (1/2 pi i) oint f dz on the upper half of the
        contour; for f(conj z) = conj f(z) the full integral is 2 Re of the sum.

        Each side gets at least ``nodes_per_side`` nodes (an even number, so none falls on the
        real axis), more where needed to keep the mean node spacing below ``max_spacing``.
        """
        h = self.half_height
        corners = [
            complex(self.right, -h),
            complex(self.right, h),
            complex(self.left, h),
            complex(self.left, -h),
        ]
        nodes, weights = [], []
        for start, end in zip(corners[:3], corners[1:]):  # right side, top, left side
            count = max(self.nodes_per_side, 2 * math.ceil(0.5 * abs(end - start) / self.max_spacing))
            t, w = _gauss_legendre(count)
            z = 0.5 * (start + end) + 0.5 * (end - start) * t
            dz = 0.5 * (end - start) * w
            upper = z.imag > 0
            nodes.append(z[upper])
            weights.append(dz[upper] / (2j * np.pi))
        return np.concatenate(nodes), np.concatenate(weights)


def filter_values(contour: Ellipse | Rectangle, x: np.ndarray) -> np.ndarray:
    """|f(x)| of the discretised filter f(x) = (1/2 pi i) oint dz / (z - x) on the contour
    (about 1 inside, small outside): the weight a filtered probe gives an eigenvector with
    eigenvalue x (a 1-d array)."""
    z, w = contour.quadrature()
    x = np.asarray(x)
    weight = np.empty(x.shape)
    for chunk in np.array_split(np.arange(len(x)), max(1, len(x) // 100)):  # no nodes x len(x) temporaries
        xc = x[chunk, None]
        f = w / (z - xc)
        if contour.symmetric:  # the nodes of the lower half, mirror images of the upper
            f = f + np.conj(w) / (np.conj(z) - xc)
        weight[chunk] = np.abs(np.sum(f, axis=-1))
    return weight


@functools.lru_cache(maxsize=64)  # a solve plans its slices more than once
def filtered_band(
    contour: Ellipse | Rectangle, band, reach, threshold: float, norms=None
) -> tuple[float, float]:
    """The omega interval (from 0 up to ``reach``) of eigenvalues lambda = x + i omega, x in
    ``reach``'s real parts, whose filter weight is at least ``threshold`` times the smallest in
    the band [low, high]: the eigenvectors a filtered subspace resolves to that threshold, the
    contour's own and those of its tail outside. Arguments are hashable (tuples).

    With ``norms`` = (||K'||, gamma_hat ||Gamma'||) the weight is scaled by the backward error
    a unit eigenvector v_j of the tail leaves on an eigenpair (lambda_i, v_i) of the band when
    it is mixed into v_i: ||Q(lambda_i) v_j|| / ||K'|| <= (|omega_j^2 - omega_i^2| + omega_i
    gamma_hat ||Gamma'||) / ||K'||, at the band's nearer edge. The tail close to the band,
    whose weight is largest, then counts only as far as it can spoil the tolerance.
    """
    low, high = band
    real_parts, omega_top = reach
    omega = np.linspace(0.0, omega_top, 2001)
    weight = np.max([filter_values(contour, x + 1j * omega) for x in real_parts], axis=0)
    in_band = (omega >= low) & (omega <= high)
    weight = weight / weight[in_band].min()
    if norms is not None:
        norm_k, damping = norms
        spread = np.minimum(np.abs(omega**2 - low**2), np.abs(omega**2 - high**2)) + high * damping
        weight = np.where(in_band, np.inf, weight * spread / norm_k)
    kept = omega[weight >= threshold]
    return float(kept.min()), float(kept.max())


def _factorise_node(z, stiffness, damping, gamma_hat):
    """The sparse LU of Q(z) = z^2 I + z gamma_hat Gamma' + K' (CSC matrices, already in a
    fill-reducing order: :func:`jns.matrices.nested_dissection_order`).

    Q(z) is complex symmetric: a symmetric fill-reducing ordering with (threshold) diagonal
    pivots keeps the factors about 3 times sparser than SuperLU's default COLAMD.
    """
    matrix = (
        z * z * sp.identity(stiffness.shape[0], format="csc") + (z * gamma_hat) * damping + stiffness
    ).tocsc()
    return spla.splu(matrix, permc_spec="NATURAL", diag_pivot_thresh=0.01, options={"SymmetricMode": True})


def _filtered_moments(factorise, nodes, weights, center, radius, probes, n_moments, deflate, clock, real):
    """S = [S_0 ... S_{M-1}], S_m = sum_k w_k zeta_k^m Q(z_k)^{-1} Y (deflated), its columns
    ordered probe by probe; with ``real`` (a symmetric contour, nodes on its upper half) 2 Re of
    that sum, the integral over the whole contour. Each node is factorised (``factorise(z)``)
    when it is used and dropped after: the memory is that of one factor. ``clock(phase)``
    charges the CPU time since its last call to ``phase``."""
    n, n_probes = probes.shape
    complex_probes = np.asfortranarray(probes.astype(complex))
    powers = np.arange(n_moments)
    moments = None
    for z, w in zip(nodes, weights):
        lu = factorise(z)
        clock("factorise")
        solved = np.asfortranarray(lu.solve(complex_probes))
        del lu
        clock("solve")
        if moments is None:  # allocated after the first factor passed the memory check
            moments = np.zeros((n_moments, n_probes * n), dtype=float if real else complex, order="F")
        # added into the moments by BLAS, the solution read in place (no temporary of their size)
        coefficient = w * ((z - center) / radius) ** powers
        if real:
            # 2 Re(c X) = 2 (Re c Re X - Im c Im X): one product with the (Re X, Im X) pairs of
            # the solution (column-major complex is (Re, Im) interleaved per entry)
            pairs = solved.T.view(np.float64).reshape(n_probes * n, 2)
            moments = blas.dgemm(
                1.0,
                2.0 * np.stack([coefficient.real, -coefficient.imag], axis=1),
                pairs.T,
                beta=1.0,
                c=moments,
                overwrite_c=True,
            )
        else:
            moments = blas.zgemm(
                1.0,
                coefficient[:, None],
                solved.T.reshape(1, n_probes * n),
                beta=1.0,
                c=moments,
                overwrite_c=True,
            )
        clock("moments")
    moments = moments.T.reshape(n_probes, n, n_moments).transpose(1, 0, 2).reshape(n, n_probes * n_moments)
    return deflate(moments)


def _orthonormal_basis(block: np.ndarray, rank_tolerance: float = 1e-12) -> np.ndarray:
    """An orthonormal basis of the numerically significant span of ``block`` (thin SVD: the
    eigenvectors' accuracy lives in directions down to 1e-12 of the largest, below the reach of
    a Gram matrix)."""
    u, sigma, _ = la.svd(block / np.linalg.norm(block, axis=0), full_matrices=False, check_finite=False)
    return u[:, sigma > rank_tolerance * sigma[0]]


@dataclass(frozen=True)
class Slice:
    """Eigenvalues reported by one slice: omega in [low, high] (all real ones too when low is
    0), filtered through ``contour``; ``estimate`` is the eigenvalue count of the undamped
    problem inside the contour (with its mirror image when it is symmetric: 2 per mode),
    ``band_estimate`` its mode count in [low, high]."""

    low: float
    high: float
    contour: Ellipse | Rectangle
    estimate: int
    band_estimate: int
    filtered_estimate: int = (
        0  # eigenvalues (counted as ``estimate``) whose filter weight the subspace must resolve
    )


def _plan_slices(gamma_hat, norms, mu_root, omega_max, edges, overlap, n_nodes, tolerance, dim, count):
    """Slices of the window between the ``edges``: each reports ``overlap`` of its neighbours'
    heights beyond its edges. The lowest one is filtered on a rectangle (as tall as 1.15 times
    its band, 2 n_nodes Gauss-Legendre nodes on its upper half); the others, whose complex
    eigenvalues have Re lambda = -gamma v* Gamma' v / 2 in [-gamma ||Gamma'|| / 2, 0] for the
    unit eigenvector v, on an ellipse of ``n_nodes`` with its tips 1 / REPORTED_HEIGHT beyond
    their bands, ELLIPSE_ASPECT as wide as tall or wide enough for the damping. Each slice's
    ``filtered_estimate`` counts the eigenvalues of :func:`filtered_band` at ``tolerance``.
    ``count(omega^2)`` is the number of eigenvalues of K' below omega^2, the ``dim`` rigid
    translations among them."""
    norm_g = norms[1]
    edges = [0.0, *edges, omega_max]
    slices = []
    for j in range(len(edges) - 1):
        below = overlap * (edges[j] - edges[j - 1]) if j > 0 else 0.0
        above = overlap * (edges[j + 2] - edges[j + 1]) if j + 2 < len(edges) else 0.0
        low, high = edges[j] - below, edges[j + 1] + above
        if j == 0:  # real eigenvalues too: Re lambda in [-gamma ||Gamma'|| - mu_root, mu_root]
            pad, buffer = 0.5 * high, 0.15
            left, right = -(gamma_hat * norm_g + mu_root + pad), mu_root + pad
            half_height = max((1 + buffer) * high, MIN_RECTANGLE_ASPECT * (right - left))
            # eigenvalues just outside are suppressed only if the quadrature resolves the buffer
            # between the band and the contour: node spacing at most twice the buffer
            contour = Rectangle(left, right, half_height, n_nodes // 2, 2 * (half_height - high))
        else:
            hx, hy = 0.25 * gamma_hat * norm_g, 0.5 * (high - low)
            b = hy / REPORTED_HEIGHT
            contour = Ellipse(complex(-hx, 0.5 * (high + low)), max(2.5 * hx, ELLIPSE_ASPECT * b), b, n_nodes)
        bottom = 0.0 if j == 0 else contour.center.imag - contour.b
        # a symmetric contour filters each mode's eigenvalue and its conjugate, another one only
        per_mode = 2 if contour.symmetric else 1
        estimate = per_mode * (count(contour.top**2) - (count(bottom**2) if bottom > 0 else dim))
        band_estimate = count(high**2) - (count(low**2) if low > 0 else dim)
        real_parts = tuple(-0.5 * gamma_hat * norm_g * np.linspace(0.0, 1.0, 3))
        tail = filtered_band(
            contour,
            (low, high),
            (real_parts, 4 * contour.top),
            tolerance / TAIL_MARGIN,
            (norms[0], gamma_hat * norm_g),
        )
        filtered = per_mode * (count(tail[1] ** 2) - (count(tail[0] ** 2) if tail[0] > 0 else dim))
        slices.append(
            Slice(low, high, contour, max(estimate, 0), max(band_estimate, 0), max(filtered, estimate, 0))
        )
    return slices


def _initial_probes(piece: Slice, n_moments: int, n_dof: int) -> int:
    """Enough probes for COLUMN_MARGIN times the filtered estimate (the eigenvectors the subspace must
    resolve, tail included), divided among the moments; at least MIN_PROBES."""
    return max(MIN_PROBES, math.ceil(COLUMN_MARGIN * piece.filtered_estimate / n_moments) + 2)


def _max_probes(n_moments: int, n_dof: int, dim: int) -> int:
    """The most probes a slice may use: its columns at most the deflated space's dimension
    (``n_dof`` less the ``dim`` translations)."""
    return math.ceil((n_dof - dim) / n_moments)


def _check_memory(n_dof: int, n_columns: int, factor_bytes: float, memory: int, real: bool = True) -> None:
    """Refuse (JnsError) a slice whose filter would need more than ``memory`` bytes: one factor,
    its moments, their basis and vectors (n x r, 8 bytes, 16 unless ``real``, about 4 copies)
    and the projected companion matrix with its eigenvectors (2r square, complex, about 3 copies)."""
    need = factor_bytes + (32 if real else 64) * n_dof * n_columns + 3 * 16 * (2 * n_columns) ** 2
    if need > memory:
        raise JnsError(
            f"the contour solve needs about {need / 2**30:.2g} GiB for {n_columns} filter columns, "
            f"above its limit of {memory / 2**30:.2g} GiB (JNS_MEMORY_GIB, default {MEMORY_FRACTION:g} "
            "of the memory): use a smaller omega_max or fewer particles"
        )


def _check_vectors_memory(n_dof: int, n_modes: int, keep_vectors: bool) -> None:
    """Refuse (JnsError) a window whose eigenvectors (:func:`jns.modes.qep.vector_bytes`) would
    not fit in :func:`memory_limit`."""
    need = vector_bytes(n_dof, n_modes, keep_vectors)
    if need > memory_limit():
        raise JnsError(
            f"the {n_modes} modes below omega_max need about {need / 2**30:.2g} GiB for their "
            f"eigenvectors{' (--vectors)' if keep_vectors else ''}, above the limit of "
            f"{memory_limit() / 2**30:.2g} GiB (JNS_MEMORY_GIB): use a smaller omega_max"
        )


def _factor_bytes(factor) -> int:
    return 20 * factor.nnz  # complex values and int32 indices of the stored factors


def _adjoint(basis):
    return basis.T.conj() if np.iscomplexobj(basis) else basis.T  # no copy of a real one


def _project(matrix, basis):
    """basis^H matrix basis."""
    return _adjoint(basis) @ (matrix @ basis)


def _ritz_pairs(basis, k_red, g_red, gamma_hat, piece: Slice, norms, clock):
    """Rayleigh-Ritz on the projected QEP: the Ritz values in the slice's band (omega >= 0),
    their vectors, and the count of Ritz values in its contour."""
    r = basis.shape[1]
    companion = np.block([[-gamma_hat * g_red, -k_red], [np.eye(r), np.zeros((r, r))]])
    theta, z = la.eig(companion, overwrite_a=True, check_finite=False)
    clock("eig")
    if not np.all(np.isfinite(theta)):
        raise JnsError(
            f"the projected eigenproblem at gamma_hat = {gamma_hat:g} is not finite: "
            "gamma_hat is too large for the solver"
        )
    in_contour = int(piece.contour.contains(theta).sum())
    in_band = (
        (theta.imag >= -1e-10 * math.sqrt(norms[0]))
        & (theta.imag <= piece.high)
        & ((theta.imag >= piece.low) if piece.low > 0 else True)
    )
    theta, y = theta[in_band], z[:r, in_band]
    if np.iscomplexobj(basis):
        vectors = basis @ y
    else:  # real products: no complex copy of the basis
        vectors = basis @ y.real + 1j * (basis @ y.imag)
    return theta, vectors, in_contour


def _inverse_iteration(factorise, stiffness, damping, gamma_hat, theta, vectors):
    """Q(theta)^{-1} Q'(theta) v for each Ritz pair (theta, v), Q'(z) = 2 z I + gamma_hat Gamma':
    one step of inverse iteration, which multiplies the eigenvector's share of v by about
    1 / |theta - lambda|."""
    steps = np.empty_like(vectors)
    for j, (lam, v) in enumerate(zip(theta, vectors.T)):
        steps[:, j] = factorise(lam).solve(2 * lam * v + gamma_hat * (damping @ v))
    return steps


def _extend_basis(basis, reduced, extra, matrices):
    """The orthonormal basis with ``extra``'s directions outside it added (their real and
    imaginary parts for a real basis), and the projected matrices extended to match."""
    extra = extra[:, np.isfinite(extra).all(axis=0)]  # a step from an exact eigenvalue: none
    if not np.iscomplexobj(basis):
        extra = np.hstack([extra.real, extra.imag])
    norm = np.linalg.norm(extra, axis=0)
    for _ in range(2):  # classical Gram-Schmidt, twice: orthogonal to working precision
        extra = extra - basis @ (_adjoint(basis) @ extra)
    keep = np.linalg.norm(extra, axis=0) > 1e-12 * norm
    if not keep.any():
        return basis, reduced
    extra = _orthonormal_basis(extra[:, keep])
    extended = []
    for matrix, red in zip(matrices, reduced):
        product = matrix @ extra
        side = _adjoint(basis) @ product
        extended.append(np.block([[red, side], [_adjoint(side), _adjoint(extra) @ product]]))
    return np.hstack([basis, extra]), extended


PHASES = ("factorise", "solve", "moments", "basis", "projection", "eig", "errors", "refine")


class _SliceWork:
    """The working state of one slice's solve (:func:`_solve_slice`): its matrices and contour
    nodes, the deflation of the rigid translations, the probe block's size, the node
    factorisations with their memory check, and the CPU time charged to each phase."""

    def __init__(self, stiffness, damping, gamma_hat, piece: Slice, translation, n_moments, memory):
        self.stiffness, self.damping, self.gamma_hat = stiffness, damping, gamma_hat
        self.piece, self.translation, self.n_moments, self.memory = piece, translation, n_moments, memory
        self.n_dof, self.dim = translation.shape
        self.nodes, self.weights = piece.contour.quadrature()
        self.max_probes = _max_probes(n_moments, self.n_dof, self.dim)
        self.n_probes = min(_initial_probes(piece, n_moments, self.n_dof), self.max_probes)
        self.csc = (stiffness.tocsc(), damping.tocsc())
        self.factor_bytes = 0
        self.cpu_start = time.process_time()
        self.phases = dict.fromkeys(PHASES, 0.0)
        self._last = self.cpu_start

    def clock(self, phase: str) -> None:
        """Charge the CPU time since the last call to ``phase``."""
        now = time.process_time()
        self.phases[phase] += now - self._last
        self._last = now

    def deflate(self, block):
        """``block`` without its rigid translations."""
        t = self.translation
        return block - t @ (t.T @ block)

    def check_memory(self) -> None:
        """:func:`_check_memory` of the current probe block and the largest factor so far."""
        columns = self.n_moments * self.n_probes
        _check_memory(self.n_dof, columns, self.factor_bytes, self.memory, self.piece.contour.symmetric)

    def factorise(self, z):
        """The LU of Q(z) (:func:`_factorise_node`), its size checked against the memory."""
        lu = _factorise_node(z, *self.csc, self.gamma_hat)
        self.factor_bytes = max(self.factor_bytes, _factor_bytes(lu))
        self.check_memory()
        return lu

    def band(self) -> str:
        return f"omega_hat in [{self.piece.low:.4g}, {self.piece.high:.4g}]"


def _solve_slice(
    stiffness,
    damping,
    gamma_hat,
    piece: Slice,
    norms,
    translation,
    *,
    n_moments,
    tolerance,
    seed,
    memory,
    log,
):
    """Rayleigh-Ritz on the filtered subspace of one slice; the eigenvalues in its band with
    omega >= 0 and backward error <= ``tolerance``, their vectors and a summary. The probe
    block starts at :func:`_initial_probes` (the filter's tail outside the contour needs
    columns too: its eigenvectors reach the in-band ones at the tolerance). A pass a few
    converged eigenvalues short of the undamped problem's count in the band adds one
    inverse-iteration vector per unconverged Ritz pair (up to REFINEMENTS rounds:
    :func:`_converged_ritz_pairs`); otherwise the block grows by 1.3 until the subspace exceeds
    1.25 times the Ritz values inside the contour and the count of converged eigenvalues in the
    band equals the undamped problem's there, or the previous, smaller block's. ``translation``
    is the orthonormal basis of the rigid translations (in the matrices' order)."""
    work = _SliceWork(stiffness, damping, gamma_hat, piece, translation, n_moments, memory)
    rng = np.random.default_rng(seed)
    work.check_memory()
    log(
        f"omega in [{piece.low:.4g}, {piece.high:.4g}]: {len(work.nodes)} nodes, "
        f"about {piece.estimate} eigenvalues in the contour"
    )
    moments = np.empty((work.n_dof, 0), dtype=float if piece.contour.symmetric else complex)
    new_probes, previous = work.n_probes, None
    while True:
        moments = np.hstack([moments, _filter_probes(work, rng, new_probes)])
        basis, reduced = _filtered_subspace(work, moments)
        theta, vectors, error, r, in_contour, near = _converged_ritz_pairs(
            work, basis, reduced, norms, tolerance, log
        )
        found, worst = len(theta), float(error.max()) if len(error) else 0.0
        # done when no pair is left close to converging and the count is that of the undamped
        # problem, or stays when the block grows, or the block is as large as it may be (damping
        # moves eigenvalues across the band's edges and onto the real axis: counts may differ)
        good = r >= 1.25 * in_contour and not near.any()
        full = work.n_probes >= work.max_probes
        if good and (found == piece.band_estimate or 0 < found == previous or full):
            break
        if full:
            if near.any():
                raise ContourIncomplete(
                    f"{int(near.sum())} eigenpair(s) with {work.band()} did not converge to the backward "
                    f"error {tolerance:g} ({found} did)"
                )
            raise ContourIncomplete(
                f"the filter of {work.band()} needs more columns than the {work.n_dof - work.dim} "
                f"dimensions (its subspace of {r} holds {in_contour} Ritz values in the contour)"
            )
        previous = found
        work.n_probes = min(work.n_probes + math.ceil(0.3 * work.n_probes) + 1, work.max_probes)
        new_probes = work.n_probes - (moments.shape[1] // n_moments)
        work.check_memory()
    counts = {"subspace": r, "in_contour": in_contour, "found": found, "worst": worst}
    return theta, vectors, _slice_summary(work, counts)


def _filter_probes(work: _SliceWork, rng: np.random.Generator, n_probes: int) -> np.ndarray:
    """The filtered moments (:func:`_filtered_moments`) of ``n_probes`` new random probes."""
    probes = work.deflate(rng.standard_normal((work.n_dof, n_probes)))
    contour = work.piece.contour
    return _filtered_moments(
        work.factorise,
        work.nodes,
        work.weights,
        contour.center,
        contour.radius,
        probes,
        work.n_moments,
        work.deflate,
        work.clock,
        contour.symmetric,
    )


def _filtered_subspace(work: _SliceWork, moments: np.ndarray):
    """The orthonormal basis of the filtered ``moments`` and K', Gamma' projected on it, or
    :class:`ContourIncomplete` where it spans more than DENSE_SHARE of the deflated space."""
    basis = _orthonormal_basis(moments)
    work.clock("basis")
    if basis.shape[1] > DENSE_SHARE * (work.n_dof - work.dim):
        raise ContourIncomplete(
            f"the filtered subspace of {work.band()} spans {basis.shape[1]} of the "
            f"{work.n_dof - work.dim} dimensions, more than {DENSE_SHARE:g}: "
            "the window holds too large a share of the spectrum"
        )
    reduced = [_project(matrix, basis) for matrix in (work.stiffness, work.damping)]
    work.clock("projection")
    return basis, reduced


def _converged_ritz_pairs(work: _SliceWork, basis, reduced, norms, tolerance, log):
    """The Ritz pairs in the slice's band (:func:`_ritz_pairs`) with backward error <=
    ``tolerance``: (theta, vectors, errors, the subspace's size, the Ritz values in the
    contour, the mask of the pairs close to converging). A few close pairs (or a block that
    cannot grow) get one inverse-iteration vector each, added to the subspace (a factorisation
    apiece instead of a filter pass), up to REFINEMENTS rounds."""
    piece, gamma_hat, matrices = work.piece, work.gamma_hat, (work.stiffness, work.damping)
    for refinement in range(REFINEMENTS + 1):
        r = basis.shape[1]
        theta, vectors, in_contour = _ritz_pairs(basis, *reduced, gamma_hat, piece, norms, work.clock)
        errors = backward_errors(*matrices, gamma_hat, theta, vectors, norms)
        work.clock("errors")
        # a projected QEP has twice as many Ritz values as the subspace has dimensions: those
        # without an eigenpair of the full problem behind them are told apart by their error
        converged = errors <= tolerance
        found = int(converged.sum())
        near = ~converged & (errors <= NEAR_ERROR)
        log(
            f"omega in [{piece.low:.4g}, {piece.high:.4g}]: {work.n_probes} probes x {work.n_moments} "
            f"moments, subspace {r}: {in_contour} in the contour, {found} converged in the band "
            f"({int(near.sum())} close, {len(theta) - found - int(near.sum())} spurious)"
        )
        few = near.sum() <= max(4, 0.05 * piece.band_estimate)
        if not near.any() or not (few or work.n_probes >= work.max_probes) or refinement == REFINEMENTS:
            break
        extra = _inverse_iteration(work.factorise, *matrices, gamma_hat, theta[near], vectors[:, near])
        basis, reduced = _extend_basis(basis, reduced, work.deflate(extra), matrices)
        work.clock("refine")
    return theta[converged], vectors[:, converged], errors[converged], r, in_contour, near


def _slice_summary(work: _SliceWork, counts: dict) -> dict:
    """What a slice's solve reports: its band, nodes, probes, ``counts`` (subspace, in_contour,
    found, worst), the undamped estimates and its CPU seconds, in all and per phase."""
    piece = work.piece
    return {
        "low": piece.low,
        "high": piece.high,
        "nodes": len(work.nodes),
        "probes": work.n_probes,
        "subspace": counts["subspace"],
        "in_contour": counts["in_contour"],
        "found": counts["found"],
        "estimate": piece.band_estimate,
        "filtered_estimate": piece.filtered_estimate,
        "worst": counts["worst"],
        "cpu_seconds": time.process_time() - work.cpu_start,
        "phase_cpu_seconds": work.phases,
    }


def _merge_slices(results, match_tolerance):
    """The eigenvalues of all slices, each once.

    Every eigenvalue a slice reports has converged, so the union is kept: eigenvalues within
    ``match_tolerance`` (relative) of each other form a cluster (chained along omega), and each
    cluster is taken from the slice that holds the most of it. Neighbours that both report an
    eigenvalue of their overlap then give it once, a degenerate one with its full multiplicity
    though one slice lost copies at its edge, and one that only one of them found is kept.
    """
    theta = np.concatenate([result[0] for result in results])
    source = np.concatenate([np.full(len(result[0]), j) for j, result in enumerate(results)])
    index = np.concatenate([np.arange(len(result[0])) for result in results])
    order = np.lexsort((theta.real, theta.imag))
    theta, source, index = theta[order], source[order], index[order]
    # a new cluster where an eigenvalue is farther than the tolerance from every earlier one of
    # the current cluster (checked against its members: a chain along omega)
    starts = [0]
    for j in range(1, len(theta)):
        members = theta[starts[-1] : j]
        if np.min(np.abs(members - theta[j])) > match_tolerance * max(abs(theta[j]), 1e-300):
            starts.append(j)
    keep = []
    for begin, stop in zip(starts, [*starts[1:], len(theta)]):
        counts = np.bincount(source[begin:stop], minlength=len(results))
        best = int(np.argmax(counts))  # ties: the lower slice
        keep.extend((best, int(i)) for i in index[begin:stop][source[begin:stop] == best])
    if not keep:
        first = results[0]
        return first[0][:0], first[1][:, :0]
    merged_theta = np.array([results[j][0][i] for j, i in keep])
    merged_vectors = np.column_stack([results[j][1][:, i] for j, i in keep])
    return merged_theta, merged_vectors


@dataclass(frozen=True, eq=False)
class _Ordered:
    """K' and Gamma' (CSC) in one fill-reducing order (:func:`jns.matrices.nested_dissection_order`),
    so that each factorisation of a solve skips its own ordering, and the orthonormal rigid
    translations (n_dof, dim) in that order."""

    order: np.ndarray
    stiffness: sp.csc_matrix
    damping: sp.csc_matrix
    translation: np.ndarray

    @classmethod
    def of(cls, stiffness, damping, dim: int) -> _Ordered:
        order = nested_dissection_order(stiffness, dim)
        ordered_k, ordered_g = stiffness[order][:, order].tocsc(), damping[order][:, order].tocsc()
        return cls(order, ordered_k, ordered_g, translations(stiffness.shape[0] // dim, dim)[order])

    @property
    def n_dof(self) -> int:
        return self.stiffness.shape[0]

    @property
    def dim(self) -> int:
        return self.translation.shape[1]


@threadpool_limits.wrap(limits=1)
def contour_modes(
    stiffness,
    damping,
    gamma_hat: float,
    omega_max: float = 0.1,
    *,
    modes_per_slice: int = 120,
    slice_edges=None,
    overlap: float = 0.1,
    n_moments: int = 8,
    n_nodes: int = 32,
    tolerance: float = 1e-10,
    seed: int = 0,
    workers: int = 1,
    keep_vectors: bool = True,
    log: Callable[[str], None] | None = None,
    dim: int = 2,
) -> Modes:
    """The modes with |omega_hat| < omega_max of particles in ``dim`` dimensions, by
    contour-integral projection in slices.

    The window is cut at ``slice_edges`` (default: :func:`default_slice_edges`) and each slice
    is filtered on its own contour (:func:`_plan_slices`; about ``n_nodes`` nodes), each node
    factorised once per probe block and dropped after its solve (a slice holds one factor at a
    time). The lowest slice, symmetric about the real axis, works in real arithmetic; the
    others filter their upper half-plane alone, in complex arithmetic, with half the columns.
    Mode counts come from the inertia of K' - omega^2 I (:func:`stiffness_count`). Neighbouring
    slices overlap by ``overlap`` of their heights; the eigenvalues there are reconciled
    (:func:`_merge_slices`). With ``workers`` > 1 the slices are solved in that many processes; the result does not depend
    on it (each slice has its own seeded probes). Each process uses one BLAS thread: SuperLU's
    supernodes are small, and threads on them cost several times more than one (10 times on a
    busy 2-core machine), as they do on the projected problems of a few hundred columns. A solve
    that would need more than :func:`memory_limit` is refused (JnsError) before it allocates.
    A window holding more than WINDOW_SHARE of the modes, one the filter cannot resolve (a
    slice's subspace above DENSE_SHARE of the space) or
    an eigenpair in a band that does not converge raises :class:`ContourIncomplete`: no
    result has pairs missing.
    """
    start = time.perf_counter()

    def progress(line):
        if log:
            log(f"contour [{time.perf_counter() - start:6.1f} s]: {line}")

    norms = (spectral_norm(stiffness), spectral_norm(damping))
    if not math.isfinite(gamma_hat * norms[1]):
        raise JnsError(f"gamma_hat = {gamma_hat:g} times ||Gamma'|| overflows")
    check_dimension(stiffness, damping, dim, norms)
    ordered = _Ordered.of(stiffness, damping, dim)
    planning = (modes_per_slice, slice_edges, overlap, n_nodes, tolerance)
    with _worker_pool(workers) as pool:
        slices, n_undamped, factor = _plan_window(
            pool, stiffness, ordered, gamma_hat, norms, omega_max, planning
        )
        workers = max(1, min(workers, len(slices)))
        window = (omega_max, n_undamped)
        _check_plan(slices, ordered, window, factor.result(), n_moments, workers, keep_vectors)
        progress(f"{len(slices)} slice(s), {n_undamped} undamped modes below omega_max")
        options = {"n_moments": n_moments, "tolerance": tolerance, "memory": memory_limit() // workers}
        options["log"] = _no_log if workers > 1 else progress
        results = _solve_slices(pool, ordered, gamma_hat, slices, norms, seed, options)
    if workers > 1:
        for _, _, summary in results:
            progress(
                f"omega in [{summary['low']:.4g}, {summary['high']:.4g}]: subspace {summary['subspace']}, "
                f"{summary['found']} in the band, worst backward error {summary['worst']:.2e}, "
                f"{summary['cpu_seconds']:.1f} CPU s"
            )
    theta, vectors = _merge_slices(results, match_tolerance=1e-7)
    vectors = vectors[np.argsort(ordered.order)]  # back to the particles' order
    modes = _window_modes(theta, vectors, stiffness, damping, gamma_hat, norms, dim, keep_vectors)
    modes.info.update(
        n_undamped_inside=2 * n_undamped, omega_max=omega_max, slices=[s for _, _, s in results]
    )
    return modes


def _worker_pool(workers: int):
    """``workers`` forked processes of one BLAS thread each, or this process for one."""
    if workers <= 1:
        return _InProcess()
    return ProcessPoolExecutor(
        workers, mp_context=multiprocessing.get_context("fork"), initializer=threadpool_limits, initargs=(1,)
    )


def _plan_window(pool, stiffness, ordered: _Ordered, gamma_hat, norms, omega_max, planning):
    """The slices of the window omega_hat < ``omega_max`` (:func:`_plan_slices`; ``planning`` =
    (modes_per_slice, slice_edges, overlap, n_nodes, tolerance)), its number of undamped modes
    and a future of the bytes of one node's factor; :class:`ContourIncomplete` for a window
    holding more than WINDOW_SHARE of the modes. The stiffness counts are made in ``pool``;
    K' (``stiffness``, ``ordered``'s in the particles' order) gives its lowest eigenvalue."""
    modes_per_slice, slice_edges, overlap, n_nodes, tolerance = planning
    n_dof, dim = ordered.n_dof, ordered.dim
    count_in_order = partial(stiffness_count, ordered.stiffness, permc_spec="NATURAL")
    counts: dict[float, int] = {}
    # a negative eigenvalue mu of K' (stressed springs) allows real eigenvalues up to sqrt(-mu)
    window = [-1e-9 * norms[0], omega_max**2]
    counts.update(zip(window, pool.map(count_in_order, window)))
    negative, n_undamped = counts[window[0]], counts[window[1]] - dim
    if n_undamped > WINDOW_SHARE * (n_dof - dim):
        raise ContourIncomplete(
            f"the window omega_hat < {omega_max:g} holds {n_undamped} of the {n_dof - dim} modes, "
            f"more than {WINDOW_SHARE:g} of the spectrum (the contour solver is for a small share)"
        )
    mu = (
        float(spla.eigsh(stiffness, k=1, sigma=-1e-3, which="LM", return_eigenvectors=False)[0])
        if negative
        else 0.0
    )
    if slice_edges is None:
        slice_edges = default_slice_edges(omega_max, n_undamped, modes_per_slice, dim)
    slice_edges = sorted(float(e) for e in slice_edges if 0 < e < omega_max)
    plan = (
        gamma_hat,
        norms,
        math.sqrt(max(0.0, -mu)),
        omega_max,
        slice_edges,
        overlap,
        n_nodes,
        tolerance,
        dim,
    )
    shifts: list[float] = []
    _plan_slices(*plan, lambda shift: shifts.append(shift) or 0)  # the counts the plan asks for
    shifts = [shift for shift in dict.fromkeys(shifts) if shift not in counts]
    # the memory plan before anything large is allocated: the factors' size from one node
    z = _plan_slices(*plan, lambda shift: 0)[0].contour.quadrature()[0][0]
    factor = pool.submit(_factor_bytes_at, z, ordered.stiffness, ordered.damping, gamma_hat)
    counts.update(zip(shifts, pool.map(count_in_order, shifts)))
    return _plan_slices(*plan, counts.__getitem__), n_undamped, factor


def _check_plan(slices, ordered: _Ordered, window, factor_bytes, n_moments, workers, keep_vectors) -> None:
    """Refuse a plan of the ``window`` (omega_max, its undamped modes) whose filter needs more
    columns than the deflated space has (:class:`ContourIncomplete`), or more memory than
    ``workers`` processes may share (JnsError), before anything large is allocated."""
    n_dof, dim = ordered.n_dof, ordered.dim
    widest = max(_initial_probes(piece, n_moments, n_dof) for piece in slices)
    if widest > _max_probes(n_moments, n_dof, dim):
        omega_max, n_undamped = window
        raise ContourIncomplete(
            f"the window omega_hat < {omega_max:g} holds {n_undamped} of the {n_dof - dim} modes: "
            f"its filter needs {n_moments * widest} columns, more than the space's dimension"
        )
    for piece in slices:
        columns = n_moments * _initial_probes(piece, n_moments, n_dof)
        _check_memory(n_dof, columns, factor_bytes, memory_limit() // workers, piece.contour.symmetric)
    _check_vectors_memory(n_dof, sum(piece.band_estimate for piece in slices), keep_vectors)


def _solve_slices(pool, ordered: _Ordered, gamma_hat, slices, norms, seed, options) -> list:
    """:func:`_solve_slice` of every slice (seeds [seed, j]) in ``pool``, the costliest first
    (nodes times filtered eigenvalues: the solves), so that no worker waits long at the end."""
    futures = {}
    for j in sorted(
        range(len(slices)),
        key=lambda j: -len(slices[j].contour.quadrature()[0]) * slices[j].filtered_estimate,
    ):
        futures[j] = pool.submit(
            _solve_slice,
            ordered.stiffness,
            ordered.damping,
            gamma_hat,
            slices[j],
            norms,
            ordered.translation,
            seed=[seed, j],
            **options,
        )
    return [futures[j].result() for j in range(len(slices))]


def _window_modes(theta, vectors, stiffness, damping, gamma_hat, norms, dim, keep_vectors) -> Modes:
    """The :class:`Modes` of the merged eigenvalues ``theta`` and ``vectors`` (particles' order):
    one per conjugate pair, unit vectors, backward errors recomputed; JnsError for a zero
    eigenvalue (a floppy network)."""
    zero = np.abs(theta) <= 1e-9 * math.sqrt(norms[0])
    if zero.any():
        check_no_extra_zero_modes(np.zeros(int(zero.sum())), 1.0, dim)
    eigenvalue, vectors = one_per_pair(theta, vectors, real_tolerance=1e-10 * math.sqrt(norms[0]))
    vectors /= np.linalg.norm(vectors, axis=0)
    # recomputed: real eigenvalues and their vectors were made exactly real above
    error = backward_errors(stiffness, damping, gamma_hat, eigenvalue, vectors, norms)
    info = {"n_eigenvalues_inside": int(2 * np.sum(eigenvalue.imag > 0) + np.sum(eigenvalue.imag == 0))}
    return Modes(
        eigenvalue, error, vectors if keep_vectors else None, info, participation_ratio(vectors, dim)
    )


def default_slice_edges(omega_max: float, n_modes: int, modes_per_slice: int, dim: int = 2) -> np.ndarray:
    """Edges of about ``modes_per_slice`` of the ``n_modes`` modes below ``omega_max`` per
    slice, half as many in the lowest (its real arithmetic filters each mode's two eigenvalues),
    placed by a ``dim``-dimensional Debye solid's count N(omega) ~ omega^dim."""
    n_slices = max(1, round(n_modes / modes_per_slice))
    root = {2: np.sqrt, 3: np.cbrt}[dim]
    return omega_max * root((np.arange(1, n_slices) - 0.5) / (n_slices - 0.5))


def _no_log(line: str) -> None:
    pass


def _factor_bytes_at(z, stiffness, damping, gamma_hat) -> int:
    return _factor_bytes(_factorise_node(z, stiffness, damping, gamma_hat))


class _InProcess:
    """The executor interface of a worker pool, run in this process."""

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        return False

    def map(self, function, *iterables):
        return list(map(function, *iterables))

    def submit(self, function, *args, **kwargs):
        future = Future()
        future.set_result(function(*args, **kwargs))
        return future
