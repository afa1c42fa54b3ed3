"""Shared fixtures: packings are generated once per session (about a second in all)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from threadpoolctl import threadpool_limits

from jns.packings.generator import generate_packing
from jns.packings.physics import Packing

# One BLAS thread here and in the commands the tests start, as in the workflow's jobs: a dense
# N = 400 solve takes 5 s on one thread and 25 s on two when the other core is busy.
for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_name] = "1"
threadpool_limits(1)

PRESSURES = (0.1, 0.02, 0.005)
SEEDS = (1, 2, 3)


@pytest.fixture(scope="session")
def packings() -> dict[tuple[float, int], Packing]:
    """N = 400 packings at the paper's reference pressures, three seeds each."""
    return {(p, s): generate_packing(400, p, s) for p in PRESSURES for s in SEEDS}


@pytest.fixture(scope="session")
def long_packing() -> Packing:
    """800 disks at P_hat = 0.1 in a periodic box 32 times as long as it is wide (180 x 5.6)."""
    return generate_packing(800, 0.1, 1, aspect=32.0)


def triangular_crystal(rows: int, cols: int, spacing: float = 1.0, diameter: float = 1.0) -> Packing:
    """A hand-made triangular crystal in a commensurate periodic box (rows must be even)."""
    a = spacing
    box = np.array([cols * a, rows * a * np.sqrt(3) / 2])
    r, c = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    x = (c + 0.5 * (r % 2)) * a
    y = r * a * np.sqrt(3) / 2
    position = np.column_stack([x.ravel(), y.ravel()]) + 0.1
    return Packing(position=np.mod(position, box), diameter=np.full(rows * cols, diameter), box=box)


def cubic_crystal(cells, dim: int, spacing: float = 1.0, diameter: float = 1.0, basis=None) -> Packing:
    """A hand-made crystal of ``cells``^dim cubic cells of side ``spacing`` (or ``cells`` a
    sequence: that many along each axis) in a commensurate periodic box: simple cubic (square in
    2D) by default, or the cell's ``basis`` (fractional coordinates, e.g. the four of fcc)."""
    basis = np.zeros((1, dim)) if basis is None else np.asarray(basis, dtype=float)
    cells = np.broadcast_to(cells, (dim,))
    cell = np.stack(np.meshgrid(*[np.arange(c) for c in cells], indexing="ij"), axis=-1).reshape(-1, dim)
    position = ((cell[:, None, :] + basis[None]) * spacing).reshape(-1, dim) + 0.1
    box = cells * float(spacing)
    return Packing(position=np.mod(position, box), diameter=np.full(len(position), diameter), box=box)


# a simple cubic crystal of spacing 1 whose spheres (diameter 1.5) touch their 6 nearest and 12
# next-nearest neighbours (distance sqrt(2)): the next-nearest springs give it a shear stiffness
# along [100], which central nearest-neighbour springs alone do not (their transverse branch is 0)
SC_DIAMETER = 1.5
SC_STIFFNESS = {0: 6.0, 1: 2.0, 2: 2.0}  # D_bb(q) / (1 - cos q) for a wave along x, polarized along b
SC_DAMPING = 10.0  # the full dashpots: G(q) / (1 - cos q), the same for every polarization


def simple_cubic_branch(axis: int, omega: float, gamma_hat: float, dt: float | None = None) -> complex:
    """The complex wavenumber q = k - i alpha of the damped plane wave u ~ exp(i omega t - i q x)
    along x of the simple cubic crystal of SC_DIAMETER polarized along ``axis``: with unit
    springs on the bonds r to its neighbours (unit normals n) and dashpots on the full relative
    velocity, D(q) = sum_r (1 - cos q r_x) n n^T and G(q) = sum_r (1 - cos q r_x) I, so that
    (1 - cos q)(D_b + i omega gamma_hat G) = omega^2: the 2 nearest bonds along x and the 8
    next-nearest ones with r_x = +-1 (n_x^2 = 1/2, n_y^2 = 1/2 for 4 of them) give D_x = 6,
    D_y = D_z = 2 and G = 10.

    With ``dt``, the wave of the crystal as velocity Verlet integrates it (LAMMPS' fix nve):
    x_(n+1) - 2 x_n + x_(n-1) = dt^2 F_n, the dashpots of F_n acting on the half-step velocity
    (x_n - x_(n-1)) / dt, so omega^2 becomes (2 sin(omega dt / 2) / dt)^2 and i omega in the
    dashpots (1 - exp(-i omega dt)) / dt."""
    inertia, rate = omega**2, 1j * omega
    if dt is not None:
        inertia, rate = (2 * np.sin(omega * dt / 2) / dt) ** 2, (1 - np.exp(-1j * omega * dt)) / dt
    cosine = 1 - inertia / (SC_STIFFNESS[axis] + rate * gamma_hat * SC_DAMPING)
    q = np.arccos(cosine)  # the principal branch: Re q in (0, pi), Im q < 0 (decaying along +x)
    assert 0 < q.real < np.pi and q.imag < 0
    return complex(q)


def planned_wave(attrs: dict) -> dict:
    """The jns.plan record (as jns.plan.wave_runs makes it) of a test's synthetic wave run, whose
    attributes carry the ratio it was made at (``omega_over_omega_c``): its solver,
    polarization, N (a long packing's, aspect above 1: per square of its width), target P_hat,
    seed, gamma_hat and aspect."""
    aspect, n = float(attrs.get("aspect", 1.0)), int(attrs.get("N", attrs["N_tile"]))
    return {
        "solver": attrs["solver"],
        "polarization": attrs["polarization"],
        "N": n / aspect if aspect > 1 else n,
        "P_hat": attrs.get("P_hat_target", attrs["P_hat"]),
        "seed": attrs.get("packing_seed", -1),
        "gamma_hat": attrs["gamma_hat"],
        "ratio": attrs["omega_over_omega_c"],
        "aspect": aspect,
    }


def waves_cube_of(runs: list[dict], slabs: list | None = None):
    """jns.analysis.cubes.waves_cube of synthetic runs, each in the cell of its :func:`planned_wave`."""
    from jns.analysis.cubes import waves_cube

    return waves_cube([planned_wave(a) for a in runs], runs, slabs)


ROOT = Path(__file__).resolve().parents[1]
# a whole study in about 30 s on 2 cores: the workflow tests run it locally and through SLURM
TINY_CONFIG = """
packings: {N: [40], P_hat: [0.1, 0.01], seeds: [1, 2]}
modes: {N: [40, 60], seeds: [1], gamma_hat: [0.01, 0.2], omega_max: 0.6, springs: unstressed}
waves: {N: [40], P_hat: [0.1], seeds: [1], polarizations: [compression, shear], gamma_hat: [0.1],
        omega_over_omega_c: [1.0], tiles: auto, springs: unstressed, dt: 0.05, unwrap: slabs,
        solvers: [lammps, frequency]}
long_channels: {N: [40], length: 220, P_hat: [0.1], gamma_hat: [0.1], seeds: [1]}
zero_damping: {gamma_hat: [0], P_hat: [0.1], seeds: [1]}
spectra: {N: [40], seeds: [1], gamma_hat: [0, 0.1], polarizations: [compression], k_max: 2.5,
          dashpots: [full, normal]}
"""


@pytest.fixture
def tiny_config() -> str:
    return TINY_CONFIG


def copy_workflow(folder: Path) -> Path:
    """The workflow files in ``folder``, so a test can rewrite config/config.yaml."""
    folder.mkdir(exist_ok=True)
    for name in ("Snakefile", "workflow", "config", "scripts", "profiles"):
        source = ROOT / name
        (shutil.copytree if source.is_dir() else shutil.copy)(source, folder / name)
    return folder


@pytest.fixture
def workflow_copy(tmp_path):
    return copy_workflow(tmp_path)


def snakemake(workdir, *args, timeout=600):
    """Snakemake with the venv's interpreter and a PATH without the venv's bin/: the rules
    must not depend on an activated environment."""
    env = {
        **os.environ,
        "PATH": os.pathsep.join(
            p
            for p in os.environ["PATH"].split(os.pathsep)
            if Path(p).resolve() != Path(sys.executable).resolve().parent
        ),
    }
    return subprocess.run(
        [sys.executable, "-m", "snakemake", *args],
        cwd=workdir,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
    )


@pytest.fixture(scope="session")
def clean_tiny_study(tmp_path_factory) -> Path:
    """The tiny study run once, uninterrupted, on 2 cores: the reference that the interrupted
    and resumed study and the SLURM route must reproduce (one run of it for both)."""
    folder = copy_workflow(tmp_path_factory.mktemp("clean_tiny_study"))
    (folder / "config" / "config.yaml").write_text(TINY_CONFIG)
    result = snakemake(folder, "--cores", "2", timeout=1200)
    assert result.returncode == 0, result.stderr[-3000:]
    return folder


def interrupt_when_ready(process, ready: str, delay: float, send) -> tuple[str, float]:
    """Read ``process``'s stderr (text) to the line containing ``ready``, wait ``delay`` seconds,
    ``send()`` the interrupt and wait for the exit; (all of stderr, seconds from send to exit)."""
    lines = []
    for line in process.stderr:
        lines.append(line)
        if ready in line:
            break
    time.sleep(delay)
    assert process.poll() is None, "".join(lines)  # still running: the interrupt comes mid-computation
    sent = time.perf_counter()
    send()
    rest = process.stderr.read()
    process.wait(timeout=300)
    return "".join(lines) + rest, time.perf_counter() - sent
