"""The slices of the window omega_hat < omega_max (pure): their bands, contours and undamped
eigenvalue counts, their edges by a Debye count, and the probes each one's filter needs."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from jns.modes.contour.filters import Ellipse, Rectangle, filtered_band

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
# the lowest slice's rectangle is at least this much as tall as wide: a narrower one needs a node
# count that grows as the inverse of its height (a window of omega_max = 1e-6 asked for 1e5)
MIN_RECTANGLE_ASPECT = 0.02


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


def default_slice_edges(omega_max: float, n_modes: int, modes_per_slice: int, dim: int = 2) -> np.ndarray:
    """Edges of about ``modes_per_slice`` of the ``n_modes`` modes below ``omega_max`` per
    slice, half as many in the lowest (its real arithmetic filters each mode's two eigenvalues),
    placed by a ``dim``-dimensional Debye solid's count N(omega) ~ omega^dim."""
    n_slices = max(1, round(n_modes / modes_per_slice))
    root = {2: np.sqrt, 3: np.cbrt}[dim]
    return omega_max * root((np.arange(1, n_slices) - 0.5) / (n_slices - 0.5))
