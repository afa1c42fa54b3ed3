# Helpers shared by all the workflow files: output paths built from the config's runs (one
# definition of the runs, jns.plan, shared with `jns plan`).
import math
import shlex
import sys

from snakemake_interface_executor_plugins.settings import DeploymentMethod

from jns.plan import memory_mb, mode_runs, packing_runs, picture_runs, runtime_minutes, wave_omega_hat as omega_of, wave_runs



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
    shell.prefix(f'set -euo pipefail; jns() {{{{ {shlex.quote(sys.executable)} -m jns "$@"; }}}}; ')


def modes_path(N, P_hat, seed, gamma_hat, folder="results/modes"):
    return f"{folder}/N{N}_P{fmt(P_hat)}_seed{seed}_gamma{fmt(gamma_hat)}.nc"


MODES = [modes_path(**modes) for modes in mode_runs(config)]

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


def nearest(values, target):
    """The config value nearest ``target`` on a log scale."""
    return min(values, key=lambda value: abs(math.log(value / target)))


# the figures' solver: LAMMPS (the paper's) when it runs
FIGURE_SOLVER = "lammps" if "lammps" in config["waves"]["solvers"] else "frequency"
# Figs. 6-8 at P_hat near 0.02 and (7, 8) gamma_hat near 0.1, as in the paper; Figs. 7 and 8 at
# the highest ratio below omega_c and the lowest above, in the first N and seed
FIGURE_P_HAT = nearest(config["waves"]["P_hat"], 0.02)
FIGURE_N, FIGURE_SEED = config["waves"]["N"][0], config["waves"]["seeds"][0]
FIGURE_GAMMA = nearest(config["waves"]["gamma_hat"], 0.1)


def particle_runs(polarization):
    """The figure runs below and above omega_c nearest to it, among those the config makes."""
    wanted = (FIGURE_SOLVER, polarization, FIGURE_N, FIGURE_P_HAT, FIGURE_SEED, FIGURE_GAMMA, 1)
    keys = ("solver", "polarization", "N", "P_hat", "seed", "gamma_hat", "aspect")
    ratios = sorted(wave["ratio"] for wave in WAVE_RUNS if tuple(wave[key] for key in keys) == wanted)
    chosen = [r for r in ratios if r < 1][-1:] + [r for r in ratios if r > 1][:1]
    return [wave_path(FIGURE_SOLVER, polarization, FIGURE_N, FIGURE_P_HAT, FIGURE_SEED, FIGURE_GAMMA, r) for r in chosen]


PARTICLE_RUNS = {polarization: particle_runs(polarization) for polarization in config["waves"]["polarizations"]}


def job_run(stage, wildcards):
    """A job's wildcards as the run dict of jns.plan (numbers parsed)."""
    n, aspect = parse_tile(wildcards.tile) if "tile" in wildcards.keys() else (int(wildcards.N), 1)
    run = {"N": n, "aspect": aspect, "P_hat": float(wildcards.P_hat)}
    if stage.startswith("wave"):
        run.update(polarization=wildcards.get("polarization", config["waves"]["polarizations"][0]),
                   ratio=float(wildcards.ratio), solver="frequency" if stage == "wave_frequency" else "lammps")
    return run


def job_memory(stage):
    """The rule's memory request (MB), from jns.plan's measured scalings."""
    return lambda wildcards: memory_mb("wave" if stage.startswith("wave") else stage, job_run(stage, wildcards))


def job_runtime(stage):
    """The rule's time limit (minutes): three times jns.plan's estimate, at least 10."""
    kind = "wave" if stage.startswith("wave") else stage
    return lambda wildcards: runtime_minutes(kind, job_run(stage, wildcards), config)

