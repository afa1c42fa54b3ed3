"""Which runs and fits are usable: the fit methods, the quality filter of each, the Bragg flags."""

from __future__ import annotations

import math

import numpy as np

# Bragg reflection by the tiling: k L_tile / pi within this of a whole number m >= 1.
# From the frequency-domain scan of studies/bragg_band.py: near k L / pi = 1 the amplitude R^2
# falls to its minimum and alpha_hat stalls, and it dips again near 2.
BRAGG_BAND = 0.1


METHODS = ("paper", "coherent", "diffuse")
# per method: the attribute suffix of alpha_hat, k_hat, c_hat, r2_amplitude, r2_phase, and the
# count of what was fitted (particles, or slabs: jns.waves.coherent)
METHOD_SUFFIX = {"paper": "", "coherent": "_coherent", "diffuse": "_diffuse"}
METHOD_COUNT = {"paper": "n_fit", "coherent": "n_slabs_coherent", "diffuse": "n_slabs_diffuse"}
# and the far end of its fit region along the channel (d)
METHOD_END = {"paper": "fit_end", "coherent": "coherent_fit_end", "diffuse": "diffuse_fit_end"}


def run_filter(attrs: dict, method: str = "paper") -> str:
    """Why a run's alpha_hat, k_hat and c_hat by ``method`` are unusable ('' if usable): the
    fit failed (fewer than 3 particles or slabs in its region), the wavenumber is not positive
    (no wave travels away from the wall; the diffuse field has none), the run ended at its step
    limit before the wave arrived, the run has no such measurement (an older file), or the run
    is on a long packing tiled to reach the channel's length and the fit region reaches past its
    first copy (that fit measures a tiling of period L_tile, not the untiled packing)."""
    suffix, count = METHOD_SUFFIX[method], METHOD_COUNT[method]
    if count not in attrs:
        return "not measured"
    alpha, k = attrs.get(f"alpha_hat{suffix}", np.nan), attrs.get(f"k_hat{suffix}", np.nan)
    if attrs[count] < 3 or not (np.isfinite(alpha) and (method == "diffuse" or np.isfinite(k))):
        return "fit failed"
    if method != "diffuse" and k <= 0:
        return "k_hat <= 0"
    if attrs.get("arrival") == "step limit":
        return "step limit"
    if past_first_copy(attrs, method):
        return "past one copy"
    return ""


def past_first_copy(attrs: dict, method: str = "paper") -> bool:
    """Whether a run on a long packing (aspect > 1) tiled to reach the channel's length has the
    fit region of ``method`` past the first copy of the packing."""
    end = float(attrs.get(METHOD_END[method], np.nan))
    tiled_long = float(attrs.get("aspect", 1.0)) > 1 and int(attrs.get("tiles", 1)) > 1
    return bool(tiled_long and end > float(attrs["tile_length"]))


def bragg_index(k_hat: float, tile_length: float, tiles: int) -> float:
    """k_hat L_tile / pi: a whole number m >= 1 is the m-th Bragg condition of the tiling; NaN
    for a channel of one tile (a cut long packing), which has no period along x."""
    return float(k_hat * tile_length / math.pi) if np.isfinite(k_hat) and tiles > 1 else np.nan


def near_bragg(index: float, band: float = BRAGG_BAND) -> bool:
    """Whether k L_tile / pi lies within ``band`` of a Bragg condition m >= 1."""
    return bool(np.isfinite(index) and index > 1 - band and abs(index - round(index)) < band)
