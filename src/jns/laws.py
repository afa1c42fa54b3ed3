"""The physical laws jns uses, one function each (pure; units d = m = kappa = 1)."""

from __future__ import annotations

import numpy as np


def omega_c(p_hat):
    """The paper's crossover frequency omega_c = P_hat^(1/2)."""
    return np.sqrt(p_hat)


def wave_modulus(polarization: str, p_hat, g0: float, b1_plus_g0: float, b0: float):
    """The paper's moduli c^2 phi F (Fig. 5): G_0 P_hat^(1/2) for shear, B_0 + (B_1 + G_0)
    P_hat^(1/2) for compression."""
    root = np.sqrt(p_hat)
    return g0 * root if polarization == "shear" else b0 + b1_plus_g0 * root


def particle_measure(diameter, dim: int) -> float:
    """The total area of disks (dim 2, pi D^2 / 4 each) or volume of spheres (dim 3, pi D^3 / 6
    each) of diameters ``diameter``."""
    diameter = np.asarray(diameter)
    if dim == 2:
        return float(np.pi / 4 * np.sum(diameter**2))
    if dim == 3:
        return float(np.pi / 6 * np.sum(diameter**3))
    raise ValueError(f"dim must be 2 or 3, got {dim!r}")


def box_for(measure: float, phi: float, aspect: float, dim: int = 2) -> np.ndarray:
    """The periodic box holding particles of total area (volume) ``measure`` at packing fraction
    ``phi``, L_x = ``aspect`` L_y: (L_x, L_y) with L_x L_y = measure / phi (dim 2), or
    (L_x, L_y, L_y), a square cross-section, with L_x L_y^2 = measure / phi (dim 3)."""
    if dim == 2:
        side_y = float(np.sqrt(measure / (phi * aspect)))
        return np.array([aspect * side_y, side_y])
    if dim == 3:
        side_y = float(np.cbrt(measure / (phi * aspect)))
        return np.array([aspect * side_y, side_y, side_y])
    raise ValueError(f"dim must be 2 or 3, got {dim!r}")


def number_density(phi: float, mean_measure: float) -> float:
    """Particles per unit area (volume), N / V = phi / (mean particle area or volume)."""
    return phi / mean_measure
