rule wave:
    """One driven channel (LAMMPS): tiles of the packing N{N}_P{P_hat}_seed{seed}, driven at
    omega_hat = {ratio} omega_c, omega_c = P_hat^(1/2) (the packing's target P_hat)."""
    input:
        "results/packings/N{N}_P{P_hat}_seed{seed}.nc",
    output:
        "results/waves/{polarization}/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.nc",
    log:
        "logs/waves/{polarization}/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.log",
    benchmark:
        "benchmarks/waves/{polarization}/N{N}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.tsv"
    params:
        omega_hat=lambda wc: float(wc.ratio) * float(wc.P_hat) ** 0.5,
        tiles=config["waves"]["tiles"],
        springs=config["waves"]["springs"],
        dt=config["waves"]["dt"],
        unwrap=config["waves"]["unwrap"],
    threads: 1
    resources:
        mem_mb=2000,
    conda:
        ENV
    shell:
        "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 "
        "jns wave {input} --polarization {wildcards.polarization} --gamma-hat {wildcards.gamma_hat} "
        "--omega-hat {params.omega_hat} --tiles {params.tiles} --springs {params.springs} --dt {params.dt} "
        "--unwrap {params.unwrap} "
        "--out {output} 2> {log}"


rule waves:
    """The config's whole wave sweep."""
    input:
        WAVES,
