# Small config for CI's full pipeline run. Extends the default config.yaml (Snakemake
# merges --configfile into it); kept small so the whole run takes seconds.
run:
  scenarios: [stated, ci_variant]
  variants: [derived, printed]
scenarios:
  ci_variant:
    base: stated
    title: "stated, with a stiffer shaft (exercises scenario inheritance)"
    parameters:
      K: 5.0e+5
stability:
  R_range: [0.02, 0.15]
  Kc: [0.0, 1.5]
