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
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from jns.channel import Channel
from jns.dft import GatedDFT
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


POLARIZATIONS = {"compression": 0, "shear": 1}


@dataclass
class DrivenRun:
    """What a driven run measured: per-particle DFT amplitudes and phases (N, 2) with the
    completed cycles, the displacement at the last step, and the run's bookkeeping."""

    amplitude: np.ndarray
    phase: np.ndarray
    n_cycles: np.ndarray
    displacement: np.ndarray
    omega_hat: float
    steps: int
    reached: bool
    seconds: float


def drive_channel(channel: Channel, polarization: str, gamma_hat: float, omega_hat: float, *,
                  amplitude: float, dt: float = 0.05, springs: str = "unstressed", stride: int = 1,
                  trigger: float | None = None, arrival_fraction: float = 0.9, max_steps: int = 2_000_000,
                  log=None) -> DrivenRun:
    """Drive the wall at omega_hat with displacement ``amplitude`` sin(omega t) along x
    (compression) or y (shear) and accumulate the gated DFT until the wave has reached
    ``arrival_fraction`` of the channel (half the particles near there past the motion gate).

    The drive period is a whole number of time steps, so the frequency actually driven and
    projected on, ``DrivenRun.omega_hat``, differs from ``omega_hat`` by under half a step per
    period. The DFT callback (``fix external pf/callback``) samples every ``stride`` steps.
    """
    component = POLARIZATIONS[polarization]
    period_steps = round(2 * np.pi / (omega_hat * dt))
    period_steps += (-period_steps) % stride
    omega = 2 * np.pi / (period_steps * dt)
    trigger = 1e-3 * amplitude if trigger is None else trigger
    start = time.perf_counter()
    system = ChannelSystem(channel, springs, dt)
    lmp = system.lmp
    x0 = channel.position
    side_y = channel.box[1]
    dft = GatedDFT(x0=x0[:, 0], omega=omega, dt=dt, c0=1.0, trigger=trigger, wall=channel.wall, stride=stride,
                   gate_component=component)
    last = {}

    def callback(_caller, step, nlocal, tag, x, _force):
        u = np.empty((nlocal, 2))
        u[tag - 1] = x[:, :2] - x0[tag - 1]
        u[:, 1] -= side_y * np.round(u[:, 1] / side_y)  # y is periodic
        dft.add(int(step), u)
        last["u"] = u

    try:
        if gamma_hat > 0:
            system.add_dashpots(gamma_hat)
        for name, mask in (("wall", channel.wall), ("fixed", channel.fixed)):
            lmp.command(f"group {name} id " + " ".join(str(k + 1) for k in np.flatnonzero(mask)))
        lmp.command("group free subtract all wall fixed")
        lmp.command("fix integrate free nve")
        wiggle = [0.0, 0.0]
        wiggle[component] = amplitude
        lmp.command(f"fix drive wall move wiggle {_num(wiggle[0])} {_num(wiggle[1])} 0 {_num(period_steps * dt)}")
        lmp.command(f"fix dft all external pf/callback {stride} 1")
        lmp.set_fix_external_callback("dft", callback)
        near_end = (x0[:, 0] > (arrival_fraction - 0.05) * channel.box[0]) & (x0[:, 0] < arrival_fraction * channel.box[0])
        steps, chunk = 0, 10 * period_steps
        reached = False
        while steps < max_steps and not reached:
            lmp.command(f"run {chunk} post no")
            steps += chunk
            reached = bool(dft.triggered[near_end].mean() > 0.5) if near_end.any() else True
            if log:
                seconds = time.perf_counter() - start
                log(f"wave: step {steps} ({100 * steps / max_steps:.1f}% of the step limit), "
                    f"{steps / seconds:.0f} steps/s, front past {100 * dft.front() / channel.box[0]:.0f}% of the channel")
    finally:
        system.close()
    amplitude_xy, phase_xy = dft.amplitude_phase()
    return DrivenRun(amplitude_xy, phase_xy, dft.n_cycles.copy(), last["u"], omega, steps, reached,
                     time.perf_counter() - start)
