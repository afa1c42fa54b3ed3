"""Benchmark: CPU time of the default study's long packings, a base commit's generator beside this tree's.

Every long packing of a config's ``long_channels`` (default config/config.yaml: N = 400 wide,
850 d long, seven P_hat, seed 1) is made twice, by the generator of ``--base`` (a git ref,
exported with ``git archive``) and by the one of this tree, each in its own process (one
thread; CPU seconds, which a loaded machine inflates little). One row per packing: CPU time,
FIRE steps, phi, z and P_hat of both, and the CPU ratio this / base; last, the ratio of the sums.
``--jobs 2`` runs the base and this tree's packing of a row at once (both on the same loaded machine).
Usage: python bench/bench_long_packings.py [--base main] [--config config/config.yaml] [--jobs 1|2]
[--p-hat P ...]
"""

import argparse
import json
import os
import subprocess
import sys
import tarfile
import tempfile
from concurrent.futures import ThreadPoolExecutor
from io import BytesIO
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# one packing in a child process: its CPU seconds and attributes as one JSON line
CHILD = """
import json, os, sys, time
os.environ["OMP_NUM_THREADS"] = "1"
from jns.packings.generator import generate_packing
n, p_hat, seed, aspect = json.loads(sys.argv[1])
cpu = time.process_time()
packing = generate_packing(n, p_hat, seed, aspect=aspect)
attrs = {k: packing.attrs[k] for k in ("phi", "z_mean", "P_hat", "fire_steps")}
print(json.dumps({"cpu": time.process_time() - cpu, **attrs}))
"""


def export(ref: str, into: Path) -> Path:
    """The tree of ``ref`` (its src and lammps_inputs) unpacked into ``into``."""
    tar = subprocess.run(
        ["git", "-C", str(ROOT), "archive", ref, "src", "lammps_inputs"], capture_output=True
    )
    if tar.returncode:
        print(f"bench_long_packings: git archive {ref}: {tar.stderr.decode().strip()}", file=sys.stderr)
        sys.exit(2)
    tarfile.open(fileobj=BytesIO(tar.stdout)).extractall(into, filter="data")
    return into


def packing(tree: Path, run: tuple) -> dict:
    """CPU seconds and attributes of one packing (n, P_hat, seed, aspect) by the generator in ``tree``."""
    env = {**os.environ, "PYTHONPATH": str(tree / "src"), "OMP_NUM_THREADS": "1"}
    child = subprocess.run(
        [sys.executable, "-c", CHILD, json.dumps(run)], env=env, capture_output=True, text=True, check=True
    )
    return json.loads(child.stdout.splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--base", default="main", help="git ref of the generator to compare against")
    parser.add_argument("--config", default=str(ROOT / "config" / "config.yaml"))
    parser.add_argument("--jobs", type=int, choices=(1, 2), default=1)
    parser.add_argument("--p-hat", type=float, nargs="+", help="only these P_hat of the config")
    args = parser.parse_args()
    from jns.config import load_config
    from jns.plan import long_packing_runs

    runs = [
        (r["N"] * r["aspect"], r["P_hat"], r["seed"], float(r["aspect"]))
        for r in long_packing_runs(load_config(args.config))
    ]
    runs = [run for run in runs if args.p_hat is None or run[1] in args.p_hat]
    sums = [0.0, 0.0]
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(args.jobs) as pool:
        trees = (export(args.base, Path(tmp)), ROOT)
        print(f"long packings of {args.config}: base {args.base} against this tree ({ROOT})")
        print(
            f"{'disks':>6} {'P_hat':>6} {'aspect':>6} | {'base CPU s':>10} {'FIRE':>7} | {'this CPU s':>10} "
            f"{'FIRE':>7} | {'ratio':>5} | {'d phi':>9} {'d z':>7} {'P_hat base':>10} {'P_hat this':>10}"
        )
        for run in runs:
            base, this = pool.map(packing, trees, (run, run))
            sums[0] += base["cpu"]
            sums[1] += this["cpu"]
            print(
                f"{run[0]:6d} {run[1]:6g} {run[3]:6g} | {base['cpu']:10.1f} {base['fire_steps']:7d} | "
                f"{this['cpu']:10.1f} {this['fire_steps']:7d} | {this['cpu'] / base['cpu']:5.2f} | "
                f"{this['phi'] - base['phi']:9.2e} {this['z_mean'] - base['z_mean']:7.4f} "
                f"{base['P_hat']:10.5g} {this['P_hat']:10.5g}",
                flush=True,
            )
    print(f"summed: base {sums[0]:.1f} s, this {sums[1]:.1f} s, ratio {sums[1] / sums[0]:.2f}")


if __name__ == "__main__":
    main()
