"""Contacts of a disk packing: the one definition every stage uses.

Two disks i, j are in contact when their centre distance, taken over the periodic images of
the box, is below the contact diameter (D_i + D_j)/2. Every contact is reported once, with
the image shift of j, so the same pair can appear more than once in a small box (a disk
touching two images of another, or an image of itself).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product

import numpy as np
from scipy.spatial import cKDTree


@dataclass(frozen=True)
class Contacts:
    """Contact list of a packing; arrays of length ``n_contacts`` (``separation`` is (n, 2)).

    ``separation[c] = x[j] + shift[c] - x[i]``, ``distance = |separation|``,
    ``overlap = (D_i + D_j)/2 - distance > 0``.
    """

    i: np.ndarray
    j: np.ndarray
    shift: np.ndarray
    separation: np.ndarray
    distance: np.ndarray
    overlap: np.ndarray

    def __len__(self) -> int:
        return len(self.i)

    @property
    def normal(self) -> np.ndarray:
        """Unit vectors from i to j, shape (n_contacts, 2)."""
        return self.separation / self.distance[:, None]

    def degree(self, n_particles: int) -> np.ndarray:
        """Number of contacts of each particle."""
        return np.bincount(np.concatenate([self.i, self.j]), minlength=n_particles)

    def subset(self, keep: np.ndarray) -> Contacts:
        """The contacts selected by a boolean mask or index array."""
        return Contacts(
            *(getattr(self, f)[keep] for f in ("i", "j", "shift", "separation", "distance", "overlap"))
        )


def _image_shifts(box: np.ndarray, reach: float, periodic: tuple[bool, bool]) -> list[np.ndarray]:
    """Image shifts s = (a Lx, b Ly) with (a, b) in the lexicographic upper half plane (plus 0)."""
    n_images = [int(np.ceil(reach / side)) if p else 0 for side, p in zip(box, periodic)]
    shifts = []
    for a, b in product(range(-n_images[0], n_images[0] + 1), range(-n_images[1], n_images[1] + 1)):
        if (a, b) >= (0, 0):
            shifts.append(np.array([a * box[0], b * box[1]], dtype=float))
    return shifts


def find_contacts(
    position: np.ndarray,
    diameter: np.ndarray,
    box: np.ndarray,
    periodic: tuple[bool, bool] = (True, True),
) -> Contacts:
    """All contacts of disks at ``position`` (N, 2) with ``diameter`` (N,) in a box of sides ``box``.

    Periodic directions wrap with the box side; a non-periodic direction has no images.
    Contacts are sorted by (i, j) so the result does not depend on the tree traversal.
    """
    position = np.asarray(position, dtype=float)
    diameter = np.asarray(diameter, dtype=float)
    box = np.asarray(box, dtype=float)
    reach = float(diameter.max()) if len(diameter) else 0.0
    return touching(position, diameter, *candidate_pairs(position, box, reach, periodic))


def candidate_pairs(
    position: np.ndarray, box: np.ndarray, reach: float, periodic: tuple[bool, bool]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every (i, j, shift) with x_j + shift within ``reach`` of x_i (a k-d tree): shifts in the
    upper half plane of :func:`_image_shifts`, i < j without a shift, i == j a self-image."""
    tree = cKDTree(position)
    parts = []
    for shift in _image_shifts(box, reach, periodic):
        if not shift.any():
            pairs = tree.query_pairs(reach, output_type="ndarray")
            i, j = pairs[:, 0], pairs[:, 1]
        else:
            sdm = tree.sparse_distance_matrix(cKDTree(position + shift), reach, output_type="ndarray")
            i, j = sdm["i"], sdm["j"]
        parts.append((i.astype(np.int64), j.astype(np.int64), np.broadcast_to(shift, (len(i), 2))))
    return tuple(np.concatenate([part[k] for part in parts]) for k in range(3))


def touching(
    position: np.ndarray, diameter: np.ndarray, i: np.ndarray, j: np.ndarray, shift: np.ndarray
) -> Contacts:
    """The :class:`Contacts` among candidate pairs (i, j, shift) (:func:`candidate_pairs`): those
    that overlap, sorted by (i, j, shift)."""
    separation = position[j] + shift - position[i]
    distance = np.hypot(separation[:, 0], separation[:, 1])
    overlap = 0.5 * (diameter[i] + diameter[j]) - distance
    overlapping = overlap > 0
    order = np.lexsort((shift[overlapping, 1], shift[overlapping, 0], j[overlapping], i[overlapping]))
    keep = np.flatnonzero(overlapping)[order]
    return Contacts(i[keep], j[keep], shift[keep], separation[keep], distance[keep], overlap[keep])
