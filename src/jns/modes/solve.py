"""Damped modes of a packing: the choice of solver and the size checks of a solve (its request's
own checks: :class:`jns.requests.ModesRequest`)."""

from __future__ import annotations

import numpy as np

from jns.errors import JnsError
from jns.matrices import damping_matrix, stiffness_matrix
from jns.modes.contour import WINDOW_SHARE, ContourIncomplete, contour_modes, memory_limit
from jns.modes.qep import BACKWARD_ERROR_LIMIT, Modes, dense_bytes, dense_modes, in_window
from jns.packings.physics import check_no_rattlers
from jns.requests import ModesRequest

METHODS = ("auto", "dense", "contour")
# the solvers' reach counts disks (2D): in dim dimensions it is the same degrees of freedom,
# 2 N / dim particles (the dense solver's cost is that of its companion matrix, 2 (dim N - dim) square)
DENSE_AUTO_MAX_N = 500  # --method auto: dense up to this many particles, contour above
DENSE_MAX_N = 3000  # beyond this the companion matrix alone needs several GB
# a contour window below this frequency holds less than WINDOW_SHARE of the modes of every
# measured packing (that share's top frequency: 0.71 to 1.34 at N 40 to 400, P_hat 1e-4 to 0.5,
# either spring model), and the share below omega is at most WINDOW_SHARE omega / this (the
# low-frequency density of states is flat at most: at P_hat 1e-4 it is, higher it rises)
CONTOUR_OMEGA_FLOOR = 0.6


def resolved_method(n: int, method: str, dim: int = 2) -> str:
    """The solver --method ``method`` uses on ``n`` particles in ``dim`` dimensions (auto: dense
    up to DENSE_AUTO_MAX_N disks' degrees of freedom)."""
    return method if method != "auto" else "dense" if dim * n <= 2 * DENSE_AUTO_MAX_N else "contour"


def window_share(omega_max: float) -> float:
    """An upper estimate, before the packing exists, of the share of a packing's modes below
    ``omega_max`` (:data:`CONTOUR_OMEGA_FLOOR`)."""
    return min(1.0, WINDOW_SHARE * omega_max / CONTOUR_OMEGA_FLOOR)


def check_modes_size(
    n: int, method: str, omega_max: float, keep_vectors: bool = False, memory=None, planned=False, dim=2
) -> float:
    """Refuse a modes solve of ``n`` particles in ``dim`` dimensions that cannot run in ``memory`` bytes (default:
    :func:`memory_limit`): a dense one beyond DENSE_MAX_N or the memory, and, ``planned`` (a
    config's run, before its packing exists), a contour window that may hold more than
    WINDOW_SHARE of the modes (:func:`window_share`) where the dense fallback cannot run, or whose
    estimated memory does not fit (a solve on a packing counts its modes and refuses by the count);
    its estimated seconds (:func:`jns.plan.modes_cost`), before anything is allocated."""
    from jns.plan import modes_cost

    method = resolved_method(n, method, dim)
    if method == "dense" and (reason := _dense_out_of_reach(n, memory, dim)):
        hint = "the mode pictures solve the smallest modes.N densely" if planned else "use --method contour"
        raise JnsError(f"{reason}: {hint}")
    n_modes = window_share(omega_max) * dim * n if method == "contour" else dim * n
    seconds, need = modes_cost(n, method, n_modes, keep_vectors, dim)
    if planned and method == "contour":
        if window_share(omega_max) >= WINDOW_SHARE and (reason := _dense_out_of_reach(n, memory, dim)):
            raise JnsError(
                f"omega_max {omega_max:g} may hold more than {WINDOW_SHARE:g} of the modes (below "
                f"{CONTOUR_OMEGA_FLOOR:g} it holds less in every packing), beyond the contour solver, and "
                f"{reason}: lower omega_max"
            )
        limit = memory_limit() if memory is None else memory
        if need > limit:
            raise JnsError(
                f"the contour solve of N = {n} below omega_max {omega_max:g} may need about "
                f"{need / 2**30:.3g} GiB, above {limit / 2**30:.3g} GiB: lower omega_max"
            )
    return seconds


def solve_modes(
    packing,
    gamma_hat: float,
    *,
    method: str = "auto",
    omega_max: float = 0.1,
    springs: str = "unstressed",
    keep_vectors: bool = False,
    log=None,
    dashpots: str = "full",
) -> tuple[Modes, str]:
    """Damped modes of a packing; returns the modes and the method used.

    The dimension is the packing's (:attr:`jns.packings.physics.Packing.space`). A contour solve
    that cannot resolve its window (:class:`jns.modes.contour.ContourIncomplete`)
    is done by the dense solver where that fits (N up to :data:`DENSE_MAX_N`, within the memory
    limit), restricted to the window (method "dense", ``info["omega_max"]`` set); elsewhere it is
    refused. Refuses (JnsError) a packing with rattlers or extra zero modes, and any result with a
    backward error above :data:`BACKWARD_ERROR_LIMIT` or not a number.
    """
    ModesRequest((gamma_hat,), omega_max, method, springs, keep_vectors, dashpots)  # its checks
    contacts, n, dim = packing.contacts(), packing.n, packing.space.dim
    check_no_rattlers(contacts, n, "packing", "rattlers give extra zero modes")
    method = resolved_method(n, method, dim)
    if method == "dense" and (reason := _dense_out_of_reach(n, dim=dim)):
        raise JnsError(f"{reason}: use --method contour")
    stiffness = stiffness_matrix(contacts, n, springs)
    damping = damping_matrix(contacts, n, dashpots)  # dashpots: jns.matrices.DASHPOT_MODELS
    if method == "dense":
        if log:
            particles = "disks" if dim == 2 else "spheres"
            log(f"dense QEP of {n} {particles} ({2 * dim * n}-square companion matrix)")
        modes = dense_modes(stiffness, damping, gamma_hat, keep_vectors=keep_vectors, dim=dim)
    else:
        try:
            modes = contour_modes(
                stiffness, damping, gamma_hat, omega_max, keep_vectors=keep_vectors, log=log, dim=dim
            )
        except ContourIncomplete as err:
            if reason := _dense_out_of_reach(n, dim=dim):
                raise JnsError(
                    f"contour solve incomplete: {err}; {reason}: use a smaller omega_max"
                ) from None
            if log:
                log(f"contour: {err}: the dense solver instead, on the window omega_hat < {omega_max:g}")
            modes = in_window(
                dense_modes(stiffness, damping, gamma_hat, keep_vectors=keep_vectors, dim=dim), omega_max
            )
            method = "dense"
    failed = ~(modes.backward_error <= BACKWARD_ERROR_LIMIT)  # NaN fails too
    if failed.any():
        raise JnsError(
            f"{int(failed.sum())} mode(s) with backward error above {BACKWARD_ERROR_LIMIT:g} or not a number "
            f"(worst {np.max(modes.backward_error[failed]):.2e}): no result written"
        )
    return modes, method


def _dense_out_of_reach(n: int, memory=None, dim: int = 2) -> str:
    """Why the dense solver cannot take N = ``n`` particles in ``dim`` dimensions in ``memory``
    bytes (default: :func:`memory_limit`), "" if it can."""
    if dim * n > 2 * DENSE_MAX_N:
        return (
            f"dense modes for N = {n} need a {2 * dim * n}-square matrix (dense up to N = "
            f"{2 * DENSE_MAX_N // dim})"
        )
    limit = memory_limit() if memory is None else memory
    if dense_bytes(dim * n, dim) > limit:
        where = "the limit of" if memory is None else "the"
        return (
            f"dense modes for N = {n} need about {dense_bytes(dim * n, dim) / 2**30:.2g} GiB, above {where} "
            f"{limit / 2**30:.2g} GiB{' (JNS_MEMORY_GIB)' if memory is None else ''}"
        )
    return ""
