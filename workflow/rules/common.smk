# Helpers shared by all the workflow files: output paths built from the config's runs (one
# definition of the runs, jns.plan, shared with `jns plan`).
import math
import shlex
import sys

from snakemake_interface_executor_plugins.settings import DeploymentMethod

from jns.plan import (
    estimate_seconds,
    frequency_sweeps,
    memory_mb,
    mode_runs,
    packing_runs,
    picture_runs,
    runtime_minutes,
    spectrum_runs,
    wave_omega_hat as omega_of,
    wave_runs,
    wave_solvers,
)


def fmt(value):
    """A config number as it appears in file names (shortest round-tripping form)."""
    return repr(float(value)) if isinstance(value, float) else str(value)


def tile_name(N, aspect=1):
    """The packing's shape in file names: N{N}, a square of N disks, or N{N}_A{aspect}, a long
    periodic box ``aspect`` squares of N disks long (N x aspect disks)."""
    return f"N{N}" if aspect == 1 else f"N{N}_A{aspect}"


def parse_tile(tile):
    """(N, aspect) of a tile name."""
    n, _, aspect = tile[1:].partition("_A")
    return int(n), int(aspect or 1)


def packing_shape(tile):
    """(disks, aspect) that `jns packing` makes for a tile name."""
    n, aspect = parse_tile(tile)
    return n * aspect, aspect


def packing_path(N, P_hat, seed, aspect=1):
    return f"results/packings/{tile_name(N, aspect)}_P{fmt(P_hat)}_seed{seed}.nc"


PACKINGS = [packing_path(**packing) for packing in packing_runs(config)]


# the software of every rule (see workflow/envs/jns.yaml; the default run uses .venv)
ENV = "../envs/jns.yaml"
# the rules' `jns`: snakemake's own interpreter's (a shell function: no activated environment
# needed), or under --sw-deployment-method conda the environment's; bash's strict mode kept
if DeploymentMethod.CONDA not in workflow.deployment_settings.deployment_method:
    shell.prefix(
        f'set -euo pipefail; jns() {{{{ {shlex.quote(sys.executable)} -m jns "$@"; }}}}; '
    )


def modes_path(N, P_hat, seed, gamma_hat, folder="results/modes"):
    return f"{folder}/N{N}_P{fmt(P_hat)}_seed{seed}_gamma{fmt(gamma_hat)}.nc"


MODES = [modes_path(**modes) for modes in mode_runs(config)]


def spectrum_path(N, P_hat, seed, gamma_hat, polarization, dashpots):
    return f"results/spectra/{dashpots}/{polarization}/N{N}_P{fmt(P_hat)}_seed{seed}_gamma{fmt(gamma_hat)}.nc"


SPECTRA = [spectrum_path(**run) for run in spectrum_runs(config)]

# Fig. 3(b-e): modes with eigenvectors at the smallest N and gamma_hat, highest and lowest P_hat
PICTURE_RUNS = picture_runs(config)
PICTURE_RUN = {key: PICTURE_RUNS[0][key] for key in ("N", "seed", "gamma_hat")}
PICTURE_PRESSURES = {"high": PICTURE_RUNS[0]["P_hat"], "low": PICTURE_RUNS[-1]["P_hat"]}


def wave_path(solver, polarization, N, P_hat, seed, gamma_hat, ratio, aspect=1):
    return (
        f"results/waves/{solver}/{polarization}/"
        f"{tile_name(N, aspect)}_P{fmt(P_hat)}_seed{seed}_gamma{fmt(gamma_hat)}_w{fmt(ratio)}.nc"
    )


WAVE_RUNS = wave_runs(config)
WAVES = [wave_path(**wave) for wave in WAVE_RUNS]


def wave_omega_hat(wildcards):
    return omega_of(wildcards.P_hat, wildcards.ratio)


def sweep_job(sweep):
    """A frequency-domain sweep's job (one per packing): its rule name, packing, outputs (for
    each (gamma_hat, ratio) pair one file per polarization, the order `jns wave --out` takes),
    and its --gamma-hat and --omega-hat lists."""
    tile = tile_name(sweep["N"], sweep["aspect"])
    name = f"{tile}_P{fmt(sweep['P_hat'])}_seed{sweep['seed']}"
    polarizations = config["waves"]["polarizations"]
    runs = {
        (run["gamma_hat"], run["ratio"], run["polarization"]) for run in sweep["runs"]
    }
    assert runs == {
        (g, r, pol) for g, r in sweep["drives"] for pol in polarizations
    }  # every polarization of every pair
    return {
        "rule": f"wave_frequency_{name.replace('.', 'p').replace('-', 'm').replace('+', '')}",
        "name": name,
        "packing": packing_path(
            sweep["N"], sweep["P_hat"], sweep["seed"], sweep["aspect"]
        ),
        "outputs": [
            wave_path(
                "frequency",
                pol,
                sweep["N"],
                sweep["P_hat"],
                sweep["seed"],
                g,
                r,
                sweep["aspect"],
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


FREQUENCY_SWEEPS = [sweep_job(sweep) for sweep in frequency_sweeps(config)]
# the longest sweeps first (priorities 0-9, below the packings'), so that two cores finish together
_longest = max((job["estimate"] for job in FREQUENCY_SWEEPS), default=1)
for job in FREQUENCY_SWEEPS:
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
# the figures' measurement of alpha, k and c (jns.waves.METHODS)
FIGURE_FIT = config["waves"].get("fit", "coherent")
# Figs. 6-8 at P_hat near 0.02 and (7, 8) gamma_hat near 0.1, as in the paper; Figs. 7 and 8 at
# the highest ratio below omega_c and the lowest above, in the first N and seed
FIGURE_P_HAT = nearest(config["waves"]["P_hat"], 0.02)
FIGURE_N, FIGURE_SEED = config["waves"]["N"][0], config["waves"]["seeds"][0]
FIGURE_GAMMA = nearest(config["waves"]["gamma_hat"], 0.1)


def particle_runs(polarization):
    """The figure runs below and above omega_c nearest to it, among those the config makes."""
    wanted = (
        PARTICLE_SOLVER,
        polarization,
        FIGURE_N,
        FIGURE_P_HAT,
        FIGURE_SEED,
        FIGURE_GAMMA,
        1,
    )
    keys = ("solver", "polarization", "N", "P_hat", "seed", "gamma_hat", "aspect")
    ratios = sorted(
        wave["ratio"]
        for wave in WAVE_RUNS
        if tuple(wave[key] for key in keys) == wanted
    )
    chosen = [r for r in ratios if r < 1][-1:] + [r for r in ratios if r > 1][:1]
    return [
        wave_path(
            PARTICLE_SOLVER,
            polarization,
            FIGURE_N,
            FIGURE_P_HAT,
            FIGURE_SEED,
            FIGURE_GAMMA,
            r,
        )
        for r in chosen
    ]


PARTICLE_RUNS = {
    polarization: particle_runs(polarization)
    for polarization in config["waves"]["polarizations"]
}


def job_run(stage, wildcards):
    """A job's wildcards as the run dict of jns.plan (numbers parsed)."""
    n, aspect = (
        parse_tile(wildcards.tile)
        if "tile" in wildcards.keys()
        else (int(wildcards.N), 1)
    )
    run = {"N": n, "aspect": aspect, "P_hat": float(wildcards.P_hat)}
    if stage == "spectrum":
        return run
    if stage == "wave_lammps":
        run.update(
            polarization=wildcards.polarization,
            ratio=float(wildcards.ratio),
            solver="lammps",
        )
    return run


def job_memory(stage):
    """The rule's memory request (MB), from jns.plan's measured scalings."""
    return lambda wildcards: memory_mb(
        "wave" if stage.startswith("wave") else stage, job_run(stage, wildcards)
    )


def job_runtime(stage):
    """The rule's time limit (minutes): three times jns.plan's estimate, at least 10."""
    kind = "wave" if stage.startswith("wave") else stage
    return lambda wildcards: runtime_minutes(kind, job_run(stage, wildcards), config)
