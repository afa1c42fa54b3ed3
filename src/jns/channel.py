"""Channels for wave propagation: a periodic packing tiled along x, periodic in y only.

Tiling a packing T times along x keeps every contact inside and between tiles; the contacts
that would wrap across the channel's two ends (x = 0 and x = T L_x) are dropped, since the
channel is not periodic in x. Particles whose disk overlaps x = 0 (centre within its radius of
the end) form the driven wall; those overlapping the far end are held fixed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jns.contacts import Contacts, find_contacts
from jns.errors import JnsError
from jns.packing import Packing

# the displacement component the wall drives
POLARIZATIONS = {"compression": 0, "shear": 1}


@dataclass
class Channel:
    """Positions (N, 2), diameters, box (T L_x, L_y), contacts and the wall / fixed masks."""

    position: np.ndarray
    diameter: np.ndarray
    box: np.ndarray
    tiles: int
    tile_length: float
    contacts: Contacts
    wall: np.ndarray
    fixed: np.ndarray

    @property
    def n(self) -> int:
        return len(self.diameter)

    @property
    def free(self) -> np.ndarray:
        return ~(self.wall | self.fixed)


def tile_channel(packing: Packing, tiles: int) -> Channel:
    """The channel of ``tiles`` copies of ``packing`` along x (tiles >= 2)."""
    if isinstance(tiles, bool) or not isinstance(tiles, (int, np.integer)) or tiles < 2:
        raise JnsError(f"tiles must be an integer >= 2, got {tiles!r}")
    length = float(packing.box[0])
    shifts = np.repeat(np.arange(tiles) * length, packing.n)
    position = np.tile(packing.position, (tiles, 1))
    position[:, 0] += shifts
    diameter = np.tile(packing.diameter, tiles)
    box = np.array([tiles * length, packing.box[1]])
    contacts = find_contacts(position, diameter, box, periodic=(False, True))
    radius = 0.5 * diameter
    wall = position[:, 0] < radius
    fixed = position[:, 0] > box[0] - radius
    if (wall & fixed).any():
        raise JnsError("the channel is too short: a particle touches both ends")
    return Channel(position, diameter, box, int(tiles), length, contacts, wall, fixed)
