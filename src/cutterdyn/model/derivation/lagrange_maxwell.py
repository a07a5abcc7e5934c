"""The Lagrange–Maxwell equations with a Rayleigh dissipation function, eq (7).

    d/dt(dL/dq̇_j) - dL/dq_j + dF/dq̇_j = Q_j

sympy's ``LagrangesMethod`` has no dissipation argument and does not expose the
intermediate partial derivatives, which the audit needs; hence this small routine.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import sympy as sp

__all__ = ["CoordinateEquation", "apply_lagrange_maxwell"]


@dataclass(frozen=True)
class CoordinateEquation:
    """The Lagrange–Maxwell equation of one generalized coordinate, with its parts.

    Attributes
    ----------
    coordinate : sympy.Expr
        The generalized coordinate q_j(t).
    dL_dqdot, ddt_dL_dqdot, dL_dq, dF_dqdot, force : sympy.Expr
        ∂L/∂q̇_j, d/dt(∂L/∂q̇_j), ∂L/∂q_j, ∂F/∂q̇_j and Q_j.
    """

    coordinate: sp.Expr
    dL_dqdot: sp.Expr
    ddt_dL_dqdot: sp.Expr
    dL_dq: sp.Expr
    dF_dqdot: sp.Expr
    force: sp.Expr

    @property
    def equation(self) -> sp.Eq:
        """The equation ``d/dt(∂L/∂q̇) - ∂L/∂q + ∂F/∂q̇ = Q``."""
        return sp.Eq(self.ddt_dL_dqdot - self.dL_dq + self.dF_dqdot, self.force)

    @property
    def residual(self) -> sp.Expr:
        """Left side minus right side of :attr:`equation`."""
        return sp.expand(self.ddt_dL_dqdot - self.dL_dq + self.dF_dqdot - self.force)


def apply_lagrange_maxwell(
    lagrangian: sp.Expr,
    dissipation: sp.Expr,
    coordinates: Sequence[sp.Expr],
    forces: Sequence[sp.Expr],
    t: sp.Symbol,
) -> list[CoordinateEquation]:
    """Apply the Lagrange–Maxwell equations to every generalized coordinate.

    Parameters
    ----------
    lagrangian : sympy.Expr
        L(q, q̇), written with the coordinates as functions of ``t``.
    dissipation : sympy.Expr
        Rayleigh dissipation function F(q̇).
    coordinates : sequence of sympy.Expr
        Generalized coordinates q_j(t).
    forces : sequence of sympy.Expr
        Generalized forces Q_j (0 where none acts).
    t : sympy.Symbol
        Time.

    Returns
    -------
    list of CoordinateEquation
        One per coordinate, in order.
    """
    if len(coordinates) != len(forces):
        raise ValueError(f"{len(coordinates)} coordinates but {len(forces)} generalized forces")
    result = []
    for q, force in zip(coordinates, forces):
        qdot = q.diff(t)
        dL_dqdot = sp.expand(lagrangian.diff(qdot))
        result.append(
            CoordinateEquation(
                coordinate=q,
                dL_dqdot=dL_dqdot,
                ddt_dL_dqdot=sp.expand(dL_dqdot.diff(t)),
                dL_dq=sp.expand(lagrangian.diff(q)),
                dF_dqdot=sp.expand(dissipation.diff(qdot)),
                force=sp.sympify(force),
            )
        )
    return result
