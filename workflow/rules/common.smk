# Helpers shared by all the workflow files: output paths built from the config's runs (one
# definition of the runs, jns.plan, shared with `jns plan`).
import math
import re
import shlex
import sys
from pathlib import Path

from snakemake_interface_executor_plugins.settings import DeploymentMethod

from jns.packings.sources import url_name
from jns.plan import (
    estimate_seconds,
    fmt,
    imported_files,
    imported_mode_runs,
    imported_packing_runs,
    imported_spectrum_runs,
    imported_wave_runs,
    memory_mb,
    mode_batches,
    mode_runs,
    packing_path,
    packing_runs,
    parse_tile,
    picture_runs,
    run_path,
    runtime_minutes,
    scheme,
    spectrum_runs,
    wave_cube_parts,
    wave_omega_hat as omega_of,
    wave_runs,
    wave_solvers,
    wave_sweeps,
)


def packing_shape(tile):
    """(disks, aspect) that `jns packing` makes for a tile name."""
    n, aspect = parse_tile(tile)
    return n * aspect, aspect


PACKINGS = [packing_path(**packing) for packing in packing_runs(config)]

# imported packings (imported_packings) by label: their runs' files and cubes, apart from the
# generated packings' (jns.plan: the imported_* schemes)
IMPORTED = {f["label"]: f for f in imported_files(config)}
# the label wildcard: the config's labels only ((?!) matches nothing)
IMPORTED_LABELS = "|".join(re.escape(label) for label in IMPORTED) or "(?!)"
IMPORTED_PACKINGS = [run_path("packing", run) for run in imported_packing_runs(config)]
IMPORTED_MODES = [run_path("modes", run) for run in imported_mode_runs(config)]
IMPORTED_WAVES = [run_path("wave", run) for run in imported_wave_runs(config)]
IMPORTED_SPECTRA = [run_path("spectrum", run) for run in imported_spectrum_runs(config)]
IMPORTED_CUBES = {
    kind: scheme("imported_cube", kind=kind)
    for kind, runs in (
        ("modes", IMPORTED_MODES),
        ("waves", IMPORTED_WAVES),
        ("spectra", IMPORTED_SPECTRA),
    )
    if runs
}
IMPORTED_WAVES_CUBE = [IMPORTED_CUBES["waves"]] if "waves" in IMPORTED_CUBES else []
IMPORTED_SUMMARY = ["results/packings/imported/summary.csv"] if IMPORTED else []


# the software of every rule (see workflow/envs/jns.yaml; the default run uses .venv)
ENV = "../envs/jns.yaml"
# the rules' `jns`: snakemake's own interpreter's (a shell function: no activated environment
# needed), or under --sw-deployment-method conda the environment's; bash's strict mode kept
if DeploymentMethod.CONDA not in workflow.deployment_settings.deployment_method:
    shell.prefix(
        f'set -euo pipefail; jns() {{{{ {shlex.quote(sys.executable)} -m jns "$@"; }}}}; '
    )


MODES = [run_path("modes", modes) for modes in mode_runs(config)]


def job_name(packing_job):
    """A packing's name in the names of its jobs and logs (its file's stem, or imported/<label>,
    since a label may be any generated packing's name)."""
    if "label" in packing_job:
        return f"imported/{packing_job['label']}"
    return Path(run_path("packing", packing_job)).stem


def rule_name(prefix, name):
    """A per-packing rule's name: ``prefix``_``name`` as a Python identifier."""
    name = re.sub(r"\W", "_", name.replace(".", "p").replace("-", "m").replace("+", ""))
    return f"{prefix}_{name}"


def mode_job(batch):
    """A modes job (one per packing): its rule name, packing, outputs and --gamma-hat list."""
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


MODE_BATCHES = [
    mode_job(batch)
    for batch in mode_batches(mode_runs(config) + imported_mode_runs(config))
]


SPECTRA = [run_path("spectrum", run) for run in spectrum_runs(config)]

# Fig. 3(b-e): modes with eigenvectors at the smallest N and gamma_hat, highest and lowest P_hat
PICTURE_RUNS = picture_runs(config)
PICTURE_RUN = {key: PICTURE_RUNS[0][key] for key in ("N", "seed", "gamma_hat")}
PICTURE_PRESSURES = {"high": PICTURE_RUNS[0]["P_hat"], "low": PICTURE_RUNS[-1]["P_hat"]}


WAVE_RUNS = wave_runs(config)
WAVES = [run_path("wave", wave) for wave in WAVE_RUNS]
# the waves cube, one file per route (solver, channel, N): jns.analysis.cubes.split_waves
WAVES_CUBE = [scheme("waves_cube", **part) for part in wave_cube_parts(config)]


def imported_source(wildcards):
    """The file an imported packing is read from: its path, or its download."""
    f = IMPORTED[wildcards.label]
    if "path" in f:
        return f["path"]
    return scheme("imported_source", label=f["label"], name=url_name(f["url"]))


def import_options(wildcards):
    """`jns import`'s checks of a file against its config entry (N, P_hat, sha256, a long box's
    aspect and repeat length), and its index (P_hat, seed)."""
    f = IMPORTED[wildcards.label]
    options = ["--sha256", f["sha256"], "--n", f["N"], "--p-hat", fmt(f["P_hat"])]
    options += ["--seed", f["seed"]] if "seed" in f else []
    options += ["--format", f["format"]] if "format" in f else []
    options += ["--aspect", fmt(f["aspect"])] if "aspect" in f else []
    options += ["--x-period", fmt(f["x_period"])] if "x_period" in f else []
    return " ".join(shlex.quote(str(option)) for option in options)


def job_p_hat(wildcards) -> float:
    """The P_hat of a job's packing: its wildcard, or an imported file's declared P_hat."""
    if "label" in wildcards.keys():
        return IMPORTED[wildcards.label]["P_hat"]
    return float(wildcards.P_hat)


def sweep_job(sweep):
    """A wave sweep's job (jns.plan.wave_sweeps: one per packing, and per gamma_hat in LAMMPS):
    its rule name, packing, outputs (for each (gamma_hat, ratio) pair one file per polarization,
    the order `jns wave --out` takes), and its --gamma-hat and --omega-hat lists."""
    packing = run_path("packing", sweep)
    name = job_name(sweep)
    if sweep["solver"] == "lammps":
        name += f"_gamma{fmt(sweep['runs'][0]['gamma_hat'])}"
    polarizations = config["waves"]["polarizations"]
    runs = {
        (run["gamma_hat"], run["ratio"], run["polarization"]) for run in sweep["runs"]
    }
    assert runs == {
        (g, r, pol) for g, r in sweep["drives"] for pol in polarizations
    }  # every polarization of every pair
    return {
        "rule": rule_name(f"wave_{sweep['solver']}", name),
        "name": f"{sweep['solver']}/{name}",
        "solver": sweep["solver"],
        "packing": packing,
        "outputs": [
            run_path(
                "wave",
                {
                    **sweep,
                    "polarization": pol,
                    "gamma_hat": g,
                    "ratio": r,
                },
            )
            for g, r in sweep["drives"]
            for pol in polarizations
        ],
        "gamma_hat": " ".join(fmt(g) for g, _ in sweep["drives"]),
        "omega_hat": " ".join(
            fmt(omega_of(sweep["P_hat"], r)) for _, r in sweep["drives"]
        ),
        "mem_mb": memory_mb("wave_sweep", sweep),
        "runtime": runtime_minutes("wave_sweep", sweep, config),
        "estimate": estimate_seconds("wave_sweep", sweep, config),
    }


WAVE_SWEEPS = [
    sweep_job(sweep)
    for solver in ("frequency", "lammps")
    for sweep in wave_sweeps(wave_runs(config) + imported_wave_runs(config), solver)
]
# the longest sweeps first (priorities 0-9, below the packings'), so that two cores finish together
_longest = max((job["estimate"] for job in WAVE_SWEEPS), default=1)
for job in WAVE_SWEEPS:
    job["priority"] = round(9 * job["estimate"] / _longest)


def nearest(values, target):
    """The config value nearest ``target`` on a log scale."""
    return min(values, key=lambda value: abs(math.log(value / target)))


# the figures' solver: the frequency domain's steady state when it runs (LAMMPS runs are drawn
# on top of its curves), else LAMMPS
WAVE_SOLVERS = wave_solvers(config)
FIGURE_SOLVER = "frequency" if "frequency" in WAVE_SOLVERS else "lammps"
# Figs. 7 and 8 (particle by particle): LAMMPS, the paper's, when it runs
PARTICLE_SOLVER = "lammps" if "lammps" in WAVE_SOLVERS else "frequency"
# the figures' measurement of alpha, k and c (jns.waves.quality.METHODS)
FIGURE_FIT = config["waves"].get("fit", "paper")
# Figs. 6-8 at P_hat near 0.02 and (7, 8) gamma_hat near 0.1, as in the paper; Figs. 7 and 8 at
# the highest ratio below omega_c and the lowest above, in the first N and seed
FIGURE_P_HAT = nearest(config["waves"]["P_hat"], 0.02)
FIGURE_N, FIGURE_SEED = config["waves"]["N"][0], config["waves"]["seeds"][0]
FIGURE_GAMMA = nearest(config["waves"]["gamma_hat"], 0.1)


def particle_runs(polarization):
    """The figure runs below and above omega_c nearest to it, among those the config makes."""
    wanted = {
        "solver": PARTICLE_SOLVER,
        "polarization": polarization,
        "N": FIGURE_N,
        "P_hat": FIGURE_P_HAT,
        "seed": FIGURE_SEED,
        "gamma_hat": FIGURE_GAMMA,
        "aspect": 1,
    }
    runs = sorted(
        (wave for wave in WAVE_RUNS if all(wave[key] == wanted[key] for key in wanted)),
        key=lambda wave: wave["ratio"],
    )
    chosen = [w for w in runs if w["ratio"] < 1][-1:] + [
        w for w in runs if w["ratio"] > 1
    ][:1]
    return [run_path("wave", wave) for wave in chosen]


PARTICLE_RUNS = {
    polarization: particle_runs(polarization)
    for polarization in config["waves"]["polarizations"]
}


def job_run(stage, wildcards):
    """A job's wildcards as the run dict of jns.plan (numbers parsed): N, aspect, P_hat."""
    if "label" in wildcards.keys():  # an imported packing: its declared N
        n, aspect = IMPORTED[wildcards.label]["N"], 1
    elif "tile" in wildcards.keys():
        n, aspect = parse_tile(wildcards.tile)
    else:
        n, aspect = int(wildcards.N), 1
    return {"N": n, "aspect": aspect, "P_hat": job_p_hat(wildcards)}


def job_memory(stage):
    """The rule's memory request (MB), from jns.plan's measured scalings."""
    return lambda wildcards: memory_mb(stage, job_run(stage, wildcards), config)


def job_runtime(stage):
    """The rule's time limit (minutes): three times jns.plan's estimate, at least 10."""
    return lambda wildcards: runtime_minutes(stage, job_run(stage, wildcards), config)
