"""The physical laws of jns.laws, each against its formula at a point and its limit."""

import numpy as np
import pytest

from jns.laws import omega_c, wave_modulus


def test_omega_c_is_the_square_root_of_the_pressure():
    assert omega_c(np.array([0.01, 0.04])) == pytest.approx([0.1, 0.2])


def test_the_moduli_are_the_paper_laws_and_vanish_or_stay_finite_at_jamming():
    assert wave_modulus("shear", 0.04, 0.7, 1.5, 0.3) == pytest.approx(0.7 * 0.2)
    assert wave_modulus("compression", 0.04, 0.7, 1.5, 0.3) == pytest.approx(0.3 + 1.5 * 0.2)
    # at P_hat -> 0 the shear modulus vanishes, the bulk one keeps B_0
    assert wave_modulus("shear", 0.0, 0.7, 1.5, 0.3) == 0.0
    assert wave_modulus("compression", 0.0, 0.7, 1.5, 0.3) == 0.3
