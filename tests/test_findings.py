"""results/findings.md from the claims long table: headline route, counts, verdicts beside the
paper's values, the notable findings where measured, nothing about what a study left out."""

import numpy as np
import pandas as pd
import xarray as xr

from jns.analysis.claims import LONG_COLUMNS
from jns.analysis.findings import conversion_summary, findings_markdown
from jns.paper_claims import BY_ID

PAPER = "LAMMPS, paper fit (the paper's method)"


IMPORTED = "the paper's packings"


def long_table(rows):
    """A claims long table (jns.analysis.claims.LONG_COLUMNS) from (id, route, solver, fit, value,
    err, verdict): routes named after the untiled or imported ones measure those."""

    def where(route):
        return "imported" if route.startswith(IMPORTED) else "jns", "long" if "untiled" in route else "tiled"

    return pd.DataFrame(
        [(row[0], BY_ID[row[0]].section, *row[1:4], *where(row[1]), *row[4:], "synthetic") for row in rows],
        columns=LONG_COLUMNS,
    )


FULL = long_table(
    [
        ("packings.phi_J", "headline", "", "", 0.8412, 0.001, "reproduced"),
        ("shear.alpha_gamma.above", "headline", "frequency", "paper", 0.55, 0.05, "reproduced"),
        ("shear.alpha_gamma.above", PAPER, "lammps", "paper", 0.21, 0.1, "not reproduced"),
        (
            "coherent.shear.alpha_gamma.above",
            "frequency, coherent fit",
            "frequency",
            "coherent",
            0.02,
            0.01,
            "not reproduced",
        ),
        ("shear.alpha_omega.above", "headline", "frequency", "paper", 1.1, 0.2, "reproduced"),
        ("shear.alpha_omega.above", PAPER, "lammps", "paper", np.nan, np.nan, "not measured"),
        (
            "compression.ioffe_regel",
            "frequency, coherent fit",
            "frequency",
            "coherent",
            1.7,
            np.nan,
            "reproduced",
        ),
        (
            "link.spectral.above",
            "frequency, coherent fit",
            "frequency",
            "coherent",
            0.93,
            np.nan,
            "reproduced",
        ),
        ("shear.G0", "headline", "frequency", "paper", 0.5, 0.01, "not reproduced"),
        ("modes.crossover", "headline", "", "", np.nan, np.nan, "not measured"),
        ("physical.f_c_hertz", "headline", "", "", 2868.0, np.nan, "reported"),
        ("zero_damping.untiled.above", "headline", "frequency", "paper", 0.8, np.nan, "reproduced"),
        (
            "shear.alpha_gamma.above",
            "untiled (one long packing)",
            "frequency",
            "paper",
            1.2,
            0.05,
            "not reproduced",
        ),
        ("shear.G0", "untiled (one long packing)", "frequency", "paper", 0.52, 0.01, "not reproduced"),
        ("shear.alpha_gamma.above", IMPORTED, "frequency", "paper", 0.5, 0.05, "reproduced"),
        ("shear.G0", IMPORTED, "frequency", "paper", 0.7, 0.01, "reproduced"),
        (
            "shear.G0",
            f"{IMPORTED}, untiled (their long packings)",
            "frequency",
            "paper",
            np.nan,
            np.nan,
            "not measured",
        ),
    ]
)


def test_findings_name_the_headline_route_the_counts_and_each_value_beside_the_papers():
    text = findings_markdown(FULL)
    assert "frequency solver with the paper fit (the paper's own quantity)" in text
    # the tally counts the paper's claims only (not jns' Ioffe-Regel, link or coherent rows)
    assert (
        "5 claims of the paper by the headline measurement: 3 reproduced, 0 partly, 1 not reproduced, "
        "0 inconclusive, 1 not measured." in text
    )
    # the coherent field reads the gamma exponent otherwise: said beside the paper's quantity
    fields = text[text.index("## Where the coherent") : text.index("## Notable")]
    assert "`shear.alpha_gamma.above`: the paper's quantity 0.55 +- 0.05 (reproduced)" in fields
    assert "the coherent field 0.02 +- 0.01 (not reproduced)" in fields
    # without the tiling: one of the two claims measured untiled changes its verdict
    untiled = text[text.index("## Without the tiling") : text.index("## On the imported")]
    assert "1 of the 2 claims measured there have the headline's verdict" in untiled
    assert (
        "`shear.alpha_gamma.above`: tiled 0.55 +- 0.05 (reproduced), untiled 1.2 +- 0.05 (not reproduced)"
        in untiled
    )
    assert "shear.G0" not in untiled
    # the imported packings: their tiles' verdicts beside jns'; their long packings measured nothing
    imported = text[
        text.index(f"## On the imported packings: {IMPORTED}") : text.index("## Where the coherent")
    ]
    assert "On the imported packings (tiled channels), 1 of the 2 claims measured there" in imported
    assert (
        "`shear.G0`: jns' packings 0.5 +- 0.01 (not reproduced), imported 0.7 +- 0.01 (reproduced)"
        in imported
    )
    assert "their long packings" not in text
    # the paper's own inconsistency, with jns' value and the paper's
    assert "`physical.f_c_hertz`" in text[text.index("## Where the paper disagrees") :]
    assert f"jns 0.5 +- 0.01, the paper {BY_ID['shear.G0'].paper}." in text
    assert "### Not reproduced (1)" in text and "### Partly" not in text  # no empty sections
    # a claim not measured is listed, without a value
    assert f"`modes.crossover`, {BY_ID['modes.crossover'].statement} (the paper:" in text


def test_notable_findings_appear_only_where_both_sides_were_measured():
    text = findings_markdown(FULL)
    notable = text[text.index("## Notable findings") :]
    # the gamma exponent: headline, paper's method and coherent field side by side; the omega
    # exponent has neither a paper's-method nor a coherent value, so no comparison
    assert "0.55 +- 0.05 (reproduced)" in notable and "0.21 +- 0.1 (not reproduced)" in notable
    assert "by the coherent field: 0.02 +- 0.01" in notable
    assert "omega_hat exponent" not in notable
    assert "omega_IR / omega_c = 1.7 (reproduced)" in notable and "(compression)" in notable
    assert "**`link.spectral.above`**" in notable and "link.modes" not in notable
    assert "Converted wave" not in notable  # no cube summary given
    assert "**`zero_damping.untiled.above`**" in notable and "zero_damping.tiled" not in notable


def test_a_study_without_wave_routes_or_notable_data_still_gives_findings():
    """The tiny-study case: only packing and mode claims, no second route, no cube summary."""
    text = findings_markdown(FULL[FULL.id.isin(["packings.phi_J", "modes.crossover"])])
    assert "2 claims of the paper by the headline measurement: 1 reproduced" in text
    assert "Notable findings" not in text and "solver with" not in text
    assert text.endswith("\n") and not text.endswith("\n\n")


def test_the_converted_wave_is_summarised_below_and_above_omega_c_over_kept_coherent_fits():
    ratios = np.array([0.5, 0.8, 1.5, 3.0])
    shape = (2, 1, 1, 4, 3)  # polarization, solver, channel, omega_over_omega_c, fit
    filtered = np.full(shape, "", dtype=object)
    filtered[1, 0, 0, 3, 1] = "fit failed"  # shear at 3 omega_c: its coherent fit was dropped
    waves = xr.Dataset(
        {
            "conversion_ratio": (
                ("polarization", "solver", "channel", "omega_over_omega_c"),
                np.array([[[[0.01, 0.02, 0.03, 0.04]]], [[[0.1, 0.3, 0.2, 9.0]]]]),
            ),
            "filtered": (("polarization", "solver", "channel", "omega_over_omega_c", "fit"), filtered),
        },
        coords={
            "polarization": ["compression", "shear"],
            "solver": ["frequency"],
            "channel": ["tiled"],
            "omega_over_omega_c": ratios,
            "fit": ["paper", "coherent", "diffuse"],
        },
    )
    summary = conversion_summary(waves, "frequency")
    assert summary["shear"] == {"below": (0.2, 0.1, 0.3, 2), "above": (0.2, 0.2, 0.2, 1)}
    assert summary["compression"]["above"] == (0.035, 0.03, 0.04, 2)
    assert conversion_summary(waves, "lammps") == {}
    text = findings_markdown(FULL, waves)
    assert "A shear drive also launches a coherent compressional wave" in text
    assert "0.2 (range 0.1 to 0.3, 2 runs) below omega_c" in text
