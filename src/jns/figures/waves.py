"""The wave figures: Figs. 5, 6, 9 and 10 and the physical-units picture from the waves cube
(through :mod:`jns.analysis.waves`), Figs. 7 and 8 from per-run files, and the solver
cross-validation."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.colors import LogNorm
from matplotlib.ticker import NullFormatter

from jns.analysis.solvers import QUANTITIES, SOLVER_AGREEMENT
from jns.analysis.waves import gamma_exponent, low_limit_speeds, moduli, regime, runs_at
from jns.figures import plt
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


def wave_speed_figure(runs: pd.DataFrame):
    """Fig. 5: (a) c_hat against gamma_hat below omega_c (solid compression, dotted shear);
    (b) shear and (c) compression c^2 rho_bulk (the paper's c^2 phi F) against P_hat in the
    low-frequency, low-damping limit, with the fitted G_0 and B_1 + G_0 (B_0 fixed at the paper's value)."""
    fig = plt.figure(figsize=(7.5, 7), layout="constrained")
    grid = fig.add_gridspec(2, 2)
    speeds, shear_ax, compression_ax = (
        fig.add_subplot(grid[0, :]),
        fig.add_subplot(grid[1, 0]),
        fig.add_subplot(grid[1, 1]),
    )
    colours = _pressure_colours(set(runs.P_hat)) if not runs.empty else {}
    for (polarization, p_hat, omega_hat), curve in regime(runs, "below").groupby(
        ["polarization", "P_hat", "omega_hat"]
    ):
        curve = curve.groupby("gamma_hat").c_hat.mean()
        speeds.plot(
            curve.index,
            curve.values,
            POLARIZATION_STYLE[polarization],
            marker="o",
            ms=3,
            color=colours[p_hat],
            label=f"{polarization}, P = {p_hat:g}, w = {omega_hat:.3g}",
        )
    speeds.set_xscale("log")
    speeds.set_xlabel(r"$\hat\gamma$")
    speeds.set_ylabel(r"$\hat c$")
    speeds.set_title(r"(a) wave speed below $\hat\omega_c$", fontsize=9, loc="left")
    speeds.legend(fontsize=6, ncol=2, frameon=False)
    fit = moduli(runs)
    p_line = np.geomspace(runs.P_hat.min(), runs.P_hat.max(), 50) if not runs.empty else np.array([])
    for ax, polarization in ((shear_ax, "shear"), (compression_ax, "compression")):
        limit = low_limit_speeds(runs, polarization)
        ax.loglog(limit.P_hat, limit.modulus, "o", color="k")
        ax.set_xlabel(r"$\hat P$")
        ax.set_ylabel(r"$\hat c^2 \phi F$ ($= \hat c^2 N d^2 / L^2$)")
    if np.isfinite(fit["G0"]):
        shear_ax.loglog(p_line, fit["G0"] * p_line**0.5, "k-", lw=0.8)
    shear_ax.set_title(
        f"(b) shear: $G_0$ = {fit['G0']:.3g} $\\pm$ {fit['G0_err']:.2g}\n"
        f"free exponent {fit['shear_exponent']} (paper: $G_0$ = {G0})",
        fontsize=8,
        loc="left",
    )
    if np.isfinite(fit["B1_plus_G0"]):
        compression_ax.loglog(p_line, B0_ELLENBROEK + fit["B1_plus_G0"] * p_line**0.5, "k-", lw=0.8)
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


def _legends(ax, colours: dict, markers: dict, overlay: bool) -> None:
    """Two compact legends: colour for P_hat, marker for gamma_hat (and what open markers are)."""
    from matplotlib.lines import Line2D

    pressure = [Line2D([], [], color=c, lw=2, label=f"$\\hat P$ = {p:g}") for p, c in sorted(colours.items())]
    damping = [
        Line2D([], [], color="0.3", marker=m, ls="none", label=f"$\\hat\\gamma$ = {g:g}")
        for g, m in sorted(markers.items())
    ]
    if overlay:
        damping.append(Line2D([], [], color="0.3", marker="o", mfc="none", ls="none", label="LAMMPS (open)"))
    first = ax.legend(handles=pressure, fontsize=6, frameon=False, loc="upper left")
    ax.add_artist(first)
    ax.legend(handles=damping, fontsize=6, frameon=False, loc="lower right")


def attenuation_vs_damping_figure(runs: pd.DataFrame, p_hat: float, overlay: pd.DataFrame | None = None):
    """Fig. 6: alpha_hat against gamma_hat at the P_hat nearest ``p_hat``, one curve per
    omega / omega_c (colour: omega; filled below omega_c, open above), seed means with their
    standard errors, for compression (a) and shear (b); ``overlay`` (LAMMPS runs) as crosses;
    the dashed line has slope 1."""
    fig, axes = plt.subplots(2, 1, figsize=(5, 7), layout="constrained")
    chosen = runs.P_hat.iloc[np.argmin(np.abs(np.log(runs.P_hat / p_hat)))] if not runs.empty else p_hat
    for ax, polarization, label in zip(axes, ("compression", "shear"), "ab"):
        sel = runs[(runs.polarization == polarization) & (runs.P_hat == chosen)]
        ratios = sorted(set(sel.omega_over_omega_c))
        colours = dict(zip(ratios, plt.cm.viridis(np.linspace(0, 0.9, max(len(ratios), 1)))))
        for ratio in ratios:
            curve = _seed_means(sel[sel.omega_over_omega_c == ratio], ["gamma_hat"], "alpha_hat")
            _errorbars(
                ax,
                curve.gamma_hat,
                curve["mean"],
                curve["sem"],
                fmt="-o",
                ms=3,
                color=colours[ratio],
                mfc=None if ratio < 1 else "none",
                label=rf"{ratio:.3g} $\hat\omega_c$",
            )
            if overlay is not None:
                on_top = overlay[
                    (overlay.polarization == polarization)
                    & (overlay.P_hat == chosen)
                    & np.isclose(overlay.omega_over_omega_c, ratio)
                ]
                on_top = on_top.groupby("gamma_hat").alpha_hat.mean()
                ax.plot(on_top.index, on_top.values, "x", ms=6, color=colours[ratio])
        if not sel.empty:
            gammas = np.array(sorted(set(sel.gamma_hat)))
            ax.loglog(gammas, sel.alpha_hat.max() * gammas / gammas.max(), "k--", lw=0.7, label="slope 1")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$\hat\gamma$")
        ax.set_ylabel(r"$\hat\alpha$")
        lammps = "; crosses: LAMMPS" if overlay is not None and not overlay.empty else ""
        ax.set_title(f"({label}) {polarization}, $\\hat P$ = {chosen:g}{lammps}", fontsize=9, loc="left")
        ax.legend(fontsize=6, frameon=False, ncol=2)
    return fig


def attenuation_collapse_figure(
    runs: pd.DataFrame, polarization: str, pressure_power: float = 0.0, overlay: pd.DataFrame | None = None
):
    """Figs. 9 (shear) and 10 (compression): top alpha_hat / gamma_hat against omega / omega_c;
    bottom alpha_hat / (gamma_hat^e P_hat^``pressure_power``) with e the gamma_hat exponent
    fitted above omega_c (printed with its standard error). Colour: P_hat; marker: gamma_hat;
    lines: seed means of ``runs`` with their standard errors; open markers: ``overlay`` (the
    LAMMPS runs), on top."""
    sel = runs[runs.polarization == polarization]
    fit = gamma_exponent(runs, polarization, "above")
    exponent = fit.exponent if np.isfinite(fit.exponent) else 1.0
    fig, axes = plt.subplots(2, 1, figsize=(5.5, 7.5), sharex=True, layout="constrained")
    colours = _pressure_colours(set(sel.P_hat)) if not sel.empty else {}
    markers = dict(zip(sorted(set(sel.gamma_hat)), "os^vD*phX"))
    scale = [lambda c, g, p: 1 / g, lambda c, g, p: 1 / (g**exponent * p**pressure_power)]
    for (p_hat, gamma_hat), group in sel.groupby(["P_hat", "gamma_hat"]):
        curve = _seed_means(group, ["omega_over_omega_c"], "alpha_hat")
        style = dict(marker=markers[gamma_hat], color=colours[p_hat], ms=3.5, lw=0.8)
        for ax, factor in zip(axes, scale):
            f = factor(None, gamma_hat, p_hat)
            _errorbars(ax, curve.omega_over_omega_c, f * curve["mean"], f * curve["sem"], **style)
        if overlay is not None:
            on_top = (
                overlay[
                    (overlay.polarization == polarization)
                    & (overlay.P_hat == p_hat)
                    & (overlay.gamma_hat == gamma_hat)
                ]
                .groupby("omega_over_omega_c")
                .alpha_hat.mean()
            )
            for ax, factor in zip(axes, scale):
                ax.plot(
                    on_top.index,
                    factor(None, gamma_hat, p_hat) * on_top.values,
                    ls="none",
                    marker=markers[gamma_hat],
                    mfc="none",
                    ms=7,
                    mew=0.9,
                    color=colours[p_hat],
                )
    for ax in axes:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.axvline(1, color="k", ls="--", lw=0.7)
        if not sel.empty:
            _slope_guides(ax, sel.omega_over_omega_c.min(), sel.omega_over_omega_c.max())
    name = "a" if polarization == "shear" else "b"
    pressure = rf" \hat P^{{{pressure_power:g}}}" if pressure_power else ""
    axes[0].set_ylabel(r"$\hat\alpha / \hat\gamma$")
    axes[1].set_ylabel(rf"$\hat\alpha / (\hat\gamma^{{{name}}}{pressure})$")
    axes[1].set_xlabel(r"$\hat\omega / \hat\omega_c$")
    axes[0].set_title(f"{polarization}", fontsize=9, loc="left")
    axes[1].set_title(
        f"{name} = {fit} (gamma_hat exponent above omega_c, {fit.n_groups} groups)", fontsize=8, loc="left"
    )
    if colours:
        _legends(axes[0], colours, markers, overlay is not None and not overlay.empty)
    return fig


def _slope_guides(ax, low: float, high: float) -> None:
    """Reference slopes 2 (below omega_c) and 1 (above)."""
    y0 = np.nanmedian([line.get_ydata()[0] for line in ax.get_lines() if len(line.get_ydata())] or [1.0])
    if low < 1:
        x = np.array([low, 1.0])
        ax.loglog(x, y0 * (x / low) ** 2, color="0.5", lw=0.7, label="slope 2")
    if high > 1:
        x = np.array([1.0, high])
        ax.loglog(x, y0 * (1 / low) ** 2 * x, color="0.5", ls="-.", lw=0.7, label="slope 1")


def particle_figure(runs: list, labels: list[str], polarization: str):
    """Figs. 7 (compression) and 8 (shear): one column per run (below and above omega_c);
    rows: the last-step snapshot, the DFT amplitudes (log) and the wrapped phases against x0,
    x components blue, y orange."""
    fig, axes = plt.subplots(3, len(runs), figsize=(4 * len(runs), 8), squeeze=False, layout="constrained")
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
    """Simulated compression alpha_hat(omega_hat) as attenuation (dB/m) against frequency for
    ``sediment``: omega_hat / omega_c placed on its f_c, alpha = alpha_hat / d."""
    from jns.analysis.physical import crossover_frequency, to_physical

    fig, ax = plt.subplots(figsize=(5.5, 4.2), layout="constrained")
    sel = runs[runs.polarization == "compression"]
    colours = _pressure_colours(set(sel.P_hat)) if not sel.empty else {}
    for (p_hat, gamma_hat), curve in sel.groupby(["P_hat", "gamma_hat"]):
        curve = curve.groupby("omega_over_omega_c").alpha_hat.mean()
        frequency, alpha = to_physical(curve.index.to_numpy(), curve.to_numpy(), sediment, prefactor)
        ax.loglog(
            frequency,
            20 / np.log(10) * alpha,
            "-o",
            ms=3,
            color=colours[p_hat],
            label=rf"$\hat P$ = {p_hat:g}, $\hat\gamma$ = {gamma_hat:g}",
        )
    f_c = crossover_frequency(sediment, prefactor)
    ax.axvline(f_c, color="k", ls="--", lw=0.7)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("attenuation (dB/m)")
    ax.set_title(
        f"compression, for d = {sediment.diameter * 1e6:g} um, c = {sediment.wave_speed:g} m/s, "
        f"h = {sediment.depth:g} m: f_c = {f_c / 1e3:.3g} kHz",
        fontsize=8,
    )
    ax.legend(fontsize=6, frameon=False)
    return fig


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
    omega_c = np.sqrt(p_hat)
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
                ratio = m * np.pi * speed / length / omega_c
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


def coherent_field_figure(runs: pd.DataFrame):
    """The coherent field's own observables against omega / omega_c (colour: P_hat; marker:
    gamma_hat), per drive: (top) the conversion ratio, the amplitude at the wall of the coherent
    wave of the other polarization over the driven one's; (bottom) the Ioffe-Regel ratio
    k / alpha of the driven coherent wave, with the threshold of jns.waves.coherent."""
    from jns.waves.coherent import IOFFE_REGEL_THRESHOLD

    fig, axes = plt.subplots(2, 2, figsize=(8, 6.5), sharex=True, layout="constrained", squeeze=False)
    colours = _pressure_colours(set(runs.P_hat)) if not runs.empty else {}
    markers = dict(zip(sorted(set(runs.gamma_hat)), "os^vD*"))
    for column, polarization in enumerate(("compression", "shear")):
        sel = runs[runs.polarization == polarization]
        for (p_hat, gamma_hat), curve in sel.groupby(["P_hat", "gamma_hat"]):
            curve = curve.groupby("omega_over_omega_c")[["conversion_ratio", "ioffe_regel"]].mean()
            style = dict(marker=markers[gamma_hat], color=colours[p_hat], ms=4, lw=0.8)
            label = rf"P = {p_hat:g}, $\gamma$ = {gamma_hat:g}"
            axes[0, column].loglog(curve.index, curve.conversion_ratio, **style, label=label)
            axes[1, column].loglog(curve.index, curve.ioffe_regel, **style)
        axes[0, column].set_title(f"{polarization} drive", fontsize=9, loc="left")
        axes[0, column].set_ylabel("converted / driven coherent amplitude at the wall")
        axes[1, column].axhline(IOFFE_REGEL_THRESHOLD, color="k", ls=":", lw=0.8)
        axes[1, column].set_ylabel(r"Ioffe-Regel ratio $k / \alpha$ (coherent)")
        axes[1, column].set_xlabel(r"$\hat\omega / \hat\omega_c$")
        for ax in axes[:, column]:
            ax.axvline(1, color="k", ls="--", lw=0.7)
    if not runs.empty:
        axes[0, 0].legend(fontsize=6, frameon=False)
    return fig
