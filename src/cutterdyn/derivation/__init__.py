"""Symbolic Lagrange–Maxwell derivation of the drive model.

Modules
-------
lagrange_maxwell
    The generic Lagrange–Maxwell equations with a dissipation function.
pmsm
    Energies and dissipation of the PMSM + elastic shaft, and the three-phase model.
park
    The power-invariant transform of eq (16) and the dq model.
results
    Run the whole derivation and write its steps.
steps
    The record of every intermediate step, for export and audit.
"""

from .lagrange_maxwell import CoordinateEquation, apply_lagrange_maxwell
from .park import park_matrix, derive_dq_model
from .pmsm import build_energies, derive_abc_model
from .steps import DerivationStep, export_steps
from .results import Derivation, build_state_model, derive_all, write_steps_json, write_steps_tex

__all__ = [
    "CoordinateEquation",
    "apply_lagrange_maxwell",
    "park_matrix",
    "derive_dq_model",
    "build_energies",
    "derive_abc_model",
    "DerivationStep",
    "export_steps",
    "Derivation",
    "derive_all",
    "build_state_model",
    "write_steps_json",
    "write_steps_tex",
]
