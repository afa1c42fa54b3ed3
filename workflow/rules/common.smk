# Shared by all the workflow files: the config's runs, jobs and figure choices (jns.plan and
# jns.workflow_select: one definition, shared with `jns plan` and tested there), as the rules
# take them, and the shell command of every `jns` rule.
import shlex
import sys

from snakemake_interface_executor_plugins.settings import DeploymentMethod

from jns.plan import (
    imported_files,
    imported_mode_runs,
    imported_packing_runs,
    imported_spectrum_runs,
    imported_wave_runs,
    memory_mb,
    mode_runs,
    packing_path,
    packing_runs,
    picture_runs,
    run_path,
    runtime_minutes,
    scheme,
    spectrum_runs,
    study_dim,
    study_path,
    wave_cube_parts,
    wave_runs,
    wave_solvers,
)
from jns import workflow_select as select

# the study's dimension (packings.dim): a 3D study's files are below results/3d, logs/3d and
# benchmarks/3d (jns.plan.study_path), so that a 2D and a 3D study share a tree without sharing a file
DIM = study_dim(config)


def study(path):
    """A fixed file of the study (results/..., logs/..., benchmarks/...): in 3D below 3d/."""
    return study_path(path, DIM)


PACKINGS = [packing_path(**packing) for packing in packing_runs(config)]

# imported packings (imported_packings) by label: their runs' files and cubes, apart from the
# generated packings' (jns.plan: the imported_* schemes)
IMPORTED = {f["label"]: f for f in imported_files(config)}
IMPORTED_LABELS = select.imported_label_pattern(IMPORTED)
IMPORTED_PACKINGS = [run_path("packing", run) for run in imported_packing_runs(config)]
IMPORTED_MODES = [run_path("modes", run) for run in imported_mode_runs(config)]
IMPORTED_WAVES = [run_path("wave", run) for run in imported_wave_runs(config)]
IMPORTED_SPECTRA = [run_path("spectrum", run) for run in imported_spectrum_runs(config)]
IMPORTED_CUBES = select.imported_cubes(config)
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


def jns_shell(arguments):
    """The shell command of a job running `jns ARGUMENTS`: as many BLAS threads as the job's
    threads (other counts change the last bits of the linear algebra), stderr to its log.
    """
    return (
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads} "
        f"jns {arguments} 2> {{log}}"
    )


# a refusal on the console too, after the log has it: it is the config's to fix
REFUSAL_ON_CONSOLE = " || {{ cat {log} >&2; exit 2; }}"


MODES = [run_path("modes", modes) for modes in mode_runs(config)]
MODE_JOBS = select.mode_jobs(config)
# both modes rules' command (one job per packing, and the pictures' dense solve with vectors)
MODES_SHELL = jns_shell(
    "modes {input} --gamma-hat {params.gamma_hat} {params.method} "
    "--springs {params.springs} --out {output}"
)


SPECTRA = [run_path("spectrum", run) for run in spectrum_runs(config)]
SPECTRUM_MAPS = [run_path("spectrum", run) for run in select.spectrum_map_runs(config)]

# Fig. 3: modes with eigenvectors at the smallest N and gamma_hat, highest and lowest P_hat
PICTURE_RUNS = picture_runs(config)
MODE_FIGURE = select.mode_figure_choice(config)


WAVE_RUNS = wave_runs(config)
WAVES = [run_path("wave", wave) for wave in WAVE_RUNS]
# the waves cube, one file per route (solver, channel, N): jns.analysis.cubes.split_waves
WAVES_CUBE = [scheme("waves_cube", dim=DIM, **part) for part in wave_cube_parts(config)]
WAVE_SWEEPS = select.sweep_jobs(config, WAVE_RUNS)

WAVE_SOLVERS = wave_solvers(config)
FIGURE = select.figure_choice(config)
TILE_SIZE_FIGURE = select.tile_size_choice(config)
PARTICLE_RUNS = {
    polarization: [run_path("wave", wave) for wave in runs]
    for polarization, runs in select.particle_runs(config, WAVE_RUNS).items()
}


def imported_source(wildcards):
    """The file an imported packing is read from: its path, or its download."""
    return select.imported_source(IMPORTED[wildcards.label])


def import_options(wildcards):
    """`jns import`'s checks of a file against its config entry, and its index."""
    return select.import_options(IMPORTED[wildcards.label])


def job_memory(stage):
    """The job's memory request (MB), from jns.plan's measured scalings."""
    return lambda wildcards: memory_mb(
        stage, select.wildcard_run(dict(wildcards.items()), IMPORTED, DIM), config
    )


def job_runtime(stage):
    """The job's time limit (minutes): three times jns.plan's estimate, at least 10."""
    return lambda wildcards: runtime_minutes(
        stage, select.wildcard_run(dict(wildcards.items()), IMPORTED, DIM), config
    )
