"""The contact definition: periodic minimum image, images in small boxes, non-square boxes."""

from itertools import product

import numpy as np
import pytest
from conftest import triangular_crystal

from jns.contacts import find_contacts


def canonical(i, j, a, b):
    """A contact {(i, j, shift), (j, i, -shift)} in one canonical form."""
    return min((i, j, a, b), (j, i, -a, -b))


def brute_force_contacts(position, diameter, box, n_images=3):
    """Every contact |x_j + shift - x_i| < (D_i + D_j)/2 over all image shifts, O(N^2) loops."""
    found = set()
    n = len(diameter)
    for a, b in product(range(-n_images, n_images + 1), repeat=2):
        shift = np.array([a * box[0], b * box[1]])
        for i in range(n):
            for j in range(n):
                if (i, a, b) == (j, 0, 0):
                    continue
                if np.linalg.norm(position[j] + shift - position[i]) < 0.5 * (diameter[i] + diameter[j]):
                    found.add(canonical(i, j, a, b))
    return found


@pytest.mark.parametrize("n, side_x, side_y", [(30, 6.0, 6.0), (12, 3.1, 4.3), (4, 2.2, 2.9), (2, 1.3, 1.1)])
def test_matches_brute_force_over_all_images(n, side_x, side_y):
    rng = np.random.default_rng(n)
    box = np.array([side_x, side_y])
    position = rng.uniform(0, 1, (n, 2)) * box
    diameter = rng.choice([1.0, 1.4], n)
    c = find_contacts(position, diameter, box)
    got = {canonical(i, j, a, b) for i, j, (a, b) in zip(c.i, c.j, np.rint(c.shift / box).astype(int))}
    assert got == brute_force_contacts(position, diameter, box)
    assert len(got) == len(c)  # each contact reported once
    np.testing.assert_allclose(c.distance, np.linalg.norm(position[c.j] + c.shift - position[c.i], axis=1))
    np.testing.assert_allclose(c.overlap, 0.5 * (diameter[c.i] + diameter[c.j]) - c.distance)
    assert np.all(c.overlap > 0)


def test_triangular_crystal_has_six_contacts_each():
    crystal = triangular_crystal(rows=6, cols=5, spacing=0.98)
    c = crystal.contacts()
    assert np.all(c.degree(crystal.n) == 6)
    np.testing.assert_allclose(c.overlap, 0.02, rtol=1e-9)


def test_touching_exactly_is_not_a_contact():
    c = find_contacts(np.array([[1.0, 1.0], [2.0, 1.0]]), np.array([1.0, 1.0]), np.array([10.0, 10.0]))
    assert len(c) == 0


def test_non_periodic_direction_has_no_images():
    position = np.array([[0.2, 1.0], [4.9, 1.0]])
    diameter = np.array([1.0, 1.0])
    box = np.array([5.0, 5.0])
    assert len(find_contacts(position, diameter, box)) == 1
    assert len(find_contacts(position, diameter, box, periodic=(False, True))) == 0
