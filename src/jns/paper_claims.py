"""The paper's quantitative claims as data: one record per claim, with a stable id.

Each :class:`Claim` states what the paper says (``paper``, as text), where it says it
(``where``), and the rule that turns a measurement into a verdict (``rule``, read by
:func:`jns.analysis.claims.verdict`):

* ``("value", v)``: a number v (an exponent, a modulus);
* ``("interval", low, high)``: low < measured < high;
* ``("bound", high)``: measured < high;
* ``("small", reproduced_below, partly_below)``: a change or a spread claimed small;
* ``("factor",)``: a ratio claimed to be 1, reproduced within a factor 2, partly within 4.

``stage`` says what the claim is measured from: ``packings``, ``modes``, ``waves`` (by every
route of the claims table), ``coherent`` or ``diffuse`` (only by the wave routes of that fit),
``tiling`` (the tile-size and long-channel studies), ``spectral`` (the spectra, beside the
headline waves and the modes) or ``physical``. The paper's values that
other modules use as references or starting guesses are the constants below; nothing else in
jns types them.
"""

from __future__ import annotations

from dataclasses import dataclass

# the paper's packings: phi = PHI_J + PHI_SLOPE P_hat (Methods, packing generation)
PHI_J = 0.84
PHI_SLOPE = 0.86
# the paper's moduli (Fig. 5): c^2 phi F = G_0 P^(1/2) (shear), B_0 + (B_1 + G_0) P^(1/2) (compression)
G0 = 0.723
B1_PLUS_G0 = 1.55
B0_ELLENBROEK = 0.34  # the zero-pressure bulk modulus, held fixed (Ellenbroek et al.)
# the paper's low-damping regime (Results, modes): each mode's beta proportional to gamma_hat
LOW_DAMPING = 0.1
F_C_SAND = 2030.0  # Hz, the crossover frequency of water-saturated silica sand (Discussion)


@dataclass(frozen=True)
class Claim:
    id: str
    statement: str
    paper: str
    rule: tuple
    where: str
    stage: str


CLAIMS: tuple[Claim, ...] = (
    Claim(
        "packings.phi_J",
        "phi at P_hat -> 0 (linear fit of phi against P_hat)",
        f"{PHI_J}",
        ("value", PHI_J),
        "Methods: packing generation",
        "packings",
    ),
    Claim(
        "packings.phi_slope",
        "d phi / d P_hat",
        f"{PHI_SLOPE}",
        ("value", PHI_SLOPE),
        "Methods: packing generation",
        "packings",
    ),
    Claim(
        "modes.beta_exponent.below",
        "modes: exponent of beta/gamma in omega below omega_c",
        "2",
        ("value", 2.0),
        "Results: damped modes, Fig. 3a",
        "modes",
    ),
    Claim(
        "modes.beta_exponent.between",
        "modes: exponent of beta/gamma in omega between omega_c and 1",
        "a < 1",
        ("bound", 1.0),
        "Results: damped modes, Fig. 3a",
        "modes",
    ),
    Claim(
        "modes.beta_exponent.above",
        "modes: exponent of beta/gamma in omega above 1",
        "1",
        ("value", 1.0),
        "Results: damped modes, Fig. 3a",
        "modes",
    ),
    Claim(
        "modes.crossover",
        "modes: crossover omega_x / P_hat^(1/2) (median over P_hat)",
        "1 (omega_x = P_hat^(1/2))",
        ("factor",),
        "Results: damped modes, Fig. 3a",
        "modes",
    ),
    Claim(
        "modes.crossover_exponent",
        "modes: exponent of the crossover frequency omega_x in P_hat",
        "1/2",
        ("value", 0.5),
        "Results: damped modes, Fig. 3a",
        "modes",
    ),
    Claim(
        "modes.gamma_independence",
        "modes: beta/gamma independent of gamma_hat at low damping (median relative "
        "change, two smallest gamma_hat)",
        "indistinguishable at gamma_hat = 0.001 and 0.01",
        ("small", 0.05, 0.2),
        "Results: damped modes, Fig. 4",
        "modes",
    ),
    Claim(
        "compression.speed_vs_gamma",
        "compression: c_hat insensitive to gamma_hat <= 0.1 below omega_c (median relative change)",
        "largely insensitive",
        ("small", 0.05, 0.15),
        "Results: wave speed, Fig. 5a",
        "waves",
    ),
    Claim(
        "shear.speed_vs_gamma",
        "shear: c_hat insensitive to gamma_hat <= 0.1 below omega_c (median relative change)",
        "largely insensitive",
        ("small", 0.05, 0.15),
        "Results: wave speed, Fig. 5a",
        "waves",
    ),
    Claim(
        "shear.G0",
        "shear modulus G_0 / kappa (c^2 phi F = G_0 P^(1/2))",
        f"{G0}",
        ("value", G0),
        "Results: wave speed, Fig. 5b",
        "waves",
    ),
    Claim(
        "shear.modulus_exponent",
        "shear: exponent of c^2 phi F in P_hat",
        "1/2",
        ("value", 0.5),
        "Results: wave speed, Fig. 5b",
        "waves",
    ),
    Claim(
        "compression.B1_plus_G0",
        f"(B_1 + G_0) / kappa with B_0 = {B0_ELLENBROEK} fixed",
        f"{B1_PLUS_G0}",
        ("value", B1_PLUS_G0),
        "Results: wave speed, Fig. 5c",
        "waves",
    ),
    Claim(
        "compression.alpha_gamma.below",
        "compression: exponent of alpha in gamma_hat below omega_c",
        "1",
        ("value", 1.0),
        "Results: attenuation vs damping, Fig. 6",
        "waves",
    ),
    Claim(
        "shear.alpha_gamma.below",
        "shear: exponent of alpha in gamma_hat below omega_c",
        "1",
        ("value", 1.0),
        "Results: attenuation vs damping, Fig. 6",
        "waves",
    ),
    Claim(
        "compression.alpha_gamma.above",
        "compression: exponent of alpha in gamma_hat above omega_c",
        "0 <= b <~ a < 1 (nearly independent of gamma)",
        ("interval", -0.1, 1.0),
        "Results: attenuation vs damping, Fig. 10",
        "waves",
    ),
    Claim(
        "shear.alpha_gamma.above",
        "shear: exponent of alpha in gamma_hat above omega_c",
        "1/3 < a < 1",
        ("interval", 1 / 3, 1.0),
        "Results: attenuation vs damping, Fig. 9",
        "waves",
    ),
    Claim(
        "compression.alpha_omega.below",
        "compression: exponent of alpha in omega_hat below omega_c",
        "2",
        ("value", 2.0),
        "Results: attenuation vs frequency, Fig. 10",
        "waves",
    ),
    Claim(
        "shear.alpha_omega.below",
        "shear: exponent of alpha in omega_hat below omega_c",
        "2",
        ("value", 2.0),
        "Results: attenuation vs frequency, Fig. 9",
        "waves",
    ),
    Claim(
        "compression.alpha_omega.above",
        "compression: exponent of alpha in omega_hat above omega_c",
        "1",
        ("value", 1.0),
        "Results: attenuation vs frequency, Fig. 10",
        "waves",
    ),
    Claim(
        "shear.alpha_omega.above",
        "shear: exponent of alpha in omega_hat above omega_c",
        "1 (Discussion; 4/3 in Fig. 9)",
        ("value", 1.0),
        "Results: attenuation vs frequency, Fig. 9",
        "waves",
    ),
    Claim(
        "compression.crossover",
        "compression: crossover omega_x / omega_c of alpha (the omega^2 law below meets "
        "the omega law above; median)",
        "1 (omega_x = P_hat^(1/2))",
        ("factor",),
        "Abstract; Fig. 10",
        "waves",
    ),
    Claim(
        "shear.crossover",
        "shear: crossover omega_x / omega_c of alpha (the omega^2 law below meets the omega law "
        "above; median)",
        "1 (omega_x = P_hat^(1/2))",
        ("factor",),
        "Abstract; Fig. 9",
        "waves",
    ),
    Claim(
        "compression.pressure_residual",
        "compression: exponent of P_hat in alpha / (gamma omega^2) below omega_c (the text's alpha ~ gamma omega^2 P^(1/4))",
        "1/4",
        ("value", 0.25),
        "Results: attenuation vs frequency; Discussion",
        "waves",
    ),
    Claim(
        "compression.pressure_residual_figure",
        "compression: exponent of P_hat in alpha / (gamma (omega / omega_c)^2) below omega_c (Fig. 10's collapse against omega / omega_c)",
        "1/4",
        ("value", 0.25),
        "Results: attenuation vs frequency, Fig. 10",
        "waves",
    ),
    Claim(
        "b_minus_a",
        "b - a (compression minus shear gamma_hat exponent above omega_c)",
        "b <~ a (<= 0)",
        ("bound", 1e-12),
        "Results: attenuation vs damping",
        "waves",
    ),
    Claim(
        "compression.transverse_ratio",
        "compression: transverse ratio A_perp / A_par above omega_c (median; below in the basis)",
        "A_perp << A_par below, A_perp ~ A_par above",
        ("transverse",),
        "Results: Figs. 7 and 8",
        "waves",
    ),
    Claim(
        "shear.transverse_ratio",
        "shear: transverse ratio A_perp / A_par above omega_c (median; below in the basis)",
        "A_perp << A_par below, A_perp ~ A_par above",
        ("transverse",),
        "Results: Figs. 7 and 8",
        "waves",
    ),
    *(
        Claim(
            f"{polarization}.ioffe_regel",
            f"{polarization}: Ioffe-Regel frequency omega_IR / omega_c (coherent "
            "k / alpha falls to pi; median over P_hat)",
            "1 (the crossover at omega_c = P_hat^(1/2))",
            ("factor",),
            "Abstract (its crossover frequency); not measured by the paper",
            "coherent",
        )
        for polarization in ("compression", "shear")
    ),
    *(
        Claim(
            f"{polarization}.diffuse_gamma",
            f"{polarization}: exponent of the diffuse field's alpha in gamma_hat above omega_c",
            "1/2 (diffusion theory, not the paper)",
            ("value", 0.5),
            "not the paper's: absorption length sqrt(D tau_a), tau_a ~ 1/gamma",
            "diffuse",
        )
        for polarization in ("compression", "shear")
    ),
    Claim(
        "tiling.alpha_spread",
        "tile sizes agree (median relative spread of alpha_hat across N)",
        "gave consistent results",
        ("small", 0.1, 0.25),
        "Methods: wave propagation (tiles of N = 100, 400, 1600)",
        "tiling",
    ),
    Claim(
        "tiling.compression_crossover_spread",
        "compression: crossover omega_x / omega_c the same for every tile size (relative spread across N)",
        "gave consistent results",
        ("small", 0.1, 0.25),
        "Methods: wave propagation",
        "tiling",
    ),
    Claim(
        "tiling.shear_crossover_spread",
        "shear: crossover omega_x / omega_c the same for every tile size (relative spread across N)",
        "gave consistent results",
        ("small", 0.1, 0.25),
        "Methods: wave propagation",
        "tiling",
    ),
    Claim(
        "tiling.vs_long",
        "tiles against one long packing of the same width (median |alpha_tiled / alpha_long - 1|, "
        "worst width)",
        "tiling assumed harmless",
        ("small", 0.1, 0.25),
        "Methods: wave propagation",
        "tiling",
    ),
    *(
        Claim(
            f"link.{road}.{which}",
            f"{what} over alpha of the driven wave {which} omega_c (median)",
            "1 (the paper's argument: the damped modes set the attenuation; not tested there)",
            ("factor",),
            "Discussion (the mode-to-wave link)",
            "spectral",
        )
        for road, what in (
            ("spectral", "alpha_spectral = beta / v_g of the spectral lines"),
            ("modes", "beta / v_g of the damped modes near omega"),
        )
        for which in ("below", "above")
    ),
    Claim(
        "spectral.rayleigh",
        "exponent of the scattering width beta_0 (beta_spectral at gamma_hat -> 0) in Omega below omega_c",
        "3 (not the paper's: 2D Rayleigh scattering; Kapteijns et al., Gelin et al. with a log)",
        ("value", 3.0),
        "not the paper's: glass and jamming literature",
        "spectral",
    ),
    Claim(
        "spectral.damping_share",
        "scattering share beta_0 / beta_spectral below omega_c at the largest gamma_hat "
        "of the spectra (median)",
        "about 0 (alpha ~ gamma omega^2 below omega_c: damping alone)",
        ("small", 0.1, 0.25),
        "Results: attenuation vs damping, Fig. 6",
        "spectral",
    ),
    Claim(
        "spectral.gamma_ratio",
        "driven waves' alpha(gamma_2) / alpha(gamma_1) below omega_c over the ratio predicted by "
        "the spectral split (beta_0 + beta_1 gamma_2) / (beta_0 + beta_1 gamma_1) of the same "
        "packing (median)",
        "1 if scattering plus linear damping explains the sublinear gamma dependence "
        "(the paper's alpha ~ gamma predicts gamma_2 / gamma_1)",
        ("interval", 0.8, 1.25),
        "Results: attenuation vs damping, Fig. 6",
        "spectral",
    ),
    Claim(
        "control.normal_dashpots",
        "normal-only dashpots: |beta_1 / (Omega^2 / 2) - 1| of the well-defined spectral lines "
        "(below omega_c, beta_0 / Omega < 0.1; median; beta_1 = d beta / d gamma_hat of the line's modes)",
        "0 (exact for every mode: beta = gamma omega_0^2 / 2)",
        ("small", 0.05, 0.15),
        "not the paper's: a control of jns",
        "spectral",
    ),
    Claim(
        "physical.f_c",
        "crossover frequency f_c of water-saturated silica sand (Hz)",
        "2030 (about 2.03 kHz)",
        ("value", F_C_SAND),
        "Discussion",
        "physical",
    ),
    Claim(
        "physical.f_c_hertz",
        "f_c from the paper's stated Hertz law (prefactor 3/sqrt(2), not 3/4)",
        "2030",
        ("value", F_C_SAND),
        "Discussion",
        "physical",
    ),
)

BY_ID = {claim.id: claim for claim in CLAIMS}
