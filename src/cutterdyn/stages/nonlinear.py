"""Front end of rule ``nonlinear``: l1 and Ψ at every Hopf point, the normal form at the
controlled system's boundary Hopf point with its steps, and the nonlinear claims' values."""

from __future__ import annotations

from typing import Mapping, Sequence

from ..claims import nonlinear_measures  # noqa: F401 - registers the measures of the nonlinear claims
from ..claims.claims import load_claims, write_claim_values
from ..claims.measures import claim_values
from ..files import write_csv, write_json
from ..model.state_model import StateModel
from ..nonlinear.analysis import LYAPUNOV_COLUMNS, NonlinearAnalysis, NonlinearSettings

__all__ = ["run_nonlinear"]


def run_nonlinear(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                  hopf_rows: Sequence[Mapping], variants: Sequence[str], nonlinear: Mapping,
                  out: Mapping[str, str]) -> None:
    """Run the nonlinear stage for one scenario.

    Parameters
    ----------
    out : mapping
        Paths ``lyapunov`` (CSV), ``normal_form``, ``steps`` and ``claims`` (JSON).
    """
    na = NonlinearAnalysis(models, params, hopf_rows, NonlinearSettings.from_config(nonlinear))
    write_csv(na.lyapunov_rows(variants), LYAPUNOV_COLUMNS, out["lyapunov"])
    write_json(na.normal_form_document(variants), out["normal_form"])
    write_json({v: na.steps(v) for v in variants}, out["steps"])
    write_claim_values(claim_values(load_claims(), "nonlinear", na, variants), out["claims"])
