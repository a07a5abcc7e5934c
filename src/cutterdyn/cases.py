"""Running the figure cases of one scenario, and the values of the simulation claims."""

from __future__ import annotations

from typing import Iterable, Mapping, Sequence

import numpy as np

from .batch import compiled_rhs, integrate_trajectory, stable_step
from .claims import Claim
from .linear import linear_model, nearest_equilibrium, parameter_vector
from .model import StateModel
from .simulation import Case, Outcome, SimulationSettings, Trajectory, classify, envelope_rate

__all__ = ["CaseRunner", "SUMMARY_COLUMNS"]

SUMMARY_COLUMNS = ("case", "figure", "variant", "system", "R", "Kc", "Kn", "outcome", "amplitude_omega1",
                   "period", "t_diverge", "envelope_rate", "amplitude_I_q", "amplitude_alpha", "amplitude_omega2",
                   "note")


class CaseRunner:
    """Simulate and classify the figure cases of one scenario (results cached).

    Parameters
    ----------
    models : mapping
        ``{(variant, system): StateModel}``.
    params : mapping
        The scenario's parameters.
    cases : mapping
        ``{name: Case}``.
    settings : SimulationSettings
    """

    def __init__(self, models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                 cases: Mapping[str, Case], settings: SimulationSettings):
        self.models = models
        self.params = dict(params)
        self.cases = dict(cases)
        self.settings = settings
        self._runs: dict = {}

    def vector(self, case: Case) -> np.ndarray:
        over = {"R": case.R}
        if case.system == "controlled":
            over.update(Kc=case.Kc, Kn=case.Kn)
        return parameter_vector(self.params, **over)

    def equilibrium(self, variant: str, case: Case) -> np.ndarray:
        """The equilibrium the case's deviations are taken from (the one nearest the origin)."""
        x = nearest_equilibrium(linear_model(self.models[(variant, case.system)]), self.vector(case))
        if x is None:
            raise ValueError(f"case {case.name}: no equilibrium")
        return x

    def run(self, variant: str, name: str, scale: float = 1.0) -> tuple[Trajectory, Outcome]:
        """Simulate one case (initial deviation scaled by ``scale``) and classify it."""
        key = (variant, name, scale)
        if key not in self._runs:
            case = self.cases[name]
            model = self.models[(variant, case.system)]
            p, x_eq = self.vector(case), self.equilibrium(variant, case)
            h = stable_step(linear_model(model).jacobian(x_eq, p), self.settings.h)
            traj = integrate_trajectory(compiled_rhs(model), x_eq + np.array(case.x0) * scale, p, x_eq,
                                        case.t_end, h, self.settings.bound, self.settings.n_out)
            self._runs[key] = (traj, classify(traj, self.models[(variant, case.system)].state_names, self.settings))
        return self._runs[key]

    def summary_row(self, variant: str, name: str) -> dict:
        case = self.cases[name]
        traj, out = self.run(variant, name)
        row = {"case": name, "figure": case.figure, "variant": variant, "system": case.system, "R": case.R,
               "Kc": case.Kc, "Kn": case.Kn, "outcome": out.outcome, "period": out.period,
               "t_diverge": out.t_diverge, "envelope_rate": envelope_rate(traj, self.settings), "note": out.note}
        for s in ("I_q", "alpha", "omega1", "omega2"):
            row[f"amplitude_{s}"] = out.amplitude.get(s) if out.outcome == "limit_cycle" else None
        return row

    # -- claims -----------------------------------------------------------------------
    def measure(self, claim: Claim, variant: str, normal_form: Mapping | None = None) -> dict:
        at, m = claim.at, claim.measure
        if m == "case_outcome":
            _, out = self.run(variant, at["case"])
            return {"value": out.outcome, "note": out.note}
        if m == "amplitude_order":
            small, large = (self.run(variant, at[k])[1] for k in ("smaller", "larger"))
            if small.outcome != "limit_cycle" or large.outcome != "limit_cycle":
                return {"absent": True, "note": f"{at['smaller']}: {small.outcome}, {at['larger']}: {large.outcome} "
                                                "(both must be limit cycles)"}
            a, b = small.amplitude["omega1"], large.amplitude["omega1"]
            return {"value": bool(a < b), "note": f"omega1 amplitudes {at['smaller']} {a:.4g}, {at['larger']} {b:.4g}"}
        if m == "diverges_from_all":
            outs = [self.run(variant, at["case"], s)[1].outcome for s in at["scales"]]
            return {"value": all(o == "diverges" for o in outs),
                    "note": "initial deviations x " + ", ".join(f"{s:g}: {o}" for s, o in zip(at["scales"], outs))}
        if m == "nf_amplitude_trend_vs_simulation":
            return self._amplitude_trend(variant, at, normal_form)
        raise ValueError(f"claim {claim.id}: unknown measure {m!r}")

    def _simulated_near_hopf(self, variant: str, nf: Mapping, pred: Mapping, tag: str) -> Outcome:
        """Simulate from the normal form's predicted cycle at one eta, long enough to settle."""
        T = np.array(nf["T"])
        self.cases[tag] = Case(name=tag, figure=None, system="controlled", R=pred["R"], Kc=nf["Kc"],
                               Kn=nf["a"]["Kn"], x0=tuple(T[:, 0] * pred["r"]),
                               t_end=12.0 / max(2 * abs(nf["delta_r"] * pred["eta"]), 1e-6))
        return self.run(variant, tag)[1]

    def _amplitude_trend(self, variant: str, at: Mapping, nf: Mapping | None) -> dict:
        """Eq (63) against direct simulation in the trend the paper claims: the order of the
        amplitude between two figure cases' Kn, and its direction with eta. The quantitative
        difference nearest R0* is measured and reported, not judged (the paper claims none)."""
        import sympy as sp

        if not nf or nf.get("absent"):
            return {"absent": True, "note": "no normal form (no boundary Hopf point of the controlled system)"}
        small, large = (self.run(variant, at[k])[1] for k in ("smaller", "larger"))
        if small.outcome != "limit_cycle" or large.outcome != "limit_cycle":
            return {"absent": True, "note": f"{at['smaller']}: {small.outcome}, {at['larger']}: {large.outcome} "
                                            "(both must be limit cycles)"}
        a_expr = sp.sympify(nf["a"]["expression"]).subs(sp.Symbol("chi"), self.params["chi"])

        def eq63(case: Case) -> float:
            a = float(a_expr.subs(sp.Symbol("Kn"), case.Kn))
            r2 = -nf["delta_r"] * (case.R - nf["R0"]) / a
            return float(np.sqrt(r2) * nf["omega1_per_unit_r"]) if r2 > 0 else float("nan")

        p_small, p_large = eq63(self.cases[at["smaller"]]), eq63(self.cases[at["larger"]])
        if not (np.isfinite(p_small) and np.isfinite(p_large)):
            return {"absent": True, "note": f"eq (63) predicts no cycle at {at['smaller']} or {at['larger']} "
                                            f"(omega1 amplitudes {p_small:.4g}, {p_large:.4g})"}
        order_ok = (p_small < p_large) == (small.amplitude["omega1"] < large.amplitude["omega1"])
        note = (f"Kn order: eq (63) {at['smaller']} {p_small:.4g} vs {at['larger']} {p_large:.4g}, simulated "
                f"{small.amplitude['omega1']:.4g} vs {large.amplitude['omega1']:.4g}")
        preds = sorted((a for a in nf["amplitude_prediction"] if a["r"] is not None), key=lambda a: abs(a["eta"]))
        trend_ok = True
        if len(preds) >= 2:
            outs = [self._simulated_near_hopf(variant, nf, pr, f"nf_check_{k}") for k, pr in enumerate(preds[:2])]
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

    def claim_values(self, claims: Iterable[Claim], variants: Sequence[str],
                     normal_forms: Mapping[str, Mapping] | None = None) -> dict:
        out: dict = {}
        for v in variants:
            out[v] = {}
            for c in claims:
                if c.stage != "simulation":
                    continue
                if c.at.get("case") and c.at["case"] not in self.cases:
                    out[v][c.id] = {"note": f"case {c.at['case']!r} is not configured"}
                    continue
                try:
                    out[v][c.id] = self.measure(c, v, (normal_forms or {}).get(v))
                except (ValueError, RuntimeError) as exc:
                    out[v][c.id] = {"absent": True, "note": str(exc)}
        return out
