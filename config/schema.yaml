$schema: "https://json-schema.org/draft/2020-12/schema"
description: jns study configuration (validated by the Snakefile with snakemake.utils.validate)
type: object
properties:
  packings:
    type: object
    description: the packings to generate, one per (N, P_hat, seed)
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
    required: [N, P_hat, seeds]
    additionalProperties: false
required: [packings]
additionalProperties: false
