"""The claims table: each quantitative claim of the paper beside what jns measured (pure).

Verdicts, one rule per kind of claim:

* a value (an exponent, a modulus): *reproduced* if the measurement is within 10% of the
  paper's value, or within 2 standard errors when those are under 12.5% of it; *inconclusive*
  if the standard error is larger and the value is within 2 standard errors + 25%; *partly*
  if within 25%; else *not reproduced*;
* a bound or an interval (e.g. 1/3 < a < 1): *reproduced* if it holds by more than 2 standard
  errors, *inconclusive* if 2 standard errors exceed half the interval and the value is within
  them of it, *partly* if it holds within them, else *not reproduced*;
* a change or spread claimed small: *reproduced* under a threshold given with the claim,
  *partly* under a second one;
* a measurement that could not be made (too few runs or modes): *not measured*.

The paper's statements are the only typed-in numbers; every measured value is computed here
from the cubes, the packing summary and :mod:`jns.physical`.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import xarray as xr

from jns import wave_analysis as wa
from jns.physical import Sediment, crossover_frequency
from jns.coherent import IOFFE_REGEL_THRESHOLD
from jns.scaling import ExponentFit, pooled_exponent
from jns.waves import METHODS

VALUE_TOLERANCES = (0.10, 0.25)


def value_verdict(measured: float, stderr: float, paper: float) -> str:
    if not np.isfinite(measured):
        return "not measured"
    off, scale = abs(measured - paper), abs(paper)
    if off <= VALUE_TOLERANCES[0] * scale:
        return "reproduced"
    imprecise = np.isfinite(stderr) and 2 * stderr > VALUE_TOLERANCES[1] * scale
    if imprecise and off <= 2 * stderr + VALUE_TOLERANCES[1] * scale:
        return "inconclusive"  # too uncertain to tell the paper's value from 25% away from it
    if np.isfinite(stderr) and off <= 2 * stderr:
        return "reproduced"
    return "partly" if off <= VALUE_TOLERANCES[1] * scale else "not reproduced"


def bound_verdict(measured: float, stderr: float, below: float) -> str:
    """For a claim measured < ``below``."""
    if not np.isfinite(measured):
        return "not measured"
    margin = 2 * stderr if np.isfinite(stderr) else 0.0
    if measured + margin < below:
        return "reproduced"
    return "partly" if measured < below else "not reproduced"


def smallness_verdict(measured: float, reproduced_below: float, partly_below: float) -> str:
    """For a claim that a change or spread is small: under ``reproduced_below`` reproduces it."""
    if not np.isfinite(measured):
        return "not measured"
    return "reproduced" if measured < reproduced_below else "partly" if measured < partly_below else "not reproduced"


def interval_verdict(measured: float, stderr: float, low: float, high: float) -> str:
    """For a claim low < measured < high."""
    if not np.isfinite(measured):
        return "not measured"
    margin = 2 * stderr if np.isfinite(stderr) else 0.0
    if low < measured - margin and measured + margin < high:
        return "reproduced"
    if margin > (high - low) / 2 and low - margin < measured < high + margin:
        return "inconclusive"  # the 2-sigma band is wider than the interval
    return "partly" if low < measured < high else "not reproduced"


def _row(claim: str, paper: str, measured: float, stderr: float, verdict: str, basis: str) -> dict:
    return {"claim": claim, "paper": paper, "measured": measured, "uncertainty": stderr, "verdict": verdict,
            "basis": basis}


def _fit_row(claim: str, paper: str, fit: ExponentFit, paper_value: float | None = None, below: float | None = None,
             basis: str = "", interval: tuple[float, float] | None = None) -> dict:
    if interval is not None:
        verdict = interval_verdict(fit.exponent, fit.stderr, *interval)
    elif paper_value is not None:
        verdict = value_verdict(fit.exponent, fit.stderr, paper_value)
    else:
        verdict = bound_verdict(fit.exponent, fit.stderr, below)
    return _row(claim, paper, fit.exponent, fit.stderr, verdict, f"{basis}; {fit.n_points} points, {fit.n_groups} groups")


# --- modes ---

def _underdamped(modes: xr.Dataset, gamma_hat: float) -> pd.DataFrame:
    sel = modes.isel(mode=np.isclose(modes.gamma_hat.values, gamma_hat) & (modes.omega_hat.values > 1e-6))
    table = pd.DataFrame({name: sel[name].values for name in ("omega_hat", "beta_hat", "P_hat", "N", "seed")})
    table["beta_over_gamma"] = table.beta_hat / gamma_hat
    table["omega_over_omega_c"] = table.omega_hat / np.sqrt(table.P_hat)
    return table


def mode_exponent(modes: xr.Dataset, band: str) -> ExponentFit:
    """The exponent of beta_hat / gamma_hat in omega_hat at the smallest gamma_hat, pooled over
    (P_hat, N, seed): ``band`` below omega_c, between omega_c and 1, or above 1."""
    table = _underdamped(modes, float(modes.gamma_hat.min()))
    masks = {"below": table.omega_over_omega_c < 1,
             "between": (table.omega_over_omega_c > 1) & (table.omega_hat < 1), "above": table.omega_hat > 1}
    sel = table[masks[band]]
    return pooled_exponent(sel.omega_hat, sel.beta_over_gamma, sel.groupby(["P_hat", "N", "seed"]).ngroup())


def mode_crossovers(modes: xr.Dataset, departure: float = 2.0) -> pd.DataFrame:
    """Per P_hat (all N, seeds pooled, smallest gamma_hat): the crossover omega_x where
    beta / gamma falls a factor ``departure`` below the low-frequency law C omega^2 (C: the
    median of beta / (gamma omega^2) over the lowest tenth of the modes), found on the medians
    of 0.1-decade bins; and omega_x / P_hat^(1/2)."""
    table = _underdamped(modes, float(modes.gamma_hat.min()))
    rows = []
    for p_hat, sel in table.groupby("P_hat"):
        sel = sel.sort_values("omega_hat")
        ratio = sel.beta_over_gamma / sel.omega_hat**2
        lowest = max(5, len(sel) // 10)
        ratio = ratio / ratio.iloc[:lowest].median()
        bins = np.floor(np.log10(sel.omega_hat) / 0.1)
        medians = ratio.groupby(bins.to_numpy()).median()
        below = medians.index[medians < 1 / departure]
        crossover = 10 ** ((below.min() + 0.5) * 0.1) if len(below) else np.nan
        rows.append({"P_hat": p_hat, "omega_x": crossover, "ratio": crossover / math.sqrt(p_hat)})
    return pd.DataFrame(rows, columns=["P_hat", "omega_x", "ratio"])


def mode_damping_independence(modes: xr.Dataset) -> float:
    """The median relative difference of beta / gamma between the two smallest gamma_hat, modes
    matched by rank in omega_hat within each (P_hat, N, seed)."""
    gammas = sorted(set(modes.gamma_hat.values.tolist()))
    if len(gammas) < 2:
        return np.nan
    low, high = (_underdamped(modes, g) for g in gammas[:2])
    differences = []
    for key, a in low.groupby(["P_hat", "N", "seed"]):
        b = high[(high.P_hat == key[0]) & (high.N == key[1]) & (high.seed == key[2])]
        n = min(len(a), len(b))
        if n:
            x, y = a.sort_values("omega_hat").beta_over_gamma.to_numpy()[:n], b.sort_values("omega_hat").beta_over_gamma.to_numpy()[:n]
            differences.append(np.abs(y / x - 1))
    return float(np.median(np.concatenate(differences))) if differences else np.nan


# --- the table ---

def claims_table(waves: xr.Dataset, modes: xr.Dataset, packings: pd.DataFrame, solver: str = "lammps",
                 tile_sizes: dict | None = None, long_channels: dict | None = None) -> pd.DataFrame:
    """Every claim as a row: claim, paper, measured, uncertainty, verdict, basis. The attenuation
    exponents and crossovers (tiled channels, the paper's) appear twice, with all runs and
    without the runs flagged near a Bragg condition; ``tile_sizes`` (the config's tile-size
    study) adds the tile-size agreement rows, ``long_channels`` (its long-channel study) the
    same rows for channels cut from one long packing and their comparison with the tiles."""
    rows = []
    # packings
    phi_slope, phi_slope_err = np.nan, np.nan
    if len(packings) >= 2:
        if len(packings) > 3:  # a covariance needs more points than parameters + 1
            coefficients, covariance = np.polyfit(packings.P_hat, packings.phi, 1, cov=True)
        else:
            coefficients, covariance = np.polyfit(packings.P_hat, packings.phi, 1), np.full((2, 2), np.nan)
        phi_slope = coefficients[0]
        phi_slope_err = float(np.sqrt(covariance[0, 0])) if len(packings) > 3 else np.nan
        phi_intercept = coefficients[1]
        rows.append(_row("phi at P_hat -> 0 (linear fit of phi against P_hat)", "0.84", phi_intercept,
                         float(np.sqrt(covariance[1, 1])) if len(packings) > 3 else np.nan,
                         value_verdict(phi_intercept, np.sqrt(covariance[1, 1]) if len(packings) > 3 else np.nan, 0.84),
                         f"{len(packings)} packings"))
    rows.append(_row("d phi / d P_hat", "0.86", phi_slope, phi_slope_err, value_verdict(phi_slope, phi_slope_err, 0.86),
                     f"{len(packings)} packings"))
    # modes
    basis = f"modes at gamma_hat = {float(modes.gamma_hat.min()) if modes.sizes.get('mode') else np.nan:g}"
    rows.append(_fit_row("modes: exponent of beta/gamma in omega below omega_c", "2", mode_exponent(modes, "below"), 2.0,
                         basis=basis))
    rows.append(_fit_row("modes: exponent of beta/gamma in omega between omega_c and 1", "a < 1",
                         mode_exponent(modes, "between"), below=1.0, basis=basis))
    rows.append(_fit_row("modes: exponent of beta/gamma in omega above 1", "1", mode_exponent(modes, "above"), 1.0,
                         basis=basis))
    crossovers = mode_crossovers(modes)
    for _, c in crossovers.iterrows():
        rows.append(_row(f"modes: crossover omega_x / P_hat^(1/2) at P_hat = {c.P_hat:g}", "1 (omega_x = P_hat^(1/2))",
                         c.ratio, np.nan, _factor_verdict(c.ratio), "beta/gamma falls 2x below its omega^2 law"))
    measured = crossovers[np.isfinite(crossovers.omega_x)]
    rows.append(_fit_row("modes: exponent of the crossover frequency omega_x in P_hat", "1/2",
                         pooled_exponent(measured.P_hat, measured.omega_x), 0.5, basis="omega_x of each P_hat"))
    independence = mode_damping_independence(modes)
    rows.append(_row("modes: beta/gamma independent of gamma_hat at low damping (median relative change, two smallest gamma_hat)",
                     "indistinguishable at gamma_hat = 0.001 and 0.01", independence, np.nan,
                     smallness_verdict(independence, 0.05, 0.2), "modes matched by rank in omega"))
    for method in METHODS:
        rows += _wave_rows(waves, solver, method, tile_sizes, long_channels)
    rows += _field_rows(waves, solver)
    f_c = crossover_frequency(Sediment())
    rows.append(_row("crossover frequency f_c of water-saturated silica sand (Hz)", "2030 (about 2.03 kHz)", f_c, np.nan,
                     value_verdict(f_c, np.nan, 2030.0), "jns fc, the paper's formula and parameters"))
    f_c_hertz = crossover_frequency(Sediment(), "hertz")
    rows.append(_row("f_c from the paper's stated Hertz law (prefactor 3/sqrt(2), not 3/4)", "2030", f_c_hertz, np.nan,
                     value_verdict(f_c_hertz, np.nan, 2030.0), "jns fc --prefactor hertz"))
    return pd.DataFrame(rows)



def _wave_rows(waves: xr.Dataset, solver: str, method: str, tile_sizes: dict | None,
               long_channels: dict | None) -> list[dict]:
    """The wave claims measured by ``method`` (jns.waves.METHODS; the diffuse field has no
    phase, so no speeds), each claim's text suffixed with the method unless it is the paper's."""
    runs = wa.kept_runs(waves, solver, method=method)
    label = "" if method == "paper" else f" [{method} fit]"
    rows = []
    if method != "diffuse":  # the diffuse field has no phase, so no speeds
        for polarization in ("compression", "shear"):
            change = wa.speed_damping_sensitivity(runs, polarization)
            rows.append(_row(f"{polarization}: c_hat insensitive to gamma_hat below omega_c (largest relative change){label}",
                             "largely insensitive", change, np.nan,
                             smallness_verdict(change, 0.05, 0.15), f"{solver} runs"))
        fit = wa.moduli(runs)
        rows.append(_row(f"shear modulus G_0 / kappa (c^2 phi F = G_0 P^(1/2)){label}", "0.723", fit["G0"], fit["G0_err"],
                         value_verdict(fit["G0"], fit["G0_err"], 0.723), f"{fit['n_shear']} pressures"))
        rows.append(_row(f"shear: exponent of c^2 phi F in P_hat{label}", "1/2", fit["shear_exponent"].exponent,
                         fit["shear_exponent"].stderr, value_verdict(fit["shear_exponent"].exponent, fit["shear_exponent"].stderr, 0.5),
                         f"{fit['n_shear']} pressures"))
        rows.append(_row(f"(B_1 + G_0) / kappa with B_0 = 0.34 fixed{label}", "1.55", fit["B1_plus_G0"], fit["B1_plus_G0_err"],
                         value_verdict(fit["B1_plus_G0"], fit["B1_plus_G0_err"], 1.55), f"{fit['n_compression']} pressures"))
    rows += _attenuation_rows(runs, solver, label)
    rows += _attenuation_rows(wa.without_bragg(runs), solver, f"{label} [Bragg-flagged runs excluded]")
    if tile_sizes:
        for subset_label, subset in (("", runs), (" [Bragg-flagged runs excluded]", wa.without_bragg(runs))):
            rows += _size_rows(subset, tile_sizes, f"tile sizes N = {', '.join(map(str, tile_sizes['N']))}",
                               label + subset_label)
    if long_channels:
        long_runs = wa.kept_runs(waves, solver, "long", method)
        widths = f"long channels as wide as tiles of N = {', '.join(map(str, long_channels['N']))}"
        rows += _size_rows(long_runs, long_channels, widths, f"{label} [one long packing each: no tiling]")
        for n in long_channels["N"]:
            ratio = wa.layout_ratio(runs, long_runs, n, long_channels["P_hat"], long_channels["gamma_hat"])
            median = float(np.median(np.abs(ratio.ratio - 1))) if len(ratio) else np.nan
            rows.append(_row(f"tiles of N = {n} against one long packing of the same width (median |alpha_tiled / "
                             f"alpha_long - 1|){label}", "tiling assumed harmless", median, np.nan,
                             smallness_verdict(median, 0.1, 0.25),
                             f"{solver}; {len(ratio)} (polarization, omega) at P_hat = {long_channels['P_hat']:g}, "
                             f"gamma_hat = {long_channels['gamma_hat']:g}"))
    for polarization in ("compression", "shear") if method == "paper" else ():  # per-particle amplitudes
        below, above = wa.transverse_ratios(runs, polarization)
        verdict = ("not measured" if not (np.isfinite(below) and np.isfinite(above))
                   else "reproduced" if below < 0.3 and above > 0.5 else "partly" if above > below else "not reproduced")
        rows.append(_row(f"{polarization}: transverse ratio A_perp / A_par below -> above omega_c (median; measured: above){label}",
                         "A_perp << A_par below, A_perp ~ A_par above", above, np.nan, verdict,
                         f"median below {below:.3g}"))
    return rows


def _field_rows(waves: xr.Dataset, solver: str) -> list[dict]:
    """What only the coherent and diffuse fields measure: the Ioffe-Regel frequency against
    omega_c, and the diffuse decay's gamma exponent against diffusion theory's 1/2."""
    rows = []
    coherent = wa.kept_runs(waves, solver, method="coherent")
    frequencies = wa.ioffe_regel_frequencies(coherent)
    for polarization in ("compression", "shear"):
        sel = frequencies[frequencies.polarization == polarization]
        smallest = sel[sel.gamma_hat == sel.gamma_hat.min()] if len(sel) else sel
        found = smallest.ratio.dropna()
        median = float(found.median()) if len(found) else np.nan
        values = ", ".join(f"P_hat = {r.P_hat:g}: " + (f"{r.ratio:.3g}" if np.isfinite(r.ratio) else
                                                        f"> {r.highest_above:.3g}" if np.isfinite(r.highest_above) else "none")
                           for r in smallest.itertuples())
        rows.append(_row(f"{polarization}: Ioffe-Regel frequency omega_IR / omega_c (coherent k / alpha falls to "
                         f"{IOFFE_REGEL_THRESHOLD:.3g}; median over P_hat)", "1 (the crossover at omega_c = P_hat^(1/2))",
                         median, np.nan, _factor_verdict(median),
                         f"{solver}; smallest gamma_hat; {values or 'no runs'}"))
    diffuse = wa.kept_runs(waves, solver, method="diffuse")
    for polarization in ("compression", "shear"):
        rows.append(_fit_row(f"{polarization}: exponent of the diffuse field's alpha in gamma_hat above omega_c",
                             "1/2 (diffusion theory, not the paper: absorption length sqrt(D tau_a), tau_a ~ 1/gamma)",
                             wa.gamma_exponent(diffuse, polarization, "above"), 0.5, basis=solver))
    return rows


def _size_rows(runs: pd.DataFrame, study: dict, sizes: str, label: str) -> list[dict]:
    """The agreement of alpha_hat and of the crossover across the sizes N of ``study`` (a
    tile-size or long-channel config section: N, P_hat, gamma_hat)."""
    where = f"at P_hat = {study['P_hat']:g}, gamma_hat = {study['gamma_hat']:g}"
    spread = wa.tile_size_spread(runs, study["P_hat"], study["gamma_hat"])
    median = float(spread.spread.median()) if len(spread) else np.nan
    worst = f"largest {spread.spread.max():.3g}; " if len(spread) else ""
    rows = [_row(f"{sizes} agree (median relative spread of alpha_hat across N){label}", "gave consistent results",
                 median, np.nan, smallness_verdict(median, 0.1, 0.25),
                 f"{worst}{len(spread)} (polarization, omega) {where}")]
    crossovers = wa.wave_crossovers(wa.runs_at(runs, study["P_hat"], study["gamma_hat"]))
    for polarization in ("compression", "shear"):
        by_n = crossovers[crossovers.polarization == polarization].groupby("N").ratio.mean()
        relative = (by_n.max() - by_n.min()) / by_n.mean() if len(by_n) >= 2 else np.nan
        values = ", ".join(f"N = {n}: {ratio:.3g}" for n, ratio in by_n.items()) or "none"
        rows.append(_row(f"{polarization}: crossover omega_x / omega_c the same for {sizes} (relative spread across "
                         f"N){label}", "gave consistent results", relative, np.nan,
                         smallness_verdict(relative, 0.1, 0.25), f"{values} {where}"))
    return rows


def _attenuation_rows(runs: pd.DataFrame, solver: str, suffix: str) -> list[dict]:
    """The exponents of alpha_hat (in gamma_hat and omega_hat, each regime and polarization),
    the P_hat^(1/4) residual and b - a, from ``runs``; ``suffix`` names the subset."""
    rows = []
    # attenuation exponents
    # gamma exponent: a value below omega_c; an interval above (shear: bounded by 1/3 and 1,
    # compression: nearly independent of gamma, b <~ a)
    statements = {
        ("compression", "below"): ("1", "2", dict(paper_value=1.0)),
        ("shear", "below"): ("1", "2", dict(paper_value=1.0)),
        ("compression", "above"): ("0 <= b <~ a < 1 (nearly independent of gamma)", "1", dict(interval=(-0.1, 1.0))),
        ("shear", "above"): ("1/3 < a < 1", "1 (Discussion; 4/3 in Fig. 9)", dict(interval=(1 / 3, 1.0))),
    }
    for (polarization, which), (gamma_claim, omega_claim, rule) in statements.items():
        where = f"{which} omega_c"
        g = wa.gamma_exponent(runs, polarization, which)
        w = wa.omega_exponent(runs, polarization, which)
        rows.append(_fit_row(f"{polarization}: exponent of alpha in gamma_hat {where}{suffix}", gamma_claim, g, basis=solver,
                             **rule))
        rows.append(_fit_row(f"{polarization}: exponent of alpha in omega_hat {where}{suffix}", omega_claim, w,
                             2.0 if which == "below" else 1.0, basis=solver))
    crossovers = wa.wave_crossovers(runs)
    for polarization in ("compression", "shear"):
        ratios = crossovers[crossovers.polarization == polarization].ratio
        median = float(ratios.median()) if len(ratios) else np.nan
        spread = f"range {ratios.min():.3g} to {ratios.max():.3g}; " if len(ratios) else ""
        rows.append(_row(f"{polarization}: crossover omega_x / omega_c of alpha (the omega^2 law below meets the omega "
                         f"law above; median){suffix}", "1 (omega_x = P_hat^(1/2))", median, np.nan,
                         _factor_verdict(median), f"{solver}; {spread}{len(ratios)} (N, seed, P_hat, gamma_hat)"))
    rows.append(_fit_row(f"compression: exponent of P_hat in alpha / (gamma omega^2) below omega_c{suffix}", "1/4",
                         wa.pressure_residual(runs), 0.25, basis=solver))
    shear_a, compression_b = wa.gamma_exponent(runs, "shear", "above"), wa.gamma_exponent(runs, "compression", "above")
    difference = compression_b.exponent - shear_a.exponent
    difference_err = math.hypot(compression_b.stderr, shear_a.stderr)
    rows.append(_row(f"b - a (compression minus shear gamma_hat exponent above omega_c){suffix}", "b <~ a (<= 0)", difference,
                     difference_err, bound_verdict(difference, difference_err, 1e-12) if np.isfinite(difference)
                     else "not measured", solver))
    return rows

def _factor_verdict(ratio: float) -> str:
    if not np.isfinite(ratio):
        return "not measured"
    return "reproduced" if 0.5 <= ratio <= 2 else "partly" if 0.25 <= ratio <= 4 else "not reproduced"
