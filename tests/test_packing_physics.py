"""Pure packing physics: the P_hat convention, rattlers, and forces as the energy gradient."""

import numpy as np

from jns.contacts import Contacts, find_contacts
from jns.packings.physics import net_forces, packing_fraction, pressure_hat, rattler_mask, rms_overlap


def energy(position, diameter, box):
    """Total harmonic contact energy sum_c (kappa/2) delta_c^2."""
    return 0.5 * np.sum(find_contacts(position, diameter, box).overlap ** 2)


def test_p_hat_is_sqrt_z_times_rms_overlap_and_sqrt_2_ubar():
    rng = np.random.default_rng(0)
    box = np.array([8.0, 8.0])
    position = rng.uniform(0, 8, (60, 2))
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


def test_forces_are_minus_the_energy_gradient():
    rng = np.random.default_rng(1)
    box = np.array([7.0, 6.0])
    position = rng.uniform(0, 1, (40, 2)) * box
    diameter = rng.choice([1.0, 1.4], 40)
    force = net_forces(find_contacts(position, diameter, box), 40)
    h = 1e-6
    numeric = np.zeros_like(force)
    for k in range(40):
        for a in range(2):
            plus, minus = position.copy(), position.copy()
            plus[k, a] += h
            minus[k, a] -= h
            numeric[k, a] = -(energy(plus, diameter, box) - energy(minus, diameter, box)) / (2 * h)
    np.testing.assert_allclose(force, numeric, atol=1e-8)
    assert np.abs(force).max() > 0.01  # the configuration is genuinely stressed


def _contacts(pairs):
    pairs = np.array(pairs)
    z = np.zeros(len(pairs))
    return Contacts(
        pairs[:, 0], pairs[:, 1], np.zeros((len(pairs), 2)), np.ones((len(pairs), 2)), z + 1, z + 0.1
    )


def test_rattler_removal_is_iterative():
    # a 4-clique (degree 3 each) plus a chain 3-4-5: 5 has one contact, then 4 has one left
    c = _contacts([(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3), (3, 4), (4, 5)])
    np.testing.assert_array_equal(rattler_mask(c, 7), [False, False, False, False, True, True, True])


def test_packing_fraction_of_a_known_box():
    assert np.isclose(packing_fraction(np.array([1.0, 1.4]), np.array([2.0, 1.0])), np.pi / 4 * 2.96 / 2)
