"""The Snakemake workflow: lint clean, config validated in one line, a tiny study end to end."""

import csv
import os
import re
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from conftest import interrupt_when_ready, snakemake

from jns.analysis.cubes import open_waves

ROOT = Path(__file__).resolve().parents[1]


def test_lint_is_clean():
    result = snakemake(ROOT, "--lint")
    assert result.returncode == 0, result.stdout + result.stderr


def test_every_name_the_scripts_import_from_jns_exists():
    """A script runs only inside its rule (Snakemake's ``snakemake`` object), so a moved name
    would fail at the end of a long study: each ``from jns... import name`` of scripts/,
    bench/ and studies/ resolves now."""
    import ast
    import importlib

    missing = []
    for script in sorted(
        path for folder in ("scripts", "bench", "studies") for path in (ROOT / folder).glob("*.py")
    ):
        for node in ast.walk(ast.parse(script.read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "jns":
                module = importlib.import_module(node.module)
                missing += [
                    f"{script.name}: {node.module}.{alias.name}"
                    for alias in node.names
                    if not hasattr(module, alias.name)
                    and importlib.util.find_spec(f"{node.module}.{alias.name}") is None
                ]
    assert not missing


@pytest.mark.parametrize(
    "config, message",
    [
        (
            "packings: {N: [400], P_hat: [0.7], seeds: [1]}",
            "packings.P_hat.0: 0.7 is greater than the maximum of 0.5",
        ),
        ("packings: {N: [401], P_hat: [0.1], seeds: [1]}", "packings.N.0: 401 is not a multiple of 2"),
        ("packings: {N: [400], seeds: [1]}", "packings: 'P_hat' is a required property"),
        ("packings: {N: 400, P_hat: [0.1], seeds: [1]}", "packings.N: 400 is not of type 'array'"),
        ("other: 1", "config: 'packings' is a required property"),
    ],
)
def test_bad_config_is_one_line_and_status_2(workflow_copy, config, message):
    (workflow_copy / "config" / "config.yaml").write_text(config + "\n")
    result = snakemake(workflow_copy, "--cores", "1")
    assert result.returncode == 2
    assert result.stderr.strip() == f"jns config error: {message}"
    assert not (workflow_copy / "results").exists()


@pytest.mark.parametrize(
    "text, message",
    [
        ("packings: [", "cannot read config/config.yaml: not YAML"),
        (
            "",
            "config/config.yaml: a config must be a mapping of sections (packings, modes, waves), got an empty file",
        ),
        ("42", "got int '42'"),
    ],
)
def test_unreadable_default_config_is_one_line_and_status_2(workflow_copy, text, message):
    (workflow_copy / "config" / "config.yaml").write_text(text + "\n")
    result = snakemake(workflow_copy, "--cores", "1", "-n")
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1
    assert result.stderr.startswith("jns config error: ") and message in result.stderr, result.stderr


LAUGHS = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]\n" + "".join(
    f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]\n" for i in range(1, 9)
)


@pytest.mark.parametrize(
    "text, message",
    [
        (LAUGHS + "packings: *a8\n", "anchors and aliases (&, *) are not allowed, line 1"),
        (
            "packings: {N: [40], P_hat: [0.1], seeds: [1]}\npackings: {N: [40], P_hat: [0.1], seeds: [2]}\n",
            "the key 'packings' is given twice (again on line 2)",
        ),
        ("packings: {N: [40], N: [60], P_hat: [0.1], seeds: [1]}\n", "the key 'N' is given twice"),
        ("#" * 2**20 + "\npackings: {}\n", "a config is at most 1024 kB"),
    ],
)
@pytest.mark.parametrize("where", ["default", "configfile"])
def test_hostile_yaml_is_one_line_by_either_route(workflow_copy, text, message, where):
    """Snakemake reads a --configfile itself, copying no alias and keeping a key's last value;
    the Snakefile reads it again as jns plan does, before Snakemake's copy is used."""
    name = "config/config.yaml" if where == "default" else "hostile.yaml"
    (workflow_copy / name).write_text(text)
    result = snakemake(
        workflow_copy, "-n", *(["--configfile", name] if where == "configfile" else []), timeout=60
    )
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert result.stderr.startswith("jns config error: ") and message in result.stderr, result.stderr


def test_a_default_config_not_in_utf8_is_one_line(workflow_copy):
    (workflow_copy / "config" / "config.yaml").write_bytes(b"packings: {N: [40]} # caf\xe9\n")
    result = snakemake(workflow_copy, "-n", timeout=60)
    assert result.returncode == 2, result.stderr
    assert (
        result.stderr.strip()
        == "jns config error: cannot read config/config.yaml: not UTF-8 text (at byte offset 25)"
    )


def job_counts(output: str) -> dict[str, int]:
    """Jobs per rule from snakemake's dry-run job table."""
    table = output[output.index("Job stats:") :]
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M)}


def test_configfile_is_that_config_alone_and_agrees_with_jns_plan(workflow_copy):
    """--configfile config/paper.yaml plans what `jns plan config/paper.yaml` counts: nothing of
    config/config.yaml (its tile-size and long-channel studies) comes along."""
    from jns.config import load_config, validate_config
    from jns.plan import plan

    result = snakemake(
        workflow_copy, "-n", "--quiet", "rules", "--configfile", "config/paper.yaml", timeout=300
    )
    assert result.returncode == 0, result.stderr
    counts = job_counts(result.stdout + result.stderr)
    planned = {
        row["stage"]: row["jobs"]
        for row in plan(validate_config(load_config(ROOT / "config" / "paper.yaml")))
    }
    assert counts["packing"] == planned["packing"]
    # one modes rule per packing (modes_of_<packing>), one job each
    assert sum(n for rule, n in counts.items() if rule.startswith("modes_of_")) == planned["modes"]
    assert counts["mode_vectors"] == planned["modes (vectors)"]
    # one wave rule per packing in the frequency domain (wave_frequency_<packing>) and per
    # packing and gamma_hat in LAMMPS (wave_lammps_<packing>_gamma<g>), one job each
    for solver in ("lammps", "frequency"):
        jobs = sum(n for rule, n in counts.items() if rule.startswith(f"wave_{solver}_"))
        assert jobs == planned[f"wave ({solver})"]
    assert counts.get("spectrum", 0) == planned["spectrum"]


def test_the_papers_packings_plan_what_the_workflow_makes(workflow_copy):
    """config/authors.yaml with every stage and both solvers on its imported tiles (its channels:
    the waves): the workflow's dry run (no network: nothing runs) makes the jobs `jns plan` counts."""
    import yaml

    from jns.config import validate_config
    from jns.plan import plan

    config = yaml.safe_load((ROOT / "config" / "authors.yaml").read_text())
    config["waves"]["solvers"] = ["lammps", "frequency"]
    config["spectra"] = {
        "N": [400],
        "seeds": [1],
        "gamma_hat": [0.01],
        "polarizations": ["shear"],
        "k_max": 1.0,
        "dashpots": ["full"],
    }
    config["imported_packings"]["stages"] = ["modes", "waves", "spectra"]
    # the tiles and one long channel (all 35 make a DAG too large for the test's time)
    files = config["imported_packings"]["files"]
    config["imported_packings"]["files"] = [f for f in files if f["N"] == 400] + [files[-1]]
    (workflow_copy / "every_stage.yaml").write_text(yaml.safe_dump(config))
    result = snakemake(
        workflow_copy, "-n", "--quiet", "rules", "--configfile", "every_stage.yaml", timeout=300
    )
    assert result.returncode == 0, result.stderr
    counts = job_counts(result.stdout + result.stderr)
    planned = {row["stage"]: row["jobs"] for row in plan(validate_config(config))}
    # the seven tiles and the long channel (waves only: its own stages)
    assert counts["fetch_packing"] == counts["import_packing"] == planned["import"] == 7 + 1

    # one modes job and one frequency-domain sweep per imported packing, in LAMMPS one per
    # packing and gamma_hat, under rule names of their own
    def jobs(prefix):
        return sum(n for rule, n in counts.items() if rule.startswith(prefix))

    assert jobs("modes_of_imported_") == planned["modes (imported)"] == 7
    assert counts["imported_spectrum"] == planned["spectrum (imported)"] == 7
    assert jobs("wave_lammps_imported_") == planned["wave (lammps, imported)"] > 0
    assert jobs("wave_frequency_imported_") == planned["wave (frequency, imported)"] == 7 + 1
    assert (
        counts["imported_waves_cube"] == counts["imported_modes_cube"] == counts["imported_spectra_cube"] == 1
    )


def test_the_3d_study_plans_what_jns_plan_counts_below_results_3d(workflow_copy):
    """--configfile config/3d.yaml: the dry run makes the jobs `jns plan config/3d.yaml` counts
    (the packings with --dim 3, the three polarizations of each sweep), every one of them below
    results/3d, none of a 2D study's (the disk pictures, Figs. 7-8, the 2D claims table)."""
    from jns.config import load_config, validate_config
    from jns.plan import plan

    printed = subprocess.run(
        [sys.executable, "-m", "jns", "plan", "config/3d.yaml"], cwd=ROOT, capture_output=True, text=True
    )
    assert printed.returncode == 0 and "simulation jobs, about" in printed.stdout, printed.stderr
    result = snakemake(workflow_copy, "-n", "-p", "--configfile", "config/3d.yaml", timeout=300)
    assert result.returncode == 0, result.stderr
    output = result.stdout + result.stderr
    counts = job_counts(output)
    planned = {
        row["stage"]: row["jobs"] for row in plan(validate_config(load_config(ROOT / "config" / "3d.yaml")))
    }
    assert counts["packing"] == planned["packing"] and "mode_vectors" not in counts
    assert sum(n for rule, n in counts.items() if rule.startswith("modes_of_")) == planned["modes"]
    assert (
        sum(n for rule, n in counts.items() if rule.startswith("wave_frequency_"))
        == planned["wave (frequency)"]
    )
    assert counts["spectrum"] == planned["spectrum"] and counts["claims_3d"] == 1
    assert not {"claims", "findings", "figure_mode_pictures", "figure_wave_particles"} & set(counts)
    outputs = re.findall(r"^\s+output: (.+)$", output, re.M)
    files = [f.strip() for line in outputs for f in line.split(",")]
    assert files and all(f.startswith(("results/3d/", "logs/3d/", "benchmarks/3d/")) for f in files)
    assert "results/3d/waves/frequency/2/N500_P0.002_seed1_gamma0.01_w0.3.nc" in files
    assert output.count("--dim 3") == planned["packing"]


TINY_3D = """
packings: {dim: 3, N: [40], P_hat: [0.1, 0.02], seeds: [1]}
modes: {N: [40], seeds: [1], gamma_hat: [0.01, 0.1], omega_max: 0.6, springs: unstressed}
waves: {N: [40], P_hat: [0.1, 0.02], seeds: [1], polarizations: [compression, shear, 2], gamma_hat: [0.1],
        omega_over_omega_c: [0.5, 2.0], tiles: auto, springs: unstressed, dt: 0.05, unwrap: slabs,
        solvers: [frequency]}
"""


def test_a_tiny_3d_study_end_to_end_below_results_3d(workflow_copy):
    """A 3D study of 40-sphere tiles through the whole workflow (about a minute): every file
    below results/3d (logs/3d, benchmarks/3d), its cubes of dim 3 with the second shear apart,
    Figs. 3(a), 4, 5, 6, 9 and 10 drawn, and the 3D claims table, every row judged."""
    (workflow_copy / "config" / "config.yaml").write_text(TINY_3D)
    result = snakemake(workflow_copy, "--cores", "2", timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    for root in ("results", "logs", "benchmarks"):
        assert [p.name for p in (workflow_copy / root).iterdir()] == ["3d"]
    results = workflow_copy / "results" / "3d"
    waves = open_waves(sorted((results / "cubes" / "waves").glob("*.nc")))
    assert waves.attrs["dim"] == 3 and waves.polarization.values.tolist() == ["2", "compression", "shear"]
    assert xr.open_dataset(results / "cubes" / "modes.nc").attrs["dim"] == 3
    for figure in (
        "fig3a_mode_spectrum",
        "fig4_modes_over_gamma",
        "fig6_attenuation_vs_damping",
        "fig9_shear_attenuation",
    ):
        assert (results / "figures" / f"{figure}.png").stat().st_size > 0
    table = list(csv.DictReader((results / "claims_3d.csv").open()))
    from jns.analysis.claims import VERDICTS

    assert len(table) == 24 and all(row["verdict"] in VERDICTS for row in table)
    assert "# The paper's claims in 3D" in (results / "claims_3d.md").read_text()


def interrupted_snakemake(workdir, *args, ready="rule wave_lammps", delay=3.0):
    """Snakemake stopped by Ctrl-C (SIGINT to its whole process group, jobs too) ``delay``
    seconds after ``ready`` appears on its stderr; (exit status, stderr)."""
    # Ctrl-C at its default in snakemake and its jobs (a background shell would ignore it)
    process = subprocess.Popen(
        [sys.executable, "-m", "snakemake", *args],
        cwd=workdir,
        stderr=subprocess.PIPE,
        stdout=subprocess.DEVNULL,
        text=True,
        start_new_session=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.default_int_handler),
    )
    stderr, _ = interrupt_when_ready(process, ready, delay, lambda: os.killpg(process.pid, signal.SIGINT))
    return process.returncode, stderr


def test_tiny_study_end_to_end(workflow_copy, tiny_config, clean_tiny_study):
    """The tiny study, interrupted by Ctrl-C during a LAMMPS wave run and resumed; its cubes
    equal a clean run's byte for byte; a damaged run file is named in one line."""
    (workflow_copy / "config" / "config.yaml").write_text(tiny_config)
    status, stderr = interrupted_snakemake(workflow_copy, "--cores", "2")
    assert status != 0, stderr
    waves = list((workflow_copy / "results" / "waves").rglob("*.nc"))
    # resumes: finished files kept, incomplete ones remade (a job can finish its file just as
    # snakemake is interrupted, before it records the job as complete)
    result = snakemake(workflow_copy, "--cores", "2", "--rerun-incomplete")
    assert result.returncode == 0, result.stderr
    assert all(path.exists() for path in waves)
    with open(workflow_copy / "results" / "packings" / "summary.csv") as table:
        rows = list(csv.DictReader(table))
    assert len(rows) == 4
    for row in rows:
        assert abs(float(row["P_hat"]) - float(row["P_hat_target"])) <= 0.01 * float(row["P_hat_target"])
        assert float(row["max_force"]) <= 1e-12
    for stage in ("logs", "benchmarks"):
        assert (
            len(list((workflow_copy / stage / "packings").iterdir())) == 8
        )  # 6 packings, a long one, summary
    cube = xr.load_dataset(workflow_copy / "results" / "cubes" / "modes.nc")
    one_run = cube.isel(mode=(cube.P_hat == 0.01) & (cube.gamma_hat == 0.2) & (cube.N == 40))
    assert one_run.sizes["mode"] > 0 and set(cube.method.values) == {"dense"}
    assert sorted(set(cube.N.values)) == [40, 60] and len(set(cube.gamma_hat.values)) == 2
    for name in ("fig3a_mode_spectrum", "fig4_modes_over_gamma", "fig3be_mode_pictures"):
        for suffix in (".png", ".pdf"):
            assert (workflow_copy / "results" / "figures" / f"{name}{suffix}").stat().st_size > 1000
    for solver in ("lammps", "frequency"):
        for polarization in ("compression", "shear"):
            path = (
                workflow_copy
                / "results"
                / "waves"
                / solver
                / polarization
                / "N40_P0.1_seed1_gamma0.1_w1.0.nc"
            )
            with xr.open_dataset(path) as run:
                assert run.attrs["polarization"] == polarization and run.attrs["solver"] == solver
                assert run.attrs["omega_hat"] == pytest.approx(0.1**0.5) and run.attrs["n_fit"] > 10
                assert run.coherent_amplitude.dims == ("slab", "component") and run.slab_count.sum() > 10
    # one frequency-domain job per packing: the tile and the long packing
    assert len(list((workflow_copy / "logs" / "waves" / "frequency").glob("*.log"))) == 2
    # the waves cube in one part per route, each over its own grid: none has a cell not run
    parts = sorted((workflow_copy / "results" / "cubes" / "waves").glob("*.nc"))
    assert [part.name for part in parts] == [
        "frequency_long_N40.nc",
        "frequency_tiled_N40.nc",
        "lammps_long_N40.nc",
        "lammps_tiled_N40.nc",
    ]
    for part in parts:
        with xr.open_dataset(part) as cube:
            assert (cube.filtered != "not run").all() and cube.sizes["solver"] == 1
    waves = open_waves(parts)
    assert dict(waves.sizes) == {
        "polarization": 2,
        "solver": 2,
        "channel": 2,
        "N": 1,
        "seed": 1,
        "P_hat": 1,
        "gamma_hat": 2,  # the grid's and the zero-damping study's
        "omega_over_omega_c": 1,
        "fit": 3,
    }
    # the long channel: 40 x 32 disks in a box 32 squares of 40 disks long (220 d / 7.1 d, rounded
    # up), long enough for the shear channel at omega_c (jns.plan.fits_untiled)
    long = waves.sel(channel="long", N=40, seed=1, P_hat=0.1, gamma_hat=0.1)
    assert (long.aspect == 32).all() and (long.filtered != "not run").all()
    with open(workflow_copy / "results" / "tables" / "tile_sizes.csv") as table:
        assert {"tiles N = 40", "long N = 40"} <= set(next(csv.reader(table)))
    assert (
        np.isfinite(waves.r2_phase.sel(fit=["paper", "coherent"], gamma_hat=0.1)).all()
        and waves.alpha_hat.attrs["units"] == "1"
    )
    one_seed = waves.filtered_ensemble.sel(gamma_hat=0.1).values.ravel().tolist().count("one seed")
    assert one_seed == 8  # one seed: no ensemble
    with open(workflow_copy / "results" / "tables" / "wave_solvers.csv") as table:
        assert len(list(csv.DictReader(table))) == 4  # both polarizations, tiled and long
    for name in (
        "wave_solvers",
        "fig5_wave_speed",
        "fig6_attenuation_vs_damping",
        "fig7_compression_particles",
        "fig8_shear_particles",
        "fig9_shear_attenuation",
        "fig10_compression_attenuation",
        "sediment_attenuation",
        "coherent_field",
        "spectrum_map",
        "spectral_attenuation",
    ):
        assert (workflow_copy / "results" / "figures" / f"{name}.png").stat().st_size > 1000, name
    claims = (workflow_copy / "results" / "claims.md").read_text()
    assert "crossover frequency f_c" in claims and "not measured" in claims  # one P_hat, gamma_hat, omega_hat
    assert (
        "tiles against one long packing of the same width" in claims
        and "claims of the paper by the headline measurement" in claims
    )
    assert "## The paper's claims" in claims and "## jns' own findings" in claims
    assert "link.spectral.above" in claims and "control.normal_dashpots" in claims
    findings = (workflow_copy / "results" / "findings.md").read_text()
    summary = next(line for line in claims.splitlines() if "claims of the paper by the headline" in line)
    assert summary.strip("*") in findings and "frequency solver with the paper fit" in findings
    spectra = xr.load_dataset(workflow_copy / "results" / "cubes" / "spectra.nc")
    assert set(spectra.dashpots.values) == {"full", "normal"} and spectra.gamma_hat.size == 2
    assert {"long_name", "units"} <= set(spectra.damping_spectral.attrs)
    again = snakemake(workflow_copy, "--cores", "2", "-n")
    assert "Nothing to be done" in again.stdout + again.stderr
    report = snakemake(workflow_copy, "--report", "report.html")
    assert report.returncode == 0 and (workflow_copy / "report.html").stat().st_size > 10000, report.stderr
    # a figure script edited: the figures rebuild, no simulation reruns
    script = workflow_copy / "scripts" / "figure_waves.py"
    script.write_text(script.read_text() + "\n# edited\n")
    figures = snakemake(workflow_copy, "--cores", "2", "figures", "-n")
    assert "wave_lammps" not in figures.stdout and "packing " not in figures.stdout, figures.stdout
    assert "wave_frequency" not in figures.stdout, figures.stdout
    cubes = {path: path.read_bytes() for path in [*parts, workflow_copy / "results" / "cubes" / "modes.nc"]}
    # a damaged run file: the cube rule names it in one line and says how to remake it
    damaged = workflow_copy / "results" / "waves" / "lammps" / "shear" / "N40_P0.1_seed1_gamma0.1_w1.0.nc"
    intact = damaged.read_bytes()
    damaged.write_bytes(intact[: len(intact) // 2])
    result = snakemake(workflow_copy, "--cores", "1", "waves_cube")
    lines = [line for line in result.stderr.splitlines() if line.startswith("jns waves cube:")]
    assert result.returncode != 0 and lines == [
        f"jns waves cube: damaged file {damaged.relative_to(workflow_copy)} (unreadable: "
        + lines[0].split("(unreadable: ", 1)[1]
    ], result.stderr
    assert lines[0].endswith("delete it and rerun snakemake, which remakes it")
    damaged.unlink()
    assert snakemake(workflow_copy, "--cores", "2").returncode == 0
    assert damaged.read_bytes() == intact
    # every job from scratch (in another folder): the same cubes as the interrupted and resumed study's
    for path, content in cubes.items():
        assert (clean_tiny_study / path.relative_to(workflow_copy)).read_bytes() == content, path


IMPORTED_STUDY = """
packings: {{N: [40], P_hat: [0.1], seeds: [1]}}
modes: {{N: [40], seeds: [1], gamma_hat: [0.1], omega_max: 0.6, springs: unstressed}}
waves: {{N: [40], P_hat: [0.1], seeds: [1], polarizations: [compression, shear], gamma_hat: [0.1],
        omega_over_omega_c: [1.0], tiles: auto, springs: unstressed, dt: 0.05, unwrap: slabs,
        solvers: [frequency]}}
imported_packings:
  name: their packings
  stages: [modes, waves]
  files:
    - {{label: mine, path: data/mine.txt, sha256: "{mine_sha}", N: {mine_n}, P_hat: {mine_p}, seed: 2}}
    - {{label: tile, url: "{url}", sha256: "{tile_sha}", N: {tile_n}, P_hat: {tile_p}}}
"""


def test_a_study_on_imported_packings_runs_apart_from_the_generated_ones(workflow_copy, monkeypatch):
    """Two packings from elsewhere, a table by path and a MATLAB file by (file://) URL, through
    the modes and the frequency-domain waves beside one generated packing: their own files and
    cubes, their route in the claims table; a checksum or a P_hat that differs is one line."""
    import hashlib

    import scipy.io

    from jns.packings.generator import generate_packing
    from jns.packings.sources import import_packing, read_source

    monkeypatch.delenv("JNS_IMPORT_DIR", raising=False)
    mine, tile = generate_packing(40, 0.05, 2), generate_packing(40, 0.02, 3)
    table = workflow_copy / "data" / "mine.txt"
    table.parent.mkdir()
    rows = [f"{x!r} {y!r} {d!r}" for (x, y), d in zip(mine.position.tolist(), mine.diameter.tolist())]
    table.write_text(f"# box {float(mine.box[0])!r} {float(mine.box[1])!r}\n" + "\n".join(rows) + "\n")
    served = workflow_copy.parent / "served" / "tile.mat"  # outside the workflow: "the network"
    served.parent.mkdir()
    xy = tile.position.T[:, None, :]
    scipy.io.savemat(
        served,
        {
            "x": xy[0],
            "y": xy[1],
            "Dn": tile.diameter[None],
            "Lx": tile.box[0],
            "Ly": tile.box[1],
            "P": 0.0199,
        },
    )
    declared = {
        name: float(f"{import_packing(read_source(path)).attrs['P_hat']:.3g}")
        for name, path in (("mine", table), ("tile", served))
    }
    digest = {
        name: hashlib.sha256(path.read_bytes()).hexdigest()
        for name, path in (("mine", table), ("tile", served))
    }
    study = dict(
        mine_n=mine.n,
        tile_n=tile.n,
        mine_sha=digest["mine"],
        mine_p=declared["mine"],
        url=served.as_uri(),
        tile_sha=digest["tile"],
        tile_p=declared["tile"],
    )
    config = workflow_copy / "config" / "config.yaml"
    config.write_text(IMPORTED_STUDY.format(**study))
    result = snakemake(workflow_copy, "--cores", "2", "claims", "imported")
    assert result.returncode == 0, result.stderr
    results = workflow_copy / "results"
    assert (
        results / "packings" / "imported" / "sources" / "tile" / "tile.mat"
    ).read_bytes() == served.read_bytes()
    with xr.open_dataset(results / "packings" / "imported" / "mine.nc") as packing:
        assert packing.attrs["P_hat_nominal"] == declared["mine"] and packing.attrs["seed"] == 2
        assert packing.attrs["source_sha256"] == digest["mine"]
    waves = xr.load_dataset(results / "cubes" / "imported" / "waves.nc")
    assert waves.P_hat.values.tolist() == sorted(declared.values()) and waves.seed.values.tolist() == [-1, 2]
    assert waves.N.values.tolist() == sorted({mine.n, tile.n}) and waves.channel.values.tolist() == ["tiled"]
    assert int((waves.filtered.sel(fit="paper") != "not run").sum()) == 2 * 2  # files x polarizations
    assert "imported packings" in waves.attrs["title"] and {"long_name", "units"} <= set(waves.P_hat.attrs)
    modes = xr.load_dataset(results / "cubes" / "imported" / "modes.nc")
    assert sorted(set(modes.P_hat.values.tolist())) == sorted(declared.values())
    # the generated packing's cubes hold it alone; its files and the imported ones apart
    generated = open_waves(sorted((results / "cubes" / "waves").glob("*.nc")))
    assert generated.P_hat.values.tolist() == [0.1] and generated.seed.values.tolist() == [1]
    assert set(xr.load_dataset(results / "cubes" / "modes.nc").P_hat.values.tolist()) == {0.1}
    assert sorted(
        path.name for path in (results / "waves" / "frequency" / "shear" / "imported").iterdir()
    ) == [
        "mine_gamma0.1_w1.0.nc",
        "tile_gamma0.1_w1.0.nc",
    ]
    with open(results / "packings" / "imported" / "summary.csv") as summary:
        rows = {Path(row["file"]).stem: row for row in csv.DictReader(summary)}
    assert (
        float(rows["tile"]["P_hat_target"]) == declared["tile"]
        and rows["tile"]["source_pressure"] == "0.0199"
    )
    assert rows["mine"]["seed"] == "2" and rows["tile"]["seed"] == ""
    claims = (results / "claims.md").read_text().splitlines()
    header = next(line for line in claims if line.startswith("| id"))  # the paper's claims' table
    assert "their packings" in [column.strip() for column in header.split("|")]
    # what the config says of a file, wrong: one line each on the console, nothing written
    (results / "packings" / "imported" / "sources" / "tile" / "tile.mat").unlink()
    (results / "packings" / "imported" / "mine.nc").unlink()
    config.write_text(
        IMPORTED_STUDY.format(**{**study, "tile_sha": "0" * 64, "mine_p": 2 * declared["mine"]})
    )
    result = snakemake(workflow_copy, "--cores", "1", "--keep-going", "imported")
    assert result.returncode != 0
    lines = [line for line in result.stderr.splitlines() if line.startswith("jns ")]
    assert sorted(lines) == [
        f"jns fetch: error: {served.as_uri()}: sha256 {digest['tile']}, but {'0' * 64} is pinned: not the pinned file",
        f"jns import: error: data/mine.txt: measured P_hat {import_packing(read_source(table)).attrs['P_hat']:.6g} "
        f"(rattlers removed), but {2 * declared['mine']:g} is given (--p-hat): more than 1% apart (give {declared['mine']:.3g})",
    ], result.stderr
    assert not (results / "packings" / "imported" / "sources" / "tile" / "tile.mat").exists()
    assert not (results / "packings" / "imported" / "mine.nc").exists()
