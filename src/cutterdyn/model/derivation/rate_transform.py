"""The transform of a model's rates, v' = T v, and the cancellation of the angle it removes.

``park: <angle>`` is the power-invariant transform of eq (16) (:func:`park.park_matrix`);
``matrix:`` any T of expressions in the coordinates and parameters, invertible identically and at
the parameters' default values. A rotating T leaves sines and cosines of its angle that must
cancel from the transformed equations, as they do from eq (17).
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np
import sympy as sp

from ..expressions import LawError, parse_law_expression
from ..symbols import symbol
from .park import park_matrix

__all__ = ["cancel_angles", "inverse_of", "transform_matrix"]


def cancel_angles(expr: sp.Expr) -> sp.Expr:
    """Expand, and cancel the angles a rotating transform removes (as for eq (17)).

    Sums of angles are expanded; each angle's sin and cos become two symbols s, c and every s**k
    is reduced by s**2 = 1 − c**2: a polynomial identity in sin and cos then cancels exactly, far
    faster than ``trigsimp`` (which the derivation of eq (17) uses on its fixed five rows).
    """
    expr = sp.expand(expr)
    if not expr.has(sp.sin, sp.cos):
        return expr
    expr = sp.expand(sp.expand_trig(expr))
    angles = {f.args[0] for f in expr.atoms(sp.sin, sp.cos)}
    back = {}
    for th in sorted(angles, key=sp.default_sort_key):
        s_, c_ = sp.Dummy("s"), sp.Dummy("c")
        expr = expr.xreplace({sp.sin(th): s_, sp.cos(th): c_})
        expr = sp.expand(expr.replace(lambda e: e.is_Pow and e.base == s_ and e.exp.is_Integer and e.exp >= 2,
                                      lambda e: s_ ** (e.exp % 2) * (1 - c_**2) ** (e.exp // 2)))
        back.update({s_: sp.sin(th), c_: sp.cos(th)})
    return expr.xreplace(back)


def inverse_of(T: sp.Matrix) -> sp.Matrix:
    """T^-1: its transpose where T is orthogonal (Park's), else sympy's inverse, simplified."""
    if all(sp.cancel(sp.together(cancel_angles(e))) == 0 for e in T * T.T - sp.eye(T.rows)):
        return T.T
    return sp.simplify(T.inv())


def transform_matrix(tr: Mapping, key: str, n: int, coords: Sequence[str], defaults: Mapping[str, float]
                     ) -> sp.Matrix:
    """T of ``transform``: ``park: <angle>`` (eq (16)) or ``matrix:`` (n×n, invertible).

    Raises
    ------
    LawError
        Neither or both forms, a Park angle that is no coordinate or not three rates, a matrix
        of the wrong shape, or one that is not invertible (identically, or at the defaults).
    """
    if ("park" in tr) == ("matrix" in tr):
        raise LawError(key, sorted(tr), "must give one of park: (an angle) and matrix: (rows of expressions)")
    if "park" in tr:
        if tr["park"] not in coords:
            raise LawError(f"{key}.park", tr["park"], "is no coordinate (the coordinates: " + ", ".join(coords) + ")")
        if n != 3:
            raise LawError(f"{key}.rates", n, "the Park transform takes three rates (a, b, c)")
        return park_matrix(symbol(tr["park"]))
    rows = tr["matrix"]
    if not isinstance(rows, list) or len(rows) != n or any(not isinstance(r, list) or len(r) != n for r in rows):
        raise LawError(f"{key}.matrix", rows, f"must be {n} rows of {n} expressions (one per rate transformed)")
    names = set(coords) | set(defaults)
    T = sp.Matrix([[parse_law_expression(str(e), f"{key}.matrix[{i}][{j}]", names, tuple(coords))
                    for j, e in enumerate(r)] for i, r in enumerate(rows)])
    det = sp.simplify(T.det())
    if det == 0:
        raise LawError(f"{key}.matrix", rows, "is not invertible (its determinant is identically 0)")
    # At the defaults, with the angles at random values: a T singular there is no transform either.
    rng = np.random.default_rng(0)
    at = {symbol(p): sp.Float(v) for p, v in defaults.items()}
    at.update({symbol(c): sp.Float(rng.uniform(0.1, 3.0)) for c in coords})
    value = complex(det.xreplace(at).evalf())
    scale = max(1.0, float(np.prod([max(abs(complex(e.xreplace(at).evalf())) for e in T.row(i)) for i in range(n)])))
    if abs(value) <= 1e-12 * scale:
        raise LawError(f"{key}.matrix", rows, f"is not invertible at the parameters' default values (det = "
                                              f"{value.real:.3g})")
    return T
