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
      required: [id, section, source, quantity, kind, stage]
      properties:
        id: {type: string, pattern: "^[A-Za-z0-9_.]+$"}
        section: {enum: [2, 3, 4], description: "section of the paper the claim is made in"}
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
        remark: {type: string, description: "what the paper's text says beside the claim: a typo and the reading taken, an undefined symbol"}
        measure:
          enum: [hopf_point, hopf_condition, hopf_pair_invertible, hopf_point_decreasing,
                 equilibrium_unchanged, eigenvalue, transversality, psi, criticality, nf_h_cubic,
                 nf_h_friction, transformation_entry, nf_omega, nf_coefficient, nf_kn_threshold, nf_amplitude_trend,
                 case_outcome, amplitude_order, diverges_from_all, nf_amplitude_trend_vs_simulation,
                 hopf_point_below_original]
        at:
          type: object
          additionalProperties: false
          properties:
            system: {enum: [original, controlled]}
            Kc: {type: number}
            Kn: {type: number}
            R: {type: number, exclusiveMinimum: 0}
            Kc_values: {type: array, items: {type: number}, minItems: 2}
            condition: {enum: [p_positive, delta_positive, delta_zero, transversal]}
            which: {enum: [pair_re, pair_im, other_1, other_2, other_3]}
            part: {enum: [re, im]}
            row: {type: integer, minimum: 1}
            column: {type: integer, minimum: 1}
            state: {enum: [I_q, alpha, omega1, omega2]}
            coefficient: {enum: [a, b]}
            term: {enum: [Kn, constant]}
            Kn_values: {type: array, items: {type: number}, minItems: 2}
            case: {type: string}
            smaller: {type: string}
            larger: {type: string}
            scales: {type: array, items: {type: number}, minItems: 1}
            tolerance: {type: number, exclusiveMinimum: 0}
      allOf:
        - if: {properties: {stage: {enum: [stability, nonlinear, simulation]}}}
          then: {required: [measure, at]}
        - if: {properties: {kind: {const: equation}}}
          then: {required: [audit]}
        - if: {properties: {kind: {const: number}}}
          then: {required: [paper_value], properties: {paper_value: {type: number}}}
        - if: {properties: {kind: {const: category}}}
          then: {required: [paper_value], properties: {paper_value: {type: string}}}
        - if: {properties: {kind: {const: boolean}}}
          then: {required: [paper_value], properties: {paper_value: {type: boolean}}}
