"""The wave figures draw what the analysis measures: the fitted exponents, the normalizations,
the LAMMPS overlay and the values off an axis, on a synthetic runs table of known laws."""

import numpy as np
import pandas as pd
import pytest

from jns.analysis.wave_scaling import gamma_exponent
from jns.figures import plt
from jns.figures.wave_plots import (
    CONTEXT,
    attenuation_collapse_figure,
    attenuation_vs_damping_figure,
    coherent_field_figure,
)

PRESSURES, GAMMAS, RATIOS = (0.1, 0.02, 0.005), (0.001, 0.01, 0.1), (0.2, 0.5, 2.0, 4.0)
A = 0.4  # the gamma_hat exponent above omega_c


def runs_table(seeds=(1, 2)) -> pd.DataFrame:
    """alpha = gamma (omega / omega_c)^2 below omega_c and gamma^A omega / omega_c above, with 1%
    noise per seed; conversion ratio 0.1, and 1e30 at one cell."""
    rng = np.random.default_rng(1)
    rows = []
    for polarization in ("compression", "shear"):
        for p_hat in PRESSURES:
            for gamma_hat in GAMMAS:
                for ratio in RATIOS:
                    for seed in seeds:
                        alpha = gamma_hat * ratio**2 if ratio < 1 else gamma_hat**A * ratio
                        rows.append(
                            {
                                "polarization": polarization,
                                "N": 400,
                                "seed": seed,
                                "P_hat": p_hat,
                                "gamma_hat": gamma_hat,
                                "omega_over_omega_c": ratio,
                                "omega_hat": ratio * p_hat**0.5,
                                "alpha_hat": alpha * np.exp(0.01 * rng.standard_normal()),
                                "conversion_ratio": 1e30
                                if (p_hat, gamma_hat, ratio) == (0.1, 0.1, 4.0)
                                else 0.1,
                                "ioffe_regel": 10.0,
                            }
                        )
    return pd.DataFrame(rows)


def data_lines(ax):
    """The (x, y) of the coloured curves of a panel (no grey context, guides or error caps)."""
    return [
        line.get_data()
        for line in ax.get_lines()
        if line.get_color() not in (CONTEXT, "k") and line.get_marker() not in ("None", "", "_", None)
    ]


def test_collapse_figure_has_a_column_per_damping_the_fitted_exponent_and_the_collapse():
    runs = runs_table()
    fig = attenuation_collapse_figure(runs, "shear")
    axes = np.array(fig.axes).reshape(2, len(GAMMAS))
    fit = gamma_exponent(runs, "shear", "above")
    assert fit.exponent == pytest.approx(A, abs=0.02)
    assert f"a = {fit}" in fig._suptitle.get_text()
    assert all(ax.get_legend() is None for ax in fig.axes) and len(fig.legends) == 1  # no legend on the data
    # bottom row: alpha / gamma^a above omega_c is the same curve in every damping's panel
    at_two = [y[list(x).index(2.0)] for ax in axes[1] for x, y in data_lines(ax) if 2.0 in list(x)]
    assert len(at_two) == len(GAMMAS) * len(PRESSURES)
    assert np.ptp(np.log(at_two)) < 0.05
    # top row: alpha / gamma below omega_c collapses; above it spreads by gamma^(a - 1)
    at_half = [y[list(x).index(0.5)] for ax in axes[0] for x, y in data_lines(ax)]
    assert np.ptp(np.log(at_half)) < 0.05
    plt.close(fig)


def test_damping_figure_draws_the_lammps_runs_on_top_at_the_chosen_pressure():
    runs = runs_table()
    overlay = runs_table(seeds=(1,)).assign(alpha_hat=lambda t: 2 * t.alpha_hat)
    fig = attenuation_vs_damping_figure(runs, 0.03, overlay)
    assert fig.axes[0].get_title(loc="left") == r"(a) compression, $\hat P$ = 0.02"
    crosses = [line for line in fig.axes[0].get_lines() if line.get_marker() == "X" and len(line.get_xdata())]
    expected = overlay[(overlay.polarization == "compression") & (overlay.P_hat == 0.02)]
    assert sum(len(line.get_xdata()) for line in crosses) == len(expected)
    drawn = np.sort(np.concatenate([line.get_ydata() for line in crosses]))
    assert drawn == pytest.approx(np.sort(expected.alpha_hat.to_numpy()))
    plt.close(fig)


def test_coherent_field_counts_the_means_off_its_axis():
    runs = runs_table()
    runs.loc[runs.polarization == "shear", "conversion_ratio"] = 0.1
    fig = coherent_field_figure(runs)
    compression, shear = fig.axes[0], fig.axes[1]  # the top row
    assert compression.get_title(loc="left") == "compression drive; 1 means above the axis (up to 1e+30)"
    assert shear.get_title(loc="left") == "shear drive"
    plt.close(fig)


@pytest.mark.parametrize("ratio", [0.5, 1.0, 2.0])
def test_figures_of_one_value_per_axis_have_their_size(tmp_path, ratio):
    """One P_hat, gamma_hat and ratio (a minimal study): every figure keeps its size, with
    no guide label drawn far off its collapsed log axes."""
    from PIL import Image

    from jns.figures import save

    runs = runs_table(seeds=(1,))
    runs = runs[(runs.P_hat == 0.1) & (runs.gamma_hat == 0.1)].assign(omega_over_omega_c=ratio).iloc[:1]
    for polarization in ("shear", "compression"):
        one = runs.assign(polarization=polarization)
        for figure in (
            attenuation_collapse_figure(one, polarization),
            attenuation_vs_damping_figure(one, 0.1),
        ):
            width, height = figure.get_size_inches()
            save(figure, [tmp_path / "f.png"])
            with Image.open(tmp_path / "f.png") as image:
                assert image.size[0] <= 1.5 * 150 * width and image.size[1] <= 1.5 * 150 * height


def test_a_collapsed_log_axis_is_spread_over_a_decade(tmp_path):
    from jns.figures import save

    fig, ax = plt.subplots(figsize=(3, 2))
    ax.set_yscale("log")
    ax.set_ylim(0.8510409005476017, 0.8510409005476018)
    ax.text(1, 0.14, "2")
    save(fig, [tmp_path / "f.png"])
    assert ax.get_ylim() == pytest.approx((0.8510409005476017 / 10**0.5, 0.8510409005476018 * 10**0.5))


def modes_table(pressures, seeds, n=20, gammas=(0.01, 0.1)):
    """A synthetic modes cube: 2n modes per (P_hat, seed, gamma_hat), beta = gamma omega^2,
    two of them zero modes."""
    import xarray as xr

    pieces = []
    for p_hat in pressures:
        for seed in seeds:
            for gamma_hat in gammas:
                omega = np.concatenate([[0.0, 0.0], np.geomspace(0.01, 2.0, 2 * n - 2)])
                pieces.append(
                    xr.Dataset(
                        {"omega_hat": ("mode", omega), "beta_hat": ("mode", gamma_hat * omega**2)},
                        coords={
                            name: ("mode", np.full(2 * n, value))
                            for name, value in (
                                ("P_hat", p_hat),
                                ("gamma_hat", gamma_hat),
                                ("N", n),
                                ("N_particles", n),
                                ("seed", seed),
                            )
                        },
                    )
                )
    return xr.concat(pieces, dim="mode")


def test_the_imported_packings_figure_sets_each_beside_jns_nearest_pressure(tmp_path):
    """Summaries and modes cubes of both kinds: the descriptor row, then one column per imported
    packing with jns' packings at the nearest P_hat; without modes, the descriptor row alone."""
    from jns.analysis.scaling import nearest_on_log_scale
    from jns.figures import save
    from jns.figures.imported import cumulative_states, packings_figure

    assert nearest_on_log_scale((0.001, 0.002, 0.1), 0.00121) == 0.001
    assert nearest_on_log_scale((0.001, 0.1), 0.217) == 0.1 and np.isnan(nearest_on_log_scale((), 0.1))
    omega, fraction = cumulative_states(np.array([0.3, 0.0, 0.1, 0.2]), 2)
    assert omega.tolist() == [0.1, 0.2, 0.3] and fraction.tolist() == [0.25, 0.5, 0.75]

    generated = pd.DataFrame(
        {"P_hat": [0.001, 0.01, 0.1], "phi": [0.84, 0.85, 0.88], "z_mean": [4.1, 4.4, 5.2], "N": 20}
    )
    imported = pd.DataFrame(
        {
            "P_hat": [0.0012, 0.2],
            "phi": [0.84, 0.9],
            "z_mean": [4.1, 5.5],
            "N": 20,
            "source_pressure": [0.0011, 0.2],
        }
    )
    fig = packings_figure(
        generated,
        imported,
        modes_table((0.001, 0.01, 0.1), (1, 2)),
        modes_table((0.0012, 0.2), (1,)),
        name="their packings",
    )
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    assert titles == [r"$\hat P$ = 0.0012 (jns: 0.001)", r"$\hat P$ = 0.2 (jns: 0.1)"]
    spectrum = next(ax for ax in fig.axes if ax.get_title().startswith(r"$\hat P$ = 0.0012"))
    lines = [line for line in spectrum.get_lines() if line.get_marker() not in ("None", "", None)]
    assert len(lines) == 3  # two jns seeds and the imported packing, zero modes left out
    assert all(len(line.get_xdata()) == 38 for line in lines)
    assert [text.get_text() for text in spectrum.get_legend().get_texts()] == [
        r"jns, $\hat P$ = 0.001",
        r"their packings, $\hat P$ = 0.0012",
    ]
    save(fig, [tmp_path / "f.png", tmp_path / "f.pdf"])
    assert (tmp_path / "f.png").stat().st_size > 0 and (tmp_path / "f.pdf").stat().st_size > 0
    alone = packings_figure(generated, imported.drop(columns="source_pressure"))
    assert len(alone.axes) == 3 and alone.axes[2].texts[0].get_text() == "no source pressure"
    plt.close(alone)
