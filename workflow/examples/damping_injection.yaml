# Damping injection on the shaft twist rate: the paper's feedback (eq 26) plus Kd (omega1 - omega2).
# Run on top of the default and the small CI config (both --configfile files merge into config.yaml):
#   snakemake --cores 2 --configfile tests/config/ci.yaml workflow/examples/damping_injection.yaml
# The mechanical parameters the paper leaves out are fitted, with the law in place, to the
# eigenvalues it reports at R0* (Kc = 1.5), as the eig_mechanical calibration does for eq (26).
run:
  scenarios: [damped_mechanical]
  claims_scenario: damped_mechanical
  calibrations: [damped_mechanical]
scenarios:
  damped:
    base: stated
    title: "stated, with damping injection Kd (omega1 - omega2) added to eq (26)"
    controller:
      u_q: "Kc*omega1 + Kn*omega1**3 + Kd*(omega1 - omega2)"
      parameters: {Kd: 0.0}
    parameters: {Kd: 0.02}
    provenance:
      Kd: {origin: choice, note: "damping-injection gain of the example [V s/rad]"}
calibrations:
  damped_mechanical:
    title: "C, gamma, K, J1, J2 fitted to the eigenvalues at R0* (Kc = 1.5) with damping injection Kd = 0.02; printed model"
    base: damped
    variant: printed
    free: {C: [-2000.0, 2000.0], gamma: [-5000.0, 5000.0], K: [100.0, 1.0e+6], J1: [1.0, 1000.0], J2: [1.0, 1000.0]}
    targets: [eig_Kc1.5_re12, eig_Kc1.5_omega0, eig_Kc1.5_lambda3, eig_Kc1.5_lambda4]
    starts: 8
    seed: 1
# The Hopf search also over Kd (Kc at the scenario's 0), and the design chart over (R, Kd) at
# Kc = 1.5: how far damping injection moves the Hopf line, and where the static crossing (which
# Kd cannot move: omega1 = omega2 at an equilibrium) takes over as the boundary.
stability:
  gain_search: {ranges: {Kc: [0.0, 2.5], Kd: [-1.0, 1.0]}}
chart: {x: R, y: Kd, at: Kc, at_values: [1.5], y_range: [-0.1, 0.1]}
