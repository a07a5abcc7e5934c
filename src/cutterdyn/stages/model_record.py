"""A study's model, as the analysis uses it, written with its derivation (``model_record``).

By equations, the record holds the parsed state equations; by energies, every step of the
Lagrange–Maxwell derivation (:mod:`cutterdyn.model.derivation.energies`: the energies, the
Lagrangian, each coordinate's equation (7), the transform, the mass matrix, the state equations)
and the energy balance's residual, which must vanish identically; and where the model is
undefined (its mass matrix's and transform's determinants, where they are not numbers).
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import sympy as sp

from ..files import write_json
from ..model.configured import configured_model
from ..model.derivation.energies import derive_energies_model
from ..model.derivation.steps import export_steps
from ..model.expressions import LawError
from ..pipeline.loader import ConfigError

__all__ = ["model_record", "run_model_record"]


def model_record(config: Mapping, name: str) -> dict:
    """The record of ``models.<name>``: its form, state model, derivation steps and energy balance.

    Raises
    ------
    ConfigError
        One line naming the key of any error in the model.
    """
    spec = config["models"][name]
    try:
        if "energies" in spec:
            em = derive_energies_model(name, spec)
            return {"model": name, "form": "energies", "state_model": em.model.to_dict(),
                    "steps": export_steps(em.steps), "balance_residual": str(em.balance_residual),
                    "balanced": em.balance_residual == 0,
                    "singular_factors": [{"what": w, "expression": sp.srepr(e), "text": str(e)}
                                         for w, e in em.singular_factors]}
        model = configured_model(name, spec)
    except LawError as exc:
        raise ConfigError(exc.key, exc.value, exc.problem) from None
    return {"model": name, "form": "equations", "state_model": model.to_dict(), "steps": [],
            "balance_residual": None, "balanced": None, "singular_factors": []}


def run_model_record(config: Mapping, name: str, out: str | Path) -> dict:
    """:func:`model_record`, written as JSON (``results/study/models/<name>.json``)."""
    record = model_record(config, name)
    write_json(record, out)
    if record["form"] == "energies":
        print(f"{name}: {len(record['steps'])} derivation steps; energy balance residual "
              f"{record['balance_residual']}")
    return record
