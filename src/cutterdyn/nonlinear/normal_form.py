"""Third-order normal form by multiple scales and harmonic balance, eqs (33)–(63), in sympy.

At a Hopf point x0 (R = R0), with R = R0 + eta, the paper's transformation
X = x0 + T Y, T = [u, v, U_1, ...] (real and imaginary parts of the critical eigenvector
u + i v, then the other, real, eigenvectors) gives

    Y' = J Y + eta M Y + h(Y),   J = [[0, w0], [-w0, 0]] ⊕ diag(-alpha_k)

(M = T^{-1} dA/dR T). With Y = eps Y1 + eps^2 Y2 + eps^3 Y3, eta = eps^2 eta^, time
scales T0, T1, T2 and Y1 = (r cos psi, -r sin psi, 0, ...), psi = w0 T0 + phi, each
order is solved by harmonic balance and the secular (first-harmonic) terms of the first
two equations are eliminated, ending in

    r' = delta_r eta r + a r^3,    theta' = w0 + delta_theta eta + b r^2.

Numbers that depend on the model are floats; the gain Kn and the friction coefficient
chi stay symbols, so a and b come out as exact polynomials in them. Eigenvectors are
normalized as LAPACK (and MATLAB) returns them: unit 2-norm, largest component real;
its sign is fixed positive.
With that T, a = Re(c1)/4 and b = Im(c1)/4 for Kuznetsov's c1 in the normalization
x = z q + z̄ q̄, q = u + i v (``cutterdyn.nonlinear.lyapunov.first_lyapunov`` with that q).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np
import sympy as sp

from ..model.state_model import StateModel
from ..model.symbols import param, symbol

__all__ = ["NormalForm", "NormalFormError", "transformation_matrix", "block_form", "derive_normal_form",
           "predicted_amplitude", "normal_form_overlay"]



class NormalFormError(RuntimeError):
    """The normal form cannot be computed at this Hopf point (the message says why)."""


r, psi, eta = sp.symbols("r psi eta", real=True)
D1r, D1phi, D2r, D2phi = sp.symbols("D1r D1phi D2r D2phi", real=True)
_E = sp.Symbol("E")  # e^{i psi}


def _vector(name: str, n: int) -> sp.MatrixSymbol:
    """An n-vector's name as the left side of a step: with a plain Symbol there, sympy decides
    that a symbol and a matrix are unequal and the step becomes ``False``."""
    return sp.MatrixSymbol(name, n, 1)


def _operator_on(name: str, n: int) -> sp.MatrixExpr:
    """(D_0 - J) Y_k, the left side of an order's equation D_0 Y_k - J Y_k = ..."""
    return (sp.MatrixSymbol("D_0", n, n) - sp.MatrixSymbol("J", n, n)) * _vector(name, n)


def transformation_matrix(A: np.ndarray, omega0: float) -> tuple[np.ndarray, np.ndarray]:
    """T = [u, v, U_1, ...] and the eigenvalues in that order.

    The critical eigenvector u + i v belongs to +i w0. Every eigenvector has unit
    2-norm and its largest component real and positive (the form LAPACK's, and so
    MATLAB's, eig returns up to sign), so that T can be compared with the paper's.
    A real non-critical eigenvalue takes one column; a complex pair a ± ib (a controller
    law's states can bring one) takes two, Re and Im of the eigenvector of a + ib, listed
    as a + ib, a - ib: T^-1 A T is then block diagonal (see :func:`block_form`).
    """
    w, V = np.linalg.eig(A)
    k = int(np.argmin(np.abs(w - 1j * omega0)))
    c = V[:, k]
    c = c / np.linalg.norm(c)
    m = int(np.argmax(np.abs(c)))
    c = c * np.exp(-1j * np.angle(c[m]))
    # np.isclose(w[j], conj(w[k]), atol=1e-9 |w[k]|) written out: on scalars it costs more than eig
    tol = 1e-9 * abs(w[k]) + 1e-5 * abs(w[k])
    rest = [j for j in range(len(w)) if j != k and not abs(w[j] - np.conj(w[k])) <= tol]
    rest = sorted(rest, key=lambda j: w[j].real)
    cols, eig = [c.real, c.imag], [w[k]]
    for j in rest:
        if abs(w[j].imag) <= 1e-9 * max(1.0, abs(w[j])):
            u = np.real(V[:, j]) / np.linalg.norm(np.real(V[:, j]))
            cols.append(u * np.sign(u[int(np.argmax(np.abs(u)))]))  # largest component positive
            eig.append(w[j])
        elif w[j].imag > 0:
            v = V[:, j] / np.linalg.norm(V[:, j])
            v = v * np.exp(-1j * np.angle(v[int(np.argmax(np.abs(v)))]))
            cols += [v.real, v.imag]
            eig += [w[j], np.conj(w[j])]
    if len(cols) != len(w):
        raise NormalFormError("the eigenvalues do not split into the critical pair, real ones and conjugate pairs")
    return np.column_stack(cols), np.array(eig)


def block_form(eigenvalues: np.ndarray, omega0: float) -> np.ndarray:
    """The real block-diagonal J that T^-1 A T equals, for T of :func:`transformation_matrix`:
    [[0, w0], [-w0, 0]], then a on the diagonal for a real eigenvalue, [[a, b], [-b, a]] for a + ib."""
    n = len(eigenvalues) + 1
    J = np.zeros((n, n))
    J[0, 1], J[1, 0] = omega0, -omega0
    k = 2
    while k < n:
        lam = eigenvalues[k - 1]
        if lam.imag > 0:
            J[k, k] = J[k + 1, k + 1] = lam.real
            J[k, k + 1], J[k + 1, k] = lam.imag, -lam.imag
            k += 2
        else:
            J[k, k] = lam.real
            k += 1
    return J


def _harmonics(expr: sp.Expr, nmax: int) -> dict[int, tuple[sp.Expr, sp.Expr]]:
    """Split an expression in cos/sin of psi into {n: (cos coefficient, sin coefficient)}."""
    z = sp.expand(expr.rewrite(sp.exp).subs(sp.exp(sp.I * psi), _E).subs(sp.exp(-sp.I * psi), 1 / _E))
    out = {}
    out[0] = (sp.expand(_const_term(z)), sp.Integer(0))
    for n in range(1, nmax + 1):
        cp, cm = z.coeff(_E, n), z.coeff(_E, -n)
        out[n] = (sp.expand(cp + cm), sp.expand(sp.I * (cp - cm)))
    return out


def _const_term(z: sp.Expr) -> sp.Expr:
    return sp.Add(*[t for t in sp.Add.make_args(z) if not t.has(_E)])


@dataclass
class NormalForm:
    """The normal form and every step of its derivation.

    Attributes
    ----------
    omega0, delta_r, delta_theta : float
    a, b : sympy.Expr
        Cubic coefficients, polynomials in Kn and chi.
    T : numpy.ndarray
    h : sympy.Matrix
        Nonlinear terms h(Y) of eq (34).
    steps : list of (str, sympy.Basic)
        Each order's equations, the secular conditions and their solutions.
    """

    omega0: float
    delta_r: float
    delta_theta: float
    a: sp.Expr
    b: sp.Expr
    T: np.ndarray
    eigenvalues: np.ndarray
    h: sp.Matrix
    y: list
    steps: list = field(default_factory=list)
    block_deviation: float = 0.0

    def amplitude(self, eta_value: float, Kn: float, chi: float) -> float:
        """Predicted r of the limit cycle at R = R0 + eta (nan where none exists)."""
        a = float(self.a.subs({param("Kn"): Kn, param("chi"): chi}))
        r2 = -self.delta_r * eta_value / a
        return float(np.sqrt(r2)) if r2 > 0 else float("nan")

    def state_amplitude(self, index: int) -> float:
        """|q_index| = sqrt(u^2 + v^2): physical amplitude of state ``index`` per unit r."""
        return float(np.hypot(self.T[index, 0], self.T[index, 1]))


def derive_normal_form(model: StateModel, x0: np.ndarray, params: dict, dA_dR: np.ndarray,
                       omega0: float, keep: Sequence[str] = ("Kn", "chi")) -> NormalForm:
    """Carry out the multiple-scales and harmonic-balance procedure at a Hopf point.

    Parameters
    ----------
    model : StateModel
    x0 : array
        The equilibrium at R0.
    params : dict
        Parameters at R0 (those of ``keep`` the model has are kept symbolic).
    dA_dR : array
        Total derivative of the Jacobian along the equilibrium branch.
    omega0 : float
    keep : sequence of str
        Parameters kept as symbols, so that a and b are exact in them: the paper's Kn and chi by
        default; none for a model the config gives.
    """
    keep = {symbol(k) for k in keep if k in model.parameter_names}
    n = len(model.states)
    subs = {symbol(k): sp.Float(v, 17) for k, v in params.items() if symbol(k) not in keep}
    f = model.rhs.subs(subs)
    A_num = np.array(model.jacobian().subs(subs).subs(dict(zip(model.states, x0))).subs(dict.fromkeys(keep, 0)),
                     dtype=float)
    # The Jacobian at x0 must not depend on Kn, chi (true at an equilibrium with
    # omega2 = 0, where chi omega2^2 and Kn omega1^3 have no linear part).
    A_sym = model.jacobian().subs(subs).subs(dict(zip(model.states, x0)))
    if A_sym.free_symbols & keep:
        raise NormalFormError("the Jacobian at the equilibrium depends on "
                              + " or ".join(sorted(str(k) for k in A_sym.free_symbols & keep))
                              + ": no polynomial normal form")
    T, eig = transformation_matrix(A_num, omega0)
    Tinv = np.linalg.inv(T)
    # The ansatz needs J in exact block form; T^{-1} A T equals it up to roundoff,
    # whose size is recorded rather than carried into the expansion.
    J = block_form(eig, omega0)
    J_dev = float(np.max(np.abs(Tinv @ A_num @ T - J)) / np.max(np.abs(A_num)))
    M = Tinv @ dA_dR @ T
    ys = list(sp.symbols(f"y1:{n + 1}", real=True))
    X = sp.Matrix(x0) + sp.Matrix(T.tolist()) * sp.Matrix(ys)
    fx = sp.expand(f.subs(dict(zip(model.states, X))))
    h_full = sp.Matrix(Tinv.tolist()) * fx
    poly = [sp.Poly(sp.expand(e), *ys) for e in h_full]
    # Keep degrees 2 and 3 (degree 1 is J; degree 0 vanishes at the equilibrium).
    def part(deg):
        return sp.Matrix([sp.Add(*[c * sp.Mul(*[y**e for y, e in zip(ys, m)]) for m, c in p.terms()
                                   if sum(m) == deg]) for p in poly])
    Q, K3 = part(2), part(3)
    h = Q + K3
    steps: list = [("T", sp.Matrix(T.tolist())), ("J", sp.Matrix(J.tolist())), ("h", h)]
    if J_dev > 1e-9:
        raise NormalFormError(f"T^-1 A T is not in block form (relative deviation {J_dev:.3g})")

    w0 = sp.Float(omega0, 17)

    # Order eps^1: Y1 = (r cos psi, -r sin psi, 0, ...)
    Y1 = sp.Matrix([r * sp.cos(psi), -r * sp.sin(psi)] + [0] * (n - 2))
    steps.append(("order1", sp.Eq(_vector("Y_1", n), Y1)))
    D1Y1 = sp.Matrix([D1r * sp.cos(psi) - r * D1phi * sp.sin(psi), -D1r * sp.sin(psi) - r * D1phi * sp.cos(psi)]
                     + [0] * (n - 2))
    D2Y1 = D1Y1.subs({D1r: D2r, D1phi: D2phi})

    def quad(u_vec, v_vec):
        # Symmetric bilinear form of Q: Q(u+v) - Q(u) - Q(v) = 2 Q(u, v).
        su = dict(zip(ys, u_vec))
        sv = dict(zip(ys, v_vec))
        suv = dict(zip(ys, [a_ + b_ for a_, b_ in zip(u_vec, v_vec)]))
        return (Q.subs(suv) - Q.subs(su) - Q.subs(sv)) / 2

    def balance(rhs_vec: sp.Matrix, nmax: int, label: str):
        """Solve D0 Y - J Y = rhs by harmonics; first harmonic of rows 1-2 must be
        free of secular terms (returned as conditions)."""
        harm = [_harmonics(e, nmax) for e in rhs_vec]
        secular = []
        sol = sp.zeros(n, 1)
        for k in range(nmax + 1):
            gc = sp.Matrix([harm[i][k][0] for i in range(n)])
            gs = sp.Matrix([harm[i][k][1] for i in range(n)])
            if k == 1:
                a1, a2, b1, b2 = gc[0], gc[1], gs[0], gs[1]
                secular += [sp.expand(b1 + a2), sp.expand(b2 - a1)]
            # n w0 Q_n - J P_n = gc ; -n w0 P_n - J Q_n = gs
            Jm = sp.Matrix(J.tolist())
            I = sp.eye(n)
            big = sp.BlockMatrix([[-Jm, k * w0 * I], [-k * w0 * I, -Jm]]).as_explicit()
            rhs_k = sp.Matrix.vstack(gc, gs)
            if k == 1:
                # Rows 1-2 are resonant: after the secular conditions they are consistent;
                # take the particular solution with no first harmonic in rows 1-2.
                idx = [i for i in range(2 * n) if i not in (0, 1, n, n + 1)]
                sub = big.extract(idx, idx)
                x_sub = sub.LUsolve(rhs_k.extract(idx, [0]))
                xk = sp.zeros(2 * n, 1)
                for j, i in enumerate(idx):
                    xk[i] = x_sub[j]
            else:
                xk = big.LUsolve(rhs_k)
            Pn, Qn = xk[:n, 0], xk[n:, 0]
            sol += Pn * sp.cos(k * psi) + Qn * sp.sin(k * psi)
        steps.append((f"{label}.harmonic_balance", sp.Eq(_vector(label.replace("order", "Y_"), n),
                                                         sp.Matrix([sp.expand(e) for e in sol]))))
        return sp.Matrix([sp.expand(e) for e in sol]), secular

    # Order eps^2: D0 Y2 - J Y2 = -D1 Y1 + Q(Y1)
    rhs2 = -D1Y1 + Q.subs(dict(zip(ys, Y1)))
    steps.append(("order2.rhs", sp.Eq(_operator_on("Y_2", n), rhs2)))
    Y2, sec2 = balance(rhs2, 2, "order2")
    s2 = sp.solve(sec2, [D1r, D1phi], dict=True)[0]
    steps.append(("order2.secular", sp.Eq(sp.Matrix([D1r, D1phi]), sp.Matrix([s2[D1r], s2[D1phi]]))))
    Y2 = Y2.subs(s2)

    # Order eps^3: D0 Y3 - J Y3 = -D2 Y1 - D1 Y2 + eta M Y1 + 2 Q(Y1, Y2) + K3(Y1)
    # (D1 Y2 = 0: Y2 depends on T1 only through r, phi, and D1 r = D1 phi = 0.)
    rhs3 = (-D2Y1 + eta * sp.Matrix(M.tolist()) * Y1 + 2 * quad(list(Y1), list(Y2))
            + K3.subs(dict(zip(ys, Y1))))
    rhs3 = sp.Matrix([sp.expand(e) for e in rhs3])
    steps.append(("order3.rhs", sp.Eq(_operator_on("Y_3", n), rhs3)))
    Y3, sec3 = balance(rhs3, 3, "order3")
    s3 = sp.solve(sec3, [D2r, D2phi], dict=True)[0]
    steps.append(("order3.secular", sp.Eq(sp.Matrix([D2r, D2phi]), sp.Matrix([s3[D2r], s3[D2phi]]))))

    rdot = sp.expand(s3[D2r])
    phidot = sp.expand(s3[D2phi])
    delta_r = float(rdot.coeff(eta).coeff(r))
    a = sp.expand(rdot.subs(eta, 0).coeff(r, 3))
    delta_theta = float(phidot.coeff(eta))
    b = sp.expand(phidot.subs(eta, 0).coeff(r, 2))
    steps.append(("normal_form", sp.Eq(sp.Matrix([sp.Symbol(r"\dot r"), sp.Symbol(r"\dot\theta")]),
                                       sp.Matrix([delta_r * eta * r + a * r**3,
                                                  w0 + delta_theta * eta + b * r**2]))))
    return NormalForm(omega0=omega0, delta_r=delta_r, delta_theta=delta_theta, a=a, b=b, T=T,
                      eigenvalues=eig, h=h, y=ys, steps=steps, block_deviation=J_dev)


def predicted_amplitude(summary: Mapping, R, Kn: float, chi: float):
    """The ω1 amplitude of the limit cycle eq (63) predicts at R (a number or an array; nan where
    it predicts none), from a normal form as ``normal_form.json`` holds it: r² = -δr (R - R0) / a,
    with a at the given Kn and χ, times the ω1 amplitude of a unit r."""
    a = float(sp.sympify(summary["a"]["expression"]).subs(sp.Symbol("chi"), chi).subs(sp.Symbol("Kn"), Kn))
    r2 = -summary["delta_r"] * (np.asarray(R, dtype=float) - summary["R0"]) / a
    amp = np.where(r2 > 0, np.sqrt(np.abs(r2)), np.nan) * summary["omega1_per_unit_r"]
    return float(amp) if amp.ndim == 0 else amp


def normal_form_overlay(nf: Mapping, chi: float, system: str, Kc: float, Kn: float,
                        R_range: tuple[float, float]) -> list:
    """The normal form's cycle amplitude (eq 63) near R0*, for the controlled system at its Kc,
    for a diagram's overlay (empty elsewhere)."""
    if not nf or nf.get("absent") or system != "controlled" or not np.isclose(Kc, nf["Kc"]):
        return []
    R = np.linspace(max(R_range[0], 0.9 * nf["R0"]), min(R_range[1], 1.1 * nf["R0"]), 200)
    return [(f"normal form, Kn={Kn:g}", R, predicted_amplitude(nf, R, Kn, chi))]
