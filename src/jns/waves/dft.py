"""On-the-fly, gated single-frequency DFT of particle displacements (the paper's Appendix A).

Each particle accumulates C = sum_n Q[n] u[n] exp(-i omega t_n) for each of its ``dim``
components (x, y[, z]) with O(1) memory. The gate Q opens for a bulk particle at the first sample where both (i) the time gate
t > x0 / (c0 eps_arr) and (ii) the motion gate |u| > trigger, on component ``gate_component``
(0 = x as in the paper; the drive's component for shear waves), hold simultaneously (motion
before the time gate, from the fast transient launched at t = 0, does not count); it then
waits ``delay_periods`` whole drive periods. Wall particles accumulate from the first sample. Only whole periods
count: the sum over the period in progress is kept apart and merged when the period
completes, so at any moment the result spans exactly ``n_cycles`` periods after the onset.
The steady-state amplitude and phase are A = 2 |C / n| and phi = arg(C / n), so that u(t) = A cos(omega t + phi).

Samples may be taken every ``stride`` time steps; a period must hold a whole number of
samples (``period_steps`` divisible by ``stride``): :func:`drive_timing` chooses the time step
and stride so that it does, and so that the period is exactly 2 pi / omega.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from jns.errors import JnsError


def drive_timing(omega: float, dt_max: float, samples_per_period: int = 32) -> tuple[float, int, int]:
    """(dt, stride, period_steps): the largest dt <= ``dt_max`` with a drive period of exactly
    ``period_steps`` steps, sampled every ``stride`` steps, at least ``samples_per_period``
    times a period (or every step when the period is shorter)."""
    period = 2 * math.pi / omega
    stride = max(1, math.floor(period / (dt_max * samples_per_period)))
    period_steps = stride * math.ceil(period / (dt_max * stride))
    return period / period_steps, stride, period_steps


@dataclass
class GatedDFT:
    """Accumulators for ``x0.size`` particles; feed :meth:`add` with displacements (n, ``dim``)."""

    x0: np.ndarray
    omega: float
    dt: float
    c0: float
    trigger: float
    wall: np.ndarray
    delay_periods: int  # jns.waves.protocol.Protocol.n_delay
    stride: int = 1
    eps_arrival: float = 1.2
    gate_component: int = 0
    dim: int = 2
    period_steps: int = field(init=False)
    onset_step: np.ndarray = field(init=False)
    n_cycles: np.ndarray = field(init=False)

    def __post_init__(self):
        self.period_steps = round(2 * math.pi / (self.omega * self.dt))
        if self.period_steps % self.stride:
            raise JnsError(
                f"a drive period of {self.period_steps} steps is not a multiple of the sampling stride {self.stride}"
            )
        n = len(self.x0)
        self.arrival_step = np.where(
            self.wall, 0, np.floor(self.x0 / (self.c0 * self.eps_arrival * self.dt))
        ).astype(np.int64)
        self.onset_step = np.where(self.wall, 0, -1).astype(np.int64)  # -1: not yet open
        self.last_step = -1
        self._n_waiting = int((self.onset_step < 0).sum())
        self._period_end = np.where(self.wall, self.period_steps - self.stride, -1).astype(np.int64)
        self.open_step = self.onset_step.copy()  # when the gates opened (onset minus the delay)
        self._complete = np.zeros((n, self.dim), dtype=complex)
        self._current = np.zeros((n, self.dim), dtype=complex)
        self.n_cycles = np.zeros(n, dtype=np.int64)

    def add(self, step: int, displacement: np.ndarray) -> None:
        """Accumulate the sample at time step ``step`` (t = step dt); ``step`` a multiple of stride.

        A step already accumulated is ignored (LAMMPS calls back again at the start of each run).
        """
        if step <= self.last_step:
            return
        self.last_step = step
        if self._n_waiting:
            waiting = self.onset_step < 0
            moving = np.abs(displacement[:, self.gate_component]) > self.trigger
            opens = waiting & moving & (step > self.arrival_step)
            if opens.any():
                self.open_step[opens] = step
                # onset after the delay, rounded up to a sampled step
                onset = step + self.delay_periods * self.period_steps
                self.onset_step[opens] = onset + (-onset) % self.stride
                self._period_end[opens] = self.onset_step[opens] + self.period_steps - self.stride
                self._n_waiting -= int(opens.sum())
        active = (self.onset_step >= 0) & (step >= self.onset_step)
        if not active.any():
            return
        # masked in place (where=), not fancy-indexed: this runs at every sample
        phasor = np.exp(-1j * self.omega * step * self.dt)
        np.add(self._current, displacement * phasor, out=self._current, where=active[:, None])
        done = active & (self._period_end == step)  # the last sample of a period
        if done.any():
            np.add(self._complete, self._current, out=self._complete, where=done[:, None])
            np.copyto(self._current, 0, where=done[:, None])
            self.n_cycles[done] += 1
            self._period_end[done] += self.period_steps

    @property
    def opened(self) -> np.ndarray:
        """Particles whose gates have opened (the wall's from the start)."""
        return self.onset_step >= 0

    def front(self, bin_width: float = 2.0) -> float:
        """How far the wave has arrived: the far edge of the run of ``bin_width`` bins in x0,
        from the wall on, in which at least half the particles have opened their gates."""
        bins = np.floor((self.x0 - self.x0.min()) / bin_width).astype(np.int64)
        count = np.bincount(bins)
        opened = np.bincount(bins, weights=self.opened)
        behind = (count == 0) | (opened >= 0.5 * count)
        n_behind = behind.size if behind.all() else int(np.argmin(behind))
        return float(self.x0.min() + n_behind * bin_width)

    def coefficients(self) -> np.ndarray:
        """C / n per particle and component over the completed periods (NaN where none)."""
        samples = self.n_cycles * (self.period_steps // self.stride)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(samples[:, None] > 0, self._complete / samples[:, None], np.nan + 0j)

    def amplitude_phase(self) -> tuple[np.ndarray, np.ndarray]:
        coefficient = self.coefficients()
        return 2 * np.abs(coefficient), np.angle(coefficient)
