"""Physical units: the crossover frequency of the paper's Discussion."""

import math

import pytest

from jns.analysis.physical import Sediment, crossover_frequency, sediment_p_hat, to_physical
from jns.errors import JnsError


def test_paper_sand_gives_about_2_kHz():
    # the paper's printed formula and parameters; it quotes f_c of about 2.03 kHz
    assert crossover_frequency(Sediment()) == pytest.approx(2030, rel=0.005)


def test_hertz_prefactor_solves_the_stated_hertz_law():
    sand = Sediment()
    stress = sand.buoyant_density * 9.81 * sand.depth
    e_star = sand.young_modulus / (2 * (1 - sand.poisson_ratio**2))
    # (4/3) E* (d/2)^(1/2) delta^(3/2) = sigma_0 d^2, solved for delta
    delta = (stress * sand.diameter**2 / (4 / 3 * e_star * math.sqrt(sand.diameter / 2))) ** (2 / 3)
    assert sediment_p_hat(sand, "hertz") == pytest.approx(delta / sand.diameter, rel=1e-12)


def test_scalings_with_depth_and_grain_size():
    sand = Sediment()
    deeper = Sediment(depth=8 * sand.depth)
    assert crossover_frequency(deeper) == pytest.approx(2 * crossover_frequency(sand), rel=1e-12)
    finer = Sediment(diameter=sand.diameter / 2)
    assert crossover_frequency(finer) == pytest.approx(2 * crossover_frequency(sand), rel=1e-12)
    frequency, alpha = to_physical(1.0, 0.01, sand)
    assert frequency == pytest.approx(crossover_frequency(sand)) and alpha == pytest.approx(
        0.01 / sand.diameter
    )


@pytest.mark.parametrize("field, value", [("depth", 0.0), ("diameter", -1e-4), ("poisson_ratio", 0.5)])
def test_non_physical_sediment_is_refused(field, value):
    with pytest.raises(JnsError):
        crossover_frequency(Sediment(**{field: value}))
