# Smallest config that runs every stage and renders the report (tests/test_report.py).
# Extends config.yaml (Snakemake merges --configfile into it). Only `stated` is run,
# and no calibration is fitted.
title: "Report test <b>not bold</b> & co"
run:
  scenarios: [stated]
  variants: [derived, printed]
  claims_scenario: stated
  calibrations: []
stability:
  R_range: [0.02, 0.15]
  Kc: [0.0, 1.5]
  n_grid: 80
  map: {Kc_range: [0.0, 2.0], n_R: 20, n_Kc: 6}
simulation:
  t_end: 40.0
  cases:
    fig8: {t_end: 40.0}
    fig9: {t_end: 40.0}
    fig10: {t_end: 40.0}
  chi_sweep: {range: [-20.0, 20.0], n: 3}
continuation:
  max_steps: 8
basins: {n: 5}
chart: {n_y: 3, check_n_y: 1, t_end: 50.0}
