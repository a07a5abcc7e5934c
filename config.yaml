# cutterdyn configuration. Validated against src/cutterdyn/schemas/config.schema.yaml (the one schema;
# workflow/schemas/ links to it) before any rule runs; every key: workflow/docs/config.md. Parameter names are the paper's.
title: "Audit of Sheng et al., Hopf bifurcation and nonlinear feedback control of a PMSM semidirect-drive coal-cutter transmission"

run:
  # Every stage runs for each of these scenarios and model variants. Every calibration
  # is fitted under both variants and compared (run.calibrations restricts that); the
  # failed fits (eig_unstated, eig_transversality) are not analysed further by default.
  scenarios: [stated, eig_mechanical, eig_T35, eig_T35_admissible]
  variants: [derived, printed]
  # The report's detailed sections (claims table, figures) show this scenario; every
  # scenario is judged in claims.csv and in the report's summary and verdict matrix.
  # eig_T35 is the calibration under which the paper's linear results are consistent
  # (its fitted claims are marked as such); `stated` is the paper's parameters as given.
  claims_scenario: eig_T35
  # The design chart, the chi sweep, the basins and the case figures are computed for the
  # report's scenario, the only one the report shows them for (`all`: for every scenario above).
  detail: report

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

# Winding temperature: every stability boundary in R is also reported as a critical
# temperature by the copper law R(T) = R_ref (1 + alpha_Cu (T - T_ref)). The paper gives no
# reference point; the choice here takes the smallest resistance it simulates (0.05 ohm,
# Figs 11-12) as the winding at 20 deg C. alpha_Cu is copper's at 20 deg C.
temperature: {R_ref: 0.05, T_ref: 20.0, alpha_Cu: 0.00393}

stability:
  R_range: [0.01, 0.2]
  Kc: [0.0, 0.5, 1.0, 1.5]
  n_grid: 400
  equilibrium_omega_range: [-500.0, 500.0]
  map: {Kc_range: [0.0, 2.5], n_R: 120, n_Kc: 51}
  # The Hopf search over each gain, at each R (the paper's figure resistance 0.0566 and its
  # R0 = 0.09), the other parameters at the scenario's values: gain_crossings.csv.
  gain_search: {R: [0.0566, 0.09], ranges: {Kc: [0.0, 2.5]}}

# Each calibration fits its `free` parameters to its `targets` (claim ids), anew under
# each model variant, and is usable as a scenario by name (with the fit under its
# `variant`). The first two compare choices of free parameters on the same targets: the
# eigenvalues the paper reports at R0* = 0.0565, Kc = 1.5; every other stability claim
# is held out.
calibrations:
  eig_unstated:
    title: "C, gamma fitted to the eigenvalues at R0* (Kc = 1.5); printed model"
    base: stated
    variant: printed
    free: {C: [-2000.0, 2000.0], gamma: [-5000.0, 5000.0]}
    targets: [eig_Kc1.5_re12, eig_Kc1.5_omega0, eig_Kc1.5_lambda3, eig_Kc1.5_lambda4]
    starts: 8
    seed: 1
  eig_mechanical:
    title: "C, gamma, K, J1, J2 fitted to the eigenvalues at R0* (Kc = 1.5); printed model"
    base: stated
    variant: printed
    free: {C: [-2000.0, 2000.0], gamma: [-5000.0, 5000.0], K: [100.0, 1.0e+6], J1: [1.0, 1000.0], J2: [1.0, 1000.0]}
    targets: [eig_Kc1.5_re12, eig_Kc1.5_omega0, eig_Kc1.5_lambda3, eig_Kc1.5_lambda4]
    starts: 8
    seed: 1
  eig_transversality:
    title: "C, gamma, K, J1, J2 fitted to the eigenvalues and delta_r, delta_theta at R0* (Kc = 1.5); printed model"
    base: stated
    variant: printed
    free: {C: [-2000.0, 2000.0], gamma: [-5000.0, 5000.0], K: [100.0, 1.0e+6], J1: [1.0, 1000.0], J2: [1.0, 1000.0]}
    targets: [eig_Kc1.5_re12, eig_Kc1.5_omega0, eig_Kc1.5_lambda3, eig_Kc1.5_lambda4, delta_r, delta_theta]
    starts: 4
    seed: 1
  eig_T35:
    title: "C, gamma, K, J1, J2 fitted to the eigenvalues and the transformation matrix T of eq (35) at R0* (Kc = 1.5); printed model"
    base: stated
    variant: printed
    free: {C: [-2000.0, 2000.0], gamma: [-5000.0, 5000.0], K: [100.0, 1.0e+6], J1: [1.0, 1000.0], J2: [1.0, 1000.0]}
    targets: [eig_Kc1.5_re12, eig_Kc1.5_omega0, eig_Kc1.5_lambda3, eig_Kc1.5_lambda4,
              eq35_cubic_y1, eq35_cubic_y2, eq35_cubic_y3, eq35_cubic_y4,
              eq35_quad_y1, eq35_quad_y2, eq35_quad_y3, eq35_quad_y4]
    starts: 8
    seed: 1

  eig_T35_admissible:
    title: "As eig_T35, restricted to a physically admissible drive (C >= 0, gamma <= 0); derived model"
    base: stated
    variant: derived
    admissible_only: true
    free: {C: [0.0, 2000.0], gamma: [-5000.0, 0.0], K: [100.0, 1.0e+6], J1: [1.0, 1000.0], J2: [1.0, 1000.0]}
    targets: [eig_Kc1.5_re12, eig_Kc1.5_omega0, eig_Kc1.5_lambda3, eig_Kc1.5_lambda4,
              eq35_cubic_y1, eq35_cubic_y2, eq35_cubic_y3, eq35_cubic_y4,
              eq35_quad_y1, eq35_quad_y2, eq35_quad_y3, eq35_quad_y4]
    starts: 8
    seed: 1

nonlinear:
  Kn: [0.0, 0.5, 10.0]
  normal_form: {Kc: 1.5, Kn: 0.5, eta: [-0.0005, -0.001, -0.002, -0.005]}

# The paper's figure cases. Initial conditions are deviations from the equilibrium
# (the paper's [0.1 ...] and [0.7 ...] vectors); the paper gives no time spans, so each
# is long enough for the slowest mode to show its trend (a documented choice).
simulation:
  bound: 1000.0
  t_end: 200.0
  # chi is never stated: every figure case is rerun over this grid (batched, compiled, adaptive).
  chi_sweep: {range: [-100.0, 100.0], n: 41, rtol: 1.0e-7}
  cases:
    fig3: {figure: 3, system: original, R: 0.1, x0: 0.1,
           caption: "R = 0.1 ohm, initial value [0.1 0.1 0.1 0.1 0.1]: stable"}
    fig4: {figure: 4, system: original, R: 0.094, x0: 0.1,
           caption: "R = 0.094 ohm, initial value [0.1 0.1 0.1 0.1 0.1]: stable"}
    fig5: {figure: 5, system: original, R: 0.094, x0: 0.7,
           caption: "R = 0.094 ohm, initial value [0.7 0.7 0.7 0.7 0.7]: unstable, large limit cycle"}
    fig6: {figure: 6, system: original, R: 0.085, x0: 0.1,
           caption: "R = 0.085 ohm, initial value [0.1 0.1 0.1 0.1 0.1]: diverging"}
    fig7: {figure: 7, system: controlled, R: 0.085, Kc: 1.5, Kn: 0.0, x0: 0.1,
           caption: "R = 0.085 ohm, Kc = 1.5, Kn = 0, initial value [0.1 0.1 0.1 0.1]: stable"}
    fig8: {figure: 8, system: controlled, R: 0.0566, Kc: 1.5, Kn: 0.0, x0: 0.1, t_end: 600.0,
           caption: "R = 0.0566 ohm, Kc = 1.5, Kn = 0, initial value [0.1 0.1 0.1 0.1]: steady state"}
    fig9: {figure: 9, system: controlled, R: 0.0566, Kc: 1.5, Kn: 0.0, x0: 0.7, t_end: 600.0,
           caption: "R = 0.0566 ohm, Kc = 1.5, Kn = 0, initial value [0.7 0.7 0.7 0.7]: Hopf bifurcation, oscillation"}
    fig10: {figure: 10, system: controlled, R: 0.0566, Kc: 1.5, Kn: 0.5, x0: 0.7, t_end: 600.0,
            caption: "R = 0.0566 ohm, Kc = 1.5, Kn = 0.5, initial value [0.7 0.7 0.7 0.7]: stable"}
    fig11: {figure: 11, system: controlled, R: 0.05, Kc: 1.5, Kn: 0.5, x0: 0.1,
            caption: "R = 0.05 ohm, Kc = 1.5, Kn = 0.5, initial value [0.1 0.1 0.1 0.1]: stable limit cycle"}
    fig12: {figure: 12, system: controlled, R: 0.05, Kc: 1.5, Kn: 10.0, x0: 0.1,
            caption: "R = 0.05 ohm, Kc = 1.5, Kn = 10, initial value [0.1 0.1 0.1 0.1]: smaller stable limit cycle"}

# The whole picture in R for each system and gains: every equilibrium branch, and the
# cycle branch from every Hopf point on them (cross-checked by AUTO-07p when installed).
continuation:
  max_steps: 400         # a safety limit: a branch that reaches it is reported incomplete
  amplitude_max: 2000.0   # largest state amplitude (I_q, in A) at which a branch stops
  branches:
    - {system: original}
    - {system: controlled, Kc: 1.5, Kn: 0.0}
    - {system: controlled, Kc: 1.5, Kn: 0.5}
    - {system: controlled, Kc: 1.5, Kn: 10.0}

# The controller design chart over (x, y) at each of at_values of the held parameter `at`, here the
# paper's (R, Kn) at each Kc (and, x being R, in winding temperature): the Hopf line and its
# Bautin point, the fold-of-cycles curve (dense continuation in x at every y of the grid,
# which also holds the configured Kn values), the regions, and a check of every region at
# check_n_y of the y values by direct simulation. Any pair of parameters, a law's gains
# among them, may be charted: x other than R needs x_range, a held parameter other than Kc
# needs at_range (the window of the Hopf curve continued in (x, held)).
chart: {x: R, y: Kn, at: Kc, at_values: [1.5], y_range: [0.0, 12.0], n_y: 17, check_n_y: 5, t_end: 600.0}

# The paper's bistable case (Fig. 4 vs Fig. 5: R = 0.094, initial deviation 0.1 vs 0.7):
# which initial conditions decay, on a slice through the equilibrium.
basins: {case: fig5, n: 31, extent: 1.0, rtol: 1.0e-7, paper_ic: [0.1, 0.7]}

# How robust the verdicts are to what the paper leaves out. For the report's scenario, the
# calibration eig_T35: C, gamma, K, J1 and J2 jointly from the fit's own linearized covariance
# (its Jacobian, one target tolerance per residual), chi log-uniformly over two decades about the
# chosen 10 (the paper never gives it). kappa and T_L stay 0: the paper analyses the origin, which
# only kappa + T_L = 0 keeps an equilibrium. n is the Sobol' design's base size: the design holds
# n (D + 2) samples for D inputs (here 128 x 8 = 1024), split into `chunks` jobs (2, one per core
# here; as many as a cluster has cores on SLURM); the seed fixes the scrambled sequence, so reruns
# and any chunk count give the same samples.
uncertainty:
  n: 128
  chunks: 2
  seed: 1
  # The bistable interval at each Kn of nonlinear.Kn (or of its own Kn: [...]), from the first
  # fold of cycles: its own, smaller design of 32 x 8 = 256 samples (a fold search costs tens of
  # milliseconds a sample, the other measures a few), in the same chunk jobs.
  bistable: {n: 32}
  scenarios:
    eig_T35:
      parameters:
        C: {from_fit: eig_T35}
        gamma: {from_fit: eig_T35}
        K: {from_fit: eig_T35}
        J1: {from_fit: eig_T35}
        J2: {from_fit: eig_T35}
        chi: {log_uniform: [1.0, 100.0]}
