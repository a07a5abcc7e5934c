"""Codimension two: the Hopf curve in two parameters, l1 along it, Bautin points and l2.

The Hopf curve is continued by pseudo-arclength on the defining system in
u = (x, v_re, v_im, ω, p1, p2):

    f(x) = 0,   J(x) v_re + ω v_im = 0,   J(x) v_im - ω v_re = 0,   c.v_re = 1,   c.v_im = 0,

(J v = iω v with v = v_re + i v_im, normalized against a fixed vector c), whose Jacobian
is exact: J, the second-derivative tensor (d(Jv)/dx) and dJ/dp from the sympy model.
l1 is evaluated along the curve (:func:`cutterdyn.lyapunov.hopf_coefficients`); a
Bautin (generalized Hopf) point is a zero of l1 on it, located by the same root finder
as the one-parameter special points.

The second Lyapunov coefficient follows Kuznetsov (1999, "Numerical normalization
techniques for all codim 2 bifurcations of equilibria in ODE's", SIAM J. Numer. Anal.
36, sec. 7), with q, p as for l1 (<q, q> = 1, <p, q> = 1) and exact multilinear forms
up to fifth order: l2 = Re(G32) / 12, the coefficient of w|w|^4 in the normal form
ẇ = iω w + (G21/2) w|w|^2 + (G32/12) w|w|^4 (as MatCont reports it). Its sign says on
which side of the Hopf curve the fold of cycles emanates: l2 < 0, stable large cycles
beyond the fold.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from ..linear import LinearModel
from ..lyapunov import MultilinearForms, critical_vectors, first_lyapunov
from ..model import StateModel, per_model
from ..symbols import PARAMETER_INDEX, param
from .points import locate_zero

__all__ = ["HigherForms", "higher_forms", "second_lyapunov", "HopfCurve", "continue_hopf_curve", "BautinPoint"]


class HigherForms:
    """The fourth and fifth derivative forms D(a, b, c, d) and E(a, b, c, d, e) of a model,
    exact and sparse: only the index tuples with a nonzero symbolic derivative are kept."""

    def __init__(self, model: StateModel):
        x, p = model.states, model.parameters
        n = len(x)
        self.n = n
        self._terms = {}
        for order in (4, 5):
            entries = []
            for i in range(n):
                fi = model.rhs[i]
                for idx in itertools.combinations_with_replacement(range(n), order):
                    d = sp.diff(fi, *[x[k] for k in idx])
                    if d != 0:
                        entries.append((i, idx, d))
            fn = sp.lambdify([x, p], [e[2] for e in entries]) if entries else None
            self._terms[order] = ([(i, idx) for i, idx, _ in entries], fn)

    def _form(self, order: int, xp, vecs) -> np.ndarray:
        keys, fn = self._terms[order]
        out = np.zeros(self.n, dtype=complex)
        if fn is None:
            return out
        vals = fn(*xp)
        for (i, idx), val in zip(keys, vals):
            if val == 0:
                continue
            # Sum over the distinct orderings of the symmetric index tuple.
            for perm in set(itertools.permutations(idx)):
                term = complex(val)
                for v, k in zip(vecs, perm):
                    term *= v[k]
                out[i] += term
        return out

    def D(self, x, p, a, b, c, d) -> np.ndarray:
        """Σ ∂⁴f/∂x_j∂x_k∂x_l∂x_m a_j b_k c_l d_m."""
        return self._form(4, (x, p), (a, b, c, d))

    def E(self, x, p, a, b, c, d, e) -> np.ndarray:
        """The fifth-order form."""
        return self._form(5, (x, p), (a, b, c, d, e))


#: The :class:`HigherForms` of a model, built once per model object.
higher_forms = per_model(HigherForms)


def _B(H2, a, b):
    return np.einsum("ijk,j,k->i", H2, a, b)


def _C(H3, a, b, c):
    return np.einsum("ijkl,j,k,l->i", H3, a, b, c)


def second_lyapunov(forms: MultilinearForms, higher: HigherForms, x: np.ndarray, p: np.ndarray,
                    omega0: float) -> tuple[float, complex]:
    """Kuznetsov's second Lyapunov coefficient l2 = Re(G32)/12 at a Hopf point, and G21.

    Exact multilinear forms B, C (from :class:`MultilinearForms`) and D, E (from
    :class:`HigherForms`) at (x, p); q, p normalized as for l1.
    """
    A, H2, H3 = forms.at(x, p)
    n = A.shape[0]
    I = np.eye(n)
    q, pv = critical_vectors(A, omega0)
    qb = np.conj(q)
    w = 1j * omega0

    def B(a, b):
        return _B(H2, a, b)

    def C(a, b, c):
        return _C(H3, a, b, c)

    def D(a, b, c, d):
        return higher.D(x, p, a, b, c, d)

    def E(a, b, c, d, e):
        return higher.E(x, p, a, b, c, d, e)

    def dot(v):  # <p, v> = conj(p) . v
        return complex(np.vdot(pv, v))

    h20 = np.linalg.solve(2 * w * I - A, B(q, q))
    h11 = -np.linalg.solve(A, B(q, qb))
    h30 = np.linalg.solve(3 * w * I - A, C(q, q, q) + 3 * B(q, h20))
    r21 = C(q, q, qb) + B(qb, h20) + 2 * B(q, h11)
    G21 = dot(r21)
    # (iω - A) h21 = r21 - G21 q with <p, h21> = 0: a bordered system, since iω - A is singular.
    M = np.block([[w * I - A, q.reshape(-1, 1)], [np.conj(pv).reshape(1, -1), np.zeros((1, 1))]])
    h21 = np.linalg.solve(M, np.concatenate([r21 - G21 * q, [0.0]]))[:n]
    h20b, h21b = np.conj(h20), np.conj(h21)
    r31 = (D(q, q, q, qb) + 3 * C(q, q, h11) + 3 * C(q, qb, h20) + 3 * B(h20, h11) + B(qb, h30)
           + 3 * B(q, h21) - 3 * G21 * h20)
    h31 = np.linalg.solve(2 * w * I - A, r31)
    r22 = (D(q, q, qb, qb) + 4 * C(q, qb, h11) + C(qb, qb, h20) + C(q, q, h20b) + 2 * B(h11, h11)
           + 2 * B(q, h21b) + 2 * B(qb, h21) + B(h20b, h20) - (2 * G21 + 2 * np.conj(G21)) * h11)
    h22 = -np.linalg.solve(A, r22)
    G32 = (dot(E(q, q, q, qb, qb)) + dot(D(q, q, q, h20b)) + 3 * dot(D(q, qb, qb, h20)) + 6 * dot(D(q, q, qb, h11))
           + dot(C(qb, qb, h30)) + 3 * dot(C(q, q, h21b)) + 6 * dot(C(q, qb, h21)) + 3 * dot(C(q, h20b, h20))
           + 6 * dot(C(q, h11, h11)) + 6 * dot(C(qb, h20, h11))
           + 2 * dot(B(qb, h31)) + 3 * dot(B(q, h22)) + dot(B(h20b, h30)) + 3 * dot(B(h21b, h20))
           + 6 * dot(B(h11, h21)))
    return float(G32.real / 12.0), G21


@dataclass
class BautinPoint:
    """A zero of l1 on a Hopf curve."""

    R: float
    gains: dict
    omega0: float
    l2: float
    x: np.ndarray


@dataclass
class HopfCurve:
    """A curve of Hopf points in (R, a second parameter); l1 changes sign at each Bautin point,
    and through infinity where the curve meets a static crossing (a zero-Hopf point)."""

    parameter: str
    R: list = field(default_factory=list)
    other: list = field(default_factory=list)
    omega0: list = field(default_factory=list)
    l1: list = field(default_factory=list)
    x: list = field(default_factory=list)
    bautin: list = field(default_factory=list)
    end: str = ""


class _HopfSystem:
    """The Hopf defining system of one model with R and ``other`` free, and its exact Jacobian."""

    def __init__(self, model: StateModel, lm: LinearModel, p: np.ndarray, other: str, c: np.ndarray):
        x, ps = model.states, model.parameters
        self.n = n = len(x)
        self.lm, self.p = lm, np.array(p, dtype=float)
        self.iR, self.iO = PARAMETER_INDEX["R"], PARAMETER_INDEX[other]
        J = model.jacobian()
        # J v is linear in v: its derivatives, taken at a symbolic v, serve both v_r and v_i.
        vr = sp.symbols(f"vr0:{n}", real=True)
        Jvr = J * sp.Matrix(vr)
        pars = [param("R"), param(other)]
        f = model.rhs
        self._fx = sp.lambdify([x, ps], f.jacobian(x))
        self._fp = sp.lambdify([x, ps], f.jacobian(pars))
        self._J = sp.lambdify([x, ps], J)
        self._Jvx = sp.lambdify([x, ps, vr], Jvr.jacobian(x))
        self._Jvp = sp.lambdify([x, ps, vr], Jvr.jacobian(pars))
        self.c = c / np.linalg.norm(c)

    def q(self, u):
        q = self.p.copy()
        q[self.iR], q[self.iO] = u[-2], u[-1]
        return q

    def split(self, u):
        n = self.n
        return u[:n], u[n:2 * n], u[2 * n:3 * n], u[3 * n]

    def F(self, u):
        x, vr, vi, w = self.split(u)
        q = self.q(u)
        J = np.asarray(self._J(x, q), float)
        return np.concatenate([self.lm.rhs(x, q), J @ vr + w * vi, J @ vi - w * vr, [self.c @ vr - 1, self.c @ vi]])

    def DF(self, u):
        n = self.n
        x, vr, vi, w = self.split(u)
        q = self.q(u)
        J = np.asarray(self._J(x, q), float)
        D = np.zeros((3 * n + 2, 3 * n + 3))
        D[:n, :n] = np.asarray(self._fx(x, q), float)
        D[:n, -2:] = np.asarray(self._fp(x, q), float)
        D[n:2 * n, :n] = np.asarray(self._Jvx(x, q, vr), float)
        D[n:2 * n, n:2 * n] = J
        D[n:2 * n, 2 * n:3 * n] = w * np.eye(n)
        D[n:2 * n, 3 * n] = vi
        D[n:2 * n, -2:] = np.asarray(self._Jvp(x, q, vr), float)
        D[2 * n:3 * n, :n] = np.asarray(self._Jvx(x, q, vi), float)
        D[2 * n:3 * n, n:2 * n] = -w * np.eye(n)
        D[2 * n:3 * n, 2 * n:3 * n] = J
        D[2 * n:3 * n, 3 * n] = -vr
        D[2 * n:3 * n, -2:] = np.asarray(self._Jvp(x, q, vi), float)
        D[3 * n, n:2 * n] = self.c
        D[3 * n + 1, 2 * n:3 * n] = self.c
        return D


def continue_hopf_curve(model: StateModel, lm: LinearModel, forms: MultilinearForms, p: np.ndarray, other: str,
                        x0: np.ndarray, omega0: float, R_range: tuple[float, float],
                        other_range: tuple[float, float], ds: float = 0.01, ds_max: float = 0.05,
                        max_steps: int = 2000, higher: HigherForms | None = None) -> HopfCurve:
    """Continue the Hopf point (x0, ω0) at ``p`` in (R, ``other``) in both directions until
    either parameter leaves its range; l1 at every point, Bautin points (with l2) located."""
    n = lm.n
    q0 = np.array(p, dtype=float)
    A = lm.jacobian(x0, q0)
    vq, _ = critical_vectors(A, omega0)
    # A fixed normalization vector, not orthogonal to v: c.v = 1 fixes v's length and phase.
    sysm = _HopfSystem(model, lm, q0, other, vq.real + vq.imag)
    vq = vq / complex(sysm.c @ vq)
    iR, iO = PARAMETER_INDEX["R"], PARAMETER_INDEX[other]
    u0 = np.concatenate([x0, vq.real, vq.imag, [omega0, q0[iR], q0[iO]]])
    scale = np.concatenate([1.0 + np.abs(u0[:-2]), [R_range[1] - R_range[0], other_range[1] - other_range[0]]])

    def l1_at(u):
        x, _, _, w = sysm.split(u)
        q = sysm.q(u)
        return float(first_lyapunov(*forms.at(x, q), w).real / w)

    def correct(u, t, s):
        v = u + s * t * scale
        for _ in range(25):
            G = np.concatenate([sysm.F(v), [t @ ((v - u) / scale) - s]])
            dv = scale * np.linalg.lstsq(np.vstack([sysm.DF(v) * scale, t]), -G, rcond=None)[0]
            v = v + dv
            if np.max(np.abs(dv / scale)) < 1e-12:
                return v
        return v if np.max(np.abs(sysm.F(v))) < 1e-9 else None

    def tangent(u, orient):
        t = np.linalg.svd(sysm.DF(u) * scale)[2][-1]
        return -t if orient is not None and t @ orient < 0 else t

    halves = []
    t_start = tangent(u0, None)
    for sign in (1.0, -1.0):
        us, ls_, bts = [u0], [l1_at(u0)], []
        u, t, step = u0, sign * t_start, ds
        why = f"max_steps = {max_steps} reached (incomplete)"
        for _ in range(max_steps):
            v = correct(u, t, step)
            if v is None:
                step /= 2
                if step < 1e-8:
                    why = "step size underflow (incomplete)"
                    break
                continue
            tn = tangent(v, t)
            l1v = l1_at(v)
            if ls_[-1] * l1v < 0:
                uu, tt, ss = u, t, step
                sz = locate_zero(lambda s_: (l1_at(w) if (w := correct(uu, tt, s_)) is not None else np.nan),
                                 ss, ls_[-1], l1v, s_tol=1e-12 * ss)
                w = correct(uu, tt, sz)
                # A zero of l1, not a pole: where the Hopf curve meets a static crossing
                # (a zero-Hopf point) A is singular and l1 changes sign through infinity.
                if w is not None and abs(l1_at(w)) <= 1e-3 * max(abs(ls_[-1]), abs(l1v)):
                    x, _, _, om = sysm.split(w)
                    l2 = (second_lyapunov(forms, higher, x, sysm.q(w), om)[0] if higher is not None else float("nan"))
                    bts.append(BautinPoint(R=float(w[-2]), gains={other: float(w[-1])}, omega0=float(om), l2=l2,
                                           x=x.copy()))
            us.append(v)
            ls_.append(l1v)
            u, t = v, tn
            if not (R_range[0] <= v[-2] <= R_range[1]):
                why = "left the R range"
                break
            if not (other_range[0] <= v[-1] <= other_range[1]):
                why = f"left the {other} range"
                break
            if v[3 * n] <= 1e-9:
                why = "omega0 -> 0 (a Bogdanov-Takens point)"
                break
            step = min(1.5 * step, ds_max)
        halves.append((us, ls_, bts, why))
    (ub, lb, bb, wb), (uf, lf, bf, wf) = halves[1], halves[0]
    curve = HopfCurve(parameter=other, end=f"{wb}; {wf}")
    for u, l1v in list(zip(ub[::-1], lb[::-1])) + list(zip(uf[1:], lf[1:])):
        curve.R.append(float(u[-2]))
        curve.other.append(float(u[-1]))
        curve.omega0.append(float(u[3 * n]))
        curve.l1.append(l1v)
        curve.x.append(u[:n].copy())
    curve.bautin = bb[::-1] + bf
    return curve
