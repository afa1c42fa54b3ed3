"""The spectral road to attenuation, and its link to the modes and the driven waves (pure).

* :func:`lines`: the spectra cube as a tidy table of fitted lines (the direction average where
  the box is square, else both directions).
* :func:`damping_split`: per line (k), beta_spectral = beta_0 + beta_1 gamma_hat fitted over
  the spectra's gamma_hat: beta_0, the width at vanishing damping, is the disorder's own
  scattering; beta_1 the damping's share. For normal-only dashpots every mode has
  beta = gamma omega_0^2 / 2, so beta_1 = Omega^2 / 2 at every frequency (no crossover); the
  ratio beta_1 / (Omega^2 / 2) against omega / omega_c shows where the crossover comes from.
* :func:`link_table`: per driven wave run, its alpha beside the spectral alpha at the same
  (polarization, P_hat, gamma_hat, omega) (log-log interpolation between lines) and beta / v_g
  of the damped modes near omega (the median beta of the modes within ``MODE_BAND`` of omega,
  over the spectral group velocity there).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from jns.scaling import NO_FIT, ExponentFit, pooled_exponent

MODE_BAND = 0.1  # relative half width of the frequency band of modes around a wave's omega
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
    "alpha_spectral",
    "group_velocity",
    "omega_over_omega_c",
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
    """Per line (dashpots, polarization, N, seed, P_hat, direction, n) seen at two gamma_hat or
    more: beta_0 and beta_1 of beta_spectral = beta_0 + beta_1 gamma_hat (least squares), the
    line's mean Omega, its omega / omega_c, and beta_1 / (Omega^2 / 2)."""
    rows = []
    for key, line in table.groupby(["dashpots", "polarization", "N", "seed", "P_hat", "direction", "n"]):
        if line.gamma_hat.nunique() < 2:
            continue
        beta_1, beta_0 = np.polyfit(line.gamma_hat, line.beta_spectral, 1)
        omega = float(line.omega_spectral.mean())
        rows.append(
            {
                **dict(zip(["dashpots", "polarization", "N", "seed", "P_hat", "direction", "n"], key)),
                "k_hat": float(line.k_hat.iloc[0]),
                "omega_spectral": omega,
                "omega_over_omega_c": omega / np.sqrt(key[4]),
                "beta_0": beta_0,
                "beta_1": beta_1,
                "damping_ratio": beta_1 / (omega**2 / 2),
                "group_velocity": float(line.group_velocity.mean()),
            }
        )
    return pd.DataFrame(
        rows,
        columns=[
            "dashpots",
            "polarization",
            "N",
            "seed",
            "P_hat",
            "direction",
            "n",
            "k_hat",
            "omega_spectral",
            "omega_over_omega_c",
            "beta_0",
            "beta_1",
            "damping_ratio",
            "group_velocity",
        ],
    )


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


def link_table(waves: pd.DataFrame, spectral: pd.DataFrame, modes: xr.Dataset | None = None) -> pd.DataFrame:
    """Per (polarization, P_hat, gamma_hat, omega_over_omega_c) of the driven ``waves`` (kept
    runs, seeds and N averaged): alpha_wave, alpha_spectral (full dashpots) and alpha_modes =
    beta_modes / v_g, with their ratios to alpha_wave."""
    rows = []
    full = spectral[spectral.dashpots == "full"] if "dashpots" in spectral else spectral
    for (polarization, p_hat, gamma_hat, ratio), runs in waves.groupby(
        ["polarization", "P_hat", "gamma_hat", "omega_over_omega_c"]
    ):
        omega = float(ratio * np.sqrt(p_hat))
        sel = full[
            (full.polarization == polarization)
            & np.isclose(full.P_hat, p_hat)
            & np.isclose(full.gamma_hat, gamma_hat)
        ]
        alpha_spectral = _interpolate(sel.omega_spectral.to_numpy(), sel.alpha_spectral.to_numpy(), omega)
        velocity = _interpolate(sel.omega_spectral.to_numpy(), sel.group_velocity.to_numpy(), omega)
        alpha_modes = np.nan
        if modes is not None and modes.sizes.get("mode"):
            pick = (
                np.isclose(modes.P_hat.values, p_hat)
                & np.isclose(modes.gamma_hat.values, gamma_hat)
                & (np.abs(modes.omega_hat.values / omega - 1) <= MODE_BAND)
            )
            if pick.any() and np.isfinite(velocity):
                alpha_modes = float(np.median(modes.beta_hat.values[pick]) / velocity)
        alpha_wave = float(runs.alpha_hat.mean())
        rows.append(
            {
                "polarization": polarization,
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
            "polarization",
            "P_hat",
            "gamma_hat",
            "omega_over_omega_c",
            "omega_hat",
            "alpha_wave",
            "alpha_spectral",
            "alpha_modes",
            "spectral_over_wave",
            "modes_over_wave",
        ],
    )
