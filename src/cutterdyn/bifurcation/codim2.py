"""Codimension two: the Hopf curve in two parameters, l1 along it, and its Bautin points.

The Hopf curve is continued by pseudo-arclength on the defining system in
u = (x, v_re, v_im, ω, p1, p2):

    f(x) = 0,   J(x) v_re + ω v_im = 0,   J(x) v_im - ω v_re = 0,   c.v_re = 1,   c.v_im = 0,

(J v = iω v with v = v_re + i v_im, normalized against a fixed vector c), whose Jacobian
is exact: J, the second-derivative tensor (d(Jv)/dx) and dJ/dp from the sympy model.
l1 is evaluated along the curve (:func:`cutterdyn.nonlinear.lyapunov.hopf_coefficients`); a
Bautin (generalized Hopf) point is a zero of l1 on it, located by the same root finder
as the one-parameter special points, with l2 there
(:func:`cutterdyn.nonlinear.second_lyapunov.second_lyapunov`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from ..linear.numeric import LinearModel
from ..model.state_model import StateModel
from ..nonlinear.lyapunov import MultilinearForms, critical_vectors, first_lyapunov
from ..nonlinear.second_lyapunov import HigherForms, second_lyapunov
from .continuation import Continuation, locate_zero, null_tangent

__all__ = ["BautinPoint", "HopfCurve", "HopfCurveContinuation", "continue_hopf_curve"]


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


def _places(model: StateModel, other: str) -> tuple[int, int]:
    """The places of the continued parameter (the vector's first) and ``other`` in the model's
    parameter vector."""
    return 0, list(model.parameter_names).index(other)


class _HopfSystem:
    """The Hopf defining system of one model with R and ``other`` free, and its exact Jacobian."""

    def __init__(self, model: StateModel, lm: LinearModel, p: np.ndarray, other: str, c: np.ndarray):
        x, ps = model.states, model.parameters
        self.n = n = len(x)
        self.lm, self.p = lm, np.array(p, dtype=float)
        self.iR, self.iO = _places(model, other)
        J = model.jacobian()
        # J v is linear in v: its derivatives, taken at a symbolic v, serve both v_r and v_i.
        vr = sp.symbols(f"vr0:{n}", real=True)
        Jvr = J * sp.Matrix(vr)
        pars = [ps[self.iR], ps[self.iO]]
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


class HopfCurveContinuation(Continuation):
    """One direction of a Hopf curve: the defining system of :class:`_HopfSystem` with its exact
    Jacobian, l1 as the test function (a Bautin point is its zero, where l1 does not change sign
    through infinity), and the end where either parameter leaves its range or ω0 -> 0."""

    tests = ("l1",)
    max_iter = 25

    def __init__(self, sysm: _HopfSystem, forms: MultilinearForms, higher: HigherForms | None, u0: np.ndarray,
                 t0: np.ndarray, scale: np.ndarray, other: str, R_range: tuple[float, float],
                 other_range: tuple[float, float], ds: float, ds_max: float, max_steps: int):
        super().__init__(ds, ds_max, 1e-8, max_steps)
        self.sysm, self.forms, self.higher, self.sc, self.other = sysm, forms, higher, scale, other
        self.R_range, self.other_range = R_range, other_range
        self.u, self.t = u0, t0
        self.points, self.l1, self.bautin = [u0], [self.l1_at(u0)], []

    def l1_at(self, u: np.ndarray) -> float:
        x, _, _, w = self.sysm.split(u)
        return float(first_lyapunov(*self.forms.at(x, self.sysm.q(u)), w).real / w)

    def tangent(self, u: np.ndarray, orient: np.ndarray | None) -> np.ndarray:
        return null_tangent(self.sysm.DF(u) * self.sc, orient, normalize=False)

    # -- the corrector on the Hopf defining system -------------------------------------------
    def system(self, v):
        return self.sysm.F(v), self.sysm.DF(v)

    def converged(self, dv, F, sc) -> bool:
        return bool(np.max(np.abs(dv / sc)) < 1e-12)

    def unconverged(self, v):
        return v if np.max(np.abs(self.sysm.F(v))) < 1e-9 else None

    # -- the steps --------------------------------------------------------------------------
    def step(self, ds: float):
        v = self.newton(self.u, self.t, self.sc, ds)
        if v is None:
            return None
        return v, self.tangent(v, self.t), self.l1_at(v)

    def test_values(self, new) -> dict:
        return {"l1": self.l1[-1] if new is None else new[2]}

    def changes(self, kind: str, before: dict, after: dict) -> bool:
        return bool(before[kind] * after[kind] < 0)

    def locate(self, kind: str, new, ds: float, before: float, after: float):
        u, t = self.u, self.t
        sz = locate_zero(lambda s_: (self.l1_at(w) if (w := self.newton(u, t, self.sc, s_)) is not None else np.nan),
                         ds, before, after, s_tol=1e-12 * ds)
        w = self.newton(u, t, self.sc, sz)
        # A zero of l1, not a pole: where the Hopf curve meets a static crossing
        # (a zero-Hopf point) A is singular and l1 changes sign through infinity.
        if w is None or not abs(self.l1_at(w)) <= 1e-3 * max(abs(before), abs(after)):
            return None
        x, _, _, om = self.sysm.split(w)
        l2 = (second_lyapunov(self.forms, self.higher, x, self.sysm.q(w), om)[0] if self.higher is not None
              else float("nan"))
        return BautinPoint(R=float(w[-2]), gains={self.other: float(w[-1])}, omega0=float(om), l2=l2, x=x.copy())

    def accept(self, new, hits: list) -> None:
        v, tn, l1v = new
        self.bautin += hits
        self.points.append(v)
        self.l1.append(l1v)
        self.u, self.t = v, tn

    def end(self, new) -> str:
        v = new[0]
        if not (self.R_range[0] <= v[-2] <= self.R_range[1]):
            return f"left the {self.sysm.lm.continued} range"
        if not (self.other_range[0] <= v[-1] <= self.other_range[1]):
            return f"left the {self.other} range"
        if v[3 * self.sysm.n] <= 1e-9:
            return "omega0 -> 0 (a Bogdanov-Takens point)"
        return ""

    def budget_note(self) -> str:
        return f"max_steps = {self.max_steps} reached (incomplete)"

    def underflow_note(self) -> str:
        return "step size underflow (incomplete)"

    def finish(self, note: str, complete: bool) -> str:
        return note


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
    iR, iO = _places(model, other)
    u0 = np.concatenate([x0, vq.real, vq.imag, [omega0, q0[iR], q0[iO]]])
    scale = np.concatenate([1.0 + np.abs(u0[:-2]), [R_range[1] - R_range[0], other_range[1] - other_range[0]]])
    t_start = null_tangent(sysm.DF(u0) * scale, None, normalize=False)
    halves = []
    for sign in (1.0, -1.0):
        c = HopfCurveContinuation(sysm, forms, higher, u0, sign * t_start, scale, other, R_range, other_range, ds,
                                  ds_max, max_steps)
        why = c.run()
        halves.append((c.points, c.l1, c.bautin, why))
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
