# Small config for CI's full pipeline run. Extends the default config.yaml (Snakemake
# merges --configfile into it); kept small so the whole run takes a minute.
run:
  scenarios: [stated, ci_variant, eig_mechanical]
  variants: [derived, printed]
  claims_scenario: eig_mechanical
  detail: all            # CI exercises the chart, sweep and basins stages on every scenario
  calibrations: [eig_mechanical]
scenarios:
  ci_variant:
    base: stated
    title: "stated, with a stiffer shaft (exercises scenario inheritance)"
    parameters:
      K: 5.0e+5
stability:
  R_range: [0.02, 0.15]
  Kc: [0.0, 1.5]
  n_grid: 150
  map: {Kc_range: [0.0, 2.0], n_R: 40, n_Kc: 11}
simulation:
  t_end: 100.0
  cases:
    # Fig. 8's printed model at eig_mechanical decays very slowly (R = 0.0566 against its R0 =
    # 0.0565): over 150 s its swing shrinks 1.9 % a window, under cycle_tol (2 %), so the batched
    # route of the uncertainty stage calls it a cycle while the stage's own calls it decaying (its
    # deviation 3.3 % a window); over 200 s both see 4 %, and .ci/run checks that they agree.
    fig8: {t_end: 200.0}
    fig9: {t_end: 150.0}
    fig10: {t_end: 150.0}
  chi_sweep: {range: [-50.0, 50.0], n: 5}
basins: {n: 7}
chart: {n_y: 9, check_n_y: 3, t_end: 300.0}
# The uncertainty stage's rules, small: 8 x 4 = 32 samples in 3 chunks (eig_mechanical's fit
# leaves a direction undetermined, so its fitted C gets a tolerance here, not from_fit), the
# bistable intervals over 4 x 4 = 16 samples and the opt-in figure claims over 2 x 4 = 8.
uncertainty:
  n: 8
  chunks: 3
  bistable: {n: 4, Kn: [0.0, 0.5]}
  figure_cases: {n: 2}
  scenarios:
    eig_mechanical:
      parameters:
        C: {tolerance: 0.05}
        chi: {log_uniform: [1.0, 100.0]}
