"""An equilibrium branch in R, with its Hopf, fold and branch points located
(:func:`cutterdyn.bifurcation.picture.equilibrium_picture` follows every branch).

Pseudo-arclength continuation of ``f(x; R) = 0`` in ``u = (x, R)``, scaled so that one
unit of arclength is a relative change of the state and a fixed fraction of the R range.
Between two accepted points three test functions are watched:

- LP: the R component of the oriented tangent;
- BP: ``det [f_u; t^T]``, which changes sign where two branches cross (it does not at a
  fold, where the tangent turns smoothly);
- HB: the Hurwitz determinant Δ_{n-1} (zero where two eigenvalues sum to zero), kept as
  a Hopf point only where the eigenvalues show a pure imaginary pair.

Each sign change is located by :func:`cutterdyn.bifurcation.continuation.locate_zero`. At a
branch point the other branch is followed from the two-dimensional null space of
``f_u`` (branch switching), in both directions. A branch that leaves the R range ends on
the bound it crosses. :func:`trace_equilibrium` follows one branch from a point to another value of R.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..linear.crossings import critical_pair
from ..linear.numeric import LinearModel
from ..model.state_model import CONFIGURED
from ..nonlinear.lyapunov import MultilinearForms, criticality, hopf_coefficients
from ..parameters import with_continued
from .continuation import Continuation, locate_zero
from .equilibrium_curve import _Curve, equilibrium_curve
from .points import SpecialPoint

__all__ = ["EquilibriumBranch", "EquilibriumSettings", "EquilibriumContinuation", "equilibrium_at", "trace_equilibrium",
           "POINT_FIELDS"]


@dataclass(frozen=True)
class EquilibriumSettings:
    """Numerical settings of the equilibrium continuation."""

    ds: float = 0.01          # first step, in scaled arclength
    ds_max: float = 0.02      # 1/ds_max points at least across the R range
    max_steps: int = 3000     # a safety limit: reaching it ends the branch as incomplete
    newton_tol: float = 1e-12
    omega_range: tuple[float, float] = (-500.0, 500.0)
    box: float = 1e6


@dataclass
class EquilibriumBranch:
    """One branch of equilibria.

    Attributes
    ----------
    id : str
    R, x, n_unstable, max_re : lists, one entry per point
    special : list of SpecialPoint
        Its HB, LP and BP points, located, and its END.
    origin : str
        Where it was started (a seed equilibrium, or a branch point of another branch).
    """

    id: str
    R: list = field(default_factory=list)
    x: list = field(default_factory=list)
    n_unstable: list = field(default_factory=list)
    n_real_unstable: list = field(default_factory=list)  # of them, real eigenvalues (a static instability)
    max_re: list = field(default_factory=list)
    at_special: list = field(default_factory=list)   # the point is a located special point
    special: list = field(default_factory=list)
    origin: str = ""

    @property
    def end(self) -> str:
        ends = [sp.note for sp in self.special if sp.type == "END"]
        return "; ".join(ends)

    def contains(self, x: np.ndarray, R: float, tol: float = 1e-4) -> bool:
        """Whether the point (x, R) lies on this branch (linear interpolation between points)."""
        for k in range(len(self.R) - 1):
            r0, r1 = self.R[k], self.R[k + 1]
            if min(r0, r1) - 1e-12 <= R <= max(r0, r1) + 1e-12:
                w = 0.0 if r1 == r0 else (R - r0) / (r1 - r0)
                xi = (1 - w) * self.x[k] + w * self.x[k + 1]
                if np.max(np.abs(xi - x) / (1.0 + np.abs(x))) < tol:
                    return True
        return any(abs(r - R) < 1e-12 and np.max(np.abs(xx - x) / (1.0 + np.abs(x))) < tol
                   for r, xx in zip(self.R, self.x))


#: The per-point lists of an :class:`EquilibriumBranch`.
POINT_FIELDS = ("R", "x", "n_unstable", "n_real_unstable", "max_re", "at_special")


def _out_of_bounds(u: np.ndarray, R_range: tuple[float, float], iw: int, s: EquilibriumSettings,
                   names: tuple[str, str] = ("R", "speed"), bounded: bool = True) -> str:
    """Why ``u`` is outside the searched region ('' if it is not); ``names``: the continuation
    parameter's and the measured state's (the paper's: R and the speed); ``bounded``: whether the
    measured state is held to ``s.omega_range`` (the model's :attr:`StateModel.search_axes`' flag:
    the paper's speeds are, a configured model's states only by the box)."""
    if not R_range[0] <= u[-1] <= R_range[1]:
        return f"left the {names[0]} range"
    if bounded and not s.omega_range[0] <= u[iw] <= s.omega_range[1]:
        return f"left the searched {names[1]} range"
    if np.max(np.abs(u[:-1])) > s.box:
        return "left the searched state box"
    return ""


class EquilibriumContinuation(Continuation):
    """One direction of an equilibrium branch: the defining system f(x; R) = 0 in u = (x, R), the
    test functions LP, BP and HB (see the module docstring), and the end at the R range, the
    searched speed range or the state box.

    The points are appended to ``branch``; the branch points found that are not yet in
    ``known_bp`` are in :attr:`new_bps` after :meth:`run`, as (u, switching direction, note),
    for the caller to follow.
    """

    tests = ("LP", "BP", "HB")
    max_iter = 20

    def changes(self, kind: str, before: dict, after: dict) -> bool:
        # On a branch vertical in R (a line of equilibria) or one that nears a bound of R only at
        # infinity, the tangent's R component is rounding: its sign changes are no folds.
        if kind == "LP" and max(abs(before["LP"]), abs(after["LP"])) < 1e-9:
            return False
        return super().changes(kind, before, after)

    def __init__(self, curve: _Curve, u0: np.ndarray, t0: np.ndarray, branch: EquilibriumBranch, *,
                 R_range: tuple[float, float], iw: int, forms: MultilinearForms | None, known_bp: list,
                 switch: bool = False):
        s = curve.s
        super().__init__(s.ds, s.ds_max, 1e-8, s.max_steps)
        self.curve, self.branch, self.R_range, self.iw, self.forms, self.known_bp = curve, branch, R_range, iw, forms, known_bp
        self.new_bps: list = []
        self.u = u0.copy()
        self.sc = curve.scale(self.u)
        # At a branch point the null space is two-dimensional and its SVD may return the known
        # branch's tangent: a switch starts along the direction it was given.
        self.t = t0 / np.linalg.norm(t0) if switch else curve.tangent(self.u, self.sc, t0.copy())
        self.tests_now = curve.tests(self.u, self.t, self.sc)
        self._record(self.u)

    def _record(self, v: np.ndarray, special: bool = False) -> None:
        n_u, mre, eig = self.curve.stability(v)
        b = self.branch
        b.R.append(float(v[-1]))
        b.x.append(v[:-1].copy())
        b.n_unstable.append(n_u)
        b.n_real_unstable.append(self.curve.real_unstable(eig))
        b.max_re.append(mre)
        b.at_special.append(special)

    # -- the corrector on f(x; R) = 0 ---------------------------------------------------
    def system(self, v):
        c = self.curve
        return c.lm.rhs(v[:-1], c.q(v[-1])), c.D(v)

    def converged(self, dv, F, sc) -> bool:
        return bool(np.abs(dv / sc).max() < self.curve.s.newton_tol)

    def solution(self, v, iterations):
        return v if np.all(np.isfinite(v)) else None

    def unconverged(self, v):
        c = self.curve
        F = c.lm.rhs(v[:-1], c.q(v[-1]))
        return v if np.max(np.abs(F)) < 1e-8 * (1 + np.max(np.abs(c.D(v)))) else None

    # -- the steps ----------------------------------------------------------------------
    def step(self, ds: float):
        c = self.curve
        v = self.newton(self.u, self.t, self.sc, ds)
        if v is None:
            return None
        t_new = c.tangent(v, self.sc, self.t)
        if t_new @ self.t < np.cos(0.3) and ds > 1e-6:
            return None  # the tangent turned too far in one step: retry smaller
        tests_new = c.tests(v, t_new, self.sc)
        flips = [k for k in self.tests if self.changes(k, self.tests_now, tests_new)]
        if not flips and ds > 1e-6 and c.stability(v)[0] != self.branch.n_unstable[-1]:
            # The stability changed with no test function changing sign: two crossings in one
            # step cancelled (a slow controller mode and the shaft mode, say). Split the step.
            return None
        return v, t_new, tests_new

    def test_values(self, new) -> dict:
        return self.tests_now if new is None else new[2]

    def locate(self, kind: str, new, ds: float, before: float, after: float):
        c, u, t, sc = self.curve, self.u, self.t, self.sc
        v, t_new, _ = new

        def point(theta):
            # Near a branch point the corrector can land on the other branch (where that branch takes
            # the fixed component's value along all of it: a branch vertical in that state): such a
            # point is no point of this step; the next component is fixed instead.
            for rank in range(2):
                w = c.correct_between(u, v, sc, theta, rank)
                if w is not None and _within(w, u, v, t, t_new, sc):
                    return w
            return None

        seen: list[tuple[float, np.ndarray]] = []

        def at(theta):
            w = point(theta)
            if w is None:
                return np.nan  # the root finder bisects instead
            value = c.tests(w, c.tangent(w, sc, t), sc)[kind]
            seen.append((abs(value), w))
            return value

        theta = locate_zero(at, 1.0, before, after, s_tol=1e-13)
        w = point(theta)
        if w is None and seen:
            # At a branch point itself Newton may take either branch: this one's located point nearest it.
            w = min(seen, key=lambda e: e[0])[1]
        if w is None or not self.R_range[0] <= w[-1] <= self.R_range[1]:
            return None  # (a point beyond the range's bound, where the branch ends, is none of its points)
        if kind == "LP":
            d0, d1 = w[-1] - u[-1], w[-1] - v[-1]
            if d0 * d1 < 0 or max(abs(d0), abs(d1)) <= 1e-12 * (abs(w[-1]) + c.R_scale):
                return None  # R is no extremum there above rounding: no fold
        pt = _classify(c, w, kind, self.branch.id, self.forms)
        if pt is None:
            return None
        if kind == "BP":
            if any(abs(w[-1] - r) <= 1e-7 * abs(r) and np.max(np.abs(w[:-1] - xb) / (1 + np.abs(xb))) < 1e-5
                   for r, xb in self.known_bp):
                return None  # where this branch was born, or a crossing already followed
            self.known_bp.append((w[-1], w[:-1].copy()))
            d = _switch_direction(c, w, c.tangent(w, sc, t), sc)
            if d is not None:
                self.new_bps.append((w, d, f"BP of {self.branch.id} at {self.curve.lm.continued} = {w[-1]:.10g}"))
        self.branch.special.append(pt)
        return theta, w

    def accept(self, new, hits: list) -> None:
        v, t_new, tests_new = new
        located = sorted(hits, key=lambda h: h[0])
        for k, (th, w) in enumerate(located):
            if k:
                # An ordinary point between two located ones, so that the state between them
                # (e.g. unstable only through its oscillatory modes) is on record.
                mid = self.curve.correct_between(self.u, v, self.sc, 0.5 * (located[k - 1][0] + th))
                if mid is not None:
                    self._record(mid)
            self._record(w, special=True)  # in its place along the step: stability changes exactly there
        self.u, self.t, self.sc, self.tests_now = v, t_new, self.curve.scale(v), tests_new
        self._record(self.u)

    def end(self, new) -> str:
        model = self.curve.lm.model
        names = ("R", "speed") if model.system != CONFIGURED else (model.parameter_names[0], model.measured_state)
        why = _out_of_bounds(self.u, self.R_range, self.iw, self.curve.s, names, bounded=model.search_axes[1])
        if not self.R_range[0] <= self.u[-1] <= self.R_range[1]:
            self._end_on_bound()
        return why

    def _end_on_bound(self) -> None:
        """Move the branch's last point, just outside the R range, onto the bound it crossed: the
        equilibrium there by Newton from the chord between the last two points."""
        b, c = self.branch, self.curve
        lo, hi = self.R_range
        bound = lo if self.u[-1] < lo else hi
        R0, R1 = b.R[-2], b.R[-1]
        theta = (bound - R0) / (R1 - R0) if R1 != R0 else 1.0
        chord = b.x[-2] + theta * (b.x[-1] - b.x[-2])
        x = c.lm.newton(chord, c.q(bound))
        if x is None or np.max(np.abs(x - chord) / (np.abs(b.x[-1] - b.x[-2]) + 1e-9 * (1 + np.abs(chord)))) > 2:
            # (no equilibrium of this branch on the bound: Newton went to another branch's, or none, as
            # where the branch nears the bound only at infinity): the last point stays where it left.
            return
        for name in POINT_FIELDS:
            getattr(b, name).pop()
        self.u = np.concatenate([x, [bound]])
        self._record(self.u)

    def finish(self, note: str, complete: bool) -> list:
        self.branch.special.append(SpecialPoint("END", self.branch.id, float(self.u[-1]), x=self.u[:-1].copy(),
                                                note=note))
        return self.new_bps


def _within(w: np.ndarray, u: np.ndarray, v: np.ndarray, tu: np.ndarray, tv: np.ndarray, sc: np.ndarray) -> bool:
    """Whether ``w`` lies in the box spanned by the step from ``u`` to ``v`` (tangents ``tu``,
    ``tv``), widened in each component by half its extent plus the bulge a curved step can
    have there (a fold of R inside the step), but no more."""
    ext = np.abs(v - u)
    L = float(np.linalg.norm((v - u) / sc))
    pad = 0.5 * ext + 0.25 * L * (np.abs(tu) + np.abs(tv)) * sc + 1e-12 * (1.0 + np.abs(u))
    return bool(np.all(w >= np.minimum(u, v) - pad) and np.all(w <= np.maximum(u, v) + pad))


def _classify(curve: _Curve, w: np.ndarray, kind: str, bid: str, forms: MultilinearForms | None) -> SpecialPoint | None:
    x, R = w[:-1].copy(), float(w[-1])
    if kind == "LP":
        return SpecialPoint("LP", bid, R, x=x, note="fold of equilibria")
    if kind == "BP":
        return SpecialPoint("BP", bid, R, x=x, note="branch point: a real eigenvalue crosses zero")
    n_u, _, eig = curve.stability(w)
    scale = max(1.0, float(np.max(np.abs(eig))))
    k = critical_pair(eig)
    if k is None:
        return None  # Δ_{n-1} = 0 from a real pair ±a (a neutral saddle): no Hopf point
    omega0 = float(eig[k].imag)
    data = {"omega0": omega0, "n_unstable_other": int(np.sum(np.delete(eig.real, np.argsort(np.abs(eig.real))[:2])
                                                              > 1e-10 * scale))}
    note = f"omega0 = {omega0:.10g}"
    if forms is not None:
        hc = hopf_coefficients(forms, x, curve.q(R), omega0)
        data.update(l1=hc.l1, psi=hc.psi)
        note += f"; l1 = {hc.l1:.6g} ({criticality(hc.l1)})"
    return SpecialPoint("HB", bid, R, period=2 * np.pi / omega0, x=x, note=note, data=data)


def _switch_direction(curve: _Curve, w: np.ndarray, t: np.ndarray, sc: np.ndarray) -> np.ndarray | None:
    """The direction of the other branch through a branch point: the null vector of the
    scaled ``f_u`` orthogonal to the current tangent."""
    V = np.linalg.svd(curve.D(w) * sc)[2][-2:]
    best = None
    for phi in V:
        d = phi - (phi @ t) * t
        if best is None or np.linalg.norm(d) > np.linalg.norm(best):
            best = d
    if best is None or np.linalg.norm(best) < 1e-6:
        return None
    return best / np.linalg.norm(best)


def equilibrium_at(lm: LinearModel, eq: EquilibriumBranch, p: np.ndarray, R: float) -> np.ndarray:
    """The equilibrium of branch ``eq`` at R (the other parameters ``p``), by Newton from its
    nearest continued point (the origin where the branch is the origin: a PI loop's integrator
    state, say, is not)."""
    x = np.asarray(eq.x[int(np.argmin(np.abs(np.asarray(eq.R) - R)))], dtype=float)
    if not np.any(x):
        return np.zeros(lm.n)
    found = lm.newton(x, with_continued(p, R))
    return x if found is None else found


def trace_equilibrium(lm: LinearModel, p: np.ndarray, x: np.ndarray, R_from: float, R_to: float,
                      settings: EquilibriumSettings = EquilibriumSettings()) -> np.ndarray | None:
    """The equilibrium at ``R_to`` on the branch through ``x`` at ``R_from``, followed by arclength
    (through its folds) from there, heading toward ``R_to`` first and then the other way; None where
    both ends of the branch stop short of it, or stray beyond ``R_from`` by the distance between the
    two (the range it is followed in ends on ``R_to`` and as far the other side of ``R_from``)."""
    w = abs(R_to - R_from)
    R_range = (R_to, R_from + w) if R_to < R_from else (R_from - w, R_to)
    curve = equilibrium_curve(lm, p, R_range, settings)
    u = np.concatenate([np.asarray(x, dtype=float), [R_from]])
    t = curve.tangent(u, curve.scale(u), None)
    t = t if (R_to - R_from) * t[-1] >= 0 else -t
    for d in (t, -t):
        branch = EquilibriumBranch(id="trace")
        EquilibriumContinuation(curve, u, d, branch, R_range=R_range, iw=lm.model.measured_index, forms=None,
                                known_bp=[]).run()
        if abs(branch.R[-1] - R_to) <= 1e-9 * max(abs(R_to), w):
            return lm.newton(np.asarray(branch.x[-1], dtype=float), with_continued(p, R_to))
    return None
