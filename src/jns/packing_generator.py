"""Jammed packings made in LAMMPS: FIRE minimisation with a secant search on the box size.

Protocol (one seed gives one packing, bit for bit):

1. N/2 small and N/2 large disks at uniformly random positions in a square box whose
   packing fraction is the guess phi = 0.84 + 0.86 P_target.
2. FIRE energy minimisation (``min_modify norm max``) at fixed box.
3. P_hat is measured over the non-rattler particles; the box is rescaled affinely and
   minimised again, the packing fraction chosen by a secant step on P_hat(phi), until
   |P_hat - P_target| is within ``search_tolerance``.
4. Rattlers are deleted, the rest relaxed to ``max |F| <= force_tolerance``, and steps 3-4
   repeat until the packing has no rattler and hits the target.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from jns.contacts import find_contacts
from jns.errors import JnsError
from jns.lammps_session import new_lammps, template
from jns.packing import (
    LARGE_DIAMETER,
    SMALL_DIAMETER,
    Packing,
    bidisperse_diameters,
    disk_area,
    net_forces,
    packing_fraction,
    pressure_hat,
    rattler_mask,
    rms_overlap,
    wrap_positions,
)

FIRE_DT = 0.05
FIRE_TMAX = 10.0
MAX_FIRE_STEPS = 20_000_000  # in all, over the whole search
RELAX_CHUNK = 5_000
MAX_SEARCH_STEPS = 60
PHI_SLOPE_GUESS = 0.86  # d phi / d P_hat, only a starting guess for the secant


def phi_guess(p_hat: float) -> float:
    return 0.84 + PHI_SLOPE_GUESS * p_hat


# request limits: FIRE on more disks takes days (jns.plan: 2e-4 n^1.5 s); below P_HAT_MIN the
# secant search on P_hat(phi) stalls (phi steps near float resolution); a box narrower than
# MIN_WIDTH large disks lets disks touch their own periodic images
MAX_DISKS = 10**6
P_HAT_MIN = 1e-5
MIN_WIDTH = 2 * LARGE_DIAMETER


def validate_request(n: int, p_hat: float, aspect: float = 1.0) -> None:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 10 or n % 2 or n > MAX_DISKS:
        raise JnsError(f"N must be an even integer from 10 to {MAX_DISKS:.0e}, got {n!r}")
    if not (P_HAT_MIN <= p_hat <= 0.5):
        raise JnsError(f"P_hat must lie in [{P_HAT_MIN:g}, 0.5], got {p_hat!r}")
    if not (np.isfinite(aspect) and aspect >= 1.0):
        raise JnsError(f"the aspect ratio L_x / L_y must be >= 1, got {aspect!r}")
    width = box_for(disk_area(bidisperse_diameters(n)), phi_guess(p_hat), aspect)[1]
    if width < MIN_WIDTH:
        raise JnsError(f"aspect {aspect!r} makes a box {width:.3g} d wide for {n} disks: it must be at least "
                       f"{MIN_WIDTH:g} d (aspect at most about {aspect * (width / MIN_WIDTH) ** 2:.3g})")


def box_for(total_area: float, phi: float, aspect: float) -> np.ndarray:
    """The periodic box (L_x, L_y), L_x = aspect L_y, holding ``total_area`` of disks at ``phi``."""
    side_y = float(np.sqrt(total_area / (phi * aspect)))
    return np.array([aspect * side_y, side_y])


class _Relaxer:
    """A LAMMPS system of disks that can be rescaled, relaxed and thinned."""

    def __init__(self, position: np.ndarray, diameter: np.ndarray, box: np.ndarray):
        self.lmp = new_lammps()
        self.diameter = diameter
        self.alive = np.ones(len(diameter), dtype=bool)
        self.box = box
        self.lmp.commands_string(
            template(
                "packing",
                side_x=repr(float(box[0])),
                side_y=repr(float(box[1])),
                cut_small=repr(SMALL_DIAMETER),
                cut_large=repr(LARGE_DIAMETER),
                cut_mixed=repr(0.5 * (SMALL_DIAMETER + LARGE_DIAMETER)),
                tmax=FIRE_TMAX,
                fire_dt=FIRE_DT,
            )
        )
        n = len(diameter)
        xyz = np.zeros((n, 3))
        xyz[:, :2] = position
        types = np.where(diameter == SMALL_DIAMETER, 1, 2)
        self.lmp.create_atoms(n, list(range(1, n + 1)), types.tolist(), xyz.ravel().tolist())
        self.fire_steps = 0

    def relax(self, force_tolerance: float, max_steps: int) -> bool:
        """FIRE for at most ``max_steps``; True when max |F| reached ``force_tolerance``."""
        before = self.lmp.get_thermo("step")
        self.lmp.command(f"minimize 0.0 {force_tolerance!r} {max_steps} {2 * max_steps}")
        steps = int(self.lmp.get_thermo("step") - before)
        self.fire_steps += steps
        if self.fire_steps >= MAX_FIRE_STEPS:
            raise RuntimeError(f"FIRE did not reach max|F| <= {force_tolerance:g} in {MAX_FIRE_STEPS} steps")
        return steps < max_steps

    def rescale(self, box: np.ndarray) -> None:
        self.lmp.command(f"change_box all x final 0 {float(box[0])!r} y final 0 {float(box[1])!r} remap units box")
        self.box = box

    def _per_atom(self, name: str) -> np.ndarray:
        """A per-atom (x, y) array of the living particles, in their original order."""
        nlocal = self.lmp.extract_global("nlocal")
        tags = self.lmp.numpy.extract_atom("id")[:nlocal]
        values = np.empty((len(self.diameter), 2))
        values[tags - 1] = self.lmp.numpy.extract_atom(name)[:nlocal, :2]
        return values[self.alive]

    def positions(self) -> np.ndarray:
        """Positions of the living particles, wrapped into the box."""
        return wrap_positions(self._per_atom("x"), self.box)

    def forces(self) -> np.ndarray:
        """LAMMPS forces on the living particles at the current positions."""
        self.lmp.command("run 0 post no")
        return self._per_atom("f")

    def delete(self, mask_of_alive: np.ndarray) -> None:
        """Delete the living particles selected by ``mask_of_alive``."""
        ids = np.flatnonzero(self.alive)[mask_of_alive] + 1
        self.lmp.command(f"group doomed id {' '.join(map(str, ids))}")
        self.lmp.command("delete_atoms group doomed compress no")
        self.lmp.command("group doomed delete")
        self.alive[ids - 1] = False

    def close(self) -> None:
        self.lmp.close()


def _next_phi(states: list[tuple[float, float]], target: float) -> float:
    """Next packing fraction from the two latest (phi, P_hat) states.

    Interpolates when they straddle the target, else extrapolates from the latest with their
    secant slope (or the guess slope when the secant is not sane). Older states are ignored on
    purpose: P_hat(phi) has hysteresis (rearrangements), so only recent states describe the path.
    """
    phi, p = states[-1]
    slope = 1.0 / PHI_SLOPE_GUESS
    if len(states) >= 2:
        phi_before, p_before = states[-2]
        secant = (p - p_before) / (phi - phi_before)
        if secant > 0 and (p_before - target) * (p - target) < 0:
            return phi + (target - p) / secant
        if 0.1 / PHI_SLOPE_GUESS < secant < 10.0 / PHI_SLOPE_GUESS:
            slope = secant
    return phi + float(np.clip((target - p) / slope, -0.05, 0.05))


def generate_packing(
    n: int,
    p_hat: float,
    seed: int,
    *,
    aspect: float = 1.0,
    search_tolerance: float = 0.0025,
    force_tolerance: float = 1e-12,
    log: Callable[[str], None] | None = None,
) -> Packing:
    """A jammed, force-balanced, rattler-free bidisperse packing with P_hat within
    ``search_tolerance`` (relative) of ``p_hat``, in a periodic box with L_x = ``aspect`` L_y
    (1: square; a long box gives channels cut from one packing, without a tiling's period).

    Deterministic for a given (n, p_hat, seed, aspect). ``log`` receives one line per search step.
    """
    validate_request(n, p_hat, aspect)
    log = log or (lambda line: None)
    start = time.perf_counter()
    rng = np.random.default_rng(seed)
    diameter = bidisperse_diameters(n)
    total_area = disk_area(diameter)  # rattlers still count in phi after their removal
    phi = phi_guess(p_hat)
    box = box_for(total_area, phi, aspect)
    system = _Relaxer(rng.uniform(0.0, box, size=(n, 2)), diameter, box)
    loose_tolerance = max(force_tolerance, 1e-7 * p_hat)
    states: list[tuple[float, float]] = []  # (phi, P_hat) along the search
    n_removed = 0
    final = False  # the current state is on target: relax it to the final tolerance
    try:
        for step in range(MAX_SEARCH_STEPS):
            tolerance = force_tolerance if final else loose_tolerance
            while True:  # relax in chunks; a state already below target can only relax further down
                # half the tolerance: the file's forces are recomputed from rounded, wrapped positions
                converged = system.relax(0.5 * tolerance, RELAX_CHUNK)
                position = system.positions()
                live_diameter = diameter[system.alive]
                contacts = find_contacts(position, live_diameter, box)
                rattler = rattler_mask(contacts, len(live_diameter))
                backbone = contacts.subset(~(rattler[contacts.i] | rattler[contacts.j]))
                p_now = pressure_hat(backbone.overlap, int((~rattler).sum()))
                if converged or (not final and p_now < (1 - search_tolerance) * p_hat):
                    break
            log(
                f"step {step:2d}: phi {phi:.6f}  P_hat {p_now:.6g}{'' if converged else ' (still falling)'}  "
                f"rattlers {int(rattler.sum())}  FIRE steps {system.fire_steps}  {time.perf_counter() - start:.1f} s"
            )
            if converged and abs(p_now - p_hat) <= search_tolerance * p_hat:
                if rattler.any():
                    system.delete(rattler)
                    n_removed += int(rattler.sum())
                    final = True
                    continue
                if final:
                    break
                final = True
                continue
            final = False
            if states and states[-1][0] == phi:
                states.pop()  # same box, newer state (after a rattler deletion)
            states.append((phi, p_now))
            phi = _next_phi(states, p_hat)
            box = box_for(total_area, phi, aspect)
            system.rescale(box)
        else:
            raise JnsError(f"no packing within {search_tolerance:.2%} of P_hat = {p_hat} after {MAX_SEARCH_STEPS} "
                           "search steps: try another seed or a higher P_hat")
    finally:
        system.close()

    max_force = float(np.hypot(*net_forces(contacts, len(live_diameter)).T).max())
    if max_force > force_tolerance:  # recomputed from the rounded, wrapped positions of the file
        raise RuntimeError(f"packing not force-balanced: max |F| = {max_force:.3g} > {force_tolerance:g}")
    z_mean = 2.0 * len(contacts) / len(live_diameter)
    attrs = {
        "P_hat": p_now,
        "P_hat_target": float(p_hat),
        "rms_overlap": rms_overlap(contacts.overlap),
        "phi": total_area / float(box[0] * box[1]),
        "phi_without_rattlers": packing_fraction(live_diameter, box),
        "z_mean": z_mean,
        "seed": int(seed),
        "n_generated": int(n),
        "aspect": float(aspect),
        "n_rattlers_removed": n_removed,
        "max_force": max_force,
        "fire_steps": system.fire_steps,
        "search_steps": step + 1,
    }
    return Packing(position=position, diameter=live_diameter, box=box, attrs=attrs)
