"""The per-run files of the modes, waves and spectra (NetCDF4): their datasets and writers,
and the slab fields a wave file carries."""

from __future__ import annotations

import netCDF4
import numpy as np
import xarray as xr

from jns.errors import JnsError
from jns.io.netcdf import write_dataset
from jns.io.packing_file import spatial_dim
from jns.io.provenance import provenance
from jns.space import AXES


def modes_dataset(modes, attrs: dict, config: dict, n_particles: int) -> xr.Dataset:
    """The modes file: dim ``mode``; eigenvectors (optional) as real and imaginary parts, on
    (mode, particle, the spatial axes: :func:`spatial_dim`)."""
    data = {
        "omega_hat": (
            ("mode",),
            modes.omega_hat,
            {"long_name": "mode angular frequency omega_i sqrt(m/kappa)", "units": "1"},
        ),
        "beta_hat": (
            ("mode",),
            modes.beta_hat,
            {"long_name": "mode decay rate beta_i sqrt(m/kappa)", "units": "1"},
        ),
        "backward_error": (
            ("mode",),
            modes.backward_error,
            {
                "long_name": "QEP backward error ||Q(lambda)v|| / ((|lambda|^2 + |lambda| gamma ||Gamma'|| + ||K'||) ||v||)",
                "units": "1",
            },
        ),
    }
    if modes.participation_ratio is not None:
        data["participation_ratio"] = (
            ("mode",),
            modes.participation_ratio,
            {"long_name": "participation ratio (sum |v_i|^2)^2 / (N sum |v_i|^4)", "units": "1"},
        )
    if modes.vectors is not None:
        dim = modes.vectors.shape[0] // n_particles
        shaped = modes.vectors.T.reshape(len(modes.eigenvalue), n_particles, dim)
        for part, values in (("real", shaped.real), ("imag", shaped.imag)):
            data[f"vector_{part}"] = (
                ("mode", "particle", spatial_dim(dim)),
                values,
                {"long_name": f"{part} part of the unit-norm mode displacement v_i", "units": "1"},
            )
    return xr.Dataset(data, attrs={**attrs, **provenance(config)})


def write_modes(modes, path, attrs: dict, config: dict, n_particles: int) -> None:
    write_dataset(modes_dataset(modes, attrs, config, n_particles), path)


def wave_dataset(
    x0, y0, amplitude, phase, n_cycles, snapshot, in_fit, attrs: dict, config: dict, slabs=None, z0=None
) -> xr.Dataset:
    """The per-run wave file: dims ``particle`` and ``component`` (x, y[, z]: the columns of
    ``amplitude``), and ``slab`` for the coherent and diffuse fields (``slabs``, a
    :class:`jns.waves.coherent.Slabs`). ``n_cycles`` is -1 for the frequency-domain solver (no
    time window). A 3D run also records ``z0``."""
    dim = np.shape(amplitude)[1]
    if (dim == 3) != (z0 is not None):
        raise JnsError(f"a wave file of {dim} components takes {'a' if dim == 3 else 'no'} z0")
    pc = ("particle", "component")
    data = {
        "x0": (
            ("particle",),
            x0,
            {"long_name": "initial x position (distance from the driven end)", "units": "d"},
        ),
        "y0": (("particle",), y0, {"long_name": "initial y position", "units": "d"}),
        "amplitude": (
            pc,
            amplitude,
            {"long_name": "steady-state displacement amplitude A_i (u = A cos(omega t + phi))", "units": "d"},
        ),
        "phase": (
            pc,
            phase,
            {"long_name": "steady-state phase phi_i (u = A cos(omega t + phi))", "units": "rad"},
        ),
        "n_cycles": (
            ("particle",),
            n_cycles,
            {"long_name": "whole drive periods in the DFT window (-1: not applicable)", "units": "1"},
        ),
        "snapshot": (
            pc,
            snapshot,
            {
                "long_name": "displacement from x0 at the last step (real part of U for the frequency solver)",
                "units": "d",
            },
        ),
        "in_fit": (
            ("particle",),
            in_fit.astype(np.int8),
            {"long_name": "1 if the particle is in the fit region of Appendix B", "units": "1"},
        ),
    }
    if z0 is not None:
        data["z0"] = (("particle",), z0, {"long_name": "initial z position", "units": "d"})
    if slabs is not None:
        data.update(slab_variables(slabs))
    return xr.Dataset(data, coords={"component": list(AXES[:dim])}, attrs={**attrs, **provenance(config)})


SLAB_VARIABLES = ("slab_x", "slab_count", "coherent_amplitude", "coherent_phase", "diffuse_rms")


def slab_variables(slabs) -> dict:
    """The slab fields as NetCDF variables (dims ``slab``, ``component``)."""
    sc = ("slab", "component")
    width = f"slabs of {slabs.width:g} d along x0"
    return {
        "slab_x": (
            ("slab",),
            slabs.x,
            {"long_name": f"mean x0 of the particles of each slab ({width}; NaN: empty)", "units": "d"},
        ),
        "slab_count": (
            ("slab",),
            slabs.count,
            {"long_name": "particles in the slab (usable ones only)", "units": "1"},
        ),
        "coherent_amplitude": (
            sc,
            np.abs(slabs.coherent),
            {"long_name": "|slab mean of U|: amplitude of the coherent (k_y = 0) field", "units": "d"},
        ),
        "coherent_phase": (
            sc,
            np.angle(slabs.coherent),
            {"long_name": "arg(slab mean of U), u = Re(U exp(i omega t))", "units": "rad"},
        ),
        "diffuse_rms": (
            sc,
            slabs.diffuse_rms,
            {"long_name": "rms of U minus its slab mean: amplitude of the diffuse field", "units": "d"},
        ),
    }


def read_slabs(dataset: xr.Dataset):
    """The :class:`jns.waves.coherent.Slabs` of a per-run wave file (None if it has none)."""
    if not all(name in dataset for name in SLAB_VARIABLES):
        return None
    return _slabs(dataset.attrs, {name: dataset[name].values for name in SLAB_VARIABLES})


def read_wave_summary(path) -> tuple[dict, object]:
    """A wave file's attributes and :func:`read_slabs`, read by netCDF4 itself: the values of
    xarray's open (raw, as xarray reads a file without fill values), without building its
    Dataset, the most of a cube's time over a study's thousands of files."""
    with netCDF4.Dataset(path) as nc:
        nc.set_auto_maskandscale(False)
        attrs = {name: nc.getncattr(name) for name in nc.ncattrs()}
        if not all(name in nc.variables for name in SLAB_VARIABLES):
            return attrs, None
        return attrs, _slabs(attrs, {name: nc.variables[name][...] for name in SLAB_VARIABLES})


def _slabs(attrs, values: dict):
    from jns.waves.coherent import Slabs

    coherent = values["coherent_amplitude"] * np.exp(1j * values["coherent_phase"])
    return Slabs(
        float(attrs["slab_width"]),
        values["slab_x"],
        values["slab_count"].astype(np.int64),
        coherent,
        values["diffuse_rms"],
    )


def write_wave(path, *args, **kwargs) -> None:
    write_dataset(wave_dataset(*args, **kwargs), path)


def spectrum_dataset(result, attrs: dict, config: dict) -> xr.Dataset:
    """The spectrum file: dims ``direction`` (x, y[, z], and average for a square or cubic
    box), ``n`` (the harmonic, k = 2 pi n / L) and ``omega_hat``; the fitted lines per
    (direction, n). A 3D file also records ``displacement_axis(direction)``, the axis e_k moves
    along for each direction (jns.modes.spectrum.displacement_axis; in 2D the layout of the
    files before 3D, whose axes the polarization alone gives)."""
    dn = ("direction", "n")
    lines = {
        "omega_spectral": (result.table("omega"), "line centre Omega of the damped-oscillator fit", "1"),
        "beta_spectral": (
            result.table("beta"),
            "line half width beta above the broadening epsilon Omega (amplitude decay rate in time)",
            "1",
        ),
        "damping_spectral": (
            result.table("damping"),
            "damping part d beta / d gamma_hat: the damping rate per unit gamma_hat of the line's modes",
            "1",
        ),
        "amplitude_spectral": (result.table("amplitude"), "line amplitude a of the fit", "1"),
        "r2_spectral": (result.table("r2"), "R^2 of the line fit in its window", "1"),
        "resolved_spectral": (
            result.table("resolved"),
            "1 if the whole half width beta + epsilon Omega spans a step of the frequency grid",
            "1",
        ),
        "c_spectral": (result.table("omega") / result.k, "phase speed Omega / k", "1"),
        "group_velocity": (result.group_velocity, "group velocity d Omega / d k", "1"),
        "alpha_spectral": (result.alpha, "spatial attenuation beta / v_g", "1"),
    }
    data = {
        name: (dn, values, {"long_name": long_name, "units": units})
        for name, (values, long_name, units) in lines.items()
    }
    data["S"] = (
        ("direction", "n", "omega_hat"),
        result.spectrum,
        {
            "long_name": "Im[e_k^H (K' - omega^2 (1 + 2 i epsilon) - i omega gamma_hat Gamma')^-1 e_k], "
            "epsilon = broadening",
            "units": "1",
        },
    )
    coords = {
        "direction": result.directions,
        "n": np.arange(1, result.k.shape[1] + 1),
        "omega_hat": result.omegas,
        "k_hat": (dn, result.k, {"long_name": "wavenumber k d = 2 pi n / L", "units": "1"}),
    }
    axes = [d for d in result.directions if d != "average"]
    if len(axes) == 3:
        data["displacement_axis"] = (
            ("direction",),
            result.displacement,
            {"long_name": "axis of the plane wave's displacement (average: the axes averaged)", "units": "1"},
        )
    dataset = xr.Dataset(data, coords=coords, attrs={**attrs, **provenance(config)})
    dataset["n"].attrs.update(long_name="harmonic of the box: k = 2 pi n / L", units="1")
    dataset["omega_hat"].attrs.update(long_name="drive angular frequency omega sqrt(m / kappa)", units="1")
    box = "square" if len(axes) == 2 else "cubic"
    dataset["direction"].attrs.update(
        long_name=f"direction of k: {', '.join(axes)}, or their average ({box} boxes)", units="1"
    )
    return dataset


def write_spectrum(result, path, attrs: dict, config: dict) -> None:
    write_dataset(spectrum_dataset(result, attrs, config), path)
