"""Damped modes: analytic crystal spectrum, dense vs contour, perturbation theory, bad input."""

import subprocess
import sys
from itertools import product

import numpy as np
import pytest
import scipy.linalg as la
import xarray as xr
from conftest import cubic_crystal, triangular_crystal
from scipy.optimize import linear_sum_assignment

import jns.modes.solve as modes_module
from jns.errors import JnsError
from jns.io import write_packing
from jns.matrices import damping_matrix, spectral_norm, stiffness_matrix
from jns.modes.contour import contour_modes, default_slice_edges, stiffness_count
from jns.modes.contour.filters import Ellipse, filter_values, filtered_band
from jns.modes.contour.projection import (
    _extend_basis,
    _factorise_node,
    _inverse_iteration,
    _project,
    _ritz_pairs,
)
from jns.modes.contour.slicing import Slice
from jns.modes.qep import Modes, backward_errors, dense_modes, participation_ratio
from jns.modes.solve import solve_modes
from jns.packings.physics import Packing


def matrices(packing, springs="unstressed"):
    contacts = packing.contacts()
    return stiffness_matrix(contacts, packing.n, springs), damping_matrix(contacts, packing.n)


@pytest.fixture(scope="module")
def dense(packings):
    """``dense(p_hat, seed, gamma_hat)``: the dense modes (with vectors) of a session packing,
    each solved once for the module (an N = 400 dense solve is its costliest step)."""
    solved = {}

    def modes(p_hat, seed, gamma_hat):
        if (p_hat, seed, gamma_hat) not in solved:
            solved[p_hat, seed, gamma_hat] = dense_modes(*matrices(packings[(p_hat, seed)]), gamma_hat)
        return solved[p_hat, seed, gamma_hat]

    return modes


def crystal_eigenvalues(rows, cols, spacing, gamma_hat):
    """Bloch theory of the unstressed triangular crystal: for each wavevector k the QEP reduces to
    lambda^2 + lambda gamma g(k) + mu(k) = 0, mu the eigenvalues of D(k) = sum_d (1 - cos k.d) n n^T,
    g(k) = sum_d (1 - cos k.d) over the six neighbours d."""
    a = spacing
    neighbours = [a * np.array([np.cos(t), np.sin(t)]) for t in np.arange(6) * np.pi / 3]
    out = []
    for m in range(cols):
        for n in range(rows):
            if m == n == 0:
                continue  # the rigid translations, deflated by the solvers
            k = np.array([2 * np.pi * m / (cols * a), 4 * np.pi * n / (rows * a * np.sqrt(3))])
            weight = [1 - np.cos(k @ d) for d in neighbours]
            dyn = sum(w * np.outer(d, d) / a**2 for w, d in zip(weight, neighbours))
            g = sum(weight)
            for mu in np.linalg.eigvalsh(dyn):
                out.extend(np.roots([1.0, gamma_hat * g, mu]))
    out = np.array(out, dtype=complex)
    return out[(out.imag > 0) | (out.imag == 0)]


@pytest.mark.parametrize("gamma_hat", [0.0, 0.05, 1.5])
def test_dense_modes_of_a_crystal_match_bloch_theory(gamma_hat):
    crystal = triangular_crystal(rows=6, cols=5, spacing=0.97)
    modes = dense_modes(*matrices(crystal), gamma_hat)
    expected = crystal_eigenvalues(6, 5, 0.97, gamma_hat)
    assert len(modes.eigenvalue) == len(expected)
    got = np.sort_complex(np.round(modes.eigenvalue, 9))
    np.testing.assert_allclose(got, np.sort_complex(np.round(expected, 9)), atol=1e-8)
    assert modes.backward_error.max() < 1e-12


def test_undamped_frequencies_are_square_roots_of_stiffness_eigenvalues(packings, dense):
    stiffness, _ = matrices(packings[(0.02, 1)])
    modes = dense(0.02, 1, 0.0)
    mu = np.linalg.eigvalsh(stiffness.toarray())[2:]
    np.testing.assert_allclose(np.sort(modes.omega_hat), np.sqrt(mu), rtol=1e-9, atol=1e-12)
    assert np.abs(modes.beta_hat).max() < 1e-10


def test_one_entry_per_pair_and_every_overdamped_mode(packings, dense):
    packing = packings[(0.005, 1)]
    modes = dense(0.005, 1, 0.25)
    real = modes.omega_hat == 0
    assert real.sum() > 0  # strong damping makes overdamped modes
    assert 2 * (~real).sum() + real.sum() == 2 * (2 * packing.n - 2)
    assert np.all(modes.omega_hat >= 0) and np.all(modes.beta_hat > 0)


@pytest.mark.parametrize(
    "p_hat, gamma_hat, omega_max", [(0.005, 0.001, 0.1), (0.1, 0.001, 0.3), (0.005, 0.25, 0.3)]
)
def test_contour_returns_exactly_the_dense_eigenvalues_inside(packings, dense, p_hat, gamma_hat, omega_max):
    stiffness, damping = matrices(packings[(p_hat, 1)])
    reference = dense(p_hat, 1, gamma_hat)
    contour = contour_modes(stiffness, damping, gamma_hat, omega_max)
    inside = reference.eigenvalue[reference.omega_hat < omega_max]
    assert len(inside) >= 10
    assert len(contour.eigenvalue) == len(inside)
    for lam in inside:
        assert np.min(np.abs(contour.eigenvalue - lam)) <= 1e-9 * abs(lam)
    assert contour.backward_error.max() <= 1e-8


def test_low_damping_matches_first_order_perturbation_theory(packings, dense):
    stiffness, damping = matrices(packings[(0.1, 1)])
    gamma_hat = 0.001
    modes = dense(0.1, 1, gamma_hat)
    mu, v = np.linalg.eigh(stiffness.toarray())
    mu, v = mu[2:], v[:, 2:]
    predicted = 0.5 * gamma_hat * np.einsum("ij,ij->j", v, damping @ v)
    order = np.argsort(modes.omega_hat)
    relative = np.abs(modes.beta_hat[order] - predicted) / predicted
    assert np.median(relative) < 1e-3
    assert 0.1 < np.median(modes.beta_hat / gamma_hat) < 10  # beta / gamma is O(1): not a trivial match


def test_backward_error_detects_a_wrong_eigenvalue(packings, dense):
    stiffness, damping = matrices(packings[(0.02, 1)])
    modes = dense(0.02, 1, 0.01)
    exact = backward_errors(stiffness, damping, 0.01, modes.eigenvalue[:5], modes.vectors[:, :5])
    wrong = backward_errors(stiffness, damping, 0.01, modes.eigenvalue[:5] + 1e-4, modes.vectors[:, :5])
    assert exact.max() < 1e-12 and wrong.min() > 1e-7


def test_floppy_networks_and_rattlers_are_refused():
    square = Packing(
        position=np.array([[x + 0.5, y + 0.5] for x in range(4) for y in range(4)], float) * 0.98,
        diameter=np.ones(16),
        box=np.array([3.92, 3.92]),
    )
    assert np.all(square.contacts().degree(16) == 4)  # a square lattice: 4 contacts, but floppy shear
    with pytest.raises(JnsError, match="zero mode"):
        solve_modes(square, 0.01, method="dense")
    crystal = triangular_crystal(rows=4, cols=4, spacing=0.98)
    with_rattler = Packing(
        np.vstack([crystal.position, [[0.5 * crystal.box[0], 0.5 * crystal.box[1] + 0.3]]]),
        np.append(crystal.diameter, 0.1),
        crystal.box,
    )
    with pytest.raises(JnsError, match="fewer than 3 contacts"):
        solve_modes(with_rattler, 0.01)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"gamma_hat": -0.1}, "gamma_hat must be"),
        ({"gamma_hat": 0.1, "omega_max": 0.0}, "omega_max must be"),
        ({"gamma_hat": 0.1, "method": "qr"}, "unknown method"),
        ({"gamma_hat": 0.1, "springs": "soft"}, "unknown spring model"),
    ],
)
def test_bad_parameters_are_named(packings, kwargs, message):
    gamma_hat = kwargs.pop("gamma_hat")
    with pytest.raises(JnsError, match=message):
        solve_modes(packings[(0.1, 1)], gamma_hat, **kwargs)


def test_contour_slices_keep_degenerate_eigenvalues_that_sit_on_their_edges():
    """Slice edges exactly on a 6-fold and a 4-fold eigenvalue of a crystal (Bloch theory):
    neighbouring slices both find them, agree on them, and report them once."""
    rows, cols, spacing, gamma_hat, omega_max = 12, 12, 0.97, 0.05, 1.1
    expected = crystal_eigenvalues(rows, cols, spacing, gamma_hat)
    expected = expected[expected.imag < omega_max]
    omega = np.round(expected.imag, 9)
    edges = [float(expected.imag[omega == w][0]) for w in (0.705336799, 0.949395017)]
    assert [int((omega == round(e, 9)).sum()) for e in edges] == [6, 4]
    modes = contour_modes(
        *matrices(triangular_crystal(rows, cols, spacing)), gamma_hat, omega_max, slice_edges=edges
    )
    assert len(modes.info["slices"]) == 3
    assert len(modes.eigenvalue) == len(expected) == 50
    got = np.sort_complex(np.round(modes.eigenvalue, 9))
    np.testing.assert_allclose(got, np.sort_complex(np.round(expected, 9)), atol=1e-8)
    assert modes.backward_error.max() <= 1e-10


def test_sliced_contour_matches_dense_and_does_not_depend_on_the_workers(packings, dense):
    stiffness, damping = matrices(packings[(0.005, 1)])
    sliced = contour_modes(stiffness, damping, 0.001, 0.2, modes_per_slice=12, keep_vectors=False)
    reference = dense(0.005, 1, 0.001)
    inside = reference.eigenvalue[reference.omega_hat < 0.2]
    assert len(sliced.info["slices"]) >= 3 and len(sliced.eigenvalue) == len(inside)
    for lam in inside:
        assert np.min(np.abs(sliced.eigenvalue - lam)) <= 1e-9 * abs(lam)
    assert sliced.backward_error.max() <= 1e-10
    parallel = contour_modes(
        stiffness, damping, 0.001, 0.2, modes_per_slice=12, keep_vectors=False, workers=2
    )
    assert parallel.eigenvalue.tobytes() == sliced.eigenvalue.tobytes()


def test_stiffness_count_is_the_number_of_eigenvalues_below_the_shift(packings):
    stiffness, _ = matrices(packings[(0.02, 2)], springs="stressed")
    mu = np.linalg.eigvalsh(stiffness.toarray())
    for shift in (-1e-3, 1e-6, 0.01, 0.3, 1.7):
        assert stiffness_count(stiffness, shift) == int((mu < shift).sum())


def jns_modes(*args):
    return subprocess.run(
        [sys.executable, "-m", "jns", "modes", *map(str, args)], capture_output=True, text=True, timeout=300
    )


@pytest.fixture
def packing_file(tmp_path, packings):
    path = tmp_path / "p.nc"
    write_packing(packings[(0.1, 1)], path, {"command": "packing"})
    return path


@pytest.mark.parametrize(
    "args, message",
    [
        (["--gamma-hat", "1e4"], "gamma_hat = 10000 is above 100"),
        (["--gamma-hat", "1e300"], "gamma_hat = 1e+300 is above 100"),
        (
            ["--gamma-hat", "0.1", "--method", "contour", "--omega-max", "0.5"],
            "the contour solve needs about",
        ),
    ],
)
def test_modes_beyond_the_solvers_reach_are_refused_in_one_line(
    tmp_path, packing_file, args, message, monkeypatch
):
    monkeypatch.setenv("JNS_MEMORY_GIB", "0.001")  # a 400-disk contour solve plans for more than 1 MiB
    out = tmp_path / "m.nc"
    result = jns_modes(packing_file, *args, "--out", out)
    assert result.returncode == 2 and message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.nc"]


def test_a_contour_window_without_eigenvalues_gives_an_empty_modes_file(tmp_path, packing_file):
    out = tmp_path / "m.nc"
    result = jns_modes(
        packing_file, "--gamma-hat", "0.1", "--method", "contour", "--omega-max", "1e-3", "--out", out
    )
    assert result.returncode == 0, result.stderr
    with xr.open_dataset(out) as ds:
        assert ds.sizes["mode"] == 0 and ds.attrs["method"] == "contour"
        assert ds["omega_hat"].attrs["long_name"]


def test_a_nan_backward_error_is_a_failure(packings, monkeypatch):
    monkeypatch.setattr(
        modes_module,
        "dense_modes",
        lambda *args, **kwargs: Modes(np.array([0.1j]), np.array([np.nan]), None, {}, np.array([1.0])),
    )
    with pytest.raises(JnsError, match="1 mode.s. with backward error above 1e-08 or not a number"):
        solve_modes(packings[(0.1, 1)], 0.01, method="dense")


def test_the_contour_filter_is_one_inside_and_its_tail_widens_with_the_threshold():
    ellipse = Ellipse(complex(-0.001, 0.06), 0.005, 0.015, 32)
    assert abs(filter_values(ellipse, np.array([ellipse.center]))[0] - 1) < 1e-4
    assert filter_values(ellipse, np.array([0.2j]))[0] < 1e-10
    band, reach = (0.05, 0.07), ((0.0, -0.002), 0.3)
    loose, tight = (filtered_band(ellipse, band, reach, t) for t in (1e-4, 1e-12))
    assert tight[0] < loose[0] < band[0] and band[1] < loose[1] < tight[1] < ellipse.top + 0.1
    # scaled by the backward error a tail eigenvector could leave (small near the band): narrower
    scaled = filtered_band(ellipse, band, reach, 1e-12, (5.0, 1e-3 * 8.0))
    assert tight[0] < scaled[0] < band[0] and band[1] < scaled[1] < tight[1]


def test_the_lowest_default_slice_holds_half_the_modes_of_the_others():
    edges = np.concatenate([[0.0], default_slice_edges(0.1, 490, 120), [0.1]])
    debye_counts = np.diff(490 * (edges / 0.1) ** 2)  # N(omega) ~ omega^2
    np.testing.assert_allclose(debye_counts, [70, 140, 140, 140])
    assert len(default_slice_edges(0.1, 40, 120)) == 0


def test_one_inverse_iteration_step_completes_a_subspace_that_misses_an_eigenvector(packings, dense):
    """A subspace with nine exact eigenvectors and a tenth spoilt at 1e-6 leaves that pair
    unconverged; one inverse-iteration vector added to it converges it to the tolerance."""
    stiffness, damping = matrices(packings[(0.02, 1)])
    gamma_hat, norms = 0.01, (spectral_norm(stiffness), spectral_norm(damping))
    modes = dense(0.02, 1, gamma_hat)
    chosen = np.flatnonzero(modes.omega_hat > 0)[20:30]
    target = modes.eigenvalue[chosen[-1]]
    vectors = modes.vectors[:, chosen].copy()
    vectors[:, -1] += 1e-6 * np.random.default_rng(1).standard_normal(vectors.shape[0])
    basis = np.linalg.qr(vectors)[0]
    reduced = [_project(m, basis) for m in (stiffness, damping)]
    piece = Slice(0.0, 10.0, Ellipse(0j, 10.0, 10.0, 32), 0, 0)
    stiffness_csc, damping_csc = stiffness.tocsc(), damping.tocsc()

    def factorise(z):
        return _factorise_node(z, stiffness_csc, damping_csc, gamma_hat)

    def worst_error_near_target(basis, reduced):
        theta, v, _ = _ritz_pairs(basis, *reduced, gamma_hat, piece, norms, lambda phase: None)
        nearest = np.argmin(np.abs(theta - target))
        error = backward_errors(stiffness, damping, gamma_hat, theta[[nearest]], v[:, [nearest]], norms)[0]
        return theta[nearest], v[:, nearest], error

    theta, v, before = worst_error_near_target(basis, reduced)
    assert before > 1e-9
    step = _inverse_iteration(factorise, stiffness, damping, gamma_hat, theta[None], v[:, None])
    basis, reduced = _extend_basis(basis, reduced, step, (stiffness, damping))
    assert basis.shape[1] == 11 and np.allclose(basis.T.conj() @ basis, np.eye(11), atol=1e-12)
    theta, _, after = worst_error_near_target(basis, reduced)
    assert after <= 1e-10 and abs(theta - target) <= 1e-9 * abs(target)


# 3D: a simple cubic crystal of equal spheres, spacing a = 1, diameter 1.45 a, in a box of cells
# of unequal numbers along x, y, z (few eigenvalues coincide). Each sphere touches its 6 nearest
# neighbours (overlap 0.45) and its 12 next-nearest (a sqrt 2, overlap 0.036): nearest neighbours
# alone leave every lattice plane free to slide (floppy), these 18 make a rigid network.
SC_CELLS, SC_DIAMETER = (3, 4, 5), 1.45
SC_NEIGHBOURS = [np.array(v, float) for v in product((-1, 0, 1), repeat=3) if 0 < np.dot(v, v) <= 2]


def sc_crystal(cells=SC_CELLS) -> Packing:
    return cubic_crystal(cells, 3, 1.0, SC_DIAMETER)


def sc_bloch_eigenvalues(gamma_hat, springs="unstressed", dashpots="full", cells=SC_CELLS):
    """Bloch theory of :func:`sc_crystal`: for each k != 0 of the box's reciprocal lattice the QEP
    reduces to the 3 x 3 one s^2 + s gamma_hat G(k) + K(k), K(k) = sum_d (1 - cos k.d) B_d over the
    18 neighbours d, B = n n^T (stressed: - (delta / r)(I - n n^T) besides, the pre-stress that
    K' has and Gamma' has not), G(k) = sum_d (1 - cos k.d) I (full dashpots) or n n^T (normal).
    One eigenvalue per conjugate pair, as the solvers report them."""
    out = []
    for m in product(*(range(c) for c in cells)):
        if not any(m):
            continue  # the three rigid translations, deflated by the solvers
        k = 2 * np.pi * np.array(m) / np.array(cells)
        stiffness, damping = np.zeros((3, 3)), np.zeros((3, 3))
        for d in SC_NEIGHBOURS:
            r, weight = np.linalg.norm(d), 1 - np.cos(k @ d)
            nn = np.outer(d, d) / r**2
            tension = (SC_DIAMETER - r) / r if springs == "stressed" else 0.0
            stiffness += weight * (nn - tension * (np.eye(3) - nn))
            damping += weight * (np.eye(3) if dashpots == "full" else nn)
        out.extend(la.eigvals(np.block([[-gamma_hat * damping, -stiffness], [np.eye(3), np.zeros((3, 3))]])))
    out = np.array(out)
    return out[out.imag >= 0]  # a real companion matrix: exact conjugates, exactly real roots


def assert_same_eigenvalues(got, expected, rtol):
    """Each of ``expected`` once in ``got`` to ``rtol`` (of its modulus), by the best matching."""
    assert len(got) == len(expected)
    rows, cols = linear_sum_assignment(np.abs(got[:, None] - expected[None, :]))
    assert np.all(np.abs(got[rows] - expected[cols]) <= rtol * np.abs(expected[cols]))


@pytest.mark.parametrize(
    "springs, dashpots", [("unstressed", "full"), ("unstressed", "normal"), ("stressed", "full")]
)
@pytest.mark.parametrize("gamma_hat", [0.05, 1.5])
def test_dense_modes_of_a_simple_cubic_crystal_match_bloch_theory(gamma_hat, springs, dashpots):
    crystal = sc_crystal()
    contacts = crystal.contacts()
    assert np.all(contacts.degree(crystal.n) == 18)
    stiffness = stiffness_matrix(contacts, crystal.n, springs)
    modes = dense_modes(stiffness, damping_matrix(contacts, crystal.n, dashpots), gamma_hat, dim=3)
    assert modes.info["n_eigenvalues"] == 2 * (3 * crystal.n - 3)  # the 3 translations deflated
    assert_same_eigenvalues(modes.eigenvalue, sc_bloch_eigenvalues(gamma_hat, springs, dashpots), 1e-10)
    assert modes.backward_error.max() < 1e-12
    if dashpots == "normal":  # Gamma' = K': every underdamped mode decays at gamma_hat omega_0^2 / 2
        lam = modes.eigenvalue[modes.omega_hat > 0]
        np.testing.assert_allclose(modes.beta_hat[modes.omega_hat > 0], gamma_hat * np.abs(lam) ** 2 / 2)


@pytest.mark.parametrize("gamma_hat", [0.01, 0.03])
def test_contour_modes_of_a_simple_cubic_crystal_match_bloch_theory(gamma_hat):
    """5 x 6 x 7 cells: 627 modes, 12 of them (three 4-fold eigenvalues) below omega_max."""
    cells, omega_max = (5, 6, 7), 1.2
    modes = contour_modes(*matrices(sc_crystal(cells)), gamma_hat, omega_max, dim=3)
    expected = sc_bloch_eigenvalues(gamma_hat, cells=cells)
    assert_same_eigenvalues(modes.eigenvalue, expected[expected.imag < omega_max], 1e-9)
    assert len(modes.eigenvalue) >= 12 and modes.backward_error.max() <= 1e-10


def test_a_3d_network_has_three_zero_modes_and_the_solvers_refuse_another_layout():
    crystal = sc_crystal()
    stiffness, damping = matrices(crystal)
    mu = np.linalg.eigvalsh(stiffness.toarray())
    assert int(np.sum(mu < 1e-9 * mu.max())) == 3  # the rigid translations along x, y and z
    for solve in (dense_modes, contour_modes):  # K' of spheres read as disks' (x, y) pairs
        with pytest.raises(JnsError, match="moves the rigid translations of 2 dimensions"):
            solve(stiffness, damping, 0.05)
    # nearest neighbours alone (diameter below a sqrt 2): every lattice plane slides freely
    floppy = cubic_crystal(4, 3, 1.0, 1.2)
    with pytest.raises(JnsError, match="zero mode.s. besides the 3 rigid translations"):
        solve_modes(floppy, 0.01, method="dense")


@pytest.mark.parametrize("gamma_hat", [0.01, 0.03])
def test_contour_matches_dense_on_a_random_3d_network(gamma_hat):
    """A 5 x 6 x 7 simple cubic crystal with its spheres moved by up to 0.1 a along each axis and
    diameters from 1.4 to 1.6 a: a random network of 11 to 19 contacts a sphere, made without
    LAMMPS (off force balance: unstressed springs). Both solvers through solve_modes, the
    dimension the packing's."""
    rng = np.random.default_rng(1)
    crystal = sc_crystal((5, 6, 7))
    position = np.mod(crystal.position + rng.uniform(-0.1, 0.1, crystal.position.shape), crystal.box)
    packing, omega_max = Packing(position, rng.uniform(1.4, 1.6, crystal.n), crystal.box), 1.0
    dense, _ = solve_modes(packing, gamma_hat, method="dense")
    assert dense.info["n_eigenvalues"] == 2 * (3 * packing.n - 3)  # the 3 translations deflated
    contour, method = solve_modes(packing, gamma_hat, method="contour", omega_max=omega_max)
    assert method == "contour"
    inside = dense.eigenvalue[dense.omega_hat < omega_max]
    assert len(inside) >= 10 and len(contour.eigenvalue) == len(inside)
    for lam in inside:
        assert np.min(np.abs(contour.eigenvalue - lam)) <= 1e-9 * abs(lam)


def test_participation_ratio_counts_whole_spheres():
    """A plane wave moves every sphere alike (ratio 1), one sphere alone is 1/N; read as pairs of
    components the plane wave would not be uniform."""
    crystal = sc_crystal()
    wave = np.zeros((crystal.n, 3), complex)
    wave[:, 0] = np.exp(2j * np.pi * crystal.position[:, 0] / crystal.box[0])
    one = np.zeros((crystal.n, 3))
    one[7] = [0.3, -0.4, 1.2]
    vectors = np.column_stack([wave.ravel(), one.ravel()])
    np.testing.assert_allclose(participation_ratio(vectors, 3), [1.0, 1 / crystal.n])
    assert participation_ratio(vectors, 2)[0] < 0.9
