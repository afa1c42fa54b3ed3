"""The `jns packing` command: a real file on success; bad input is one line, status 2, no file."""

import json
import os
import subprocess
import sys

import pytest

from jns.io import read_packing
from jns.io.outputs import atomic_output

JNS = [sys.executable, "-m", "jns"]


def run(*args):
    return subprocess.run([*JNS, *args], capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("dim, n", [(2, "100"), (3, "64")])
def test_packing_command_writes_a_valid_file_and_is_byte_deterministic(tmp_path, dim, n):
    first, second = tmp_path / "a.nc", tmp_path / "b.nc"
    request = ["--n", n, "--p-hat", "0.02", "--seed", "4"] + (["--dim", "3"] if dim == 3 else [])
    for out in (first, second):
        result = run("packing", *request, "--out", str(out))
        assert result.returncode == 0, result.stderr
    assert first.read_bytes() == second.read_bytes()
    packing = read_packing(first)
    assert packing.dim == dim
    assert json.loads(packing.attrs["jns_config"]).get("dim", 2) == dim  # its command, to remake it
    assert abs(packing.attrs["P_hat"] - 0.02) <= 0.0002
    for key in ("rms_overlap", "phi", "z_mean", "seed", "n_rattlers_removed", "jns_version", "jns_config"):
        assert key in packing.attrs
    assert "P_hat" in result.stderr  # progress lines
    assert sorted(os.listdir(tmp_path)) == ["a.nc", "b.nc"]  # no temporary left behind


@pytest.mark.parametrize(
    "args, message",
    [
        (["--n", "401", "--p-hat", "0.02", "--seed", "1"], "N must be an even integer"),
        (["--n", "8", "--p-hat", "0.02", "--seed", "1"], "N must be an even integer"),
        (["--n", "400", "--p-hat", "0", "--seed", "1"], "P_hat must lie in [1e-05, 0.5]"),
        (["--n", "400", "--p-hat", "0.6", "--seed", "1"], "P_hat must lie in [1e-05, 0.5]"),
        (["--n", "400", "--p-hat", "nan", "--seed", "1"], "P_hat must lie in [1e-05, 0.5]"),
        (["--n", "400", "--p-hat", "abc", "--seed", "1"], "invalid float value"),
        (["--n", "400", "--seed", "1"], "required: --p-hat"),
        (["--n", "400", "--p-hat", "0.02", "--seed", "1", "--dim", "4"], "dimension must be 2 (disks) or 3"),
        (["--n", "400", "--p-hat", "0.02", "--seed", "1", "--dim", "1"], "dimension must be 2 (disks) or 3"),
        (["--n", "24", "--p-hat", "0.02", "--seed", "1", "--dim", "3"], "from 26 to 1e+06 in 3D"),
        (["--n", "64", "--p-hat", "0.6", "--seed", "1", "--dim", "3"], "P_hat must lie in [1e-05, 0.5]"),
        (
            ["--n", "64", "--p-hat", "0.02", "--seed", "1", "--dim", "3", "--aspect", "20"],
            "1.68 d wide for 64 spheres",
        ),
    ],
)
def test_bad_input_is_one_line_status_2_and_no_file(tmp_path, args, message):
    out = tmp_path / "p.nc"
    result = run("packing", *args, "--out", str(out))
    assert result.returncode == 2
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_missing_output_folder_is_refused_before_any_work(tmp_path):
    result = run(
        "packing", "--n", "400", "--p-hat", "0.02", "--seed", "1", "--out", str(tmp_path / "no" / "p.nc")
    )
    assert result.returncode == 2
    assert result.stderr.strip() == f"jns packing: error: output folder does not exist: {tmp_path / 'no'}"


def test_interrupted_write_leaves_nothing(tmp_path):
    target = tmp_path / "out.nc"
    with pytest.raises(KeyboardInterrupt), atomic_output(target) as tmp:
        tmp.write_text("half a file")
        raise KeyboardInterrupt
    assert list(tmp_path.iterdir()) == []


@pytest.fixture(scope="module")
def packing_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("packing") / "p.nc"
    assert run("packing", "--n", "60", "--p-hat", "0.05", "--seed", "2", "--out", str(path)).returncode == 0
    return path


def test_modes_command_writes_the_modes_file(tmp_path, packing_file):
    import numpy as np
    import xarray as xr

    out = tmp_path / "m.nc"
    result = run("modes", str(packing_file), "--gamma-hat", "0.05", "--vectors", "--out", str(out))
    assert result.returncode == 0, result.stderr
    with xr.open_dataset(out) as ds:
        n = ds.attrs["N_particles"]
        assert (
            ds.attrs["method"] == "dense"
            and ds.attrs["springs"] == "unstressed"
            and ds.attrs["gamma_hat"] == 0.05
        )
        assert 2 * int((ds.omega_hat > 0).sum()) + int((ds.omega_hat == 0).sum()) == 2 * (2 * n - 2)
        assert float(ds.backward_error.max()) < 1e-8
        for name in ("omega_hat", "beta_hat", "backward_error", "participation_ratio", "vector_real"):
            assert ds[name].attrs["long_name"] and "units" in ds[name].attrs
        norms = np.sqrt((ds.vector_real**2 + ds.vector_imag**2).sum(("particle", "xy")))
        np.testing.assert_allclose(norms, 1.0, rtol=1e-10)


def test_modes_of_several_dampings_in_one_process_give_the_single_runs_files(tmp_path, packing_file):
    """The workflow's batch (one job per packing): each file byte-identical to its own run; a
    mismatch of dampings and outputs, or one bad damping, refused before any solve, no file."""
    batch = [tmp_path / "a.nc", tmp_path / "b.nc"]
    result = run("modes", str(packing_file), "--gamma-hat", "0.05", "0.2", "--out", *map(str, batch))
    assert result.returncode == 0, result.stderr
    for gamma_hat, out in zip(("0.05", "0.2"), batch):
        single = tmp_path / f"single{gamma_hat}.nc"
        assert run("modes", str(packing_file), "--gamma-hat", gamma_hat, "--out", str(single)).returncode == 0
        assert single.read_bytes() == out.read_bytes()
    for args in (["0.05", "0.2", "--out", "c.nc"], ["0.05", "-1", "--out", "c.nc", "d.nc"]):
        result = run(
            "modes",
            str(packing_file),
            "--gamma-hat",
            *args[:2],
            *args[2:3],
            *(str(tmp_path / a) for a in args[3:]),
        )
        assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "c.nc").exists() and not (tmp_path / "d.nc").exists()


@pytest.mark.parametrize(
    "args, message",
    [
        (["--gamma-hat", "-0.1"], "gamma_hat must be a finite number >= 0"),
        (["--gamma-hat", "0.1", "--omega-max", "0"], "omega_max must be a finite number > 0"),
        (["--gamma-hat", "0.1", "--method", "qz"], "unknown method 'qz'"),
        (["--gamma-hat", "0.1", "--springs", "loose"], "unknown spring model 'loose'"),
    ],
)
def test_modes_bad_parameters(tmp_path, packing_file, args, message):
    out = tmp_path / "m.nc"
    result = run("modes", str(packing_file), *args, "--out", str(out))
    assert result.returncode == 2 and message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_modes_refuses_a_broken_packing_file_and_a_rattler(tmp_path):
    import numpy as np
    import xarray as xr

    broken = tmp_path / "broken.nc"
    xr.Dataset({"diameter": (("particle",), [1.0])}).to_netcdf(broken)
    result = run("modes", str(broken), "--gamma-hat", "0.1", "--out", str(tmp_path / "m.nc"))
    assert result.returncode == 2 and "lacks the variable 'position'" in result.stderr
    lone = tmp_path / "lone.nc"
    xr.Dataset(
        {
            "position": (("particle", "xy"), np.array([[1.0, 1.0], [3.0, 3.0]])),
            "diameter": (("particle",), [1.0, 1.0]),
            "box": (("xy",), [5.0, 5.0]),
        }
    ).to_netcdf(lone)
    result = run("modes", str(lone), "--gamma-hat", "0.1", "--out", str(tmp_path / "m.nc"))
    assert result.returncode == 2 and "fewer than 3 contacts" in result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["broken.nc", "lone.nc"]


WAVE_ATTRS = (
    "alpha_hat",
    "k_hat",
    "c_hat",
    "r2_amplitude",
    "r2_phase",
    "transverse_ratio",
    "polarization",
    "gamma_hat",
    "omega_hat",
    "P_hat",
    "tiles",
    "dt",
    "steps",
    "jns_config",
    "package_versions",
)


def test_wave_command_writes_the_per_run_file_deterministically(tmp_path, packing_file):
    import numpy as np
    import xarray as xr

    outputs = [tmp_path / "w1.nc", tmp_path / "w2.nc"]
    for out in outputs:
        result = run(
            "wave",
            str(packing_file),
            "--polarization",
            "compression",
            "--gamma-hat",
            "0.1",
            "--omega-hat",
            "0.2",
            "--out",
            str(out),
        )
        assert result.returncode == 0, result.stderr
    assert outputs[0].read_bytes() == outputs[1].read_bytes()
    assert "wrote" in result.stderr and "alpha_hat" in result.stderr
    with xr.open_dataset(outputs[0]) as ds:
        for name in WAVE_ATTRS:
            assert name in ds.attrs, name
        assert ds.attrs["solver"] == "lammps" and ds.attrs["arrival"] in ("front", "extrapolated")
        for name in ("x0", "y0", "amplitude", "phase", "n_cycles", "snapshot", "in_fit"):
            assert ds[name].attrs["long_name"] and "units" in ds[name].attrs
        assert list(ds.component.values) == ["x", "y"]
        fitted = ds.in_fit.values.astype(bool)
        assert fitted.sum() == ds.attrs["n_fit"] and (ds.n_cycles.values[fitted] >= 5).all()
        assert np.isfinite(ds.attrs["alpha_hat"]) and ds.attrs["k_hat"] > 0


# a valid shear request; each case changes or adds options
SHEAR = "--polarization shear --gamma-hat 0.1 --omega-hat 0.3"


@pytest.mark.parametrize(
    "args, message",
    [
        ("--polarization shear --gamma-hat -0.1 --omega-hat 0.3", "gamma_hat must be a finite number >= 0"),
        ("--polarization shear --gamma-hat 0.1 --omega-hat 0", "omega_hat must be > 0"),
        ("--polarization shear --gamma-hat 0.1 --omega-hat 3", "above the network's highest frequency"),
        (
            "--polarization shear --gamma-hat 0.1 --omega-hat 9",
            "the highest frequency any disk network can have",
        ),
        ("--polarization shear --gamma-hat 101 --omega-hat 0.3", "gamma_hat = 101 is above 100"),
        (f"{SHEAR} --tiles 0", "tiles must be an integer >= 1"),
        (f"{SHEAR} --tiles many", "tiles must be an integer >= 1"),
        ("--polarization bend --gamma-hat 0.1 --omega-hat 0.3", "unknown polarization 'bend'"),
        (f"{SHEAR} --dt 2", "time step 2.0 is unstable"),
        (f"{SHEAR} --solver fem", "unknown solver 'fem'"),
        (
            "--polarization shear compression --gamma-hat 0.1 --omega-hat 0.3",
            "give one --out per polarization",
        ),
        (f"{SHEAR} --dashpots tangential", "unknown dashpot model 'tangential'"),
        (f"{SHEAR} --dashpots normal", "--dashpots normal needs --solver frequency"),
    ],
)
def test_wave_bad_input_is_one_line_status_2_and_no_file(tmp_path, packing_file, args, message):
    out = tmp_path / "w.nc"
    args = args.split() + ([] if "--tiles" in args else ["--tiles", "4"])
    result = run("wave", str(packing_file), *args, "--out", str(out))
    assert result.returncode == 2 and message in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_wave_command_solves_both_polarizations_in_one_call(tmp_path, packing_file):
    import xarray as xr

    outputs = [tmp_path / "c.nc", tmp_path / "s.nc"]
    request = "--solver frequency --polarization compression shear --gamma-hat 0.1 --omega-hat 0.2 --tiles 12"
    result = run("wave", str(packing_file), *request.split(), "--out", *map(str, outputs))
    assert result.returncode == 0, result.stderr
    assert "compression and shear, channel of 12 tiles" in result.stderr
    for polarization, out in zip(("compression", "shear"), outputs):
        with xr.open_dataset(out) as ds:
            assert ds.attrs["polarization"] == polarization and ds.attrs["solver"] == "frequency"
            assert ds.attrs["tiles"] == 12 and (ds.n_cycles.values == -1).all()


def test_fc_command_prints_the_crossover_frequency_and_refuses_bad_input():
    result = run("fc")
    assert result.returncode == 0 and "f_c = 2028 Hz" in result.stdout, result.stdout + result.stderr
    bad = run("fc", "--depth", "-1")
    assert bad.returncode == 2 and bad.stderr.strip() == "jns fc: error: depth must be > 0, got -1.0"


def test_wave_along_the_second_shear_is_the_shear_of_the_packing_with_y_and_z_swapped(tmp_path):
    """`jns wave --polarization 2` drives a 3D channel along z: on a sphere packing with its y
    and z axes swapped (the same packing, turned), the shear along y is that run to round-off;
    a 2D packing has no axis 2 (one line, status 2, no file)."""
    import xarray as xr

    from jns.io import write_packing
    from jns.packings.physics import Packing

    spheres, turned = tmp_path / "spheres.nc", tmp_path / "turned.nc"
    made = run("packing", "--n", "64", "--p-hat", "0.1", "--seed", "3", "--dim", "3", "--out", str(spheres))
    assert made.returncode == 0, made.stderr
    packing = read_packing(spheres)
    swap = [0, 2, 1]
    write_packing(
        Packing(packing.position[:, swap], packing.diameter, packing.box[swap], dict(packing.attrs)),
        turned,
        {},
    )
    request = "--solver frequency --gamma-hat 0.1 --omega-hat 1.0 --tiles 4".split()
    fits = {}
    for source, polarization in ((spheres, "2"), (turned, "shear")):
        out = tmp_path / f"{source.stem}_{polarization}.nc"
        result = run("wave", str(source), *request, "--polarization", polarization, "--out", str(out))
        assert result.returncode == 0, result.stderr
        with xr.open_dataset(out) as ds:
            fits[polarization] = ds.attrs
    along_z, along_y = fits["2"], fits["shear"]
    assert along_z["polarization"] == 2 and along_y["polarization"] == "shear"
    for name in ("alpha_hat", "k_hat", "c_hat", "transverse_ratio"):
        assert along_z[name] == pytest.approx(along_y[name], rel=1e-6), name
    assert along_z["transverse_ratio"] < 1  # the wave is along its drive: z

    flat, out = tmp_path / "flat.nc", tmp_path / "w.nc"
    assert run("packing", "--n", "60", "--p-hat", "0.05", "--seed", "2", "--out", str(flat)).returncode == 0
    result = run("wave", str(flat), *request, "--polarization", "2", "--out", str(out))
    assert result.returncode == 2 and "an axis 0 to 1, got 2" in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and not out.exists()
