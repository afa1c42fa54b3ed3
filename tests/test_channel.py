"""Channels: the periodic packing's contacts, less those across the two ends; long packings cut."""

import numpy as np
import pytest

from jns.errors import JnsError
from jns.waves.channel import first_tiles, plan_for_length, tile_channel
from jns.waves.quality import bragg_index, near_bragg


def test_tiling_keeps_every_contact_but_those_across_the_ends(packings):
    packing = packings[(0.02, 1)]
    tile = packing.contacts()
    across = tile.shift[:, 0] != 0  # contacts through the tile's x boundary
    crossing = np.count_nonzero(across)
    assert crossing > 0
    for tiles in (2, 3):
        channel = tile_channel(packing, tiles)
        assert channel.n == tiles * packing.n
        assert len(channel.contacts) == tiles * len(tile) - crossing
        assert np.all(channel.contacts.shift[:, 0] == 0)
        # inner contacts in every tile, boundary contacts between neighbouring tiles only
        expected = np.concatenate([tile.overlap[~across]] * tiles + [tile.overlap[across]] * (tiles - 1))
        np.testing.assert_allclose(np.sort(channel.contacts.overlap), np.sort(expected), atol=1e-12)


def test_wall_and_fixed_particles_overlap_the_ends(packings):
    channel = tile_channel(packings[(0.1, 2)], 4)
    x, r = channel.position[:, 0], 0.5 * channel.diameter
    np.testing.assert_array_equal(channel.wall, x < r)
    np.testing.assert_array_equal(channel.fixed, x > channel.box[0] - r)
    assert channel.wall.sum() > 5 and channel.fixed.sum() > 5
    assert channel.free.sum() == channel.n - channel.wall.sum() - channel.fixed.sum()


def test_the_first_tiles_of_a_longer_channel_are_the_shorter_channel(packings):
    """A sweep cuts its channels from the longest: exactly tile_channel's, array for array."""
    packing = packings[(0.02, 1)]
    longest = tile_channel(packing, 9)
    for tiles in (1, 2, 5, 9):
        built, cut = tile_channel(packing, tiles), first_tiles(longest, tiles)
        assert (cut.tiles, cut.tile_length) == (built.tiles, built.tile_length)
        for name in ("position", "diameter", "box", "wall", "fixed"):
            assert np.array_equal(getattr(cut, name), getattr(built, name)), name
        for name in ("i", "j", "shift", "separation", "distance", "overlap"):
            assert np.array_equal(getattr(cut.contacts, name), getattr(built.contacts, name)), name
    with pytest.raises(JnsError, match="cannot take 10 tiles"):
        first_tiles(longest, 10)


@pytest.mark.parametrize("tiles", [0, 2.5, True])
def test_fewer_than_one_tile_is_refused(packings, tiles):
    with pytest.raises(JnsError, match="tiles must be an integer >= 1"):
        tile_channel(packings[(0.1, 1)], tiles)


def test_a_long_packing_is_cut_to_length_not_tiled(long_packing):
    length = 0.6 * long_packing.box[0]
    assert plan_for_length(long_packing, length) == (1, length)
    channel = tile_channel(long_packing, *plan_for_length(long_packing, length))
    kept = long_packing.position[:, 0] < length
    assert channel.tiles == 1 and channel.n == kept.sum() and channel.box[0] == length
    # the periodic packing's contacts among the kept particles, less those through x = 0 and x = L_x
    contacts = long_packing.contacts()
    inside = kept[contacts.i] & kept[contacts.j] & (contacts.shift[:, 0] == 0)
    assert len(channel.contacts) == inside.sum()
    np.testing.assert_allclose(
        np.sort(channel.contacts.overlap), np.sort(contacts.overlap[inside]), atol=1e-12
    )
    x, r = channel.position[:, 0], 0.5 * channel.diameter
    np.testing.assert_array_equal(channel.fixed, x > length - r)
    assert channel.fixed.any() and channel.wall.any()
    # no period along the channel: no Bragg condition, whatever k
    assert np.isnan(bragg_index(0.5, channel.tile_length, channel.tiles)) and not near_bragg(np.nan)


def test_channels_longer_than_the_packing_are_whole_tiles(packings, long_packing):
    square = packings[(0.1, 1)]
    side = square.box[0]
    assert plan_for_length(square, 5.5 * side) == (6, None)
    assert plan_for_length(square, 1.5 * side) == (2, None)
    assert plan_for_length(square, 10 * side, min_tiles=12) == (12, None)
    assert plan_for_length(long_packing, 1.2 * long_packing.box[0]) == (2, None)
    with pytest.raises(JnsError, match="cannot be cut"):
        tile_channel(long_packing, 1, 1.2 * long_packing.box[0])


@pytest.mark.parametrize("tiles", [1, 2, 5])
def test_tiled_contacts_are_exactly_those_of_a_search_over_the_channel(packings, tiles):
    """The channel's contacts come from the packing's own pairs repeated tile by tile; they are
    the contacts a k-d tree search over the whole channel finds, in order (the pairs bit for
    bit, their geometry to the round-off of the far tiles' positions), also for small random
    boxes where a disk touches several images of another; every inner tile's the same."""
    from jns.contacts import find_contacts
    from jns.packings.physics import Packing

    rng = np.random.default_rng(tiles)
    small = []
    for n, side_x, side_y in ((30, 6.0, 6.0), (12, 3.1, 4.3), (4, 2.2, 2.9)):
        box = np.array([side_x, side_y])
        small.append(Packing(rng.uniform(0, 1, (n, 2)) * box, rng.choice([1.0, 1.4], n), box))
    for packing in [packings[(0.02, 1)], packings[(0.1, 2)], *small]:
        channel = tile_channel(packing, tiles)
        searched = find_contacts(channel.position, channel.diameter, channel.box, periodic=(False, True))
        assert len(searched) > 0
        assert_the_searched_contacts_tile_by_tile(channel, searched)


def assert_the_searched_contacts_tile_by_tile(channel, searched):
    """The pairs of ``searched`` bit for bit, their geometry to round-off, and the geometry of
    tiles 1 and 3 (inner tiles of five) the same to the bit: the tile's own."""
    contacts = channel.contacts
    for field in ("i", "j", "shift"):
        np.testing.assert_array_equal(getattr(contacts, field), getattr(searched, field))
    for field in ("separation", "distance", "overlap"):
        np.testing.assert_allclose(getattr(contacts, field), getattr(searched, field), rtol=0, atol=1e-12)
    if channel.tiles == 5:
        tile = contacts.i // (channel.n // 5)
        for field in ("separation", "distance", "overlap"):
            np.testing.assert_array_equal(
                getattr(contacts, field)[tile == 1], getattr(contacts, field)[tile == 3]
            )


@pytest.mark.parametrize("tiles", [1, 2, 5])
def test_tiled_contacts_of_spheres_are_exactly_those_of_a_search_over_the_channel(tiles):
    """3D: a channel periodic along y and z, its contacts from the packing's pairs repeated
    tile by tile, are those of a search over the channel (images in both transverse
    directions; in the smallest box, sides below the largest diameter, a sphere touches its own
    images and two images of another), in order (as in 2D); its first tiles are the shorter
    channel."""
    from conftest import cubic_crystal

    from jns.contacts import find_contacts
    from jns.packings.physics import Packing

    rng = np.random.default_rng(tiles)
    small = []
    for n, sides in ((60, (4.0, 4.0, 4.0)), (12, (2.3, 3.1, 2.2)), (4, (2.2, 1.3, 1.2))):
        box = np.array(sides)
        small.append(Packing(rng.uniform(0, 1, (n, 3)) * box, rng.choice([1.0, 1.4], n), box))
    crystal = cubic_crystal(cells=3, dim=3, diameter=1.5)  # nearest and next-nearest neighbours
    for packing in [crystal, *small]:
        channel = tile_channel(packing, tiles)
        assert channel.dim == 3 and channel.space.periodic == (False, True, True)
        np.testing.assert_array_equal(channel.box, [tiles * packing.box[0], *packing.box[1:]])
        searched = find_contacts(channel.position, channel.diameter, channel.space)
        assert len(searched) > 0 and np.any(searched.shift[:, 2] != 0)
        assert_the_searched_contacts_tile_by_tile(channel, searched)
        x, r = channel.position[:, 0], 0.5 * channel.diameter
        np.testing.assert_array_equal(channel.wall, x < r)
        shorter = first_tiles(tile_channel(packing, tiles + 2), tiles)
        for field in ("i", "j", "shift"):
            np.testing.assert_array_equal(getattr(shorter.contacts, field), getattr(channel.contacts, field))
    # every sphere of the crystal's channel but those at the two ends has its 18 neighbours
    channel = tile_channel(crystal, tiles)
    inner = (channel.position[:, 0] > 1) & (channel.position[:, 0] < channel.box[0] - 1)
    assert np.all(channel.contacts.degree(channel.n)[inner] == 18)
