"""The counts and refusals of the contour solver: the inertia count of K' below omega^2, the
memory a solve may plan for, and the checks of a plan and of a slice against it."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from threadpoolctl import threadpool_limits

from jns.errors import JnsError
from jns.modes.contour.slicing import _initial_probes, _max_probes
from jns.modes.qep import vector_bytes

if TYPE_CHECKING:
    from jns.modes.contour.window import _Ordered

MEMORY_FRACTION = 0.5  # a modes solve refuses to plan for more than this share of the machine's memory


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
