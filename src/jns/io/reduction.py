"""Per-run files reduced into cubes: each file read in turn (or by a few processes), a damaged one
named in one line."""

from __future__ import annotations

import functools
import multiprocessing
from concurrent.futures import ProcessPoolExecutor

import xarray as xr

from jns.errors import JnsError, SharedCell
from jns.io.netcdf import write_cube


def damaged_file(path, reason: str) -> str:
    """The one-line message for a damaged file of the workflow: which file, and how to remake it."""
    return f"damaged file {path} ({reason}): delete it and rerun snakemake, which remakes it"


def in_full(run: xr.Dataset) -> xr.Dataset:
    """A run file's whole dataset, in memory (the default of :func:`reduce_runs`' ``extract``)."""
    return run.load()


def read_run(path, extract=in_full, read=None):
    """``extract`` of the per-run file ``path`` open in xarray, or ``read`` of ``path`` when
    given; a JnsError naming the file if it is unreadable (truncated, not NetCDF)."""
    try:
        if read is not None:
            return read(path)
        with xr.open_dataset(path, engine="netcdf4") as run:
            return extract(run)
    except (OSError, ValueError, RuntimeError) as err:
        raise JnsError(damaged_file(path, f"unreadable: {str(err).splitlines()[0]}")) from None


def reduce_runs(paths, reduce, extract=in_full, read=None, workers: int = 1):
    """``reduce`` of ``extract`` of each per-run file of ``paths`` (one at a time, open while
    ``extract`` reads what it needs from it: by default all of it), or a one-line JnsError
    naming the damaged one: unreadable (truncated, not NetCDF) or lacking what ``reduce`` needs.
    ``read``: a function of a path that reads what ``reduce`` needs itself, in place of
    xarray's open and ``extract`` (e.g. :func:`jns.io.run_files.read_wave_summary`). With
    ``workers`` above 1, that many forked processes read the files (``extract`` and ``read``
    picklable by name: module-level functions), in the same order."""
    reader = functools.partial(read_run, extract=extract, read=read)
    if workers > 1 and len(paths) > 1:
        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("fork")) as pool:
            runs = list(pool.map(reader, paths, chunksize=max(1, len(paths) // (8 * workers))))
    else:
        runs = [reader(path) for path in paths]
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


def reduce_runs_or_exit(paths, reduce, label: str, extract=in_full, read=None, workers: int = 1):
    """:func:`reduce_runs` for the workflow's cube scripts: a damaged input is one line, in the
    rule's log and on the console, and exit 1."""
    import sys

    try:
        return reduce_runs(paths, reduce, extract, read, workers)
    except JnsError as err:
        for stream in (sys.stderr, sys.__stderr__):  # the log, and the console
            print(f"jns {label}: {err}", file=stream)
        raise SystemExit(1) from None


def cube_from_runs(paths, reduce, path, config: dict, title: str, label: str, extract=in_full) -> xr.Dataset:
    """:func:`reduce_runs_or_exit` written as a cube (:func:`write_cube`)."""
    cube = reduce_runs_or_exit(paths, reduce, label, extract)
    write_cube(cube, path, config, title)
    return cube
