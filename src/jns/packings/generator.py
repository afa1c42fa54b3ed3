"""Jammed packings of disks (2D) or spheres (3D): FIRE minimisation in LAMMPS, Newton's method to
force balance, and a secant search on the box size.

Protocol (one seed gives one packing, bit for bit; the same in both dimensions):

1. N/2 small and N/2 large particles at uniformly random positions in a box whose packing
   fraction is the guess :func:`jns.packings.physics.phi_guess` (2D: the paper's phi(P_hat);
   3D: phi_J of spheres, a guess); a long box (long along x; in 3D of square cross-section)
   is split into int(aspect) equal cells along x, each holding its share of both sizes
   (:func:`initial_positions`), so that it starts without density fluctuations longer than a
   cell, which FIRE would have to even out along the whole box.
2. FIRE energy minimisation (``min_modify norm max``) at fixed box, down to
   max |F| <= ``NEWTON_START`` P_target, where the contact network has settled. FIRE runs in
   chunks (to stop early below the target, step 4); each chunk restarts FIRE from rest, so
   chunks double in length, to let the slow modes of a long box keep their momentum.
3. Newton's method on the contact energy of the non-rattler particles (rattlers: fewer than
   dim + 1 contacts, found iteratively; carried along with their neighbours, their contacts
   ignored) takes them to max |F| <= force_tolerance, computed from the wrapped positions
   that the packing returns. It needs the stiffness to be
   positive definite and the energy to fall; where they are not, FIRE goes on from Newton's
   last state to a ten times smaller force first.
4. P_hat is measured over the non-rattlers; the box is rescaled affinely, the packing fraction
   chosen by a secant step on P_hat(phi), until |P_hat - P_target| is within
   ``search_tolerance``. A balanced state rescaled goes to Newton's method directly (step 3),
   and to FIRE (step 2) only if that fails. The rattlers are then deleted: the rest is already
   balanced.
5. A search stalls when its ``MAX_SEARCH_STEPS`` steps are spent or a balanced state's next
   phi equals its own (the step below round-off: P_hat(phi) jumps across the window at a
   rearrangement, most often at low P_hat and small N). It then starts again at step 1 from
   the next positions drawn from the same generator, at most ``MAX_ATTEMPTS`` searches in
   all; the file records ``search_attempts``, and its ``fire_steps``, ``newton_runs`` and
   ``search_steps`` count every search. The first search is the whole protocol whenever it
   succeeds, so a packing that one search makes is the same with or without the restarts.

FIRE alone relaxes a long box slowly (its soft, long-wavelength modes); Newton's sparse solve
treats every wavelength alike.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np
import scipy.sparse.linalg as sla
from scipy.spatial import cKDTree

from jns.contacts import Contacts, find_contacts
from jns.errors import JnsError
from jns.lammps_session import new_lammps, template
from jns.laws import box_for, particle_measure
from jns.matrices import stiffness_matrix
from jns.packings.physics import (
    LARGE_DIAMETER,
    SMALL_DIAMETER,
    Packing,
    bidisperse_diameters,
    net_forces,
    packing_fraction,
    phi_guess,
    pressure_hat,
    rattler_mask,
    rms_overlap,
    wrap_positions,
)
from jns.paper_claims import PHI_SLOPE  # d phi / d P_hat: the secant's first slope
from jns.requests import PackingRequest
from jns.space import dof, norm

FIRE_DT = 0.05
FIRE_TMAX = 10.0
MAX_FIRE_STEPS = 20_000_000  # in all, over the whole search
RELAX_CHUNK = 5_000  # FIRE steps of the first chunk of a search step; each next one twice as long
MAX_SEARCH_STEPS = 60  # of one search
MAX_ATTEMPTS = 20  # searches from new random positions, when one stalls
NEWTON_START = 1e-4  # FIRE's max |F| / P_target where Newton's method takes over
NEWTON_ITERATIONS = 15
CAGE = 3  # a rattler moves with the mean Newton step of its CAGE nearest non-rattlers

# request limits (checked by jns.requests.PackingRequest): FIRE on more disks takes days
# (jns.plan: 2e-4 n^1.5 s); P_HAT_MIN is the lowest P_hat measured to complete for every seed
# tried (N = 40 to 400, with the restarts of step 5; below it the overlaps near the float
# resolution of the positions in the largest boxes, jns.packings.physics.MAX_BOX_SIDE); a box
# narrower than MIN_WIDTH large disks lets disks touch their own periodic images;
# MIN_PARTICLES, the fewest whose square (cubic) box is at least MIN_WIDTH wide at every P_hat
# allowed (its densest guess, P_hat 0.5)
MAX_DISKS = 10**6
MIN_PARTICLES = {2: 10, 3: 26}
P_HAT_MIN = 1e-5
MIN_WIDTH = 2 * LARGE_DIAMETER
MAX_SEED = 2**63 - 1  # the file's seed attribute is a signed 64-bit integer


def initial_positions(rng: np.random.Generator, n: int, box: np.ndarray, cells: int = 1) -> np.ndarray:
    """Uniform random positions (n, dim) of n particles (n/2 small then n/2 large) in ``box``
    (dim,), stratified along x: ``cells`` equal cells, particle k in cell k mod cells, so each
    cell holds its share of both sizes (one cell: plain uniform positions)."""
    width = box[0] / cells
    position = rng.uniform(0.0, (width, *box[1:]), size=(n, len(box)))
    position[:, 0] += (np.arange(n) % cells) * width
    return position


class _Relaxer:
    """A LAMMPS system of disks (a 2D box) or spheres (3D) that can be rescaled, relaxed and thinned."""

    def __init__(self, position: np.ndarray, diameter: np.ndarray, box: np.ndarray):
        self.lmp = new_lammps()
        self.diameter = diameter
        self.alive = np.ones(len(diameter), dtype=bool)
        self.box = box
        self.dim = len(box)
        z_range = (-0.5, 0.5) if self.dim == 2 else (0.0, float(box[2]))  # 2D: a unit slab
        self.lmp.commands_string(
            template(
                "packing",
                dim=self.dim,
                side_x=repr(float(box[0])),
                side_y=repr(float(box[1])),
                z_lo=repr(z_range[0]),
                z_hi=repr(z_range[1]),
                cut_small=repr(SMALL_DIAMETER),
                cut_large=repr(LARGE_DIAMETER),
                cut_mixed=repr(0.5 * (SMALL_DIAMETER + LARGE_DIAMETER)),
                tmax=FIRE_TMAX,
                fire_dt=FIRE_DT,
            )
        )
        n = len(diameter)
        xyz = np.zeros((n, 3))
        xyz[:, : self.dim] = position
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
        sides = " ".join(f"{axis} final 0 {float(side)!r}" for axis, side in zip("xyz", box))
        self.lmp.command(f"change_box all {sides} remap units box")
        self.box = box

    def _per_atom(self, name: str) -> np.ndarray:
        """A per-atom (N, dim) array of the living particles, in their original order."""
        nlocal = self.lmp.extract_global("nlocal")
        tags = self.lmp.numpy.extract_atom("id")[:nlocal]
        values = np.empty((len(self.diameter), self.dim))
        values[tags - 1] = self.lmp.numpy.extract_atom(name)[:nlocal, : self.dim]
        return values[self.alive]

    def positions(self) -> np.ndarray:
        """Positions of the living particles, wrapped into the box."""
        return wrap_positions(self._per_atom("x"), self.box)

    def place(self, position: np.ndarray) -> None:
        """Move the living particles to ``position`` (in their original order)."""
        nlocal = self.lmp.extract_global("nlocal")
        tags = self.lmp.numpy.extract_atom("id")[:nlocal]
        values = np.zeros((len(self.diameter), self.dim))
        values[self.alive] = position
        self.lmp.numpy.extract_atom("x")[:nlocal, : self.dim] = values[tags - 1]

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


def backbone(position: np.ndarray, diameter: np.ndarray, box: np.ndarray) -> tuple[np.ndarray, Contacts]:
    """The rattler mask and the contacts between non-rattlers."""
    contacts = find_contacts(position, diameter, box)
    rattler = rattler_mask(contacts, len(diameter))
    return rattler, contacts.subset(~(rattler[contacts.i] | rattler[contacts.j]))


def newton_balance(
    position: np.ndarray, diameter: np.ndarray, box: np.ndarray, force_tolerance: float
) -> tuple[np.ndarray, bool]:
    """Positions with the non-rattlers in force balance, by Newton's method on their contact energy.

    Each iteration solves K' u = F with K' the stressed stiffness of the non-rattler contacts
    (one particle pinned against the rigid translations) and halves u until the energy falls.
    Each rattler moves with the mean step of its ``CAGE`` nearest non-rattlers: in a long box
    the step holds a long transverse wave of amplitude up to a few tenths of d, which would
    otherwise drive the cages into their rattlers. Returns (position, converged), position the
    last of the iterations (the lowest energy reached); not converged when every particle is a
    rattler, K' is not positive definite (negative LDL^T pivots), the energy cannot fall, or
    the iterations run out.
    """
    n, dim = position.shape
    for _ in range(NEWTON_ITERATIONS):
        rattler, contacts = backbone(position, diameter, box)
        if rattler.all():  # no contact network left (decompressed past jamming): nothing balanced
            return position, False
        force = net_forces(contacts, n)
        if norm(force).max() <= force_tolerance:
            return position, True
        free = np.repeat(~rattler, dim)
        free[dof(np.argmin(rattler), np.arange(dim), dim)] = False  # the pin: first non-rattler
        stiffness = stiffness_matrix(contacts, n, "stressed")[free][:, free].tocsc()
        try:  # diagonal pivots of a symmetric ordering: an LDL^T, whose signs give the inertia
            lu = sla.splu(
                stiffness, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True}
            )
        except RuntimeError:  # exactly singular
            return position, False
        if (lu.U.diagonal() <= 0).any():
            return position, False
        step = np.zeros(dim * n)
        step[free] = lu.solve(force.ravel()[free])
        _carry_rattlers(step.reshape(n, dim), position, rattler, box)
        energy = 0.5 * np.sum(contacts.overlap**2)
        moving = ~rattler
        for _ in range(10):
            trial = position + step.reshape(n, dim)
            # rounding allowance: near the balance, the energy changes by far less than its last digit
            if 0.5 * np.sum(find_contacts(trial[moving], diameter[moving], box).overlap ** 2) <= energy * (
                1 + 1e-12
            ):
                break
            step *= 0.5
        else:
            return position, False
        position = wrap_positions(trial, box)
    return position, False


def _carry_rattlers(step: np.ndarray, position: np.ndarray, rattler: np.ndarray, box: np.ndarray) -> None:
    """Set the step (n, dim) of every rattler to the mean step of its ``CAGE`` nearest non-rattlers."""
    if not rattler.any() or rattler.all():
        return
    k = min(CAGE, int((~rattler).sum()))
    cage = cKDTree(position[~rattler], boxsize=box).query(position[rattler], k=k)[1]
    step[rattler] = step[~rattler][cage.reshape(len(cage), -1)].mean(axis=1)


def _next_phi(states: list[tuple[float, float]], target: float) -> float:
    """Next packing fraction from the two latest (phi, P_hat) states.

    Interpolates when they straddle the target, else extrapolates from the latest with their
    secant slope (or the guess slope when the secant is not sane). Older states are ignored on
    purpose: P_hat(phi) has hysteresis (rearrangements), so only recent states describe the path.
    """
    phi, p = states[-1]
    slope = 1.0 / PHI_SLOPE
    if len(states) >= 2 and states[-2][0] != phi:
        phi_before, p_before = states[-2]
        secant = (p - p_before) / (phi - phi_before)
        if secant > 0 and (p_before - target) * (p - target) < 0:
            return phi + (target - p) / secant
        if 0.1 / PHI_SLOPE < secant < 10.0 / PHI_SLOPE:
            slope = secant
    return phi + float(np.clip((target - p) / slope, -0.05, 0.05))


def generate_packing(
    n: int,
    p_hat: float,
    seed: int,
    *,
    aspect: float = 1.0,
    dim: int = 2,
    search_tolerance: float = 0.0025,
    force_tolerance: float = 1e-12,
    log: Callable[[str], None] | None = None,
) -> Packing:
    """A jammed, force-balanced, rattler-free bidisperse packing of disks (``dim`` 2) or spheres
    (3) with P_hat within ``search_tolerance`` (relative) of ``p_hat``, in a periodic box with
    L_x = ``aspect`` L_y (= L_z in 3D; 1: square or cubic; a long box gives channels cut from
    one packing, without a tiling's period).

    Deterministic for a given (n, p_hat, seed, aspect, dim): a search that stalls (module
    docstring, step 5) starts again from the next random positions of the same generator, at
    most ``MAX_ATTEMPTS`` times. ``log`` receives one line per search step.
    """
    PackingRequest(n, p_hat, seed, aspect, dim)  # refuses what cannot make a packing
    log = log or (lambda line: None)
    rng = np.random.default_rng(seed)
    diameter = bidisperse_diameters(n)
    work = {"start": time.perf_counter(), "fire_steps": 0, "newton_runs": 0, "search_steps": 0}
    for attempt in range(1, MAX_ATTEMPTS + 1):
        try:
            position, live_diameter, box, p_now, rattler = _search(
                rng, diameter, p_hat, aspect, dim, search_tolerance, force_tolerance, log, work
            )
            break
        except _Stalled as why:
            log(f"search {attempt} of at most {MAX_ATTEMPTS} stalled: {why}")
    else:
        raise JnsError(
            f"no packing within {search_tolerance:.2%} of P_hat = {p_hat} in {MAX_ATTEMPTS} searches from "
            f"random positions ({MAX_SEARCH_STEPS} steps each): try another seed or a higher P_hat"
        )

    # the non-rattlers are balanced among themselves: deleting the rattlers leaves them so
    n_removed = int(rattler.sum())
    position, live_diameter = position[~rattler], live_diameter[~rattler]
    contacts = find_contacts(position, live_diameter, box)
    max_force = float(norm(net_forces(contacts, len(live_diameter))).max())
    if max_force > force_tolerance:  # recomputed from the rounded, wrapped positions of the file
        raise RuntimeError(f"packing not force-balanced: max |F| = {max_force:.3g} > {force_tolerance:g}")
    z_mean = 2.0 * len(contacts) / len(live_diameter)
    attrs = {
        "P_hat": p_now,
        "P_hat_target": float(p_hat),
        "rms_overlap": rms_overlap(contacts.overlap),
        "phi": packing_fraction(diameter, box),
        "phi_without_rattlers": packing_fraction(live_diameter, box),
        "z_mean": z_mean,
        "seed": int(seed),
        "n_generated": int(n),
        "aspect": float(aspect),
        "n_rattlers_removed": n_removed,
        "max_force": max_force,
        "fire_steps": work["fire_steps"],
        "newton_runs": work["newton_runs"],
        "search_steps": work["search_steps"],
        "search_attempts": attempt,
    }
    return Packing(position=position, diameter=live_diameter, box=box, attrs=attrs)


class _Stalled(Exception):
    """A search that cannot reach its target from where it started (module docstring, step 5)."""


def _search(
    rng: np.random.Generator,
    diameter: np.ndarray,
    p_hat: float,
    aspect: float,
    dim: int,
    search_tolerance: float,
    force_tolerance: float,
    log: Callable[[str], None],
    work: dict,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, np.ndarray]:
    """One search (module docstring, steps 1-4) from the next random positions of ``rng``:
    (positions, diameters of the living particles, box, P_hat, rattler mask), or _Stalled.
    ``work`` sums the FIRE steps, Newton runs and search steps of every search."""
    n = len(diameter)
    total_measure = particle_measure(diameter, dim)  # rattlers still count in phi after their removal
    phi = phi_guess(p_hat, dim)
    box = box_for(total_measure, phi, aspect, dim)
    system = _Relaxer(initial_positions(rng, n, box, max(1, int(aspect))), diameter, box)
    states: list[tuple[float, float]] = []  # (phi, P_hat) along the search
    balanced = False
    try:
        for step in range(MAX_SEARCH_STEPS):
            work["search_steps"] += 1
            tolerance = max(NEWTON_START * p_hat, force_tolerance)
            chunk = RELAX_CHUNK
            newton_first = balanced  # a balanced state, rescaled a little, is within Newton's reach
            while True:  # relax in chunks; a state already below target can only relax further down
                if newton_first:
                    converged = True
                else:
                    converged = system.relax(tolerance, chunk)
                    chunk *= 2
                live_diameter = diameter[system.alive]
                balanced = False
                position = system.positions()
                if converged:
                    work["newton_runs"] += 1
                    position, balanced = newton_balance(position, live_diameter, box, force_tolerance)
                    system.place(position)  # balanced or not, FIRE goes on from Newton's lower energy
                rattler, contacts = backbone(position, live_diameter, box)
                p_now = pressure_hat(contacts.overlap, int((~rattler).sum()))
                if balanced:
                    break
                if p_now < (1 - search_tolerance) * p_hat or (converged and tolerance <= force_tolerance):
                    break  # below target (only falls further), or no balance here: on to another box
                if converged and not newton_first:  # outside Newton's reach (a rearrangement): FIRE closer
                    tolerance = max(0.1 * tolerance, force_tolerance)
                newton_first = False
            log(
                f"step {step:2d}: phi {phi:.6f}  P_hat {p_now:.6g}{'' if balanced else ' (not balanced)'}  "
                f"rattlers {int(rattler.sum())}  FIRE steps {work['fire_steps'] + system.fire_steps}  "
                f"Newton runs {work['newton_runs']}  {time.perf_counter() - work['start']:.1f} s"
            )
            if balanced and abs(p_now - p_hat) <= search_tolerance * p_hat:
                return position, live_diameter, box, p_now, rattler
            states.append((phi, p_now))
            phi_before, phi = phi, _next_phi(states, p_hat)
            if balanced and phi == phi_before:  # the same box, the same balanced state: no way on
                raise _Stalled(f"P_hat {p_now:.6g} at phi {phi!r}, whose next step is below round-off")
            box = box_for(total_measure, phi, aspect, dim)
            system.rescale(box)
        raise _Stalled(
            f"no P_hat within {search_tolerance:.2%} of {p_hat} after {MAX_SEARCH_STEPS} search steps"
        )
    finally:
        work["fire_steps"] += system.fire_steps
        system.close()
