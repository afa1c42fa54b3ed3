"""NetCDF4 writing: a dataset written atomically without fill values, a flat one by netCDF4
itself; a cube with its provenance."""

from __future__ import annotations

import errno
import json
import os
from pathlib import Path

import netCDF4
import numpy as np
import xarray as xr

from jns.io.outputs import WRITE_ERRNOS, atomic_output
from jns.io.provenance import provenance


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
