"""Channels for wave propagation: a periodic packing tiled along x, periodic across it.

A channel lives in :func:`jns.space.channel`: periodic along every axis but x (y in 2D, y and
z in 3D), the dimension its packing's. Tiling a packing T times along x keeps every contact
inside and between tiles; the contacts that would wrap across the channel's two ends (x = 0
and x = T L_x) are dropped, since the channel is not periodic in x. Particles whose disk or
sphere overlaps x = 0 (centre within its radius of the end) form the driven wall; those
overlapping the far end are held fixed.

A packing in a long periodic box (``jns packing --aspect``) longer than the channel needs is
not tiled but cut: one copy, the particles with x < length. Such a channel has no period along
x, so no Bragg reflection of a tiling (:func:`plan_for_length` chooses between the two).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from jns import space
from jns.contacts import Contacts, candidate_pairs, find_contacts, touching
from jns.errors import JnsError
from jns.packings.physics import Packing


@dataclass
class Channel:
    """Positions (N, dim), diameters, box (T L_x, L_y[, L_z]), contacts and the wall / fixed masks."""

    position: np.ndarray
    diameter: np.ndarray
    box: np.ndarray
    tiles: int
    tile_length: float
    contacts: Contacts
    wall: np.ndarray
    fixed: np.ndarray
    # assembled contact matrices by model (jns.waves.frequency.contact_matrices): a sweep's
    # drives on one channel assemble them once
    matrices: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    @property
    def n(self) -> int:
        return len(self.diameter)

    @property
    def dim(self) -> int:
        return len(self.box)

    @property
    def space(self) -> space.Space:
        """Periodic along every axis but x (:func:`jns.space.channel`)."""
        return space.channel(self.box)

    @property
    def free(self) -> np.ndarray:
        return ~(self.wall | self.fixed)


def tile_channel(packing: Packing, tiles: int, length: float | None = None) -> Channel:
    """The channel of ``tiles`` copies of ``packing`` along x (tiles >= 1), cut at x = ``length``
    when given (0 < length <= tiles L_x)."""
    if isinstance(tiles, bool) or not isinstance(tiles, (int, np.integer)) or tiles < 1:
        raise JnsError(f"tiles must be an integer >= 1, got {tiles!r}")
    tile_length = float(packing.box[0])
    length = tiles * tile_length if length is None else float(length)
    if not 0 < length <= tiles * tile_length:
        raise JnsError(
            f"a channel of {tiles} tiles of length {tile_length:.4g} cannot be cut at x = {length:.4g}"
        )
    shifts = np.repeat(np.arange(tiles) * tile_length, packing.n)
    position = np.tile(packing.position, (tiles, 1))
    position[:, 0] += shifts
    diameter = np.tile(packing.diameter, tiles)
    inside = position[:, 0] < length
    position, diameter = position[inside], diameter[inside]
    box = np.array([length, *packing.box[1:]])
    if inside.all():
        contacts = touching(position, diameter, *tiled_pairs(packing, tiles))
    else:
        contacts = find_contacts(position, diameter, space.channel(box))
    return _with_ends(position, diameter, box, int(tiles), tile_length, contacts)


def tiled_pairs(packing: Packing, tiles: int) -> tuple[np.ndarray, ...]:
    """The candidate pairs of the channel of ``tiles`` whole copies of ``packing`` in the form of
    :func:`jns.contacts.candidate_pairs` in :func:`jns.space.channel` (transverse image shifts
    lexicographically >= 0, i < j without a shift), from the packing's own pairs repeated tile
    by tile: no search over the channel. The reach has a margin over the channel's (the
    largest diameter), so the contacts :func:`jns.contacts.touching` keeps are those of a
    search. Last, each pair's separation: its pair's in the packing, the same in every tile
    (from the channel's positions, far tiles would differ in the last bits: x + t L_x)."""
    n, side = packing.n, packing.box
    reach = float(packing.diameter.max()) * (1 + 1e-9)
    i, j, shift = candidate_pairs(packing.position, space.periodic(packing.box), reach)
    image = np.rint(shift / side).astype(np.int64)  # whole box sides along each axis
    across, transverse = image[:, 0], image[:, 1:]
    tile = np.arange(tiles)[:, None]
    other = tile + across  # the tile of j's image
    inside = (other >= 0) & (other < tiles)
    first, second = (i + n * tile)[inside], (j + n * other)[inside]
    transverse = np.broadcast_to(transverse, (*inside.shape, transverse.shape[1]))[inside]
    own = packing.position[j] + shift - packing.position[i]
    separation = np.broadcast_to(own, (*inside.shape, own.shape[1]))[inside]
    # the first nonzero transverse image (0 if none) decides the pair's orientation
    leading = np.take_along_axis(transverse, np.argmax(transverse != 0, axis=1)[:, None], axis=1)[:, 0]
    # x_i - s near x_j: the pair (j, i) with shift -s
    swap = (leading < 0) | ((leading == 0) & (first > second))
    first, second = np.where(swap, second, first), np.where(swap, first, second)
    transverse = np.where(swap[:, None], -transverse, transverse)
    shifts = np.concatenate([np.zeros((len(first), 1)), transverse * side[1:]], axis=1)
    return first, second, shifts, np.where(swap[:, None], -separation, separation)


def first_tiles(channel: Channel, tiles: int) -> Channel:
    """The channel of the first ``tiles`` tiles of a tiled (uncut) ``channel``: the same as
    :func:`tile_channel` of its packing with ``tiles`` (the same particles in the same order,
    and the contacts that have both ends among them, already sorted), without a contact search."""
    if not 1 <= tiles <= channel.tiles or channel.tiles * channel.tile_length != channel.box[0]:
        raise JnsError(
            f"cannot take {tiles} tiles of a channel of {channel.tiles} tiles of length {channel.box[0]:.4g}"
        )
    n = channel.n // channel.tiles * tiles
    head = np.searchsorted(channel.contacts.i, n)  # sorted by i: the first particles' contacts lead
    contacts = channel.contacts.subset(np.flatnonzero(channel.contacts.j[:head] < n))
    box = np.array([tiles * channel.tile_length, *channel.box[1:]])
    return _with_ends(
        channel.position[:n], channel.diameter[:n], box, int(tiles), channel.tile_length, contacts
    )


def _with_ends(position, diameter, box, tiles, tile_length, contacts) -> Channel:
    """The channel with its driven wall (particles overlapping x = 0) and fixed end (overlapping x = L)."""
    radius = 0.5 * diameter
    wall = position[:, 0] < radius
    fixed = position[:, 0] > box[0] - radius
    if (wall & fixed).any():
        raise JnsError("the channel is too short: a particle touches both ends")
    return Channel(position, diameter, box, tiles, tile_length, contacts, wall, fixed)


def packing_period(packing: Packing) -> float:
    """The length along x after which ``packing`` repeats: its recorded ``x_period`` (an imported
    packing made of copies of one block along x: jns.packings.sources.x_period), else its box
    length."""
    return float(packing.attrs.get("x_period", packing.box[0]))


def plan_for_length(packing: Packing, length: float, min_tiles: int = 2) -> tuple[int, float | None]:
    """The :func:`tile_channel` arguments (tiles, length) of a channel at least ``length`` long:
    one copy of ``packing`` cut at ``length`` when it is long enough (a long packing), else
    whole tiles, at least ``min_tiles`` of them (length None)."""
    tiles = math.ceil(length / float(packing.box[0]))
    return (1, float(length)) if tiles <= 1 else (max(min_tiles, tiles), None)
