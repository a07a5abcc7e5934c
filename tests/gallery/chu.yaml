# AUTO-07p demo chu (demos/chu): Chua's circuit with a smooth (arctan) nonlinearity, alpha = p1
# continued over [-1, 20] from the origin (its c.chu, A1 = 5 bounding the state) at beta = 14.3,
# k = 10, a0 = -1/7, a1 = 2/7.
title: "AUTO-07p demo chu"
models:
  chu:
    states: [x, y, z]
    parameters: {alpha: -1.0, beta: 14.3, rk: 10.0, a0: -0.14285714285714285, a1: 0.2857142857142857}
    equations:
      x: "alpha*(y - (a1*x + 0.5*(a0 - a1)*(2*(x + 1)*atan(rk*(x + 1))/pi - 2*(x - 1)*atan(rk*(x - 1))/pi)))"
      y: "x - y + z"
      z: "-beta*y"
scenarios:
  chu:
    model: chu
    continuation_parameter: alpha
    range: [-1.0, 20.0]
    equilibrium_seed: [0.0, 0.0, 0.0]
run:
  scenarios: [chu]
