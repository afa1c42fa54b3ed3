"""Spectral line widths: the damped network's response to plane-wave forces (pure).

A periodic packing driven by the force F exp(-i omega t) e_k, e_k the plane wave
p exp(i k . r_j) / sqrt(N) of polarization p (along k: longitudinal, ``compression``; across
k: transverse, ``shear``, and in 3D a second transverse one: :func:`displacement_axis`),
responds with u = (K' - omega^2 - i omega gamma_hat Gamma')^(-1) e_k. Its spectrum

    S(k, omega) = Im[e_k^H (K' - omega^2 - i omega gamma_hat Gamma')^(-1) e_k] >= 0

is the imaginary part of the dynamic susceptibility, the (current correlation) line shape of
glass physics: for a crystal, where e_k is an exact eigenvector of K' and Gamma', it is exactly
the damped-oscillator line

    S = a Im[1 / (Omega^2 - omega^2 - 2 i beta omega)] = a 2 beta omega / ((Omega^2 - omega^2)^2 + 4 beta^2 omega^2),

with Omega^2 the branch's K'(k) and 2 beta = gamma_hat Gamma'(k). For a disordered packing
:func:`fit_line` fits that form to the main peak of each k, giving ``omega_spectral`` (Omega)
and ``beta_spectral`` (beta, the peak's half width: the amplitude decay rate in time). With
the group velocity v_g = d Omega / d k, ``alpha_spectral`` = beta / v_g is the spatial
attenuation rate of a wave packet, the spectral counterpart of the driven channel's alpha.

A disordered packing spreads e_k over the modes within its line; at small gamma_hat they are
further apart than their widths and S is a comb of resolved modes. The broadening epsilon
(omega^2 -> omega^2 (1 + 2 i epsilon) in the response) widens every mode by epsilon omega, so
the comb merges into its line, and the fitted form includes it exactly:
a Im[1 / (Omega^2 - omega^2 - 2 i (beta + epsilon omega) omega)], beta the width above it.
:func:`damping_part` gives d beta / d gamma_hat of the line from dS / d gamma_hat and
dS / d epsilon of the same solves (docs/methods.md, "Spectral line widths").

Wavevectors are the allowed ones, k = 2 pi n / L, n = 1, 2, ..., along each axis of the box
separately (x, y and, in 3D, z: a crystal or a long box is not isotropic); one sparse
factorisation per omega serves every k, direction and polarization as right-hand sides.
Displacements are laid out as in :mod:`jns.space`, in 2D or 3D.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.sparse as sp

from jns.errors import JnsError
from jns.space import AXES, DIMENSIONS, polarization_axis

WINDOW_HALF_WIDTHS = 4.0  # the fit window around a peak, in units of its half width at half maximum
BROADENING = 0.03  # default epsilon: every mode's line widened by epsilon omega (above the grid's 1.7% steps)
BROADENING_MAX = 0.5
FREQUENCIES = 300  # the default frequency grid's size (default_omegas)
# waves shorter than a small disk (k d > 2 pi) see single disks, not a medium; the k grid grows
# as k_max L (k_max = 1e6 asked for 6 GB)
K_MAX = 2 * math.pi
# below sqrt(machine epsilon) omega_top, omega^2 is lost in the round-off of K' - omega^2
OMEGA_MIN_FRACTION = 1e-7


def directions(dim: int) -> tuple[str, ...]:
    """The names of the box's axes, the directions of the wavevectors: x, y[, z]."""
    return tuple(AXES[:dim])


def check_spectrum_dimension(dim: int) -> None:
    """Refuse a spectrum of a packing in neither 2 nor 3 dimensions."""
    if dim not in DIMENSIONS:
        raise JnsError(f"spectra are measured for 2D and 3D packings, got a packing in {dim} dimensions")


def wavevector_counts(box, k_max: float) -> list[int]:
    """How many allowed k = 2 pi n / L_d (n >= 1) lie up to ``k_max``, for each direction d."""
    return [int(math.floor(k_max * side / (2 * math.pi) + 1e-12)) for side in box]


def _square(box) -> bool:
    """Every side of the box equal (a square, a cube)."""
    return float(np.ptp(box)) <= 1e-9 * max(box)


def spectrum_size(box, k_max: float) -> tuple[int, int]:
    """(wavevectors, fitted lines) of a spectrum: the k of every direction, and their average's
    lines too where the box is square (:func:`measure_spectrum`)."""
    counts = wavevector_counts(box, k_max)
    return sum(counts), sum(counts) + (max(counts) if _square(box) else 0)


def check_spectrum_size(
    n_particles: int, box, k_max: float, frequencies: int, memory=None, polarizations: int = 1
) -> float:
    """Refuse a spectrum without a wavevector below ``k_max`` in ``box``, or one (of
    ``polarizations`` sharing its factorisations) that would not fit in half of ``memory``
    bytes (default: this machine's); its estimated seconds (jns.plan.spectrum_cost), before
    anything is allocated."""
    from jns.plan import spectrum_cost
    from jns.waves.limits import machine_memory

    dim = len(box)
    check_spectrum_dimension(dim)
    wavevectors, lines = spectrum_size(box, k_max)
    if wavevectors < 1:
        raise JnsError(f"no wavevector fits in the box below k_max {k_max:g}: raise it above 2 pi / L")
    wavevectors, lines = wavevectors * polarizations, lines * polarizations
    seconds, needed = spectrum_cost(n_particles, wavevectors, lines, frequencies, dim)
    where = "this machine's memory" if memory is None else f"{memory / 2**30:.0f} GiB of memory"
    limit = 0.5 * (machine_memory() if memory is None else memory)
    if not needed <= limit:
        raise JnsError(
            f"the spectrum of {wavevectors} wavevectors at {frequencies} frequencies would need about "
            f"{needed / 2**30:.3g} GiB, more than half of {where}: lower k_max or the frequencies"
        )
    return seconds


def check_frequencies(omegas, omega_top: float) -> None:
    """Refuse a frequency at or above the network's highest, ``omega_top`` (no mode there), or
    too low to tell omega^2 from the round-off of K'."""
    low = OMEGA_MIN_FRACTION * omega_top
    bad = [w for w in omegas if not low <= w < omega_top]
    if bad:
        raise JnsError(
            f"--omega {bad[0]:g} is outside [{low:.3g}, {omega_top:.4g}): the network's highest "
            "frequency bounds the spectrum, round-off the lowest"
        )


def wavevectors(box: np.ndarray, k_max: float) -> dict[str, np.ndarray]:
    """The allowed k = 2 pi n / L_d (n >= 1) up to ``k_max``, for each direction d."""
    counts = wavevector_counts(box, k_max)
    return {d: 2 * np.pi * np.arange(1, counts[a] + 1) / box[a] for a, d in enumerate(directions(len(box)))}


def plane_waves(position: np.ndarray, k: np.ndarray, direction: str, polarization) -> np.ndarray:
    """Unit plane waves e_k (dim N, len(k)) of particles at ``position`` (N, dim) along
    ``direction``, polarized along :func:`displacement_axis`, in the dof = dim i + axis layout
    of :mod:`jns.space`."""
    dim = position.shape[1]
    axis = AXES.index(direction)
    along = displacement_axis(axis, polarization, dim)
    phase = np.exp(1j * np.outer(position[:, axis], k)) / math.sqrt(len(position))
    waves = np.zeros((dim * len(position), len(k)), complex)
    waves[along::dim] = phase
    return waves


def displacement_axis(direction: int, polarization, dim: int) -> int:
    """The axis a plane wave along axis ``direction`` is polarized along: ``polarization`` names
    it as for k along x (:func:`jns.space.polarization_axis`: compression 0, shear 1, the second
    shear of 3D 2), and it turns with k, cyclically: shear is the axis after k's (in 2D the
    other one), 2 the one after that (k along x, y, z: shear along y, z, x; 2 along z, x, y)."""
    return (direction + polarization_axis(polarization, dim)) % dim


def response(
    stiffness: sp.spmatrix,
    damping: sp.spmatrix,
    gamma_hat: float,
    omegas: np.ndarray,
    forces: np.ndarray,
    progress: Callable[[str], None] | None = None,
    broadening: float = 0.0,
) -> np.ndarray:
    """(3, len(omegas), columns of ``forces``): S = Im[f^H A^(-1) f] of every force column f,
    A = K' - omega^2 (1 + 2 i epsilon) - i omega gamma_hat Gamma' (epsilon = ``broadening``),
    and its derivatives dS / d gamma_hat = omega Re[y^T Gamma' x] and dS / d epsilon =
    2 omega^2 Re[y^T x], x = A^(-1) f, y = A^(-1) conj(f) (A is complex symmetric, so
    f^H A^(-1) = y^T); one factorisation per omega."""
    from jns.waves.frequency import factorise

    identity = sp.identity(stiffness.shape[0], format="csr")
    columns = forces.shape[1]
    both = np.ascontiguousarray(np.hstack([forces, forces.conj()]))
    out = np.empty((3, len(omegas), columns))
    for row, omega in enumerate(omegas):
        dynamic = stiffness - omega**2 * (1 + 2j * broadening) * identity - 1j * omega * gamma_hat * damping
        solved = factorise(dynamic).solve(both)
        x, y = solved[:, :columns], solved[:, columns:]
        out[0, row] = np.einsum("ij,ij->j", forces.conj(), x).imag
        out[1, row] = omega * np.einsum("ij,ij->j", y, damping @ x).real
        out[2, row] = 2 * omega**2 * np.einsum("ij,ij->j", y, x).real
        if progress and (row + 1) % max(1, len(omegas) // 10) == 0:
            progress(f"spectrum: {100 * (row + 1) / len(omegas):.0f}% of {len(omegas)} frequencies")
    return out


def oscillator_line(
    omega: np.ndarray, amplitude: float, omega_0: float, beta: float, broadening: float = 0.0
) -> np.ndarray:
    """a Im[1 / (Omega^2 - omega^2 - 2 i (beta + epsilon omega) omega)], epsilon = ``broadening``."""
    width = beta + broadening * omega
    return amplitude * 2 * width * omega / ((omega_0**2 - omega**2) ** 2 + 4 * width**2 * omega**2)


@dataclass(frozen=True)
class Line:
    omega: float  # Omega
    beta: float  # the half width above the broadening
    amplitude: float
    r2: float  # of the fit, in its window
    resolved: bool  # the whole half width spans at least one step of the frequency grid
    damping: float = np.nan  # d beta / d gamma_hat of the modes in the line (damping_part)


NO_LINE = Line(np.nan, np.nan, np.nan, np.nan, False)


def line_window(omegas: np.ndarray, spectrum: np.ndarray) -> tuple[int, float, np.ndarray]:
    """The main peak of ``spectrum``: its index, its half width at half maximum (at least half
    a grid step) and the fit window, WINDOW_HALF_WIDTHS of them on either side."""
    finite = np.isfinite(spectrum)
    peak = int(np.nanargmax(spectrum))
    half = spectrum > spectrum[peak] / 2
    low, high = peak, peak
    while low > 0 and half[low - 1]:
        low -= 1
    while high < len(spectrum) - 1 and half[high + 1]:
        high += 1
    step = np.diff(omegas)
    resolution = float(step[min(peak, len(step) - 1)])
    half_width = max(0.5 * (omegas[high] - omegas[low]), 0.5 * resolution)
    window = np.abs(omegas - omegas[peak]) <= WINDOW_HALF_WIDTHS * max(half_width, resolution)
    window &= finite
    if window.sum() < 4:
        window = finite & (np.abs(np.arange(len(omegas)) - peak) <= 3)
    return peak, half_width, window


def fit_line(omegas: np.ndarray, spectrum: np.ndarray, broadening: float = 0.0) -> Line:
    """The damped-oscillator line (:func:`oscillator_line`, its known ``broadening`` included)
    fitted to the main peak of ``spectrum`` (sampled at increasing ``omegas``) in its
    :func:`line_window`. ``beta`` is the width above the broadening: beta + epsilon Omega, the
    whole half width at the centre, is fitted (> 0)."""
    if np.isfinite(spectrum).sum() < 4 or np.nanmax(spectrum) <= 0:
        return NO_LINE
    peak, half_width, window = line_window(omegas, spectrum)
    x, y = omegas[window], spectrum[window]
    start = np.log([spectrum[peak] * 2 * half_width * omegas[peak], omegas[peak], half_width])
    scale = spectrum[peak]

    def residual(log_params):
        amplitude, omega_0, whole = np.exp(log_params)
        return (oscillator_line(x, amplitude, omega_0, whole - broadening * omega_0, broadening) - y) / scale

    from scipy.optimize import least_squares  # here: every jns command imports this module's defaults

    try:
        fitted = least_squares(residual, start, method="lm", xtol=1e-14, ftol=1e-14, max_nfev=2000)
    except (ValueError, FloatingPointError):
        return NO_LINE
    amplitude, omega_0, whole = np.exp(fitted.x)
    beta = whole - broadening * omega_0
    # a centre outside the window is extrapolated, not measured (an overdamped response, or one
    # rising to the grid's edge: Omega came out at 1e39 at gamma_hat 1), and no line is narrower
    # than the broadening every mode has: neither is a line
    if not (x[0] <= omega_0 <= x[-1] and beta >= -1e-6 * whole):
        return NO_LINE
    total = np.sum((y - y.mean()) ** 2)
    r2 = float(1 - np.sum((fitted.fun * scale) ** 2) / total) if total > 0 else np.nan
    step = np.diff(omegas)[min(peak, len(omegas) - 2)]
    return Line(float(omega_0), max(float(beta), 0.0), float(amplitude), r2, bool(whole >= 0.5 * step))


def damping_part(
    omegas: np.ndarray, spectrum: np.ndarray, d_gamma: np.ndarray, d_broadening: np.ndarray
) -> float:
    """D = d beta / d gamma_hat of the line: the least-squares D of dS / d gamma_hat =
    D (dS / d epsilon) / omega over the line's window (an integral in omega).

    The broadening widens every mode m of the line by epsilon omega and the damping by
    gamma_hat b_m (b_m its damping rate per unit gamma_hat), so D is the mean b_m of the modes
    in the line, weighted by their share of its response: exact for a crystal (D = Gamma'(k) / 2)
    and for normal-only dashpots wherever the line's modes share one b_m = omega_0^2 / 2, with
    no fit of the line's shape (a comb of resolved modes or a smooth line alike)."""
    if np.isfinite(spectrum).sum() < 4 or np.nanmax(spectrum) <= 0:
        return np.nan
    _, _, window = line_window(omegas, spectrum)
    basis = d_broadening[window] / omegas[window]
    step = np.gradient(omegas)[window]  # an integral over omega, not a sum over a log grid
    norm = np.sum(step * basis**2)
    return float(np.sum(step * d_gamma[window] * basis) / norm) if norm > 0 else np.nan


def group_velocity(k: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """d Omega / d k by finite differences over the allowed k (NaN with fewer than two)."""
    if len(k) < 2:
        return np.full(len(k), np.nan)
    return np.gradient(omega, k)


def default_omegas(k: np.ndarray, omega_top: float, count: int = FREQUENCIES) -> np.ndarray:
    """``count`` frequencies, evenly spaced in log, from 0.05 k_min (below the slowest shear
    waves of these networks, c ~ 0.1 at P_hat = 0.001) to 1.5 k_max, capped below the network's
    highest frequency ``omega_top``."""
    if len(k) == 0:
        raise JnsError("no wavevector fits in the box below --k-max: raise it above 2 pi / L")
    return np.geomspace(0.05 * k.min(), min(1.5 * k.max(), 0.999 * omega_top), count)


@dataclass
class Spectrum:
    """S(direction, n, omega) with its fitted lines; direction ``average`` (every axis averaged)
    where the box is square or cubic, since a jammed packing is statistically isotropic.
    ``displacement``: the axis of e_k's displacement by direction (:func:`displacement_axis`),
    the average's the axes it averages."""

    directions: list[str]
    k: np.ndarray  # (direction, n); NaN where a direction has fewer allowed k
    omegas: np.ndarray
    spectrum: np.ndarray  # (direction, n, omega)
    lines: list[list[Line]]
    broadening: float = 0.0
    displacement: list[str] = field(default_factory=list)

    def table(self, name: str) -> np.ndarray:
        """A Line attribute as a (direction, n) array (NaN where there is no k)."""
        out = np.full(self.k.shape, np.nan)
        for d, lines in enumerate(self.lines):
            out[d, : len(lines)] = [float(getattr(line, name)) for line in lines]
        return out

    @property
    def group_velocity(self) -> np.ndarray:
        out = np.full(self.k.shape, np.nan)
        omega = self.table("omega")
        for d in range(len(self.directions)):
            valid = np.isfinite(self.k[d])
            out[d, valid] = group_velocity(self.k[d, valid], omega[d, valid])
        return out

    @property
    def alpha(self) -> np.ndarray:
        """beta_spectral / v_g (NaN where v_g is not positive)."""
        v = self.group_velocity
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(v > 0, self.table("beta") / v, np.nan)


def measure_spectrum(
    stiffness: sp.spmatrix,
    damping: sp.spmatrix,
    position: np.ndarray,
    box: np.ndarray,
    gamma_hat: float,
    polarization,
    k_max: float,
    omegas: np.ndarray | None = None,
    omega_top: float = np.inf,
    progress: Callable[[str], None] | None = None,
    broadening: float = BROADENING,
) -> Spectrum:
    """The spectrum of every allowed k up to ``k_max`` along each axis, and its fitted lines
    (``omegas`` default: :func:`default_omegas`), every mode widened by ``broadening``."""
    return measure_spectra(
        stiffness,
        damping,
        position,
        box,
        gamma_hat,
        [polarization],
        k_max,
        omegas,
        omega_top,
        progress,
        broadening,
    )[polarization]


def measure_spectra(
    stiffness: sp.spmatrix,
    damping: sp.spmatrix,
    position: np.ndarray,
    box: np.ndarray,
    gamma_hat: float,
    polarizations: list,
    k_max: float,
    omegas: np.ndarray | None = None,
    omega_top: float = np.inf,
    progress: Callable[[str], None] | None = None,
    broadening: float = BROADENING,
) -> dict[str, Spectrum]:
    """:func:`measure_spectrum` of each of ``polarizations`` (names or axes: :func:`plane_waves`),
    from one factorisation per frequency."""
    dim = position.shape[1]
    check_spectrum_dimension(dim)
    for polarization in polarizations:
        polarization_axis(polarization, dim)
    ks = wavevectors(box, k_max)
    every = np.concatenate(list(ks.values()))
    omegas = default_omegas(every, omega_top) if omegas is None else np.sort(np.asarray(omegas, float))
    forces = np.concatenate(
        [plane_waves(position, ks[d], d, pol) for pol in polarizations for d in ks], axis=1
    )
    full = response(stiffness, damping, gamma_hat, omegas, forces, progress, broadening)
    columns = len(every)
    return {
        pol: _spectrum(ks, box, omegas, full[:, :, i * columns : (i + 1) * columns], broadening, pol)
        for i, pol in enumerate(polarizations)
    }


def _spectrum(
    ks: dict, box: np.ndarray, omegas: np.ndarray, full: np.ndarray, broadening: float, polarization
) -> Spectrum:
    """The :class:`Spectrum` of ``polarization``'s responses ``full`` (3, omegas, k along each
    direction of ``ks`` in turn)."""
    width = max(len(k) for k in ks.values())
    names = list(ks)
    displacement = [AXES[displacement_axis(d, polarization, len(names))] for d in range(len(names))]
    k = np.full((len(names), width), np.nan)
    parts = np.full((3, len(names), width, len(omegas)), np.nan)  # S, dS / d gamma_hat, dS / d epsilon
    start = 0
    for d, name in enumerate(names):
        count = len(ks[name])
        k[d, :count] = ks[name]
        parts[:, d, :count] = full[:, :, start : start + count].transpose(0, 2, 1)
        start += count
    if _square(box):  # the same k every way
        names.append("average")
        displacement.append("".join(displacement))
        k = np.vstack([k, k[:1]])
        parts = np.concatenate([parts, parts.mean(axis=1, keepdims=True)], axis=1)
    lines = [
        [
            replace(
                fit_line(omegas, parts[0, d, n], broadening), damping=damping_part(omegas, *parts[:, d, n])
            )
            for n in range(int(np.isfinite(k[d]).sum()))
        ]
        for d in range(len(names))
    ]
    return Spectrum(names, k, omegas, parts[0], lines, broadening, displacement)
