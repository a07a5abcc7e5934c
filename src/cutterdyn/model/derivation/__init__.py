"""Symbolic Lagrange–Maxwell derivation of the drive model.

Modules
-------
lagrange_maxwell
    The generic Lagrange–Maxwell equations with a dissipation function.
pmsm
    Energies and dissipation of the PMSM + elastic shaft, and the three-phase model.
park
    The power-invariant transform of eq (16) and the dq model.
energies
    Any model the config gives by its energies, derived by the same equations (7).
rate_transform
    The transform of a model's rates (Park's, or any invertible matrix) and the angle it removes.
results
    Run the whole derivation and write its steps.
steps
    The record of every intermediate step, for export and audit.
"""
