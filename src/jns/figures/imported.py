"""Imported packings beside jns' own: phi, z and P_hat from the packing summaries, and the damped
modes' spectra of each imported packing beside those of jns' packings at the nearest P_hat."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import xarray as xr

from jns.analysis.mode_scaling import UNDERDAMPED_OMEGA
from jns.analysis.scaling import nearest_on_log_scale
from jns.figures import plt

GENERATED_STYLE = {"color": "0.35", "marker": "o", "mfc": "none"}
IMPORTED_STYLE = {"color": "C3", "marker": "s", "mfc": "C3"}


def cumulative_states(omega_hat: np.ndarray, n_particles: int) -> tuple[np.ndarray, np.ndarray]:
    """The integrated density of states: the fraction of a packing's 2 N modes at or below each
    underdamped mode frequency.

    Parameters
    ----------
    omega_hat : ndarray
        The modes' frequencies (zero or overdamped modes, at or below
        :data:`jns.analysis.mode_scaling.UNDERDAMPED_OMEGA`, are not drawn, but count in 2 N).
    n_particles : int
        The packing's particles (two degrees of freedom each).

    Returns
    -------
    omega : ndarray
        The underdamped frequencies, sorted.
    fraction : ndarray
        Their rank over 2 N: (1 ... n) / (2 N).
    """
    omega = np.sort(np.asarray(omega_hat, dtype=float))
    omega = omega[omega > UNDERDAMPED_OMEGA]
    return omega, np.arange(1, len(omega) + 1) / (2.0 * n_particles)


def _runs(cube: xr.Dataset, **values) -> list[xr.Dataset]:
    """The modes of ``cube`` at ``values`` (coordinates), one dataset per packing (seed)."""
    if not cube.sizes.get("mode", 0):
        return []
    mask = np.ones(cube.sizes["mode"], dtype=bool)
    for name, value in values.items():
        mask &= np.isclose(cube[name].values, value)
    selected = cube.isel(mode=mask)
    return [selected.isel(mode=selected.seed.values == s) for s in np.unique(selected.seed.values)]


def _descriptor_panel(
    ax, generated: pd.DataFrame, imported: pd.DataFrame, column: str, label: str, name: str
) -> None:
    for table, style, legend in ((generated, GENERATED_STYLE, "jns"), (imported, IMPORTED_STYLE, name)):
        if len(table):
            ax.semilogx(table["P_hat"], table[column], ls="none", ms=4, label=legend, **style)
    ax.set_xlabel(r"$\hat P$ (measured, rattlers removed)")
    ax.set_ylabel(label)


def packings_figure(
    generated: pd.DataFrame,
    imported: pd.DataFrame,
    generated_modes: xr.Dataset | None = None,
    imported_modes: xr.Dataset | None = None,
    name: str = "imported packings",
):
    """Imported packings beside jns' own.

    Top row, against the measured P_hat (rattlers removed): the packing fraction (rattlers
    counted), the mean contact number z, and, where the source states one, its own pressure
    against jns' P_hat of it (the line: equal). Then, when modes cubes are given, one column per
    imported packing: beta_hat / gamma_hat against omega_hat at the smallest damping both cubes
    have (middle) and the integrated density of states (bottom), the imported packing beside
    jns' packings at the generated P_hat nearest its own (named in the title when they differ),
    dashed at omega_c = P_hat^(1/2).

    Parameters
    ----------
    generated, imported : DataFrame
        Packing summaries (``results/packings/summary.csv`` and its imported one): columns
        ``P_hat``, ``phi``, ``z_mean``, ``P_hat_target``, ``N``; ``source_pressure`` optional.
    generated_modes, imported_modes : Dataset, optional
        The modes cubes (jns.analysis.cubes.modes_cube) of the generated and imported packings.
    name : str
        What the imported packings are called in the legends.

    Returns
    -------
    Figure
    """
    with_modes = (
        generated_modes is not None
        and imported_modes is not None
        and imported_modes.sizes.get("mode", 0) > 0
        and generated_modes.sizes.get("mode", 0) > 0
    )
    imported_pressures = sorted(set(float(p) for p in imported_modes.P_hat.values)) if with_modes else []
    columns = max(3, len(imported_pressures))
    rows = 3 if with_modes else 1
    fig = plt.figure(figsize=(2.4 * columns, 2.6 * rows), layout="constrained")
    parts = fig.subfigures(2, 1, height_ratios=[1, 2]) if with_modes else [fig]
    _descriptor_row(parts[0].subplots(1, 3), generated, imported, name)
    if with_modes:
        _modes_columns(parts[1], generated_modes, imported_modes, imported_pressures, name)
    return fig


def _descriptor_row(top, generated: pd.DataFrame, imported: pd.DataFrame, name: str) -> None:
    """The imported packings figure's top row: phi and z against P_hat, and the source's own
    pressure against jns' P_hat of it (the line: equal)."""
    _descriptor_panel(top[0], generated, imported, "phi", r"$\phi$", name)
    _descriptor_panel(top[1], generated, imported, "z_mean", r"$z$ (rattlers removed)", name)
    if top[0].get_lines():
        top[0].legend(fontsize=7, frameon=False)
    stated = imported.dropna(subset=["source_pressure"]) if "source_pressure" in imported else imported[:0]
    ax = top[2]
    if len(stated):
        ax.loglog(stated["source_pressure"], stated["P_hat"], ls="none", ms=4, **IMPORTED_STYLE)
        ends = np.array(
            [
                stated[["source_pressure", "P_hat"]].min().min(),
                stated[["source_pressure", "P_hat"]].max().max(),
            ]
        )
        ax.loglog(ends, ends, "k-", lw=0.6)
    else:
        ax.text(0.5, 0.5, "no source pressure", ha="center", va="center", transform=ax.transAxes, fontsize=8)
    ax.set_xlabel("the source's own pressure")
    ax.set_ylabel(r"jns' $\hat P$ (rattlers removed)")


def _modes_columns(
    part, generated_modes: xr.Dataset, imported_modes: xr.Dataset, imported_pressures, name: str
):
    """The imported packings figure's modes: one column per imported P_hat, beta_hat / gamma_hat
    and the integrated density of states beside jns' packings at the nearest generated P_hat."""
    gammas = sorted(
        set(np.round(generated_modes.gamma_hat.values, 12))
        & set(np.round(imported_modes.gamma_hat.values, 12))
    )
    gamma_hat = float(gammas[0]) if gammas else float(imported_modes.gamma_hat.values.min())
    generated_pressures = sorted(set(float(p) for p in generated_modes.P_hat.values))
    panels = part.subplots(2, len(imported_pressures), squeeze=False, sharex="col")
    for column, p_hat in enumerate(imported_pressures):
        match = nearest_on_log_scale(generated_pressures, p_hat)
        spectrum, states = panels[0, column], panels[1, column]
        for cube, pressure, style, label in (
            (generated_modes, match, GENERATED_STYLE, f"jns, $\\hat P$ = {match:g}"),
            (imported_modes, p_hat, IMPORTED_STYLE, f"{name}, $\\hat P$ = {p_hat:g}"),
        ):
            for k, run in enumerate(_runs(cube, P_hat=pressure, gamma_hat=gamma_hat)):
                omega, beta = run.omega_hat.values, run.beta_hat.values
                keep = omega > UNDERDAMPED_OMEGA
                spectrum.loglog(
                    omega[keep],
                    beta[keep] / gamma_hat,
                    ls="none",
                    ms=2,
                    alpha=0.6,
                    rasterized=True,
                    label=label if k == 0 else None,
                    **style,
                )
                n_particles = int(run.N_particles.values[0])
                states.semilogx(
                    *cumulative_states(omega, n_particles),
                    color=style["color"],
                    lw=1,
                    label=label if k == 0 else None,
                )
            for ax in (spectrum, states):
                ax.axvline(math.sqrt(pressure), color=style["color"], ls="--", lw=0.7)
        title = rf"$\hat P$ = {p_hat:g}" + ("" if match == p_hat else f" (jns: {match:g})")
        spectrum.set_title(title, fontsize=8)
        spectrum.set_xlabel(r"$\hat\omega_i$")
        states.set_xlabel(r"$\hat\omega$")
        if column == 0:
            spectrum.set_ylabel(rf"$\hat\beta_i / \hat\gamma$, $\hat\gamma$ = {gamma_hat:g}")
            states.set_ylabel(r"modes below $\hat\omega$ / 2N")
            spectrum.legend(fontsize=6, frameon=False, loc="lower right", markerscale=2)
