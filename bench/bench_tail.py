"""Benchmark: the frequency-domain solver's tail (absorber and fixed end) eliminated tile by
tile against the former one LU of it in SuperLU's minimum-degree ordering of the whole tail.

One N = 400 packing at P_hat = 0.001 (seed 1); drives at gamma_hat 0.001 and 0.01 and
omega / omega_c = 0.1, 0.15 and 1.0; for each, the channels a sweep solves (jns.waves.run):
the trial channel of the estimates (both polarizations, with dU / d omega) and the run
channel of each polarization, planned from the estimates before the clock starts. Side by
side in one process, on one core: ``steady_states`` with :class:`TiledSolver` as it is and
with this script's copy of the former tail (:class:`OneLUTail`), alternating, each the
fastest of ``REPEATS``, the drive's elimination of the first tiles shared and warm (as in a
sweep) and the contact matrices assembled once (as in a sweep). Printed per channel: the two
times (wall; CPU beside, the machine is shared), their ratio and max |U_new - U_old| / max |U|
(dU / d omega too on the trial channels); then the totals. Last, on the longest channel, the
tail's factorisation alone: the former LU, the tile-by-tile one, and the per-tile scheme of
the bulk tiles carried into the tail (an LU of each tail tile and its Z = A_t^{-1} [P_L P_R],
without the recursion's dense kernels: a lower bound of its cost).

With ``--sweep``, then the packing's whole sweep on the default config's grid (``GRID_*``, every
drive below omega_hat_max), as the workflow's job runs it (jns.waves.run.run_sweep: estimates,
channels, solves, fits), old and new drive by drive, alternating, each with its own
ChannelCache: their CPU and wall seconds, and the largest relative difference of alpha_hat
and k_hat.

With ``--assembly``, instead: the contact matrices (K' and Gamma') of the near tiles and the
tail of each channel of the drives, assembled from the channel's contacts (the former way:
jns.waves.frequency.contact_matrices on their particles) and shifted from the rows of its
first three tiles (tiled_contact_matrices), side by side, each the fastest of ``REPEATS``:
their CPU seconds, the ratio, and whether they are the same to the bit; then the packing's
whole sweep on the default grid (as ``--sweep``), drive by drive with the matrices assembled
and shifted, alternating, each with its own ChannelCache: their CPU and wall seconds.

Usage: python bench/bench_tail.py [--sweep | --assembly]
"""

import math
import os
import sys
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np

from jns import laws
from jns.packings.generator import generate_packing
from jns.waves import frequency
from jns.waves.channel import plan_for_length
from jns.waves.run import ChannelCache, Settings, estimate_waves, plan_for_wave

P_HAT, N, SEED = 0.001, 400, 1
GAMMA_HATS = (0.001, 0.01)
RATIOS = (0.1, 0.15, 1.0)
POLARIZATIONS = ("compression", "shear")
REPEATS = 3
GRID_GAMMAS = (0.001, 0.003, 0.01, 0.03, 0.1, 0.25)
GRID_RATIOS = (0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 10.0)
OMEGA_HAT_MAX = 2.0
NEW = frequency.TiledSolver  # the tile-by-tile tail


class OneLUTail(frequency.TiledSolver):
    """The former tail: one LU in SuperLU's minimum-degree ordering of the whole tail."""

    @staticmethod
    def factorise_tail(tail_matrix, order):
        return frequency.factorise(tail_matrix)


def solve(solver, channel, polarizations, drive, shared, derivative):
    """(wall s, CPU s, states) of one ``steady_states`` with ``solver`` as the tiled solver."""
    frequency.TiledSolver = solver
    try:
        start, cpu = time.perf_counter(), time.process_time()
        states = frequency.steady_states(
            channel, polarizations, *drive, amplitude=1.0, derivative=derivative, shared=shared
        )
        return time.perf_counter() - start, time.process_time() - cpu, states
    finally:
        frequency.TiledSolver = NEW


def difference(new, old, name) -> float:
    """max |new - old| / max |old| of the ``name`` arrays over the polarizations."""
    return max(
        np.abs(getattr(new[p], name) - getattr(old[p], name)).max() / np.abs(getattr(old[p], name)).max()
        for p in old
    )


def channels_of_drive(packing, cache, drive):
    """The (channel, polarizations, derivative) a sweep solves at ``drive`` (trial first)."""
    gamma_hat, omega_hat = drive
    trial = cache.channel(plan_for_length(packing, 10 * 2 * math.pi / omega_hat, min_tiles=4))
    estimates = estimate_waves(
        packing, POLARIZATIONS, gamma_hat, omega_hat, Settings(solver="frequency"), cache=cache
    )
    plans = {pol: plan_for_wave(packing, estimate) for pol, estimate in estimates.items()}
    runs = [
        (cache.channel(plan), tuple(p for p in plans if plans[p] == plan), False)
        for plan in dict.fromkeys(plans.values())
    ]
    return [(trial, POLARIZATIONS, True), *runs]


def drive_diagonal(channel, omega_hat) -> np.ndarray:
    """The diagonal shift of ``steady_states``' default absorber at ``omega_hat``."""
    length = float(channel.box[0])
    drag = frequency.absorber_drag(channel.position[:, 0], length, length / 3, 2 * omega_hat)
    return 1j * omega_hat * np.repeat(drag, channel.dim) - omega_hat**2


def tail_factorisations(channel, drive) -> tuple[dict[str, float], int]:
    """CPU seconds of ``channel``'s tail factorisations (module docstring), and its tail tiles."""
    gamma_hat, omega_hat = drive
    captured = {}

    class Recorder(NEW):
        @staticmethod
        def factorise_tail(tail_matrix, order):
            captured.update(matrix=tail_matrix.tocsr(), order=order)
            return NEW.factorise_tail(tail_matrix, order)

    frequency.TiledSolver = Recorder
    try:
        solver = frequency.channel_solver(
            channel,
            1j * omega_hat * gamma_hat,
            drive_diagonal(channel, omega_hat),
            "unstressed",
            "full",
            "tiled",
            None,
        )
    finally:
        frequency.TiledSolver = NEW
    matrix, order = captured["matrix"], captured["order"]
    left, right, m = solver.bulk_part.left, solver.bulk_part.right, len(order)
    del solver
    edges = np.zeros((m, len(left) + len(right)), dtype=complex)
    edges[left, np.arange(len(left))] = 1
    edges[right, len(left) + np.arange(len(right))] = 1

    def per_tile():
        for start in range(0, matrix.shape[0], m):
            block = matrix[start : start + m][:, start : start + m]
            frequency.factorise(block).solve(edges)

    seconds = {}
    for name, work in (
        ("one LU, minimum degree over the whole tail", lambda: frequency.factorise(matrix)),
        ("tile by tile (TiledSolver.factorise_tail)", lambda: NEW.factorise_tail(matrix, order)),
        ("an LU and Z per tail tile (lower bound)", per_tile),
    ):
        times = []
        for _ in range(REPEATS):
            cpu = time.process_time()
            work()
            times.append(time.process_time() - cpu)
        seconds[name] = min(times)
    return seconds, matrix.shape[0] // m


def sweep(packing, omega_c: float, ways=None) -> None:
    """The whole sweep, old and new drive by drive (module docstring); ``ways``: instead of the
    old and new tail, the matrices' ways (``--assembly``) by name, each a function giving
    the tiled_contact_matrices to use."""
    from jns.waves.run import run_waves

    drives = [(g, r * omega_c) for g in GRID_GAMMAS for r in GRID_RATIOS if r * omega_c <= OMEGA_HAT_MAX]
    drives.sort(key=lambda drive: (drive[1], drive[0]))  # run_sweep's order
    variants = ways or {"old": OneLUTail, "new": NEW}
    caches = {name: ChannelCache(packing) for name in variants}
    seconds = {name: np.zeros(2) for name in caches}
    worst = 0.0
    matrices = frequency.tiled_contact_matrices
    for gamma_hat, omega_hat in drives:
        fits = {}
        for name, variant in variants.items():
            if ways:
                frequency.tiled_contact_matrices = variant()
            else:
                frequency.TiledSolver = variant
            try:
                start, cpu = time.perf_counter(), time.process_time()
                results = run_waves(
                    packing,
                    POLARIZATIONS,
                    gamma_hat,
                    omega_hat,
                    Settings(solver="frequency"),
                    cache=caches[name],
                )
                seconds[name] += (time.process_time() - cpu, time.perf_counter() - start)
            finally:
                frequency.TiledSolver, frequency.tiled_contact_matrices = NEW, matrices
            fits[name] = {(p, q): r.attrs[q] for p, r in results.items() for q in ("alpha_hat", "k_hat")}
        old_fits, new_fits = fits.values()
        worst = max(worst, *(abs(new_fits[key] / old_fits[key] - 1) for key in old_fits))
    (old_cpu, old_wall), (new_cpu, new_wall) = seconds.values()
    old, new = variants
    print(
        f"the whole sweep, {len(drives)} drives: CPU {old} {old_cpu:.1f} s, {new} {new_cpu:.1f} s, "
        f"{old} / {new} {old_cpu / new_cpu:.2f}; wall {old_wall:.1f} s and {new_wall:.1f} s; "
        f"max relative difference of alpha_hat and k_hat {worst:.1e}"
    )


def assembled(channel, springs, dashpots, tiles):
    """The former tiled_contact_matrices: assembled from the contacts that touch the tiles."""
    per_tile = channel.n // channel.tiles
    return frequency.contact_matrices(channel, springs, dashpots, tuple(t * per_tile for t in tiles))


def assembly(packing, omega_c: float) -> None:
    """The near and tail matrices assembled and shifted, channel by channel (module docstring)."""
    shifted = frequency.tiled_contact_matrices
    ways = {"assembled": assembled, "shifted": shifted}
    print(f"{'gamma':>6} {'w/w_c':>5} {'tiles':>5} {'assembled s':>11} {'shifted s':>9} {'ratio':>6} bitwise")
    totals = np.zeros(2)
    for gamma_hat in GAMMA_HATS:
        cache = ChannelCache(packing)
        for ratio in RATIOS:
            drive = (gamma_hat, ratio * omega_c)
            for channel, _, _ in channels_of_drive(packing, cache, drive):
                bulk = frequency.bulk_tiles(channel, drive_diagonal(channel, drive[1]))
                best, matrices = {}, {}
                for _ in range(REPEATS):
                    for name, way in ways.items():
                        channel.matrices.clear()  # nothing kept from the sweep or the other way
                        cpu = time.process_time()
                        matrices[name] = [
                            way(channel, "unstressed", "full", tiles)
                            for tiles in ((0, 3), (bulk, channel.tiles))
                        ]
                        best[name] = min(best.get(name, np.inf), time.process_time() - cpu)
                same = all(
                    np.array_equal(getattr(a, part), getattr(b, part))
                    for pair_a, pair_b in zip(*matrices.values())
                    for a, b in zip(pair_a, pair_b)
                    for part in ("indptr", "indices", "data")
                )
                old, new = best["assembled"], best["shifted"]
                print(
                    f"{gamma_hat:6g} {ratio:5g} {channel.tiles:5d} {old:11.4f} {new:9.4f} {old / new:6.1f} {same}"
                )
                totals += (old, new)
    print(
        f"total CPU: assembled {totals[0]:.3f} s, shifted {totals[1]:.3f} s, ratio {totals[0] / totals[1]:.1f}"
    )
    sweep(packing, omega_c, {"assembled": lambda: assembled, "shifted": lambda: shifted})


def main() -> None:
    packing = generate_packing(N, P_HAT, SEED)
    omega_c = float(laws.omega_c(P_HAT))
    if "--assembly" in sys.argv[1:]:
        assembly(packing, omega_c)
        return
    print(
        f"N = {N}, P_hat = {P_HAT}, seed {SEED}: omega_c = {omega_c:.4f}; fastest of {REPEATS}, alternating"
    )
    print(
        f"{'gamma':>6} {'w/w_c':>5} {'tiles':>5} {'tail':>4} {'old s':>7} {'new s':>7} {'old/new':>7} "
        f"{'CPU old/new':>11} {'max dU/U':>9}"
    )
    totals = np.zeros(4)
    longest = None
    for gamma_hat in GAMMA_HATS:
        cache = ChannelCache(packing)
        for ratio in RATIOS:
            drive = (gamma_hat, ratio * omega_c)
            for channel, polarizations, derivative in channels_of_drive(packing, cache, drive):
                best = {}
                for _ in range(REPEATS):
                    for name, solver in (("old", OneLUTail), ("new", NEW)):
                        wall, cpu, states = solve(
                            solver, channel, polarizations, drive, cache.eliminations, derivative
                        )
                        kept = best.get(name)
                        best[name] = (
                            (min(wall, kept[0]), min(cpu, kept[1]), states) if kept else (wall, cpu, states)
                        )
                (old_wall, old_cpu, old), (new_wall, new_cpu, new) = best["old"], best["new"]
                error = difference(new, old, "displacement")
                if derivative:
                    error = max(error, difference(new, old, "derivative"))
                bulk = frequency.bulk_tiles(channel, drive_diagonal(channel, drive[1]))
                print(
                    f"{gamma_hat:6g} {ratio:5g} {channel.tiles:5d} {channel.tiles - bulk:4d} {old_wall:7.3f} "
                    f"{new_wall:7.3f} {old_wall / new_wall:7.2f} {old_cpu / new_cpu:11.2f} {error:9.1e}"
                )
                totals += (old_wall, new_wall, old_cpu, new_cpu)
                if longest is None or channel.tiles > longest[0].tiles:
                    longest = (channel, drive)
    print(
        f"total: old {totals[0]:.2f} s, new {totals[1]:.2f} s, old / new {totals[0] / totals[1]:.2f} "
        f"(CPU {totals[2]:.2f} s / {totals[3]:.2f} s = {totals[2] / totals[3]:.2f})"
    )
    seconds, tail = tail_factorisations(*longest)
    print(f"the tail's factorisation alone, {longest[0].tiles} tiles ({tail} in the tail), CPU seconds:")
    for name, value in seconds.items():
        print(f"  {name}: {value:.3f} s ({1e3 * value / tail:.2f} ms per tail tile)")
    if "--sweep" in sys.argv[1:]:
        sweep(packing, omega_c)


if __name__ == "__main__":
    main()
