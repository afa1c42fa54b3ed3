rule modes_cube:
    """Every mode of every (packing, gamma_hat) run in one NetCDF cube."""
    input:
        MODES,
    output:
        "results/cubes/modes.nc",
    log:
        "logs/cubes/modes.log",
    benchmark:
        "benchmarks/cubes/modes.tsv"
    conda:
        ENV
    script:
        "../../scripts/build_modes_cube.py"
