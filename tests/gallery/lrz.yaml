# AUTO-07p demo lrz (demos/lrz): the Lorenz equations, rho continued over [0, 30] from the origin
# (its c.lrz) at beta = 8/3, sigma = 10.
title: "AUTO-07p demo lrz"
models:
  lrz:
    states: [x, y, z]
    parameters: {rho: 0.0, beta: 2.6666666666666665, sigma: 10.0}
    equations:
      x: "sigma*(y - x)"
      y: "rho*x - y - x*z"
      z: "x*y - beta*z"
scenarios:
  lrz:
    model: lrz
    continuation_parameter: rho
    range: [0.0, 30.0]
    equilibrium_seed: [0.0, 0.0, 0.0]
run:
  scenarios: [lrz]
