"""Figures of the paper, one module per figure family; they read cubes (and, for particle-level
pictures, the per-run files that carry particle data), never run a simulation."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from jns.io.outputs import atomic_output


def _widen_collapsed(ax) -> None:
    """A log axis whose limits are one value a few ulps apart (one data point: matplotlib only
    widens exactly equal limits) spread over a decade, else text beside its data lands 1e19
    pixels away; an empty one (a study of one polarization) given a decade, else it cannot be drawn."""
    for get, set_, scale in (
        (ax.get_xlim, ax.set_xlim, ax.get_xscale),
        (ax.get_ylim, ax.set_ylim, ax.get_yscale),
    ):
        low, high = sorted(get())
        if scale() != "log":
            continue
        if not low > 0:
            set_(1, 10)
        elif high <= low * (1 + 1e-9):
            set_(low / 10**0.5, high * 10**0.5)


DPI = 150


def save(figure, paths) -> None:
    """Write ``figure`` to every path (format from the suffix), atomically, then close it.

    The layout and the tight bounding box are computed once, in one draw at the PNG's
    resolution; each file then costs one draw (``bbox_inches="tight"`` and the constrained
    layout would each redo the layout in every save)."""
    for ax in figure.axes:
        ax.tick_params(which="minor", labelsize=6)  # log axes spanning under a decade label minor ticks
        _widen_collapsed(ax)
    figure.set_dpi(DPI)
    figure.canvas.draw()
    figure.set_layout_engine("none")
    bounds = figure.get_tightbbox(figure.canvas.get_renderer()).padded(plt.rcParams["savefig.pad_inches"])
    for path in map(Path, paths):
        with atomic_output(path) as tmp:
            figure.savefig(
                tmp,
                format=path.suffix.lstrip("."),
                dpi=DPI,
                bbox_inches=bounds,
                metadata={"CreationDate": None} if path.suffix == ".pdf" else None,
            )
    plt.close(figure)


def outputs(output, name: str | None = None) -> list:
    """The PNG and PDF paths of figure ``name`` among a Snakemake rule's outputs
    (``{name}_png``, ``{name}_pdf``; ``png``, ``pdf`` for a rule's only figure)."""
    prefix = f"{name}_" if name else ""
    return [output[f"{prefix}png"], output[f"{prefix}pdf"]]


__all__ = ["outputs", "plt", "save"]
