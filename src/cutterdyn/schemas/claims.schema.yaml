$schema: "https://json-schema.org/draft/2020-12/schema"
title: cutterdyn claims data
type: object
additionalProperties: false
required: [claims]
properties:
  claims:
    type: array
    items:
      type: object
      additionalProperties: false
      required: [id, source, quantity, kind, stage]
      properties:
        id: {type: string, pattern: "^[A-Za-z0-9_.]+$"}
        source: {type: string}
        quantity: {type: string}
        kind: {enum: [equation, number, category, boolean]}
        stage: {enum: [derivation, stability, nonlinear, simulation, continuation]}
        paper_value: {type: [number, string, boolean]}
        tolerance:
          type: object
          additionalProperties: false
          minProperties: 1
          maxProperties: 1
          properties:
            abs: {type: number, exclusiveMinimum: 0}
            rel: {type: number, exclusiveMinimum: 0}
        accept: {type: array, items: {type: string}, minItems: 1}
        audit: {type: string}
      allOf:
        - if: {properties: {kind: {const: equation}}}
          then: {required: [audit]}
        - if: {properties: {kind: {const: number}}}
          then: {required: [paper_value], properties: {paper_value: {type: number}}}
        - if: {properties: {kind: {const: category}}}
          then: {required: [paper_value], properties: {paper_value: {type: string}}}
        - if: {properties: {kind: {const: boolean}}}
          then: {required: [paper_value], properties: {paper_value: {type: boolean}}}
