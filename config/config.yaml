# Default study: the paper's own settings (N = 400 tiles, its P_hat, gamma_hat and omega /
# omega_c grid, three seeds) in the frequency domain, a time-domain (LAMMPS) subset, modes at
# N = 400 and 1600 (and 9000 at the extreme pressures). Units: d = m = kappa = 1.
# Every key: config/README.md. `jns plan config/config.yaml` prints the jobs and their cost.
packings:
  # disks per packing before rattler removal (even, >= 10)
  N: [400, 1600]
  # target dimensionless pressure P_hat = sqrt(2 U_bar / kappa d^2), in (0, 0.5]
  P_hat: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
  # random seeds of the initial positions; one packing per (N, P_hat, seed)
  seeds: [1, 2, 3]
modes:
  # damped modes of the packings with these N (of every packings.P_hat) and seeds
  N: [400, 1600]
  seeds: [1]
  # dimensionless contact damping gamma_hat = gamma / sqrt(kappa m), >= 0
  gamma_hat: [0.001, 0.003, 0.01, 0.03, 0.1, 0.25]
  # contour method (N above 500): modes with omega_hat below this
  omega_max: 0.1
  # unstressed (the paper's: springs anchored to the initial separations) or stressed
  springs: unstressed
  # the paper's large packings (Figs. 3(a) and 4), at the lowest and highest P_hat only
  large:
    N: [9000]
    P_hat: [0.001, 0.1]
    gamma_hat: [0.001]
waves:
  # driven channels tiled from the packings with these N, P_hat (of packings.P_hat) and seeds
  N: [400]
  P_hat: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
  seeds: [1, 2, 3]
  polarizations: [compression, shear]
  gamma_hat: [0.001, 0.003, 0.01, 0.03, 0.1, 0.25]
  # drive frequencies omega_hat = ratio * omega_c, omega_c = P_hat^(1/2) ...
  omega_over_omega_c: [0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 10.0]
  # ... below the band edge of the stiffest networks (a drive above a packing's band top is
  # refused: docs/methods.md, "Wave propagation")
  omega_hat_max: 2.0
  # tiles along x: an integer >= 2, or auto (about 20 wavelengths, or the decay to the floor)
  tiles: auto
  springs: unstressed
  # largest time step at omega_hat >= 0.3 (slower drives: longer steps of the same drive phase,
  # config/README.md); the drive period is made a whole number of steps below it
  dt: 0.05
  # phase unwrapping before the k fit: slabs (mean phasor of 1 d slabs) or particles (literal)
  unwrap: slabs
  # the figures' measurement of alpha, k and c: paper (per-particle fits, the paper's quantity
  # and the claims' headline), coherent (slab means where the driven wave dominates: the wave
  # itself) or diffuse (rms of the remainder); the claims table reports all three
  fit: paper
  # lammps (time domain, the paper's) and/or frequency (steady state, one sparse solve for
  # both polarizations) on the whole grid
  solvers: [frequency]
  # the paper's method (LAMMPS) on part of the grid, both regimes, the first seed; the
  # workflow tabulates its differences from the frequency domain
  lammps_subset:
    P_hat: [0.1, 0.05, 0.02]
    gamma_hat: [0.01, 0.1]
    omega_over_omega_c: [0.5, 0.7, 1.0, 1.5, 2.0, 3.0]
tile_sizes:
  # the paper's three tile sizes at one P_hat and gamma_hat (the Bragg reflections of the
  # tiling), each with these seeds: the spread across N is judged against the seeds' spread
  N: [100, 400, 1600]
  P_hat: 0.02
  gamma_hat: 0.1
  seeds: [1, 2, 3]
long_channels:
  # the untiled route: the waves on channels cut from one packing in a long periodic box as
  # wide as the square tile of N disks (N x aspect disks, aspect = length / width): no tiling,
  # so no Bragg reflections of a tile period. Runs only where the channel fits in one copy of
  # the long packing (the shortest waves: above omega_c at every P_hat, below it at the higher
  # P_hat); a fit reaching past the first copy is filtered. One packing per (N, P_hat, seed);
  # a long packing costs much more than its length's share of tiles, so the default makes one seed 850 d long
  # (config/paper.yaml: three seeds, 1700 d; `jns plan` prints both)
  N: [400]
  length: 850
  P_hat: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
  gamma_hat: [0.001, 0.01, 0.1]
  seeds: [1]
zero_damping:
  # the scattering without damping: these gamma_hat (below the waves' grid) on the waves'
  # tiles and, where the untiled route has the packing, on its long packings
  gamma_hat: [0, 0.0001]
  P_hat: [0.02]
  seeds: [1]
spectra:
  # line widths of the packings' response to plane-wave forces (jns spectrum); k = 2 pi n / L
  # up to k_max along x and y. N = 1600: k_min = 0.13, below omega_c at the higher pressures
  # (the tile_sizes study's N = 1600 waves run on the same packing). gamma_hat = 0 gives the
  # scattering width itself; the others, two of the waves' dampings
  N: [1600]
  # three of packings.P_hat (default: all of them)
  P_hat: [0.1, 0.02, 0.005]
  seeds: [1]
  gamma_hat: [0, 0.01, 0.1]
  polarizations: [compression, shear]
  k_max: 0.6
  # every mode's line widened by broadening * omega, taken out of the line fit: above the
  # 1.7% steps of the 300 frequencies, and above the mode spacing at N = 1600 (docs/methods.md)
  broadening: 0.03
  # full (the paper's relative-velocity dashpots) and/or normal (the control: no crossover)
  dashpots: [full, normal]
