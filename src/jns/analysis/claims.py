"""The claims table: each claim of the paper (:mod:`jns.paper_claims`) measured by jns (pure).

A claim is measured by one or more *routes*: a wave solver, a fit (``jns.waves.quality.METHODS``) and
a subset of the runs. The *headline* route is the most trustworthy measurement jns has: the
frequency-domain steady state (no start-up transient, no time step; LAMMPS where it is the
only solver) with the coherent fit (the slab-mean field where the driven wave dominates, so
the driven wave itself and not its mixture with the converted wave and the diffuse field).
The other routes are the paper's own method (LAMMPS, per-particle fits), the other solver and
fits, the headline without the runs flagged near a Bragg condition of their tiling, and, with
several seeds, the coherent field pooled over the seeds. That pooled field is not the headline:
tiles of different seeds are different periodic crystals whose waves have slightly different
speeds, so their pooled coherent wave dephases with distance and decays faster than any of
them; the headline takes each seed's coherent wave as a replicate instead.

Verdicts (:func:`verdict`), one rule per kind of claim:

* a value (an exponent, a modulus): *reproduced* if the measurement is within 10% of the
  paper's value, or within 2 standard errors when those are under 12.5% of it; *inconclusive*
  if the standard error is larger and the value is within 2 standard errors + 25%; *partly*
  if within 25%; else *not reproduced*;
* a bound or an interval (e.g. 1/3 < a < 1): *reproduced* if it holds by more than 2 standard
  errors, *inconclusive* if 2 standard errors exceed half the interval and the value is within
  them of it, *partly* if it holds within them, else *not reproduced*;
* a change or spread claimed small: *reproduced* under a threshold given with the claim,
  *partly* under a second one;
* a ratio claimed 1 (a crossover at omega_c): *reproduced* within a factor 2, *partly* within 4;
* a measurement that could not be made (too few runs or modes): *not measured*.

Every measured value is computed here from the cubes, the packing summary and
:mod:`jns.analysis.physical`; the paper's values come from :mod:`jns.paper_claims` only.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from jns.analysis import modes as ma
from jns.analysis import waves as wa
from jns.analysis.physical import Sediment, crossover_frequency
from jns.analysis.scaling import ExponentFit, pooled_exponent
from jns.paper_claims import CLAIMS, Claim

VALUE_TOLERANCES = (0.10, 0.25)
VERDICTS = ("reproduced", "partly", "not reproduced", "inconclusive", "not measured")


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
    return (
        "reproduced"
        if measured < reproduced_below
        else "partly"
        if measured < partly_below
        else "not reproduced"
    )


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


def factor_verdict(ratio: float) -> str:
    """For a ratio claimed to be 1: within a factor 2 reproduces it, within 4 partly."""
    if not np.isfinite(ratio):
        return "not measured"
    return "reproduced" if 0.5 <= ratio <= 2 else "partly" if 0.25 <= ratio <= 4 else "not reproduced"


def verdict(rule: tuple, measured: float, stderr: float, extra: float = np.nan) -> str:
    """The verdict of ``rule`` (:mod:`jns.paper_claims`) on a measurement; ``extra`` is the
    transverse ratio below omega_c for the ``transverse`` rule (A_perp << A_par below, ~ above)."""
    kind = rule[0]
    if kind == "value":
        return value_verdict(measured, stderr, rule[1])
    if kind == "interval":
        return interval_verdict(measured, stderr, rule[1], rule[2])
    if kind == "bound":
        return bound_verdict(measured, stderr, rule[1])
    if kind == "small":
        return smallness_verdict(measured, rule[1], rule[2])
    if kind == "factor":
        return factor_verdict(measured)
    if kind == "transverse":
        if not (np.isfinite(measured) and np.isfinite(extra)):
            return "not measured"
        return (
            "reproduced"
            if extra < 0.3 and measured > 0.5
            else "partly"
            if measured > extra
            else "not reproduced"
        )
    raise ValueError(f"unknown verdict rule {rule!r}")


@dataclass(frozen=True)
class Measurement:
    value: float
    stderr: float = np.nan
    basis: str = ""
    extra: float = np.nan


NOT_MEASURED = Measurement(np.nan, np.nan, "not measured")


def _fit(fit: ExponentFit, basis: str = "") -> Measurement:
    counts = f"{fit.n_points} points, {fit.n_groups} groups"
    return Measurement(fit.exponent, fit.stderr, f"{basis}; {counts}" if basis else counts)


def _replicated(
    measure: Callable[[pd.DataFrame], ExponentFit], runs: pd.DataFrame, basis: str
) -> Measurement:
    """An exponent fitted to all ``runs`` (pooled over seeds), with seeds as replicates: its
    uncertainty is the larger of the pooled fit's standard error and the standard error of the
    mean of the per-seed exponents (their scatter / sqrt(seeds))."""
    pooled = measure(runs)
    seeds = sorted(set(runs.seed)) if "seed" in runs and len(runs) else []
    per_seed = [measure(runs[runs.seed == seed]).exponent for seed in seeds] if len(seeds) >= 2 else []
    per_seed = [e for e in per_seed if np.isfinite(e)]
    if len(per_seed) < 2:
        return _fit(pooled, basis)
    scatter = float(np.std(per_seed, ddof=1) / np.sqrt(len(per_seed)))
    stderr = max(pooled.stderr, scatter) if np.isfinite(pooled.stderr) else scatter
    return Measurement(
        pooled.exponent,
        stderr,
        f"{basis}; {pooled.n_points} points, {pooled.n_groups} groups; "
        f"{len(per_seed)} seeds, seed-to-seed standard error {scatter:.2g}",
    )


@dataclass(frozen=True)
class Route:
    """A way of measuring the wave claims: ``solver``, ``fit`` and ``subset`` of the runs
    (``all``, or ``no_bragg``: without the runs flagged near a Bragg condition)."""

    name: str
    solver: str
    fit: str
    subset: str = "all"


def routes(solvers, seeds: int = 1) -> list[Route]:
    """The headline route first, then every other the config's ``solvers`` (and, with two
    ``seeds`` or more, the seed-pooled coherent field) allow."""
    solvers = list(solvers)
    main = "frequency" if "frequency" in solvers else "lammps"
    found = [Route("headline", main, "coherent")]
    if seeds > 1:
        found.append(Route("seed-pooled coherent field", main, wa.ENSEMBLE))
    if "lammps" in solvers:
        found.append(Route("LAMMPS, paper fit (the paper's method)", "lammps", "paper"))
    if main != "lammps":
        found.append(Route(f"{main}, paper fit", main, "paper"))
        if "lammps" in solvers:
            found.append(Route("LAMMPS, coherent fit", "lammps", "coherent"))
    found.append(Route(f"{main}, diffuse fit", main, "diffuse"))
    found.append(Route("headline without Bragg-flagged runs", main, "coherent", "no_bragg"))
    return found


# --- what each claim measures ---


def _packing_claims(packings: pd.DataFrame) -> dict[str, Measurement]:
    if len(packings) < 2:
        return {}
    basis = f"{len(packings)} packings"
    if len(packings) > 3:  # a covariance needs more points than parameters + 1
        (slope, intercept), covariance = np.polyfit(packings.P_hat, packings.phi, 1, cov=True)
        errors = np.sqrt(np.diag(covariance))
    else:
        (slope, intercept), errors = np.polyfit(packings.P_hat, packings.phi, 1), (np.nan, np.nan)
    return {
        "packings.phi_J": Measurement(intercept, errors[1], basis),
        "packings.phi_slope": Measurement(slope, errors[0], basis),
    }


def _mode_claims(modes: xr.Dataset) -> dict[str, Measurement]:
    if not modes.sizes.get("mode"):
        return {}
    basis = f"modes at gamma_hat = {float(modes.gamma_hat.min()):g}"
    found = {
        f"modes.beta_exponent.{band}": _fit(ma.mode_exponent(modes, band), basis)
        for band in ("below", "between", "above")
    }
    crossovers = ma.mode_crossovers(modes)
    ratios = crossovers.ratio.dropna()
    values = ", ".join(f"P_hat = {c.P_hat:g}: {c.ratio:.3g}" for c in crossovers.itertuples())
    found["modes.crossover"] = Measurement(
        float(ratios.median()) if len(ratios) else np.nan,
        np.nan,
        f"beta/gamma falls 2x below its omega^2 law; {values}",
    )
    measured = crossovers[np.isfinite(crossovers.omega_x)]
    found["modes.crossover_exponent"] = _fit(
        pooled_exponent(measured.P_hat, measured.omega_x), "omega_x of each P_hat"
    )
    found["modes.gamma_independence"] = Measurement(
        ma.mode_damping_independence(modes), np.nan, "modes matched by rank in omega"
    )
    return found


def _wave_claims(runs: pd.DataFrame, route: Route) -> dict[str, Measurement]:
    """The ``waves`` claims measured on ``runs`` (kept by the route's fit)."""
    basis = f"{route.solver}, {route.fit} fit"
    found = {}
    if route.fit != "diffuse":  # the diffuse field has no phase, so no speed
        for polarization in ("compression", "shear"):
            median, largest, cells = wa.speed_damping_sensitivity(runs, polarization)
            found[f"{polarization}.speed_vs_gamma"] = Measurement(
                median, np.nan, f"{basis}; median of {cells} packings x frequencies, largest {largest:.3g}"
            )
        fit = wa.moduli(runs)
        found["shear.G0"] = Measurement(fit["G0"], fit["G0_err"], f"{basis}; {fit['n_shear']} pressures")
        found["shear.modulus_exponent"] = _fit(fit["shear_exponent"], basis)
        found["compression.B1_plus_G0"] = Measurement(
            fit["B1_plus_G0"], fit["B1_plus_G0_err"], f"{basis}; {fit['n_compression']} pressures"
        )
    for polarization in ("compression", "shear"):
        for which in ("below", "above"):
            found[f"{polarization}.alpha_gamma.{which}"] = _replicated(
                lambda r, p=polarization, w=which: wa.gamma_exponent(r, p, w), runs, basis
            )
            found[f"{polarization}.alpha_omega.{which}"] = _replicated(
                lambda r, p=polarization, w=which: wa.omega_exponent(r, p, w), runs, basis
            )
    crossovers = wa.wave_crossovers(runs)
    for polarization in ("compression", "shear"):
        ratios = crossovers[crossovers.polarization == polarization].ratio
        spread = f"range {ratios.min():.3g} to {ratios.max():.3g}; " if len(ratios) else ""
        found[f"{polarization}.crossover"] = Measurement(
            float(ratios.median()) if len(ratios) else np.nan,
            np.nan,
            f"{basis}; {spread}{len(ratios)} (N, seed, P_hat, gamma_hat)",
        )
    found["compression.pressure_residual"] = _replicated(wa.pressure_residual, runs, basis)
    found["compression.pressure_residual_figure"] = _replicated(
        lambda chosen: wa.pressure_residual(chosen, frequency="omega_over_omega_c"), runs, basis
    )
    a, b = wa.gamma_exponent(runs, "shear", "above"), wa.gamma_exponent(runs, "compression", "above")
    found["b_minus_a"] = Measurement(b.exponent - a.exponent, math.hypot(b.stderr, a.stderr), basis)
    if route.fit == "paper":  # per-particle amplitudes
        for polarization in ("compression", "shear"):
            below, above = wa.transverse_ratios(runs, polarization)
            found[f"{polarization}.transverse_ratio"] = Measurement(
                above, np.nan, f"{basis}; median below {below:.3g}", extra=below
            )
    if route.fit in ("coherent", wa.ENSEMBLE):
        frequencies = wa.ioffe_regel_frequencies(runs)
        for polarization in ("compression", "shear"):
            sel = frequencies[frequencies.polarization == polarization]
            smallest = sel[sel.gamma_hat == sel.gamma_hat.min()] if len(sel) else sel
            found_ratios = smallest.ratio.dropna()
            values = ", ".join(
                f"P_hat = {r.P_hat:g}: "
                + (
                    f"{r.ratio:.3g}"
                    if np.isfinite(r.ratio)
                    else f"> {r.highest_above:.3g}"
                    if np.isfinite(r.highest_above)
                    else "none"
                )
                for r in smallest.itertuples()
            )
            found[f"{polarization}.ioffe_regel"] = Measurement(
                float(found_ratios.median()) if len(found_ratios) else np.nan,
                np.nan,
                f"{basis}; smallest gamma_hat; {values or 'no runs'}",
            )
    if route.fit == "diffuse":
        for polarization in ("compression", "shear"):
            found[f"{polarization}.diffuse_gamma"] = _replicated(
                lambda r, p=polarization: wa.gamma_exponent(r, p, "above"), runs, basis
            )
    return found


def _tiling_claims(
    tiled: pd.DataFrame, long: pd.DataFrame, tile_sizes: dict | None, long_channels: dict | None
) -> dict[str, Measurement]:
    """The tile-size study's agreement across N, and each width's tiles against its long packing."""
    found = {}
    if tile_sizes:
        where = f"at P_hat = {tile_sizes['P_hat']:g}, gamma_hat = {tile_sizes['gamma_hat']:g}"
        spread = wa.tile_size_spread(tiled, tile_sizes["P_hat"], tile_sizes["gamma_hat"])
        worst = f"largest {spread.spread.max():.3g}; " if len(spread) else ""
        found["tiling.alpha_spread"] = Measurement(
            float(spread.spread.median()) if len(spread) else np.nan,
            np.nan,
            f"N = {', '.join(map(str, tile_sizes['N']))}; {worst}{len(spread)} (polarization, omega) {where}",
        )
        crossovers = wa.wave_crossovers(wa.runs_at(tiled, tile_sizes["P_hat"], tile_sizes["gamma_hat"]))
        for polarization in ("compression", "shear"):
            by_n = crossovers[crossovers.polarization == polarization].groupby("N").ratio.mean()
            relative = (by_n.max() - by_n.min()) / by_n.mean() if len(by_n) >= 2 else np.nan
            values = ", ".join(f"N = {n}: {ratio:.3g}" for n, ratio in by_n.items()) or "none"
            found[f"tiling.{polarization}_crossover_spread"] = Measurement(
                relative, np.nan, f"{values} {where}"
            )
    if long_channels:
        medians = {}
        for n in long_channels["N"]:
            ratio = wa.layout_ratio(tiled, long, n, long_channels["P_hat"], long_channels["gamma_hat"])
            medians[n] = float(np.median(np.abs(ratio.ratio - 1))) if len(ratio) else np.nan
        finite = {n: m for n, m in medians.items() if np.isfinite(m)}
        found["tiling.vs_long"] = Measurement(
            max(finite.values()) if finite else np.nan,
            np.nan,
            ", ".join(f"N = {n}: {m:.3g}" for n, m in medians.items())
            + f" at P_hat = {long_channels['P_hat']:g}, gamma_hat = "
            f"{long_channels['gamma_hat']:g}",
        )
    return found


def _spectral_claims(
    spectra: xr.Dataset | None, waves: pd.DataFrame, modes: xr.Dataset
) -> dict[str, Measurement]:
    """The mode-to-wave link (headline waves against the spectra and the modes), the scattering
    width's Rayleigh exponent, its share below omega_c, and the normal-dashpot control."""
    if spectra is None or not spectra.sizes:
        return {}
    from jns.analysis import spectra as sa

    table = sa.lines(spectra)
    link = sa.link_table(waves, table, modes)
    found = {}
    for which, sel in (
        ("below", link[link.omega_over_omega_c < 1]),
        ("above", link[link.omega_over_omega_c > 1]),
    ):
        for name, column in (("spectral", "spectral_over_wave"), ("modes", "modes_over_wave")):
            ratios = sel[column].dropna()
            found[f"link.{name}.{which}"] = Measurement(
                float(ratios.median()) if len(ratios) else np.nan,
                np.nan,
                f"{len(ratios)} (polarization, P_hat, gamma_hat, omega); range "
                + (f"{ratios.min():.3g} to {ratios.max():.3g}" if len(ratios) else "none"),
            )
    split = sa.damping_split(table)
    found["spectral.rayleigh"] = _fit(sa.rayleigh_exponent(split), "full dashpots, beta_0 of each line")
    full = table[(table.dashpots == "full") & (table.omega_over_omega_c < 1)]
    if len(full) and len(split):
        top = full.gamma_hat.max()
        merged = full[full.gamma_hat == top].merge(
            split[split.dashpots == "full"][[*sa.LINE_KEY, "beta_0"]], on=sa.LINE_KEY
        )
        share = (merged.beta_0 / merged.beta_spectral).clip(lower=0)
        found["spectral.damping_share"] = Measurement(
            float(share.median()) if len(share) else np.nan,
            np.nan,
            f"gamma_hat = {top:g}; {len(share)} lines",
        )
    ratios = sa.gamma_ratios(waves, split)
    below = ratios[(ratios.omega_over_omega_c < 1) & ratios.predicted.notna()]
    if len(below):
        found["spectral.gamma_ratio"] = Measurement(
            float((below.measured / below.predicted).median()),
            np.nan,
            f"{len(below)} (polarization, packing, omega) cells below omega_c; measured "
            + ", ".join(f"{m:.3g}" for m in below.measured)
            + "; predicted "
            + ", ".join(f"{m:.3g}" for m in below.predicted)
            + f"; linear damping alone: {below.gamma_2.iloc[0] / below.gamma_1.iloc[0]:.3g}",
        )
    normal = split[
        (split.dashpots == "normal")
        & (split.omega_over_omega_c < 1)
        & (split.relative_width < sa.WELL_DEFINED)
    ]
    if len(normal):
        deviation = np.abs(normal.damping_ratio - 1)
        found["control.normal_dashpots"] = Measurement(
            float(deviation.median()),
            np.nan,
            f"{len(normal)} lines below omega_c with beta_0 / Omega < {sa.WELL_DEFINED:g}; largest "
            f"{deviation.max():.3g}, within 2 beta_0 / Omega: "
            f"{int((deviation <= 2 * normal.relative_width).sum())} of {len(normal)}",
        )
    return found


def _physical_claims() -> dict[str, Measurement]:
    return {
        "physical.f_c": Measurement(
            crossover_frequency(Sediment()), np.nan, "jns fc, the paper's formula and parameters"
        ),
        "physical.f_c_hertz": Measurement(
            crossover_frequency(Sediment(), "hertz"), np.nan, "jns fc --prefactor hertz"
        ),
    }


# --- the tables ---

LONG_COLUMNS = ["id", "route", "solver", "fit", "value", "uncertainty", "verdict", "basis"]


def claims_long(
    waves: xr.Dataset,
    modes: xr.Dataset,
    packings: pd.DataFrame,
    solvers=("lammps", "frequency"),
    tile_sizes: dict | None = None,
    long_channels: dict | None = None,
    spectra: xr.Dataset | None = None,
) -> pd.DataFrame:
    """Every (claim, route) measurement: id, route, solver, fit, value, uncertainty, verdict,
    basis. Claims of the packings, modes and sediment have the headline route only; the
    coherent-only and diffuse-only claims, the routes of their fit."""
    rows = []

    def add(claim: Claim, route: str, solver: str, fit: str, found: Measurement) -> None:
        rows.append(
            {
                "id": claim.id,
                "route": route,
                "solver": solver,
                "fit": fit,
                "value": found.value,
                "uncertainty": found.stderr,
                "verdict": verdict(claim.rule, found.value, found.stderr, found.extra),
                "basis": found.basis,
            }
        )

    fixed = {**_packing_claims(packings), **_mode_claims(modes), **_physical_claims()}
    measured: dict[str, dict[Route, Measurement]] = {}
    seeds = waves.sizes.get("seed", 1) if waves.sizes else 1
    kept: dict[tuple, pd.DataFrame] = {}  # routes of the same solver and fit share their runs

    def runs_of(solver: str, channel: str, fit: str) -> pd.DataFrame:
        if (solver, channel, fit) not in kept:
            kept[solver, channel, fit] = wa.kept_runs(waves, solver, channel, fit)
        return kept[solver, channel, fit]

    for route in routes(solvers, seeds):
        runs = runs_of(route.solver, "tiled", route.fit)
        if route.subset == "no_bragg":
            runs = wa.without_bragg(runs)
        found = _wave_claims(runs, route)
        if route.subset == "all":
            long = runs_of(route.solver, "long", route.fit)
            found.update(_tiling_claims(runs, long, tile_sizes, long_channels))
        if route.name == "headline":
            found.update(_spectral_claims(spectra, runs, modes))
        for claim_id, value in found.items():
            measured.setdefault(claim_id, {})[route] = value
    for claim in CLAIMS:
        if claim.stage in ("packings", "modes", "physical"):
            add(claim, "headline", "", "", fixed.get(claim.id, NOT_MEASURED))
            continue
        if claim.stage == "tiling" and not (tile_sizes if claim.id != "tiling.vs_long" else long_channels):
            continue  # the config has no such study
        if claim.stage == "spectral" and (spectra is None or not spectra.sizes):
            continue
        by_route = measured.get(claim.id, {})
        for route, found in by_route.items():
            add(claim, route.name, route.solver, route.fit, found)
        if not by_route:
            add(claim, "headline", "", "", NOT_MEASURED)
    return pd.DataFrame(rows, columns=LONG_COLUMNS)


def headline(long: pd.DataFrame) -> pd.DataFrame:
    """Each claim's headline measurement: its headline route, else its first (the diffuse-only
    claims have only the diffuse fit's routes)."""
    first = long.drop_duplicates("id")
    chosen = long[long.route == "headline"].set_index("id")
    return pd.concat([chosen, first.set_index("id").drop(index=chosen.index, errors="ignore")]).loc[first.id]


def cell(row, verdict: bool = True) -> str:
    """A measurement as text: value +- one standard error (verdict), or (verdict); without the
    verdict when ``verdict`` is false."""
    if not np.isfinite(row.value):
        return f"({row.verdict})"
    error = f" +- {row.uncertainty:.2g}" if np.isfinite(row.uncertainty) else ""
    return f"{row.value:.4g}{error}" + (f" ({row.verdict})" if verdict else "")


def glance_table(long: pd.DataFrame) -> pd.DataFrame:
    """One row per claim: id, claim, paper, where, headline (value +- err (verdict)), its route,
    then one column per other route."""
    from jns.paper_claims import BY_ID

    top = headline(long)
    table = pd.DataFrame(
        {
            "id": top.index,
            "claim": [BY_ID[i].statement for i in top.index],
            "paper": [BY_ID[i].paper for i in top.index],
            "headline": [cell(r) for r in top.itertuples()],
            "headline route": [f"{r.solver}, {r.fit} fit" if r.solver else "" for r in top.itertuples()],
        }
    )
    others = long.merge(top[["route"]].rename(columns={"route": "top"}), left_on="id", right_index=True)
    others = others[others.route != others.top]
    for route in dict.fromkeys(others.route):
        cells = {r.id: cell(r) for r in others[others.route == route].itertuples()}
        table[route] = [cells.get(i, "") for i in table.id]
    table["where"] = [BY_ID[i].where for i in table.id]
    return table


def summary_line(long: pd.DataFrame) -> str:
    """How many claims hold, partly hold, fail or are inconclusive by the headline measurement."""
    best = headline(long)
    counts = best.verdict.value_counts()
    parts = [f"{counts.get(v, 0)} {v}" for v in VERDICTS]
    return f"{len(best)} claims by the headline measurement: " + ", ".join(parts) + "."


def claims_table(*args, **kwargs) -> pd.DataFrame:
    """:func:`glance_table` of :func:`claims_long` (same arguments)."""
    return glance_table(claims_long(*args, **kwargs))


__all__ = [
    "cell",
    "claims_long",
    "claims_table",
    "glance_table",
    "headline",
    "routes",
    "summary_line",
    "verdict",
]
