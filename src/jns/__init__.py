"""jns: acoustic attenuation in damped, jammed 2D disk packings.

Units throughout: small-disk diameter d = particle mass m = contact stiffness kappa = 1.
"""

__version__ = "0.1.0"
