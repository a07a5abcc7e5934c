# The paper's claims: the only place where the paper's reported numbers live.
# Each claim is judged against a value computed by one pipeline stage.
#
# kind:
#   equation  printed equation(s) judged by the derivation audit; reproduced when every
#             audit row whose label starts with `audit` agrees
#   number    |computed - paper_value| <= tolerance (abs), or <= rel * |paper_value|
#   category  computed outcome is paper_value, or one of `accept`
#   boolean   computed truth value equals paper_value
# Default tolerance for a number: half a unit in its last printed digit, i.e. the
# computed value rounds to the printed one.
#
# stage: derivation | stability | nonlinear | simulation | continuation
# measure, at: what the stage computes for the claim, and where (system, gains, R,
#   which eigenvalue, which entry of T); the conditions are the paper's, the value the
#   model's. The a and b coefficients are evaluated at the scenario's chi.

claims:
  # --- Section 2: the model -------------------------------------------------------
  - {id: eq09, section: 2, source: "eq (9)", kind: equation, audit: "(9)", stage: derivation,
     quantity: "phase-a voltage equation follows from the Lagrange–Maxwell equations (7)"}
  - {id: eq10, section: 2, source: "eq (10)", kind: equation, audit: "(10)", stage: derivation,
     quantity: "phase-b voltage equation follows from the Lagrange–Maxwell equations (7)",
     remark: "Eq (10) writes M, which the paper never defines; the mutual inductance H of eqs (9) and (11) is meant. The audit compares the equation as printed, so M stays a difference."}
  - {id: eq11, section: 2, source: "eq (11)", kind: equation, audit: "(11)", stage: derivation,
     quantity: "phase-c voltage equation follows from the Lagrange–Maxwell equations (7)"}
  - {id: eq12, section: 2, source: "eq (12)", kind: equation, audit: "(12)", stage: derivation,
     quantity: "rotor motion equation follows from the Lagrange–Maxwell equations (7)"}
  - {id: eq13, section: 2, source: "eq (13)", kind: equation, audit: "(13)", stage: derivation,
     quantity: "driven-side motion equation follows from the Lagrange–Maxwell equations (7)"}
  - {id: eq15, section: 2, source: "eq (15)", kind: equation, audit: "(15)", stage: derivation,
     quantity: "three-phase system (15) follows from the Lagrange–Maxwell equations (7)"}
  - {id: eq17, section: 2, source: "eq (17)", kind: equation, audit: "(17)", stage: derivation,
     quantity: "dq model (17) follows from (15) under the transform (16)"}
  - {id: eq18, section: 3, source: "eq (18)", kind: equation, audit: "(18)", stage: derivation,
     quantity: "Jacobian (18) is the linearization of the printed (17) at the origin"}
  - {id: eq20, section: 3, source: "eq (20)", kind: equation, audit: "(20)", stage: derivation,
     quantity: "coefficients (20) are the characteristic polynomial of the printed (18)"}
  - {id: eq27, section: 4, source: "eq (27)", kind: equation, audit: "(27)", stage: derivation,
     quantity: "controlled model (27) follows from the dq model with I_d = 0 and u_q of (26)"}
  - {id: eq28, section: 4, source: "eq (28)", kind: equation, audit: "(28)", stage: derivation,
     quantity: "Jacobian (28) is the linearization of the printed (27) at the origin"}
  - {id: eq30, section: 4, source: "eq (30)", kind: equation, audit: "(30)", stage: derivation,
     quantity: "coefficients (30) are the characteristic polynomial of the printed (28)"}

  # --- Section 3: Hopf bifurcation of the original system ---------------------------
  - {id: R0, section: 3, source: "sec. 3, after eq (25)", kind: number, paper_value: 0.09, measure: hopf_point, at: {system: original}, stage: stability,
     quantity: "Hopf point R0 of the original system [ohm]"}
  - {id: hopf22_p_positive, section: 3, source: "eq (22)", kind: boolean, paper_value: true, 
     measure: hopf_condition, at: {system: original, condition: p_positive}, stage: stability,
     quantity: "p_i(R0) > 0, i = 1..5"}
  - {id: hopf22_delta_positive, section: 3, source: "eq (22)", kind: boolean, paper_value: true, 
     measure: hopf_condition, at: {system: original, condition: delta_positive}, stage: stability,
     quantity: "Hurwitz determinants Delta_1..Delta_3 (R0) > 0"}
  - {id: hopf22_delta4_zero, section: 3, source: "eq (22)", kind: boolean, paper_value: true, 
     measure: hopf_condition, at: {system: original, condition: delta_zero}, stage: stability,
     quantity: "Delta_4(R0) = 0 at a pair of purely imaginary eigenvalues"}
  - {id: hopf22_transversal, section: 3, source: "eq (22)", kind: boolean, paper_value: true, 
     measure: hopf_condition, at: {system: original, condition: transversal}, stage: stability,
     quantity: "dDelta_4/dR at R0 is nonzero"}
  - {id: psi_precondition, section: 3, source: "eqs (23)-(24)", kind: boolean, paper_value: true,
     measure: hopf_pair_invertible, at: {system: original}, stage: stability,
     quantity: "at R0 the Jacobian has a simple pure imaginary pair and is invertible (A^-1(0) in eq (24))"}
  - {id: psi_R0, section: 3, source: "sec. 3, eq (24)", kind: number, paper_value: -0.8962, measure: psi, at: {system: original},
     stage: nonlinear,
     quantity: "Psi of eq (24) at R0"}
  - {id: criticality_R0, section: 3, source: "sec. 3, after eq (25)", kind: category, paper_value: subcritical,
     measure: criticality, at: {system: original},
     stage: nonlinear, quantity: "type of the Hopf bifurcation at R0 (Psi < 0)"}
  - {id: fig3, section: 3, source: "Fig. 3", kind: category, paper_value: decays, measure: case_outcome, at: {case: fig3},
     stage: simulation,
     quantity: "original system, R = 0.1, x0 = 0.1: motion is stable"}
  - {id: fig4, section: 3, source: "Fig. 4", kind: category, paper_value: decays, measure: case_outcome, at: {case: fig4},
     stage: simulation,
     quantity: "original system, R = 0.094, x0 = 0.1: motion is stable"}
  - {id: fig5, section: 3, source: "Fig. 5", kind: category, paper_value: limit_cycle, accept: [limit_cycle, diverges],
     measure: case_outcome, at: {case: fig5}, stage: simulation, quantity: "original system, R = 0.094, x0 = 0.7: unstable, large-amplitude oscillation"}
  - {id: fig6, section: 3, source: "Fig. 6", kind: category, paper_value: diverges, measure: case_outcome, at: {case: fig6},
     stage: simulation,
     quantity: "original system, R = 0.085, x0 = 0.1: diverges"}
  - {id: below_R0_diverges, section: 3, source: "sec. 3, after Fig. 5", kind: boolean, paper_value: true, measure: diverges_from_all, at: {case: fig6, scales: [0.1, 1.0, 7.0, 20.0]},
     stage: simulation,
     quantity: "for R < R0 the motion diverges from any initial condition"}

  # --- Section 4: controlled system -------------------------------------------------
  - {id: equilibrium_unchanged, section: 4, source: "sec. 4, after eq (27)", kind: boolean, paper_value: true,
     
     measure: equilibrium_unchanged, at: {Kc: 1.5}, stage: stability, quantity: "the equilibrium is unchanged by the controller (26)"}
  - {id: R0_Kc0.5, section: 4, source: "sec. 4, after eq (32)", kind: number, paper_value: 0.079, 
     measure: hopf_point, at: {system: controlled, Kc: 0.5}, stage: stability,
     quantity: "Hopf point R0* for Kc = 0.5 [ohm]"}
  - {id: R0_Kc1, section: 4, source: "sec. 4, after eq (32)", kind: number, paper_value: 0.0679, 
     measure: hopf_point, at: {system: controlled, Kc: 1.0}, stage: stability,
     quantity: "Hopf point R0* for Kc = 1 [ohm]"}
  - {id: R0_Kc1.5, section: 4, source: "sec. 4, after eq (32)", kind: number, paper_value: 0.0565, 
     measure: hopf_point, at: {system: controlled, Kc: 1.5}, stage: stability,
     quantity: "Hopf point R0* for Kc = 1.5 [ohm]"}
  - {id: stable_interval_grows, section: 4, source: "sec. 4, after eq (32)", kind: boolean, paper_value: true,
     
     measure: hopf_point_decreasing, at: {system: controlled, Kc_values: [0.5, 1.0, 1.5]}, stage: stability, quantity: "R0*(Kc) decreases as Kc grows (larger stable interval)"}
  - {id: stable_area_larger, section: 4, source: "sec. 4, after eq (32)", kind: boolean, paper_value: true,
     measure: hopf_point_below_original, at: {system: controlled, Kc_values: [0.5, 1.0, 1.5]}, stage: stability,
     quantity: "the controlled system's stable interval is larger than the original's: every R0*(Kc) lies below the original system's R0"}
  - {id: hopf32_p_positive, section: 4, source: "eq (32)", kind: boolean, paper_value: true, 
     measure: hopf_condition, at: {system: controlled, Kc: 1.5, condition: p_positive}, stage: stability,
     quantity: "p'_i(R0*) > 0, i = 1..4, at Kc = 1.5"}
  - {id: hopf32_delta_positive, section: 4, source: "eq (32)", kind: boolean, paper_value: true, 
     measure: hopf_condition, at: {system: controlled, Kc: 1.5, condition: delta_positive}, stage: stability,
     quantity: "Delta'_1, Delta'_2 (R0*) > 0 at Kc = 1.5"}
  - {id: hopf32_delta_zero, section: 4, source: "eq (32)", kind: boolean, paper_value: true, 
     measure: hopf_condition, at: {system: controlled, Kc: 1.5, condition: delta_zero}, stage: stability,
     quantity: "the critical Hurwitz determinant Delta'_3 (printed Delta'_4) vanishes at R0*, Kc = 1.5"}
  - {id: hopf32_transversal, section: 4, source: "eq (32)", kind: boolean, paper_value: true, 
     measure: hopf_condition, at: {system: controlled, Kc: 1.5, condition: transversal}, stage: stability,
     quantity: "the derivative of the critical Hurwitz determinant at R0* is nonzero, Kc = 1.5"}
  - {id: eig_Kc1.5_re12, section: 4, source: "sec. 4, before eq (33)", kind: number, paper_value: 0.0, tolerance: {abs: 5.0e-5},
     measure: eigenvalue, at: {system: controlled, Kc: 1.5, R: 0.0565, which: pair_re},
     stage: stability, quantity: "Re lambda_1,2 at R0* = 0.0565, Kc = 1.5"}
  - {id: eig_Kc1.5_omega0, section: 4, source: "sec. 4, before eq (33)", kind: number, paper_value: 6.1268,
     measure: eigenvalue, at: {system: controlled, Kc: 1.5, R: 0.0565, which: pair_im}, stage: stability,
     quantity: "Im lambda_1 = omega0 at R0* = 0.0565, Kc = 1.5 [rad/s]"}
  - {id: eig_Kc1.5_lambda3, section: 4, source: "sec. 4, before eq (33)", kind: number, paper_value: -26.4589,
     measure: eigenvalue, at: {system: controlled, Kc: 1.5, R: 0.0565, which: other_1}, stage: stability,
     quantity: "lambda_3 at R0* = 0.0565, Kc = 1.5 [1/s]"}
  - {id: eig_Kc1.5_lambda4, section: 4, source: "sec. 4, before eq (33)", kind: number, paper_value: -0.0056,
     measure: eigenvalue, at: {system: controlled, Kc: 1.5, R: 0.0565, which: other_2}, stage: stability,
     quantity: "lambda_4 at R0* = 0.0565, Kc = 1.5 [1/s]"}
  - {id: criticality_Kc1.5_Kn0, section: 4, source: "sec. 4, before eq (33)", kind: category, paper_value: subcritical,
     measure: criticality, at: {system: controlled, Kc: 1.5, Kn: 0.0},
     stage: nonlinear, quantity: "type of the Hopf bifurcation at R0*, Kc = 1.5, Kn = 0"}
  - {id: eq35_h1_cubic, section: 4, source: "eq (35)", kind: number, paper_value: 0.0151, measure: nf_h_cubic, at: {Kc: 1.5, row: 1},
     stage: nonlinear,
     quantity: "h_1: coefficient of k_n (cubic form)^3"}
  - {id: eq35_h2_cubic, section: 4, source: "eq (35)", kind: number, paper_value: 0.0183, measure: nf_h_cubic, at: {Kc: 1.5, row: 2},
     stage: nonlinear,
     quantity: "h_2: coefficient of k_n (cubic form)^3"}
  - {id: eq35_h3_cubic, section: 4, source: "eq (35)", kind: number, paper_value: 0.9587, measure: nf_h_cubic, at: {Kc: 1.5, row: 3},
     stage: nonlinear,
     quantity: "h_3: coefficient of k_n (cubic form)^3"}
  - {id: eq35_h4_cubic, section: 4, source: "eq (35)", kind: number, paper_value: 0.0262, measure: nf_h_cubic, at: {Kc: 1.5, row: 4},
     stage: nonlinear,
     quantity: "h_4: coefficient of k_n (cubic form)^3"}
  - {id: eq35_h1_friction, section: 4, source: "eq (35)", kind: number, paper_value: 26.8519, measure: nf_h_friction, at: {Kc: 1.5, row: 1},
     stage: nonlinear,
     quantity: "h_1: coefficient of (kappa + T_L + chi (quadratic form)^2)"}
  - {id: eq35_h2_friction, section: 4, source: "eq (35)", kind: number, paper_value: 6.6261, measure: nf_h_friction, at: {Kc: 1.5, row: 2},
     stage: nonlinear,
     quantity: "h_2: coefficient of (kappa + T_L + chi (quadratic form)^2)"}
  - {id: eq35_h3_friction, section: 4, source: "eq (35)", kind: number, paper_value: 1.15396, measure: nf_h_friction, at: {Kc: 1.5, row: 3},
     stage: nonlinear,
     quantity: "h_3: coefficient of (kappa + T_L + chi (quadratic form)^2)"}
  - {id: eq35_h4_friction, section: 4, source: "eq (35)", kind: number, paper_value: -28.3907, measure: nf_h_friction, at: {Kc: 1.5, row: 4},
     stage: nonlinear,
     quantity: "h_4: coefficient of (kappa + T_L + chi (quadratic form)^2)"}
  - {id: eq35_cubic_y1, section: 4, source: "eq (35)", kind: number, paper_value: -0.0179, measure: transformation_entry, at: {system: controlled, Kc: 1.5, R: 0.0565, state: omega1, column: 1},
     stage: stability,
     quantity: "cubic form (x4 = omega1 row of T): y1 coefficient"}
  - {id: eq35_cubic_y2, section: 4, source: "eq (35)", kind: number, paper_value: -0.0043, measure: transformation_entry, at: {system: controlled, Kc: 1.5, R: 0.0565, state: omega1, column: 2},
     stage: stability,
     quantity: "cubic form (x4 = omega1 row of T): y2 coefficient"}
  - {id: eq35_cubic_y3, section: 4, source: "eq (35)", kind: number, paper_value: 0.0009, measure: transformation_entry, at: {system: controlled, Kc: 1.5, R: 0.0565, state: omega1, column: 3},
     stage: stability,
     quantity: "cubic form (x4 = omega1 row of T): y3 coefficient"}
  - {id: eq35_cubic_y4, section: 4, source: "eq (35)", kind: number, paper_value: -0.0179, measure: transformation_entry, at: {system: controlled, Kc: 1.5, R: 0.0565, state: omega1, column: 4},
     stage: stability,
     quantity: "cubic form (x4 = omega1 row of T): y4 coefficient"}
  - {id: eq35_quad_y1, section: 4, source: "eq (35)", kind: number, paper_value: 0.0155, measure: transformation_entry, at: {system: controlled, Kc: 1.5, R: 0.0565, state: omega2, column: 1},
     stage: stability,
     quantity: "quadratic form (x5 = omega2 row of T): y1 coefficient"}
  - {id: eq35_quad_y2, section: 4, source: "eq (35)", kind: number, paper_value: 0.0114, measure: transformation_entry, at: {system: controlled, Kc: 1.5, R: 0.0565, state: omega2, column: 2},
     stage: stability,
     quantity: "quadratic form (x5 = omega2 row of T): y2 coefficient"}
  - {id: eq35_quad_y3, section: 4, source: "eq (35)", kind: number, paper_value: 0.0, tolerance: {abs: 5.0e-5},
     measure: transformation_entry, at: {system: controlled, Kc: 1.5, R: 0.0565, state: omega2, column: 3}, stage: stability,
     quantity: "quadratic form (x5 = omega2 row of T): y3 coefficient (absent in print)"}
  - {id: eq35_quad_y4, section: 4, source: "eq (35)", kind: number, paper_value: -0.0179, measure: transformation_entry, at: {system: controlled, Kc: 1.5, R: 0.0565, state: omega2, column: 4},
     stage: stability,
     quantity: "quadratic form (x5 = omega2 row of T): y4 coefficient"}
  - {id: delta_r, section: 4, source: "eqs (59), (60)", kind: number, paper_value: -3.3722,
     measure: transversality, at: {system: controlled, Kc: 1.5, part: re}, stage: stability,
     quantity: "delta_r, linear growth rate d(Re lambda)/d eta in the normal form"}
  - {id: delta_theta, section: 4, source: "eqs (59), (60)", kind: number, paper_value: 4.0868,
     measure: transversality, at: {system: controlled, Kc: 1.5, part: im}, stage: stability,
     quantity: "delta_theta, frequency shift d(Im lambda)/d eta in the normal form"}
  - {id: nf_omega, section: 4, source: "eq (59)", kind: number, paper_value: 6.1268, measure: nf_omega, at: {Kc: 1.5},
     stage: nonlinear,
     quantity: "frequency omega_c in the normal form [rad/s]"}
  - {id: nf_a_Kn, section: 4, source: "eq (59)", kind: number, paper_value: -0.3277, measure: nf_coefficient, at: {Kc: 1.5, coefficient: a, term: Kn},
     stage: nonlinear,
     quantity: "cubic coefficient a = a_Kn*Kn + a_0: slope a_Kn"}
  - {id: nf_a_0, section: 4, source: "eq (59)", kind: number, paper_value: 0.0029, measure: nf_coefficient, at: {Kc: 1.5, coefficient: a, term: constant},
     stage: nonlinear,
     quantity: "cubic coefficient a = a_Kn*Kn + a_0: constant a_0"}
  - {id: nf_b_Kn, section: 4, source: "eq (59)", kind: number, paper_value: 0.2001, measure: nf_coefficient, at: {Kc: 1.5, coefficient: b, term: Kn},
     stage: nonlinear,
     quantity: "frequency coefficient b = b_Kn*Kn + b_0: slope b_Kn"}
  - {id: nf_b_0, section: 4, source: "eq (59)", kind: number, paper_value: 0.00059, measure: nf_coefficient, at: {Kc: 1.5, coefficient: b, term: constant},
     stage: nonlinear,
     quantity: "frequency coefficient b = b_Kn*Kn + b_0: constant b_0"}
  - {id: kn_threshold, section: 4, source: "eqs (61), (62)", kind: number, paper_value: 0.0088, measure: nf_kn_threshold, at: {Kc: 1.5},
     stage: nonlinear,
     quantity: "Kn above which the Hopf bifurcation at R0*, Kc = 1.5, is supercritical"}
  - {id: criticality_Kc1.5_Kn0.5, section: 4, source: "sec. 4, after Fig. 12", kind: category, paper_value: supercritical,
     measure: criticality, at: {system: controlled, Kc: 1.5, Kn: 0.5}, stage: nonlinear,
     quantity: "type of the Hopf bifurcation at R0*, Kc = 1.5, Kn = 0.5 (the nonlinear controller added)"}
  - {id: criticality_Kc1.5_Kn10, section: 4, source: "sec. 4, after Fig. 12", kind: category, paper_value: supercritical,
     measure: criticality, at: {system: controlled, Kc: 1.5, Kn: 10.0}, stage: nonlinear,
     quantity: "type of the Hopf bifurcation at R0*, Kc = 1.5, Kn = 10 (the nonlinear controller added)"}
  - {id: amplitude_formula, section: 4, source: "eq (63), sec. 4 after Fig. 12", kind: boolean, paper_value: true,
     measure: nf_amplitude_trend_vs_simulation, at: {smaller: fig12, larger: fig11}, stage: simulation,
     quantity: "eq (63) and direct simulation agree in the trend of the limit-cycle amplitude (its order between Kn = 0.5 and Kn = 10, and its direction with eta)",
     remark: "The paper claims the trend only: \"there is a certain error between the limit cycle amplitude obtained by numerical simulation and the analytical calculation [...] the variation trend of the limit cycle amplitude is consistent\". The quantitative error is measured and given in the note, not judged."}
  - {id: amplitude_decreases_with_Kn, section: 4, source: "sec. 4, Figs. 11-12; conclusion (3)", kind: boolean,
     paper_value: true, measure: nf_amplitude_trend, at: {Kc: 1.5, R: 0.05, Kn_values: [0.5, 10.0]},
     stage: nonlinear, quantity: "the limit-cycle amplitude decreases as Kn grows",
     remark: "The text compares Kn = 10 with \"K_n = 0.05\", while the caption of Fig. 11 says Kn = 0.5: a typo in the text; the pipeline takes the caption's Kn = 0.5."}
  - {id: fig7, section: 4, source: "Fig. 7", kind: category, paper_value: decays, measure: case_outcome, at: {case: fig7},
     stage: simulation,
     quantity: "controlled, R = 0.085, Kc = 1.5, Kn = 0, x0 = 0.1: motion is stable"}
  - {id: fig8, section: 4, source: "Fig. 8", kind: category, paper_value: decays, measure: case_outcome, at: {case: fig8},
     stage: simulation,
     quantity: "controlled, R = 0.0566, Kc = 1.5, Kn = 0, x0 = 0.1: motion is stable"}
  - {id: fig9, section: 4, source: "Fig. 9", kind: category, paper_value: limit_cycle, accept: [limit_cycle, diverges],
     measure: case_outcome, at: {case: fig9}, stage: simulation, quantity: "controlled, R = 0.0566, Kc = 1.5, Kn = 0, x0 = 0.7: unstable oscillation"}
  - {id: fig10, section: 4, source: "Fig. 10", kind: category, paper_value: decays, measure: case_outcome, at: {case: fig10},
     stage: simulation,
     quantity: "controlled, R = 0.0566, Kc = 1.5, Kn = 0.5, x0 = 0.7: motion is stable"}
  - {id: fig11, section: 4, source: "Fig. 11", kind: category, paper_value: limit_cycle, measure: case_outcome, at: {case: fig11},
     stage: simulation,
     quantity: "controlled, R = 0.05, Kc = 1.5, Kn = 0.5, x0 = 0.1: stable limit cycle"}
  - {id: fig12, section: 4, source: "Fig. 12", kind: category, paper_value: limit_cycle, measure: case_outcome, at: {case: fig12},
     stage: simulation,
     quantity: "controlled, R = 0.05, Kc = 1.5, Kn = 10, x0 = 0.1: stable limit cycle"}
  - {id: fig11_12_order, section: 4, source: "Figs. 11-12", kind: boolean, paper_value: true, measure: amplitude_order, at: {smaller: fig12, larger: fig11},
     stage: simulation,
     quantity: "limit-cycle amplitude at Kn = 10 (Fig. 12) is smaller than at Kn = 0.5 (Fig. 11)",
     remark: "The text compares Kn = 10 with \"K_n = 0.05\", while the caption of Fig. 11 says Kn = 0.5: a typo in the text; the pipeline takes the caption's Kn = 0.5."}
