"""Energies and dissipation of the PMSM + elastic shaft, eqs (1)–(6), and the
three-phase model obtained from them by the Lagrange–Maxwell equations.

Assumptions (the paper's): equal phase self-inductances L_a = L_b = L_c = L and
resistances R_a = R_b = R_c = R, one pole pair (the electrical angle is θ1), the
friction of eq (6) and the load acting on θ2 as generalized forces (Table 1).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..symbols import abc_functions, current_functions, param, t
from .lagrange_maxwell import CoordinateEquation, apply_lagrange_maxwell
from .steps import DerivationStep

__all__ = ["Energies", "AbcModel", "build_energies", "derive_abc_model", "abc_state_equations",
           "current_functions", "charge_to_current", "PHASE_SHIFTS"]

#: Angular offsets of the phases a, b, c.
PHASE_SHIFTS = (sp.Integer(0), -2 * sp.pi / 3, 2 * sp.pi / 3)


@dataclass(frozen=True)
class Energies:
    """Energies, dissipation and generalized forces of eqs (1)–(6) and Table 1."""

    kinetic: sp.Expr          # E, eq (1)
    magnetic_stator: sp.Expr  # W_H1, eq (2)
    magnetic_rotor: sp.Expr   # W_H2, eq (2)
    potential: sp.Expr        # V, eq (3)
    dissipation: sp.Expr      # F, eq (5)
    friction: sp.Expr         # f(θ̇2), eq (6)
    coordinates: tuple[sp.Expr, ...]
    forces: tuple[sp.Expr, ...]

    @property
    def lagrangian(self) -> sp.Expr:
        """L = E + W_H - V, eq (4)."""
        return self.kinetic + self.magnetic_stator + self.magnetic_rotor - self.potential

    @property
    def stored_energy(self) -> sp.Expr:
        """Total stored energy E + W_H1 + V (the PM coupling term stores none)."""
        return self.kinetic + self.magnetic_stator + self.potential


def build_energies() -> Energies:
    """Build the energies of eqs (1)–(6) in the generalized coordinates of Table 1.

    Returns
    -------
    Energies
        With the charges e_a, e_b, e_c and the angles θ1, θ2 as functions of time.
    """
    f = abc_functions()
    e = [f["e_a"], f["e_b"], f["e_c"]]
    th1, th2 = f["theta1"], f["theta2"]
    i = [ej.diff(t) for ej in e]
    w1, w2 = th1.diff(t), th2.diff(t)
    L, H, K, J1, J2, psi_f, R, C = (param(n) for n in ("L", "H", "K", "J1", "J2", "psi_f", "R", "C"))
    kappa, gamma, chi, T_L = (param(n) for n in ("kappa", "gamma", "chi", "T_L"))

    kinetic = J1 * w1**2 / 2 + J2 * w2**2 / 2
    magnetic_stator = (
        sum(L * ij**2 / 2 for ij in i) + H * (i[0] * i[1] + i[1] * i[2] + i[0] * i[2])
    )
    magnetic_rotor = sum(ij * psi_f * sp.cos(th1 + s) for ij, s in zip(i, PHASE_SHIFTS))
    potential = K * (th1 - th2) ** 2 / 2
    dissipation = sum(R * ij**2 / 2 for ij in i) + C * (w1 - w2) ** 2 / 2
    friction = kappa + gamma * w2 + chi * w2**2
    forces = (f["u_a"], f["u_b"], f["u_c"], sp.Integer(0), T_L + friction)
    return Energies(
        kinetic=kinetic,
        magnetic_stator=magnetic_stator,
        magnetic_rotor=magnetic_rotor,
        potential=potential,
        dissipation=dissipation,
        friction=friction,
        coordinates=(e[0], e[1], e[2], th1, th2),
        forces=forces,
    )


@dataclass
class AbcModel:
    """The three-phase model: eqs (9)–(13) as derived.

    Attributes
    ----------
    energies : Energies
    lagrange_maxwell : list of CoordinateEquation
        One per coordinate, in the charge form.
    equations : list of sympy.Eq
        The same equations with the charges' rates written as the currents i_a, i_b, i_c.
    steps : list of DerivationStep
    """

    energies: Energies
    lagrange_maxwell: list[CoordinateEquation]
    equations: list[sp.Eq]
    steps: list[DerivationStep] = field(default_factory=list)


def charge_to_current(expr: sp.Basic) -> sp.Basic:
    """Replace ė_k by i_k and ë_k by di_k/dt in an expression."""
    f = abc_functions()
    rules = {}
    for name, i_k in zip(("e_a", "e_b", "e_c"), current_functions()):
        rules[f[name].diff(t, 2)] = i_k.diff(t)
        rules[f[name].diff(t)] = i_k
    # Replace the second derivatives first: they contain the first.
    expr = expr.subs({k: v for k, v in rules.items() if k.derivative_count == 2})
    return expr.subs({k: v for k, v in rules.items() if k.derivative_count == 1})


def derive_abc_model() -> AbcModel:
    """Apply the Lagrange–Maxwell equations (7) to the energies of eqs (1)–(6).

    Returns
    -------
    AbcModel
        The five equations of the three-phase model, with every intermediate step.
    """
    en = build_energies()
    lm = apply_lagrange_maxwell(en.lagrangian, en.dissipation, en.coordinates, en.forces, t)
    steps = [
        DerivationStep("energy.kinetic", "Kinetic energy E, eq (1)", charge_to_current(en.kinetic)),
        DerivationStep("energy.magnetic_stator", "Stator magnetic energy W_H1, eq (2)",
                       charge_to_current(en.magnetic_stator)),
        DerivationStep("energy.magnetic_rotor", "Rotor-flux magnetic energy W_H2, eq (2)",
                       charge_to_current(en.magnetic_rotor)),
        DerivationStep("energy.potential", "Shaft potential energy V, eq (3)", en.potential),
        DerivationStep("lagrangian", "Lagrangian L = E + W_H - V, eq (4)", charge_to_current(en.lagrangian)),
        DerivationStep("dissipation", "Dissipation function F, eq (5)", charge_to_current(en.dissipation)),
        DerivationStep("friction", "Friction torque f, eq (6)", en.friction),
    ]
    labels = ("e_a", "e_b", "e_c", "theta1", "theta2")
    equations = []
    for label, ce in zip(labels, lm):
        parts = (
            ("dL_dqdot", "∂L/∂q̇", ce.dL_dqdot),
            ("ddt_dL_dqdot", "d/dt(∂L/∂q̇)", ce.ddt_dL_dqdot),
            ("dL_dq", "∂L/∂q", ce.dL_dq),
            ("dF_dqdot", "∂F/∂q̇", ce.dF_dqdot),
            ("force", "Q", ce.force),
        )
        for key, name, expr in parts:
            steps.append(DerivationStep(f"lm.{label}.{key}", f"{name} for q = {label}",
                                        charge_to_current(expr)))
        eq = charge_to_current(ce.equation)
        equations.append(eq)
        steps.append(DerivationStep(f"lm.{label}.equation",
                                    f"Lagrange–Maxwell equation (7) for q = {label}", eq))
    return AbcModel(energies=en, lagrange_maxwell=lm, equations=equations, steps=steps)


def abc_state_equations(abc: AbcModel) -> tuple[list[sp.Symbol], sp.Matrix]:
    """Solve the three-phase model for its highest derivatives: first-order form.

    Returns
    -------
    states : list of sympy.Symbol
        ``i_a, i_b, i_c, theta1, theta2, omega1, omega2``.
    rhs : sympy.Matrix
        Their time derivatives; the phase voltages ``u_a, u_b, u_c`` remain as
        the time functions of :func:`cutterdyn.model.symbols.abc_functions`.
    """
    f = abc_functions()
    th1, th2 = f["theta1"], f["theta2"]
    currents = current_functions()
    highest = [i.diff(t) for i in currents] + [th1.diff(t, 2), th2.diff(t, 2)]
    sol = sp.solve(abc.equations, highest, dict=True)
    if len(sol) != 1:
        raise RuntimeError("the three-phase model is not uniquely solvable for its highest derivatives")
    names = ("i_a", "i_b", "i_c", "theta1", "theta2", "omega1", "omega2")
    syms = [sp.Symbol(n, real=True) for n in names]
    to_sym = {th1.diff(t): syms[5], th2.diff(t): syms[6]}
    to_sym.update(dict(zip(currents, syms[:3])))
    to_sym.update({th1: syms[3], th2: syms[4]})
    rhs = [sol[0][h].subs(to_sym) for h in highest]
    rhs = sp.Matrix([rhs[0], rhs[1], rhs[2], syms[5], syms[6], rhs[3], rhs[4]])
    return syms, rhs
