"""Benchmark: the default config's frequency-domain grid through the workflow, on 2 cores.

In a scratch copy of the workflow (config/config.yaml as it is), Snakemake first makes the
packings the frequency-domain sweeps read (not timed), then runs every sweep job (one per
packing: the paper's grid on N = 400 tiles, 3 seeds, both polarizations, and the other tile
sizes), ``snakemake --cores 2 --scheduler greedy`` with the sweeps' rule names as targets,
timed. Target: at most 10 minutes of wall time (wall / 600 s <= 1). Beside it, the sum of the
jobs' own wall times (Snakemake's benchmark files): wall / (sum / 2) near 1 means both cores
stayed busy to the end.

Usage: python bench/bench_frequency_grid.py [--keep DIR]   (--keep: work in DIR and leave it)
"""

import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET_SECONDS = 600.0


def snakemake(workdir: Path, *args: str) -> str:
    command = [sys.executable, "-m", "snakemake", *args]
    # the rules call `jns`: this interpreter's environment first
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}"}
    return subprocess.run(command, cwd=workdir, env=env, check=True, capture_output=True, text=True).stdout


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", type=Path, help="work in this (new) folder and leave it")
    args = parser.parse_args()
    workdir = args.keep or Path(tempfile.mkdtemp(prefix="jns-bench-grid-"))
    try:
        for name in ("Snakefile", "workflow", "config", "scripts"):
            source = ROOT / name
            (shutil.copytree if source.is_dir() else shutil.copy)(source, workdir / name)
        sweeps = [r for r in snakemake(workdir, "--list-rules").split() if r.startswith("wave_frequency_")]
        start = time.perf_counter()
        snakemake(workdir, "--cores", "2", *sweeps, "--omit-from", *sweeps)
        print(
            f"{len(sweeps)} sweep jobs; their packings made in {time.perf_counter() - start:.0f} s (not timed)"
        )
        start = time.perf_counter()
        snakemake(workdir, "--cores", "2", "--scheduler", "greedy", *sweeps)
        wall = time.perf_counter() - start
        jobs = 0.0
        for path in (workdir / "benchmarks" / "waves" / "frequency").glob("*.tsv"):
            with path.open() as table:
                jobs += sum(float(row["s"]) for row in csv.DictReader(table, delimiter="\t"))
        runs = len(list((workdir / "results" / "waves" / "frequency").rglob("*.nc")))
        print(
            f"frequency grid through the workflow: {wall:.0f} s wall on 2 cores, {runs} run files; "
            f"wall / {TARGET_SECONDS:.0f} s {wall / TARGET_SECONDS:.2f} (target <= 1); "
            f"jobs' own wall times {jobs:.0f} s, wall / (jobs / 2) {wall / (jobs / 2):.2f}"
        )
    finally:
        if not args.keep:
            shutil.rmtree(workdir, ignore_errors=True)


if __name__ == "__main__":
    main()
