# AUTO-07p demo ab (demos/ab): the adiabatic tubular reactor, D = p1 continued at B = p2 = 14
# (the first of the demo's UZ points) and beta = p3 = 3, over [0, 0.25] as its c.ab.2.
title: "AUTO-07p demo ab"
models:
  ab:
    states: [u1, u2]
    parameters: {p1: 0.0, p2: 14.0, p3: 3.0}
    equations:
      u1: "-u1 + p1*(1 - u1)*exp(u2)"
      u2: "-u2 + p1*p2*(1 - u1)*exp(u2) - p3*u2"
scenarios:
  ab:
    model: ab
    continuation_parameter: p1
    range: [0.0, 0.25]
    equilibrium_seed: [0.0, 0.0]
run:
  scenarios: [ab]
