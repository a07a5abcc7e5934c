# A drive engineer's own drive, by its equations: the paper's controlled PMSM (printed equations,
# eq (27), u_q = Kc omega1 + Kn omega1^3, I_d = 0) driving a gear stage and a three-inertia shaft:
# the motor (J1), the gear wheel (Jg) and the drum (J2), joined by two springs with dampers
# (K, C on the motor side; K2, C2 after the gear) through the gear ratio n. The parameters are
# the eig_T35 calibration's of the default run (C, gamma, K, J1, J2 fitted to the paper's
# eigenvalues and its eq (35)); Jg, K2, C2 and n are this example's choice (a light gear wheel and a
# stiffer second shaft, damped at a ratio of 0.5). As Jg -> 0, K2 -> infinity and n = 1 the model
# becomes the paper's two-inertia drive (tests/test_configured.py checks that its Hopf point tends
# to the paper model's).
#
#   snakemake --cores 2 --configfile workflow/examples/gear_drive/config.yaml
#   cutterdyn lyapunov --config workflow/examples/gear_drive/config.yaml --scenario gear --over-range 0.01 0.2
title: "A gear stage and a three-inertia shaft on the paper's drive"
models:
  gear_drive:
    title: controlled PMSM, gear stage, three-inertia shaft (printed equations of the paper, extended)
    states: [I_q, alpha1, alpha2, omega1, omega_g, omega2]
    measured_state: omega1
    parameters:
      R: 0.09
      L: 0.0023
      H: 6.2e-05
      psi_f: 3.8
      K: 3975.29147201015
      C: -9.872109299083832
      J1: 198.47518558003057
      J2: 198.75574355540382
      gamma: -261.9904501354904
      chi: 10.0
      kappa: 0.0
      T_L: 0.0
      Kc: 1.5
      Kn: 0.0
      Jg: 2.0
      K2: 4.0e+5
      C2: 890.0
      n: 1.0
    equations:
      I_q: "(-R*I_q - sqrt(6)*omega1*psi_f/2 + Kc*omega1 + Kn*omega1**3)/(L - H)"
      alpha1: "omega1 - omega_g"
      alpha2: "omega_g/n - omega2"
      omega1: "(-C*(omega1 - omega_g) - sqrt(6)*I_q*psi_f/2 - K*alpha1)/J1"
      omega_g: "(C*(omega1 - omega_g) + K*alpha1 - (K2*alpha2 + C2*(omega_g/n - omega2))/n)/Jg"
      omega2: "(C2*(omega_g/n - omega2) + K2*alpha2 + T_L + chi*omega2**2 + gamma*omega2 + kappa)/J2"
scenarios:
  gear:
    title: the gear drive, continued in R
    model: gear_drive
    continuation_parameter: R
    range: [0.01, 0.2]
    equilibrium_seed: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
run:
  scenarios: [gear]
