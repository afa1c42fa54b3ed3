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
    first copy (that fit measures a tiling of period L_tile, not the untiled packing; a packing
    made of copies of a block along x repeats at the block's length: :func:`run_period`)."""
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


def run_period(attrs: dict) -> float:
    """The length along x after which a run's channel repeats: its packing's ``x_period`` (a
    packing made of copies of one block along x, e.g. the authors' long channels), else its tile
    length (older files record none)."""
    return float(attrs.get("x_period", attrs["tile_length"]))


def past_first_copy(attrs: dict, method: str = "paper") -> bool:
    """Whether a run on a long packing (aspect > 1) has the fit region of ``method`` past the
    first copy of what its channel repeats (:func:`run_period`): the packing, tiled to reach the
    channel's length, or the block a packing is made of (a cut channel longer than it)."""
    end = float(attrs.get(METHOD_END[method], np.nan))
    if not float(attrs.get("aspect", 1.0)) > 1:
        return False
    period = run_period(attrs)
    repeated = int(attrs.get("tiles", 1)) > 1 or period < float(attrs["tile_length"])
    return bool(repeated and end > period)


def bragg_index(k_hat: float, period: float, copies: float) -> float:
    """k_hat L / pi, L the channel's ``period`` along x: a whole number m >= 1 is the m-th Bragg
    condition of the repetition; NaN for a channel of at most one ``copies`` of its period (a
    single tile, or a cut long packing with no period along x)."""
    return float(k_hat * period / math.pi) if np.isfinite(k_hat) and copies > 1 else np.nan


def near_bragg(index: float, band: float = BRAGG_BAND) -> bool:
    """Whether k L_tile / pi lies within ``band`` of a Bragg condition m >= 1."""
    return bool(np.isfinite(index) and index > 1 - band and abs(index - round(index)) < band)
