"""The contour solver's driver: the window's slices planned (their counts made in a worker
pool) and checked, each slice solved, their eigenvalues merged into the window's modes."""

from __future__ import annotations

import math
import multiprocessing
import time
from collections.abc import Callable
from concurrent.futures import Future, ProcessPoolExecutor
from dataclasses import dataclass
from functools import partial

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from threadpoolctl import threadpool_limits

from jns.errors import JnsError
from jns.matrices import nested_dissection_order, spectral_norm, translations
from jns.modes.contour.checks import (
    ContourIncomplete,
    _check_plan,
    _factor_bytes,
    memory_limit,
    stiffness_count,
)
from jns.modes.contour.projection import _factorise_node, _solve_slice
from jns.modes.contour.slicing import _plan_slices, default_slice_edges
from jns.modes.qep import (
    Modes,
    backward_errors,
    check_dimension,
    check_no_extra_zero_modes,
    one_per_pair,
    participation_ratio,
)

# a window holding more than this share of the modes is the dense solver's: the contour solver's
# cost grows with the slices (120 modes each), a whole spectrum of them costs far more than dense
WINDOW_SHARE = 0.25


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
