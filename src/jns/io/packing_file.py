"""The packing file (NetCDF4, one packing): its contract, writer and reader.

Dims ``particle`` and the spatial axes, named by their letters (:func:`spatial_dim`: ``xy`` of
size 2 for disks, ``xyz`` of size 3 for spheres); ``position(particle, xy)`` wrapped into
[0, box), ``diameter(particle)``, ``box(xy)``, all float64 in units of d; attributes describe
the packing but are never required by a reader. The 2D name is the one every 2D file has had,
so 2D files, old and new, are the same files.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import xarray as xr

from jns.errors import JnsError
from jns.io.netcdf import write_dataset
from jns.io.provenance import provenance
from jns.packings.physics import Packing, checked_packing
from jns.space import AXES, DIMENSIONS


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
