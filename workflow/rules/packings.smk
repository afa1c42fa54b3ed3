rule packing:
    """A jammed packing of N disks at P_hat (LAMMPS, one core)."""
    output:
        "results/packings/N{N}_P{P_hat}_seed{seed}.nc",
    log:
        "logs/packings/N{N}_P{P_hat}_seed{seed}.log",
    benchmark:
        "benchmarks/packings/N{N}_P{P_hat}_seed{seed}.tsv"
    threads: 1
    conda:
        ENV
    resources:
        mem_mb=job_memory("packing"),
        runtime=job_runtime("packing"),
    shell:
        "jns packing --n {wildcards.N} --p-hat {wildcards.P_hat} --seed {wildcards.seed} "
        "--out {output} 2> {log}"


rule packing_summary:
    """One row per packing: measured P_hat, phi, z and rattlers beside phi = 0.84 + 0.86 P_hat."""
    input:
        PACKINGS,
    output:
        "results/packings/summary.csv",
    log:
        "logs/packings/summary.log",
    benchmark:
        "benchmarks/packings/summary.tsv"
    conda:
        ENV
    script:
        "../../scripts/summarize_packings.py"
