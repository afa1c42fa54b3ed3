"""The frequency-domain steady state: its absorbing layer and its shared factorisation; a 3D
crystal's channel against its analytic damped branches."""

import numpy as np
import pytest
from conftest import SC_DIAMETER, cubic_crystal, simple_cubic_branch

from jns.errors import JnsError
from jns.space import POLARIZATIONS
from jns.waves import frequency as wave_frequency
from jns.waves.channel import tile_channel
from jns.waves.coherent import measure_fields, slab_fields, slab_width
from jns.waves.fits import fit_wave, measure
from jns.waves.frequency import steady_state, steady_states
from jns.waves.protocol import PROTOCOL
from jns.waves.run import Settings, estimate_waves, plan_for_wave


@pytest.fixture(scope="module")
def tile_100():
    from jns.packings.generator import generate_packing

    return generate_packing(100, 0.1, 1)


@pytest.mark.parametrize("polarization", ["compression", "shear"])
def test_absorber_makes_the_fit_region_independent_of_the_channel_length(tile_100, polarization):
    """Weak damping (gamma_hat = 0.01, omega_hat = 0.1 = 0.32 omega_c): the wave reaches the far
    end. On the --tiles auto channel and on one twice as long, alpha_hat and k_hat fitted over
    the same x0 range (the short channel's fit region) agree to 0.5% with the absorber; without
    it the reflection from the fixed end changes alpha_hat by more than 5%."""
    gamma_hat, omega_hat, drive = 0.01, 0.1, 1e-3
    tiles, _ = plan_for_wave(
        tile_100, estimate_waves(tile_100, (polarization,), gamma_hat, omega_hat)[polarization]
    )
    along = POLARIZATIONS[polarization]
    changes = {}
    for layer in (None, 0.0):
        fits = []
        for n_tiles in (tiles, 2 * tiles):
            channel = tile_channel(tile_100, n_tiles)
            x0 = channel.position[:, 0]
            state = steady_state(channel, polarization, gamma_hat, omega_hat, amplitude=drive, layer=layer)
            if n_tiles == tiles:
                _, region = measure(
                    x0,
                    state.amplitude,
                    state.phase,
                    polarization,
                    omega_hat,
                    drive,
                    usable=x0 < 2 * channel.box[0] / 3,
                )
                window = (x0[region].min(), x0[region].max())
            keep = (x0 >= window[0]) & (x0 <= window[1])
            fits.append(
                fit_wave(
                    x0[keep],
                    state.amplitude[keep, along],
                    state.phase[keep, along],
                    omega_hat,
                    amplitude_floor=0.0,
                    fit_fraction=1.0,
                )
            )
        assert fits[0]["r2_phase"] > 0.99
        changes[layer] = {name: fits[1][name] / fits[0][name] - 1 for name in ("alpha_hat", "k_hat")}
    assert abs(changes[None]["alpha_hat"]) < 0.005 and abs(changes[None]["k_hat"]) < 0.005
    assert abs(changes[0.0]["alpha_hat"]) > 0.05


def test_one_factorisation_serves_both_polarizations(tile_100):
    channel = tile_channel(tile_100, 6)
    both = steady_states(channel, ("compression", "shear"), 0.1, 0.2, amplitude=1e-3)
    for polarization in ("compression", "shear"):
        alone = steady_state(channel, polarization, 0.1, 0.2, amplitude=1e-3)
        exact = alone.displacement
        assert np.linalg.norm(both[polarization].displacement - exact) <= 1e-12 * np.linalg.norm(exact)
        wall = both[polarization].displacement[channel.wall]
        assert np.allclose(wall[:, POLARIZATIONS[polarization]], -1e-3j) and np.all(
            wall[:, 1 - POLARIZATIONS[polarization]] == 0
        )
    assert np.all(both["compression"].displacement[channel.fixed] == 0)


@pytest.mark.parametrize("springs, layer", [("unstressed", None), ("stressed", None), ("unstressed", 0.0)])
def test_tile_by_tile_solve_equals_the_whole_channel_lu(tile_100, springs, layer):
    channel = tile_channel(tile_100, 12)
    options = dict(amplitude=1e-3, springs=springs, layer=layer)
    tiled = steady_states(channel, ("compression", "shear"), 0.05, 0.3, layout="tiled", **options)
    whole = steady_states(channel, ("compression", "shear"), 0.05, 0.3, layout="global", **options)
    auto = steady_states(channel, ("compression", "shear"), 0.05, 0.3, **options)
    for polarization in ("compression", "shear"):
        exact = whole[polarization].displacement
        assert np.linalg.norm(tiled[polarization].displacement - exact) <= 1e-10 * np.linalg.norm(exact)
        assert np.array_equal(auto[polarization].displacement, tiled[polarization].displacement)


@pytest.mark.parametrize("layer_tiles, tail", [(0.0, 1), (1.5, 2), (4.0, 4), (8.5, 9)])
def test_the_tail_eliminated_tile_by_tile_gives_the_whole_channel_lu(tile_100, layer_tiles, tail):
    """Absorbers over the last 0 to 8.5 of 12 tiles: tails of 1 (the fixed end's tile alone,
    coupled to the last bulk tile) to 9 tiles, eliminated tile by tile, give the displacement
    and dU / d omega (a source in every tail tile) of one LU of the whole channel, for both
    polarizations."""
    channel = tile_channel(tile_100, 12)
    gamma_hat, omega_hat, length = 0.05, 0.3, float(channel.box[0])
    layer = layer_tiles * channel.tile_length
    drag = np.repeat(wave_frequency.absorber_drag(channel.position[:, 0], length, layer, 2 * omega_hat), 2)
    assert channel.tiles - wave_frequency.bulk_tiles(channel, 1j * omega_hat * drag - omega_hat**2) == tail
    options = dict(amplitude=1e-3, layer=layer, derivative=True)
    tiled, whole = (
        steady_states(channel, ("compression", "shear"), gamma_hat, omega_hat, layout=layout, **options)
        for layout in ("tiled", "global")
    )
    for polarization in ("compression", "shear"):
        for name in ("displacement", "derivative"):
            exact = getattr(whole[polarization], name)
            assert np.linalg.norm(getattr(tiled[polarization], name) - exact) <= 1e-10 * np.linalg.norm(exact)


def test_a_channel_whose_tiles_differ_in_their_contacts_is_solved_as_one_lu(tile_100):
    """One contact of a bulk tile (inside it, or across to the next tile) traded for a second
    copy of another of its own: as many contacts per tile as before, not the same pairs. The
    channel has no bulk tiles (bulk_tiles 0, 11 before) and ``auto`` solves it as one LU."""
    from dataclasses import replace

    channel = tile_channel(tile_100, 12)
    diagonal = np.full(2 * channel.n, -0.09)
    assert wave_frequency.bulk_tiles(channel, diagonal) == 11
    contacts = channel.contacts
    tile_i, tile_j = contacts.i // tile_100.n, contacts.j // tile_100.n
    for across in (0, 1):
        own = np.flatnonzero((np.minimum(tile_i, tile_j) == 5) & (abs(tile_j - tile_i) == across))
        keep = np.arange(len(contacts))
        keep[own[0]] = own[1]
        keep = keep[np.lexsort((contacts.j[keep], contacts.i[keep]))]  # in order, as a search gives them
        changed = replace(channel, contacts=contacts.subset(keep))
        assert wave_frequency.bulk_tiles(changed, diagonal) == 0
        auto, whole = (
            steady_state(changed, "compression", 0.05, 0.3, amplitude=1e-3, layout=layout).displacement
            for layout in ("auto", "global")
        )
        assert np.array_equal(auto, whole)


def test_a_tiled_solve_of_a_channel_without_bulk_tiles_is_refused(tile_100):
    with pytest.raises(JnsError, match="fewer than 3 bulk tiles"):
        steady_states(tile_channel(tile_100, 3), ("compression",), 0.05, 0.3, amplitude=1e-3, layout="tiled")
    with pytest.raises(JnsError, match="unknown layout"):
        steady_states(tile_channel(tile_100, 3), ("compression",), 0.05, 0.3, amplitude=1e-3, layout="tiles")


def test_tile_by_tile_solve_needs_three_bulk_tiles(tile_100):
    """Tiles before the absorber (the last third) are bulk; tile 0 holds the wall."""
    length = lambda channel: float(channel.box[0])  # noqa: E731
    for tiles, expected in ((3, 0), (12, 8), (40, 26)):
        channel = tile_channel(tile_100, tiles)
        drag = np.repeat(
            wave_frequency.absorber_drag(channel.position[:, 0], length(channel), length(channel) / 3, 1.0), 2
        )
        assert wave_frequency.bulk_tiles(channel, 1j * drag - 0.01) == expected


def test_a_long_packing_is_cut_to_the_planned_length(long_packing):
    """--tiles auto on a packing longer than the channel it needs: one copy, cut, no Bragg index."""
    from jns.waves.run import run_waves

    results = run_waves(long_packing, ("compression", "shear"), 0.1, 1.0, Settings(solver="frequency"))
    for polarization, result in results.items():
        attrs = result.attrs
        assert attrs["tiles"] == 1 and attrs["aspect"] == 32
        assert attrs["channel_length"] < long_packing.box[0] and result.channel.n < long_packing.n
        assert np.isnan(attrs["bragg_index"]) and attrs["near_bragg"] == 0
        assert attrs["k_hat"] > 0, polarization
    # the compressional wave is one clean wave (a shear wave at 3 omega_c in a 5.6 d wide channel
    # is not: its per-particle phase fit depends on the packing, and its coherent part is lost
    # in the diffuse field within a slab or two)
    assert results["compression"].attrs["r2_phase"] > 0.99


def test_a_long_packing_of_copies_of_a_block_repeats_at_the_block(tile_100):
    """Twelve copies of a tile along x, with its x_period recorded (as jns import records it): the
    channel cut from it is the same as without the record, but it repeats at the block's length
    (its Bragg index k L_block / pi, its stability checked on two blocks) and a fit past the first
    block is filtered."""
    from jns.packings.physics import Packing
    from jns.waves.quality import run_filter
    from jns.waves.run import ChannelCache, run_waves

    copies, side = 12, float(tile_100.box[0])
    position = np.concatenate([tile_100.position + [k * side, 0.0] for k in range(copies)])
    shape = dict(
        position=position, diameter=np.tile(tile_100.diameter, copies), box=tile_100.box * [copies, 1]
    )
    plain, block = Packing(**shape), Packing(**shape, attrs={"x_period": side})
    cache = ChannelCache(block)
    cache.check_stability(0.1, 1.0, None, "unstressed")
    assert cache.channel((1, 2 * side)).n == 2 * tile_100.n  # two blocks, not two copies of it all
    settings = Settings(solver="frequency")
    ours, theirs = (run_waves(p, ("compression",), 0.1, 1.0, settings)["compression"] for p in (block, plain))
    np.testing.assert_array_equal(ours.amplitude, theirs.amplitude)
    assert ours.attrs["dt_stable"] == pytest.approx(theirs.attrs["dt_stable"], rel=1e-4)
    a = ours.attrs
    assert a["x_period"] == side and theirs.attrs["x_period"] == copies * side
    assert a["tiles"] == 1 and side < a["channel_length"] < copies * side
    assert a["bragg_index"] == pytest.approx(a["k_hat"] * side / np.pi) and np.isnan(
        theirs.attrs["bragg_index"]
    )
    assert (run_filter(a) == "past one copy") == (a["fit_end"] > side) and run_filter(theirs.attrs) == ""


def test_an_implausibly_fast_fitted_wave_falls_back_to_unit_speed(tile_100, monkeypatch):
    """A trial fit with c_hat = omega / k far above any speed of the network (a shear fit mixed
    with compression) would ask for a channel hundreds of wavelengths long: k_hat = omega_hat."""
    from jns.waves import run as wave_run

    omega_hat = 0.2
    monkeypatch.setattr(
        wave_run, "measure", lambda *args, **kwargs: ({"k_hat": omega_hat / 30, "alpha_hat": 0.05}, None)
    )
    estimate = wave_run.estimate_waves(tile_100, ("shear",), 0.1, omega_hat)["shear"]
    assert estimate.k_hat == omega_hat and estimate.alpha_hat == 0.05 and estimate.group_velocity == 1.0
    monkeypatch.setattr(
        wave_run, "measure", lambda *args, **kwargs: ({"k_hat": omega_hat / 0.5, "alpha_hat": 0.05}, None)
    )
    assert wave_run.estimate_waves(tile_100, ("shear",), 0.1, omega_hat)["shear"].k_hat == omega_hat / 0.5


@pytest.mark.parametrize("layout", ["tiled", "global"])
def test_the_frequency_derivative_is_the_finite_difference_of_the_steady_state(tile_100, layout):
    """dU / d omega from the one factorisation (absorber moving with omega, as by default)
    against central differences of two more solves, tile by tile and as one LU."""
    channel = tile_channel(tile_100, 12)
    gamma_hat, omega_hat, step = 0.05, 0.3, 1e-6
    states = steady_states(
        channel,
        ("compression", "shear"),
        gamma_hat,
        omega_hat,
        amplitude=1e-3,
        derivative=True,
        layout=layout,
    )
    for polarization, state in states.items():
        up, down = (
            steady_state(
                channel, polarization, gamma_hat, omega_hat + sign * step, amplitude=1e-3, layout=layout
            ).displacement
            for sign in (1, -1)
        )
        difference = (up - down) / (2 * step)
        assert np.linalg.norm(state.derivative - difference) <= 1e-6 * np.linalg.norm(difference)
        assert np.all(state.derivative[channel.wall | channel.fixed] == 0)


@pytest.mark.parametrize("layer_tiles, bulk", [(4.0, 8), (8.5, 3)])
def test_a_right_hand_side_in_every_tile_solves_the_same_tile_by_tile_and_as_one_lu(
    tile_100, layer_tiles, bulk
):
    """A random source on every degree of freedom (tails of 4 and 9 tiles)."""
    channel = tile_channel(tile_100, 12)
    omega_hat = 0.3
    stiffness, damping = wave_frequency.contact_matrices(channel, "unstressed", "full")
    contact_part = stiffness + 0.05j * omega_hat * damping
    x0, length = channel.position[:, 0], float(channel.box[0])
    layer = layer_tiles * channel.tile_length
    diagonal = (
        1j * omega_hat * np.repeat(wave_frequency.absorber_drag(x0, length, layer, 0.6), 2) - omega_hat**2
    )
    assert wave_frequency.bulk_tiles(channel, diagonal) == bulk
    rng = np.random.default_rng(1)
    source = rng.standard_normal((2 * channel.n, 2)) + 1j * rng.standard_normal((2 * channel.n, 2))
    prescribed = np.zeros_like(source)
    prescribed[np.flatnonzero(np.repeat(channel.wall, 2))[::2], 0] = -1e-3j
    whole = wave_frequency.GlobalSolver(channel, contact_part, diagonal).solve(prescribed, source)
    m = 2 * (channel.n // channel.tiles)
    near, tail = contact_part[: 3 * m][:, : 3 * m], contact_part[bulk * m :][:, bulk * m :]
    tiled = wave_frequency.TiledSolver(channel, near, tail, diagonal, bulk).solve(prescribed, source)
    assert np.linalg.norm(tiled - whole) <= 1e-10 * np.linalg.norm(whole)


def test_a_range_of_particles_gets_the_rows_and_columns_of_the_whole_channels_matrices(tile_100):
    """The block of particles start..stop-1, assembled from the contacts that touch them only,
    is that block of the whole assembly (diagonal entries summed over every contact)."""
    channel = tile_channel(tile_100, 6)
    whole = wave_frequency.contact_matrices(channel, "unstressed", "full")
    for start, stop in ((0, 300), (200, 450), (350, channel.n)):
        part = wave_frequency.contact_matrices(channel, "unstressed", "full", (start, stop))
        for block, full in zip(part, whole):
            reference = full[2 * start : 2 * stop][:, 2 * start : 2 * stop]
            assert abs(block - reference).max() <= 1e-14 * abs(full).max()
            assert block.nnz == reference.nnz


@pytest.mark.parametrize("springs", ["unstressed", "stressed"])
def test_a_tiled_channels_matrices_from_its_first_three_tiles_are_those_of_its_assembly(tile_100, springs):
    """K' and Gamma' on the tiles start..stop-1 of a tiled channel, shifted from the rows of its
    first three tiles, are those assembled from the channel's contacts, to the bit and in one
    sparsity pattern (the tiled solver's near tiles and tails; a tail of the last tile alone)."""
    for tiles in (4, 9):
        channel = tile_channel(tile_100, tiles)
        per_tile = channel.n // tiles
        for dashpots in ("full", "normal"):
            for start, stop in ((0, 3), (3, tiles), (tiles - 1, tiles), (1, tiles - 1), (0, tiles)):
                shifted = wave_frequency.tiled_contact_matrices(channel, springs, dashpots, (start, stop))
                assembled = wave_frequency.contact_matrices(
                    channel, springs, dashpots, (start * per_tile, stop * per_tile)
                )
                for ours, theirs in zip(shifted, assembled):
                    assert ours.shape == theirs.shape
                    for part in ("indptr", "indices", "data"):
                        assert np.array_equal(getattr(ours, part), getattr(theirs, part)), (start, stop, part)


def test_a_sweep_gives_the_runs_of_separate_jobs(tile_100):
    """One ChannelCache for every drive (channels cut from the longest): the same arrays and
    attributes as separate runs, wall time apart; the lowest omega_hat first."""
    from jns.waves.run import run_sweep, run_waves

    drives = [(0.05, 0.6), (0.01, 0.2), (0.05, 0.2)]
    swept = list(run_sweep(tile_100, ("compression", "shear"), drives, Settings(solver="frequency")))
    assert [index for index, _ in swept] == [1, 2, 0]
    for index, results in swept:
        alone = run_waves(tile_100, ("compression", "shear"), *drives[index], Settings(solver="frequency"))
        for polarization, result in results.items():
            other = alone[polarization]
            for name in ("amplitude", "phase", "n_cycles", "snapshot", "in_fit"):
                assert np.array_equal(getattr(result, name), getattr(other, name)), name
            assert np.array_equal(result.channel.position, other.channel.position)
            drop = lambda attrs: {k: v for k, v in attrs.items() if k != "wall_seconds"}  # noqa: E731
            assert str(drop(result.attrs)) == str(drop(other.attrs))


def test_the_tangent_group_velocity_agrees_with_the_secant_where_dispersion_is_smooth(tile_100):
    """Compression well below omega_c in a stiff network (P_hat = 0.1, omega_hat = 0.1): the
    local slope of the fitted k (one factorisation) and the secant over +-5% (two more solves)
    agree to 0.5% (0.1% measured), and neither falls back to the phase speed."""
    args = (tile_100, ("compression",), 0.01, 0.1)
    tangent = estimate_waves(*args, group_velocity="tangent")["compression"]
    secant = estimate_waves(*args, group_velocity="secant")["compression"]
    assert (tangent.k_hat, tangent.alpha_hat) == (secant.k_hat, secant.alpha_hat)
    phase_speed = 0.1 / secant.k_hat
    assert secant.group_velocity != phase_speed and tangent.group_velocity != phase_speed
    assert tangent.group_velocity == pytest.approx(secant.group_velocity, rel=0.005)


def test_a_sweep_command_writes_every_run_file_or_none(tmp_path, tile_100, capsys):
    """`jns wave` with several (gamma_hat, omega_hat) pairs: the files of separate calls, byte
    for byte; a pair that fails (above the band edge) leaves no file of the sweep."""
    import subprocess
    import sys

    from jns import cli
    from jns.io import write_packing

    packing = tmp_path / "tile.nc"
    write_packing(tile_100, packing, {"command": "test"})

    def command(gammas, omegas, outputs):
        request = f"wave {packing} --solver frequency --polarization compression shear --gamma-hat"
        return [*request.split(), *gammas, "--omega-hat", *omegas, "--out", *map(str, outputs)]

    def jns_wave(gammas, omegas, outputs):
        return subprocess.run(
            [sys.executable, "-m", "jns", *command(gammas, omegas, outputs)],
            capture_output=True,
            text=True,
            timeout=300,
        )

    swept = [tmp_path / f"sweep_{i}.nc" for i in range(4)]
    result = jns_wave(["0.05", "0.01"], ["0.4", "0.2"], swept)
    assert result.returncode == 0, result.stderr
    for pair, (gamma, omega) in enumerate((("0.05", "0.4"), ("0.01", "0.2"))):
        alone = [tmp_path / f"alone_{pair}_{pol}.nc" for pol in ("c", "s")]
        assert cli.main(command([gamma], [omega], alone)) == 0  # in-process: the sweep's process is apart
        assert [path.read_bytes() for path in alone] == [
            path.read_bytes() for path in swept[2 * pair : 2 * pair + 2]
        ]
    failed = [tmp_path / "failed" / f"{i}.nc" for i in range(4)]
    failed[0].parent.mkdir()
    result = jns_wave(["0.05", "0.05"], ["0.4", "3"], failed)  # refused before the first run
    assert result.returncode == 2 and "above the network's highest frequency" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1, result.stderr
    assert not list(failed[0].parent.iterdir())
    capsys.readouterr()
    assert cli.main(command(["0.05", "0.01"], ["0.4"], swept[:2])) == 2
    assert "one --gamma-hat per --omega-hat" in capsys.readouterr().err


def test_a_sweep_that_fails_after_its_first_run_writes_nothing(tmp_path, tile_100, monkeypatch):
    from jns import cli
    from jns.errors import JnsError
    from jns.io import write_packing
    from jns.waves import run as wave_run

    packing = tmp_path / "tile.nc"
    write_packing(tile_100, packing, {"command": "test"})
    real = wave_run.run_sweep

    def failing(*args, **kwargs):
        sweep = real(*args, **kwargs)
        yield next(sweep)
        raise JnsError("the second run failed")

    monkeypatch.setattr(wave_run, "run_sweep", failing)
    folder = tmp_path / "out"
    folder.mkdir()
    outputs = [str(folder / f"{i}.nc") for i in range(4)]
    request = f"wave {packing} --solver frequency --polarization compression shear"
    status = cli.main(
        [*request.split(), "--gamma-hat", "0.05", "0.05", "--omega-hat", "0.2", "0.4", "--out", *outputs]
    )
    assert status == 2 and not list(folder.iterdir())  # no output, no temporary file


def test_channels_of_one_drive_share_their_first_tiles_elimination_with_the_same_numbers(tile_100):
    """A longer channel extends the shared elimination, a shorter one reuses it, and either
    solves to the bits of its own elimination (the derivative too); another drive makes a new
    one."""
    from jns.waves.channel import first_tiles

    longest = tile_channel(tile_100, 14)
    shared = wave_frequency.SharedEliminations()
    options = dict(amplitude=1e-3, derivative=True, layout="tiled")
    kept = None
    for tiles in (9, 14, 6):
        channel = first_tiles(longest, tiles)
        alone = steady_states(channel, ("compression", "shear"), 0.05, 0.3, **options)
        together = steady_states(channel, ("compression", "shear"), 0.05, 0.3, shared=shared, **options)
        kept = kept or shared.latest
        assert shared.latest is kept
        for polarization in ("compression", "shear"):
            for name in ("displacement", "derivative"):
                assert np.array_equal(
                    getattr(alone[polarization], name), getattr(together[polarization], name)
                )
    assert len(kept.kernels) >= 8  # extended for the 14-tile channel
    steady_states(longest, ("compression",), 0.05, 0.35, shared=shared, **options)
    assert shared.latest is not kept


@pytest.fixture(scope="module")
def simple_cubic():
    return cubic_crystal(cells=3, dim=3, diameter=SC_DIAMETER)


def test_a_simple_cubic_channel_carries_the_damped_branches_of_its_crystal(simple_cubic):
    """3D, the frequency domain: a channel of 100 tiles of a 3 x 3 x 3 simple cubic crystal
    (periodic along y and z), driven along x (compression), y (shear) and z (shear along the
    other transverse axis), carries the exact damped plane wave of each branch: the paper's fit
    gives its k and alpha to 1e-6, the coherent one to 0.5%, with no transverse motion and no
    converted wave; y and z give the same wave (the crystal's y <-> z symmetry); the
    tile-by-tile solve is the whole channel's LU."""
    gamma_hat, omega, drive = 0.2, 0.5, 1e-3
    channel = tile_channel(simple_cubic, 100)
    polarizations = ("compression", "shear", 2)
    states = steady_states(channel, polarizations, gamma_hat, omega, amplitude=drive, layout="tiled")
    whole = steady_states(channel, polarizations, gamma_hat, omega, amplitude=drive, layout="global")
    x0 = channel.position[:, 0]
    fits = {}
    for axis, polarization in enumerate(polarizations):
        state = states[polarization]
        exact = whole[polarization].displacement
        assert np.linalg.norm(state.displacement - exact) <= 1e-10 * np.linalg.norm(exact)
        wall = state.displacement[channel.wall]
        assert np.all(wall[:, axis] == -1j * drive) and np.all(np.delete(wall, axis, axis=1) == 0)
        q = simple_cubic_branch(axis, omega, gamma_hat)
        usable = (x0 < state.absorber_start) & ~channel.wall
        paper, _ = measure(x0, state.amplitude, state.phase, polarization, omega, drive, usable)
        slabs = slab_fields(x0, state.displacement, slab_width(q.real), usable)
        fields = measure_fields(slabs, axis, omega, PROTOCOL.floor * drive, PROTOCOL.fit_fraction)
        # the per-particle fit of an exact lattice wave is exact but for the absorber's
        # reflection; the coherent one weighs its slabs by a noise of round-off
        for fit, suffix, rel in ((paper, "", 1e-6), (fields, "_coherent", 0.005)):
            assert fit[f"alpha_hat{suffix}"] == pytest.approx(-q.imag, rel=rel), (polarization, suffix)
            assert fit[f"k_hat{suffix}"] == pytest.approx(q.real, rel=rel), (polarization, suffix)
        assert paper["transverse_ratio"] < 1e-9 and not fields["conversion_ratio"] > 1e-9
        fits[axis] = paper | fields
    # the y drive's field is the z drive's with y and z exchanged (round-off apart)
    y_drive, z_drive = states["shear"].displacement, states[2].displacement
    np.testing.assert_allclose(y_drive[:, [0, 2, 1]], z_drive, rtol=0, atol=1e-12 * drive)
    for name in ("alpha_hat", "k_hat", "alpha_hat_coherent", "k_hat_coherent"):
        assert fits[1][name] == pytest.approx(fits[2][name], rel=1e-9), name


def test_a_3d_wave_run_in_the_frequency_domain_measures_the_crystal_branches(simple_cubic):
    """run_waves on the simple cubic crystal (--tiles auto: its own channel per polarization):
    k_hat and alpha_hat of the paper's and the coherent fits on each branch to 1%, the shear
    waves along y and z alike (the same channel, the same fits), and the run's record in 3D
    (the number density per volume)."""
    from jns.waves.run import run_waves

    gamma_hat, omega = 0.2, 0.5
    results = run_waves(
        simple_cubic, ("compression", "shear", 2), gamma_hat, omega, Settings(solver="frequency")
    )
    for axis, (polarization, result) in enumerate(results.items()):
        a, q = result.attrs, simple_cubic_branch(axis, omega, gamma_hat)
        assert result.amplitude.shape == (result.channel.n, 3)
        for suffix in ("", "_coherent"):
            assert a[f"k_hat{suffix}"] == pytest.approx(q.real, rel=0.01), (polarization, suffix)
            assert a[f"alpha_hat{suffix}"] == pytest.approx(-q.imag, rel=0.01), (polarization, suffix)
        assert a["number_density"] == simple_cubic.n / 27 and a["tiles"] > 4
    # the coherent fits weigh each slab by its noise, which in a crystal is round-off: alike to
    # 1% (above); the per-particle fits are alike to round-off
    shear_y, shear_z = results["shear"].attrs, results[2].attrs
    assert (shear_y["tiles"], shear_y["n_fit"]) == (shear_z["tiles"], shear_z["n_fit"])
    for name in ("k_hat", "alpha_hat", "estimated_k_hat", "estimated_alpha_hat"):
        assert shear_y[name] == pytest.approx(shear_z[name], rel=1e-12), name
