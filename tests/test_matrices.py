"""K' and Gamma' of a contact network: Jacobians, symmetry, zero modes, relative velocities, and
the Bloch spectrum of cubic crystals in 2D and 3D."""

from itertools import product

import numpy as np
import pytest
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from conftest import cubic_crystal, triangular_crystal
from scipy.optimize import linear_sum_assignment

from jns.contacts import find_contacts
from jns.matrices import (
    assemble,
    blocks_times,
    damping_blocks,
    damping_matrix,
    damping_times,
    nested_dissection_order,
    rest_lengths,
    spring_forces,
    stiffness_blocks,
    stiffness_matrix,
    translations,
)


def finite_difference_jacobian(position, contacts, rest_length, h=1e-6):
    n, dim = position.shape
    jac = np.zeros((dim * n, dim * n))
    for k in range(dim * n):
        plus, minus = position.copy(), position.copy()
        plus[k // dim, k % dim] += h
        minus[k // dim, k % dim] -= h
        jac[:, k] = (
            spring_forces(plus, contacts, rest_length) - spring_forces(minus, contacts, rest_length)
        ).ravel() / (2 * h)
    return jac


@pytest.mark.parametrize("springs", ["unstressed", "stressed"])
def test_stiffness_is_minus_the_force_jacobian(packings, springs):
    packing = packings[(0.1, 1)]
    contacts = packing.contacts()
    keep = np.unique(np.concatenate([contacts.i[:40], contacts.j[:40]]))  # a sub-network keeps this fast
    sub = contacts.subset(np.isin(contacts.i, keep) & np.isin(contacts.j, keep))
    rest = rest_lengths(sub, springs)
    k = stiffness_matrix(sub, packing.n, springs).toarray()
    jac = finite_difference_jacobian(packing.position, sub, rest)
    rows = np.concatenate([2 * keep, 2 * keep + 1])
    np.testing.assert_allclose(k[np.ix_(rows, rows)], -jac[np.ix_(rows, rows)], atol=1e-7)
    if springs == "stressed":
        # the stressed springs are the harmonic contacts themselves: at rest, their net force balances
        assert (
            np.abs(spring_forces(packing.position, contacts, rest_lengths(contacts, "stressed"))).max()
            < 1e-12
        )
        assert not np.allclose(k, stiffness_matrix(sub, packing.n, "unstressed").toarray())


def test_both_matrices_are_symmetric_and_gamma_gives_relative_velocities(packings):
    packing = packings[(0.02, 2)]
    contacts = packing.contacts()
    for matrix in (
        stiffness_matrix(contacts, packing.n),
        stiffness_matrix(contacts, packing.n, "stressed"),
        damping_matrix(contacts, packing.n),
    ):
        assert abs(matrix - matrix.T).max() < 1e-15
    velocity = np.random.default_rng(3).standard_normal((packing.n, 2))
    expected = np.zeros_like(velocity)
    for i, j in zip(contacts.i, contacts.j):  # sum_j (v_i - v_j) over contacts, by hand
        expected[i] += velocity[i] - velocity[j]
        expected[j] += velocity[j] - velocity[i]
    np.testing.assert_allclose(
        damping_matrix(contacts, packing.n) @ velocity.ravel(), expected.ravel(), atol=1e-12
    )


@pytest.mark.parametrize("p_hat", [0.1, 0.005])
def test_exactly_two_zero_modes_and_no_negative_eigenvalue(packings, p_hat):
    packing = packings[(p_hat, 1)]
    eigenvalues = np.linalg.eigvalsh(stiffness_matrix(packing.contacts(), packing.n).toarray())
    scale = eigenvalues.max()
    assert eigenvalues.min() > -1e-12 * scale
    assert np.sum(eigenvalues < 1e-10 * scale) == 2
    assert eigenvalues[2] > 1e-4  # the softest non-trivial mode is well separated from zero


def test_self_image_contact_adds_nothing():
    # one disk in a box narrower than itself touches its own images: no relative motion, no stiffness
    crystal = triangular_crystal(rows=2, cols=1, spacing=0.9)
    contacts = crystal.contacts()
    assert np.any(contacts.i == contacts.j)
    k = stiffness_matrix(contacts, crystal.n).toarray()
    own = contacts.subset(contacts.i == contacts.j)
    assert np.allclose(stiffness_matrix(own, crystal.n).toarray(), 0)
    assert np.allclose(k, k.T)


@pytest.mark.parametrize("model", ["full", "normal", "stressed"])
def test_blocks_times_is_the_assembled_matrix_times_u(packings, model):
    """The matrix-free product (the frequency solver's dU / d omega) equals the assembled matrix's,
    for real and complex fields of several columns."""
    packing = packings[(0.02, 1)]
    contacts = packing.contacts()
    blocks = stiffness_blocks(contacts, model) if model == "stressed" else damping_blocks(contacts, model)
    rng = np.random.default_rng(3)
    u = rng.standard_normal((2 * packing.n, 3))
    for field in (u, u + 1j * rng.standard_normal(u.shape)):
        expected = assemble(contacts, blocks, packing.n) @ field
        assert np.allclose(blocks_times(contacts, blocks, field), expected, rtol=0, atol=1e-12)
        if model != "stressed":
            assert np.allclose(damping_times(contacts, field, model), expected, rtol=0, atol=1e-12)


def test_nested_dissection_order_permutes_whole_particles_and_cuts_the_fill(packings):
    stiffness = stiffness_matrix(packings[(0.02, 1)].contacts(), packings[(0.02, 1)].n)
    order = nested_dissection_order(stiffness)
    assert np.array_equal(np.sort(order), np.arange(stiffness.shape[0]))
    assert np.array_equal(order[1::2], order[0::2] + 1) and np.all(order[0::2] % 2 == 0)
    shifted = (stiffness + sp.identity(stiffness.shape[0])).tocsc()

    def fill(matrix):
        return spla.splu(matrix, permc_spec="NATURAL", diag_pivot_thresh=0.0).nnz

    assert fill(shifted[order][:, order].tocsc()) < 0.5 * fill(shifted)  # the particles' own order


@pytest.mark.parametrize("springs", ["unstressed", "stressed"])
def test_stiffness_of_spheres_is_minus_the_force_jacobian(springs):
    """3D: a jittered cubic lattice of spheres 1 and 1.4 in a periodic box, contacts through
    images along every axis."""
    rng = np.random.default_rng(7)
    lattice = cubic_crystal(cells=3, dim=3)
    position = lattice.position + rng.uniform(-0.1, 0.1, lattice.position.shape)
    contacts = find_contacts(position, rng.choice([1.0, 1.4], lattice.n), lattice.box)
    assert np.abs(contacts.shift).sum(axis=0).min() > 0  # images along x, y and z
    n = lattice.n
    k = stiffness_matrix(contacts, n, springs)
    assert k.shape == (3 * n, 3 * n) and abs(k - k.T).max() < 1e-15
    jac = finite_difference_jacobian(position, contacts, rest_lengths(contacts, springs))
    np.testing.assert_allclose(k.toarray(), -jac, atol=1e-7)
    for matrix in (k, damping_matrix(contacts, n), damping_matrix(contacts, n, "normal")):
        assert np.abs(matrix @ translations(n, 3)).max() < 1e-12  # rigid translations cost nothing
    u = rng.standard_normal((3 * n, 2))
    np.testing.assert_allclose(
        blocks_times(contacts, stiffness_blocks(contacts, springs), u), k @ u, atol=1e-12
    )
    np.testing.assert_allclose(damping_times(contacts, u), damping_matrix(contacts, n) @ u, atol=1e-12)
    whole = nested_dissection_order(k, dim=3).reshape(n, 3)  # each particle's x, y, z together
    assert np.array_equal(np.sort(whole[:, 0]), 3 * np.arange(n)) and np.all(
        whole - whole[:, :1] == [0, 1, 2]
    )


def bloch_waves(crystal, dim):
    """Every plane wave e_b exp(i k.x) of a crystal of ``cells``^dim particles (k on the
    reciprocal lattice of the box, e_b a unit vector): the wavevector, axis b and field (dim N,)."""
    cells = round(crystal.n ** (1 / dim))
    for m in product(range(cells), repeat=dim):
        k = 2 * np.pi * np.array(m) / crystal.box
        phase = np.exp(1j * crystal.position @ k)
        for axis in range(dim):
            field = np.zeros((crystal.n, dim), dtype=complex)
            field[:, axis] = phase
            yield k, axis, field.ravel()


@pytest.mark.parametrize("dim", [2, 3])
def test_cubic_crystal_matrices_are_diagonal_on_every_plane_wave(dim):
    """A square (2D) or simple cubic (3D) crystal, spacing a, nearest-neighbour springs (kappa =
    m = 1): K'(k) = diag_b 4 sin^2(k_b a / 2); full dashpots: Gamma'(k) = sum_b 4 sin^2(k_b a /
    2) I; normal dashpots: Gamma' = K'. Every plane wave along an axis (a complete basis) is an
    eigenvector of all three."""
    a = 0.98
    crystal = cubic_crystal(cells=4, dim=dim, spacing=a)
    contacts = crystal.contacts()
    stiffness = stiffness_matrix(contacts, crystal.n)
    full, normal = damping_matrix(contacts, crystal.n), damping_matrix(contacts, crystal.n, "normal")
    for k, axis, u in bloch_waves(crystal, dim):
        branch = 4 * np.sin(k * a / 2) ** 2  # omega_b^2(k), b = 0 .. dim - 1
        np.testing.assert_allclose(stiffness @ u, branch[axis] * u, atol=1e-12)
        np.testing.assert_allclose(full @ u, branch.sum() * u, atol=1e-12)
        np.testing.assert_allclose(normal @ u, branch[axis] * u, atol=1e-12)


SQ2, SQ3 = np.sqrt(2), np.sqrt(3)


@pytest.mark.parametrize(
    "direction, polarizations, branches",
    [
        # [100]: omega_L = 2 sin(q a / 2); no transverse stiffness (central forces, cubic lattice)
        ((1, 0, 0), [(1, 0, 0), (0, 1, 0), (0, 0, 1)], [lambda x: 2 * np.sin(x / 2), 0, 0]),
        # [110]: L and the in-plane T at 2 sin(q a / (2 sqrt 2)), the out-of-plane T at 0
        (
            (1, 1, 0),
            [(1 / SQ2, 1 / SQ2, 0), (1 / SQ2, -1 / SQ2, 0), (0, 0, 1)],
            [lambda x: 2 * np.sin(x / (2 * SQ2))] * 2 + [0],
        ),
        # [111]: all three at 2 sin(q a / (2 sqrt 3))
        ((1, 1, 1), [(1, 1, 1), (1, -1, 0), (1, 1, -2)], [lambda x: 2 * np.sin(x / (2 * SQ3))] * 3),
    ],
)
def test_simple_cubic_phonon_branches_along_high_symmetry_directions(direction, polarizations, branches):
    """omega(q) of the 3D simple cubic crystal along [100], [110] and [111] (q = |k|), for the
    longitudinal and transverse polarizations: each plane wave e exp(i k.x) satisfies K' u =
    omega^2 u (a split of L and T on [110] or [111] would show coupling the blocks must not have)."""
    a = 0.98
    crystal = cubic_crystal(cells=4, dim=3, spacing=a)
    stiffness = stiffness_matrix(crystal.contacts(), crystal.n)
    for m in range(4):
        k = 2 * np.pi * m / crystal.box[0] * np.array(direction, dtype=float)
        q = np.linalg.norm(k)
        phase = np.exp(1j * crystal.position @ k)
        for e, branch in zip(polarizations, branches):
            u = np.outer(phase, np.array(e) / np.linalg.norm(e)).ravel()
            omega = branch(q * a) if callable(branch) else branch
            np.testing.assert_allclose(stiffness @ u, omega**2 * u, atol=1e-12)


def qep_eigenvalues(stiffness, damping, gamma_hat, dim):
    """Every eigenvalue s of s^2 u + gamma_hat s Gamma' u + K' u = 0 (m = 1) off the rigid
    translations, from the companion matrix of the deflated problem."""
    basis = la.null_space(translations(stiffness.shape[0] // dim, dim).T)
    k, g = (basis.T @ (matrix @ basis) for matrix in (stiffness, damping))
    m = len(k)
    return la.eigvals(np.block([[-gamma_hat * g, -k], [np.eye(m), np.zeros((m, m))]]))


@pytest.mark.parametrize("gamma_hat", [0.05, 1.5])
def test_simple_cubic_damped_modes_decay_at_the_analytic_rates(gamma_hat):
    """3D simple cubic crystal: each plane wave (k, b) is a pair of QEP eigenvalues, the roots of
    s^2 + gamma_hat g s + omega_b^2 = 0 with g = sum_b omega_b^2 (full dashpots) or g = omega_b^2
    (normal dashpots, Gamma' = K': every underdamped mode decays at beta = gamma_hat omega^2 / 2)."""
    a = 0.98
    crystal = cubic_crystal(cells=4, dim=3, spacing=a)
    contacts = crystal.contacts()
    stiffness = stiffness_matrix(contacts, crystal.n)
    for dashpots in ("full", "normal"):
        got = qep_eigenvalues(stiffness, damping_matrix(contacts, crystal.n, dashpots), gamma_hat, 3)
        expected = []
        for k, axis, _ in bloch_waves(crystal, 3):
            if not k.any():
                continue  # the rigid translations, deflated
            branch = 4 * np.sin(k * a / 2) ** 2
            g = branch.sum() if dashpots == "full" else branch[axis]
            expected.extend(np.roots([1.0, gamma_hat * g, branch[axis]]))
        expected = np.array(expected, dtype=complex)
        assert len(got) == len(expected)
        rows, cols = linear_sum_assignment(np.abs(got[:, None] - expected[None, :]))
        # the floppy modes of normal dashpots (omega_b = g = 0) are double zeros with one
        # eigenvector (a Jordan block): computed to sqrt(eps), the others to round-off
        tolerance = np.where(expected[cols] == 0, 1e-6, 1e-9)
        assert np.all(np.abs(got[rows] - expected[cols]) < tolerance)
        if dashpots == "normal":
            underdamped = got[got.imag > 1e-6]  # not the perturbed double zeros
            # omega_b is 0, sqrt 2 or 2 on this lattice: underdamped below omega = 2 / gamma_hat
            assert (len(underdamped) > 0) == (gamma_hat < 2 / np.sqrt(2))
            np.testing.assert_allclose(
                -underdamped.real, gamma_hat * np.abs(underdamped) ** 2 / 2, atol=1e-10
            )
