"""Pure physics of a static packing of disks (2D) or spheres (3D): pressure, packing fraction,
rattlers, forces. The dimension is that of the arrays (positions (N, dim), box (dim,)).

Conventions (d = m = kappa = 1):

* Contact energy (kappa/2) delta^2 per contact, delta = (D_i + D_j)/2 - r_ij > 0.
* ``P_hat = sqrt(2 U_bar / (kappa d^2))`` with ``U_bar = (1/N) sum_i sum_{j in c(i)} (kappa/2) delta_ij^2``:
  each contact counted once for each of its two particles, so ``P_hat = sqrt(z) * rms(delta)``.
* A rattler has fewer than :func:`fewest_contacts` = dim + 1 contacts (3 in 2D, 4 in 3D).

The packing contract (:func:`check_packing`, applied by every reader): 2 or 3 box sides, finite
positive box sides longer than the largest particle, finite positive diameters, finite positions within one
box length of the box (wrapped into it), no two centres closer than ``MIN_SEPARATION`` of
their contact distance, and no rattler.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from jns.contacts import Contacts, find_contacts
from jns.errors import JnsError
from jns.laws import particle_measure
from jns.paper_claims import PHI_J, PHI_SLOPE
from jns.space import DIMENSIONS, Space, norm, periodic

SMALL_DIAMETER = 1.0
LARGE_DIAMETER = 1.4
# positions in a box this long are resolved to 2e-10 d in float64, well below the smallest
# overlaps (about P_hat d, P_hat >= 1e-5); the largest packings (1e6 disks) are 1e3 d wide
MAX_BOX_SIDE = 1e6
# phi_J of the 1 : 1.4 sphere mixture (O'Hern et al. 2003, 0.648): a guess, where the 3D search
# starts (jns measures its own packings' phi), not a result
PHI_J_SPHERES = 0.648
# centres closer than this fraction of (D_i + D_j) / 2: overlaps no jammed packing has (P_hat <= 0.5
# gives overlaps of a few tenths at most), where the contact normal is ill-defined
MIN_SEPARATION = 0.5


@dataclass
class Packing:
    """Disks (or spheres) in a periodic box: the content of a packing file.

    ``position`` (N, dim) wrapped into [0, box), ``diameter`` (N,), ``box`` (dim,); ``attrs`` informs only.
    The arrays are not changed once made: the contacts are searched once per packing.
    """

    position: np.ndarray
    diameter: np.ndarray
    box: np.ndarray
    attrs: dict = field(default_factory=dict)
    # the contacts, once searched (:meth:`contacts`)
    _contacts: Contacts | None = field(default=None, init=False, repr=False, compare=False)

    @property
    def n(self) -> int:
        return len(self.diameter)

    @property
    def space(self) -> Space:
        """The box, periodic along every axis (:func:`jns.space.periodic`)."""
        return periodic(self.box)

    @property
    def dim(self) -> int:
        return self.space.dim

    def contacts(self) -> Contacts:
        """The contacts (:func:`jns.contacts.find_contacts`), searched at the first call only."""
        if self._contacts is None:
            self._contacts = find_contacts(self.position, self.diameter, self.space)
        return self._contacts


def bidisperse_diameters(n: int) -> np.ndarray:
    """n/2 small (d = 1) then n/2 large (1.4 d) disks (spheres)."""
    return np.where(np.arange(n) < n // 2, SMALL_DIAMETER, LARGE_DIAMETER)


def phi_guess(p_hat: float, dim: int = 2) -> float:
    """A packing fraction at ``p_hat``, phi_J + (d phi / d P_hat) P_hat: only a starting guess (the
    generator's first box, a long box's width) or a reference beside a measurement. In 2D the
    paper's line; in 3D :data:`PHI_J_SPHERES` with the paper's 2D slope (the authors' 3D tiles
    rise about as steeply: phi 0.646 at P_hat 0.0014, 0.804 at 0.198, a slope of 0.80)."""
    return (PHI_J if dim == 2 else PHI_J_SPHERES) + PHI_SLOPE * p_hat


def packing_fraction(diameter: np.ndarray, box: np.ndarray) -> float:
    """phi: the particles' area (volume) over the box's, the dimension the box's sides'."""
    return particle_measure(diameter, len(box)) / float(np.prod(box))


def isostatic_z(n, dim: int):
    """2 (dim (N - 1) + 1) / N: the mean contact number of N particles (rattlers removed) in a
    periodic box with the fewest contacts of a rigid packing, dim (N - 1) + 1 (2 dim as N grows)."""
    n = np.asarray(n, dtype=float)
    return 2 * (dim * (n - 1) + 1) / n


def fewest_contacts(dim: int) -> int:
    """dim + 1: the fewest contacts of a particle that is not a rattler (frictionless disks need 3
    to be held in place, spheres 4)."""
    return dim + 1


def pressure_hat(overlap: np.ndarray, n_particles: int) -> float:
    """P_hat = sqrt(2 U_bar) = sqrt(2 sum_c delta_c^2 / N) (module docstring); 0 for no particles."""
    if n_particles == 0:
        return 0.0
    return float(np.sqrt(2.0 * np.sum(np.asarray(overlap) ** 2) / n_particles))


def rms_overlap(overlap: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.asarray(overlap) ** 2))) if len(overlap) else 0.0


def rattler_passes(contacts: Contacts, n_particles: int, min_contacts: int | None = None) -> np.ndarray:
    """The pass (1, 2, ...) of iterative removal of particles with fewer than ``min_contacts``
    (default :func:`fewest_contacts` of the contacts' dimension) in which each particle goes, 0
    for those kept: pass k removes those left short by pass k - 1."""
    if min_contacts is None:
        min_contacts = fewest_contacts(contacts.dim)
    removed = np.zeros(n_particles, dtype=np.int64)
    i, j = contacts.i, contacts.j
    for step in range(1, n_particles + 1):
        live = (removed[i] == 0) & (removed[j] == 0)
        degree = np.bincount(np.concatenate([i[live], j[live]]), minlength=n_particles)
        new = (degree < min_contacts) & (removed == 0)
        if not new.any():
            break
        removed[new] = step
    return removed


def rattler_mask(contacts: Contacts, n_particles: int, min_contacts: int | None = None) -> np.ndarray:
    """Particles left with fewer than ``min_contacts`` after iteratively removing such particles."""
    return rattler_passes(contacts, n_particles, min_contacts) > 0


def net_forces(contacts: Contacts, n_particles: int) -> np.ndarray:
    """Net harmonic contact force on every particle, (N, dim): F_i = -sum_j kappa delta_ij n_ij."""
    pair_force = contacts.overlap[:, None] * contacts.normal  # force on j from i
    force = np.zeros((n_particles, contacts.dim))
    np.add.at(force, contacts.j, pair_force)
    np.add.at(force, contacts.i, -pair_force)
    return force


def wrap_positions(position: np.ndarray, box: np.ndarray) -> np.ndarray:
    """Positions wrapped into [0, box) (np.mod can return ``box`` itself for tiny negatives)."""
    wrapped = np.mod(position, box)
    return np.where(wrapped >= box, wrapped - box, wrapped)


def summary(packing: Packing) -> dict:
    """The measured descriptors of a packing (recomputed from positions, never trusted from attrs)."""
    contacts = packing.contacts()
    n = packing.n
    return {
        "P_hat": pressure_hat(contacts.overlap, n),
        "rms_overlap": rms_overlap(contacts.overlap),
        "z_mean": 2.0 * len(contacts) / n,
        "phi_without_rattlers": packing_fraction(packing.diameter, packing.box),
        "max_force": float(norm(net_forces(contacts, n)).max()),
        "n_rattlers": int(rattler_mask(contacts, n).sum()),
    }


def packing_record(packing: Packing) -> dict:
    """What every run file records of its packing: the measured P_hat and its target (an
    imported packing's: the P_hat its study indexes it by, ``P_hat_nominal``), the nominal N
    (the size before rattler removal), the seed (-1 if unknown), its origin (generated by
    jns, or imported: the cubes keep the two apart) and, of spheres only, its ``dim`` 3 (a 2D
    run's attributes are what they were before 3D; the cubes read a missing ``dim`` as 2)."""
    p_hat = pressure_hat(packing.contacts().overlap, packing.n)
    return {
        "P_hat": p_hat,
        "P_hat_target": packing.attrs.get("P_hat_target", packing.attrs.get("P_hat_nominal", p_hat)),
        "N": packing.attrs.get("n_generated", packing.n),
        "packing_seed": packing.attrs.get("seed", -1),
        "packing_origin": "imported" if "source_format" in packing.attrs else "generated",
        **({} if packing.dim == 2 else {"dim": packing.dim}),
    }


def check_packing(
    position: np.ndarray,
    diameter: np.ndarray,
    box: np.ndarray,
    name: str = "packing",
    allow_rattlers: bool = False,
) -> np.ndarray:
    """The positions wrapped into the box, or JnsError naming the first broken rule of the
    packing contract (module docstring); ``name`` starts the message (e.g. the file).
    ``allow_rattlers`` checks all but the last rule (a source before its rattlers are removed)."""
    return _checked(position, diameter, box, name, allow_rattlers)[0]


def checked_packing(
    position: np.ndarray, diameter: np.ndarray, box: np.ndarray, name: str = "packing", attrs=None
) -> Packing:
    """The :class:`Packing` of arrays that keep the whole packing contract (:func:`check_packing`),
    positions wrapped, with the contacts the check searched (not searched again)."""
    position, contacts = _checked(position, diameter, box, name, allow_rattlers=False)
    diameter, box = np.asarray(diameter, dtype=float), np.asarray(box, dtype=float)
    packing = Packing(position=position, diameter=diameter, box=box, attrs={} if attrs is None else attrs)
    packing._contacts = contacts
    return packing


def _checked(position, diameter, box, name: str, allow_rattlers: bool) -> tuple[np.ndarray, Contacts]:
    """:func:`check_packing`'s wrapped positions and their contacts."""
    position, diameter, box = (np.asarray(a, dtype=float) for a in (position, diameter, box))
    if (
        box.ndim != 1
        or len(box) not in DIMENSIONS
        or position.ndim != 2
        or position.shape[1:] != box.shape
        or diameter.shape != (len(position),)
    ):
        raise JnsError(
            f"{name}: position must be (N, dim), diameter (N,) and box (dim,), dim 2 or 3, got "
            f"{position.shape}, {diameter.shape} and {box.shape}"
        )
    if len(diameter) == 0:
        raise JnsError(f"{name} has no particles")
    if not (np.all(np.isfinite(diameter)) and np.all(diameter > 0)):
        raise JnsError(f"{name}: diameters must be positive and finite")
    if not (np.all(np.isfinite(box)) and np.all(box > diameter.max()) and np.all(box <= MAX_BOX_SIDE)):
        raise JnsError(
            f"{name}: box sides must be longer than the largest disk ({diameter.max():.4g}) and at "
            f"most {MAX_BOX_SIDE:g}, got {box.tolist()}"
        )
    if not np.all(np.isfinite(position)):
        raise JnsError(f"{name}: positions must be finite")
    if np.any(position < -box) or np.any(position >= 2 * box):
        raise JnsError(f"{name}: positions must lie in the box [0, L) (one box length outside it is wrapped)")
    position = wrap_positions(position, box)
    contacts = find_contacts(position, diameter, box)
    close = contacts.distance < MIN_SEPARATION * 0.5 * (diameter[contacts.i] + diameter[contacts.j])
    if close.any():
        k = int(np.flatnonzero(close)[0])
        raise JnsError(
            f"{name}: particles {contacts.i[k]} and {contacts.j[k]} are {contacts.distance[k]:.3g} apart, "
            f"closer than {MIN_SEPARATION:g} of their contact distance (duplicated particles?)"
        )
    if not allow_rattlers:
        check_no_rattlers(contacts, len(diameter), name, "rattlers: floppy modes, no stress")
    return position, contacts


def check_no_rattlers(contacts: Contacts, n_particles: int, name: str, why: str) -> None:
    """Refuse (JnsError starting with ``name``, ``why`` in brackets) particles with fewer than
    :func:`fewest_contacts` contacts."""
    fewest = fewest_contacts(contacts.dim)
    short = int((contacts.degree(n_particles) < fewest).sum())
    if short:
        raise JnsError(
            f"{name} has {short} particle(s) with fewer than {fewest} contacts ({why}): remove them first"
        )
