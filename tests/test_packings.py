"""Jammed packings made by LAMMPS: force balance, pressure target, no rattlers, phi, determinism."""

import numpy as np
import pytest
from conftest import PRESSURES, SEEDS

from jns.contacts import find_contacts
from jns.laws import particle_measure
from jns.packings.generator import (
    MAX_ATTEMPTS,
    _next_phi,
    _Relaxer,
    generate_packing,
    initial_positions,
    newton_balance,
)
from jns.packings.physics import bidisperse_diameters, fewest_contacts, net_forces, summary
from jns.paper_claims import PHI_SLOPE


@pytest.mark.parametrize("dim, shape", [(2, (1.5, 1 / 1.5)), (3, (1.5, 1 / 1.5, 1.0))])
def test_lammps_forces_equal_kappa_delta_for_every_pair_type(dim, shape):
    """pair harmonic/cut with K = kappa/2 and explicit cutoffs reproduces F = kappa delta n,
    in a rectangular periodic box of disks (2D) or spheres (3D: every force component)."""
    rng = np.random.default_rng(5)
    n = 60
    diameter = bidisperse_diameters(n)
    side = float((particle_measure(diameter, dim) / 0.9) ** (1 / dim))
    box = side * np.array(shape)  # a rectangular box: the long-tile path too
    position = rng.uniform(0, box, (n, dim))
    system = _Relaxer(position, diameter, box)
    try:
        lammps_force = system.forces()
    finally:
        system.close()
    contacts = find_contacts(position, diameter, box)
    assert {(1.0, 1.4), (1.0, 1.0), (1.4, 1.4)} <= set(zip(diameter[contacts.i], diameter[contacts.j])) | set(
        zip(diameter[contacts.j], diameter[contacts.i])
    )
    np.testing.assert_allclose(lammps_force, net_forces(contacts, n), rtol=0, atol=1e-12)


@pytest.mark.parametrize("p_hat", PRESSURES)
def test_packings_are_jammed_at_the_target(packings, p_hat):
    for seed in SEEDS:
        packing = packings[(p_hat, seed)]
        measured = summary(packing)  # from positions alone, independent of LAMMPS
        assert measured["max_force"] <= 1e-12
        assert abs(measured["P_hat"] - p_hat) <= 0.01 * p_hat
        assert measured["n_rattlers"] == 0
        assert packing.contacts().degree(packing.n).min() >= fewest_contacts(2)
        assert np.isclose(packing.attrs["P_hat"], measured["P_hat"], rtol=1e-9)
        assert np.all((packing.position >= 0) & (packing.position < packing.box))
        assert packing.n + packing.attrs["n_rattlers_removed"] == 400


@pytest.mark.parametrize("p_hat", PRESSURES)
def test_packing_fraction_follows_the_papers_line(packings, p_hat):
    """phi (removed rattlers included) within 0.01 of 0.84 + 0.86 P_hat, seed by seed."""
    for seed in SEEDS:
        packing = packings[(p_hat, seed)]
        assert abs(packing.attrs["phi"] - (0.84 + 0.86 * packing.attrs["P_hat"])) <= 0.01


def test_phi_counts_removed_rattlers(packings):
    packing = packings[(0.005, 1)]
    assert packing.attrs["n_rattlers_removed"] > 0
    box_area = np.prod(packing.box)
    assert np.isclose(packing.attrs["phi_without_rattlers"], particle_measure(packing.diameter, 2) / box_area)
    assert np.isclose(packing.attrs["phi"], particle_measure(bidisperse_diameters(400), 2) / box_area)


def test_same_seed_same_packing_other_seed_other_packing(packings):
    again = generate_packing(400, 0.02, 1)
    np.testing.assert_array_equal(again.position, packings[(0.02, 1)].position)
    np.testing.assert_array_equal(again.box, packings[(0.02, 1)].box)
    other = packings[(0.02, 2)]
    assert other.n != again.n or not np.allclose(other.position, again.position)


def test_high_pressure_and_tiny_systems():
    for n, p_hat in [(10, 0.5), (12, 0.001), (1600, 0.001)]:
        packing = generate_packing(n, p_hat, 7)
        measured = summary(packing)
        assert measured["max_force"] <= 1e-12
        assert abs(measured["P_hat"] - p_hat) <= 0.01 * p_hat
        assert measured["n_rattlers"] == 0


def test_long_box_packing_is_jammed_and_deterministic():
    from jns.errors import JnsError

    first, again = (generate_packing(200, 0.02, 4, aspect=4.0) for _ in range(2))
    assert first.box[0] == pytest.approx(4 * first.box[1])
    assert np.array_equal(first.position, again.position)
    assert first.attrs["P_hat"] == pytest.approx(0.02, rel=0.0025) and first.attrs["max_force"] <= 1e-12
    assert (first.position < first.box).all() and (first.position >= 0).all()
    with pytest.raises(JnsError, match="aspect ratio"):
        generate_packing(200, 0.02, 4, aspect=0.5)


def test_newton_balance_returns_a_perturbed_packing_to_its_minimum(packings):
    """Newton's method from a packing displaced by 1e-4 d comes back to the same balanced state."""
    packing = packings[(0.02, 1)]
    rng = np.random.default_rng(0)
    shaken = packing.position + rng.normal(0.0, 1e-4, packing.position.shape)
    position, converged = newton_balance(shaken, packing.diameter, packing.box, 1e-12)
    assert converged
    contacts = find_contacts(position, packing.diameter, packing.box)
    assert np.hypot(*net_forces(contacts, packing.n).T).max() <= 1e-12
    drift = position - packing.position
    drift -= np.round(drift / packing.box) * packing.box  # wrapped across the box
    drift -= drift.mean(axis=0)  # a rigid translation is free (one disk is pinned, not this one)
    assert np.abs(drift).max() < 1e-8
    assert not newton_balance(shaken, packing.diameter, packing.box, 1e-30)[1]  # below rounding: no claim


@pytest.mark.parametrize("box", [(80.0, 4.0), (80.0, 4.0, 5.0)])
def test_a_long_box_starts_stratified_and_one_cell_is_a_plain_uniform_draw(box):
    """Every cell along x holds its share of small and large particles; one cell is NumPy's own draw."""
    n, box, cells = 400, np.array(box), 20
    plain = initial_positions(np.random.default_rng(3), n, box)
    np.testing.assert_array_equal(plain, np.random.default_rng(3).uniform(0.0, box, size=(n, len(box))))
    position = initial_positions(np.random.default_rng(3), n, box, cells)
    assert ((position >= 0) & (position < box)).all()
    cell = (position[:, 0] // (box[0] / cells)).astype(int)
    diameter = bidisperse_diameters(n)
    for size in (1.0, 1.4):
        np.testing.assert_array_equal(
            np.bincount(cell[diameter == size], minlength=cells), np.full(cells, 10)
        )


def test_newton_balance_claims_no_balance_without_a_contact_network():
    """Disks apart from each other (a box decompressed past jamming) are all rattlers: no packing."""
    diameter = bidisperse_diameters(10)
    position = np.stack([np.arange(10) * 3.0 + 1.0, np.full(10, 2.0)], axis=1)
    assert not newton_balance(position, diameter, np.array([30.0, 4.0]), 1e-12)[1]


def test_a_stalled_search_starts_again_from_new_positions_deterministically():
    """N = 40 at P_hat = 1e-5, seed 2: the first search compresses an unjammed start by too
    little to reach the target in its steps; a search from the generator's next positions
    does, the same packing each time."""
    lines = []
    first = generate_packing(40, 1e-5, 2, log=lines.append)
    again = generate_packing(40, 1e-5, 2)
    assert first.attrs["search_attempts"] > 1
    assert sum(line.startswith(f"search 1 of at most {MAX_ATTEMPTS} stalled: ") for line in lines) == 1
    np.testing.assert_array_equal(first.position, again.position)
    np.testing.assert_array_equal(first.box, again.box)
    assert first.attrs == again.attrs
    measured = summary(first)
    assert measured["max_force"] <= 1e-12 and measured["n_rattlers"] == 0
    assert abs(measured["P_hat"] - 1e-5) <= 0.0025e-5


def test_the_next_phi_from_two_states_at_one_phi_is_the_guess_slope_s():
    """Two states at the same phi (no secant) step by the guess slope, not a division by zero."""
    step = _next_phi([(0.84, 2e-5), (0.84, 3e-5)], 1e-5) - 0.84
    assert step == pytest.approx((1e-5 - 3e-5) * PHI_SLOPE)
