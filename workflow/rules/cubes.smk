rule modes_cube:
    """Every mode of every (packing, gamma_hat) run in one NetCDF cube."""
    input:
        MODES,
    output:
        study("results/cubes/modes.nc"),
    log:
        study("logs/cubes/modes.log"),
    benchmark:
        study("benchmarks/cubes/modes.tsv")
    conda:
        ENV
    script:
        "../../scripts/build_modes_cube.py"


rule waves_cube:
    """The fits of every wave run (both solvers) in one NetCDF cube per route (solver, channel,
    N), each over its own grid."""
    input:
        WAVES,
    output:
        WAVES_CUBE,
    log:
        study("logs/cubes/waves.log"),
    benchmark:
        study("benchmarks/cubes/waves.tsv")
    # the figures and claims wait on it: as soon as the last wave run is done
    priority: 20
    conda:
        ENV
    # its processes read the thousands of run files (the most of its time): it runs alone at the end
    threads: 2
    script:
        "../../scripts/build_waves_cube.py"


rule spectra_cube:
    """The fitted lines of every spectrum in one NetCDF cube."""
    input:
        SPECTRA,
    output:
        study("results/cubes/spectra.nc"),
    log:
        study("logs/cubes/spectra.log"),
    benchmark:
        study("benchmarks/cubes/spectra.tsv")
    conda:
        ENV
    script:
        "../../scripts/build_spectra_cube.py"


SPECTRA_CUBE = rules.spectra_cube.output if SPECTRA else []
