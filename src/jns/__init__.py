"""jns: acoustic attenuation in damped, jammed packings of disks (2D, the paper's) and spheres (3D).

Units throughout: small-particle diameter d = particle mass m = contact stiffness kappa = 1.
"""

__version__ = "0.1.0"
