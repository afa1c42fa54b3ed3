# A 3D study sized for a 2-core workstation (about half an hour; `jns plan config/3d.yaml`):
# bidisperse 1:1.4 sphere packings in cubic tiles, their damped modes, waves of the three
# polarizations (compression, shear along y, the second shear along z) in the frequency domain
# (and a LAMMPS subset), on tiles and on long untiled packings,
# and their spectra; the 3D claims table (results/3d/claims_3d.md) asks the paper's 2D claims
# again. Every file is below results/3d/ (logs/3d/, benchmarks/3d/). Units: d = m = kappa = 1.
# Every key: config/README.md; config/3d-paper.yaml is the authors' 3D scale, a cluster's job.
#
# What it gives up, for its half hour: tiles of 500 spheres (cubes about 9 d wide) and modes of
# 300 (7 d, the dense solver's whole spectrum), too small to hold more than a few modes or
# spectral lines below omega_c (one packing of 2000 spheres at the highest P_hat adds a few
# modes; the scattering width's Rayleigh law below omega_c needs several harmonics there,
# cubes of tens of thousands of spheres, beyond even config/3d-paper.yaml's 3780), four
# pressures (0.002 to 0.2), three dampings, six frequencies from 0.3 to 3 omega_c, two seeds;
# the untiled route at the two highest pressures only, one seed; LAMMPS on one packing.
packings:
  dim: 3
  # spheres per cubic tile before rattler removal (even, >= 26 in 3D; every tile is a cube)
  N: [500]
  P_hat: [0.002, 0.01, 0.05, 0.2]
  seeds: [1, 2]
modes:
  # dense (the whole spectrum: Figs. 3(a) and 4 across omega_c and omega = 1) up to 333 spheres
  N: [300]
  seeds: [1]
  gamma_hat: [0.01, 0.1]
  # the contour's window (the large packing's): modes below omega_hat = 0.6
  omega_max: 0.6
  springs: unstressed
  # a cube of 2000 spheres (about 14 d) at the highest P_hat: the few plane-wave modes below
  # omega_c that a 300-sphere cube (7 d) is too small to hold
  large:
    N: [2000]
    P_hat: [0.2]
    gamma_hat: [0.01]
waves:
  N: [500]
  P_hat: [0.002, 0.01, 0.05, 0.2]
  seeds: [1, 2]
  # the two shears (shear: along y; 2: along z) run apart, in files of their own; the claims
  # pool them as statistics of one transverse wave
  polarizations: [compression, shear, 2]
  gamma_hat: [0.01, 0.03, 0.1]
  omega_over_omega_c: [0.3, 0.5, 0.7, 1.5, 2.0, 3.0]
  omega_hat_max: 2.0
  tiles: auto
  springs: unstressed
  dt: 0.05
  unwrap: slabs
  fit: paper
  solvers: [frequency]
  # LAMMPS on one packing and damping, two drives: the two solvers compared in 3D
  # (results/3d/tables/wave_solvers.csv)
  lammps_subset:
    P_hat: [0.2]
    gamma_hat: [0.1]
    omega_over_omega_c: [0.5, 2.0]
long_channels:
  # the untiled route: channels cut from one long periodic box as wide as the 500-sphere cube
  # (about 100 d, 6000 spheres), where the channel fits in one copy: at the two highest
  # P_hat (the shortest waves), the tiles against it in the 3D table's tiling.vs_long
  N: [500]
  length: 100
  P_hat: [0.05, 0.2]
  gamma_hat: [0.01, 0.1]
  seeds: [1]
spectra:
  # k = 2 pi n / L along x, y and z (and their average); at N = 500 the first harmonic at most
  # lies below omega_c (at the highest P_hat): too few lines for a Rayleigh exponent
  N: [500]
  P_hat: [0.05, 0.2]
  seeds: [1]
  gamma_hat: [0, 0.1]
  polarizations: [compression, shear, 2]
  k_max: 1.5
  broadening: 0.03
  dashpots: [full]
