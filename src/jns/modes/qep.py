"""Damped modes: the quadratic eigenvalue problem (QEP) of a contact network.

    Q(lambda) v = (lambda^2 I + lambda gamma_hat Gamma' + K') v = 0,  lambda = -beta_hat + i omega_hat.

K' and Gamma' are real symmetric, so eigenvalues come in conjugate pairs; a mode is reported
once, with omega_hat > 0, and every real (overdamped) eigenvalue with omega_hat = 0. The dim
rigid translations (K' t = Gamma' t = 0; two in 2D, three in 3D) are deflated exactly: the
complement of the translations is an invariant subspace of the QEP, and both solvers work
inside it. Degrees of freedom are laid out as in :mod:`jns.space` (dof = dim i + axis); the
solvers take the dimension ``dim`` and refuse matrices that are not of it.

* :func:`dense_modes`: every mode, through the companion linearisation
  A = [[-gamma_hat Gamma', -K'], [I, 0]] of the deflated problem (LAPACK, O(N^3)).
* :func:`contour_modes`: the modes with |omega_hat| < omega_max, by contour-integral projection
  (block Sakurai-Sugiura Rayleigh-Ritz) in slices of the window: the quadrature of
  (1/2 pi i) oint zeta^m Q(z)^{-1} Y dz on a contour around each slice spans the eigenvectors
  inside; the projected QEP gives them. Only sparse factorisations of the N_dof-sized Q(z) are
  needed, never the doubled linearisation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg as la

from jns.errors import JnsError
from jns.matrices import spectral_norm, translations
from jns.space import DIMENSIONS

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


def participation_ratio(vectors: np.ndarray, dim: int) -> np.ndarray:
    """(sum_i |v_i|^2)^2 / (N sum_i |v_i|^4) per mode, |v_i| the displacement of particle i
    (``dim`` components): about 1 for an extended plane wave, about 1/N for a mode on one particle."""
    weight = (np.abs(vectors) ** 2).reshape(vectors.shape[0] // dim, dim, vectors.shape[1]).sum(axis=1)
    return weight.sum(axis=0) ** 2 / (weight.shape[0] * (weight**2).sum(axis=0))


def backward_errors(
    stiffness, damping, gamma_hat: float, eigenvalue: np.ndarray, vectors: np.ndarray, norms=None
):
    """||Q(lambda) v|| / ((|lambda|^2 + |lambda| gamma_hat ||Gamma'|| + ||K'||) ||v||), per column."""
    norm_k, norm_g = norms if norms is not None else (spectral_norm(stiffness), spectral_norm(damping))
    error = np.empty(len(eigenvalue))
    for start in range(0, len(eigenvalue), 256):  # in chunks: a few columns of temporaries at a time
        lam, v = eigenvalue[start : start + 256], vectors[:, start : start + 256]
        residual = lam**2 * v + gamma_hat * lam * (damping @ v) + stiffness @ v
        scale = np.abs(lam) ** 2 + np.abs(lam) * gamma_hat * norm_g + norm_k
        error[start : start + 256] = np.linalg.norm(residual, axis=0) / (scale * np.linalg.norm(v, axis=0))
    return error


def one_per_pair(eigenvalue: np.ndarray, vectors: np.ndarray, real_tolerance: float):
    """Keep omega > 0 of each conjugate pair and the real eigenvalues (set exactly real)."""
    real = np.abs(eigenvalue.imag) <= real_tolerance
    keep = real | (eigenvalue.imag > 0)
    eigenvalue = np.where(real, eigenvalue.real + 0j, eigenvalue)[keep]
    vectors = vectors[:, keep]
    vectors[:, real[keep]] = vectors[:, real[keep]].real
    order = np.lexsort((-eigenvalue.real, eigenvalue.imag))
    return eigenvalue[order], vectors[:, order]


def deflation_basis(n_dof: int, dim: int) -> np.ndarray:
    """Orthonormal basis (n_dof, n_dof - dim) of the complement of the rigid translations."""
    return la.null_space(translations(n_dof // dim, dim).T)


def check_dimension(stiffness, damping, dim: int, norms) -> None:
    """Refuse (JnsError) K' and Gamma' that are not those of particles in ``dim`` dimensions:
    ``dim`` components per particle, and the rigid translations at rest (K' t = Gamma' t = 0,
    to round-off of ``norms`` = (||K'||, ||Gamma'||))."""
    n_dof = stiffness.shape[0]
    if dim not in DIMENSIONS or n_dof % dim:
        raise JnsError(f"{n_dof} degrees of freedom are not {dim!r} per particle (dim is 2 or 3)")
    t = translations(n_dof // dim, dim)
    for name, matrix, norm in zip(("K'", "Gamma'"), (stiffness, damping), norms):
        if np.linalg.norm(matrix @ t, axis=0).max() > 1e-8 * norm:
            raise JnsError(
                f"{name} moves the rigid translations of {dim} dimensions: its layout is not "
                f"dim i + axis with dim = {dim} (pass the packing's dimension)"
            )


def check_no_extra_zero_modes(reduced_stiffness_eigenvalues: np.ndarray, norm_k: float, dim: int) -> None:
    zero = int(np.sum(np.abs(reduced_stiffness_eigenvalues) <= 1e-9 * norm_k))
    if zero:
        raise JnsError(
            f"K' has {zero} zero mode(s) besides the {dim} rigid translations: the network is floppy "
            "(rattlers or under-constrained particles); remove them first"
        )


def dense_bytes(n_dof: int, dim: int) -> int:
    """Bytes of :func:`dense_modes`: the companion matrix (2m square, m = n_dof - dim), its complex
    eigenvectors and the workspace of LAPACK's eig, about 40 bytes per entry."""
    return 40 * (2 * (n_dof - dim)) ** 2


def vector_bytes(n_dof: int, n_modes: float, keep_vectors: bool) -> float:
    """Bytes of the eigenvectors of ``n_modes`` modes: n_dof x 2 n_modes complex (overdamped
    modes have two), a contour solve's slices' and their merged set, and with ``keep_vectors``
    the written real and imaginary parts."""
    return 16 * n_dof * 2 * n_modes * (3 if keep_vectors else 2)


def in_window(modes: Modes, omega_max: float) -> Modes:
    """The modes with omega_hat < ``omega_max`` (the contour solver's window)."""
    keep = modes.omega_hat < omega_max
    return Modes(
        modes.eigenvalue[keep],
        modes.backward_error[keep],
        None if modes.vectors is None else modes.vectors[:, keep],
        {**(modes.info or {}), "omega_max": omega_max},
        None if modes.participation_ratio is None else modes.participation_ratio[keep],
    )


def dense_modes(stiffness, damping, gamma_hat: float, keep_vectors: bool = True, *, dim: int = 2) -> Modes:
    """Every mode of the QEP of particles in ``dim`` dimensions, through the companion
    linearisation of the deflated problem."""
    n_dof = stiffness.shape[0]
    norm_k, norm_g = spectral_norm(stiffness), spectral_norm(damping)
    check_dimension(stiffness, damping, dim, (norm_k, norm_g))
    basis = deflation_basis(n_dof, dim)
    k_red = basis.T @ (stiffness @ basis)
    g_red = basis.T @ (damping @ basis)
    check_no_extra_zero_modes(la.eigvalsh(k_red), norm_k, dim)
    m = n_dof - dim
    companion = np.block([[-gamma_hat * g_red, -k_red], [np.eye(m), np.zeros((m, m))]])
    eigenvalue, z = la.eig(companion, overwrite_a=True, check_finite=False)
    # degenerate real eigenvalues can come back as pairs with imaginary parts ~ 1e-16
    eigenvalue, z = one_per_pair(eigenvalue, z, real_tolerance=1e-10 * math.sqrt(norm_k))
    vectors = basis @ z[:m]
    vectors /= np.linalg.norm(vectors, axis=0)
    error = backward_errors(stiffness, damping, gamma_hat, eigenvalue, vectors, (norm_k, norm_g))
    info = {"n_eigenvalues": 2 * m}
    return Modes(
        eigenvalue, error, vectors if keep_vectors else None, info, participation_ratio(vectors, dim)
    )
