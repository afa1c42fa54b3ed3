# One job per packing: every gamma_hat of its modes in one process (dense up to N = 500,
# contour above); all of its files are written when the last solve succeeds, none if one fails.
for batch in MODE_JOBS:

    rule:
        name:
            batch["rule"]
        input:
            batch["packing"],
        output:
            batch["outputs"],
        log:
            study(f"logs/modes/{batch['name']}.log"),
        benchmark:
            study(f"benchmarks/modes/{batch['name']}.tsv")
        # after the longest frequency sweeps (priorities 0-9 by their estimate), before the short jobs
        priority: 5
        conda:
            ENV
        # one core each: dense LAPACK runs are best one per core, and `jns modes` solves the contour's
        # slices in one process with one BLAS thread (jns.modes.contour), so two jobs side by side
        # use both cores
        threads: 1
        resources:
            mem_mb=batch["mem_mb"],
            runtime=batch["runtime"],
        params:
            gamma_hat=batch["gamma_hat"],
            method=f"--method auto --omega-max {config['modes']['omega_max']}",
            springs=config["modes"]["springs"],
        shell:
            MODES_SHELL


rule mode_vectors:
    """Dense modes with eigenvectors, for the mode pictures."""
    input:
        scheme("packing", dim=DIM, tile="N{N}"),
    output:
        scheme("mode_vectors", dim=DIM),
    log:
        scheme("mode_vectors", "logs", DIM),
    benchmark:
        scheme("mode_vectors", "benchmarks", DIM)
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=job_memory("mode_vectors"),
        runtime=job_runtime("mode_vectors"),
    params:
        gamma_hat=lambda wildcards: wildcards.gamma_hat,
        method="--method dense --vectors",
        springs=config["modes"]["springs"],
    shell:
        MODES_SHELL
