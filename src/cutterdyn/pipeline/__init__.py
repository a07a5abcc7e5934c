"""The pipeline around the science: the config (read strictly, validated, scenarios resolved,
what a run computes), the environment against the lock, the package sources of each rule, and
what every Snakemake adapter shares.

Modules
-------
loader
    The strict YAML loader and :class:`ConfigError`.
config
    Validation against the schema and the cross-field checks.
scenarios
    Scenarios resolved to parameters, laws and fits.
selection
    What a run computes (the report's scenario, detail scenarios, calibrations, chart axes).
environment
    The running packages against the lock file.
sources
    The package sources each rule depends on, by following the imports.
adapters
    One-line errors and the AUTO-07p runner for the Snakemake adapters.
"""
