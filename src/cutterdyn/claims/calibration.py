"""Calibration: infer parameters the paper does not give (or gives inconsistently)
from the numbers it reports.

Bounded least squares over any subset of parameters against any subset of the
stability claims, from several deterministic starts. Residuals are in units of each
target's tolerance, so ``|r| <= 1`` means the target would be judged reproduced. The
fitted targets are kept apart from the held-out claims, for which the fitted model's
prediction is reported beside the paper's value.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import numpy as np

from ..linear.analysis import StabilityAnalysis
from ..linear.settings import StabilitySettings
from . import stability_measures  # noqa: F401 - registers the measures a calibration fits
from .claims import Claim, judge_claim
from .fitting import fit_conditioning, fit_multistart
from .measures import evaluate_measure

__all__ = ["CalibrationSpec", "CalibrationResult", "calibrate", "admissibility", "PENALTY", "default_analysis_factory",
           "ADMISSIBLE_BOUNDS", "calibration_spec", "COMPARISON_COLUMNS", "comparison_rows"]

#: Residual (in tolerances) given to a target whose quantity does not exist at a trial point.
PENALTY = 1e6


@dataclass(frozen=True)
class CalibrationSpec:
    """What to fit, to what, and how.

    Attributes
    ----------
    name, variant : str
    free : dict
        ``{parameter: (lower, upper)}``.
    targets : sequence of Claim
        Fitted claims (stability-stage, numeric).
    held_out : sequence of Claim
        Claims predicted, not fitted.
    starts : int
        Number of starts (the base values first, then a Latin hypercube).
    seed : int
    target_values : dict, optional
        ``{claim_id: value}`` replacing the paper's values (used to test recovery).
    admissible_only : bool
        Restrict bounds to physically admissible values (C >= 0, gamma <= 0).
    """

    name: str
    variant: str
    free: Mapping[str, tuple[float, float]]
    targets: Sequence[Claim]
    held_out: Sequence[Claim] = ()
    starts: int = 8
    seed: int = 0
    target_values: Mapping[str, float] = field(default_factory=dict)
    admissible_only: bool = False

    def target_value(self, claim: Claim) -> float:
        """The value a target is fitted to."""
        return float(self.target_values.get(claim.id, claim.paper_value))

    def bounds(self) -> dict[str, tuple[float, float]]:
        """Bounds, intersected with the admissible set when requested."""
        out = {k: (float(lo), float(hi)) for k, (lo, hi) in self.free.items()}
        if self.admissible_only:
            for name, (lo, hi) in ADMISSIBLE_BOUNDS.items():
                if name in out:
                    a, b = max(out[name][0], lo), min(out[name][1], hi)
                    if a >= b:
                        raise ValueError(f"calibration {self.name}: bounds of {name} exclude every admissible value")
                    out[name] = (a, b)
        return out


#: Admissible ranges: non-negative shaft damping; linear friction that dissipates
#: (the friction torque enters the θ2 equation as +γ ω2, so dissipation needs γ <= 0).
ADMISSIBLE_BOUNDS = {"C": (0.0, np.inf), "gamma": (-np.inf, 0.0)}


def admissibility(params: Mapping[str, float]) -> dict[str, bool]:
    """Physical admissibility checks of a parameter set."""
    return {
        "C >= 0 (shaft damping dissipates)": params["C"] >= 0,
        "gamma <= 0 (linear friction dissipates)": params["gamma"] <= 0,
        "R, L, K, J1, J2, psi_f > 0": all(params[k] > 0 for k in ("R", "L", "K", "J1", "J2", "psi_f")),
        "L > H (positive dq inductance)": params["L"] > params["H"],
    }


@dataclass
class CalibrationResult:
    """The best fit and what it says."""

    spec: CalibrationSpec
    fitted: dict[str, float]
    parameters: dict[str, float]
    targets: dict[str, dict]
    held_out: dict[str, dict]
    admissible: bool
    admissibility: dict[str, bool]
    conditioning: dict
    cost: float
    starts: list[dict]

    def to_json(self) -> dict:
        """The ``fit.json`` content (keys free, fitted, targets, held_out, admissible, conditioning)."""
        return {
            "name": self.spec.name,
            "variant": self.spec.variant,
            "free": {k: list(v) for k, v in self.spec.bounds().items()},
            "fitted": self.fitted,
            "targets": self.targets,
            "held_out": self.held_out,
            "admissible": self.admissible,
            "admissibility": self.admissibility,
            "admissible_only": self.spec.admissible_only,
            "conditioning": self.conditioning,
            "cost": self.cost,
            "max_abs_residual": max((abs(t["residual"]) for t in self.targets.values()), default=0.0),
            # A fit that ends on a bound was stopped by the bound, not by the data.
            "at_bound": sorted(n for n, v in self.fitted.items()
                               if np.isclose(v, self.spec.bounds()[n][0], rtol=1e-9, atol=0)
                               or np.isclose(v, self.spec.bounds()[n][1], rtol=1e-9, atol=0)),
            "starts": self.starts,
        }


def _residual_fn(analysis_for: Callable[[dict], StabilityAnalysis], base: Mapping[str, float],
                 spec: CalibrationSpec, names: list[str], lo: np.ndarray, hi: np.ndarray):
    def params_of(u: np.ndarray) -> dict:
        p = dict(base)
        p.update(dict(zip(names, lo + u * (hi - lo))))
        return p

    def residuals(u: np.ndarray) -> np.ndarray:
        sa = analysis_for(params_of(u))
        r = []
        for c in spec.targets:
            v = evaluate_measure(c, sa, spec.variant)
            if v.get("absent") or v.get("value") is None or not np.isfinite(float(v["value"])):
                r.append(PENALTY)
            else:
                r.append((float(v["value"]) - spec.target_value(c)) / c.abs_tolerance())
        return np.array(r)

    return residuals, params_of


def calibrate(spec: CalibrationSpec, base: Mapping[str, float],
              analysis_for: Callable[[dict], StabilityAnalysis]) -> CalibrationResult:
    """Fit the free parameters of ``spec`` to its targets.

    Parameters
    ----------
    spec : CalibrationSpec
    base : mapping
        Parameters of the base scenario (the values of everything not free).
    analysis_for : callable
        ``params -> StabilityAnalysis`` (lets callers share the lambdified models).

    Returns
    -------
    CalibrationResult
    """
    bounds = spec.bounds()
    names = sorted(bounds)
    lo = np.array([bounds[n][0] for n in names])
    hi = np.array([bounds[n][1] for n in names])
    if not np.all(np.isfinite(lo)) or not np.all(np.isfinite(hi)):
        raise ValueError(f"calibration {spec.name}: every free parameter needs finite bounds")
    residuals, params_of = _residual_fn(analysis_for, base, spec, names, lo, hi)

    u_base = np.clip((np.array([base[n] for n in names]) - lo) / (hi - lo), 0.0, 1.0)
    best, starts, runs = fit_multistart(residuals, u_base, spec.starts, spec.seed)
    params = params_of(best.x)
    fitted = {n: float(params[n]) for n in names}

    sa = analysis_for(params)
    targets = {}
    for c, r in zip(spec.targets, residuals(best.x)):
        v = evaluate_measure(c, sa, spec.variant)
        targets[c.id] = {"target": spec.target_value(c), "model": v.get("value"),
                         "residual": float(r), "tolerance": c.abs_tolerance(),
                         "within_tolerance": bool(abs(r) <= 1.0)}
    held = {}
    for c in spec.held_out:
        v = evaluate_measure(c, sa, spec.variant)
        _, verdict, note = judge_claim(c, v)
        # The full-precision value (a machine-readable result); rounding is the report's job.
        held[c.id] = {"paper": c.paper_value, "model": None if v.get("absent") else v.get("value"),
                      "verdict": verdict, "note": note}

    checks = admissibility(params)
    return CalibrationResult(
        spec=spec, fitted=fitted, parameters=params, targets=targets, held_out=held,
        admissible=bool(all(checks.values())), admissibility={k: bool(v) for k, v in checks.items()},
        conditioning=fit_conditioning(residuals, best.x, names, lo, hi, fitted),
        cost=float(best.cost),
        starts=[{"start": [float(v) for v in (lo + u0 * (hi - lo))], "cost": float(s.cost),
                 "fitted": [float(v) for v in (lo + s.x * (hi - lo))]} for u0, s in zip(starts, runs)],
    )


def default_analysis_factory(linear_models, settings: StabilitySettings) -> Callable[[dict], StabilityAnalysis]:
    """``params -> StabilityAnalysis`` sharing one set of lambdified models."""
    return lambda params: StabilityAnalysis(linear_models, params, settings)


def calibration_spec(name: str, spec: Mapping, claims: Sequence[Claim]) -> CalibrationSpec:
    """A calibration's :class:`CalibrationSpec` from its config entry (with ``variant`` set):
    its targets and held-out claims by id, by default every other stability claim held out."""
    by_id = {c.id: c for c in claims}
    targets = [by_id[c] for c in spec["targets"]]
    if "held_out" in spec:
        held = [by_id[c] for c in spec["held_out"]]
    else:
        held = [c for c in by_id.values() if c.stage == "stability" and c.id not in spec["targets"]]
    return CalibrationSpec(
        name=name, variant=spec["variant"], free={k: tuple(v) for k, v in spec["free"].items()},
        targets=targets, held_out=held, starts=int(spec.get("starts", 8)), seed=int(spec.get("seed", 0)),
        admissible_only=bool(spec.get("admissible_only", False)),
    )


COMPARISON_COLUMNS = ("calibration", "variant", "free", "targets", "cost", "max_abs_residual",
                      "targets_within_tolerance", "n_targets", "held_out_reproduced", "n_held_out", "admissible",
                      "pinned", "fitted")


def comparison_rows(fits: Sequence[Mapping]) -> list[dict]:
    """One row of ``comparison.csv`` per fit (``fit.json``): free set, fit quality,
    admissibility, held-out verdicts."""
    rows = []
    for f in fits:
        held = f["held_out"].values()
        rows.append({
            "calibration": f["name"], "variant": f["variant"], "free": " ".join(sorted(f["free"])),
            "targets": " ".join(sorted(f["targets"])), "cost": f["cost"],
            "max_abs_residual": f["max_abs_residual"],
            "targets_within_tolerance": sum(t["within_tolerance"] for t in f["targets"].values()),
            "n_targets": len(f["targets"]),
            "held_out_reproduced": sum(h["verdict"] == "reproduced" for h in held),
            "n_held_out": len(f["held_out"]), "admissible": f["admissible"],
            "pinned": " ".join(f["conditioning"]["pinned"]),
            "fitted": " ".join(f"{k}={v:.6g}" for k, v in sorted(f["fitted"].items())),
        })
    return rows
