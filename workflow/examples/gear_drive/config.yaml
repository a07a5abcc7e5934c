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
# The same drive by its energies (gear_drive_energies): the motor's three phases, the three
# inertias and the two shafts as the paper writes its drive's energies, eqs (1)-(6), derived by the
# Lagrange-Maxwell equations (7) with the Park transform, I_d and the zero-sequence current held at
# 0 and u_q = Kc omega1 + Kn omega1^3 as the q axis's generalized force. Derived so, the drive is
# energy-consistent: its torque has the sign the printed eq (27) loses, and with C >= 0, gamma <= 0
# it is passive and has no Hopf point (the erratum's finding). Its energy source here is a falling
# load characteristic, gamma = 80 N m s/rad on the drum (the cutting torque falls as the drum speeds
# up), on a lightly damped motor shaft (C = 10, 0.06 % of critical); the other values are the paper's stated ones (K, J1,
# J2 of section 3) and this example's gear (Jg, K2, C2, n). tests/test_energies.py checks that the
# energies give the built-in derived model exactly when the gear is taken out, and that the gear
# drive's Hopf point tends to that model's as Jg -> 0 and K2 -> infinity.
#
#   snakemake --cores 2 --configfile workflow/examples/gear_drive/config.yaml
#   cutterdyn lyapunov --config workflow/examples/gear_drive/config.yaml --scenario gear --over-range 0.01 0.2
#   cutterdyn lyapunov --config workflow/examples/gear_drive/config.yaml --scenario gear_energies --over-range 0.01 0.2
title: "A gear stage and a three-inertia shaft on the paper's drive"
models:
  gear_drive:
    title: controlled PMSM, gear stage, three-inertia shaft (printed equations of the paper, extended)
    states: [I_q, alpha1, alpha2, omega1, omega_g, omega2]
    measured_state: omega1
    units: &gear_units {I_q: A, alpha1: rad, alpha2: rad, omega1: rad/s, omega_g: rad/s, omega2: rad/s}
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
  gear_drive_energies:
    title: controlled PMSM, gear stage, three-inertia shaft, derived from its energies
    coordinates: {e_a: i_a, e_b: i_b, e_c: i_c, theta1: omega1, theta_g: omega_g, theta2: omega2}
    parameters:
      R: 0.09
      L: 0.0023
      H: 6.2e-05
      psi_f: 3.8
      K: 4.0e+5
      C: 10.0
      J1: 100.0
      J2: 100.0
      gamma: 80.0
      chi: 10.0
      kappa: 0.0
      T_L: 0.0
      Kc: 1.5
      Kn: 0.0
      Jg: 2.0
      K2: 4.0e+6
      C2: 890.0
      n: 1.0
    energies:
      kinetic: "J1*omega1**2/2 + Jg*omega_g**2/2 + J2*omega2**2/2"
      potential: "K*(theta1 - theta_g)**2/2 + K2*(theta_g/n - theta2)**2/2"
      magnetic: >-
        L*(i_a**2 + i_b**2 + i_c**2)/2 + H*(i_a*i_b + i_b*i_c + i_a*i_c)
        + psi_f*(i_a*cos(theta1) + i_b*cos(theta1 - 2*pi/3) + i_c*cos(theta1 + 2*pi/3))
      dissipation: "R*(i_a**2 + i_b**2 + i_c**2)/2 + C*(omega1 - omega_g)**2/2 + C2*(omega_g/n - omega2)**2/2"
      forces: {theta2: "T_L + kappa + gamma*omega2 + chi*omega2**2"}
    transform:
      park: theta1
      rates: [i_a, i_b, i_c]
      to: [i_d, i_q, i_0]
      forces: {i_q: "Kc*omega1 + Kn*omega1**3"}
      held: [i_d, i_0]
    states:
      I_q: i_q
      alpha1: theta1 - theta_g
      alpha2: theta_g/n - theta2
      omega1: omega1
      omega_g: omega_g
      omega2: omega2
    measured_state: omega1
    units: *gear_units
scenarios:
  gear:
    title: the gear drive, continued in R
    model: gear_drive
    continuation_parameter: R
    range: [0.01, 0.2]
    equilibrium_seed: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  gear_energies:
    title: the gear drive by its energies, continued in R
    model: gear_drive_energies
    continuation_parameter: R
    range: [0.01, 0.2]
    equilibrium_seed: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    gains: [Kc, Kn]
    # R is the stator winding's resistance: its copper law (the paper's, R = 0.05 ohm at 20 deg C)
    # makes each crossing a critical winding temperature and puts a temperature axis on the figures.
    temperature: {R_ref: 0.05, T_ref: 20.0, alpha_Cu: 0.00393}
    # The controller design chart in (R, Kn), Kc held: where the cubic gain makes the onset soft.
    chart: {y: Kn, y_range: [-0.2, 0.1], n_y: 9, held: Kc}
# The same drive twice: its equations as printed (extended by the gear) against those its energies
# give, equation by equation, and what each says of the study's claims (the paper's erratum, on
# this drive).
comparisons:
  printed_vs_energies:
    title: the gear drive, as printed and as derived from its energies
    scenarios: [gear_energies, gear]
cases:
  inside_unstable_cycle:
    title: the gear drive by its energies at R = 0.05, a speed deviation of 2 rad/s
    caption: "Above the subcritical Hopf point the equilibrium is stable, inside the unstable cycle born there: the deviation decays."
    scenario: gear_energies
    at: 0.05
    x0: [0.0, 0.0, 0.0, 2.0, 0.0, 0.0]
    t_end: 150.0
    n_out: 20000
    phase: [alpha1, omega1]
  outside_unstable_cycle:
    title: the gear drive by its energies at R = 0.05, a speed deviation of 5 rad/s
    caption: "The same drive from outside the unstable cycle: the oscillation grows past the bound, a hard onset."
    scenario: gear_energies
    at: 0.05
    x0: [0.0, 0.0, 0.0, 5.0, 0.0, 0.0]
    t_end: 150.0
    n_out: 20000
    phase: [alpha1, omega1]
run:
  scenarios: [gear, gear_energies]
