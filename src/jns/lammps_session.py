"""The one place that imports LAMMPS.

The PyPI ``lammps`` wheel links against ``libmpi.so.12``, which the pip ``mpich``
package installs into ``<prefix>/lib``, a folder the dynamic loader does not search.
Loading it once with ``RTLD_GLOBAL`` before ``import lammps`` satisfies the link.
Physics modules never import LAMMPS; orchestration modules call :func:`new_lammps`.
"""

from __future__ import annotations

import ctypes
import sys
from functools import cache
from pathlib import Path

from jns.errors import JnsError

LAMMPS_TEMPLATES = Path(__file__).resolve().parents[2] / "lammps_inputs"


@cache
def _lammps_module():
    libmpi = Path(sys.prefix) / "lib" / "libmpi.so.12"
    if not libmpi.exists():
        raise JnsError(f"libmpi.so.12 not found at {libmpi}: install the pip 'mpich' package in this environment")
    ctypes.CDLL(str(libmpi), mode=ctypes.RTLD_GLOBAL)
    import lammps  # noqa: PLC0415  (must follow the preload)

    return lammps


def lammps_version() -> str:
    """Version of the LAMMPS library, as an integer date string (e.g. '20250722')."""
    lmp = new_lammps()
    try:
        return str(lmp.version())
    finally:
        lmp.close()


def new_lammps(threads: int = 1):
    """A quiet serial LAMMPS instance (no log file, no screen output).

    ``threads`` sets the OpenMP thread count for ``/omp`` styles.
    """
    lammps = _lammps_module()
    args = ["-log", "none", "-screen", "none", "-nocite"]
    if threads > 1:
        args += ["-pk", "omp", str(threads)]
    return lammps.lammps(cmdargs=args)


def template(name: str, **parameters) -> str:
    """The LAMMPS input ``lammps_inputs/<name>.in`` with ``{placeholders}`` filled."""
    path = LAMMPS_TEMPLATES / f"{name}.in"
    return path.read_text().format(**parameters)
