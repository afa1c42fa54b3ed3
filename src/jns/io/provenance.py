"""What made a file: the config, jns' version and commit, the packages' versions.

Free of timestamps and host names, so equal inputs give byte-identical files.
"""

from __future__ import annotations

import json
import platform
import subprocess
from functools import cache
from importlib import metadata
from pathlib import Path

import jns

PROVENANCE_PACKAGES = ("lammps", "numpy", "scipy", "xarray", "netCDF4", "mpich")


@cache
def _git_commit() -> str:
    root = Path(jns.__file__).resolve().parents[2]  # the repository: src/jns/__init__.py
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
