"""The paper's claims: the data, the measures that compute each, the verdicts, the exact
χ-sets of the χ-dependent claims, and the calibration of the unstated parameters.

Modules
-------
claims
    The claims data model, the verdict logic and ``claims.csv``.
measures
    The registry of claim measures and its one error policy.
stability_measures, nonlinear_measures, simulation_measures
    The measures of each stage's claims.
chi_sets
    Where in χ each χ-dependent claim holds.
calibration
    The unstated parameters fitted to the paper's numbers.
"""
