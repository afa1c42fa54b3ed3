"""The 3D claims table (jns.analysis.claims.three_d) on synthetic studies built to reproduce the 3D
expectations, to fail them (the 2D values where 3D differs) and to be too noisy to tell."""

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from jns.analysis.claims import verdict
from jns.analysis.claims.three_d import (
    BY_ID_3D,
    claims_3d,
    claims_3d_markdown,
    packing_measurements,
)
from jns.analysis.wave_scaling import pooled_shears
from jns.packings.physics import PHI_J_SPHERES, isostatic_z

PRESSURES = np.array([0.002, 0.005, 0.01, 0.02, 0.05, 0.1])


def packings(phi_j=PHI_J_SPHERES, z_exponent=0.5, noise=0.0) -> pd.DataFrame:
    """A packing summary: phi = phi_J + 0.6 P_hat, z = z_iso(N) + 4 P_hat^z_exponent (N: each
    packing's spheres without its rattlers, a few fewer than 500), with an alternating error
    ``noise`` on phi (a deterministic scatter: the fit's standard error)."""
    sign = np.where(np.arange(len(PRESSURES)) % 2, 1.0, -1.0)
    n = np.array([500, 498, 499, 497, 500, 496])
    return pd.DataFrame(
        {
            "N": n,
            "P_hat": PRESSURES,
            "phi": phi_j + 0.6 * PRESSURES + noise * sign,
            "z_mean": isostatic_z(n, 3) + 4 * PRESSURES**z_exponent,
        }
    )


def verdicts(found: dict) -> dict:
    return {i: verdict(BY_ID_3D[i].rule, f.value, f.stderr) for i, f in found.items()}


def test_the_3d_jamming_anchors_reproduced_failed_and_inconclusive():
    """phi_J = 0.648 and Delta z ~ P^(1/2) reproduce; the 2D phi_J (0.84) and Delta z ~ P fail;
    a scatter of 0.03 on phi leaves phi_J within 2 sigma of 0.648 but too uncertain to tell."""
    found = packing_measurements(packings())
    assert found["packings.phi_J"].value == pytest.approx(PHI_J_SPHERES)
    assert found["packings.z_c"].value == pytest.approx(6.0, abs=0.01)  # 6 - 4 / N
    assert found["packings.delta_z"].value == pytest.approx(0.5)
    assert verdicts(found) == dict.fromkeys(found, "reproduced")
    failed = verdicts(packing_measurements(packings(phi_j=0.84, z_exponent=1.0)))
    assert failed["packings.phi_J"] == "not reproduced" and failed["packings.delta_z"] == "not reproduced"
    noisy = packing_measurements(packings(noise=0.03))
    assert 2 * noisy["packings.phi_J"].stderr > 0.01  # the first tolerance
    assert verdicts(noisy)["packings.phi_J"] == "inconclusive"


def waves(below=2.0, above=1.0, gamma_above=0.5, speed_exponent=0.25) -> pd.DataFrame:
    """Kept wave runs of three polarizations (shear along y and z alike), two seeds:
    alpha = gamma omega^below below omega_c, gamma^gamma_above omega^above above, c =
    P^speed_exponent, c^2 rho the modulus."""
    rows = []
    for pol in ("compression", "shear", "2"):
        for seed, p, g, ratio in np.ndindex(2, 3, 3, 6):
            p_hat, gamma = (0.01, 0.05, 0.2)[p], (0.01, 0.03, 0.1)[g]
            x = (0.3, 0.5, 0.7, 1.5, 2.0, 3.0)[ratio]
            omega, omega_c = x * p_hat**0.5, p_hat**0.5
            if x < 1:
                alpha = gamma * omega**below
            else:
                alpha = 0.1 * gamma**gamma_above * omega_c**below * x**above
            c_hat = (1.5 if pol == "compression" else 1.0) * p_hat**speed_exponent
            rows.append(
                {
                    "polarization": pol,
                    "N": 500,
                    "seed": seed + 1,
                    "P_hat": p_hat,
                    "gamma_hat": gamma,
                    "omega_over_omega_c": x,
                    "omega_hat": omega,
                    "alpha_hat": alpha * (1 + 0.01 * seed),
                    "c_hat": c_hat,
                    "r2_phase": 0.999,
                    "phi": 0.66,
                    "modulus": c_hat**2 * 0.66,
                }
            )
    return pd.DataFrame(rows)


def test_the_2d_wave_laws_asked_again_in_3d_on_synthetic_runs():
    """Runs that keep the 2D laws reproduce them (both shears pooled: 216 shear runs); runs
    whose attenuation goes as omega^3 below omega_c (not the 2D omega^2) fail that claim, and
    a speed ~ P^(1/2) fails the P^(1/4) law."""
    runs = waves()
    assert (pooled_shears(runs).polarization == "shear").sum() == 2 * (runs.polarization == "2").sum()
    modes = xr.Dataset(coords={"mode": []})
    table = claims_3d(runs, modes, packings()).set_index("id")
    for claim in ("compression.alpha_omega.below", "shear.alpha_omega.below", "shear.alpha_gamma.below"):
        assert table.loc[claim, "verdict"] == "reproduced", claim
    assert table.loc["shear.alpha_omega.below", "value"] == pytest.approx(2.0, abs=1e-6)
    assert table.loc["shear.alpha_gamma.above", "value"] == pytest.approx(0.5, abs=1e-6)
    assert table.loc["shear.alpha_gamma.above", "verdict"] == "reproduced"  # gamma-insensitive
    assert table.loc["shear.speed_exponent", "value"] == pytest.approx(0.25)
    assert table.loc["shear.speed_exponent", "verdict"] == "reproduced"
    assert table.loc["modes.beta_exponent.below", "verdict"] == "not measured"  # no modes
    failed = claims_3d(waves(below=3.0, speed_exponent=0.5), modes, packings()).set_index("id")
    assert failed.loc["shear.alpha_omega.below", "verdict"] == "not reproduced"
    assert failed.loc["shear.speed_exponent", "verdict"] == "not reproduced"
    text = claims_3d_markdown(failed)
    assert "| shear: exponent of alpha in omega_hat below omega_c |" in text
    assert "not reproduced |" in text.split("exponent of alpha in omega_hat below omega_c")[1].splitlines()[0]


def test_the_rayleigh_exponent_of_3d_is_4_not_the_2d_3():
    rule = BY_ID_3D["spectral.rayleigh"].rule
    assert verdict(rule, 4.02, 0.03) == "reproduced"
    assert verdict(rule, 3.0, 0.03) == "not reproduced"  # the 2D law, measured in 3D
    assert verdict(rule, 3.7, 0.3) == "inconclusive"


def test_the_3d_table_measures_the_rayleigh_exponent_from_a_spectra_cube():
    """A spectra cube of lines beta = 2 Omega^4 + gamma Omega^2 / 2 (the 3D Rayleigh law):
    the table's row reads 4 from the cube, the whole path from cube to verdict."""
    rows = []
    for gamma_hat in (0.001, 0.01):
        for n, omega in enumerate((0.02, 0.04, 0.08, 0.16), start=1):
            for direction in ("x", "y", "z"):
                rows.append(
                    {
                        "dashpots": "full",
                        "polarization": "compression",
                        "N": 500,
                        "seed": 1,
                        "P_hat": 0.1,
                        "gamma_hat": gamma_hat,
                        "direction": direction,
                        "n": n,
                        "k_hat": omega / 0.9,
                        "omega_spectral": omega,
                        "beta_spectral": 2 * omega**4 + gamma_hat * omega**2 / 2,
                        "damping_spectral": omega**2 / 2,
                        "alpha_spectral": (2 * omega**4 + gamma_hat * omega**2 / 2) / 0.9,
                        "group_velocity": 0.9,
                        "r2_spectral": 0.99,
                        "resolved_spectral": 1.0,
                        "omega_over_omega_c": omega / 0.1**0.5,
                    }
                )
    keys = ["dashpots", "polarization", "N", "seed", "P_hat", "gamma_hat", "direction", "n"]
    spectra = xr.Dataset.from_dataframe(pd.DataFrame(rows).set_index(keys))
    table = claims_3d(waves(), xr.Dataset(coords={"mode": []}), packings(), spectra).set_index("id")
    assert table.loc["spectral.rayleigh", "value"] == pytest.approx(4.0, abs=1e-9)
    assert table.loc["spectral.rayleigh", "verdict"] == "reproduced"


def test_the_3d_tiles_against_an_untiled_channel_as_wide():
    """Long-packing runs of alpha 5% above the tiles' at every drive: |1 / 1.05 - 1| = 0.048,
    small (the tiling harmless); 50% above: 0.33, not; no long runs: not measured."""
    runs, modes = waves(), xr.Dataset(coords={"mode": []})
    section = {"N": [500], "P_hat": [0.01, 0.05, 0.2], "gamma_hat": [0.01, 0.1]}

    def row(factor):
        long = runs.assign(alpha_hat=runs.alpha_hat * factor)
        return (
            claims_3d(runs, modes, packings(), None, "frequency", long, section)
            .set_index("id")
            .loc["tiling.vs_long"]
        )

    assert row(1.05)["value"] == pytest.approx(1 - 1 / 1.05) and row(1.05)["verdict"] == "reproduced"
    assert row(1.5)["verdict"] == "not reproduced"
    assert (
        claims_3d(runs, modes, packings()).set_index("id").loc["tiling.vs_long", "verdict"] == "not measured"
    )
