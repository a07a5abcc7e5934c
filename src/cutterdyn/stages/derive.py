"""Front end of rule ``derive``: the Lagrange–Maxwell derivation, the state models and the audit."""

from __future__ import annotations

from pathlib import Path

from ..model.audit import audit_printed_equations, write_audit_csv
from ..model.derivation.results import derive_all, write_steps_json, write_steps_tex
from ..model.state_model import save_model

__all__ = ["run_derive"]


def run_derive(steps: str | Path, tex: str | Path, audit: str | Path, model_pattern: str) -> None:
    """Derive the models; write the steps (``steps.json``, ``derivation.tex``), every state model
    (``model_pattern`` with ``{variant}`` and ``{system}``) and ``audit.csv``."""
    derivation = derive_all()
    write_steps_json(derivation.steps, steps)
    write_steps_tex(derivation.steps, tex)
    for (variant, system), model in derivation.models.items():
        save_model(model, model_pattern.format(variant=variant, system=system))
    write_audit_csv(audit_printed_equations(derivation.abc, derivation.models), audit)
