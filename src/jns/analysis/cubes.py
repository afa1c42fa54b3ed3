"""Reduction of per-run files into cubes (xarray Datasets) indexed by P_hat, gamma_hat, N."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import xarray as xr

from jns import laws
from jns.errors import JnsError, SharedCell
from jns.plan import wave_cell
from jns.space import parse_polarization, polarization_axis
from jns.waves.coherent import measure_fields, pool_slabs
from jns.waves.protocol import PROTOCOL
from jns.waves.quality import METHOD_SUFFIX, METHODS, near_bragg, run_filter

MODE_VARIABLES = ("omega_hat", "beta_hat", "backward_error", "participation_ratio")


def _label(cube: xr.Dataset, labels: dict[str, tuple[str, str]]) -> None:
    """Set long_name and units of every variable of ``cube`` named in ``labels``."""
    for name, (long_name, units) in labels.items():
        if name in cube.variables:
            cube[name].attrs.update(long_name=long_name, units=units)


def one_origin(runs: list[dict]) -> None:
    """SharedCell naming a generated and an imported run (``packing_origin`` of
    :func:`jns.packings.physics.packing_record`) if ``runs`` (their attributes) have both: a
    cube indexes packings by N, P_hat and seed, which the two kinds would share silently."""
    origins = [str(a.get("packing_origin", "generated")) for a in runs]
    if len(set(origins)) > 1:
        first = origins.index("generated")
        raise SharedCell(
            "a cube of generated packings and imported ones: their N, P_hat and seed would share cells",
            (first, origins.index("imported")),
        )


def one_dim(runs: list[dict]) -> int:
    """The dimension of runs (their attributes: ``dim``, 2 where missing), or SharedCell naming
    a 2D and a 3D run: a cube is of one dimension (its N, P_hat and seed cells, its laws)."""
    dims = [int(a.get("dim", 2)) for a in runs]
    if len(set(dims)) > 1:
        raise SharedCell(
            "a cube of 2D and 3D runs: a cube is of one dimension", (dims.index(2), dims.index(3))
        )
    return dims[0] if dims else 2


def with_dim(cube: xr.Dataset, dim: int) -> xr.Dataset:
    """``cube`` with its ``dim`` attribute: none in 2D (a 2D cube is what it was before 3D)."""
    if dim != 2:
        cube.attrs["dim"] = dim
    return cube


def cube_dim(*cubes: xr.Dataset | None) -> int:
    """The one dimension of ``cubes`` (their ``dim`` attribute, 2 where missing; None: absent),
    or JnsError when they mix 2D and 3D: no result combines the two silently."""
    dims = {int(cube.attrs.get("dim", 2)) for cube in cubes if cube is not None}
    if len(dims) > 1:
        raise JnsError("cubes of 2D and 3D studies combined: a 3D study's cubes are its own (results/3d/)")
    return dims.pop() if dims else 2


def cube_dim_or_exit(label: str, *cubes: xr.Dataset | None) -> int:
    """:func:`cube_dim` for the workflow's scripts: cubes of 2D and 3D studies together are one
    line (``label``: the script's), in the rule's log and on the console, and exit 1."""
    import sys

    try:
        return cube_dim(*cubes)
    except JnsError as err:
        for stream in (sys.stderr, sys.__stderr__):  # the log, and the console
            print(f"jns {label}: {err}", file=stream)
        raise SystemExit(1) from None


def modes_cube(runs: list[xr.Dataset]) -> xr.Dataset:
    """Every mode of every (packing, gamma_hat) run along one ``mode`` dimension.

    Per-mode coordinates ``P_hat`` (the packing's target pressure, else its measured one),
    ``P_hat_measured``, ``gamma_hat``, ``N`` (nominal), ``N_particles``, ``seed`` and
    ``method`` make any subset one boolean selection away, e.g.
    ``cube.isel(mode=(cube.P_hat == 0.005) & (cube.N == 400))``.
    """
    one_origin([run.attrs for run in runs])
    dim = one_dim([run.attrs for run in runs])
    pieces = []
    for run in runs:
        n = run.sizes["mode"]
        a = run.attrs
        coords = {
            "P_hat": ("mode", np.full(n, float(a.get("P_hat_target", a["P_hat"])))),
            "P_hat_measured": ("mode", np.full(n, float(a["P_hat"]))),
            "gamma_hat": ("mode", np.full(n, float(a["gamma_hat"]))),
            "N": ("mode", np.full(n, int(a["N"]))),
            "N_particles": ("mode", np.full(n, int(a.get("N_particles", a["N"])))),
            "seed": ("mode", np.full(n, int(a.get("packing_seed", -1)))),
            "method": ("mode", np.full(n, str(a["method"]))),
        }
        pieces.append(run[[v for v in MODE_VARIABLES if v in run]].assign_coords(coords).drop_attrs())
    cube = xr.concat(pieces, dim="mode") if pieces else xr.Dataset()
    labels = {
        "P_hat": ("target dimensionless pressure of the packing (imported: its declared P_hat_nominal)", "1"),
        "P_hat_measured": ("measured P_hat = sqrt(2 U_bar / kappa d^2) of the packing", "1"),
        "gamma_hat": ("dimensionless contact damping gamma / sqrt(kappa m)", "1"),
        "N": ("nominal packing size: disks generated (imported: in the source), before rattler removal", "1"),
        "N_particles": ("disks in the packing (rattlers removed)", "1"),
        "seed": ("packing seed (imported: the source's own seed; -1: none)", "1"),
        "method": ("eigensolver: dense or contour", "1"),
    }
    _label(cube, labels)
    for name in MODE_VARIABLES:
        if name in cube and runs:
            cube[name].attrs = dict(runs[0][name].attrs)
    return with_dim(cube, dim)


# a run's cell: its identity as jns.plan plans it (jns.plan.wave_cell), never read back from its file
WAVE_DIMS = ("polarization", "solver", "channel", "N", "seed", "P_hat", "gamma_hat", "omega_over_omega_c")
# the fits that every measurement method makes (jns.waves.quality.METHODS); NaN where a method has none
METHOD_VARIABLES = ("alpha_hat", "k_hat", "c_hat", "r2_amplitude", "r2_phase")
# the coherent field's other measurements, one per run (jns.waves.coherent)
FIELD_VARIABLES = (
    "r2_phase_particles",
    "fit_end",
    "conversion_ratio",
    "alpha_hat_converted",
    "k_hat_converted",
    "ioffe_regel",
    "coherent_fit_start",
    "coherent_fit_end",
    "diffuse_fit_start",
    "diffuse_fit_end",
    "slab_width",
)
WAVE_LABELS = {
    "polarization": ("drive direction: compression (x, along the channel) or shear (y)", "1"),
    "solver": ("wave solver: lammps (time domain) or frequency (steady state)", "1"),
    "fit": (
        "measurement method: paper (per-particle fits, Appendix B), coherent (slab-mean field where it dominates) "
        "or diffuse (rms of the remainder)",
        "1",
    ),
    "channel": (
        "channel layout: tiled (copies of a square tile) or long (one packing in a long box, cut)",
        "1",
    ),
    "N": (
        "nominal tile size: disks generated (imported: in the source), before rattler removal (long: per square of the width)",
        "1",
    ),
    "seed": ("packing seed of the tile (imported: the source's own seed; -1: none)", "1"),
    "P_hat": ("target dimensionless pressure of the tile (imported: its declared P_hat_nominal)", "1"),
    "gamma_hat": ("dimensionless contact damping gamma / sqrt(kappa m)", "1"),
    "omega_over_omega_c": ("drive frequency over omega_c = P_hat^(1/2) (the tile's target P_hat)", "1"),
    "omega_hat": ("drive angular frequency omega sqrt(m / kappa) = omega_over_omega_c P_hat^(1/2)", "1"),
    "alpha_hat": ("spatial attenuation rate alpha d (amplitude ~ exp(-alpha x))", "1"),
    "k_hat": ("wavenumber k d (NaN for the diffuse method: no phase)", "1"),
    "c_hat": ("phase speed omega / k in units of d sqrt(kappa / m)", "1"),
    "r2_amplitude": ("R^2 of the ln(amplitude) fit", "1"),
    "r2_phase": ("R^2 of the unwrapped-phase fit", "1"),
    "transverse_ratio": ("rms amplitude across the drive over that along it, in the fit region", "1"),
    "r2_phase_particles": (
        "R^2 of the phase fit (paper method) with the phases unwrapped particle by particle, as Appendix B reads",
        "1",
    ),
    "fit_end": ("far end along x of the per-particle fit region (paper method)", "d"),
    "n_fit": ("particles in the fit region (NaN: not run)", "1"),
    "tiles": ("tiles along the channel (NaN: not run)", "1"),
    "aspect": ("aspect ratio L_x / L_y of the packing (1: a square tile)", "1"),
    "channel_length": ("length of the channel along x", "d"),
    "P_hat_measured": ("measured P_hat of the tile", "1"),
    "phi": ("packing fraction of the tile (rattlers removed)", "1"),
    "number_density": ("disks per unit area N / L^2 of the tile: rho_bulk in units of m / d^2", "d^-2"),
    "tile_length": ("length L_tile of the channel's periodic tile", "d"),
    "x_period": (
        "length along x after which the channel repeats: its tile's, or the block an imported packing is "
        "made of copies of (jns.packings.sources.x_period)",
        "d",
    ),
    "bragg_index": (
        "k_hat x_period / pi (paper method): a whole number m >= 1 is a Bragg condition of the tiling",
        "1",
    ),
    "near_bragg": (
        "1 if k_hat x_period / pi is within jns.waves.quality.BRAGG_BAND of a whole number >= 1, 0 if not",
        "1",
    ),
    "filtered": (
        "why alpha_hat, k_hat and c_hat are NaN: '' kept, 'not run', or jns.waves.quality.run_filter's reason",
        "1",
    ),
    "conversion_ratio": (
        "amplitude at the wall of the converted coherent wave (the other component) over the "
        "driven one's, from their fits",
        "1",
    ),
    "alpha_hat_converted": ("attenuation rate alpha d of the converted coherent wave", "1"),
    "k_hat_converted": ("wavenumber k d of the converted coherent wave", "1"),
    "ioffe_regel": (
        "k_hat / alpha_hat of the coherent wave (Ioffe-Regel limit near jns.waves.coherent.IOFFE_REGEL_THRESHOLD)",
        "1",
    ),
    "coherent_fit_start": ("x0 where the coherent fit region starts", "d"),
    "coherent_fit_end": ("x0 where the coherent fit region ends", "d"),
    "diffuse_fit_start": ("x0 where the diffuse fit region starts", "d"),
    "diffuse_fit_end": ("x0 where the diffuse fit region ends", "d"),
    "slab_width": ("width along x0 of the slabs of the coherent and diffuse fields", "d"),
    "alpha_hat_ensemble": ("alpha d of the coherent field pooled over the seeds (the disorder average)", "1"),
    "k_hat_ensemble": ("k d of the coherent field pooled over the seeds", "1"),
    "c_hat_ensemble": ("omega / k of the coherent field pooled over the seeds", "d sqrt(kappa / m)"),
    "r2_amplitude_ensemble": ("R^2 of the ln(amplitude) fit of the pooled coherent field", "1"),
    "r2_phase_ensemble": ("R^2 of the phase fit of the pooled coherent field", "1"),
    "n_seeds_ensemble": ("seeds pooled in the ensemble coherent field", "1"),
    "filtered_ensemble": (
        "why the ensemble fit is NaN: '' kept, 'one seed', 'not run' or the fit's reason",
        "1",
    ),
}
ENSEMBLE_DIMS = tuple(dim for dim in WAVE_DIMS if dim != "seed")


def waves_cube(planned: list[dict], runs: list[dict], slabs: list | None = None) -> xr.Dataset:
    """The per-run attributes of wave files (``jns wave``: ``runs``) as one cube over
    ``WAVE_DIMS``, each run in the cell of its jns.plan record (``planned``, one per run:
    :func:`jns.plan.wave_cell`), the fits over ``method`` too (jns.waves.quality.METHODS), and,
    given each run's slab fields ``slabs`` (:func:`jns.io.read_slabs`, None for a run without),
    the coherent field pooled over seeds and fitted (``*_ensemble``, over ``ENSEMBLE_DIMS``)
    where two seeds or more share a cell.

    alpha_hat, k_hat and c_hat are NaN where a method's fit was filtered out (``filtered``
    says why); the R^2 values stay, to show why. Cells of the grid that were not run are NaN
    throughout, with ``filtered`` = 'not run'. omega_hat is the union of every run's drive
    frequency.
    """
    one_origin(runs)
    cells = [wave_cell(run) for run in planned]
    dim = one_dim(runs)
    records, fits = [], []
    for cell, a in zip(cells, runs, strict=True):
        # the length along x after which the channel repeats (older files: its tile's)
        period = float(a.get("x_period", a.get("tile_length", np.nan)))
        channel_length = float(
            a.get("channel_length", float(a["tiles"]) * float(a.get("tile_length", np.nan)))
        )
        record = {
            **cell,
            "transverse_ratio": a["transverse_ratio"],
            "n_fit": float(a["n_fit"]),
            "tiles": float(a["tiles"]),
            "aspect": float(a.get("aspect", 1.0)),
            "channel_length": channel_length,
            "P_hat_measured": float(a["P_hat"]),
            "phi": float(a.get("phi", np.nan)),
            "number_density": float(a.get("number_density", np.nan)),
            "tile_length": float(a.get("tile_length", np.nan)),
            "x_period": period,
            "bragg_index": float(a.get("bragg_index", np.nan)),  # the run's own (jns.waves.run)
            **{name: float(a.get(name, np.nan)) for name in FIELD_VARIABLES},
        }
        # flagged by the band of now (jns.waves.quality.BRAGG_BAND); none without a period along x
        index = record["bragg_index"]
        record["near_bragg"] = float(near_bragg(index)) if np.isfinite(index) else np.nan
        records.append(record)
        for method in METHODS:
            reason, suffix = run_filter(a, method), METHOD_SUFFIX[method]
            fit = {name: float(a.get(name + suffix, np.nan)) for name in METHOD_VARIABLES}
            for name in FILTERED_VARIABLES:
                fit[name] = np.nan if reason else fit[name]
            fits.append({**cell, "fit": method, **fit, "filtered": reason})
    if not records:
        return xr.Dataset()
    table = pd.DataFrame.from_records(records)
    duplicated = table.duplicated(list(WAVE_DIMS))
    if duplicated.any():
        second = int(np.flatnonzero(duplicated)[0])
        cell = table.loc[second, list(WAVE_DIMS)]
        first = int(np.flatnonzero((table[list(WAVE_DIMS)] == cell).all(axis=1))[0])
        raise SharedCell(f"two wave runs share the cube cell {cell.to_dict()}", (first, second))
    cube = xr.Dataset.from_dataframe(table.set_index(list(WAVE_DIMS)))
    by_method = pd.DataFrame.from_records(fits).set_index(["fit", *WAVE_DIMS])
    cube = xr.merge([cube, xr.Dataset.from_dataframe(by_method)], join="outer", compat="no_conflicts")
    if slabs is not None:
        ensemble = ensemble_fits(cells, runs, slabs)
        if ensemble is not None:
            cube = xr.merge([cube, ensemble], join="outer", compat="no_conflicts")
    return with_dim(_finished(cube), dim)


def _finished(cube: xr.Dataset) -> xr.Dataset:
    """The waves cube's layout: fits in METHODS order, dims in a fixed order, 'not run' in the
    empty cells of the string variables, the ``omega_hat`` coordinate, labels."""
    cube = cube.transpose("polarization", "solver", "fit", *WAVE_DIMS[2:]).reindex(fit=list(METHODS))
    for name, fill in NOT_RUN.items():
        if name in cube:
            cube[name] = cube[name].where(cube[name].notnull(), fill).astype(str)
    cube = cube.assign_coords(omega_hat=cube.omega_over_omega_c * laws.omega_c(cube.P_hat))
    _label(cube, WAVE_LABELS)
    return cube


FILTERED_VARIABLES = ("alpha_hat", "k_hat", "c_hat")
PART_DIMS = ("solver", "channel", "N")  # one part of the cube on disk per route (jns.plan.wave_cube_parts)
NOT_RUN = {"filtered": "not run", "filtered_ensemble": "not run"}  # the fill of the string variables


def split_waves(cube: xr.Dataset) -> dict[tuple, xr.Dataset]:
    """The waves cube in parts, one per (solver, channel, N) with runs, keyed by that triple:
    each part keeps only the coordinate values at which it has a run, so that the grid of one
    route (the frequency domain's full grid, the LAMMPS subset, a tile-size study) is not
    spread over the union of all the others' values. :func:`join_waves` undoes it."""
    run = (cube.filtered != "not run").any("fit")
    parts = {}
    for key in itertools.product(*(cube[dim].values.tolist() for dim in PART_DIMS)):
        where = dict(zip(PART_DIMS, ([value] for value in key)))
        has_run = run.sel(where)
        if not has_run.any():
            continue
        keep = {
            dim: has_run.any([other for other in has_run.dims if other != dim]).values
            for dim in has_run.dims
            if dim not in PART_DIMS
        }
        parts[key] = cube.sel(where).isel(keep)
    return parts


def join_waves(parts) -> xr.Dataset:
    """The union cube of parts (:func:`split_waves`): every coordinate value of any part, NaN and
    'not run' where a part has no such cell."""
    parts = [part.drop_vars("omega_hat") for part in parts]
    dim = cube_dim(*parts)
    joined = xr.merge(parts, join="outer", compat="no_conflicts", combine_attrs="drop_conflicts")
    return with_dim(_finished(joined), dim)


def open_waves(paths) -> xr.Dataset:
    """The waves cube from its part files (results/cubes/waves/*.nc), loaded into memory."""
    return join_waves([xr.load_dataset(path) for path in paths])


def ensemble_fits(cells: list[dict], runs: list[dict], slabs: list) -> xr.Dataset | None:
    """The coherent fit of the slab fields pooled over seeds (:func:`jns.waves.coherent.pool_slabs`)
    per cell of ``ENSEMBLE_DIMS`` (of each run's cell, ``cells``); None when no run has slab
    fields."""
    dim = one_dim(runs)
    groups: dict[tuple, list] = {}
    for cell, a, fields in zip(cells, runs, slabs):
        if fields is None:
            continue
        key = tuple(cell[name] for name in ENSEMBLE_DIMS)
        groups.setdefault(key, []).append((a, fields))
    if not groups:
        return None
    rows = []
    for key, members in groups.items():
        row = dict(zip(ENSEMBLE_DIMS, key))
        row["n_seeds_ensemble"] = float(len(members))
        fit = dict.fromkeys(("alpha_hat", "k_hat", "c_hat", "r2_amplitude", "r2_phase"), np.nan)
        if len(members) < 2:
            reason = "one seed"
        else:
            drive = float(np.mean([float(a["drive_amplitude"]) for a, _ in members]))
            omega_hat = float(members[0][0]["omega_hat"])
            measured = measure_fields(
                pool_slabs([fields for _, fields in members]),
                polarization_axis(parse_polarization(key[0]), dim),
                omega_hat,
                PROTOCOL.floor * drive,
                PROTOCOL.fit_fraction,
            )
            fit = {name: measured[f"{name}_coherent"] for name in fit}
            attrs = {
                **measured,
                "arrival": "step limit" if any(a.get("arrival") == "step limit" for a, _ in members) else "",
                # the shortest of the seeds' tiles, the most copies: past one copy of any seed's
                "aspect": float(members[0][0].get("aspect", 1.0)),
                "tiles": max(int(a["tiles"]) for a, _ in members),
                "tile_length": min(float(a.get("tile_length", np.inf)) for a, _ in members),
                "x_period": min(float(a.get("x_period", a.get("tile_length", np.inf))) for a, _ in members),
            }
            reason = run_filter(attrs, "coherent")
            if reason:
                fit.update(alpha_hat=np.nan, k_hat=np.nan, c_hat=np.nan)
        rows.append(
            {**row, **{f"{name}_ensemble": value for name, value in fit.items()}, "filtered_ensemble": reason}
        )
    return xr.Dataset.from_dataframe(pd.DataFrame.from_records(rows).set_index(list(ENSEMBLE_DIMS)))


SPECTRUM_DIMS = ("dashpots", "polarization", "N", "seed", "P_hat", "gamma_hat")
SPECTRUM_VARIABLES = (
    "k_hat",
    "omega_spectral",
    "beta_spectral",
    "damping_spectral",
    "alpha_spectral",
    "c_spectral",
    "group_velocity",
    "r2_spectral",
    "resolved_spectral",
)
SPECTRUM_LABELS = {
    "dashpots": ("dashpot model: full (relative velocity, the paper's) or normal (the control)", "1"),
    "polarization": ("plane-wave force along k (compression) or across it (shear)", "1"),
    "N": ("nominal packing size: disks generated (imported: in the source), before rattler removal", "1"),
    "seed": ("packing seed (imported: the source's own seed; -1: none)", "1"),
    "P_hat": ("target dimensionless pressure of the packing (imported: its declared P_hat_nominal)", "1"),
    "gamma_hat": ("dimensionless contact damping gamma / sqrt(kappa m)", "1"),
    "omega_over_omega_c": ("omega_spectral / P_hat^(1/2)", "1"),
}


def spectra_cube(runs: list[xr.Dataset]) -> xr.Dataset:
    """The fitted lines of spectrum files (``jns spectrum``) over ``SPECTRUM_DIMS`` and each
    file's own (direction, n), with ``omega_over_omega_c`` of every line."""
    one_origin([run.attrs for run in runs])
    dim = one_dim([run.attrs for run in runs])
    pieces = []
    for run in runs:
        a = run.attrs
        cell = {
            "dashpots": str(a["dashpots"]),
            "polarization": str(a["polarization"]),
            "N": int(a["N"]),
            "seed": int(a.get("packing_seed", -1)),
            "P_hat": float(a.get("P_hat_target", a["P_hat"])),
            "gamma_hat": float(a["gamma_hat"]),
        }
        lines = run.reset_coords("k_hat")[list(SPECTRUM_VARIABLES)].drop_attrs()
        pieces.append(lines.expand_dims({name: [value] for name, value in cell.items()}))
    if not pieces:
        return xr.Dataset()
    cube = xr.combine_by_coords(pieces, combine_attrs="drop", join="outer")
    cube["omega_over_omega_c"] = cube.omega_spectral / laws.omega_c(cube.P_hat)
    for name in SPECTRUM_VARIABLES:
        cube[name].attrs = dict(runs[0][name].attrs)
    with_dim(cube, dim)
    _label(
        cube,
        {
            **SPECTRUM_LABELS,
            "direction": ("direction of k: x, y, or their average (square boxes)", "1"),
            "n": ("harmonic of the box: k = 2 pi n / L", "1"),
        },
    )
    return cube
