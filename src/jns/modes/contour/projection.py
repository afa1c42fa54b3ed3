"""One slice's solve: its contour's nodes factorised one at a time, the filtered moments of
random probes, Rayleigh-Ritz on the projected QEP, inverse iteration for the pairs left short."""

from __future__ import annotations

import math
import time

import numpy as np
import scipy.linalg as la
import scipy.linalg.blas as blas
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from jns.errors import JnsError
from jns.modes.contour.checks import ContourIncomplete, _check_memory, _factor_bytes
from jns.modes.contour.slicing import Slice, _initial_probes, _max_probes
from jns.modes.qep import backward_errors

REFINEMENTS = 3  # rounds of inverse iteration for the Ritz pairs a filter pass leaves short
# a Ritz pair in the band with a backward error between the tolerance and this is an eigenpair
# not yet converged (spurious Ritz values of the projected QEP lie far above)
NEAR_ERROR = 1e-4
# a slice whose subspace exceeds this share of the deflated space costs about what the dense
# solver does, and a subspace close to the whole space (0.97 and more, seen) no longer resolves
# its band: its pairs stop converging
DENSE_SHARE = 0.8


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
