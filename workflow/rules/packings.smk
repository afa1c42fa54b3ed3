rule packing:
    """A jammed packing at P_hat (LAMMPS, one core): {tile} = N{N}, N disks in a square box, or
    N{N}_A{aspect}, N x aspect disks in a box aspect times as long as it is wide."""
    output:
        scheme("packing", dim=DIM),
    log:
        scheme("packing", "logs", DIM),
    benchmark:
        scheme("packing", "benchmarks", DIM)
    # every later job waits on a packing, and the long ones take longest: start them first
    priority: 10
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=job_memory("packing"),
        runtime=job_runtime("packing"),
    params:
        shape=lambda wildcards: select.packing_options(wildcards.tile, DIM),
    shell:
        jns_shell(
            "packing {params.shape} --p-hat {wildcards.P_hat} --seed {wildcards.seed} --out {output}"
        )


rule packing_summary:
    """One row per packing: measured P_hat, phi, z and rattlers beside phi = 0.84 + 0.86 P_hat."""
    input:
        PACKINGS,
    output:
        study("results/packings/summary.csv"),
    log:
        study("logs/packings/summary.log"),
    benchmark:
        study("benchmarks/packings/summary.tsv")
    conda:
        ENV
    script:
        "../../scripts/summarize_packings.py"
