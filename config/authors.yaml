# The paper's own packings: the authors' seven N = 400 tiles (ColtonKawamura/GranMA, pinned to
# a commit, each file by its sha256), imported and run at the default study's wave grid in the
# frequency domain, beside jns' own N = 400 packings at the same grid. The claims table measures
# the paper's claims on both: its column "the paper's packings" beside the headline.
# Not part of `make reproduce`: the workflow downloads the files (about 7 kB each), so it needs
# the network, or JNS_IMPORT_DIR naming a folder that holds them (checked by sha256 all the same):
#   JNS_IMPORT_DIR=/path/to/tiles snakemake --cores 2 --configfile config/authors.yaml
# `jns plan config/authors.yaml` prints its cost. Every key: config/README.md.
packings:
  N: [400]
  P_hat: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
  seeds: [1, 2, 3]
modes:
  N: [400]
  seeds: [1]
  gamma_hat: [0.001, 0.003, 0.01, 0.03, 0.1, 0.25]
  omega_max: 0.1
  springs: unstressed
waves:
  N: [400]
  P_hat: [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1]
  seeds: [1, 2, 3]
  polarizations: [compression, shear]
  gamma_hat: [0.001, 0.003, 0.01, 0.03, 0.1, 0.25]
  omega_over_omega_c: [0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 10.0]
  omega_hat_max: 2.0
  tiles: auto
  springs: unstressed
  dt: 0.05
  unwrap: slabs
  fit: paper
  solvers: [frequency]
imported_packings:
  name: the paper's packings
  stages: [modes, waves]
  # in/2d_tile_20by20/tiles/ at commit a0ca742: 400 disks (diameters 1 and 1.4) in a periodic
  # box 20 d by 27.8 d, rattlers kept (jns import removes them: 17, 8, 10, 4, 0, 0, 0). P_hat:
  # jns' measurement with the rattlers removed (the files' own P, rattlers included, is 0.00118,
  # 0.00602, 0.0129, 0.0420, 0.0984, 0.161, 0.217); the names' P is the authors' protocol
  # target, not a P_hat. seed: the names' Seed1.
  files:
    - label: 2D_N400_P0.001_Width20_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tile_20by20/tiles/2D_N400_P0.001_Width20_Seed1.mat
      sha256: "9a0c606e27be056364bd78639a772083028f2a7c6c55121be7326455acc0e638"
      N: 400
      P_hat: 0.00121
      seed: 1
    - label: 2D_N400_P0.005_Width20_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tile_20by20/tiles/2D_N400_P0.005_Width20_Seed1.mat
      sha256: "2ebd7dd8e65349604d99d23f13a8a44b1ac7443661c626445f44f0efdddd06b2"
      N: 400
      P_hat: 0.00609
      seed: 1
    - label: 2D_N400_P0.01_Width20_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tile_20by20/tiles/2D_N400_P0.01_Width20_Seed1.mat
      sha256: "f03bc6a1079e29cf0db1d3425d198fb3e3e04e8a6e6c9371208f6566db9cc1cd"
      N: 400
      P_hat: 0.0131
      seed: 1
    - label: 2D_N400_P0.025_Width20_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tile_20by20/tiles/2D_N400_P0.025_Width20_Seed1.mat
      sha256: "6299fb65cf06636970c70e3f381c8566271507f52071a2da069fc753e50f7973"
      N: 400
      P_hat: 0.0422
      seed: 1
    - label: 2D_N400_P0.05_Width20_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tile_20by20/tiles/2D_N400_P0.05_Width20_Seed1.mat
      sha256: "57f1ead3b0b4cd80786f9c46784e6741757b2a2406ca4c4d2704f57da06a83e0"
      N: 400
      P_hat: 0.0984
      seed: 1
    - label: 2D_N400_P0.075_Width20_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tile_20by20/tiles/2D_N400_P0.075_Width20_Seed1.mat
      sha256: "8ad78d1f9b0ccc151298a451c1c496822972cb5f12b843efd8054986e2adbc7c"
      N: 400
      P_hat: 0.161
      seed: 1
    - label: 2D_N400_P0.1_Width20_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tile_20by20/tiles/2D_N400_P0.1_Width20_Seed1.mat
      sha256: "3cea839929d570accd04215a437d1ce9bdf0c33c34c96cb693572fa614448215"
      N: 400
      P_hat: 0.217
      seed: 1
