# AUTO-07p demo tor (demos/tor): Freire et al.'s modified Chua circuit with a torus bifurcation,
# nu = p1 continued over [-0.9, -0.4] (its c.tor) at beta = 0.5, gamma = -0.6, r = 0.6,
# a3 = 0.328578, b3 = 0.933578.
title: "AUTO-07p demo tor"
models:
  tor:
    states: [x, y, z]
    parameters: {rn: -0.9, be: 0.5, ga: -0.6, r: 0.6, a3: 0.328578, b3: 0.933578}
    equations:
      x: "(-(be + rn)*x + be*y - a3*x**3 + b3*(y - x)**3)/r"
      y: "be*x - (be + ga)*y - z - b3*(y - x)**3"
      z: "y"
scenarios:
  tor:
    model: tor
    continuation_parameter: rn
    range: [-0.9, -0.4]
    equilibrium_seed: [0.0, 0.0, 0.0]
run:
  scenarios: [tor]
