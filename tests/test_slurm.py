"""The workflow on a real SLURM cluster: a one-node cluster on loopback (tests/cluster/), part
of the tiny study through the SLURM executor and the profile of profiles/slurm (every
simulation stage on one packing: the packing, its modes, a wave run of each solver), against
the same files of the study run locally (the session's clean run): both routes give identical
files. Part, not all: each round of jobs through SLURM waits for a status check (the
executor's interval grows by 10 s while none finishes), so the whole tiny study takes minutes
of waiting.

Needs root (the script installs Debian's slurm-wlm and munge when missing, and the cluster's
config must be /etc/slurm/slurm.conf); skipped otherwise, or with JNS_SKIP_SLURM=1.
"""

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import xarray as xr
from conftest import copy_workflow

ROOT = Path(__file__).resolve().parents[1]
CLUSTER = ROOT / "tests" / "cluster"

pytestmark = pytest.mark.skipif(
    os.geteuid() != 0
    or os.environ.get("JNS_SKIP_SLURM") == "1"
    or not (shutil.which("slurmctld") or shutil.which("apt-get")),
    reason="the SLURM test needs root and Debian's packages (or JNS_SKIP_SLURM=1)",
)


@pytest.fixture
def slurm_cluster(tmp_path):
    """A running one-node cluster; every daemon it started is stopped afterwards, by PID."""
    state = tmp_path / "slurm-state"
    env = {**os.environ, "JNS_SLURM_STATE": str(state)}
    up = subprocess.run(
        ["bash", str(CLUSTER / "slurm-up.sh")], env=env, capture_output=True, text=True, timeout=300
    )
    pids = [
        int((state / f"{name}.pid").read_text())
        for name in ("munged", "slurmctld", "slurmd")
        if (state / f"{name}.pid").exists()
    ]
    try:
        assert up.returncode == 0 and "slurm up" in up.stdout, up.stderr
        yield state
    finally:
        subprocess.run(["bash", str(CLUSTER / "slurm-down.sh")], env=env, capture_output=True, timeout=60)
        for pid in pids:
            assert not Path(f"/proc/{pid}").exists(), f"daemon {pid} still running"
        assert not Path("/etc/slurm/slurm.conf").exists()


TARGETS = [
    *(f"results/modes/N40_P0.1_seed1_gamma{gamma_hat}.nc" for gamma_hat in ("0.01", "0.2")),
    *(
        f"results/waves/{solver}/{polarization}/N40_P0.1_seed1_gamma0.1_w1.0.nc"
        for solver in ("lammps", "frequency")
        for polarization in ("compression", "shear")
    ),
]


def completed_jobs(state: Path) -> int:
    log = state / "slurmctld.log"
    return sum(
        1 for line in log.read_text().splitlines() if "_job_complete" in line and line.endswith("done")
    )


def test_tiny_study_through_slurm_equals_the_local_run(
    slurm_cluster, tmp_path, tiny_config, clean_tiny_study
):
    routes = {"slurm": copy_workflow(tmp_path / "slurm"), "local": clean_tiny_study}
    (routes["slurm"] / "config" / "config.yaml").write_text(tiny_config)
    before = completed_jobs(slurm_cluster)
    start = time.monotonic()
    args = [
        "--profile",
        "profiles/slurm",
        "--slurm-status-command",
        "squeue",
        "--slurm-init-seconds-before-status-checks",
        "2",
    ]
    slurm = subprocess.run(
        [sys.executable, "-m", "snakemake", *args, *TARGETS],
        cwd=routes["slurm"],
        capture_output=True,
        text=True,
        timeout=1200,
    )
    seconds = time.monotonic() - start
    assert slurm.returncode == 0, slurm.stdout[-3000:] + slurm.stderr[-3000:]
    jobs = completed_jobs(slurm_cluster) - before
    # the packing, its modes, one LAMMPS and one frequency-domain job
    assert jobs >= 4, f"only {jobs} jobs ran through SLURM"
    for target in TARGETS:
        through_slurm = xr.load_dataset(routes["slurm"] / target)
        xr.testing.assert_identical(through_slurm, xr.load_dataset(routes["local"] / target))
    print(f"SLURM route: {jobs} jobs in {seconds:.0f} s")
