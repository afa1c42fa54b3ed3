"""Packings from elsewhere: read a MATLAB file, a LAMMPS data file or a table, and import it.

Readers return a :class:`Source`, the disks as the file gives them (lengths taken in units of
d, the small-disk diameter); :func:`import_packing` checks it against the packing contract
(:func:`jns.packings.physics.check_packing`, rattlers allowed), removes its rattlers
iteratively and returns the :class:`jns.packings.physics.Packing` that passes the whole
contract, with what it measured and where it came from in ``attrs``. Formats
(:data:`FORMATS`; docs/methods.md):

* ``matlab``: the paper's authors' layout, variables ``x``, ``y``, ``Dn`` (vectors), ``Lx``,
  ``Ly`` (the periodic box), in 3D also ``z`` and ``Lz`` (their sphere tiles), and optionally
  ``P`` (their P_hat), ``P_target``, ``N``, ``K``; v4 to v7 through :func:`scipy.io.loadmat`,
  v7.3 (HDF5) through h5py when it is installed.
* ``lammps``: a data file as LAMMPS' ``write_data`` writes it, orthogonal box, atom style
  ``sphere`` or ``bpm/sphere`` (those with a diameter column), all z equal; the box is taken
  periodic.
* ``table``: rows ``x y diameter`` (commas or whitespace), ``#`` comments, an optional first
  line of those column names, the box from ``--box`` or a comment line ``# box LX LY``;
  the box is [0, LX) x [0, LY).

A study's config names its imported files by path or URL with a sha256 (``imported_packings``,
docs/methods.md): :func:`fetch` copies or downloads one, checked against its checksum, and
:func:`declare` checks the packing against what the config says of it (N, P_hat) and records
the P_hat and seed the study indexes it by.
"""

from __future__ import annotations

import hashlib
import http.client
import re
import shutil
import urllib.error
import urllib.parse
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from jns.contacts import find_contacts
from jns.errors import JnsError
from jns.packings.physics import (
    Packing,
    check_packing,
    checked_packing,
    fewest_contacts,
    net_forces,
    packing_fraction,
    pressure_hat,
    rattler_passes,
    rms_overlap,
)
from jns.space import norm

FORMATS = ("matlab", "lammps", "table")
# the authors' variables: required, then optional ones recorded as source attributes
MATLAB_VECTORS = ("x", "y", "Dn")
MATLAB_BOX = ("Lx", "Ly")
MATLAB_3D = ("z", "Lz")  # the authors' 3D layout: a third coordinate and box side
MATLAB_RECORDED = {"P": "source_pressure", "P_target": "source_P_target", "K": "source_spring_constant"}
# Atoms columns of the LAMMPS atom styles that have a diameter (LAMMPS' read_data page)
LAMMPS_COLUMNS = {
    "sphere": ("id", "type", "diameter", "density", "x", "y", "z"),
    "bpm/sphere": ("id", "molecule", "type", "diameter", "density", "x", "y", "z"),
}
LAMMPS_READ = ("id", "diameter", "x", "y", "z")
TABLE_COLUMNS = ("x", "y", "diameter")
_TABLE_BOX = re.compile(r"#\s*box\s+(\S+)\s+(\S+)\s*$", re.IGNORECASE)
# a config's P_hat of an imported file is its measured P_hat to about three digits
P_HAT_TOLERANCE = 0.01
# and its box's aspect L_x / L_y and its repeat length along x, to 1%
SHAPE_TOLERANCE = 0.01
DOWNLOAD_TIMEOUT = 60.0  # seconds without a byte before a download is given up
MAX_DOWNLOAD_BYTES = 2**30  # a packing of a million disks is about 50 MB
SHA256 = re.compile(r"[0-9a-fA-F]{64}")
LOCAL_COPIES = "JNS_IMPORT_DIR"  # environment variable: a folder of the files, used instead of the network
# a packing tiled along x: every disk's copy within this (d) of its centre shifted by the period
PERIOD_TOLERANCE = 1e-6


@dataclass
class Source:
    """Particles as a file gives them: ``position`` (N, dim), ``diameter`` (N,), ``box`` (dim,), in d.

    ``ids`` names each particle in the source (1-based row, MATLAB index or LAMMPS atom ID);
    ``attrs`` is what the file says of itself (its pressure, ...), recorded in the packing.
    """

    position: np.ndarray
    diameter: np.ndarray
    box: np.ndarray
    format: str
    ids: np.ndarray
    path: str = ""
    sha256: str = ""
    attrs: dict = field(default_factory=dict)


def sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as stream:
        for block in iter(lambda: stream.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def pinned_sha256(expected: str) -> str:
    """``expected`` in lower case, or JnsError unless it is a sha256 (64 hexadecimal digits)."""
    if not SHA256.fullmatch(str(expected)):
        raise JnsError(f"a sha256 is 64 hexadecimal digits, got {expected!r}")
    return str(expected).lower()


def check_sha256(path, expected: str) -> None:
    """JnsError (one line) unless the file ``path`` has the sha256 ``expected`` (hex)."""
    expected, found = pinned_sha256(expected), sha256(Path(path))
    if found != expected:
        raise JnsError(f"{path}: sha256 {found}, but {expected} is pinned: not the pinned file")


def is_url(location: str) -> bool:
    return urllib.parse.urlsplit(str(location)).scheme.lower() in ("http", "https", "file")


def url_name(url: str) -> str:
    """The file name at the end of a URL's path (the name a local copy must have)."""
    return Path(urllib.parse.unquote(urllib.parse.urlsplit(url).path)).name


def fetch(url: str, expected: str, out, directory=None) -> str:
    """Download ``url`` (http, https or file) to ``out``, written only if its sha256 is
    ``expected``; with ``directory``, copy the file of the URL's name from there instead (no
    network). Where the bytes came from; JnsError (one line) when unreachable or different."""
    from jns.io.outputs import atomic_output

    expected, name = pinned_sha256(expected), url_name(url)
    if directory:
        local = Path(directory) / name
        if not local.is_file():
            raise JnsError(
                f"{local} not found: {LOCAL_COPIES}={directory} must hold the file {name} of {url}"
            )
        check_sha256(local, expected)
        with atomic_output(out) as tmp:
            shutil.copyfile(local, tmp)
        return str(local)
    with atomic_output(out) as tmp:
        digest, size = hashlib.sha256(), 0
        try:
            with urllib.request.urlopen(url, timeout=DOWNLOAD_TIMEOUT) as response, tmp.open("wb") as stream:
                for block in iter(lambda: response.read(1 << 20), b""):
                    size += len(block)
                    if size > MAX_DOWNLOAD_BYTES:
                        raise JnsError(f"{url}: larger than {MAX_DOWNLOAD_BYTES >> 20} MB, not a packing")
                    digest.update(block)
                    stream.write(block)
        except JnsError:
            raise
        except (urllib.error.URLError, http.client.HTTPException, OSError, ValueError) as err:
            reason = getattr(err, "reason", None) or err
            raise JnsError(
                f"cannot download {url} ({_first_line(reason) if isinstance(reason, Exception) else reason}): "
                f"offline? set {LOCAL_COPIES} to a folder holding {name}"
            ) from None
        if digest.hexdigest() != expected:
            raise JnsError(
                f"{url}: sha256 {digest.hexdigest()}, but {expected} is pinned: not the pinned file"
            )
    return url


def detect_format(path: Path) -> str:
    """``matlab`` for a ``.mat`` name or a MATLAB header, ``lammps`` for a header with an
    ``atoms`` count and ``xlo xhi`` bounds, else ``table``."""
    with path.open("rb") as stream:
        head = stream.read(1 << 16)
    if path.suffix.lower() == ".mat" or head.startswith(b"MATLAB"):
        return "matlab"
    text = head.decode("utf-8", errors="replace")
    if re.search(r"^\s*\d+\s+atoms\s*$", text, re.MULTILINE) and "xlo xhi" in text:
        return "lammps"
    return "table"


def read_source(path, fmt: str | None = None, box=None) -> Source:
    """The :class:`Source` of the file ``path`` in format ``fmt`` (None: :func:`detect_format`);
    ``box`` (LX, LY) only for a table. JnsError (one line) for anything it cannot read."""
    path = Path(path)
    if not path.is_file():
        raise JnsError(f"source file not found: {path}")
    fmt = fmt or detect_format(path)
    if fmt not in FORMATS:
        raise JnsError(f"unknown format {fmt!r}: choose one of {', '.join(FORMATS)}")
    if box is not None and fmt != "table":
        raise JnsError(f"--box is for tables: a {fmt} file gives its own box")
    if fmt == "matlab":
        source = read_matlab(path)
    elif fmt == "lammps":
        source = read_lammps_data(path)
    else:
        source = read_table(path, box)
    source.path, source.sha256 = str(path), sha256(path)
    return source


def read_matlab(path: Path) -> Source:
    """A packing in the authors' MATLAB layout (module docstring)."""
    from scipy.io import loadmat
    from scipy.io.matlab import MatReadError, matfile_version

    try:
        with path.open("rb") as stream:
            major, _ = matfile_version(stream)
        variables = _read_hdf5_mat(path) if major == 2 else loadmat(path)
    except JnsError:  # h5py missing: its own line
        raise
    except (MatReadError, ValueError, TypeError, OSError, NotImplementedError) as err:
        raise JnsError(f"cannot read {path} as a MATLAB file ({_first_line(err)})") from None
    missing = [name for name in (*MATLAB_VECTORS, *MATLAB_BOX) if name not in variables]
    if missing:
        raise JnsError(f"{path} lacks the variable(s) {', '.join(missing)} (the layout: x, y, Dn, Lx, Ly)")
    third = [name for name in MATLAB_3D if name in variables]
    if len(third) == 1:
        raise JnsError(f"{path} has {third[0]} but not {({*MATLAB_3D} - {*third}).pop()}: 3D needs z and Lz")
    axes, sides = ("x", "y", *third[:1]), (*MATLAB_BOX, *third[1:])
    coordinates = [_matlab_vector(variables, name, path) for name in axes]
    diameter = _matlab_vector(variables, "Dn", path)
    counts = [len(values) for values in (*coordinates, diameter)]
    if len(set(counts)) > 1:
        raise JnsError(
            f"{path}: {', '.join(axes)} and Dn must have one value per particle, got "
            f"{', '.join(str(count) for count in counts)}"
        )
    x = coordinates[0]
    box = np.array([_matlab_scalar(variables, name, path) for name in sides])
    attrs = {
        key: _matlab_scalar(variables, name, path)
        for name, key in MATLAB_RECORDED.items()
        if name in variables
    }
    if "N" in variables and _matlab_scalar(variables, "N", path) != len(x):
        raise JnsError(f"{path}: N = {_matlab_scalar(variables, 'N', path):g}, but x has {len(x)} values")
    return Source(
        np.column_stack(coordinates), diameter, box, "matlab", np.arange(1, len(x) + 1), attrs=attrs
    )


def _read_hdf5_mat(path: Path) -> dict:
    """The top-level numeric variables of a MATLAB v7.3 (HDF5) file, through h5py."""
    try:
        import h5py
    except ImportError:
        raise JnsError(
            f"{path} is a MATLAB v7.3 (HDF5) file, which needs h5py (not installed): "
            "pip install h5py, or save it from MATLAB with save -v7"
        ) from None
    with h5py.File(path, "r") as mat:
        # MATLAB stores column-major: the transpose is the array MATLAB shows
        return {name: np.asarray(item[()]).T for name, item in mat.items() if isinstance(item, h5py.Dataset)}


def _matlab_numbers(variables: dict, name: str, path: Path) -> np.ndarray:
    value = np.asarray(variables[name])
    if value.dtype.kind not in "fiu":
        raise JnsError(f"{path}: '{name}' must be real numbers, got {value.dtype}")
    return value.astype(float)


def _matlab_vector(variables: dict, name: str, path: Path) -> np.ndarray:
    value = _matlab_numbers(variables, name, path)
    if value.ndim > 2 or (value.ndim == 2 and min(value.shape) != 1):
        raise JnsError(f"{path}: '{name}' must be a vector (1 x N or N x 1), got shape {value.shape}")
    return value.ravel()


def _matlab_scalar(variables: dict, name: str, path: Path) -> float:
    value = _matlab_numbers(variables, name, path)
    if value.size != 1:
        raise JnsError(f"{path}: '{name}' must be one number, got shape {value.shape}")
    return float(value.item())


def read_lammps_data(path: Path) -> Source:
    """A 2D packing from a LAMMPS data file (module docstring): Atoms sorted by ID, positions
    measured from (xlo, ylo); image flags ignored (the box is periodic)."""
    lines = _text(path).splitlines()
    header, sections = {}, {}
    current = None
    for number, raw in enumerate(lines[1:], start=2):  # read_data skips the first line too
        content = raw.split("#", 1)[0].strip()
        if not content:
            continue
        if content[0].isalpha():  # a section keyword
            current = content
            sections[current] = (raw.split("#", 1)[1].strip() if "#" in raw else "", [])
        elif current is None:
            tokens = content.split()
            values = [token for token in tokens if _is_number(token)]
            header[" ".join(tokens[len(values) :])] = (number, values)
        else:
            sections[current][1].append((number, content.split()))
    if any(key in header for key in ("xy xz yz", "avec", "bvec", "cvec", "abc origin")):
        raise JnsError(f"{path}: a triclinic box (xy xz yz) is not supported: jns boxes are orthogonal")
    for key in ("atoms", "xlo xhi", "ylo yhi"):
        if key not in header:
            raise JnsError(f"{path}: the header lacks the '{key}' line of a LAMMPS data file")
    if "Atoms" not in sections:
        raise JnsError(f"{path} has no Atoms section")
    style, rows = sections["Atoms"]
    style = style or "sphere"  # read_data needs no style comment; write_data always writes one
    if style not in LAMMPS_COLUMNS:
        why = (
            "its columns depend on sub-styles the file does not name"
            if style.startswith("hybrid")
            else "it has no diameter column"
        )
        raise JnsError(f"{path}: atom style {style} cannot be read ({why}): write it with atom style sphere")
    columns = LAMMPS_COLUMNS[style]
    read = [columns.index(name) for name in LAMMPS_READ]  # the type may be a label, not a number
    table = np.empty((len(rows), len(read)))
    for k, (number, tokens) in enumerate(rows):
        if len(tokens) not in (len(columns), len(columns) + 3):  # + 3 image flags
            raise JnsError(
                f"{path}, line {number}: atom style {style} has {len(columns)} columns "
                f"({' '.join(columns)}) and optional image flags, got {len(tokens)}"
            )
        table[k] = _numbers([tokens[c] for c in read], path, number)
    n_atoms = _header_values(header, "atoms", 1, path)[0]
    if len(rows) != n_atoms:
        raise JnsError(f"{path}: the header says {n_atoms:g} atoms, the Atoms section has {len(rows)}")
    column = dict(zip(LAMMPS_READ, table.T))
    ids = column["id"]
    if len(np.unique(ids)) != len(ids):
        raise JnsError(f"{path}: atom IDs repeat in the Atoms section")
    if len(ids) and np.ptp(column["z"]) > 0:
        raise JnsError(f"{path}: the atoms' z coordinates differ: jns imports 2D packings only")
    order = np.argsort(ids, kind="stable")
    (xlo, xhi), (ylo, yhi) = (_header_values(header, key, 2, path) for key in ("xlo xhi", "ylo yhi"))
    position = np.column_stack([column["x"] - xlo, column["y"] - ylo])[order]
    attrs = {"source_atom_style": style}
    units = re.search(r"units = (\S+)", lines[0]) if lines else None
    if units:
        attrs["source_units"] = units.group(1)
    return Source(
        position,
        column["diameter"][order],
        np.array([xhi - xlo, yhi - ylo]),
        "lammps",
        ids[order].astype(np.int64),
        attrs=attrs,
    )


def _header_values(header: dict, key: str, count: int, path: Path) -> list[float]:
    number, values = header[key]
    if len(values) != count:
        raise JnsError(f"{path}, line {number}: '{key}' needs {count} number(s), got {len(values)}")
    return _numbers(values, path, number)


def read_table(path: Path, box=None) -> Source:
    """A packing from a table of ``x y diameter`` rows (module docstring)."""
    header_box, rows, ids = None, [], []
    for number, raw in enumerate(_text(path).splitlines(), start=1):
        line = raw.strip()
        if line.startswith("#"):
            match = _TABLE_BOX.match(line)
            if match:
                header_box = _numbers(match.groups(), path, number)
            continue
        if not line:
            continue
        fields = [part.strip() for part in line.split(",")] if "," in line else line.split()
        if not rows and not _is_number(fields[0]):  # the column names
            if [name.lower() for name in fields] != list(TABLE_COLUMNS):
                raise JnsError(
                    f"{path}, line {number}: the column names must be {' '.join(TABLE_COLUMNS)}, got {line!r}"
                )
            continue
        if len(fields) != len(TABLE_COLUMNS):
            raise JnsError(
                f"{path}, line {number}: a row is x, y, diameter (3 numbers), got {len(fields)} fields"
            )
        rows.append(_numbers(fields, path, number))
        ids.append(len(ids) + 1)
    if box is not None and header_box is not None and not np.array_equal(box, header_box):
        raise JnsError(f"{path}: --box {box[0]:g} {box[1]:g} differs from the file's box line {header_box}")
    box = header_box if box is None else box
    if box is None:
        raise JnsError(f"{path}: no box: give --box LX LY or a line '# box LX LY' in the file")
    table = np.array(rows, dtype=float).reshape(-1, 3)
    return Source(
        table[:, :2], table[:, 2], np.asarray(box, dtype=float), "table", np.array(ids, dtype=np.int64)
    )


def _text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise JnsError(f"{path} is not a text file (LAMMPS data files and tables are)") from None


def _is_number(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


def _numbers(tokens, path: Path, number: int) -> list[float]:
    try:
        return [float(token) for token in tokens]
    except ValueError:
        raise JnsError(f"{path}, line {number}: not a number in {' '.join(tokens)!r}") from None


def _first_line(err: Exception) -> str:
    text = str(err).strip()
    return text.splitlines()[0] if text else type(err).__name__


def import_packing(source: Source) -> Packing:
    """The rattler-free packing of ``source``, or JnsError (one line): its contract checked
    with rattlers allowed, rattlers removed iteratively
    (:func:`jns.packings.physics.rattler_passes`), the rest checked against the whole contract.

    ``attrs``: the generator's measured names (P_hat, rms_overlap, phi counting the rattlers,
    phi_without_rattlers, z_mean, max_force, n_generated, n_rattlers_removed), the removal
    (rattler_passes, rattlers_per_pass) and the source (source_path, source_format,
    source_sha256, source_removed: the ids removed, source_P_hat: jns' P_hat of the source
    as it is, rattlers included, and what the file says of itself: source_pressure, ...), and
    its repeat length along x (x_period, x_copies: :func:`x_period`).
    """
    name = f"source {source.path or 'packing'}"
    box = np.asarray(source.box, dtype=float)
    diameter = np.asarray(source.diameter, dtype=float)
    position = check_packing(source.position, diameter, box, name, allow_rattlers=True)
    contacts = find_contacts(position, diameter, box)
    passes = rattler_passes(contacts, len(diameter))
    keep = passes == 0
    if not keep.any():
        fewest = fewest_contacts(len(box))
        raise JnsError(
            f"{name}: every particle is a rattler (fewer than {fewest} contacts): no contact network"
        )
    packing = checked_packing(position[keep], diameter[keep], box, name)
    kept = packing.contacts()
    n = int(keep.sum())
    attrs = {
        "P_hat": pressure_hat(kept.overlap, n),
        "rms_overlap": rms_overlap(kept.overlap),
        "phi": packing_fraction(diameter, box),
        "phi_without_rattlers": packing_fraction(diameter[keep], box),
        "z_mean": 2.0 * len(kept) / n,
        "max_force": float(norm(net_forces(kept, n)).max()),
        "n_generated": len(diameter),
        "n_rattlers_removed": int((~keep).sum()),
        "rattler_passes": int(passes.max()),
        "rattlers_per_pass": np.bincount(passes)[1:].tolist(),
        "source_path": source.path,
        "source_format": source.format,
        "source_sha256": source.sha256,
        "source_removed": np.asarray(source.ids)[~keep].tolist(),
        "source_P_hat": pressure_hat(contacts.overlap, len(diameter)),
        **source.attrs,
    }
    # a source tiled along x (the authors' long channels): its own repeat length, the waves' period
    attrs["x_period"], attrs["x_copies"] = x_period(packing.position, packing.diameter, box)
    packing.attrs = attrs
    return packing


def x_period(
    position: np.ndarray, diameter: np.ndarray, box: np.ndarray, tolerance: float = PERIOD_TOLERANCE
) -> tuple[float, int]:
    """The shortest repeat length along x of a packing made of copies of one block along x.

    A packing is a tiling of period L_x / c when shifting every disk by L_x / c along x
    (periodically) lands it on a disk of the same diameter, one disk on each: the authors' long
    channels are 20 copies of a 100 d block, so their repeat length is 100 d, not their box's
    2000 d. ``c`` divides the number of disks (each disk has c - 1 copies); the largest c that
    passes is returned (a packing that is no tiling: c = 1, the box length).

    Parameters
    ----------
    position : ndarray, shape (N, 2)
        Disk centres, inside the box [0, L_x) x [0, L_y).
    diameter : ndarray, shape (N,)
        Disk diameters.
    box : ndarray, shape (2,)
        The periodic box (L_x, L_y).
    tolerance : float
        How far (d) a copy's centre may be from the shifted centre.

    Returns
    -------
    period : float
        L_x / copies, in d.
    copies : int
        Copies of the block along x (1: not tiled).
    """
    from scipy.spatial import cKDTree

    box = np.asarray(box, dtype=float)
    position = np.mod(np.asarray(position, dtype=float), box)
    position[position >= box] = 0.0  # np.mod of a tiny negative value can round to the box side
    diameter = np.asarray(diameter, dtype=float)
    n = len(position)
    tree = cKDTree(position, boxsize=box)

    def repeats(copies: int, sample: slice = slice(None)) -> bool:
        shifted = np.mod(position[sample] + np.eye(len(box))[0] * box[0] / copies, box)
        shifted[shifted >= box] = 0.0
        distance, index = tree.query(shifted, distance_upper_bound=tolerance)
        found = np.isfinite(distance)
        if not found.all():
            return False
        return bool(np.array_equal(diameter[index], diameter[sample]) and len(np.unique(index)) == len(index))

    for copies in sorted((c for c in range(2, n + 1) if n % c == 0), reverse=True):
        if repeats(copies, slice(0, 16)) and repeats(copies):  # a few disks first: most c fail at once
            return float(box[0]) / copies, copies
    return float(box[0]), 1


def declare(
    packing: Packing,
    n: int | None = None,
    p_hat: float | None = None,
    seed: int | None = None,
    aspect: float | None = None,
    period: float | None = None,
) -> None:
    """Check an imported packing against what a study's config says of it and record how the
    study indexes it (JnsError, one line): ``n`` disks in the source (before rattler removal),
    a measured P_hat within P_HAT_TOLERANCE of ``p_hat``, which becomes its ``P_hat_nominal``
    (its omega_c = P_hat_nominal^(1/2), as a generated packing's is its target's), and ``seed``,
    the source's own replicate number; ``aspect``, its box's L_x / L_y, and ``period``, its
    repeat length along x (``x_period``), each within SHAPE_TOLERANCE. A study's packing (``p_hat``
    given) whose box is long (L_x / L_y above 1 + SHAPE_TOLERANCE) must declare its aspect: a
    long packing's waves are planned as the untiled route's, on channels cut from it. The
    declarations themselves are checked by :class:`jns.requests.ImportRequest`."""
    a = packing.attrs
    box_aspect = float(packing.box[0] / packing.box[1])
    for given, measured, option, what in (
        (aspect, box_aspect, "--aspect", "L_x / L_y"),
        (period, a.get("x_period", float(packing.box[0])), "--x-period", "repeat length along x"),
    ):
        if given is not None and abs(measured - given) > SHAPE_TOLERANCE * given:
            raise JnsError(
                f"{a['source_path']}: its {what} is {measured:.6g}, but {given:g} is given ({option}): "
                f"more than {SHAPE_TOLERANCE:.0%} apart"
            )
    if p_hat is not None and aspect is None and box_aspect > 1 + SHAPE_TOLERANCE:
        raise JnsError(
            f"{a['source_path']}: a long box (L_x / L_y = {box_aspect:.4g}): declare its aspect (--aspect), "
            "so that the study plans its waves on channels cut from it"
        )
    if n is not None and a["n_generated"] != n:
        raise JnsError(f"{a['source_path']} has {a['n_generated']} disks, but N = {n} is given (--n)")
    if p_hat is not None:
        if abs(a["P_hat"] - p_hat) > P_HAT_TOLERANCE * p_hat:
            raise JnsError(
                f"{a['source_path']}: measured P_hat {a['P_hat']:.6g} (rattlers removed), but {p_hat:g} is "
                f"given (--p-hat): more than {P_HAT_TOLERANCE:.0%} apart (give {a['P_hat']:.3g})"
            )
        a["P_hat_nominal"] = float(p_hat)
    if seed is not None:
        a["seed"] = int(seed)
