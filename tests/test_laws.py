"""The physical laws of jns.laws, each against its formula at a point and its limit."""

import numpy as np
import pytest

from jns.laws import box_for, number_density, omega_c, particle_measure, wave_modulus


def test_omega_c_is_the_square_root_of_the_pressure():
    assert omega_c(np.array([0.01, 0.04])) == pytest.approx([0.1, 0.2])


def test_the_moduli_are_the_paper_laws_and_vanish_or_stay_finite_at_jamming():
    assert wave_modulus("shear", 0.04, 0.7, 1.5, 0.3) == pytest.approx(0.7 * 0.2)
    assert wave_modulus("compression", 0.04, 0.7, 1.5, 0.3) == pytest.approx(0.3 + 1.5 * 0.2)
    # at P_hat -> 0 the shear modulus vanishes, the bulk one keeps B_0
    assert wave_modulus("shear", 0.0, 0.7, 1.5, 0.3) == 0.0
    assert wave_modulus("compression", 0.0, 0.7, 1.5, 0.3) == 0.3


def test_the_measure_of_disks_and_spheres():
    assert particle_measure([1.0, 2.0], 2) == pytest.approx(np.pi / 4 * 5)
    assert particle_measure([1.0, 2.0], 3) == pytest.approx(np.pi / 6 * 9)
    with pytest.raises(ValueError, match="dim must be 2 or 3"):
        particle_measure([1.0], 4)


def test_the_box_holds_its_disks_at_phi_and_the_density_is_phi_over_the_mean_measure():
    box = box_for(10.0, 0.8, 4.0)
    assert box[0] == pytest.approx(4 * box[1]) and box.prod() == pytest.approx(10.0 / 0.8)
    # N particles of mean measure a in that box: N / V = phi / a
    assert number_density(0.8, 10.0 / 7) == pytest.approx(7 / box.prod())


def test_the_3d_box_is_long_along_x_with_a_square_cross_section_and_holds_its_spheres_at_phi():
    box = box_for(10.0, 0.64, 4.0, dim=3)
    assert box[0] == pytest.approx(4 * box[1]) and box[1] == box[2]
    assert box.prod() == pytest.approx(10.0 / 0.64)
    with pytest.raises(ValueError, match="dim must be 2 or 3"):
        box_for(10.0, 0.64, 1.0, dim=4)
