"""The ``jns`` command line. Bad input exits with status 2 and one line on stderr."""

from __future__ import annotations

import argparse
import math
import os
import signal
import sys
import threading
import time

import numpy as np

from jns.errors import JnsError
from jns.interrupts import in_child
from jns.modes.spectrum import BROADENING
from jns.waves.protocol import PROTOCOL


class _StoreOnce(argparse._StoreAction):
    """An option's value, refused when the option is given twice (argparse keeps the last)."""

    def __call__(self, parser, namespace, values, option_string=None):
        given = namespace.__dict__.setdefault("_given", set())
        if self.dest in given:
            parser.error(f"{'/'.join(self.option_strings)} given twice: give it once")
        given.add(self.dest)
        super().__call__(parser, namespace, values, option_string)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not argparse's usage block
        self.exit(2, f"{self.prog}: error: {message}\n")

    def add_argument(self, *names, **kwargs):
        if names and names[0].startswith("-") and kwargs.get("action", "store") == "store":
            kwargs["action"] = _StoreOnce
        return super().add_argument(*names, **kwargs)

    def parse_known_args(self, args=None, namespace=None):
        namespace, rest = super().parse_known_args(args, namespace)
        namespace.__dict__.pop("_given", None)
        return namespace, rest


def _progress(line: str) -> None:
    print(line, file=sys.stderr, flush=True)


def _cmd_packing(args) -> None:
    from jns.io import write_packing
    from jns.io.outputs import check_output_paths
    from jns.packings.generator import generate_packing
    from jns.requests import PackingRequest

    request = PackingRequest.from_args(args)
    check_output_paths([args.out])
    start = time.perf_counter()
    packing = in_child(
        generate_packing,
        request.n,
        request.p_hat,
        request.seed,
        aspect=request.aspect,
        dim=request.dim,
        log=_progress,
    )
    config = {
        "command": "packing",
        "N": request.n,
        "P_hat": request.p_hat,
        "seed": request.seed,
        "aspect": request.aspect,
    }
    if request.dim != 2:  # a 2D file's config stays what it was before 3D existed
        config["dim"] = request.dim
    write_packing(packing, args.out, config)
    a = packing.attrs
    _progress(
        f"wrote {args.out}: N {packing.n} (removed {a['n_rattlers_removed']} rattlers), P_hat {a['P_hat']:.6g}, "
        f"phi {a['phi']:.4f}, z {a['z_mean']:.3f}, {time.perf_counter() - start:.1f} s"
    )


def _cmd_modes(args) -> None:
    from jns.io import read_packing, write_modes
    from jns.io.outputs import atomic_outputs, check_output_paths
    from jns.modes.solve import solve_modes
    from jns.packings.physics import packing_record
    from jns.requests import ModesRequest

    request = ModesRequest.from_args(args)
    check_output_paths(args.out, [args.packing])
    packing = read_packing(args.packing)
    seconds = request.check_size(packing.n, packing.dim)  # each solve's memory, their time summed
    if seconds > 60:
        _progress(f"modes: about {seconds / 60:.0f} minutes (jns.plan's estimate)")
    done = []
    # every output or none: a failed solve leaves no file of the batch
    with atomic_outputs(args.out) as temporary:
        for gamma_hat, out, written in zip(request.gamma_hat, args.out, temporary):
            start = time.perf_counter()
            modes, method = in_child(
                solve_modes,
                packing,
                gamma_hat,
                method=request.method,
                omega_max=request.omega_max,
                springs=request.springs,
                keep_vectors=request.vectors,
                log=_progress,
                dashpots=request.dashpots,
            )
            attrs = {
                "gamma_hat": gamma_hat,
                **packing_record(packing),
                "N_particles": packing.n,
                "method": method,
                "springs": request.springs,
                "dashpots": request.dashpots,
                # the window solved (a contour run, or its dense fallback); infinite for a dense run
                "omega_max": (modes.info or {}).get("omega_max", float("inf")),
                "packing_file": str(args.packing),
            }
            config = {
                "command": "modes",
                "packing": str(args.packing),
                "gamma_hat": gamma_hat,
                "method": request.method,
                "omega_max": request.omega_max,
                "springs": request.springs,
                "vectors": request.vectors,
                "dashpots": request.dashpots,
            }
            write_modes(modes, written, attrs, config, packing.n)
            worst = modes.backward_error.max() if len(modes.eigenvalue) else 0
            summary = (
                f"{len(modes.eigenvalue)} modes ({method}), worst backward error {worst:.2e}, "
                f"{time.perf_counter() - start:.1f} s"
            )
            _progress(f"gamma_hat {gamma_hat:g}: {summary}")
            done.append(f"wrote {out}: {summary}")
    for line in done:
        _progress(line)


def _tiles(value: str):
    if value == "auto":
        return value
    try:
        return int(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"tiles must be an integer >= 1 or 'auto', got {value!r}") from None


def _polarization(value: str):
    """A polarization as jns.space.polarization_axis takes it: a name, or an axis by its number."""
    from jns.space import parse_polarization

    return parse_polarization(value)


def _announce_wave_time(packing, request) -> None:
    """Print jns.plan's estimate of a ``jns wave`` call when it is over a minute."""
    from jns.packings.physics import packing_record
    from jns.plan import wave_command_seconds

    wide = packing.n * float(packing.box[1] / packing.box[0])  # a long packing: its width's square
    p_hat = packing_record(packing)["P_hat"]
    if p_hat > 0:  # else no network: the stability check refuses it
        seconds = wave_command_seconds(
            wide,
            p_hat,
            request.drives,
            request.polarizations,
            request.solver,
            request.dt,
            packing.dim,
            request.tiles,
        )
        if seconds > 60:
            _progress(f"wave: about {seconds / 60:.0f} minutes (jns.plan's estimate)")


def _write_wave_run(result, path, polarization, drive, request, packing_file) -> None:
    """Write one run of ``jns wave`` (``result``, its ``polarization`` at ``drive`` of
    ``request``, on the packing ``packing_file``) to ``path``."""
    from jns.io import write_wave

    gamma_hat, omega_hat = drive
    config = {
        "command": "wave",
        "packing": str(packing_file),
        "polarization": polarization,
        "polarizations": " ".join(map(str, request.polarizations)),
        "gamma_hat": gamma_hat,
        "omega_hat": omega_hat,
        "tiles": request.tiles,
        "springs": request.springs,
        "dashpots": request.dashpots,
        "dt": request.dt,
        "solver": request.solver,
        "unwrap": request.unwrap,
    }
    attrs = {
        **result.attrs,
        "packing_file": str(packing_file),
    }
    attrs.pop("wall_seconds")  # kept out of the file so that equal inputs give equal files; printed
    position = result.channel.position
    write_wave(
        path,
        position[:, 0],
        position[:, 1],
        result.amplitude,
        result.phase,
        result.n_cycles,
        result.snapshot,
        result.in_fit,
        attrs,
        config,
        slabs=result.slabs,
        z0=position[:, 2] if position.shape[1] == 3 else None,
    )


def _cmd_wave(args) -> None:
    from jns.io import read_packing
    from jns.io.outputs import atomic_outputs, check_output_paths
    from jns.requests import WaveRequest
    from jns.space import polarization_axis
    from jns.waves.run import run_sweep

    request = WaveRequest.from_args(args)
    check_output_paths(args.out, [args.packing])
    packing = read_packing(args.packing)
    for polarization in request.polarizations:  # the axis 2 (the second shear) is 3D's
        polarization_axis(polarization, packing.dim)
    request.check_size(packing.n, float(packing.box[0]))
    _announce_wave_time(packing, request)
    drives, outputs = request.drives, dict(zip(request.runs, args.out))
    # every output or none: a failed run leaves no file of the sweep
    done = []
    with atomic_outputs(args.out) as temporary:
        written = dict(zip(args.out, temporary))
        sweep = run_sweep(packing, request.polarizations, drives, request.settings(), progress=_progress)
        for index, results in sweep:
            for polarization in request.polarizations:
                result, out = results[polarization], outputs[drives[index], polarization]
                _write_wave_run(result, written[out], polarization, drives[index], request, args.packing)
                a = result.attrs
                done.append(
                    f"wrote {out}: alpha_hat {a['alpha_hat']:.4g}, k_hat {a['k_hat']:.4g}, c_hat {a['c_hat']:.4g}, "
                    f"R2 {a['r2_amplitude']:.3f}/{a['r2_phase']:.3f}, {a['n_fit']} particles fitted, "
                    f"{a['wall_seconds']:.1f} s"
                )
    for line in done:
        _progress(line)


def _cmd_spectrum(args) -> None:
    from jns.io import read_packing, write_spectrum
    from jns.io.outputs import atomic_outputs, check_output_paths
    from jns.matrices import damping_matrix, spectral_norm, stiffness_matrix
    from jns.modes.spectrum import measure_spectra
    from jns.packings.physics import packing_record
    from jns.requests import SpectrumRequest

    request = SpectrumRequest.from_args(args)
    check_output_paths(args.out, [args.packing])
    packing = read_packing(args.packing)
    seconds = request.check_size(packing.n, packing.box)
    if seconds > 60:
        _progress(f"spectrum: about {seconds / 60:.0f} minutes (jns.plan's estimate)")
    start = time.perf_counter()
    contacts = packing.contacts()
    stiffness = stiffness_matrix(contacts, packing.n, request.springs)
    damping = damping_matrix(contacts, packing.n, request.dashpots)
    omega_top = math.sqrt(spectral_norm(stiffness))
    request.check_band(omega_top)
    results = measure_spectra(
        stiffness,
        damping,
        packing.position,
        packing.box,
        request.gamma_hat,
        request.polarizations,
        request.k_max,
        request.omega,
        omega_top=omega_top,
        progress=_progress,
        broadening=request.broadening,
    )
    # every output or none
    with atomic_outputs(args.out) as temporary:
        for polarization, written in zip(request.polarizations, temporary):
            attrs = {
                "gamma_hat": request.gamma_hat,
                "polarization": polarization,
                **packing_record(packing),
                "N_particles": packing.n,
                "springs": request.springs,
                "dashpots": request.dashpots,
                "k_max": request.k_max,
                "broadening": request.broadening,
                "packing_file": str(args.packing),
            }
            config = {
                "command": "spectrum",
                "packing": str(args.packing),
                "gamma_hat": request.gamma_hat,
                "polarization": polarization,
                "k_max": request.k_max,
                "omega": request.omega,
                "springs": request.springs,
                "dashpots": request.dashpots,
                "broadening": request.broadening,
            }
            write_spectrum(results[polarization], written, attrs, config)
    for polarization, out in zip(request.polarizations, args.out):
        result = results[polarization]
        _progress(
            f"wrote {out}: {int(np.isfinite(result.k).sum())} wavevectors x {len(result.omegas)} frequencies, "
            f"{time.perf_counter() - start:.1f} s"
        )


def _cmd_import(args) -> None:
    from jns.io import write_packing
    from jns.io.outputs import check_output_paths
    from jns.packings.sources import check_sha256, import_packing, read_source
    from jns.requests import ImportRequest

    request = ImportRequest.from_args(args)
    check_output_paths([args.out], [args.source])
    if request.sha256 is not None:
        check_sha256(args.source, request.sha256)
    source = read_source(args.source, request.format, request.box)
    packing = import_packing(source)
    request.declare(packing)
    config = {
        "command": "import",
        "source": str(args.source),
        "format": source.format,
        "box": request.box,
        "sha256": request.sha256,
        "N": request.n,
        "P_hat": request.p_hat,
        "seed": request.seed,
        "aspect": request.aspect,
        "x_period": request.x_period,
    }
    write_packing(packing, args.out, config)
    a = packing.attrs
    own = f", the source's own pressure {a['source_pressure']:.6g}" if "source_pressure" in a else ""
    _progress(
        f"wrote {args.out}: N {packing.n} of {a['n_generated']} ({source.format}; removed "
        f"{a['n_rattlers_removed']} rattlers in {a['rattler_passes']} passes), P_hat {a['P_hat']:.6g} "
        f"(with rattlers {a['source_P_hat']:.6g}{own}), phi {a['phi']:.4f}, z {a['z_mean']:.3f}, "
        f"diameters {packing.diameter.min():g} to {packing.diameter.max():g} d"
        + (
            f", {a['x_copies']} copies of a block {a['x_period']:.6g} d long along x"
            if a["x_copies"] > 1
            else ""
        )
    )


def _cmd_fetch(args) -> None:
    from jns.io.outputs import check_output_paths
    from jns.packings.sources import LOCAL_COPIES, fetch, is_url

    if not is_url(args.url):
        raise JnsError(f"{args.url!r} is not a URL (https://, http:// or file://)")
    check_output_paths([args.out])
    start = time.perf_counter()
    origin = fetch(args.url, args.sha256, args.out, os.environ.get(LOCAL_COPIES) or None)
    _progress(f"wrote {args.out}: from {origin}, sha256 checked, {time.perf_counter() - start:.1f} s")


def _cmd_fc(args) -> None:
    from jns.analysis.physical import PREFACTORS, crossover_frequency, frequency_unit, sediment_p_hat
    from jns.requests import FcRequest

    request = FcRequest.from_args(args)
    sediment, prefactor = request.sediment, request.prefactor
    f_c, p_hat = crossover_frequency(sediment, prefactor), sediment_p_hat(sediment, prefactor)
    print(
        f"P_hat = {p_hat:.4g} (prefactor {prefactor}, "
        f"C = {PREFACTORS[prefactor]:.4g}), omega_c = P_hat^(1/2) = {f_c / frequency_unit(sediment):.4g}"
    )
    print(f"f_c = {f_c:.4g} Hz (omega_hat = 1 is {frequency_unit(sediment):.4g} Hz)")
    other = "hertz" if prefactor == "paper" else "paper"
    print(
        f"with prefactor {other} (C = {PREFACTORS[other]:.4g}): f_c = {crossover_frequency(sediment, other):.4g} Hz"
    )


def _cmd_plan(args) -> None:
    from jns.config import load_config, validate_config
    from jns.plan import plan

    config = load_config(args.config)  # its errors name the file
    try:
        config = validate_config(config)
    except JnsError as err:
        raise JnsError(f"{args.config}: {err}") from None
    rows = plan(config)
    jobs, hours = sum(r["jobs"] for r in rows), sum(r["core_hours"] for r in rows)
    print(f"{args.config}: {jobs} simulation jobs, about {hours:.3g} core-hours (estimates; jns.plan)")
    width = max(18, *(len(r["stage"]) for r in rows))
    print(f"{'stage':<{width}} {'jobs':>6} {'core-hours':>11} {'longest job (h)':>16}")
    for r in rows:
        print(f"{r['stage']:<{width}} {r['jobs']:>6} {r['core_hours']:>11.3g} {r['longest_hours']:>16.3g}")


def _add_packing_command(sub) -> None:
    """The ``jns packing`` subcommand."""
    p = sub.add_parser("packing", help="make a jammed bidisperse packing in LAMMPS")
    p.add_argument(
        "--n",
        type=int,
        required=True,
        help="number of disks (spheres) before rattler removal (even, >= 10; >= 26 in 3D)",
    )
    p.add_argument(
        "--p-hat", type=float, required=True, help="target dimensionless pressure P_hat, in (0, 0.5]"
    )
    p.add_argument("--seed", type=int, required=True, help="random seed of the initial positions")
    p.add_argument(
        "--aspect",
        type=float,
        default=1.0,
        help="box aspect ratio L_x / L_y (L_y = L_z in 3D), >= 1 (default 1: square or cubic)",
    )
    p.add_argument(
        "--dim", type=int, default=2, help="2 (disks, the default) or 3 (spheres in a periodic cube)"
    )
    p.add_argument("--out", required=True, help="output NetCDF file")
    p.set_defaults(func=_cmd_packing)


def _add_modes_command(sub) -> None:
    """The ``jns modes`` subcommand."""
    m = sub.add_parser("modes", help="damped modes of a packing (quadratic eigenvalue problem)")
    m.add_argument("packing", help="packing NetCDF file (position, diameter, box)")
    m.add_argument(
        "--gamma-hat",
        type=float,
        required=True,
        nargs="+",
        help="dimensionless contact damping, >= 0; several: one solve and one --out each",
    )
    m.add_argument(
        "--method", default="auto", help="dense | contour | auto (dense up to N = 500); default auto"
    )
    m.add_argument(
        "--omega-max", type=float, default=0.1, help="contour: modes with omega_hat below this (0.1)"
    )
    m.add_argument("--springs", default="unstressed", help="unstressed (the paper's) | stressed")
    m.add_argument("--vectors", action="store_true", help="also store every mode's eigenvector")
    m.add_argument(
        "--dashpots",
        default="full",
        help="full (relative velocity, the paper's) | normal (normal relative velocity only: the control)",
    )
    m.add_argument("--out", required=True, nargs="+", help="output NetCDF file, one per --gamma-hat")
    m.set_defaults(func=_cmd_modes)


def _add_wave_command(sub) -> None:
    """The ``jns wave`` subcommand."""
    w = sub.add_parser("wave", help="drive a wave into a channel tiled from a packing; fit alpha, k and c")
    w.add_argument("packing", help="packing NetCDF file (the tile)")
    w.add_argument(
        "--polarization",
        required=True,
        nargs="+",
        type=_polarization,
        help="compression | shear | 2 (3D: the second shear, along z), or several (the frequency "
        "solver then shares one channel and factorisation)",
    )
    w.add_argument(
        "--gamma-hat",
        type=float,
        required=True,
        nargs="+",
        help="dimensionless contact damping, >= 0; several: one run per (gamma_hat, omega_hat) pair",
    )
    w.add_argument(
        "--omega-hat",
        type=float,
        required=True,
        nargs="+",
        help="drive frequency omega sqrt(m/kappa), > 0; as many as --gamma-hat",
    )
    w.add_argument(
        "--tiles",
        type=_tiles,
        default="auto",
        help="tiles along x (>= 1) or auto (default: about 20 wavelengths; a long packing is cut to that length)",
    )
    w.add_argument("--springs", default="unstressed", help="unstressed (the paper's) | stressed")
    w.add_argument(
        "--dashpots",
        default="full",
        help="full (relative velocity, the paper's) | normal (control; the frequency solver only)",
    )
    w.add_argument(
        "--dt",
        type=float,
        default=PROTOCOL.dt,
        help=f"largest time step (default {PROTOCOL.dt}) at omega_hat >= {PROTOCOL.dt_omega}, larger below it "
        "(docs/methods.md, Time step); the drive period is a whole number of steps",
    )
    w.add_argument(
        "--solver", default="lammps", help="lammps (time domain, default) | frequency (steady state)"
    )
    w.add_argument(
        "--unwrap",
        default="slabs",
        help="phase unwrapping: slabs (default, 1 d slabs) | particles (particle by particle)",
    )
    w.add_argument(
        "--out",
        required=True,
        nargs="+",
        help="output NetCDF files, for each (gamma_hat, omega_hat) pair one per polarization",
    )
    w.set_defaults(func=_cmd_wave)


def _add_spectrum_command(sub) -> None:
    """The ``jns spectrum`` subcommand."""
    s = sub.add_parser("spectrum", help="line widths of a periodic packing's response to plane-wave forces")
    s.add_argument("packing", help="packing NetCDF file (periodic)")
    s.add_argument("--gamma-hat", type=float, required=True, help="dimensionless contact damping, >= 0")
    s.add_argument(
        "--polarization",
        required=True,
        nargs="+",
        type=_polarization,
        help="compression (along k) | shear (across k) | 2 (3D: the second shear), or several "
        "(one factorisation per frequency)",
    )
    s.add_argument("--k-max", type=float, default=1.0, help="largest wavenumber k d (default 1.0)")
    s.add_argument(
        "--omega",
        type=float,
        nargs="+",
        default=None,
        help="frequencies (default: 300 from 0.05 k_min to 1.5 k_max, log-spaced)",
    )
    s.add_argument("--springs", default="unstressed", help="unstressed (the paper's) | stressed")
    s.add_argument(
        "--dashpots", default="full", help="full (relative velocity, the paper's) | normal (control)"
    )
    s.add_argument(
        "--broadening",
        type=float,
        default=BROADENING,
        help=f"epsilon: every mode's line widened by epsilon omega, taken out of the fit (default {BROADENING})",
    )
    s.add_argument("--out", required=True, nargs="+", help="output NetCDF file, one per --polarization")
    s.set_defaults(func=_cmd_spectrum)


def _add_import_command(sub) -> None:
    """The ``jns import`` subcommand."""
    im = sub.add_parser(
        "import",
        help="import a packing from a MATLAB file, a LAMMPS data file or a table; remove its rattlers",
    )
    im.add_argument(
        "source", help="the file: the authors' .mat layout, a LAMMPS data file, or x y diameter rows"
    )
    im.add_argument(
        "--format", default=None, help="matlab | lammps | table (default: from the file's name and content)"
    )
    im.add_argument(
        "--box",
        type=float,
        nargs=2,
        metavar=("LX", "LY"),
        default=None,
        help="a table's periodic box (else its '# box LX LY' line)",
    )
    im.add_argument("--sha256", default=None, help="refuse the source unless its sha256 is this (hex)")
    im.add_argument(
        "--n",
        type=int,
        default=None,
        help="refuse the source unless it has this many disks (rattlers included)",
    )
    im.add_argument(
        "--p-hat",
        type=float,
        default=None,
        help="the P_hat a study indexes the packing by (omega_c = P_hat^(1/2)); refused unless within 1%% "
        "of the measured one",
    )
    im.add_argument(
        "--seed", type=int, default=None, help="the source's own seed or replicate number, recorded"
    )
    im.add_argument(
        "--aspect",
        type=float,
        default=None,
        help="refuse the source unless its box's L_x / L_y is within 1%% of this (a study's long packing)",
    )
    im.add_argument(
        "--x-period",
        type=float,
        default=None,
        help="refuse the source unless its repeat length along x (the block it is copies of; else L_x) is "
        "within 1%% of this",
    )
    im.add_argument("--out", required=True, help="output NetCDF packing file")
    im.set_defaults(func=_cmd_import)


def _add_fetch_command(sub) -> None:
    """The ``jns fetch`` subcommand."""
    fe = sub.add_parser(
        "fetch", help="download a file (an imported packing's source), written only if its sha256 matches"
    )
    fe.add_argument("url", help="https://, http:// or file:// URL")
    fe.add_argument("--sha256", required=True, help="the file's sha256 (hex)")
    fe.add_argument(
        "--out", required=True, help="where to write it (with $JNS_IMPORT_DIR set: copied from that folder)"
    )
    fe.set_defaults(func=_cmd_fetch)


def _add_fc_command(sub) -> None:
    """The ``jns fc`` subcommand."""
    f = sub.add_parser(
        "fc", help="the crossover frequency f_c of a sediment (SI units; defaults: the paper's sand)"
    )
    f.add_argument("--diameter", type=float, default=200e-6, help="grain diameter d in m (200e-6)")
    f.add_argument("--wave-speed", type=float, default=1700.0, help="measured wave speed c in m/s (1700)")
    f.add_argument("--young-modulus", type=float, default=70e9, help="grain Young's modulus E in Pa (70e9)")
    f.add_argument("--poisson-ratio", type=float, default=0.17, help="grain Poisson ratio nu (0.17)")
    f.add_argument(
        "--buoyant-density", type=float, default=1650.0, help="rho_grain - rho_water in kg/m^3 (1650)"
    )
    f.add_argument("--depth", type=float, default=0.02, help="depth h in m (0.02)")
    f.add_argument(
        "--prefactor",
        default="paper",
        help="paper (C = 3/4, the paper's Eq. for f_c) | hertz (C = 3/sqrt(2), from its stated Hertz law)",
    )
    f.set_defaults(func=_cmd_fc)


def _add_plan_command(sub) -> None:
    """The ``jns plan`` subcommand."""
    pl = sub.add_parser("plan", help="count the simulation jobs of a config and estimate their core-hours")
    pl.add_argument("config", help="a workflow config (YAML), e.g. config/paper.yaml")
    pl.set_defaults(func=_cmd_plan)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="jns", description="Acoustic attenuation in damped jammed disk packings.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for add_command in (
        _add_packing_command,
        _add_modes_command,
        _add_wave_command,
        _add_spectrum_command,
        _add_import_command,
        _add_fetch_command,
        _add_fc_command,
        _add_plan_command,
    ):
        add_command(sub)
    return parser


class Interrupted(KeyboardInterrupt):
    """SIGTERM, raised like Ctrl-C's KeyboardInterrupt so that no partial output survives."""


def _terminate(signum, _frame):
    raise Interrupted(signum)


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    on_main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _terminate) if on_main_thread else None
    try:
        if getattr(args, "out", None):
            from jns.io.outputs import remove_stale_temporaries

            remove_stale_temporaries(args.out if isinstance(args.out, list) else [args.out])
        args.func(args)
    except JnsError as err:
        print(f"jns {args.command}: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as err:
        signum = err.args[0] if isinstance(err, Interrupted) else signal.SIGINT
        print(
            f"jns {args.command}: interrupted by {signal.Signals(signum).name}: nothing written",
            file=sys.stderr,
        )
        return 128 + signum
    except BrokenPipeError:  # stdout closed early (e.g. piped into head): not an error of jns
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    finally:
        if on_main_thread:
            signal.signal(signal.SIGTERM, previous)
    return 0


if __name__ == "__main__":
    sys.exit(main())
