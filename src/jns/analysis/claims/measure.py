"""What each claim measures: its value from the cubes, the packing summary and
:mod:`jns.analysis.physical` (pure), by each route of :mod:`jns.analysis.claims.routes`.

The paper's values come from :mod:`jns.paper_claims` only; the verdicts are
:mod:`jns.analysis.claims.verdicts`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from jns.analysis import mode_scaling as ma
from jns.analysis import wave_scaling as wa
from jns.analysis.claims.routes import Route, claim_id, routes
from jns.analysis.physical import Sediment, crossover_frequency
from jns.analysis.scaling import ExponentFit, pooled_exponent
from jns.paper_claims import (
    B0_ELLENBROEK,
    BY_ID,
    CLAIMS,
    EXPONENT,
    LOW_DAMPING,
    SCATTERING_TOP,
    SILICONE_VISCOSITY_RATIO,
    SPREAD_FLOOR,
)


@dataclass(frozen=True)
class Measurement:
    value: float
    stderr: float = np.nan
    basis: str = ""
    extra: float = np.nan


NOT_MEASURED = Measurement(np.nan, np.nan, "not measured")


def fitted(fit: ExponentFit, basis: str = "") -> Measurement:
    counts = f"{fit.n_points} points, {fit.n_groups} groups"
    return Measurement(fit.exponent, fit.stderr, f"{basis}; {counts}" if basis else counts)


def replicated(measure: Callable[[pd.DataFrame], ExponentFit], runs: pd.DataFrame, basis: str) -> Measurement:
    """An exponent fitted to all ``runs`` (pooled over seeds), with seeds as replicates: its
    uncertainty is the larger of the pooled fit's standard error and the standard error of the
    mean of the per-seed exponents (their scatter / sqrt(seeds))."""
    pooled = measure(runs)
    seeds = sorted(set(runs.seed)) if "seed" in runs and len(runs) else []
    per_seed = [measure(runs[runs.seed == seed]).exponent for seed in seeds] if len(seeds) >= 2 else []
    per_seed = [e for e in per_seed if np.isfinite(e)]
    if len(per_seed) < 2:
        return fitted(pooled, basis)
    scatter = float(np.std(per_seed, ddof=1) / np.sqrt(len(per_seed)))
    stderr = max(pooled.stderr, scatter) if np.isfinite(pooled.stderr) else scatter
    return Measurement(
        pooled.exponent,
        stderr,
        f"{basis}; {pooled.n_points} points, {pooled.n_groups} groups; "
        f"{len(per_seed)} seeds, seed-to-seed standard error {scatter:.2g}",
    )


def measure_claims(
    waves: xr.Dataset,
    modes: xr.Dataset,
    packings: pd.DataFrame,
    solvers=("lammps", "frequency"),
    tile_sizes: dict | None = None,
    long_channels: dict | None = None,
    spectra: xr.Dataset | None = None,
    zero_damping: dict | None = None,
    imported: xr.Dataset | None = None,
    imported_name: str = "imported packings",
) -> dict[str, dict[Route | None, Measurement]]:
    """Every claim the study measures, by id in the order of ``CLAIMS``: its measurement by each
    route (None: the headline of a claim not of waves, or a claim not measured); none for a study
    the config lacks (``tile_sizes``, ``long_channels``, ``zero_damping``) or for spectral claims
    without a ``spectra`` cube. The paper's claims are measured by the routes of its per-particle
    fit only; claims of the packings, modes and sediment have the headline route only; jns'
    coherent and diffuse twins, the routes of their fit; the spectral findings, the headline
    solver's coherent route. The runs at the ``zero_damping`` study's gamma_hat enter its own rows only.
    ``imported``, the imported packings' waves cube: the headline's wave claims measured on it,
    the route ``imported_name``."""
    fixed = {**_packing_claims(packings), **mode_claims(modes), **_physical_claims()}
    measured: dict[str, dict[Route, Measurement]] = {}
    seeds = waves.sizes.get("seed", 1) if waves.sizes else 1
    kept: dict[tuple, pd.DataFrame] = {}  # routes of the same solver and fit share their runs

    def runs_of(solver: str, channel: str, fit: str, packings: str = "jns") -> pd.DataFrame:
        if (solver, channel, fit, packings) not in kept:
            cube = waves if packings == "jns" else imported
            kept[solver, channel, fit, packings] = wa.kept_runs(cube, solver, channel, fit)
        return kept[solver, channel, fit, packings]

    untiled = "channel" in waves.dims and "long" in waves.channel.values
    has_imported = imported is not None and "channel" in imported.dims
    # the imported packings' tiles (square or not) and their long packings
    imported_channels = [c for c in ("tiled", "long") if has_imported and c in imported.channel.values]
    all_routes = routes(solvers, seeds, untiled, imported_name if has_imported else None, imported_channels)
    spectral_route = next(r for r in all_routes if r.fit == "coherent")
    undamped = list(zero_damping["gamma_hat"]) if zero_damping else []
    for route in all_routes:
        every = runs_of(route.solver, route.channel, route.fit, route.packings)
        if route.subset == "no_bragg":
            every = wa.without_bragg(every)
        runs = wa.without_dampings(every, undamped)
        found = _wave_claims(runs, route) if len(runs) else {}
        # the tiling and zero-damping studies are of jns' packings (an imported route: the wave claims)
        if route.packings == "jns" and route.channel == "tiled" and route.regime == "paper":
            long = runs_of(route.solver, "long", route.fit)
            found.update(_tiling_claims(runs, wa.without_dampings(long, undamped), tile_sizes, long_channels))
            if undamped and route.fit != wa.ENSEMBLE:
                basis = f"{route.solver}, {route.fit} fit"
                found.update(_zero_damping_claims(every, long, zero_damping, basis))
        if route == spectral_route:
            found.update(_spectral_claims(spectra, runs, modes))
        if route == all_routes[0]:  # the headline
            found.update(_sediment_claims(runs))
        for measured_id, value in found.items():
            reported = claim_id(measured_id, route)
            if reported is not None and (BY_ID[reported].section == "jns" or route.field == "paper"):
                measured.setdefault(reported, {})[route] = value
    studies = {"tile_sizes": tile_sizes, "long_channels": long_channels, "zero_damping": zero_damping}
    has_spectra = spectra is not None and bool(spectra.sizes)
    return _by_claim(fixed, measured, studies, has_spectra)


def _by_claim(fixed: dict, measured: dict, studies: dict, has_spectra: bool) -> dict:
    """The measurements claim by claim: the ``fixed`` claims (packings, modes, physical units)
    by the headline, the others by each route that ``measured`` them (else not measured); none
    for a study the config lacks (``studies``: the tile-size, long-channel and zero-damping
    sections) or for spectra without a spectra cube."""
    found = {}
    for claim in CLAIMS:
        if claim.stage in ("packings", "modes", "physical"):
            found[claim.id] = {None: fixed.get(claim.id, NOT_MEASURED)}
            continue
        study = "long_channels" if claim.id == "tiling.vs_long" else "tile_sizes"
        if claim.stage == "tiling" and not studies[study]:
            continue  # the config has no such study
        if claim.stage == "spectral" and not has_spectra:
            continue
        if claim.stage == "zero_damping" and not studies["zero_damping"]:
            continue
        found[claim.id] = measured.get(claim.id) or {None: NOT_MEASURED}
    return found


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


def mode_claims(modes: xr.Dataset) -> dict[str, Measurement]:
    if not modes.sizes.get("mode"):
        return {}
    basis = f"modes at gamma_hat = {float(modes.gamma_hat.min()):g}"
    found = {
        f"modes.beta_exponent.{band}": fitted(ma.mode_exponent(modes, band), basis)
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
    found["modes.crossover_exponent"] = fitted(
        pooled_exponent(measured.P_hat, measured.omega_x), "omega_x of each P_hat"
    )
    largest = float(modes.gamma_hat.max())
    if largest > LOW_DAMPING:
        found["modes.gamma_distortion"] = Measurement(
            ma.mode_damping_change(modes, largest), np.nan, f"gamma_hat = {largest:g} against the smallest"
        )
    spread, bins = ma.pressure_collapse(modes)
    found["modes.pressure_collapse"] = Measurement(
        spread, np.nan, f"{basis}; {bins} bins with 2 pressures or more"
    )
    spread, bins = ma.size_agreement(modes)
    sizes = ", ".join(str(n) for n in sorted(set(modes.N.values.tolist())))
    found["modes.size_agreement"] = Measurement(
        spread, np.nan, f"{basis}; N = {sizes}; {bins} (P_hat, bin) with two N or more"
    )
    below, between = ma.median_by_band(modes, "participation_ratio")
    found["modes.participation"] = Measurement(
        below / between,
        np.nan,
        f"{basis}; median {below:.3g} below omega_c, {between:.3g} between omega_c and 1",
    )
    found["modes.gamma_independence"] = Measurement(
        ma.mode_damping_independence(modes), np.nan, "modes matched by rank in omega"
    )
    return found


def _median_fit(values: pd.Series) -> ExponentFit:
    """A median as an ExponentFit (no standard error of its own: seeds give it one)."""
    values = pd.to_numeric(values, errors="coerce").dropna()
    return ExponentFit(float(values.median()) if len(values) else np.nan, np.nan, len(values), 1)


def _difference(a: ExponentFit, b: ExponentFit) -> ExponentFit:
    """b - a, its standard error from both."""
    return ExponentFit(
        b.exponent - a.exponent,
        math.hypot(b.stderr, a.stderr),
        a.n_points + b.n_points,
        a.n_groups + b.n_groups,
    )


def _crossover_claims(low: pd.DataFrame, basis: str) -> dict[str, Measurement]:
    """The crossover of each (N, seed, P_hat, gamma_hat): where alpha(omega) bends (its median
    omega_x / omega_c), how it moves with gamma_hat (claimed not at all) and with P_hat (as
    P_hat^(1/2))."""
    crossovers = wa.wave_crossovers(low)
    found = {}
    for polarization in ("compression", "shear"):
        sel = crossovers[(crossovers.polarization == polarization) & crossovers.omega_x.notna()]
        tried = int((crossovers.polarization == polarization).sum())
        spread = f"range {sel.ratio.min():.3g} to {sel.ratio.max():.3g}; " if len(sel) else ""
        found[f"{polarization}.crossover"] = Measurement(
            float(sel.ratio.median()) if len(sel) else np.nan,
            np.nan,
            f"{basis}; {spread}a bend in {len(sel)} of {tried} (N, seed, P_hat, gamma_hat)",
        )
        found[f"{polarization}.crossover_gamma"] = replicated(
            lambda c: pooled_exponent(c.gamma_hat, c.ratio, wa.groups_of(c, ["N", "seed", "P_hat"])),
            sel,
            basis,
        )
        found[f"{polarization}.crossover_exponent"] = replicated(
            lambda c: pooled_exponent(c.P_hat, c.omega_x, wa.groups_of(c, ["N", "seed", "gamma_hat"])),
            sel,
            basis,
        )
    return found


def _wave_claims(runs: pd.DataFrame, route: Route) -> dict[str, Measurement]:
    """The wave claims measured on ``runs`` (kept by the route's fit), by their paper ids."""
    basis = f"{route.solver}, {route.fit} fit" + ("" if route.regime == "paper" else ", every gamma_hat")
    basis += f", {route.name}" if route.packings == "imported" else ""
    low = runs if route.regime == "wide" else runs[runs.gamma_hat <= LOW_DAMPING * (1 + 1e-9)]
    top = np.inf if route.regime == "wide" else SCATTERING_TOP
    fits = low[(low.omega_over_omega_c < 1) | (low.omega_hat < top)]  # the exponents' regimes
    found = {} if route.fit == "diffuse" else _speed_claims(runs, low, basis)  # no phase, no speed
    found.update(_attenuation_claims(fits, low, basis))
    if route.fit == "paper":  # per-particle amplitudes and phases
        found.update(_coherence_claims(low, basis))
    if route.field == "coherent":
        found.update(_ioffe_regel_claims(runs, basis))
    if route.fit == "diffuse":
        for polarization in ("compression", "shear"):
            found[f"{polarization}.diffuse_gamma"] = replicated(
                lambda r, p=polarization: wa.gamma_exponent(r, p, "above"), fits, basis
            )
    return found


def _speed_claims(runs: pd.DataFrame, low: pd.DataFrame, basis: str) -> dict[str, Measurement]:
    """The wave speed's claims (its insensitivity to damping and frequency) and the moduli, on
    ``runs`` and their low-damping part ``low``."""
    found = {}
    for polarization in ("compression", "shear"):
        median, largest, cells = wa.speed_damping_sensitivity(runs, polarization)
        found[f"{polarization}.speed_vs_gamma"] = Measurement(
            median, np.nan, f"{basis}; median of {cells} packings x frequencies, largest {largest:.3g}"
        )
        median, largest, cells = wa.speed_frequency_change(low[low.omega_hat <= SCATTERING_TOP], polarization)
        found[f"{polarization}.speed_vs_omega"] = Measurement(
            median, np.nan, f"{basis}; median of {cells} packings x dampings, largest {largest:.3g}"
        )
    fit = wa.moduli(runs)
    found["shear.G0"] = Measurement(fit["G0"], fit["G0_err"], f"{basis}; {fit['n_shear']} pressures")
    found["shear.modulus_exponent"] = fitted(fit["shear_exponent"], basis)
    found["compression.B1_plus_G0"] = Measurement(
        fit["B1_plus_G0"], fit["B1_plus_G0_err"], f"{basis}; {fit['n_compression']} pressures"
    )
    found["compression.modulus_exponent"] = fitted(
        fit["compression_exponent"], f"{basis}; B_0 = {B0_ELLENBROEK}"
    )
    found["compression.B1"] = Measurement(
        fit["B1"], math.hypot(fit["B1_plus_G0_err"], fit["G0_err"]), f"{basis}; B_1 + G_0 minus G_0"
    )
    return found


def exponent_claims(fits: pd.DataFrame, basis: str) -> dict[str, Measurement]:
    """alpha's exponents in gamma_hat and omega_hat, below and above omega_c, of each
    polarization of ``fits``, seeds as replicates (:func:`replicated`)."""
    found = {}
    for polarization in ("compression", "shear"):
        for which in ("below", "above"):
            found[f"{polarization}.alpha_gamma.{which}"] = replicated(
                lambda r, p=polarization, w=which: wa.gamma_exponent(r, p, w), fits, basis
            )
            found[f"{polarization}.alpha_omega.{which}"] = replicated(
                lambda r, p=polarization, w=which: wa.omega_exponent(r, p, w), fits, basis
            )
    return found


def _attenuation_claims(fits: pd.DataFrame, low: pd.DataFrame, basis: str) -> dict[str, Measurement]:
    """The attenuation laws' claims: exponents in gamma_hat and omega_hat, the crossover, the
    pressure residuals and the ratios, on the exponents' regimes ``fits`` (crossover: ``low``)."""
    found = exponent_claims(fits, basis)
    found.update(_crossover_claims(low, basis))
    at_ratio = {"frequency": "omega_over_omega_c"}
    found["compression.pressure_residual"] = replicated(
        lambda r: wa.pressure_residual(r, **at_ratio), fits, basis
    )
    found["compression.pressure_residual.above"] = replicated(
        lambda r: wa.pressure_residual(r, which="above", **at_ratio), fits, basis
    )
    found["shear.pressure_residual"] = replicated(
        lambda r: wa.pressure_residual(r, "shear", **at_ratio), fits, basis
    )
    found["compression.pressure_residual_text"] = replicated(wa.pressure_residual, fits, basis)
    found["b_minus_a"] = replicated(
        lambda r: _difference(
            wa.gamma_exponent(r, "shear", "above"), wa.gamma_exponent(r, "compression", "above")
        ),
        fits,
        basis,
    )
    found["shear_over_compression.below"] = replicated(
        lambda r: _median_fit(wa.polarization_ratio(wa.regime(r, "below")).ratio),
        fits,
        f"{basis}; matched runs",
    )
    found["silicone.alpha_ratio"] = replicated(
        lambda r: _median_fit(wa.damping_ratio(wa.regime(r, "above"), SILICONE_VISCOSITY_RATIO).ratio),
        fits,
        f"{basis}; matched runs",
    )
    return found


def _coherence_claims(low: pd.DataFrame, basis: str) -> dict[str, Measurement]:
    """The per-particle fit's coherence claims (transverse ratio, phase R^2) below and above
    omega_c."""
    found = {}
    for polarization in ("compression", "shear"):
        # the phase coherence as Figs. 7-8 draw it: phases unwrapped particle by particle
        phase = (
            "r2_phase_particles" if low.get("r2_phase_particles", pd.Series()).notna().any() else "r2_phase"
        )
        for name, column in (("transverse_ratio", "transverse_ratio"), ("phase_coherence", phase)):
            below, above = wa.regime_medians(low, polarization, column)
            found[f"{polarization}.{name}"] = Measurement(
                above, np.nan, f"{basis}; {column}; median below {below:.3g}", extra=below
            )
    return found


def _ioffe_regel_claims(runs: pd.DataFrame, basis: str) -> dict[str, Measurement]:
    """The coherent field's Ioffe-Regel frequencies over omega_c, per polarization."""
    found = {}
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
    return found


def _against_seeds(values: pd.DataFrame, cell: list[str], relative: bool, floor: float) -> Measurement:
    """The spread of ``values`` across tile sizes over its spread across seeds (at least ``floor``)."""
    found = wa.spreads(values, cell, relative)
    (across_n, cells_n), (across_seeds, cells_seeds) = found["N"], found["seed"]
    baseline = max(across_seeds, floor) if np.isfinite(across_seeds) else floor
    return Measurement(
        across_n / baseline,
        np.nan,
        f"across N {across_n:.3g} ({cells_n} groups), across seeds {across_seeds:.3g} ({cells_seeds} groups)",
    )


def _tiling_claims(
    tiled: pd.DataFrame, long: pd.DataFrame, tile_sizes: dict | None, long_channels: dict | None
) -> dict[str, Measurement]:
    """The tile-size study's agreement across N against the seeds' scatter (alpha, its omega
    exponents, the crossover), and each width's tiles against its long packings."""
    found = {}
    if tile_sizes:
        where = f"P_hat = {tile_sizes['P_hat']:g}, gamma_hat = {tile_sizes['gamma_hat']:g}"
        at = wa.runs_at(tiled, tile_sizes["P_hat"], tile_sizes["gamma_hat"])
        at = at[at.N.isin(tile_sizes["N"])]

        def add(name: str, values: pd.DataFrame, cell: list[str], relative: bool, floor: float) -> None:
            measured = _against_seeds(values, cell, relative, floor)
            found[f"tiling.{name}"] = Measurement(measured.value, np.nan, f"{measured.basis}; {where}")

        add(
            "alpha_spread",
            at.assign(value=at.alpha_hat),
            ["polarization", "omega_over_omega_c"],
            True,
            SPREAD_FLOOR,
        )
        for which in ("below", "above"):
            exponents = pd.DataFrame(
                [
                    {
                        "polarization": p,
                        "N": n,
                        "seed": seed,
                        "value": wa.omega_exponent(g, p, which).exponent,
                    }
                    for (p, n, seed), g in at.groupby(["polarization", "N", "seed"])
                ],
                columns=["polarization", "N", "seed", "value"],
            )
            add(f"alpha_omega_spread.{which}", exponents, ["polarization"], False, EXPONENT[0])
        crossovers = wa.wave_crossovers(at).rename(columns={"ratio": "value"})
        for polarization in ("compression", "shear"):
            sel = crossovers[crossovers.polarization == polarization]
            add(f"{polarization}_crossover_spread", sel, ["polarization"], True, SPREAD_FLOOR)
    if long_channels:
        found["tiling.vs_long"] = tiling_vs_long(tiled, long, long_channels)
    return found


def tiling_vs_long(tiled: pd.DataFrame, long: pd.DataFrame, long_channels: dict) -> Measurement:
    """Tiles against one long packing as wide (:func:`jns.analysis.wave_scaling.layout_ratio`):
    the median |alpha_tiled / alpha_long - 1| of each width of ``long_channels``, the worst."""
    medians = {}
    for n in long_channels["N"]:
        ratios = [
            wa.layout_ratio(tiled, long, n, p_hat, gamma_hat).ratio
            for p_hat in long_channels["P_hat"]
            for gamma_hat in long_channels["gamma_hat"]
        ]
        ratio = pd.concat(ratios) if ratios else pd.Series(dtype=float)
        medians[n] = float(np.median(np.abs(ratio - 1))) if len(ratio) else np.nan
    finite = {n: m for n, m in medians.items() if np.isfinite(m)}
    return Measurement(
        max(finite.values()) if finite else np.nan,
        np.nan,
        ", ".join(f"N = {n}: {m:.3g}" for n, m in medians.items())
        + f" over P_hat {', '.join(f'{p:g}' for p in long_channels['P_hat'])} and gamma_hat "
        + ", ".join(f"{g:g}" for g in long_channels["gamma_hat"]),
    )


def _zero_damping_claims(
    tiled: pd.DataFrame, long: pd.DataFrame, zero: dict, basis: str
) -> dict[str, Measurement]:
    """alpha without damping over alpha at the waves' smallest gamma_hat, on tiles and untiled."""
    found = {}
    dampings = sorted(zero["gamma_hat"])
    for channel, runs in (("tiled", tiled), ("untiled", long)):
        above_zero = runs[runs.gamma_hat > max(dampings)].gamma_hat
        if above_zero.empty:
            continue
        reference = float(above_zero.min())
        for which in ("below", "above"):
            sel = wa.regime(runs, which)
            medians = {
                g: float(pairs.ratio.median())
                if len(pairs := wa.damping_pairs(sel, [(reference, g)]))
                else np.nan
                for g in dampings
            }
            found[f"zero_damping.{channel}.{which}"] = Measurement(
                medians[dampings[0]],
                np.nan,
                f"{basis}; against gamma_hat = {reference:g}; "
                + ", ".join(f"gamma_hat = {g:g}: {m:.3g}" for g, m in medians.items()),
            )
    return found


def _spectral_claims(
    spectra: xr.Dataset | None, waves: pd.DataFrame, modes: xr.Dataset
) -> dict[str, Measurement]:
    """The mode-to-wave link (headline waves against the spectra and the modes), the scattering
    width's Rayleigh exponent, its share below omega_c, and the normal-dashpot control."""
    if spectra is None or not spectra.sizes:
        return {}
    from jns.analysis import line_widths as sa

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
    found["spectral.rayleigh"] = fitted(sa.rayleigh_exponent(split), "full dashpots, beta_0 of each line")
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


def _sediment_claims(waves: pd.DataFrame) -> dict[str, Measurement]:
    """The headline's prediction for the paper's sand against published measurements
    (:func:`jns.analysis.sediment.compare`)."""
    from jns.analysis import sediment as sd

    curves = sd.prediction_curves(waves, Sediment())
    if not len(curves):
        return {}
    found = sd.compare(curves, Sediment())
    errors = sd.seed_errors(waves, Sediment())
    grid = ", ".join(f"gamma_hat = {g:g}: {r:.3g}" for g, r in found.mismatch.items())
    at = f"compression at P_hat = {found.p_hat:g}, f_c = {found.f_c:.4g} Hz"
    matched = f"at gamma_hat = {found.gamma_match:.3g}"
    return {
        "sediment.gamma_match": Measurement(
            found.gamma_match,
            errors["gamma_match"],
            f"{at}; predicted over measured alpha ({found.measured_below_db:.3g} dB/m) at "
            f"{found.below_hz:.0f} Hz: {grid or 'none'}",
        ),
        "sediment.above_ratio": Measurement(
            found.above_ratio,
            errors["above_ratio"],
            f"{at}; {matched}: {found.predicted_above_db:.3g} dB/m predicted, "
            f"{found.measured_above_db:.3g} dB/m measured at {found.above_hz:.0f} Hz",
        ),
        "sediment.slope_below": Measurement(
            found.slope_below,
            errors["slope_below"],
            f"{at}; {matched}; measured {found.measured_slope_below:g}",
        ),
        "sediment.slope_above": Measurement(
            found.slope_above,
            errors["slope_above"],
            f"{at}; {matched}; measured {found.measured_slope_above:g}",
        ),
    }


def _physical_claims() -> dict[str, Measurement]:
    return {
        "physical.f_c": Measurement(
            crossover_frequency(Sediment()), np.nan, "jns fc, the paper's formula and parameters"
        ),
        "physical.f_c_hertz": Measurement(
            crossover_frequency(Sediment(), "hertz"), np.nan, "jns fc --prefactor hertz"
        ),
    }
