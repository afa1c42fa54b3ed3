"""The study's findings in words: ``results/findings.md`` from the claims long table (pure).

:func:`findings_markdown` takes the long table of :func:`jns.analysis.claims.claims_long` (as written to
``results/claims.csv``) and the waves cube and returns Markdown: the headline route, the verdict counts,
each claim's verdict with jns' value beside the paper's, and the notable findings where the
study measured them. A claim, route or study the config leaves out is left out of the text.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from jns.analysis.claims import VERDICTS, cell, headline, summary_line
from jns.paper_claims import BY_ID

PAPER_ROUTE = "LAMMPS, paper fit (the paper's method)"
# the notable comparisons: (claim id, what it measures), each said where it was measured
SHEAR_EXPONENTS = (
    ("shear.alpha_gamma.above", "the gamma_hat exponent of shear attenuation above omega_c"),
    ("shear.alpha_omega.above", "the omega_hat exponent of shear attenuation above omega_c"),
)
IOFFE_REGEL = ("compression.ioffe_regel", "shear.ioffe_regel")
SPECTRAL_LINK = ("link.spectral.below", "link.spectral.above", "link.modes.below", "link.modes.above")


def conversion_summary(waves: xr.Dataset, solver: str) -> dict[str, dict]:
    """Per drive polarization: the converted wave's amplitude over the driven one's at the wall
    (``conversion_ratio``) over the tiled runs of ``solver`` whose coherent fit was kept, below
    and above omega_c: {polarization: {"below"|"above": (median, min, max, runs)}}."""
    found: dict[str, dict] = {}
    if solver not in waves.solver.values or "tiled" not in waves.channel.values:
        return found
    for polarization in waves.polarization.values:
        cut = dict(polarization=polarization, solver=solver, channel="tiled")
        ratio = waves.conversion_ratio.sel(cut)
        kept = (waves.filtered.sel(cut).sel(fit="coherent") == "") & np.isfinite(ratio)
        for regime, side in (
            ("below", ratio.omega_over_omega_c < 1),
            ("above", ratio.omega_over_omega_c > 1),
        ):
            values = ratio.where(kept & side).values
            values = values[np.isfinite(values)]
            if values.size:
                found.setdefault(str(polarization), {})[regime] = (
                    float(np.median(values)),
                    float(values.min()),
                    float(values.max()),
                    int(values.size),
                )
    return found


def _rows(long: pd.DataFrame, claim_id: str) -> pd.DataFrame:
    return long[long.id == claim_id].set_index("route")


def _measured(rows: pd.DataFrame, route: str) -> bool:
    return route in rows.index and np.isfinite(rows.loc[route, "value"])


def _claims_section(long: pd.DataFrame) -> list[str]:
    top = headline(long)
    lines = []
    for verdict in VERDICTS:
        chosen = top[top.verdict == verdict]
        if chosen.empty:
            continue
        lines += [f"### {verdict.capitalize()} ({len(chosen)})", ""]
        for claim_id, row in chosen.iterrows():
            claim = BY_ID.get(claim_id)
            statement, paper = (claim.statement, claim.paper) if claim else (claim_id, "?")
            if np.isfinite(row.value):
                lines.append(
                    f"- `{claim_id}`, {statement}: jns {cell(row, verdict=False)}, the paper {paper}."
                )
            else:
                lines.append(f"- `{claim_id}`, {statement} (the paper: {paper}).")
        lines.append("")
    return lines


def _notable_section(long: pd.DataFrame, conversion: dict[str, dict]) -> list[str]:
    lines = []
    for claim_id, what in SHEAR_EXPONENTS:
        rows = _rows(long, claim_id)
        if _measured(rows, "headline") and _measured(rows, PAPER_ROUTE):
            lines.append(
                f"- **{what.capitalize()}** by the headline measurement: "
                f"{cell(rows.loc['headline'])}; by the paper's method (LAMMPS, per-particle fit): "
                f"{cell(rows.loc[PAPER_ROUTE])}; the paper: {BY_ID[claim_id].paper}."
            )
    for polarization, regimes in conversion.items():
        other = "compressional" if polarization == "shear" else "shear"
        parts = [
            f"{median:.3g} (range {low:.3g} to {high:.3g}, {runs} runs) {regime} omega_c"
            for regime, (median, low, high, runs) in regimes.items()
        ]
        lines.append(
            f"- **Converted wave.** A {polarization} drive also launches a coherent {other} wave; its "
            f"amplitude at the wall over the driven wave's (`conversion_ratio`, median): "
            + "; ".join(parts)
            + "."
        )
    for claim_id in (*IOFFE_REGEL, *SPECTRAL_LINK):
        rows = _rows(long, claim_id)
        if _measured(rows, "headline"):
            top = rows.loc["headline"]
            if claim_id in IOFFE_REGEL:
                said = (
                    f"**Ioffe-Regel frequency** ({claim_id.split('.')[0]}): omega_IR / omega_c = {cell(top)}"
                )
            else:
                said = f"**Spectral link** (`{claim_id}`), {BY_ID[claim_id].statement}: {cell(top)}"
            lines.append(f"- {said} (basis: {top.basis}).")
    return lines


def findings_markdown(long: pd.DataFrame, waves: xr.Dataset | None = None) -> str:
    """The findings of a study as Markdown, from its claims long table (``results/claims.csv``)
    and its waves cube (for :func:`conversion_summary` of the headline solver; none without)."""
    top = headline(long)
    lines = ["# What jns finds on this study", ""]
    chosen = top[top.solver.fillna("") != ""]
    conversion = {}
    if len(chosen):
        solver, fit = chosen.iloc[0].solver, chosen.iloc[0].fit
        conversion = conversion_summary(waves, solver) if waves is not None else {}
        lines += [
            f"Written from results/claims.csv and results/cubes/waves/. The headline measurement of "
            f"every wave claim is the {solver} solver with the {fit} fit; the claims table "
            "(results/claims.md) gives every other route beside it.",
            "",
        ]
    else:
        lines += ["Written from results/claims.csv.", ""]
    lines += [summary_line(long), "", "## The claims by verdict", ""]
    lines += _claims_section(long)
    notable = _notable_section(long, conversion)
    if notable:
        lines += ["## Notable findings", "", *notable, ""]
    return "\n".join(lines).rstrip() + "\n"


__all__ = ["conversion_summary", "findings_markdown"]
