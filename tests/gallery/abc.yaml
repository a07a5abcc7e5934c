# AUTO-07p demo abc (demos/abc): the A -> B -> C reaction in a CSTR, D = p1 continued over [0, 0.4]
# (its c.abc.1) at alpha = 1, beta = 1.55, B = 8, s = 0.04.
title: "AUTO-07p demo abc"
models:
  abc:
    states: [x1, x2, x3]
    parameters: {d: 0.0, alpha: 1.0, beta: 1.55, b: 8.0, s: 0.04}
    equations:
      x1: "-x1 + d*(1 - x1)*exp(x3)"
      x2: "-x2 + d*exp(x3)*(1 - x1 - s*x2)"
      x3: "-x3 - beta*x3 + d*b*exp(x3)*(1 - x1 + alpha*s*x2)"
scenarios:
  abc:
    model: abc
    continuation_parameter: d
    range: [0.0, 0.4]
    equilibrium_seed: [0.0, 0.0, 0.0]
run:
  scenarios: [abc]
