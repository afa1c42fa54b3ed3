"""The frequency-domain steady state: its absorbing layer and its shared factorisation."""

import numpy as np
import pytest

from jns.channel import POLARIZATIONS, tile_channel
from jns.fits import fit_wave
from jns import wave_frequency
from jns.wave_frequency import steady_state, steady_states
from jns.wave_run import estimate_waves, plan_channel
from jns.waves import measure


@pytest.fixture(scope="module")
def tile_100():
    from jns.packing_generator import generate_packing

    return generate_packing(100, 0.1, 1)


@pytest.mark.parametrize("polarization", ["compression", "shear"])
def test_absorber_makes_the_fit_region_independent_of_the_channel_length(tile_100, polarization):
    """Weak damping (gamma_hat = 0.01, omega_hat = 0.1 = 0.32 omega_c): the wave reaches the far
    end. On the --tiles auto channel and on one twice as long, alpha_hat and k_hat fitted over
    the same x0 range (the short channel's fit region) agree to 0.5% with the absorber; without
    it the reflection from the fixed end changes alpha_hat by more than 5%."""
    gamma_hat, omega_hat, drive = 0.01, 0.1, 1e-3
    tiles, _ = plan_channel(tile_100, estimate_waves(tile_100, (polarization,), gamma_hat, omega_hat, "unstressed")[polarization])
    along = POLARIZATIONS[polarization]
    changes = {}
    for layer in (None, 0.0):
        fits = []
        for n_tiles in (tiles, 2 * tiles):
            channel = tile_channel(tile_100, n_tiles)
            x0 = channel.position[:, 0]
            state = steady_state(channel, polarization, gamma_hat, omega_hat, amplitude=drive, layer=layer)
            if n_tiles == tiles:
                _, region = measure(x0, state.amplitude, state.phase, polarization, omega_hat, drive,
                                    usable=x0 < 2 * channel.box[0] / 3)
                window = (x0[region].min(), x0[region].max())
            keep = (x0 >= window[0]) & (x0 <= window[1])
            fits.append(fit_wave(x0[keep], state.amplitude[keep, along], state.phase[keep, along], omega_hat,
                                 amplitude_floor=0.0, fit_fraction=1.0))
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
        assert np.allclose(wall[:, POLARIZATIONS[polarization]], -1e-3j) and np.all(wall[:, 1 - POLARIZATIONS[polarization]] == 0)
    assert np.all(both["compression"].displacement[channel.fixed] == 0)


@pytest.mark.parametrize("springs, layer", [("unstressed", None), ("stressed", None), ("unstressed", 0.0)])
def test_tile_by_tile_solve_equals_the_whole_channel_lu(tile_100, monkeypatch, springs, layer):
    channel = tile_channel(tile_100, 12)
    options = dict(amplitude=1e-3, springs=springs, layer=layer)
    tiled = steady_states(channel, ("compression", "shear"), 0.05, 0.3, **options)
    monkeypatch.setattr(wave_frequency, "_bulk_tiles", lambda channel, diagonal: 0)
    whole = steady_states(channel, ("compression", "shear"), 0.05, 0.3, **options)
    for polarization in ("compression", "shear"):
        exact = whole[polarization].displacement
        assert np.linalg.norm(tiled[polarization].displacement - exact) <= 1e-10 * np.linalg.norm(exact)


def test_tile_by_tile_solve_needs_three_bulk_tiles(tile_100):
    """Tiles before the absorber (the last third) are bulk; tile 0 holds the wall."""
    length = lambda channel: float(channel.box[0])  # noqa: E731
    for tiles, expected in ((3, 0), (12, 8), (40, 26)):
        channel = tile_channel(tile_100, tiles)
        drag = np.repeat(wave_frequency.absorber_drag(channel.position[:, 0], length(channel), length(channel) / 3, 1.0), 2)
        assert wave_frequency._bulk_tiles(channel, 1j * drag - 0.01) == expected


def test_a_long_packing_is_cut_to_the_planned_length(long_packing):
    """--tiles auto on a packing longer than the channel it needs: one copy, cut, no Bragg index."""
    from jns.wave_run import run_waves

    results = run_waves(long_packing, ("compression", "shear"), 0.1, 1.0, solver="frequency")
    for polarization, result in results.items():
        attrs = result.attrs
        assert attrs["tiles"] == 1 and attrs["aspect"] == 32
        assert attrs["channel_length"] < long_packing.box[0] and result.channel.n < long_packing.n
        assert np.isnan(attrs["bragg_index"]) and attrs["near_bragg"] == 0
        assert attrs["k_hat"] > 0 and attrs["r2_phase"] > 0.9, polarization


def test_an_implausibly_fast_fitted_wave_falls_back_to_unit_speed(tile_100, monkeypatch):
    """A trial fit with c_hat = omega / k far above any speed of the network (a shear fit mixed
    with compression) would ask for a channel hundreds of wavelengths long: k_hat = omega_hat."""
    from jns import wave_run

    omega_hat = 0.2
    monkeypatch.setattr(wave_run, "measure", lambda *args, **kwargs: ({"k_hat": omega_hat / 30, "alpha_hat": 0.05}, None))
    estimate = wave_run.estimate_waves(tile_100, ("shear",), 0.1, omega_hat, "unstressed")["shear"]
    assert estimate.k_hat == omega_hat and estimate.alpha_hat == 0.05 and estimate.group_velocity == 1.0
    monkeypatch.setattr(wave_run, "measure", lambda *args, **kwargs: ({"k_hat": omega_hat / 0.5, "alpha_hat": 0.05}, None))
    assert wave_run.estimate_waves(tile_100, ("shear",), 0.1, omega_hat, "unstressed")["shear"].k_hat == omega_hat / 0.5
