"""The requests of the jns commands: each command's parameters, checked in one place.

One frozen dataclass per command: :class:`PackingRequest` (``jns packing``),
:class:`ModesRequest` (``jns modes``), :class:`WaveRequest` (``jns wave``),
:class:`SpectrumRequest` (``jns spectrum``), :class:`ImportRequest` (``jns import``) and
:class:`FcRequest` (``jns fc``). Its constructor runs every check of the request that needs no
packing, and raises :class:`jns.errors.JnsError` (one line) at the first refusal, before
anything is read or allocated. The command line builds it with ``from_args`` (the parsed
arguments; the pairing of ``--out`` with the runs is checked there), a workflow config with
``from_run`` (the config and one of its runs, :mod:`jns.plan`; ``from_entry``: an imported file),
Python with the constructor; the same request compares equal whichever way it was built.

What needs the packing is a method of the request, given the packing's numbers: the command
passes its file's, :mod:`jns.config` the packing it plans, before that exists (``check_size``:
memory and time; ``check_drives`` and ``check_band``: the highest frequency;
``ImportRequest.declare``: what a study declares of an imported file). From Python::

    request = WaveRequest(["shear"], [(0.1, 0.5)], tiles=4, solver="frequency")
    request.check_size(packing.n, float(packing.box[0]))
    sweep = run_sweep(packing, request.polarizations, request.drives, request.settings())
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from jns.analysis.physical import Sediment
from jns.errors import JnsError
from jns.modes.spectrum import BROADENING
from jns.waves.protocol import PROTOCOL

SOLVERS = ("lammps", "frequency")  # jns wave --solver


def _tuple(values) -> tuple:
    """``values`` as a tuple; one value (a number, a string) as a tuple of one."""
    if isinstance(values, str) or not isinstance(values, Iterable):
        return (values,)
    return tuple(values)


def _set(request, name: str, value) -> None:
    object.__setattr__(request, name, value)  # a frozen dataclass's own normalisation


@dataclass(frozen=True)
class PackingRequest:
    """``jns packing``: ``n`` disks (``dim`` 3: spheres) at the target P_hat ``p_hat`` from the
    random ``seed``, in a periodic box with L_x = ``aspect`` L_y.

    Refused: a dimension other than 2 or 3, a seed outside [0, 2^63 - 1], N odd or outside
    [MIN_PARTICLES, MAX_DISKS], P_hat outside [P_HAT_MIN, 0.5], an aspect below 1 or one whose
    box is narrower than MIN_WIDTH (:mod:`jns.packings.generator`'s request limits).
    """

    n: int
    p_hat: float
    seed: int
    aspect: float = 1.0
    dim: int = 2

    def __post_init__(self):
        import numpy as np

        from jns.laws import box_for, particle_measure
        from jns.packings.generator import MAX_DISKS, MAX_SEED, MIN_PARTICLES, MIN_WIDTH, P_HAT_MIN
        from jns.packings.physics import bidisperse_diameters, phi_guess
        from jns.space import DIMENSIONS

        n, p_hat, seed, aspect, dim = self.n, self.p_hat, self.seed, self.aspect, self.dim
        if isinstance(dim, bool) or dim not in DIMENSIONS:
            raise JnsError(f"the dimension must be 2 (disks) or 3 (spheres), got {dim!r}")
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed <= MAX_SEED:
            raise JnsError(f"the seed must be an integer from 0 to 2^63 - 1, got {seed!r}")
        fewest, particles = MIN_PARTICLES[dim], "disks" if dim == 2 else "spheres"
        if (
            isinstance(n, bool)
            or not isinstance(n, (int, np.integer))
            or n < fewest
            or n % 2
            or n > MAX_DISKS
        ):
            raise JnsError(
                f"N must be an even integer from {fewest} to {MAX_DISKS:.0e}"
                f"{'' if dim == 2 else ' in 3D'}, got {n!r}"
            )
        if not (P_HAT_MIN <= p_hat <= 0.5):
            raise JnsError(f"P_hat must lie in [{P_HAT_MIN:g}, 0.5], got {p_hat!r}")
        if not (np.isfinite(aspect) and aspect >= 1.0):
            raise JnsError(f"the aspect ratio L_x / L_y must be >= 1, got {aspect!r}")
        width = box_for(particle_measure(bidisperse_diameters(n), dim), phi_guess(p_hat, dim), aspect, dim)[1]
        if width < MIN_WIDTH:  # the width falls as aspect^(-1/dim)
            raise JnsError(
                f"aspect {aspect!r} makes a box {width:.3g} d wide for {n} {particles}: it must be at least "
                f"{MIN_WIDTH:g} d (aspect at most about {aspect * (width / MIN_WIDTH) ** dim:.3g})"
            )

    @classmethod
    def from_args(cls, args) -> PackingRequest:
        """The request of ``jns packing``'s parsed arguments."""
        return cls(args.n, args.p_hat, args.seed, args.aspect, args.dim)

    @classmethod
    def from_run(cls, run: dict) -> PackingRequest:
        """The packing of a config's run (:mod:`jns.plan`): N x aspect particles, of its aspect
        and dimension (``dim``, default 2)."""
        aspect = run.get("aspect", 1)
        return cls(run["N"] * aspect, run["P_hat"], run["seed"], float(aspect), run.get("dim", 2))


@dataclass(frozen=True)
class ModesRequest:
    """``jns modes``: the damped modes of a packing at each contact damping of ``gamma_hat``
    (one solve each), by ``method`` (:data:`jns.modes.solve.METHODS`), below ``omega_max``
    (contour), with the models ``springs`` and ``dashpots`` (:mod:`jns.matrices`); ``vectors``:
    every mode's eigenvector kept.

    Refused: a gamma_hat outside [0, GAMMA_HAT_MAX], omega_max not finite and > 0, an unknown
    method, spring or dashpot model.
    """

    gamma_hat: tuple[float, ...]
    omega_max: float = 0.1
    method: str = "auto"
    springs: str = "unstressed"
    vectors: bool = False
    dashpots: str = "full"

    def __post_init__(self):
        from jns.matrices import check_dashpots, check_gamma_hat, check_springs
        from jns.modes.solve import METHODS

        _set(self, "gamma_hat", _tuple(self.gamma_hat))
        for gamma_hat in self.gamma_hat:
            check_gamma_hat(gamma_hat)
        if not self.omega_max > 0 or not math.isfinite(self.omega_max):
            raise JnsError(f"omega_max must be a finite number > 0, got {self.omega_max!r}")
        if self.method not in METHODS:
            raise JnsError(f"unknown method {self.method!r}: choose one of {', '.join(METHODS)}")
        check_springs(self.springs)
        check_dashpots(self.dashpots)

    @classmethod
    def from_args(cls, args) -> ModesRequest:
        """The request of ``jns modes``'s parsed arguments: distinct dampings, one --out each."""
        if len(args.out) != len(args.gamma_hat) or len(set(args.gamma_hat)) != len(args.gamma_hat):
            raise JnsError(
                f"give distinct --gamma-hat values and one --out for each: {len(args.gamma_hat)} gamma_hat, "
                f"{len(args.out)} output(s)"
            )
        return cls(args.gamma_hat, args.omega_max, args.method, args.springs, args.vectors, args.dashpots)

    @classmethod
    def from_run(cls, config: dict, run: dict, pictures: bool = False) -> ModesRequest:
        """The request of the job of a config's modes run (:mod:`jns.plan`), or of a mode
        picture's (``pictures``: :func:`jns.plan.picture_runs`, a dense solve with eigenvectors)."""
        m = config["modes"]
        if pictures:
            return cls(run["gamma_hat"], method="dense", springs=m["springs"], vectors=True)
        return cls(run["gamma_hat"], m["omega_max"], "auto", m["springs"])

    def check_size(self, n: int, dim: int = 2, memory=None, planned: bool = False) -> float:
        """Refuse solves on ``n`` particles in ``dim`` dimensions that cannot run in ``memory``
        bytes (``planned``: a config's, before its packing exists;
        :func:`jns.modes.solve.check_modes_size`, each solve alone: they run one at a time);
        the estimated seconds of them all."""
        from jns.modes.solve import check_modes_size

        seconds = check_modes_size(n, self.method, self.omega_max, self.vectors, memory, planned, dim)
        return len(self.gamma_hat) * seconds


@dataclass(frozen=True)
class WaveRequest:
    """``jns wave``: waves of each of ``polarizations`` (:data:`jns.space.POLARIZATIONS`) at
    each (gamma_hat, omega_hat) of ``drives``, in a channel of ``tiles`` tiles (or "auto"), with
    the models ``springs`` and ``dashpots``, the largest time step ``dt``, the ``solver``
    (:data:`SOLVERS`) and the phase unwrapping ``unwrap`` (:data:`jns.waves.fits.UNWRAP_MODES`).

    Refused: an unknown polarization (a name, or an axis of 3D: 2 is the second shear; an
    axis the packing lacks, when it is read), a gamma_hat outside [0, GAMMA_HAT_MAX], omega_hat not > 0
    or at or above OMEGA_HAT_MAX (no disk network reaches it), tiles not an integer >= 1 or
    "auto", an unknown spring model, dt not > 0, a LAMMPS drive period of more than
    MAX_PERIOD_STEPS steps, an unknown unwrapping, solver or dashpot model, and dashpots other
    than full in LAMMPS (:mod:`jns.waves.limits`).
    """

    polarizations: tuple[str | int, ...]
    drives: tuple[tuple[float, float], ...]
    tiles: int | str = "auto"
    springs: str = "unstressed"
    dashpots: str = "full"
    dt: float = PROTOCOL.dt
    solver: str = "lammps"
    unwrap: str = "slabs"

    def __post_init__(self):
        from jns.matrices import check_dashpots, check_gamma_hat, check_springs
        from jns.space import DIMENSIONS, polarization_axis
        from jns.waves.fits import UNWRAP_MODES
        from jns.waves.limits import MAX_PERIOD_STEPS, OMEGA_HAT_MAX

        _set(self, "polarizations", _tuple(self.polarizations))
        if not all(isinstance(drive, Iterable) and len(tuple(drive)) == 2 for drive in _tuple(self.drives)):
            raise JnsError(f"drives are (gamma_hat, omega_hat) pairs, got {self.drives!r}")
        _set(self, "drives", tuple(tuple(drive) for drive in self.drives))
        for polarization in self.polarizations:  # an axis the packing lacks: jns wave, on reading it
            polarization_axis(polarization, max(DIMENSIONS))
        for gamma_hat, omega_hat in self.drives:
            check_gamma_hat(gamma_hat)
            if not math.isfinite(omega_hat) or omega_hat <= 0:
                raise JnsError(f"omega_hat must be > 0, got {omega_hat}")
            if omega_hat >= OMEGA_HAT_MAX:
                raise JnsError(
                    f"omega_hat {omega_hat:g} is above {OMEGA_HAT_MAX:.3g}, the highest frequency any disk "
                    "network can have: no wave propagates"
                )
        tiles, dt = self.tiles, self.dt
        if tiles != "auto" and (isinstance(tiles, bool) or not isinstance(tiles, int) or tiles < 1):
            raise JnsError(f"tiles must be an integer >= 1 or 'auto', got {tiles!r}")
        check_springs(self.springs)
        if not math.isfinite(dt) or dt <= 0:
            raise JnsError(f"the time step must be > 0, got {dt}")
        for _, omega_hat in self.drives:
            if self.solver == "lammps" and not 2 * math.pi / omega_hat / dt <= MAX_PERIOD_STEPS:
                raise JnsError(
                    f"a drive period of omega_hat {omega_hat} at time step {dt} takes more than "
                    f"{MAX_PERIOD_STEPS:.0e} steps: raise omega_hat or dt"
                )
        if self.unwrap not in UNWRAP_MODES:
            raise JnsError(f"unknown unwrap mode {self.unwrap!r}: choose slabs or particles")
        if self.solver not in SOLVERS:
            raise JnsError(f"unknown solver {self.solver!r}: choose lammps or frequency")
        check_dashpots(self.dashpots)
        if self.dashpots != "full" and self.solver == "lammps":
            raise JnsError(
                "--dashpots normal needs --solver frequency: the LAMMPS bond style has the full dashpots"
            )

    @classmethod
    def from_args(cls, args) -> WaveRequest:
        """The request of ``jns wave``'s parsed arguments: --gamma-hat and --omega-hat pair up
        into distinct drives, and each drive has one --out per (distinct) polarization."""
        if len(args.gamma_hat) != len(args.omega_hat):
            raise JnsError(
                f"give one --gamma-hat per --omega-hat (the runs are their pairs): {len(args.gamma_hat)} "
                f"gamma_hat, {len(args.omega_hat)} omega_hat"
            )
        drives = list(zip(args.gamma_hat, args.omega_hat))
        polarizations = args.polarization
        if len(args.out) != len(drives) * len(polarizations) or len(set(polarizations)) != len(polarizations):
            raise JnsError(
                f"give one --out per polarization for each (gamma_hat, omega_hat) pair: "
                f"{len(drives)} pair(s) x {len(polarizations)} polarization(s) "
                f"({' '.join(map(str, polarizations))}), {len(args.out)} output(s)"
            )
        if len(set(drives)) != len(drives):
            raise JnsError("the (gamma_hat, omega_hat) pairs must be distinct")
        return cls(
            polarizations, drives, args.tiles, args.springs, args.dashpots, args.dt, args.solver, args.unwrap
        )

    @classmethod
    def from_run(cls, config: dict, run: dict) -> WaveRequest:
        """The request of a config's wave run (:mod:`jns.plan`): its drive omega_hat = ratio omega_c."""
        from jns.plan import wave_omega_hat

        c = config["waves"]
        drive = (run["gamma_hat"], wave_omega_hat(run["P_hat"], run["ratio"]))
        return cls(
            run["polarization"],
            [drive],
            c["tiles"],
            c["springs"],
            "full",
            c["dt"],
            run["solver"],
            c["unwrap"],
        )

    @property
    def runs(self) -> list[tuple[tuple[float, float], str]]:
        """Every (drive, polarization), in the order of ``jns wave --out``."""
        return [(drive, polarization) for drive in self.drives for polarization in self.polarizations]

    def settings(self):
        """The :class:`jns.waves.run.Settings` of the runs."""
        from jns.waves.run import Settings

        protocol = dataclasses.replace(PROTOCOL, dt=self.dt)
        return Settings(self.tiles, self.springs, self.dashpots, self.solver, self.unwrap, protocol)

    def check_size(self, n_tile: float, tile_length: float, memory=None) -> None:
        """Refuse a drive whose longest channel, from a tile of ``n_tile`` particles and length
        ``tile_length``, would not fit in ``memory`` bytes (default: this machine's;
        :func:`jns.waves.limits.channel_particles`)."""
        from jns.waves.limits import channel_particles, check_channel_particles

        for _, omega_hat in self.drives:
            check_channel_particles(channel_particles(n_tile, tile_length, omega_hat, self.tiles), memory)

    def check_drives(self, limits: Callable[[float], tuple[float, float]] | None = None) -> None:
        """Refuse a drive at or above the highest frequency, or an unstable time step, of the
        network limits ``limits(gamma_hat)``, (omega_max, dt_stable); None: those of every packing
        jns packing makes, for a config's run before its packing exists
        (:func:`jns.waves.limits.check_drive`)."""
        from jns.waves.limits import check_drive, planned_limits

        dt = self.dt if self.solver == "lammps" else None
        for gamma_hat, omega_hat in self.drives:
            if limits is None:
                check_drive(gamma_hat, omega_hat, dt, planned_limits(gamma_hat), planned=True)
            else:
                check_drive(gamma_hat, omega_hat, dt, limits(gamma_hat))


@dataclass(frozen=True)
class SpectrumRequest:
    """``jns spectrum``: the response of a periodic packing at the contact damping ``gamma_hat``
    to plane-wave forces of each of ``polarizations``, every wavevector up to ``k_max``, at the
    frequencies ``omega`` (None: the default grid), with the models ``springs`` and ``dashpots``
    and the line broadening epsilon ``broadening`` (:mod:`jns.modes.spectrum`).

    Refused: a gamma_hat outside [0, GAMMA_HAT_MAX], a broadening outside [0, BROADENING_MAX),
    gamma_hat = 0 without broadening, an unknown polarization, k_max outside (0, K_MAX], a
    frequency not finite and > 0, an unknown spring or dashpot model.
    """

    gamma_hat: float
    polarizations: tuple[str | int, ...]
    k_max: float = 1.0
    omega: tuple[float, ...] | None = None
    springs: str = "unstressed"
    dashpots: str = "full"
    broadening: float = BROADENING

    def __post_init__(self):
        from jns.matrices import check_dashpots, check_gamma_hat, check_springs
        from jns.modes.spectrum import BROADENING_MAX, K_MAX
        from jns.space import DIMENSIONS, polarization_axis

        _set(self, "polarizations", _tuple(self.polarizations))
        if self.omega is not None:
            _set(self, "omega", _tuple(self.omega))
        broadening, k_max = self.broadening, self.k_max
        check_gamma_hat(self.gamma_hat)
        if not (math.isfinite(broadening) and 0 <= broadening < BROADENING_MAX):
            raise JnsError(f"broadening must be in [0, {BROADENING_MAX:g}), got {broadening}")
        if self.gamma_hat == 0 and broadening == 0:
            raise JnsError("gamma_hat = 0 needs broadening > 0 (else the spectrum is a sum of delta peaks)")
        for polarization in self.polarizations:  # an axis the packing lacks: measure_spectra
            polarization_axis(polarization, max(DIMENSIONS))
        if not (math.isfinite(k_max) and 0 < k_max <= K_MAX):
            raise JnsError(
                f"k_max must be in (0, 2 pi] (no wave shorter than one disk diameter), got {k_max}"
            )
        if self.omega is not None and not all(math.isfinite(w) and w > 0 for w in self.omega):
            raise JnsError("every --omega must be a finite number > 0")
        check_springs(self.springs)
        check_dashpots(self.dashpots)

    @classmethod
    def from_args(cls, args) -> SpectrumRequest:
        """The request of ``jns spectrum``'s parsed arguments: distinct polarizations, one --out each."""
        polarizations = args.polarization
        if len(args.out) != len(polarizations) or len(set(polarizations)) != len(polarizations):
            raise JnsError(
                f"give distinct polarizations and one --out for each: {' '.join(map(str, polarizations))}, "
                f"{len(args.out)} output(s)"
            )
        return cls(
            args.gamma_hat,
            polarizations,
            args.k_max,
            args.omega,
            args.springs,
            args.dashpots,
            args.broadening,
        )

    @classmethod
    def from_run(cls, config: dict, run: dict) -> SpectrumRequest:
        """The request of a config's spectrum run (:mod:`jns.plan`): the default frequencies."""
        s = config["spectra"]
        springs, broadening = config["modes"]["springs"], s.get("broadening", BROADENING)
        return cls(
            run["gamma_hat"], run["polarization"], s["k_max"], None, springs, run["dashpots"], broadening
        )

    def check_size(self, n: int, box, memory=None) -> float:
        """Refuse a spectrum of ``n`` particles in ``box`` without a wavevector up to k_max, or
        beyond half of ``memory`` bytes (default: this machine's;
        :func:`jns.modes.spectrum.check_spectrum_size`); its estimated seconds."""
        from jns.modes.spectrum import FREQUENCIES, check_spectrum_size

        frequencies = FREQUENCIES if self.omega is None else len(self.omega)
        return check_spectrum_size(
            n, box, self.k_max, frequencies, memory, polarizations=len(self.polarizations)
        )

    def check_band(self, omega_top: float) -> None:
        """Refuse a frequency of ``omega`` outside the band of a network of highest frequency
        ``omega_top`` (:func:`jns.modes.spectrum.check_frequencies`)."""
        from jns.modes.spectrum import check_frequencies

        if self.omega is not None:
            check_frequencies(self.omega, omega_top)


@dataclass(frozen=True)
class ImportRequest:
    """``jns import``: a source file read as ``format`` (:data:`jns.packings.sources.FORMATS`;
    None: from its name and content), a table's periodic ``box`` (LX, LY), and what a study
    declares of it (None: nothing): its ``sha256``, ``n`` disks (rattlers included), its P_hat
    ``p_hat`` and the ``seed`` the study indexes it by, its box's ``aspect`` L_x / L_y and its
    repeat length along x ``x_period`` (:meth:`declare`).

    Refused: a sha256 that is not 64 hexadecimal digits, an aspect or x_period not finite and
    > 0, a P_hat outside (0, 0.5], a seed below 0.
    """

    format: str | None = None
    box: tuple[float, float] | None = None
    sha256: str | None = None
    n: int | None = None
    p_hat: float | None = None
    seed: int | None = None
    aspect: float | None = None
    x_period: float | None = None

    def __post_init__(self):
        from jns.packings.sources import pinned_sha256

        if self.box is not None:
            _set(self, "box", tuple(self.box))
        if self.sha256 is not None:
            pinned_sha256(self.sha256)
        for given, option in ((self.aspect, "--aspect"), (self.x_period, "--x-period")):
            if given is not None and not (math.isfinite(given) and given > 0):
                raise JnsError(f"{option} must be positive, got {given}")
        if self.p_hat is not None and not (math.isfinite(self.p_hat) and 0 < self.p_hat <= 0.5):
            raise JnsError(f"--p-hat must be in (0, 0.5], got {self.p_hat}")
        if self.seed is not None and self.seed < 0:
            raise JnsError(f"--seed must be >= 0, got {self.seed}")

    @classmethod
    def from_args(cls, args) -> ImportRequest:
        """The request of ``jns import``'s parsed arguments."""
        declared = (args.sha256, args.n, args.p_hat, args.seed, args.aspect, args.x_period)
        return cls(args.format, args.box, *declared)

    @classmethod
    def from_entry(cls, entry: dict) -> ImportRequest:
        """The request of a config's imported file (an ``imported_packings.files`` entry)."""
        declared = (entry["N"], entry["P_hat"], entry.get("seed"), entry.get("aspect"), entry.get("x_period"))
        return cls(entry.get("format"), None, entry["sha256"], *declared)

    def declare(self, packing) -> None:
        """Check the imported ``packing`` against the declarations and record the study's index
        of it (:func:`jns.packings.sources.declare`)."""
        from jns.packings.sources import declare

        declare(packing, self.n, self.p_hat, self.seed, self.aspect, self.x_period)


@dataclass(frozen=True)
class FcRequest:
    """``jns fc``: the crossover frequency f_c of the ``sediment``
    (:class:`jns.analysis.physical.Sediment`) by the contact law's ``prefactor``
    (:data:`jns.analysis.physical.PREFACTORS`).

    Refused: a property of the sediment out of its range, an unknown prefactor, and a sediment
    whose P_hat is outside (0, 0.5], where the contact law of the paper does not hold.
    """

    sediment: Sediment = Sediment()
    prefactor: str = "paper"

    def __post_init__(self):
        from jns.analysis.physical import crossover_frequency, sediment_p_hat

        f_c = crossover_frequency(self.sediment, self.prefactor)
        p_hat = sediment_p_hat(self.sediment, self.prefactor)
        if not (0 < p_hat <= 0.5 and math.isfinite(f_c) and f_c > 0):
            raise JnsError(
                f"this sediment's P_hat = {p_hat:.3g} is outside (0, 0.5]: the contact law of the paper "
                "does not hold there"
            )

    @classmethod
    def from_args(cls, args) -> FcRequest:
        """The request of ``jns fc``'s parsed arguments."""
        properties = (args.diameter, args.wave_speed, args.young_modulus, args.poisson_ratio)
        return cls(Sediment(*properties, args.buoyant_density, args.depth), args.prefactor)
