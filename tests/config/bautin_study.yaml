title: a Bautin normal form below its fold of cycles (bistable)
models:
  bautin:
    states: [u, v]
    parameters: {mu: -0.75, w: 2.0}
    equations:
      u: (mu + 2*(u**2 + v**2) - (u**2 + v**2)**2)*u - w*v
      v: w*u + (mu + 2*(u**2 + v**2) - (u**2 + v**2)**2)*v
scenarios:
  below:
    model: bautin
    continuation_parameter: mu
    range: [-0.9, -0.6]
    equilibrium_seed: [0.0, 0.0]
cases:
  bistable:
    scenario: below
    at: -0.75
    x0: [0.1, 0.0]
    t_end: 40.0
    basins: {states: [u, v], extent: 1.4, n: 15}
run:
  scenarios: [below]
