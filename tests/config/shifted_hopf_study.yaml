title: a Hopf normal form with a shifted onset
models:
  shifted:
    states: [u, v]
    parameters: {mu: 0.5, s: 1.0, w: 2.0}
    equations:
      u: (mu - s)*u - w*v - u*(u**2 + v**2)
      v: w*u + (mu - s)*v - v*(u**2 + v**2)
scenarios:
  onset:
    model: shifted
    continuation_parameter: mu
    range: [0.5, 1.5]
    equilibrium_seed: [0.0, 0.0]
    sweep: {parameter: s, range: [0.8, 1.2], n: 9}
run:
  scenarios: [onset]
claims:
  - {id: onset.hopf, text: "Hopf point at mu = 1", scenario: onset, measure: crossing, kind: hopf, value: 1.0, tolerance: 0.05}
  - {id: onset.super, text: "supercritical", scenario: onset, measure: criticality, value: supercritical}
uncertainty:
  n: 32
  chunks: 1
  seed: 3
  scenarios:
    onset:
      parameters:
        s: {uniform: [0.9, 1.1]}
        w: {uniform: [1.0, 3.0]}
