# One job per packing in the frequency domain, its whole sweep (every (gamma_hat, omega_hat) and
# polarization of it) in one process, every channel cut from one contact search
# (jns.waves.run.run_sweep); in LAMMPS one job per packing and gamma_hat. Each run still gets its
# own file; all of a job's files are written when its last run succeeds, none if any run fails.
for sweep in WAVE_SWEEPS:

    rule:
        name:
            sweep["rule"]
        input:
            sweep["packing"],
        output:
            sweep["outputs"],
        log:
            study(f"logs/waves/{sweep['name']}.log"),
        benchmark:
            study(f"benchmarks/waves/{sweep['name']}.tsv")
        priority: sweep["priority"]
        conda:
            ENV
        threads: 1
        resources:
            mem_mb=sweep["mem_mb"],
            runtime=sweep["runtime"],
        params:
            solver=sweep["solver"],
            gamma_hat=sweep["gamma_hat"],
            omega_hat=sweep["omega_hat"],
            polarizations=" ".join(map(str, config["waves"]["polarizations"])),
            tiles=config["waves"]["tiles"],
            springs=config["waves"]["springs"],
            dt=config["waves"]["dt"],
            unwrap=config["waves"]["unwrap"],
        shell:
            jns_shell(
                "wave {input} --solver {params.solver} --polarization {params.polarizations} "
                "--gamma-hat {params.gamma_hat} --omega-hat {params.omega_hat} --tiles {params.tiles} "
                "--springs {params.springs} --dt {params.dt} --unwrap {params.unwrap} --out {output}"
            )


rule waves:
    """The config's whole wave sweep."""
    input:
        WAVES,
