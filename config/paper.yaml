# The paper's full grid (hundreds of core-hours: run it on a cluster; `jns plan config/paper.yaml`
# prints the job count and the estimate). Units: d = m = kappa = 1.
packings:
  N: [400, 1000, 9000, 16000]
  P_hat: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
  seeds: [1, 2, 3]
modes:
  N: [400, 1000, 9000, 16000]
  seeds: [1]
  gamma_hat: [0.001, 0.003, 0.01, 0.03, 0.1, 0.25]
  omega_max: 0.1
  springs: unstressed
waves:
  # the paper's three tile sizes
  N: [100, 400, 1600]
  P_hat: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
  seeds: [1]
  polarizations: [compression, shear]
  gamma_hat: [0.001, 0.003, 0.01, 0.03, 0.1, 0.25]
  # about 0.1 to 10 omega_c at every P_hat ...
  omega_over_omega_c: [0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 10.0]
  # ... below the band edge of the stiffest networks (a drive above a packing's band top is
  # refused: docs/methods.md, "Wave propagation")
  omega_hat_max: 2.0
  tiles: auto
  springs: unstressed
  dt: 0.05
  unwrap: slabs
  fit: paper
  solvers: [lammps, frequency]
long_channels:
  # the untiled route at the paper's every P_hat, three seeds, 1700 d long (config/README.md)
  N: [400]
  length: 1700
  P_hat: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
  gamma_hat: [0.001, 0.01, 0.1]
  seeds: [1, 2, 3]
