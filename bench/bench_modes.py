"""Benchmark: damped-mode solvers, wall time and peak memory, one packing each.

* Dense, N = 400 and 1000 (every mode), against LAPACK's own ``eig`` (with eigenvectors) on
  the same real companion matrix, timed in the same process, alternating ``DENSE_REPEATS``
  times, each the fastest of its runs: target ratio <= 1.2.
* Contour, N = 16000 with omega_max = 0.1 (the paper's Fig. 3(a): gamma_hat = 0.001,
  P_hat = 0.005), on 2 worker processes, against one ARPACK shift-invert call for the undamped
  modes in the same window (``eigsh`` on K', sigma just below 0, k = the mode count + 20), run
  right after it on the same packing. Targets on 2 cores: at most 60 s and 3 GB, and ARPACK
  time / contour time at least 1.

Each case runs in its own process so that its peak memory (ru_maxrss) is its own. The N = 16000
packing (about 2 minutes to make) is cached in the temporary folder, keyed by N, P_hat and seed.
Each line also gives the case's CPU seconds (its processes', workers included): on a busy
machine the fairer comparison.
Usage: python bench/bench_modes.py [--quick | --contour-only]   (--quick skips N = 16000,
--contour-only runs N = 16000 alone)
"""

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

CHILD = r"""
import json, resource, sys, time
from pathlib import Path
import numpy as np
import scipy.linalg as la
import scipy.sparse.linalg as spla
from jns.io import read_packing, write_packing
from jns.matrices import damping_matrix, stiffness_matrix
from jns.modes.qep import deflation_basis, dense_modes
from jns.modes.contour import contour_modes
from jns.packings.generator import generate_packing
n, p_hat, gamma_hat, method, cache = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
if Path(cache).exists():
    packing = read_packing(cache)
else:
    packing = generate_packing(n, p_hat, 1)
    write_packing(packing, cache, {"command": "packing", "N": n, "P_hat": p_hat, "seed": 1, "aspect": 1.0})
contacts = packing.contacts()
k, g = stiffness_matrix(contacts, packing.n), damping_matrix(contacts, packing.n)
out = {}
start = time.perf_counter()
if method == "dense":  # alternating, each the fastest of its runs (the machine is noisy)
    out["seconds"] = out["reference_seconds"] = float("inf")
    basis = deflation_basis(k.shape[0], packing.dim)  # the same real companion matrix as dense_modes'
    k_red, g_red, m = basis.T @ (k @ basis), basis.T @ (g @ basis), basis.shape[1]
    for _ in range(int(sys.argv[6])):
        start = time.perf_counter()
        modes = dense_modes(k, g, gamma_hat, keep_vectors=False, dim=packing.dim)
        out["seconds"] = min(out["seconds"], time.perf_counter() - start)
        companion = np.block([[-gamma_hat * g_red, -k_red], [np.eye(m), np.zeros((m, m))]])
        start = time.perf_counter()
        la.eig(companion, overwrite_a=True, check_finite=False)
        out["reference_seconds"] = min(out["reference_seconds"], time.perf_counter() - start)
elif method == "contour":
    modes = contour_modes(k, g, gamma_hat, 0.1, keep_vectors=False, workers=2, dim=packing.dim)
    out["seconds"] = time.perf_counter() - start
else:  # ARPACK shift-invert on K' for the undamped modes below omega = 0.1 (k = count + 20)
    count = int(sys.argv[6])
    mu = spla.eigsh(k, k=count + 20, sigma=-1e-6, which="LM", return_eigenvectors=True)[0]
    out["seconds"] = time.perf_counter() - start
    out["modes"] = int(np.sum((mu > 1e-9) & (mu < 0.01)))
if method != "arpack":
    out.update(modes=len(modes.eigenvalue), worst=float(modes.backward_error.max()),
               eigenvalues=modes.info.get("n_eigenvalues_inside", modes.info.get("n_eigenvalues")))
usage = [resource.getrusage(who) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)]
out["peak_gb"] = sum(u.ru_maxrss for u in usage) / 2**20  # the contour's worker processes count too
out["cpu_seconds"] = sum(u.ru_utime + u.ru_stime for u in usage)  # a busy machine's fairer measure
print(json.dumps(out))
"""


DENSE_REPEATS = 2  # dense and LAPACK alternate, each keeps its fastest


def run(n, method, *extra):
    cache = Path(tempfile.gettempdir()) / f"jns-bench-packing-N{n}-P0.005-seed1.nc"
    out = subprocess.run(
        [sys.executable, "-c", CHILD, str(n), "0.005", "0.001", method, str(cache), *map(str, extra)],
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    cases = parser.add_mutually_exclusive_group()
    cases.add_argument("--quick", action="store_true", help="skip N = 16000")
    cases.add_argument("--contour-only", action="store_true", help="only N = 16000 (contour and ARPACK)")
    args = parser.parse_args()
    print(
        f"{'N':>6} {'method':>8} {'seconds':>8} {'peak GB':>8} {'modes':>6} {'eigenvalues':>11} {'worst err':>9}  ratios"
    )
    for n in () if args.contour_only else (400, 1000):
        r = run(n, "dense", DENSE_REPEATS)
        print(
            f"{n:6d} {'dense':>8} {r['seconds']:8.1f} {r['peak_gb']:8.2f} {r['modes']:6d} {r['eigenvalues']:11d} "
            f"{r['worst']:9.1e}  dense / LAPACK eig {r['seconds'] / r['reference_seconds']:.2f} "
            f"(LAPACK {r['reference_seconds']:.1f} s; target <= 1.2)",
            flush=True,
        )
    if args.quick:
        return
    r = run(16000, "contour")
    print(
        f"{16000:6d} {'contour':>8} {r['seconds']:8.1f} {r['peak_gb']:8.2f} {r['modes']:6d} {r['eigenvalues']:11d} "
        f"{r['worst']:9.1e}  t / 60 s {r['seconds'] / 60:.2f}, peak / 3 GB {r['peak_gb'] / 3:.2f} (targets <= 1); "
        f"{r['cpu_seconds']:.0f} CPU s",
        flush=True,
    )
    a = run(16000, "arpack", r["modes"])
    print(
        f"{16000:6d} {'ARPACK':>8} {a['seconds']:8.1f} {a['peak_gb']:8.2f} {a['modes']:6d} {'':>11} {'':>9}  "
        f"ARPACK / contour {a['seconds'] / r['seconds']:.2f} (target >= 1); {a['cpu_seconds']:.0f} CPU s",
        flush=True,
    )


if __name__ == "__main__":
    main()
