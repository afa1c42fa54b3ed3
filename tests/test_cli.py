"""The `jns packing` command: a real file on success; bad input is one line, status 2, no file."""

import os
import subprocess
import sys

import pytest

from jns.io import atomic_output, read_packing

JNS = [sys.executable, "-m", "jns"]


def run(*args):
    return subprocess.run([*JNS, *args], capture_output=True, text=True, timeout=120)


def test_packing_command_writes_a_valid_file_and_is_byte_deterministic(tmp_path):
    first, second = tmp_path / "a.nc", tmp_path / "b.nc"
    for out in (first, second):
        result = run("packing", "--n", "100", "--p-hat", "0.02", "--seed", "4", "--out", str(out))
        assert result.returncode == 0, result.stderr
    assert first.read_bytes() == second.read_bytes()
    packing = read_packing(first)
    assert abs(packing.attrs["P_hat"] - 0.02) <= 0.0002
    for key in ("rms_overlap", "phi", "z_mean", "seed", "n_rattlers_removed", "jns_version", "jns_config"):
        assert key in packing.attrs
    assert "P_hat" in result.stderr  # progress lines
    assert sorted(os.listdir(tmp_path)) == ["a.nc", "b.nc"]  # no temporary left behind


@pytest.mark.parametrize(
    "args, message",
    [
        (["--n", "401", "--p-hat", "0.02", "--seed", "1"], "N must be an even integer"),
        (["--n", "8", "--p-hat", "0.02", "--seed", "1"], "N must be an even integer"),
        (["--n", "400", "--p-hat", "0", "--seed", "1"], "P_hat must lie in (0, 0.5]"),
        (["--n", "400", "--p-hat", "0.6", "--seed", "1"], "P_hat must lie in (0, 0.5]"),
        (["--n", "400", "--p-hat", "nan", "--seed", "1"], "P_hat must lie in (0, 0.5]"),
        (["--n", "400", "--p-hat", "abc", "--seed", "1"], "invalid float value"),
        (["--n", "400", "--seed", "1"], "required: --p-hat"),
    ],
)
def test_bad_input_is_one_line_status_2_and_no_file(tmp_path, args, message):
    out = tmp_path / "p.nc"
    result = run("packing", *args, "--out", str(out))
    assert result.returncode == 2
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


def test_missing_output_folder_is_refused_before_any_work(tmp_path):
    result = run("packing", "--n", "400", "--p-hat", "0.02", "--seed", "1", "--out", str(tmp_path / "no" / "p.nc"))
    assert result.returncode == 2
    assert result.stderr.strip() == f"jns packing: error: output folder does not exist: {tmp_path / 'no'}"


def test_interrupted_write_leaves_nothing(tmp_path):
    target = tmp_path / "out.nc"
    with pytest.raises(KeyboardInterrupt), atomic_output(target) as tmp:
        tmp.write_text("half a file")
        raise KeyboardInterrupt
    assert list(tmp_path.iterdir()) == []
