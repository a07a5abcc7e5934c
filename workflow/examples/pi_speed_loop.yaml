# A PI speed loop: the paper's feedback (eq 26) plus an integral of the rotor speed's deviation,
#   u_q = Kc omega1 + Kn omega1**3 + Ki z,   z' = omega1 - omega_ref,
# which adds the integrator state z to the controlled system (five states instead of four).
# (In eq (27) a positive I_q brakes the rotor, so the loop integrates omega1 - omega_ref, as Kc omega1
# feeds omega1 back with a positive gain.)
# Run on top of the default and the small CI config (both --configfile files merge into config.yaml):
#   snakemake --cores 2 --configfile tests/config/ci.yaml workflow/examples/pi_speed_loop.yaml
# The mechanical parameters the paper leaves out are fitted, with the loop in place, to the
# eigenvalues it reports at R0* (Kc = 1.5), as the eig_mechanical calibration does for eq (26).
run:
  scenarios: [pi_mechanical]
  claims_scenario: pi_mechanical
  calibrations: [pi_mechanical]
scenarios:
  pi_loop:
    base: stated
    title: "stated, with a PI speed loop: the integral gain Ki on z' = omega1 - omega_ref"
    controller:
      u_q: "Kc*omega1 + Kn*omega1**3 + Ki*z"
      parameters: {Ki: 0.0, omega_ref: 0.0}
      states: {z: "omega1 - omega_ref"}
    parameters: {Ki: 0.01}
    provenance:
      Ki: {origin: choice, note: "integral gain of the example's speed loop [V/rad]"}
calibrations:
  pi_mechanical:
    title: "C, gamma, K, J1, J2 fitted to the eigenvalues at R0* (Kc = 1.5) with a PI speed loop, Ki = 0.01; printed model"
    base: pi_loop
    variant: printed
    free: {C: [-2000.0, 2000.0], gamma: [-5000.0, 5000.0], K: [100.0, 1.0e+6], J1: [1.0, 1000.0], J2: [1.0, 1000.0]}
    targets: [eig_Kc1.5_re12, eig_Kc1.5_omega0, eig_Kc1.5_lambda3, eig_Kc1.5_lambda4]
    starts: 8
    seed: 1
