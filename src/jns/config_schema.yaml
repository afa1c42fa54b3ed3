$schema: "https://json-schema.org/draft/2020-12/schema"
description: jns study configuration (validated by jns.config.validate_config, for the Snakefile and jns plan)
type: object
properties:
  packings:
    type: object
    description: the packings to generate, one per (N, P_hat, seed)
    properties:
      dim: {type: integer, enum: [2, 3], description: "2 (disks, the default) or 3 (spheres in cubic tiles): the study's dimension, of every run; a 3D study writes below results/3d/"}
      N:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 10, multipleOf: 2}
      P_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
    required: [N, P_hat, seeds]
    additionalProperties: false
  modes:
    type: object
    description: damped modes of the packings (QEP), one run per (N, P_hat, seed, gamma_hat)
    properties:
      N:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 10, multipleOf: 2}
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
      gamma_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0}
      omega_max: {type: number, exclusiveMinimum: 0}
      springs: {enum: [unstressed, stressed]}
      large:
        type: object
        description: larger packings at a few pressures only (the modes' first seed)
        properties:
          N:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: integer, minimum: 10, multipleOf: 2}
          P_hat:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          gamma_hat:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 0}
        required: [N, P_hat, gamma_hat]
        additionalProperties: false
    required: [N, seeds, gamma_hat, omega_max, springs]
    additionalProperties: false
  waves:
    type: object
    description: wave runs, one per (polarization, N, P_hat, seed, gamma_hat, omega_over_omega_c)
    properties:
      N:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 10, multipleOf: 2}
      P_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
      polarizations:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [compression, shear, 2]}
        description: "compression (along x), shear (along y) and, in 3D, 2 (the second shear, along z)"
      gamma_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0}
      omega_over_omega_c:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
      tiles:
        oneOf:
          - {type: integer, minimum: 2}
          - {const: auto}
      springs: {enum: [unstressed, stressed]}
      dt: {type: number, exclusiveMinimum: 0}
      unwrap: {enum: [slabs, particles]}
      fit: {enum: [paper, coherent, diffuse], default: paper, description: "the measurement of alpha, k and c that the figures draw (the claims table reports all three)"}
      omega_hat_max:
        type: number
        exclusiveMinimum: 0
        description: drive frequencies omega_hat above this are not run (optional; e.g. the band edge)
      solvers:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [lammps, frequency]}
      lammps_subset:
        type: object
        description: time-domain (LAMMPS) runs on part of the grid only, beside the solvers' full grid (optional) - the waves' tiles N and polarizations at these P_hat, gamma_hat and omega_over_omega_c, on the waves' first seed
        properties:
          P_hat:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
          gamma_hat:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, minimum: 0}
          omega_over_omega_c:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
        required: [P_hat, gamma_hat, omega_over_omega_c]
        additionalProperties: false
    required: [N, P_hat, seeds, polarizations, gamma_hat, omega_over_omega_c, tiles, springs, dt, unwrap, solvers]
    additionalProperties: false
  tile_sizes:
    type: object
    description: the tile-size study (optional) - the waves' polarizations, ratios and solvers at one P_hat and gamma_hat, for each tile size N and seed
    properties:
      N:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 10, multipleOf: 2}
      P_hat: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      gamma_hat: {type: number, minimum: 0}
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
    required: [N, P_hat, gamma_hat, seeds]
    additionalProperties: false
  long_channels:
    type: object
    description: the untiled route (optional) - the waves' polarizations, ratios and solvers on channels cut from one packing in a long periodic box as wide as the square tile of N disks, instead of tiled, at these P_hat, gamma_hat and seeds
    properties:
      N:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 10, multipleOf: 2}
      length: {type: number, exclusiveMinimum: 0, description: "length of the long packings (d): at least the longest channel --tiles auto asks for, else the packing is tiled"}
      P_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      gamma_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0}
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
    required: [N, length, P_hat, gamma_hat, seeds]
    additionalProperties: false
  zero_damping:
    type: object
    description: the scattering without damping (optional) - the waves' polarizations, ratios and solvers at these gamma_hat (below the waves' grid, e.g. 0 and 1e-4) on the waves' tiles and, where the untiled route has the packing, on its long packings, at these P_hat and seeds
    properties:
      gamma_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0}
      P_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
    required: [gamma_hat, P_hat, seeds]
    additionalProperties: false
  spectra:
    type: object
    description: spectral line widths (optional) - jns spectrum of the packings with these N and seeds, at its P_hat (default every packings.P_hat)
    properties:
      N:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 10, multipleOf: 2}
      P_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      seeds:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 0}
      gamma_hat:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, minimum: 0}
        description: "contact dampings; 0 (with broadening > 0) measures the scattering width directly"
      polarizations:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [compression, shear, 2]}
        description: "compression (along k), shear (across k) and, in 3D, 2 (the second shear)"
      k_max: {type: number, exclusiveMinimum: 0, description: "largest wavenumber k d"}
      broadening:
        type: number
        minimum: 0
        exclusiveMaximum: 0.5
        description: "epsilon: every mode's line widened by epsilon omega, taken out of the line fit (default 0.03)"
      dashpots:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [full, normal]}
        description: "full (the paper's relative-velocity dashpots) and/or normal (the control)"
    required: [N, seeds, gamma_hat, polarizations, k_max, dashpots]
    additionalProperties: false
  imported_packings:
    type: object
    description: studies on packings from elsewhere (optional) - each file, by URL or local path with its sha256, imported (jns import, its declared N and P_hat checked) and run through the stages named, at those sections' grids, into cubes of their own
    properties:
      name: {type: string, minLength: 1, maxLength: 60, description: "their route's name in the claims table (default: imported packings)"}
      stages:
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [modes, waves, spectra]}
      files:
        type: array
        minItems: 1
        items:
          type: object
          properties:
            label: {type: string, pattern: "^[A-Za-z0-9][A-Za-z0-9_.-]{0,79}$", description: "the file's name in the study's file names"}
            url: {type: string, pattern: "^(https?|file)://[^\\s]+$", description: "downloaded at run time (jns fetch; JNS_IMPORT_DIR: a local folder instead)"}
            path: {type: string, minLength: 1, description: "a local file (relative to the workflow's folder)"}
            sha256: {type: string, pattern: "^[0-9a-fA-F]{64}$"}
            format: {enum: [matlab, lammps, table]}
            N: {type: integer, minimum: 3, description: "disks in the file, rattlers included"}
            P_hat: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "its measured P_hat (rattlers removed) to 1%: the study's index and omega_c"}
            seed: {type: integer, minimum: 0, description: "the source's own seed or replicate number (default: none, -1)"}
            aspect: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, description: "its box's L_x / L_y to 1% (checked); needed for a long box (above 1): its waves run as the untiled route's, on channels cut from it"}
            x_period: {type: number, exclusiveMinimum: 0, maximum: 1.0e+6, description: "its repeat length along x to 1% (checked; default L_x): a file made of copies of one block along x repeats at the block"}
            stages:
              type: array
              minItems: 1
              uniqueItems: true
              items: {enum: [modes, waves, spectra]}
              description: "this file's stages, among the section's (default: the section's)"
          required: [label, sha256, N, P_hat]
          oneOf:
            - {required: [url], not: {required: [path]}}
            - {required: [path], not: {required: [url]}}
          additionalProperties: false
    required: [stages, files]
    additionalProperties: false
required: [packings, modes, waves]
additionalProperties: false
