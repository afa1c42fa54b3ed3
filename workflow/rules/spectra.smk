rule spectrum:
    """Line widths of one packing's response to plane-wave forces at one gamma_hat."""
    input:
        scheme("packing", tile="N{N}"),
    output:
        scheme("spectrum"),
    log:
        scheme("spectrum", "logs"),
    benchmark:
        scheme("spectrum", "benchmarks")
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
