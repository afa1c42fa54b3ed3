"""jns plan: the runs of a config (the same the Snakefile makes) and their estimated cost."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml

from jns.plan import estimate_seconds, plan, tile_side, wave_channel, wave_runs, wave_sweeps

ROOT = Path(__file__).resolve().parents[1]


def test_wave_runs_skip_drives_above_the_limit():
    config = yaml.safe_load((ROOT / "config" / "paper.yaml").read_text())
    runs = wave_runs(config)
    assert runs and all(run["ratio"] * run["P_hat"] ** 0.5 <= 2.0 for run in runs)
    assert any(run["P_hat"] == 0.1 and run["ratio"] == 5.0 for run in runs)  # 1.58 < 2
    assert not any(run["P_hat"] == 0.1 and run["ratio"] == 7.0 for run in runs)  # 2.21 > 2


def test_paper_grid_is_far_larger_than_the_default():
    rows = {
        name: plan(yaml.safe_load((ROOT / "config" / f"{name}.yaml").read_text()))
        for name in ("config", "paper")
    }
    hours = {name: sum(r["core_hours"] for r in table) for name, table in rows.items()}
    assert hours["paper"] > 100 * hours["config"] > 0
    default = {r["stage"]: r["jobs"] for r in rows["config"]}
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    tiles = {
        (w["N"], w["P_hat"], w["seed"], w["aspect"]) for w in wave_runs(config) if w["solver"] == "frequency"
    }
    assert default["wave (frequency)"] == len(tiles)  # one frequency job per packing: its whole sweep


def test_a_frequency_sweep_holds_every_run_of_its_packing_once():
    config = yaml.safe_load((ROOT / "config" / "paper.yaml").read_text())
    config["waves"].update(N=[400], seeds=[1, 2, 3], solvers=["frequency"])
    config.pop("long_channels")
    sweeps = wave_sweeps(wave_runs(config), "frequency")
    assert len(sweeps) == 7 * 3  # P_hat x seeds
    runs = [run for sweep in sweeps for run in sweep["runs"]]
    assert sorted(map(str, runs)) == sorted(map(str, wave_runs(config)))
    for sweep in sweeps:
        assert all(
            (run["N"], run["P_hat"], run["seed"]) == (sweep["N"], sweep["P_hat"], sweep["seed"])
            for run in sweep["runs"]
        )
        assert len(sweep["runs"]) == 2 * len(sweep["drives"]) == 2 * len(set(sweep["drives"]))
    # 13 ratios below omega_hat = 2 up to P_hat = 0.02, 12 at 0.05, 11 at 0.1; 6 gamma_hat
    assert sum(len(sweep["drives"]) for sweep in sweeps) == 3 * 6 * (5 * 13 + 12 + 11)
    # the low-P_hat sweeps cost most (longest wavelengths): longest first in the workflow
    cost = {sweep["P_hat"]: estimate_seconds("wave_sweep", sweep, config) for sweep in sweeps}
    assert cost[0.001] > cost[0.02] > cost[0.1] > 0


def test_a_lammps_sweep_holds_the_runs_of_one_packing_and_damping_and_costs_their_sum():
    config = yaml.safe_load((ROOT / "config" / "paper.yaml").read_text())
    config["waves"].update(N=[400], seeds=[1], solvers=["lammps"])
    config.pop("long_channels")
    sweeps = wave_sweeps(wave_runs(config), "lammps")
    assert len(sweeps) == 7 * 6  # P_hat x gamma_hat
    assert sorted(map(str, [r for s in sweeps for r in s["runs"]])) == sorted(map(str, wave_runs(config)))
    for sweep in sweeps:
        assert len({(r["P_hat"], r["gamma_hat"]) for r in sweep["runs"]}) == 1
        alone = sum(estimate_seconds("wave", run, config) for run in sweep["runs"])
        assert estimate_seconds("wave_sweep", sweep, config) < alone  # one start-up, not one per run


def test_plan_command_prints_jobs_and_core_hours_or_one_line_errors(tmp_path):
    def jns(*args):
        return subprocess.run([sys.executable, "-m", "jns", *args], capture_output=True, text=True)

    result = jns("plan", str(ROOT / "config" / "paper.yaml"))
    assert result.returncode == 0 and "core-hours" in result.stdout and "wave (lammps)" in result.stdout
    bad = tmp_path / "config.yaml"
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    config["packings"]["P_hat"] = [0.7]
    bad.write_text(yaml.safe_dump(config))
    result = jns("plan", str(bad))
    assert result.returncode == 2 and result.stderr.strip().endswith(
        "packings.P_hat.0: 0.7 is greater than the maximum of 0.5"
    )


def test_plan_refuses_a_config_that_is_not_a_mapping_or_lacks_a_section(tmp_path):
    def jns(*args):
        return subprocess.run([sys.executable, "-m", "jns", *args], capture_output=True, text=True)

    listed = tmp_path / "list.yaml"
    listed.write_text("- 1\n- 2\n")
    result = jns("plan", str(listed))
    assert result.returncode == 2 and result.stderr.strip().endswith(
        "a config must be a mapping of sections (packings, modes, waves), got list '[1, 2]'"
    )
    partial = tmp_path / "partial.yaml"
    partial.write_text("packings: {N: [40], P_hat: [0.1], seeds: [1]}\n")
    result = jns("plan", str(partial))
    assert result.returncode == 2 and result.stderr.strip().endswith("config: 'modes' is a required property")


def test_long_channels_run_on_packings_as_wide_as_their_tiles():
    from jns.plan import long_packing_runs

    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    config["long_channels"] = {
        "N": [100, 400],
        "length": 1700,
        "P_hat": [0.02],
        "gamma_hat": [0.05],
        "seeds": [1],
    }
    config.pop("zero_damping", None)
    # a square of 100 disks at P_hat = 0.02 is about 11.6 d wide (the N = 100 packing of the default study: 11.66)
    assert long_packing_runs(config) == [
        {"N": 100, "P_hat": 0.02, "seed": 1, "aspect": 146},
        {"N": 400, "P_hat": 0.02, "seed": 1, "aspect": 73},
    ]
    long = [run for run in wave_runs(config) if run["aspect"] > 1]
    ratios, solvers, polarizations = (
        len(config["waves"][key]) for key in ("omega_over_omega_c", "solvers", "polarizations")
    )
    # only the drives where a channel (the shear one: the slower wave) fits in one copy of the
    # long packing: the lowest ratios (the longest waves) are left out
    assert 0 < len(long) < 2 * ratios * solvers * polarizations
    grid = config["waves"]["omega_over_omega_c"]
    for n, aspect in ((100, 146), (400, 73)):
        kept = {
            pol: sorted(r["ratio"] for r in long if r["N"] == n and r["polarization"] == pol)
            for pol in ("compression", "shear")
        }
        assert kept["compression"] == kept["shear"]
        first = kept["shear"][0]
        assert kept["shear"] == [r for r in grid if r >= first] and first > min(grid)
        length, shear = aspect * tile_side(n, 0.02), {"polarization": "shear", "P_hat": 0.02, "N": n}
        assert wave_channel(shear | {"ratio": first})[0] <= length
        assert wave_channel(shear | {"ratio": max(r for r in grid if r < first)})[0] > length
        assert wave_channel(shear | {"ratio": first, "polarization": "compression"})[0] > length
    assert {(run["N"], run["aspect"], run["gamma_hat"]) for run in long} == {
        (100, 146, 0.05),
        (400, 73, 0.05),
    }
    without = {
        row["stage"]: row
        for row in plan({key: value for key, value in config.items() if key != "long_channels"})
    }
    stages = {row["stage"]: row for row in plan(config)}
    assert stages["packing"]["jobs"] == without["packing"]["jobs"] + 2
    # the long packings (14600 and 29200 disks) cost more than all the others together
    assert stages["packing"]["core_hours"] > 2 * without["packing"]["core_hours"]


def test_lammps_subset_adds_time_domain_runs_on_the_first_seed_only():
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    config["waves"].update(
        solvers=["frequency"],
        lammps_subset={"P_hat": [0.1, 0.02], "gamma_hat": [0.1], "omega_over_omega_c": [0.5, 3.0]},
    )
    lammps = [run for run in wave_runs(config) if run["solver"] == "lammps"]
    assert len(lammps) == 2 * 2 * 1 * 2 * len(config["waves"]["N"])  # polarizations x P_hat x gamma x ratios
    assert {run["seed"] for run in lammps} == {config["waves"]["seeds"][0]}
    assert {(run["P_hat"], run["ratio"]) for run in lammps} == {
        (0.1, 0.5),
        (0.1, 3.0),
        (0.02, 0.5),
        (0.02, 3.0),
    }
    from jns.plan import wave_solvers

    assert wave_solvers(config) == ["lammps", "frequency"]
    del config["waves"]["lammps_subset"]
    assert wave_solvers(config) == ["frequency"]
    assert not any(run["solver"] == "lammps" for run in wave_runs(config))


def test_large_modes_run_at_their_own_pressures_and_dampings():
    from jns.plan import mode_runs

    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    config["modes"].update(
        N=[400], gamma_hat=[0.01], large={"N": [9000], "P_hat": [0.001, 0.1], "gamma_hat": [0.001]}
    )
    runs = mode_runs(config)
    large = [run for run in runs if run["N"] == 9000]
    assert len(runs) == len(config["packings"]["P_hat"]) + 2
    assert large == [
        {"N": 9000, "P_hat": p, "seed": config["modes"]["seeds"][0], "gamma_hat": 0.001} for p in (0.001, 0.1)
    ]
    stages = {row["stage"]: row["jobs"] for row in plan(config)}
    assert stages["modes"] == len(runs)


def test_file_names_follow_the_one_scheme_per_stage():
    """run_path fills the stage's wildcard pattern (the rules' own) with a run's values, numbers
    in their shortest form; a tile name parses back to (N, aspect)."""
    from jns.plan import parse_tile, run_path, scheme, tile_name

    wave = {"solver": "lammps", "polarization": "shear", "N": 100, "P_hat": 0.02, "seed": 1}
    wave.update(gamma_hat=0.05, ratio=1.0, aspect=146)
    assert run_path("wave", wave) == "results/waves/lammps/shear/N100_A146_P0.02_seed1_gamma0.05_w1.0.nc"
    assert run_path("packing", wave, "logs") == "logs/packings/N100_A146_P0.02_seed1.log"
    assert run_path("modes", {**wave, "aspect": 1}) == "results/modes/N100_P0.02_seed1_gamma0.05.nc"
    assert scheme("wave", "benchmarks", solver="lammps") == (
        "benchmarks/waves/lammps/{polarization}/{tile}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.tsv"
    )
    for n, aspect in ((40, 1), (100, 146)):
        assert parse_tile(tile_name(n, aspect)) == (n, aspect)


def test_the_papers_packings_config_validates_and_plans_without_the_network():
    """config/authors.yaml: the authors' seven tiles and their 35 long channels (copies of a
    100 d block, their waves only) at the default study's wave grid, frequency domain, pinned by
    commit and sha256; planned from the config alone (no file is read)."""
    from jns.config import load_config, validate_config
    from jns.plan import imported_files, imported_wave_runs, run_path

    config = validate_config(load_config(ROOT / "config" / "authors.yaml"))
    default = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    files = [f for f in imported_files(config) if f["N"] == 400]
    channels = [f for f in imported_files(config) if f["N"] == 80000]
    assert len(files) == 7 and len(channels) == 35 and len(imported_files(config)) == 42
    assert all(len(f["sha256"]) == 64 for f in files + channels)
    assert all(
        f["url"].startswith("https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca742")
        and f["url"].endswith(f"/in/{folder}/{f['label']}.mat")
        for folder, group in (("2d_tile_20by20/tiles", files), ("2d_tiled_2000by40", channels))
        for f in group
    )
    assert all(f["stages"] == ["waves"] and f["x_period"] == 100 and f["aspect"] > 30 for f in channels)
    assert sorted({f["seed"] for f in channels}) == [1, 2, 3, 4, 5]
    grid = ("polarizations", "gamma_hat", "omega_over_omega_c", "omega_hat_max", "tiles", "dt", "unwrap")
    assert all(config["waves"][key] == default["waves"][key] for key in grid)
    runs = [run for run in imported_wave_runs(config) if run["N"] == 400]
    assert {run["solver"] for run in runs} == {"frequency"}
    # the drives: ratio x P_hat^(1/2) of each file's declared P_hat, up to omega_hat_max
    top = [run for run in runs if run["P_hat"] == 0.217]
    assert max(run["ratio"] for run in top) == 3.0  # 5 x 0.466 = 2.33 > 2
    assert run_path("wave", top[0]) == (
        "results/waves/frequency/compression/imported/2D_N400_P0.1_Width20_Seed1_gamma0.001_w0.1.nc"
    )
    # the channels: only drives whose channel fits in one 100 d block, all above omega_c (none
    # on the five softest, P_hat about 1.8e-4)
    long = [run for run in imported_wave_runs(config) if run["label"] in {f["label"] for f in channels}]
    assert all(run["aspect"] > 30 and run["x_period"] == 100 and run["ratio"] >= 2 for run in long)
    assert len({run["label"] for run in long}) == 30 and min(run["P_hat"] for run in long) > 5e-4
    rows = {row["stage"]: row for row in plan(config)}
    assert rows["import"]["jobs"] == 42 and rows["wave (frequency, imported)"]["jobs"] == 7 + 30
    assert rows["modes (imported)"]["jobs"] == 7 and rows["wave (frequency)"]["jobs"] == 7 * 3
    assert 0 < rows["wave (frequency, imported)"]["core_hours"] < rows["wave (frequency)"]["core_hours"]
    result = subprocess.run(
        [sys.executable, "-m", "jns", "plan", str(ROOT / "config" / "authors.yaml")],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0 and "wave (frequency, imported)" in result.stdout, result.stderr


def test_imported_files_are_named_apart_and_refused_when_ambiguous():
    from jns.config import validate_config
    from jns.errors import JnsError
    from jns.plan import imported_mode_runs, imported_spectrum_runs, run_path

    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    one = {"label": "mine", "path": "data/mine.csv", "sha256": "a" * 64, "N": 401, "P_hat": 0.02}
    config["imported_packings"] = {"stages": ["modes", "spectra"], "files": [one]}
    validate_config(config)
    (modes, *_), (spectrum, *_) = imported_mode_runs(config), imported_spectrum_runs(config)
    assert run_path("packing", modes) == "results/packings/imported/mine.nc"
    assert run_path("modes", modes, "logs") == "logs/modes/imported/mine_gamma0.001.log"
    assert run_path("spectrum", spectrum) == "results/spectra/full/compression/imported/mine_gamma0.nc"
    assert modes["seed"] == -1 and modes["P_hat"] == 0.02
    stages = {row["stage"]: row["jobs"] for row in plan(config)}
    # one modes job (every gamma_hat), one spectrum job per gamma_hat and dashpot model (both
    # polarizations in one process)
    assert stages["modes (imported)"] == 1 and stages["spectrum (imported)"] == 3 * 2
    refused = {
        "label twice": ([one, {**one, "P_hat": 0.03}], "files.1: the label 'mine' is also file 0's"),
        "cell twice": (
            [one, {**one, "label": "other"}],
            "files.1: N 401, P_hat 0.02 and seed -1 are also file 0's: give the replicates distinct seeds",
        ),
        "url and path": ([{**one, "url": "https://example.org/mine.csv"}], "files.0: "),
        "no place": ([{k: v for k, v in one.items() if k != "path"}], "files.0: "),
        "bad url": ([{**one, "path": None} | {"url": "ftp://x/y"}], "files.0"),
        "bad label": ([{**one, "label": "../up"}], "files.0.label: '../up' does not match"),
        "bad sha256": ([{**one, "sha256": "abc"}], "files.0.sha256: 'abc' does not match"),
        "P_hat": ([{**one, "P_hat": 0.9}], "files.0.P_hat: 0.9 is greater than the maximum of 0.5"),
    }
    for name, (files, message) in refused.items():
        files = [{k: v for k, v in f.items() if v is not None} for f in files]
        bad = {**config, "imported_packings": {"stages": ["modes"], "files": files}}
        try:
            validate_config(bad)
        except JnsError as err:
            assert str(err).startswith("imported_packings.") and message in str(err), (name, err)
        else:
            raise AssertionError(f"{name}: accepted")
    no_spectra = {key: value for key, value in config.items() if key != "spectra"}
    try:
        validate_config(no_spectra)
    except JnsError as err:
        assert (
            str(err)
            == "imported_packings.stages: spectra needs the spectra section (its gamma_hat, k_max, ...)"
        )
    else:
        raise AssertionError("spectra without their section: accepted")
    # a run's request checked as the command would: so soft a packing that no node holds its channel
    config["imported_packings"] = {"stages": ["waves"], "files": [{**one, "P_hat": 1e-9}]}
    try:
        validate_config(config)
    except JnsError as err:
        assert str(err).startswith("imported_packings (run solver frequency") and "label mine" in str(err)
    else:
        raise AssertionError("a drive above the band: accepted")


def test_an_imported_long_packing_runs_as_the_untiled_route_within_one_copy_of_its_block():
    """A long imported file (80000 disks, aspect 36, copies of a 100 d block): its waves only, as
    the untiled route's, N per square of its width, the drives whose channel fits in one block;
    without x_period, in its whole box (more drives); a block without a long box is refused."""
    from jns.config import validate_config
    from jns.errors import JnsError
    from jns.plan import fits_untiled, imported_mode_runs, imported_wave_runs

    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    channel = {"label": "channel", "path": "c.mat", "sha256": "a" * 64, "N": 80000, "P_hat": 0.02, "seed": 1}
    channel |= {"aspect": 36.2, "x_period": 100.0, "stages": ["waves"]}
    tile = {"label": "tile", "path": "t.mat", "sha256": "b" * 64, "N": 400, "P_hat": 0.02, "seed": 1}
    config["imported_packings"] = {"stages": ["modes", "waves"], "files": [channel, tile]}
    validate_config(config)
    assert {run["label"] for run in imported_mode_runs(config)} == {"tile"}
    runs = imported_wave_runs(config)
    long = [run for run in runs if run["label"] == "channel"]
    assert long and all(run["N"] == 80000 / 36.2 and run["aspect"] == 36.2 for run in long)
    width = tile_side(long[0]["N"], 0.02)
    assert 50 < width < 60 and all(fits_untiled(run) for run in long)
    assert all(
        min(wave_channel({**run, "polarization": p})[0] for p in ("compression", "shear")) <= 100
        for run in long
    )
    tiles = [run for run in runs if run["label"] == "tile"]
    assert len(tiles) > len(long) and all(run["aspect"] == 1 and run["N"] == 400 for run in tiles)
    whole = {**channel}
    del whole["x_period"]
    config["imported_packings"]["files"] = [whole, tile]
    assert len([run for run in imported_wave_runs(config) if run["label"] == "channel"]) > len(long)
    for bad, message in (
        ({**channel, "aspect": 0.7}, "files.0.x_period: a repeat length is for a long packing"),
        ({**channel, "stages": ["spectra"]}, "files.0.stages: spectra is not among imported_packings.stages"),
    ):
        config["imported_packings"]["files"] = [bad, tile]
        try:
            validate_config(config)
        except JnsError as err:
            assert str(err).startswith("imported_packings.") and message in str(err), err
        else:
            raise AssertionError(f"{bad}: accepted")


def test_a_3d_spectrum_job_is_planned_on_its_cube_with_the_3d_factorisation():
    """A spectrum run with ``dim`` 3: its k counted in the cubic tile (jns.plan.tile_box: the
    generator's box to 1.1% at N = 60 to 128, P_hat 0.1 to 0.001; within 2% here), its cost the
    3D model's (jns.plan.spectrum_cost), far above a square tile's of as many disks at N = 2000."""
    from jns.packings.generator import generate_packing
    from jns.plan import spectrum_run_cost, tile_box

    packing = generate_packing(60, 0.1, 1, dim=3)
    assert np.allclose(tile_box(60, 0.1, 3), packing.box, rtol=0.02)
    config = {"spectra": {"k_max": 2.5, "polarizations": ["compression", "shear", 2]}}
    flat, spheres = (spectrum_run_cost({"N": 2000, "P_hat": 0.01, "dim": dim}, config) for dim in (2, 3))
    assert spheres[0] > 10 * flat[0] and spheres[1] > 2 * flat[1]


def test_a_wave_runs_cube_cell_is_its_planned_identity():
    """The waves cube's cell of a run is the run as planned, never read back from its file: the
    config's ratio as given (1/3: more digits than omega_hat / omega_c would keep), an imported
    long packing's N per square of its width; every run's file names one planned run, and the
    cube's parts are the cells' (solver, channel, N)."""
    from jns.plan import planned_waves, run_path, wave_cell, wave_cube_parts

    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    config["waves"]["omega_over_omega_c"] = [1 / 3, 1.0, 10.0]
    channel = {"label": "channel", "path": "c.mat", "sha256": "a" * 64, "N": 80000, "P_hat": 0.02}
    channel |= {"aspect": 36.2, "x_period": 100.0}
    config["imported_packings"] = {"stages": ["waves"], "files": [channel]}
    planned = planned_waves(config)
    assert all(run_path("wave", run) == path for path, run in planned.items())
    cells = {path: wave_cell(run) for path, run in planned.items()}
    assert {cell["omega_over_omega_c"] for cell in cells.values()} >= {1 / 3, 1.0}
    imported = [cell for path, cell in cells.items() if "/imported/" in path]
    assert imported and all(c["channel"] == "long" and c["N"] == 2210 and c["seed"] == -1 for c in imported)
    generated = [cells[run_path("wave", run)] for run in wave_runs(config)]
    routes = sorted({(c["solver"], c["channel"], c["N"]) for c in generated})
    assert wave_cube_parts(config) == [dict(zip(("solver", "channel", "N"), route)) for route in routes]
