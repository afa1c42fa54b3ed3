# The 3D study at the paper's authors' 3D scale (a cluster's job: `jns plan config/3d-paper.yaml`
# prints its jobs and core-hours; run it with `--profile profiles/slurm`): cubic tiles of
# N = 3780 bidisperse 1:1.4 spheres at P_hat 0.001, 0.01 and 0.1, 30 dampings, 30 frequencies
# and three seeds, every polarization (compression, shear along y, the second shear along z) in
# the frequency domain, modes and spectra on the same tiles. Every file is below results/3d/.
# Units: d = m = kappa = 1. Every key: config/README.md.
packings:
  dim: 3
  # a cubic tile about 18 d wide (jns.plan.tile_box; every tile of aspect 1 is a cube)
  N: [3780]
  P_hat: [0.001, 0.01, 0.1]
  seeds: [1, 2, 3]
modes:
  N: [3780]
  seeds: [1]
  # six of the waves' dampings
  gamma_hat: [0.001, 0.003, 0.01, 0.03, 0.1, 0.25]
  omega_max: 0.3
  springs: unstressed
waves:
  N: [3780]
  P_hat: [0.001, 0.01, 0.1]
  seeds: [1, 2, 3]
  polarizations: [compression, shear, 2]
  # 30 dampings, log-spaced from 1e-3 to 0.3
  gamma_hat: [0.001, 0.00122, 0.00149, 0.00182, 0.00222, 0.00271, 0.00330, 0.00403, 0.00492,
    0.00601, 0.00733, 0.00895, 0.0109, 0.0133, 0.0163, 0.0199, 0.0242, 0.0296, 0.0361, 0.0441,
    0.0538, 0.0657, 0.0801, 0.0978, 0.119, 0.146, 0.178, 0.217, 0.265, 0.3]
  # 30 frequencies, log-spaced from 0.1 to 10 omega_c ...
  omega_over_omega_c: [0.1, 0.117, 0.137, 0.161, 0.189, 0.221, 0.259, 0.304, 0.356, 0.418,
    0.489, 0.574, 0.672, 0.788, 0.924, 1.08, 1.27, 1.49, 1.74, 2.04, 2.40, 2.81, 3.29, 3.86,
    4.52, 5.30, 6.21, 7.28, 8.53, 10.0]
  # ... below the band edge
  omega_hat_max: 1.8
  tiles: auto
  springs: unstressed
  dt: 0.05
  unwrap: slabs
  fit: paper
  solvers: [frequency]
spectra:
  N: [3780]
  seeds: [1]
  gamma_hat: [0, 0.01, 0.1]
  polarizations: [compression, shear, 2]
  k_max: 1.0
  broadening: 0.03
  dashpots: [full]
