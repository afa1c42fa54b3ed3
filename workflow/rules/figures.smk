rule figure_modes:
    """Fig. 3(a) (beta/gamma against omega at the smallest gamma_hat, highest and lowest P_hat as
    the paper: the plane-wave branch against the scattering plateau, with the modes of
    Fig. 3(b-e) labelled) and Fig. 4 (every P_hat, one column per gamma_hat, against omega and
    omega / omega_c)."""
    input:
        cube=study("results/cubes/modes.nc"),
    output:
        spectrum_png=report(
            study("results/figures/fig3a_mode_spectrum.png"),
            caption="../report/fig3a_mode_spectrum.rst",
            category="Damped modes",
        ),
        spectrum_pdf=study("results/figures/fig3a_mode_spectrum.pdf"),
        gamma_panels_png=report(
            study("results/figures/fig4_modes_over_gamma.png"),
            caption="../report/fig4_modes_over_gamma.rst",
            category="Damped modes",
        ),
        gamma_panels_pdf=study("results/figures/fig4_modes_over_gamma.pdf"),
    log:
        study("logs/figures/modes.log"),
    benchmark:
        study("benchmarks/figures/modes.tsv")
    conda:
        ENV
    params:
        gamma_hat=MODE_FIGURE["gamma_hat"],
        pressures=MODE_FIGURE["pressures"],
        # the modes of Fig. 3(b-e) labelled (none in 3D: no pictures)
        picture={key: MODE_FIGURE[key] for key in ("N", "seed")} if DIM == 2 else None,
    script:
        "../../scripts/figure_modes.py"


# the pictures draw disks: a 2D study's (jns.plan.picture_runs: none in 3D)
if PICTURE_RUNS:

    rule figure_mode_pictures:
        """Fig. 3(b-e): a plane-wave-like mode at high P_hat; at low P_hat a mode near omega_c, a
        scattering mode and a plane-wave-like one."""
        input:
            high_packing=run_path("packing", PICTURE_RUNS[0]),
            low_packing=run_path("packing", PICTURE_RUNS[-1]),
            high_modes=run_path("mode_vectors", PICTURE_RUNS[0]),
            low_modes=run_path("mode_vectors", PICTURE_RUNS[-1]),
        output:
            png=report(
                study("results/figures/fig3be_mode_pictures.png"),
                caption="../report/fig3be_mode_pictures.rst",
                category="Damped modes",
            ),
            pdf=study("results/figures/fig3be_mode_pictures.pdf"),
        log:
            study("logs/figures/mode_pictures.log"),
        benchmark:
            study("benchmarks/figures/mode_pictures.tsv")
        conda:
            ENV
        script:
            "../../scripts/figure_mode_pictures.py"


rule figure_waves:
    """Figs. 5 (wave speeds and moduli), 6 (alpha against gamma at P_hat near 0.02, as the
    paper), 9 and 10 (the attenuation collapses, shear and compression: the paper's two
    normalizations with the fitted a and b, one column per gamma_hat over the other dampings in
    grey, since 42 curves in one panel hide one another and a damping normalization is judged
    between dampings) and the sediment's attenuation in physical units, by the fit of
    waves.fit, with the LAMMPS runs on top; and the coherent field's conversion and Ioffe-Regel
    ratios, from the waves cube."""
    input:
        cube=WAVES_CUBE,
    output:
        speed_png=report(
            study("results/figures/fig5_wave_speed.png"),
            caption="../report/fig5_wave_speed.rst",
            category="Waves",
        ),
        speed_pdf=study("results/figures/fig5_wave_speed.pdf"),
        damping_png=report(
            study("results/figures/fig6_attenuation_vs_damping.png"),
            caption="../report/fig6_attenuation_vs_damping.rst",
            category="Waves",
        ),
        damping_pdf=study("results/figures/fig6_attenuation_vs_damping.pdf"),
        shear_png=report(
            study("results/figures/fig9_shear_attenuation.png"),
            caption="../report/fig9_shear_attenuation.rst",
            category="Waves",
        ),
        shear_pdf=study("results/figures/fig9_shear_attenuation.pdf"),
        compression_png=report(
            study("results/figures/fig10_compression_attenuation.png"),
            caption="../report/fig10_compression_attenuation.rst",
            category="Waves",
        ),
        compression_pdf=study("results/figures/fig10_compression_attenuation.pdf"),
        sediment_png=report(
            study("results/figures/sediment_attenuation.png"),
            caption="../report/sediment_attenuation.rst",
            category="Physical units",
        ),
        sediment_pdf=study("results/figures/sediment_attenuation.pdf"),
        coherent_png=report(
            study("results/figures/coherent_field.png"),
            caption="../report/coherent_field.rst",
            category="Waves",
        ),
        coherent_pdf=study("results/figures/coherent_field.pdf"),
    log:
        study("logs/figures/waves.log"),
    benchmark:
        study("benchmarks/figures/waves.tsv")
    conda:
        ENV
    params:
        solver=FIGURE.solver,
        p_hat=FIGURE.P_hat,
        fit=FIGURE.fit,
        undamped=config.get("zero_damping", {}).get("gamma_hat", []),
    script:
        "../../scripts/figure_waves.py"


rule figure_tile_sizes:
    """Attenuation against omega / omega_c for the tile sizes of the tile-size study and the
    widths of the long-channel study, with the Bragg frequencies of each tiling marked, and the
    same numbers as a table."""
    input:
        cube=WAVES_CUBE,
    output:
        figure_png=report(
            study("results/figures/tile_sizes.png"),
            caption="../report/tile_sizes.rst",
            category="Waves",
        ),
        figure_pdf=study("results/figures/tile_sizes.pdf"),
        markdown=study("results/tables/tile_sizes.md"),
        csv=study("results/tables/tile_sizes.csv"),
    log:
        study("logs/figures/tile_sizes.log"),
    benchmark:
        study("benchmarks/figures/tile_sizes.tsv")
    conda:
        ENV
    params:
        solver=FIGURE.solver,
        p_hat=TILE_SIZE_FIGURE[0],
        gamma_hat=TILE_SIZE_FIGURE[1],
    script:
        "../../scripts/figure_tile_sizes.py"


rule figure_wave_particles:
    """Figs. 7 (compression) and 8 (shear): particle amplitudes and phases below and above
    omega_c, at P_hat near 0.02 and gamma_hat near 0.1."""
    input:
        compression=PARTICLE_RUNS.get("compression", []),
        shear=PARTICLE_RUNS.get("shear", []),
    output:
        compression_png=report(
            study("results/figures/fig7_compression_particles.png"),
            caption="../report/fig7_compression_particles.rst",
            category="Waves",
        ),
        compression_pdf=study("results/figures/fig7_compression_particles.pdf"),
        shear_png=report(
            study("results/figures/fig8_shear_particles.png"),
            caption="../report/fig8_shear_particles.rst",
            category="Waves",
        ),
        shear_pdf=study("results/figures/fig8_shear_particles.pdf"),
    log:
        study("logs/figures/wave_particles.log"),
    benchmark:
        study("benchmarks/figures/wave_particles.tsv")
    conda:
        ENV
    script:
        "../../scripts/figure_wave_particles.py"


rule wave_solvers:
    """The LAMMPS / frequency-domain cross-validation: a table and a side-by-side figure."""
    input:
        cube=WAVES_CUBE,
    output:
        markdown=study("results/tables/wave_solvers.md"),
        csv=study("results/tables/wave_solvers.csv"),
        figure_png=report(
            study("results/figures/wave_solvers.png"),
            caption="../report/wave_solvers.rst",
            category="Solver cross-validation",
        ),
        figure_pdf=study("results/figures/wave_solvers.pdf"),
    log:
        study("logs/figures/wave_solvers.log"),
    benchmark:
        study("benchmarks/figures/wave_solvers.tsv")
    conda:
        ENV
    script:
        "../../scripts/compare_wave_solvers.py"


SOLVER_COMPARISON = rules.wave_solvers.output if select.compares_solvers(config) else []


rule claims:
    """The claims table: every quantitative claim of the paper beside what jns measured, one row
    per claim (results/claims.md) and one per claim and route (results/claims.csv)."""
    input:
        waves=WAVES_CUBE,
        modes=study("results/cubes/modes.nc"),
        packings=study("results/packings/summary.csv"),
        spectra=SPECTRA_CUBE,
        imported=IMPORTED_WAVES_CUBE,
    output:
        markdown=study("results/claims.md"),
        csv=report(
            study("results/claims.csv"),
            caption="../report/claims.rst",
            category="Claims",
        ),
    log:
        study("logs/figures/claims.log"),
    benchmark:
        study("benchmarks/figures/claims.tsv")
    conda:
        ENV
    params:
        solvers=WAVE_SOLVERS,
        tile_sizes=config.get("tile_sizes", {}),
        long_channels=config.get("long_channels", {}),
        zero_damping=config.get("zero_damping", {}),
        imported_name=config.get("imported_packings", {}).get(
            "name", "imported packings"
        ),
    script:
        "../../scripts/build_claims.py"


rule findings:
    """The study's findings in words, written from the claims long table and the waves cube
    (jns.analysis.findings): the headline route, the verdict counts, each claim beside the paper's
    value, and the notable findings where the study measured them."""
    input:
        claims=rules.claims.output.csv,
        waves=WAVES_CUBE,
    output:
        report(
            study("results/findings.md"),
            caption="../report/findings.rst",
            category="Claims",
        ),
    log:
        study("logs/figures/findings.log"),
    benchmark:
        study("benchmarks/figures/findings.tsv")
    conda:
        ENV
    script:
        "../../scripts/build_findings.py"


rule figure_spectra:
    """S(k, omega) maps; the spectral attenuation beside the driven waves' and the damping share
    of the line widths; the table of attenuation three ways (waves, spectra, modes)."""
    input:
        cube=study("results/cubes/spectra.nc"),
        waves=WAVES_CUBE,
        modes=study("results/cubes/modes.nc"),
        maps=SPECTRUM_MAPS,
    output:
        map_png=report(
            study("results/figures/spectrum_map.png"),
            caption="../report/spectrum_map.rst",
            category="Spectra",
        ),
        map_pdf=study("results/figures/spectrum_map.pdf"),
        attenuation_png=report(
            study("results/figures/spectral_attenuation.png"),
            caption="../report/spectral_attenuation.rst",
            category="Spectra",
        ),
        attenuation_pdf=study("results/figures/spectral_attenuation.pdf"),
        markdown=study("results/tables/attenuation_three_ways.md"),
        csv=study("results/tables/attenuation_three_ways.csv"),
    log:
        study("logs/figures/spectra.log"),
    benchmark:
        study("benchmarks/figures/spectra.tsv")
    conda:
        ENV
    params:
        solver=FIGURE.solver,
        fit=FIGURE.fit,
    script:
        "../../scripts/figure_spectra.py"


SPECTRA_FIGURES = rules.figure_spectra.output if SPECTRA else []


rule claims_3d:
    """The 3D claims table: each 2D claim asked again in 3D where it applies, beside the 3D
    jamming anchors and the 3D Rayleigh exponent (jns.analysis.claims.three_d), one row per claim
    (results/3d/claims_3d.md, .csv)."""
    input:
        waves=WAVES_CUBE,
        modes=study("results/cubes/modes.nc"),
        packings=study("results/packings/summary.csv"),
        spectra=SPECTRA_CUBE,
    output:
        markdown=study("results/claims_3d.md"),
        csv=report(
            study("results/claims_3d.csv"),
            caption="../report/claims_3d.rst",
            category="Claims",
        ),
    log:
        study("logs/figures/claims_3d.log"),
    benchmark:
        study("benchmarks/figures/claims_3d.tsv")
    conda:
        ENV
    params:
        solver=FIGURE.solver,
    script:
        "../../scripts/build_claims_3d.py"


# a 3D study's figures are those that draw cubes (Figs. 3a, 4, 5, 6, 9, 10, the spectra, the
# solvers' comparison, the tile sizes where that study runs), not the particle pictures (Figs.
# 3b-e, 7, 8: drawings of disks); its claims are the 3D table, without the 2D table's findings
FLAT = DIM == 2
MODE_PICTURES = rules.figure_mode_pictures.output if FLAT else []
WAVE_PARTICLES = rules.figure_wave_particles.output if FLAT else []
TILE_SIZES = rules.figure_tile_sizes.output if FLAT or "tile_sizes" in config else []
CLAIMS = (
    [rules.claims.output, rules.findings.output] if FLAT else rules.claims_3d.output
)


rule figures:
    """Every figure, from the cubes (and per-run particle data) only."""
    input:
        rules.figure_modes.output,
        MODE_PICTURES,
        SOLVER_COMPARISON,
        rules.figure_waves.output,
        WAVE_PARTICLES,
        TILE_SIZES,
        CLAIMS,
        SPECTRA_FIGURES,
        IMPORTED_FIGURE,
