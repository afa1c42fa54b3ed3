"""The study's findings in words: ``results/findings.md`` from the claims long table (pure).

:func:`findings_markdown` takes the long table of :func:`jns.analysis.claims.claims_long` (as written to
``results/claims.csv``) and the waves cube and returns Markdown: the headline route, the tally of the
paper's claims, each claim's verdict with jns' value beside the paper's, where the coherent and
diffuse fields read the paper's laws otherwise than its own quantity does, the notable findings
where the study measured them, and the paper's inconsistencies. A claim, route or study the
config leaves out is left out of the text.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from jns.analysis.claims import VERDICTS, cell, headline, summary_line
from jns.paper_claims import BY_ID

PAPER_ROUTE = "LAMMPS, paper fit (the paper's method)"
UNTILED_ROUTE = "untiled (one long packing)"
# the notable comparisons: (claim id, what it measures), each said where it was measured
SHEAR_EXPONENTS = (
    ("shear.alpha_gamma.above", "the gamma_hat exponent of shear attenuation above omega_c"),
    ("shear.alpha_omega.above", "the omega_hat exponent of shear attenuation above omega_c"),
)
FIELDS = ("coherent", "diffuse")
IOFFE_REGEL = ("compression.ioffe_regel", "shear.ioffe_regel")
SPECTRAL_LINK = ("link.spectral.below", "link.spectral.above", "link.modes.below", "link.modes.above")
ZERO_DAMPING = tuple(f"zero_damping.{c}.{w}" for c in ("tiled", "untiled") for w in ("below", "above"))
SEDIMENT = tuple(f"sediment.{n}" for n in ("gamma_match", "above_ratio", "slope_below", "slope_above"))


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
    top = headline(long[long.section == "paper"])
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


def _fields_section(long: pd.DataFrame) -> list[str]:
    """The paper's claims whose coherent or diffuse twin has another verdict than the paper's
    quantity."""
    top = headline(long)
    lines = []
    for claim_id, row in top[top.section == "paper"].iterrows():
        twins = [
            f"the {field} field {cell(top.loc[f'{field}.{claim_id}'])}"
            for field in FIELDS
            if f"{field}.{claim_id}" in top.index and top.loc[f"{field}.{claim_id}", "verdict"] != row.verdict
        ]
        if twins and row.verdict != "not measured":
            lines.append(f"- `{claim_id}`: the paper's quantity {cell(row)}; " + "; ".join(twins) + ".")
    return lines


def _route_section(long: pd.DataFrame, route: str, where: str, label: str, top_label: str) -> list[str]:
    """Which of the paper's claims hold on ``route`` (measured ``where``): its verdict beside the
    headline's, where both were measured; ``label`` and ``top_label`` name their values."""
    paper = long[long.section == "paper"]
    top = headline(paper)
    other = paper[paper.route == route].set_index("id")
    measured = [i for i in other.index if other.loc[i, "verdict"] != "not measured" and i in top.index]
    if not measured:
        return []
    same = [i for i in measured if other.loc[i, "verdict"] == top.loc[i, "verdict"]]
    lines = [
        f"On {where}, {len(same)} of the {len(measured)} claims measured there have the headline's "
        "verdict" + ("; the others:" if len(same) < len(measured) else "."),
        "",
    ]
    lines += [
        f"- `{i}`: {top_label} {cell(top.loc[i])}, {label} {cell(other.loc[i])}."
        for i in measured
        if i not in same
    ]
    return lines


def _imported_sections(long: pd.DataFrame) -> list[tuple[str, list[str]]]:
    """One section per route on imported packings (their tiles, their long packings)."""
    if "packings" not in long:
        return []
    imported = long[(long.packings == "imported") & (long.section == "paper")]
    return [
        (
            f"On the imported packings: {route}",
            _route_section(
                long, route, f"the imported packings ({channel} channels)", "imported", "jns' packings"
            ),
        )
        for route, channel in imported[["route", "channel"]].drop_duplicates().itertuples(index=False)
    ]


def _notable_section(long: pd.DataFrame, conversion: dict[str, dict]) -> list[str]:
    top = headline(long)
    lines = []
    for claim_id, what in SHEAR_EXPONENTS:
        rows = _rows(long, claim_id)
        coherent = f"coherent.{claim_id}"
        if _measured(rows, "headline"):
            said = [f"by the headline measurement (the paper's quantity): {cell(rows.loc['headline'])}"]
            if _measured(rows, PAPER_ROUTE):
                said.append(
                    f"by the paper's method (LAMMPS, per-particle fit): {cell(rows.loc[PAPER_ROUTE])}"
                )
            if coherent in top.index and np.isfinite(top.loc[coherent, "value"]):
                said.append(f"by the coherent field: {cell(top.loc[coherent])}")
            if len(said) > 1:
                lines.append(
                    f"- **{what.capitalize()}** " + "; ".join(said) + f"; the paper: {BY_ID[claim_id].paper}."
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
    for claim_id in (*IOFFE_REGEL, *SPECTRAL_LINK, "tiling.vs_long", *ZERO_DAMPING, *SEDIMENT):
        if claim_id in top.index and np.isfinite(top.loc[claim_id, "value"]):
            row = top.loc[claim_id]
            if claim_id in IOFFE_REGEL:
                said = (
                    f"**Ioffe-Regel frequency** ({claim_id.split('.')[0]}): omega_IR / omega_c = {cell(row)}"
                )
            else:
                said = f"**`{claim_id}`**, {BY_ID[claim_id].statement}: {cell(row)}"
            lines.append(f"- {said} (basis: {row.basis}).")
    return lines


def _inconsistency_section(long: pd.DataFrame) -> list[str]:
    top = headline(long[long.section == "inconsistency"])
    return [
        f"- `{claim_id}`, {BY_ID[claim_id].statement}: jns measures {cell(row, verdict=False)}; the paper: "
        f"{BY_ID[claim_id].paper}."
        for claim_id, row in top.iterrows()
        if np.isfinite(row.value)
    ]


def findings_markdown(long: pd.DataFrame, waves: xr.Dataset | None = None) -> str:
    """The findings of a study as Markdown, from its claims long table (``results/claims.csv``)
    and its waves cube (for :func:`conversion_summary` of the headline solver; none without)."""
    top = headline(long[long.section == "paper"])
    lines = ["# What jns finds on this study", ""]
    chosen = top[top.solver.fillna("") != ""]
    conversion = {}
    if len(chosen):
        solver, fit = chosen.iloc[0].solver, chosen.iloc[0].fit
        conversion = conversion_summary(waves, solver) if waves is not None else {}
        lines += [
            f"Written from results/claims.csv and results/cubes/waves/. The headline measurement of "
            f"every wave claim of the paper is the {solver} solver with the {fit} fit (the paper's own "
            "quantity); the claims table (results/claims.md) gives every other route beside it.",
            "",
        ]
    else:
        lines += ["Written from results/claims.csv.", ""]
    lines += [summary_line(long), "", "## The paper's claims by verdict", ""]
    lines += _claims_section(long)
    for title, section in (
        (
            "Without the tiling",
            _route_section(
                long,
                UNTILED_ROUTE,
                "untiled channels (one long packing, the study's `long_channels`)",
                "untiled",
                "tiled",
            ),
        ),
        *_imported_sections(long),
        ("Where the coherent or diffuse field reads the paper's laws otherwise", _fields_section(long)),
        ("Notable findings", _notable_section(long, conversion)),
        ("Where the paper disagrees with itself", _inconsistency_section(long)),
    ):
        if section:
            lines += [f"## {title}", "", *section, ""]
    return "\n".join(lines).rstrip() + "\n"


__all__ = ["conversion_summary", "findings_markdown"]
