"""Front end of rule ``laws``: a scenario's state models under its own controller and load laws."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

from ..files import write_json
from ..model.laws import models_under_laws, parse_laws
from ..model.state_model import StateModel, save_model

__all__ = ["run_laws"]


def run_laws(originals: Mapping[str, StateModel], spec: Mapping, key: str, model_pattern: str,
             summary_path: str | Path) -> None:
    """Build a scenario's state models under its own controller and load laws.

    Parameters
    ----------
    originals : mapping
        The original-system model of each variant, as the derivation stage wrote it.
    spec : mapping
        The scenario's ``controller`` and ``load`` keys (:func:`cutterdyn.pipeline.scenarios.scenario_laws`).
    key : str
        The scenario's config key, named by any error.
    model_pattern : str
        Path of each model, with ``{variant}`` and ``{system}`` fields.
    summary_path : str or Path
        ``laws.json`` (:func:`cutterdyn.model.laws.models_under_laws`).
    """
    laws = parse_laws(spec.get("controller"), spec.get("load"), key)
    models, summary = models_under_laws(originals, laws)
    for (variant, system), model in models.items():
        save_model(model, model_pattern.format(variant=variant, system=system))
    write_json(summary, summary_path)
