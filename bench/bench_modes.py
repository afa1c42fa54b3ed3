"""Benchmark: damped-mode solvers, wall time and peak memory, one packing each.

Prints dense N = 400 and N = 1000 (all modes), and contour N = 16000 with omega_max = 0.1
(its eigenvalue count), at gamma_hat = 0.001 and P_hat = 0.005 (the paper's Fig. 3(a)).
Target for the contour N = 16000 run on 2 cores: under 300 s and under 6 GB; the ratios
time / 300 s and peak / 6 GB are printed (below 1 meets the target). Each case runs in its
own process so that its peak memory (ru_maxrss of the child) is its own.
Usage: python bench/bench_modes.py [--quick]   (--quick skips N = 16000)
"""

import argparse
import json
import subprocess
import sys

CHILD = r"""
import json, resource, sys, time
from jns.packing_generator import generate_packing
from jns.matrices import damping_matrix, stiffness_matrix
from jns.modes import contour_modes, dense_modes
n, p_hat, gamma_hat, method = int(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
packing = generate_packing(n, p_hat, 1)
contacts = packing.contacts()
k, g = stiffness_matrix(contacts, packing.n), damping_matrix(contacts, packing.n)
start = time.perf_counter()
if method == "dense":
    modes = dense_modes(k, g, gamma_hat, keep_vectors=False)
else:
    modes = contour_modes(k, g, gamma_hat, 0.1, keep_vectors=False)
seconds = time.perf_counter() - start
print(json.dumps({"seconds": seconds, "modes": len(modes.eigenvalue), "worst": float(modes.backward_error.max()),
                  "eigenvalues": modes.info.get("n_eigenvalues_inside", modes.info.get("n_eigenvalues")),
                  "peak_gb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20}))
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="skip N = 16000")
    args = parser.parse_args()
    cases = [(400, "dense"), (1000, "dense")] + ([] if args.quick else [(16000, "contour")])
    print(f"{'N':>6} {'method':>8} {'seconds':>8} {'peak GB':>8} {'modes':>6} {'eigenvalues':>11} {'worst err':>9} "
          f"{'t/300s':>7} {'mem/6GB':>7}")
    for n, method in cases:
        out = subprocess.run([sys.executable, "-c", CHILD, str(n), "0.005", "0.001", method],
                             capture_output=True, text=True, check=True)
        r = json.loads(out.stdout.strip().splitlines()[-1])
        ratios = f"{r['seconds'] / 300:7.3f} {r['peak_gb'] / 6:7.3f}" if method == "contour" else f"{'':>7} {'':>7}"
        print(f"{n:6d} {method:>8} {r['seconds']:8.1f} {r['peak_gb']:8.2f} {r['modes']:6d} {r['eigenvalues']:11d} "
              f"{r['worst']:9.1e} {ratios}", flush=True)


if __name__ == "__main__":
    main()
