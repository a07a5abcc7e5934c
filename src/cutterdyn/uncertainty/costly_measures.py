"""The measures of a sample that need a continuation or a simulation, each over its own, smaller
design: the bistable interval at each configured Kn (the first fold of the cycles born at the
boundary Hopf point) and the figure claims (their cases simulated).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

from ..bifurcation.first_fold import find_first_fold
from ..claims.claims import Claim
from ..claims.figure_sweep import figure_claim_cases, judge_figure_claim
from ..linear.numeric import LinearModel
from ..model.state_model import StateModel
from ..nonlinear.lyapunov import MultilinearForms
from ..parameters import parameter_vector
from ..simulation.cases import Case
from ..simulation.chi_sweep import case_outcomes_at
from ..simulation.trajectories import SimulationSettings
from .measures import SampleSettings

__all__ = ["bistable_columns", "measure_bistability", "measure_figure_cases", "FigureCases"]


@dataclass(frozen=True)
class FigureCases:
    """What the figure claims of a sample need: the models by (variant, system), the cases, the
    figure claims, the variant simulated, the classification settings and the integrator's rtol."""

    models: Mapping[tuple[str, str], StateModel]
    cases: Mapping[str, Case]
    claims: Sequence[Claim]
    variant: str
    settings: SimulationSettings
    rtol: float

    def measure(self, params: Sequence[Mapping[str, float]]) -> list[dict]:
        """:func:`measure_figure_cases` at each of ``params``."""
        return measure_figure_cases(self.models, params, self.cases, self.claims, self.variant, self.settings,
                                    self.rtol)


def bistable_columns(Kn: float) -> tuple[str, str]:
    """The columns of the fold's R and the bistable width at ``Kn``."""
    return f"R_fold_Kn{Kn:g}", f"bistable_width_Kn{Kn:g}"


def measure_bistability(lm: LinearModel, forms: MultilinearForms, params: Sequence[Mapping[str, float]],
                        settings: SampleSettings, found: Sequence[Mapping]) -> list[dict]:
    """The bistable interval R0* < R < R_LPC of each sample at each of ``settings.Kn_bistable``.

    At the controlled system's boundary Hopf point at the nonlinear claims' Kc (``found``, from
    :func:`measure_samples`), the first fold of its cycles (:func:`find_first_fold`; ``lm`` and
    ``forms`` the controlled system's). ``R_fold``: the fold's R (nan where there is none);
    the width R_LPC - R0* where the cycles past the fold are stable, else 0; 0 where the onset
    is supercritical (the cycles lie where the equilibrium is unstable) and where there is no
    boundary Hopf point (no cycles are born at the stability boundary); nan where the search
    did not resolve the branch (it did not converge or ran out of steps).
    """
    nan = float("nan")
    out = []
    for q, f in zip(params, found):
        h = f.get(("controlled", settings.Kc_nf))
        row = {}
        for Kn in settings.Kn_bistable:
            c_fold, c_width = bistable_columns(Kn)
            if h is None:
                row[c_fold], row[c_width] = nan, 0.0
                continue
            ff = find_first_fold(lm, forms, parameter_vector(q, Kc=settings.Kc_nf, Kn=Kn), h.R0, h.omega0, h.x,
                                 settings.R_range, settings.fold)
            if ff.end == "fold":
                row[c_fold], row[c_width] = ff.R, max(ff.R - h.R0, 0.0) if ff.stable_beyond else 0.0
            elif ff.end == "not converged":
                row[c_fold], row[c_width] = nan, nan
            else:
                row[c_fold], row[c_width] = nan, 0.0
        out.append(row)
    return out


def measure_figure_cases(models: Mapping[tuple[str, str], StateModel], params: Sequence[Mapping[str, float]],
                         cases: Mapping[str, Case], claims: Sequence[Claim], variant: str,
                         settings: SimulationSettings, rtol: float) -> list[dict]:
    """Each figure claim judged at each sample: its cases simulated at every sample as one batch
    (:func:`cutterdyn.simulation.chi_sweep.case_outcomes_at`, the χ sweep's route) and judged by
    the χ sweep's rule (:func:`cutterdyn.claims.figure_sweep.judge_figure_claim`). Columns
    ``holds:<claim>`` (1 or 0) and ``amplitude:<case>`` (the ω1 amplitude of a limit cycle, else nan)."""
    needed = sorted({n for c in claims for n in figure_claim_cases(c)})
    results = {n: case_outcomes_at(models, params, cases[n], variant, settings, rtol) for n in needed}
    rows: list[dict] = [{} for _ in params]
    for c in claims:
        for row, (holds, _, _, _) in zip(rows, judge_figure_claim(c, results)):
            row[f"holds:{c.id}"] = float(holds)
    for n in needed:
        for row, (_, amplitude, _) in zip(rows, results[n]):
            row[f"amplitude:{n}"] = amplitude
    return rows
