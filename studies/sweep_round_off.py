"""How far a code change moves the frequency-domain sweep of bench/bench_wave_sweep.py: the same
78 runs (N = 400 tile, P_hat = 0.02, 39 drives, both polarizations) computed in-process by the
jns of two source trees, compared run by run: the channel (tiles), the amplitudes, and every
finite float attribute (largest relative differences listed).

Usage: python studies/sweep_round_off.py SRC_A SRC_B   (e.g. the src/ of a worktree at an older
commit, made with `git worktree add /tmp/old <commit>`, and ./src)
"""

import os
import pickle
import subprocess
import sys
import tempfile

import numpy as np

SWEEP = r"""
import os, pickle, sys
os.environ.setdefault("OMP_NUM_THREADS", "1")
import jns.waves.run as run
from jns.packings.generator import generate_packing
from jns.plan import wave_omega_hat
ratios = (0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 10.0)
drives = [(g, wave_omega_hat(0.02, r)) for g in (0.001, 0.03, 0.25) for r in ratios if wave_omega_hat(0.02, r) <= 2.0]
out = {}
for i, results in run.run_sweep(generate_packing(400, 0.02, 1), ("compression", "shear"), drives, run.Settings(solver="frequency")):
    for pol, r in results.items():
        out[i, pol] = (r.amplitude, {k: v for k, v in r.attrs.items() if k != "wall_seconds"})
pickle.dump(out, open(sys.argv[1], "wb"))
"""


def sweep(source: str, path: str) -> dict:
    env = {**os.environ, "PYTHONPATH": os.path.abspath(source)}
    subprocess.run([sys.executable, "-c", SWEEP, path], check=True, env=env)
    with open(path, "rb") as f:
        return pickle.load(f)


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        a, b = (
            sweep(src, os.path.join(folder, f"{k}.pkl"))
            for k, src in (("a", sys.argv[1]), ("b", sys.argv[2]))
        )
    same_channels = all(a[key][1]["tiles"] == b[key][1]["tiles"] for key in a)
    amplitude = max(
        np.max(np.abs(a[key][0] - b[key][0])) / np.max(np.abs(a[key][0]))
        for key in a
        if a[key][1]["tiles"] == b[key][1]["tiles"]
    )
    worst = {}
    for key in a:
        for name, value in a[key][1].items():
            other = b[key][1].get(name)
            if isinstance(value, float) and isinstance(other, float) and np.isfinite([value, other]).all():
                change = abs(value - other) / max(abs(value), 1e-300)
                if change > worst.get(name, (0.0,))[0]:
                    worst[name] = (change, key)
    print(f"{len(a)} runs; the same channel in every run: {same_channels}")
    print(f"largest amplitude difference / largest amplitude: {amplitude:.2e}")
    for name, (change, key) in sorted(worst.items(), key=lambda item: -item[1][0])[:8]:
        print(f"  {name}: {change:.2e} relative (run {key})")


if __name__ == "__main__":
    main()
