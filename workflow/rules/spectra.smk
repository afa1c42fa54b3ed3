rule spectrum:
    """Line widths of one packing's response to plane-wave forces at one gamma_hat."""
    input:
        "results/packings/N{N}_P{P_hat}_seed{seed}.nc",
    output:
        "results/spectra/{dashpots}/{polarization}/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}.nc",
    log:
        "logs/spectra/{dashpots}/{polarization}/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}.log",
    benchmark:
        "benchmarks/spectra/{dashpots}/{polarization}/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}.tsv"
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=job_memory("spectrum"),
        runtime=job_runtime("spectrum"),
    params:
        k_max=config.get("spectra", {}).get("k_max", 1.0),
        broadening=config.get("spectra", {}).get("broadening", 0.03),
        springs=config["modes"]["springs"],
    shell:
        "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 "
        "jns spectrum {input} --gamma-hat {wildcards.gamma_hat} --polarization {wildcards.polarization} "
        "--k-max {params.k_max} --broadening {params.broadening} --springs {params.springs} --dashpots {wildcards.dashpots} --out {output} 2> {log}"
