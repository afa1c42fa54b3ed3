"""Benchmark: a frequency-domain sweep of one packing (``jns wave`` with every (gamma_hat,
omega_hat) pair in one process, as the workflow's per-packing job runs it) against the bare
solves of the same runs' channels.

One N = 400 packing at P_hat = 0.02, gamma_hat 0.001, 0.03 and 0.25, the paper's 13
omega / omega_c (all below omega_hat = 2 here), both polarizations: 39 pairs, 78 run files.
Side by side in one process, on one core:

1. the sweep: ``jns wave --solver frequency`` in a subprocess (start-up, estimates, channels,
   solves, fits, files), wall time per run;
2. the bare solves: the channels of the runs (tiles read from the run files, built before the
   clock starts), each solved once at its (gamma_hat, omega_hat) for the polarizations that
   share it (jns.waves.frequency.steady_states), per run. Each solve stands alone: the sweep
   shares the elimination of common first tiles between the channels of one drive (its
   trial and run channels), the bare solves do not.

The two alternate ``REPEATS`` times and each keeps its fastest (the machine is noisy).

Target: overhead (sweep - bare) / bare <= 1 per run, in wall time; the same in CPU time beside
it (the machine is shared: CPU time does not count the other processes' share). For reference,
three of the pairs as one job each, the layout before the sweep (start-up per job).

Usage: python bench/bench_wave_sweep.py
"""

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import xarray as xr

from jns.io import write_packing
from jns.packings.generator import generate_packing
from jns.plan import wave_omega_hat
from jns.waves.frequency import steady_states
from jns.waves.protocol import drive_amplitude
from jns.waves.run import ChannelCache

P_HAT = 0.02
GAMMA_HATS = (0.001, 0.03, 0.25)
RATIOS = (0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 10.0)
POLARIZATIONS = ("compression", "shear")
REPEATS = 2  # each side keeps its fastest


def jns_wave(packing: Path, drives, outputs) -> tuple[float, float]:
    """Wall and CPU seconds of one `jns wave` call."""
    gammas, omegas = [repr(g) for g, _ in drives], [repr(w) for _, w in drives]
    request = ["wave", str(packing), "--solver", "frequency", "--polarization", *POLARIZATIONS]
    command = [sys.executable, "-m", "jns", *request, "--gamma-hat", *gammas, "--omega-hat", *omegas, "--out"]
    command += map(str, outputs)
    start, cpu = time.perf_counter(), os.times()
    subprocess.run(command, check=True, capture_output=True)
    after = os.times()
    return (
        time.perf_counter() - start,
        after.children_user + after.children_system - cpu.children_user - cpu.children_system,
    )


def bare_solves(packing, drives, tiles) -> tuple[float, float, int]:
    """Wall and CPU seconds of the runs' bare solves, and their channel particles summed."""
    drive = drive_amplitude(P_HAT)
    cache = ChannelCache(packing)
    bare, bare_cpu, particles = 0.0, 0.0, 0
    for i, (gamma_hat, omega_hat) in enumerate(drives):
        plans = dict(zip(POLARIZATIONS, tiles[2 * i : 2 * i + 2]))
        for t in dict.fromkeys(plans.values()):
            channel = cache.channel((t, None))
            sharing = [pol for pol in POLARIZATIONS if plans[pol] == t]
            start, cpu = time.perf_counter(), time.process_time()
            steady_states(channel, sharing, gamma_hat, omega_hat, amplitude=drive)
            bare += time.perf_counter() - start
            bare_cpu += time.process_time() - cpu
            particles += channel.n * len(sharing)
    return bare, bare_cpu, particles


def main() -> None:
    packing = generate_packing(400, P_HAT, 1)
    drives = [
        (g, wave_omega_hat(P_HAT, r)) for g in GAMMA_HATS for r in RATIOS if wave_omega_hat(P_HAT, r) <= 2.0
    ]
    sweeps, bares = [], []
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        path = folder / "packing.nc"
        write_packing(packing, path, {"command": "bench"})
        outputs = [folder / f"run{i}_{pol}.nc" for i in range(len(drives)) for pol in POLARIZATIONS]
        for repeat in range(REPEATS):  # alternating, so that both see the same machine
            sweeps.append(jns_wave(path, drives, outputs))
            if repeat == 0:
                tiles = []
                for out in outputs:
                    with xr.open_dataset(out) as ds:
                        tiles.append(int(ds.attrs["tiles"]))
            bares.append(bare_solves(packing, drives, tiles))
        single = [
            jns_wave(path, [drive], [folder / f"single{i}_{pol}.nc" for pol in POLARIZATIONS])[0]
            for i, drive in enumerate(drives[:: len(drives) // 3][:3])
        ]
    (sweep, sweep_cpu), (bare, bare_cpu, particles) = min(sweeps), min(bares)
    runs = len(outputs)
    print(
        f"N = 400 tile, P_hat = {P_HAT}: {len(drives)} (gamma_hat, omega_hat) pairs x {len(POLARIZATIONS)} "
        f"polarizations = {runs} runs, {particles / runs:.0f} channel particles per run on average"
    )
    print(
        f"  sweep (jns wave, one process): {sweep:7.2f} s wall, {sweep / runs:.3f} s per run "
        f"({sweep_cpu:.2f} s CPU, {sweep_cpu / runs:.3f} per run; runs: {', '.join(f'{s:.2f}' for s, _ in sweeps)})"
    )
    print(
        f"  bare solves (steady_states):   {bare:7.2f} s wall, {bare / runs:.3f} s per run "
        f"({bare_cpu:.2f} s CPU, {bare_cpu / runs:.3f} per run; runs: {', '.join(f'{b:.2f}' for b, _, _ in bares)})"
    )
    print(
        f"  overhead per run (sweep - bare) / bare: {(sweep - bare) / bare:.2f} wall, "
        f"{(sweep_cpu - bare_cpu) / bare_cpu:.2f} CPU (target <= 1)"
    )
    print(
        f"  for reference, one pair per job (before the sweep): {sum(single) / len(single) / 2:.3f} s per run "
        f"({len(single)} jobs)"
    )


if __name__ == "__main__":
    main()
