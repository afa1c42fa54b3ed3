"""On-the-fly, gated single-frequency DFT of particle displacements (the paper's Appendix A).

Each particle accumulates C = sum_n Q[n] u[n] exp(-i omega t_n) for both components with O(1)
memory. The gate Q opens for a bulk particle when both (i) the time gate t > x0 / (c0 eps_arr)
and (ii) the motion gate |u| > trigger, on component ``gate_component`` (0 = x as in the
paper; the drive's component for shear waves), have held; it then waits ``delay_periods``
whole drive periods. Wall particles accumulate from the first sample. Only whole periods
count: the sum over the period in progress is kept apart and merged when the period
completes, so at any moment the result spans exactly ``n_cycles`` periods after the onset.
The steady-state amplitude and phase are A = 2 |C / n| and phi = arg(C / n), so that u(t) = A cos(omega t + phi).

Samples may be taken every ``stride`` time steps; a period must hold a whole number of
samples (``period_steps`` divisible by ``stride``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from jns.errors import JnsError


@dataclass
class GatedDFT:
    """Accumulators for ``x0.size`` particles; feed :meth:`add` with displacements (n, 2)."""

    x0: np.ndarray
    omega: float
    dt: float
    c0: float
    trigger: float
    wall: np.ndarray
    stride: int = 1
    eps_arrival: float = 1.2
    delay_periods: int = 3
    gate_component: int = 0
    period_steps: int = field(init=False)
    onset_step: np.ndarray = field(init=False)
    n_cycles: np.ndarray = field(init=False)

    def __post_init__(self):
        self.period_steps = round(2 * math.pi / (self.omega * self.dt))
        if self.period_steps % self.stride:
            raise JnsError(f"a drive period of {self.period_steps} steps is not a multiple of the sampling stride {self.stride}")
        n = len(self.x0)
        self.arrival_step = np.where(self.wall, 0, np.floor(self.x0 / (self.c0 * self.eps_arrival * self.dt))).astype(np.int64)
        self.triggered = self.wall.copy()
        self.onset_step = np.where(self.wall, 0, -1).astype(np.int64)  # -1: not yet open
        self._complete = np.zeros((n, 2), dtype=complex)
        self._current = np.zeros((n, 2), dtype=complex)
        self.n_cycles = np.zeros(n, dtype=np.int64)

    def add(self, step: int, displacement: np.ndarray) -> None:
        """Accumulate the sample at time step ``step`` (t = step dt); ``step`` a multiple of stride."""
        waiting = self.onset_step < 0
        if waiting.any():
            self.triggered |= np.abs(displacement[:, self.gate_component]) > self.trigger
            opens = waiting & self.triggered & (step > self.arrival_step)
            # onset after the delay, rounded up to a sampled step
            onset = step + self.delay_periods * self.period_steps
            self.onset_step[opens] = onset + (-onset) % self.stride
        active = (self.onset_step >= 0) & (step >= self.onset_step)
        if not active.any():
            return
        phasor = np.exp(-1j * self.omega * step * self.dt)
        self._current[active] += displacement[active] * phasor
        # a period completes when the next sample would start a new one
        done = active & ((step + self.stride - self.onset_step) % self.period_steps == 0)
        self._complete[done] += self._current[done]
        self._current[done] = 0
        self.n_cycles[done] += 1

    def front(self) -> float:
        """The largest x0 past the motion gate so far."""
        return float(self.x0[self.triggered].max()) if self.triggered.any() else 0.0

    def coefficients(self) -> np.ndarray:
        """C / n per particle and component over the completed periods (NaN where none)."""
        samples = self.n_cycles * (self.period_steps // self.stride)
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(samples[:, None] > 0, self._complete / samples[:, None], np.nan + 0j)

    def amplitude_phase(self) -> tuple[np.ndarray, np.ndarray]:
        coefficient = self.coefficients()
        return 2 * np.abs(coefficient), np.angle(coefficient)
