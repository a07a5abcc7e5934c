# AUTO-07p demo phs (demos/phs): u1' = -p u1 - u2, u2' = u1 (1 - u1), p over [-1, 1] (its c.phs.1).
# At p = 0 the system is conservative (H = u1^2/2 - u1^3/3 + u2^2/2): the Hopf point's family is
# vertical, and ends at the homoclinic orbit of the saddle (1, 0) as its period grows without bound.
title: "AUTO-07p demo phs"
models:
  phs:
    states: [u1, u2]
    parameters: {p: -1.0}
    equations:
      u1: "-p*u1 - u2"
      u2: "u1*(1 - u1)"
scenarios:
  phs:
    model: phs
    continuation_parameter: p
    range: [-1.0, 1.0]
    equilibrium_seed: [0.0, 0.0]
run:
  scenarios: [phs]
