"""jns' predicted sediment attenuation against published measurements (pure: runs in, numbers out).

The prediction is the paper's application: the simulated compression alpha_hat at the simulated
P_hat nearest the sediment's own, omega_hat / omega_c placed on the sediment's f_c and
alpha = alpha_hat / d (:func:`jns.analysis.physical.to_physical`), in dB/m (8.686 dB per neper),
seed means, one curve per gamma_hat. Each curve with gamma_hat > 0 gives two power laws, fitted
by least squares to log alpha against log f: *below* over its points with omega_hat < omega_c,
*above* over omega_c < omega_hat < 1 (the paper's scattering regime, ``SCATTERING_TOP``).

* **gamma_match**: the gamma_hat whose prediction below f_c matches the measured magnitude
  (:data:`jns.analysis.sediment_data.BELOW`, a fitted law over its band): the mismatch
  log(alpha_pred / alpha_meas) at the band's geometric-centre frequency, the prediction taken
  from each gamma_hat's *below* law, interpolated linearly in log gamma_hat to zero between the
  two grid values that bracket it (NaN if no two do: the grid does not reach the measurement).
* **above_ratio**: the prediction at gamma_match (log alpha of the *above* laws interpolated in
  log gamma_hat), at the geometric centre of the band of
  :data:`~jns.analysis.sediment_data.ABOVE_MAGNITUDE`, over the geometric middle of its
  stated range of values.
* **slope_below**, **slope_above**: the exponents of the *below* and *above* laws interpolated
  to gamma_match, beside the measured slopes of ``BELOW`` and ``ABOVE_SLOPE``.

Their uncertainties (:func:`seed_errors`): each seed compared on its own, seeds as replicates.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from jns.analysis import sediment_data
from jns.analysis.physical import DB_PER_NEPER, Sediment, crossover_frequency, sediment_p_hat, to_physical
from jns.analysis.scaling import nearest_on_log_scale
from jns.paper_claims import SCATTERING_TOP

CURVE_COLUMNS = ["P_hat", "gamma_hat", "omega_over_omega_c", "omega_hat", "frequency", "alpha_db", "sem_db"]


def nearest_pressure(p_hats, sediment: Sediment, prefactor: str = "paper") -> float:
    """The simulated P_hat nearest (in log) the sediment's own; NaN if none."""
    p_hats = np.unique(np.asarray(p_hats, dtype=float))
    return float(nearest_on_log_scale(p_hats, sediment_p_hat(sediment, prefactor)))


def prediction_curves(runs: pd.DataFrame, sediment: Sediment, prefactor: str = "paper") -> pd.DataFrame:
    """jns' predicted compression attenuation for ``sediment`` (columns ``CURVE_COLUMNS``):
    seed means of alpha_hat at the simulated P_hat nearest its own, per gamma_hat and
    omega_hat / omega_c, at frequency (Hz) omega_hat / omega_c f_c, alpha_db (dB/m) and the
    seeds' standard error sem_db (NaN for one seed)."""
    sel = runs[runs.polarization == "compression"] if len(runs) else runs
    if not len(sel):
        return pd.DataFrame(columns=CURVE_COLUMNS)
    sel = sel[sel.P_hat == nearest_pressure(sel.P_hat, sediment, prefactor)]
    grouped = sel.groupby(["P_hat", "gamma_hat", "omega_over_omega_c"])
    table = grouped.agg(
        omega_hat=("omega_hat", "mean"),
        mean=("alpha_hat", "mean"),
        std=("alpha_hat", lambda a: a.std(ddof=1)),
        count=("alpha_hat", "count"),
    ).reset_index()
    frequency, alpha = to_physical(
        table.omega_over_omega_c.to_numpy(), table["mean"].to_numpy(), sediment, prefactor
    )
    sem = np.where(table["count"] >= 2, table["std"] / np.sqrt(table["count"]), np.nan)
    table["frequency"] = frequency
    table["alpha_db"] = DB_PER_NEPER * alpha
    table["sem_db"] = DB_PER_NEPER * to_physical(1.0, sem, sediment, prefactor)[1]
    return table[CURVE_COLUMNS]


def side(curves: pd.DataFrame, which: str) -> pd.DataFrame:
    """The points of ``curves`` below omega_c, or above it up to omega_hat = SCATTERING_TOP."""
    if which == "below":
        return curves[curves.omega_over_omega_c < 1]
    return curves[(curves.omega_over_omega_c > 1) & (curves.omega_hat < SCATTERING_TOP)]


def side_laws(curves: pd.DataFrame, which: str) -> pd.DataFrame:
    """Per gamma_hat, the power law log10 alpha_db = intercept + slope log10 f (Hz) through the
    positive points on ``which`` side of omega_c (columns gamma_hat, slope, intercept, points;
    NaN with fewer than 2 points)."""
    rows = []
    for gamma_hat, curve in side(curves[curves.gamma_hat > 0], which).groupby("gamma_hat"):
        curve = curve[curve.alpha_db > 0]
        if len(curve) >= 2:
            slope, intercept = np.polyfit(np.log10(curve.frequency), np.log10(curve.alpha_db), 1)
        else:
            slope = intercept = math.nan
        rows.append({"gamma_hat": gamma_hat, "slope": slope, "intercept": intercept, "points": len(curve)})
    return pd.DataFrame(rows, columns=["gamma_hat", "slope", "intercept", "points"])


def centre(band_hz: tuple[float, float]) -> float:
    """The geometric centre of a band (Hz)."""
    return math.sqrt(band_hz[0] * band_hz[1])


def log_crossing(gammas, values) -> float:
    """The gamma where ``values`` (finite, over ascending ``gammas``) first crosses zero, by
    linear interpolation in log gamma between the two grid values that bracket it; NaN if none."""
    g, v = np.asarray(gammas, dtype=float), np.asarray(values, dtype=float)
    keep = np.isfinite(v) & (g > 0)
    g, v = g[keep], v[keep]
    order = np.argsort(g)
    g, v = g[order], v[order]
    for i in range(len(g)):
        if v[i] == 0:
            return float(g[i])
        if i + 1 < len(g) and v[i] * v[i + 1] < 0:
            t = v[i] / (v[i] - v[i + 1])
            return float(10 ** (np.log10(g[i]) + t * (np.log10(g[i + 1]) - np.log10(g[i]))))
    return math.nan


def at_gamma(gammas, values, gamma: float) -> float:
    """``values`` interpolated linearly in log gamma to ``gamma`` (NaN outside the finite ones)."""
    g, v = np.asarray(gammas, dtype=float), np.asarray(values, dtype=float)
    keep = np.isfinite(v) & (g > 0)
    g, v = g[keep], v[keep]
    if not (np.isfinite(gamma) and gamma > 0 and len(g)) or not (g.min() <= gamma <= g.max()):
        return math.nan
    order = np.argsort(g)
    return float(np.interp(np.log10(gamma), np.log10(g[order]), v[order]))


@dataclass(frozen=True)
class Comparison:
    """jns' prediction against the measurements (frequencies in Hz, attenuation in dB/m)."""

    p_hat: float  # the simulated P_hat the prediction is taken at
    f_c: float  # the sediment's crossover frequency (Hz)
    gamma_match: float
    below_hz: float  # where the magnitude below f_c is compared (Hz)
    measured_below_db: float
    above_hz: float
    measured_above_db: float
    predicted_above_db: float
    above_ratio: float
    slope_below: float  # predicted, at gamma_match
    measured_slope_below: float
    slope_above: float
    measured_slope_above: float
    # per gamma_hat of the grid: predicted over measured alpha at below_hz
    mismatch: dict = field(default_factory=dict)


def compare(curves: pd.DataFrame, sediment: Sediment, prefactor: str = "paper") -> Comparison:
    """jns' prediction (``prediction_curves``) against :mod:`jns.analysis.sediment_data` (the
    definitions in this module's docstring)."""
    below_ref, above_ref, slope_ref = (
        sediment_data.BELOW,
        sediment_data.ABOVE_MAGNITUDE,
        sediment_data.ABOVE_SLOPE,
    )
    below_hz, above_hz = centre(below_ref.band_hz), centre(above_ref.band_hz)
    measured_below = float(below_ref.law(below_hz))
    low, high = above_ref.range_db_per_m
    measured_above = math.sqrt(low * high)
    below, above = side_laws(curves, "below"), side_laws(curves, "above")
    log_mismatch = below.intercept + below.slope * math.log10(below_hz) - math.log10(measured_below)
    gamma = log_crossing(below.gamma_hat, log_mismatch)
    log_above = above.intercept + above.slope * math.log10(above_hz)
    predicted_above = 10 ** at_gamma(above.gamma_hat, log_above, gamma)
    return Comparison(
        p_hat=float(curves.P_hat.iloc[0]) if len(curves) else math.nan,
        f_c=crossover_frequency(sediment, prefactor),
        gamma_match=gamma,
        below_hz=below_hz,
        measured_below_db=measured_below,
        above_hz=above_hz,
        measured_above_db=measured_above,
        predicted_above_db=predicted_above,
        above_ratio=predicted_above / measured_above,
        slope_below=at_gamma(below.gamma_hat, below.slope, gamma),
        measured_slope_below=below_ref.exponent,
        slope_above=at_gamma(above.gamma_hat, above.slope, gamma),
        measured_slope_above=slope_ref.exponent,
        mismatch={float(g): float(10**m) for g, m in zip(below.gamma_hat, log_mismatch) if np.isfinite(m)},
    )


MEASURED = ("gamma_match", "above_ratio", "slope_below", "slope_above")


def seed_errors(runs: pd.DataFrame, sediment: Sediment, prefactor: str = "paper") -> dict[str, float]:
    """Seeds as replicates: the standard error of the mean of each number of ``MEASURED`` over
    the seeds of ``runs``, each seed's runs compared on their own (NaN with fewer than two
    seeds where it is measured)."""
    seeds = sorted(set(runs.seed)) if len(runs) else []
    per_seed = [
        compare(prediction_curves(runs[runs.seed == s], sediment, prefactor), sediment, prefactor)
        for s in seeds
    ]
    errors = {}
    for name in MEASURED:
        values = np.array([getattr(found, name) for found in per_seed], dtype=float)
        values = values[np.isfinite(values)]
        errors[name] = float(np.std(values, ddof=1) / np.sqrt(len(values))) if len(values) >= 2 else math.nan
    return errors


def matched_curve(curves: pd.DataFrame, gamma: float) -> pd.DataFrame:
    """The prediction at ``gamma`` (columns frequency, alpha_db): log alpha interpolated linearly
    in log gamma_hat, at each omega_hat / omega_c of both grid curves that bracket ``gamma``;
    empty if none do."""
    gammas = np.sort(curves.gamma_hat[curves.gamma_hat > 0].unique()) if len(curves) else np.array([])
    if not (np.isfinite(gamma) and len(gammas) and gammas[0] <= gamma <= gammas[-1]):
        return pd.DataFrame(columns=["frequency", "alpha_db"])
    i = min(int(np.searchsorted(gammas, gamma, side="right")) - 1, len(gammas) - 2) if len(gammas) > 1 else 0
    pair = gammas[i : i + 2]
    t = 0.0 if len(pair) < 2 else (np.log10(gamma) - np.log10(pair[0])) / np.log10(pair[1] / pair[0])
    low, high = (curves[curves.gamma_hat == g] for g in (pair[0], pair[-1]))
    both = low.merge(high, on="omega_over_omega_c", suffixes=("", "_high"))
    both = both[(both.alpha_db > 0) & (both.alpha_db_high > 0)]
    log_alpha = (1 - t) * np.log10(both.alpha_db) + t * np.log10(both.alpha_db_high)
    return pd.DataFrame({"frequency": both.frequency.to_numpy(), "alpha_db": 10 ** log_alpha.to_numpy()})
