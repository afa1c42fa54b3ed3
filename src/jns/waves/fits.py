"""Attenuation and wavenumber from per-particle amplitudes and phases (the paper's Appendix B).

For a coherent wave u = A0 exp(-alpha x0) cos(omega t - k x0 + phi0), the DFT phases
(``jns.waves.dft``: u = A cos(omega t + phi)) fall as phi = phi0 - k x0, so alpha and k are minus
the slopes of least-squares lines through ln A and the unwrapped phase against x0; both
slopes are positive for a wave travelling and decaying towards +x. c = omega / k.

Quality filters, in the paper's order: (1) particles below the amplitude floor are dropped;
(2) only the first ``fit_fraction`` of the remaining x0 range is kept; (3) the phases are
re-sorted by x0, re-wrapped to [0, 2 pi) and unwrapped before the phase fit (slab by slab by
default, see :func:`unwrapped_phase`).
"""

from __future__ import annotations

import numpy as np

from jns.space import polarization_axis
from jns.waves.protocol import PROTOCOL, Protocol


def linear_fit(x: np.ndarray, y: np.ndarray, weight: np.ndarray | None = None) -> tuple[float, float, float]:
    """Least-squares slope, intercept and coefficient of determination R^2 of y against x,
    each point weighted by ``weight`` (inverse variances; default: all equal). The slope is
    NaN where all x are equal."""
    weight = np.ones_like(y) if weight is None else weight
    total_weight = np.sum(weight)
    x_mean, y_mean = np.sum(weight * x) / total_weight, np.sum(weight * y) / total_weight
    dx, dy = x - x_mean, y - y_mean
    spread = np.sum(weight * dx**2)
    slope = np.sum(weight * dx * dy) / spread if spread > 0 else np.nan
    residual = dy - slope * dx
    total = np.sum(weight * dy**2)
    r2 = 1.0 - np.sum(weight * residual**2) / total if total > 0 else 1.0
    return float(slope), float(y_mean - slope * x_mean), float(r2)


UNWRAP_MODES = ("slabs", "particles")
SLAB_WIDTH = 1.0  # d


def unwrapped_phase(
    x0: np.ndarray, phase: np.ndarray, amplitude: np.ndarray | None = None, mode: str = "slabs"
) -> tuple[np.ndarray, np.ndarray]:
    """Phases sorted by x0, wrapped to [0, 2 pi) and unwrapped along x0.

    ``particles``: ``np.unwrap`` from particle to particle, as Appendix B reads literally; a
    phase scatter between neighbours near pi (shear waves, the scattering regime) then adds
    spurious 2 pi jumps. ``slabs`` (default): the mean phasor A exp(i phi) of each slab of
    width SLAB_WIDTH in x0 is unwrapped from slab to slab, and each particle keeps its phase
    relative to its slab's, wrapped to (-pi, pi]: the same result where the scatter is small.
    """
    order = np.argsort(x0, kind="stable")
    x_sorted, phi = x0[order], np.mod(phase[order], 2 * np.pi)
    if mode == "particles":
        return x_sorted, np.unwrap(phi)
    weight = np.ones_like(phi) if amplitude is None else amplitude[order]
    slab = np.floor((x_sorted - x_sorted[0]) / SLAB_WIDTH).astype(np.int64)
    phasor = weight * np.exp(1j * phi)
    mean = np.bincount(slab, phasor.real) + 1j * np.bincount(slab, phasor.imag)
    occupied = np.bincount(slab) > 0
    slab_phase = np.zeros(mean.size)
    slab_phase[occupied] = np.unwrap(np.angle(mean[occupied]))
    return x_sorted, slab_phase[slab] + np.angle(phasor / mean[slab])


def fit_region(
    x0: np.ndarray, amplitude: np.ndarray, amplitude_floor: float, fit_fraction: float
) -> np.ndarray:
    """Mask of the particles kept by filters (1) and (2) (finite amplitudes above the floor,
    in the first ``fit_fraction`` of the surviving x0 range)."""
    keep = np.isfinite(amplitude) & (amplitude >= amplitude_floor)
    if keep.sum() < 2:
        return keep
    x_min, x_max = x0[keep].min(), x0[keep].max()
    return keep & (x0 <= x_min + fit_fraction * (x_max - x_min))


def fit_wave(
    x0,
    amplitude,
    phase,
    omega: float,
    amplitude_floor: float,
    fit_fraction: float,
    unwrap: str = "slabs",
) -> dict:
    """alpha_hat, k_hat, c_hat, r2_amplitude, r2_phase and the particle count of the fit.

    NaN results (with ``n_fit`` < 3) when too few particles survive the filters.
    """
    keep = fit_region(x0, amplitude, amplitude_floor, fit_fraction)
    nan = {"alpha_hat": np.nan, "k_hat": np.nan, "c_hat": np.nan, "r2_amplitude": np.nan, "r2_phase": np.nan}
    if keep.sum() < 3:
        return {**nan, "n_fit": int(keep.sum())}
    slope_a, _, r2_a = linear_fit(x0[keep], np.log(amplitude[keep]))
    slope_p, r2_p = phase_fit(x0[keep], phase[keep], amplitude[keep], unwrap)
    return {**wave_numbers(slope_a, slope_p, r2_a, r2_p, omega), "n_fit": int(keep.sum())}


def phase_fit(
    x0: np.ndarray, phase: np.ndarray, amplitude: np.ndarray, unwrap: str = "slabs"
) -> tuple[float, float]:
    """Slope and R^2 of the unwrapped phase (:func:`unwrapped_phase`) against x0, over the
    particles given (the fit region): minus k_hat."""
    x_sorted, phi = unwrapped_phase(x0, phase, amplitude, unwrap)
    slope, _, r2 = linear_fit(x_sorted, phi)
    return slope, r2


def wave_numbers(
    slope_amplitude: float, slope_phase: float, r2_amplitude: float, r2_phase: float, omega: float
) -> dict:
    """alpha_hat, k_hat, c_hat = omega / k_hat and both R^2 of a wave A exp(-alpha x) cos(omega t - k x)
    from the slopes of its straight-line fits of ln A and of the phase against x."""
    k_hat = -slope_phase
    return {
        "alpha_hat": -slope_amplitude,
        "k_hat": k_hat,
        "c_hat": omega / k_hat if k_hat != 0 else np.nan,
        "r2_amplitude": r2_amplitude,
        "r2_phase": r2_phase,
    }


def transverse_ratio(polarized: np.ndarray, other: np.ndarray, keep: np.ndarray) -> float:
    """rms amplitude across the drive over that along it, in the fit region: ``other`` (N,) the
    one component across it (2D), or (N, dim - 1) all of them (the rms of their length)."""
    if not keep.any():
        return np.nan
    across = np.sum(other[keep].reshape(int(keep.sum()), -1) ** 2, axis=1)
    return float(np.sqrt(np.mean(across) / np.mean(polarized[keep] ** 2)))


def measure(
    x0: np.ndarray,
    amplitude: np.ndarray,
    phase: np.ndarray,
    polarization: str,
    omega_hat: float,
    drive: float,
    usable: np.ndarray | None = None,
    unwrap: str = "slabs",
    protocol: Protocol = PROTOCOL,
) -> tuple[dict, np.ndarray]:
    """The fits of Appendix B on the drive's component (``amplitude`` and ``phase`` (N, dim);
    ``polarization`` a name or an axis: :func:`jns.space.polarization_axis`; the protocol's floor
    and fit fraction), and the transverse ratio; (results, fit-region mask). ``usable`` (e.g.
    n_cycles >= n_min) preselects the particles."""
    along = polarization_axis(polarization, amplitude.shape[1])
    usable = np.ones(len(x0), bool) if usable is None else usable
    polarized = np.where(usable, amplitude[:, along], np.nan)
    fit = fit_wave(
        x0,
        polarized,
        phase[:, along],
        omega_hat,
        amplitude_floor=protocol.floor * drive,
        fit_fraction=protocol.fit_fraction,
        unwrap=unwrap,
    )
    keep = fit_region(x0, polarized, protocol.floor * drive, protocol.fit_fraction)
    across = np.delete(amplitude, along, axis=1)  # every component across the drive
    fit["transverse_ratio"] = transverse_ratio(amplitude[:, along], across, keep)
    # the paper's phase coherence (Figs. 7-8): R^2 of the phases unwrapped particle by particle
    fit["r2_phase_particles"] = (
        phase_fit(x0[keep], phase[keep, along], polarized[keep], "particles")[1]
        if keep.sum() >= 3
        else np.nan
    )
    return fit, keep


def measured_k(
    x0: np.ndarray,
    amplitude: np.ndarray,
    phase: np.ndarray,
    keep: np.ndarray,
    polarization: str,
    unwrap: str = "slabs",
) -> float:
    """The k_hat of :func:`measure` alone, over its fit region ``keep`` (NaN with fewer than 3
    particles): the fit of other phases with the same amplitudes."""
    if keep.sum() < 3:
        return np.nan
    along = polarization_axis(polarization, amplitude.shape[1])
    return -phase_fit(x0[keep], phase[keep, along], amplitude[keep, along], unwrap)[0]
