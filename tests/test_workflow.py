"""The Snakemake workflow: lint clean, config validated in one line, a tiny study end to end."""

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

ROOT = Path(__file__).resolve().parents[1]


def snakemake(workdir, *args, timeout=600):
    """Snakemake as `make reproduce` runs it: the rules find `jns` on the ambient PATH
    (the Makefile puts .venv/bin first; activate the venv when running pytest by hand)."""
    return subprocess.run(
        [sys.executable, "-m", "snakemake", *args], cwd=workdir, capture_output=True, text=True, timeout=timeout
    )


def test_lint_is_clean():
    result = snakemake(ROOT, "--lint")
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.parametrize(
    "config, message",
    [
        ("packings: {N: [400], P_hat: [0.7], seeds: [1]}", "packings.P_hat.0: 0.7 is greater than the maximum of 0.5"),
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




def test_tiny_study_end_to_end(workflow_copy, tiny_config):
    (workflow_copy / "config" / "config.yaml").write_text(tiny_config)
    result = snakemake(workflow_copy, "--cores", "2")
    assert result.returncode == 0, result.stderr
    with open(workflow_copy / "results" / "packings" / "summary.csv") as table:
        rows = list(csv.DictReader(table))
    assert len(rows) == 4
    for row in rows:
        assert abs(float(row["P_hat"]) - float(row["P_hat_target"])) <= 0.01 * float(row["P_hat_target"])
        assert float(row["max_force"]) <= 1e-12
    for stage in ("logs", "benchmarks"):
        assert len(list((workflow_copy / stage / "packings").iterdir())) == 8  # 6 packings, a long one, summary
    cube = xr.load_dataset(workflow_copy / "results" / "cubes" / "modes.nc")
    one_run = cube.isel(mode=(cube.P_hat == 0.01) & (cube.gamma_hat == 0.2) & (cube.N == 40))
    assert one_run.sizes["mode"] > 0 and set(cube.method.values) == {"dense"}
    assert sorted(set(cube.N.values)) == [40, 60] and len(set(cube.gamma_hat.values)) == 2
    for name in ("fig3a_mode_spectrum", "fig4_modes_over_gamma", "fig3be_mode_pictures"):
        for suffix in (".png", ".pdf"):
            assert (workflow_copy / "results" / "figures" / f"{name}{suffix}").stat().st_size > 1000
    for solver in ("lammps", "frequency"):
        for polarization in ("compression", "shear"):
            path = workflow_copy / "results" / "waves" / solver / polarization / "N40_P0.1_seed1_gamma0.1_w1.0.nc"
            with xr.open_dataset(path) as run:
                assert run.attrs["polarization"] == polarization and run.attrs["solver"] == solver
                assert run.attrs["omega_hat"] == pytest.approx(0.1**0.5) and run.attrs["n_fit"] > 10
                assert run.coherent_amplitude.dims == ("slab", "component") and run.slab_count.sum() > 10
    # one frequency-domain job per packing: the tile and the long packing
    assert len(list((workflow_copy / "logs" / "waves" / "frequency").glob("*.log"))) == 2
    waves = xr.load_dataset(workflow_copy / "results" / "cubes" / "waves.nc")
    assert dict(waves.sizes) == {"polarization": 2, "solver": 2, "channel": 2, "N": 1, "seed": 1, "P_hat": 1,
                                 "gamma_hat": 1, "omega_over_omega_c": 1, "fit": 3}
    # the long channel: 40 x 9 disks in a box 9 squares of 40 disks long (60 d / 7.1 d, rounded up)
    long = waves.sel(channel="long", N=40, seed=1, P_hat=0.1, gamma_hat=0.1)
    assert (long.aspect == 9).all() and (long.filtered != "not run").all()
    with open(workflow_copy / "results" / "tables" / "tile_sizes.csv") as table:
        assert {"tiles N = 40", "long N = 40"} <= set(next(csv.reader(table)))
    assert np.isfinite(waves.r2_phase.sel(fit=["paper", "coherent"])).all() and waves.alpha_hat.attrs["units"] == "1"
    assert waves.filtered_ensemble.values.ravel().tolist().count("one seed") == 8  # one seed: no ensemble
    with open(workflow_copy / "results" / "tables" / "wave_solvers.csv") as table:
        assert len(list(csv.DictReader(table))) == 4  # both polarizations, tiled and long
    for name in ("wave_solvers", "fig5_wave_speed", "fig6_attenuation_vs_damping", "fig7_compression_particles",
                 "fig8_shear_particles", "fig9_shear_attenuation", "fig10_compression_attenuation",
                 "sediment_attenuation", "coherent_field", "spectrum_map", "spectral_attenuation"):
        assert (workflow_copy / "results" / "figures" / f"{name}.png").stat().st_size > 1000, name
    claims = (workflow_copy / "results" / "claims.md").read_text()
    assert "crossover frequency f_c" in claims and "not measured" in claims  # one P_hat, gamma_hat, omega_hat
    assert "tiles against one long packing of the same width" in claims and "claims by the headline measurement" in claims
    assert "link.spectral.above" in claims and "control.normal_dashpots" in claims
    spectra = xr.load_dataset(workflow_copy / "results" / "cubes" / "spectra.nc")
    assert set(spectra.dashpots.values) == {"full", "normal"} and spectra.gamma_hat.size == 2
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
