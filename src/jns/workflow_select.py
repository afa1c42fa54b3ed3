"""The workflow's choices: which runs each job and figure takes, and the names of its rules.

Pure functions of a validated config over the runs of :mod:`jns.plan`, for the Snakefile's
``workflow/rules/common.smk``, which keeps only what needs Snakemake (wildcards, the shell).

* Jobs (:func:`mode_jobs`, :func:`sweep_jobs`): one rule per packing's modes and per wave sweep
  (jns.plan.mode_batches, jns.plan.wave_sweeps), named by :func:`job_name` and
  :func:`rule_name`, with their outputs, option lists, memory, time limit and priority.
* Figures (:func:`figure_choice`, :func:`particle_runs`, :func:`spectrum_map_runs`): the paper's
  choices, Figs. 6-8 at P_hat near 0.02 and Figs. 7 and 8 at gamma_hat near 0.1 (on a log
  scale: jns.analysis.scaling.nearest_on_log_scale), Figs. 7 and 8 at the highest
  omega / omega_c below 1 and the lowest above.
* Imported packings (:func:`imported_source`, :func:`import_options`, :func:`imported_cubes`).
"""

from __future__ import annotations

import re
import shlex
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from jns.analysis.scaling import nearest_on_log_scale
from jns.packings.sources import url_name
from jns.plan import (
    estimate_seconds,
    fmt,
    imported_mode_runs,
    imported_spectrum_runs,
    imported_wave_runs,
    memory_mb,
    mode_batches,
    mode_runs,
    parse_tile,
    run_dim,
    run_path,
    runtime_minutes,
    scheme,
    spectrum_runs,
    wave_omega_hat,
    wave_runs,
    wave_solvers,
    wave_sweeps,
)

# --- jobs and their rules ---


def packing_shape(tile: str) -> tuple[int, int]:
    """(disks, aspect) that ``jns packing`` makes for a tile name (jns.plan.tile_name)."""
    n, aspect = parse_tile(tile)
    return n * aspect, aspect


def packing_options(tile: str, dim: int = 2) -> str:
    """``jns packing``'s shape options for a tile name: --n and --aspect, and --dim in 3D."""
    n, aspect = packing_shape(tile)
    return f"--n {n} --aspect {aspect}" + ("" if dim == 2 else f" --dim {dim}")


def job_name(packing_job: dict) -> str:
    """A packing's name in the names of its jobs and logs: its file's stem, or imported/<label>
    (a label may be any generated packing's name)."""
    if "label" in packing_job:
        return f"imported/{packing_job['label']}"
    return Path(run_path("packing", packing_job)).stem


def rule_name(prefix: str, name: str) -> str:
    """A per-packing rule's name, ``prefix``_``name`` as a Python identifier (. as p, - as m)."""
    name = re.sub(r"\W", "_", name.replace(".", "p").replace("-", "m").replace("+", ""))
    return f"{prefix}_{name}"


def mode_job(batch: dict, config: dict) -> dict:
    """A modes job (jns.plan.mode_batches: one per packing): its rule name, packing, outputs
    and --gamma-hat list, memory and time limit."""
    name = job_name(batch)
    return {
        "rule": rule_name("modes_of", name),
        "name": name,
        "packing": run_path("packing", batch),
        "outputs": [run_path("modes", run) for run in batch["runs"]],
        "gamma_hat": " ".join(fmt(run["gamma_hat"]) for run in batch["runs"]),
        "mem_mb": memory_mb("modes", batch, config),
        "runtime": runtime_minutes("modes_batch", batch, config),
    }


def mode_jobs(config: dict) -> list[dict]:
    """Every modes job of the config, the generated packings' then the imported ones'."""
    batches = mode_batches(mode_runs(config) + imported_mode_runs(config))
    return [mode_job(batch, config) for batch in batches]


def sweep_job(sweep: dict, config: dict) -> dict:
    """A wave sweep's job (jns.plan.wave_sweeps: one per packing, and per gamma_hat in LAMMPS):
    its rule name, packing, outputs (for each (gamma_hat, ratio) pair one file per polarization,
    the order ``jns wave --out`` takes), its --gamma-hat and --omega-hat lists, memory, time
    limit and estimated seconds."""
    name = job_name(sweep)
    if sweep["solver"] == "lammps":
        name += f"_gamma{fmt(sweep['runs'][0]['gamma_hat'])}"
    polarizations = config["waves"]["polarizations"]
    runs = {(run["gamma_hat"], run["ratio"], run["polarization"]) for run in sweep["runs"]}
    # every polarization of every pair, or the outputs would name runs the sweep does not make
    assert runs == {(g, r, pol) for g, r in sweep["drives"] for pol in polarizations}
    outputs = [
        run_path("wave", {**sweep, "polarization": pol, "gamma_hat": g, "ratio": r})
        for g, r in sweep["drives"]
        for pol in polarizations
    ]
    return {
        "rule": rule_name(f"wave_{sweep['solver']}", name),
        "name": f"{sweep['solver']}/{name}",
        "solver": sweep["solver"],
        "packing": run_path("packing", sweep),
        "outputs": outputs,
        "gamma_hat": " ".join(fmt(g) for g, _ in sweep["drives"]),
        "omega_hat": " ".join(fmt(wave_omega_hat(sweep["P_hat"], r)) for _, r in sweep["drives"]),
        "mem_mb": memory_mb("wave_sweep", sweep),
        "runtime": runtime_minutes("wave_sweep", sweep, config),
        "estimate": estimate_seconds("wave_sweep", sweep, config),
    }


def sweep_jobs(config: dict, waves: list[dict] | None = None) -> list[dict]:
    """Every wave sweep's job (frequency domain, then LAMMPS; the generated packings' then the
    imported ones'), each with a ``priority`` from 0 to 9 by its estimate, the longest highest
    (below the packings' 10), so that two cores finish together. ``waves``: the config's
    jns.plan.wave_runs when at hand."""
    waves = wave_runs(config) if waves is None else waves
    runs = waves + imported_wave_runs(config)
    jobs = [
        sweep_job(sweep, config) for solver in ("frequency", "lammps") for sweep in wave_sweeps(runs, solver)
    ]
    longest = max((job["estimate"] for job in jobs), default=1)
    for job in jobs:
        job["priority"] = round(9 * job["estimate"] / longest)
    return jobs


# --- the figures' runs ---


@dataclass(frozen=True)
class FigureChoice:
    """The waves figures' runs: the figures' ``solver`` (the frequency domain's steady state when
    it runs, LAMMPS runs drawn on top of its curves; else LAMMPS), Figs. 7 and 8's
    ``particle_solver`` (LAMMPS, the paper's, when it runs), the figures' ``fit``
    (jns.waves.quality.METHODS), Figs. 6-8's ``P_hat`` (near 0.02), Figs. 7 and 8's
    ``gamma_hat`` (near 0.1), ``N`` and ``seed`` (the waves' first)."""

    solver: str
    particle_solver: str
    fit: str
    P_hat: float
    gamma_hat: float
    N: int
    seed: int


def figure_choice(config: dict) -> FigureChoice:
    """The config's :class:`FigureChoice`."""
    c, solvers = config["waves"], wave_solvers(config)
    return FigureChoice(
        solver="frequency" if "frequency" in solvers else "lammps",
        particle_solver="lammps" if "lammps" in solvers else "frequency",
        fit=c.get("fit", "paper"),
        P_hat=nearest_on_log_scale(c["P_hat"], 0.02),
        gamma_hat=nearest_on_log_scale(c["gamma_hat"], 0.1),
        N=c["N"][0],
        seed=c["seeds"][0],
    )


def particle_runs(config: dict, waves: list[dict] | None = None) -> dict[str, list[dict]]:
    """Figs. 7 and 8's runs per polarization: among the config's wave runs (``waves``, its
    jns.plan.wave_runs when at hand) of the figures' particle solver, N, P_hat, seed and
    gamma_hat on square tiles, the highest ratio omega / omega_c below 1 and the lowest above
    (one, or none, where the config has fewer)."""
    choice = figure_choice(config)
    waves = wave_runs(config) if waves is None else waves
    chosen = {}
    for polarization in config["waves"]["polarizations"]:
        wanted = {
            "solver": choice.particle_solver,
            "polarization": polarization,
            "N": choice.N,
            "P_hat": choice.P_hat,
            "seed": choice.seed,
            "gamma_hat": choice.gamma_hat,
            "aspect": 1,
        }
        runs = sorted(
            (wave for wave in waves if all(wave[key] == wanted[key] for key in wanted)),
            key=lambda wave: wave["ratio"],
        )
        below, above = [w for w in runs if w["ratio"] < 1], [w for w in runs if w["ratio"] > 1]
        chosen[polarization] = below[-1:] + above[:1]
    return chosen


def tile_size_choice(config: dict) -> tuple[float, float]:
    """(P_hat, gamma_hat) of the tile-size figure: the tile-size study's, else the figures'."""
    choice, t = figure_choice(config), config.get("tile_sizes", {})
    return t.get("P_hat", choice.P_hat), t.get("gamma_hat", choice.gamma_hat)


def compares_solvers(config: dict) -> bool:
    """Whether both solvers run waves (then the cross-validation table and figure are made)."""
    return set(wave_solvers(config)) == {"lammps", "frequency"}


def mode_figure_choice(config: dict) -> dict:
    """Figs. 3 and 4's runs (as jns.plan.picture_runs chooses them, in 3D too, which has no
    pictures): the modes' smallest ``gamma_hat``, the ``pressures`` (highest, lowest: one if
    they are one) and the pictured packing's ``N`` (the smallest) and ``seed`` (the first)."""
    c, pressures = config["modes"], config["packings"]["P_hat"]
    return {
        "gamma_hat": min(c["gamma_hat"]),
        "pressures": [max(pressures), min(pressures)],
        "N": min(c["N"]),
        "seed": c["seeds"][0],
    }


def spectrum_map_runs(config: dict) -> list[dict]:
    """The S(k, omega) maps' spectrum runs: the highest and lowest P_hat of the spectra (one if
    they are one) at their smallest gamma_hat, first N, seed, polarization and dashpot model;
    none without spectra."""
    if not spectrum_runs(config):
        return []
    c = config["spectra"]
    pressures = c.get("P_hat", config["packings"]["P_hat"])
    return [
        {
            "N": c["N"][0],
            "P_hat": p,
            "seed": c["seeds"][0],
            "gamma_hat": min(c["gamma_hat"]),
            "polarization": c["polarizations"][0],
            "dashpots": c["dashpots"][0],
            **run_dim(config),
        }
        for p in dict.fromkeys([max(pressures), min(pressures)])
    ]


# --- imported packings and the runs of a job's wildcards ---


def imported_label_pattern(labels) -> str:
    """The label wildcard's pattern: exactly one of ``labels`` (none: a pattern matching
    nothing)."""
    return "|".join(re.escape(label) for label in labels) or "(?!)"


def imported_source(f: dict) -> str:
    """The file an imported packing (a config entry) is read from: its path, or its download."""
    if "path" in f:
        return f["path"]
    return scheme("imported_source", label=f["label"], name=url_name(f["url"]))


def import_options(f: dict) -> str:
    """``jns import``'s checks of a file against its config entry (N, P_hat, sha256, format, a
    long box's aspect and repeat length) and its index (P_hat, seed), shell-quoted."""
    options = ["--sha256", f["sha256"], "--n", f["N"], "--p-hat", fmt(f["P_hat"])]
    options += ["--seed", f["seed"]] if "seed" in f else []
    options += ["--format", f["format"]] if "format" in f else []
    options += ["--aspect", fmt(f["aspect"])] if "aspect" in f else []
    options += ["--x-period", fmt(f["x_period"])] if "x_period" in f else []
    return " ".join(shlex.quote(str(option)) for option in options)


def imported_cubes(config: dict) -> dict[str, str]:
    """The imported packings' cubes, by kind (modes, waves, spectra), of the kinds they run."""
    runs = {
        "modes": imported_mode_runs(config),
        "waves": imported_wave_runs(config),
        "spectra": imported_spectrum_runs(config),
    }
    return {kind: scheme("imported_cube", kind=kind) for kind in runs if runs[kind]}


def wildcard_run(wildcards: Mapping, imported: Mapping[str, dict], dim: int = 2) -> dict:
    """A job's wildcards (a ``label``, a ``tile`` or an ``N``, and ``P_hat``) as a run of
    jns.plan, numbers parsed: N, aspect and P_hat (an imported file's, of ``imported`` by
    label, as its config entry declares them), and the study's ``dim`` where it is 3."""
    if "label" in wildcards:
        f = imported[wildcards["label"]]
        return {"N": f["N"], "aspect": 1, "P_hat": f["P_hat"]}
    if "tile" in wildcards:
        n, aspect = parse_tile(wildcards["tile"])
    else:
        n, aspect = int(wildcards["N"]), 1
    return {
        "N": n,
        "aspect": aspect,
        "P_hat": float(wildcards["P_hat"]),
        **({} if dim == 2 else {"dim": dim}),
    }
