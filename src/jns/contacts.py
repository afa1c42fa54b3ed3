"""Contacts of a packing of disks (2D) or spheres (3D): the one definition every stage uses.

Two particles i, j are in contact when their centre distance, taken over the periodic images
of the space (:mod:`jns.space`), is below the contact diameter (D_i + D_j)/2. Every contact is
reported once, with the image shift of j, so the same pair can appear more than once in a
small box (a particle touching two images of another, or an image of itself). The dimension
is the box's number of sides.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from jns.space import Space, as_space, norm


@dataclass(frozen=True)
class Contacts:
    """Contact list of a packing; arrays of length ``n_contacts`` (``shift`` and ``separation``
    are (n_contacts, dim)).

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
    def dim(self) -> int:
        """The spatial dimension (the number of components of a separation)."""
        return self.separation.shape[1]

    @property
    def normal(self) -> np.ndarray:
        """Unit vectors from i to j, shape (n_contacts, dim)."""
        return self.separation / self.distance[:, None]

    def degree(self, n_particles: int) -> np.ndarray:
        """Number of contacts of each particle."""
        return np.bincount(np.concatenate([self.i, self.j]), minlength=n_particles)

    def subset(self, keep: np.ndarray) -> Contacts:
        """The contacts selected by a boolean mask or index array."""
        return Contacts(
            *(getattr(self, f)[keep] for f in ("i", "j", "shift", "separation", "distance", "overlap"))
        )


def find_contacts(
    position: np.ndarray,
    diameter: np.ndarray,
    box: np.ndarray | Space,
    periodic: tuple[bool, ...] | None = None,
) -> Contacts:
    """All contacts of particles at ``position`` (N, dim) with ``diameter`` (N,) in ``box``: a
    :class:`jns.space.Space`, or its sides (dim,) with ``periodic`` (default: every axis).

    Periodic directions wrap with the box side; a non-periodic direction has no images.
    Contacts are sorted by (i, j, shift) so the result does not depend on the tree traversal.
    """
    position = np.asarray(position, dtype=float)
    diameter = np.asarray(diameter, dtype=float)
    space = as_space(box, periodic)
    reach = float(diameter.max()) if len(diameter) else 0.0
    return touching(position, diameter, *candidate_pairs(position, space, reach))


def candidate_pairs(
    position: np.ndarray, space: Space, reach: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every (i, j, shift) with x_j + shift within ``reach`` of x_i (a k-d tree): shifts in the
    upper half space of :meth:`jns.space.Space.image_shifts`, i < j without a shift, i == j a
    self-image."""
    tree = cKDTree(position)
    parts = []
    for shift in space.image_shifts(reach):
        if not shift.any():
            pairs = tree.query_pairs(reach, output_type="ndarray")
            i, j = pairs[:, 0], pairs[:, 1]
        else:
            sdm = tree.sparse_distance_matrix(cKDTree(position + shift), reach, output_type="ndarray")
            i, j = sdm["i"], sdm["j"]
        parts.append((i.astype(np.int64), j.astype(np.int64), np.broadcast_to(shift, (len(i), space.dim))))
    return tuple(np.concatenate([part[k] for part in parts]) for k in range(3))


def touching(
    position: np.ndarray,
    diameter: np.ndarray,
    i: np.ndarray,
    j: np.ndarray,
    shift: np.ndarray,
    separation: np.ndarray | None = None,
) -> Contacts:
    """The :class:`Contacts` among candidate pairs (i, j, shift) (:func:`candidate_pairs`): those
    that overlap, sorted by (i, j, shift). ``separation``: the pairs' x_j + shift - x_i when
    known otherwise (default: from ``position``)."""
    separation = position[j] + shift - position[i] if separation is None else separation
    distance = norm(separation)
    overlap = 0.5 * (diameter[i] + diameter[j]) - distance
    overlapping = overlap > 0
    # the last key leads: by i, then j, then the shift's axes in order
    order = np.lexsort((*shift[overlapping].T[::-1], j[overlapping], i[overlapping]))
    keep = np.flatnonzero(overlapping)[order]
    return Contacts(i[keep], j[keep], shift[keep], separation[keep], distance[keep], overlap[keep])
