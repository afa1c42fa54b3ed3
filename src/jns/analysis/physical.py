"""Physical units: the crossover frequency f_c of the paper's Discussion, and simulated
attenuation converted to a sediment's frequency and attenuation.

Dimensionless pressure from the overburden at depth h: sigma_0 = delta_rho g h, and
P_hat = (C (1 - nu^2) sigma_0 / E)^(2/3), so omega_c = P_hat^(1/2) = (C (1 - nu^2) sigma_0 / E)^(1/3).
The time unit is omega_0 = sqrt(kappa / m) = c / d (kappa = m c^2 / d^2 from the measured wave
speed), so f_c = omega_c c / (2 pi d).

The prefactor C: the paper prints C = 3/4 (its Eq. for f_c, 2.03 kHz for its sand); equating
its own stated Hertz force (4/3) E* R^(1/2) delta^(3/2), E* = E / (2 (1 - nu^2)), R = d/2, with
sigma_0 d^2 gives C = 3 / sqrt(2) instead (f_c larger by (4 / sqrt(2))^(1/3) = 1.41).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from jns.errors import JnsError
from jns.laws import omega_c

PREFACTORS = {"paper": 0.75, "hertz": 3 / math.sqrt(2)}
GRAVITY = 9.81  # m/s^2
DB_PER_NEPER = 20 / math.log(10)  # dB of an amplitude ratio e: alpha in dB/m = 8.686 alpha in Np/m


@dataclass(frozen=True)
class Sediment:
    """A water-saturated granular sediment (SI units); defaults: the paper's silica sand."""

    diameter: float = 200e-6  # m
    wave_speed: float = 1700.0  # m/s
    young_modulus: float = 70e9  # Pa
    poisson_ratio: float = 0.17
    buoyant_density: float = 1650.0  # kg/m^3, rho_grain - rho_water
    depth: float = 0.02  # m

    def check(self) -> None:
        for name in ("diameter", "wave_speed", "young_modulus", "buoyant_density", "depth"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise JnsError(f"{name.replace('_', ' ')} must be > 0, got {value}")
        if not (-1 < self.poisson_ratio < 0.5):
            raise JnsError(f"Poisson ratio must be in (-1, 0.5), got {self.poisson_ratio}")


def sediment_p_hat(sediment: Sediment, prefactor: str = "paper") -> float:
    """P_hat = (C (1 - nu^2) delta_rho g h / E)^(2/3)."""
    sediment.check()
    if prefactor not in PREFACTORS:
        raise JnsError(f"unknown prefactor {prefactor!r}: choose paper or hertz")
    stress = sediment.buoyant_density * GRAVITY * sediment.depth
    return (PREFACTORS[prefactor] * (1 - sediment.poisson_ratio**2) * stress / sediment.young_modulus) ** (
        2 / 3
    )


def frequency_unit(sediment: Sediment) -> float:
    """omega_0 / (2 pi) = c / (2 pi d) in Hz: the frequency of omega_hat = 1."""
    return sediment.wave_speed / (2 * math.pi * sediment.diameter)


def crossover_frequency(sediment: Sediment, prefactor: str = "paper") -> float:
    """f_c = P_hat^(1/2) c / (2 pi d) in Hz."""
    return float(omega_c(sediment_p_hat(sediment, prefactor))) * frequency_unit(sediment)


def to_physical(omega_over_omega_c, alpha_hat, sediment: Sediment, prefactor: str = "paper"):
    """(f in Hz, alpha in 1/m) of simulated points, placed by omega_hat / omega_c on the
    sediment's f_c (the simulated pressures are far above the sediment's P_hat; the paper's
    crossover scaling bridges them) and alpha = alpha_hat / d (Np/m: alpha_hat is the decay rate
    of the amplitude)."""
    return omega_over_omega_c * crossover_frequency(sediment, prefactor), alpha_hat / sediment.diameter
