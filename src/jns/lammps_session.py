"""The one place that imports LAMMPS.

The PyPI ``lammps`` wheel links against ``libmpi.so.12``, which the pip ``mpich``
package installs into ``<prefix>/lib``, a folder the dynamic loader does not search.
Loading it once with ``RTLD_GLOBAL`` before ``import lammps`` satisfies the link.
Physics modules never import LAMMPS; orchestration modules call :func:`new_lammps`.
"""

from __future__ import annotations

import contextlib
import ctypes
import hashlib
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
from functools import cache
from pathlib import Path

from jns.errors import JnsError

LAMMPS_TEMPLATES = Path(__file__).resolve().parents[2] / "lammps_inputs"
PLUGIN_SOURCES = Path(__file__).resolve().parent / "plugins"


@cache
def _lammps_module():
    libmpi = Path(sys.prefix) / "lib" / "libmpi.so.12"
    if not libmpi.exists():
        raise JnsError(
            f"libmpi.so.12 not found at {libmpi}: install the pip 'mpich' package in this environment"
        )
    ctypes.CDLL(str(libmpi), mode=ctypes.RTLD_GLOBAL)
    import lammps

    return lammps


def new_lammps(threads: int = 1):
    """A quiet serial LAMMPS instance (no log file, no screen output).

    ``threads`` sets the OpenMP thread count for ``/omp`` styles.
    """
    lammps = _lammps_module()
    args = ["-log", "none", "-screen", "none", "-nocite"]
    if threads > 1:
        args += ["-pk", "omp", str(threads)]
    return lammps.lammps(cmdargs=args)


@contextlib.contextmanager
def stop_on_signal(lmp):
    """Make SIGINT and SIGTERM stop ``lmp``'s run instead of raising inside a Python callback
    (where ctypes would print and drop the exception, and the run would go on).

    Yields ``check``: call it after each ``run``; it re-delivers a signal received meanwhile to
    the handlers outside this block (KeyboardInterrupt, or termination). Off the main thread
    (no signal handlers there) ``check`` does nothing.
    """
    received = []

    def stop(signum, _frame):
        received.append(signum)
        lmp.force_timeout()  # a soft stop at the next step

    if threading.current_thread() is not threading.main_thread():
        yield lambda: None
        return
    previous = {
        signum: signal.signal(signum, stop)
        for signum in (signal.SIGINT, signal.SIGTERM)
        if signal.getsignal(signum) is not signal.SIG_IGN
    }  # an ignored signal stays ignored

    def restore():
        for signum, handler in previous.items():
            signal.signal(signum, handler)

    def check():
        if received:
            restore()
            signal.raise_signal(received.pop(0))

    try:
        yield check
    finally:
        restore()
        if received:  # arrived after the last check
            signal.raise_signal(received[0])


def template(name: str, **parameters) -> str:
    """The LAMMPS input ``lammps_inputs/<name>.in`` with ``{placeholders}`` filled."""
    path = LAMMPS_TEMPLATES / f"{name}.in"
    return path.read_text().format(**parameters)


@cache
def plugin_library(name: str) -> Path:
    """The LAMMPS plugin ``src/jns/plugins/<name>.cpp``, compiled against the wheel's own headers.

    Built once per source and LAMMPS version into ``<prefix>/share/jns/plugins`` (so a fresh
    virtual environment rebuilds it), with ``$CXX`` or ``g++``; about a second.
    """
    source = PLUGIN_SOURCES / f"{name}.cpp"
    package = Path(_lammps_module().__file__).parent
    version = lammps_date()
    digest = hashlib.sha256(source.read_bytes() + version.encode()).hexdigest()[:12]
    target = Path(sys.prefix) / "share" / "jns" / "plugins" / f"{name}-{digest}.so"
    if target.exists():
        return target
    compiler = os.environ.get("CXX") or shutil.which("g++")
    if not compiler:
        raise JnsError(f"the LAMMPS plugin '{name}' needs a C++ compiler: install g++ or set CXX")
    target.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=target.parent) as folder:
        built = Path(folder) / target.name
        command = [
            compiler,
            "-O2",
            "-std=c++17",
            "-shared",
            "-fPIC",
            f'-DJNS_LAMMPS_VERSION="{version}"',
            f"-I{package / 'include' / 'lammps'}",
            f"-I{Path(sys.prefix) / 'include'}",
            str(source),
            "-o",
            str(built),
        ]
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode:
            raise RuntimeError(f"building the LAMMPS plugin {name} failed:\n{result.stderr}")
        os.replace(built, target)
    return target


def lammps_date() -> str:
    """The LAMMPS release date string (e.g. '22 Jul 2025') that plugins must declare."""
    lmp = new_lammps()
    try:
        number = str(lmp.version())  # e.g. 20250722
    finally:
        lmp.close()
    months = "Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec".split()
    return f"{int(number[6:])} {months[int(number[4:6]) - 1]} {number[:4]}"


def load_plugin(lmp, name: str) -> None:
    """Load a jns LAMMPS plugin into ``lmp``."""
    lmp.command(f"plugin load {plugin_library(name)}")
