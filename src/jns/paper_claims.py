"""The paper's quantitative claims as data: one record per claim, with a stable id.

Each :class:`Claim` states what is claimed (``statement``; ``paper``: the paper's own words or
value), where (``where``), and the rule that turns a measurement into a verdict (``rule``,
read by :func:`jns.analysis.claims.verdicts.verdict`). Tolerances are absolute, in the claim's own
units, and fit the number: an exponent stated as a simple fraction is reproduced within 0.1
(nearer to it than to the next simple fraction), not within 10% of it.

* ``("value", v, reproduced_within, partly_within)``: a number v (an exponent, a modulus);
* ``("interval", low, high)``: low < measured < high;
* ``("bound", high, about)``: measured < high, or "<~": measured < high + ``about``;
* ``("exceeds", low)``: measured > low;
* ``("small", reproduced_below, partly_below)``: a change or a spread claimed small;
* ``("factor", v)``: a ratio claimed to be about v (1: a crossover at omega_c), reproduced
  within a factor 2 of v, partly within 4;
* ``("contrast", below_limit, above_limit)``: a quantity on one side of ``below_limit`` below
  omega_c and on the other side of ``above_limit`` above it (rising when below_limit <
  above_limit: A_perp << A_par below, A_perp ~ A_par above; falling otherwise);
* ``("reported",)``: no verdict (the paper's own inconsistencies, reported with both values).

``section`` says whose claim it is: ``paper`` (the paper's claims: their tally is the study's
answer), ``jns`` (jns' own findings: the coherent and diffuse fields, the spectra, the tiling
against untiled channels, controls; verdicts where a law is tested, never in the paper's tally)
or ``inconsistency`` (where the paper's own statements disagree). ``stage`` says what a claim is
measured from: ``packings``, ``modes``, ``waves`` (the paper's per-particle fit; its
coherent-field and diffuse-field twins ``coherent.<id>`` and ``diffuse.<id>`` are jns' rows),
``coherent`` or ``diffuse`` (only by the wave routes of that fit), ``tiling`` (the tile-size and
long-channel studies), ``spectral`` (the spectra, beside the headline waves and the modes),
``physical`` or ``sediment`` (the headline's prediction for the paper's sand against published
measurements, :mod:`jns.analysis.sediment_data`: the measured values in its rules are read from
there). The paper's values that other modules use as references or starting guesses are
the constants below; nothing else in jns types them.
"""

from __future__ import annotations

from dataclasses import dataclass

from jns.analysis.sediment_data import ABOVE_MAGNITUDE as SEDIMENT_ABOVE
from jns.analysis.sediment_data import ABOVE_SLOPE as SEDIMENT_SLOPE_ABOVE
from jns.analysis.sediment_data import BELOW as SEDIMENT_BELOW

# the paper's packings: phi = PHI_J + PHI_SLOPE P_hat (Methods, packing generation)
PHI_J = 0.84
PHI_SLOPE = 0.86
# the paper's moduli (Fig. 5): c^2 phi F = G_0 P^(1/2) (shear), B_0 + (B_1 + G_0) P^(1/2) (compression)
G0 = 0.723
B1_PLUS_G0 = 1.55
B1 = 0.827  # "B_1 = .827 when taken with G_0 from shear results"
B0_ELLENBROEK = 0.34  # the zero-pressure bulk modulus, held fixed (Ellenbroek et al.)
# the paper's low-damping regime (Results, modes): each mode's beta proportional to gamma_hat
LOW_DAMPING = 0.1
# the paper's scattering regime of the waves' exponents: omega_c < omega_hat < SCATTERING_TOP
SCATTERING_TOP = 1.0
F_C_SAND = 2030.0  # Hz, the crossover frequency of water-saturated silica sand (Discussion)
SILICONE_VISCOSITY_RATIO = 100.0  # silicone oil over water (Discussion, Hefner and Williams)
SILICONE_ALPHA_RATIO = 10.0  # "the resulting tenfold increase in alpha"
EXPONENT = (0.1, 0.25)  # an exponent stated as a simple fraction: reproduced, partly within
SPREAD_FLOOR = 0.1  # a relative spread across seeds below which any spread across N is "consistent"


@dataclass(frozen=True)
class Claim:
    id: str
    statement: str
    paper: str
    rule: tuple
    where: str
    stage: str
    section: str = "paper"


def _relative(value: float, reproduced: float = 0.10, partly: float = 0.25) -> tuple:
    """A value rule whose tolerances are fractions of the value (a modulus, a packing fraction slope)."""
    return ("value", value, reproduced * abs(value), partly * abs(value))


PAPER_CLAIMS: tuple[Claim, ...] = (
    Claim(
        "packings.phi_J",
        "phi at P_hat -> 0 (linear fit of phi against P_hat)",
        f"{PHI_J}",
        ("value", PHI_J, 0.01, 0.02),
        "Methods: packing generation",
        "packings",
    ),
    Claim(
        "packings.phi_slope",
        "d phi / d P_hat",
        f"{PHI_SLOPE}",
        _relative(PHI_SLOPE),
        "Methods: packing generation",
        "packings",
    ),
    Claim(
        "modes.beta_exponent.below",
        "modes: exponent of beta/gamma in omega below omega_c",
        "2 (beta_i ~ omega_i^2 for omega_i < omega_c)",
        ("value", 2.0, *EXPONENT),
        "Results: damped modes, Fig. 3a",
        "modes",
    ),
    Claim(
        "modes.beta_exponent.between",
        "modes: exponent of beta/gamma in omega between omega_c and 1",
        "a < 1 (beta_i / gamma ~ omega_i^a for omega_c < omega_i < 1)",
        ("bound", 1.0, 0.0),
        "Results: damped modes, Fig. 3a",
        "modes",
    ),
    Claim(
        "modes.beta_exponent.above",
        "modes: exponent of beta/gamma in omega above 1",
        "1 (beta_i ~ omega_i for omega_i > 1)",
        ("value", 1.0, *EXPONENT),
        "Results: damped modes, Fig. 3a",
        "modes",
    ),
    Claim(
        "modes.crossover",
        "modes: crossover omega_x / P_hat^(1/2) (median over P_hat)",
        "1 (the crossover from exponent 2 to a occurs at omega_c)",
        ("factor", 1.0),
        "Results: damped modes, Fig. 4",
        "modes",
    ),
    Claim(
        "modes.crossover_exponent",
        "modes: exponent of the crossover frequency omega_x in P_hat",
        "1/2 (omega_c = P_hat^(1/2))",
        ("value", 0.5, *EXPONENT),
        "Results: damped modes, Fig. 4",
        "modes",
    ),
    Claim(
        "modes.gamma_distortion",
        "modes: beta/gamma distorted beyond the low-damping regime (median relative change from "
        "the smallest gamma_hat to the largest, above 0.1, modes matched by rank in omega)",
        "distorted when gamma_hat >~ 0.1 (judged: > 0.2, where indistinguishable is < 0.05)",
        ("exceeds", 0.2),
        "Results: damped modes, Fig. 4",
        "modes",
    ),
    Claim(
        "modes.pressure_collapse",
        "modes: beta/gamma above omega_c the same at every P_hat (median over 0.1-decade bins of "
        "omega_hat of the relative spread (max - min) / mean of the pressures' median beta/gamma)",
        "all data with omega_i > omega_c lies on the same curve, regardless of the pressure",
        ("small", 0.25, 0.5),
        "Results: damped modes, Fig. 4",
        "modes",
    ),
    Claim(
        "modes.size_agreement",
        "modes: beta/gamma the same at every N (median over P_hat and 0.1-decade bins of omega_hat "
        "of the relative spread across N of the median beta/gamma)",
        "agreement between the standard (N = 400, dense) and the contour method (N = 1000 to 16000)",
        ("small", 0.25, 0.5),
        "Results: damped modes, Fig. 3a",
        "modes",
    ),
    Claim(
        "modes.participation",
        "modes: median participation ratio below omega_c over that between omega_c and 1",
        "> 1.5 (plane-wave-type modes below omega_c, scattering modes above)",
        ("exceeds", 1.5),
        "Results: damped modes, Fig. 3(b-e)",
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
    *(
        Claim(
            f"{polarization}.speed_vs_gamma",
            f"{polarization}: c_hat insensitive to gamma_hat <= 0.1 below omega_c (median relative change)",
            "largely insensitive",
            ("small", 0.05, 0.15),
            "Results: wave speed, Fig. 5a",
            "waves",
        )
        for polarization in ("compression", "shear")
    ),
    *(
        Claim(
            f"{polarization}.speed_vs_omega",
            f"{polarization}: c_hat across omega_c, gamma_hat <= 0.1 (median over packings and dampings "
            "of |median c_hat above omega_c / median below - 1|, omega_hat up to 1)",
            "little dependence of c on omega; no speed-up near omega_c",
            ("small", 0.05, 0.15),
            "Results: wave speed; Discussion",
            "waves",
        )
        for polarization in ("compression", "shear")
    ),
    Claim(
        "shear.G0",
        "shear modulus G_0 / kappa (c^2 phi F = G_0 P^(1/2))",
        f"{G0}",
        _relative(G0),
        "Results: wave speed, Fig. 5b",
        "waves",
    ),
    Claim(
        "shear.modulus_exponent",
        "shear: exponent of c^2 phi F in P_hat",
        "1/2",
        ("value", 0.5, *EXPONENT),
        "Results: wave speed, Fig. 5b",
        "waves",
    ),
    Claim(
        "compression.B1_plus_G0",
        f"(B_1 + G_0) / kappa with B_0 = {B0_ELLENBROEK} fixed",
        f"{B1_PLUS_G0}",
        _relative(B1_PLUS_G0),
        "Results: wave speed, Fig. 5c",
        "waves",
    ),
    Claim(
        "compression.modulus_exponent",
        f"compression: exponent of c^2 phi F - B_0 in P_hat, fitted freely (B_0 = {B0_ELLENBROEK})",
        "1/2 (the P^(1/2) slope fitted freely)",
        ("value", 0.5, *EXPONENT),
        "Results: wave speed, Fig. 5c",
        "waves",
    ),
    Claim(
        "compression.B1",
        "B_1 / kappa: (B_1 + G_0) of compression minus G_0 of shear",
        f"{B1}",
        _relative(B1),
        "Results: wave speed",
        "waves",
    ),
    *(
        Claim(
            f"{polarization}.alpha_gamma.below",
            f"{polarization}: exponent of alpha in gamma_hat <= 0.1 below omega_c",
            "1 (alpha ~ gamma omega^2)",
            ("value", 1.0, *EXPONENT),
            "Results: attenuation vs damping, Fig. 6",
            "waves",
        )
        for polarization in ("compression", "shear")
    ),
    Claim(
        "compression.alpha_gamma.above",
        "compression: exponent b of alpha in gamma_hat <= 0.1, omega_c < omega_hat < 1",
        "b <~ a < 1, nearly independent of gamma",
        ("interval", -0.1, 1.0),
        "Results: attenuation vs frequency, Fig. 10",
        "waves",
    ),
    Claim(
        "shear.alpha_gamma.above",
        "shear: exponent a of alpha in gamma_hat <= 0.1, omega_c < omega_hat < 1",
        "a < 1, weakly dependent on gamma (sublinear)",
        ("interval", 0.0, 1.0),
        "Results: attenuation vs damping and vs frequency, Fig. 9",
        "waves",
    ),
    *(
        Claim(
            f"{polarization}.alpha_omega.below",
            f"{polarization}: exponent of alpha in omega_hat below omega_c",
            "2 (alpha ~ gamma omega^2)",
            ("value", 2.0, *EXPONENT),
            f"Results: attenuation vs frequency, Fig. {figure}",
            "waves",
        )
        for polarization, figure in (("compression", 10), ("shear", 9))
    ),
    Claim(
        "compression.alpha_omega.above",
        "compression: exponent of alpha in omega_hat, omega_c < omega_hat < 1",
        "1 (alpha ~ gamma^b omega P^(1/4))",
        ("value", 1.0, *EXPONENT),
        "Results: attenuation vs frequency, Fig. 10",
        "waves",
    ),
    Claim(
        "shear.alpha_omega.above",
        "shear: exponent of alpha in omega_hat, omega_c < omega_hat < 1",
        "1 (Discussion: alpha ~ gamma^a omega) to 4/3 (Fig. 9: gamma^a omega^(4/3)); judged in "
        "[1, 4/3] widened by 0.1",
        ("interval", 0.9, 4 / 3 + 0.1),
        "Results: attenuation vs frequency, Fig. 9; Discussion",
        "waves",
    ),
    *(
        Claim(
            f"{polarization}.{name}",
            f"{polarization}: {statement}",
            paper,
            rule,
            f"{where} {figure}",
            "waves",
        )
        for name, statement, paper, rule, where in (
            (
                "crossover",
                "crossover omega_x / omega_c where alpha(omega) changes slope (broken power law, free "
                "break per packing and gamma_hat <= 0.1; median)",
                "1 (omega_x = omega_c = P_hat^(1/2))",
                ("factor", 1.0),
                "Abstract; Fig.",
            ),
            (
                "crossover_gamma",
                "exponent of omega_x / omega_c in gamma_hat <= 0.1",
                "0 (the threshold omega_c set entirely by proximity to jamming)",
                ("value", 0.0, *EXPONENT),
                "Results: attenuation vs frequency, Fig.",
            ),
            (
                "crossover_exponent",
                "exponent of the crossover omega_x in P_hat",
                "1/2 (omega_c = P_hat^(1/2))",
                ("value", 0.5, *EXPONENT),
                "Abstract; Fig.",
            ),
        )
        for polarization, figure in (("compression", 10), ("shear", 9))
    ),
    Claim(
        "compression.pressure_residual",
        "compression: exponent of P_hat in alpha at fixed gamma_hat and omega / omega_c below omega_c "
        "(Fig. 10's collapse of alpha / (gamma^b P^(1/4)) against omega / omega_c)",
        "1/4 (a residual pressure dependence remains)",
        ("value", 0.25, *EXPONENT),
        "Results: attenuation vs frequency, Fig. 10",
        "waves",
    ),
    Claim(
        "compression.pressure_residual.above",
        "compression: exponent of P_hat in alpha at fixed gamma_hat and omega / omega_c, "
        "omega_c < omega_hat < 1 (Fig. 10's rescaling above omega_c)",
        "1/4 (alpha ~ gamma^b omega P^(1/4))",
        ("value", 0.25, *EXPONENT),
        "Results: attenuation vs frequency, Fig. 10; Discussion",
        "waves",
    ),
    Claim(
        "shear.pressure_residual",
        "shear: exponent of P_hat in alpha at fixed gamma_hat and omega / omega_c below omega_c",
        "0 (the full collapse of alpha / gamma against omega / omega_c)",
        ("value", 0.0, *EXPONENT),
        "Results: attenuation vs frequency, Figs. 9 and 10",
        "waves",
    ),
    Claim(
        "b_minus_a",
        "b - a (compression minus shear gamma_hat exponent, gamma_hat <= 0.1, omega_c < omega_hat < 1)",
        "b <~ a (judged b - a < 0.1)",
        ("bound", 0.0, 0.1),
        "Results: attenuation vs frequency, Fig. 10",
        "waves",
    ),
    Claim(
        "shear_over_compression.below",
        "alpha of shear over alpha of compression below omega_c (median over matched runs)",
        "> 1 (shear: notably more attenuation than the compression case)",
        ("exceeds", 1.0),
        "Results: Fig. 8",
        "waves",
    ),
    *(
        Claim(
            f"{polarization}.transverse_ratio",
            f"{polarization}: transverse ratio A_perp / A_par above omega_c (median; below in the basis)",
            "A_perp << A_par below, A_perp ~ A_par above",
            ("contrast", 0.3, 0.5),
            "Results: Figs. 7 and 8",
            "waves",
        )
        for polarization in ("compression", "shear")
    ),
    *(
        Claim(
            f"{polarization}.phase_coherence",
            f"{polarization}: R^2 of the per-particle phase fit above omega_c (median; below in the basis)",
            "coherent phase below omega_c (R^2 > 0.9), a complete loss of coherence above (R^2 < 0.5)",
            ("contrast", 0.9, 0.5),
            "Results: Figs. 7 and 8",
            "waves",
        )
        for polarization in ("compression", "shear")
    ),
    Claim(
        "silicone.alpha_ratio",
        f"alpha at {SILICONE_VISCOSITY_RATIO:g} times the gamma_hat over alpha at gamma_hat, "
        "omega_c < omega_hat < 1 (median over packings, frequencies and polarizations)",
        f"about {SILICONE_ALPHA_RATIO:g} (silicone oil: 100 times the viscosity, a tenfold alpha)",
        ("factor", SILICONE_ALPHA_RATIO),
        "Discussion",
        "waves",
    ),
    *(
        Claim(
            f"tiling.{name}",
            f"tile sizes agree: {what}, its median spread across N over its median spread across seeds "
            f"at one N (the latter at least {floor:g}: smaller spreads agree whatever the seeds)",
            "gave consistent results (judged: across N < 1.5 x across seeds)",
            ("bound", 1.0, 0.5),
            "Methods: wave propagation (tiles of N = 100, 400, 1600)",
            "tiling",
        )
        for name, what, floor in (
            ("alpha_spread", "alpha_hat at each (polarization, omega_hat), relative spread", SPREAD_FLOOR),
            ("alpha_omega_spread.below", "the omega_hat exponent of alpha below omega_c", EXPONENT[0]),
            ("alpha_omega_spread.above", "the omega_hat exponent of alpha above omega_c", EXPONENT[0]),
            (
                "compression_crossover_spread",
                "compression's crossover omega_x / omega_c, relative",
                SPREAD_FLOOR,
            ),
            ("shear_crossover_spread", "shear's crossover omega_x / omega_c, relative", SPREAD_FLOOR),
        )
    ),
    Claim(
        "physical.f_c",
        "crossover frequency f_c of water-saturated silica sand (Hz)",
        "2030 (about 2.03 kHz)",
        _relative(F_C_SAND, 0.05, 0.25),
        "Discussion",
        "physical",
    ),
)

# the twins of the paper's attenuation claims measured on the coherent and diffuse fields
TWINNED = tuple(
    claim
    for claim in PAPER_CLAIMS
    if claim.stage == "waves"
    and not any(word in claim.id for word in ("speed", "G0", "B1", "modulus", "transverse"))
)
FIELDS = {
    "coherent": "coherent (slab-mean) field",
    "diffuse": "diffuse field (rms of the remainder)",
}

JNS_FINDINGS: tuple[Claim, ...] = (
    *(
        Claim(
            f"{fit}.{claim.id}",
            f"{what}: {claim.statement}",
            claim.paper,
            claim.rule,
            f"jns: the paper's law tested on the {what}",
            fit,
            "jns",
        )
        for fit, what in FIELDS.items()
        for claim in TWINNED
    ),
    *(
        Claim(
            f"{polarization}.ioffe_regel",
            f"{polarization}: Ioffe-Regel frequency omega_IR / omega_c (coherent "
            "k / alpha falls to pi; median over P_hat)",
            "1 if the crossover at omega_c is the loss of a propagating coherent wave",
            ("factor", 1.0),
            "jns: not measured by the paper",
            "coherent",
            "jns",
        )
        for polarization in ("compression", "shear")
    ),
    *(
        Claim(
            f"{polarization}.diffuse_gamma",
            f"{polarization}: exponent of the diffuse field's alpha in gamma_hat above omega_c",
            "1/2 (diffusion theory: absorption length sqrt(D tau_a), tau_a ~ 1/gamma)",
            ("value", 0.5, *EXPONENT),
            "jns: not the paper's",
            "diffuse",
            "jns",
        )
        for polarization in ("compression", "shear")
    ),
    Claim(
        "tiling.vs_long",
        "tiles against one long packing of the same width (median |alpha_tiled / alpha_long - 1|, "
        "worst width)",
        "small if the tiling is harmless (the paper assumes it)",
        ("small", 0.1, 0.25),
        "jns: Methods' tiled channels against untiled ones",
        "tiling",
        "jns",
    ),
    *(
        Claim(
            f"zero_damping.{channel}.{which}",
            f"alpha at the smallest gamma_hat of the zero-damping study (0) over alpha at the smallest "
            f"gamma_hat of the waves' grid, {which} omega_c, {what} (median over matched runs)",
            expected,
            rule,
            "jns: is the scattering attenuation a property of the disorder or of the tiling?",
            "zero_damping",
            "jns",
        )
        for channel, what in (("tiled", "tiled channels"), ("untiled", "untiled channels (one long packing)"))
        for which, expected, rule in (
            ("below", "about 0 if alpha ~ gamma (viscous-like)", ("small", 0.1, 0.25)),
            ("above", "1 if the gamma-independent attenuation survives without damping", ("factor", 1.0)),
        )
    ),
    *(
        Claim(
            f"link.{road}.{which}",
            f"{what} over alpha of the driven wave {which} omega_c (median)",
            "1 if the damped modes set the attenuation (the paper's argument, not tested there)",
            ("factor", 1.0),
            "jns: Discussion's mode-to-wave link",
            "spectral",
            "jns",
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
        "3 (2D Rayleigh scattering; Kapteijns et al., Gelin et al. with a log)",
        ("value", 3.0, *EXPONENT),
        "jns: glass and jamming literature",
        "spectral",
        "jns",
    ),
    Claim(
        "spectral.damping_share",
        "scattering share beta_0 / beta_spectral below omega_c at the largest gamma_hat "
        "of the spectra (median)",
        "about 0 if damping alone attenuates below omega_c",
        ("small", 0.1, 0.25),
        "jns: the spectral split of Fig. 6's regime",
        "spectral",
        "jns",
    ),
    Claim(
        "spectral.gamma_ratio",
        "driven waves' alpha(gamma_2) / alpha(gamma_1) below omega_c over the ratio predicted by "
        "the spectral split (beta_0 + beta_1 gamma_2) / (beta_0 + beta_1 gamma_1) of the same "
        "packing (median)",
        "1 if scattering plus linear damping explains the gamma dependence",
        ("interval", 0.8, 1.25),
        "jns: the spectral split of Fig. 6's regime",
        "spectral",
        "jns",
    ),
    Claim(
        "sediment.gamma_match",
        "gamma_hat whose predicted compression alpha (the sand's placement, its nearest simulated "
        f"P_hat) matches the measured magnitude below f_c: {SEDIMENT_BELOW.label}, at "
        f"{(SEDIMENT_BELOW.band_hz[0] * SEDIMENT_BELOW.band_hz[1]) ** 0.5:.0f} Hz",
        f"gamma_hat <= {LOW_DAMPING:g} (the paper's laws hold for gamma_hat << 1; Discussion)",
        ("bound", LOW_DAMPING, 0.0),
        "jns: the paper's application (Fig. 1, Discussion) against measurements",
        "sediment",
        "jns",
    ),
    Claim(
        "sediment.above_ratio",
        "predicted alpha above f_c at the matched gamma_hat over the measured one: "
        f"{SEDIMENT_ABOVE.label}, at the band's centre, over the geometric middle of its range",
        "1 if one damping explains the data on both sides of f_c, as the paper's mapping implies",
        ("factor", 1.0),
        "jns: the paper's application (Fig. 1, Discussion) against measurements",
        "sediment",
        "jns",
    ),
    Claim(
        "sediment.slope_below",
        "predicted exponent of alpha in f below f_c at the matched gamma_hat, against the measured "
        f"{SEDIMENT_BELOW.exponent:g} +- {SEDIMENT_BELOW.exponent_error:g} ({SEDIMENT_BELOW.label})",
        "2 (Fig. 1: alpha ~ f^2 below about 1 kHz)",
        ("value", SEDIMENT_BELOW.exponent, *EXPONENT),
        "jns: the paper's application (Fig. 1, Discussion) against measurements",
        "sediment",
        "jns",
    ),
    Claim(
        "sediment.slope_above",
        "predicted exponent of alpha in f above f_c (omega_hat < 1) at the matched gamma_hat, "
        f"against the measured {SEDIMENT_SLOPE_ABOVE.exponent:g} ({SEDIMENT_SLOPE_ABOVE.label})",
        "1 (Fig. 1: nearly linear above f_c of about 2 kHz)",
        ("value", SEDIMENT_SLOPE_ABOVE.exponent, *EXPONENT),
        "jns: the paper's application (Fig. 1, Discussion) against measurements",
        "sediment",
        "jns",
    ),
    Claim(
        "control.normal_dashpots",
        "normal-only dashpots: |beta_1 / (Omega^2 / 2) - 1| of the well-defined spectral lines "
        "(below omega_c, beta_0 / Omega < 0.1; median; beta_1 = d beta / d gamma_hat of the line's modes)",
        "0 (exact for every mode: beta = gamma omega_0^2 / 2)",
        ("small", 0.05, 0.15),
        "jns: a control",
        "spectral",
        "jns",
    ),
)

INCONSISTENCIES: tuple[Claim, ...] = (
    Claim(
        "physical.f_c_hertz",
        "f_c from the paper's stated Hertz law (prefactor 3/sqrt(2), not 3/4): the paper's own "
        "algebra against its printed 2.03 kHz",
        "2030",
        ("reported",),
        "Discussion",
        "physical",
        "inconsistency",
    ),
    Claim(
        "compression.pressure_residual_text",
        "compression: exponent of P_hat in alpha / (gamma omega^2) at fixed omega_hat below "
        "omega_c (the text's alpha ~ gamma^b omega^2 P^(1/4); Fig. 10's collapse against "
        "omega / omega_c makes it its exponent minus 1)",
        "1/4 in the text; -3/4 by Fig. 10",
        ("reported",),
        "Results: attenuation vs frequency; Discussion",
        "waves",
        "inconsistency",
    ),
)

CLAIMS: tuple[Claim, ...] = (*PAPER_CLAIMS, *JNS_FINDINGS, *INCONSISTENCIES)
SECTIONS = ("paper", "jns", "inconsistency")
BY_ID = {claim.id: claim for claim in CLAIMS}
