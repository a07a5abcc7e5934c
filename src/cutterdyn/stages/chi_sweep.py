"""Front end of rule ``chi_sweep``: every figure case over a grid of χ, where each figure claim
holds, and the exact χ-set of every χ-dependent claim, for one scenario and variant."""

from __future__ import annotations

import sys
from typing import Mapping, Sequence

import numpy as np

from ..claims.chi_sets import CHI_CLAIM_COLUMNS, consistency, exact_chi_sets
from ..claims.claims import load_claims
from ..claims.figure_sweep import SWEEP_COLUMNS, chi_sweep, figure_chi_sets, figure_claim_cases
from ..figures.chi import plot_chi_claims, plot_chi_sweep
from ..files import write_csv, write_json
from ..model.state_model import StateModel
from ..simulation.batch import BATCH_RTOL
from ..simulation.trajectories import SimulationSettings
from .simulate import model_cases

__all__ = ["run_chi_sweep"]


def run_chi_sweep(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float], variant: str,
                  simulation: Mapping, out: Mapping[str, str], lyapunov: Sequence[Mapping] = (),
                  normal_form: Mapping | None = None) -> None:
    """The χ sweep of one scenario and variant, and the χ-set of every χ-dependent claim.

    ``out`` holds the paths ``csv``, ``json``, ``png``, ``svg`` (the sweep) and ``claims``
    (``chi_claims_<variant>.csv``), ``consistency`` (``chi_consistency_<variant>.json``),
    ``claims_png``, ``claims_svg`` (claims against χ); ``lyapunov`` and ``normal_form`` are
    the nonlinear stage's rows and the variant's normal form (the exact sets come from them).
    """
    settings = SimulationSettings.from_config(simulation)
    cases = model_cases(models, simulation)
    sw = dict(simulation.get("chi_sweep", {}))
    lo, hi = sw.get("range", (-100.0, 100.0))
    chi = np.linspace(lo, hi, int(sw.get("n", 41)))
    all_claims = load_claims()
    claims = [c for c in all_claims if c.stage == "simulation"]
    rtol = float(sw.get("rtol", BATCH_RTOL))
    rows, summary = chi_sweep(models, params, cases, claims, variant, chi, settings, rtol,
                              progress=lambda msg: print(msg, file=sys.stderr, flush=True))
    write_csv(rows, SWEEP_COLUMNS, out["csv"])
    write_json(summary, out["json"])
    ids = list(summary["claims"])
    holds = np.array([[r["holds"] for r in rows if r["claim"] == cid] for cid in ids])
    plot_chi_sweep(chi, ids, holds, f"figure claims against chi, {variant} model", [out["png"], out["svg"]],
                   r"quadratic friction coefficient $\chi$ [N m s$^2$/rad$^2$]", "chi")
    if "claims" not in out:
        return
    steps = int(sw.get("bisect", 8))
    sets = figure_chi_sets(models, params, cases, claims, variant, chi, holds, ids, settings, rtol, steps)
    print(f"chi claims {variant}: figure claims refined", file=sys.stderr, flush=True)
    exact, skipped = exact_chi_sets(all_claims, variant, lyapunov, normal_form, (float(lo), float(hi)))
    skipped += [{"claim": c.id, "why": "its trend needs a simulation per chi; judged at the scenario's chi only"}
                for c in all_claims if c.stage == "simulation" and not figure_claim_cases(c)]
    sets = exact + sets
    write_csv([s.row() for s in sets], CHI_CLAIM_COLUMNS, out["claims"])
    doc = consistency(sets, (float(lo), float(hi)), float(params["chi"]))
    doc.update(variant=variant, not_analysed=skipped,
               methods={s.claim: s.method for s in sets}, notes={s.claim: s.note for s in sets if s.note})
    write_json(doc, out["consistency"])
    plot_chi_claims(sets, (float(lo), float(hi)), float(params["chi"]), f"where each chi-dependent claim holds, "
                    f"{variant} model", [out["claims_png"], out["claims_svg"]])
