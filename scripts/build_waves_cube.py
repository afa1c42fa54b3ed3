"""Snakemake script: the attributes and slab fields of every wave file into the waves cube, each
run in the cell of its jns.plan record (jns.plan.planned_waves), written in parts
(results/cubes/waves/{solver}_{channel}_N{N}.nc: jns.analysis.cubes.split_waves); the imported
packings' in one file (results/cubes/imported/waves.nc)."""

import sys

from jns.analysis.cubes import PART_DIMS, cube_dim, split_waves, waves_cube
from jns.io import write_cube
from jns.io.reduction import reduce_runs_or_exit
from jns.io.run_files import read_wave_summary
from jns.plan import planned_waves, scheme

sys.stderr = open(snakemake.log[0], "w")
planned = planned_waves(snakemake.config)


def reduce(runs):
    """The waves cube of each run's (jns.plan record, attributes, slab fields)."""
    return waves_cube([p for p, _, _ in runs], [a for _, a, _ in runs], [s for _, _, s in runs])


def read(path):
    """A run's (jns.plan record, attributes, slab fields)."""
    return (planned[path], *read_wave_summary(path))


# the rule's threads read the files (the cube's most time; nothing else runs beside it)
cube = reduce_runs_or_exit(snakemake.input, reduce, "waves cube", read=read, workers=snakemake.threads)
if snakemake.params.get("packings") == "imported":  # the imported packings' cube: one file
    title = "jns wave runs of the imported packings: fitted attenuation, wavenumber and speed of every run"
    write_cube(cube, snakemake.output[0], dict(snakemake.config), title)
    print(f"{len(snakemake.input)} runs of imported packings", file=sys.stderr)
else:
    dim = cube_dim(cube)  # a 3D study's parts are below results/3d
    parts = {
        scheme("waves_cube", dim=dim, **dict(zip(PART_DIMS, key))): part
        for key, part in split_waves(cube).items()
    }
    if set(parts) != set(snakemake.output):  # the runs and jns.plan.wave_cube_parts disagree
        for stream in (sys.stderr, sys.__stderr__):  # the log, and the console
            print(
                f"jns waves cube: the runs make the parts {sorted(parts)}, the workflow expects {list(snakemake.output)}",
                file=stream,
            )
        sys.exit(1)
    for path, part in parts.items():
        title = f"jns wave runs of {path}: fitted attenuation, wavenumber and speed of every run"
        write_cube(part, path, dict(snakemake.config), title)
    kept = int((cube["filtered"] == "").sum()) if "filtered" in cube else 0
    print(
        f"{len(snakemake.input)} runs, {kept} kept by the quality filters, {len(parts)} parts",
        file=sys.stderr,
    )
