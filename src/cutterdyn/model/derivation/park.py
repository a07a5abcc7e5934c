"""The power-invariant transform of eq (16) and the dq state model it gives.

The transform is applied to the derived three-phase equations themselves (currents
and voltages substituted, voltage equations premultiplied by C), so the dq model is
a consequence of the Lagrange–Maxwell derivation, not a second transcription.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..symbols import STATE_NAMES, abc_functions, param, state, t
from .pmsm import PHASE_SHIFTS, AbcModel, current_functions
from .steps import DerivationStep

__all__ = ["park_matrix", "DqModel", "derive_dq_model"]


def park_matrix(theta: sp.Expr) -> sp.Matrix:
    """Return the power-invariant transform C_3s/2r of eq (16).

    Parameters
    ----------
    theta : sympy.Expr
        Electrical rotor angle.

    Returns
    -------
    sympy.Matrix
        3x3, orthogonal: ``C * C.T == I``. Rows map abc quantities to d, q and 0.
    """
    rows = [
        [sp.cos(theta + s) for s in PHASE_SHIFTS],
        [-sp.sin(theta + s) for s in PHASE_SHIFTS],
        [1 / sp.sqrt(2)] * 3,
    ]
    return sp.sqrt(sp.Rational(2, 3)) * sp.Matrix(rows)


def _simplify_trig(expr: sp.Expr) -> sp.Expr:
    """Cancel the θ1-dependence that the transform removes.

    Expanding the sums of angles and then calling ``trigsimp`` on the small
    per-equation expressions is enough; no general ``simplify`` is needed.
    """
    return sp.trigsimp(sp.expand(sp.expand_trig(sp.expand(expr))))


@dataclass
class DqModel:
    """The dq model of the drive, eq (17) as derived.

    Attributes
    ----------
    equations : list of sympy.Eq
        Voltage equations in d, q, 0 and the two motion equations, in the time
        functions i_d, i_q, θ1, θ2.
    rhs : sympy.Matrix
        Right-hand side of the state equations in (I_d, I_q, alpha, omega1, omega2).
    steps : list of DerivationStep
    """

    equations: list[sp.Eq]
    rhs: sp.Matrix
    steps: list[DerivationStep] = field(default_factory=list)


def derive_dq_model(abc: AbcModel) -> DqModel:
    """Transform the three-phase model with eq (16) and reduce it to state equations.

    Parameters
    ----------
    abc : AbcModel
        Output of :func:`cutterdyn.model.derivation.pmsm.derive_abc_model`.

    Returns
    -------
    DqModel
        With states (I_d, I_q, alpha, omega1, omega2), the zero-sequence current set
        to 0 (star-connected windings, assumption II) and u_d, u_q the dq voltages.
    """
    f = abc_functions()
    th1, th2 = f["theta1"], f["theta2"]
    Cm = park_matrix(th1)
    i_dq0 = sp.Matrix([sp.Function(n, real=True)(t) for n in ("i_d", "i_q", "i_0")])
    u_d, u_q = param("u_d"), param("u_q")
    u_0 = sp.Function("u_0", real=True)(t)
    i_abc = list(current_functions())
    # C is orthogonal, so its inverse is its transpose.
    i_sub = Cm.T * i_dq0
    u_sub = Cm.T * sp.Matrix([u_d, u_q, u_0])

    steps = [DerivationStep("park.matrix", "Power-invariant transform C_3s/2r, eq (16)", Cm)]

    # Currents and their derivatives: substitute the derivatives first.
    di_rules = {ik.diff(t): sk.diff(t) for ik, sk in zip(i_abc, i_sub)}
    i_rules = dict(zip(i_abc, i_sub))
    u_rules = {f[n]: uk for n, uk in zip(("u_a", "u_b", "u_c"), u_sub)}

    def to_dq(expr: sp.Expr) -> sp.Expr:
        return expr.subs(di_rules).subs(i_rules).subs(u_rules)

    # Voltage equations as lhs - u = 0, premultiplied by C.
    volt_res = sp.Matrix([to_dq(eq.lhs - eq.rhs) for eq in abc.equations[:3]])
    volt_dq = [_simplify_trig(e) for e in (Cm * volt_res)]
    mech_res = [_simplify_trig(to_dq(eq.lhs - eq.rhs)) for eq in abc.equations[3:]]
    equations = [sp.Eq(e, 0) for e in volt_dq + mech_res]
    for key, eq in zip(("d", "q", "0", "theta1", "theta2"), equations):
        steps.append(DerivationStep(f"park.{key}", f"Transformed equation ({key})", eq))

    # Reduce: star connection i_0 = 0, then solve for the highest derivatives.
    i0 = i_dq0[2]
    reduced = [e.subs({i0.diff(t): 0, i0: 0}) for e in volt_dq[:2] + mech_res]
    highest = [i_dq0[0].diff(t), i_dq0[1].diff(t), th1.diff(t, 2), th2.diff(t, 2)]
    sol = sp.solve(reduced, highest, dict=True)
    if len(sol) != 1:
        raise RuntimeError(f"dq equations are not uniquely solvable for {highest}: {sol}")
    sol = sol[0]

    I_d, I_q, alpha, w1, w2 = (state(n) for n in STATE_NAMES["original"])
    to_state = {
        th1.diff(t): w1,
        th2.diff(t): w2,
        i_dq0[0]: I_d,
        i_dq0[1]: I_q,
    }

    def reduce(expr: sp.Expr) -> sp.Expr:
        expr = expr.subs(to_state).subs(th2, th1 - alpha)
        expr = sp.expand(expr)
        if expr.has(th1):
            raise RuntimeError(f"rotor angle did not cancel from the dq model: {expr}")
        # Readable form: one factored coefficient per state monomial and input.
        gens = [I_d, I_q, alpha, w1, w2, u_d, u_q]
        terms = sp.collect(expr, gens, evaluate=False)
        return sp.Add(*[sp.factor(c) * m for m, c in terms.items()])

    rhs = sp.Matrix([
        reduce(sol[highest[0]]),
        reduce(sol[highest[1]]),
        w1 - w2,
        reduce(sol[highest[2]]),
        reduce(sol[highest[3]]),
    ])
    steps.append(DerivationStep("dq.state_equations",
                                "State equations in (I_d, I_q, alpha, omega1, omega2)",
                                sp.Eq(sp.Matrix([sp.Symbol(r"\dot{" + n + "}") for n in
                                                 ("I_d", "I_q", r"\alpha", r"\omega_1", r"\omega_2")]),
                                      rhs, evaluate=False)))
    return DqModel(equations=equations, rhs=rhs, steps=steps)
