"""Snakemake script: table of the packings' measured descriptors (results/packings/summary.csv)."""

import csv
import sys

from jns.errors import JnsError
from jns.io import read_packing
from jns.io.outputs import atomic_output
from jns.io.reduction import damaged_file
from jns.packings.physics import packing_record, phi_guess, summary

sys.stderr = open(snakemake.log[0], "w")

COLUMNS = [
    "file",
    "N",
    "P_hat_target",
    "seed",
    "P_hat",
    "phi",
    "phi_paper_fit",
    "phi_minus_fit",
    "phi_without_rattlers",
    "z_mean",
    "rms_overlap",
    "n_rattlers_removed",
    "max_force",
    "source_pressure",
    "source_P_hat",
]


def _g(value):
    """A number to six digits, or '' as it is."""
    return f"{value:.6g}" if value != "" else ""


with atomic_output(snakemake.output[0]) as tmp, open(tmp, "w", newline="") as out:
    writer = csv.DictWriter(out, fieldnames=COLUMNS)
    writer.writeheader()
    for path in snakemake.input:
        try:
            packing = read_packing(path)
        except JnsError as err:
            for stream in (sys.stderr, sys.__stderr__):  # the log, and the console
                print(f"jns packing summary: {damaged_file(path, err)}", file=stream)
            sys.exit(1)
        measured = summary(packing)  # recomputed from positions, not read from attributes
        phi = packing.attrs.get("phi", measured["phi_without_rattlers"])
        # the paper's phi(P_hat), as a reference only (spheres: phi_J of 3D, jns.packings.physics)
        fit = phi_guess(measured["P_hat"], packing.dim)
        writer.writerow(
            {
                "file": path,
                "N": packing.n,
                # an imported packing's: the P_hat and seed its study indexes it by
                "P_hat_target": packing_record(packing)["P_hat_target"],
                "seed": packing.attrs.get("seed", ""),
                "P_hat": f"{measured['P_hat']:.6g}",
                "phi": f"{phi:.5f}",
                "phi_paper_fit": f"{fit:.5f}",
                "phi_minus_fit": f"{phi - fit:+.5f}",
                "phi_without_rattlers": f"{measured['phi_without_rattlers']:.5f}",
                "z_mean": f"{measured['z_mean']:.4f}",
                "rms_overlap": f"{measured['rms_overlap']:.6g}",
                "n_rattlers_removed": packing.attrs.get("n_rattlers_removed", ""),
                "max_force": f"{measured['max_force']:.3g}",
                # an imported file's own pressure (the authors' P: rattlers included)
                "source_pressure": packing.attrs.get("source_pressure", ""),
                # and jns' P_hat of the file as it is (its rattlers and their contacts kept)
                "source_P_hat": _g(packing.attrs.get("source_P_hat", "")),
            }
        )
