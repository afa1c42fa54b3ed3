"""NetCDF file contracts, atomic writes and provenance.

Packing file (NetCDF4, one packing): dims ``particle`` and ``xy`` (size 2);
``position(particle, xy)`` wrapped into [0, box), ``diameter(particle)``, ``box(xy)``, all
float64 in units of d; attributes describe the packing but are never required by a reader.
"""

from __future__ import annotations

import contextlib
import json
import os
import platform
import subprocess
import tempfile
from functools import cache
from importlib import metadata
from pathlib import Path

import numpy as np
import xarray as xr

import jns
from jns.errors import JnsError
from jns.packing import Packing, wrap_positions

PROVENANCE_PACKAGES = ("lammps", "numpy", "scipy", "xarray", "netCDF4", "mpich")


@cache
def _git_commit() -> str:
    root = Path(__file__).resolve().parents[2]
    try:
        out = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True, check=True, timeout=10
        )
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True, text=True, check=True, timeout=10,
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return out.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "")


def provenance(config: dict) -> dict:
    """Attributes recording what made a file: config, jns version and commit, package versions.

    Deliberately free of timestamps and host names, so equal inputs give byte-identical files.
    """
    return {
        "jns_version": jns.__version__,
        "jns_git_commit": _git_commit(),
        "jns_config": json.dumps(config, sort_keys=True),
        "package_versions": _package_versions(),
    }


@cache
def _package_versions() -> str:
    versions = {"python": platform.python_version()}
    for name in PROVENANCE_PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return json.dumps(versions, sort_keys=True)


def check_output_path(path: str | os.PathLike) -> Path:
    """The output path, refused early if its folder is missing (before any work is done)."""
    path = Path(path)
    if not path.parent.is_dir():
        raise JnsError(f"output folder does not exist: {path.parent}")
    if path.is_dir():
        raise JnsError(f"output path is a folder: {path}")
    return path


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike):
    """Yield a temporary path beside ``path``; rename it onto ``path`` only if the block succeeds."""
    path = check_output_path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp's 0600 would otherwise survive the rename
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def atomic_outputs(paths):
    """:func:`atomic_output` for several files at once: every one is renamed into place only
    if the whole block succeeds, none otherwise."""
    with contextlib.ExitStack() as stack:
        yield [stack.enter_context(atomic_output(path)) for path in paths]


def _netcdf_attr(value):
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if isinstance(value, (dict, list, tuple)):
        return json.dumps(value, sort_keys=True)
    return value


def write_dataset(dataset: xr.Dataset, path: str | os.PathLike) -> None:
    """Write ``dataset`` as NetCDF4 atomically, without fill values on the data variables."""
    dataset = dataset.copy()
    dataset.attrs = {k: _netcdf_attr(v) for k, v in dataset.attrs.items()}
    encoding = {name: {"_FillValue": None} for name in dataset.variables if dataset[name].dtype.kind == "f"}
    with atomic_output(path) as tmp:
        dataset.to_netcdf(tmp, format="NETCDF4", engine="netcdf4", encoding=encoding)


def write_cube(cube: xr.Dataset, path: str | os.PathLike, config: dict, title: str) -> None:
    """Write a cube with the provenance of the workflow ``config`` that made it and ``title``."""
    cube = cube.copy()
    cube.attrs = {**provenance(config), "title": title}
    write_dataset(cube, path)


def packing_dataset(packing: Packing, config: dict) -> xr.Dataset:
    attrs = {**packing.attrs, **provenance(config)}
    return xr.Dataset(
        {
            "position": (("particle", "xy"), packing.position, {"long_name": "disk centre position", "units": "d"}),
            "diameter": (("particle",), packing.diameter, {"long_name": "disk diameter", "units": "d"}),
            "box": (("xy",), packing.box, {"long_name": "periodic box side lengths", "units": "d"}),
        },
        attrs=attrs,
    )


def write_packing(packing: Packing, path: str | os.PathLike, config: dict) -> None:
    write_dataset(packing_dataset(packing, config), path)


def read_packing(path: str | os.PathLike) -> Packing:
    """Read any file of the packing contract (attributes optional), checking its shape and values."""
    path = Path(path)
    if not path.is_file():
        raise JnsError(f"packing file not found: {path}")
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            ds = ds.load()
    except (OSError, ValueError) as err:
        raise JnsError(f"cannot read packing file {path}: not a NetCDF file ({err})") from None
    for name, dims in (("position", ("particle", "xy")), ("diameter", ("particle",)), ("box", ("xy",))):
        if name not in ds.variables:
            raise JnsError(f"packing file {path} lacks the variable '{name}'")
        if ds[name].dims != dims:
            raise JnsError(f"packing file {path}: '{name}' has dims {ds[name].dims}, expected {dims}")
    if ds.sizes["xy"] != 2:
        raise JnsError(f"packing file {path}: dimension 'xy' has size {ds.sizes['xy']}, expected 2")
    position = np.asarray(ds["position"].values, dtype=float)
    diameter = np.asarray(ds["diameter"].values, dtype=float)
    box = np.asarray(ds["box"].values, dtype=float)
    if len(diameter) == 0:
        raise JnsError(f"packing file {path} has no particles")
    if not (np.all(np.isfinite(box)) and np.all(box > 0)):
        raise JnsError(f"packing file {path}: box sides must be positive and finite, got {box.tolist()}")
    if not (np.all(np.isfinite(diameter)) and np.all(diameter > 0)):
        raise JnsError(f"packing file {path}: diameters must be positive and finite")
    if not np.all(np.isfinite(position)):
        raise JnsError(f"packing file {path}: positions must be finite")
    attrs = {k: v.item() if isinstance(v, np.generic) else v for k, v in ds.attrs.items()}
    return Packing(position=wrap_positions(position, box), diameter=diameter, box=box, attrs=attrs)


def modes_dataset(modes, attrs: dict, config: dict, n_particles: int) -> xr.Dataset:
    """The modes file: dim ``mode``; eigenvectors (optional) as real and imaginary parts."""
    data = {
        "omega_hat": (("mode",), modes.omega_hat, {"long_name": "mode angular frequency omega_i sqrt(m/kappa)", "units": "1"}),
        "beta_hat": (("mode",), modes.beta_hat, {"long_name": "mode decay rate beta_i sqrt(m/kappa)", "units": "1"}),
        "backward_error": (("mode",), modes.backward_error,
                           {"long_name": "QEP backward error ||Q(lambda)v|| / ((|lambda|^2 + |lambda| gamma ||Gamma'|| + ||K'||) ||v||)",
                            "units": "1"}),
    }
    if modes.participation_ratio is not None:
        data["participation_ratio"] = (("mode",), modes.participation_ratio,
                                       {"long_name": "participation ratio (sum |v_i|^2)^2 / (N sum |v_i|^4)", "units": "1"})
    if modes.vectors is not None:
        shaped = modes.vectors.T.reshape(len(modes.eigenvalue), n_particles, 2)
        for part, values in (("real", shaped.real), ("imag", shaped.imag)):
            data[f"vector_{part}"] = (("mode", "particle", "xy"), values,
                                      {"long_name": f"{part} part of the unit-norm mode displacement v_i", "units": "1"})
    return xr.Dataset(data, attrs={**attrs, **provenance(config)})


def write_modes(modes, path, attrs: dict, config: dict, n_particles: int) -> None:
    write_dataset(modes_dataset(modes, attrs, config, n_particles), path)


def wave_dataset(x0, y0, amplitude, phase, n_cycles, snapshot, in_fit, attrs: dict, config: dict,
                 slabs=None) -> xr.Dataset:
    """The per-run wave file: dims ``particle`` and ``component`` (x, y), and ``slab`` for the
    coherent and diffuse fields (``slabs``, a :class:`jns.coherent.Slabs`). ``n_cycles`` is -1
    for the frequency-domain solver (no time window)."""
    pc = ("particle", "component")
    data = {
        "x0": (("particle",), x0, {"long_name": "initial x position (distance from the driven end)", "units": "d"}),
        "y0": (("particle",), y0, {"long_name": "initial y position", "units": "d"}),
        "amplitude": (pc, amplitude, {"long_name": "steady-state displacement amplitude A_i (u = A cos(omega t + phi))", "units": "d"}),
        "phase": (pc, phase, {"long_name": "steady-state phase phi_i (u = A cos(omega t + phi))", "units": "rad"}),
        "n_cycles": (("particle",), n_cycles, {"long_name": "whole drive periods in the DFT window (-1: not applicable)", "units": "1"}),
        "snapshot": (pc, snapshot, {"long_name": "displacement from x0 at the last step (real part of U for the frequency solver)", "units": "d"}),
        "in_fit": (("particle",), in_fit.astype(np.int8), {"long_name": "1 if the particle is in the fit region of Appendix B", "units": "1"}),
    }
    if slabs is not None:
        data.update(slab_variables(slabs))
    return xr.Dataset(data, coords={"component": ["x", "y"]}, attrs={**attrs, **provenance(config)})


SLAB_VARIABLES = ("slab_x", "slab_count", "coherent_amplitude", "coherent_phase", "diffuse_rms")


def slab_variables(slabs) -> dict:
    """The slab fields as NetCDF variables (dims ``slab``, ``component``)."""
    sc = ("slab", "component")
    width = f"slabs of {slabs.width:g} d along x0"
    return {
        "slab_x": (("slab",), slabs.x, {"long_name": f"mean x0 of the particles of each slab ({width}; NaN: empty)", "units": "d"}),
        "slab_count": (("slab",), slabs.count, {"long_name": "particles in the slab (usable ones only)", "units": "1"}),
        "coherent_amplitude": (sc, np.abs(slabs.coherent),
                               {"long_name": "|slab mean of U|: amplitude of the coherent (k_y = 0) field", "units": "d"}),
        "coherent_phase": (sc, np.angle(slabs.coherent),
                           {"long_name": "arg(slab mean of U), u = Re(U exp(i omega t))", "units": "rad"}),
        "diffuse_rms": (sc, slabs.diffuse_rms,
                        {"long_name": "rms of U minus its slab mean: amplitude of the diffuse field", "units": "d"}),
    }


def read_slabs(dataset: xr.Dataset):
    """The :class:`jns.coherent.Slabs` of a per-run wave file (None if it has none)."""
    from jns.coherent import Slabs

    if not all(name in dataset for name in SLAB_VARIABLES):
        return None
    coherent = dataset["coherent_amplitude"].values * np.exp(1j * dataset["coherent_phase"].values)
    return Slabs(float(dataset.attrs["slab_width"]), dataset["slab_x"].values, dataset["slab_count"].values.astype(np.int64),
                 coherent, dataset["diffuse_rms"].values)


def write_wave(path, *args, **kwargs) -> None:
    write_dataset(wave_dataset(*args, **kwargs), path)


def spectrum_dataset(result, attrs: dict, config: dict) -> xr.Dataset:
    """The spectrum file: dims ``direction`` (x, y, and average for a square box), ``n`` (the
    harmonic, k = 2 pi n / L) and ``omega_hat``; the fitted lines per (direction, n)."""
    dn = ("direction", "n")
    lines = {
        "omega_spectral": (result.table("omega"), "line centre Omega of the damped-oscillator fit", "1"),
        "beta_spectral": (result.table("beta"), "line half width beta (amplitude decay rate in time)", "1"),
        "amplitude_spectral": (result.table("amplitude"), "line amplitude a of the fit", "1"),
        "r2_spectral": (result.table("r2"), "R^2 of the line fit in its window", "1"),
        "resolved_spectral": (result.table("resolved"), "1 if the half width spans a step of the frequency grid", "1"),
        "c_spectral": (result.table("omega") / result.k, "phase speed Omega / k", "1"),
        "group_velocity": (result.group_velocity, "group velocity d Omega / d k", "1"),
        "alpha_spectral": (result.alpha, "spatial attenuation beta / v_g", "1"),
    }
    data = {name: (dn, values, {"long_name": long_name, "units": units}) for name, (values, long_name, units) in lines.items()}
    data["S"] = (("direction", "n", "omega_hat"), result.spectrum,
                 {"long_name": "Im[e_k^H (K' - omega^2 - i omega gamma_hat Gamma')^-1 e_k]", "units": "1"})
    coords = {"direction": result.directions, "n": np.arange(1, result.k.shape[1] + 1), "omega_hat": result.omegas,
              "k_hat": (dn, result.k, {"long_name": "wavenumber k d = 2 pi n / L", "units": "1"})}
    dataset = xr.Dataset(data, coords=coords, attrs={**attrs, **provenance(config)})
    dataset["n"].attrs.update(long_name="harmonic of the box: k = 2 pi n / L", units="1")
    dataset["omega_hat"].attrs.update(long_name="drive angular frequency omega sqrt(m / kappa)", units="1")
    dataset["direction"].attrs.update(long_name="direction of k: x, y, or their average (square boxes)", units="1")
    return dataset


def write_spectrum(result, path, attrs: dict, config: dict) -> None:
    write_dataset(spectrum_dataset(result, attrs, config), path)
