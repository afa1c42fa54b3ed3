"""Benchmark: time of `generate_packing` on one core, against its targets.

Square boxes: N = 400 under 5 s, N = 1600 under 20 s, N = 16000 under 300 s; one row per
(N, P_hat) with the wall and CPU time, the ratio of the wall time to the target (below 1 meets
it) and the FIRE step count.
Long boxes (the default study's long_channels packings, N x aspect disks at P_hat = 0.02):
each beside a square packing of as many disks at the same P_hat, run one after the other,
with the per-disk CPU time ratio long / square (target at most 2) and the long box's CPU time
against 120 s for the 29200-disk one. CPU seconds (one thread) are what a loaded machine
does not inflate. One seed's trajectory decides much of its cost (an avalanche in the last
search step can double it), so the ratio is judged over seeds 1-5 (a row each, and the ratio
of the CPU times summed over them); the 29200-disk box, judged by its own time, runs seed 1.
Usage: python bench/bench_packings.py [--quick] [--long-only] [--seed S ...]
(--quick skips N = 16000 and the 29200-disk pair; --long-only runs only the long-box pairs;
--seed: these seeds for every case instead)
"""

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

from jns.packings.generator import generate_packing

TARGET_SECONDS = {400: 5.0, 1600: 20.0, 16000: 300.0}
CASES = [(400, p) for p in (0.1, 0.02, 0.005, 0.001)] + [(1600, p) for p in (0.1, 0.02, 0.005, 0.001)]
BIG = [(16000, 0.1), (16000, 0.005)]
LONG = [
    (100, 146, (1, 2, 3, 4, 5)),
    (400, 73, (1,)),
]  # (tile width N, aspect, seeds): config/config.yaml's long_channels
LONG_P_HAT = 0.02
LONG_TARGET_RATIO = 2.0
LONG_TARGET_SECONDS = {29200: 120.0}


def timed(n: int, p_hat: float, seed: int, aspect: float = 1.0):
    """(wall s, CPU s, packing)."""
    start, cpu = time.perf_counter(), time.process_time()
    packing = generate_packing(n, p_hat, seed, aspect=aspect)
    return time.perf_counter() - start, time.process_time() - cpu, packing


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="skip N = 16000 and the 29200-disk pair")
    parser.add_argument("--long-only", action="store_true", help="only the long-box pairs")
    parser.add_argument("--seed", type=int, nargs="+", help="one row per seed (default: see above)")
    args = parser.parse_args()
    if not args.long_only:
        print(
            f"{'N':>6} {'P_hat':>7} {'seconds':>8} {'CPU s':>7} {'target':>7} {'ratio':>6} {'FIRE steps':>10} "
            f"{'N kept':>7} {'seed':>4}"
        )
        for n, p_hat in CASES + ([] if args.quick else BIG):
            for seed in args.seed or [1]:
                seconds, cpu, packing = timed(n, p_hat, seed)
                target = TARGET_SECONDS[n]
                print(
                    f"{n:6d} {p_hat:7.3g} {seconds:8.2f} {cpu:7.2f} {target:7.0f} {seconds / target:6.3f} "
                    f"{packing.attrs['fire_steps']:10d} {packing.n:7d} {seed:4d}",
                    flush=True,
                )
    print(
        f"\nlong boxes at P_hat = {LONG_P_HAT}, each beside a square box of as many disks "
        f"(per-disk CPU time ratio long / square, target <= {LONG_TARGET_RATIO:g})"
    )
    print(
        f"{'box':>10} {'disks':>6} {'long s':>7} {'CPU s':>6} {'FIRE':>6} {'square s':>8} {'CPU s':>6} "
        f"{'FIRE':>6} {'ratio':>6} {'long CPU / target s':>20} {'seed':>4}"
    )
    for width, aspect, seeds in LONG[:1] if args.quick else LONG:
        n = width * aspect
        target = LONG_TARGET_SECONDS.get(n)
        sums = [0.0, 0.0]
        seeds = args.seed or seeds
        for seed in seeds:
            long_seconds, long_cpu, long_packing = timed(n, LONG_P_HAT, seed, float(aspect))
            square_seconds, square_cpu, square_packing = timed(n, LONG_P_HAT, seed)
            sums[0] += long_cpu
            sums[1] += square_cpu
            against = f"{long_cpu / target:6.3f} of {target:.0f}" if target else "-"
            print(
                f"{f'N{width}_A{aspect}':>10} {n:6d} {long_seconds:7.1f} {long_cpu:6.1f} "
                f"{long_packing.attrs['fire_steps']:6d} {square_seconds:8.1f} {square_cpu:6.1f} "
                f"{square_packing.attrs['fire_steps']:6d} {long_cpu / square_cpu:6.2f} {against:>20} {seed:4d}",
                flush=True,
            )
        if len(seeds) > 1:
            print(
                f"{f'N{width}_A{aspect}':>10} {n:6d} summed over seeds: CPU {sums[0]:.1f} / {sums[1]:.1f} s, "
                f"ratio {sums[0] / sums[1]:.2f} (target <= {LONG_TARGET_RATIO:g})",
                flush=True,
            )


if __name__ == "__main__":
    main()
