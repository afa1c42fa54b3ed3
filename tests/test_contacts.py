"""The contact definition: periodic minimum image, images in small boxes, non-square boxes, 2D
disks and 3D spheres."""

from itertools import product

import numpy as np
import pytest
from conftest import cubic_crystal, triangular_crystal

from jns import space
from jns.contacts import find_contacts


def canonical(i, j, image):
    """A contact {(i, j, shift), (j, i, -shift)} in one canonical form (``image``: shift / box)."""
    return min((i, j, *image), (j, i, *(-a for a in image)))


def brute_force_contacts(position, diameter, box, n_images=3):
    """Every contact |x_j + shift - x_i| < (D_i + D_j)/2 over all image shifts and all pairs."""
    found = set()
    n, dim = position.shape
    contact_distance = 0.5 * (diameter[:, None] + diameter[None, :])
    for image in product(range(-n_images, n_images + 1), repeat=dim):
        separation = position[None, :, :] + np.array(image) * box - position[:, None, :]
        touching = np.sqrt((separation**2).sum(axis=-1)) < contact_distance
        if not any(image):
            np.fill_diagonal(touching, False)  # a particle and itself
        found.update(canonical(int(i), int(j), image) for i, j in zip(*np.nonzero(touching)))
    return found


@pytest.mark.parametrize(
    "n, sides",
    [
        (30, (6.0, 6.0)),
        (12, (3.1, 4.3)),
        (4, (2.2, 2.9)),
        (2, (1.3, 1.1)),
        (60, (4.0, 4.5, 5.0)),
        (8, (2.2, 2.5, 3.1)),
        (2, (1.3, 1.1, 1.2)),
    ],
)
def test_matches_brute_force_over_all_images(n, sides):
    rng = np.random.default_rng(n)
    box = np.array(sides)
    position = rng.uniform(0, 1, (n, len(box))) * box
    diameter = rng.choice([1.0, 1.4], n)
    c = find_contacts(position, diameter, box)
    assert c.dim == len(box) and c.shift.shape == c.separation.shape == (len(c), len(box))
    images = np.rint(c.shift / box).astype(int).tolist()
    got = {canonical(i, j, tuple(image)) for i, j, image in zip(c.i, c.j, images)}
    expected = brute_force_contacts(position, diameter, box)
    assert len(expected) > 0
    assert got == expected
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


# cubic cells in fractional coordinates: body-centred and face-centred
BCC = [(0, 0, 0), (0.5, 0.5, 0.5)]
FCC = [(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)]


@pytest.mark.parametrize(
    "dim, basis, nearest, contacts_each",
    [(2, None, 1.0, 4), (3, None, 1.0, 6), (3, BCC, np.sqrt(3) / 2, 8), (3, FCC, 1 / np.sqrt(2), 12)],
)
def test_crystals_have_their_coordination_number(dim, basis, nearest, contacts_each):
    """Square, simple cubic, bcc and fcc crystals (unit cells) of particles 2% larger than their
    nearest-neighbour distance: each touches exactly its nearest neighbours, by 0.02 nearest."""
    crystal = cubic_crystal(cells=4, dim=dim, diameter=1.02 * nearest, basis=basis)
    c = crystal.contacts()
    assert c.dim == dim
    assert np.all(c.degree(crystal.n) == contacts_each)
    np.testing.assert_allclose(c.overlap, 0.02 * nearest, rtol=1e-9)


def test_spheres_touch_through_an_image_in_three_directions_at_once():
    # two spheres at opposite corners of the box: their nearest images are (L, L, L) apart
    box = np.array([5.0, 6.0, 7.0])
    position = np.array([[0.1, 0.1, 0.1], box - 0.1])
    c = find_contacts(position, np.array([1.0, 1.0]), box)
    assert len(c) == 1
    np.testing.assert_allclose(np.abs(c.shift), [box])
    np.testing.assert_allclose(c.distance, [0.2 * np.sqrt(3)])
    # not periodic along z (a channel along z): no contact
    assert len(find_contacts(position, np.array([1.0, 1.0]), space.channel(box, axis=2))) == 0
    assert len(find_contacts(position, np.array([1.0, 1.0]), box, periodic=(True, True, False))) == 0


def test_a_sphere_in_a_small_box_touches_its_own_images_along_each_axis():
    """One sphere of diameter 1 in a box of sides 0.9, 0.8, 0.7: its six face images touch it
    (each pair of opposite ones reported once), the diagonal images (>= 1.06 away) do not."""
    box = np.array([0.9, 0.8, 0.7])
    c = find_contacts(np.array([[0.3, 0.2, 0.1]]), np.array([1.0]), box)
    assert np.all(c.i == 0) and np.all(c.j == 0) and c.degree(1).tolist() == [6]
    np.testing.assert_allclose(np.abs(c.shift).sum(axis=1), sorted(box))  # one axis each
    np.testing.assert_allclose(c.distance, sorted(box))
