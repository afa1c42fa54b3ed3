"""The space particles live in: box sides, periodic axes, spatial dimension, degree-of-freedom layout.

Modelled on jax-md's ``space``: a box of sides ``box`` (shape (dim,)), periodic along some axes,
is what the core receives instead of a hard-coded number of axes, so 2D disks and 3D spheres
run through the same code. A periodic axis wraps with its side; a non-periodic one (a
channel's propagation axis) has no images.

Degrees of freedom are ordered particle by particle, ``dof = dim * i + axis``
((x_0, y_0, x_1, y_1, ...) in 2D, (x_0, y_0, z_0, ...) in 3D). A wave along x (axis 0) is
polarized along the axis :data:`POLARIZATIONS` names.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product

import numpy as np

from jns.errors import JnsError

DIMENSIONS = (2, 3)
AXES = "xyz"
# the displacement axis of each polarization of a wave along x (axis 0)
POLARIZATIONS = {"compression": 0, "shear": 1}


@dataclass(frozen=True, eq=False)
class Space:
    """A box of sides ``box`` (dim,), periodic along the axes where ``periodic`` is True."""

    box: np.ndarray
    periodic: tuple[bool, ...]

    def __post_init__(self):
        box = np.asarray(self.box, dtype=float)
        periodic = tuple(bool(p) for p in self.periodic)
        if box.ndim != 1 or len(box) not in DIMENSIONS or len(periodic) != len(box):
            raise JnsError(
                f"a space has 2 or 3 box sides and one periodicity per side, got box {box.shape} "
                f"and periodic {periodic}"
            )
        object.__setattr__(self, "box", box)
        object.__setattr__(self, "periodic", periodic)

    @property
    def dim(self) -> int:
        return len(self.box)

    @property
    def volume(self) -> float:
        """The box's area (2D) or volume (3D)."""
        return float(np.prod(self.box))

    def dof(self, particle, axis):
        """The degree of freedom of ``axis`` of ``particle`` (:func:`dof`)."""
        return dof(particle, axis, self.dim)

    def image_shifts(self, reach: float) -> list[np.ndarray]:
        """The image shifts s = n * box (n integer, 0 along non-periodic axes) reaching ``reach``,
        n lexicographically >= 0: of each pair of opposite shifts, one (and 0)."""
        n_images = [int(np.ceil(reach / side)) if p else 0 for side, p in zip(self.box, self.periodic)]
        zero = (0,) * self.dim
        steps = product(*(range(-k, k + 1) for k in n_images))
        return [np.array(n, dtype=float) * self.box for n in steps if n >= zero]


def periodic(box) -> Space:
    """A space periodic along every axis of ``box`` (jax-md's ``space.periodic(side)``)."""
    return Space(box, (True,) * len(np.atleast_1d(box)))


def channel(box, axis: int = 0) -> Space:
    """A space periodic along every axis but ``axis`` (a channel's propagation axis)."""
    sides = np.atleast_1d(box)
    return Space(sides, tuple(a != axis for a in range(len(sides))))


def as_space(box, periodic_axes=None) -> Space:
    """``box`` itself if it is a :class:`Space`, else the space of sides ``box`` with
    ``periodic_axes`` (default: every axis periodic)."""
    if isinstance(box, Space):
        if periodic_axes is not None and tuple(periodic_axes) != box.periodic:
            raise JnsError(
                f"a space periodic along {box.periodic} given with periodic={tuple(periodic_axes)}"
            )
        return box
    return periodic(box) if periodic_axes is None else Space(box, tuple(periodic_axes))


def check_polarization(polarization) -> None:
    """Refuse a polarization not in POLARIZATIONS."""
    if polarization not in POLARIZATIONS:
        raise JnsError(f"unknown polarization {polarization!r}: choose compression or shear")


def polarization_axis(polarization, dim: int) -> int:
    """The displacement axis of a wave along x polarized as ``polarization``: a name of
    :data:`POLARIZATIONS`, or the axis itself, 0 to dim - 1 (0 longitudinal, the others
    transverse: in 3D, shear along z is axis 2, which has no name yet)."""
    if isinstance(polarization, str):
        check_polarization(polarization)
        return POLARIZATIONS[polarization]
    whole = isinstance(polarization, (int, np.integer)) and not isinstance(polarization, bool)
    if not (whole and 0 <= polarization < dim):
        raise JnsError(
            f"a polarization is compression, shear or an axis 0 to {dim - 1}, got {polarization!r}"
        )
    return int(polarization)


def parse_polarization(value):
    """A polarization as a command line or a cube writes it (``"2"``), as
    :func:`polarization_axis` takes it: digits are an axis, anything else a name."""
    return int(value) if isinstance(value, str) and value.isascii() and value.isdigit() else value


def dof(particle, axis, dim: int):
    """``dim * particle + axis``: the layout of every displacement and matrix of the core."""
    return dim * particle + axis


def norm(vectors: np.ndarray) -> np.ndarray:
    """Euclidean lengths along the last axis, by ``hypot`` (no overflow; in 2D exactly
    ``np.hypot(x, y)``)."""
    return np.hypot.reduce(vectors, axis=-1)
