"""Benchmark: LAMMPS throughput of a full jns wave run against the springs alone,
and the frequency-domain solve against the LAMMPS run.

One 16000-particle channel (40 tiles of an N = 400 packing at P_hat = 0.02), compression at
gamma_hat = 0.1, omega_hat = 0.1 (0.7 omega_c). Side by side in one process, on one core:

1. the full run (bond_style jns/network with dashpots, fix move drive, DFT callback) until
   the wave arrives, and the same step count with bond_style harmonic alone (same springs,
   fix nve on every atom, no drive, no callback). Target: throughput ratio >= 0.8.
   The two alternate ``REPEATS`` times and each keeps its fastest (the least disturbed by
   the machine; every time is printed).
2. the frequency-domain steady state of the same channel, and of 2x and 4x its length, and
   both polarizations from one factorisation. Targets: at least 100 times faster than the
   LAMMPS run; time linear in the length. Each solve is the fastest of ``REPEATS``, its
   contact matrices assembled anew every time (as a run's would be).

Usage: python bench/bench_waves.py
"""

import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np

from jns.packings.generator import generate_packing
from jns.waves.channel import tile_channel
from jns.waves.frequency import GlobalSolver, steady_states
from jns.waves.lammps import ChannelSystem, drive_channel

P_HAT, GAMMA_HAT, OMEGA_HAT, TILES = 0.02, 0.1, 0.1, 40
AMPLITUDE = P_HAT / 100
REPEATS = 3


def bonds_only(channel, steps: int, dt: float) -> float:
    start = time.perf_counter()
    system = ChannelSystem(channel, dt=dt, bond_style="harmonic")
    system.set_velocities(1e-5 * np.random.default_rng(0).standard_normal((channel.n, 2)))
    system.lmp.command("fix integrate all nve")
    system.lmp.command(f"run {steps} post no")
    system.close()
    return time.perf_counter() - start


def fastest(channel, polarizations, **options) -> float:
    """The fastest of ``REPEATS`` frequency-domain solves of ``channel`` at the benchmark's drive,
    the channel's assembled matrices dropped before each."""
    times = []
    for _ in range(REPEATS):
        channel.matrices.clear()
        start = time.perf_counter()
        steady_states(channel, polarizations, GAMMA_HAT, OMEGA_HAT, amplitude=AMPLITUDE, **options)
        times.append(time.perf_counter() - start)
    return min(times)


def _seconds(times) -> str:
    return ", ".join(f"{t:.2f}" for t in times)


def main() -> None:
    packing = generate_packing(400, P_HAT, 1)
    channel = tile_channel(packing, TILES)
    print(f"channel: {channel.n} particles, {len(channel.contacts)} bonds, length {channel.box[0]:.0f}")

    runs, alone_times = [], []
    for _ in range(REPEATS):
        runs.append(drive_channel(channel, "compression", GAMMA_HAT, OMEGA_HAT, amplitude=AMPLITUDE))
        alone_times.append(bonds_only(channel, runs[-1].steps, runs[-1].dt))
    run = min(runs, key=lambda r: r.seconds)
    alone = min(alone_times)
    full_rate, alone_rate = channel.n * run.steps / run.seconds, channel.n * run.steps / alone
    print(
        f"LAMMPS, {run.steps} steps (dt {run.dt:.4f}, DFT every {run.stride} steps, arrival: {run.arrival}),"
        f" fastest of {REPEATS} runs each, alternating:"
    )
    print(
        f"  full jns run  {run.seconds:8.2f} s  {full_rate:.3g} atom-steps/s  (runs: {_seconds(r.seconds for r in runs)})"
    )
    print(f"  bonds alone   {alone:8.2f} s  {alone_rate:.3g} atom-steps/s  (runs: {_seconds(alone_times)})")
    print(f"  throughput ratio full / bonds alone: {full_rate / alone_rate:.3f} (target >= 0.8)")

    print(
        "frequency domain (jns.waves.frequency.steady_states: tile-by-tile elimination, one LU for the tail):"
    )
    seconds = {}
    for factor in (1, 2, 4):
        longer = channel if factor == 1 else tile_channel(packing, factor * TILES)
        seconds[factor] = fastest(longer, ("compression",))
        print(
            f"  {factor}x length ({longer.n:6d} particles): {seconds[factor]:7.3f} s"
            f"  (per unit length: {seconds[factor] / factor / seconds[1]:.2f} of 1x)"
        )
    # the whole-channel LU that the tile-by-tile elimination replaces, on the same system
    whole = fastest(channel, ("compression",), layout="global")
    print(
        f"  one LU of the whole channel ({GlobalSolver.__name__}): {whole:.3f} s, "
        f"{run.seconds / whole:.0f} times faster than LAMMPS"
    )
    both = fastest(channel, ("compression", "shear"))
    print(f"  both polarizations, one factorisation: {both:.3f} s ({both / 2:.3f} s per polarization)")
    print(
        f"  speed ratio LAMMPS / frequency domain at 1x: {run.seconds / seconds[1]:.0f} for one polarization,"
        f" {2 * run.seconds / both:.0f} per polarization when both share the factorisation (target >= 100)"
    )


if __name__ == "__main__":
    main()
