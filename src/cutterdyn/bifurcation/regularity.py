"""Where a model stops being defined along its branches: the singular places of its equations.

A model is undefined where a denominator of its state equations vanishes, and a model derived
from energies also where its mass matrix ∂²L/∂v² or its rate transform T turns singular
(:class:`cutterdyn.model.derivation.energies.EnergiesModel`'s ``singular_factors``): the
derivation checks them identically and at the parameters' defaults, but a factor that depends
on the continued parameter or on the states may vanish inside the range, where an equilibrium
branch passes it without a word (the transform ``[[mu - 2]]`` continued over μ = 2). Each
factor is evaluated at every point of every equilibrium branch, and over the range where it
depends on the continued parameter alone; a change of sign, or a value that is zero to
rounding, is a place where the model is undefined and the analysis through it is not to be
trusted.

Where a scan along the parameter loses the equilibrium it follows, :func:`explain_lost_branch` says
why: a fold of the picture's branches there, or none (a jump or a pole).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import sympy as sp

from ..model.state_model import StateModel
from ..parameters import with_continued

__all__ = ["SingularFactor", "denominator_factors", "explain_lost_branch", "find_singular_places"]

#: A factor is zero to rounding below this fraction of its largest magnitude on the branch.
_ZERO = 1e-12

#: Points of the range a factor of the continued parameter alone is evaluated at.
_N_GRID = 401


@dataclass(frozen=True)
class SingularFactor:
    """Something of a model that may be singular, and an expression in its states and
    parameters that is zero or infinite where it is.

    Attributes
    ----------
    what : str
        A noun for the message: "the mass matrix ∂²L/∂v²", "the equation of x".
    expression : sympy.Expr
        Its determinant, or the denominator.
    """

    what: str
    expression: sp.Expr


def denominator_factors(model: StateModel) -> list[SingularFactor]:
    """Each distinct denominator of the model's state equations that is not a number.

    A denominator is the base of a power with a negative exponent, so that no equation is
    brought over one denominator (``together`` on a large model is slow).
    """
    seen, out = set(), []
    for name, e in zip(model.state_names, model.rhs):
        for a in sorted(e.atoms(sp.Pow), key=sp.default_sort_key):
            if a.exp.is_negative and not a.base.is_number and a.base not in seen:
                seen.add(a.base)
                out.append(SingularFactor(f"the equation of {name}", a.base))
    return out


def find_singular_places(factors: Sequence[SingularFactor], model: StateModel, p: np.ndarray,
                         branches: Sequence, span: tuple[float, float]) -> list[str]:
    """A warning for each place where a factor is zero or infinite on an equilibrium branch or
    inside ``span``.

    Each factor is split into its irreducible factors (numerator's and denominator's), each
    said once, by the first factor holding it: a double root is then a change of sign, and a
    transform singular at μ = 2 is not said again by the mass matrix it makes singular there.

    Parameters
    ----------
    factors : sequence of SingularFactor
        In the model's states and parameters (a factor in any other symbol is not checked).
    model : StateModel
    p : ndarray
        The parameters, the continued one first (its value is replaced point by point).
    branches : sequence of EquilibriumBranch
        Their points' continued parameter ``R`` and states ``x``.
    span : (float, float)
        The continued parameter's range.

    Returns
    -------
    list of str
        One line per irreducible factor and branch (or the range) where it changes sign or is
        zero to rounding, naming the continued parameter's value or interval.
    """
    states, params = model.states, model.parameters
    name, known, cp = model.parameter_names[0], set(states) | set(params), params[0]
    out, seen = [], set()
    for f in factors:
        if not f.expression.free_symbols <= known:
            continue
        for base in _irreducible(f.expression):
            if base in seen or -base in seen:
                continue
            seen.add(base)
            fn = sp.lambdify([states, params], base, modules="numpy")
            if not base.free_symbols & set(states):
                if cp not in base.free_symbols:
                    continue
                places = [("the range", _range_zero(lambda r: fn(np.zeros(len(states)), with_continued(p, r)),
                                                    span))]
            else:
                places = [(f"branch {b.id}", _sign_change(np.asarray(b.R, float),
                                                          [fn(np.asarray(x, float), with_continued(p, r))
                                                           for r, x in zip(b.R, b.x)]))
                          for b in branches]
            for where, interval in places:
                if interval is None:
                    continue
                lo, hi = interval
                spot = f"{name} = {lo:.6g}" if lo == hi else f"{name} between {lo:.6g} and {hi:.6g}"
                out.append(f"{f.what} is singular on {where} at {spot} (its factor {base} vanishes): the model "
                           "is undefined there, and the analysis through it is not to be trusted")
    return out


def _irreducible(expr: sp.Expr) -> list[sp.Expr]:
    """The irreducible factors of ``expr``'s numerator and denominator that are not numbers (the
    whole numerator or denominator where it is no polynomial: an expression in exponentials is
    not cancelled nor factored, as exp(a V) at rational a are powers of exp(V / lcm), whose
    polynomials blow up: AUTO-07p's demo pla's had not finished in 100 s)."""
    if not expr.is_rational_function(*sorted(expr.free_symbols, key=str)):
        num, den = sp.fraction(sp.together(expr))
        # (each up to its numeric content: 21000 exp(a V) - 21000 is exp(a V) - 1)
        return [f.as_content_primitive()[1] for part in (num, den) for f in sp.Mul.make_args(part) if not f.is_number]
    num, den = sp.fraction(sp.cancel(sp.together(expr)))
    out = []
    for part in (num, den):
        try:
            bases = [b for b, _ in sp.factor_list(part)[1]]
        except (sp.PolynomialError, sp.GeneratorsNeeded, NotImplementedError):
            bases = [part]
        out += [b for b in bases if not b.is_number]
    return out


def _range_zero(fn, span: tuple[float, float]) -> tuple[float, float] | None:
    """Where a function of the continued parameter changes sign on a grid over ``span``, or is
    zero to rounding (a grid point's, or a local minimum of its magnitude refined by Brent)."""
    from scipy.optimize import minimize_scalar

    at = np.linspace(span[0], span[1], _N_GRID)
    values = np.array([np.real(complex(fn(r))) for r in at])
    hit = _sign_change(at, values)
    if hit is not None:
        return hit
    ok = np.isfinite(values)
    if not ok.any():
        return None
    scale = np.max(np.abs(values[ok]))
    mag = np.where(ok, np.abs(values), np.inf)
    for i in range(1, len(at) - 1):
        if mag[i] <= mag[i - 1] and mag[i] <= mag[i + 1]:
            res = minimize_scalar(lambda r: abs(complex(fn(r))), bounds=(at[i - 1], at[i + 1]), method="bounded",
                                  options={"xatol": 1e-12 * max(1.0, abs(at[i]))})
            if res.fun <= _ZERO * scale:
                return float(res.x), float(res.x)
    return None


def _sign_change(at: np.ndarray, values) -> tuple[float, float] | None:
    """The first interval of ``at`` where ``values`` change sign, or a point where they are zero
    to rounding (of their largest finite magnitude)."""
    values = np.real(np.asarray(values, dtype=complex))
    ok = np.isfinite(values)
    if not ok.any():
        return None
    scale = np.max(np.abs(values[ok]))
    for i in range(len(values)):
        if ok[i] and abs(values[i]) <= _ZERO * scale:
            return float(at[i]), float(at[i])
        if i and ok[i] and ok[i - 1] and np.sign(values[i]) != np.sign(values[i - 1]):
            return tuple(sorted((float(at[i - 1]), float(at[i]))))
    return None


def explain_lost_branch(parameter: str, lost: float | None, scanned: tuple[float, float],
                        branches: Sequence) -> list[str]:
    """A warning of where a scan along ``parameter`` lost its equilibrium (none where ``lost`` is
    None), and why: at a fold (LP) of the equilibrium ``branches`` within 2 % of the range
    ``scanned``, where the branch turns back and the scan has nothing past it to follow (the
    picture's arclength branches go on); else a jump or a pole."""
    if lost is None:
        return []
    near = [sp for b in branches for sp in b.special
            if sp.type == "LP" and abs(sp.R - lost) <= 0.02 * (scanned[1] - scanned[0])]
    why = (f"the branch folds back at {parameter} = {min(near, key=lambda sp: abs(sp.R - lost)).R:.10g}" if near
           else "no branch of the picture folds there: a jump or a pole")
    return [f"the equilibrium through the seed is lost at {parameter} = {lost:.6g} ({why}): its crossings are "
            f"those in [{scanned[0]:g}, {scanned[1]:.6g}]; the bifurcation picture follows every branch past it"]
