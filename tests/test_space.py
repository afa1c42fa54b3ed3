"""The space: box sides, periodic axes, image shifts and the degree-of-freedom layout."""

import numpy as np
import pytest

from jns import space
from jns.errors import JnsError


@pytest.mark.parametrize("dim", [2, 3])
def test_image_shifts_are_one_of_each_opposite_pair_and_zero(dim):
    box = np.arange(2.0, 2.0 + dim)
    shifts = space.periodic(box).image_shifts(reach=2.5)  # 2 images along the side 2, 1 along 3 and 4
    per_axis = [2 * int(np.ceil(2.5 / side)) + 1 for side in box]
    assert len(shifts) == (np.prod(per_axis) + 1) // 2
    images = {tuple(np.rint(s / box).astype(int)) for s in shifts}
    assert (0,) * dim in images and len(images) == len(shifts)
    assert all(tuple(-a for a in image) not in images for image in images if any(image))


def test_a_channel_has_no_images_along_its_axis():
    shifts = space.channel(np.array([10.0, 3.0, 4.0]), axis=0).image_shifts(reach=1.4)
    assert len(shifts) == 5 and all(s[0] == 0 for s in shifts)
    assert space.channel(np.array([10.0, 3.0])).periodic == (False, True)


def test_degrees_of_freedom_are_laid_out_particle_by_particle():
    three = space.periodic(np.ones(3))
    assert three.dim == 3 and three.volume == 1.0
    assert [three.dof(i, a) for i in range(2) for a in range(3)] == list(range(6))
    np.testing.assert_array_equal(space.dof(np.array([0, 1, 2]), 1, 2), [1, 3, 5])


def test_norm_is_the_euclidean_length_in_any_dimension():
    v = np.array([[3.0, 4.0], [-5.0, 12.0]])
    np.testing.assert_array_equal(space.norm(v), np.hypot(v[:, 0], v[:, 1]))  # bit for bit in 2D
    np.testing.assert_allclose(space.norm(np.array([[1.0, 2.0, 2.0], [0.0, 0.0, -3.0]])), [3.0, 3.0])


@pytest.mark.parametrize(
    "box, periodic, message",
    [
        (np.ones(4), (True,) * 4, "2 or 3 box sides"),
        (np.ones(1), (True,), "2 or 3 box sides"),
        (np.ones(3), (True, True), "one periodicity per side"),
    ],
)
def test_a_space_of_another_dimension_is_refused(box, periodic, message):
    with pytest.raises(JnsError, match=message):
        space.Space(box, periodic)


def test_as_space_passes_a_space_and_refuses_a_second_periodicity():
    channel = space.channel(np.array([10.0, 3.0]))
    assert space.as_space(channel) is channel
    assert space.as_space(np.array([2.0, 2.0])).periodic == (True, True)
    with pytest.raises(JnsError, match="given with periodic"):
        space.as_space(channel, (True, True))


def test_the_polarizations_are_the_axes_a_wave_along_x_moves():
    assert space.POLARIZATIONS == {"compression": 0, "shear": 1}
    space.check_polarization("shear")
    with pytest.raises(JnsError, match="unknown polarization 'bend': choose compression or shear"):
        space.check_polarization("bend")


@pytest.mark.parametrize("dim", [2, 3])
def test_a_polarization_is_a_name_or_an_axis_of_the_space(dim):
    """compression and shear name axes 0 and 1 in either dimension; an axis stands for itself
    (in 3D, 2 is the second shear polarization); anything else is refused in one line."""
    assert [space.polarization_axis(p, dim) for p in ("compression", "shear", *range(dim))] == [
        0,
        1,
        *range(dim),
    ]
    for wrong in (dim, -1, True, 1.0):
        with pytest.raises(JnsError, match=f"a polarization is compression, shear or an axis 0 to {dim - 1}"):
            space.polarization_axis(wrong, dim)
    with pytest.raises(JnsError, match="unknown polarization 'bend'"):
        space.polarization_axis("bend", dim)
