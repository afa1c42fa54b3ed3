# The paper's own packings: the authors' seven N = 400 tiles and their 35 long channels
# (ColtonKawamura/GranMA, pinned to a commit, each file by its sha256), imported and run at the
# default study's wave grid in the frequency domain, beside jns' own N = 400 packings at the same
# grid. The claims table measures the paper's claims on both (on the tiles): its column "the
# paper's packings" beside the headline.
# Not part of `make reproduce`: the workflow downloads the files (7 kB a tile, 1.2 MB a channel), so it needs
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
  # in/2d_tiled_2000by40/ at commit a0ca742: 80000 disks in a periodic box 2000 d long and 45 to
  # 55 d wide, 20 copies along x of one 4000-disk block 100 d long (x_period: jns import detects
  # and checks it), rattlers kept (jns import removes 0 to 4160, whole copies of the block's).
  # P_hat: jns' measurement with the rattlers removed (the files' own P, rattlers included: 1.1e-4
  # to 0.217); the names' P is the protocol's target, the seeds' P_hat differ by up to a factor 2.
  # Waves only (80000 disks: no modes), as the untiled route's: channels cut from them, at the
  # drives whose channel fits in one block (100 d), fits past the first block filtered.
    - label: 2D_N80000_P0.0001_Width40_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0001_Width40_Seed1.mat
      sha256: "8ec20cc7e665d631191ea179efbee403803cb476439ffe717f99a22b84ad1dfb"
      N: 80000
      P_hat: 0.000183
      seed: 1
      aspect: 36.11
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.0001_Width40_Seed2
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0001_Width40_Seed2.mat
      sha256: "768b7813db6e7a654f4123ddb75608ad2fb3443efe98831df1b59254b0b88717"
      N: 80000
      P_hat: 0.000184
      seed: 2
      aspect: 36.12
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.0001_Width40_Seed3
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0001_Width40_Seed3.mat
      sha256: "1351551d98a949a574fe2e43b41c50359857c8e1a761a0f5a731a1cde3337a72"
      N: 80000
      P_hat: 0.000197
      seed: 3
      aspect: 36.15
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.0001_Width40_Seed4
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0001_Width40_Seed4.mat
      sha256: "08febc954c11d9b4a1ec88c066d731cc305389167010de27bca766b56911de41"
      N: 80000
      P_hat: 0.00011
      seed: 4
      aspect: 36.14
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.0001_Width40_Seed5
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0001_Width40_Seed5.mat
      sha256: "e79c9010a0fa52ee845822a955e347e4711a4acee089dbc0476305051adae349"
      N: 80000
      P_hat: 0.00014
      seed: 5
      aspect: 36.19
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.0005_Width40_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0005_Width40_Seed1.mat
      sha256: "cab88ad199cc041af2918aa2fa7aa658b5e160753986483f6c31fab1376d62eb"
      N: 80000
      P_hat: 0.000551
      seed: 1
      aspect: 36.23
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.0005_Width40_Seed2
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0005_Width40_Seed2.mat
      sha256: "efc91bfc821a2fd1744d65c8598bddce55b5cd5cbb983cdfc2c8723ddf3ddd3c"
      N: 80000
      P_hat: 0.00061
      seed: 2
      aspect: 36.2
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.0005_Width40_Seed3
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0005_Width40_Seed3.mat
      sha256: "c7ff979afc951776712960c05953ac188e6676aabf9206bc4a7e55afa71c5438"
      N: 80000
      P_hat: 0.000557
      seed: 3
      aspect: 36.18
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.0005_Width40_Seed4
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0005_Width40_Seed4.mat
      sha256: "0b7c77d5442a2a5f11420de62c1d658d14d9df0803e4988db80408475f6366d8"
      N: 80000
      P_hat: 0.00103
      seed: 4
      aspect: 36.27
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.0005_Width40_Seed5
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.0005_Width40_Seed5.mat
      sha256: "f31b2dd11dbcb4c1e5690f33bb36b0644a67fb396fa47df0b1269b9b95f7e529"
      N: 80000
      P_hat: 0.000859
      seed: 5
      aspect: 36.25
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.001_Width40_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.001_Width40_Seed1.mat
      sha256: "55ffdc7fd2874d43f499f71d20de4e7546b56bc8f4cb180e7286071eb448a9c0"
      N: 80000
      P_hat: 0.00133
      seed: 1
      aspect: 36.2
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.001_Width40_Seed2
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.001_Width40_Seed2.mat
      sha256: "fec79533bb32c3bee38c6ef0c8859704f35711f9413913d1ff74bed9b710f630"
      N: 80000
      P_hat: 0.0017
      seed: 2
      aspect: 36.31
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.001_Width40_Seed3
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.001_Width40_Seed3.mat
      sha256: "5e5c697924e40efeb071ec463d9a0c906d44d79cd0976527372e0d6abdcf1e77"
      N: 80000
      P_hat: 0.0011
      seed: 3
      aspect: 36.23
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.001_Width40_Seed4
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.001_Width40_Seed4.mat
      sha256: "6d11e933d11a528884b27dceeb063188b14411040601304480bf256cd09adfcd"
      N: 80000
      P_hat: 0.00199
      seed: 4
      aspect: 36.27
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.001_Width40_Seed5
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.001_Width40_Seed5.mat
      sha256: "a4dada2117654f595710555c6baf019ca6ef1cc0afb28f0edda4181320d96c99"
      N: 80000
      P_hat: 0.00119
      seed: 5
      aspect: 36.27
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.005_Width40_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.005_Width40_Seed1.mat
      sha256: "5e01d2dfa8907d18939f1ecd03a018e3cdd92e29c0e00ba4c7a0e541cf1df8a2"
      N: 80000
      P_hat: 0.00823
      seed: 1
      aspect: 36.53
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.005_Width40_Seed2
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.005_Width40_Seed2.mat
      sha256: "9a464b8f0bc6f2a01079bf06c7aebf148372e00e09b73f33edb87ba1756a1e30"
      N: 80000
      P_hat: 0.00724
      seed: 2
      aspect: 36.53
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.005_Width40_Seed3
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.005_Width40_Seed3.mat
      sha256: "0e0f5b9a2a6ab596e5ea44c1a3b419ebcb043c66cf23b9c49ca3b81c3f72b0b1"
      N: 80000
      P_hat: 0.00523
      seed: 3
      aspect: 36.35
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.005_Width40_Seed4
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.005_Width40_Seed4.mat
      sha256: "42c6889b6ba5545e56c73371b48adff7d67cd77542f6c6f6cf555a1dc4f37591"
      N: 80000
      P_hat: 0.00665
      seed: 4
      aspect: 36.53
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.005_Width40_Seed5
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.005_Width40_Seed5.mat
      sha256: "9666db6f2f0b1cc4d0a7ac3909492ddd935a344ba2f326fef079f90d1f19b61f"
      N: 80000
      P_hat: 0.00817
      seed: 5
      aspect: 36.53
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.01_Width40_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.01_Width40_Seed1.mat
      sha256: "aa429c6c83cc201ae87874772441827b516b6d80a158c04da7d2c136e60b60db"
      N: 80000
      P_hat: 0.018
      seed: 1
      aspect: 36.9
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.01_Width40_Seed2
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.01_Width40_Seed2.mat
      sha256: "aa8e728366c94652e3e67485eca13c92de71bf80e098debb8b822af960693cdf"
      N: 80000
      P_hat: 0.0166
      seed: 2
      aspect: 36.9
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.01_Width40_Seed3
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.01_Width40_Seed3.mat
      sha256: "d9108f1bdaa4f553095e9e0aeb3c68c3caea7c5415b4825aff4472ae27bccff4"
      N: 80000
      P_hat: 0.0157
      seed: 3
      aspect: 36.9
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.01_Width40_Seed4
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.01_Width40_Seed4.mat
      sha256: "95528a7f26b26c3f1fc9a6aa1a7e4ac70449c66a39fb94f52c5731d60a6d4a98"
      N: 80000
      P_hat: 0.0169
      seed: 4
      aspect: 36.9
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.01_Width40_Seed5
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.01_Width40_Seed5.mat
      sha256: "ff06ff0bb72ea251a5d749f6d40a871f3238990cff3766895f1cca3116b7cfcc"
      N: 80000
      P_hat: 0.0167
      seed: 5
      aspect: 36.9
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.05_Width40_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.05_Width40_Seed1.mat
      sha256: "42d98bd7a7517d8395b5f6711e4e47c27533837e784a57e5c618c9259e94b1fc"
      N: 80000
      P_hat: 0.106
      seed: 1
      aspect: 40.03
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.05_Width40_Seed2
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.05_Width40_Seed2.mat
      sha256: "587647b231698a96f10bc215d3454a30b07a0c4ea7ff8ab871c94edf55e87d98"
      N: 80000
      P_hat: 0.105
      seed: 2
      aspect: 40.03
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.05_Width40_Seed3
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.05_Width40_Seed3.mat
      sha256: "1f3c102c44bbdbe828b7e7435545dbdb4d56ac4089b5704ed7550090e63095e2"
      N: 80000
      P_hat: 0.106
      seed: 3
      aspect: 40.03
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.05_Width40_Seed4
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.05_Width40_Seed4.mat
      sha256: "6b42cffd08e5ae250b0e3f5f0033822488c3200aa825f2877ab8e0c7be1d9ba3"
      N: 80000
      P_hat: 0.105
      seed: 4
      aspect: 40.03
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.05_Width40_Seed5
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.05_Width40_Seed5.mat
      sha256: "69c7e8f45023cf71928a758092460c728584f4341d59db444939e86081a1fa01"
      N: 80000
      P_hat: 0.106
      seed: 5
      aspect: 40.03
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.1_Width40_Seed1
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.1_Width40_Seed1.mat
      sha256: "ebb4e8f4ca06d730ca5e3fd9a31b8fce1eb4f2267b230c350b9d3b81e7d04b32"
      N: 80000
      P_hat: 0.217
      seed: 1
      aspect: 43.99
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.1_Width40_Seed2
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.1_Width40_Seed2.mat
      sha256: "7b20f94d410bd919767e57b81d2ff3adc4168b5a6e55e5586b01f55cbf855aac"
      N: 80000
      P_hat: 0.217
      seed: 2
      aspect: 43.99
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.1_Width40_Seed3
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.1_Width40_Seed3.mat
      sha256: "3f877a908d5ffb211c0c0ab7ea3f32906c6c3bcb8b746ee55db300e02fb40a31"
      N: 80000
      P_hat: 0.217
      seed: 3
      aspect: 43.99
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.1_Width40_Seed4
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.1_Width40_Seed4.mat
      sha256: "02a47509b12f04eeea52858a6e6a59885418f9960372b58d5c3f0ddde359f6f0"
      N: 80000
      P_hat: 0.216
      seed: 4
      aspect: 43.99
      x_period: 100.0
      stages: [waves]
    - label: 2D_N80000_P0.1_Width40_Seed5
      url: https://raw.githubusercontent.com/ColtonKawamura/GranMA/a0ca7423f376b9d05318b9140453ed1356ec5c5e/in/2d_tiled_2000by40/2D_N80000_P0.1_Width40_Seed5.mat
      sha256: "924a31ce145595081f021b9bcd18e8217a00f089168ba513a2411b6918b98309"
      N: 80000
      P_hat: 0.217
      seed: 5
      aspect: 43.99
      x_period: 100.0
      stages: [waves]
