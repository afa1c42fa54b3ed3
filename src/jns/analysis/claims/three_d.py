"""The 3D claims table: the paper's 2D claims asked again of a 3D study (pure).

The paper studies 2D disk packings; a 3D study (``packings.dim: 3``) asks each of its claims
again where the claim applies to spheres (the damped modes' laws, the attenuation laws below
and above omega_c, the crossover at omega_c, the moduli and the wave speed), beside the 3D
jamming anchors of the literature (phi_J, z_c = 2 d = 6, Delta z ~ P_hat^(1/2)) and the 3D
Rayleigh exponent of the scattering width (d + 1 = 4, against 3 in 2D). Each row
(:data:`CLAIMS_3D`) gives the paper's 2D rule where it states one, the 3D expectation with
its source (a paper, or "the 2D claim asked again" where no 3D value is known), jns' value and
its verdict by the 2D table's rules (:func:`jns.analysis.claims.verdict`: reproduced, partly,
not reproduced, inconclusive, not measured), so that a 2D law that fails in 3D is said so.

The two shear polarizations of 3D (``shear``, along y, and ``2``, along z) are the same wave in
an isotropic packing: the statistics pool them (:func:`jns.analysis.wave_scaling.pooled_shears`),
their files stay apart.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd
import xarray as xr

from jns.analysis import wave_scaling as wa
from jns.analysis.claims.measure import (
    NOT_MEASURED,
    Measurement,
    exponent_claims,
    fitted,
    mode_claims,
    tiling_vs_long,
)
from jns.analysis.claims.verdicts import verdict
from jns.analysis.scaling import pooled_exponent, prefactor_fit
from jns.analysis.wave_scaling import pooled_shears
from jns.packings.physics import PHI_J_SPHERES, isostatic_z  # PHI_J_SPHERES: O'Hern et al. 2003
from jns.paper_claims import BY_ID, EXPONENT, LOW_DAMPING, SCATTERING_TOP

OHERN = "O'Hern, Silbert, Liu & Nagel, PRE 68, 011306 (2003)"
SILBERT = "Silbert, Liu & Nagel, PRL 95, 098301 (2005)"
RAYLEIGH_3D = "Rayleigh scattering, Gamma ~ Omega^(d+1): Mizuno, Shiba & Ikeda, PNAS 114, E9767 (2017)"
AGAIN = "the 2D claim asked again (no 3D value known)"


@dataclass(frozen=True)
class Claim3D:
    """A claim of the 3D table: ``statement``; ``rule_2d``, the paper's 2D claim (None where
    it states none); ``expected``, the 3D expectation and its source; ``rule``, the 3D verdict
    rule (:mod:`jns.paper_claims`' kinds)."""

    id: str
    statement: str
    rule_2d: str | None
    expected: str
    rule: tuple


def _paper(claim_id: str) -> str:
    return f"{BY_ID[claim_id].paper} [{claim_id}]"


def _again(claim_id: str, statement: str, expected: str = AGAIN) -> Claim3D:
    """A 2D claim asked again in 3D by its own rule."""
    return Claim3D(claim_id, statement, _paper(claim_id), expected, BY_ID[claim_id].rule)


CLAIMS_3D: tuple[Claim3D, ...] = (
    Claim3D(
        "packings.phi_J",
        "phi at P_hat -> 0 (linear fit of phi against P_hat)",
        _paper("packings.phi_J"),
        f"{PHI_J_SPHERES} for 1:1.4 spheres ({OHERN}); 0.64-0.65",
        ("value", PHI_J_SPHERES, 0.01, 0.02),
    ),
    Claim3D(
        "packings.z_c",
        "contact number z at P_hat -> 0 (linear fit of z against P_hat^(1/2))",
        None,
        f"z_c = 2 d = 6, isostatic ({OHERN})",
        ("value", 6.0, 0.15, 0.4),
    ),
    Claim3D(
        "packings.delta_z",
        "exponent of Delta z = z - z_iso(N) in P_hat (z_iso = 2 (3 (N - 1) + 1) / N)",
        None,
        f"1/2 (Delta z ~ Delta phi^(1/2), P ~ Delta phi for harmonic contacts; {OHERN})",
        ("value", 0.5, *EXPONENT),
    ),
    _again(
        "modes.beta_exponent.below",
        "modes: exponent of beta/gamma in omega below omega_c",
        "2: a plane wave's dashpot loss ~ gamma k^2 in any dimension (the paper's argument)",
    ),
    _again("modes.beta_exponent.between", "modes: exponent of beta/gamma in omega, omega_c to 1"),
    _again("modes.beta_exponent.above", "modes: exponent of beta/gamma in omega above 1"),
    _again(
        "modes.crossover",
        "modes: crossover omega_x / P_hat^(1/2) (median over P_hat)",
        f"about 1: omega* ~ Delta z ~ P_hat^(1/2) in 3D ({SILBERT})",
    ),
    _again(
        "modes.crossover_exponent",
        "modes: exponent of omega_x in P_hat",
        f"1/2 (omega* ~ Delta z; {SILBERT})",
    ),
    *(
        _again(f"{p}.alpha_omega.below", f"{p}: exponent of alpha in omega_hat below omega_c")
        for p in ("compression", "shear")
    ),
    *(
        _again(f"{p}.alpha_gamma.below", f"{p}: exponent of alpha in gamma_hat <= 0.1 below omega_c")
        for p in ("compression", "shear")
    ),
    *(
        _again(f"{p}.alpha_gamma.above", f"{p}: exponent of alpha in gamma_hat <= 0.1, omega_c to 1")
        for p in ("compression", "shear")
    ),
    *(
        _again(f"{p}.alpha_omega.above", f"{p}: exponent of alpha in omega_hat, omega_c to 1")
        for p in ("compression", "shear")
    ),
    *(
        _again(f"{p}.crossover", f"{p}: the bend of alpha(omega) over omega_c (median)")
        for p in ("compression", "shear")
    ),
    _again("shear.G0", "shear modulus G_0: c^2 rho = G_0 P_hat^(1/2) (rho: particles per d^3)"),
    _again(
        "shear.modulus_exponent",
        "shear: exponent of c^2 rho in P_hat",
        f"1/2 (G ~ Delta phi^(1/2) ~ P^(1/2); {OHERN})",
    ),
    Claim3D(
        "shear.speed_exponent",
        "shear: exponent of the wave speed c_hat in P_hat (low-frequency limit)",
        "1/4 (c = (G / rho)^(1/2), G ~ P^(1/2); Results: wave speed, Fig. 5)",
        f"1/4 (G ~ P^(1/2); {OHERN})",
        ("value", 0.25, 0.05, 0.1),
    ),
    Claim3D(
        "compression.B1_plus_G0",
        "B_1 + G_0: c^2 rho = B_0 + (B_1 + G_0) P_hat^(1/2), B_0 fitted (no 3D B_0 to fix)",
        _paper("compression.B1_plus_G0"),
        AGAIN,
        BY_ID["compression.B1_plus_G0"].rule,
    ),
    Claim3D(
        "spectral.rayleigh",
        "exponent of the scattering width beta_0 in Omega below omega_c",
        _paper("spectral.rayleigh"),
        f"4 = d + 1 ({RAYLEIGH_3D})",
        ("value", 4.0, *EXPONENT),
    ),
    Claim3D(
        "tiling.vs_long",
        "tiles against one long packing as wide (median |alpha_tiled / alpha_long - 1|, worst width)",
        f"{BY_ID['tiling.vs_long'].paper} [tiling.vs_long]",
        "small if the tiling is harmless (the paper's channels are tiled); no 3D value known",
        BY_ID["tiling.vs_long"].rule,
    ),
)
BY_ID_3D = {claim.id: claim for claim in CLAIMS_3D}


def packing_measurements(packings: pd.DataFrame) -> dict[str, Measurement]:
    """phi_J (phi against P_hat), z_c (z against P_hat^(1/2)) and the exponent of Delta z."""
    if len(packings) < 2:
        return {}
    basis = f"{len(packings)} packings"
    p, root = packings.P_hat.to_numpy(float), np.sqrt(packings.P_hat.to_numpy(float))
    found = {}
    for name, x, y in (("phi_J", p, packings.phi), ("z_c", root, packings.z_mean)):
        y = np.asarray(y, float)
        if len(packings) > 3:  # a covariance needs more points than parameters + 1
            (_, intercept), covariance = np.polyfit(x, y, 1, cov=True)
            error = float(np.sqrt(covariance[1, 1]))
        else:
            intercept, error = np.polyfit(x, y, 1)[1], np.nan
        found[f"packings.{name}"] = Measurement(float(intercept), error, basis)
    # each packing's own z_iso (its N without rattlers), one law for every size
    excess = packings.z_mean.to_numpy(float) - isostatic_z(packings.N.to_numpy(float), 3)
    found["packings.delta_z"] = fitted(pooled_exponent(p, excess), basis)
    return found


def mode_measurements(modes: xr.Dataset) -> dict[str, Measurement]:
    """The modes' exponents by band, their crossover over omega_c and its exponent in P_hat
    (:func:`jns.analysis.claims.measure.mode_claims`, the 2D table's)."""
    return {key: value for key, value in mode_claims(modes).items() if key in BY_ID_3D}


def wave_measurements(runs: pd.DataFrame, basis: str) -> dict[str, Measurement]:
    """The attenuation laws (exponents below and above omega_c, the crossover) and the moduli
    and speed of the waves ``runs`` (jns.analysis.wave_scaling.kept_runs), the shears pooled."""
    if not len(runs):
        return {}
    low = runs[runs.gamma_hat <= LOW_DAMPING * (1 + 1e-9)]
    fits = pooled_shears(low[(low.omega_over_omega_c < 1) | (low.omega_hat < SCATTERING_TOP)])
    found = exponent_claims(fits, basis)
    crossovers = pooled_shears(wa.wave_crossovers(low))  # each shear's own curve, then pooled
    for p in ("compression", "shear"):
        sel = crossovers[(crossovers.polarization == p) & crossovers.omega_x.notna()]
        tried = int((crossovers.polarization == p).sum())
        found[f"{p}.crossover"] = Measurement(
            float(sel.ratio.median()) if len(sel) else np.nan,
            np.nan,
            f"{basis}; a bend in {len(sel)} of {tried} (polarization, N, seed, P_hat, gamma_hat)",
        )
    found.update(speed_measurements(pooled_shears(runs), basis))
    return found


def speed_measurements(runs: pd.DataFrame, basis: str) -> dict[str, Measurement]:
    """G_0, the exponents of the shear modulus and speed in P_hat, and B_1 + G_0 with B_0 free,
    from the low-frequency, low-damping speeds (jns.analysis.wave_scaling.low_limit_speeds)."""
    shear, compression = (wa.low_limit_speeds(runs, p) for p in ("shear", "compression"))
    found = {}
    enough = len(shear) >= wa.MODULI_MIN_PRESSURES
    where = f"{basis}; {len(shear)} pressures"
    if enough:
        g0, g0_err = prefactor_fit(shear.P_hat, shear.modulus, 0.5)
        found["shear.G0"] = Measurement(g0, g0_err, where)
        found["shear.modulus_exponent"] = fitted(pooled_exponent(shear.P_hat, shear.modulus), where)
        found["shear.speed_exponent"] = fitted(pooled_exponent(shear.P_hat, shear.c_hat), where)
    if len(compression) >= wa.MODULI_MIN_PRESSURES:
        x, y = np.sqrt(compression.P_hat.to_numpy(float)), compression.modulus.to_numpy(float)
        if len(x) > 3:
            (slope, b0), covariance = np.polyfit(x, y, 1, cov=True)
            error = float(np.sqrt(covariance[0, 0]))
        else:
            (slope, b0), error = np.polyfit(x, y, 1), np.nan
        found["compression.B1_plus_G0"] = Measurement(
            float(slope), error, f"{basis}; {len(x)} pressures; B_0 fitted: {b0:.3g}"
        )
    return found


def spectral_measurements(spectra: xr.Dataset | None) -> dict[str, Measurement]:
    """The Rayleigh exponent of the scattering width (every polarization pooled)."""
    if spectra is None or not spectra.sizes:
        return {}
    from jns.analysis import line_widths as sa

    split = sa.damping_split(sa.lines(spectra))
    return {"spectral.rayleigh": fitted(sa.rayleigh_exponent(split), "full dashpots, beta_0 of each line")}


COLUMNS = ["id", "statement", "paper_2d", "expected_3d", "value", "uncertainty", "verdict", "basis"]


def claims_3d(
    runs: pd.DataFrame,
    modes: xr.Dataset,
    packings: pd.DataFrame,
    spectra: xr.Dataset | None = None,
    basis: str = "frequency, paper fit",
    long: pd.DataFrame | None = None,
    long_channels: dict | None = None,
) -> pd.DataFrame:
    """One row per claim of :data:`CLAIMS_3D`: the paper's 2D rule, the 3D expectation, the
    value jns measured (``runs``: the headline waves, jns.analysis.wave_scaling.kept_runs of the 3D
    waves cube; ``modes``, ``packings``: its modes cube and packing summary; ``spectra``: its
    spectra cube; ``long``: the same fits on the untiled route's long packings, ``long_channels``
    its config section) with its uncertainty, verdict and basis."""
    found = {
        **packing_measurements(packings),
        **mode_measurements(modes),
        **wave_measurements(runs, basis),
        **spectral_measurements(spectra),
    }
    if long is not None and len(long) and long_channels:
        found["tiling.vs_long"] = tiling_vs_long(pooled_shears(runs), pooled_shears(long), long_channels)
    rows = []
    for claim in CLAIMS_3D:
        f = found.get(claim.id, NOT_MEASURED)
        rows.append(
            {
                "id": claim.id,
                "statement": claim.statement,
                "paper_2d": claim.rule_2d or "",
                "expected_3d": claim.expected,
                "value": f.value,
                "uncertainty": f.stderr,
                "verdict": verdict(claim.rule, f.value, f.stderr),
                "basis": f.basis,
            }
        )
    return pd.DataFrame(rows, columns=COLUMNS)


def _number(value: float, stderr: float) -> str:
    if not math.isfinite(value):
        return "n/a"
    return f"{value:.3g} +- {stderr:.2g}" if math.isfinite(stderr) else f"{value:.3g}"


def claims_3d_markdown(table: pd.DataFrame) -> str:
    """The 3D claims table in Markdown: a tally, then one row per claim."""
    counts = table.verdict.value_counts()
    tally = ", ".join(f"{counts[v]} {v}" for v in counts.index)
    lines = [
        "# The paper's claims in 3D",
        "",
        "Each 2D claim of the paper asked again of the 3D study (sphere packings), beside the 3D "
        "jamming anchors and the 3D Rayleigh exponent (jns.analysis.claims.three_d).",
        "",
        f"Verdicts: {tally}.",
        "",
        "| claim | the paper (2D) | expected in 3D | jns (3D) | verdict |",
        "| --- | --- | --- | --- | --- |",
    ]
    for row in table.itertuples():
        lines.append(
            f"| {row.statement} | {row.paper_2d or '-'} | {row.expected_3d} | "
            f"{_number(row.value, row.uncertainty)} ({row.basis}) | {row.verdict} |"
        )
    return "\n".join(lines) + "\n"
