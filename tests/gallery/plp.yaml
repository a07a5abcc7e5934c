# AUTO-07p demo plp (demos/plp): a model of a substrate-inhibited enzyme reaction, rho = p4 continued
# over [2.021628, 6] (its c.plp.ss) at s0 = 110, a0 = 500, alpha = 0.2, kappa = 0.1.
title: "AUTO-07p demo plp"
models:
  plp:
    states: [s, a]
    parameters: {rh: 2.021628, s0: 110.0, a0: 500.0, al: 0.2, rk: 0.1}
    equations:
      s: "(s0 - s) - rh*s*a/(1 + s + rk*s**2)"
      a: "al*(a0 - a) - rh*s*a/(1 + s + rk*s**2)"
scenarios:
  plp:
    model: plp
    continuation_parameter: rh
    range: [2.021628, 6.0]
    equilibrium_seed: [45.55974, 177.7987]
run:
  scenarios: [plp]
