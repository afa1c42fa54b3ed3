"""The routes of the claims table: the ways jns measures the wave claims (pure).

A claim is measured by one or more *routes*: a wave solver, a fit (``jns.waves.quality.METHODS``),
a subset of the runs and a regime. The *headline* route measures the paper's own quantity as
cleanly as jns can: the frequency-domain steady state (no start-up transient, no time step;
LAMMPS where it is the only solver) with the paper's per-particle fit (Appendix B), in the
paper's regimes (gamma_hat <= 0.1, its low-damping regime; "above omega_c" as omega_c <
omega_hat < 1 for the exponents), seeds as replicates. The other routes of the paper's claims
are its own method (LAMMPS, per-particle fits), the headline without the runs flagged near a
Bragg condition of their tiling, and the headline over every gamma_hat and omega_hat of the
study (the regimes widened). The coherent (slab-mean) and diffuse fits measure other
quantities: their rows are jns' own findings (``coherent.<id>``, ``diffuse.<id>``), with, for
the coherent field and several seeds, the field pooled over the seeds beside each seed's. A study that
imports packings adds the headline's route on their own cube (the wave claims only).
"""

from __future__ import annotations

from dataclasses import dataclass

from jns.analysis import wave_scaling as wa
from jns.paper_claims import BY_ID


@dataclass(frozen=True)
class Route:
    """A way of measuring the wave claims: ``solver``, ``fit`` and ``subset`` of the runs
    (``all``, or ``no_bragg``: without the runs flagged near a Bragg condition), in the
    ``regime`` of the paper (``paper``: gamma_hat <= LOW_DAMPING, the exponents above omega_c
    below omega_hat = SCATTERING_TOP) or of the whole study (``wide``), on the ``channel``s
    tiled from the packings (the paper's) or cut from one long packing (``long``: untiled), of
    the ``packings`` jns generated or of those the config imports (``imported``: their own cube)."""

    name: str
    solver: str
    fit: str
    subset: str = "all"
    regime: str = "paper"
    channel: str = "tiled"
    packings: str = "jns"

    @property
    def field(self) -> str:
        """The field the route's fit measures: paper (per-particle), coherent or diffuse."""
        return "coherent" if self.fit == wa.ENSEMBLE else self.fit


def routes(
    solvers,
    seeds: int = 1,
    untiled: bool = False,
    imported: str | None = None,
    imported_channels=("tiled",),
) -> list[Route]:
    """The headline route first, then every other the config's ``solvers`` (with two ``seeds``
    or more, the seed-pooled coherent field; with ``untiled`` channels, the untiled route;
    with ``imported`` packings, the headline's rules on them, a route of that name on their
    tiles and one on their long packings, as ``imported_channels`` holds them) allow."""
    solvers = list(solvers)
    main = "frequency" if "frequency" in solvers else "lammps"
    lammps = "lammps" in solvers and main != "lammps"
    found = [Route("headline", main, "paper")]
    if lammps:
        found.append(Route("LAMMPS, paper fit (the paper's method)", "lammps", "paper"))
    found.append(Route("headline without Bragg-flagged runs", main, "paper", "no_bragg"))
    found.append(Route("headline, every gamma_hat and omega_hat", main, "paper", regime="wide"))
    if untiled:
        found.append(Route("untiled (one long packing)", main, "paper", channel="long"))
    for channel in imported_channels if imported else ():
        name = imported if channel == "tiled" else f"{imported}, untiled (their long packings)"
        found.append(Route(name, main, "paper", channel=channel, packings="imported"))
    found.append(Route(f"{main}, coherent fit", main, "coherent"))
    if untiled:
        found.append(Route("untiled, coherent fit", main, "coherent", channel="long"))
    if seeds > 1:
        found.append(Route("seed-pooled coherent field", main, wa.ENSEMBLE))
    if lammps:
        found.append(Route("LAMMPS, coherent fit", "lammps", "coherent"))
    found.append(Route(f"{main}, diffuse fit", main, "diffuse"))
    return found


def claim_id(measured_id: str, route: Route) -> str | None:
    """The id a route's measurement of ``measured_id`` is reported under: the paper's wave claims
    measured on the coherent or diffuse field become their ``coherent.`` or ``diffuse.`` twins
    (None where that twin is not a claim: e.g. a speed on the diffuse field)."""
    if route.field == "paper" or BY_ID[measured_id].stage != "waves":
        return measured_id
    twin = f"{route.field}.{measured_id}"
    return twin if twin in BY_ID else None
