# Default study: small, minutes on 2 cores. Units: d = m = kappa = 1.
packings:
  # disks per packing before rattler removal (even, >= 10)
  N: [400]
  # target dimensionless pressure P_hat = sqrt(2 U_bar / kappa d^2), in (0, 0.5]
  P_hat: [0.1, 0.02, 0.005]
  # random seeds of the initial positions; one packing per (N, P_hat, seed)
  seeds: [1, 2, 3]
