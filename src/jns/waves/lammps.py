"""LAMMPS orchestration of the wave channel: atoms, springs and dashpots, the driven run.

The contact network is ``bond_style jns/network`` (``src/jns/plugins/network.cpp``): on every
bond a linear spring K (r - r0)^2 with K = kappa / 2 and a dashpot on the full relative
velocity, -gamma_hat (v_i - v_j), in one loop: the mirror of ``jns.matrices.damping_blocks``
(``full``), checked against it by the tests. Rest lengths (``jns.matrices.rest_lengths``):

* ``unstressed``: the initial separations, so the network is at rest in its initial state;
* ``stressed``: the contact diameters (D_i + D_j) / 2.

Bonds share a type when their rest lengths are equal to the last bit (copies of one contact
in different tiles mostly are), so the rest length is exact for every bond. Atom i of the
channel is LAMMPS atom i + 1; atom sorting is off so arrays keep that order. The channel's
dimension is LAMMPS' (``dimension 2`` or ``3``): disks in a slab of unit thickness in z, or
spheres periodic across y and z; a drive is along x (compression) or a transverse axis
(:func:`jns.space.polarization_axis`: shear, y, or the axis 2, z, in 3D).
"""

from __future__ import annotations

import math
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from jns.lammps_session import load_plugin, new_lammps, stop_on_signal, template
from jns.matrices import check_springs, rest_lengths
from jns.space import polarization_axis
from jns.waves.channel import Channel
from jns.waves.dft import GatedDFT, drive_timing
from jns.waves.protocol import PROTOCOL, Protocol

BOND_K = 0.5  # = kappa / 2
BOND_STYLES = ("jns/network", "harmonic")  # harmonic: the same springs without dashpots (benchmark baseline)


def _num(value) -> str:
    """A float as LAMMPS reads it back exactly (shortest round-trip form)."""
    return repr(float(value))


def bond_types(channel: Channel, springs: str) -> tuple[np.ndarray, np.ndarray]:
    """(type per contact, 1-based; rest length per type)."""
    rest, types = np.unique(rest_lengths(channel.contacts, springs), return_inverse=True)
    return types + 1, rest


def _data_file(channel: Channel, types: np.ndarray, n_types: int) -> str:
    margin, dim = 2.0, channel.dim
    # a 2D channel is a slab of unit thickness in z (periodic, as LAMMPS requires in 2D)
    z_side = f"0.0 {_num(channel.box[2])}" if dim == 3 else "-0.5 0.5"
    lines = [
        "jns wave channel",
        "",
        f"{channel.n} atoms",
        "1 atom types",
        f"{len(channel.contacts)} bonds",
        f"{n_types} bond types",
        "",
        f"{_num(-margin)} {_num(channel.box[0] + margin)} xlo xhi",
        f"0.0 {_num(channel.box[1])} ylo yhi",
        f"{z_side} zlo zhi",
        "",
        "Atoms # bond",
        "",
    ]
    xyz = channel.position if dim == 3 else np.column_stack([channel.position, np.zeros(channel.n)])
    lines += [f"{k + 1} 1 1 {' '.join(map(_num, row))}" for k, row in enumerate(xyz)]
    lines += ["", "Bonds", ""]
    lines += [
        f"{b + 1} {t} {i + 1} {j + 1}"
        for b, (t, i, j) in enumerate(zip(types, channel.contacts.i, channel.contacts.j))
    ]
    return "\n".join(lines) + "\n"


class ChannelSystem:
    """A LAMMPS instance holding ``channel`` with springs and dashpots (gamma_hat) on all its contacts."""

    def __init__(
        self,
        channel: Channel,
        springs: str = "unstressed",
        dt: float = 0.05,
        gamma_hat: float = 0.0,
        bond_style: str = "jns/network",
        threads: int = 1,
    ):
        check_springs(springs)
        if bond_style not in BOND_STYLES or (bond_style == "harmonic" and gamma_hat != 0):
            raise ValueError(f"bond style {bond_style!r} with gamma_hat {gamma_hat}")
        self.channel = channel
        types, rest = bond_types(channel, springs)
        self.lmp = new_lammps(threads)
        if bond_style == "jns/network":
            load_plugin(self.lmp, "network")
            bond_style = f"jns/network {_num(gamma_hat)}"
        with tempfile.TemporaryDirectory() as folder:
            data, coeffs = Path(folder) / "channel.data", Path(folder) / "bond_coeffs.in"
            data.write_text(_data_file(channel, types, len(rest)))
            coeffs.write_text(
                "".join(f"bond_coeff {t + 1} {BOND_K} {_num(r0)}\n" for t, r0 in enumerate(rest))
            )
            self.lmp.commands_string(
                template(
                    "channel",
                    dimension=channel.dim,
                    data_file=str(data),
                    coeff_file=str(coeffs),
                    bond_style=bond_style,
                    pair_cutoff=_num(channel.diameter.max() + 0.5),
                    dt=_num(dt),
                )
            )
        self.lmp.command("run 0 post no")

    def _atoms(self, name: str) -> np.ndarray:
        nlocal = self.lmp.extract_global("nlocal")
        return self.lmp.numpy.extract_atom(name)[:nlocal, : self.channel.dim]

    def set_positions(self, position: np.ndarray) -> None:
        self._atoms("x")[:] = position
        self.lmp.command("run 0 post no")

    def set_velocities(self, velocity: np.ndarray) -> None:
        self._atoms("v")[:] = velocity

    def forces(self) -> np.ndarray:
        return self._atoms("f").copy()

    def positions(self) -> np.ndarray:
        x = self._atoms("x").copy()
        x[:, 1:] = np.mod(x[:, 1:], self.channel.box[1:])  # y (and z): periodic
        return x

    def velocities(self) -> np.ndarray:
        return self._atoms("v").copy()

    def potential_energy(self) -> float:
        return float(self.lmp.get_thermo("pe"))

    def close(self) -> None:
        self.lmp.close()


@dataclass
class DrivenRun:
    """What a driven run measured: per-particle DFT amplitudes and phases (N, dim) with the
    completed cycles, the displacement at the last step, and the run's bookkeeping.

    ``arrival`` says how the run ended: ``front`` (the gated front reached the target),
    ``extrapolated`` (the front stalled where the wave fell below the motion gate; the run went
    on until a front at its average speed would have reached the target) or ``step limit``.
    """

    amplitude: np.ndarray
    phase: np.ndarray
    n_cycles: np.ndarray
    displacement: np.ndarray
    omega_hat: float
    dt: float
    stride: int
    steps: int
    arrival: str
    front: float
    front_speed: float
    seconds: float


FRONT_BIN = 2.0  # d: bins of the arrival front


def drive_channel(
    channel: Channel,
    polarization: str,
    gamma_hat: float,
    omega_hat: float,
    *,
    amplitude: float,
    protocol: Protocol = PROTOCOL,
    springs: str = "unstressed",
    samples_per_period: int = 32,
    expected_speed: float | None = None,
    max_steps: int | None = None,
    progress: Callable[[str], None] | None = None,
    progress_seconds: float = 10.0,
) -> DrivenRun:
    """Drive the wall at omega_hat with displacement ``amplitude`` sin(omega t) along x
    (compression) or a transverse axis (``polarization``: :func:`jns.space.polarization_axis`)
    and accumulate the gated DFT (``jns.waves.dft``) until the wave has
    reached the protocol's arrival fraction of the channel.

    The time step is the largest at most the protocol's dt that makes the drive period a whole
    number of steps (:func:`jns.waves.dft.drive_timing`), so the DFT projects onto omega_hat exactly;
    the DFT callback (``fix external pf/callback``) samples ``samples_per_period`` times a
    period. The motion gate is the protocol's trigger times ``amplitude``, and a particle's
    window opens its n_delay periods after its gates.

    The run ends when the gated front (:meth:`jns.waves.dft.GatedDFT.front`) reaches the target, or,
    if it stalls first (the wave decays below the motion gate), when a front at its average
    speed would have; but never before a wave at ``expected_speed`` (an estimate of the group
    velocity) would have arrived: coupling to faster waves can open the gates ahead of a slow
    shear wave. ``max_steps`` defaults to the time a front at speed 0.02 would need.
    """
    component = polarization_axis(polarization, channel.dim)
    dt, stride, period_steps = drive_timing(omega_hat, protocol.dt, samples_per_period)
    target = protocol.arrival_fraction * channel.box[0]
    max_steps = math.ceil(target / (0.02 * dt)) if max_steps is None else max_steps
    start = time.perf_counter()
    dft = _gated_dft(channel, omega_hat, dt, stride, component, amplitude, protocol, expected_speed)
    earliest = target / expected_speed if expected_speed else 0.0
    report = _Progress(progress, progress_seconds, dft, target, earliest, dt, start)
    system = ChannelSystem(channel, springs, dt, gamma_hat)
    lmp = system.lmp
    sampler = _Sampler(channel, dft, lmp)
    try:
        with stop_on_signal(lmp) as check_signals:
            _drive_wall(lmp, channel, component, amplitude, period_steps * dt)
            lmp.command(
                f"fix dft all external pf/callback {stride} {stride}"
            )  # applies no force: add (zeros) rarely
            lmp.set_fix_external_callback("dft", sampler.sample)

            def advance(n: int) -> None:
                lmp.command(f"run {n} post no")
                check_signals()
                if sampler.stopped:
                    raise sampler.stopped[0]

            chunk = max(period_steps, stride * math.ceil(500 / stride))
            steps, arrival, advanced_front, advanced_time = _run_to_arrival(
                advance, report, dft, chunk, dt, period_steps, target, earliest, max_steps
            )
    finally:
        system.close()
    amplitude_xy, phase_xy = dft.amplitude_phase()
    speed = advanced_front / advanced_time if advanced_time > 0 else float("nan")
    return DrivenRun(
        amplitude_xy,
        phase_xy,
        dft.n_cycles.copy(),
        sampler.last,
        omega_hat,
        dt,
        stride,
        steps,
        arrival,
        dft.front(FRONT_BIN),
        speed,
        time.perf_counter() - start,
    )


def _gated_dft(
    channel: Channel,
    omega_hat: float,
    dt: float,
    stride: int,
    component: int,
    amplitude: float,
    protocol: Protocol,
    expected_speed: float | None,
) -> GatedDFT:
    """The gated DFT of a driven run: the motion gate on the drive's ``component`` at the
    protocol's trigger times ``amplitude``, the time gate moving with the expected wave (the
    paper: c0 = 1), so that faster coupled motion ahead of a slow shear wave does not open the
    windows during its transient."""
    return GatedDFT(
        x0=channel.position[:, 0],
        omega=omega_hat,
        dt=dt,
        c0=expected_speed or 1.0,
        trigger=protocol.trigger * amplitude,
        wall=channel.wall,
        delay_periods=protocol.n_delay,
        stride=stride,
        gate_component=component,
        dim=channel.dim,
    )


def _drive_wall(lmp, channel: Channel, component: int, amplitude: float, period: float) -> None:
    """The wall moved as ``amplitude`` sin(2 pi t / ``period``) along ``component``, the fixed end
    held, the free particles integrated by velocity Verlet."""
    for name, mask in (("wall", channel.wall), ("fixed", channel.fixed)):
        ids = " ".join(str(k + 1) for k in np.flatnonzero(mask))
        # a crystal's end can lie clear of the last plane: no particle held there
        lmp.command(f"group {name} id {ids}" if ids else f"group {name} empty")
    lmp.command("group free subtract all wall fixed")
    lmp.command("fix integrate free nve")
    wiggle = [0.0, 0.0, 0.0]
    wiggle[component] = amplitude
    lmp.command(f"fix drive wall move wiggle {' '.join(map(_num, wiggle))} {_num(period)}")


class _Sampler:
    """The ``fix external`` callback of a driven run: each sample's displacements from the
    initial positions (unwrapped across the periodic sides, y and z) into the gated DFT. ctypes prints
    and drops what a callback raises, and LAMMPS would go on: an error is kept in ``stopped``
    and LAMMPS stopped, for the run to raise it (signals: stop_on_signal)."""

    def __init__(self, channel: Channel, dft: GatedDFT, lmp):
        self.x0, self.sides, self.dft, self.lmp = channel.position, channel.box[1:], dft, lmp
        self.in_order = np.arange(1, len(self.x0) + 1)
        self.last: np.ndarray | None = None  # the latest displacements (N, dim)
        self.stopped: list[BaseException] = []

    def sample(self, _caller, step, nlocal, tag, x, _force) -> None:
        try:
            if self.stopped:
                return
            x0 = self.x0
            dim = x0.shape[1]
            if nlocal == len(x0) and np.array_equal(
                tag, self.in_order
            ):  # atoms in tag order (sorting is off)
                u = x[:, :dim] - x0
            else:
                u = np.empty((nlocal, dim))
                u[tag - 1] = x[:, :dim] - x0[tag - 1]
            u[:, 1:] -= self.sides * np.round(u[:, 1:] / self.sides)  # y (and z) are periodic
            self.dft.add(int(step), u)
            self.last = u
        except BaseException as err:
            self.stopped.append(err)
            self.lmp.force_timeout()


class _Progress:
    """A driven run's progress line every ``seconds`` (none without ``progress``): the share
    done, the lesser of the gated front's towards ``target`` and the time's towards
    ``earliest`` (both must be reached), and the speed in steps per second since ``start``."""

    def __init__(self, progress, seconds: float, dft: GatedDFT, target: float, earliest: float, dt, start):
        self.progress, self.seconds, self.dft = progress, seconds, dft
        self.target, self.earliest, self.dt, self.start = target, earliest, dt, start
        self.reported = start

    def __call__(self, steps: int) -> None:
        now = time.perf_counter()
        if not self.progress or now - self.reported < self.seconds:
            return
        self.reported = now
        front_done = self.dft.front(FRONT_BIN) / self.target
        done = min(front_done, steps * self.dt / self.earliest) if self.earliest else front_done
        self.progress(
            f"wave: {100 * min(done, 1):.0f}% done, step {steps}, t = {steps * self.dt:.0f}, gated front at "
            f"{100 * front_done:.0f}% of the target, {steps / (now - self.start):.0f} steps/s"
        )


def _run_to_arrival(
    advance: Callable[[int], None],
    report: Callable[[int], None],
    dft: GatedDFT,
    chunk: int,
    dt: float,
    period_steps: int,
    target: float,
    earliest: float,
    max_steps: int,
) -> tuple[int, str, float, float]:
    """``advance`` by ``chunk`` steps until the wave has arrived (:func:`drive_channel`'s rule) or
    ``max_steps``: (steps, arrival, the furthest front reached, the time it was reached)."""
    steps, arrival = 0, "step limit"
    advanced_front, advanced_time = dft.front(FRONT_BIN), 0.0
    while steps < max_steps:
        n = min(chunk, max_steps - steps)
        advance(n)
        steps += n
        report(steps)
        now = steps * dt
        front = dft.front(FRONT_BIN)
        if front > advanced_front:
            advanced_front, advanced_time = front, now
        speed = advanced_front / advanced_time if advanced_time > 0 else 0.0
        stalled = speed > 0 and now - advanced_time > max(5 * period_steps * dt, 4 * FRONT_BIN / speed)
        # a stalled front: the wave has fallen below the motion gate; it goes on at its average speed
        extrapolated = stalled and now >= advanced_time + (target - advanced_front) / speed
        if (front >= target or extrapolated) and now >= earliest:
            arrival = "front" if front >= target else "extrapolated"
            break
    return steps, arrival, advanced_front, advanced_time
