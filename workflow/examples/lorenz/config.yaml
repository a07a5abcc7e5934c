# The Lorenz system (Lorenz 1963; Sparrow 1982), a textbook model analysed as a study:
#   snakemake --cores 2 --configfile workflow/examples/lorenz/config.yaml
# Its claims are closed forms and classic numbers, each judged by the model: the origin's
# pitchfork at r = 1, C+'s subcritical Hopf point at r_H = sigma (sigma + b + 3)/(sigma - b - 1)
# = 470/19 = 24.7368 for sigma = 10, b = 8/3, and chaos at r = 28.
title: "The Lorenz system (1963): pitchfork, subcritical Hopf, chaos"
models:
  lorenz:
    title: Lorenz (1963), sigma = 10, b = 8/3
    states: [x, y, z]
    measured_state: x
    parameters: {r: 2.0, sigma: 10.0, b: 2.6666666666666665}
    equations:
      x: sigma*(y - x)
      y: r*x - y - x*z
      z: x*y - b*z
scenarios:
  origin:
    title: the origin, continued in r
    model: lorenz
    continuation_parameter: r
    range: [0.5, 2.0]
    equilibrium_seed: [0.0, 0.0, 0.0]
  cplus:
    title: "C+ = (sqrt(b (r - 1)), sqrt(b (r - 1)), r - 1), continued in r"
    model: lorenz
    continuation_parameter: r
    range: [2.0, 30.0]
    equilibrium_seed: [1.633, 1.633, 1.0]
    # Where the Hopf claim's four digits hold as sigma varies: r_H(sigma) leaves the range
    # [2, 30] below sigma = 6 and is within 1e-4 of 24.7368 only near sigma = 10.
    sweep: {parameter: sigma, range: [5.0, 15.0], n: 21}
    # sigma inferred from the reported Hopf point alone, as if the paper had not stated it.
    calibration: {free: {sigma: [5.0, 15.0]}, targets: [lorenz.hopf], starts: 3}
claims:
  - id: lorenz.pitchfork
    text: "The origin loses stability at r = 1 (a real eigenvalue crosses zero)."
    source: "Sparrow 1982, sec. 1.2"
    scenario: origin
    measure: crossing
    kind: static
    value: 1.0
    tolerance: 1.0e-9
  - id: lorenz.hopf
    text: "C+ loses stability in a Hopf bifurcation at r_H = sigma (sigma + b + 3)/(sigma - b - 1) = 24.7368."
    source: "Sparrow 1982, sec. 1.2"
    scenario: cplus
    measure: crossing
    kind: hopf
    value: 24.7368
    tolerance: 1.0e-4
  - id: lorenz.subcritical
    text: "That Hopf bifurcation is subcritical."
    source: "Sparrow 1982, sec. 1.2"
    scenario: cplus
    measure: criticality
    value: subcritical
  - id: lorenz.chaos28
    text: "At r = 28 the motion is chaotic."
    source: "Lorenz 1963"
    scenario: cplus
    measure: outcome
    case: attractor_r28
    value: chaotic
cases:
  attractor_r28:
    title: the motion at r = 28
    caption: "From a unit deviation of C+: the Lorenz attractor."
    scenario: cplus
    at: 28.0
    x0: 1.0
    t_end: 200.0
    phase: [x, z]
  two_sinks_r20:
    title: the motion at r = 20
    caption: "From a deviation of C+ at r = 20, where C+ and C- both attract after a chaotic transient."
    scenario: cplus
    at: 20.0
    x0: [2.0, 2.0, 0.0]
    t_end: 100.0
    phase: [x, z]
run:
  scenarios: [origin, cplus]
