"""The contour solver on any window: the dense solver's modes in it, or a one-line refusal.

Random windows (empty, one mode, the whole spectrum, an edge on a degenerate crystal cluster,
anywhere) on small packings, against the dense solver; the windows once reported wrong."""

from __future__ import annotations

import contextlib
import io

import numpy as np
import pytest
import xarray as xr
from conftest import triangular_crystal
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import jns.modes.solve as solve_module
from jns.cli import main
from jns.errors import JnsError
from jns.io import write_packing
from jns.matrices import damping_matrix, stiffness_matrix
from jns.modes.contour import ContourIncomplete, contour_modes
from jns.modes.contour.checks import _check_vectors_memory
from jns.modes.contour.window import _merge_slices
from jns.modes.qep import dense_modes
from jns.modes.solve import solve_modes
from jns.packings.generator import generate_packing

GAMMAS = (0.0, 0.01, 0.25)
EDGE = 1e-8  # relative: an eigenvalue this close to omega_max may fall on either side of it


@pytest.fixture(scope="module")
def small():
    """A 100-disk packing (P_hat 0.1) and a 64-disk triangular crystal (degenerate modes), with
    their dense modes at each damping of GAMMAS."""
    packings = {"disordered": generate_packing(100, 0.1, 1), "crystal": triangular_crystal(8, 8, 0.97)}
    dense = {}
    for name, packing in packings.items():
        contacts = packing.contacts()
        k, g = stiffness_matrix(contacts, packing.n), damping_matrix(contacts, packing.n)
        for gamma_hat in GAMMAS:
            dense[name, gamma_hat] = dense_modes(k, g, gamma_hat, keep_vectors=False)
    return packings, dense


def assert_same_window(got, dense, omega_max):
    """``got`` holds the dense eigenvalues below omega_max, each once; within EDGE of the edge,
    only genuine ones (a degenerate cluster there may be split by rounding)."""
    lam = dense.eigenvalue
    inside = lam[dense.omega_hat < omega_max * (1 - EDGE)]
    near_edge = lam[np.abs(dense.omega_hat - omega_max) <= EDGE * omega_max]
    matched = np.zeros(len(got.eigenvalue), bool)
    for value in inside:
        distance = np.abs(got.eigenvalue - value) + np.where(matched, np.inf, 0)
        j = int(np.argmin(distance))
        assert distance[j] <= 1e-8 * max(abs(value), 1e-3), (value, omega_max)
        matched[j] = True
    extra = got.eigenvalue[~matched]
    assert len(extra) <= len(near_edge), (extra, omega_max)
    for value in extra:
        assert np.min(np.abs(near_edge - value)) <= 1e-8 * abs(value)
    assert np.all(got.backward_error <= 1e-8)


@st.composite
def windows(draw, dense_frequencies):
    """omega_max: below every mode, between the lowest two, above them all, on a (degenerate)
    frequency exactly, or anywhere."""
    omega = np.unique(np.round(dense_frequencies[dense_frequencies > 0], 9))
    kind = draw(st.sampled_from(["empty", "one", "whole", "edge", "anywhere"]))
    if kind == "empty":
        return kind, float(omega[0]) * draw(st.floats(1e-6, 0.99))
    if kind == "one":
        return kind, float(0.5 * (omega[0] + omega[1]))
    if kind == "whole":
        return kind, float(omega[-1]) * draw(st.floats(1.001, 3.0))
    if kind == "edge":
        return kind, float(draw(st.sampled_from(list(omega))))
    return kind, draw(st.floats(1e-3, 1.2 * float(omega[-1])))


@settings(
    max_examples=30,
    derandomize=True,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(data=st.data())
def test_every_window_gives_the_dense_modes_in_it(small, data):
    packings, dense = small
    name = data.draw(st.sampled_from(sorted(packings)))
    gamma_hat = data.draw(st.sampled_from(GAMMAS))
    reference = dense[name, gamma_hat]
    _, omega_max = data.draw(windows(reference.omega_hat))
    modes, method = solve_modes(packings[name], gamma_hat, method="contour", omega_max=omega_max)
    assert method in ("contour", "dense") and modes.info["omega_max"] == omega_max
    assert_same_window(modes, reference, omega_max)


def test_a_crystal_window_edge_on_a_degenerate_cluster_keeps_the_cluster_whole(small):
    """The window's edge just above and just below a 6-fold frequency: all six or none."""
    packings, dense = small
    reference = dense["crystal", 0.01]
    omega = np.round(reference.omega_hat, 9)
    values, counts = np.unique(omega[omega > 0], return_counts=True)
    cluster = float(values[np.flatnonzero(counts == 6)[1]])
    for omega_max, expected in ((cluster * (1 + 1e-6), 6), (cluster * (1 - 1e-6), 0)):
        modes, _ = solve_modes(packings["crystal"], 0.01, method="contour", omega_max=omega_max)
        assert np.sum(np.abs(modes.omega_hat - cluster) < 1e-7) == expected
        assert_same_window(modes, reference, omega_max)


def run(args):
    """``jns args`` in-process: (status, stderr lines)."""
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        status = main([str(a) for a in args])
    return status, err.getvalue().strip().splitlines()


@pytest.fixture(scope="module")
def p100(tmp_path_factory, small):
    path = tmp_path_factory.mktemp("p100") / "P100.nc"
    write_packing(small[0]["disordered"], path, {"command": "test"})
    return path


@pytest.mark.parametrize("omega_max, n_modes", [(1.0, 48), (3.0, 198), (1e-6, 0)])
def test_the_windows_once_reported_wrong_give_the_dense_count(tmp_path, p100, small, omega_max, n_modes):
    """omega_max 1 wrote 39 of the 46 (here 48) modes, 3 failed in a traceback (slices disagree),
    1e-6 asked numpy for 623 GiB."""
    out = tmp_path / "m.nc"
    status, lines = run(
        ["modes", p100, "--gamma-hat", 0.01, "--method", "contour", "--omega-max", omega_max, "--out", out]
    )
    assert status == 0, lines
    dense = small[1]["disordered", 0.01]
    assert int((dense.omega_hat < omega_max).sum()) == n_modes
    with xr.open_dataset(out) as ds:
        assert ds.sizes["mode"] == n_modes and ds.attrs["omega_max"] == omega_max
        np.testing.assert_allclose(
            np.sort(ds["omega_hat"].values), np.sort(dense.omega_hat[dense.omega_hat < omega_max]), rtol=1e-9
        )


def test_a_whole_spectrum_window_on_400_disks_gives_every_mode(packings):
    """omega_max = 1000 on N = 400 wrote 0 modes where there are 798."""
    modes, method = solve_modes(packings[(0.1, 1)], 0.01, method="contour", omega_max=1000.0)
    assert method == "dense" and len(modes.eigenvalue) == 2 * packings[(0.1, 1)].n - 2


def test_a_tiny_window_plans_few_nodes(small):
    """Its rectangle, 1e-6 tall and about 0.2 to 5 wide, once asked for 1e5 nodes a side."""
    packings, dense = small
    packing = packings["disordered"]
    contacts = packing.contacts()
    k, g = stiffness_matrix(contacts, packing.n), damping_matrix(contacts, packing.n)
    for gamma_hat in (0.01, 0.25):
        modes = contour_modes(k, g, gamma_hat, 1e-6, keep_vectors=False)
        assert modes.info["slices"][0]["nodes"] < 200
        assert_same_window(modes, dense["disordered", gamma_hat], 1e-6)
    assert len(modes.eigenvalue) > 0  # overdamped: real eigenvalues (omega 0) in the window


def test_an_incomplete_window_beyond_the_dense_solver_is_refused_in_one_line(tmp_path, p100, monkeypatch):
    monkeypatch.setattr(solve_module, "DENSE_MAX_N", 50)  # as if 100 disks were too many for dense
    out = tmp_path / "m.nc"
    status, lines = run(
        ["modes", p100, "--gamma-hat", 0.01, "--method", "contour", "--omega-max", 1.0, "--out", out]
    )
    assert status == 2 and len(lines) == 1, lines
    assert "contour solve incomplete" in lines[0] and "holds 48 of the 198 modes" in lines[0]
    # a window of most of the spectrum is refused before its slices are planned
    status, lines = run(
        ["modes", p100, "--gamma-hat", 0.01, "--method", "contour", "--omega-max", 2.0, "--out", out]
    )
    assert status == 2 and "more than 0.25 of the spectrum" in lines[0] and "N = 50" in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_pairs_that_do_not_converge_are_never_returned(packings):
    """A tolerance no pair can reach: the solver refines, grows its block, then refuses."""
    packing = packings[(0.1, 1)]
    contacts = packing.contacts()
    k, g = stiffness_matrix(contacts, packing.n), damping_matrix(contacts, packing.n)
    assert len(contour_modes(k, g, 0.01, 0.15, keep_vectors=False).eigenvalue) > 0
    with pytest.raises(ContourIncomplete, match="did not converge|spans"):
        contour_modes(k, g, 0.01, 0.15, tolerance=1e-20, keep_vectors=False)


def test_overlapping_slices_are_reconciled_into_their_union():
    """The upper slice lost one eigenvalue of the overlap and two copies of a 3-fold one: the
    merge keeps each eigenvalue once and the cluster whole, from the slice that holds it."""
    lower = np.array([0.1j, 0.2j, 0.3j, 0.3j, 0.3j, 0.35j]) - 1e-3
    upper = np.array([0.3j, 0.35j + 1e-12, 0.4j]) - 1e-3
    basis = np.eye(9, dtype=complex)  # column j of the basis marks eigenvalue j of the two slices
    results = [(lower, basis[:, :6], {}), (upper, basis[:, 6:], {})]
    theta, vectors = _merge_slices(results, match_tolerance=1e-7)
    np.testing.assert_allclose(theta.imag, [0.1, 0.2, 0.3, 0.3, 0.3, 0.35, 0.4])
    # the 3-fold cluster and the tie at 0.35 from the lower slice, 0.4 from the upper
    assert [int(np.argmax(np.abs(v))) for v in vectors.T] == [0, 1, 2, 3, 4, 5, 8]


def test_eigenvectors_that_cannot_fit_are_refused_before_the_solve(monkeypatch):
    """16000 disks, 24000 modes below omega_max, --vectors: about 70 GiB."""
    monkeypatch.setenv("JNS_MEMORY_GIB", "12")
    with pytest.raises(JnsError, match=r"24000 modes below omega_max need about .* GiB .*--vectors"):
        _check_vectors_memory(32000, 24000, keep_vectors=True)
    _check_vectors_memory(3200, 48, keep_vectors=True)
