"""The claims report (pure): the long table (``results/claims.csv``), one row per claim and
route with its verdict, and ``results/claims.md``: the tally of the paper's claims and one
glance table per section, every route side by side."""

from __future__ import annotations

import numpy as np
import pandas as pd

from jns.analysis.claims.measure import Measurement, measure_claims
from jns.analysis.claims.routes import Route
from jns.analysis.claims.verdicts import VERDICTS, verdict
from jns.paper_claims import BY_ID, SECTIONS, Claim

LONG_COLUMNS = [
    "id",
    "section",
    "route",
    "solver",
    "fit",
    "packings",
    "channel",
    "value",
    "uncertainty",
    "verdict",
    "basis",
]


def claims_long(*args, **kwargs) -> pd.DataFrame:
    """Every (claim, route) measurement of :func:`jns.analysis.claims.measure.measure_claims`
    (same arguments): id, section, route, solver, fit, packings (jns or imported), channel
    (tiled or long; empty for claims not of waves), value, uncertainty, verdict, basis."""
    rows = [
        _claim_row(BY_ID[claim], route, found)
        for claim, by_route in measure_claims(*args, **kwargs).items()
        for route, found in by_route.items()
    ]
    return pd.DataFrame(rows, columns=LONG_COLUMNS)


def _claim_row(claim: Claim, route: Route | None, found: Measurement) -> dict:
    """One row of the claims long table: ``claim`` measured by ``route`` (None: the headline of
    a claim not of waves, or not measured), with its verdict."""
    return {
        "id": claim.id,
        "section": claim.section,
        "route": route.name if route else "headline",
        "solver": route.solver if route else "",
        "fit": route.fit if route else "",
        "packings": route.packings if route else "jns",
        "channel": route.channel if route else "",
        "value": found.value,
        "uncertainty": found.stderr,
        "verdict": verdict(claim.rule, found.value, found.stderr, found.extra),
        "basis": found.basis,
    }


def headline(long: pd.DataFrame) -> pd.DataFrame:
    """Each claim's headline measurement: its headline route, else its first (jns' coherent and
    diffuse rows have only the routes of their fit)."""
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


def glance_table(long: pd.DataFrame, section: str | None = None) -> pd.DataFrame:
    """One row per claim (of ``section`` only, if given): id, claim, paper, headline (value +-
    err (verdict)), its route, then one column per other route, and where the paper says it."""
    if section is not None:
        long = long[long.section == section]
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
    """How many of the paper's claims hold, partly hold, fail or are inconclusive by the headline
    measurement (jns' own findings and the paper's inconsistencies are not counted)."""
    best = headline(long[long.section == "paper"])
    counts = best.verdict.value_counts()
    parts = [f"{counts.get(v, 0)} {v}" for v in VERDICTS]
    return f"{len(best)} claims of the paper by the headline measurement: " + ", ".join(parts) + "."


SECTION_TITLES = {
    "paper": "The paper's claims",
    "jns": "jns' own findings (not in the paper's tally)",
    "inconsistency": "Where the paper disagrees with itself (reported, no verdict)",
}
SECTION_NOTES = {
    "paper": """\
Each row is one claim as the paper states it: its quantity, its regime, its words. The headline measures the
paper's own quantity as cleanly as jns can: the frequency-domain steady state (no start-up transient, no time
step) with the paper's per-particle fit (Appendix B), on the tiled channels, gamma_hat <= 0.1 (the paper's
low-damping regime) and, for the exponents above omega_c, omega_c < omega_hat < 1; with several seeds, each
seed is a replicate and the uncertainty is the larger of the fit's standard error and the seeds' scatter.
Beside it: the paper's own method (LAMMPS, per-particle fits), the headline without the runs near a Bragg
condition of their tiling, the headline over every gamma_hat and omega_hat of the study, and, when the study
imports packings, the headline's rules on those (its wave claims; the column named after them). Each cell:
value +- one standard error where a fit gives one (verdict). Verdicts: tolerances are absolute, given with
each claim (jns.paper_claims; an exponent stated as a simple fraction is reproduced within 0.1, partly
within 0.25); a value whose 2-sigma band is wider than its tolerance is inconclusive when the band reaches
the paper's value; a bound or interval must hold by 2 standard errors (inconclusive when the band straddles
it); a small change must stay under the threshold given with its claim; a ratio claimed about v is
reproduced within a factor 2 of v, partly within 4. The crossover is where alpha(omega) changes slope (a
broken power law with a free break per packing and damping).""",
    "jns": """\
jns' own measurements, beside the paper's: the paper's attenuation laws tested on the coherent (slab-mean)
field (`coherent.<id>`: the driven wave itself) and on the diffuse field (`diffuse.<id>`: the rms of the
remainder), which are other quantities than the paper's per-particle fit; the Ioffe-Regel frequency; the
spectral line widths and the mode-to-wave link; the normal-dashpot control; tiled channels against one long
packing; the paper's application to its sand against published measurements (`sediment.*`, references in
`jns.analysis.sediment_data`). Their verdicts say whether the stated law holds there; none is counted in the
paper's tally.""",
    "inconsistency": """\
Statements of the paper that cannot all hold: jns measures each reading and reports both, without a verdict.""",
}


def claims_markdown(long: pd.DataFrame) -> str:
    """results/claims.md: the tally of the paper's claims, then one table per section."""
    text = [
        "# Claims of the paper, measured by jns",
        "",
        "Measured from results/cubes/waves/, results/cubes/modes.nc, results/cubes/spectra.nc and "
        "results/packings/summary.csv (jns.analysis.claims; the claims, their rules and the paper's values: "
        "jns.paper_claims).",
        "",
        f"**{summary_line(long)}**",
    ]
    for section in SECTIONS:
        if (long.section == section).any():
            table = glance_table(long, section)
            if section != "paper":  # no headline outside the paper's claims: the first route measured
                table = table.rename(columns={"headline": "measured", "headline route": "by"})
            text += [
                "",
                f"## {SECTION_TITLES[section]}",
                "",
                SECTION_NOTES[section],
                "",
                table.to_markdown(index=False),
            ]
    return "\n".join(text) + "\n"


def claims_table(*args, **kwargs) -> pd.DataFrame:
    """:func:`glance_table` of :func:`claims_long` (the arguments of
    :func:`jns.analysis.claims.measure.measure_claims`), every section."""
    return glance_table(claims_long(*args, **kwargs))
