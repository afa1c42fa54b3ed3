"""The damped-modes figures: Fig. 3(a) and Fig. 4 (from the modes cube), Fig. 3(b-e) (pictures)."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.collections import EllipseCollection
from matplotlib.colors import LogNorm
from matplotlib.lines import Line2D

from jns.analysis.mode_scaling import UNDERDAMPED_OMEGA
from jns.figures import plt
from jns.laws import omega_c

MARKERS = ["s", "o", ".", "*", "^", "v"]
# Fig. 3(b-e): (label, packing: the highest or lowest P_hat, choose_mode's kind)
PICTURES = (
    ("b", "high", "lowest", "plane-wave-like"),
    ("c", "low", "transition", "near the transition"),
    ("d", "low", "scattering", "scattering"),
    ("e", "low", "lowest", "plane-wave-like"),
)


def _selection(cube: xr.Dataset, **values) -> xr.Dataset:
    mask = np.ones(cube.sizes["mode"], dtype=bool)
    for name, value in values.items():
        mask &= np.isclose(cube[name].values, value)
    return cube.isel(mode=mask)


def _underdamped(sel: xr.Dataset):
    keep = sel.omega_hat.values > 0
    return sel.omega_hat.values[keep], sel.beta_hat.values[keep]


def spectrum_figure(cube: xr.Dataset, gamma_hat: float, pressures: list[float], picture: dict | None = None):
    """Fig. 3(a): beta_hat / gamma_hat against omega_hat, log-log, at the highest and lowest
    P_hat (``pressures``, as the paper: two pressures, the contrast of a plane-wave branch and a
    scattering plateau; every P_hat is Fig. 4), one colour per P_hat, one marker per N; dashed
    verticals at omega_c = P_hat^(1/2); the slope-2 guide under the plane-wave branch. Given
    ``picture`` (the N and seed of the pictured runs), the modes drawn in Fig. 3(b-e) are
    labelled (PICTURES, chosen as the pictures choose them)."""
    fig, ax = plt.subplots(figsize=(6, 4.4), layout="constrained")
    colours = dict(
        zip(pressures, plt.cm.coolwarm(np.linspace(1, 0, len(pressures))) if len(pressures) > 1 else ["C3"])
    )
    sizes = sorted(set(int(n) for n in cube.N.values))
    lowest = []  # (omega, beta / gamma) of the lowest mode of each N at the highest P_hat
    for p_hat, colour in colours.items():
        for marker, n in zip(MARKERS, sizes):
            omega, beta = _underdamped(_selection(cube, P_hat=p_hat, gamma_hat=gamma_hat, N=n))
            if len(omega) and p_hat == pressures[0]:
                lowest.append((omega.min(), beta[np.argmin(omega)] / gamma_hat))
            if len(omega):
                ax.loglog(
                    omega,
                    beta / gamma_hat,
                    marker,
                    ms=3,
                    color=colour,
                    mfc="none" if marker == "o" else colour,
                    ls="none",
                    label=f"$\\hat P$ = {p_hat:g}, N = {n}",
                    rasterized=True,
                )
        ax.axvline(omega_c(p_hat), color=colour, ls="--", lw=0.8)
    if lowest:
        omega_0, ratio_0 = min(lowest)
        omega_ref = np.array([omega_0, 10 * omega_0])
        ax.loglog(omega_ref, ratio_0 / 3 * (omega_ref / omega_0) ** 2, "k-", lw=0.8, label="slope 2")
    if picture is not None:
        _label_pictured(ax, cube, gamma_hat, dict(zip(("high", "low"), pressures)), picture)
    ax.set_xlabel(r"$\hat\omega_i$")
    ax.set_ylabel(r"$\hat\beta_i / \hat\gamma$")
    ax.set_title(
        rf"damped modes, $\hat\gamma$ = {gamma_hat:g} (dashed: $\hat\omega_c = \hat P^{{1/2}}$)", fontsize=9
    )
    ax.legend(fontsize=7, frameon=False, loc="lower right")
    return fig


def _label_pictured(ax, cube: xr.Dataset, gamma_hat: float, pressures: dict, picture: dict) -> None:
    """Ring and letter the modes of Fig. 3(b-e) on Fig. 3(a)."""
    for letter, which, kind, _ in PICTURES:
        p_hat = pressures[which]
        run = _selection(cube, P_hat=p_hat, gamma_hat=gamma_hat, N=picture["N"], seed=picture["seed"])
        if not run.sizes["mode"]:
            continue
        index = choose_mode(run, kind, p_hat)
        omega, beta = float(run.omega_hat[index]), float(run.beta_hat[index]) / gamma_hat
        ax.plot(omega, beta, "o", ms=9, mfc="none", mec="k", mew=0.8)
        below = letter == "c"  # (c) and (e) sit close together at low P_hat
        ax.annotate(
            f"({letter})",
            (omega, beta),
            xytext=(8, -8) if below else (-6, 6),
            textcoords="offset points",
            ha="left" if below else "right",
            va="top" if below else "bottom",
            fontsize=8,
            bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8),
        )


def gamma_panels_figure(cube: xr.Dataset):
    """Fig. 4: one column per gamma_hat (every P_hat of the cube in each); top beta/gamma
    against omega, bottom against omega / omega_c, on the same axes along a row; colour P_hat
    (blue low, red high, the colour bar), marker N (the legend)."""
    gammas = sorted(set(float(g) for g in cube.gamma_hat.values))
    pressures = sorted(set(float(p) for p in cube.P_hat.values))
    sizes = sorted(set(int(n) for n in cube.N.values))
    norm = LogNorm(min(pressures), max(pressures)) if len(pressures) > 1 else None
    fig, axes = plt.subplots(
        2,
        len(gammas),
        figsize=(3.2 * len(gammas), 6.4),
        squeeze=False,
        sharex="row",
        sharey="row",
        layout="constrained",
    )
    for column, gamma_hat in enumerate(gammas):
        for p_hat in pressures:
            colour = plt.cm.coolwarm(norm(p_hat)) if norm else "C3"
            for marker, n in zip(MARKERS[1:], sizes):
                omega, beta = _underdamped(_selection(cube, P_hat=p_hat, gamma_hat=gamma_hat, N=n))
                for row, x in ((0, omega), (1, omega / omega_c(p_hat))):
                    axes[row, column].loglog(
                        x,
                        beta / gamma_hat,
                        marker,
                        ms=2,
                        color=colour,
                        ls="none",
                        mfc="none" if marker == "o" else colour,
                        alpha=0.7,
                        rasterized=True,
                    )
        axes[0, column].set_title(rf"$\hat\gamma$ = {gamma_hat:g}")
        axes[0, column].set_xlabel(r"$\hat\omega_i$")
        axes[1, column].set_xlabel(r"$\hat\omega_i / \hat P^{1/2}$")
        axes[1, column].axvline(1.0, color="k", ls="--", lw=0.8)
    axes[0, 0].set_ylabel(r"$\hat\beta_i / \hat\gamma$")
    axes[1, 0].set_ylabel(r"$\hat\beta_i / \hat\gamma$")
    if norm:
        mappable = plt.cm.ScalarMappable(norm=norm, cmap="coolwarm")
        fig.colorbar(mappable, ax=axes, label=r"$\hat P$", shrink=0.6)
    handles = [
        Line2D([], [], marker=m, color="0.3", mfc="none" if m == "o" else "0.3", ls="none", label=f"N = {n}")
        for m, n in zip(MARKERS[1:], sizes)
    ]
    fig.legend(handles=handles, loc="outside upper center", ncol=len(handles), fontsize=8, frameon=False)
    return fig


def choose_mode(modes: xr.Dataset, kind: str, p_hat: float) -> int:
    """Index of a representative mode: ``lowest`` (plane-wave-like), ``transition`` (omega
    nearest omega_c) or ``scattering`` (omega nearest the geometric mean of omega_c and 1)."""
    omega = modes.omega_hat.values
    candidates = np.flatnonzero(omega > UNDERDAMPED_OMEGA)  # no zero or overdamped modes
    target = {"lowest": 0.0, "transition": omega_c(p_hat), "scattering": np.sqrt(omega_c(p_hat))}[kind]
    return int(candidates[np.argmin(np.abs(omega[candidates] - target))])


def mode_pictures_figure(panels: list[tuple[str, xr.Dataset, xr.Dataset, int]]):
    """Fig. 3(b-e): arrows of single modes on their packings. ``panels`` holds (label,
    packing dataset, modes dataset with vectors, mode index)."""
    fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 3.9), squeeze=False)
    for ax, (label, packing, modes, index) in zip(axes[0], panels):
        position = packing.position.values
        diameter = packing.diameter.values
        vector = modes.vector_real.values[index] + 1j * modes.vector_imag.values[index]
        phase = 0.5 * np.angle(np.sum(vector**2))  # the most real-looking representative of v e^{i phi}
        field = np.real(vector * np.exp(-1j * phase))
        ax.add_collection(
            EllipseCollection(
                diameter,
                diameter,
                0,
                units="xy",
                offsets=position,
                offset_transform=ax.transData,
                facecolors="none",
                edgecolors="0.7",
                linewidths=0.4,
            )
        )
        ax.quiver(
            position[:, 0],
            position[:, 1],
            field[:, 0],
            field[:, 1],
            color="C0",
            angles="xy",
            scale_units="xy",
            scale=np.abs(field).max() / 1.5,
            width=0.004,
        )
        box = packing.box.values
        ax.set_xlim(0, box[0])
        ax.set_ylim(0, box[1])
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        omega = float(modes.omega_hat[index])
        ax.set_title(
            f"{label}\nP = {modes.attrs['P_hat_target']:.3g}, N = {modes.attrs['N_particles']}, "
            rf"$\hat\omega$ = {omega:.3g}, PR = {float(modes.participation_ratio[index]):.2f}",
            fontsize=8,
        )
    return fig
