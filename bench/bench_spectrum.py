"""Benchmark: jns spectrum at N = 16000 (P_hat = 0.005, gamma_hat = 0.001, compression, the
default 300 frequencies, k up to 0.6: k_min = 2 pi / L, about 0.047), wall time, beside one
bare SuperLU factorisation of the same dynamic matrix measured in the same run.

Prints the total time (target: minutes on 2 cores) and the ratio (total / frequencies) / bare
factorisation: the per-frequency overhead above the factorisation itself (1 = none).
Usage: python bench/bench_spectrum.py [--n N]   (the packing is cached under /tmp)
One BLAS thread, as in the workflow's rule: threaded BLAS inside SuperLU's small dense kernels
costs up to 100 times more on a loaded machine.
"""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import math
import time
from pathlib import Path

import numpy as np
import scipy.sparse as sp

from jns.io import read_packing, write_packing
from jns.matrices import damping_matrix, spectral_norm, stiffness_matrix
from jns.modes.spectrum import measure_spectrum
from jns.packings.generator import generate_packing
from jns.waves.frequency import factorise

parser = argparse.ArgumentParser()
parser.add_argument("--n", type=int, default=16000)
args = parser.parse_args()
cache = Path(f"/tmp/jns_bench_spectrum_N{args.n}_P0.005.nc")
if not cache.exists():
    write_packing(generate_packing(args.n, 0.005, 1), cache, {"bench": "spectrum"})
packing = read_packing(cache)
contacts = packing.contacts()
stiffness, damping = stiffness_matrix(contacts, packing.n), damping_matrix(contacts, packing.n)
omega_top = math.sqrt(spectral_norm(stiffness))
start = time.perf_counter()
result = measure_spectrum(
    stiffness, damping, packing.position, packing.box, 0.001, "compression", 0.6, omega_top=omega_top
)
total = time.perf_counter() - start
omega = float(np.median(result.omegas))
dynamic = stiffness - omega**2 * sp.identity(stiffness.shape[0]) - 1j * omega * 0.001 * damping
start = time.perf_counter()
factorise(dynamic)
bare = time.perf_counter() - start
k_count = int(np.isfinite(result.k).sum())
print(
    f"spectrum N = {packing.n}: {k_count} wavevectors (k_min = {np.nanmin(result.k):.3g}) x {len(result.omegas)} "
    f"frequencies in {total:.1f} s; one bare factorisation {bare:.3f} s"
)
print(
    f"ratio per-frequency time / bare factorisation: {total / len(result.omegas) / bare:.2f} (1 = no overhead)"
)
