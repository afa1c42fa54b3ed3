"""The workflow's choices (jns.workflow_select): its jobs' names and files, the figures' runs, the
imported packings' options, on small configs with their exact expected selections."""

import copy
import math
import re

import pytest

from jns import workflow_select as select
from jns.analysis.scaling import nearest_on_log_scale as nearest
from jns.config import validate_config
from jns.errors import JnsError
from jns.plan import picture_runs, run_path, wave_runs

BASE = {
    "packings": {"N": [40], "P_hat": [0.1, 0.01], "seeds": [1, 2]},
    "modes": {
        "N": [40, 60],
        "seeds": [1],
        "gamma_hat": [0.01, 0.2],
        "omega_max": 0.6,
        "springs": "unstressed",
    },
    "waves": {
        "N": [40],
        "P_hat": [0.1, 0.01],
        "seeds": [1, 2],
        "polarizations": ["compression", "shear"],
        "gamma_hat": [0.03, 0.2],
        "omega_over_omega_c": [0.5, 0.9, 1.0, 1.2, 3.0],
        "tiles": "auto",
        "springs": "unstressed",
        "dt": 0.05,
        "unwrap": "slabs",
        "solvers": ["frequency"],
    },
}
LABEL = "2D_N400_P0.001_Width20_Seed1"
TILE = {
    "label": LABEL,
    "url": f"https://example.org/tiles/{LABEL}.mat",
    "sha256": "a" * 64,
    "N": 400,
    "P_hat": 0.00121,
    "seed": 1,
}


def study(**changes) -> dict:
    """BASE with ``changes`` (section: its new keys, or None to drop it), validated."""
    config = copy.deepcopy(BASE)
    for section, keys in changes.items():
        if keys is None:
            config.pop(section, None)
        else:
            config[section] = {**config.get(section, {}), **keys}
    return validate_config(config)


def wave_path(solver, polarization, ratio, N=40, P_hat=0.01, seed=1, gamma_hat=0.2):
    return f"results/waves/{solver}/{polarization}/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.nc"


def paths(runs: dict) -> dict:
    return {pol: [run_path("wave", run) for run in chosen] for pol, chosen in runs.items()}


def test_nearest_is_on_a_log_scale_first_of_a_tie_and_never_zero():
    assert nearest([0.1, 0.01], 0.02) == 0.01  # a factor 2 below, not 5 above
    assert nearest([0.01, 0.04], 0.02) == 0.01  # a factor 2 either side: the first
    assert nearest([0.04, 0.01], 0.02) == 0.04
    assert nearest([0, 0.001], 0.1) == 0.001  # gamma_hat = 0 is infinitely far
    assert nearest([0], 0.1) == 0 and isinstance(nearest([1, 3], 2), int)  # the value as given
    assert math.isnan(nearest([], 0.1))


def test_the_figures_take_the_values_nearest_the_papers_and_the_waves_first_n_and_seed():
    assert select.figure_choice(study()) == select.FigureChoice(
        solver="frequency", particle_solver="frequency", fit="paper", P_hat=0.01, gamma_hat=0.2, N=40, seed=1
    )
    # a damping grid from 0: the figures' damping is the nearest on a log scale, never 0
    assert select.figure_choice(study(waves={"gamma_hat": [0, 0.03]})).gamma_hat == 0.03
    lammps = study(waves={"solvers": ["lammps"], "fit": "coherent"})
    assert select.figure_choice(lammps) == select.FigureChoice(
        solver="lammps", particle_solver="lammps", fit="coherent", P_hat=0.01, gamma_hat=0.2, N=40, seed=1
    )
    assert not select.compares_solvers(study()) and not select.compares_solvers(lammps)
    assert select.compares_solvers(study(waves={"solvers": ["lammps", "frequency"]}))


def test_particle_runs_are_the_ratios_nearest_omega_c_on_either_side():
    chosen = paths(select.particle_runs(study()))
    assert chosen == {
        pol: [wave_path("frequency", pol, 0.9), wave_path("frequency", pol, 1.2)]
        for pol in ("compression", "shear")
    }


def test_particle_runs_with_one_pressure_or_one_side_of_omega_c():
    one_side = study(packings={"P_hat": [0.1]}, waves={"P_hat": [0.1], "omega_over_omega_c": [0.5, 0.9]})
    assert paths(select.particle_runs(one_side))["shear"] == [wave_path("frequency", "shear", 0.9, P_hat=0.1)]
    at_omega_c = study(waves={"omega_over_omega_c": [1.0], "polarizations": ["shear"]})
    assert select.particle_runs(at_omega_c) == {"shear": []}  # omega_c itself is neither side


def test_particle_runs_are_lammps_runs_where_lammps_runs_and_none_off_its_subset():
    subset = {"P_hat": [0.01], "gamma_hat": [0.2], "omega_over_omega_c": [0.5, 2.0]}
    config = study(waves={"lammps_subset": subset})
    assert select.figure_choice(config).solver == "frequency"  # the curves: the whole grid
    assert select.compares_solvers(config)
    assert paths(select.particle_runs(config))["compression"] == [
        wave_path("lammps", "compression", 0.5),
        wave_path("lammps", "compression", 2.0),
    ]
    # a subset without the figures' P_hat: no particle runs (the script draws an empty figure)
    elsewhere = study(waves={"lammps_subset": {**subset, "P_hat": [0.1]}})
    assert select.particle_runs(elsewhere) == {"compression": [], "shear": []}


def test_particle_runs_are_on_the_figures_tile_size_and_never_a_long_channel():
    tile_sizes = {"N": [20, 40], "P_hat": 0.01, "gamma_hat": 0.2, "seeds": [1, 3]}
    long_channels = {"N": [40], "length": 220, "P_hat": [0.01], "gamma_hat": [0.2], "seeds": [1]}
    config = study(tile_sizes=tile_sizes, long_channels=long_channels)
    waves = wave_runs(config)
    cell = [w for w in waves if (w["P_hat"], w["gamma_hat"], w["seed"]) == (0.01, 0.2, 1)]
    assert {(w["N"], w["aspect"] > 1) for w in cell} == {(20, False), (40, False), (40, True)}
    assert paths(select.particle_runs(config, waves)) == paths(select.particle_runs(study()))
    assert select.tile_size_choice(config) == (0.01, 0.2)
    assert select.tile_size_choice(study(tile_sizes={**tile_sizes, "P_hat": 0.1, "gamma_hat": 0.03})) == (
        0.1,
        0.03,
    )


def test_mode_figures_and_spectrum_maps_take_the_extreme_pressures_or_the_one():
    assert select.mode_figure_choice(study()) == {
        "gamma_hat": 0.01,
        "pressures": [0.1, 0.01],
        "N": 40,
        "seed": 1,
    }
    one = study(packings={"P_hat": [0.01]}, waves={"P_hat": [0.01]})
    assert select.mode_figure_choice(one)["pressures"] == [0.01, 0.01]
    spectra = {
        "N": [40],
        "seeds": [1],
        "gamma_hat": [0.1, 0],
        "polarizations": ["shear", "compression"],
        "k_max": 2.5,
        "dashpots": ["normal", "full"],
    }
    maps = [run_path("spectrum", run) for run in select.spectrum_map_runs(study(spectra=spectra))]
    assert maps == [
        "results/spectra/normal/shear/N40_P0.1_seed1_gamma0.nc",
        "results/spectra/normal/shear/N40_P0.01_seed1_gamma0.nc",
    ]
    maps = select.spectrum_map_runs(study(spectra={**spectra, "P_hat": [0.01]}))
    assert [run["P_hat"] for run in maps] == [0.01]
    assert select.spectrum_map_runs(study()) == []


def test_mode_jobs_one_per_packing_an_n_outside_the_packings_included():
    config = study(modes={"large": {"N": [100], "P_hat": [0.01], "gamma_hat": [0.001]}})
    jobs = {job["rule"]: job for job in select.mode_jobs(config)}
    assert list(jobs) == [
        "modes_of_N40_P0p1_seed1",
        "modes_of_N40_P0p01_seed1",
        "modes_of_N60_P0p1_seed1",
        "modes_of_N60_P0p01_seed1",
        "modes_of_N100_P0p01_seed1",
    ]
    job = jobs["modes_of_N60_P0p1_seed1"]  # N = 60 is no packings.N: its packing is made for it
    assert job["name"] == "N60_P0.1_seed1" and job["packing"] == "results/packings/N60_P0.1_seed1.nc"
    assert job["outputs"] == [
        "results/modes/N60_P0.1_seed1_gamma0.01.nc",
        "results/modes/N60_P0.1_seed1_gamma0.2.nc",
    ]
    assert job["gamma_hat"] == "0.01 0.2" and jobs["modes_of_N100_P0p01_seed1"]["gamma_hat"] == "0.001"


def test_sweep_jobs_one_per_packing_in_the_frequency_domain_per_damping_in_lammps():
    subset = {"P_hat": [0.01], "gamma_hat": [0.03, 0.2], "omega_over_omega_c": [0.5]}
    jobs = {job["rule"]: job for job in select.sweep_jobs(study(waves={"lammps_subset": subset}))}
    assert list(jobs) == [
        "wave_frequency_N40_P0p1_seed1",
        "wave_frequency_N40_P0p1_seed2",
        "wave_frequency_N40_P0p01_seed1",
        "wave_frequency_N40_P0p01_seed2",
        "wave_lammps_N40_P0p01_seed1_gamma0p03",
        "wave_lammps_N40_P0p01_seed1_gamma0p2",
    ]
    sweep = jobs["wave_frequency_N40_P0p01_seed1"]
    ratios = [0.5, 0.9, 1.0, 1.2, 3.0]
    assert sweep["name"] == "frequency/N40_P0.01_seed1"
    assert sweep["packing"] == "results/packings/N40_P0.01_seed1.nc"
    # each (gamma_hat, ratio) pair, both polarizations, in the order of the --gamma-hat and
    # --omega-hat lists (omega_hat = ratio P_hat^(1/2))
    assert sweep["outputs"] == [
        wave_path("frequency", pol, r, gamma_hat=g)
        for g in (0.03, 0.2)
        for r in ratios
        for pol in ("compression", "shear")
    ]
    assert sweep["gamma_hat"].split() == ["0.03"] * 5 + ["0.2"] * 5
    assert [float(w) for w in sweep["omega_hat"].split()] == pytest.approx(
        [r * 0.1 for r in ratios] * 2, rel=1e-15
    )
    lammps = jobs["wave_lammps_N40_P0p01_seed1_gamma0p2"]
    assert lammps["name"] == "lammps/N40_P0.01_seed1_gamma0.2" and lammps["gamma_hat"] == "0.2"
    assert lammps["outputs"] == [wave_path("lammps", pol, 0.5) for pol in ("compression", "shear")]
    # the longest first (priority 9 at the longest): LAMMPS', then the softer packings' sweeps
    priority = {rule: job["priority"] for rule, job in jobs.items()}
    longest = max(jobs, key=lambda rule: jobs[rule]["estimate"])
    assert longest.startswith("wave_lammps") and max(priority.values()) == 9 == priority[longest]
    priority = {job["rule"]: job["priority"] for job in select.sweep_jobs(study())}
    assert priority["wave_frequency_N40_P0p01_seed1"] == 9 > priority["wave_frequency_N40_P0p1_seed1"] >= 0


def test_a_long_packings_jobs_and_tiles_are_named_by_its_shape():
    assert select.packing_shape("N40") == (40, 1) and select.packing_shape("N40_A30") == (1200, 30)
    long = {"solver": "frequency", "N": 40, "P_hat": 0.1, "seed": 1, "aspect": 30}
    assert select.job_name(long) == "N40_A30_P0.1_seed1"
    assert select.rule_name("wave_frequency", select.job_name({**long, "P_hat": 1e-05})) == (
        "wave_frequency_N40_A30_P1em05_seed1"
    )


def test_imported_packings_jobs_sources_and_options():
    config = study(imported_packings={"stages": ["modes", "waves"], "files": [TILE]})
    (job,) = [job for job in select.mode_jobs(config) if job["name"].startswith("imported/")]
    assert job["rule"] == "modes_of_imported_2D_N400_P0p001_Width20_Seed1"
    assert job["name"] == f"imported/{LABEL}" and job["packing"] == f"results/packings/imported/{LABEL}.nc"
    assert job["outputs"] == [f"results/modes/imported/{LABEL}_gamma{g}.nc" for g in (0.01, 0.2)]
    (sweep,) = [job for job in select.sweep_jobs(config) if job["name"].startswith("frequency/imported/")]
    assert sweep["rule"] == "wave_frequency_imported_2D_N400_P0p001_Width20_Seed1"
    assert sweep["outputs"][0] == f"results/waves/frequency/compression/imported/{LABEL}_gamma0.03_w0.5.nc"
    assert select.imported_cubes(config) == {
        "modes": "results/cubes/imported/modes.nc",
        "waves": "results/cubes/imported/waves.nc",
    }
    assert select.imported_cubes(study()) == {}
    assert select.imported_source(TILE) == f"results/packings/imported/sources/{LABEL}/{LABEL}.mat"
    assert select.imported_source({**TILE, "path": "data/tile 1.mat"}) == "data/tile 1.mat"
    assert select.import_options(TILE) == f"--sha256 {'a' * 64} --n 400 --p-hat 0.00121 --seed 1"
    long = {k: v for k, v in TILE.items() if k != "seed"} | {
        "format": "matlab",
        "aspect": 36.2,
        "x_period": 100.0,
    }
    assert (
        select.import_options(long)
        == f"--sha256 {'a' * 64} --n 400 --p-hat 0.00121 --format matlab --aspect 36.2 --x-period 100.0"
    )


def test_the_label_wildcard_matches_the_labels_alone():
    pattern = select.imported_label_pattern(["a.b", "c-1"])
    assert re.fullmatch(pattern, "a.b") and re.fullmatch(pattern, "c-1")
    assert not re.fullmatch(pattern, "axb") and not re.fullmatch(pattern, "a")
    assert not re.fullmatch(select.imported_label_pattern([]), "")


def test_labels_that_give_their_jobs_one_name_are_refused():
    other = {**TILE, "label": "2D_N400_P0p001_Width20_Seed1", "seed": 2}
    with pytest.raises(JnsError) as refused:
        study(imported_packings={"stages": ["modes"], "files": [TILE, other]})
    assert str(refused.value) == (
        "imported_packings.files.1: the label '2D_N400_P0p001_Width20_Seed1' and file 0's "
        "'2D_N400_P0.001_Width20_Seed1' give their jobs one name (imported_2D_N400_P0p001_Width20_Seed1)"
    )


def test_a_jobs_wildcards_are_its_run():
    imported = {LABEL: TILE}
    assert select.wildcard_run({"tile": "N40_A30", "P_hat": "0.1", "seed": "1"}, {}) == {
        "N": 40,
        "aspect": 30,
        "P_hat": 0.1,
    }
    assert select.wildcard_run({"N": "60", "P_hat": "1e-05", "gamma_hat": "0.2"}, {}) == {
        "N": 60,
        "aspect": 1,
        "P_hat": 1e-05,
    }
    assert select.wildcard_run({"label": LABEL, "gamma_hat": "0.01"}, imported) == {
        "N": 400,
        "aspect": 1,
        "P_hat": 0.00121,
    }


def study_3d(**changes) -> dict:
    """BASE as a 3D study (spheres, the second shear too), with ``changes`` (:func:`study`)."""
    three = {
        "packings": {"dim": 3},
        "waves": {"polarizations": ["compression", "shear", 2], "P_hat": [0.1], "seeds": [1]},
    }
    return study(
        **{section: {**three.get(section, {}), **changes.get(section, {})} for section in three | changes}
    )


def test_a_3d_study_makes_spheres_below_results_3d_and_runs_both_shears_apart():
    config = study_3d()
    (sweep,) = select.sweep_jobs(config)
    assert sweep["packing"] == "results/3d/packings/N40_P0.1_seed1.nc"
    ratios, polarizations = [0.5, 0.9, 1.0, 1.2, 3.0], ("compression", "shear", "2")
    # each drive's three polarizations, the second shear (axis 2) in a folder of its own
    assert sweep["outputs"] == [
        f"results/3d/waves/frequency/{pol}/N40_P0.1_seed1_gamma{g}_w{r}.nc"
        for g in (0.03, 0.2)
        for r in ratios
        for pol in polarizations
    ]
    assert select.packing_options("N40", 3) == "--n 40 --aspect 1 --dim 3"
    assert select.packing_options("N40") == "--n 40 --aspect 1"  # a 2D study's command as before
    jobs = select.mode_jobs(config)
    assert [job["packing"] for job in jobs[:2]] == [
        "results/3d/packings/N40_P0.1_seed1.nc",
        "results/3d/packings/N40_P0.01_seed1.nc",
    ]
    assert jobs[0]["outputs"][0] == "results/3d/modes/N40_P0.1_seed1_gamma0.01.nc"
    assert select.wildcard_run({"tile": "N40", "P_hat": "0.1", "seed": "1"}, {}, 3) == {
        "N": 40,
        "aspect": 1,
        "P_hat": 0.1,
        "dim": 3,
    }
    # Figs. 3(a) and 4 as in 2D, without the disk pictures of Fig. 3(b-e)
    assert select.mode_figure_choice(config) == select.mode_figure_choice(study())
    assert picture_runs(config) == [] and len(picture_runs(study())) == 2


def test_a_2d_and_a_3d_study_share_no_file():
    flat, solid = study(), study_3d(waves={"P_hat": [0.1, 0.01], "seeds": [1, 2]})
    paths = {}
    for name, config in (("2d", flat), ("3d", solid)):
        jobs = select.mode_jobs(config) + select.sweep_jobs(config)
        paths[name] = {path for job in jobs for path in [job["packing"], *job["outputs"]]}
    assert paths["2d"] and paths["3d"] and not paths["2d"] & paths["3d"]
    assert all(path.startswith("results/3d/") for path in paths["3d"])


def test_a_3d_untiled_route_is_long_boxes_as_wide_as_a_cube_of_n_spheres():
    """long_channels in 3D: N x aspect spheres in a box aspect cube sides long (aspect: the
    length over the side of the N-sphere cube, rounded up), below results/3d."""
    from jns.plan import long_packing_runs, packing_path, tile_side

    config = study_3d(
        long_channels={"N": [40], "length": 30, "P_hat": [0.1], "gamma_hat": [0.1], "seeds": [1]}
    )
    (run,) = long_packing_runs(config)
    assert run["dim"] == 3 and run["aspect"] == math.ceil(30 / tile_side(40, 0.1, 3)) > 1
    assert packing_path(**run) == f"results/3d/packings/N40_A{run['aspect']}_P0.1_seed1.nc"
    assert (
        select.packing_options(f"N40_A{run['aspect']}", 3)
        == f"--n {40 * run['aspect']} --aspect {run['aspect']} --dim 3"
    )


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"packings": {"dim": 4}}, "packings.dim: 4 is not one of [2, 3]"),
        ({"packings": {"dim": 3.0}}, "packings.dim: 3.0 is not of type 'integer'"),
        (
            {"waves": {"polarizations": ["shear", 2]}},
            "waves.polarizations: 2 (the second shear) is an axis of 3D",
        ),
        ({"waves": {"polarizations": ["shear", 3]}}, "waves.polarizations.1: 3 is not one of"),
        ({"packings": {"dim": 3, "N": [24]}}, "N must be an even integer from 26 to 1e+06 in 3D, got 24"),
    ],
)
def test_the_dimension_key_is_validated_in_one_line(changes, message):
    with pytest.raises(JnsError, match=re.escape(message)):
        study(**changes)
