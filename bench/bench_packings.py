"""Benchmark: wall time of `generate_packing` on one core, against the targets of issue 2.

Targets: N = 400 under 5 s, N = 1600 under 20 s, N = 16000 under 300 s. Prints one row per
(N, P_hat) with the time, the ratio to the target (below 1 meets it) and the FIRE step count.
Usage: python bench/bench_packings.py [--quick]   (--quick skips N = 16000)
"""

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

from jns.packing_generator import generate_packing  # noqa: E402

TARGET_SECONDS = {400: 5.0, 1600: 20.0, 16000: 300.0}
CASES = [(400, p) for p in (0.1, 0.02, 0.005, 0.001)] + [(1600, p) for p in (0.1, 0.02, 0.005, 0.001)]
BIG = [(16000, 0.1), (16000, 0.005)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="skip N = 16000")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    print(f"{'N':>6} {'P_hat':>7} {'seconds':>8} {'target':>7} {'ratio':>6} {'FIRE steps':>10} {'N kept':>7}")
    for n, p_hat in CASES + ([] if args.quick else BIG):
        start = time.perf_counter()
        packing = generate_packing(n, p_hat, args.seed)
        seconds = time.perf_counter() - start
        target = TARGET_SECONDS[n]
        print(f"{n:6d} {p_hat:7.3g} {seconds:8.2f} {target:7.0f} {seconds / target:6.3f} "
              f"{packing.attrs['fire_steps']:10d} {packing.n:7d}", flush=True)


if __name__ == "__main__":
    main()
