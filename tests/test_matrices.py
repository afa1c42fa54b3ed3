"""K' and Gamma' of a contact network: Jacobians, symmetry, zero modes, relative velocities."""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from conftest import triangular_crystal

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
)


def finite_difference_jacobian(position, contacts, rest_length, h=1e-6):
    n = len(position)
    jac = np.zeros((2 * n, 2 * n))
    for k in range(2 * n):
        plus, minus = position.copy(), position.copy()
        plus[k // 2, k % 2] += h
        minus[k // 2, k % 2] -= h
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
