rule modes:
    """Damped modes of one packing at one gamma_hat (dense up to N = 500, contour above)."""
    input:
        scheme("packing", tile="N{N}"),
    output:
        scheme("modes"),
    log:
        scheme("modes", "logs"),
    benchmark:
        scheme("modes", "benchmarks")
    # after the longest frequency sweeps (priorities 0-9 by their estimate), before the short jobs
    priority: 5
    conda:
        ENV
    # one core each: dense LAPACK runs are best one per core, and `jns modes` solves the contour's
    # slices in one process with one BLAS thread (jns.modes.contour), so two jobs side by side
    # use both cores
    threads: 1
    resources:
        mem_mb=job_memory("modes"),
        runtime=job_runtime("modes"),
    params:
        omega_max=config["modes"]["omega_max"],
        springs=config["modes"]["springs"],
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads} "
        "jns modes {input} --gamma-hat {wildcards.gamma_hat} --method auto --omega-max {params.omega_max} "
        "--springs {params.springs} --out {output} 2> {log}"


rule mode_vectors:
    """Dense modes with eigenvectors, for the mode pictures."""
    input:
        scheme("packing", tile="N{N}"),
    output:
        scheme("mode_vectors"),
    log:
        scheme("mode_vectors", "logs"),
    benchmark:
        scheme("mode_vectors", "benchmarks")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=job_memory("mode_vectors"),
        runtime=job_runtime("mode_vectors"),
    params:
        springs=config["modes"]["springs"],
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads} "
        "jns modes {input} --gamma-hat {wildcards.gamma_hat} --method dense --springs {params.springs} "
        "--vectors --out {output} 2> {log}"
