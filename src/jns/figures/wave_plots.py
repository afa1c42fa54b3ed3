"""The wave figures: Figs. 5, 6, 9 and 10 and the physical-units picture from the waves cube
(through :mod:`jns.analysis.wave_scaling`), Figs. 7 and 8 from per-run files, and the solver
cross-validation."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm
from matplotlib.lines import Line2D
from matplotlib.ticker import NullFormatter

from jns.analysis.scaling import nearest_on_log_scale
from jns.analysis.solvers import QUANTITIES, SOLVER_AGREEMENT
from jns.analysis.wave_scaling import (
    gamma_exponent,
    low_limit_speeds,
    moduli,
    pressure_residual,
    regime,
    runs_at,
)
from jns.figures import plt
from jns.laws import omega_c, wave_modulus
from jns.paper_claims import B0_ELLENBROEK, B1_PLUS_G0, G0

LABELS = {"alpha_hat": r"$\hat\alpha$", "k_hat": r"$\hat k$", "c_hat": r"$\hat c$"}
MARKERS = {"compression": "o", "shear": "^"}


def solver_comparison_figure(table: pd.DataFrame):
    """Top: each quantity from the frequency solver against LAMMPS, with the identity line.
    Bottom: their relative difference against omega / omega_c, with the +-2% band of the
    coherent regime. Filled markers: coherent regime; open: scattering or poor fit."""
    fig, axes = plt.subplots(
        2, len(QUANTITIES), figsize=(3.4 * len(QUANTITIES), 6.4), layout="constrained", squeeze=False
    )
    for column, name in enumerate(QUANTITIES):
        top, bottom = axes[0, column], axes[1, column]
        for polarization, marker in MARKERS.items():
            for coherent in (True, False):
                rows = table[
                    (table.polarization == polarization) & ((table.regime == "coherent") == coherent)
                ]
                if rows.empty:
                    continue
                style = dict(
                    marker=marker,
                    ls="none",
                    ms=5,
                    color="C0" if polarization == "compression" else "C3",
                    mfc=None if coherent else "none",
                )
                label = f"{polarization}, {'coherent' if coherent else 'scattering or poor fit'}"
                top.plot(rows[f"{name}_lammps"], rows[f"{name}_frequency"], label=label, **style)
                bottom.plot(rows.omega_over_omega_c, 100 * rows[f"{name}_rel_diff"], **style)
        values = table[[f"{name}_lammps", f"{name}_frequency"]].to_numpy(dtype=float)
        values = values[np.isfinite(values) & (values > 0)]
        if values.size:
            span = np.array([values.min() / 1.5, values.max() * 1.5])
            top.loglog(span, span, "k-", lw=0.7)
        for axis in (top.xaxis, top.yaxis):
            axis.set_minor_formatter(NullFormatter())  # decade labels only: minor ones collide on short spans
        top.set_xlabel(f"{LABELS[name]}, LAMMPS")
        top.set_ylabel(f"{LABELS[name]}, frequency domain")
        bottom.axhspan(-100 * SOLVER_AGREEMENT, 100 * SOLVER_AGREEMENT, color="0.9")
        bottom.axhline(0, color="k", lw=0.7)
        bottom.axvline(1, color="k", ls="--", lw=0.7)
        bottom.set_xscale("log")
        bottom.set_xlabel(r"$\hat\omega / \hat\omega_c$")
        bottom.set_ylabel(f"{LABELS[name]}: frequency / LAMMPS - 1 (%)")
    axes[0, 0].legend(fontsize=7, frameon=False)
    fig.suptitle("wave solvers side by side (grey band: the 2% asked in the coherent regime)", fontsize=10)
    return fig


POLARIZATION_STYLE = {"compression": "-", "shear": ":"}


def _pressure_colours(pressures):
    """Red (high P_hat) to blue (low), as in the paper, through green and yellow rather than
    white (so that a middle pressure stays visible)."""
    pressures = sorted(pressures)
    if len(pressures) == 1:
        return {pressures[0]: "C3"}
    norm = LogNorm(min(pressures), max(pressures))
    return {p: plt.cm.turbo(0.1 + 0.85 * norm(p)) for p in pressures}


def _key(fig, colours: dict, markers: dict | None = None, extra: list | None = None, title: str = "") -> None:
    """One legend outside the axes, right of ``fig``: colour for P_hat, marker for gamma_hat,
    then ``extra`` handles (what open markers, grey lines, guides are)."""
    handles = [Line2D([], [], color=c, lw=2, label=rf"$\hat P$ = {p:g}") for p, c in sorted(colours.items())]
    handles += [
        Line2D([], [], color="0.3", marker=m, ls="none", label=rf"$\hat\gamma$ = {g:g}")
        for g, m in sorted((markers or {}).items())
    ]
    fig.legend(
        handles=handles + list(extra or []),
        loc="outside right upper",
        fontsize=7,
        frameon=False,
        title=title or None,
        title_fontsize=7,
    )


def _damping_markers(gammas) -> dict:
    """One marker per gamma_hat (filled; open markers mean LAMMPS on the wave figures)."""
    return dict(zip(sorted(gammas), "os^vD*phX"))


def wave_speed_figure(runs: pd.DataFrame):
    """Fig. 5: (a) c_hat against gamma_hat below omega_c (solid compression, dotted shear; one
    curve per P_hat and omega_hat, colour P_hat); (b) shear and (c) compression c^2 rho_bulk
    (the paper's c^2 phi F) against P_hat in the low-frequency, low-damping limit, with the
    fitted G_0 and B_1 + G_0 (B_0 fixed at the paper's value)."""
    fig = plt.figure(figsize=(8, 6.5), layout="constrained")
    grid = fig.add_gridspec(2, 2)
    speeds, shear_ax, compression_ax = (
        fig.add_subplot(grid[0, :]),
        fig.add_subplot(grid[1, 0]),
        fig.add_subplot(grid[1, 1]),
    )
    colours = _pressure_colours(set(runs.P_hat)) if not runs.empty else {}
    for (polarization, p_hat, _), curve in regime(runs, "below").groupby(
        ["polarization", "P_hat", "omega_hat"]
    ):
        curve = curve.groupby("gamma_hat").c_hat.mean()
        speeds.plot(
            curve.index,
            curve.values,
            POLARIZATION_STYLE[polarization],
            marker="o",
            ms=2,
            lw=0.8,
            color=colours[p_hat],
        )
    speeds.set_xscale("log")
    speeds.set_yscale("log")
    speeds.set_xlabel(r"$\hat\gamma$")
    speeds.set_ylabel(r"$\hat c$")
    speeds.set_title(
        r"(a) wave speed below $\hat\omega_c$, every $\hat\omega < \hat\omega_c$ (seed means)",
        fontsize=9,
        loc="left",
    )
    styles = [
        Line2D([], [], color="0.3", ls=style, label=polarization)
        for polarization, style in POLARIZATION_STYLE.items()
    ]
    speeds.legend(handles=styles, fontsize=7, frameon=False, loc="lower left")
    if colours:
        _key(fig, colours)
    fit = moduli(runs)
    p_line = np.geomspace(runs.P_hat.min(), runs.P_hat.max(), 50) if not runs.empty else np.array([])
    for ax, polarization in ((shear_ax, "shear"), (compression_ax, "compression")):
        limit = low_limit_speeds(runs, polarization)
        ax.loglog(limit.P_hat, limit.modulus, "o", color="k")
        ax.set_xlabel(r"$\hat P$")
        ax.set_ylabel(r"$\hat c^2 \phi F$ ($= \hat c^2 N d^2 / L^2$)")
    if np.isfinite(fit["G0"]):
        shear_ax.loglog(p_line, wave_modulus("shear", p_line, fit["G0"], np.nan, np.nan), "k-", lw=0.8)
    shear_ax.set_title(
        f"(b) shear: $G_0$ = {fit['G0']:.3g} $\\pm$ {fit['G0_err']:.2g}\n"
        f"free exponent {fit['shear_exponent']} (paper: $G_0$ = {G0})",
        fontsize=8,
        loc="left",
    )
    if np.isfinite(fit["B1_plus_G0"]):
        modulus = wave_modulus("compression", p_line, np.nan, fit["B1_plus_G0"], B0_ELLENBROEK)
        compression_ax.loglog(p_line, modulus, "k-", lw=0.8)
    compression_ax.set_title(
        f"(c) compression, $B_0$ = {B0_ELLENBROEK} fixed:\n$B_1 + G_0$ = {fit['B1_plus_G0']:.3g} "
        f"$\\pm$ {fit['B1_plus_G0_err']:.2g} (paper: {B1_PLUS_G0})",
        fontsize=8,
        loc="left",
    )
    return fig


def _seed_means(runs: pd.DataFrame, by: list[str], value: str) -> pd.DataFrame:
    """Per group of ``by``: the mean of ``value`` over seeds (``mean``) and its standard error
    (``sem``, NaN for a single seed)."""
    grouped = runs.groupby(by)[value]
    table = pd.DataFrame({"mean": grouped.mean(), "count": grouped.count(), "std": grouped.std(ddof=1)})
    table["sem"] = np.where(table["count"] >= 2, table["std"] / np.sqrt(table["count"]), np.nan)
    return table.reset_index()


def _positive(values) -> np.ndarray:
    """``values`` with the non-positive ones (a fit of a growing amplitude) as NaN: log axes."""
    values = np.asarray(values, dtype=float)
    return np.where(values > 0, values, np.nan)


def _errorbars(ax, x, mean, sem, **style) -> None:
    """Seed means with their standard errors (bars only where there are two seeds or more), on
    log axes: means that are not positive (a fit of a growing amplitude) are left out."""
    x, mean, sem = (np.asarray(values, dtype=float) for values in (x, mean, sem))
    shown = np.isfinite(mean) & (mean > 0)
    errors = np.where(np.isfinite(sem[shown]), sem[shown], 0.0)
    ax.errorbar(
        x[shown],
        mean[shown],
        yerr=np.minimum(errors, 0.95 * mean[shown]),
        capsize=1.5,
        elinewidth=0.6,
        **style,
    )


def _overlay_means(overlay: pd.DataFrame | None, polarization: str, by: list[str]) -> pd.DataFrame:
    """The LAMMPS runs of ``polarization``, averaged over seeds per ``by`` (empty without them)."""
    if overlay is None or overlay.empty:
        return pd.DataFrame(columns=[*by, "alpha_hat"])
    return overlay[overlay.polarization == polarization].groupby(by).alpha_hat.mean().reset_index()


def attenuation_vs_damping_figure(runs: pd.DataFrame, p_hat: float, overlay: pd.DataFrame | None = None):
    """Fig. 6 as the paper draws it: alpha_hat against gamma_hat at the P_hat nearest ``p_hat``
    (the paper's 0.02; the other pressures are Figs. 9 and 10), one curve per omega / omega_c,
    compression (a) and shear (b). Blue filled, below omega_c; red open, above (darker and
    larger: higher omega, the paper's larger symbols); seed means with their standard errors;
    ``overlay`` (the LAMMPS runs, first seed) as black-edged crosses in the curve's colour, on
    top. The dashed guide has slope 1 (alpha proportional to gamma), under the lowest curve."""
    fig, axes = plt.subplots(2, 1, figsize=(5.8, 7.4), layout="constrained")
    chosen = nearest_on_log_scale(runs.P_hat, p_hat) if not runs.empty else p_hat
    sel = runs[runs.P_hat == chosen]
    ratios = sorted(set(sel.omega_over_omega_c))
    below, above = [r for r in ratios if r < 1], [r for r in ratios if r >= 1]
    colours = dict(zip(below, plt.cm.Blues(np.linspace(0.35, 0.95, max(len(below), 1)))))
    colours |= dict(zip(above, plt.cm.Reds(np.linspace(0.35, 0.95, max(len(above), 1)))))
    sizes = dict(zip(ratios, np.linspace(2.5, 6, max(len(ratios), 1))))
    for ax, polarization, label in zip(axes, ("compression", "shear"), "ab"):
        at = sel[sel.polarization == polarization]
        on_top = _overlay_means(overlay, polarization, ["P_hat", "omega_over_omega_c", "gamma_hat"])
        on_top = on_top[on_top.P_hat == chosen]
        for ratio in ratios:
            curve = _seed_means(at[at.omega_over_omega_c == ratio], ["gamma_hat"], "alpha_hat")
            _errorbars(
                ax,
                curve.gamma_hat,
                curve["mean"],
                curve["sem"],
                fmt="-o",
                ms=sizes[ratio],
                lw=1,
                color=colours[ratio],
                mfc=colours[ratio] if ratio < 1 else "white",
            )
            lammps = on_top[np.isclose(on_top.omega_over_omega_c, ratio)]
            ax.plot(
                lammps.gamma_hat,
                _positive(lammps.alpha_hat),
                "X",
                ms=7,
                mec="k",
                mew=0.6,
                color=colours[ratio],
                zorder=5,
            )
        lowest = _seed_means(
            at[at.omega_over_omega_c == min(ratios, default=np.nan)], ["gamma_hat"], "alpha_hat"
        )
        if not lowest.empty:
            gammas = lowest.gamma_hat.to_numpy()
            ax.loglog(gammas, 0.3 * lowest["mean"].iloc[0] * gammas / gammas[0], "k--", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$\hat\gamma$")
        ax.set_ylabel(r"$\hat\alpha$")
        ax.set_title(f"({label}) {polarization}, $\\hat P$ = {chosen:g}", fontsize=9, loc="left")
    handles = [
        Line2D(
            [],
            [],
            color=colours[r],
            marker="o",
            ms=sizes[r],
            mfc=colours[r] if r < 1 else "white",
            label=f"{r:g}",
        )
        for r in ratios
    ]
    handles += [
        Line2D([], [], color="0.5", marker="X", mec="k", mew=0.6, ms=7, ls="none", label="LAMMPS"),
        Line2D([], [], color="k", ls="--", lw=0.8, label="slope 1"),
    ]
    fig.legend(
        handles=handles,
        loc="outside right upper",
        fontsize=7,
        frameon=False,
        title=r"$\hat\omega / \hat\omega_c$",
        title_fontsize=8,
    )
    return fig


# the paper's reference slopes of Figs. 9 and 10: (below omega_c, above omega_c)
COLLAPSE_SLOPES = {"shear": ((2,), (1 / 3, 1)), "compression": ((2,), (1,))}
CONTEXT = "0.82"  # the grey of the other dampings' curves


def attenuation_collapse_figure(
    runs: pd.DataFrame, polarization: str, pressure_power: float = 0.0, overlay: pd.DataFrame | None = None
):
    """Figs. 9 (shear) and 10 (compression), the paper's two normalizations against
    omega / omega_c: top alpha_hat / gamma_hat, bottom alpha_hat / (gamma_hat^e
    P_hat^``pressure_power``), e the gamma_hat exponent fitted above omega_c
    (:func:`jns.analysis.wave_scaling.gamma_exponent`: the paper's a for shear, b for compression),
    printed with its standard error. One column per gamma_hat: the 42 curves of every (P_hat,
    gamma_hat) in one panel hide one another, and a normalization by gamma_hat is judged by
    comparing dampings, so each panel draws its gamma_hat in colour (P_hat, red high to blue
    low; marker: gamma_hat; seed means with their standard errors; open markers on top: the
    ``overlay``, LAMMPS, runs) over every other gamma_hat's curves in grey, on shared axes: a
    collapse is the colour lying on the grey. Guides: the paper's slopes, 2 below omega_c and
    above it 1 (and 1/3, the paper's bracket, for shear)."""
    sel = runs[runs.polarization == polarization]
    fit = gamma_exponent(runs, polarization, "above")
    exponent = fit.exponent if np.isfinite(fit.exponent) else 1.0
    gammas = sorted(set(sel.gamma_hat)) or [np.nan]
    colours = _pressure_colours(set(sel.P_hat)) if not sel.empty else {}
    markers = _damping_markers(gammas)
    fig, axes = plt.subplots(
        2,
        len(gammas),
        figsize=(2.2 * len(gammas) + 1.4, 5.8),
        sharex=True,
        sharey="row",
        squeeze=False,
        layout="constrained",
    )
    scales = (lambda g, p: 1 / g, lambda g, p: 1 / (g**exponent * p**pressure_power))
    curves = {
        key: _seed_means(group, ["omega_over_omega_c"], "alpha_hat")
        for key, group in sel.groupby(["P_hat", "gamma_hat"])
    }
    on_top = _overlay_means(overlay, polarization, ["P_hat", "gamma_hat", "omega_over_omega_c"])
    for row, scale in enumerate(scales):
        for column, gamma_hat in enumerate(gammas):
            _collapse_panel(axes[row, column], curves, on_top, gamma_hat, scale, colours, markers)
            if row == 0:
                axes[row, column].set_title(rf"$\hat\gamma$ = {gamma_hat:g}", fontsize=9)
        if not sel.empty:
            _slope_guides(axes[row], polarization, sel.omega_over_omega_c.min(), sel.omega_over_omega_c.max())
    _collapse_labels(fig, axes, runs, polarization, fit, pressure_power)
    if colours:
        extra = [
            Line2D([], [], color="0.3", marker="o", mfc="none", ms=8, ls="none", label="LAMMPS (open)"),
            Line2D([], [], color=CONTEXT, lw=1.5, label=r"other $\hat\gamma$"),
            Line2D([], [], color="k", lw=0.8, label="paper's slopes"),
        ]
        _key(fig, colours, markers, extra)
    return fig


def _collapse_panel(
    ax, curves: dict, on_top: pd.DataFrame, gamma_hat: float, scale, colours, markers
) -> None:
    """One panel of Figs. 9 and 10: the seed-mean ``curves`` by (P_hat, gamma_hat), each times
    ``scale(gamma_hat, P_hat)``, those of ``gamma_hat`` in colour over the others' in grey, and the
    ``on_top`` (LAMMPS) points of ``gamma_hat`` as open markers."""
    for (p, g), curve in curves.items():
        if g != gamma_hat:
            ax.plot(
                curve.omega_over_omega_c,
                _positive(scale(g, p) * curve["mean"]),
                color=CONTEXT,
                lw=0.6,
                zorder=1,
            )
    for (p, g), curve in curves.items():
        if g == gamma_hat:
            f = scale(g, p)
            style = dict(marker=markers[g], color=colours[p], ms=3.5, lw=0.9, zorder=3)
            _errorbars(ax, curve.omega_over_omega_c, f * curve["mean"], f * curve["sem"], **style)
    lammps = on_top[on_top.gamma_hat == gamma_hat]
    for p, points in lammps.groupby("P_hat"):
        ax.plot(
            points.omega_over_omega_c,
            _positive(scale(gamma_hat, p) * points.alpha_hat),
            ls="none",
            marker=markers[gamma_hat],
            mfc="none",
            ms=8,
            mew=1.1,
            color=colours[p],
            zorder=4,
        )
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.axvline(1, color="k", ls="--", lw=0.7)


def _collapse_labels(fig, axes, runs: pd.DataFrame, polarization: str, fit, pressure_power: float) -> None:
    """Figs. 9 and 10's axis labels, and the title with the fitted exponent ``fit`` (and the
    measured pressure residual when the bottom row divides by P_hat^``pressure_power``)."""
    name = "a" if polarization == "shear" else "b"
    pressure = rf" \hat P^{{{pressure_power:g}}}" if pressure_power else ""
    axes[0, 0].set_ylabel(r"$\hat\alpha / \hat\gamma$")
    axes[1, 0].set_ylabel(rf"$\hat\alpha / (\hat\gamma^{{{name}}}{pressure})$")
    for ax in axes[1]:
        ax.set_xlabel(r"$\hat\omega / \hat\omega_c$")
    residual = ""
    if pressure_power:
        left = pressure_residual(runs, polarization)
        at_ratio = pressure_residual(runs, polarization, frequency="omega_over_omega_c")
        residual = (
            f"\n$\\hat P^{{{pressure_power:g}}}$ as the paper; measured: $\\hat P$ exponent of "
            rf"$\hat\alpha / (\hat\gamma \hat\omega^2)$ below $\hat\omega_c$ {left}, i.e. "
            rf"$\hat P^{{{at_ratio.exponent:.2f}}}$ at fixed $\hat\omega / \hat\omega_c$"
        )
    fig.suptitle(
        f"{polarization}: {name} = {fit} (the $\\hat\\gamma$ exponent above $\\hat\\omega_c$, "
        f"{fit.n_groups} (seed, $\\hat P$, $\\hat\\omega$) groups){residual}",
        fontsize=9,
    )


def _slope_guides(axes, polarization: str, low: float, high: float) -> None:
    """The paper's reference slopes (COLLAPSE_SLOPES) in each panel of a row, placed by the
    panel's own (coloured) data: below omega_c through a third of the median of its
    lowest-frequency points, above omega_c from three times the median of its points there."""
    below, above = COLLAPSE_SLOPES[polarization]
    for column, ax in enumerate(axes):
        lines = [line for line in ax.get_lines() if line.get_color() != CONTEXT and len(line.get_xdata())]
        if not lines:
            continue
        points = np.concatenate([np.column_stack(line.get_data()).astype(float) for line in lines])
        points = points[np.isfinite(points).all(axis=1) & (points[:, 1] > 0)]
        at_low, at_crossover = (points[np.isclose(points[:, 0], x), 1] for x in (low, 1.0))
        start = np.median(at_low) / 3 if at_low.size else np.nan
        middle = 3 * np.median(at_crossover) if at_crossover.size else np.nan
        for slope in below if low < 1 else ():
            x = np.array([low, 1.0])
            ax.plot(x, start * (x / low) ** slope, color="k", lw=0.8)
        for slope in above if high > 1 else ():
            x = np.array([1.0, high])
            ax.plot(x, middle * x**slope, color="k", lw=0.8)
        if column == 0 and low < 1:
            ax.text(np.sqrt(low), start * (np.sqrt(low) / low) ** below[0] / 2, f"{below[0]:g}", fontsize=7)
        for slope in above if column == 0 and high > 1 else ():
            label = "1/3" if np.isclose(slope, 1 / 3) else f"{slope:g}"
            ax.text(high, middle * high**slope, label, fontsize=7, ha="right", va="bottom")


def particle_figure(runs: list, labels: list[str], polarization: str):
    """Figs. 7 (compression) and 8 (shear): one column per run (below and above omega_c);
    rows: the last-step snapshot (the whole channel), the DFT amplitudes (log) and the wrapped
    phases against x0 (the particles the DFT recorded), on one x axis per column; x components
    blue, y orange."""
    fig, axes = plt.subplots(
        3, len(runs), figsize=(4 * len(runs), 8), squeeze=False, sharex="col", layout="constrained"
    )
    for column, (run, label) in enumerate(zip(runs, labels)):
        x0 = run.x0.values
        for component, colour in (("x", "C0"), ("y", "C1")):
            kw = dict(s=1, color=colour, label=component, rasterized=True)
            axes[0, column].scatter(x0, run.snapshot.sel(component=component).values, **kw)
            axes[1, column].scatter(x0, run.amplitude.sel(component=component).values, **kw)
            axes[2, column].scatter(x0, np.mod(run.phase.sel(component=component).values, 2 * np.pi), **kw)
        axes[1, column].set_yscale("log")
        axes[0, column].set_title(label, fontsize=8, loc="left")
        for row, name in enumerate((r"$\Delta u$ (last step)", r"amplitude $A$", r"phase $\phi$ mod $2\pi$")):
            axes[row, column].set_ylabel(name)
        axes[2, column].set_xlabel(r"$x_0$")
    axes[0, 0].legend(fontsize=7, markerscale=5, frameon=False)
    fig.suptitle(f"{polarization} waves: particle amplitudes and phases", fontsize=10)
    return fig


def physical_attenuation_figure(runs: pd.DataFrame, sediment, prefactor: str = "paper"):
    """Simulated compression alpha_hat as attenuation (dB/m) against frequency for
    ``sediment``: omega_hat / omega_c placed on its f_c, alpha = alpha_hat / d. In colour (marker:
    gamma_hat, seed means with their standard errors) the simulated P_hat nearest the
    sediment's own; every other (P_hat, gamma_hat) in grey, to show the spread. In black, the
    published measurements (:mod:`jns.analysis.sediment_data`, each labelled with its source: a
    fitted law as a line over its band, a stated range of values as a box, a stated slope alone
    as a bar over its band) and jns' prediction at the gamma_hat matched to the measurement below
    f_c (:func:`jns.analysis.sediment.compare`, dash-dotted)."""
    from jns.analysis import sediment as sd
    from jns.analysis.physical import DB_PER_NEPER, crossover_frequency, sediment_p_hat, to_physical
    from jns.analysis.sediment_data import REFERENCES

    fig, ax = plt.subplots(figsize=(6.5, 4.2), layout="constrained")
    sel = runs[runs.polarization == "compression"]
    markers = _damping_markers(set(sel.gamma_hat))
    own = sediment_p_hat(sediment, prefactor)
    curves = sd.prediction_curves(runs, sediment, prefactor)
    nearest = sd.nearest_pressure(sel.P_hat, sediment, prefactor)
    colours = _pressure_colours(set(sel.P_hat)) if not sel.empty else {}
    for _, group in sel[sel.P_hat != nearest].groupby(["P_hat", "gamma_hat"]):
        curve = _seed_means(group, ["omega_over_omega_c"], "alpha_hat")
        frequency, alpha = to_physical(
            curve.omega_over_omega_c.to_numpy(), curve["mean"].to_numpy(), sediment, prefactor
        )
        ax.plot(frequency, _positive(DB_PER_NEPER * alpha), color=CONTEXT, lw=0.6, zorder=1)
    for gamma_hat, curve in curves.groupby("gamma_hat"):
        style = dict(marker=markers[gamma_hat], ms=3.5, lw=0.9, color=colours[nearest], zorder=3)
        _errorbars(
            ax, curve.frequency.to_numpy(), curve.alpha_db.to_numpy(), curve.sem_db.to_numpy(), **style
        )
    extra = []
    if len(curves):
        found = sd.compare(curves, sediment, prefactor)
        matched = sd.matched_curve(curves, found.gamma_match)
        if len(matched):
            (line,) = ax.plot(matched.frequency, matched.alpha_db, color="k", ls="-.", lw=1.0, zorder=4)
            line.set_label(rf"jns at matched $\hat\gamma$ = {found.gamma_match:.2g}")
            extra.append(line)
    _measurements(ax, REFERENCES, extra)
    f_c = crossover_frequency(sediment, prefactor)
    ax.axvline(f_c, color="k", ls="--", lw=0.7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("attenuation (dB/m)")
    ax.set_title(
        f"compression, for d = {sediment.diameter * 1e6:g} um, c = {sediment.wave_speed:g} m/s, "
        f"h = {sediment.depth:g} m ($\\hat P$ = {own:.2g}):\nf_c = {f_c / 1e3:.3g} kHz (dashed)",
        fontsize=8,
    )
    if colours:
        grey = Line2D([], [], color=CONTEXT, lw=1.5, label=r"other $\hat P$")
        _key(fig, {nearest: colours[nearest]}, markers, [grey, *extra])
    else:
        _key(fig, {}, None, extra)
    return fig


def _measurements(ax, references, handles: list) -> None:
    """The published measurements on ``ax`` (dB/m against Hz), their legend handles appended to
    ``handles``: a law as a line over its band, a range as a box over its band, a slope alone as
    a bar over its band along the top of the axes (no magnitude to place it at)."""
    for reference in (r for r in references if r.is_law):
        f = np.geomspace(*reference.band_hz, 50)
        (line,) = ax.plot(f, reference.law(f), color="k", lw=2.0, zorder=5, label=reference.label)
        handles.append(line)
    for reference in references:
        if reference.range_db_per_m is not None:
            low, high = reference.range_db_per_m
            box = ax.fill_between(
                reference.band_hz, low, high, color="k", alpha=0.15, lw=0, zorder=2, label=reference.label
            )
            handles.append(box)
        elif not reference.is_law and np.isfinite(reference.exponent):
            bar = ax.plot(
                reference.band_hz,
                [0.96, 0.96],
                color="k",
                lw=3,
                solid_capstyle="butt",
                transform=ax.get_xaxis_transform(),
                label=reference.label,
            )[0]
            handles.append(bar)


def tile_size_figure(
    runs: pd.DataFrame, p_hat: float, gamma_hat: float, long_runs: pd.DataFrame | None = None
):
    """alpha_hat against omega / omega_c at ``p_hat`` and ``gamma_hat`` for each tile size N,
    one panel per polarization. Dotted lines: the Bragg frequencies m pi c / L_tile (m = 1, 2,
    3; c the median phase speed of that N) in the colour of N; open markers: runs flagged near
    a Bragg condition. ``long_runs`` (channels cut from one long packing, as wide as the N-disk
    tile): dashed lines with squares, in the colour of their width's N."""
    sel = runs_at(runs, p_hat, gamma_hat)
    long_sel = sel.iloc[:0] if long_runs is None else runs_at(long_runs, p_hat, gamma_hat)
    polarizations = sorted(set(sel.polarization) | set(long_sel.polarization)) or ["compression"]
    colours = {n: f"C{i % 10}" for i, n in enumerate(sorted(set(sel.N) | set(long_sel.N)))}
    fig, axes = plt.subplots(
        len(polarizations), 1, figsize=(5.5, 3.6 * len(polarizations)), squeeze=False, layout="constrained"
    )
    crossover = omega_c(p_hat)
    for ax, polarization in zip(axes[:, 0], polarizations):
        at = sel[sel.polarization == polarization]
        for n, curve in at.groupby("N"):
            colour = colours[n]
            curve = curve.sort_values("omega_over_omega_c")
            ax.loglog(curve.omega_over_omega_c, curve.alpha_hat, "-", color=colour, lw=0.8)
            flagged = curve.near_bragg == 1
            ax.loglog(
                curve.omega_over_omega_c[~flagged],
                curve.alpha_hat[~flagged],
                "o",
                color=colour,
                label=f"tiles of N = {n}",
            )
            ax.loglog(
                curve.omega_over_omega_c[flagged], curve.alpha_hat[flagged], "o", color=colour, mfc="none"
            )
            speed, length = np.nanmedian(curve.c_hat), np.nanmedian(curve.tile_length)
            low, high = at.omega_over_omega_c.min(), at.omega_over_omega_c.max()
            for m in (1, 2, 3):
                ratio = m * np.pi * speed / length / crossover
                if low / 1.5 <= ratio <= high * 1.5:
                    ax.axvline(ratio, color=colour, ls=":", lw=0.8)
        for n, curve in long_sel[long_sel.polarization == polarization].groupby("N"):
            curve = curve.sort_values("omega_over_omega_c")
            ax.loglog(
                curve.omega_over_omega_c,
                curve.alpha_hat,
                "s--",
                color=colours[n],
                lw=0.8,
                mfc="none",
                label=f"one long packing, width of N = {n}",
            )
        ax.axvline(1, color="k", ls="--", lw=0.7)
        ax.set_xlabel(r"$\hat\omega / \hat\omega_c$")
        ax.set_ylabel(r"$\hat\alpha$")
        ax.set_title(
            f"{polarization}, $\\hat P$ = {p_hat:g}, $\\hat\\gamma$ = {gamma_hat:g} "
            "(dotted: Bragg, k L_tile = m pi; open: flagged)",
            fontsize=8,
            loc="left",
        )
        ax.legend(fontsize=7, frameon=False)
    return fig


CONVERSION_AXIS = (1e-4, 1e2)  # the conversion ratio's axis; means beyond it are counted in the title


def coherent_field_figure(runs: pd.DataFrame):
    """The coherent field's own observables against omega / omega_c (colour: P_hat; marker:
    gamma_hat; seed means), per drive: (top) the conversion ratio, the amplitude at the wall of
    the coherent wave of the other polarization over the driven one's, on CONVERSION_AXIS (the
    means beyond it counted in the panel's title, not dropped silently); (bottom) the
    Ioffe-Regel ratio k / alpha of the driven coherent wave, with the threshold of
    jns.waves.coherent."""
    from jns.waves.coherent import IOFFE_REGEL_THRESHOLD

    fig, axes = plt.subplots(2, 2, figsize=(8.5, 6.5), sharex=True, layout="constrained", squeeze=False)
    colours = _pressure_colours(set(runs.P_hat)) if not runs.empty else {}
    markers = _damping_markers(set(runs.gamma_hat))
    for column, polarization in enumerate(("compression", "shear")):
        sel = runs[runs.polarization == polarization]
        beyond, largest = 0, np.nan
        for (p_hat, gamma_hat), curve in sel.groupby(["P_hat", "gamma_hat"]):
            curve = curve.groupby("omega_over_omega_c")[["conversion_ratio", "ioffe_regel"]].mean()
            style = dict(marker=markers[gamma_hat], color=colours[p_hat], ms=3, lw=0.6)
            axes[0, column].plot(curve.index, _positive(curve.conversion_ratio), **style)
            axes[1, column].plot(curve.index, _positive(curve.ioffe_regel), **style)
            out = curve.conversion_ratio[curve.conversion_ratio > CONVERSION_AXIS[1]]
            if len(out):
                beyond, largest = beyond + len(out), np.fmax(largest, out.max())
        note = f"; {beyond} means above the axis (up to {largest:.1g})" if beyond else ""
        axes[0, column].set_title(f"{polarization} drive{note}", fontsize=8, loc="left")
        axes[0, column].set_ylim(*CONVERSION_AXIS)
        axes[0, column].set_ylabel("converted / driven coherent amplitude at the wall", fontsize=8)
        axes[1, column].axhline(IOFFE_REGEL_THRESHOLD, color="k", ls=":", lw=0.8)
        axes[1, column].set_ylabel(r"Ioffe-Regel ratio $k / \alpha$ (coherent)", fontsize=8)
        axes[1, column].set_xlabel(r"$\hat\omega / \hat\omega_c$")
        for ax in axes[:, column]:
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.axvline(1, color="k", ls="--", lw=0.7)
    if colours:
        _key(fig, colours, markers)
    return fig
