"""Contour-integral modes (block Sakurai-Sugiura Rayleigh-Ritz, sliced); see :mod:`jns.modes.qep`.

By job: :mod:`~jns.modes.contour.filters`, the contours and their filter;
:mod:`~jns.modes.contour.slicing`, the window's slices; :mod:`~jns.modes.contour.checks`, the
inertia counts and the memory and plan refusals; :mod:`~jns.modes.contour.projection`, one slice's
filtered subspace and Rayleigh-Ritz; :mod:`~jns.modes.contour.window`, the driver
(:func:`contour_modes`).
"""

from jns.modes.contour.checks import MEMORY_FRACTION, ContourIncomplete, memory_limit, stiffness_count
from jns.modes.contour.slicing import default_slice_edges
from jns.modes.contour.window import WINDOW_SHARE, contour_modes

__all__ = [
    "MEMORY_FRACTION",
    "WINDOW_SHARE",
    "ContourIncomplete",
    "contour_modes",
    "default_slice_edges",
    "memory_limit",
    "stiffness_count",
]
