"""The spectral road to attenuation, and its link to the modes and the driven waves (pure).

* :func:`lines`: the spectra cube as a tidy table of fitted lines (the direction average where
  the box is square, else both directions).
* :func:`damping_split`: per line (k), beta_spectral = beta_0 + beta_1 gamma_hat at the
  smallest gamma_hat of the spectra (gamma_hat = 0: beta_0 measured, not extrapolated), with
  beta_1 = d beta / d gamma_hat of the line's modes (``damping_spectral``, jns.modes.spectrum.damping_part):
  beta_0, the width at vanishing damping, is the disorder's own scattering; beta_1 gamma_hat
  the damping's share. For normal-only dashpots every mode has beta = gamma omega_0^2 / 2, so
  beta_1 = Omega^2 / 2 for every well-defined line (no crossover); the ratio
  beta_1 / (Omega^2 / 2) against omega / omega_c shows where the crossover comes from.
* :func:`link_table`: per driven wave (polarization, N, seed, P_hat, gamma_hat, omega) of a
  packing with spectra, off the Bragg conditions of its tiling, its alpha beside the spectral
  alpha of the same packing (log-log interpolation between lines) and beta / v_g of the
  damped modes near omega (the median beta of the packing's modes within ``MODE_BAND`` of
  omega, over the spectral group velocity there).
* :func:`gamma_ratios`: alpha(gamma_2) / alpha(gamma_1) of the driven waves beside the
  ratio the split predicts, (beta_0 + beta_1 gamma_2) / (beta_0 + beta_1 gamma_1).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from jns import laws
from jns.analysis.scaling import NO_FIT, ExponentFit, pooled_exponent

MODE_BAND = 0.1  # relative half width of the frequency band of modes around a wave's omega
WELL_DEFINED = 0.1  # beta_0 / Omega below which a line is one excitation (the control's lines)
LINE_COLUMNS = [
    "dashpots",
    "polarization",
    "N",
    "seed",
    "P_hat",
    "gamma_hat",
    "direction",
    "n",
    "k_hat",
    "omega_spectral",
    "beta_spectral",
    "damping_spectral",
    "alpha_spectral",
    "group_velocity",
    "omega_over_omega_c",
]
LINE_KEY = ["dashpots", "polarization", "N", "seed", "P_hat", "direction", "n"]
SPLIT_COLUMNS = [
    *LINE_KEY,
    "k_hat",
    "gamma_hat",
    "omega_spectral",
    "omega_over_omega_c",
    "beta_0",
    "beta_1",
    "relative_width",
    "damping_ratio",
    "group_velocity",
]


def lines(cube: xr.Dataset, min_r2: float = 0.5) -> pd.DataFrame:
    """Every resolved line fitted with R^2 above ``min_r2``; the direction average of square
    boxes, else x and y."""
    if not cube.sizes:
        return pd.DataFrame(columns=LINE_COLUMNS)
    table = cube.to_dataframe().reset_index().dropna(subset=["omega_spectral", "k_hat"])
    has_average = table.groupby(["N", "seed", "P_hat"]).direction.transform(lambda d: (d == "average").any())
    table = table[(table.direction == "average") | ~has_average]
    table = table[(table.resolved_spectral == 1) & (table.r2_spectral > min_r2)]
    return table[LINE_COLUMNS].reset_index(drop=True)


def damping_split(table: pd.DataFrame) -> pd.DataFrame:
    """Per line (dashpots, polarization, N, seed, P_hat, direction, n), at its smallest
    gamma_hat g: beta_1 = damping_spectral, beta_0 = beta_spectral - g beta_1 (the scattering
    width), relative_width = beta_0 / Omega, omega / omega_c and beta_1 / (Omega^2 / 2)."""
    rows = []
    for key, line in table.groupby(LINE_KEY):
        first = line.loc[line.gamma_hat.idxmin()]
        omega, beta_1 = float(first.omega_spectral), float(first.damping_spectral)
        beta_0 = float(first.beta_spectral) - first.gamma_hat * beta_1
        rows.append(
            {
                **dict(zip(LINE_KEY, key)),
                "k_hat": float(first.k_hat),
                "gamma_hat": float(first.gamma_hat),
                "omega_spectral": omega,
                "omega_over_omega_c": omega / laws.omega_c(key[4]),
                "beta_0": beta_0,
                "beta_1": beta_1,
                "relative_width": beta_0 / omega,
                "damping_ratio": beta_1 / (omega**2 / 2),
                "group_velocity": float(first.group_velocity),
            }
        )
    return pd.DataFrame(rows, columns=SPLIT_COLUMNS)


def rayleigh_exponent(split: pd.DataFrame, polarization: str | None = None) -> ExponentFit:
    """The exponent of the scattering width beta_0 in Omega below omega_c (full dashpots),
    pooled over (polarization, N, seed, P_hat, direction); 2D Rayleigh scattering gives 3."""
    sel = split[(split.dashpots == "full") & (split.omega_over_omega_c < 1) & (split.beta_0 > 0)]
    if polarization:
        sel = sel[sel.polarization == polarization]
    if sel.empty:
        return NO_FIT
    groups = sel.groupby(["polarization", "N", "seed", "P_hat", "direction"]).ngroup()
    return pooled_exponent(sel.omega_spectral, sel.beta_0, groups)


def _interpolate(x: np.ndarray, y: np.ndarray, at: float) -> float:
    """y at ``at`` by log-log interpolation between the samples (NaN outside their range)."""
    ok = np.isfinite(x) & np.isfinite(y) & (x > 0) & (y > 0)
    x, y = x[ok], y[ok]
    if len(x) < 2 or not x.min() <= at <= x.max():
        return np.nan
    order = np.argsort(x)
    return float(np.exp(np.interp(np.log(at), np.log(x[order]), np.log(y[order]))))


def _same_packing(table: pd.DataFrame, polarization, n, seed, p_hat) -> pd.Series:
    return (
        (table.polarization == polarization)
        & (table.N == n)
        & (table.seed == seed)
        & np.isclose(table.P_hat, p_hat)
    )


WAVE_CELL = ["polarization", "N", "seed", "P_hat", "gamma_hat", "omega_over_omega_c"]


def link_table(waves: pd.DataFrame, spectral: pd.DataFrame, modes: xr.Dataset | None = None) -> pd.DataFrame:
    """Per (polarization, N, seed, P_hat, gamma_hat, omega_over_omega_c) of the driven
    ``waves`` (kept runs) whose packing has spectra, off the Bragg conditions of their tiling
    (the spectral k = 2 pi n / L are exactly those of a channel tiled from the packing):
    alpha_wave, alpha_spectral (full dashpots) and alpha_modes = beta_modes / v_g, with their
    ratios to alpha_wave."""
    from jns.analysis.wave_scaling import without_bragg

    rows = []
    full = spectral[spectral.dashpots == "full"] if "dashpots" in spectral else spectral
    waves = without_bragg(waves)
    for (polarization, n, seed, p_hat, gamma_hat, ratio), runs in waves.groupby(WAVE_CELL):
        omega = float(ratio * laws.omega_c(p_hat))
        sel = full[_same_packing(full, polarization, n, seed, p_hat) & np.isclose(full.gamma_hat, gamma_hat)]
        if sel.empty:
            continue
        alpha_spectral = _interpolate(sel.omega_spectral.to_numpy(), sel.alpha_spectral.to_numpy(), omega)
        velocity = _interpolate(sel.omega_spectral.to_numpy(), sel.group_velocity.to_numpy(), omega)
        alpha_modes = np.nan
        if modes is not None and modes.sizes.get("mode"):
            pick = (
                np.isclose(modes.P_hat.values, p_hat)
                & np.isclose(modes.gamma_hat.values, gamma_hat)
                & (modes.N.values == n)
                & (modes.seed.values == seed)
                & (np.abs(modes.omega_hat.values / omega - 1) <= MODE_BAND)
            )
            if pick.any() and np.isfinite(velocity):
                alpha_modes = float(np.median(modes.beta_hat.values[pick]) / velocity)
        alpha_wave = float(runs.alpha_hat.mean())
        rows.append(
            {
                "polarization": polarization,
                "N": n,
                "seed": seed,
                "P_hat": p_hat,
                "gamma_hat": gamma_hat,
                "omega_over_omega_c": ratio,
                "omega_hat": omega,
                "alpha_wave": alpha_wave,
                "alpha_spectral": alpha_spectral,
                "alpha_modes": alpha_modes,
                "spectral_over_wave": alpha_spectral / alpha_wave,
                "modes_over_wave": alpha_modes / alpha_wave,
            }
        )
    return pd.DataFrame(
        rows,
        columns=[
            *WAVE_CELL[:-1],
            "omega_over_omega_c",
            "omega_hat",
            "alpha_wave",
            "alpha_spectral",
            "alpha_modes",
            "spectral_over_wave",
            "modes_over_wave",
        ],
    )


def gamma_ratios(waves: pd.DataFrame, split: pd.DataFrame) -> pd.DataFrame:
    """Per (polarization, N, seed, P_hat, omega_over_omega_c) of the driven ``waves`` (kept runs
    off the Bragg conditions) seen at two gamma_hat or more, the smallest g_1 and the largest
    g_2: the measured alpha(g_2) / alpha(g_1) beside the ratio the split of the spectral lines
    at that P_hat predicts (full dashpots, every packing's lines pooled),
    (beta_0 + beta_1 g_2) / (beta_0 + beta_1 g_1), beta_0 and beta_1 interpolated at omega
    (log-log). Linear damping alone predicts g_2 / g_1. The scattering width is a property of
    the pressure's packings, not of one packing, so the packings need not be the same."""
    from jns.analysis.wave_scaling import without_bragg

    rows = []
    full = split[split.dashpots == "full"]
    waves = without_bragg(waves)
    for (polarization, n, seed, p_hat, ratio), runs in waves.groupby(
        ["polarization", "N", "seed", "P_hat", "omega_over_omega_c"]
    ):
        alpha = runs.groupby("gamma_hat").alpha_hat.mean()
        sel = full[(full.polarization == polarization) & np.isclose(full.P_hat, p_hat)]
        if len(alpha) < 2 or sel.empty:
            continue
        omega = float(ratio * laws.omega_c(p_hat))
        g_1, g_2 = float(alpha.index.min()), float(alpha.index.max())
        beta_0 = _interpolate(sel.omega_spectral.to_numpy(), sel.beta_0.to_numpy(), omega)
        beta_1 = _interpolate(sel.omega_spectral.to_numpy(), sel.beta_1.to_numpy(), omega)
        rows.append(
            {
                "polarization": polarization,
                "N": n,
                "seed": seed,
                "P_hat": p_hat,
                "omega_over_omega_c": ratio,
                "gamma_1": g_1,
                "gamma_2": g_2,
                "measured": float(alpha[g_2] / alpha[g_1]),
                "predicted": (beta_0 + beta_1 * g_2) / (beta_0 + beta_1 * g_1),
                "scattering_share": beta_0 / (beta_0 + beta_1 * g_1),
            }
        )
    return pd.DataFrame(
        rows,
        columns=[
            "polarization",
            "N",
            "seed",
            "P_hat",
            "omega_over_omega_c",
            "gamma_1",
            "gamma_2",
            "measured",
            "predicted",
            "scattering_share",
        ],
    )
