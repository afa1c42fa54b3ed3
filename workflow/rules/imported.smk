# Studies on imported packings (config imported_packings): each file downloaded (a URL) or read
# (a path), imported with what the config declares of it checked, then run through the stages
# the config names by the generated packings' own rules, under file names and into cubes of their
# own (jns.plan's imported_* schemes).


rule fetch_packing:
    """An imported packing's file from its URL (with JNS_IMPORT_DIR set: from that folder),
    written only if its sha256 is the config's."""
    output:
        scheme("imported_source"),
    log:
        scheme("imported_source", "logs"),
    benchmark:
        scheme("imported_source", "benchmarks")
    conda:
        ENV
    threads: 1
    params:
        url=lambda wildcards: shlex.quote(IMPORTED[wildcards.label]["url"]),
        sha256=lambda wildcards: IMPORTED[wildcards.label]["sha256"],
    # a refusal (offline, a checksum that differs) on the console too
    shell:
        "jns fetch {params.url} --sha256 {params.sha256} --out {output} 2> {log}"
        + REFUSAL_ON_CONSOLE


rule import_packing:
    """An imported packing: its rattlers removed, its N, P_hat and sha256 checked against the
    config, its P_hat and seed recorded as the study's index of it."""
    input:
        imported_source,
    output:
        scheme("imported_packing"),
    log:
        scheme("imported_packing", "logs"),
    benchmark:
        scheme("imported_packing", "benchmarks")
    priority: 10
    conda:
        ENV
    threads: 1
    resources:
        mem_mb=job_memory("import"),
        runtime=job_runtime("import"),
    params:
        options=import_options,
    shell:
        jns_shell("import {input:q} {params.options} --out {output}")
        + REFUSAL_ON_CONSOLE


use rule packing_summary as imported_packing_summary with:
    input:
        IMPORTED_PACKINGS,
    output:
        IMPORTED_SUMMARY,
    log:
        "logs/packings/imported/summary.log",
    benchmark:
        "benchmarks/packings/imported/summary.tsv"


# their modes and wave sweeps are among MODE_JOBS (modes.smk) and WAVE_SWEEPS (waves.smk)
use rule spectrum as imported_spectrum with:
    input:
        scheme("imported_packing"),
    output:
        expand(
            scheme("imported_spectrum"),
            polarization=config.get("spectra", {}).get("polarizations", []),
            allow_missing=True,
        ),
    log:
        scheme("imported_spectrum", "logs", polarization="all"),
    benchmark:
        scheme("imported_spectrum", "benchmarks", polarization="all")


# their cubes: one file each (the waves' too: one grid, the waves' own, so no parts to keep apart)
use rule modes_cube as imported_modes_cube with:
    input:
        IMPORTED_MODES,
    output:
        scheme("imported_cube", kind="modes"),
    log:
        "logs/cubes/imported/modes.log",
    benchmark:
        "benchmarks/cubes/imported/modes.tsv"
    params:
        packings="imported",


use rule waves_cube as imported_waves_cube with:
    input:
        IMPORTED_WAVES,
    output:
        scheme("imported_cube", kind="waves"),
    log:
        "logs/cubes/imported/waves.log",
    benchmark:
        "benchmarks/cubes/imported/waves.tsv"
    params:
        packings="imported",


use rule spectra_cube as imported_spectra_cube with:
    input:
        IMPORTED_SPECTRA,
    output:
        scheme("imported_cube", kind="spectra"),
    log:
        "logs/cubes/imported/spectra.log",
    benchmark:
        "benchmarks/cubes/imported/spectra.tsv"
    params:
        packings="imported",


rule imported:
    """The imported packings' summary and cubes."""
    input:
        IMPORTED_SUMMARY,
        list(IMPORTED_CUBES.values()),


rule figure_imported_packings:
    """The imported packings beside jns' own: phi, z and their own pressure against P_hat, and
    (with the modes stage) each one's damped modes and density of states beside jns' packings
    at the nearest P_hat."""
    input:
        packings="results/packings/summary.csv",
        # one file, not a list of one (a list reaches the script as a list)
        imported_packings=IMPORTED_SUMMARY[0] if IMPORTED_SUMMARY else [],
        modes="results/cubes/modes.nc",
        imported_modes=IMPORTED_CUBES.get("modes", []),
    output:
        png=report(
            "results/figures/imported_packings.png",
            caption="../report/imported_packings.rst",
            category="Imported packings",
        ),
        pdf="results/figures/imported_packings.pdf",
    log:
        "logs/figures/imported_packings.log",
    benchmark:
        "benchmarks/figures/imported_packings.tsv"
    conda:
        ENV
    params:
        name=config.get("imported_packings", {}).get("name", "imported packings"),
    script:
        "../../scripts/figure_imported_packings.py"


# in the figures (figures.smk) when the config has imported packings
IMPORTED_FIGURE = rules.figure_imported_packings.output if IMPORTED else []
