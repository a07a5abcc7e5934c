# AUTO-07p demo fhn (demos/fhn): the FitzHugh-Nagumo equations, a continued over [0, 1] (its c.fhn.1)
# at b = 0.8, c = 3.
title: "AUTO-07p demo fhn"
models:
  fhn:
    states: [x, y]
    parameters: {a: 0.0, b: 0.8, c: 3.0}
    equations:
      x: "c*(x - x**3/3 + y)"
      y: "-(x - a + b*y)/c"
scenarios:
  fhn:
    model: fhn
    continuation_parameter: a
    range: [0.0, 1.0]
    equilibrium_seed: [0.0, 0.0]
run:
  scenarios: [fhn]
