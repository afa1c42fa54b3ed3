"""The spectral figures: S(k, omega) maps, and the spectral attenuation beside the driven waves'."""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from jns.figures import plt
from jns.figures.wave_plots import _pressure_colours
from jns.laws import omega_c


def spectrum_map_figure(runs: list[xr.Dataset]):
    """S(k, omega) of one packing per panel (one panel per file in ``runs``): each k's
    spectrum normalised to its peak, in colour, with the fitted line centre Omega (white) and
    Omega +- beta (dashed)."""
    fig, axes = plt.subplots(
        1, max(len(runs), 1), figsize=(4.2 * max(len(runs), 1), 3.8), layout="constrained", squeeze=False
    )
    for ax, run in zip(axes[0], runs):
        direction = "average" if "average" in run.direction.values else "x"
        sel = run.sel(direction=direction)
        valid = np.isfinite(sel.k_hat.values)
        k, spectrum = sel.k_hat.values[valid], sel.S.values[valid]
        peak = np.nanmax(spectrum, axis=1, keepdims=True)
        image = ax.pcolormesh(
            run.omega_hat.values,
            np.arange(len(k)),
            spectrum / peak,
            shading="nearest",
            cmap="magma",
            vmin=0,
            vmax=1,
        )
        omega, beta = sel.omega_spectral.values[valid], sel.beta_spectral.values[valid]
        rows = np.arange(len(k))
        ax.plot(omega, rows, "w.", ms=4)
        for sign in (-1, 1):
            ax.plot(omega + sign * beta, rows, "w--", lw=0.6)
        ax.set_xscale("log")
        ax.set_yticks(rows, [f"{value:.3g}" for value in k], fontsize=6)
        ax.set_xlabel(r"$\hat\omega$")
        ax.set_ylabel(r"$\hat k$")
        a = run.attrs
        ax.set_title(
            f"{a['polarization']}, P = {a.get('P_hat_target', a['P_hat']):g}, "
            f"$\\hat\\gamma$ = {a['gamma_hat']:g} ({direction})",
            fontsize=8,
            loc="left",
        )
        fig.colorbar(image, ax=ax, label="S / max over omega")
    return fig


def spectral_attenuation_figure(lines: pd.DataFrame, link: pd.DataFrame, split: pd.DataFrame):
    """Top: alpha_spectral against omega / omega_c (full dashpots; colour P_hat, marker
    gamma_hat, one panel per polarization) with the driven waves' alpha of the same packings
    as open squares. Middle: the damping part of the line width, beta_1 / (Omega^2 / 2)
    (beta_1 = d beta / d gamma_hat), for the full and the normal-only dashpots: normal
    dashpots give 1 for every well-defined line, no crossover. Bottom: the scattering width
    beta_0 (gamma_hat -> 0) against Omega, with the 2D Rayleigh law Omega^3 as a guide."""
    fig, axes = plt.subplots(3, 2, figsize=(8.5, 10), layout="constrained", squeeze=False)
    colours = _pressure_colours(set(lines.P_hat)) if not lines.empty else {}
    markers = dict(zip(sorted(set(lines.gamma_hat)), "os^vD*"))
    for column, polarization in enumerate(("compression", "shear")):
        top, bottom, scattering = axes[0, column], axes[1, column], axes[2, column]
        sel = lines[(lines.dashpots == "full") & (lines.polarization == polarization)]
        _spectral_attenuation(top, sel, link, polarization, colours, markers)
        _damping_share(bottom, split, polarization, colours)
        _scattering_width(scattering, split, polarization, colours)
        for ax in (top, bottom):
            ax.axvline(1, color="k", ls="--", lw=0.7)
        bottom.axhline(1, color="0.5", lw=0.6)
        top.set_title(
            f"{polarization}: spectral (lines), driven waves (open squares)", fontsize=8, loc="left"
        )
        top.set_ylabel(r"$\hat\alpha$ = $\beta / v_g$ (spectral)")
        bottom.set_ylabel(r"$\beta_1 / (\Omega^2 / 2)$, $\beta_1 = d\beta / d\hat\gamma$")
        bottom.set_xlabel(r"$\Omega / \hat\omega_c$")
        if len(sel):
            top.legend(fontsize=6.5, frameon=False, ncol=2)
        if len(split):
            low, high = bottom.get_ylim()
            bottom.set_ylim(low, high * 10)  # a free decade on top for the legend, off the curves
            bottom.legend(fontsize=6.5, frameon=False, ncol=2, loc="upper center")
    return fig


def _spectral_attenuation(
    ax, sel: pd.DataFrame, link: pd.DataFrame, polarization: str, colours, markers
) -> None:
    """alpha_spectral of the lines ``sel`` (one polarization, full dashpots) per (P_hat,
    gamma_hat), mean over the lines of each n, and the driven waves' alpha of the same packings
    (``link``) as open squares."""
    for (p_hat, gamma_hat), group in sel.groupby(["P_hat", "gamma_hat"]):
        curve = (
            group.groupby("n")[["omega_over_omega_c", "alpha_spectral"]]
            .mean()
            .sort_values("omega_over_omega_c")
        )
        ax.loglog(
            curve.omega_over_omega_c,
            curve.alpha_spectral,
            marker=markers[gamma_hat],
            ms=4,
            lw=0.8,
            color=colours[p_hat],
            label=f"P = {p_hat:g}, $\\gamma$ = {gamma_hat:g}",
        )
        waves = link[
            (link.polarization == polarization)
            & np.isclose(link.P_hat, p_hat)
            & np.isclose(link.gamma_hat, gamma_hat)
        ]
        ax.plot(waves.omega_over_omega_c, waves.alpha_wave, "s", mfc="none", ms=6, color=colours[p_hat])


def _damping_share(ax, split: pd.DataFrame, polarization: str, colours) -> None:
    """beta_1 / (Omega^2 / 2) against Omega / omega_c per P_hat, full and normal dashpots."""
    for dashpots, style in (("full", "-o"), ("normal", ":^")):
        ratio = split[(split.dashpots == dashpots) & (split.polarization == polarization)]
        for p_hat, group in ratio.groupby("P_hat"):
            group = group.sort_values("omega_over_omega_c")
            ax.loglog(
                group.omega_over_omega_c,
                group.damping_ratio,
                style,
                ms=3,
                lw=0.8,
                color=colours.get(p_hat, "k"),
                label=f"{dashpots}, P = {p_hat:g}",
            )


def _scattering_width(ax, split: pd.DataFrame, polarization: str, colours) -> None:
    """The scattering width beta_0 against Omega per P_hat (full dashpots), omega_c dashed, and
    the 2D Rayleigh law Omega^3 through the lowest line as a guide."""
    width = split[(split.dashpots == "full") & (split.polarization == polarization) & (split.beta_0 > 0)]
    for p_hat, group in width.groupby("P_hat"):
        group = group.sort_values("omega_spectral")
        ax.loglog(
            group.omega_spectral,
            group.beta_0,
            "o-",
            ms=3,
            lw=0.8,
            color=colours.get(p_hat, "k"),
            label=f"P = {p_hat:g}",
        )
        ax.axvline(omega_c(p_hat), color=colours.get(p_hat, "k"), ls="--", lw=0.6)
    if len(width):
        anchor = width.loc[width.omega_spectral.idxmin()]
        guide = np.geomspace(width.omega_spectral.min(), width.omega_spectral.max(), 10)
        ax.loglog(
            guide,
            anchor.beta_0 * (guide / anchor.omega_spectral) ** 3,
            "k:",
            lw=0.8,
            label=r"$\propto\Omega^3$",
        )
        ax.legend(fontsize=6.5, frameon=False)
    ax.set_xlabel(r"$\Omega$ (dashed: $\hat\omega_c$)")
    ax.set_ylabel(r"$\beta_0$ (scattering width, $\hat\gamma \to 0$)")
