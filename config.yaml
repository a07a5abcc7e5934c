# cutterdyn configuration. Validated against workflow/schemas/config.schema.yaml
# before any rule runs. Parameter names are the paper's.
title: "Audit of Sheng et al., Hopf bifurcation and nonlinear feedback control of a PMSM semidirect-drive coal-cutter transmission"

run:
  # Every stage runs for each of these scenarios and model variants.
  scenarios: [stated]
  variants: [derived, printed]
  # The claims table judges the first scenario's results unless claims_scenario
  # (one of the scenarios above) says otherwise.

scenarios:
  stated:
    title: "Paper-stated parameters; unstated ones by documented choice"
    description: >
      L, H, K, J1, J2 and psi_f exactly as stated in section 3. The paper never gives
      the shaft damping C, the friction coefficients kappa, gamma, chi, the load T_L or
      the voltages; each is set below by an explicit choice, shown in the report.
    parameters:
      R: 0.09        # the paper's Hopf point R0; the stability stage sweeps R
      L: 2.3e-3
      H: 6.2e-5
      K: 4.0e+5
      J1: 100.0
      J2: 100.0
      psi_f: 3.8
      C: 178.885     # = 2 * 0.02 * sqrt(K * J1*J2/(J1+J2))
      kappa: 0.0
      gamma: 0.0
      chi: 10.0
      T_L: 0.0
      u_d: 0.0
      u_q: 0.0
      Kc: 0.0
      Kn: 0.0
    provenance:
      R: {origin: paper, note: "R0 = 0.09 ohm, section 3; swept by the stability stage"}
      L: {origin: paper, note: "section 3"}
      H: {origin: paper, note: "section 3"}
      K: {origin: paper, note: "section 3"}
      J1: {origin: paper, note: "section 3"}
      J2: {origin: paper, note: "section 3"}
      psi_f: {origin: paper, note: "section 3"}
      C: {origin: choice, note: "not stated; 2 % modal damping of the shaft mode, C = 2*zeta*sqrt(K*J1*J2/(J1+J2)), zeta = 0.02"}
      kappa: {origin: choice, note: "not stated; 0 so that kappa + T_L = 0 and x = 0 is an equilibrium, as the Jacobian (18) assumes"}
      gamma: {origin: choice, note: "not stated; 0, no velocity-proportional friction (the calibration infers it)"}
      chi: {origin: choice, note: "not stated; a modest quadratic friction so that the nonlinear stages have a friction nonlinearity (swept later)"}
      T_L: {origin: choice, note: "not stated; 0 with kappa = 0, so that the origin is the equilibrium analysed by the paper"}
      u_d: {origin: choice, note: "not stated; 0, the operating point of the paper's Jacobian (18) at the origin"}
      u_q: {origin: choice, note: "not stated; 0 (replaced by the feedback of eq (26) in the controlled system)"}
      Kc: {origin: paper, note: "0 for the original system; the paper uses 0, 0.5, 1, 1.5"}
      Kn: {origin: paper, note: "0 for the original system; the paper uses 0.5 and 10"}

stability:
  R_range: [0.01, 0.2]
  Kc: [0.0, 0.5, 1.0, 1.5]
