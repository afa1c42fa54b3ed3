"""`jns import`: MATLAB, LAMMPS and table files round-trip a jns packing; rattlers go,
iteratively; every malformed file is one line, status 2 and no file."""

from __future__ import annotations

import hashlib
import subprocess
import sys

import numpy as np
import pytest
import scipy.io
from conftest import triangular_crystal

from jns.cli import main
from jns.contacts import find_contacts
from jns.io import read_packing
from jns.packings.generator import generate_packing
from jns.packings.physics import Packing, packing_fraction, pressure_hat, rattler_passes
from jns.packings.sources import import_packing, read_source

JNS = [sys.executable, "-m", "jns"]


@pytest.fixture(scope="module")
def original() -> Packing:
    return generate_packing(60, 0.02, 3)


def authors_layout(packing: Packing, **changes) -> dict:
    """The variables of the authors' MATLAB files, row vectors as MATLAB saves them."""
    variables = {
        "x": packing.position[:, 0][None, :],
        "y": packing.position[:, 1][None, :],
        "Dn": packing.diameter[None, :],
        "Lx": packing.box[0],
        "Ly": packing.box[1],
        "P": packing.attrs["P_hat"],
        "P_target": 0.01,
        "N": np.uint16(packing.n),
        "K": np.uint8(100),
    }
    variables.update(changes)
    return {name: value for name, value in variables.items() if value is not None}


def write_lammps_data(
    packing: Packing, path, style: str = "sphere", triclinic: bool = False, origin=(0.0, 0.0), labels=False
) -> None:
    """``packing`` as LAMMPS' own write_data writes it (2D, periodic, disks of type 1 and 2),
    its box from ``origin``; ``labels``: types written as the labels small and large."""
    from jns.lammps_session import new_lammps

    low = np.asarray(origin, dtype=float)
    (xlo, ylo), (xhi, yhi) = low.tolist(), (low + packing.box).tolist()
    lmp = new_lammps()
    try:
        lmp.commands_string(
            f"""
            units lj
            dimension 2
            atom_style {style}
            boundary p p p
            region box block {xlo!r} {xhi!r} {ylo!r} {yhi!r} -0.5 0.5
            create_box 2 box
            labelmap atom 1 small 2 large
            """
        )
        xyz = np.zeros((packing.n, 3))
        xyz[:, :2] = low + np.mod(packing.position - low, packing.box)
        types = np.where(packing.diameter == 1.0, 1, 2)
        lmp.create_atoms(packing.n, list(range(1, packing.n + 1)), types.tolist(), xyz.ravel().tolist())
        if style == "sphere":
            lmp.commands_string("set type 1 diameter 1.0\nset type 2 diameter 1.4")
        else:
            lmp.command("mass * 1.0")
        if triclinic:
            lmp.command("change_box all triclinic")
        lmp.commands_string(
            f"pair_style zero 1.4\npair_coeff * *\nwrite_data {path}{' types labels' if labels else ''}"
        )
    finally:
        lmp.close()


def write_table(packing: Packing, path, box_line: bool = True, sep: str = " ") -> None:
    lines = [f"# box {float(packing.box[0])!r} {float(packing.box[1])!r}"] if box_line else []
    lines.append(sep.join(("x", "y", "diameter")))
    lines += [sep.join(repr(float(v)) for v in (*xy, d)) for xy, d in zip(packing.position, packing.diameter)]
    path.write_text("\n".join(lines) + "\n")


def assert_same_packing(imported: Packing, original: Packing) -> None:
    np.testing.assert_allclose(imported.position, original.position, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(imported.box, original.box)
    np.testing.assert_array_equal(imported.diameter, original.diameter)


def test_a_packing_saved_in_the_authors_layout_imports_back_equal(tmp_path, original):
    source = tmp_path / "tile.mat"
    scipy.io.savemat(source, authors_layout(original))
    out = tmp_path / "tile.nc"
    assert main(["import", str(source), "--out", str(out)]) == 0
    packing = read_packing(out)
    assert_same_packing(packing, original)
    a = packing.attrs
    assert a["source_format"] == "matlab" and a["source_path"] == str(source)
    assert a["n_rattlers_removed"] == 0 and a["rattler_passes"] == 0 and a["source_removed"] == "[]"
    assert a["source_pressure"] == original.attrs["P_hat"]
    assert a["source_P_target"] == 0.01 and a["source_spring_constant"] == 100
    assert np.isclose(a["P_hat"], original.attrs["P_hat"], rtol=1e-12)
    assert np.isclose(a["phi"], original.attrs["phi_without_rattlers"], rtol=1e-12)
    assert np.isclose(a["z_mean"], original.attrs["z_mean"], rtol=1e-12)
    assert a["source_sha256"] == hashlib.sha256(source.read_bytes()).hexdigest()


def test_a_compressed_simple_cubic_crystal_in_the_authors_3d_layout_imports_as_spheres(tmp_path):
    """Equal spheres (d = 1) on a simple cubic lattice of spacing a = 0.99, 4 x 4 x 4 cells,
    saved as the authors' 3D tiles are (x, y, z, Lx, Ly, Lz, Dn): six contacts each of overlap
    1 - a, balanced by symmetry, so P_hat = sqrt(2 * 3 (1 - a)^2) (three contacts per sphere),
    z = 6 and phi = (pi / 6) / a^3, with nothing removed."""
    a, cells = 0.99, 4
    grid = np.stack(np.meshgrid(*[np.arange(cells) * a] * 3, indexing="ij"), axis=-1).reshape(-1, 3) + a / 2
    n = len(grid)
    source = tmp_path / "cubic.mat"
    layout = {name: grid[:, k][None, :] for k, name in enumerate("xyz")}
    scipy.io.savemat(
        source, {**layout, "Dn": np.ones((1, n)), "Lx": cells * a, "Ly": cells * a, "Lz": cells * a}
    )
    out = tmp_path / "cubic.nc"
    assert main(["import", str(source), "--out", str(out)]) == 0
    packing = read_packing(out)
    assert packing.position.shape == (n, 3) and packing.box.tolist() == [cells * a] * 3
    assert packing.attrs["n_rattlers_removed"] == 0 and packing.attrs["z_mean"] == pytest.approx(6.0)
    assert packing.attrs["P_hat"] == pytest.approx(np.sqrt(6) * (1 - a), rel=1e-12)
    assert packing.attrs["phi"] == pytest.approx((np.pi / 6) / a**3, rel=1e-12)
    assert packing.attrs["x_period"] == pytest.approx(a)  # one lattice spacing repeats along x


def test_column_vectors_and_a_v4_file_read_alike(tmp_path, original):
    source = tmp_path / "column.mat"
    column = {name: original.position[:, k][:, None] for k, name in enumerate("xy")}
    scipy.io.savemat(source, authors_layout(original, **column, Dn=original.diameter[:, None]), format="4")
    assert_same_packing(import_packing(read_source(source)), original)


def test_a_lammps_write_data_file_imports_back_equal(tmp_path, original):
    source = tmp_path / "packing.data"
    write_lammps_data(original, source)
    assert "Atoms # sphere" in source.read_text()
    packing = import_packing(read_source(source))
    assert_same_packing(packing, original)
    assert packing.attrs["source_format"] == "lammps" and packing.attrs["source_units"] == "lj"
    assert "source_pressure" not in packing.attrs  # a data file has none
    assert read_source(source.rename(tmp_path / "packing.txt")).format == "lammps"  # by its content


def test_a_lammps_box_off_the_origin_and_type_labels_import_back_equal(tmp_path, original):
    source = tmp_path / "shifted.data"
    origin = np.array([-0.5 * original.box[0], -3.25])
    write_lammps_data(original, source, origin=origin, labels=True)
    assert "-3.25" in source.read_text() and "Atom Type Labels" in source.read_text()
    packing = import_packing(read_source(source))
    # positions measured from (xlo, ylo): the original translated by -origin, to the shift's rounding
    moved = np.mod(packing.position - (original.position - origin), original.box)
    np.testing.assert_allclose(np.minimum(moved, original.box - moved), 0.0, atol=1e-12)
    np.testing.assert_allclose(packing.box, original.box, rtol=1e-15)
    np.testing.assert_array_equal(packing.diameter, original.diameter)


def test_a_table_imports_back_equal_with_its_box_line_or_box_option(tmp_path, original):
    spaced, csv = tmp_path / "packing.txt", tmp_path / "packing.csv"
    write_table(original, spaced)
    write_table(original, csv, box_line=False, sep=",")
    assert_same_packing(import_packing(read_source(spaced)), original)
    assert_same_packing(import_packing(read_source(csv, box=tuple(original.box))), original)
    assert read_source(csv, box=tuple(original.box)).format == "table"


def hole_and_chain() -> tuple[Packing, list[int]]:
    """A compressed triangular crystal (spacing 0.95, d = 1) with two vacancies: in one a disk
    of 0.5 d touching nothing; in the other disk A (0.6 d) touching two crystal neighbours and
    disk B (0.6 d), B touching A and one crystal neighbour. B goes in pass 1 (2 contacts), A in
    pass 2 (then 2 contacts). Returns the packing and the three ids (1-based) that must go."""
    crystal = triangular_crystal(rows=8, cols=8, spacing=0.95)
    hole, vacancy = 2 * 8 + 2, 5 * 8 + 5  # two sites far apart (rows 2 and 5)
    keep = np.ones(crystal.n, dtype=bool)
    keep[[hole, vacancy]] = False
    centre = crystal.position[vacancy]
    a = centre + 0.25 * np.array([np.cos(np.pi / 6), np.sin(np.pi / 6)])  # towards the 0 and 60 degree sites
    b = centre + np.array([-0.2, 0.0])  # towards the 180 degree site
    position = np.vstack([crystal.position[keep], crystal.position[hole], a, b])
    diameter = np.concatenate([crystal.diameter[keep], [0.5, 0.6, 0.6]])
    n = len(diameter)
    return Packing(position, diameter, crystal.box), [n - 2, n - 1, n]


def test_rattlers_are_removed_iteratively_and_reported(tmp_path):
    built, rattlers = hole_and_chain()
    contacts = find_contacts(built.position, built.diameter, built.box)
    degree = contacts.degree(built.n)
    assert degree[-3:].tolist() == [0, 3, 2]  # the hole's disk, A, B: as built
    np.testing.assert_array_equal(rattler_passes(contacts, built.n)[-3:], [1, 2, 1])
    source = tmp_path / "defects.csv"
    write_table(built, source, sep=",")
    out = tmp_path / "defects.nc"
    assert main(["import", str(source), "--out", str(out)]) == 0
    packing = read_packing(out)
    a = packing.attrs
    assert a["n_rattlers_removed"] == 3 and a["rattler_passes"] == 2
    assert a["rattlers_per_pass"] == "[2, 1]" and a["source_removed"] == str(rattlers)
    assert_same_packing(packing, Packing(built.position[:-3], built.diameter[:-3], built.box))
    everyone = find_contacts(built.position, built.diameter, built.box)
    assert np.isclose(a["source_P_hat"], pressure_hat(everyone.overlap, built.n), rtol=1e-14)
    assert a["n_generated"] == built.n and a["P_hat"] != a["source_P_hat"]
    assert a["phi"] == packing_fraction(built.diameter, built.box)  # the rattlers count, as generated
    assert a["phi_without_rattlers"] == packing_fraction(built.diameter[:-3], built.box)


def write_hdf5_header(path) -> None:
    """The 128-byte header MATLAB writes before a v7.3 (HDF5) file's content."""
    text = b"MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Mon Jan  1 00:00:00 2024 HDF5 schema 1.00 ."
    path.write_bytes(text.ljust(116, b" ") + b"\x00" * 8 + b"\x00\x02IM" + b"\x00" * 384)


def test_an_hdf5_mat_file_without_h5py_is_refused_in_one_line(tmp_path, monkeypatch, capsys):
    source, out = tmp_path / "v73.mat", tmp_path / "p.nc"
    write_hdf5_header(source)
    monkeypatch.setitem(sys.modules, "h5py", None)  # import h5py raises ImportError
    assert main(["import", str(source), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"jns import: error: {source} is a MATLAB v7.3 (HDF5) file, which needs h5py")
    assert len(err.strip().splitlines()) == 1 and not out.exists()


def test_an_hdf5_mat_file_reads_through_h5py(tmp_path, original):
    h5py = pytest.importorskip("h5py")
    source = tmp_path / "v73.mat"
    with h5py.File(source, "w", userblock_size=512) as mat:
        for name, value in authors_layout(original).items():
            mat[name] = np.atleast_2d(value).T  # MATLAB's column-major layout
    with source.open("r+b") as stream:
        write_hdf5_header(tmp_path / "header")
        stream.write((tmp_path / "header").read_bytes()[:128])
    assert_same_packing(import_packing(read_source(source)), original)


def _mat(changes):
    """Write the authors' layout of a packing, ``changes(packing)`` replacing variables."""
    return lambda path, p: scipy.io.savemat(path, authors_layout(p, **changes(p)))


def _lammps(old, new, **options):
    def write(path, packing):
        write_lammps_data(packing, path, **options)
        path.write_text(path.read_text().replace(old, new, 1))

    return write


def _text(content):
    return lambda path, _: path.write_text(content)


def _with_nan(p):
    return {"x": np.where(np.arange(p.n) == 5, np.nan, p.position[:, 0])}


def _coincident(p):
    return {name: np.append(p.position[:-1, k], p.position[0, k]) for k, name in enumerate("xy")}


MALFORMED = {
    "mat missing Dn": (".mat", _mat(lambda p: {"Dn": None}), "lacks the variable(s) Dn"),
    "mat x a matrix": (
        ".mat",
        _mat(lambda p: {"x": np.tile(p.position[:, 0], (2, 1))}),
        "'x' must be a vector",
    ),
    "mat y too short": (".mat", _mat(lambda p: {"y": p.position[:-1, 1]}), "one value per particle"),
    "mat Lx a vector": (".mat", _mat(lambda p: {"Lx": [[1.0, 2.0]]}), "'Lx' must be one number"),
    "mat N differs": (".mat", _mat(lambda p: {"N": 7}), "N = 7, but x has"),
    "mat text x": (".mat", _mat(lambda p: {"x": "abc"}), "'x' must be real numbers"),
    "mat nan": (".mat", _mat(_with_nan), "positions must be finite"),
    "mat infinite box": (".mat", _mat(lambda p: {"Ly": np.inf}), "at most 1e+06, got"),
    "mat coincident": (".mat", _mat(_coincident), "closer than 0.5 of their contact distance"),
    "mat box below a disk": (".mat", _mat(lambda p: {"Lx": 1.2}), "longer than the largest disk"),
    "mat z without Lz": (".mat", _mat(lambda p: {"z": p.position[:, 0][None, :]}), "has z but not Lz"),
    "mat z too short": (
        ".mat",
        _mat(lambda p: {"z": p.position[:-1, 0], "Lz": 9.0}),
        "one value per particle",
    ),
    "mat not a mat": (".mat", _text("x y diameter\n"), "cannot read"),
    "lammps triclinic": (".data", _lammps("", "", triclinic=True), "triclinic box"),
    "lammps atomic": (".data", _lammps("", "", style="atomic"), "atom style atomic"),
    "lammps hybrid": (".data", _lammps("Atoms # sphere", "Atoms # hybrid"), "sub-styles"),
    "lammps count": (".data", _lammps(" atoms\n", "1 atoms\n"), "1 atoms, the Atoms section has"),
    "lammps no ylo": (".data", _lammps("ylo yhi", "yl yh"), "lacks the 'ylo yhi' line"),
    "lammps 3D": (".data", _lammps(" 0 0 0 0\n", " 0.5 0 0 0\n"), "z coordinates differ"),
    "lammps no atoms": (".data", _lammps("Atoms # sphere", "Bodies"), "no Atoms section"),
    "table no box": (".txt", _text("0 0 1\n"), "no box"),
    "table 2 columns": (".txt", _text("# box 5 5\n1 2\n"), "line 2: a row is x, y, diameter"),
    "table words": (".txt", _text("# box 5 5\n1 2 big\n"), "line 2: not a number"),
    "table names": (".txt", _text("# box 5 5\nx y radius\n"), "column names must be"),
    "table gas": (".txt", _text("# box 5 5\n1 1 1\n3 3 1\n"), "every particle is a rattler"),
    "table empty": (".txt", _text("# box 5 5\n"), "has no particles"),
    "binary": (".bin", lambda path, _: path.write_bytes(b"\xff\xfe\x00\x81" * 10), "not a text file"),
}


@pytest.mark.parametrize("name", sorted(MALFORMED))
def test_every_malformed_file_is_refused_in_one_line_and_nothing_written(tmp_path, original, capsys, name):
    suffix, write, message = MALFORMED[name]
    source, out = tmp_path / f"source{suffix}", tmp_path / "p.nc"
    write(source, original)
    assert main(["import", str(source), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("jns import: error: ") and message in err, err
    assert len(err.strip().splitlines()) == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == [source.name]


def test_box_options_are_for_tables_and_must_agree_with_the_file(tmp_path, original, capsys):
    mat, table = tmp_path / "p.mat", tmp_path / "p.txt"
    scipy.io.savemat(mat, authors_layout(original))
    write_table(original, table)
    out = str(tmp_path / "p.nc")
    assert main(["import", str(mat), "--box", "9", "9", "--out", out]) == 2
    assert main(["import", str(table), "--box", "9", "9", "--out", out]) == 2
    assert main(["import", str(table), "--format", "xyz", "--out", out]) == 2
    err = capsys.readouterr().err.splitlines()
    assert "--box is for tables" in err[0] and "differs from the file's box line" in err[1]
    assert "unknown format 'xyz'" in err[2]
    assert (
        main(["import", str(table), "--box", *(repr(float(side)) for side in original.box), "--out", out])
        == 0
    )


def test_the_command_imports_and_refuses_through_its_own_process(tmp_path, original):
    source, out = tmp_path / "packing.data", tmp_path / "p.nc"
    write_lammps_data(original, source)
    ok = subprocess.run([*JNS, "import", str(source), "--out", str(out)], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert "removed 0 rattlers" in ok.stderr and "P_hat" in ok.stderr
    assert_same_packing(read_packing(out), original)
    missing = tmp_path / "missing.mat"
    bad = subprocess.run(
        [*JNS, "import", str(missing), "--out", str(tmp_path / "q.nc")], capture_output=True, text=True
    )
    assert bad.returncode == 2
    assert bad.stderr == f"jns import: error: source file not found: {missing}\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.nc", "packing.data"]


def test_a_studys_declarations_are_checked_and_index_the_packing(tmp_path, original, capsys):
    """--sha256, --n and --p-hat check the source against a config; --p-hat and --seed become
    the P_hat_nominal and seed that the run files record (the study's index of the packing)."""
    from jns.packings.physics import packing_record

    source, out = tmp_path / "tile.mat", tmp_path / "p.nc"
    scipy.io.savemat(source, authors_layout(original))
    digest = hashlib.sha256(source.read_bytes()).hexdigest()
    measured = import_packing(read_source(source)).attrs["P_hat"]
    declared = ["--sha256", digest.upper(), "--n", str(original.n), "--seed", "7"]
    assert main(["import", str(source), *declared, "--p-hat", f"{measured:.3g}", "--out", str(out)]) == 0
    packing = read_packing(out)
    assert packing.attrs["P_hat_nominal"] == float(f"{measured:.3g}") and packing.attrs["seed"] == 7
    record = packing_record(packing)
    assert record["P_hat_target"] == float(f"{measured:.3g}") and record["packing_seed"] == 7
    assert (
        record["packing_origin"] == "imported" and packing_record(original)["packing_origin"] == "generated"
    )
    out.unlink()
    capsys.readouterr()
    refused = {
        "sha256": (["--sha256", "0" * 64], f"sha256 {digest}, but {'0' * 64} is pinned"),
        "sha256 form": (["--sha256", "abc"], "a sha256 is 64 hexadecimal digits, got 'abc'"),
        "N": (["--n", "61"], f"has {original.n} disks, but N = 61 is given (--n)"),
        "P_hat": (["--p-hat", f"{1.02 * measured:.4g}"], "more than 1% apart"),
        "P_hat range": (["--p-hat", "nan"], "--p-hat must be in (0, 0.5], got nan"),
        "seed": (["--seed", "-1"], "--seed must be >= 0"),
    }
    for name, (options, message) in refused.items():
        assert main(["import", str(source), *options, "--out", str(out)]) == 2, name
        err = capsys.readouterr().err
        assert err.startswith("jns import: error: ") and message in err and err.count("\n") == 1, (name, err)
        assert not out.exists()


def test_fetch_writes_a_file_only_when_its_checksum_matches(tmp_path, monkeypatch, capsys):
    """file:// URLs stand for the network; JNS_IMPORT_DIR replaces it by a folder of the files."""
    monkeypatch.delenv("JNS_IMPORT_DIR", raising=False)
    served = tmp_path / "served" / "tile.mat"
    served.parent.mkdir()
    served.write_bytes(b"MATLAB bytes" * 100)
    digest = hashlib.sha256(served.read_bytes()).hexdigest()
    url, out = served.as_uri(), tmp_path / "got" / "tile.mat"
    out.parent.mkdir()
    assert main(["fetch", url, "--sha256", digest, "--out", str(out)]) == 0
    assert out.read_bytes() == served.read_bytes() and f"from {url}" in capsys.readouterr().err
    out.unlink()
    cases = [
        (
            [url, "--sha256", "1" * 64],
            f"{url}: sha256 {digest}, but {'1' * 64} is pinned: not the pinned file",
        ),
        ([url + ".gone", "--sha256", digest], f"cannot download {url}.gone ("),
        (
            ["http://127.0.0.1:9/tile.mat", "--sha256", digest],
            "offline? set JNS_IMPORT_DIR to a folder holding tile.mat",
        ),
        ([str(served), "--sha256", digest], "is not a URL (https://, http:// or file://)"),
        ([url, "--sha256", "xyz"], "a sha256 is 64 hexadecimal digits"),
    ]
    for args, message in cases:
        assert main(["fetch", *args, "--out", str(out)]) == 2, args
        err = capsys.readouterr().err
        assert err.startswith("jns fetch: error: ") and message in err and err.count("\n") == 1, err
        assert list(out.parent.iterdir()) == []
    # a local copy of the files: no network; still checked
    monkeypatch.setenv("JNS_IMPORT_DIR", str(served.parent))
    remote = "https://example.invalid/some/commit/tile.mat"
    assert main(["fetch", remote, "--sha256", digest, "--out", str(out)]) == 0
    assert out.read_bytes() == served.read_bytes() and f"from {served}" in capsys.readouterr().err
    out.unlink()
    assert main(["fetch", remote, "--sha256", "2" * 64, "--out", str(out)]) == 2
    assert main(["fetch", remote.replace("tile", "other"), "--sha256", digest, "--out", str(out)]) == 2
    err = capsys.readouterr().err.splitlines()
    assert "but 2222" in err[0] and f"{served.parent / 'other.mat'} not found: JNS_IMPORT_DIR=" in err[1]
    assert list(out.parent.iterdir()) == []


def test_a_source_made_of_copies_of_a_block_records_the_blocks_period(tmp_path, original, capsys):
    """The authors' long channels are copies of one block along x: a jns packing copied 5 times
    (rattler-free; the copies' x shifted by multiples of its length, in the authors' layout) imports
    with x_period its length and x_copies 5; the packing itself, and one disk moved, are no tiling."""
    from jns.packings.sources import x_period

    copies = 5
    block = Packing(
        position=np.concatenate([original.position + [k * original.box[0], 0.0] for k in range(copies)]),
        diameter=np.tile(original.diameter, copies),
        box=original.box * [copies, 1],
        attrs={"P_hat": original.attrs["P_hat"]},
    )
    source = tmp_path / "channel.mat"
    scipy.io.savemat(source, authors_layout(block))
    out = tmp_path / "channel.nc"
    aspect = float(block.box[0] / block.box[1])
    p_hat = f"{import_packing(read_source(source)).attrs['P_hat']:.3g}"
    study = ["--p-hat", p_hat, "--aspect", f"{aspect:.4g}", "--x-period", f"{original.box[0]:.4g}"]
    assert main(["import", str(source), *study, "--out", str(out)]) == 0
    a = read_packing(out).attrs
    assert a["x_copies"] == copies and a["x_period"] == pytest.approx(original.box[0], rel=1e-12)
    out.unlink()
    # a study declares a long box's aspect, and its declared shape is checked
    for options, message in (
        (["--p-hat", p_hat], f"a long box (L_x / L_y = {aspect:.4g}): declare its aspect (--aspect)"),
        (study[:2] + ["--aspect", f"{1.1 * aspect:.4g}"], "its L_x / L_y is"),
        (study[:4] + ["--x-period", f"{block.box[0]:.6g}"], "its repeat length along x is"),
    ):
        capsys.readouterr()
        assert main(["import", str(source), *options, "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert err.startswith("jns import: error: ") and message in err and err.count("\n") == 1, err
        assert not out.exists()
    assert x_period(original.position, original.diameter, original.box) == (float(original.box[0]), 1)
    moved = block.position.copy()
    moved[7, 1] += 1e-3
    assert x_period(moved, block.diameter, block.box) == (float(block.box[0]), 1)
    # a copy of another size is no copy either
    sizes = block.diameter.copy()
    sizes[original.n + 3] = 1.0 if sizes[3] != 1.0 else 1.4
    assert x_period(block.position, sizes, block.box)[1] == 1
