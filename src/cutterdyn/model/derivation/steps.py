"""A record of one derivation step, and its export to LaTeX and sympy's srepr."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy as sp

from ..symbols import latex

__all__ = ["DerivationStep", "export_steps", "to_latex"]


@dataclass(frozen=True)
class DerivationStep:
    """One intermediate result of the derivation.

    Attributes
    ----------
    key : str
        Stable identifier, e.g. ``"lagrangian"`` or ``"lm.theta1.dL_dq"``.
    title : str
        One-line human title.
    expr : sympy.Basic
        The sympy object (expression, equation or matrix).
    """

    key: str
    title: str
    expr: sp.Basic


def to_latex(expr: sp.Basic) -> str:
    """Return LaTeX for an expression, with time functions printed without ``(t)``."""
    funcs = {f: sp.Symbol(f.func.__name__) for f in expr.atoms(sp.core.function.AppliedUndef)}
    derivs = {}
    for d in expr.atoms(sp.Derivative):
        base = d.expr
        if isinstance(base, sp.core.function.AppliedUndef):
            order = sum(count for _, count in d.variable_count)
            name = base.func.__name__
            derivs[d] = sp.Symbol(r"\dot{" + latex(sp.Symbol(name)) + "}" if order == 1
                                  else r"\ddot{" + latex(sp.Symbol(name)) + "}")
    cleaned = expr.xreplace(derivs).xreplace(funcs)
    return latex(cleaned)


def export_steps(steps: list[DerivationStep]) -> list[dict[str, Any]]:
    """Export steps as JSON-ready dicts with LaTeX and a machine-readable srepr.

    Parameters
    ----------
    steps : list of DerivationStep

    Returns
    -------
    list of dict
        Keys ``key``, ``title``, ``latex``, ``srepr``; ``sympy.sympify(srepr)``
        rebuilds the object exactly, its Dummies (if any) numbered 1, 2, ... so that every
        run writes the same text.
    """
    exprs = _numbered_dummies([s.expr for s in steps])
    return [
        {"key": s.key, "title": s.title, "latex": to_latex(s.expr), "srepr": sp.srepr(e)}
        for s, e in zip(steps, exprs)
    ]


def _numbered_dummies(exprs: list[sp.Basic]) -> list[sp.Basic]:
    """``exprs`` with each Dummy renumbered 1, 2, ... in the order the derivation made them.

    sympy starts a process's Dummy indices at a random number, and ``srepr`` prints them:
    without this, a derivation that uses Dummies (a model by its energies) would write a
    different file on every run. The same Dummy keeps one number across all the steps."""
    dummies = sorted(set().union(*(e.atoms(sp.Dummy) for e in exprs)), key=lambda d: d.dummy_index)
    if not dummies:
        return exprs
    # The assumptions as given (what srepr prints), not every one they imply.
    renamed = {d: sp.Dummy(d.name, dummy_index=k, **d._assumptions_orig) for k, d in enumerate(dummies, 1)}
    return [e.xreplace(renamed) for e in exprs]
