"""Damped modes: the quadratic eigenvalue problem (QEP) of a contact network.

    Q(lambda) v = (lambda^2 I + lambda gamma_hat Gamma' + K') v = 0,  lambda = -beta_hat + i omega_hat.

K' and Gamma' are real symmetric, so eigenvalues come in conjugate pairs; a mode is reported
once, with omega_hat > 0, and every real (overdamped) eigenvalue with omega_hat = 0. The two
rigid translations (K' t = Gamma' t = 0) are deflated exactly: the complement of the
translations is an invariant subspace of the QEP, and both solvers work inside it.

* :func:`dense_modes`: every mode, through the companion linearisation
  A = [[-gamma_hat Gamma', -K'], [I, 0]] of the deflated problem (LAPACK, O(N^3)).
* :func:`contour_modes`: the modes with |omega_hat| < omega_max, by contour-integral projection
  (block Sakurai-Sugiura Rayleigh-Ritz): the quadrature of (1/2 pi i) oint zeta^m Q(z)^{-1} Y dz
  on a rectangle spans the eigenvectors inside; the projected QEP gives them. Only sparse
  factorisations of the N_dof-sized Q(z) are needed, never the doubled linearisation.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from jns.errors import JnsError
from jns.matrices import SPRING_MODELS, damping_matrix, stiffness_matrix, translations
from jns.packing import MIN_CONTACTS

BACKWARD_ERROR_LIMIT = 1e-8


@dataclass
class Modes:
    """Modes of a QEP: ``eigenvalue`` lambda (complex), ``backward_error``, optional ``vectors``
    (N_dof, n_modes), and the number of eigenvalues of the problem counted by the solver."""

    eigenvalue: np.ndarray
    backward_error: np.ndarray
    vectors: np.ndarray | None = None
    info: dict | None = None
    participation_ratio: np.ndarray | None = None

    @property
    def omega_hat(self) -> np.ndarray:
        return self.eigenvalue.imag

    @property
    def beta_hat(self) -> np.ndarray:
        return -self.eigenvalue.real


def participation_ratio(vectors: np.ndarray) -> np.ndarray:
    """(sum_i |v_i|^2)^2 / (N sum_i |v_i|^4) per mode, |v_i| the displacement of particle i:
    about 1 for an extended plane wave, about 1/N for a mode on one particle."""
    weight = (np.abs(vectors) ** 2).reshape(-1, 2, vectors.shape[1]).sum(axis=1)
    return weight.sum(axis=0) ** 2 / (weight.shape[0] * (weight**2).sum(axis=0))


def spectral_norm(matrix: sp.spmatrix) -> float:
    """2-norm of a real symmetric matrix (its largest |eigenvalue|); above 400 rows by Lanczos,
    to about 1e-5 relative and from below (a loose tolerance: tiled channels have nearly
    degenerate top eigenvalues, on which a tight one converges slowly)."""
    if matrix.shape[0] <= 400:
        return float(np.abs(la.eigvalsh(matrix.toarray())).max())
    start = np.random.default_rng(0).standard_normal(matrix.shape[0])  # seeded: the same norm every run
    return float(abs(spla.eigsh(matrix, k=1, which="LM", return_eigenvectors=False, tol=1e-4, v0=start)[0]))


def backward_errors(stiffness, damping, gamma_hat: float, eigenvalue: np.ndarray, vectors: np.ndarray, norms=None):
    """||Q(lambda) v|| / ((|lambda|^2 + |lambda| gamma_hat ||Gamma'|| + ||K'||) ||v||), per column."""
    norm_k, norm_g = norms if norms is not None else (spectral_norm(stiffness), spectral_norm(damping))
    error = np.empty(len(eigenvalue))
    for start in range(0, len(eigenvalue), 256):  # in chunks: a few columns of temporaries at a time
        lam, v = eigenvalue[start : start + 256], vectors[:, start : start + 256]
        residual = lam**2 * v + gamma_hat * lam * (damping @ v) + stiffness @ v
        scale = np.abs(lam) ** 2 + np.abs(lam) * gamma_hat * norm_g + norm_k
        error[start : start + 256] = np.linalg.norm(residual, axis=0) / (scale * np.linalg.norm(v, axis=0))
    return error


def _one_per_pair(eigenvalue: np.ndarray, vectors: np.ndarray, real_tolerance: float):
    """Keep omega > 0 of each conjugate pair and the real eigenvalues (set exactly real)."""
    real = np.abs(eigenvalue.imag) <= real_tolerance
    keep = real | (eigenvalue.imag > 0)
    eigenvalue = np.where(real, eigenvalue.real + 0j, eigenvalue)[keep]
    vectors = vectors[:, keep]
    vectors[:, real[keep]] = vectors[:, real[keep]].real
    order = np.lexsort((-eigenvalue.real, eigenvalue.imag))
    return eigenvalue[order], vectors[:, order]


def _deflation_basis(n_dof: int) -> np.ndarray:
    """Orthonormal basis (n_dof, n_dof - 2) of the complement of the rigid translations."""
    return la.null_space(translations(n_dof // 2).T)


def check_no_extra_zero_modes(reduced_stiffness_eigenvalues: np.ndarray, norm_k: float) -> None:
    zero = int(np.sum(np.abs(reduced_stiffness_eigenvalues) <= 1e-9 * norm_k))
    if zero:
        raise JnsError(
            f"K' has {zero} zero mode(s) besides the 2 rigid translations: the network is floppy "
            "(rattlers or under-constrained particles); remove them first"
        )


def dense_modes(stiffness, damping, gamma_hat: float, keep_vectors: bool = True) -> Modes:
    """Every mode of the QEP, through the companion linearisation of the deflated problem."""
    n_dof = stiffness.shape[0]
    basis = _deflation_basis(n_dof)
    k_red = basis.T @ (stiffness @ basis)
    g_red = basis.T @ (damping @ basis)
    norm_k, norm_g = spectral_norm(stiffness), spectral_norm(damping)
    check_no_extra_zero_modes(la.eigvalsh(k_red), norm_k)
    m = n_dof - 2
    companion = np.block([[-gamma_hat * g_red, -k_red], [np.eye(m), np.zeros((m, m))]])
    eigenvalue, z = la.eig(companion, overwrite_a=True, check_finite=False)
    # degenerate real eigenvalues can come back as pairs with imaginary parts ~ 1e-16
    eigenvalue, z = _one_per_pair(eigenvalue, z, real_tolerance=1e-10 * math.sqrt(norm_k))
    vectors = basis @ z[:m]
    vectors /= np.linalg.norm(vectors, axis=0)
    error = backward_errors(stiffness, damping, gamma_hat, eigenvalue, vectors, (norm_k, norm_g))
    info = {"n_eigenvalues": 2 * m}
    return Modes(eigenvalue, error, vectors if keep_vectors else None, info, participation_ratio(vectors))


@dataclass(frozen=True)
class Rectangle:
    """The contour: Re z in [left, right], |Im z| <= half_height, traversed counterclockwise."""

    left: float
    right: float
    half_height: float

    def contains(self, z: np.ndarray) -> np.ndarray:
        return (z.real > self.left) & (z.real < self.right) & (np.abs(z.imag) < self.half_height)

    def upper_quadrature(self, nodes_per_side: int, max_spacing: float = np.inf):
        """Gauss-Legendre nodes and weights of (1/2 pi i) oint f dz on the upper half of the
        contour; for f(conj z) = conj f(z) the full integral is 2 Re of the sum.

        Each side gets at least ``nodes_per_side`` nodes (an even number, so none falls on the
        real axis), more where needed to keep the mean node spacing below ``max_spacing``.
        """
        h = self.half_height
        corners = [complex(self.right, -h), complex(self.right, h), complex(self.left, h), complex(self.left, -h)]
        nodes, weights = [], []
        for start, end in zip(corners[:3], corners[1:]):  # right side, top, left side
            count = max(nodes_per_side, 2 * math.ceil(0.5 * abs(end - start) / max_spacing))
            t, w = np.polynomial.legendre.leggauss(count)
            z = 0.5 * (start + end) + 0.5 * (end - start) * t
            dz = 0.5 * (end - start) * w
            upper = z.imag > 0
            nodes.append(z[upper])
            weights.append(dz[upper] / (2j * np.pi))
        return np.concatenate(nodes), np.concatenate(weights)


def contour_rectangle(stiffness, damping, gamma_hat: float, omega_max: float) -> Rectangle:
    """A rectangle holding exactly the eigenvalues with |omega| < omega_max.

    For a normalised eigenvector, lambda = (-gamma g +- sqrt(gamma^2 g^2 - 4k)) / 2 with
    g = v* Gamma' v in [0, ||Gamma'||] and k = v* K' v, so -Re lambda <= gamma_hat ||Gamma'|| when
    K' >= 0; a negative eigenvalue mu of K' (stressed springs) allows Re lambda up to sqrt(-mu).
    """
    pad = 0.5 * omega_max
    mu = float(spla.eigsh(stiffness, k=1, sigma=-1e-3, which="LM", return_eigenvectors=False)[0])
    return Rectangle(
        left=-(gamma_hat * spectral_norm(damping) + pad),
        right=math.sqrt(max(0.0, -mu)) + pad,
        half_height=omega_max,
    )


def _filtered_moments(factors, nodes, weights, center, radius, probes, n_moments, deflate):
    """S = [S_0 ... S_{M-1}], S_m = 2 Re sum_k w_k zeta_k^m Q(z_k)^{-1} Y (real, deflated)."""
    n, n_probes = probes.shape
    moments = np.zeros((n, n_moments, n_probes))  # reshaped to (n, M L) without a copy
    complex_probes = probes.astype(complex)
    for lu, z, w in zip(factors, nodes, weights):
        solved = lu.solve(complex_probes)
        real, imag = solved.real, solved.imag
        coefficient = 2.0 * w
        for m in range(n_moments):  # 2 Re(c X) = 2 (Re c Re X - Im c Im X)
            moments[:, m] += coefficient.real * real
            moments[:, m] -= coefficient.imag * imag
            coefficient *= (z - center) / radius
    return deflate(moments.reshape(n, n_moments * n_probes))


def _orthonormal_basis(block: np.ndarray, rank_tolerance: float = 1e-12) -> np.ndarray:
    """An orthonormal basis of the numerically significant span of ``block`` (thin SVD)."""
    u, sigma, _ = la.svd(block / np.linalg.norm(block, axis=0), full_matrices=False, check_finite=False)
    return u[:, sigma > rank_tolerance * sigma[0]]


def contour_modes(
    stiffness,
    damping,
    gamma_hat: float,
    omega_max: float = 0.1,
    *,
    n_moments: int = 8,
    nodes_per_side: int = 16,
    buffer: float = 0.15,
    tolerance: float = 1e-10,
    seed: int = 0,
    keep_vectors: bool = True,
    log: Callable[[str], None] | None = None,
) -> Modes:
    """The modes with |omega_hat| < omega_max, by contour-integral projection.

    The filter's contour is ``1 + buffer`` times taller than the target, so that every reported
    eigenvalue lies well inside it. Its eigenvalue count is first estimated stochastically from
    (1/2 pi i) oint tr(Q(z)^{-1} Q'(z)) dz (the argument principle, Rademacher probes). The
    probe block starts at 1.6 times that estimate (divided among the moments) and grows by 1.3
    until the Rayleigh-Ritz subspace exceeds 1.25 times the eigenvalues inside the contour,
    every target eigenvalue has backward error <= ``tolerance``, and the count agrees with the
    estimate (or with the previous, smaller block).
    """
    start = time.perf_counter()
    n_dof = stiffness.shape[0]
    rng = np.random.default_rng(seed)
    t = translations(n_dof // 2)

    def progress(line):
        if log:
            log(f"contour [{time.perf_counter() - start:6.1f} s]: {line}")

    def deflate(block):
        return block - t @ (t.T @ block)

    norms = (spectral_norm(stiffness), spectral_norm(damping))
    target = contour_rectangle(stiffness, damping, gamma_hat, omega_max)
    contour = Rectangle(target.left, target.right, (1 + buffer) * omega_max)
    # eigenvalues just outside the contour are suppressed only if the quadrature resolves the
    # buffer between the target and the contour: node spacing at most twice the buffer
    nodes, weights = contour.upper_quadrature(nodes_per_side, max_spacing=2 * buffer * omega_max)
    center = 0.5 * (contour.left + contour.right)
    radius = math.hypot(0.5 * (contour.right - contour.left), contour.half_height)
    identity = sp.identity(n_dof, format="csc")
    stiffness_csc, damping_csc = stiffness.tocsc(), damping.tocsc()
    # Q(z) is complex symmetric: a symmetric fill-reducing ordering with (threshold) diagonal
    # pivots keeps the factors about 3 times sparser than SuperLU's default COLAMD
    factors = [
        spla.splu((z * z * identity + (z * gamma_hat) * damping_csc + stiffness_csc).tocsc(),
                  permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.01, options={"SymmetricMode": True})
        for z in nodes
    ]
    progress(f"Re in [{contour.left:.4g}, {contour.right:.4g}], |Im| < {contour.half_height:.4g}, "
        f"{2 * len(nodes)} nodes; factorised")

    # argument-principle count: tr((1/2 pi i) oint Q^{-1}(z) Q'(z) dz) with Rademacher probes
    n_trace = min(64, n_dof)
    rademacher = deflate(rng.choice([-1.0, 1.0], size=(n_dof, n_trace)))
    samples = np.zeros(n_trace)
    for lu, z, w in zip(factors, nodes, weights):
        derivative = 2 * z * rademacher + gamma_hat * (damping_csc @ rademacher)
        samples += 2.0 * np.real(w * np.einsum("ij,ij->j", rademacher, lu.solve(derivative.astype(complex))))
    estimate, estimate_error = samples.mean(), samples.std(ddof=1) / math.sqrt(n_trace)
    progress(f"about {estimate:.0f} +- {estimate_error:.1f} eigenvalues inside the contour (stochastic trace)")

    n_probes = max(2, math.ceil(1.6 * estimate / n_moments) + 2)
    previous = None
    while True:
        probes = deflate(rng.standard_normal((n_dof, n_probes)))
        basis = _orthonormal_basis(_filtered_moments(factors, nodes, weights, center, radius, probes, n_moments, deflate))
        r = basis.shape[1]
        k_red = basis.T @ (stiffness @ basis)
        g_red = basis.T @ (damping @ basis)
        companion = np.block([[-gamma_hat * g_red, -k_red], [np.eye(r), np.zeros((r, r))]])
        theta, z = la.eig(companion, overwrite_a=True, check_finite=False)
        in_contour = int(contour.contains(theta).sum())
        wanted = target.contains(theta)
        theta, vectors = theta[wanted], basis @ z[:r, wanted]
        error = backward_errors(stiffness, damping, gamma_hat, theta, vectors, norms)
        worst = float(error.max()) if len(error) else 0.0
        found = len(theta)
        progress(f"{n_probes} probes x {n_moments} moments, subspace {r}: {in_contour} in the contour, "
            f"{found} wanted, worst backward error {worst:.2e}")
        good = worst <= tolerance and r >= 1.25 * in_contour
        agrees = abs(in_contour - estimate) <= max(3 * estimate_error, 2.0)
        if (good and (agrees or found == previous)) or r >= n_dof - 2 or n_probes * n_moments >= n_dof - 2:
            break
        previous = found if good else None
        n_probes = math.ceil(1.3 * n_probes) + 1

    zero = np.abs(theta) <= 1e-9 * math.sqrt(norms[0])
    if zero.any():
        check_no_extra_zero_modes(np.zeros(int(zero.sum())), 1.0)
    eigenvalue, vectors = _one_per_pair(theta, vectors, real_tolerance=1e-10 * math.sqrt(norms[0]))
    vectors /= np.linalg.norm(vectors, axis=0)
    # recomputed: real eigenvalues and their vectors were made exactly real above
    error = backward_errors(stiffness, damping, gamma_hat, eigenvalue, vectors, norms)
    info = {"n_eigenvalues_inside": found, "count_estimate": float(estimate), "n_probes": n_probes,
            "n_moments": n_moments, "subspace": r}
    return Modes(eigenvalue, error, vectors if keep_vectors else None, info, participation_ratio(vectors))


METHODS = ("auto", "dense", "contour")
DENSE_AUTO_MAX_N = 500  # --method auto: dense up to this many particles, contour above
DENSE_MAX_N = 3000  # beyond this the companion matrix alone needs several GB


def validate_mode_request(gamma_hat: float, omega_max: float, method: str, springs: str) -> None:
    if not gamma_hat >= 0 or not math.isfinite(gamma_hat):
        raise JnsError(f"gamma_hat must be a finite number >= 0, got {gamma_hat!r}")
    if not omega_max > 0 or not math.isfinite(omega_max):
        raise JnsError(f"omega_max must be a finite number > 0, got {omega_max!r}")
    if method not in METHODS:
        raise JnsError(f"unknown method {method!r}: choose one of {', '.join(METHODS)}")
    if springs not in SPRING_MODELS:
        raise JnsError(f"unknown spring model {springs!r}: choose one of {', '.join(SPRING_MODELS)}")


def solve_modes(packing, gamma_hat: float, *, method: str = "auto", omega_max: float = 0.1,
                springs: str = "unstressed", keep_vectors: bool = False, log=None) -> tuple[Modes, str]:
    """Damped modes of a packing; returns the modes and the method used.

    Refuses (JnsError) a packing with rattlers or extra zero modes, and fails loudly
    (RuntimeError) if any returned mode has backward error above :data:`BACKWARD_ERROR_LIMIT`.
    """
    validate_mode_request(gamma_hat, omega_max, method, springs)
    contacts = packing.contacts()
    degree = contacts.degree(packing.n)
    if (degree < MIN_CONTACTS).any():
        raise JnsError(
            f"packing has {int((degree < MIN_CONTACTS).sum())} particle(s) with fewer than {MIN_CONTACTS} contacts "
            "(rattlers give extra zero modes): remove them first"
        )
    if method == "auto":
        method = "dense" if packing.n <= DENSE_AUTO_MAX_N else "contour"
    if method == "dense" and packing.n > DENSE_MAX_N:
        raise JnsError(f"dense modes for N = {packing.n} need a {4 * packing.n}-square matrix: use --method contour")
    stiffness = stiffness_matrix(contacts, packing.n, springs)
    damping = damping_matrix(contacts, packing.n)
    if method == "dense":
        modes = dense_modes(stiffness, damping, gamma_hat, keep_vectors=keep_vectors)
    else:
        modes = contour_modes(stiffness, damping, gamma_hat, omega_max, keep_vectors=keep_vectors, log=log)
    if len(modes.backward_error) and modes.backward_error.max() > BACKWARD_ERROR_LIMIT:
        raise RuntimeError(
            f"{int((modes.backward_error > BACKWARD_ERROR_LIMIT).sum())} mode(s) with backward error above "
            f"{BACKWARD_ERROR_LIMIT:g} (worst {modes.backward_error.max():.2e})"
        )
    return modes, method
