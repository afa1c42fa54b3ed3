"""NetCDF file contracts, atomic writes and provenance.

Packing file (NetCDF4, one packing): dims ``particle`` and the spatial axes, named by their
letters (:func:`spatial_dim`: ``xy`` of size 2 for disks, ``xyz`` of size 3 for spheres);
``position(particle, xy)`` wrapped into [0, box), ``diameter(particle)``, ``box(xy)``, all
float64 in units of d; attributes describe the packing but are never required by a reader.
The 2D name is the one every 2D file has had, so 2D files, old and new, are the same files.
"""

from __future__ import annotations

import contextlib
import errno
import json
import os
import platform
import stat
import subprocess
import tempfile
from functools import cache
from importlib import metadata
from pathlib import Path

import netCDF4
import numpy as np
import xarray as xr

import jns
from jns.errors import JnsError, SharedCell
from jns.packings.physics import Packing, checked_packing
from jns.space import AXES, DIMENSIONS

PROVENANCE_PACKAGES = ("lammps", "numpy", "scipy", "xarray", "netCDF4", "mpich")
# what an existing output may not be: the atomic rename would replace it by a regular file
SPECIAL_FILES = (
    (stat.S_ISDIR, "a folder"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISFIFO, "a FIFO"),
    (stat.S_ISSOCK, "a socket"),
)
# errors of a write that fails for want of room or of a usable file system: the output's fault,
# reported in one line (a bug's OSError keeps its traceback)
WRITE_ERRNOS = (errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO, errno.EROFS, errno.ENAMETOOLONG)


@cache
def _git_commit() -> str:
    root = Path(__file__).resolve().parents[2]
    try:
        out = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            check=True,
            timeout=10,
        )
        dirty = subprocess.run(
            ["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            check=True,
            timeout=10,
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
    """The output path, refused early (before any work is done) if its folder is missing or
    cannot take a new file, if it exists and is not a regular file (a folder, device, FIFO or
    socket, or a link to one: the rename would replace it), or if its name (or its temporary's,
    14 characters longer) is too long for the file system."""
    path = Path(path)
    try:
        if not stat.S_ISDIR(os.stat(path.parent).st_mode):
            raise JnsError(f"output folder does not exist: {path.parent}")
    except FileNotFoundError:
        raise JnsError(f"output folder does not exist: {path.parent}") from None
    except OSError as err:
        raise JnsError(_unwritable(path, err)) from None
    try:
        mode = os.stat(path).st_mode  # through a link: a link to a device is a device
    except FileNotFoundError:
        mode = None
    except OSError as err:
        raise JnsError(_unwritable(path, err)) from None
    for is_kind, kind in SPECIAL_FILES:
        if mode is not None and is_kind(mode):
            raise JnsError(f"output {path} is {kind}, not a regular file: refused")
    try:  # a real probe: permissions, read-only mounts and pseudo file systems alike
        fd, probe = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".probe", dir=path.parent)
    except OSError as err:
        if err.errno == errno.ENAMETOOLONG:
            raise JnsError(_unwritable(path, err)) from None
        raise JnsError(f"cannot write in the output folder {path.parent}: {err.strerror}") from None
    os.close(fd)
    os.unlink(probe)
    return path


def _unwritable(path: Path, err: OSError) -> str:
    """The one-line reason an output cannot be written, from the OSError of a write or check."""
    if err.errno == errno.ENAMETOOLONG:
        name = os.fsencode(path.name)
        shown = str(path) if len(str(path)) <= 80 else f"{str(path)[:60]}...{str(path)[-12:]}"
        return (
            f"output name too long for the file system: {shown} ({len(name)} bytes in its name, "
            f"{len(os.fsencode(path))} in its path; its temporary needs 14 more)"
        )
    with contextlib.suppress(OSError):
        if err.errno in (errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO):
            free = os.statvfs(path.parent)
            return (
                f"cannot write {path}: {err.strerror or err} "
                f"({free.f_bavail * free.f_frsize / 2**20:.3g} MiB free there)"
            )
    return f"cannot write {path}: {err.strerror or err}"


def check_output_paths(outputs, inputs=()) -> list[Path]:
    """:func:`check_output_path` for each output, refusing an output that is one of ``inputs``
    or another output (the same file under any name)."""
    checked = [check_output_path(out) for out in outputs]
    seen = {}
    for kind, path in [("input", Path(p)) for p in inputs] + [("output", p) for p in checked]:
        key = _identity(path)
        if key in seen:
            raise JnsError(f"output {path} is the same file as the {seen[key][0]} {seen[key][1]}")
        seen[key] = (kind, path)
    return checked


def _identity(path: Path):
    """What makes two paths the same file: device and inode when it exists, else the resolved path."""
    try:
        stat = path.stat()
        return stat.st_dev, stat.st_ino
    except OSError:
        return str(path.resolve())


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
    except BaseException as err:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if isinstance(err, OSError) and err.errno in WRITE_ERRNOS:
            raise JnsError(_unwritable(path, err)) from None
        if isinstance(err, JnsError) and str(tmp) in str(err):  # a write into the temporary (atomic_outputs)
            raise JnsError(str(err).replace(str(tmp), str(path))) from None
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
    """Write ``dataset`` as NetCDF4 atomically, without fill values on the data variables.

    A flat dataset (:func:`_is_flat`: the packing, wave and modes files) is written with netCDF4
    itself, the file xarray would write (read back identical, tested) at about half its cost;
    any other (spectrum files and cubes: non-dimension coordinates) by xarray."""
    attrs = {k: _netcdf_attr(v) for k, v in dataset.attrs.items()}
    with atomic_output(path) as tmp:
        try:
            if _is_flat(dataset):
                _write_flat(dataset, attrs, tmp)
            else:
                dataset = dataset.copy()
                dataset.attrs = attrs
                encoding = {
                    name: {"_FillValue": None}
                    for name in dataset.variables
                    if dataset[name].dtype.kind == "f"
                }
                dataset.to_netcdf(tmp, format="NETCDF4", engine="netcdf4", encoding=encoding)
        except (OSError, RuntimeError) as err:  # the netCDF library's own: "NetCDF: HDF error"
            reason = err.strerror if isinstance(err, OSError) else str(err)
            if isinstance(err, OSError) and err.errno in WRITE_ERRNOS or "NetCDF:" not in str(reason):
                raise
            raise OSError(
                errno.EIO, f"{reason} (a full disk, or a file system that cannot take it)"
            ) from None
        with netCDF4.Dataset(tmp) as written:  # read back before it replaces anything
            if set(written.variables) != set(dataset.variables):
                raise RuntimeError(f"{path}: the file written lacks variables of the dataset")


def _is_flat(dataset: xr.Dataset) -> bool:
    """Numbers and strings on named dimensions of nonzero size, with dimension coordinates only."""
    return (
        all(name in dataset.dims for name in dataset.coords)
        and all(variable.dtype.kind in "fiuU" for variable in dataset.variables.values())
        and all(size > 0 for size in dataset.sizes.values())
    )


def _write_flat(dataset: xr.Dataset, attrs: dict, path: Path) -> None:
    with netCDF4.Dataset(path, "w", format="NETCDF4") as nc:
        for dim, size in dataset.sizes.items():
            nc.createDimension(dim, size)
        for name, variable in dataset.variables.items():
            values = variable.values
            strings = values.dtype.kind == "U"  # variable-length strings, as xarray writes them
            written = nc.createVariable(name, str if strings else values.dtype, variable.dims)
            written.setncatts(variable.attrs)
            written[...] = values.astype(object) if strings else values
        nc.setncatts(attrs)


def write_cube(cube: xr.Dataset, path: str | os.PathLike, config: dict, title: str) -> None:
    """Write a cube with the provenance of the workflow ``config`` that made it and ``title``,
    and its ``dim`` attribute where it has one (a cube of 3D runs)."""
    dim = {"dim": cube.attrs["dim"]} if "dim" in cube.attrs else {}
    cube = cube.copy()
    cube.attrs = {**provenance(config), "title": title, **dim}
    write_dataset(cube, path)


def spatial_dim(dim: int) -> str:
    """The name of the spatial dimension of the files: the letters of its axes, ``xy`` (2D: the
    name every 2D file has) or ``xyz`` (3D)."""
    if dim not in DIMENSIONS:
        raise JnsError(f"a packing has 2 or 3 spatial axes, got {dim}")
    return AXES[:dim]


SPATIAL_DIMS = tuple(spatial_dim(dim) for dim in DIMENSIONS)


def packing_dataset(packing: Packing, config: dict) -> xr.Dataset:
    attrs = {**packing.attrs, **provenance(config)}
    axes = spatial_dim(len(packing.box))
    particle = "disk" if len(axes) == 2 else "sphere"
    return xr.Dataset(
        {
            "position": (
                ("particle", axes),
                packing.position,
                {"long_name": f"{particle} centre position", "units": "d"},
            ),
            "diameter": (
                ("particle",),
                packing.diameter,
                {"long_name": f"{particle} diameter", "units": "d"},
            ),
            "box": ((axes,), packing.box, {"long_name": "periodic box side lengths", "units": "d"}),
        },
        attrs=attrs,
    )


def write_packing(packing: Packing, path: str | os.PathLike, config: dict) -> None:
    write_dataset(packing_dataset(packing, config), path)


def read_packing(path: str | os.PathLike) -> Packing:
    """Read any file of the packing contract (attributes optional; :func:`jns.packings.physics.check_packing`):
    every command refuses a broken packing with the same one-line message."""
    path = Path(path)
    if not path.is_file():
        raise JnsError(f"packing file not found: {path}")
    try:
        with xr.open_dataset(path, engine="netcdf4") as ds:
            ds = ds.load()
    except (OSError, ValueError, RuntimeError) as err:
        raise JnsError(
            f"cannot read packing file {path}: not a NetCDF file ({str(err).splitlines()[0]})"
        ) from None
    axes = _file_axes(ds)
    for name, dims in (("position", ("particle", axes)), ("diameter", ("particle",)), ("box", (axes,))):
        if name not in ds.variables:
            raise JnsError(f"packing file {path} lacks the variable '{name}'")
        if ds[name].dims != dims:
            raise JnsError(f"packing file {path}: '{name}' has dims {ds[name].dims}, expected {dims}")
        if ds[name].dtype.kind not in "fiu":
            raise JnsError(f"packing file {path}: '{name}' must be numbers, got {ds[name].dtype}")
    if ds.sizes[axes] != len(axes):
        raise JnsError(
            f"packing file {path}: dimension '{axes}' has size {ds.sizes[axes]}, expected {len(axes)}"
        )
    attrs = {k: v.item() if isinstance(v, np.generic) else v for k, v in ds.attrs.items()}
    # the check's contact search is the packing's own (searched once per process)
    return checked_packing(
        ds["position"].values, ds["diameter"].values, ds["box"].values, f"packing file {path}", attrs
    )


def _file_axes(ds: xr.Dataset) -> str:
    """The spatial dimension a packing file's ``box`` is on, ``xy`` or ``xyz``; ``xy`` (the 2D
    contract, which the reader's messages then name) for a file whose box is on neither."""
    dims = ds["box"].dims if "box" in ds.variables else ()
    return dims[0] if len(dims) == 1 and dims[0] in SPATIAL_DIMS else "xy"


def damaged_file(path, reason: str) -> str:
    """The one-line message for a damaged file of the workflow: which file, and how to remake it."""
    return f"damaged file {path} ({reason}): delete it and rerun snakemake, which remakes it"


def in_full(run: xr.Dataset) -> xr.Dataset:
    """A run file's whole dataset, in memory (the default of :func:`reduce_runs`' ``extract``)."""
    return run.load()


def reduce_runs(paths, reduce, extract=in_full):
    """``reduce`` of ``extract`` of each per-run file of ``paths`` (one at a time, open while
    ``extract`` reads what it needs from it: by default all of it), or a one-line JnsError
    naming the damaged one: unreadable (truncated, not NetCDF) or lacking what ``reduce`` needs."""
    runs = []
    for path in paths:
        try:
            with xr.open_dataset(path, engine="netcdf4") as run:
                runs.append(extract(run))
        except (OSError, ValueError, RuntimeError) as err:
            raise JnsError(damaged_file(path, f"unreadable: {str(err).splitlines()[0]}")) from None
    try:
        return reduce(runs)
    except SharedCell as err:  # each file is sound alone: name both
        first, second = (paths[k] for k in err.runs)
        raise JnsError(f"{first} and {second}: {err}: delete the one that does not belong") from None
    except (KeyError, ValueError, TypeError):
        for path, run in zip(paths, runs):  # which one: the run that fails on its own
            try:
                reduce([run])
            except (KeyError, ValueError, TypeError) as err:
                raise JnsError(
                    damaged_file(path, f"lacks {err}" if isinstance(err, KeyError) else str(err))
                ) from None
        raise


def reduce_runs_or_exit(paths, reduce, label: str, extract=in_full):
    """:func:`reduce_runs` for the workflow's cube scripts: a damaged input is one line, in the
    rule's log and on the console, and exit 1."""
    import sys

    try:
        return reduce_runs(paths, reduce, extract)
    except JnsError as err:
        for stream in (sys.stderr, sys.__stderr__):  # the log, and the console
            print(f"jns {label}: {err}", file=stream)
        raise SystemExit(1) from None


def cube_from_runs(paths, reduce, path, config: dict, title: str, label: str, extract=in_full) -> xr.Dataset:
    """:func:`reduce_runs_or_exit` written as a cube (:func:`write_cube`)."""
    cube = reduce_runs_or_exit(paths, reduce, label, extract)
    write_cube(cube, path, config, title)
    return cube


def modes_dataset(modes, attrs: dict, config: dict, n_particles: int) -> xr.Dataset:
    """The modes file: dim ``mode``; eigenvectors (optional) as real and imaginary parts, on
    (mode, particle, the spatial axes: :func:`spatial_dim`)."""
    data = {
        "omega_hat": (
            ("mode",),
            modes.omega_hat,
            {"long_name": "mode angular frequency omega_i sqrt(m/kappa)", "units": "1"},
        ),
        "beta_hat": (
            ("mode",),
            modes.beta_hat,
            {"long_name": "mode decay rate beta_i sqrt(m/kappa)", "units": "1"},
        ),
        "backward_error": (
            ("mode",),
            modes.backward_error,
            {
                "long_name": "QEP backward error ||Q(lambda)v|| / ((|lambda|^2 + |lambda| gamma ||Gamma'|| + ||K'||) ||v||)",
                "units": "1",
            },
        ),
    }
    if modes.participation_ratio is not None:
        data["participation_ratio"] = (
            ("mode",),
            modes.participation_ratio,
            {"long_name": "participation ratio (sum |v_i|^2)^2 / (N sum |v_i|^4)", "units": "1"},
        )
    if modes.vectors is not None:
        dim = modes.vectors.shape[0] // n_particles
        shaped = modes.vectors.T.reshape(len(modes.eigenvalue), n_particles, dim)
        for part, values in (("real", shaped.real), ("imag", shaped.imag)):
            data[f"vector_{part}"] = (
                ("mode", "particle", spatial_dim(dim)),
                values,
                {"long_name": f"{part} part of the unit-norm mode displacement v_i", "units": "1"},
            )
    return xr.Dataset(data, attrs={**attrs, **provenance(config)})


def write_modes(modes, path, attrs: dict, config: dict, n_particles: int) -> None:
    write_dataset(modes_dataset(modes, attrs, config, n_particles), path)


def wave_dataset(
    x0, y0, amplitude, phase, n_cycles, snapshot, in_fit, attrs: dict, config: dict, slabs=None, z0=None
) -> xr.Dataset:
    """The per-run wave file: dims ``particle`` and ``component`` (x, y[, z]: the columns of
    ``amplitude``), and ``slab`` for the coherent and diffuse fields (``slabs``, a
    :class:`jns.waves.coherent.Slabs`). ``n_cycles`` is -1 for the frequency-domain solver (no
    time window). A 3D run also records ``z0``."""
    dim = np.shape(amplitude)[1]
    if (dim == 3) != (z0 is not None):
        raise JnsError(f"a wave file of {dim} components takes {'a' if dim == 3 else 'no'} z0")
    pc = ("particle", "component")
    data = {
        "x0": (
            ("particle",),
            x0,
            {"long_name": "initial x position (distance from the driven end)", "units": "d"},
        ),
        "y0": (("particle",), y0, {"long_name": "initial y position", "units": "d"}),
        "amplitude": (
            pc,
            amplitude,
            {"long_name": "steady-state displacement amplitude A_i (u = A cos(omega t + phi))", "units": "d"},
        ),
        "phase": (
            pc,
            phase,
            {"long_name": "steady-state phase phi_i (u = A cos(omega t + phi))", "units": "rad"},
        ),
        "n_cycles": (
            ("particle",),
            n_cycles,
            {"long_name": "whole drive periods in the DFT window (-1: not applicable)", "units": "1"},
        ),
        "snapshot": (
            pc,
            snapshot,
            {
                "long_name": "displacement from x0 at the last step (real part of U for the frequency solver)",
                "units": "d",
            },
        ),
        "in_fit": (
            ("particle",),
            in_fit.astype(np.int8),
            {"long_name": "1 if the particle is in the fit region of Appendix B", "units": "1"},
        ),
    }
    if z0 is not None:
        data["z0"] = (("particle",), z0, {"long_name": "initial z position", "units": "d"})
    if slabs is not None:
        data.update(slab_variables(slabs))
    return xr.Dataset(data, coords={"component": list(AXES[:dim])}, attrs={**attrs, **provenance(config)})


SLAB_VARIABLES = ("slab_x", "slab_count", "coherent_amplitude", "coherent_phase", "diffuse_rms")


def slab_variables(slabs) -> dict:
    """The slab fields as NetCDF variables (dims ``slab``, ``component``)."""
    sc = ("slab", "component")
    width = f"slabs of {slabs.width:g} d along x0"
    return {
        "slab_x": (
            ("slab",),
            slabs.x,
            {"long_name": f"mean x0 of the particles of each slab ({width}; NaN: empty)", "units": "d"},
        ),
        "slab_count": (
            ("slab",),
            slabs.count,
            {"long_name": "particles in the slab (usable ones only)", "units": "1"},
        ),
        "coherent_amplitude": (
            sc,
            np.abs(slabs.coherent),
            {"long_name": "|slab mean of U|: amplitude of the coherent (k_y = 0) field", "units": "d"},
        ),
        "coherent_phase": (
            sc,
            np.angle(slabs.coherent),
            {"long_name": "arg(slab mean of U), u = Re(U exp(i omega t))", "units": "rad"},
        ),
        "diffuse_rms": (
            sc,
            slabs.diffuse_rms,
            {"long_name": "rms of U minus its slab mean: amplitude of the diffuse field", "units": "d"},
        ),
    }


def read_slabs(dataset: xr.Dataset):
    """The :class:`jns.waves.coherent.Slabs` of a per-run wave file (None if it has none)."""
    from jns.waves.coherent import Slabs

    if not all(name in dataset for name in SLAB_VARIABLES):
        return None
    coherent = dataset["coherent_amplitude"].values * np.exp(1j * dataset["coherent_phase"].values)
    return Slabs(
        float(dataset.attrs["slab_width"]),
        dataset["slab_x"].values,
        dataset["slab_count"].values.astype(np.int64),
        coherent,
        dataset["diffuse_rms"].values,
    )


def write_wave(path, *args, **kwargs) -> None:
    write_dataset(wave_dataset(*args, **kwargs), path)


def spectrum_dataset(result, attrs: dict, config: dict) -> xr.Dataset:
    """The spectrum file: dims ``direction`` (x, y[, z], and average for a square or cubic
    box), ``n`` (the harmonic, k = 2 pi n / L) and ``omega_hat``; the fitted lines per
    (direction, n). A 3D file also records ``displacement_axis(direction)``, the axis e_k moves
    along for each direction (jns.modes.spectrum.displacement_axis; in 2D the layout of the
    files before 3D, whose axes the polarization alone gives)."""
    dn = ("direction", "n")
    lines = {
        "omega_spectral": (result.table("omega"), "line centre Omega of the damped-oscillator fit", "1"),
        "beta_spectral": (
            result.table("beta"),
            "line half width beta above the broadening epsilon Omega (amplitude decay rate in time)",
            "1",
        ),
        "damping_spectral": (
            result.table("damping"),
            "damping part d beta / d gamma_hat: the damping rate per unit gamma_hat of the line's modes",
            "1",
        ),
        "amplitude_spectral": (result.table("amplitude"), "line amplitude a of the fit", "1"),
        "r2_spectral": (result.table("r2"), "R^2 of the line fit in its window", "1"),
        "resolved_spectral": (
            result.table("resolved"),
            "1 if the whole half width beta + epsilon Omega spans a step of the frequency grid",
            "1",
        ),
        "c_spectral": (result.table("omega") / result.k, "phase speed Omega / k", "1"),
        "group_velocity": (result.group_velocity, "group velocity d Omega / d k", "1"),
        "alpha_spectral": (result.alpha, "spatial attenuation beta / v_g", "1"),
    }
    data = {
        name: (dn, values, {"long_name": long_name, "units": units})
        for name, (values, long_name, units) in lines.items()
    }
    data["S"] = (
        ("direction", "n", "omega_hat"),
        result.spectrum,
        {
            "long_name": "Im[e_k^H (K' - omega^2 (1 + 2 i epsilon) - i omega gamma_hat Gamma')^-1 e_k], "
            "epsilon = broadening",
            "units": "1",
        },
    )
    coords = {
        "direction": result.directions,
        "n": np.arange(1, result.k.shape[1] + 1),
        "omega_hat": result.omegas,
        "k_hat": (dn, result.k, {"long_name": "wavenumber k d = 2 pi n / L", "units": "1"}),
    }
    axes = [d for d in result.directions if d != "average"]
    if len(axes) == 3:
        data["displacement_axis"] = (
            ("direction",),
            result.displacement,
            {"long_name": "axis of the plane wave's displacement (average: the axes averaged)", "units": "1"},
        )
    dataset = xr.Dataset(data, coords=coords, attrs={**attrs, **provenance(config)})
    dataset["n"].attrs.update(long_name="harmonic of the box: k = 2 pi n / L", units="1")
    dataset["omega_hat"].attrs.update(long_name="drive angular frequency omega sqrt(m / kappa)", units="1")
    box = "square" if len(axes) == 2 else "cubic"
    dataset["direction"].attrs.update(
        long_name=f"direction of k: {', '.join(axes)}, or their average ({box} boxes)", units="1"
    )
    return dataset


def write_spectrum(result, path, attrs: dict, config: dict) -> None:
    write_dataset(spectrum_dataset(result, attrs, config), path)


def remove_stale_temporaries(paths) -> None:
    """Delete what an earlier writer of ``paths`` killed by SIGKILL (which runs no clean-up) left
    beside them: :func:`atomic_output`'s hidden ``.{name}.*.tmp``; a rerun would keep them."""
    import glob

    for path in map(Path, paths):
        for stale in path.parent.glob(f".{glob.escape(path.name)}.*.tmp"):
            with contextlib.suppress(FileNotFoundError):
                stale.unlink()
