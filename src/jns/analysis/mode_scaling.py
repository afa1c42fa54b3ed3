"""The damped modes' scaling measurements behind the claims and figures (pure): the exponent of
beta / gamma in omega per band, the crossover omega_x per P_hat, the independence of
beta / gamma from gamma_hat at low damping and from P_hat above omega_c, and a column's median
per band (the participation ratio). Modes with omega_hat at or below
``UNDERDAMPED_OMEGA`` (overdamped, or the zero modes of translation) are left out.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from jns import laws
from jns.analysis.scaling import ExponentFit, pooled_exponent

UNDERDAMPED_OMEGA = 1e-6


def _underdamped(modes: xr.Dataset, gamma_hat: float) -> pd.DataFrame:
    sel = modes.isel(
        mode=np.isclose(modes.gamma_hat.values, gamma_hat) & (modes.omega_hat.values > UNDERDAMPED_OMEGA)
    )
    names = ("omega_hat", "beta_hat", "P_hat", "N", "seed", "participation_ratio")
    table = pd.DataFrame({name: sel[name].values for name in names if name in sel})
    table["beta_over_gamma"] = table.beta_hat / gamma_hat
    table["omega_over_omega_c"] = table.omega_hat / laws.omega_c(table.P_hat)
    return table


def _band(table: pd.DataFrame, band: str) -> pd.DataFrame:
    """The modes of ``band``: below omega_c, between omega_c and 1, or above 1."""
    masks = {
        "below": table.omega_over_omega_c < 1,
        "between": (table.omega_over_omega_c > 1) & (table.omega_hat < 1),
        "above": table.omega_hat > 1,
    }
    return table[masks[band]]


def mode_exponent(modes: xr.Dataset, band: str) -> ExponentFit:
    """The exponent of beta_hat / gamma_hat in omega_hat at the smallest gamma_hat, pooled over
    (P_hat, N, seed): ``band`` below omega_c, between omega_c and 1, or above 1."""
    sel = _band(_underdamped(modes, float(modes.gamma_hat.min())), band)
    return pooled_exponent(sel.omega_hat, sel.beta_over_gamma, sel.groupby(["P_hat", "N", "seed"]).ngroup())


def mode_crossovers(modes: xr.Dataset, departure: float = 2.0) -> pd.DataFrame:
    """Per P_hat (all N, seeds pooled, smallest gamma_hat): the crossover omega_x where
    beta / gamma falls a factor ``departure`` below the low-frequency law C omega^2 (C: the
    median of beta / (gamma omega^2) over the lowest tenth of the modes), found on the medians
    of 0.1-decade bins; and omega_x / P_hat^(1/2)."""
    table = _underdamped(modes, float(modes.gamma_hat.min()))
    rows = []
    for p_hat, sel in table.groupby("P_hat"):
        sel = sel.sort_values("omega_hat")
        ratio = sel.beta_over_gamma / sel.omega_hat**2
        lowest = max(5, len(sel) // 10)
        ratio = ratio / ratio.iloc[:lowest].median()
        bins = np.floor(np.log10(sel.omega_hat) / 0.1)
        medians = ratio.groupby(bins.to_numpy()).median()
        below = medians.index[medians < 1 / departure]
        crossover = 10 ** ((below.min() + 0.5) * 0.1) if len(below) else np.nan
        rows.append({"P_hat": p_hat, "omega_x": crossover, "ratio": crossover / laws.omega_c(p_hat)})
    return pd.DataFrame(rows, columns=["P_hat", "omega_x", "ratio"])


def median_by_band(modes: xr.Dataset, column: str) -> tuple[float, float]:
    """The median of ``column`` (e.g. participation_ratio) over the modes at the smallest
    gamma_hat below omega_c and between omega_c and 1 (NaN where a band or the column is empty)."""
    table = _underdamped(modes, float(modes.gamma_hat.min()))
    if column not in table:
        return np.nan, np.nan
    medians = (_band(table, band)[column].dropna() for band in ("below", "between"))
    return tuple(float(m.median()) if len(m) else np.nan for m in medians)


def binned_spread(
    modes: xr.Dataset, across: str, within: tuple[str, ...] = (), above: bool = False, decade: float = 0.1
):
    """How far beta / gamma differs between the values of ``across`` (P_hat or N) at the smallest
    gamma_hat: per ``decade``-wide bin of log10 omega_hat (and per ``within``) holding modes of two
    values or more (only modes above omega_c if ``above``), the relative spread (max - min) / mean
    of their median beta / gamma; (the median over those bins, the number of bins)."""
    table = _underdamped(modes, float(modes.gamma_hat.min()))
    if above:
        table = table[table.omega_over_omega_c > 1]
    bins = np.floor(np.log10(table.omega_hat) / decade).rename("bin")
    spreads = []
    for _, in_bin in table.groupby([*(table[key] for key in within), bins]):
        medians = in_bin.groupby(across).beta_over_gamma.median()
        if len(medians) >= 2:
            spreads.append((medians.max() - medians.min()) / medians.mean())
    return (float(np.median(spreads)) if spreads else np.nan), len(spreads)


def pressure_collapse(modes: xr.Dataset) -> tuple[float, int]:
    """:func:`binned_spread` across P_hat above omega_c (the paper: one curve, whatever P_hat)."""
    return binned_spread(modes, "P_hat", above=True)


def size_agreement(modes: xr.Dataset) -> tuple[float, int]:
    """:func:`binned_spread` across N at each P_hat (the dense and the contour solvers' sizes)."""
    return binned_spread(modes, "N", within=("P_hat",))


def mode_damping_change(modes: xr.Dataset, gamma_hat: float) -> float:
    """The median relative difference of beta / gamma between the smallest gamma_hat and
    ``gamma_hat``, modes matched by rank in omega_hat within each (P_hat, N, seed)."""
    low, high = _underdamped(modes, float(modes.gamma_hat.min())), _underdamped(modes, gamma_hat)
    differences = []
    for key, a in low.groupby(["P_hat", "N", "seed"]):
        b = high[(high.P_hat == key[0]) & (high.N == key[1]) & (high.seed == key[2])]
        n = min(len(a), len(b))
        if n:
            x, y = (
                a.sort_values("omega_hat").beta_over_gamma.to_numpy()[:n],
                b.sort_values("omega_hat").beta_over_gamma.to_numpy()[:n],
            )
            differences.append(np.abs(y / x - 1))
    return float(np.median(np.concatenate(differences))) if differences else np.nan


def mode_damping_independence(modes: xr.Dataset) -> float:
    """:func:`mode_damping_change` between the two smallest gamma_hat (NaN with one)."""
    gammas = sorted(set(modes.gamma_hat.values.tolist()))
    return mode_damping_change(modes, gammas[1]) if len(gammas) >= 2 else np.nan
