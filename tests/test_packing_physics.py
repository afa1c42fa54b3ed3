"""Pure packing physics: the P_hat convention, rattlers, and forces as the energy gradient, for
disks (2D) and spheres (3D)."""

import numpy as np
import pytest
from conftest import cubic_crystal

from jns.contacts import Contacts, find_contacts
from jns.errors import JnsError
from jns.packings.physics import (
    check_packing,
    fewest_contacts,
    net_forces,
    packing_fraction,
    pressure_hat,
    rattler_mask,
    rms_overlap,
)

BOXES = {2: np.array([8.0, 8.0]), 3: np.array([4.0, 4.0, 4.0])}


def energy(position, diameter, box):
    """Total harmonic contact energy sum_c (kappa/2) delta_c^2."""
    return 0.5 * np.sum(find_contacts(position, diameter, box).overlap ** 2)


@pytest.mark.parametrize("dim", [2, 3])
def test_p_hat_is_sqrt_z_times_rms_overlap_and_sqrt_2_ubar(dim):
    rng = np.random.default_rng(0)
    box = BOXES[dim]
    position = rng.uniform(0, 1, (60, dim)) * box
    diameter = rng.choice([1.0, 1.4], 60)
    c = find_contacts(position, diameter, box)
    n = len(diameter)
    z = 2 * len(c) / n
    # U_bar: each contact's (kappa/2) delta^2 counted once for each of its two particles
    per_particle = np.zeros(n)
    np.add.at(per_particle, c.i, 0.5 * c.overlap**2)
    np.add.at(per_particle, c.j, 0.5 * c.overlap**2)
    u_bar = per_particle.mean()
    assert np.isclose(pressure_hat(c.overlap, n), np.sqrt(2 * u_bar), rtol=1e-12)
    assert np.isclose(pressure_hat(c.overlap, n), np.sqrt(z) * rms_overlap(c.overlap), rtol=1e-12)


@pytest.mark.parametrize("dim, box", [(2, (7.0, 6.0)), (3, (3.5, 3.0, 3.2))])
def test_forces_are_minus_the_energy_gradient(dim, box):
    rng = np.random.default_rng(1)
    box = np.array(box)
    position = rng.uniform(0, 1, (40, dim)) * box
    diameter = rng.choice([1.0, 1.4], 40)
    force = net_forces(find_contacts(position, diameter, box), 40)
    assert force.shape == (40, dim)
    h = 1e-6
    numeric = np.zeros_like(force)
    for k in range(40):
        for a in range(dim):
            plus, minus = position.copy(), position.copy()
            plus[k, a] += h
            minus[k, a] -= h
            numeric[k, a] = -(energy(plus, diameter, box) - energy(minus, diameter, box)) / (2 * h)
    np.testing.assert_allclose(force, numeric, atol=1e-8)
    assert np.abs(force).max() > 0.01  # the configuration is genuinely stressed


def _contacts(pairs, dim=2):
    pairs = np.array(pairs)
    z = np.zeros(len(pairs))
    return Contacts(
        pairs[:, 0], pairs[:, 1], np.zeros((len(pairs), dim)), np.ones((len(pairs), dim)), z + 1, z + 0.1
    )


def test_rattler_removal_is_iterative():
    # a 4-clique (degree 3 each) plus a chain 3-4-5: 5 has one contact, then 4 has one left
    c = _contacts([(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3), (3, 4), (4, 5)])
    np.testing.assert_array_equal(rattler_mask(c, 7), [False, False, False, False, True, True, True])


def test_a_sphere_needs_four_contacts():
    """The same 4-clique in 3D: three contacts each hold a disk, not a sphere (fewer than dim + 1)."""
    assert (fewest_contacts(2), fewest_contacts(3)) == (3, 4)
    clique = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
    assert not rattler_mask(_contacts(clique, dim=2), 4).any()
    assert rattler_mask(_contacts(clique, dim=3), 4).all()
    five = [(i, j) for i in range(5) for j in range(i + 1, 5)]  # a 5-clique: 4 contacts each
    assert not rattler_mask(_contacts(five, dim=3), 5).any()


def test_packing_fraction_of_a_known_box():
    assert np.isclose(packing_fraction(np.array([1.0, 1.4]), np.array([2.0, 1.0])), np.pi / 4 * 2.96 / 2)
    # spheres: pi D^3 / 6 each
    assert np.isclose(
        packing_fraction(np.array([1.0, 1.4]), np.array([2.0, 1.0, 3.0])), np.pi / 6 * (1 + 1.4**3) / 6
    )


def test_the_packing_contract_holds_in_3d():
    """A compressed simple cubic crystal (6 contacts each) passes, wrapped into its box; a small
    sphere at a cell's centre (no contacts) is a rattler by the 3D rule (fewer than 4)."""
    crystal = cubic_crystal(cells=3, dim=3, diameter=1.02)
    wrapped = check_packing(crystal.position + crystal.box, crystal.diameter, crystal.box)
    np.testing.assert_allclose(wrapped, crystal.position, atol=1e-12)
    position = np.vstack([crystal.position, crystal.position[:1] + 0.5])
    diameter = np.append(crystal.diameter, 0.5)
    with pytest.raises(JnsError, match=r"has 1 particle\(s\) with fewer than 4 contacts"):
        check_packing(position, diameter, crystal.box)
    with pytest.raises(JnsError, match=r"position must be \(N, dim\)"):
        check_packing(crystal.position[:, :2], crystal.diameter, crystal.box)


def test_a_packing_searches_its_contacts_once(monkeypatch):
    """Spheres on a simple cubic lattice (a = 1, diameter 1.45): 6 contacts of overlap 0.45 and
    12 of 1.45 - sqrt 2 each, so z = 18 and P_hat = sqrt(6 0.45^2 + 12 (1.45 - sqrt 2)^2). The
    contract's check, the summary, the run record and a modes solve share one contact search."""
    import jns.packings.physics as physics
    from jns.modes.solve import solve_modes

    searched = []
    search = physics.find_contacts
    monkeypatch.setattr(physics, "find_contacts", lambda *args: searched.append(1) or search(*args))
    crystal = cubic_crystal((3, 4, 5), 3, 1.0, 1.45)
    packing = physics.checked_packing(crystal.position + crystal.box, crystal.diameter, crystal.box)
    np.testing.assert_allclose(packing.position, crystal.position, atol=1e-12)
    described = physics.summary(packing)
    assert described["z_mean"] == 18 and described["n_rattlers"] == 0
    p_hat = np.sqrt(6 * 0.45**2 + 12 * (1.45 - np.sqrt(2)) ** 2)
    assert np.isclose(described["P_hat"], p_hat)
    assert np.isclose(physics.packing_record(packing)["P_hat"], p_hat)
    solve_modes(packing, 0.1, method="dense")
    assert len(searched) == 1
    assert packing.contacts() is packing.contacts() and packing.dim == 3
