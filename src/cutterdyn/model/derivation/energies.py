"""Models the config gives by their energies: the Lagrange–Maxwell equations (7) of any drive.

``models.<name>`` with ``coordinates`` (each generalized coordinate to the name of its rate:
an angle to its speed, a charge to its current), ``parameters``, ``energies`` (``kinetic`` E,
``potential`` V, ``magnetic`` co-energy W, Rayleigh ``dissipation`` F, generalized ``forces`` Q
by coordinate), an optional ``transform`` of some rates and the first-order ``states``::

    d/dt(∂L/∂q̇_j) − ∂L/∂q_j + ∂F/∂q̇_j = Q_j,   L = E + W − V                     (7)

The optional transform maps rates v to new rates v' = T v: ``park: <angle>`` for the
power-invariant transform of eq (16), or ``matrix:`` for any invertible T (expressions in the
coordinates and parameters). Its rows' equations are premultiplied by T^(−T), so that the new
forces (``transform.forces``, by new rate) do the same work as the old: Q·v = Q'·v'. Rates in
``transform.held`` are held at zero (a star connection's zero-sequence current, a current loop's
d current); their equations are dropped, their forces being whatever holds them.

The rows are then solved for the rates' derivatives through the mass matrix ∂²L/∂v², and each
state (an expression in the coordinates and rates, e.g. an angle difference) gets its derivative,
rewritten in the states. Every step is recorded, and the energy balance

    dh/dt = Σ_j (Q_j − ∂F/∂q̇_j) q̇_j,   h = Σ_j q̇_j ∂L/∂q̇_j − L

is audited on the state equations (the residual must vanish identically).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import sympy as sp

from ..expressions import LawError
from ..spec import configured_state_model
from ..state_model import StateModel
from ..symbols import latex, symbol, t
from .energies_spec import ENERGIES, parse_energies_spec
from .lagrange_maxwell import apply_lagrange_maxwell
from .rate_transform import cancel_angles, inverse_of
from .steps import DerivationStep

__all__ = ["EnergiesModel", "derive_energies_model"]

_TITLES = {"kinetic": "Kinetic energy E", "potential": "Potential energy V", "magnetic": "Magnetic co-energy W",
           "dissipation": "Rayleigh dissipation function F"}


def _rate_of_change(rate: str) -> sp.Dummy:
    # A dummy typeset as the rate with a dot, as the steps show it.
    return sp.Dummy(r"\dot{%s}" % latex(symbol(rate)), real=True)


@dataclass
class EnergiesModel:
    """A model derived from its energies.

    Attributes
    ----------
    model : StateModel
        The state equations, the continuation parameter first.
    steps : list of DerivationStep
        Every intermediate result, from the energies to the state equations.
    balance_residual : sympy.Expr
        dh/dt − Σ (Q − ∂F/∂q̇) q̇ along the state equations: 0 when the derivation holds.
    singular_factors : list of (str, sympy.Expr)
        What may be singular, and its determinant: a ``matrix:`` transform's and the mass
        matrix's, in the states and parameters, where they are not numbers (a determinant in a
        coordinate no state determines is left out). Where one is zero or infinite the model
        is undefined.
    """

    model: StateModel
    steps: list[DerivationStep]
    balance_residual: sp.Expr
    singular_factors: list[tuple[str, sp.Expr]]


def derive_energies_model(name: str, spec: Mapping, continuation_parameter: str | None = None,
                          key: str | None = None) -> EnergiesModel:
    """Derive the state model ``models.<name>`` from its energies, with every step.

    Parameters
    ----------
    name : str
        The model's name.
    spec : mapping
        ``coordinates``, ``parameters``, ``energies``, ``states`` and optionally ``transform``
        and ``measured_state``, as the config gives them.
    continuation_parameter : str, optional
        The parameter put first (default: the first the config lists).
    key : str, optional
        The config key errors name (default ``models.<name>``).

    Raises
    ------
    LawError
        One line naming the key: an undeclared symbol, a force on no coordinate, a transform
        that is not invertible or not square, energies whose mass matrix is singular, states
        that do not determine the coordinates and rates the equations depend on.
    """
    key = key or f"models.{name}"
    P = parse_energies_spec(spec, continuation_parameter, key)
    coords_spec, coords, new_rates, pnames, cp, tr = P.coords_spec, P.coords, P.new_rates, P.pnames, P.cp, P.tr
    dummy, q_sym, v_sym, parts, old, T = P.dummy, P.q_sym, P.v_sym, P.parts, P.old, P.T
    forces, transformed, held, new_forces, st_spec, states, phi = (P.forces, P.transformed, P.held, P.new_forces,
                                                                   P.st_spec, P.states, P.phi)
    rate_of = P.rate_of

    # Lagrange–Maxwell, eq (7), in the coordinates as functions of time.
    qf = {c: sp.Function(c, real=True)(t) for c in coords}
    to_time = {**{q_sym[c]: qf[c] for c in coords}, **{v_sym[c]: qf[c].diff(t) for c in coords}}
    lag = parts["kinetic"] + parts["magnetic"] - parts["potential"]
    lm = apply_lagrange_maxwell(lag.xreplace(to_time), parts["dissipation"].xreplace(to_time),
                                [qf[c] for c in coords],
                                [forces.get(c, sp.Integer(0)).xreplace(to_time) for c in coords], t)
    acc = {c: _rate_of_change(coords_spec[c]) for c in coords}

    def to_symbols(expr: sp.Expr) -> sp.Expr:
        expr = expr.subs({qf[c].diff(t, 2): acc[c] for c in coords})
        expr = expr.subs({qf[c].diff(t): v_sym[c] for c in coords})
        return expr.subs({qf[c]: q_sym[c] for c in coords})

    steps = [DerivationStep(f"energy.{k}", _TITLES[k], parts[k]) for k in ENERGIES if parts[k] != 0]
    steps.append(DerivationStep("lagrangian", "Lagrangian L = E + W − V", lag))
    rows = {}
    for c, ce in zip(coords, lm):
        rows[c] = to_symbols(ce.residual)
        steps.append(DerivationStep(f"lm.{c}.equation", f"Lagrange–Maxwell equation (7) for q = {c}",
                                    sp.Eq(to_symbols(ce.ddt_dL_dqdot - ce.dL_dq + ce.dF_dqdot),
                                          to_symbols(ce.force))))

    # The rates after the transform, and their derivatives.
    rate_syms = {c: v_sym[c] for c in coords if c not in transformed}
    acc_syms = {c: acc[c] for c in coords if c not in transformed}
    if tr:
        new_v = sp.Matrix([dummy[r] for r in new_rates])
        new_a = sp.Matrix([_rate_of_change(r) for r in new_rates])
        Tinv = inverse_of(T)
        dTinv = sum((Tinv.diff(q_sym[c]) * v_sym[c] for c in coords), sp.zeros(len(old)))
        v_old = Tinv * new_v
        a_old = Tinv * new_a + dTinv * new_v
        old_c = [rate_of[r] for r in old]
        subs = {**{acc[c]: a for c, a in zip(old_c, a_old)}, **{v_sym[c]: v for c, v in zip(old_c, v_old)}}
        kept = [c for c in coords if c not in transformed]
        new_rows = Tinv.T * sp.Matrix([rows[c].subs(subs, simultaneous=True) for c in old_c])
        hold = {**{dummy[r]: 0 for r in held}, **{a: 0 for a, r in zip(new_a, new_rates) if r in held}}
        rows = {c: cancel_angles(rows[c].subs(subs, simultaneous=True).subs(hold)) for c in kept}
        for j, r in enumerate(new_rates):
            if r not in held:
                rows[r] = cancel_angles((new_rows[j] - new_forces[j]).subs(hold))
        steps.append(DerivationStep("transform.matrix", "The transform of the rates, v' = T v", T))
        for r in new_rates:
            if r in rows:
                steps.append(DerivationStep(f"transform.{r}", f"Transformed equation for {r}", sp.Eq(rows[r], 0)))
        for j, r in enumerate(new_rates):
            if r not in held:
                rate_syms[r] = new_v[j]
                acc_syms[r] = new_a[j]
    else:
        rows = {c: cancel_angles(rows[c]) for c in coords}
        subs, hold, new_forces, new_v = {}, {}, [], []

    # Solve for the rates' derivatives through the mass matrix.
    order = list(rows)
    A = [acc_syms[c] for c in order]
    res = sp.Matrix([rows[c] for c in order])
    M = res.jacobian(A)
    if M.has(*A):
        raise LawError(f"{key}.energies", "...", "give equations that are not linear in the rates' derivatives "
                                                 "(an energy is not quadratic in the rates)")
    rest = sp.expand(res - M * sp.Matrix(A))
    rate_name = {c: (coords_spec[c] if c in coords_spec else c) for c in order}
    for j, c in enumerate(order):
        if all(e == 0 for e in M.row(j)) and all(e == 0 for e in M.col(j)):
            raise LawError(f"{key}.energies", "...", f"give a singular mass matrix: the rate {rate_name[c]} has no "
                                                     "inertia (no term in its square in the kinetic or magnetic "
                                                     "energy)")
    detM = sp.factor(sp.cancel(M.det()))
    if detM == 0:
        raise LawError(f"{key}.energies", "...", "give a singular mass matrix (det ∂²L/∂v² = 0 for the rates "
                                                 + ", ".join(rate_name[c] for c in order) + ")")
    _check_positive_mass(M, spec["parameters"], [*q_sym.values(), *rate_syms.values()], f"{key}.energies",
                         [rate_name[c] for c in order])
    steps.append(DerivationStep("mass_matrix", "Mass matrix ∂²L/∂v²", M))
    sol = M.LUsolve(-rest)
    dv = {c: sp.cancel(sp.together(cancel_angles(sol[j]))) for j, c in enumerate(order)}

    # States: their derivatives, rewritten in the states.
    free = [q_sym[c] for c in coords] + list(rate_syms.values())
    # A transformed coordinate's rate is its row of T^-1 v' (a charge's, if a state uses it).
    qdot = {q_sym[c]: (v_sym[c].subs(subs).subs(hold) if c in transformed else v_sym[c]) for c in coords}
    adot = {rate_syms[c]: dv[c] for c in order}
    held_syms = {dummy[r]: 0 for r in held}
    xdot = {}
    for s in states:
        e = phi[s].subs(held_syms)
        xdot[s] = sum(e.diff(q) * qd for q, qd in qdot.items()) + sum(e.diff(v) * a for v, a in adot.items())
    x_sym = {s: symbol(s) for s in states}
    used = sorted(set().union(*(xdot[s].free_symbols for s in states), *(e.free_symbols for e in phi.values()))
                  & set(free), key=str)
    inverse = _invert_states(phi, x_sym, used, f"{key}.states", held_syms)
    rhs = []
    for s in states:
        e = cancel_angles(sp.expand(xdot[s].xreplace(inverse)))
        left = sorted(e.free_symbols & set(free), key=str)
        if left:
            raise LawError(f"{key}.states", sorted(st_spec), f"do not determine {left[0].name}, on which the "
                                                             f"equation of {s} depends: add it as a state, or a "
                                                             "difference of it")
        rhs.append(_collect(e, [x_sym[k] for k in states]))
    rhs = sp.Matrix(rhs)
    steps.append(DerivationStep("state_equations", "State equations in (" + ", ".join(states) + ")",
                                sp.Eq(sp.Matrix([sp.Symbol(r"\dot{" + latex(x_sym[s]) + "}") for s in states]),
                                      rhs, evaluate=False)))

    residual = _balance_residual(lag, parts["dissipation"], forces, coords, transformed, q_sym, v_sym, subs,
                                 hold, new_forces, new_v, new_rates, held, qdot, adot, inverse)
    steps.append(DerivationStep("energy_balance", "Energy balance: dh/dt − Σ (Q − ∂F/∂v) v along the state "
                                                  "equations", sp.Eq(residual, 0, evaluate=False)))
    model = configured_state_model(name, spec, key, rhs, states, pnames, cp)
    known = set(x_sym.values()) | {symbol(n) for n in pnames}
    # The transform first: a T singular somewhere makes the transformed mass matrix so there too.
    factors = [("the transform T", sp.factor(sp.cancel(T.det())))] if tr and "matrix" in tr else []
    factors.append(("the mass matrix ∂²L/∂v²", detM))
    singular = [(what, e) for what, e in ((w, d.subs(hold).xreplace(inverse)) for w, d in factors)
                if not e.is_number and e.free_symbols <= known]
    return EnergiesModel(model=model, steps=steps, balance_residual=residual, singular_factors=singular)


def _check_positive_mass(M: sp.Matrix, defaults: Mapping[str, float], at_zero: Sequence[sp.Symbol], key: str,
                         rates: Sequence[str]) -> None:
    """The mass matrix positive definite at the parameters' default values (coordinates at 0):
    an energy quadratic in the rates is positive, and a singular or indefinite matrix there
    would make every later stage divide by zero or run backwards in time."""
    import numpy as np

    at = {**{symbol(k): float(v) for k, v in defaults.items()}, **dict.fromkeys(at_zero, 0)}
    try:
        Mn = np.array(M.xreplace(at).evalf(), dtype=float)
    except (TypeError, ValueError):
        Mn = np.full(M.shape, np.nan)
    w = np.linalg.eigvalsh((Mn + Mn.T) / 2) if np.all(np.isfinite(Mn)) else np.array([np.nan])
    if not np.all(np.isfinite(w)) or w.min() <= 1e-12 * np.max(np.abs(w)):
        shown = ", ".join(f"{x:.4g}" for x in w) if np.all(np.isfinite(w)) else "not finite"
        raise LawError(key, "...", f"give a mass matrix ∂²L/∂v² for the rates {', '.join(rates)} that is not "
                                   f"positive definite at the parameters' default values (eigenvalues {shown}): "
                                   "the kinetic and magnetic energies must be positive in every rate")


def _invert_states(phi: Mapping[str, sp.Expr], x_sym: Mapping[str, sp.Symbol], used: Sequence[sp.Symbol],
                   key: str, held: Mapping) -> dict:
    """Solve x = φ(q, v) for the coordinates and rates the equations use."""
    if not used:
        return {}
    eqs = [x_sym[s] - phi[s].subs(held) for s in phi]
    sol = sp.solve(eqs, list(used), dict=True)
    if len(sol) != 1:
        raise LawError(key, sorted(phi), "do not determine the coordinates and rates "
                       + ", ".join(u.name for u in used) + (" uniquely" if sol else " (they are inconsistent)"))
    return sol[0]


def _collect(expr: sp.Expr, gens: Sequence[sp.Symbol]) -> sp.Expr:
    # One factored coefficient per monomial in the states: the readable form of eq (17).
    expr = sp.expand(sp.cancel(expr)) if not expr.is_polynomial(*gens) else sp.expand(expr)
    terms = sp.collect(expr, list(gens), evaluate=False)
    return sp.Add(*[sp.factor(c) * m for m, c in terms.items()])


def _balance_residual(lag, diss, forces, coords, transformed, q_sym, v_sym, subs, hold, new_forces, new_v,
                      new_rates, held, qdot, adot, inverse) -> sp.Expr:
    """dh/dt − P along the state equations, h = Σ v ∂L/∂v − L, P = Σ (Q − ∂F/∂v) v."""
    h = sum(v_sym[c] * lag.diff(v_sym[c]) for c in coords) - lag
    power = sum((forces.get(c, 0) - diss.diff(v_sym[c])) * v_sym[c] for c in coords if c not in transformed)
    power -= sum(diss.diff(v_sym[c]) * v_sym[c] for c in coords if c in transformed)
    power += sum(f * v for f, v, r in zip(new_forces, new_v, new_rates) if r not in held)
    # Rates: old to new, the held ones to 0; accelerations do not enter h or P.
    v_subs = {k: v for k, v in subs.items() if k in set(v_sym.values())}
    h = cancel_angles(h.subs(v_subs, simultaneous=True).subs(hold))
    power = cancel_angles(power.subs(v_subs, simultaneous=True).subs(hold))
    dh = sum(h.diff(q) * qd for q, qd in qdot.items()) + sum(h.diff(v) * a for v, a in adot.items())
    residual = sp.cancel(sp.together(cancel_angles((dh - power).xreplace(inverse))))
    return residual
