rule modes:
    """Damped modes of one packing at one gamma_hat (dense up to N = 500, contour above)."""
    input:
        "results/packings/N{N}_P{P_hat}_seed{seed}.nc",
    output:
        "results/modes/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}.nc",
    log:
        "logs/modes/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}.log",
    benchmark:
        "benchmarks/modes/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}.tsv"
    conda:
        ENV
    # dense LAPACK runs are best one per core; the contour solver uses both
    threads: lambda wildcards: 1 if int(wildcards.N) <= 500 else 2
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
        "results/packings/N{N}_P{P_hat}_seed{seed}.nc",
    output:
        "results/modes/vectors/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}.nc",
    log:
        "logs/modes/vectors_N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}.log",
    benchmark:
        "benchmarks/modes/vectors_N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}.tsv"
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=job_memory("modes"),
        runtime=job_runtime("modes"),
    params:
        springs=config["modes"]["springs"],
    shell:
        "OMP_NUM_THREADS={threads} OPENBLAS_NUM_THREADS={threads} "
        "jns modes {input} --gamma-hat {wildcards.gamma_hat} --method dense --springs {params.springs} "
        "--vectors --out {output} 2> {log}"
