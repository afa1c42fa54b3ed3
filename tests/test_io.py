"""The packing file contract: any file of its shape is accepted; a broken one is refused clearly."""

from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr
from conftest import triangular_crystal

from jns.errors import JnsError
from jns.io import read_packing, write_packing


def test_round_trip_keeps_arrays_exactly_and_labels_units(tmp_path, packings):
    packing = packings[(0.02, 1)]
    path = tmp_path / "p.nc"
    write_packing(packing, path, {"command": "test"})
    again = read_packing(path)
    np.testing.assert_array_equal(again.position, packing.position)
    np.testing.assert_array_equal(again.diameter, packing.diameter)
    np.testing.assert_array_equal(again.box, packing.box)
    with xr.open_dataset(path) as ds:
        for name in ("position", "diameter", "box"):
            assert ds[name].attrs["units"] == "d" and ds[name].attrs["long_name"]
            assert ds[name].dtype == np.float64
        assert "package_versions" in ds.attrs and "jns_git_commit" in ds.attrs


def test_a_read_packing_keeps_the_contacts_its_check_found(tmp_path, packings, monkeypatch):
    import jns.packings.physics as physics

    packing = packings[(0.02, 1)]
    path = tmp_path / "p.nc"
    write_packing(packing, path, {"command": "test"})
    searched = []
    search = physics.find_contacts
    monkeypatch.setattr(physics, "find_contacts", lambda *args: searched.append(1) or search(*args))
    again = read_packing(path)
    assert again.contacts() is again.contacts() and len(searched) == 1
    np.testing.assert_array_equal(again.contacts().i, packing.contacts().i)


def test_hand_made_non_square_crystal_without_attributes_is_valid(tmp_path):
    crystal = triangular_crystal(rows=4, cols=7, spacing=0.99)
    path = tmp_path / "crystal.nc"
    xr.Dataset(
        {
            "position": (("particle", "xy"), crystal.position + crystal.box),  # unwrapped on purpose
            "diameter": (("particle",), crystal.diameter),
            "box": (("xy",), crystal.box),
        }
    ).to_netcdf(path)
    packing = read_packing(path)
    assert packing.attrs == {}
    assert np.all((packing.position >= 0) & (packing.position < packing.box))
    assert np.all(packing.contacts().degree(packing.n) == 6)


def _write(path, **variables):
    xr.Dataset(variables).to_netcdf(path)


@pytest.mark.parametrize(
    "variables, message",
    [
        ({"diameter": (("particle",), [1.0]), "box": (("xy",), [2.0, 2.0])}, "lacks the variable 'position'"),
        (
            {
                "position": (("particle", "xy"), [[0.5, 0.5]]),
                "diameter": (("particle",), [-1.0]),
                "box": (("xy",), [2.0, 2.0]),
            },
            "diameters must be positive",
        ),
        (
            {
                "position": (("particle", "xy"), [[0.5, 0.5]]),
                "diameter": (("particle",), [1.0]),
                "box": (("xy",), [0.0, 2.0]),
            },
            "box sides must be longer than the largest disk",
        ),
        (
            {
                "position": (("particle", "xyz"), [[0.5, 0.5, 0.5]]),
                "diameter": (("particle",), [1.0]),
                "box": (("xy",), [2.0, 2.0]),
            },
            "'position' has dims",
        ),
        (
            {
                "position": (("particle", "xy"), [[np.nan, 0.5]]),
                "diameter": (("particle",), [1.0]),
                "box": (("xy",), [2.0, 2.0]),
            },
            "positions must be finite",
        ),
    ],
)
def test_contract_violations_are_named(tmp_path, variables, message):
    path = tmp_path / "bad.nc"
    _write(path, **variables)
    with pytest.raises(JnsError, match=message.replace("(", r"\(").replace(")", r"\)")):
        read_packing(path)


def test_missing_and_non_netcdf_files(tmp_path):
    with pytest.raises(JnsError, match="packing file not found"):
        read_packing(tmp_path / "nothing.nc")
    junk = tmp_path / "junk.nc"
    junk.write_text("not netcdf")
    with pytest.raises(JnsError, match="not a NetCDF file"):
        read_packing(junk)


def test_near_duplicates_and_rattlers_are_refused_by_the_reader(tmp_path):
    """The contract every command shares: a particle 1e-9 from another, or one with fewer
    than 3 contacts, is refused on reading (jns modes and jns wave alike)."""
    crystal = triangular_crystal(rows=4, cols=7, spacing=0.99)
    twin = np.vstack([crystal.position, crystal.position[3] + 1e-9])
    path = tmp_path / "twin.nc"
    _write(
        path,
        position=(("particle", "xy"), twin),
        diameter=(("particle",), np.append(crystal.diameter, 1.0)),
        box=(("xy",), crystal.box),
    )
    with pytest.raises(JnsError, match="particles 3 and 28 are 1.41e-09 apart"):
        read_packing(path)
    path = tmp_path / "lone.nc"
    _write(
        path,
        position=(("particle", "xy"), [[1.0, 1.0], [3.0, 3.0]]),
        diameter=(("particle",), [1.0, 1.0]),
        box=(("xy",), [5.0, 5.0]),
    )
    with pytest.raises(JnsError, match="2 particle.s. with fewer than 3 contacts"):
        read_packing(path)


def test_per_run_files_are_the_files_xarray_writes(tmp_path, packings):
    """Packing, wave (with slab fields) and modes (with vectors) files, written by netCDF4 itself,
    read back identical to xarray's own writing of the same dataset; a cube-like dataset (a
    non-dimension coordinate) goes through xarray and keeps its coordinate."""
    from jns.io.netcdf import _is_flat, _netcdf_attr, write_dataset
    from jns.io.packing_file import packing_dataset
    from jns.io.run_files import modes_dataset, wave_dataset
    from jns.waves.coherent import Slabs

    packing = packings[(0.02, 1)]
    n, rng = packing.n, np.random.default_rng(0)
    slabs = Slabs(
        1.5,
        rng.random(7),
        np.arange(7),
        rng.random((7, 2)) * np.exp(1j * rng.random((7, 2))),
        rng.random((7, 2)),
    )
    attrs = {"alpha_hat": 0.01, "near_bragg": True, "tiles": 3, "polarization": "shear", "k_hat": np.nan}
    attrs["slab_width"] = slabs.width
    modes = SimpleNamespace(
        eigenvalue=rng.random(4) + 1j,
        omega_hat=rng.random(4),
        beta_hat=rng.random(4),
        backward_error=rng.random(4),
        participation_ratio=rng.random(4),
        vectors=rng.random((2 * n, 4)) + 1j * rng.random((2 * n, 4)),
    )
    datasets = {
        "packing": packing_dataset(packing, {"command": "packing"}),
        "wave": wave_dataset(
            rng.random(n),
            rng.random(n),
            rng.random((n, 2)),
            rng.random((n, 2)),
            np.full(n, -1),
            rng.random((n, 2)),
            rng.random(n) > 0.5,
            attrs,
            {"command": "wave"},
            slabs=slabs,
        ),
        "modes": modes_dataset(modes, {"gamma_hat": 0.1}, {"command": "modes"}, n),
        "cube": xr.Dataset(
            {"alpha_hat": (("P_hat", "omega"), rng.random((2, 3)))},
            coords={
                "P_hat": [0.01, 0.1],
                "omega": [1, 2, 3],
                "omega_hat": (("P_hat", "omega"), rng.random((2, 3))),
            },
            attrs={"title": "cube"},
        ),
    }
    for name, dataset in datasets.items():
        assert _is_flat(dataset) == (name != "cube")
        ours, theirs = tmp_path / f"{name}.nc", tmp_path / f"{name}_xarray.nc"
        write_dataset(dataset, ours)
        reference = dataset.copy()
        reference.attrs = {k: _netcdf_attr(v) for k, v in dataset.attrs.items()}
        encoding = {v: {"_FillValue": None} for v in dataset.variables if dataset[v].dtype.kind == "f"}
        reference.to_netcdf(theirs, format="NETCDF4", engine="netcdf4", encoding=encoding)
        with xr.open_dataset(ours) as a, xr.open_dataset(theirs) as b:
            xr.testing.assert_identical(a.load(), b.load())
            assert list(a.attrs) == list(b.attrs)
    with xr.open_dataset(tmp_path / "cube.nc") as cube:
        assert "omega_hat" in cube.coords
    # the cube's direct read of a wave file: xarray's attributes and slab fields, to the type
    from jns.io.run_files import read_slabs, read_wave_summary

    for path in (tmp_path / "wave.nc", tmp_path / "wave_xarray.nc", tmp_path / "modes.nc"):
        attrs, direct = read_wave_summary(path)
        with xr.open_dataset(path) as run:
            assert list(attrs) == list(run.attrs)
            assert all(type(attrs[k]) is type(v) and str(attrs[k]) == str(v) for k, v in run.attrs.items())
            via_xarray = read_slabs(run)
        assert (direct is None) == (via_xarray is None) == (path.name == "modes.nc")
        if direct is not None:
            assert direct.width == via_xarray.width == slabs.width
            for name in ("x", "count", "coherent", "diffuse_rms"):
                ours, theirs = getattr(direct, name), getattr(via_xarray, name)
                assert ours.dtype == theirs.dtype
                np.testing.assert_array_equal(ours, theirs)


def _legacy_packing_file(path, packing):
    """A packing file as jns has always written 2D ones (netCDF4 directly): dims particle and
    xy, the three variables with their units, an attribute."""
    import netCDF4

    with netCDF4.Dataset(path, "w", format="NETCDF4") as nc:
        nc.createDimension("particle", packing.n)
        nc.createDimension("xy", 2)
        for name, dims, values, long_name in (
            ("position", ("particle", "xy"), packing.position, "disk centre position"),
            ("diameter", ("particle",), packing.diameter, "disk diameter"),
            ("box", ("xy",), packing.box, "periodic box side lengths"),
        ):
            variable = nc.createVariable(name, "f8", dims)
            variable.setncatts({"long_name": long_name, "units": "d"})
            variable[...] = values
        nc.setncatts({"P_hat": 0.02})


def test_an_old_2d_packing_file_reads_and_2d_files_keep_its_layout(tmp_path, packings):
    """2D files keep the dimension name xy (a new name would change every 2D file): a file of the
    layout written before reads to the same arrays, and today's writer makes that layout."""
    packing = packings[(0.02, 1)]
    old, new = tmp_path / "old.nc", tmp_path / "new.nc"
    _legacy_packing_file(old, packing)
    again = read_packing(old)
    for name in ("position", "diameter", "box"):
        np.testing.assert_array_equal(getattr(again, name), getattr(packing, name))
    assert again.attrs == {"P_hat": 0.02}
    write_packing(again, new, {"command": "test"})
    with xr.open_dataset(old) as a, xr.open_dataset(new) as b:
        b = b.load()
        b.attrs = {"P_hat": b.attrs["P_hat"]}  # less the provenance
        xr.testing.assert_identical(a.load(), b)


def test_3d_packing_round_trip_names_its_axes_xyz(tmp_path):
    from conftest import cubic_crystal

    from jns.io.run_files import modes_dataset, wave_dataset
    from jns.waves.coherent import Slabs

    crystal = cubic_crystal(cells=3, dim=3, diameter=1.5)
    path = tmp_path / "sc.nc"
    write_packing(crystal, path, {"command": "test"})
    again = read_packing(path)
    for name in ("position", "diameter", "box"):
        np.testing.assert_array_equal(getattr(again, name), getattr(crystal, name))
    with xr.open_dataset(path) as ds:
        assert ds.position.dims == ("particle", "xyz") and ds.box.dims == ("xyz",)
        assert ds.position.attrs["long_name"] == "sphere centre position"
        wrong = ds.load().isel(xyz=slice(0, 2))  # a 3D file of two columns
    wrong.to_netcdf(tmp_path / "wrong.nc")
    with pytest.raises(JnsError, match="dimension 'xyz' has size 2, expected 3"):
        read_packing(tmp_path / "wrong.nc")
    # the modes' vectors and a wave run's components on the same axes
    n, rng = crystal.n, np.random.default_rng(0)
    vectors = rng.random((3 * n, 2)) + 1j * rng.random((3 * n, 2))
    ones = np.ones(2)
    modes = SimpleNamespace(
        eigenvalue=ones,
        omega_hat=ones,
        beta_hat=ones,
        backward_error=ones,
        participation_ratio=None,
        vectors=vectors,
    )
    shaped = modes_dataset(modes, {}, {"command": "modes"}, n).vector_real
    assert shaped.dims == ("mode", "particle", "xyz")
    np.testing.assert_array_equal(shaped.values[1, 4], vectors.real[12:15, 1])  # dof = 3 i + axis
    u = rng.random((n, 3)) * np.exp(1j * rng.random((n, 3)))
    x0, y0, z0 = crystal.position.T
    run = (x0, y0, np.abs(u), np.angle(u), np.full(n, -1), u.real, np.ones(n, bool), {}, {"command": "wave"})
    slabs = Slabs(1.0, rng.random(3), np.arange(3), u[:3], np.abs(u[3:6]))
    wave = wave_dataset(*run, slabs=slabs, z0=z0)
    assert wave.component.values.tolist() == ["x", "y", "z"] and wave.coherent_amplitude.shape[1] == 3
    np.testing.assert_array_equal(wave.z0.values, z0)
    with pytest.raises(JnsError, match="a wave file of 3 components takes a z0"):
        wave_dataset(*run)
