rule wave_lammps:
    """One driven channel in LAMMPS: tiles of the packing {tile}_P{P_hat}_seed{seed} (a long
    packing, N{N}_A{aspect}: one copy, cut to length), driven at omega_hat = {ratio} omega_c."""
    input:
        "results/packings/{tile}_P{P_hat}_seed{seed}.nc",
    output:
        "results/waves/lammps/{polarization}/{tile}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.nc",
    log:
        "logs/waves/lammps/{polarization}/{tile}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.log",
    benchmark:
        "benchmarks/waves/lammps/{polarization}/{tile}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.tsv"
    params:
        omega_hat=wave_omega_hat,
        tiles=config["waves"]["tiles"],
        springs=config["waves"]["springs"],
        dt=config["waves"]["dt"],
        unwrap=config["waves"]["unwrap"],
    threads: 1
    resources:
        mem_mb=job_memory("wave_lammps"),
        runtime=job_runtime("wave_lammps"),
    conda:
        ENV
    shell:
        "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 "
        "jns wave {input} --polarization {wildcards.polarization} --gamma-hat {wildcards.gamma_hat} "
        "--omega-hat {params.omega_hat} --tiles {params.tiles} --springs {params.springs} --dt {params.dt} "
        "--unwrap {params.unwrap} --out {output} 2> {log}"


rule wave_frequency:
    """The same channels' steady states: every polarization of the config in one job, one
    channel and one sparse factorisation."""
    input:
        "results/packings/{tile}_P{P_hat}_seed{seed}.nc",
    output:
        expand(
            "results/waves/frequency/{polarization}/{{tile}}_P{{P_hat}}_seed{{seed}}_gamma{{gamma_hat}}_w{{ratio}}.nc",
            polarization=config["waves"]["polarizations"],
        ),
    log:
        "logs/waves/frequency/{tile}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.log",
    benchmark:
        "benchmarks/waves/frequency/{tile}_P{P_hat}_seed{seed}_gamma{gamma_hat}_w{ratio}.tsv"
    params:
        omega_hat=wave_omega_hat,
        polarizations=" ".join(config["waves"]["polarizations"]),
        tiles=config["waves"]["tiles"],
        springs=config["waves"]["springs"],
        dt=config["waves"]["dt"],
        unwrap=config["waves"]["unwrap"],
    threads: 1
    resources:
        mem_mb=job_memory("wave_frequency"),
        runtime=job_runtime("wave_frequency"),
    conda:
        ENV
    shell:
        "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 "
        "jns wave {input} --solver frequency --polarization {params.polarizations} --gamma-hat {wildcards.gamma_hat} "
        "--omega-hat {params.omega_hat} --tiles {params.tiles} --springs {params.springs} --dt {params.dt} "
        "--unwrap {params.unwrap} --out {output} 2> {log}"


rule waves:
    """The config's whole wave sweep."""
    input:
        WAVES,
