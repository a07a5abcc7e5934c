"""The measures of the simulation claims: the outcome of each figure case of Figs 3–12, the order
of two cases' limit-cycle amplitudes, divergence from every initial deviation, and eq (63)'s
amplitudes against direct simulation.

Each is a function of :class:`SimulationClaims` (the scenario's case runner and its normal
forms), the claim and the model variant.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from ..nonlinear.normal_form import predicted_amplitude
from ..simulation.cases import Case, CaseRunner
from ..simulation.outcomes import Outcome
from .claims import Claim
from .measures import measure

__all__ = ["SimulationClaims", "case_outcome", "amplitude_order", "diverges_from_all",
           "nf_amplitude_trend_vs_simulation"]


@dataclass
class SimulationClaims:
    """What the simulation claims are measured on: the case runner and, per variant, the
    nonlinear stage's normal form (``normal_form.json``)."""

    runner: CaseRunner
    normal_forms: Mapping[str, Mapping] = field(default_factory=dict)

    def unconfigured(self, claim: Claim) -> dict | None:
        """The value of a claim on a case the config does not run (None: it is measured)."""
        case = claim.at.get("case")
        return {"note": f"case {case!r} is not configured"} if case and case not in self.runner.cases else None


def _both_cycles(small: Outcome, large: Outcome, at: Mapping) -> dict | None:
    if small.outcome != "limit_cycle" or large.outcome != "limit_cycle":
        return {"absent": True, "note": f"{at['smaller']}: {small.outcome}, {at['larger']}: {large.outcome} "
                                        "(both must be limit cycles)"}
    return None


@measure("case_outcome", "simulation", eq="Figs 3–12")
def case_outcome(sc: SimulationClaims, claim: Claim, variant: str) -> dict:
    """The classified outcome of a figure case (decays, limit_cycle, diverges, other)."""
    _, out = sc.runner.run(variant, claim.at["case"])
    return {"value": out.outcome, "note": out.note}


@measure("amplitude_order", "simulation", eq="Figs 11, 12")
def amplitude_order(sc: SimulationClaims, claim: Claim, variant: str) -> dict:
    """Whether one case's limit cycle has a smaller ω1 amplitude than another's."""
    at = claim.at
    small, large = (sc.runner.run(variant, at[k])[1] for k in ("smaller", "larger"))
    absent = _both_cycles(small, large, at)
    if absent is not None:
        return absent
    a, b = small.amplitude["omega1"], large.amplitude["omega1"]
    return {"value": bool(a < b), "note": f"omega1 amplitudes {at['smaller']} {a:.4g}, {at['larger']} {b:.4g}"}


@measure("diverges_from_all", "simulation", eq="Fig. 6")
def diverges_from_all(sc: SimulationClaims, claim: Claim, variant: str) -> dict:
    """Whether a case diverges from every scaling of its initial deviation."""
    at = claim.at
    outs = [sc.runner.run(variant, at["case"], s)[1].outcome for s in at["scales"]]
    return {"value": all(o == "diverges" for o in outs),
            "note": "initial deviations x " + ", ".join(f"{s:g}: {o}" for s, o in zip(at["scales"], outs))}


def _simulated_near_hopf(runner: CaseRunner, variant: str, nf: Mapping, pred: Mapping, tag: str) -> Outcome:
    """Simulate from the normal form's predicted cycle at one eta, long enough to settle."""
    T = np.array(nf["T"])
    runner.cases[tag] = Case(name=tag, figure=None, system="controlled", R=pred["R"], Kc=nf["Kc"],
                             Kn=nf["a"]["Kn"], x0=tuple(T[:, 0] * pred["r"]),
                             t_end=12.0 / max(2 * abs(nf["delta_r"] * pred["eta"]), 1e-6))
    return runner.run(variant, tag)[1]


@measure("nf_amplitude_trend_vs_simulation", "simulation", eq="(63), Figs 11, 12")
def nf_amplitude_trend_vs_simulation(sc: SimulationClaims, claim: Claim, variant: str) -> dict:
    """Eq (63) against direct simulation in the trend the paper claims: the order of the
    amplitude between two figure cases' Kn, and its direction with eta. The quantitative
    difference nearest R0* is measured and reported, not judged (the paper claims none)."""
    at, runner = claim.at, sc.runner
    nf = (sc.normal_forms or {}).get(variant)
    if not nf or nf.get("absent"):
        return {"absent": True, "note": "no normal form (no boundary Hopf point of the controlled system)"}
    small, large = (runner.run(variant, at[k])[1] for k in ("smaller", "larger"))
    absent = _both_cycles(small, large, at)
    if absent is not None:
        return absent
    chi = runner.params["chi"]
    p_small, p_large = (predicted_amplitude(nf, runner.cases[at[k]].R, runner.cases[at[k]].Kn, chi)
                        for k in ("smaller", "larger"))
    if not (np.isfinite(p_small) and np.isfinite(p_large)):
        return {"absent": True, "note": f"eq (63) predicts no cycle at {at['smaller']} or {at['larger']} "
                                        f"(omega1 amplitudes {p_small:.4g}, {p_large:.4g})"}
    order_ok = (p_small < p_large) == (small.amplitude["omega1"] < large.amplitude["omega1"])
    note = (f"Kn order: eq (63) {at['smaller']} {p_small:.4g} vs {at['larger']} {p_large:.4g}, simulated "
            f"{small.amplitude['omega1']:.4g} vs {large.amplitude['omega1']:.4g}")
    preds = sorted((a for a in nf["amplitude_prediction"] if a["r"] is not None), key=lambda a: abs(a["eta"]))
    trend_ok = True
    if len(preds) >= 2:
        outs = [_simulated_near_hopf(runner, variant, nf, pr, f"nf_check_{k}") for k, pr in enumerate(preds[:2])]
        if any(o.outcome != "limit_cycle" for o in outs):
            return {"value": False, "note": note + "; near R0*, simulation gives "
                    + ", ".join(o.outcome for o in outs) + " where eq (63) predicts cycles"}
        sims = [o.amplitude["omega1"] for o in outs]
        pred_up = preds[1]["amplitude_omega1"] > preds[0]["amplitude_omega1"]
        trend_ok = pred_up == (sims[1] > sims[0])
        err = abs(preds[0]["amplitude_omega1"] - sims[0]) / sims[0]
        note += (f"; with eta {preds[0]['eta']:g} -> {preds[1]['eta']:g}: eq (63) "
                 f"{preds[0]['amplitude_omega1']:.4g} -> {preds[1]['amplitude_omega1']:.4g}, simulated "
                 f"{sims[0]:.4g} -> {sims[1]:.4g}; measured, not judged: relative error {err:.3g} at eta = "
                 f"{preds[0]['eta']:g}")
    return {"value": bool(order_ok and trend_ok), "note": note}
