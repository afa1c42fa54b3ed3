"""Reduction of wave runs into the waves cube, its quality filters and the solver comparison."""

import numpy as np
import pytest
import xarray as xr
from conftest import waves_cube_of

from jns.analysis.cubes import join_waves, split_waves
from jns.analysis.solvers import compare_solvers
from jns.errors import JnsError, SharedCell
from jns.io.reduction import reduce_runs
from jns.waves.quality import bragg_index

# the cell of run()'s defaults in a waves cube, but for its channel and frequency
CELL = {"polarization": "compression", "solver": "lammps", "N": 100, "seed": 1, "P_hat": 0.1}
CELL |= {"gamma_hat": 0.1, "fit": "paper"}


def run(
    solver="lammps", polarization="compression", P_hat=0.1, omega_hat=0.1, alpha_hat=0.01, k_hat=0.1, **extra
):
    attrs = {
        "polarization": polarization,
        "solver": solver,
        "N": 100,
        "N_tile": 96,
        "packing_seed": 1,
        "P_hat_target": P_hat,
        "P_hat": P_hat * 1.001,
        "gamma_hat": 0.1,
        "omega_hat": omega_hat,
        "alpha_hat": alpha_hat,
        "k_hat": k_hat,
        "c_hat": omega_hat / k_hat,
        "r2_amplitude": 0.99,
        "r2_phase": 0.999,
        "transverse_ratio": 0.05,
        "n_fit": 500,
        "tiles": 40,
        "omega_over_omega_c": ratio(omega_hat, P_hat),  # the run's planned ratio
    }
    return {**attrs, **extra}


def ratio(omega_hat, p_hat):
    return omega_hat / p_hat**0.5


def test_waves_cube_fills_the_grid_and_records_why_runs_are_filtered():
    runs = [
        run(),
        run(omega_hat=0.2, k_hat=-0.1),
        run(P_hat=0.02, omega_hat=0.05, n_fit=2),
        run(polarization="shear", arrival="step limit"),
    ]
    cube = waves_cube_of(runs)
    assert dict(cube.sizes) == {
        "polarization": 2,
        "solver": 1,
        "channel": 1,
        "N": 1,
        "seed": 1,
        "P_hat": 2,
        "gamma_hat": 1,
        "omega_over_omega_c": 3,
        "fit": 3,
    }
    cell = dict(solver="lammps", channel="tiled", N=100, seed=1, gamma_hat=0.1, fit="paper")
    kept = cube.sel(polarization="compression", P_hat=0.1, omega_over_omega_c=ratio(0.1, 0.1), **cell)
    assert kept.alpha_hat == 0.01 and kept.filtered == "" and kept.P_hat_measured == pytest.approx(0.1001)
    negative = cube.sel(polarization="compression", P_hat=0.1, omega_over_omega_c=ratio(0.2, 0.1), **cell)
    assert np.isnan(negative.k_hat) and negative.filtered == "k_hat <= 0" and negative.r2_phase == 0.999
    assert (
        cube.sel(
            polarization="compression", P_hat=0.02, omega_over_omega_c=ratio(0.05, 0.02), **cell
        ).filtered
        == "fit failed"
    )
    assert (
        cube.sel(polarization="shear", P_hat=0.1, omega_over_omega_c=ratio(0.1, 0.1), **cell).filtered
        == "step limit"
    )
    missing = cube.sel(polarization="shear", P_hat=0.02, omega_over_omega_c=ratio(0.05, 0.02), **cell)
    assert missing.filtered == "not run" and np.isnan(missing.r2_phase)
    # runs without slab fields (older files) have no coherent or diffuse measurement
    assert (
        cube.sel(
            polarization="compression",
            P_hat=0.1,
            omega_over_omega_c=ratio(0.1, 0.1),
            **{**cell, "fit": "coherent"},
        ).filtered
        == "not measured"
    )
    assert float(kept.omega_hat) == pytest.approx(
        0.1, rel=1e-9
    )  # a coordinate on (P_hat, omega_over_omega_c)
    for name, variable in cube.variables.items():
        assert {"long_name", "units"} <= set(variable.attrs), name


def test_two_runs_in_one_cell_are_refused():
    with pytest.raises(ValueError, match="share the cube cell"):
        waves_cube_of([run(), run(alpha_hat=0.02)])


def test_two_files_in_one_cell_are_one_line_naming_both(tmp_path):
    paths = [tmp_path / name for name in ("a.nc", "b.nc", "c.nc")]
    for path, attrs in zip(paths, [run(), run(omega_hat=0.2), run(alpha_hat=0.02)]):
        xr.Dataset(attrs=attrs).to_netcdf(path)
    with pytest.raises(JnsError) as refused:
        reduce_runs(paths, waves_cube_of, extract=lambda ds: dict(ds.attrs))
    message = str(refused.value)
    assert message.startswith(f"{paths[0]} and {paths[2]}: two wave runs share the cube cell")
    assert "\n" not in message


def attributes(dataset):
    return dict(dataset.attrs)


def test_files_read_by_two_processes_give_the_cube_of_one_and_name_a_damaged_one(tmp_path):
    paths = [tmp_path / f"{k}.nc" for k in range(6)]
    for k, path in enumerate(paths):
        xr.Dataset(attrs=run(omega_hat=0.1 * (k + 1))).to_netcdf(path)
    alone = reduce_runs(paths, waves_cube_of, extract=attributes)
    xr.testing.assert_identical(reduce_runs(paths, waves_cube_of, extract=attributes, workers=2), alone)
    paths[3].write_bytes(paths[3].read_bytes()[:100])
    with pytest.raises(JnsError) as refused:
        reduce_runs(paths, waves_cube_of, extract=attributes, workers=2)
    assert str(refused.value).startswith(f"damaged file {paths[3]} (unreadable: ")
    assert "\n" not in str(refused.value)


def test_solver_comparison_judges_only_the_coherent_regime():
    omega_c = 0.1**0.5
    runs = [
        run("lammps"),
        run("frequency", alpha_hat=0.0101),  # coherent, 1% apart: agree
        run("lammps", omega_hat=0.2),
        run("frequency", omega_hat=0.2, k_hat=0.104),  # coherent, 4%: DISAGREE
        run("lammps", omega_hat=2 * omega_c),
        run("frequency", omega_hat=2 * omega_c, alpha_hat=0.02),  # above omega_c
        run("lammps", omega_hat=0.05, r2_amplitude=0.5),
        run("frequency", omega_hat=0.05),  # poor fit
        run("lammps", omega_hat=0.07),
    ]  # one solver only: no row
    table = compare_solvers(waves_cube_of(runs))
    assert table.omega_hat.to_numpy() == pytest.approx([0.05, 0.1, 0.2, 2 * omega_c], rel=1e-9)
    table = table.set_index(np.round(table.omega_hat, 9))
    assert table.verdict.to_dict() == {
        0.05: "reported",
        0.1: "agree",
        0.2: "DISAGREE",
        round(2 * omega_c, 9): "reported",
    }
    assert table.loc[0.1, "alpha_hat_rel_diff"] == pytest.approx(0.01)
    assert table.loc[0.2, "c_hat_rel_diff"] == pytest.approx(1 / 1.04 - 1)
    assert table.loc[round(2 * omega_c, 9), "regime"] == "scattering or poor fit"


def test_the_cube_keeps_each_runs_bragg_index_and_flags_it():
    """The Bragg index is the run's own (k_hat L / pi, recorded by jns wave); the cube flags it
    near a whole number m >= 1, and a run without one (no period along x) not at all."""
    tile = 23.0
    indices = [1.05, 1.5, 0.05, np.nan]  # near m = 1, between 1 and 2, far below the first, none
    runs = [
        run(omega_hat=0.1 * (j + 1), k_hat=np.pi / tile * index, tile_length=tile, bragg_index=index)
        for j, index in enumerate(indices)
    ]
    cube = waves_cube_of(runs).sel(channel="tiled", **CELL)
    assert cube.bragg_index.values.tolist() == pytest.approx(indices, nan_ok=True)
    assert cube.near_bragg.values[:3].tolist() == [1, 0, 0] and np.isnan(cube.near_bragg.values[3])


def test_long_channels_get_their_own_layout_and_no_bragg_index():
    """A run on one long packing (aspect 146, N = 14600 disks generated) sits in channel 'long'
    at the N of its width's square tile, beside the tiled run of that N; one tile has no period."""
    runs = [
        run(tile_length=11.6, bragg_index=bragg_index(0.1, 11.6, 40)),
        run(N=14600, aspect=146.0, tiles=1, tile_length=1700.0, channel_length=1500.0, bragg_index=np.nan),
    ]
    cube = waves_cube_of(runs)
    assert cube.channel.values.tolist() == ["long", "tiled"] and cube.N.values.tolist() == [100]
    cell = CELL | {"omega_over_omega_c": ratio(0.1, 0.1)}
    long, tiled = cube.sel(channel="long", **cell), cube.sel(channel="tiled", **cell)
    assert long.aspect == 146 and long.channel_length == 1500 and np.isnan(long.near_bragg)
    assert tiled.aspect == 1 and tiled.channel_length == pytest.approx(40 * 11.6)
    assert tiled.bragg_index == pytest.approx(0.1 * 11.6 / np.pi) and tiled.near_bragg == 0


def test_a_fit_past_the_first_copy_of_a_long_packing_is_filtered_as_tiled():
    """A long packing (1700 d) tiled 3 times to make a long channel: fits ending inside its first
    copy measure the untiled packing and stay; those reaching past it measure a tiling of period
    1700 d and are filtered, by method; on a tiled channel the same ends are no reason."""
    long = {"aspect": 146.0, "N": 14600, "tiles": 3, "tile_length": 1700.0}
    runs = [
        run(omega_hat=0.1, fit_end=1650.0, **long),
        run(omega_hat=0.2, fit_end=1750.0, **long),
        run(omega_hat=0.3, fit_end=1750.0, **(long | {"tiles": 1})),  # cut: one copy, shorter
        run(omega_hat=0.4, fit_end=1750.0, tile_length=11.6),
    ]
    cube = waves_cube_of(runs)
    long_cell = CELL | {"channel": "long", "N": 100}
    filtered = cube.filtered.sel(long_cell)
    assert filtered.sel(omega_over_omega_c=ratio(0.1, 0.1)) == ""
    assert filtered.sel(omega_over_omega_c=ratio(0.2, 0.1)) == "past one copy"
    assert np.isnan(cube.alpha_hat.sel(long_cell).sel(omega_over_omega_c=ratio(0.2, 0.1)))
    assert filtered.sel(omega_over_omega_c=ratio(0.3, 0.1)) == ""
    tiled_cell = CELL | {"channel": "tiled", "omega_over_omega_c": ratio(0.4, 0.1)}
    assert cube.filtered.sel(tiled_cell) == ""


def test_an_imported_tile_higher_than_wide_keeps_its_n_and_no_cube_mixes_origins(tmp_path):
    """The authors' tiles are 20 d by 27.8 d: aspect 0.72, a tile of its own N, not a long
    packing; a cube of generated and imported runs is refused, naming one of each."""
    imported = run(aspect=20 / 27.8, N=400, packing_origin="imported", packing_seed=-1)
    cube = waves_cube_of([imported])
    assert cube.channel.values.tolist() == ["tiled"] and cube.N.values.tolist() == [400]
    assert cube.seed.values.tolist() == [-1]
    paths = [tmp_path / name for name in ("jns.nc", "mine.nc")]
    for path, attrs in zip(paths, [run(packing_origin="generated"), imported]):
        xr.Dataset(attrs=attrs).to_netcdf(path)
    with pytest.raises(JnsError) as refused:
        reduce_runs(paths, waves_cube_of, extract=lambda ds: dict(ds.attrs))
    assert str(refused.value).startswith(
        f"{paths[0]} and {paths[1]}: a cube of generated packings and imported"
    )


def test_the_cube_splits_into_dense_routes_and_joins_back():
    """The frequency domain on a 2 x 2 grid of (P_hat, omega), LAMMPS on one of its cells and a
    long channel on another frequency: the union cube is mostly 'not run', each part has no
    empty cell, and joining the parts gives the union cube back exactly."""
    grid = [run("frequency", P_hat=p, omega_hat=w * p**0.5) for p in (0.1, 0.02) for w in (0.5, 2.0)]
    lammps = [run(P_hat=0.02, omega_hat=0.5 * 0.02**0.5)]
    long = [run("frequency", omega_hat=0.7 * 0.1**0.5, aspect=146.0, N=14600, tiles=1, tile_length=1700.0)]
    cube = waves_cube_of(grid + lammps + long)
    assert (cube.filtered == "not run").mean() > 0.5
    parts = split_waves(cube)
    assert sorted(parts) == [
        ("frequency", "long", 100),
        ("frequency", "tiled", 100),
        ("lammps", "tiled", 100),
    ]
    assert dict(parts["frequency", "tiled", 100].sizes)["omega_over_omega_c"] == 2
    for part in parts.values():
        assert (part.filtered != "not run").all()
        assert set(part.omega_hat.dims) == {"P_hat", "omega_over_omega_c"}
    xr.testing.assert_identical(join_waves(parts.values()), cube)


def test_a_long_packing_made_of_copies_of_a_block_repeats_at_the_block():
    """An imported long packing (2000 d) made of copies of a 100 d block (x_period), cut to a
    channel of 600 d: a fit past the first block measures a tiling and is filtered; its Bragg
    index is k x_period / pi; one inside it stays."""
    import math

    block = {"aspect": 36.0, "N": 80000, "tiles": 1, "tile_length": 2000.0, "x_period": 100.0}
    block |= {"channel_length": 600.0}
    k_hat = math.pi / 100 * 1.5
    runs = [
        run(omega_hat=0.1, fit_end=90.0, k_hat=k_hat, bragg_index=bragg_index(k_hat, 100.0, 6.0), **block),
        run(omega_hat=0.2, fit_end=150.0, **block),
    ]
    cube = waves_cube_of(runs)
    cell = CELL | {"channel": "long", "N": round(80000 / 36)}
    filtered = cube.filtered.sel(cell)
    assert filtered.sel(omega_over_omega_c=ratio(0.1, 0.1)) == ""
    assert filtered.sel(omega_over_omega_c=ratio(0.2, 0.1)) == "past one copy"
    run_cell = {key: value for key, value in cell.items() if key != "fit"}  # per run, not per fit
    assert float(cube.bragg_index.sel(run_cell).sel(omega_over_omega_c=ratio(0.1, 0.1))) == pytest.approx(1.5)
    assert float(cube.x_period.sel(run_cell).sel(omega_over_omega_c=ratio(0.1, 0.1))) == 100.0
    assert {"long_name", "units"} <= set(cube.x_period.attrs)


def test_a_cube_is_of_one_dimension_and_nothing_combines_2d_and_3d_silently(tmp_path):
    """3D runs make a cube with ``dim`` 3 (a 2D cube has none: it is what it was before 3D);
    2D and 3D runs in one cube are one line naming a file of each, and 2D and 3D cubes joined
    or read together are refused."""
    from jns.analysis.cubes import cube_dim, modes_cube, spectra_cube

    flat, solid = waves_cube_of([run()]), waves_cube_of([run(dim=3, polarization=2)])
    assert "dim" not in flat.attrs and solid.attrs["dim"] == 3
    assert solid.polarization.values.tolist() == ["2"]  # the second shear, by its axis
    assert cube_dim(flat, None) == 2 and cube_dim(solid, solid) == 3
    with pytest.raises(JnsError, match="cubes of 2D and 3D studies combined"):
        cube_dim(flat, solid)
    with pytest.raises(JnsError, match="cubes of 2D and 3D studies combined"):
        join_waves([flat, solid])
    paths = [tmp_path / name for name in ("disks.nc", "spheres.nc")]
    for path, attrs in zip(paths, [run(), run(dim=3, polarization="shear")]):
        xr.Dataset(attrs=attrs).to_netcdf(path)
    with pytest.raises(JnsError) as refused:
        reduce_runs(paths, waves_cube_of, extract=lambda ds: dict(ds.attrs))
    assert str(refused.value).startswith(f"{paths[0]} and {paths[1]}: a cube of 2D and 3D runs")
    for reduce in (modes_cube, spectra_cube):  # the other cubes by the same rule
        with pytest.raises(SharedCell, match="a cube of 2D and 3D runs"):
            reduce([xr.Dataset(attrs={"N": 10}), xr.Dataset(attrs={"N": 10, "dim": 3})])
