"""Property-based hostile input: every command's numeric options, every config value and every
way of breaking the packing contract. Each case either succeeds with a valid output or is
refused with exactly one line on stderr, exit status 2, and nothing written (no output, no
temporary beside it).

The CLI runs in-process (jns.cli.main); hypothesis is derandomized, so every run draws the
same cases (``CASES`` per test, below).
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import errno
import io
import os
import socket
import tempfile
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml
from conftest import TINY_CONFIG
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import jns.io.netcdf
from jns.cli import main
from jns.config import validate_config
from jns.errors import JnsError
from jns.io import write_packing
from jns.packings.generator import generate_packing

CASES = {
    "packing": 30,
    "modes": 30,
    "spectrum": 25,
    "wave": 40,
    "fc": 80,
    "plan": 100,
    "damaged": 50,
    "yaml": 150,
    "planned": 100,
}


def hypothesis_settings(name):
    return settings(
        max_examples=CASES[name],
        derandomize=True,
        deadline=None,
        database=None,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
    )


# hostile spellings of a number on the command line: NaN, infinities, signs, zero, huge, tiny,
# overflowing, non-integers where an integer is meant, and things that are not numbers at all
HOSTILE_NUMBERS = [
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1e400",
    "-1",
    "-0.0",
    "0",
    "1e300",
    "-1e300",
    "1e-300",
    "5e-324",
    "1e-9",
    "1e9",
    "40.0",
    "4e1",
    "0x10",
    "1_0",
    "abc",
    "",
    " ",
    "[1]",
    "--",
    "1,5",
]


def number(*valid, floats=True, integers=(-(10**40), 10**40), largest=None):
    """(valid, hostile) strategies of a command-line number: ``valid`` values (cheap to compute);
    hostile spellings, any integer and any float (ranges limited where a valid draw could take
    minutes to compute; ``largest``: finite magnitudes up to it only)."""
    spellings = [v for v in HOSTILE_NUMBERS if largest is None or not _finite_above(v, largest)]
    hostile = [st.sampled_from(spellings), st.integers(*integers).map(str)]
    if floats:
        bounded = {} if largest is None else {"min_value": -largest, "max_value": largest}
        hostile.append(
            st.floats(allow_nan=largest is None, allow_infinity=largest is None, **bounded).map(repr)
        )
    return st.sampled_from([str(v) for v in valid]), st.one_of(hostile)


def _finite_above(text, limit):
    try:
        value = float(text)
    except ValueError:
        return False
    return abs(value) > limit and value != float("inf") and value != float("-inf")


def choice(*valid, hostile=("", "x", "NaN")):
    return st.sampled_from(valid), st.sampled_from(hostile)


@st.composite
def options(draw, **spec):
    """Command-line options (name: (valid, hostile) strategies): all valid, one hostile, or
    each hostile with probability one half."""
    names = sorted(spec)
    mode = draw(st.sampled_from(["valid", "one", "any"]))
    bad = {draw(st.sampled_from(names))} if mode == "one" else set()
    args = []
    for name in names:
        valid, hostile = spec[name]
        if name in bad or (mode == "any" and draw(st.booleans())):
            args += [f"--{name}", draw(hostile)]
        else:
            args += [f"--{name}", draw(valid)]
    return args


def invoke(args, folder: Path, outputs=()) -> tuple[int, list[str], str]:
    """Run ``jns args`` in-process; check the contract on its outcome; (status, stderr lines, stdout)."""
    before = set(os.listdir(folder))
    err, out = io.StringIO(), io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(out):
        try:
            status = main([str(a) for a in args])
        except SystemExit as exit_:  # argparse
            status = exit_.code
    new = set(os.listdir(folder)) - before
    lines = err.getvalue().strip().splitlines()
    if status == 0:
        assert new == {Path(o).name for o in outputs}, (args, new)
    else:
        assert status == 2, (args, status, err.getvalue())
        assert len(lines) == 1 and "error" in lines[0], (args, err.getvalue())
        assert new == set(), (args, new)  # no output and no temporary left beside it
    return status, lines, out.getvalue()


@contextlib.contextmanager
def written(args):
    """:func:`invoke` of ``jns args --out <scratch file>``; the output file, open, if the run
    succeeded, else None."""
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "out.nc"
        if invoke([*args, "--out", out], Path(folder), [out])[0] != 0:
            yield None
        else:
            with xr.open_dataset(out) as ds:
                yield ds


def value(args, option: str) -> str:
    """The value given to ``--option`` in ``args``."""
    return args[args.index(f"--{option}") + 1]


@pytest.fixture(scope="module")
def tile(tmp_path_factory):
    """A 40-disk packing file: cheap for every command."""
    path = tmp_path_factory.mktemp("tile") / "p40.nc"
    write_packing(generate_packing(40, 0.1, 1), path, {"command": "test"})
    return path


@hypothesis_settings("packing")
@given(
    args=options(
        **{
            "n": number(10, 12, 40, floats=False, integers=(-20, 70)),
            "p-hat": number(0.1, 0.3),
            "seed": number(0, 1, 7),
            "aspect": number(1, 1.5, 2.0),
        }
    )
)
def test_packing_options(args):
    with written(["packing", *args]) as ds:
        if ds is not None:
            p_hat = float(value(args, "p-hat"))
            assert abs(ds.attrs["P_hat"] - p_hat) <= 0.01 * p_hat


@hypothesis_settings("modes")
@given(
    args=options(
        **{
            "gamma-hat": number(0, 0.1, 30.0),
            "omega-max": number(0.5, 2.0),
            "method": choice("auto", "dense", "contour", hostile=("qz", "", "DENSE")),
            "springs": choice("unstressed", "stressed"),
            "dashpots": choice("full", "normal", hostile=("tangential", "")),
        }
    )
)
def test_modes_options(tile, args):
    with written(["modes", tile, *args]) as ds:
        if ds is not None:
            assert np.isfinite(ds.omega_hat).all() and float(ds.backward_error.max()) <= 1e-8


def check_spectrum_file(ds, k_max):
    """A spectrum is measured, not extrapolated: S finite and >= 0, every fitted line centred
    inside the frequency grid with a width >= 0."""
    assert ds.sizes["n"] > 0 and np.isfinite(ds.S).all() and float(ds.S.min()) >= 0
    assert float(ds.k_hat.max()) <= k_max + 1e-12
    fitted = np.isfinite(ds.omega_spectral.values)
    assert (ds.beta_spectral.values[fitted] >= 0).all()
    omega = ds.omega_spectral.values[fitted]
    assert ((omega >= float(ds.omega_hat.min())) & (omega <= float(ds.omega_hat.max()))).all()


@hypothesis_settings("spectrum")
@given(
    args=options(
        **{
            "gamma-hat": number(0.1, 0.01, 30, 100),
            "k-max": number(1.0, 2.5, 6.28),
            "omega": number(0.5, 1.5),
            "broadening": number(0.03, 0.1),
            "polarization": choice("compression", "shear", hostile=("bend", "")),
            "springs": choice("unstressed", "stressed"),
            "dashpots": choice("full", "normal", hostile=("tangential", "")),
        }
    )
)
def test_spectrum_options(tile, args):
    with written(["spectrum", tile, *args]) as ds:
        if ds is not None:
            assert ds.attrs["polarization"] == value(args, "polarization")
            check_spectrum_file(ds, float(value(args, "k-max")))


@pytest.mark.parametrize(
    "options, message",
    [
        ("--gamma-hat 1e300", "gamma_hat = 1e+300 is above 100"),
        ("--gamma-hat 100.5", "is above 100"),
        ("--k-max 1e6", "k_max must be in (0, 2 pi]"),
        ("--k-max 1e4", "k_max must be in (0, 2 pi]"),
        ("--k-max 1e300", "k_max must be in (0, 2 pi]"),
        ("--k-max 1e-300", "no wavevector fits in the box"),
        ("--omega 1e300", "--omega 1e+300 is outside"),
        ("--omega 1e-300 0.5", "--omega 1e-300 is outside"),
        ("--gamma-hat 0 --broadening 0", "gamma_hat = 0 needs broadening > 0"),
    ],
)
def test_spectrum_refuses_what_it_cannot_measure(tile, tmp_path, options, message):
    args = ["--polarization", "shear", *options.split()]
    args = ["spectrum", tile, *(args if "--gamma-hat" in args else [*args, "--gamma-hat", "0.1"])]
    status, lines, _ = invoke([*args, "--out", tmp_path / "s.nc"], tmp_path)
    assert status == 2 and message in lines[0], lines


@pytest.mark.parametrize("gamma_hat", [1.0, 10.0, 100.0])
def test_overdamped_spectra_have_no_line_outside_their_grid(tile, gamma_hat):
    """Overdamped responses peak at the grid's edge: no line is extrapolated out of them (Omega
    came out at 1e39 and beta at 1e78 at gamma_hat 1, negative at 1e300)."""
    with written(
        ["spectrum", tile, "--gamma-hat", gamma_hat, "--polarization", "compression", "--k-max", "2.5"]
    ) as ds:
        check_spectrum_file(ds, 2.5)


def test_the_spectrum_memory_estimate_refuses_before_allocating():
    from jns.modes.spectrum import check_spectrum_size

    assert check_spectrum_size(40, (7.0, 7.0), 2 * np.pi, 300) < 10  # seconds
    with pytest.raises(JnsError, match="would need about .* GiB, more than half of 1 GiB"):
        check_spectrum_size(10**6, (1054.0, 1054.0), 2 * np.pi, 300, memory=2**30)


def test_modes_that_cannot_fit_are_refused_before_solving(tile, tmp_path, monkeypatch):
    """The dense solve's memory (jns.plan.modes_cost, jns plan's estimate too) against the limit:
    one line, nothing written, before the packing's matrices are built."""
    import jns.modes.solve

    monkeypatch.setenv("JNS_MEMORY_GIB", "1e-4")
    monkeypatch.setattr(jns.modes.solve, "solve_modes", None)  # never reached
    status, lines, _ = invoke(["modes", tile, "--gamma-hat", "0.1", "--out", tmp_path / "m.nc"], tmp_path)
    assert status == 2 and "dense modes for N = 40 need about 0.00091 GiB, above the limit of" in lines[0]


def test_a_long_solve_prints_the_plan_s_estimate_first(tile, monkeypatch):
    import jns.plan

    monkeypatch.setattr(jns.plan, "modes_cost", lambda *args: (150.0, 0.0))
    err = io.StringIO()
    with contextlib.redirect_stderr(err), tempfile.TemporaryDirectory() as folder:
        assert main(["modes", str(tile), "--gamma-hat", "0.1", "--out", f"{folder}/m.nc"]) == 0
    assert err.getvalue().splitlines()[0] == "modes: about 2 minutes (jns.plan's estimate)"


def test_a_long_wave_run_prints_the_plan_s_estimate_first(tile, monkeypatch):
    """jns wave's estimate is jns plan's (jns.plan.estimate_seconds of its runs)."""
    import jns.plan
    import jns.waves.run

    estimates = []
    monkeypatch.setattr(jns.plan, "estimate_seconds", lambda *args: estimates.append(args) or 100.0)
    monkeypatch.setattr(jns.waves.run, "run_sweep", lambda *args, **kwargs: iter(()))
    err = io.StringIO()
    request = "--polarization shear compression --gamma-hat 0.1 --omega-hat 0.5 --solver lammps"
    with contextlib.redirect_stderr(err), tempfile.TemporaryDirectory() as folder:
        main(["wave", str(tile), *request.split(), "--out", f"{folder}/s.nc", f"{folder}/c.nc"])
    assert err.getvalue().splitlines()[0] == "wave: about 3 minutes (jns.plan's estimate)"
    assert [(stage, run["polarization"]) for stage, run, _ in estimates] == [
        ("wave", "shear"),
        ("wave", "compression"),
    ]


def test_the_plan_and_the_commands_share_one_cost_estimate():
    """jns plan's modes memory and time are the command's own estimate (jns.plan.modes_cost):
    the pictures' dense solve at N = 1600 needs its companion matrix, above the measured peak."""
    from jns.modes.qep import dense_bytes
    from jns.modes.solve import check_modes_size
    from jns.plan import estimate_seconds, memory_mb

    config = {"modes": {"omega_max": 0.1}}
    run = {"N": 1600, "P_hat": 0.1}
    assert (
        memory_mb("mode_vectors", run, config)
        >= dense_bytes(3200, 2) / 2**20
        > memory_mb("modes", run, config)
    )
    for stage, method in (("mode_vectors", "dense"), ("modes", "auto")):
        seconds = check_modes_size(1600, method, 0.1, stage == "mode_vectors", memory=2**40)
        assert estimate_seconds(stage, run, config) == seconds
    with pytest.raises(JnsError, match="dense up to N = 3000"):
        check_modes_size(3002, "dense", 0.1)


@hypothesis_settings("wave")
@given(
    args=options(
        **{
            "gamma-hat": number(0, 0.1),
            "omega-hat": number(0.5, 1.0, floats=False, integers=(-2, 2)),
            "tiles": number(2, 4, "auto", floats=False, integers=(-2, 8)),
            "dt": number(0.05, 0.03, floats=False, integers=(-2, 2)),
            "solver": choice("frequency", "lammps", hostile=("fem", "")),
            "polarization": choice("compression", "shear", hostile=("bend", "")),
            "unwrap": choice("slabs", "particles"),
        }
    )
)
def test_wave_options(tile, args):
    with written(["wave", tile, *args]) as ds:
        if ds is not None:
            assert ds.attrs["polarization"] == value(args, "polarization")
            assert ds.attrs["solver"] == value(args, "solver")


@hypothesis_settings("fc")
@given(
    args=options(
        **{
            "diameter": number(200e-6, 1e-3),
            "wave-speed": number(1700, 300),
            "young-modulus": number(70e9, 1e8),
            "poisson-ratio": number(0.17, -0.5, 0.49),
            "buoyant-density": number(1650, 100),
            "depth": number(0.02, 10),
        },
        prefactor=choice("paper", "hertz"),
    )
)
def test_fc_options(args):
    with tempfile.TemporaryDirectory() as folder:
        status, _, printed = invoke(["fc", *args], Path(folder))
        if status == 0:
            assert "f_c = " in printed and "nan" not in printed and "inf" not in printed


# hostile YAML for a config value: NaN, infinities, signs, zero, huge, floats where integers are
# meant, exponent forms YAML 1.1 reads as strings, wrong types
HOSTILE_YAML = [
    ".nan",
    ".inf",
    "-.inf",
    "-1",
    "0",
    "-0.0",
    "1e300",
    "1.0e300",
    "1e-300",
    "40.0",
    "4e1",
    "1e-1",
    "2.5",
    "abc",
    "''",
    "null",
    "true",
    "[]",
    "[1]",
    "[40.0]",
    "[-40]",
    "[.nan]",
    "[1e300]",
    "{}",
    "{a: 1}",
    "1e9",
    "1e-30",
    "1e30",
    "[1e9]",
    "[1e-300]",
    "99999999999999999999999999",
    "[99999999999999999999999999]",
]


def config_leaves(config, where=()):
    """Every value's key path in a config, lists too (their items and the list itself)."""
    if isinstance(config, dict):
        for key, value in config.items():
            yield (*where, key)
            yield from config_leaves(value, (*where, key))
    elif isinstance(config, list):
        for index in range(len(config)):
            yield (*where, index)


TINY = yaml.safe_load(TINY_CONFIG)
LEAVES = list(config_leaves(TINY))


def replaced(config, path, value):
    config = copy.deepcopy(config)
    target = config
    for key in path[:-1]:
        target = target[key]
    if value is KeyError:
        del target[path[-1]]
    else:
        target[path[-1]] = value
    return config


@hypothesis_settings("plan")
@given(
    changes=st.lists(
        st.tuples(st.sampled_from(LEAVES), st.sampled_from([*HOSTILE_YAML, KeyError])), min_size=1, max_size=2
    )
)
def test_config_values(changes):
    config = TINY
    for path, value in changes:
        try:
            config = replaced(
                config, path, KeyError if value is KeyError else yaml.safe_load(f"x: {value}")["x"]
            )
        except (KeyError, IndexError, TypeError):
            pass  # an earlier change removed or replaced this path
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "c.yaml"
        path.write_text(yaml.safe_dump(config))
        status, lines, printed = invoke(["plan", path], Path(folder))
        try:
            validate_config(yaml.safe_load(path.read_text()))
            valid = True
        except JnsError:
            valid = False
        assert (status == 0) == valid  # the Snakefile's validation and jns plan agree
        if status == 0:
            assert "simulation jobs" in printed


def test_exponent_numbers_without_a_dot_are_numbers(tmp_path):
    """YAML 1.1 reads 1e-1 as a string; a config may write numbers so."""
    path = tmp_path / "c.yaml"
    path.write_text(TINY_CONFIG.replace("gamma_hat: [0.1]", "gamma_hat: [1e-1]"))
    status, _, printed = invoke(["plan", path], tmp_path)
    assert status == 0 and "simulation jobs" in printed
    assert validate_config(yaml.safe_load(path.read_text()))["waves"]["gamma_hat"] == [0.1]


# the ways a packing file can break the contract (jns.io.read_packing, jns.packings.physics.check_packing)
def _drop(name):
    return lambda ds, draw: ds.drop_vars(name)


def _poison(name, value):
    def damage(ds, draw):
        values = ds[name].values.copy()
        index = draw(st.integers(0, values.size - 1))
        values.flat[index] = value
        return ds.assign({name: (ds[name].dims, values)})

    return damage


def _duplicate(ds, draw):
    """A copy of one particle, up to 1e-3 away from it."""
    k = draw(st.integers(0, ds.sizes["particle"] - 1))
    offset = draw(st.sampled_from([0.0, 1e-12, 1e-9, 1e-6, 1e-3]))
    position = np.vstack([ds.position.values, ds.position.values[k] + offset])
    diameter = np.append(ds.diameter.values, ds.diameter.values[k])
    return xr.Dataset(
        {"position": (("particle", "xy"), position), "diameter": (("particle",), diameter), "box": ds.box}
    )


def _rattler(ds, draw):
    """One particle's neighbours pushed away, or a far disk added in a grown box."""
    if draw(st.booleans()):
        box = ds.box.values * 3
        position = np.vstack([ds.position.values, box * 0.6])
        return xr.Dataset(
            {
                "position": (("particle", "xy"), position),
                "diameter": (("particle",), np.append(ds.diameter.values, 1.0)),
                "box": (("xy",), box),
            }
        )
    keep = np.ones(ds.sizes["particle"], bool)
    keep[draw(st.integers(0, len(keep) - 1))] = (
        False  # removing one disk leaves its neighbours short of contacts
    )
    return ds.isel(particle=keep)


def _bytes(kind):
    def damage(path: Path, draw):
        data = path.read_bytes()
        if kind == "truncated":
            path.write_bytes(data[: draw(st.integers(0, len(data) - 1))])
        elif kind == "garbage":
            path.write_bytes(bytes(draw(st.binary(min_size=0, max_size=64))))
        elif kind == "text":
            path.write_text("position, diameter, box\n")
        else:  # a folder in its place
            path.unlink()
            path.mkdir()

    return damage


DATASET_DAMAGES = {
    "no position": _drop("position"),
    "no diameter": _drop("diameter"),
    "no box": _drop("box"),
    "nan position": _poison("position", np.nan),
    "inf position": _poison("position", np.inf),
    "far position": _poison("position", 1e300),
    "nan diameter": _poison("diameter", np.nan),
    "zero diameter": _poison("diameter", 0.0),
    "negative diameter": _poison("diameter", -1.0),
    "huge diameter": _poison("diameter", 1e300),
    "huge box": _poison("box", 1e300),
    "nan box": _poison("box", np.nan),
    "zero box": _poison("box", 0.0),
    "negative box": _poison("box", -5.0),
    "tiny box": _poison("box", 0.5),
    "inf box": _poison("box", np.inf),
    "duplicate": _duplicate,
    "rattler": _rattler,
    "empty": lambda ds, draw: ds.isel(particle=slice(0, 0)),
    "three columns": lambda ds, draw: xr.Dataset(
        {
            "position": (("particle", "xy"), np.hstack([ds.position.values, ds.position.values[:, :1]])),
            "diameter": ds.diameter,
            "box": (("xy",), np.append(ds.box.values, 1.0)),
        }
    ),
    "transposed": lambda ds, draw: ds.assign(position=ds.position.transpose()),
    "strings": lambda ds, draw: ds.assign(
        diameter=("particle", np.array(["d"] * ds.sizes["particle"], dtype=object))
    ),
}
FILE_DAMAGES = {kind: _bytes(kind) for kind in ("truncated", "garbage", "text", "folder")}


@hypothesis_settings("damaged")
@given(damage=st.sampled_from(sorted(DATASET_DAMAGES) + sorted(FILE_DAMAGES)), data=st.data())
def test_damaged_packings_get_the_same_refusal_from_every_command(tile, damage, data):
    with tempfile.TemporaryDirectory() as folder:
        folder = Path(folder)
        path = folder / "bad.nc"
        if damage in DATASET_DAMAGES:
            with xr.open_dataset(tile) as ds:
                DATASET_DAMAGES[damage](ds.load(), data.draw).to_netcdf(path, unlimited_dims=["particle"])
        else:
            path.write_bytes(tile.read_bytes())
            FILE_DAMAGES[damage](path, data.draw)
        results = {}
        for command, options in (
            ("modes", ["--gamma-hat", "0.1"]),
            (
                "wave",
                [
                    "--polarization",
                    "shear",
                    "--gamma-hat",
                    "0.1",
                    "--omega-hat",
                    "0.5",
                    "--tiles",
                    "2",
                    "--solver",
                    "frequency",
                ],
            ),
        ):
            out = folder / f"{command}.nc"
            status, lines, _ = invoke([command, path, *options, "--out", out], folder, [out])
            results[command] = (status, lines[0].split("error: ", 1)[1] if status else "")
            out.unlink(missing_ok=True)
        assert results["modes"] == results["wave"], results
        assert results["modes"][0] == 2 or damage in ("rattler", "duplicate"), (
            results
        )  # these may leave a valid packing


def test_an_output_that_is_an_input_or_another_output_is_refused(tile, tmp_path):
    copy = tmp_path / "p.nc"
    copy.write_bytes(tile.read_bytes())
    status, lines, _ = invoke(["modes", copy, "--gamma-hat", "0.1", "--out", copy], tmp_path)
    assert status == 2 and "is the same file as the input" in lines[0]
    link = tmp_path / "link.nc"
    link.symlink_to(copy)
    request = "--polarization compression shear --gamma-hat 0.1 --omega-hat 0.5 --tiles 2 --solver frequency"
    wave = ["wave", copy, *request.split()]
    assert "same file as the input" in invoke([*wave, "--out", tmp_path / "c.nc", link], tmp_path)[1][0]
    status, lines, _ = invoke([*wave, "--out", tmp_path / "w.nc", tmp_path / "w.nc"], tmp_path)
    assert status == 2 and "is the same file as the output" in lines[0]
    assert copy.read_bytes() == tile.read_bytes()


def _special_files(folder: Path):
    """(name, path) of what an output may not replace: a FIFO, a folder, a socket if the system
    allows one here, and links to /dev/null and to the FIFO."""
    os.mkfifo(folder / "fifo.nc")
    (folder / "dir.nc").mkdir()
    (folder / "null.nc").symlink_to(os.devnull)  # a link: a failure replaces it, not /dev/null
    (folder / "link.nc").symlink_to(folder / "fifo.nc")
    made = [("a FIFO", "fifo.nc"), ("a folder", "dir.nc"), ("a character device", "null.nc")]
    made.append(("a FIFO", "link.nc"))
    with contextlib.suppress(OSError):  # AF_UNIX paths are limited to about 100 bytes
        server = socket.socket(socket.AF_UNIX)
        server.bind(str(folder / "sock.nc"))
        server.close()
        made.append(("a socket", "sock.nc"))
    return made


def test_an_output_that_is_not_a_regular_file_is_refused_and_kept(tile, tmp_path):
    """The atomic write renames its temporary over the output: a device, FIFO, folder or socket
    (or a link to one) would become a regular file. Refused before any work, left as it was."""
    special = _special_files(tmp_path)
    before = {name: os.lstat(tmp_path / name) for _, name in special}
    null = os.stat(os.devnull)
    for kind, name in special:
        out = tmp_path / name
        for args in (
            ["packing", "--n", 40, "--p-hat", 0.1, "--seed", 1],
            ["modes", tile, "--gamma-hat", 0.1],
        ):
            status, lines, _ = invoke([*args, "--out", out], tmp_path)
            assert status == 2 and lines[0].endswith(f"output {out} is {kind}, not a regular file: refused")
        after = os.lstat(out)
        assert (after.st_mode, after.st_ino) == (before[name].st_mode, before[name].st_ino)
    assert (os.stat(os.devnull).st_mode, os.stat(os.devnull).st_rdev) == (null.st_mode, null.st_rdev)


def test_an_output_name_too_long_for_the_file_system_is_refused(tile, tmp_path):
    """Past the name limit (255 bytes here), and a name that fits but whose temporary does not."""
    limit = os.pathconf(tmp_path, "PC_NAME_MAX")
    for length in (limit + 10, limit - 3):
        out = tmp_path / ("x" * (length - 3) + ".nc")
        status, lines, _ = invoke(["modes", tile, "--gamma-hat", 0.1, "--out", out], tmp_path)
        assert status == 2 and "output name too long for the file system" in lines[0]


@pytest.mark.parametrize(
    "failure, message",
    [
        (OSError(errno.ENOSPC, "No space left on device"), "No space left on device"),
        (RuntimeError("NetCDF: HDF error"), "NetCDF: HDF error (a full disk"),
    ],
)
def test_a_full_disk_ends_in_one_line_and_keeps_the_old_file(tile, tmp_path, monkeypatch, failure, message):
    out = tmp_path / "m.nc"
    out.write_bytes(b"the previous result")

    def full_disk(*args):
        raise failure

    monkeypatch.setattr(jns.io.netcdf, "_write_flat", full_disk)
    status, lines, _ = invoke(["modes", tile, "--gamma-hat", 0.1, "--out", out], tmp_path)
    assert status == 2 and lines[0].startswith(f"jns modes: error: cannot write {out}: {message}")
    assert "MiB free there" in lines[0]
    assert out.read_bytes() == b"the previous result"  # and no temporary beside it (invoke)


def test_an_unwritable_output_folder_is_refused_before_any_work(tile, tmp_path):
    status, lines, _ = invoke(["modes", tile, "--gamma-hat", "0.1", "--out", "/proc/m.nc"], tmp_path)
    assert status == 2 and lines[0].startswith("jns modes: error: cannot write in the output folder /proc")


EXTREME = st.one_of(
    st.floats(1e-300, 1e300),
    st.integers(-300, 300).map(lambda e: 10.0**e),
    st.sampled_from([0.0, 0.03, 0.1, 2.5, 2 * np.pi, 100.0]),
)


@hypothesis_settings("spectrum")
@given(gamma_hat=EXTREME, k_max=EXTREME, broadening=EXTREME)
def test_a_spectrum_the_config_accepts_completes(tile, gamma_hat, k_max, broadening):
    """What the config check accepts, jns spectrum measures (on a tile of the config's N and P_hat)."""
    config = replaced(TINY, ("spectra",), {**TINY["spectra"], "P_hat": [0.1], "gamma_hat": [gamma_hat]})
    config["spectra"].update(k_max=k_max, broadening=broadening)
    try:
        validate_config(config)
    except JnsError:
        return
    args = ["spectrum", tile, "--gamma-hat", gamma_hat, "--polarization", "compression"]
    with written([*args, "--k-max", k_max, "--broadening", broadening]) as ds:
        assert ds is not None
        check_spectrum_file(ds, k_max)


@pytest.mark.parametrize("seed", [2**63, 99999999999999999999999999])
def test_seeds_beyond_64_bits_are_refused_by_the_command_and_the_config(tmp_path, seed):
    command = ["packing", "--n", "10", "--p-hat", "0.3", "--seed", seed, "--out", tmp_path / "p.nc"]
    status, lines, _ = invoke(command, tmp_path)
    assert status == 2 and "the seed must be an integer from 0 to 2^63 - 1" in lines[0]
    sections = ("packings", "modes", "waves", "spectra", "long_channels", "zero_damping")
    for path in [(section, "seeds") for section in sections]:
        with pytest.raises(JnsError, match="the seed must be an integer from 0 to 2"):
            validate_config(replaced(TINY, path, [seed]))
    assert validate_config(replaced(TINY, ("packings", "seeds"), [2**63 - 1]))


@pytest.mark.parametrize(
    "path, value, message",
    [
        (("spectra", "gamma_hat"), [1e300], "gamma_hat = 1e+300 is above 100"),
        (("spectra", "k_max"), 1e6, "k_max must be in (0, 2 pi]"),
        (("spectra", "k_max"), 0.1, "no wavevector fits in the box"),
        (("waves", "omega_over_omega_c"), [1e9], "the highest frequency any disk network can have"),
        (("waves", "gamma_hat"), [1e3], "is above 100"),
        # above the planned band top (1.9, at P_hat 0.1: ratio 6.01), below sqrt(20)
        (("waves", "omega_over_omega_c"), [6.1], "omega_hat 1.929 is at or above 1.9, below which every"),
        (("waves", "gamma_hat"), [5.0], "time step 0.05 may be unstable at gamma_hat 5.0"),
        (("modes", "N"), [4000], "omega_max 0.6 may hold more than 0.25 of the modes"),
    ],
)
def test_the_config_runs_every_command_check(path, value, message):
    with pytest.raises(JnsError, match=message.replace("(", r"\(").replace("]", r"\]").replace("+", r"\+")):
        validate_config(replaced(TINY, path, value))


def test_the_config_refuses_a_picture_run_beyond_the_dense_solver():
    config = replaced(TINY, ("modes", "N"), [4000])
    config["modes"]["omega_max"] = 0.1
    with pytest.raises(JnsError, match="need a 16000-square matrix .* the mode pictures solve the smallest"):
        validate_config(config)


# the extremes of the two-tile channels of 3169 packings of jns packing (N 10 to 400, P_hat 1e-5
# to 0.5, either spring model): the lowest and highest highest frequency, the largest ||Gamma'||;
# and the lowest frequency below which a quarter of a packing's modes lie (N 40 to 400)
LOWEST_TOP, HIGHEST_TOP, LARGEST_DAMPING, LOWEST_QUARTER = 1.99, 2.53, 10.07, 0.71

# hostile but valid-looking values of the config keys whose runs a job could refuse
PLANNED = {
    ("packings", "N"): [[10], [40], [1600], [20000]],
    ("packings", "P_hat"): [[1e-5], [0.1], [0.5], [1e-3, 0.5]],
    ("modes", "N"): [[10], [40], [502], [3000], [3002], [9000, 40]],
    ("modes", "omega_max"): [1e-6, 0.01, 0.1, 0.59, 0.6, 2.0, 100.0],
    ("modes", "gamma_hat"): [[0], [1e-300], [100]],
    ("modes", "springs"): ["stressed"],
    ("modes", "large"): [{"N": [16000], "P_hat": [0.001], "gamma_hat": [0.001]}],
    ("waves", "N"): [[10], [12], [1600]],
    ("waves", "P_hat"): [[1e-5], [0.001], [0.5]],
    ("waves", "gamma_hat"): [[0], [0.25], [1.9], [2.0], [5.0], [100]],
    ("waves", "omega_over_omega_c"): [[1e-3], [0.1], [2.6], [2.7], [6.0], [10.0], [1e4]],
    ("waves", "omega_hat_max"): [1.9, 2.0, 2.4, 4.4, 1e9],
    ("waves", "tiles"): [2, 1000, "auto"],
    ("waves", "dt"): [1e-4, 0.05, 0.3, 1.0],
    ("waves", "springs"): ["stressed"],
    ("waves", "solvers"): [["frequency"], ["lammps"]],
    ("waves", "lammps_subset"): [{"P_hat": [0.5], "gamma_hat": [3.0], "omega_over_omega_c": [2.7]}],
    ("long_channels", "length"): [1e-3, 60, 1e4, 1e7],
    ("long_channels", "N"): [[10], [1600]],
    ("zero_damping", "P_hat"): [[1e-5], [0.5]],
    ("spectra", "k_max"): [1e-3, 0.1, 2.5, 2 * np.pi, 7.0],
    ("spectra", "broadening"): [0, 1e-300, 0.03, 0.49],
    ("spectra", "gamma_hat"): [[0], [0, 100]],
    ("spectra", "N"): [[10], [9000]],
}


def job_checks(config):
    """Every planned run of ``config`` through the checks its job makes (its command's request),
    with the packings' measured extremes for what only a packing tells (its band top, damping,
    mode count)."""
    from jns.modes.contour import MEMORY_FRACTION
    from jns.modes.solve import DENSE_MAX_N, resolved_method
    from jns.plan import (
        long_packing_runs,
        mode_runs,
        packing_runs,
        picture_runs,
        spectrum_runs,
        tile_side,
        wave_runs,
    )
    from jns.requests import ModesRequest, PackingRequest, SpectrumRequest, WaveRequest
    from jns.waves.limits import MAX_NODE_MEMORY, stable_time_step

    for run in packing_runs(config) + long_packing_runs(config):
        PackingRequest.from_run(run)
    m = config["modes"]
    for run, pictures in [(r, False) for r in mode_runs(config)] + [(r, True) for r in picture_runs(config)]:
        PackingRequest.from_run(run)
        request = ModesRequest.from_run(config, run, pictures)
        request.check_size(run["N"], memory=MEMORY_FRACTION * MAX_NODE_MEMORY)
        if resolved_method(run["N"], request.method) == "contour" and run["N"] > DENSE_MAX_N:
            assert m["omega_max"] < LOWEST_QUARTER  # no dense fallback needed
    for run in wave_runs(config):
        request = WaveRequest.from_run(config, run)
        request.check_drives(lambda g: (LOWEST_TOP, stable_time_step(HIGHEST_TOP, g * LARGEST_DAMPING)))
        tile = (run["N"] * run["aspect"], run["aspect"] * tile_side(run["N"], run["P_hat"]))
        request.check_size(*tile, MAX_NODE_MEMORY)
    for run in spectrum_runs(config):
        side = tile_side(run["N"], run["P_hat"])
        SpectrumRequest.from_run(config, run).check_size(run["N"], (side, side), MAX_NODE_MEMORY)


@hypothesis_settings("planned")
@given(changes=st.lists(st.sampled_from(sorted(PLANNED, key=str)), min_size=1, max_size=4), data=st.data())
def test_every_run_of_an_accepted_config_passes_its_job_checks(changes, data):
    """What jns plan accepts, every job starts: no request check of a planned run refuses it."""
    config = TINY
    for path in changes:
        config = replaced(config, path, data.draw(st.sampled_from(PLANNED[path])))
    try:
        config = validate_config(config)
    except JnsError:
        return
    job_checks(config)


def test_the_planned_band_top_is_below_the_lowest_measured():
    """The 10-disk packing of the lowest band top measured (1.99: a near-square network, every
    particle of its two-tile channel with 4 contacts) is above the planned floor; its drives at
    the floor run, at the planned stable time step too."""
    from jns.waves.channel import tile_channel
    from jns.waves.limits import BAND_TOP_FLOOR, check_drive, network_limits, planned_limits

    channel = tile_channel(generate_packing(10, 0.001, 179), 2)
    for springs in ("unstressed", "stressed"):
        for gamma_hat in (0.0, 0.25, 100.0):
            top, dt_stable = network_limits(channel, gamma_hat, springs)
            assert LOWEST_TOP - 0.01 < top < HIGHEST_TOP and top > BAND_TOP_FLOOR
            planned = planned_limits(gamma_hat)
            assert planned[1] <= dt_stable
            check_drive(gamma_hat, 0.999 * planned[0], 0.999 * planned[1], (top, dt_stable))


def test_a_spectrum_without_damping_needs_broadening_in_the_config_too():
    config = replaced(TINY, ("spectra", "gamma_hat"), [0])
    config["spectra"]["broadening"] = 0
    with pytest.raises(JnsError, match="gamma_hat = 0 needs broadening > 0"):
        validate_config(config)


# hostile config text: pieces of YAML syntax (anchors, aliases, merge keys, tags, flow and block
# collections, keys twice, tabs, documents) and bytes that are not UTF-8, joined at random
YAML_PIECES = [
    TINY_CONFIG,
    "packings: {N: [40], P_hat: [0.1], seeds: [1]}\n",
    "packings: &p {N: [40]}\n",
    "modes: *p\n",
    "<<: *p\n",
    "a: &a [1, 2]\nb: [*a, *a]\n",
    "packings:\n  N: [40]\n  N: [60]\n",
    "!!python/object:os.system {}\n",
    "? [1, 2]\n: 3\n",
    "---\n",
    "...\n",
    "\t- 1\n",
    "- 1\n",
    "{",
    "]",
    ": :\n",
    "x: 1e400\n",
    "x: !!binary aGk=\n",
    "'\n",
]


@hypothesis_settings("yaml")
@given(
    pieces=st.lists(
        st.one_of(st.sampled_from(YAML_PIECES).map(str.encode), st.binary(max_size=24)),
        min_size=1,
        max_size=4,
    )
)
def test_config_files_of_any_shape_and_encoding(pieces):
    """jns plan on any bytes: a plan, or one line and status 2; an accepted file is UTF-8 YAML
    without anchors or aliases and without a key twice."""
    data = b"".join(pieces)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "c.yaml"
        path.write_bytes(data)
        status, lines, printed = invoke(["plan", path], Path(folder))
    if status == 0:
        assert "simulation jobs" in printed
        text = data.decode("utf-8")
        assert "&" not in text and "*" not in text
        assert "N: [40]\n  N: [60]" not in text


def test_a_billion_laughs_is_refused_at_once(tmp_path):
    laughs = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]\n" + "".join(
        f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 9)}]\n" for i in range(1, 9)
    )
    path = tmp_path / "c.yaml"
    path.write_text(TINY_CONFIG + laughs.replace("a0: &a0", "waves_extra: &a0"))
    status, lines, _ = invoke(["plan", path], tmp_path)
    assert status == 2 and "anchors and aliases (&, *) are not allowed" in lines[0]


@pytest.mark.parametrize(
    "text, message",
    [
        (
            TINY_CONFIG + "packings: {N: [60], P_hat: [0.1], seeds: [1]}\n",
            "the key 'packings' is given twice",
        ),
        (TINY_CONFIG.replace("seeds: [1, 2]}", "seeds: [1, 2], N: [60]}"), "the key 'N' is given twice"),
        (TINY_CONFIG + "#" * 2**20, "a config is at most 1024 kB"),
    ],
)
def test_duplicate_keys_and_huge_configs_are_refused(tmp_path, text, message):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    status, lines, _ = invoke(["plan", path], tmp_path)
    assert status == 2 and message in lines[0], lines


def test_a_config_not_in_utf8_is_one_line(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_bytes(TINY_CONFIG.encode() + b"# caf\xe9\n")
    status, lines, _ = invoke(["plan", path], tmp_path)
    assert status == 2 and "not UTF-8 text" in lines[0]


def _store_options():
    """(command, option, values) of every option of every jns command that takes a value: the
    option's strings and as many values as it takes."""
    from jns.cli import _StoreOnce, build_parser

    commands = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return [
        (name, action.option_strings[0], action.nargs if isinstance(action.nargs, int) else 1)
        for name, parser in commands.choices.items()
        for action in parser._actions
        if isinstance(action, _StoreOnce)
    ]


@pytest.mark.parametrize("command, option, values", _store_options())
def test_an_option_given_twice_is_refused(tmp_path, command, option, values):
    """argparse would keep the last of --n 40 --n 42; every option of every command refuses it."""
    args = [
        command,
        "p.nc",
        option,
        *["1"] * values,
        "--gamma-hat" if option != "--gamma-hat" else "--out",
        "1",
        option,
        *["2"] * values,
    ]
    status, lines, _ = invoke(args, tmp_path)
    assert status == 2 and f"{option} given twice" in lines[0], lines


def test_repeated_options_of_the_issue_are_refused(tile, tmp_path):
    for args in (
        ["packing", "--n", "40", "--n", "42", "--p-hat", "0.1", "--seed", "1", "--out", tmp_path / "p.nc"],
        ["wave", tile, "--polarization", "shear", "--polarization", "compression", "--gamma-hat", "0.1"],
        ["spectrum", tile, "--gamma-hat", "0.1", "--polarization", "shear", "--out", "a.nc", "--out", "b.nc"],
    ):
        status, lines, _ = invoke(args, tmp_path)
        assert status == 2 and "given twice: give it once" in lines[0], lines


def test_a_killed_writer_s_temporary_is_removed_by_the_next_run(tile, tmp_path):
    """SIGKILL leaves atomic_output's hidden temporary; the next run of that output removes it
    (and only its own: another file's stays)."""
    out = tmp_path / "s.nc"
    stale, other = tmp_path / ".s.nc.k3j_x1.tmp", tmp_path / ".t.nc.k3j_x1.tmp"
    stale.write_bytes(b"half a file")
    other.write_bytes(b"another run's")
    args = ["spectrum", tile, "--gamma-hat", "0.1", "--polarization", "shear", "--k-max", "1.0"]
    status, _, _ = invoke([*args, "--out", out], tmp_path, [out])
    assert status == 0 and not stale.exists() and other.exists()


EXTREMES = ["1e-300", "1e-30", "1e-9", "1e9", "1e30", "1e300"]
# every numeric option of every command, with the valid values of the others (one cheap run)
NUMERIC_OPTIONS = {
    "packing": (["--n", "10", "--p-hat", "0.3", "--seed", "1", "--aspect", "1"], ["--p-hat", "--aspect"]),
    "modes": (["--gamma-hat", "0.1", "--omega-max", "0.5"], ["--gamma-hat", "--omega-max"]),
    "wave": (
        "--polarization shear --gamma-hat 0.1 --omega-hat 0.5 --tiles 2 --solver frequency --dt 0.05".split(),
        ["--gamma-hat", "--omega-hat", "--dt"],
    ),
    "spectrum": (
        "--gamma-hat 0.1 --polarization shear --k-max 1.0 --omega 0.5 1.0 1.5 2.0 --broadening 0.03".split(),
        ["--gamma-hat", "--k-max", "--omega", "--broadening"],
    ),
}


def _with(args, option, text):
    args = list(args)
    at = args.index(option)
    end = at + 1
    while end < len(args) and not args[end].startswith("--"):
        end += 1
    return [*args[:at], option, text, *args[end:]]


@pytest.mark.parametrize("extreme", EXTREMES)
@pytest.mark.parametrize(
    "command, option", [(c, o) for c, (_, options) in NUMERIC_OPTIONS.items() for o in options]
)
def test_extreme_finite_values_of_every_numeric_option(tile, command, option, extreme):
    """1e-300 to 1e300 in any numeric option: a correct file, or one line and status 2."""
    base, _ = NUMERIC_OPTIONS[command]
    args = [command, *([] if command == "packing" else [tile]), *_with(base, option, extreme)]
    with written(args) as ds:
        if ds is None:
            return
        if command == "spectrum":
            check_spectrum_file(ds, float(value(args, "k-max")))
        elif command == "modes":
            assert np.isfinite(ds.omega_hat).all() and float(ds.backward_error.max()) <= 1e-8
        elif command == "wave":
            assert ds.attrs["polarization"] == "shear"
        else:
            assert abs(ds.attrs["P_hat"] - 0.3) <= 0.003
