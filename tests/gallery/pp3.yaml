# AUTO-07p demo pp3 (demos/pp3): the food chain of ppp with p4 = 4, p5 = 3, p1 continued over [0, 1]
# (its c.pp3) at p2 = 0.25, p3 = 0.5, p6 = 5.
title: "AUTO-07p demo pp3"
models:
  pp3:
    states: [u1, u2, u3]
    parameters: {p1: 0.0, p2: 0.25, p3: 0.5, p4: 4.0, p5: 3.0, p6: 5.0}
    equations:
      u1: "u1*(1 - u1) - p4*u1*u2"
      u2: "-p2*u2 + p4*u1*u2 - p5*u2*u3 - p1*(1 - exp(-p6*u2))"
      u3: "-p3*u3 + p5*u2*u3"
scenarios:
  pp3:
    model: pp3
    continuation_parameter: p1
    range: [0.0, 1.0]
    equilibrium_seed: [1.0, 0.0, 0.0]
run:
  scenarios: [pp3]
