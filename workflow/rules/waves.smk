rule wave_lammps:
    """One driven channel in LAMMPS: tiles of the packing {tile}_P{P_hat}_seed{seed} (a long
    packing, N{N}_A{aspect}: one copy, cut to length), driven at omega_hat = {ratio} omega_c.
    """
    input:
        scheme("packing"),
    output:
        scheme("wave", solver="lammps"),
    log:
        scheme("wave", "logs", solver="lammps"),
    benchmark:
        scheme("wave", "benchmarks", solver="lammps")
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=job_memory("wave_lammps"),
        runtime=job_runtime("wave_lammps"),
    params:
        omega_hat=wave_omega_hat,
        tiles=config["waves"]["tiles"],
        springs=config["waves"]["springs"],
        dt=config["waves"]["dt"],
        unwrap=config["waves"]["unwrap"],
    shell:
        "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 "
        "jns wave {input} --polarization {wildcards.polarization} --gamma-hat {wildcards.gamma_hat} "
        "--omega-hat {params.omega_hat} --tiles {params.tiles} --springs {params.springs} --dt {params.dt} "
        "--unwrap {params.unwrap} --out {output} 2> {log}"


# The frequency domain: one job per packing, its whole sweep (every (gamma_hat, omega_hat) and
# polarization of it) in one process, every channel cut from one contact search
# (jns.waves.run.run_sweep). Each run still gets its own file; all of them are written when the
# last run succeeds, none if any run fails.
for sweep in FREQUENCY_SWEEPS:

    rule:
        name:
            sweep["rule"]
        input:
            sweep["packing"],
        output:
            sweep["outputs"],
        log:
            f"logs/waves/frequency/{sweep['name']}.log",
        benchmark:
            f"benchmarks/waves/frequency/{sweep['name']}.tsv"
        priority: sweep["priority"]
        conda:
            ENV
        threads: 1
        resources:
            mem_mb=sweep["mem_mb"],
            runtime=sweep["runtime"],
        params:
            gamma_hat=sweep["gamma_hat"],
            omega_hat=sweep["omega_hat"],
            polarizations=" ".join(config["waves"]["polarizations"]),
            tiles=config["waves"]["tiles"],
            springs=config["waves"]["springs"],
            dt=config["waves"]["dt"],
            unwrap=config["waves"]["unwrap"],
        shell:
            "OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 "
            "jns wave {input} --solver frequency --polarization {params.polarizations} --gamma-hat {params.gamma_hat} "
            "--omega-hat {params.omega_hat} --tiles {params.tiles} --springs {params.springs} --dt {params.dt} "
            "--unwrap {params.unwrap} --out {output} 2> {log}"


rule waves:
    """The config's whole wave sweep."""
    input:
        WAVES,
