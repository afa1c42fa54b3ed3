"""A wave run from request to result: validation, stability, channel length, measurement.

Conventions (d = m = kappa = 1): the wall's displacement amplitude is A = P_hat / 100 (the
paper's). The protocol of a run, its gates, filters and channel sizing, is one
:class:`Protocol` (``PROTOCOL``: the paper's); the solvers, the DFT and the fits receive it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Protocol:
    """The protocol of a driven wave run (Appendices A and B), thresholds relative to the wall's
    displacement amplitude A (the paper's absolute 1e-6 and 3e-7 at P_hat = 0.1, A = 1e-3, so
    that the filters mean the same at every pressure).

    trigger : the motion gate: a particle's DFT gate opens once |u| > trigger A.
    floor : the amplitude floor of the fits, floor A.
    n_min : particles with fewer whole periods in their DFT window are left out of the fits.
    n_delay : whole periods a particle's window waits after its gates open.
    arrival_fraction : a run ends when the wave has reached this fraction of the channel.
    fit_fraction : the fits keep the first this fraction of the x0 range above the floor.
    fit_wavelengths : ``--tiles auto``: the fit region spans this many wavelengths.
    dt : the largest time step at drive frequencies of ``dt_omega`` and above (from the time-step
        convergence test at omega_hat = 0.3, tests/test_wave_lammps.py).
    dt_omega : below this omega_hat the largest step grows as dt dt_omega / omega_hat (the drive's
        phase per step, omega_hat dt, that the convergence test accepts), to at most half the
        network's stability limit (:func:`jns.waves.limits.drive_time_step`); 0: dt everywhere.
    """

    trigger: float = 1e-3
    floor: float = 3e-4
    n_min: int = 5
    n_delay: int = 3
    arrival_fraction: float = 0.9
    fit_fraction: float = 0.5
    fit_wavelengths: float = 5
    dt: float = 0.05
    dt_omega: float = 0.3


PROTOCOL = Protocol()

# no wave of these networks is this fast (compression: c_hat of about 1 and below); a faster
# fitted phase speed is a failed fit (shear phases mixed with compression), whose wavelength
# would ask for a needlessly long channel
MAX_PHASE_SPEED = 2.0


def drive_amplitude(p_hat: float) -> float:
    return p_hat / 100


def channel_length(
    wavelength: float, alpha_hat: float, amplitude: float, protocol: Protocol = PROTOCOL
) -> float:
    """The channel length --tiles auto asks for, behind a front at the protocol's arrival
    fraction: the shorter of

    * n_min + n_delay periods of accumulation plus a fit region of fit_wavelengths wavelengths
      (the first fit_fraction of the usable range): about 20 wavelengths;
    * the same accumulation plus the whole decay of the amplitude to the floor.
    """
    p = protocol
    accumulate = (p.n_min + p.n_delay) * wavelength
    by_wavelengths = accumulate + p.fit_wavelengths * wavelength / p.fit_fraction
    by_decay = accumulate + (math.log(1 / p.floor) / alpha_hat if alpha_hat > 0 else math.inf)
    return min(by_wavelengths, by_decay) / p.arrival_fraction
