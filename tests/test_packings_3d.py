"""Jammed sphere packings made by LAMMPS in 3D: the packing contract by an independent force
balance, the pressure target, the contact number near isostaticity (z_c = 6), phi near phi_J."""

import numpy as np
import pytest

from jns.packings.generator import generate_packing, newton_balance
from jns.packings.physics import checked_packing, isostatic_z, summary
from jns.space import norm

PRESSURES_3D = (1e-2, 1e-3)
SEEDS_3D = (1, 2)
N_3D = 128  # under a second each


@pytest.fixture(scope="module")
def spheres():
    """N = 128 sphere packings at P_hat 1e-2 and 1e-3, two seeds each (about 2 s in all)."""
    return {(p, s): generate_packing(N_3D, p, s, dim=3) for p in PRESSURES_3D for s in SEEDS_3D}


def all_pairs_forces(position, diameter, box):
    """(net force per particle, overlaps) over every pair by the minimum image, without the
    contact search: valid where every contact distance is below half the box."""
    assert diameter.max() < 0.5 * box.min()
    i, j = np.triu_indices(len(diameter), k=1)
    separation = position[j] - position[i]
    separation -= box * np.round(separation / box)
    distance = norm(separation)
    overlap = 0.5 * (diameter[i] + diameter[j]) - distance
    touching = overlap > 0
    pair = (overlap / distance)[touching, None] * separation[touching]  # kappa delta n: pushes j away
    force = np.zeros_like(position)
    np.add.at(force, j[touching], pair)
    np.add.at(force, i[touching], -pair)
    return force, overlap[touching]


@pytest.mark.parametrize("p_hat", PRESSURES_3D)
def test_sphere_packings_keep_the_contract_at_the_target_pressure(spheres, p_hat):
    """Every particle in balance to 1e-12 and P_hat within the search's 0.25%, both from an
    all-pairs sum that shares no code with the generator's; no particle with fewer than 4
    contacts; the number removed and kept add up to N."""
    for seed in SEEDS_3D:
        packing = spheres[(p_hat, seed)]
        assert packing.position.shape == (packing.n, 3) and packing.box.shape == (3,)
        force, overlap = all_pairs_forces(packing.position, packing.diameter, packing.box)
        assert norm(force).max() <= 1e-12
        p_measured = np.sqrt(2 * np.sum(overlap**2) / packing.n)
        assert abs(p_measured - p_hat) <= 0.0025 * p_hat
        assert p_measured == pytest.approx(packing.attrs["P_hat"], rel=1e-12)
        assert packing.attrs["z_mean"] == 2 * len(overlap) / packing.n
        assert packing.contacts().degree(packing.n).min() >= 4
        checked_packing(packing.position, packing.diameter, packing.box)  # the readers' contract
        assert packing.n + packing.attrs["n_rattlers_removed"] == N_3D


def test_contacts_approach_isostaticity_as_the_pressure_falls(spheres):
    """z above the isostatic 2 dim = 6 and above the fewest contacts of a rigid periodic packing,
    2 (dim (N - 1) + 1) / N; its excess Delta z = z - 6 smaller at P_hat 1e-3 than at 1e-2."""
    for seed in SEEDS_3D:
        z = {p: spheres[(p, seed)].attrs["z_mean"] for p in PRESSURES_3D}
        for p in PRESSURES_3D:
            n = spheres[(p, seed)].n
            assert z[p] > 6.0 and z[p] >= isostatic_z(n, 3)
        assert 0 < z[1e-3] - 6.0 < z[1e-2] - 6.0


def test_packing_fraction_lies_near_phi_j_at_low_pressure_and_rises_with_it(spheres):
    """phi (removed rattlers included) at P_hat 1e-3 within 0.63 to 0.66 (phi_J of the 1 : 1.4
    mixture, 0.64 to 0.65, at N = 128), and higher at 1e-2."""
    for seed in SEEDS_3D:
        phi = {p: spheres[(p, seed)].attrs["phi"] for p in PRESSURES_3D}
        assert 0.63 <= phi[1e-3] <= 0.66
        assert phi[1e-3] < phi[1e-2]


def test_a_long_box_of_spheres_is_jammed_with_a_square_cross_section():
    packing = generate_packing(N_3D, 1e-2, 1, aspect=4.0, dim=3)
    assert packing.box[0] == pytest.approx(4 * packing.box[1]) and packing.box[1] == packing.box[2]
    measured = summary(packing)
    assert measured["max_force"] <= 1e-12 and measured["n_rattlers"] == 0
    assert abs(measured["P_hat"] - 1e-2) <= 0.0025 * 1e-2
    assert ((packing.position >= 0) & (packing.position < packing.box)).all()


def test_same_seed_same_sphere_packing(spheres):
    again = generate_packing(N_3D, 1e-2, 1, dim=3)
    np.testing.assert_array_equal(again.position, spheres[(1e-2, 1)].position)
    np.testing.assert_array_equal(again.box, spheres[(1e-2, 1)].box)
    assert again.attrs == spheres[(1e-2, 1)].attrs


def test_newton_balance_returns_a_perturbed_sphere_packing_to_its_minimum(spheres):
    """From a packing displaced by up to a tenth of its smallest overlap along each axis (so that
    no contact opens: 2 sqrt(3) / 10 of it at most between two particles), Newton's method (3 x 3
    blocks, three pinned degrees of freedom) comes back to the same balanced state, up to a
    rigid translation."""
    packing = spheres[(1e-2, 1)]
    a = 0.1 * packing.contacts().overlap.min()
    shaken = packing.position + np.random.default_rng(0).uniform(-a, a, packing.position.shape)
    position, converged = newton_balance(shaken, packing.diameter, packing.box, 1e-12)
    assert converged
    drift = position - packing.position
    drift -= np.round(drift / packing.box) * packing.box
    drift -= drift.mean(axis=0)
    assert np.abs(drift).max() < 1e-8
