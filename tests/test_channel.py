"""Tiled channels: the periodic packing's contacts, less those across the two ends."""

import numpy as np
import pytest

from jns.channel import tile_channel
from jns.errors import JnsError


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


@pytest.mark.parametrize("tiles", [1, 0, 2.5, True])
def test_fewer_than_two_tiles_is_refused(packings, tiles):
    with pytest.raises(JnsError, match="tiles must be an integer >= 2"):
        tile_channel(packings[(0.1, 1)], tiles)
