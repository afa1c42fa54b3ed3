"""The runs a config asks for, and what they cost: one definition for the Snakefile and ``jns plan``.

``packing_runs``, ``long_packing_runs``, ``mode_runs`` and ``wave_runs`` enumerate the config's
runs as dicts of wildcards, and ``SCHEMES`` (with :func:`run_path`) names their files: the one
definition of the file names for the workflow's rules and ``studies/``; ``mode_batches``,
``spectrum_jobs`` and ``wave_sweeps`` group the runs into their jobs. ``estimate_seconds`` is a
rough cost model of one run on one core of the development machine (2 cores, x86-64), calibrated
on the default study's measured run times (the ``benchmarks/`` files):

* packing: 1 + 4e-6 n^1.5 (P_hat / 0.1)^-0.6 aspect^0.15 s, n = N x aspect disks (FIRE then
  Newton; softer packings and long boxes relax more slowly; measured CPU: 1.2 s at N = 400,
  3 s and 55 s at N = 9000 and P_hat 0.1 and 0.001; at P_hat 0.02, 33 s for 14600 disks in a
  box of aspect 146 and 60 s for 29200 at aspect 73, 2.3 and 1.5 times a square box's per disk);
  a 3D one (a run with ``dim`` 3), 1 + 2.5e-6 n^2 (P_hat / 0.1)^-0.25 aspect^0.15 s: Newton's
  sparse factorisation, whose fill-in grows faster in 3D, takes most of it at a few thousand
  spheres (calibrated on one seed of cubic boxes, N = 500 to 3000 at P_hat 0.1, 0.01 and
  0.001, measured CPU 1.2 to 72 s, each within a factor of 2 of the model; the aspect
  factor is the 2D one, unmeasured in 3D);
* modes (:func:`modes_cost`): dense 1.5e-9 (2N)^3 s (2D; (dim N)^3 in dim dimensions); contour 7e-4 N s (band-limited, omega_max
  = 0.1) plus 2e-5 N s per mode in the window (measured: 1.2 s for 5 modes and 7.5 s for 187 at
  N = 1600; 10.7 s for 38 modes and 37 s for 456 at N = 9000); in 3D 2.8e-4 N^1.7 s (measured
  on one seed at P_hat 0.05 and 0.2, omega_max 0.5 and 0.6: 10.6 s of CPU for the 117 modes
  of N = 500, 111 s for the 161 of N = 2000); their memory, the dense solver's (jns.modes.qep.dense_bytes), or the contour's
  factor (300 N log2 N bytes: measured 2.3 and 3.1 kB per particle at N = 400 and 1600) and its
  eigenvectors (jns.modes.qep.vector_bytes); per gamma_hat, plus start-up per job (one per
  packing: every gamma_hat of its modes);
* a LAMMPS wave run: atom-steps / 2.3e7 per second (bench/bench_waves.py), the channel and
  the run length from jns.waves.protocol.channel_length (the 20-wavelength cap), at the step of
  jns.waves.limits.drive_time_step (the planned stability limit), with the paper's moduli
  for the wave speed (c^2 rho = B_0 + (B_1 + G_0) P^(1/2) for compression, G_0 P^(1/2) for shear,
  the paper's moduli of jns.paper_claims);
* a frequency-domain sweep (one job per packing, every (gamma_hat, omega_hat) of it, both
  polarizations): per (gamma_hat, omega_hat), 7e-6 s per particle of each polarization's
  channel (solve, fits and file) and of the trial channel of the estimates (10 wavelengths at
  c = 1, at least 4 tiles), plus 3 s of start-up per job (measured: 124 to 134 s of CPU for
  the sweeps of N = 400 tiles at P_hat = 0.001, 97 to 101 s at 0.002, on the paper's grid);
  in 3D 6e-5 s per particle (three components, twice the contacts; the channel's tail
  factorised tile by tile: measured on one thread, N = 500 sphere tiles at P_hat 0.01 and
  0.05, gamma_hat 0.1, three polarizations: 3.6 to 9.5 s of CPU per drive for 33000 to
  142000 particles of channels and trial channels, within 20% of the model);
* a spectrum (:func:`spectrum_cost`): per frequency (300 by default) a factorisation of
  (1e-3 + 1.5e-5 N) s (about 2 s in all at N = 400) and a solve of 1e-8 N s per wavevector, then
  0.045 s per fitted line (measured: 13 s for the 336 lines of k_max = 100 at N = 40), plus
  start-up; its memory, the plane waves and their solutions (96 dim N bytes per wavevector), the
  spectra (100 bytes per wavevector and frequency) and the factorisation (2 kB per particle).
  In 3D the factorisation fills in faster: (1e-3 + 8e-9 N^2.5) s, a solve of 4e-8 N^1.6 s per
  wavevector, the factor and its workspace 500 N^1.6 bytes (measured on one thread, sphere
  packings of N = 126 to 2937 at P_hat 0.01, and N = 1000 at 0.1 and 0.001: 4 ms to 3.6 s per
  factorisation, each within a factor of 2 of the model; the factor holds 16 N^1.6 complex
  entries to 10%, 1.5 times more at P_hat 0.1; ``jns spectrum`` of three polarizations at 20
  frequencies, k_max = 2: 38 s of CPU and 120 MB above the interpreter's at N = 1972, P_hat 0.01,
  12 s at N = 997, P_hat 0.1, within 10% of the model);
* an import (``jns import`` of a config's file, ``imported_packings``): 1 + 1e-5 N s (measured:
  1.1 s of CPU at N = 400); the imported packings' modes, waves and spectra cost as a
  generated packing's of their declared N and P_hat.

Estimates are for planning (core-hours to within a factor of about two), never results.
"""

from __future__ import annotations

import math
from itertools import product

from jns import laws
from jns.laws import wave_modulus
from jns.modes.spectrum import FREQUENCIES as SPECTRUM_FREQUENCIES
from jns.modes.spectrum import spectrum_size
from jns.packings.physics import bidisperse_diameters, phi_guess
from jns.paper_claims import B0_ELLENBROEK, B1_PLUS_G0, G0
from jns.space import DIMENSIONS, polarization_axis
from jns.waves.limits import BYTES_PER_CHANNEL_PARTICLE, drive_time_step, planned_limits
from jns.waves.protocol import PROTOCOL, channel_length

ATOM_STEPS_PER_SECOND = 2.3e7
START_UP_SECONDS = 3.0
SWEEP_SECONDS_PER_PARTICLE = 7e-6
SPECTRUM_FIT_SECONDS = 0.045
SWEEP_SECONDS_PER_PARTICLE_3D = 6e-5
CONTOUR_SECONDS_PER_PARTICLE = 7e-4
CONTOUR_3D_SECONDS = 2.8e-4  # times N^1.7


# --- file names: one scheme per stage, for the workflow's rules, its inputs and studies/ ---

# Snakemake wildcard patterns of each stage's run files, below a root folder (results, logs or
# benchmarks); {tile} is N{N} (a square of N disks) or N{N}_A{aspect} (a long periodic box)
SCHEMES = {
    "packing": "packings/{tile}_P{P_hat}_seed{seed}",
    "modes": "modes/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}",
    "mode_vectors": "modes/vectors/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}",
    "wave": "waves/{solver}/{polarization}/{tile}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}",
    "spectrum": "spectra/{dashpots}/{polarization}/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}",
    # the waves cube in parts, one per measurement route of the study (cubes: jns.analysis.cubes)
    "waves_cube": "cubes/waves/{solver}_{channel}_N{N}",
    # imported packings (imported_packings), by their config label: names no generated file
    # has ({tile} is N<digits>), and cubes of their own
    "imported_source": "packings/imported/sources/{label}/{name}",
    "imported_packing": "packings/imported/{label}",
    "imported_modes": "modes/imported/{label}_gamma{gamma_hat}",
    "imported_wave": "waves/{solver}/{polarization}/imported/{label}_gamma{gamma_hat}_w{ratio}",
    "imported_spectrum": "spectra/{dashpots}/{polarization}/imported/{label}_gamma{gamma_hat}",
    "imported_cube": "cubes/imported/{kind}",
}
SUFFIXES = {"results": ".nc", "logs": ".log", "benchmarks": ".tsv"}


def scheme(stage: str, root: str = "results", dim: int = 2, **fixed) -> str:
    """The file pattern of ``stage`` below ``root`` (``results``, ``logs``, ``benchmarks``) of a
    study in ``dim`` dimensions (:func:`study_path`), with the wildcards in ``fixed`` filled in
    (numbers as in file names, :func:`fmt`): every wildcard filled gives one run's path."""
    # a downloaded source keeps its own name (its format may show in its suffix)
    suffix = "" if (stage, root) == ("imported_source", "results") else SUFFIXES[root]
    pattern = study_path(f"{root}/{SCHEMES[stage]}{suffix}", dim)
    for key, value in fixed.items():
        pattern = pattern.replace(f"{{{key}}}", fmt(value))
    return pattern


def study_dim(config: dict) -> int:
    """The dimension of a config's study: ``packings.dim``, 2 (disks) unless it says 3 (spheres)."""
    return config["packings"].get("dim", 2)


def study_path(path: str, dim: int = 2) -> str:
    """A file of a study in ``dim`` dimensions: ``path`` (results/..., logs/..., benchmarks/...)
    itself in 2D, below a folder 3d of its root in 3D (results/3d/...), so that a 2D and a 3D
    study in one tree never write one file (a config is of one dimension:
    :func:`jns.config.validate_config`)."""
    if dim == 2:
        return path
    root, _, rest = path.partition("/")
    return f"{root}/{dim}d/{rest}"


def run_dim(config: dict) -> dict:
    """The ``dim`` of a config's runs: none in 2D (a 2D run is what it was before 3D), else
    {"dim": 3}."""
    dim = study_dim(config)
    return {} if dim == 2 else {"dim": dim}


def fmt(value) -> str:
    """A config number as it appears in file names (shortest round-tripping form)."""
    return repr(float(value)) if isinstance(value, float) else str(value)


def tile_name(N: int, aspect: int = 1) -> str:
    """The packing's shape in file names: N{N}, a square of N disks, or N{N}_A{aspect}, a long
    periodic box ``aspect`` squares of N disks long (N x aspect disks)."""
    return f"N{N}" if aspect == 1 else f"N{N}_A{aspect}"


def parse_tile(tile: str) -> tuple[int, int]:
    """(N, aspect) of a tile name."""
    n, _, aspect = tile[1:].partition("_A")
    return int(n), int(aspect or 1)


def run_path(stage: str, run: dict, root: str = "results") -> str:
    """The file of one run (a dict of this module's run functions) of ``stage`` below ``root``:
    its N and aspect make the {tile}, its ``dim`` (default 2) the study's folder
    (:func:`study_path`), keys the scheme lacks are ignored; a run with a ``label`` (an imported
    packing's) is named by the stage's ``imported_`` scheme."""
    fields = dict(run)
    if "label" in fields:
        stage = f"imported_{stage}"
    aspect, dim = fields.pop("aspect", 1), fields.pop("dim", 2)
    if "{tile}" in SCHEMES[stage]:
        fields["tile"] = tile_name(fields.pop("N"), aspect)
    return scheme(stage, root, dim, **fields)


def packing_path(N: int, P_hat: float, seed: int, aspect: int = 1, dim: int = 2) -> str:
    return run_path("packing", {"N": N, "P_hat": P_hat, "seed": seed, "aspect": aspect, "dim": dim})


# --- the runs of a config ---


def packing_runs(config: dict) -> list[dict]:
    c, dim = config["packings"], run_dim(config)
    return [
        {"N": n, "P_hat": p, "seed": s, "aspect": 1, **dim}
        for n in c["N"]
        for p in c["P_hat"]
        for s in c["seeds"]
    ]


def mode_runs(config: dict) -> list[dict]:
    """Every (N, P_hat, seed, gamma_hat) of the modes: modes.N at every packings.P_hat, then
    the optional ``modes.large`` sizes at their own P_hat and gamma_hat (first seed)."""
    c, dim = config["modes"], run_dim(config)
    runs = [
        {"N": n, "P_hat": p, "seed": s, "gamma_hat": g, **dim}
        for n in c["N"]
        for p in config["packings"]["P_hat"]
        for s in c["seeds"]
        for g in c["gamma_hat"]
    ]
    large = c.get("large")
    if large:
        for n, p, g in product(large["N"], large["P_hat"], large["gamma_hat"]):
            run = {"N": n, "P_hat": p, "seed": c["seeds"][0], "gamma_hat": g, **dim}
            if run not in runs:
                runs.append(run)
    return runs


def mode_batches(runs: list[dict]) -> list[dict]:
    """The modes jobs of ``runs`` (:func:`mode_runs`, :func:`imported_mode_runs`): one per
    packing (N, P_hat, seed; an imported one's ``label`` too), with ``runs`` its runs (one
    ``jns modes`` process solves every gamma_hat of a packing)."""
    batches: dict[tuple, dict] = {}
    for run in runs:
        packing = {name: run[name] for name in ("N", "P_hat", "seed", "label", "dim") if name in run}
        batch = batches.setdefault(tuple(packing.values()), {**packing, "runs": []})
        batch["runs"].append(run)
    return list(batches.values())


def picture_runs(config: dict) -> list[dict]:
    """The dense runs with eigenvectors for the mode pictures (Fig. 3(b-e)): the smallest modes
    N, its first seed and smallest gamma_hat, at the highest then the lowest packings P_hat; none
    in 3D (the pictures draw disks)."""
    if study_dim(config) != 2:
        return []
    c, pressures = config["modes"], config["packings"]["P_hat"]
    return [
        {"N": min(c["N"]), "P_hat": p, "seed": c["seeds"][0], "gamma_hat": min(c["gamma_hat"])}
        for p in dict.fromkeys((max(pressures), min(pressures)))
    ]


def wave_omega_hat(P_hat: float, ratio: float) -> float:
    """omega_hat = ratio omega_c (:func:`jns.laws.omega_c` of the tile's target P_hat)."""
    return float(ratio) * float(laws.omega_c(float(P_hat)))


def mean_disk_area(dim: int = 2) -> float:
    """The mean area of a bidisperse disk (half small, half large); ``dim`` 3: a sphere's volume."""
    return laws.particle_measure(bidisperse_diameters(2), dim) / 2


def number_density(P_hat: float, dim: int = 2) -> float:
    """Disks per d^2 (``dim`` 3: spheres per d^3) of a bidisperse packing at P_hat:
    jns.packings.generator's guess of phi over the mean particle measure (about 0.72 disks per
    d^2 near jamming)."""
    return laws.number_density(phi_guess(P_hat, dim), mean_disk_area(dim))


def tile_side(N: int, P_hat: float, dim: int = 2) -> float:
    """The side of a square (cubic, ``dim`` 3) tile of N particles at P_hat: the generator's
    first box (:func:`jns.laws.box_for` at its guess of phi)."""
    return float(laws.box_for(N * mean_disk_area(dim), phi_guess(P_hat, dim), 1.0, dim)[1])


def tile_box(N: int, P_hat: float, dim: int = 2) -> tuple[float, ...]:
    """The box of a square (2D) or cubic (3D) tile of N particles at P_hat (:func:`tile_side`)."""
    return (tile_side(N, P_hat, dim),) * dim


def cross_section(N: int, P_hat: float, dim: int = 2) -> float:
    """The area (2D: the length) of a square or cubic tile's face across x (:func:`tile_box`)."""
    return math.prod(tile_box(N, P_hat, dim)[1:])


def long_aspect(N: int, P_hat: float, length: float, dim: int = 2) -> int:
    """The aspect ratio L_x / L_y of a long packing as wide as a square (cubic) tile of N
    particles at P_hat and at least ``length`` long."""
    return math.ceil(length / tile_side(N, P_hat, dim))


def long_packing_runs(config: dict) -> list[dict]:
    """The packings of the untiled route (``long_channels``): for each width N, P_hat and seed,
    N x aspect particles in a periodic box ``aspect`` squares (cubes) of N particles long."""
    c, dim = config.get("long_channels"), run_dim(config)
    if not c:
        return []
    return [
        {"N": n, "P_hat": p, "seed": s, "aspect": long_aspect(n, p, c["length"], study_dim(config)), **dim}
        for n, p, s in product(c["N"], c["P_hat"], c["seeds"])
    ]


def wave_runs(config: dict) -> list[dict]:
    """Every (solver, polarization, N, P_hat, seed, gamma_hat, ratio, aspect) of the config's
    wave grid (tiled channels: aspect 1), of its tile-size study (``tile_sizes``: the same
    polarizations, ratios and solvers at one P_hat and gamma_hat, for each tile size N and
    seed), of its untiled route (``long_channels``: the same at its P_hat, gamma_hat and seeds,
    on long packings as wide as the N-disk tiles, where the channel fits in one copy:
    :func:`fits_untiled`), of its scattering without damping
    (``zero_damping``: its gamma_hat on the waves' tiles and on the untiled route's long packings
    of its P_hat and seeds, in the frequency domain), and of the optional time-domain subset (``waves.lammps_subset``:
    LAMMPS on the waves' tiles, polarizations and first seed at its own P_hat, gamma_hat and
    ratios), without drive frequencies above ``waves.omega_hat_max`` (when set)."""
    c = config["waves"]
    limit = c.get("omega_hat_max", math.inf)
    grids = [(c["N"], c["P_hat"], c["seeds"], c["gamma_hat"], 1)]
    if "tile_sizes" in config:
        t = config["tile_sizes"]
        grids.append((t["N"], [t["P_hat"]], t["seeds"], [t["gamma_hat"]], 1))
    for packing in long_packing_runs(config):
        grids.append(
            (
                [packing["N"]],
                [packing["P_hat"]],
                [packing["seed"]],
                config["long_channels"]["gamma_hat"],
                packing["aspect"],
            )
        )
    grids = [(c["solvers"], *grid, c["omega_over_omega_c"]) for grid in grids]
    zero = config.get("zero_damping")
    if zero:  # the frequency domain only: its absorbing layer ends an undamped channel, LAMMPS' wall does not
        undamped = [(c["N"], zero["P_hat"], zero["seeds"], 1)]
        undamped += [
            ([r["N"]], [r["P_hat"]], [r["seed"]], r["aspect"])
            for r in long_packing_runs(config)
            if r["P_hat"] in zero["P_hat"] and r["seed"] in zero["seeds"]
        ]
        grids += [
            (["frequency"], sizes, pressures, seeds, zero["gamma_hat"], aspect, c["omega_over_omega_c"])
            for sizes, pressures, seeds, aspect in undamped
        ]
    subset = c.get("lammps_subset")
    if subset:
        grids.append(
            (
                ["lammps"],
                c["N"],
                subset["P_hat"],
                c["seeds"][:1],
                subset["gamma_hat"],
                1,
                subset["omega_over_omega_c"],
            )
        )
    runs, dim = [], run_dim(config)
    for solvers, sizes, pressures, seeds, dampings, aspect, ratios in grids:
        for solver, pol, n, p, s, g, r in product(
            solvers, c["polarizations"], sizes, pressures, seeds, dampings, ratios
        ):
            run = {
                "solver": solver,
                "polarization": pol,
                "N": n,
                "P_hat": p,
                "seed": s,
                "gamma_hat": g,
                "ratio": r,
                "aspect": aspect,
                **dim,
            }
            if wave_omega_hat(p, r) <= limit and fits_untiled(run) and run not in runs:
                runs.append(run)
    return runs


def fits_untiled(run: dict) -> bool:
    """Whether a wave run's drive has the channel of one polarization at least, at the
    20-wavelength cap (:func:`wave_channel`), in one copy of its long packing (true on square
    tiles): the untiled route runs only where it is untiled. Both polarizations of a drive run
    together (one job, one channel); a run whose channel needs copies (the other polarization,
    or a channel longer than the cap with the paper's wave speeds) has its fits filtered where
    they reach past the first copy (jns.waves.quality.run_filter). One copy is the packing's
    length, or for a packing made of copies of a block (an imported one:
    jns.packings.sources.x_period) the block's, ``x_period``."""
    aspect = run.get("aspect", 1)
    if aspect <= 1:
        return True
    shortest = min(wave_channel({**run, "polarization": pol})[0] for pol in ("compression", "shear"))
    return shortest <= run.get("x_period", aspect * tile_side(run["N"], run["P_hat"], run.get("dim", 2)))


def wave_cell(run: dict) -> dict:
    """A wave run's cell of the waves cube (jns.analysis.cubes.WAVE_DIMS), its identity as the
    config plans it (:func:`wave_runs`, :func:`imported_wave_runs`): polarization, solver,
    channel (``long`` on a long packing, aspect above 1, else ``tiled``), N (a long packing's:
    per square of its width), seed, target P_hat, gamma_hat and the ratio omega / omega_c."""
    return {
        "polarization": str(run["polarization"]),
        "solver": str(run["solver"]),
        "channel": "long" if run.get("aspect", 1) > 1 else "tiled",
        "N": round(run["N"]),
        "seed": int(run["seed"]),
        "P_hat": float(run["P_hat"]),
        "gamma_hat": float(run["gamma_hat"]),
        "omega_over_omega_c": float(run["ratio"]),
    }


def planned_waves(config: dict) -> dict[str, dict]:
    """Every wave run of the config (:func:`wave_runs`, :func:`imported_wave_runs`) by its file."""
    return {run_path("wave", run): run for run in wave_runs(config) + imported_wave_runs(config)}


def wave_cube_parts(config: dict) -> list[dict]:
    """The parts of the waves cube: one per (solver, channel, N) of the config's wave runs
    (:func:`wave_cell`), sorted."""
    cells = [wave_cell(run) for run in wave_runs(config)]
    parts = {(cell["solver"], cell["channel"], cell["N"]) for cell in cells}
    return [dict(zip(("solver", "channel", "N"), part)) for part in sorted(parts)]


def wave_solvers(config: dict) -> list[str]:
    """The solvers that run waves: ``waves.solvers``, and LAMMPS when ``waves.lammps_subset``
    is given (lammps first, as in the solvers' order)."""
    solvers = set(config["waves"]["solvers"]) | (
        {"lammps"} if config["waves"].get("lammps_subset") else set()
    )
    return [solver for solver in ("lammps", "frequency") if solver in solvers]


def spectrum_runs(config: dict) -> list[dict]:
    """Every (N, P_hat, seed, gamma_hat, polarization, dashpots) of the optional ``spectra``
    section (at its own P_hat, default every packings.P_hat)."""
    c = config.get("spectra")
    if not c:
        return []
    pressures, dim = c.get("P_hat", config["packings"]["P_hat"]), run_dim(config)
    return [
        {"N": n, "P_hat": p, "seed": s, "gamma_hat": g, "polarization": pol, "dashpots": d, **dim}
        for n, p, s, g, pol, d in product(
            c["N"], pressures, c["seeds"], c["gamma_hat"], c["polarizations"], c["dashpots"]
        )
    ]


def imported_files(config: dict) -> list[dict]:
    """The files of the optional ``imported_packings`` section, in the config's order."""
    c = config.get("imported_packings")
    return [dict(f) for f in c["files"]] if c else []


def imported_packing_runs(config: dict) -> list[dict]:
    """One run per imported file: its ``label``, and the N, P_hat and seed (-1 if none) the
    config declares of it (``jns import`` checks them) and the study indexes it by."""
    return [
        {"label": f["label"], "N": f["N"], "P_hat": f["P_hat"], "seed": f.get("seed", -1), "aspect": 1}
        for f in imported_files(config)
    ]


def _imported_stage(config: dict, stage: str) -> list[dict]:
    """The imported packings whose stages (a file's own ``stages``, else the section's) include
    ``stage``."""
    c = config.get("imported_packings")
    if not c:
        return []
    return [
        run
        for run, f in zip(imported_packing_runs(config), imported_files(config))
        if stage in f.get("stages", c["stages"])
    ]


def imported_wave_packing(packing: dict, f: dict) -> dict:
    """An imported packing's shape in its wave runs: as its run (:func:`imported_packing_runs`:
    its own N, tiled from the packing as its box is), or for a long one (``aspect`` above 1, as
    declared) the untiled route's, N per square of its width (N / aspect), its aspect and, when
    it is made of copies of a block, the block's length ``x_period`` (one copy:
    :func:`fits_untiled`)."""
    aspect = f.get("aspect", 1)
    if aspect <= 1:
        return packing
    long = {**packing, "N": f["N"] / aspect, "aspect": aspect}
    return {**long, "x_period": f["x_period"]} if "x_period" in f else long


def imported_mode_runs(config: dict) -> list[dict]:
    """The modes of every imported packing at every modes.gamma_hat (stage ``modes``)."""
    return [
        {**packing, "gamma_hat": g}
        for packing in _imported_stage(config, "modes")
        for g in config["modes"]["gamma_hat"]
    ]


def imported_wave_runs(config: dict) -> list[dict]:
    """The waves' grid on every imported packing (stage ``waves``): waves.solvers,
    polarizations, gamma_hat and omega_over_omega_c, omega_c = P_hat^(1/2) of its declared
    P_hat, without drive frequencies above ``waves.omega_hat_max``; the tiled channel of the
    packing as its box is (its aspect is its own), or on a long packing (a declared ``aspect``
    above 1: :func:`imported_wave_packing`) as the untiled route's, the drives whose channel fits
    in one copy of it (:func:`fits_untiled`)."""
    c = config["waves"]
    limit = c.get("omega_hat_max", math.inf)
    files = {f["label"]: f for f in imported_files(config)}
    packings = [imported_wave_packing(run, files[run["label"]]) for run in _imported_stage(config, "waves")]
    runs = [
        {"solver": solver, "polarization": pol, **packing, "gamma_hat": g, "ratio": r}
        for solver, pol, packing, g, r in product(
            c["solvers"], c["polarizations"], packings, c["gamma_hat"], c["omega_over_omega_c"]
        )
    ]
    return [run for run in runs if wave_omega_hat(run["P_hat"], run["ratio"]) <= limit and fits_untiled(run)]


def imported_spectrum_runs(config: dict) -> list[dict]:
    """The spectra of every imported packing (stage ``spectra``) at the spectra section's
    gamma_hat, polarizations and dashpots."""
    c = config.get("spectra") or {}
    return [
        {**packing, "gamma_hat": g, "polarization": pol, "dashpots": d}
        for packing, g, pol, d in product(
            _imported_stage(config, "spectra"),
            c.get("gamma_hat", []),
            c.get("polarizations", []),
            c.get("dashpots", []),
        )
    ]


def spectrum_jobs(runs: list[dict]) -> list[dict]:
    """The spectrum jobs of ``runs`` (:func:`spectrum_runs`, :func:`imported_spectrum_runs`):
    the runs without the polarization (one ``jns spectrum`` process solves every polarization
    of a packing, damping and dashpot model)."""
    jobs = []
    for run in runs:
        job = {key: value for key, value in run.items() if key != "polarization"}
        if job not in jobs:
            jobs.append(job)
    return jobs


def wave_sweeps(runs: list[dict], solver: str = "frequency") -> list[dict]:
    """The wave jobs of ``solver`` among ``runs`` (:func:`wave_runs`, :func:`imported_wave_runs`):
    in the frequency domain one per packing (N, P_hat, seed, aspect; an imported one's ``label``
    too), in LAMMPS one per packing and gamma_hat (its runs take minutes each: a cluster runs
    those jobs side by side), with ``runs`` their wave runs (every polarization) and ``drives``
    their distinct (gamma_hat, ratio) pairs, in the order of the runs."""
    sweeps: dict[tuple, dict] = {}
    for run in runs:
        if run["solver"] == solver:
            packing = {
                name: run[name] for name in ("N", "P_hat", "seed", "aspect", "label", "dim") if name in run
            }
            key = tuple(packing.values()) + ((run["gamma_hat"],) if solver == "lammps" else ())
            sweep = sweeps.setdefault(key, {"solver": solver, **packing, "runs": [], "drives": []})
            sweep["runs"].append(run)
            if (run["gamma_hat"], run["ratio"]) not in sweep["drives"]:
                sweep["drives"].append((run["gamma_hat"], run["ratio"]))
    return list(sweeps.values())


def wave_speed_guess(polarization, P_hat: float, dim: int = 2) -> float:
    """c = (M / rho)^(1/2) with the paper's moduli M (a transverse axis: shear) and rho =
    :func:`number_density` (in 3D the 2D moduli too: a guess for planning, no 3D value known)."""
    kind = "shear" if polarization_axis(polarization, max(DIMENSIONS)) else "compression"
    modulus = wave_modulus(kind, P_hat, G0, B1_PLUS_G0, B0_ELLENBROEK)
    return math.sqrt(modulus / number_density(P_hat, dim))


def wave_channel(run: dict) -> tuple[float, float, float]:
    """(length, particles, wave speed) of a wave run's channel at the 20-wavelength cap."""
    dim = run.get("dim", 2)
    speed = wave_speed_guess(run["polarization"], run["P_hat"], dim)
    wavelength = 2 * math.pi * speed / wave_omega_hat(run["P_hat"], run["ratio"])
    length = channel_length(wavelength, 0.0, 1.0)  # no decay known beforehand: the wavelength cap
    density = number_density(run["P_hat"], dim)
    return length, length * cross_section(run["N"], run["P_hat"], dim) * density, speed


def trial_particles(run: dict) -> float:
    """The particles of a wave run's trial channel (jns.waves.run.estimate_waves: 10
    wavelengths at c = 1, at least 4 tiles)."""
    dim = run.get("dim", 2)
    tile_length = tile_box(run["N"], run["P_hat"], dim)[0]
    length = max(10 * 2 * math.pi / wave_omega_hat(run["P_hat"], run["ratio"]), 4 * tile_length)
    return length * cross_section(run["N"], run["P_hat"], dim) * number_density(run["P_hat"], dim)


def memory_mb(stage: str, run: dict, config: dict | None = None) -> int:
    """A job's memory request: the measured peaks of the default study, scaled with size (a
    frequency sweep: its largest run's, plus the longest channel it keeps)."""
    if stage in ("packing", "import"):
        return 500 + run["N"] * run.get("aspect", 1) // 10
    if stage in ("modes", "mode_vectors"):  # the measured peaks, or the solve's own estimate if higher
        measured = 1000 if run["N"] <= 500 else 1000 + run["N"] // 4
        return max(measured, 500 + int(mode_run_cost(stage, run, config)[1] / 2**20))
    if stage == "spectrum":
        return 500 + run["N"] // 4 + int(spectrum_run_cost(run, config)[1] / 2**20)
    if stage == "wave_sweep":
        return max(memory_mb("wave", wave) for wave in run["runs"]) + int(
            0.5e-6
            * BYTES_PER_CHANNEL_PARTICLE
            * max(max(wave_channel(wave)[1], trial_particles(wave)) for wave in run["runs"])
        )
    return int(500 + 1e-6 * BYTES_PER_CHANNEL_PARTICLE * wave_channel(run)[1])  # mem_mb: 1e6 bytes


def modes_cost(
    n_particles: int, method: str, n_modes: float, keep_vectors: bool = False, dim: int = 2
) -> tuple[float, float]:
    """(seconds on one core, peak bytes) of a ``method`` (dense or contour) modes solve of
    ``n_particles`` in ``dim`` dimensions with ``n_modes`` modes in its window (module
    docstring; the dense terms count degrees of freedom, the contour's factor is measured in 2D)."""
    from jns.modes.qep import dense_bytes, vector_bytes

    n, n_dof = n_particles, dim * n_particles
    if method == "dense":
        return 1.5e-9 * n_dof**3, float(dense_bytes(n_dof, dim))
    if dim == 3:  # the factorisations of a 3D packing fill in faster: measured as a whole
        seconds = CONTOUR_3D_SECONDS * n**1.7
    else:
        seconds = CONTOUR_SECONDS_PER_PARTICLE * n + 2e-5 * n * n_modes
    return seconds, 300.0 * n * math.log2(n) + vector_bytes(n_dof, n_modes, keep_vectors)


def mode_run_cost(stage: str, run: dict, config: dict) -> tuple[float, float]:
    """:func:`modes_cost` of a modes run of a config (``mode_vectors``: the pictures' dense
    solve), at its window's estimated share of the modes (jns.modes.solve.window_share)."""
    from jns.modes.solve import resolved_method, window_share

    n, dim = run["N"], run.get("dim", 2)
    method = "dense" if stage == "mode_vectors" else resolved_method(n, "auto", dim)
    share = window_share(config["modes"]["omega_max"]) if method == "contour" else 1.0
    return modes_cost(n, method, share * dim * n, stage == "mode_vectors", dim)


def spectrum_cost(
    n_particles: int, wavevectors: int, lines: int, frequencies: int, dim: int = 2
) -> tuple[float, float]:
    """(seconds on one core, peak bytes) of a spectrum of ``wavevectors`` k (every direction)
    with ``lines`` fitted lines at ``frequencies`` frequencies, of a packing in ``dim``
    dimensions (module docstring)."""
    n = n_particles
    if dim == 3:
        factor, solve, factor_bytes = 8e-9 * n**2.5, 4e-8 * n**1.6, 500.0 * n**1.6
    else:
        factor, solve, factor_bytes = 1.5e-5 * n, 1e-8 * n, 2e3 * n
    seconds = (
        START_UP_SECONDS + frequencies * (1e-3 + factor + solve * wavevectors) + SPECTRUM_FIT_SECONDS * lines
    )
    return seconds, 96.0 * dim * n * wavevectors + 100.0 * wavevectors * frequencies + factor_bytes


def spectrum_run_cost(run: dict, config: dict) -> tuple[float, float]:
    """:func:`spectrum_cost` of a spectrum job of a config (:func:`spectrum_jobs`: every
    polarization; the default 300 frequencies; the box of a square or cubic tile (a run's
    ``dim``, 2 by default), every axis and their average fitted)."""
    dim = run.get("dim", 2)
    wavevectors, lines = spectrum_size(tile_box(run["N"], run["P_hat"], dim), config["spectra"]["k_max"])
    polarizations = len(config["spectra"]["polarizations"])
    return spectrum_cost(
        run["N"], wavevectors * polarizations, lines * polarizations, SPECTRUM_FREQUENCIES, dim
    )


def runtime_minutes(stage: str, run: dict, config: dict, safety: float = 3.0) -> int:
    """A job's time limit: ``safety`` times its estimate, at least 10 minutes."""
    return max(10, math.ceil(safety * estimate_seconds(stage, run, config) / 60))


def estimate_seconds(stage: str, run: dict, config: dict) -> float:
    """One run's estimated seconds on one core (module docstring)."""
    n = run["N"]
    if stage == "import":
        return 1.0 + 1e-5 * n
    if stage == "packing":
        aspect = run.get("aspect", 1)
        if run.get("dim", 2) == 3:
            return 1.0 + 2.5e-6 * (n * aspect) ** 2 * (run["P_hat"] / 0.1) ** -0.25 * aspect**0.15
        return 1.0 + 4e-6 * (n * aspect) ** 1.5 * (run["P_hat"] / 0.1) ** -0.6 * aspect**0.15
    if stage in ("modes", "mode_vectors"):
        return mode_run_cost(stage, run, config)[0]
    if stage == "modes_batch":
        return START_UP_SECONDS + sum(estimate_seconds("modes", r, config) for r in run["runs"])
    if stage == "spectrum":
        return spectrum_run_cost(run, config)[0]
    if stage == "wave_sweep" and run.get("solver") == "lammps":  # its runs one after the other
        return START_UP_SECONDS + sum(
            estimate_seconds("wave", w, config) - START_UP_SECONDS for w in run["runs"]
        )
    if stage == "wave_sweep":
        trials = {drive: 0.0 for drive in run["drives"]}
        for wave in run["runs"]:
            trials[wave["gamma_hat"], wave["ratio"]] = trial_particles(wave)
        particles = sum(wave_channel(wave)[1] for wave in run["runs"]) + sum(trials.values())
        solid = any(wave.get("dim", 2) == 3 for wave in run["runs"])
        return (
            START_UP_SECONDS
            + (SWEEP_SECONDS_PER_PARTICLE_3D if solid else SWEEP_SECONDS_PER_PARTICLE) * particles
        )
    length, particles, speed = wave_channel(run)
    omega_hat = wave_omega_hat(run["P_hat"], run["ratio"])
    p = PROTOCOL
    duration = p.arrival_fraction * length / speed + (p.n_min + p.n_delay) * 2 * math.pi / omega_hat
    dt = drive_time_step(omega_hat, config["waves"]["dt"], p.dt_omega, planned_limits(run["gamma_hat"])[1])
    return START_UP_SECONDS + particles * duration / dt / ATOM_STEPS_PER_SECOND


def wave_command_seconds(
    n_wide: float,
    P_hat: float,
    drives,
    polarizations,
    solver: str,
    dt: float,
    dim: int = 2,
    tiles="auto",
) -> float:
    """The estimated seconds of ``jns wave`` on a packing as wide as a square (``dim`` 3: a
    cube) of ``n_wide`` particles at ``P_hat``: its (gamma_hat, omega_hat) ``drives`` along each
    of ``polarizations``, one LAMMPS run each or one frequency sweep of channels of ``tiles``
    (:func:`estimate_seconds`)."""
    ratio = {omega_hat: omega_hat / laws.omega_c(P_hat) for _, omega_hat in drives}
    runs = [
        {
            "solver": solver,
            "polarization": pol,
            "N": n_wide,
            "P_hat": P_hat,
            "gamma_hat": g,
            "ratio": ratio[w],
            **({} if dim == 2 else {"dim": dim}),
        }
        for g, w in drives
        for pol in polarizations
    ]
    if solver == "lammps":
        return sum(estimate_seconds("wave", run, {"waves": {"dt": dt}}) for run in runs)
    sweep = {"runs": runs, "drives": [(g, ratio[w]) for g, w in drives], "N": n_wide}
    return estimate_seconds("wave_sweep", sweep, {"waves": {"tiles": tiles}})


def plan(config: dict) -> list[dict]:
    """Per stage: jobs and estimated core-hours (one modes job and one frequency job per packing:
    every gamma_hat of its modes, its whole sweep)."""
    waves = wave_runs(config)
    # every packing a job reads: the config's own, the modes' and the wave tiles'
    spectra = spectrum_runs(config)
    needed = {
        (r["N"], r["P_hat"], r["seed"], r.get("aspect", 1))
        for r in packing_runs(config) + mode_runs(config) + waves + spectra
    }
    dim = run_dim(config)
    stages = {
        "packing": [{"N": n, "P_hat": p, "seed": s, "aspect": a, **dim} for n, p, s, a in sorted(needed)],
        "modes": mode_batches(mode_runs(config)),
        "modes (vectors)": picture_runs(config),
        "spectrum": spectrum_jobs(spectra),
    }
    stages["wave (lammps)"] = wave_sweeps(waves, "lammps")
    stages["wave (frequency)"] = wave_sweeps(waves, "frequency")
    if config.get("imported_packings"):  # their own rows: what the imported part of a study costs
        imported = imported_wave_runs(config)
        stages["import"] = imported_packing_runs(config)
        stages["modes (imported)"] = mode_batches(imported_mode_runs(config))
        stages["spectrum (imported)"] = spectrum_jobs(imported_spectrum_runs(config))
        stages["wave (lammps, imported)"] = wave_sweeps(imported, "lammps")
        stages["wave (frequency, imported)"] = wave_sweeps(imported, "frequency")
    kinds = {
        "packing": "packing",
        "modes": "modes_batch",
        "modes (vectors)": "mode_vectors",
        "spectrum": "spectrum",
        "wave (lammps)": "wave_sweep",
        "wave (frequency)": "wave_sweep",
        "import": "import",
        "modes (imported)": "modes_batch",
        "spectrum (imported)": "spectrum",
        "wave (lammps, imported)": "wave_sweep",
        "wave (frequency, imported)": "wave_sweep",
    }
    rows = []
    for stage, runs in stages.items():
        seconds = [estimate_seconds(kinds[stage], run, config) for run in runs]
        rows.append(
            {
                "stage": stage,
                "jobs": len(runs),
                "core_hours": sum(seconds) / 3600,
                "longest_hours": max(seconds, default=0) / 3600,
            }
        )
    return rows
