# AUTO-07p demo pp2 (demos/pp2): a predator-prey model with harvesting, the quota p1 continued over
# [0, 1] (its c.pp2) at p2 = 3, p3 = 5, p4 = 3.
title: "AUTO-07p demo pp2"
models:
  pp2:
    states: [fish, sharks]
    parameters: {quota: 0.0, p2: 3.0, p3: 5.0, p4: 3.0}
    equations:
      fish: "p2*fish*(1 - fish) - fish*sharks - quota*(1 - exp(-p3*fish))"
      sharks: "-sharks + p4*fish*sharks"
scenarios:
  pp2:
    model: pp2
    continuation_parameter: quota
    range: [0.0, 1.0]
    equilibrium_seed: [0.0, 0.0]
run:
  scenarios: [pp2]
