"""Front end of rule ``calibrate``: every calibration fitted under each model variant, and the
fits set side by side (``comparison.csv``)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

from ..claims.calibration import COMPARISON_COLUMNS, calibrate, calibration_spec, comparison_rows
from ..claims.calibration import default_analysis_factory
from ..claims.claims import load_claims
from ..files import write_csv, write_json
from ..linear.settings import StabilitySettings
from ..linear.numeric import linear_model
from ..model.state_model import StateModel

__all__ = ["run_calibration", "compare_calibrations"]


def run_calibration(name: str, spec: Mapping, base: Mapping[str, float],
                    models: Mapping[tuple[str, str], StateModel], stability: Mapping, out: str | Path) -> dict:
    """Run one calibration and write its ``fit.json``.

    Parameters
    ----------
    name : str
    spec : mapping
        The calibration's config entry, with ``variant`` the variant to fit under.
    base : mapping
        The base scenario's parameters.
    models : mapping
        ``{(variant, system): StateModel}`` (at least the calibration's variant).
    stability : mapping
        The config's ``stability`` section (R range and grid for Hopf-point targets).
    out : str
        Path of ``fit.json``.
    """
    cs = calibration_spec(name, spec, load_claims())
    v = spec["variant"]
    lms = {k: linear_model(m) for k, m in models.items() if k[0] == v}
    result = calibrate(cs, base, default_analysis_factory(lms, StabilitySettings.from_config(stability)))
    data = result.to_json()
    data["title"] = spec.get("title", name)
    data["base"] = spec["base"]
    write_json(data, out)
    return data


def compare_calibrations(fits: Sequence[Mapping], out: str | Path) -> None:
    """``comparison.csv``: one row per fit (:func:`cutterdyn.claims.calibration.comparison_rows`)."""
    write_csv(comparison_rows(fits), COMPARISON_COLUMNS, out)
