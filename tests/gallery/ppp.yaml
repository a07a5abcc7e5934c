# AUTO-07p demo ppp (demos/ppp): a three-species food chain with harvesting, p1 continued over
# [0, 0.6] (its c.ppp) at p2 = 0.25, p3 = 0.5, p4 = 3, p5 = 3, p6 = 5.
title: "AUTO-07p demo ppp"
models:
  ppp:
    states: [u1, u2, u3]
    parameters: {p1: 0.0, p2: 0.25, p3: 0.5, p4: 3.0, p5: 3.0, p6: 5.0}
    equations:
      u1: "u1*(1 - u1) - p4*u1*u2"
      u2: "-p2*u2 + p4*u1*u2 - p5*u2*u3 - p1*(1 - exp(-p6*u2))"
      u3: "-p3*u3 + p5*u2*u3"
scenarios:
  ppp:
    model: ppp
    continuation_parameter: p1
    range: [0.0, 0.6]
    equilibrium_seed: [1.0, 0.0, 0.0]
run:
  scenarios: [ppp]
