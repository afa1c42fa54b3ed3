"""Spectral line widths: exact crystal lines, the normal-only dashpot control, the command."""

import numpy as np
import pytest
import xarray as xr
from conftest import cubic_crystal, triangular_crystal

from jns.cli import main
from jns.errors import JnsError
from jns.matrices import damping_matrix, stiffness_matrix
from jns.modes.spectrum import (
    check_spectrum_size,
    damping_part,
    fit_line,
    measure_spectrum,
    oscillator_line,
    plane_waves,
    wavevectors,
)


def _crystal_spectra(crystal, gamma_hat, polarizations, k_max, omegas):
    """:func:`jns.modes.spectrum.measure_spectra` of ``crystal``'s unstressed springs and full dashpots."""
    from jns.modes.spectrum import measure_spectra

    contacts = crystal.contacts()
    stiffness, damping = stiffness_matrix(contacts, crystal.n), damping_matrix(contacts, crystal.n)
    return measure_spectra(
        stiffness, damping, crystal.position, crystal.box, gamma_hat, polarizations, k_max, omegas
    )


@pytest.mark.parametrize("polarization", ["compression", "shear"])
@pytest.mark.parametrize("gamma_hat", [0.05, 0.0])
def test_crystal_lines_are_the_exact_damped_bloch_modes(polarization, gamma_hat):
    """A triangular crystal (k along a bond): e_k is an exact eigenvector of K' and Gamma', so
    Omega^2 = K'(k) and 2 beta = gamma_hat Gamma'(k) of each branch, to the fit's precision,
    the broadening taken out exactly, and the damping part d beta / d gamma_hat = Gamma'(k) / 2."""
    spacing = 0.98
    crystal = triangular_crystal(rows=8, cols=8, spacing=spacing)
    found = _crystal_spectra(crystal, gamma_hat, [polarization], 3.0, np.linspace(0.05, 2.5, 2000))[
        polarization
    ]
    k = found.k[0][np.isfinite(found.k[0])]
    near, far = 1 - np.cos(k * spacing), 1 - np.cos(k * spacing / 2)
    branch = 2 * near + far if polarization == "compression" else 3 * far
    assert len(k) == 3 and found.directions == ["x", "y"]  # not square: no average
    np.testing.assert_allclose(found.table("omega")[0, :3], np.sqrt(branch), rtol=1e-8)
    np.testing.assert_allclose(
        found.table("beta")[0, :3], gamma_hat * (2 * near + 4 * far) / 2, rtol=1e-7, atol=1e-12
    )
    np.testing.assert_allclose(found.table("damping")[0, :3], (2 * near + 4 * far) / 2, rtol=1e-8)
    assert found.broadening == 0.03 and (found.table("r2")[0, :3] > 1 - 1e-12).all()


@pytest.mark.parametrize("polarization, branch", [("compression", 6.0), ("shear", 2.0)])
def test_3d_plane_waves_are_the_bloch_waves_of_a_simple_cubic_crystal(polarization, branch):
    """Spheres on a simple cubic lattice (a = 1, diameter 1.45: 6 nearest and 12 next-nearest
    contacts) in a 3 x 4 x 5 box: a plane wave along an axis, polarized along it or along the
    next axis, is an exact eigenvector of K' (omega^2 = 6 or 2 (1 - cos k a)) and of the full
    dashpots' Gamma' (10 (1 - cos k a)) in the 3 i + axis layout."""
    crystal = cubic_crystal((3, 4, 5), 3, 1.0, 1.45)
    contacts = crystal.contacts()
    stiffness, damping = stiffness_matrix(contacts, crystal.n), damping_matrix(contacts, crystal.n)
    ks = wavevectors(crystal.box, 2 * np.pi)
    assert list(ks) == ["x", "y", "z"] and [len(k) for k in ks.values()] == [3, 4, 5]
    for direction, k in ks.items():
        waves = plane_waves(crystal.position, k, direction, polarization)
        np.testing.assert_allclose(np.linalg.norm(waves, axis=0), 1.0)
        weight = 1 - np.cos(k)
        np.testing.assert_allclose(stiffness @ waves, branch * weight * waves, atol=1e-12)
        np.testing.assert_allclose(damping @ waves, 10 * weight * waves, atol=1e-12)


def _tetragonal_branch(direction: int, axis: int, c: float) -> float:
    """D_bb(k) / (1 - cos k r_d) of a tetragonal crystal of spacings (1, 1, c) whose unit springs
    join each sphere to its 6 nearest neighbours and to the 12 at (+-1, +-1, 0), (+-1, 0, +-c)
    and (0, +-1, +-c), for k along ``direction`` and the displacement along ``axis``:
    D(k) = sum_r (1 - cos k . r) n n^T. Along x, the bonds with r_x = +-1 count: the 2 nearest
    (n_x^2 = 1), 4 in the xy plane (n_x^2 = n_y^2 = 1/2) and 4 in the xz plane (n_x^2 = 1 / l^2,
    n_z^2 = c^2 / l^2, l^2 = 1 + c^2); y likewise; along z, those with r_z = +-c: 2 nearest and
    the 8 of the xz and yz planes. The full dashpots' G(k) is 10 (1 - cos k . r) for all."""
    l2 = 1 + c * c
    if direction == 2:
        return 2 + 8 * c * c / l2 if axis == 2 else 4 / l2
    if axis == direction:
        return 4 + 4 / l2
    return 4 * c * c / l2 if axis == 2 else 2.0


def test_3d_crystal_lines_are_the_exact_damped_bloch_modes_along_every_axis():
    """3D: a tetragonal crystal (simple cubic stretched to c = 1.05 along z, diameter 1.5, so
    that every branch differs: _tetragonal_branch) in a 3 x 4 x 5 cell box. For k along x, y
    and z and each of the three polarizations (compression, shear and 2: the second shear, whose
    axes turn with k: shear along y, z, x; 2 along z, x, y), Omega^2 = D_bb(k) and the half
    width beta = gamma_hat G(k) / 2 of the line, and the damping part G(k) / 2, to 1e-8
    (round-off measured); no average, the box is not a cube."""
    from jns.packings.physics import Packing

    c, gamma_hat = 1.05, 0.05
    cubic = cubic_crystal((3, 4, 5), 3, 1.0, 1.5)
    stretch = np.array([1.0, 1.0, c])
    crystal = Packing(position=cubic.position * stretch, diameter=cubic.diameter, box=cubic.box * stretch)
    assert len(crystal.contacts().i) == 9 * crystal.n  # 18 contacts each
    polarizations = ["compression", "shear", 2]
    found = _crystal_spectra(crystal, gamma_hat, polarizations, 4.5, np.linspace(0.05, 3.6, 500))
    turns = {"compression": "xyz", "shear": "yzx", 2: "zxy"}
    for polarization, spectrum in found.items():
        assert (
            spectrum.directions == ["x", "y", "z"] and "".join(spectrum.displacement) == turns[polarization]
        )
        for d in range(3):
            k = spectrum.k[d][np.isfinite(spectrum.k[d])]
            weight = 1 - np.cos(k * stretch[d])  # k . r of the nearest bond along d
            axis = "xyz".index(spectrum.displacement[d])
            assert len(k) == (2, 2, 3)[d]
            lines = {name: spectrum.table(name)[d, : len(k)] for name in ("omega", "beta", "damping", "r2")}
            np.testing.assert_allclose(
                lines["omega"], np.sqrt(_tetragonal_branch(d, axis, c) * weight), rtol=1e-8
            )
            np.testing.assert_allclose(lines["beta"], gamma_hat * 10 * weight / 2, rtol=1e-8)
            np.testing.assert_allclose(lines["damping"], 10 * weight / 2, rtol=1e-8)
            assert (lines["r2"] > 1 - 1e-12).all()


def test_both_polarizations_from_one_factorisation_are_each_ones_own():
    """The workflow's spectrum job solves both polarizations at once (one factorisation per
    frequency): each equals its own solve, response and lines."""
    from jns.modes.spectrum import measure_spectra

    crystal = triangular_crystal(rows=6, cols=6, spacing=0.98)
    contacts = crystal.contacts()
    args = (
        stiffness_matrix(contacts, crystal.n),
        damping_matrix(contacts, crystal.n),
        crystal.position,
        crystal.box,
        0.05,
    )
    omegas = np.linspace(0.05, 2.5, 400)
    both = measure_spectra(*args, ["compression", "shear"], 3.0, omegas)
    for polarization in ("compression", "shear"):
        alone = measure_spectrum(*args, polarization, 3.0, omegas)
        np.testing.assert_allclose(both[polarization].spectrum, alone.spectrum, rtol=1e-10, atol=1e-14)
        for name in ("omega", "beta", "damping"):
            np.testing.assert_allclose(both[polarization].table(name), alone.table(name), rtol=1e-8)
    assert not np.allclose(both["compression"].table("omega")[0, :3], both["shear"].table("omega")[0, :3])


def test_line_fit_recovers_a_sampled_oscillator_and_flags_unresolved_lines():
    omegas = np.geomspace(0.1, 1.0, 300)
    line = fit_line(omegas, oscillator_line(omegas, 2.0, 0.4, 0.01))
    assert (line.omega, line.beta, line.amplitude) == pytest.approx((0.4, 0.01, 2.0), rel=1e-8)
    assert line.resolved
    narrow = fit_line(omegas, oscillator_line(omegas, 2.0, 0.4, 1e-5))  # far narrower than the grid
    assert not narrow.resolved
    # the broadening (above the grid's 0.8% steps) makes it resolved, and is taken out exactly
    broadened = fit_line(omegas, oscillator_line(omegas, 2.0, 0.4, 1e-5, 0.02), 0.02)
    assert broadened.resolved and (broadened.omega, broadened.beta) == pytest.approx((0.4, 1e-5), rel=1e-6)


def test_broadening_turns_a_comb_of_modes_into_its_line():
    """Twenty modes of one damping rate spread over a Lorentzian of half width b: unbroadened,
    the fit sees one mode (a comb); broadened, it sees the line, b plus the modes' own width,
    and the damping part is exactly the modes' rate."""
    omegas = np.geomspace(0.5, 2.0, 600)
    b, rate, gamma_hat, epsilon = 0.02, 0.3, 0.001, 0.02
    centres = 1.0 + b * np.tan(np.pi * (np.arange(20) + 0.5) / 20 - np.pi / 2)  # Lorentzian quantiles
    comb = sum(oscillator_line(omegas, 1.0, w, gamma_hat * rate, epsilon) for w in centres)
    d_gamma = sum(
        (
            oscillator_line(omegas, 1.0, w, (gamma_hat + 1e-7) * rate, epsilon)
            - oscillator_line(omegas, 1.0, w, (gamma_hat - 1e-7) * rate, epsilon)
        )
        / 2e-7
        for w in centres
    )
    d_epsilon = sum(
        (
            oscillator_line(omegas, 1.0, w, gamma_hat * rate, epsilon + 1e-7)
            - oscillator_line(omegas, 1.0, w, gamma_hat * rate, epsilon - 1e-7)
        )
        / 2e-7
        for w in centres
    )
    bare = fit_line(omegas, sum(oscillator_line(omegas, 1.0, w, gamma_hat * rate) for w in centres))
    line = fit_line(omegas, comb, epsilon)
    assert bare.beta < 0.1 * b  # one mode's width
    assert line.beta == pytest.approx(b + gamma_hat * rate, rel=0.15)
    assert damping_part(omegas, comb, d_gamma, d_epsilon) == pytest.approx(rate, rel=1e-6)


def test_normal_dashpots_damp_every_mode_by_half_gamma_omega0_squared(packings):
    """Dashpots on the normal relative velocity make gamma Gamma' proportional to the unstressed
    K': every mode of a jammed packing then has beta = gamma_hat (omega^2 + beta^2) / 2 exactly
    (jns modes --dashpots normal, dense); the paper's full dashpots break the proportionality."""
    from jns.modes.solve import solve_modes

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


@pytest.mark.parametrize("polarization", ["compression", "shear"])
def test_normal_dashpot_lines_have_damping_part_half_omega_squared(packings, polarization):
    """The control on a jammed packing: with normal-only dashpots every mode has
    beta = gamma_hat omega_0^2 / 2, so the damping part of every well-defined line (below
    omega_c, beta_0 / Omega < 0.1) is the mean omega_0^2 / 2 of its modes: Omega^2 / 2 within
    2 beta_0 / Omega, the spread of omega_0^2 / Omega^2 over a line of half width beta_0. The
    full dashpots' tangential part damps the same lines several times more."""
    packing = packings[(0.1, 1)]
    contacts = packing.contacts()
    stiffness = stiffness_matrix(contacts, packing.n)
    found = {
        dashpots: measure_spectrum(
            stiffness,
            damping_matrix(contacts, packing.n, dashpots),
            packing.position,
            packing.box,
            0.0,
            polarization,
            k_max=0.7,
        )
        for dashpots in ("normal", "full")
    }
    d = found["normal"].directions.index("average")
    omega, beta = found["normal"].table("omega")[d], found["normal"].table("beta")[d]
    well_defined = (omega < 0.1**0.5) & (beta / omega < 0.1)
    assert well_defined.sum() >= 1
    ratio = found["normal"].table("damping")[d, well_defined] / (omega[well_defined] ** 2 / 2)
    assert (np.abs(ratio - 1) <= 2 * beta[well_defined] / omega[well_defined]).all(), ratio
    full = found["full"].table("damping")[d, well_defined] / (omega[well_defined] ** 2 / 2)
    assert (full > 3).all()


def test_spectrum_command_writes_lines_of_every_allowed_k(tmp_path, packings):
    from jns.io import write_packing

    packing = packings[(0.1, 1)]
    source, out = tmp_path / "p.nc", tmp_path / "s.nc"
    write_packing(packing, source, {})
    argv = [
        "spectrum",
        str(source),
        "--gamma-hat",
        "0",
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
        assert "displacement_axis" not in spectrum  # the 2D layout, as before 3D
        np.testing.assert_allclose(spectrum.k_hat.sel(direction="x").values, expected)
        assert spectrum.S.dims == ("direction", "n", "omega_hat") and (spectrum.S.values >= -1e-12).all()
        assert spectrum.attrs["broadening"] == 0.03 and spectrum.attrs["gamma_hat"] == 0
        for name in (
            "omega_spectral",
            "beta_spectral",
            "damping_spectral",
            "alpha_spectral",
            "group_velocity",
        ):
            assert {"long_name", "units"} <= set(spectrum[name].attrs)
        assert np.isfinite(spectrum.omega_spectral).all()


def test_spectrum_command_in_3d_writes_every_axis_and_both_shears(tmp_path, packings, capsys):
    """A 60-sphere packing in a cube: `jns spectrum --polarization compression shear 2` writes a
    file each with k along x, y, z and their average, and each direction's displacement axis
    (shear along y, z, x; 2 along z, x, y), its S >= 0 (a passive network absorbs); the spectra
    cube reads them. The axis 2 of a 2D
    packing is one line, exit status 2 and no file."""
    from jns.analysis.cubes import spectra_cube
    from jns.io import write_packing
    from jns.packings.generator import generate_packing

    source = tmp_path / "spheres.nc"
    write_packing(generate_packing(60, 0.1, 1, dim=3), source, {})
    outs = [tmp_path / f"{name}.nc" for name in ("c", "s", "2")]
    omegas = [str(w) for w in np.geomspace(0.3, 2.5, 40)]
    argv = ["spectrum", str(source), "--gamma-hat", "0.1", "--polarization", "compression", "shear", "2"]
    assert main([*argv, "--k-max", "3.0", "--omega", *omegas, "--out", *map(str, outs)]) == 0
    runs = [xr.load_dataset(out) for out in outs]
    for run, axes in zip(runs, (["x", "y", "z", "xyz"], ["y", "z", "x", "yzx"], ["z", "x", "y", "zxy"])):
        assert run.direction.values.tolist() == ["x", "y", "z", "average"]
        assert run.displacement_axis.values.tolist() == axes
        assert run.S.dims == ("direction", "n", "omega_hat") and (run.S.values >= -1e-12).all()  # passive
    assert runs[2].attrs["polarization"] == 2
    cube = spectra_cube(runs)
    assert sorted(cube.polarization.values.tolist()) == ["2", "compression", "shear"]
    flat = tmp_path / "disks.nc"
    write_packing(packings[(0.1, 1)], flat, {})
    capsys.readouterr()
    request = ["spectrum", str(flat), "--gamma-hat", "0.1", "--polarization", "2"]
    assert main([*request, "--omega", "0.5", "--out", str(tmp_path / "flat.nc")]) == 2
    error = capsys.readouterr().err
    assert "an axis 0 to 1, got 2" in error and len(error.strip().splitlines()) == 1, error
    assert not (tmp_path / "flat.nc").exists()


def test_a_3d_spectrum_is_sized_by_its_own_factorisation():
    """jns.plan.spectrum_cost in 3D: the sparse factor fills in as N^1.6 (the model's measured
    500 N^1.6 bytes), so 50000 spheres in a cube need more than half of 16 GiB at k_max = 1,
    where 50000 disks in a square need under 1 GiB (2 kB per particle)."""
    assert check_spectrum_size(50000, (261.0, 261.0), 1.0, 300, memory=16 * 2**30) > 0
    with pytest.raises(JnsError, match="would need about .* GiB, more than half of 16 GiB"):
        check_spectrum_size(50000, (42.3,) * 3, 1.0, 300, memory=16 * 2**30)


@pytest.mark.parametrize(
    "changes",
    [
        {"--gamma-hat": "-0.1"},
        {"--gamma-hat": "nan"},
        {"--gamma-hat": "0", "--broadening": "0"},
        {"--broadening": "-0.01"},
        {"--broadening": "inf"},
        {"--k-max": "-1"},
        {"--polarization": "sideways"},
    ],
)
def test_spectrum_refuses_bad_input_in_one_line(tmp_path, packings, capsys, changes):
    from jns.io import write_packing

    source, out = tmp_path / "p.nc", tmp_path / "s.nc"
    write_packing(packings[(0.1, 1)], source, {})
    arguments = {"--gamma-hat": "0.05", "--polarization": "shear", "--k-max": "0.8", **changes}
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
    """beta = 2 Omega^3 + gamma Omega^2 / 2 (full) and gamma Omega^2 / 2 (normal), with the
    damping part Omega^2 / 2: the split gives beta_0 = 2 Omega^3, the Rayleigh exponent 3 and
    beta_1 / (Omega^2 / 2) = 1; the link and the gamma ratios of the same packing follow."""
    import pandas as pd

    from jns.analysis.line_widths import damping_split, gamma_ratios, link_table, rayleigh_exponent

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
                        "damping_spectral": w**2 / 2,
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
    np.testing.assert_allclose(normal.beta_0, 0.0, atol=1e-15)
    assert rayleigh_exponent(split).exponent == pytest.approx(3.0, abs=1e-9)
    cell = {"polarization": "compression", "N": 1600, "seed": 1, "P_hat": 0.1, "near_bragg": 0}
    at = 0.06
    waves = pd.DataFrame(
        [
            {**cell, "gamma_hat": g, "omega_over_omega_c": at / 0.1**0.5, "alpha_hat": a}
            for g, a in ((0.01, 0.001), (0.1, 0.004))
        ]
        + [{**cell, "N": 400, "gamma_hat": 0.01, "omega_over_omega_c": at / 0.1**0.5, "alpha_hat": 1.0}]
        + [{**cell, "near_bragg": 1, "gamma_hat": 0.01, "omega_over_omega_c": 0.1, "alpha_hat": 1.0}]
    )
    link = link_table(waves, lines)
    assert len(link) == 2  # not the N = 400 packing (no spectra), not the run near a Bragg condition
    first = link[link.gamma_hat == 0.01].iloc[0]
    expected = np.exp(
        np.interp(np.log(at), np.log(omega), np.log(2 * omega**3 / 0.9 + 0.01 * omega**2 / 1.8))
    )
    assert first.alpha_spectral == pytest.approx(expected, rel=1e-9)
    assert first.spectral_over_wave == pytest.approx(expected / 0.001, rel=1e-9)
    ratios = gamma_ratios(waves[waves.N == 1600], split)
    beta_0 = np.exp(np.interp(np.log(at), np.log(omega), np.log(2 * omega**3)))
    beta_1 = np.exp(np.interp(np.log(at), np.log(omega), np.log(omega**2 / 2)))
    assert len(ratios) == 1 and ratios.measured.iloc[0] == pytest.approx(4.0)
    assert ratios.predicted.iloc[0] == pytest.approx((beta_0 + 0.1 * beta_1) / (beta_0 + 0.01 * beta_1))
