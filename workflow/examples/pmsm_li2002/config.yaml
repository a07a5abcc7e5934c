# A study of another paper of this kind, by its model's equations alone: the dimensionless PMSM of
# Z. Li, J. B. Park, Y. H. Joo, B. Zhang and G. Chen, "Bifurcations and chaos in a permanent-magnet
# synchronous motor", IEEE Trans. Circuits Syst. I 49(3), 2002, with u_d = u_q = T_L = 0 and
# sigma = 5.46. Its claims: the origin has a branch point at gamma = 1; the nontrivial equilibria
# omega = +-sqrt(gamma - 1) lose stability in a Hopf bifurcation at gamma_H = sigma (sigma + 4) /
# (sigma - 2) = 14.9282, which is subcritical.
#
#   cutterdyn hopf --config workflow/examples/pmsm_li2002/config.yaml --scenario origin --over-range 0.5 3
#   cutterdyn lyapunov --config workflow/examples/pmsm_li2002/config.yaml --scenario nontrivial --over-range 2 20
#
# The workflow does not run a configured model's scenarios yet: this config is for the CLI.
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
    equilibrium_seed: [0.0, 0.0, 0.0]
  nontrivial:
    title: the nontrivial equilibrium omega = +sqrt(gamma - 1), continued in gamma
    model: pmsm_li2002
    continuation_parameter: gamma
    parameters: {gamma: 2.0}
    equilibrium_seed: [1.0, 1.0, 1.0]
run:
  scenarios: [origin, nontrivial]
  variants: [derived]
  claims_scenario: nontrivial
