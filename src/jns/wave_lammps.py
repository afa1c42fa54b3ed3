"""LAMMPS orchestration of the wave channel: atoms, permanent springs, integration.

Springs (kappa = 1, LAMMPS harmonic energies K (r - r0)^2 so K = kappa/2):

* ``unstressed``: ``bond_style harmonic/restrain``, whose rest lengths are the separations at
  the first run, i.e. the initial separations.
* ``stressed``: ``bond_style harmonic`` with rest length (D_i + D_j)/2, one bond type per
  distinct contact diameter.

Dashpots on the full relative velocity of every bonded pair come from the compiled ``fix
jns/dashpot`` (``src/jns/plugins/dashpot.cpp``), which applies -gamma_hat (L (x) I_2) v over
LAMMPS' own bond list. Atom i of the channel is LAMMPS atom i + 1; atom sorting is off so
arrays keep that order.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from jns.channel import Channel
from jns.lammps_session import load_plugin, new_lammps, template
from jns.matrices import SPRING_MODELS

BOND_K = 0.5  # = kappa / 2


def _num(value) -> str:
    """A float as LAMMPS reads it back exactly (shortest round-trip form)."""
    return repr(float(value))


def _data_file(channel: Channel, bond_types: np.ndarray, n_bond_types: int) -> str:
    margin = 2.0
    lines = [
        "jns wave channel", "",
        f"{channel.n} atoms", "1 atom types", f"{len(channel.contacts)} bonds", f"{n_bond_types} bond types", "",
        f"{_num(-margin)} {_num(channel.box[0] + margin)} xlo xhi", f"0.0 {_num(channel.box[1])} ylo yhi",
        "-0.5 0.5 zlo zhi",
        "", "Atoms # bond", "",
    ]
    lines += [f"{k + 1} 1 1 {_num(x)} {_num(y)} 0.0" for k, (x, y) in enumerate(channel.position)]
    lines += ["", "Bonds", ""]
    lines += [f"{b + 1} {t} {i + 1} {j + 1}" for b, (t, i, j) in enumerate(zip(bond_types, channel.contacts.i, channel.contacts.j))]
    return "\n".join(lines) + "\n"


class ChannelSystem:
    """A LAMMPS instance holding ``channel`` with springs on all its contacts."""

    def __init__(self, channel: Channel, springs: str = "unstressed", dt: float = 0.05, threads: int = 1):
        if springs not in SPRING_MODELS:
            raise ValueError(f"unknown spring model {springs!r}")
        self.channel = channel
        contacts = channel.contacts
        if springs == "unstressed":
            bond_types = np.ones(len(contacts), dtype=int)
            rest = [None]
            bond_setup = f"bond_style harmonic/restrain\nbond_coeff 1 {BOND_K}"
        else:
            contact_diameter = np.round(contacts.distance + contacts.overlap, 12)
            rest, bond_types = np.unique(contact_diameter, return_inverse=True)
            bond_types = bond_types + 1
            bond_setup = "bond_style harmonic\n" + "\n".join(
                f"bond_coeff {t + 1} {BOND_K} {_num(r0)}" for t, r0 in enumerate(rest)
            )
        self.lmp = new_lammps(threads)
        with tempfile.TemporaryDirectory() as folder:
            data = Path(folder) / "channel.data"
            data.write_text(_data_file(channel, bond_types, len(rest)))
            self.lmp.commands_string(
                template("channel", data_file=str(data), pair_cutoff=_num(channel.diameter.max() + 0.5),
                         bond_setup=bond_setup, dt=_num(dt))
            )
        self.lmp.command("run 0 post no")  # harmonic/restrain records its rest lengths here

    def add_dashpots(self, gamma_hat: float, group: str = "all") -> None:
        """Dashpots -gamma_hat (v_i - v_j) on every bond, applied to the atoms of ``group``."""
        load_plugin(self.lmp, "dashpot")
        self.lmp.command(f"fix dashpots {group} jns/dashpot {_num(gamma_hat)}")

    def _atoms(self, name: str) -> np.ndarray:
        nlocal = self.lmp.extract_global("nlocal")
        return self.lmp.numpy.extract_atom(name)[:nlocal, :2]

    def set_positions(self, position: np.ndarray) -> None:
        self._atoms("x")[:] = position
        self.lmp.command("run 0 post no")

    def set_velocities(self, velocity: np.ndarray) -> None:
        self._atoms("v")[:] = velocity

    def forces(self) -> np.ndarray:
        return self._atoms("f").copy()

    def positions(self) -> np.ndarray:
        x = self._atoms("x").copy()
        x[:, 1] = np.mod(x[:, 1], self.channel.box[1])
        return x

    def velocities(self) -> np.ndarray:
        return self._atoms("v").copy()

    def potential_energy(self) -> float:
        return float(self.lmp.get_thermo("pe"))

    def close(self) -> None:
        self.lmp.close()
