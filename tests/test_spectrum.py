"""Spectral line widths: exact crystal lines, the normal-only dashpot control, the command."""

import numpy as np
import pytest
import xarray as xr
from conftest import triangular_crystal

from jns.cli import main
from jns.matrices import damping_matrix, stiffness_matrix
from jns.spectrum import fit_line, measure_spectrum, oscillator_line, wavevectors


@pytest.mark.parametrize("polarization", ["compression", "shear"])
def test_crystal_lines_are_the_exact_damped_bloch_modes(polarization):
    """A triangular crystal (k along a bond): e_k is an exact eigenvector of K' and Gamma', so
    Omega^2 = K'(k) and 2 beta = gamma_hat Gamma'(k) of each branch, to the fit's precision."""
    spacing, gamma_hat = 0.98, 0.05
    crystal = triangular_crystal(rows=8, cols=8, spacing=spacing)
    contacts = crystal.contacts()
    found = measure_spectrum(
        stiffness_matrix(contacts, crystal.n),
        damping_matrix(contacts, crystal.n),
        crystal.position,
        crystal.box,
        gamma_hat,
        polarization,
        k_max=3.0,
        omegas=np.linspace(0.05, 2.5, 2000),
    )
    k = found.k[0][np.isfinite(found.k[0])]
    near, far = 1 - np.cos(k * spacing), 1 - np.cos(k * spacing / 2)
    branch = 2 * near + far if polarization == "compression" else 3 * far
    assert len(k) == 3 and found.directions == ["x", "y"]  # not square: no average
    np.testing.assert_allclose(found.table("omega")[0, :3], np.sqrt(branch), rtol=1e-8)
    np.testing.assert_allclose(found.table("beta")[0, :3], gamma_hat * (2 * near + 4 * far) / 2, rtol=1e-7)
    assert (found.table("r2")[0, :3] > 1 - 1e-12).all()


def test_line_fit_recovers_a_sampled_oscillator_and_flags_unresolved_lines():
    omegas = np.geomspace(0.1, 1.0, 300)
    line = fit_line(omegas, oscillator_line(omegas, 2.0, 0.4, 0.01))
    assert (line.omega, line.beta, line.amplitude) == pytest.approx((0.4, 0.01, 2.0), rel=1e-8)
    assert line.resolved
    narrow = fit_line(omegas, oscillator_line(omegas, 2.0, 0.4, 1e-5))  # far narrower than the grid
    assert not narrow.resolved


def test_normal_dashpots_damp_every_mode_by_half_gamma_omega0_squared(packings):
    """Dashpots on the normal relative velocity make gamma Gamma' proportional to the unstressed
    K': every mode of a jammed packing then has beta = gamma_hat (omega^2 + beta^2) / 2 exactly
    (jns modes --dashpots normal, dense); the paper's full dashpots break the proportionality."""
    from jns.modes import solve_modes

    packing = packings[(0.02, 1)]
    contacts = packing.contacts()
    assert np.array_equal(
        damping_matrix(contacts, packing.n, "normal").toarray(),
        stiffness_matrix(contacts, packing.n).toarray(),
    )
    gamma_hat = 0.1
    modes, _ = solve_modes(packing, gamma_hat, method="dense", dashpots="normal")
    under = modes.omega_hat > 1e-6
    beta, omega = modes.beta_hat[under], modes.omega_hat[under]
    assert under.sum() > 700
    np.testing.assert_allclose(beta, gamma_hat * (omega**2 + beta**2) / 2, rtol=1e-10)
    full, _ = solve_modes(packing, gamma_hat, method="dense")
    under = full.omega_hat > 1e-6
    ratio = full.beta_hat[under] / (gamma_hat * (full.omega_hat[under] ** 2 + full.beta_hat[under] ** 2) / 2)
    assert ratio.max() / ratio.min() > 2


def test_spectrum_command_writes_lines_of_every_allowed_k(tmp_path, packings):
    from jns.io import write_packing

    packing = packings[(0.1, 1)]
    source, out = tmp_path / "p.nc", tmp_path / "s.nc"
    write_packing(packing, source, {})
    argv = [
        "spectrum",
        str(source),
        "--gamma-hat",
        "0.05",
        "--polarization",
        "shear",
        "--k-max",
        "0.8",
        "--out",
        str(out),
    ]
    assert main(argv) == 0
    with xr.open_dataset(out) as spectrum:
        expected = wavevectors(packing.box, 0.8)["x"]
        assert spectrum.direction.values.tolist() == ["x", "y", "average"]  # a square box
        np.testing.assert_allclose(spectrum.k_hat.sel(direction="x").values, expected)
        assert spectrum.S.dims == ("direction", "n", "omega_hat") and (spectrum.S.values >= -1e-12).all()
        for name in ("omega_spectral", "beta_spectral", "alpha_spectral", "group_velocity"):
            assert {"long_name", "units"} <= set(spectrum[name].attrs)
        assert np.isfinite(spectrum.omega_spectral).all()


@pytest.mark.parametrize(
    "option, value",
    [("--gamma-hat", "0"), ("--gamma-hat", "nan"), ("--k-max", "-1"), ("--polarization", "sideways")],
)
def test_spectrum_refuses_bad_input_in_one_line(tmp_path, packings, capsys, option, value):
    from jns.io import write_packing

    source, out = tmp_path / "p.nc", tmp_path / "s.nc"
    write_packing(packings[(0.1, 1)], source, {})
    arguments = {"--gamma-hat": "0.05", "--polarization": "shear", "--k-max": "0.8", option: value}
    argv = [
        "spectrum",
        str(source),
        *[item for pair in arguments.items() for item in pair],
        "--out",
        str(out),
    ]
    assert main(argv) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1 and not out.exists()


def test_damping_split_and_rayleigh_exponent_of_known_lines():
    """beta = 2 Omega^3 + gamma Omega^2 / 2 (full) and gamma Omega^2 / 2 (normal): the split
    gives beta_0 = 2 Omega^3, the Rayleigh exponent 3, and beta_1 / (Omega^2 / 2) = 1."""
    import pandas as pd

    from jns.spectral_analysis import damping_split, link_table, rayleigh_exponent

    rows = []
    omega = np.array([0.02, 0.04, 0.08, 0.16])  # below omega_c = 0.316 at P_hat = 0.1
    for dashpots, scattering in (("full", 2.0), ("normal", 0.0)):
        for gamma_hat in (0.001, 0.01, 0.1):
            for n, w in enumerate(omega, start=1):
                beta = scattering * w**3 + gamma_hat * w**2 / 2
                rows.append(
                    {
                        "dashpots": dashpots,
                        "polarization": "compression",
                        "N": 1600,
                        "seed": 1,
                        "P_hat": 0.1,
                        "gamma_hat": gamma_hat,
                        "direction": "average",
                        "n": n,
                        "k_hat": w / 0.9,
                        "omega_spectral": w,
                        "beta_spectral": beta,
                        "alpha_spectral": beta / 0.9,
                        "group_velocity": 0.9,
                        "omega_over_omega_c": w / 0.1**0.5,
                    }
                )
    lines = pd.DataFrame(rows)
    split = damping_split(lines)
    full, normal = split[split.dashpots == "full"], split[split.dashpots == "normal"]
    np.testing.assert_allclose(full.beta_0, 2 * omega**3, rtol=1e-9)
    np.testing.assert_allclose(normal.damping_ratio, 1.0, rtol=1e-9)
    assert rayleigh_exponent(split).exponent == pytest.approx(3.0, abs=1e-9)
    waves = pd.DataFrame(
        {
            "polarization": "compression",
            "P_hat": 0.1,
            "gamma_hat": 0.01,
            "omega_over_omega_c": [0.06 / 0.1**0.5],
            "alpha_hat": [0.001],
        }
    )
    link = link_table(waves, lines)
    expected = np.exp(
        np.interp(np.log(0.06), np.log(omega), np.log(2 * omega**3 / 0.9 + 0.01 * omega**2 / 1.8))
    )
    assert link.alpha_spectral.iloc[0] == pytest.approx(expected, rel=1e-9)
    assert link.spectral_over_wave.iloc[0] == pytest.approx(expected / 0.001, rel=1e-9)
