"""The contours of the sliced solver and their filter (pure): an ellipse (an upper slice), a
rectangle (the lowest slice, the real eigenvalues), the trapezoidal or Gauss-Legendre quadrature
of (1/2 pi i) oint dz / (z - x) on them, and the band of eigenvalues that filter resolves."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np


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
