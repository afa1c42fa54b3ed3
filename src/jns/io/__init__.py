"""jns' files (NetCDF4): the packing file, the per-run files of the modes, waves and spectra,
and the cubes made of them.

By job: :mod:`~jns.io.packing_file` and :mod:`~jns.io.run_files`, the files' contracts and
writers; :mod:`~jns.io.netcdf`, the NetCDF4 writer; :mod:`~jns.io.outputs`, the output paths'
checks and atomic writes; :mod:`~jns.io.provenance`, what made a file;
:mod:`~jns.io.reduction`, per-run files into cubes. The package exports each file's reader and
writer.
"""

from jns.io.netcdf import write_cube
from jns.io.packing_file import read_packing, spatial_dim, write_packing
from jns.io.run_files import read_slabs, write_modes, write_spectrum, write_wave

__all__ = [
    "read_packing",
    "read_slabs",
    "spatial_dim",
    "write_cube",
    "write_modes",
    "write_packing",
    "write_spectrum",
    "write_wave",
]
