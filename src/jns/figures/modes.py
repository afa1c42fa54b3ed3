"""The damped-modes figures: Fig. 3(a) and Fig. 4 (from the modes cube), Fig. 3(b-e) (pictures)."""

from __future__ import annotations

import numpy as np
import xarray as xr
from matplotlib.collections import EllipseCollection
from matplotlib.colors import LogNorm

from jns.analysis.modes import UNDERDAMPED_OMEGA
from jns.figures import plt

MARKERS = ["s", "o", ".", "*", "^", "v"]


def _selection(cube: xr.Dataset, **values) -> xr.Dataset:
    mask = np.ones(cube.sizes["mode"], dtype=bool)
    for name, value in values.items():
        mask &= np.isclose(cube[name].values, value)
    return cube.isel(mode=mask)


def _underdamped(sel: xr.Dataset):
    keep = sel.omega_hat.values > 0
    return sel.omega_hat.values[keep], sel.beta_hat.values[keep]


def spectrum_figure(cube: xr.Dataset, gamma_hat: float, pressures: list[float]):
    """Fig. 3(a): beta_hat / gamma_hat against omega_hat, log-log, one colour per P_hat, one
    marker per N; dashed verticals at omega_c = P_hat^(1/2)."""
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    colours = plt.cm.coolwarm(np.linspace(1, 0, len(pressures))) if len(pressures) > 1 else ["C3"]
    sizes = sorted(set(int(n) for n in cube.N.values))
    for colour, p_hat in zip(colours, pressures):
        for marker, n in zip(MARKERS, sizes):
            omega, beta = _underdamped(_selection(cube, P_hat=p_hat, gamma_hat=gamma_hat, N=n))
            if len(omega):
                ax.loglog(
                    omega,
                    beta / gamma_hat,
                    marker,
                    ms=3,
                    color=colour,
                    mfc="none" if marker == "o" else colour,
                    ls="none",
                    label=f"P = {p_hat:g}, N = {n}",
                )
        ax.axvline(np.sqrt(p_hat), color=colour, ls="--", lw=0.8)
    omega_ref = np.array([1e-2, 1e-1])
    ax.loglog(omega_ref, 2 * omega_ref**2 / omega_ref[-1] ** 2 * 0.05, "k-", lw=0.8, label="slope 2")
    ax.set_xlabel(r"$\hat\omega_i$")
    ax.set_ylabel(r"$\hat\beta_i / \hat\gamma$")
    ax.set_title(
        rf"damped modes, $\hat\gamma$ = {gamma_hat:g} (dashed: $\hat\omega_c = \hat P^{{1/2}}$)", fontsize=9
    )
    ax.legend(fontsize=7, frameon=False)
    return fig


def gamma_panels_figure(cube: xr.Dataset):
    """Fig. 4: one column per gamma_hat; top beta/gamma against omega, bottom against
    omega / omega_c; colour P_hat (blue low, red high), marker N."""
    gammas = sorted(set(float(g) for g in cube.gamma_hat.values))
    pressures = sorted(set(float(p) for p in cube.P_hat.values))
    sizes = sorted(set(int(n) for n in cube.N.values))
    norm = LogNorm(min(pressures), max(pressures)) if len(pressures) > 1 else None
    fig, axes = plt.subplots(
        2, len(gammas), figsize=(3.2 * len(gammas), 6.4), squeeze=False, sharey="row", layout="constrained"
    )
    for column, gamma_hat in enumerate(gammas):
        for p_hat in pressures:
            colour = plt.cm.coolwarm(norm(p_hat)) if norm else "C3"
            for marker, n in zip(MARKERS[1:], sizes):
                omega, beta = _underdamped(_selection(cube, P_hat=p_hat, gamma_hat=gamma_hat, N=n))
                for row, x in ((0, omega), (1, omega / np.sqrt(p_hat))):
                    axes[row, column].loglog(
                        x,
                        beta / gamma_hat,
                        marker,
                        ms=2,
                        color=colour,
                        ls="none",
                        mfc="none" if marker == "o" else colour,
                        alpha=0.7,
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
    marker_note = ", ".join(f"{m} N = {n}" for m, n in zip(MARKERS[1:], sizes))
    fig.suptitle(f"damped modes over contact damping (markers: {marker_note})", fontsize=9)
    return fig


def choose_mode(modes: xr.Dataset, kind: str, p_hat: float) -> int:
    """Index of a representative mode: ``lowest`` (plane-wave-like), ``transition`` (omega
    nearest omega_c) or ``scattering`` (omega nearest the geometric mean of omega_c and 1)."""
    omega = modes.omega_hat.values
    candidates = np.flatnonzero(omega > UNDERDAMPED_OMEGA)  # no zero or overdamped modes
    target = {"lowest": 0.0, "transition": np.sqrt(p_hat), "scattering": p_hat**0.25}[kind]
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
