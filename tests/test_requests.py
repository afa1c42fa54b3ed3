"""The request objects (jns.requests): one per command, the same from the command line the
workflow writes, from the config's runs and from Python, and every refusal made by it."""

from __future__ import annotations

import contextlib
import dataclasses
import io
import math
import shlex

import pytest
import yaml
from conftest import TINY_CONFIG

from jns.analysis.physical import Sediment
from jns.cli import build_parser, main
from jns.config import validate_config
from jns.errors import JnsError
from jns.plan import (
    fmt,
    long_packing_runs,
    mode_batches,
    mode_runs,
    packing_runs,
    picture_runs,
    spectrum_jobs,
    spectrum_runs,
    wave_omega_hat,
    wave_runs,
    wave_sweeps,
)
from jns.requests import (
    FcRequest,
    ImportRequest,
    ModesRequest,
    PackingRequest,
    SpectrumRequest,
    WaveRequest,
)
from jns.workflow_select import import_options, mode_job, packing_shape, sweep_job

CONFIG = validate_config(yaml.safe_load(TINY_CONFIG))


def parsed(command: str):
    """The parsed arguments of ``jns command``."""
    return build_parser().parse_args(shlex.split(command))


def test_a_packing_request_is_the_same_from_the_rule_the_run_and_python():
    runs = packing_runs(CONFIG) + long_packing_runs(CONFIG)
    assert any(run["aspect"] > 1 for run in runs)
    for run in runs:
        tile = f"N{run['N']}" + (f"_A{run['aspect']}" if run["aspect"] > 1 else "")
        shape = "--n {} --aspect {}".format(*packing_shape(tile))  # the packing rule's command
        command = f"packing {shape} --p-hat {fmt(run['P_hat'])} --seed {run['seed']} --out p.nc"
        request = PackingRequest.from_args(parsed(command))
        assert request == PackingRequest.from_run(run)
        assert request == PackingRequest(run["N"] * run["aspect"], run["P_hat"], run["seed"], run["aspect"])


def test_a_modes_request_is_the_same_from_the_job_its_runs_and_python():
    """One job solves every gamma_hat of a packing: its request is its runs' requests joined."""
    m = CONFIG["modes"]
    for batch in mode_batches(mode_runs(CONFIG)):
        job = mode_job(batch, CONFIG)
        command = (
            f"modes {job['packing']} --gamma-hat {job['gamma_hat']} --method auto "
            f"--omega-max {m['omega_max']} --springs {m['springs']} --out {' '.join(job['outputs'])}"
        )
        request = ModesRequest.from_args(parsed(command))
        dampings = tuple(run["gamma_hat"] for run in batch["runs"])
        assert request == ModesRequest(dampings, m["omega_max"], "auto", m["springs"])
        for run in batch["runs"]:
            assert dataclasses.replace(request, gamma_hat=(run["gamma_hat"],)) == ModesRequest.from_run(
                CONFIG, run
            )
    for run in picture_runs(CONFIG):  # the mode_vectors rule's command
        command = f"modes p.nc --gamma-hat {fmt(run['gamma_hat'])} --method dense --vectors --springs {m['springs']}"
        request = ModesRequest.from_args(parsed(f"{command} --out m.nc"))
        assert request == ModesRequest.from_run(CONFIG, run, pictures=True)
        assert request == ModesRequest(run["gamma_hat"], method="dense", springs=m["springs"], vectors=True)


def test_a_wave_request_is_the_same_from_the_sweep_its_runs_and_python():
    """A sweep's job runs every polarization of its drives: each run's request is one of them."""
    c = CONFIG["waves"]
    sweeps = [sweep for solver in ("frequency", "lammps") for sweep in wave_sweeps(wave_runs(CONFIG), solver)]
    assert {sweep["solver"] for sweep in sweeps} == {"frequency", "lammps"}
    for sweep in sweeps:
        job = sweep_job(sweep, CONFIG)
        command = (
            f"wave {job['packing']} --solver {job['solver']} --polarization {' '.join(c['polarizations'])} "
            f"--gamma-hat {job['gamma_hat']} --omega-hat {job['omega_hat']} --tiles {c['tiles']} "
            f"--springs {c['springs']} --dt {c['dt']} --unwrap {c['unwrap']} --out {' '.join(job['outputs'])}"
        )
        request = WaveRequest.from_args(parsed(command))
        drives = [(g, wave_omega_hat(sweep["P_hat"], r)) for g, r in sweep["drives"]]
        python = WaveRequest(
            c["polarizations"], drives, c["tiles"], c["springs"], "full", c["dt"], job["solver"]
        )
        assert request == python and len(request.runs) == len(job["outputs"])
        for run in sweep["runs"]:
            drive = (run["gamma_hat"], wave_omega_hat(run["P_hat"], run["ratio"]))
            single = dataclasses.replace(request, polarizations=(run["polarization"],), drives=(drive,))
            assert single == WaveRequest.from_run(CONFIG, run)


def test_a_spectrum_request_is_the_same_from_the_job_its_runs_and_python():
    s, springs = CONFIG["spectra"], CONFIG["modes"]["springs"]
    runs = spectrum_runs(CONFIG)
    for job in spectrum_jobs(runs):
        command = (
            f"spectrum p.nc --gamma-hat {fmt(job['gamma_hat'])} --polarization {' '.join(s['polarizations'])} "
            f"--k-max {s['k_max']} --broadening {s.get('broadening', 0.03)} --springs {springs} "
            f"--dashpots {job['dashpots']} --out {' '.join(f'{p}.nc' for p in s['polarizations'])}"
        )
        request = SpectrumRequest.from_args(parsed(command))
        python = SpectrumRequest(job["gamma_hat"], s["polarizations"], s["k_max"], dashpots=job["dashpots"])
        assert request == python
        for run in runs:
            if {**run, "polarization": None} == {**job, "polarization": None}:
                single = dataclasses.replace(request, polarizations=(run["polarization"],))
                assert single == SpectrumRequest.from_run(CONFIG, run)


@pytest.mark.parametrize(
    "entry",
    [
        {"label": "a", "path": "a.mat", "sha256": "A" * 64, "N": 400, "P_hat": 0.02},
        {"label": "b", "path": "b.txt", "sha256": "b" * 64, "N": 80000, "P_hat": 0.002, "seed": 3}
        | {"format": "table", "aspect": 36.2, "x_period": 100.0},
    ],
)
def test_an_import_request_is_the_same_from_the_rule_the_entry_and_python(entry):
    request = ImportRequest.from_args(parsed(f"import {entry['path']} {import_options(entry)} --out p.nc"))
    assert request == ImportRequest.from_entry(entry)
    declared = (entry["N"], entry["P_hat"], entry.get("seed"), entry.get("aspect"), entry.get("x_period"))
    assert request == ImportRequest(entry.get("format"), None, entry["sha256"], *declared)


def test_an_fc_request_is_the_same_from_the_command_line_and_python():
    assert FcRequest.from_args(parsed("fc")) == FcRequest() == FcRequest(Sediment(), "paper")
    hertz = FcRequest.from_args(parsed("fc --depth 10 --poisson-ratio -0.5 --prefactor hertz"))
    assert hertz == FcRequest(Sediment(depth=10.0, poisson_ratio=-0.5), "hertz")


def cli_error(command: str) -> str:
    """The one line ``jns command`` prints on stderr, refused with status 2."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        assert main(shlex.split(command)) == 2
    lines = err.getvalue().splitlines()
    assert len(lines) == 1, lines
    return lines[0]


def config_with(path, value) -> dict:
    config = yaml.safe_load(TINY_CONFIG)
    *keys, last = path
    target = config
    for key in keys:
        target = target[key]
    target[last] = value
    return config


# (the request built in Python, its command (its packing file does not exist: refused before it
# is read), the config change that asks for it or None, the refusal)
REFUSALS = [
    (
        lambda: PackingRequest(9, 0.1, 1),
        "packing --n 9 --p-hat 0.1 --seed 1",
        None,
        "N must be an even integer",
    ),
    (
        lambda: PackingRequest(40, 0.1, 1, 400.0),
        "packing --n 40 --p-hat 0.1 --seed 1 --aspect 400",
        None,
        "makes a box 0.354 d wide for 40 disks: it must be at least 2.8 d",
    ),
    (
        lambda: ModesRequest(101.0),
        "modes none.nc --gamma-hat 101",
        (("modes", "gamma_hat"), [101]),
        "gamma_hat = 101 is above 100",
    ),
    (
        lambda: ModesRequest([0.1, -1.0]),
        "modes none.nc --gamma-hat 0.1 -1 --out a.nc b.nc",
        None,
        "gamma_hat must be a finite number >= 0, got -1",
    ),
    (
        lambda: ModesRequest(0.1, method="qz"),
        "modes none.nc --gamma-hat 0.1 --method qz",
        None,
        "unknown method 'qz'",
    ),
    (
        lambda: WaveRequest("shear", [(0.1, 9.0)]),
        "wave none.nc --polarization shear --gamma-hat 0.1 --omega-hat 9",
        (("waves", "omega_over_omega_c"), [1e9]),
        "the highest frequency any disk network can have",
    ),
    (
        lambda: WaveRequest("shear", [(1e3, 0.3)]),
        "wave none.nc --polarization shear --gamma-hat 1e3 --omega-hat 0.3",
        (("waves", "gamma_hat"), [1e3]),
        "gamma_hat = 1000 is above 100",
    ),
    (
        lambda: WaveRequest("shear", [(0.1, 0.3)], dashpots="normal"),
        "wave none.nc --polarization shear --gamma-hat 0.1 --omega-hat 0.3 --dashpots normal",
        None,
        "--dashpots normal needs --solver frequency",
    ),
    (
        lambda: WaveRequest("bend", [(0.1, 0.3)], solver="frequency"),
        "wave none.nc --polarization bend --gamma-hat 0.1 --omega-hat 0.3 --solver frequency",
        None,
        "unknown polarization 'bend'",
    ),
    (
        lambda: WaveRequest("shear", [(0.1, 1e-6)], dt=1e-3),
        "wave none.nc --polarization shear --gamma-hat 0.1 --omega-hat 1e-6 --dt 1e-3",
        None,
        "takes more than 1e+07 steps",
    ),
    (
        lambda: SpectrumRequest(0.1, "shear", k_max=1e6),
        "spectrum none.nc --gamma-hat 0.1 --polarization shear --k-max 1e6",
        (("spectra", "k_max"), 1e6),
        "k_max must be in (0, 2 pi]",
    ),
    (
        lambda: SpectrumRequest(0.0, "shear", broadening=0.0),
        "spectrum none.nc --gamma-hat 0 --polarization shear --broadening 0",
        None,
        "gamma_hat = 0 needs broadening > 0",
    ),
    (
        lambda: SpectrumRequest(0.1, "shear", omega=[0.5, math.inf]),
        "spectrum none.nc --gamma-hat 0.1 --polarization shear --omega 0.5 inf",
        None,
        "every --omega must be a finite number > 0",
    ),
    (
        lambda: ImportRequest(p_hat=math.nan),
        "import none.txt --p-hat nan",
        None,
        "--p-hat must be in (0, 0.5]",
    ),
    (
        lambda: ImportRequest(sha256="abc"),
        "import none.txt --sha256 abc",
        None,
        "a sha256 is 64 hexadecimal digits",
    ),
    (lambda: ImportRequest(aspect=-2.0), "import none.txt --aspect -2", None, "--aspect must be positive"),
    (lambda: FcRequest(Sediment(depth=-1.0)), "fc --depth -1", None, "depth must be > 0, got -1.0"),
    (lambda: FcRequest(prefactor="x"), "fc --prefactor x", None, "unknown prefactor 'x'"),
    (lambda: FcRequest(Sediment(depth=1e9)), "fc --depth 1e9", None, "is outside (0, 0.5]: the contact law"),
]


@pytest.mark.parametrize("build, command, change, message", REFUSALS, ids=[r[1] for r in REFUSALS])
def test_every_refusal_is_the_request_s_from_python_the_command_and_the_config(
    tmp_path, monkeypatch, build, command, change, message
):
    """The same one line from the constructor, the command (before its input is read or its
    output checked) and the config (naming the run)."""
    with pytest.raises(JnsError) as refused:
        build()
    assert message in str(refused.value)
    monkeypatch.chdir(tmp_path)
    out = "" if " --out " in command or command.startswith("fc") else " --out out.nc"
    name = command.split()[0]
    assert cli_error(command + out) == f"jns {name}: error: {refused.value}"
    assert list(tmp_path.iterdir()) == []
    if change is not None:
        with pytest.raises(JnsError, match=r" \(run .*\): ") as planned:
            validate_config(config_with(*change))
        assert message in str(planned.value)


def test_the_command_line_pairs_each_output_with_one_run():
    """Outputs and runs pair up (the command line's own refusals); a Python request has no outputs."""
    for command, message in (
        ("modes p.nc --gamma-hat 0.1 0.1 --out a.nc b.nc", "give distinct --gamma-hat values and one --out"),
        (
            "wave p.nc --polarization shear --gamma-hat 0.1 --omega-hat 0.3 0.4 --out a.nc",
            "one --gamma-hat per",
        ),
        (
            "wave p.nc --polarization shear shear --gamma-hat 0.1 --omega-hat 0.3 --out a.nc b.nc",
            "one --out per",
        ),
        (
            "wave p.nc --polarization shear --gamma-hat 0.1 0.1 --omega-hat 0.3 0.3 --out a.nc b.nc",
            "distinct",
        ),
        ("spectrum p.nc --gamma-hat 0.1 --polarization shear --out a.nc b.nc", "give distinct polarizations"),
    ):
        args = parsed(command)
        request_class = {"modes": ModesRequest, "wave": WaveRequest, "spectrum": SpectrumRequest}[
            args.command
        ]
        with pytest.raises(JnsError, match=message):
            request_class.from_args(args)
    request = WaveRequest.from_args(
        parsed(
            "wave p.nc --polarization shear compression --gamma-hat 0 0.1 "
            "--omega-hat 0.3 0.3 --solver frequency --out 1 2 3 4"
        )
    )
    assert request.runs == [
        ((0.0, 0.3), "shear"),
        ((0.0, 0.3), "compression"),
        ((0.1, 0.3), "shear"),
        ((0.1, 0.3), "compression"),
    ]


def test_a_request_is_frozen_normalised_and_checked_again_when_changed():
    request = WaveRequest("shear", [(0.1, 0.5)], tiles=4, solver="frequency")
    assert request == WaveRequest(("shear",), ((0.1, 0.5),), 4, solver="frequency")
    assert hash(request) == hash(WaveRequest(["shear"], [[0.1, 0.5]], 4, solver="frequency"))
    with pytest.raises(dataclasses.FrozenInstanceError):
        request.tiles = 0
    with pytest.raises(JnsError, match="tiles must be an integer >= 1 or 'auto', got 0"):
        dataclasses.replace(request, tiles=0)
    with pytest.raises(JnsError, match=r"drives are \(gamma_hat, omega_hat\) pairs"):
        WaveRequest("shear", (0.1, 0.5))
    settings = request.settings()
    assert (settings.tiles, settings.solver, settings.protocol.dt, settings.dt) == (
        4,
        "frequency",
        0.05,
        None,
    )


def test_the_size_checks_take_the_packing_s_numbers():
    """A batch of solves costs the sum of its solves, each within the memory alone; a channel, a
    spectrum and frequencies beyond what the packing allows are refused."""
    one, three = ModesRequest(0.1), ModesRequest([0.1, 0.2, 0.3])
    assert three.check_size(40) == 3 * one.check_size(40) > 0
    with pytest.raises(JnsError, match="dense up to N = 3000"):
        ModesRequest(0.1, method="dense").check_size(3002)
    wave = WaveRequest("shear", [(0.1, 1e-3)], tiles="auto", solver="frequency")
    with pytest.raises(JnsError, match="more than 1 GiB of memory allows"):
        wave.check_size(40, 7.0, memory=2**30)
    wave.check_size(40, 7.0, memory=2**50)
    spectrum = SpectrumRequest(0.1, ["compression", "shear"], k_max=2 * math.pi, omega=[0.5, 2.4])
    assert spectrum.check_size(40, (7.0, 7.0)) > 0
    with pytest.raises(JnsError, match="no wavevector fits in the box below k_max 0.1"):
        dataclasses.replace(spectrum, k_max=0.1).check_size(40, (7.0, 7.0))
    spectrum.check_band(2.5)
    with pytest.raises(JnsError, match="--omega 2.4 is outside"):
        spectrum.check_band(2.3)


def test_a_planned_drive_is_held_below_every_packing_s_band_top():
    """A config's drive (before its packing exists) is refused above BAND_TOP_FLOOR; the same
    drive on a network known to reach higher runs."""
    from jns.waves.limits import BAND_TOP_FLOOR, planned_limits

    request = WaveRequest("shear", [(0.1, 0.99 * BAND_TOP_FLOOR)], solver="frequency")
    request.check_drives()
    above = dataclasses.replace(request, drives=[(0.1, 1.01 * BAND_TOP_FLOOR)])
    with pytest.raises(JnsError, match="below which every packing of jns packing propagates"):
        above.check_drives()
    above.check_drives(lambda gamma_hat: (2.3, math.inf))
    lammps = dataclasses.replace(request, solver="lammps", dt=1.01 * planned_limits(0.1)[1])
    with pytest.raises(JnsError, match="may be unstable at gamma_hat 0.1"):
        lammps.check_drives()
