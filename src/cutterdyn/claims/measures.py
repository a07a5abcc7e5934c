"""The registry of claim measures: what each claim's ``measure`` computes, with one error policy.

A measure is a function ``f(subject, claim, variant) -> {"value": ..., "note": ...}``, registered
under the name the claims data use by :func:`measure`. Its subject is the analysis of the stage
that computes it (a :class:`cutterdyn.linear.analysis.StabilityAnalysis` for the stability
stage, ...). The measures themselves live in ``stability_measures``, ``nonlinear_measures`` and
``simulation_measures``; importing one registers its measures.

The policy, in :func:`evaluate_measure`, the one place a measure is called:

- an unknown measure name is a claims-data error (:class:`cutterdyn.claims.claims.ClaimsError`,
  naming the claim and the field; the schema's list of names is checked against this registry by
  a test, so the config check refuses one before any job);
- a measure that finds the claimed quantity does not exist (no Hopf point in the R range)
  returns ``{"absent": True, "note": ...}``: the claim is not reproduced;
- a measure that cannot be evaluated at this parameter point (no equilibrium found, a
  singular matrix, a failed integration: :data:`NOT_EVALUABLE`) gives ``{"note": "not
  checkable: ..."}``: the claim is not checkable, because of that.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np

from .claims import Claim, ClaimsError

__all__ = ["Measure", "MEASURES", "STAGE_FILES", "NotCheckable", "NOT_EVALUABLE", "measure", "evaluate_measure",
           "claim_values"]


class NotCheckable(RuntimeError):
    """A measure cannot be evaluated here; the message says why."""


#: What a measure may raise when its analysis cannot be carried out at a parameter point.
#: Anything else (a ValueError from a wrong argument, a KeyError) is a defect and propagates.
NOT_EVALUABLE = (NotCheckable, RuntimeError, ArithmeticError, np.linalg.LinAlgError)

#: Each stage's claim values file and the rule that writes it.
STAGE_FILES = {
    "stability": ("results/stability/<scenario>/claim_values.json", "stability"),
    "nonlinear": ("results/nonlinear/<scenario>/claim_values.json", "nonlinear"),
    "simulation": ("results/simulations/<scenario>/claim_values.json", "simulate"),
}


@dataclass(frozen=True)
class Measure:
    """A registered measure: its name, stage, the paper's equations it checks, and its function."""

    name: str
    stage: str
    equation: str
    function: Callable[[Any, Claim, str], dict]

    @property
    def summary(self) -> str:
        """The first line of the function's docstring."""
        return (self.function.__doc__ or "").strip().splitlines()[0] if self.function.__doc__ else ""


#: Every registered measure, by name.
MEASURES: dict[str, Measure] = {}


def measure(name: str, stage: str, eq: str = "") -> Callable[[Callable], Callable]:
    """Register a measure under ``name`` for claims of ``stage`` (``eq``: the paper's equations)."""
    if stage not in STAGE_FILES:
        raise ValueError(f"measure {name!r}: unknown stage {stage!r}")

    def register(fn: Callable) -> Callable:
        if name in MEASURES:
            raise ValueError(f"measure {name!r} is registered twice")
        MEASURES[name] = Measure(name, stage, eq, fn)
        return fn

    return register


def evaluate_measure(claim: Claim, subject: Any, variant: str) -> dict:
    """The value of one claim under one variant, by its registered measure (see the module's policy)."""
    m = MEASURES.get(claim.measure)
    if m is None or m.stage != claim.stage:
        raise ClaimsError(claim.id, "measure", claim.measure,
                          f"is no measure of the {claim.stage} stage" if m else "is not a registered measure")
    try:
        return m.function(subject, claim, variant)
    except NOT_EVALUABLE as exc:
        return {"note": f"not checkable: {exc}"}


def claim_values(claims: Iterable[Claim], stage: str, subject: Any, variants: Sequence[str],
                 skip: Callable[[Claim], Mapping | None] | None = None) -> dict:
    """``{variant: {claim_id: value}}`` for every claim of ``stage``.

    ``skip(claim)`` may return the value of a claim that is not measured (a case the config does
    not run), or None to measure it.
    """
    out: dict = {}
    for v in variants:
        out[v] = {}
        for c in claims:
            if c.stage != stage:
                continue
            given = skip(c) if skip is not None else None
            out[v][c.id] = dict(given) if given is not None else evaluate_measure(c, subject, v)
    return out
