"""Power-law fits of the scaling claims (pure): exponents with their standard errors.

``pooled_exponent`` fits log y = e log x + c_g with one free intercept per group g (e.g. the
exponent of alpha_hat in gamma_hat, pooled over every (P_hat, omega_hat) with two or more
gamma_hat values). Its standard error is the least-squares one, from the residual scatter
about the pooled line (NaN when no degree of freedom is left).

``slope_break`` fits a broken power law, log y = c + s_1 min(log x - t, 0) + s_2 max(log x - t, 0),
with a free break t: where a curve changes slope (a crossover), wherever its two laws' prefactors
put their meeting point.

``nearest_on_log_scale`` picks the grid value nearest a target on a log scale (a pressure or a
damping of the study nearest the paper's, or a sediment's).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ExponentFit:
    exponent: float
    stderr: float
    n_points: int
    n_groups: int

    def __str__(self) -> str:
        if not np.isfinite(self.exponent):
            return "n/a"
        spread = f" +- {self.stderr:.2g}" if np.isfinite(self.stderr) else ""
        return f"{self.exponent:.3g}{spread}"


NO_FIT = ExponentFit(np.nan, np.nan, 0, 0)


def pooled_exponent(x, y, group=None) -> ExponentFit:
    """The exponent e of y ~ x^e shared by every group, each group with its own prefactor.

    Non-finite or non-positive points are dropped, then groups with fewer than two distinct x.
    """
    x, y = np.asarray(x, float).ravel(), np.asarray(y, float).ravel()
    group = (
        np.zeros(x.size, int)
        if group is None
        else np.unique(np.asarray(group).ravel(), return_inverse=True)[1]
    )
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    log_x, log_y, group = np.log(x[ok]), np.log(y[ok]), group[ok]
    keep = np.zeros(log_x.size, bool)
    for g in np.unique(group):
        members = group == g
        keep |= members & (np.unique(log_x[members]).size >= 2)
    log_x, log_y, group = log_x[keep], log_y[keep], group[keep]
    if log_x.size < 2:
        return NO_FIT
    labels, group = np.unique(group, return_inverse=True)
    counts = np.bincount(group)
    centred_x = log_x - (np.bincount(group, log_x) / counts)[group]
    centred_y = log_y - (np.bincount(group, log_y) / counts)[group]
    exponent = float(centred_x @ centred_y / (centred_x @ centred_x))
    dof = log_x.size - labels.size - 1
    residual = centred_y - exponent * centred_x
    stderr = float(np.sqrt(residual @ residual / dof / (centred_x @ centred_x))) if dof > 0 else np.nan
    return ExponentFit(exponent, stderr, int(log_x.size), int(labels.size))


@dataclass(frozen=True)
class SlopeBreak:
    """A broken power law: slopes ``below`` and ``above`` the break ``x_break`` (NaN: no break)."""

    x_break: float
    below: float
    above: float
    n_points: int


NO_BREAK = SlopeBreak(np.nan, np.nan, np.nan, 0)
BREAK_GRID = 400  # trial breaks, uniform in log x between the second and the second-last point


MIN_SLOPE_CHANGE = 0.25  # a smaller fall of the slope is no crossover (noise on one power law)


def slope_break(x, y, min_side: int = 2, min_change: float = MIN_SLOPE_CHANGE) -> SlopeBreak:
    """The continuous two-slope power law through (x, y) with the least squared log residual.

    The break is searched on a log-uniform grid that leaves at least ``min_side`` points on each
    side; non-finite or non-positive points are dropped. NaN when fewer than 2 ``min_side`` + 1
    distinct x remain, or when the slope falls by less than ``min_change`` across the break (no
    crossover to a weaker law).
    """
    x, y = np.asarray(x, float).ravel(), np.asarray(y, float).ravel()
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    log_x, log_y = np.log(x[ok]), np.log(y[ok])
    distinct = np.unique(log_x)
    if distinct.size < 2 * min_side + 1:
        return NO_BREAK
    # the break lies between the min_side-th distinct x and the min_side-th from the top
    trials = np.linspace(distinct[min_side - 1], distinct[-min_side], BREAK_GRID)
    shifted = log_x[None, :] - trials[:, None]
    basis = np.stack([np.ones_like(shifted), np.minimum(shifted, 0), np.maximum(shifted, 0)], axis=-1)
    normal = np.einsum("tni,tnj->tij", basis, basis)
    coefficients = np.linalg.solve(normal, np.einsum("tni,n->ti", basis, log_y)[..., None])[..., 0]
    residuals = log_y[None, :] - np.einsum("tni,ti->tn", basis, coefficients)
    best = int(np.argmin(np.einsum("tn,tn->t", residuals, residuals)))
    t, below, above = trials[best], float(coefficients[best, 1]), float(coefficients[best, 2])
    if not below - above >= min_change:
        return NO_BREAK
    return SlopeBreak(float(np.exp(t)), below, above, int(log_x.size))


def prefactor_fit(x, y, exponent: float, offset: float = 0.0) -> tuple[float, float]:
    """The coefficient C of y = offset + C x^exponent by least squares, and its standard error."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    basis, target = x[ok] ** exponent, y[ok] - offset
    if basis.size == 0:
        return np.nan, np.nan
    coefficient = float(basis @ target / (basis @ basis))
    dof = basis.size - 1
    residual = target - coefficient * basis
    stderr = float(np.sqrt(residual @ residual / dof / (basis @ basis))) if dof > 0 else np.nan
    return coefficient, stderr


def nearest_on_log_scale(values, target: float):
    """The value of ``values`` nearest ``target`` on a log scale.

    Parameters
    ----------
    values : iterable of float
        The candidates (a grid of pressures or dampings).
    target : float
        The value to match, > 0.

    Returns
    -------
    float
        The candidate with the smallest ``|ln(value / target)|``, as given; ties go to the
        first. A candidate <= 0 is infinitely far (the first one when every candidate is); NaN
        when there is none.
    """
    values = list(values)
    if not values:
        return math.nan
    return min(values, key=lambda value: abs(math.log(value / target)) if value > 0 else math.inf)
