rule spectrum:
    """Line widths of one packing's response to plane-wave forces at one gamma_hat, every
    polarization from one factorisation per frequency."""
    input:
        scheme("packing", dim=DIM, tile="N{N}"),
    output:
        expand(
            scheme("spectrum", dim=DIM),
            polarization=config.get("spectra", {}).get("polarizations", []),
            allow_missing=True,
        ),
    log:
        scheme("spectrum", "logs", DIM, polarization="all"),
    benchmark:
        scheme("spectrum", "benchmarks", DIM, polarization="all")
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
        polarizations=" ".join(
            map(str, config.get("spectra", {}).get("polarizations", []))
        ),
    shell:
        jns_shell(
            "spectrum {input} --gamma-hat {wildcards.gamma_hat} --polarization {params.polarizations} "
            "--k-max {params.k_max} --broadening {params.broadening} --springs {params.springs} "
            "--dashpots {wildcards.dashpots} --out {output}"
        )
