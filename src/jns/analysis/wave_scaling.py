"""The paper's wave-speed and attenuation claims, measured from the waves cube (pure).

Every function takes the tidy table of kept runs (:func:`kept_runs`) and returns numbers; the
figures draw them and the claims table reports them. Regimes: below omega_c (omega_hat /
omega_c < 1) and above (> 1), omega_c = P_hat^(1/2) of the target P_hat.

Wave speeds and the moduli (the paper's Eq. for c^2 phi F): in 2D c^2 rho_bulk = B + G with
rho_bulk = m N / L^2 (the tile's disks, rattlers removed). The paper writes rho_bulk =
m phi F / d^2, which is the same for an exact 50:50 mixture; jns uses N / L^2 directly, so
its "c^2 phi F" is c_hat^2 N d^2 / L^2.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import xarray as xr

from jns import laws
from jns.analysis.scaling import NO_FIT, ExponentFit, pooled_exponent, prefactor_fit, slope_break
from jns.paper_claims import B0_ELLENBROEK, LOW_DAMPING
from jns.waves.coherent import IOFFE_REGEL_THRESHOLD

SPEED_R2_MIN = 0.9  # the phase fit's R^2 from which its slope is taken as a wave speed
MODULI_MIN_PRESSURES = 3  # the pressures a modulus law is fitted over, at least
ENSEMBLE = "ensemble"  # kept_runs' method for the coherent field pooled over seeds
ENSEMBLE_SEED = 0  # the seed label of its rows
EMPTY_RUNS = [
    "polarization",
    "N",
    "seed",
    "P_hat",
    "gamma_hat",
    "omega_hat",
    "omega_over_omega_c",
    "alpha_hat",
]


def kept_runs(
    cube: xr.Dataset, solver: str = "lammps", channel: str = "tiled", method: str = "paper"
) -> pd.DataFrame:
    """One row per run of ``solver`` on ``channel`` (tiled, the paper's channels, or long) kept
    by the quality filters of ``method`` (jns.waves.quality.METHODS: its alpha_hat, k_hat and c_hat),
    with ``omega_over_omega_c``, ``omega_hat`` and ``modulus`` (c_hat^2 rho_bulk, the paper's
    c^2 phi F). ``method`` = ENSEMBLE: one row per cell with two seeds or more, the fits of
    their pooled coherent field (``seed`` = ENSEMBLE_SEED; the runs' other variables averaged
    over the seeds)."""
    fit = "coherent" if method == ENSEMBLE else method
    wanted = {"solver": solver, "channel": channel, "fit": fit}
    if not all(dim in cube.dims and value in cube[dim].values for dim, value in wanted.items()):
        return pd.DataFrame(columns=EMPTY_RUNS)
    per_run = [name for name, variable in cube.data_vars.items() if "seed" in variable.dims]
    if method == ENSEMBLE:
        if "alpha_hat_ensemble" not in cube:
            return pd.DataFrame(columns=EMPTY_RUNS)
        names = ("alpha_hat", "k_hat", "c_hat", "r2_amplitude", "r2_phase", "filtered")
        cell = {"solver": solver, "channel": channel}
        others = [n for n in per_run if "fit" not in cube[n].dims and cube[n].dtype.kind == "f"]
        averaged = cube[others].sel(cell).mean("seed")
        pooled = cube[[f"{n}_ensemble" for n in names]].sel(cell)
        table = (
            xr.merge(
                [averaged, pooled.rename({f"{n}_ensemble": n for n in names})],
                compat="no_conflicts",
                join="outer",
            )
            .to_dataframe()
            .reset_index()
        )
        table["seed"] = ENSEMBLE_SEED
    else:
        table = cube[per_run].sel(wanted).to_dataframe().reset_index()
    table = table[table.filtered == ""].drop(
        columns=["solver", "channel", "fit", "filtered"], errors="ignore"
    )
    table["modulus"] = table.c_hat**2 * table.number_density
    return table.reset_index(drop=True)


SHEARS = ("shear", "2")  # the shear polarizations of 3D: along y, and the axis 2 (z)


def pooled_shears(runs: pd.DataFrame) -> pd.DataFrame:
    """``runs`` with both shear polarizations of 3D (:data:`SHEARS`) as ``shear``: one
    statistic of one transverse wave (2D runs unchanged)."""
    if not (runs.polarization.astype(str) == SHEARS[1]).any():
        return runs
    return runs.assign(polarization=runs.polarization.astype(str).replace({SHEARS[1]: SHEARS[0]}))


def regime(runs: pd.DataFrame, which: str) -> pd.DataFrame:
    """The runs below (``which`` = 'below') or above ('above') omega_c."""
    return runs[runs.omega_over_omega_c < 1] if which == "below" else runs[runs.omega_over_omega_c > 1]


def low_limit_speeds(runs: pd.DataFrame, polarization: str) -> pd.DataFrame:
    """Per P_hat, c_hat and c^2 rho_bulk in the low-frequency, low-damping limit: the runs at
    the smallest gamma_hat and the smallest omega_hat below omega_c (mean over seeds and N)
    among those whose phase fit has R^2 >= ``SPEED_R2_MIN`` (a phase that does not grow
    linearly along the channel measures no speed)."""
    below = regime(runs[runs.polarization == polarization], "below")
    below = below[below.r2_phase >= SPEED_R2_MIN]
    rows = []
    for p_hat, at_p in below.groupby("P_hat"):
        at_gamma = at_p[at_p.gamma_hat == at_p.gamma_hat.min()]
        chosen = at_gamma[at_gamma.omega_hat == at_gamma.omega_hat.min()]
        rows.append(
            {
                "P_hat": p_hat,
                "gamma_hat": chosen.gamma_hat.iloc[0],
                "omega_hat": chosen.omega_hat.iloc[0],
                "c_hat": chosen.c_hat.mean(),
                "modulus": chosen.modulus.mean(),
                "phi": chosen.phi.mean(),
            }
        )
    return pd.DataFrame(rows, columns=["P_hat", "gamma_hat", "omega_hat", "c_hat", "modulus", "phi"])


def moduli(runs: pd.DataFrame) -> dict:
    """G_0 (shear: c^2 rho = G_0 P^(1/2)), the free shear exponent, and B_1 + G_0 (compression:
    c^2 rho = B_0 + (B_1 + G_0) P^(1/2), B_0 fixed at the paper's B0_ELLENBROEK), each with its
    standard error; the free exponent of c^2 rho - B_0 in P_hat (compression); B_1. A
    polarization measured at fewer than ``MODULI_MIN_PRESSURES`` pressures gives NaN (two points
    fix a line and say nothing about a law)."""
    shear, compression = (
        speeds if len(speeds) >= MODULI_MIN_PRESSURES else speeds.iloc[:0]
        for speeds in (low_limit_speeds(runs, "shear"), low_limit_speeds(runs, "compression"))
    )
    g0, g0_err = prefactor_fit(shear.P_hat, shear.modulus, 0.5)
    b1_g0, b1_g0_err = prefactor_fit(compression.P_hat, compression.modulus, 0.5, offset=B0_ELLENBROEK)
    return {
        "G0": g0,
        "G0_err": g0_err,
        "shear_exponent": pooled_exponent(shear.P_hat, shear.modulus),
        "compression_exponent": pooled_exponent(compression.P_hat, compression.modulus - B0_ELLENBROEK),
        "B1_plus_G0": b1_g0,
        "B1_plus_G0_err": b1_g0_err,
        "B1": b1_g0 - g0,
        "n_shear": len(shear),
        "n_compression": len(compression),
    }


def gamma_exponent(runs: pd.DataFrame, polarization: str, which: str) -> ExponentFit:
    """The exponent of alpha_hat in gamma_hat, pooled over every (N, seed, P_hat, omega_hat)."""
    sel = regime(runs[runs.polarization == polarization], which)
    if sel.empty:
        return NO_FIT
    return pooled_exponent(sel.gamma_hat, sel.alpha_hat, groups_of(sel, ["N", "seed", "P_hat", "omega_hat"]))


def omega_exponent(runs: pd.DataFrame, polarization: str, which: str) -> ExponentFit:
    """The exponent of alpha_hat in omega_hat, pooled over every (N, seed, P_hat, gamma_hat)."""
    sel = regime(runs[runs.polarization == polarization], which)
    if sel.empty:
        return NO_FIT
    return pooled_exponent(sel.omega_hat, sel.alpha_hat, groups_of(sel, ["N", "seed", "P_hat", "gamma_hat"]))


def pressure_residual(
    runs: pd.DataFrame, polarization: str = "compression", frequency: str = "omega_hat", which: str = "below"
) -> ExponentFit:
    """The exponent of P_hat left in alpha_hat / (gamma_hat x^2) ``which`` side of omega_c, pooled
    over every (N, seed, gamma_hat, omega_over_omega_c). The paper reads both ways: its text has
    alpha ~ gamma omega^2 P^(1/4) (x = ``omega_hat``), its Fig. 10 collapses alpha / (gamma
    P^(1/4)) against omega / omega_c (x = ``omega_over_omega_c``: the exponent of P_hat in alpha
    at fixed gamma_hat and omega / omega_c); the second exponent is the first plus 1."""
    sel = regime(runs[runs.polarization == polarization], which)
    if sel.empty:
        return NO_FIT
    scaled = sel.alpha_hat / (sel.gamma_hat * sel[frequency] ** 2)
    return pooled_exponent(
        sel.P_hat, scaled, groups_of(sel, ["N", "seed", "gamma_hat", "omega_over_omega_c"])
    )


MATCHED = ["N", "seed", "P_hat", "gamma_hat", "omega_over_omega_c"]


def polarization_ratio(runs: pd.DataFrame) -> pd.DataFrame:
    """alpha_hat of shear over alpha_hat of compression, per run made both ways (``MATCHED``)."""
    both = runs[runs.polarization == "shear"].merge(
        runs[runs.polarization == "compression"], on=MATCHED, suffixes=("_shear", "_compression")
    )
    both["ratio"] = both.alpha_hat_shear / both.alpha_hat_compression
    return both[[*MATCHED, "ratio"]]


def damping_pairs(runs: pd.DataFrame, pairs) -> pd.DataFrame:
    """alpha_hat at gamma_2 over alpha_hat at gamma_1 for each (gamma_1, gamma_2) of ``pairs``,
    per run made at both dampings (every other key of ``MATCHED`` and the polarization equal)."""
    keys = ["polarization", *(key for key in MATCHED if key != "gamma_hat")]
    columns = [*keys, "gamma_1", "gamma_2", "ratio"]
    found = []
    for gamma_1, gamma_2 in pairs:
        first = runs[np.isclose(runs.gamma_hat, gamma_1, rtol=1e-9, atol=0)]
        second = runs[np.isclose(runs.gamma_hat, gamma_2, rtol=1e-9, atol=0)]
        both = first.merge(second, on=keys, suffixes=("", "_2"))
        found.append(
            both.assign(gamma_1=gamma_1, gamma_2=gamma_2, ratio=both.alpha_hat_2 / both.alpha_hat)[columns]
        )
    return pd.concat(found, ignore_index=True) if found else pd.DataFrame(columns=columns)


def damping_ratio(runs: pd.DataFrame, factor: float) -> pd.DataFrame:
    """:func:`damping_pairs` of every gamma_hat of ``runs`` with ``factor`` times it."""
    gammas = sorted(set(runs.gamma_hat))
    pairs = [(g, h) for g in gammas for h in gammas if np.isclose(h, factor * g, rtol=1e-6)]
    return damping_pairs(runs, pairs)


def spreads(values: pd.DataFrame, cell: list[str], relative: bool = True) -> dict[str, tuple[float, int]]:
    """How much ``values.value`` changes with the tile size N and with the seed: per ``cell`` and
    seed, the spread across N; per ``cell`` and N, the spread across seeds ((max - min) / mean if
    ``relative``, else max - min); {"N" | "seed": (median spread, number of groups)}."""
    found = {}
    for across, within in (("N", "seed"), ("seed", "N")):
        spread = []
        for _, group in values[np.isfinite(values.value)].groupby([*cell, within]):
            if group[across].nunique() >= 2:
                change = group.value.max() - group.value.min()
                spread.append(change / group.value.mean() if relative else change)
        found[across] = (float(np.median(spread)) if spread else np.nan, len(spread))
    return found


def speed_frequency_change(runs: pd.DataFrame, polarization: str) -> tuple[float, float, int]:
    """How much c_hat changes across omega_c: on each packing (N, seed, P_hat) at each gamma_hat
    with runs on both sides of omega_c, |median c_hat above / median c_hat below - 1|; (the
    median and the largest over those cells, the number of cells)."""
    if "c_hat" not in runs:  # no runs
        return np.nan, np.nan, 0
    sel = runs[(runs.polarization == polarization) & np.isfinite(runs.c_hat) & (runs.c_hat > 0)]
    changes = []
    for _, group in sel.groupby(["N", "seed", "P_hat", "gamma_hat"]):
        below, above = regime(group, "below").c_hat, regime(group, "above").c_hat
        if len(below) and len(above):
            changes.append(float(abs(above.median() / below.median() - 1)))
    if not changes:
        return np.nan, np.nan, 0
    return float(np.median(changes)), float(max(changes)), len(changes)


def speed_damping_sensitivity(runs: pd.DataFrame, polarization: str) -> tuple[float, float, int]:
    """How much c_hat changes with damping in the paper's low-damping regime: on each packing
    (N, seed, P_hat) at each omega_hat below omega_c, the relative change (max - min) / mean of
    c_hat over the gamma_hat <= LOW_DAMPING; (the median and the largest over those cells, the
    number of cells). The median reads "largely insensitive"; the largest shows the worst cell."""
    sel = regime(runs[runs.polarization == polarization], "below")
    sel = sel[sel.gamma_hat <= LOW_DAMPING]
    changes = [
        (g.c_hat.max() - g.c_hat.min()) / g.c_hat.mean()
        for _, g in sel.groupby(["N", "seed", "P_hat", "omega_hat"])
        if len(g) > 1
    ]
    if not changes:
        return np.nan, np.nan, 0
    return float(np.median(changes)), float(max(changes)), len(changes)


def regime_medians(runs: pd.DataFrame, polarization: str, column: str) -> tuple[float, float]:
    """The median of ``column`` (e.g. transverse_ratio, r2_phase) below and above omega_c."""
    sel = runs[runs.polarization == polarization]
    return tuple(
        float(regime(sel, which)[column].median()) if not regime(sel, which).empty else np.nan
        for which in ("below", "above")
    )


CROSSOVER_GROUPS = ("polarization", "N", "seed", "P_hat", "gamma_hat")


def wave_crossovers(runs: pd.DataFrame, by: tuple[str, ...] = CROSSOVER_GROUPS) -> pd.DataFrame:
    """Per group of ``by`` (P_hat among them): the crossover omega_x where alpha_hat(omega_hat)
    changes slope (:func:`jns.analysis.scaling.slope_break`, a broken power law with a free
    break), its slopes below and above, and omega_x / omega_c. A group without a fall of slope
    (or with too few frequencies) has omega_x NaN. The break is found where the curve bends,
    not where two fitted laws meet: under alpha = A gamma omega^2 below and B gamma^b omega
    above, their meeting point B / A moves as gamma^(b - 1) while the bend stays put."""
    rows = []
    for key, group in runs[runs.alpha_hat > 0].groupby(list(by)):
        found = slope_break(group.omega_hat, group.alpha_hat)
        omega_c = laws.omega_c(float(group.P_hat.iloc[0]))
        rows.append(
            {
                **dict(zip(by, key)),
                "omega_x": found.x_break,
                "slope_below": found.below,
                "slope_above": found.above,
                "ratio": found.x_break / omega_c,
            }
        )
    return pd.DataFrame(rows, columns=[*by, "omega_x", "slope_below", "slope_above", "ratio"])


def ioffe_regel_frequencies(
    runs: pd.DataFrame, threshold: float = IOFFE_REGEL_THRESHOLD, by: tuple[str, ...] = CROSSOVER_GROUPS
) -> pd.DataFrame:
    """Per group of ``by`` (coherent-method runs, with ``ioffe_regel`` = k_hat / alpha_hat):
    the frequency omega_IR where k / alpha falls to ``threshold``, interpolated log-log between
    the last run above it and the first below (NaN where it never falls below it), with
    ``omega_IR / omega_c``, and ``highest_above``: the largest omega / omega_c still above."""
    rows = []
    columns = [*by, "omega_ir", "ratio", "highest_above"]
    valid = (
        runs[np.isfinite(runs.ioffe_regel) & (runs.ioffe_regel > 0)]
        if "ioffe_regel" in runs
        else runs.iloc[:0]
    )
    for key, group in valid.groupby(list(by)):
        group = group.sort_values("omega_hat")
        above = group.ioffe_regel.to_numpy() > threshold
        omega = group.omega_hat.to_numpy()
        omega_c = float(laws.omega_c(group.P_hat.iloc[0]))
        crossing = np.flatnonzero(above[:-1] & ~above[1:])
        omega_ir = np.nan
        if crossing.size:
            i = crossing[0]
            ratio = group.ioffe_regel.to_numpy()
            t = np.log(ratio[i] / threshold) / np.log(ratio[i] / ratio[i + 1])
            omega_ir = float(np.exp(np.log(omega[i]) + t * np.log(omega[i + 1] / omega[i])))
        highest = float(omega[above].max() / omega_c) if above.any() else np.nan
        rows.append(
            {
                **dict(zip(by, key)),
                "omega_ir": omega_ir,
                "ratio": omega_ir / omega_c,
                "highest_above": highest,
            }
        )
    return pd.DataFrame(rows, columns=columns)


def groups_of(table: pd.DataFrame, columns: list[str]) -> np.ndarray:
    """A group label per row of ``table``: one per combination of ``columns``."""
    return table.groupby(columns, sort=False).ngroup().to_numpy()


def without_bragg(runs: pd.DataFrame) -> pd.DataFrame:
    """The runs not flagged near a Bragg condition of their tiling (jns.waves.quality.near_bragg)."""
    return runs[runs.near_bragg != 1] if "near_bragg" in runs else runs


def without_dampings(runs: pd.DataFrame, dampings) -> pd.DataFrame:
    """The runs at none of ``dampings`` (the zero-damping study's gamma_hat: they enter its own
    rows only, never the paper's fits or figures)."""
    dampings = list(dampings)
    return runs[~np.isin(runs.gamma_hat, dampings)] if dampings and len(runs) else runs


def runs_at(runs: pd.DataFrame, p_hat: float, gamma_hat: float) -> pd.DataFrame:
    """The runs at one (P_hat, gamma_hat), as a study of the config names them."""
    return runs[np.isclose(runs.P_hat, p_hat) & np.isclose(runs.gamma_hat, gamma_hat)]


def layout_ratio(
    tiled: pd.DataFrame, long: pd.DataFrame, n: int, p_hat: float, gamma_hat: float
) -> pd.DataFrame:
    """Per (polarization, omega_hat) run both ways at ``p_hat`` and ``gamma_hat``: alpha_hat of
    tiles of ``n`` disks over alpha_hat of one long packing as wide (seeds averaged)."""

    def at(runs):
        sel = runs_at(runs[runs.N == n], p_hat, gamma_hat)
        return sel.groupby(["polarization", "omega_hat"]).alpha_hat.mean()

    columns = ["polarization", "omega_hat", "tiled", "long", "ratio"]
    alpha_tiled, alpha_long = at(tiled), at(long)
    if alpha_tiled.empty or alpha_long.empty:
        return pd.DataFrame(columns=columns)
    both = pd.concat({"tiled": alpha_tiled, "long": alpha_long}, axis=1).dropna().reset_index()
    both["ratio"] = both.tiled / both.long
    return both[columns]


def layout_table(tiled: pd.DataFrame, long: pd.DataFrame, p_hat: float, gamma_hat: float) -> pd.DataFrame:
    """alpha_hat per (polarization, omega / omega_c) at ``p_hat`` and ``gamma_hat``: one column
    per tile size ('tiles N = n') and per long-packing width ('long N = n'), seeds averaged."""
    columns = {}
    for layout, runs in (("tiles", tiled), ("long", long)):
        for n, at in runs_at(runs, p_hat, gamma_hat).groupby("N"):
            columns[f"{layout} N = {n}"] = at.groupby(["polarization", "omega_over_omega_c"]).alpha_hat.mean()
    if not columns:
        return pd.DataFrame(columns=["polarization", "omega_over_omega_c"])
    return pd.concat(columns, axis=1).sort_index().reset_index()
