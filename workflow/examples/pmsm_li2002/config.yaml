# A study of another paper of this kind, by its model's equations alone: the dimensionless PMSM of
# Z. Li, J. B. Park, Y. H. Joo, B. Zhang and G. Chen, "Bifurcations and chaos in a permanent-magnet
# synchronous motor", IEEE Trans. Circuits Syst. I 49(3), 2002, with u_d = u_q = T_L = 0 and
# sigma = 5.46. Its claims: the origin has a branch point at gamma = 1; the nontrivial equilibria
# omega = +-sqrt(gamma - 1) lose stability in a Hopf bifurcation at gamma_H = sigma (sigma + 4) /
# (sigma - 2) = 14.9282, which is subcritical.
#
# The whole study, its claims judged and its report:
#
#   snakemake --cores 2 --configfile workflow/examples/pmsm_li2002/config.yaml
#
# or one analysis at a time:
#
#   cutterdyn hopf --config workflow/examples/pmsm_li2002/config.yaml --scenario origin --over-range 0.5 3
#   cutterdyn lyapunov --config workflow/examples/pmsm_li2002/config.yaml --scenario nontrivial --over-range 2 20
#
# The nontrivial scenario's range starts at gamma = 8: the unstable cycles born at the subcritical
# Hopf point grow as gamma falls, toward a homoclinic orbit that AUTO-07p locates at gamma = 7.2695;
# the shooting continuation cannot follow them that far yet (its multipliers pass 1e8 there).
title: "Li et al. (2002): bifurcations of a PMSM"
models:
  pmsm_li2002:
    title: dimensionless PMSM (Li et al. 2002, eq 3)
    states: [i_d, i_q, omega]
    measured_state: omega
    parameters: {sigma: 5.46, gamma: 20.0, u_d: 0.0, u_q: 0.0, T_L: 0.0}
    equations:
      i_d: "-i_d + omega*i_q + u_d"
      i_q: "-i_q - omega*i_d + gamma*omega + u_q"
      omega: "sigma*(i_q - omega) - T_L"
scenarios:
  origin:
    title: the origin, continued in gamma
    model: pmsm_li2002
    continuation_parameter: gamma
    range: [0.5, 3.0]
    equilibrium_seed: [0.0, 0.0, 0.0]
  nontrivial:
    title: the nontrivial equilibrium omega = +sqrt(gamma - 1), continued in gamma
    model: pmsm_li2002
    continuation_parameter: gamma
    range: [8.0, 20.0]
    parameters: {gamma: 8.0}
    equilibrium_seed: [7.0, 2.6458, 2.6458]
claims:
  - id: li2002.origin_branch_point
    text: "The origin has a branch point at gamma = 1 (a real eigenvalue crosses zero)."
    source: "Li et al. 2002, sec. III"
    scenario: origin
    measure: crossing
    kind: static
    value: 1.0
    tolerance: 1.0e-6
  - id: li2002.hopf_point
    text: "The nontrivial equilibria lose stability in a Hopf bifurcation at gamma_H = sigma (sigma + 4) / (sigma - 2) = 14.9282."
    source: "Li et al. 2002, sec. III"
    scenario: nontrivial
    measure: crossing
    kind: hopf
    value: 14.9282
    tolerance: 1.0e-4
  - id: li2002.hopf_subcritical
    text: "That Hopf bifurcation is subcritical."
    source: "Li et al. 2002, sec. III"
    scenario: nontrivial
    measure: criticality
    value: subcritical
    at: 14.9282
  - id: li2002.chaos_gamma20
    text: "At gamma = 20 the motion is chaotic."
    source: "Li et al. 2002, sec. IV"
    scenario: nontrivial
    measure: outcome
    case: attractor_gamma20
    value: chaotic
cases:
  attractor_gamma20:
    title: the motion at gamma = 20
    caption: "From a unit deviation of the nontrivial equilibrium: the strange attractor of Li et al.'s sec. IV."
    scenario: nontrivial
    at: 20.0
    x0: [1.0, 1.0, 1.0]
    t_end: 200.0
    phase: [i_q, omega]
# How robust the verdicts are to sigma, which the paper gives to three digits: sigma is sampled
# over its rounding interval and every sample analysed as the scenario is (its Hopf point and l1).
uncertainty:
  n: 64
  chunks: 1
  seed: 1
  scenarios:
    nontrivial:
      parameters:
        sigma: {uniform: [5.455, 5.465]}
run:
  scenarios: [origin, nontrivial]
