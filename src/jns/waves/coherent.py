"""The coherent and diffuse fields of a driven channel, and their fits (pure).

A channel is periodic across x (in y, and z in 3D), so the mean of the complex displacement
U = A exp(i phi) over a slab x0 in [s w, (s + 1) w) is its transverse k = 0 component: the
*coherent* field, the ensemble-mean wave of scattering theory. For a wave travelling along x
it is an exact polarization split: its x part is purely longitudinal and its y (and z) parts
purely transverse. The rest, U minus its slab mean, is the *diffuse* field, whose rms
measures the incoherent (multiply scattered) energy.

Per slab and component: the mean ``coherent`` (complex), the ``diffuse_rms``
sqrt(<|U - mean|^2>), and the particle count n; the mean's own statistical noise is
diffuse_rms / sqrt(n).

Fits (alpha, k minus the slopes of ln|mean| and of the unwrapped slab phase against x):

* **coherent**: the driven component's slab means over the region where they dominate:
  contiguous from the first slab past ``NEAR_WALL_OFFSET`` (the wall's own rough, evanescent
  near field), while the driven mean exceeds ``DOMINANCE`` times every other component's mean
  and ``NOISE_FACTOR`` times its own noise;
* **diffuse**: the driven component's diffuse rms, with the paper's two filters applied to
  slabs (past the offset, above the amplitude floor, the first ``fit_fraction`` of that range);
* **converted**: the coherent field of the other polarization (:func:`converted_axis`: the
  wave the rough wall converts the drive into): its decay and wavenumber over the longest
  contiguous run of slabs past the offset where it stands ``NOISE_FACTOR`` above its own
  noise, and ``conversion_ratio``, its fitted amplitude at the wall (x = 0) over the driven
  wave's.

The slab width is ``SLAB_WIDTH`` (3 d), halved until it is at most a quarter of the
wavelength, so that the phase turns by at most pi/2 from slab to slab (:func:`slab_width`);
widths so made are nested, so slab fields of different widths pool exactly
(:func:`pool_slabs`). The Ioffe-Regel ratio is k_hat / alpha_hat of the coherent wave: it
falls to ``IOFFE_REGEL_THRESHOLD`` = pi where the amplitude decay length 1/alpha is half a
wavelength.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from jns.waves.fits import linear_fit, wave_numbers

SLAB_WIDTH = 3.0  # d: the widest slab
SLABS_PER_WAVELENGTH = 4
NEAR_WALL_OFFSET = 3.0  # d: slabs starting closer to the wall are not fitted
DOMINANCE = 1.0  # the driven coherent amplitude over the other component's
NOISE_FACTOR = 3.0  # the coherent amplitude over its noise, diffuse_rms / sqrt(n)
MIN_SLABS = 3
IOFFE_REGEL_THRESHOLD = math.pi  # k / alpha: the decay length 1/alpha is half a wavelength


def slab_width(k_hat: float, widest: float = SLAB_WIDTH) -> float:
    """``widest`` halved until at most 1/SLABS_PER_WAVELENGTH of the wavelength 2 pi / k_hat
    (``widest`` for a non-positive or non-finite k_hat)."""
    if not (np.isfinite(k_hat) and k_hat > 0):
        return widest
    halvings = max(0, math.ceil(math.log2(widest * SLABS_PER_WAVELENGTH * k_hat / (2 * math.pi))))
    return widest / 2**halvings


@dataclass(frozen=True)
class Slabs:
    """Slab statistics of a complex field along x0: ``x`` (mean x0 of each slab's particles),
    ``count``, ``coherent`` (S, dim) complex means and ``diffuse_rms`` (S, dim); slab s covers
    x0 in [s width, (s + 1) width). Empty slabs have count 0 and NaN statistics."""

    width: float
    x: np.ndarray
    count: np.ndarray
    coherent: np.ndarray
    diffuse_rms: np.ndarray

    @property
    def noise(self) -> np.ndarray:
        """The statistical noise of each slab mean, diffuse_rms / sqrt(count) (NaN for slabs of
        fewer than 2 particles, which cannot estimate it)."""
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(self.count[:, None] >= 2, self.diffuse_rms / np.sqrt(self.count)[:, None], np.nan)

    @property
    def lower_edge(self) -> np.ndarray:
        return np.arange(len(self.count)) * self.width


def slab_fields(
    x0: np.ndarray, displacement: np.ndarray, width: float, usable: np.ndarray | None = None
) -> Slabs:
    """The coherent (slab-mean) and diffuse (rms of the remainder) fields of the complex
    displacements ``displacement`` (N, dim) in slabs of ``width`` along ``x0`` >= 0; only the
    ``usable`` particles (default: all with finite displacements) count."""
    finite = np.all(np.isfinite(displacement), axis=1)
    usable = finite if usable is None else usable & finite
    x, u = x0[usable], displacement[usable]
    slab = np.floor(x / width).astype(np.int64)
    n_slabs = int(slab.max()) + 1 if slab.size else 0
    count = np.bincount(slab, minlength=n_slabs)
    components = range(displacement.shape[1])
    return _moments(
        width,
        count,
        np.bincount(slab, x, minlength=n_slabs),
        np.stack([_complex_bincount(slab, u[:, c], n_slabs) for c in components], axis=1),
        np.stack([np.bincount(slab, np.abs(u[:, c]) ** 2, minlength=n_slabs) for c in components], axis=1),
    )


def _complex_bincount(index: np.ndarray, values: np.ndarray, size: int) -> np.ndarray:
    return np.bincount(index, values.real, minlength=size) + 1j * np.bincount(
        index, values.imag, minlength=size
    )


def _moments(
    width: float, count: np.ndarray, sum_x: np.ndarray, sum_u: np.ndarray, sum_u2: np.ndarray
) -> Slabs:
    """Slabs from per-slab sums of x0, U and |U|^2."""
    with np.errstate(invalid="ignore", divide="ignore"):
        n = np.where(count > 0, count, np.nan)
        mean = sum_u / n[:, None]
        variance = np.maximum(sum_u2 / n[:, None] - np.abs(mean) ** 2, 0.0)
        return Slabs(float(width), sum_x / n, count.astype(np.int64), mean, np.sqrt(variance))


def pool_slabs(fields: list[Slabs]) -> Slabs:
    """The slab fields of all particles of ``fields`` pooled (an ensemble over seeds: each
    slab's mean is the count-weighted mean), on the widest of their widths, over the slabs
    that every field reaches. Widths must be nested (from :func:`slab_width`)."""
    width = max(f.width for f in fields)
    sums = []
    for f in fields:
        ratio = width / f.width
        if abs(ratio - round(ratio)) > 1e-9:
            raise ValueError(f"slab widths {f.width} and {width} are not nested")
        group = np.arange(len(f.count)) // round(ratio)
        n = np.bincount(group, f.count)
        weight = np.nan_to_num(f.count)  # empty slabs carry NaN statistics and count 0
        sum_x = np.bincount(group, np.nan_to_num(f.x) * weight)
        components = range(f.coherent.shape[1])
        sum_u = np.stack(
            [_complex_bincount(group, np.nan_to_num(f.coherent[:, c]) * weight, len(n)) for c in components],
            axis=1,
        )
        second = np.nan_to_num(f.diffuse_rms**2 + np.abs(f.coherent) ** 2) * weight[:, None]
        sum_u2 = np.stack([np.bincount(group, second[:, c]) for c in components], axis=1)
        sums.append((n, sum_x, sum_u, sum_u2))
    common = min(len(s[0]) for s in sums)
    total = [sum(s[i][:common] for s in sums) for i in range(4)]
    return _moments(width, total[0].astype(np.int64), *total[1:])


def dominance_region(
    slabs: Slabs,
    along: int,
    offset: float = NEAR_WALL_OFFSET,
    dominance: float = DOMINANCE,
    noise_factor: float = NOISE_FACTOR,
    amplitude: np.ndarray | None = None,
) -> np.ndarray:
    """Mask of the slabs where component ``along``'s coherent field dominates: contiguous from
    the first occupied slab starting at or past ``offset``, while its amplitude (``amplitude``,
    default the measured one) exceeds ``dominance`` times every other component's and
    ``noise_factor`` times its own noise."""
    measured = np.abs(slabs.coherent)
    amplitude = measured[:, along] if amplitude is None else amplitude
    others = np.delete(measured, along, axis=1).max(axis=1)  # NaN where any is NaN (an empty slab)
    with np.errstate(invalid="ignore"):
        good = (amplitude > dominance * others) & (amplitude > noise_factor * slabs.noise[:, along])
    return _contiguous(good, slabs, offset)


def above_noise_region(
    slabs: Slabs, component: int, offset: float = NEAR_WALL_OFFSET, noise_factor: float = NOISE_FACTOR
) -> np.ndarray:
    """Mask of the longest run of occupied slabs past ``offset`` (empty slabs skipped; the
    first on a tie) where ``component``'s coherent amplitude exceeds ``noise_factor`` times
    its noise."""
    with np.errstate(invalid="ignore"):
        good = np.abs(slabs.coherent[:, component]) > noise_factor * slabs.noise[:, component]
    best, run = [], []
    for s in np.flatnonzero((slabs.count > 0) & (slabs.lower_edge >= offset - 1e-12)):
        run = [*run, s] if good[s] else []
        if len(run) > len(best):
            best = run
    mask = np.zeros(len(good), bool)
    mask[best] = True
    return mask


def _contiguous(good: np.ndarray, slabs: Slabs, offset: float) -> np.ndarray:
    """The run of ``good`` slabs that starts at the first occupied slab past ``offset``;
    empty slabs inside the run are skipped, not counted as breaks."""
    occupied = slabs.count > 0
    candidates = np.flatnonzero(occupied & (slabs.lower_edge >= offset - 1e-12))
    mask = np.zeros(len(good), bool)
    for s in candidates:
        if not good[s]:
            break
        mask[s] = True
    return mask


def floor_region(
    values: np.ndarray, slabs: Slabs, floor: float, fit_fraction: float, offset: float = NEAR_WALL_OFFSET
) -> np.ndarray:
    """The paper's filters on slabs: past ``offset``, ``values`` at or above ``floor``, and
    the first ``fit_fraction`` of the surviving x range."""
    with np.errstate(invalid="ignore"):
        keep = (
            (slabs.count > 0) & (slabs.lower_edge >= offset - 1e-12) & np.isfinite(values) & (values >= floor)
        )
    if keep.sum() < 2:
        return keep
    x_min, x_max = slabs.x[keep].min(), slabs.x[keep].max()
    return keep & (slabs.x <= x_min + fit_fraction * (x_max - x_min))


def fit_complex(x: np.ndarray, field: np.ndarray, omega: float, noise: np.ndarray | None = None) -> dict:
    """alpha_hat, k_hat, c_hat, both R^2 and the amplitude A0 at x = 0 of a complex wave field
    A0 exp(-alpha x) exp(-i k x) sampled at increasing ``x``; NaN when fewer than MIN_SLABS samples.

    With the samples' ``noise`` (the rms of their complex errors), |field|^2 is debiased to
    |field|^2 - noise^2 (noise adds to it on average), and each point is weighted by its
    inverse variance, 2 |field|^2 / noise^2 for ln|field| and for the phase alike."""
    if len(x) < MIN_SLABS:
        return {
            "alpha_hat": np.nan,
            "k_hat": np.nan,
            "c_hat": np.nan,
            "r2_amplitude": np.nan,
            "r2_phase": np.nan,
            "amplitude_0": np.nan,
        }
    amplitude = np.abs(field)
    weight = None
    if noise is not None and np.all(noise > 0):  # (an exact plane wave has no noise: equal weights)
        amplitude = np.sqrt(np.maximum(amplitude**2 - noise**2, 0.25 * amplitude**2))
        weight = 2 * amplitude**2 / noise**2
    slope_a, intercept_a, r2_a = linear_fit(x, np.log(amplitude), weight)
    slope_p, _, r2_p = linear_fit(x, np.unwrap(np.angle(field)), weight)
    return {**wave_numbers(slope_a, slope_p, r2_a, r2_p, omega), "amplitude_0": float(np.exp(intercept_a))}


def fit_decay(x: np.ndarray, values: np.ndarray) -> tuple[float, float]:
    """(alpha_hat, R^2) of values ~ exp(-alpha x); NaN when fewer than MIN_SLABS samples."""
    if len(x) < MIN_SLABS:
        return np.nan, np.nan
    slope, _, r2 = linear_fit(x, np.log(values))
    return -slope, r2


def _span(slabs: Slabs, mask: np.ndarray) -> tuple[float, float]:
    """The x0 range [start, end) of the slabs in ``mask`` (NaN if none)."""
    if not mask.any():
        return np.nan, np.nan
    edges = slabs.lower_edge[mask]
    return float(edges.min()), float(edges.max() + slabs.width)


def converted_axis(along: int) -> int:
    """The component of the wave a drive along ``along`` converts into, of the other
    polarization: x (longitudinal) for a transverse drive, y for a longitudinal one (in 2D the
    other component; in 3D z is y's twin across the channel)."""
    return 1 if along == 0 else 0


def measure_fields(slabs: Slabs, along: int, omega: float, floor: float, fit_fraction: float) -> dict:
    """Every fit of the coherent, diffuse and converted fields of a run driven along component
    ``along`` (``floor``: the paper's amplitude floor, for the diffuse fit), as run attributes."""
    other = converted_axis(along)
    region = dominance_region(slabs, along)
    coherent = fit_complex(slabs.x[region], slabs.coherent[region, along], omega, slabs.noise[region, along])
    if np.isfinite(coherent["alpha_hat"]):
        # again with the region judged on the fitted amplitude: judged on the measured one, the
        # region would end where a slab happens to fluctuate low, keeping the high ones (a bias)
        fitted = coherent["amplitude_0"] * np.exp(-coherent["alpha_hat"] * slabs.x)
        region = dominance_region(slabs, along, amplitude=fitted)
        coherent = fit_complex(
            slabs.x[region], slabs.coherent[region, along], omega, slabs.noise[region, along]
        )
    result = {f"{name}_coherent": value for name, value in coherent.items() if name != "amplitude_0"}
    result["n_slabs_coherent"] = int(region.sum())
    result["coherent_fit_start"], result["coherent_fit_end"] = _span(slabs, region)
    k, alpha = coherent["k_hat"], coherent["alpha_hat"]
    result["ioffe_regel"] = (
        float(k / alpha) if np.isfinite(k) and np.isfinite(alpha) and alpha > 0 else np.nan
    )

    diffuse_region = floor_region(slabs.diffuse_rms[:, along], slabs, floor, fit_fraction)
    alpha_d, r2_d = fit_decay(slabs.x[diffuse_region], slabs.diffuse_rms[diffuse_region, along])
    result.update(
        alpha_hat_diffuse=alpha_d, r2_amplitude_diffuse=r2_d, n_slabs_diffuse=int(diffuse_region.sum())
    )
    result["diffuse_fit_start"], result["diffuse_fit_end"] = _span(slabs, diffuse_region)

    converted_region = above_noise_region(slabs, other)
    converted = fit_complex(
        slabs.x[converted_region],
        slabs.coherent[converted_region, other],
        omega,
        slabs.noise[converted_region, other],
    )
    result.update(
        alpha_hat_converted=converted["alpha_hat"],
        k_hat_converted=converted["k_hat"],
        n_slabs_converted=int(converted_region.sum()),
        conversion_ratio=converted["amplitude_0"] / coherent["amplitude_0"],
    )
    return {
        name: float(value) if isinstance(value, float | np.floating) else value
        for name, value in result.items()
    }
