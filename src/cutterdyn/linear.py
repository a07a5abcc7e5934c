"""Equilibrium, Jacobian, characteristic polynomial, Hurwitz determinants, crossing
search and transversality, all as functions of the resistance R.

The Jacobian, its derivatives and the characteristic-polynomial coefficients are taken
exactly from the symbolic model and lambdified once per model (:class:`LinearModel`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Mapping, Sequence

import numpy as np
import scipy.linalg as sla
import sympy as sp
from scipy.optimize import brentq, root

from .model import StateModel, per_model
from .symbols import PARAMETER_INDEX, PARAMETER_NAMES, param

__all__ = [
    "LinearModel",
    "Crossing",
    "EquilibriumError",
    "hurwitz_matrix",
    "hurwitz_determinants",
    "hurwitz_determinants_batch",
    "find_equilibria",
    "find_crossings",
    "find_crossings_in",
    "relabel_parameters",
    "exchange_parameters",
    "split_eigenvalues",
    "linear_model",
]


class EquilibriumError(RuntimeError):
    """No equilibrium was found in the searched region."""


def hurwitz_matrix(p: Sequence[float]) -> np.ndarray:
    """Hurwitz matrix of ``λ^n + p1 λ^(n-1) + ... + pn``, eq (21).

    Entry (i, j) (1-based) is ``p_{2i-j}`` with ``p_0 = 1`` and ``p_k = 0`` outside 0..n.
    """
    n = len(p)
    a = np.concatenate([[1.0], np.asarray(p, dtype=float)])
    H = np.zeros((n, n))
    for i in range(1, n + 1):
        for j in range(1, n + 1):
            k = 2 * i - j
            if 0 <= k <= n:
                H[i - 1, j - 1] = a[k]
    return H


def hurwitz_determinants(p: Sequence[float]) -> np.ndarray:
    """Leading principal minors Δ_1..Δ_n of the Hurwitz matrix."""
    H = hurwitz_matrix(p)
    return np.array([np.linalg.det(H[:k, :k]) for k in range(1, len(p) + 1)])


def hurwitz_determinants_batch(P: np.ndarray) -> np.ndarray:
    """:func:`hurwitz_determinants` of each row of ``P`` (shape (N, n)), in one pass per minor."""
    P = np.asarray(P, dtype=float)
    N, n = P.shape
    a = np.concatenate([np.ones((N, 1)), P, np.zeros((N, 1))], axis=1)  # index n + 1 holds the zeros
    k = 2 * np.arange(1, n + 1)[:, None] - np.arange(1, n + 1)[None, :]
    k = np.where((k >= 0) & (k <= n), k, n + 1)
    H = a[:, k]
    return np.stack([np.linalg.det(H[:, :m, :m]) for m in range(1, n + 1)], axis=1)


def split_eigenvalues(eig: np.ndarray) -> tuple[complex, np.ndarray]:
    """Split eigenvalues into a critical pair and the others.

    The pair is the complex eigenvalue with the largest positive imaginary part; with
    none, the real eigenvalue of largest real part. The others (the pair and its
    conjugate, or the two largest real ones, removed) are sorted by real part, most
    negative first, the order in which the paper lists λ3, λ4.
    """
    eig = np.asarray(eig, dtype=complex)
    scale = max(1.0, float(np.max(np.abs(eig))))
    cplx = np.where(eig.imag > 1e-9 * scale)[0]
    if cplx.size:
        k = cplx[np.argmax(eig.imag[cplx])]
        pair = eig[k]
        conj = np.argmin(np.abs(eig - np.conj(pair)) + (np.arange(eig.size) == k) * 1e300)
        rest = np.delete(eig, [k, conj])
    else:
        order = np.argsort(eig.real)
        pair = complex(eig[order[-1]].real, 0.0)
        rest = eig[order[:-2]]
    return pair, rest[np.argsort(rest.real)]


@dataclass(frozen=True)
class Crossing:
    """One crossing of the imaginary axis by the spectrum, at R = R0.

    Attributes
    ----------
    kind : {"hopf", "static", "unresolved"}
        ``unresolved``: a bracketed sign change whose root could not be located (R0 is the
        bracket's midpoint, the other numbers are nan).
    R0, omega0 : float
    dRe_dR, dIm_dR : float
        Transversality numbers d Re λ/dR, d Im λ/dR of the critical eigenvalue.
    loses_stability : bool
        All other eigenvalues are in the open left half-plane.
    others : tuple of complex
        The remaining eigenvalues at R0.
    p, delta : tuple of float
        Characteristic-polynomial coefficients and Hurwitz determinants at R0.
    dDelta_dR : float
        Derivative of the critical Hurwitz determinant (Δ_{n-1} for Hopf, p_n for static).
    equilibrium : tuple of float
    """

    kind: str
    R0: float
    omega0: float
    dRe_dR: float
    dIm_dR: float
    loses_stability: bool
    others: tuple
    p: tuple
    delta: tuple
    dDelta_dR: float
    equilibrium: tuple

    @property
    def conditions(self) -> dict[str, bool]:
        """The conditions of eq (22)/(32): p_i > 0, Δ_1..Δ_{n-2} > 0, the critical
        determinant zero and its R-derivative nonzero."""
        n = len(self.p)
        crit = self.delta[n - 2] if self.kind == "hopf" else self.p[-1]
        scale = max(1.0, max(abs(d) for d in self.delta[: n - 2] or (1.0,)))
        return {
            "p_positive": bool(all(x > 0 for x in self.p)),
            "delta_positive": bool(all(d > 0 for d in self.delta[: n - 2])),
            "delta_zero": bool(abs(crit) <= 1e-8 * scale),
            "transversal": bool(self.dDelta_dR != 0 and np.isfinite(self.dDelta_dR)),
        }


class LinearModel:
    """Lambdified linear analysis of one state model.

    Parameters
    ----------
    model : StateModel
    """

    def __init__(self, model: StateModel):
        self.model = model
        self.n = len(model.states)

    # Each numeric form is lambdified when first used: a job that never evaluates the
    # characteristic polynomial (the slowest to lambdify) or the R-derivatives pays nothing
    # for them.
    def _lambdify(self, expr, cse: bool = True):
        return sp.lambdify([self.model.states, self.model.parameters], expr, cse=cse)

    @cached_property
    def _jacobian_expr(self) -> sp.Matrix:
        return self.model.jacobian()

    @cached_property
    def _f(self):
        return self._lambdify(list(self.model.rhs))

    @cached_property
    def _J(self):
        return self._lambdify(self._jacobian_expr)

    @cached_property
    def _J_rows(self):
        return self._lambdify(self._jacobian_expr.tolist())  # nested lists: batches broadcast entry by entry

    @cached_property
    def _fR(self):
        return self._lambdify(list(self.model.rhs.diff(param("R"))))

    @cached_property
    def _JR(self):
        return self._lambdify(self._jacobian_expr.diff(param("R")))

    @cached_property
    def _Jx(self):
        return self._lambdify([self._jacobian_expr.diff(xi) for xi in self.model.states])

    @cached_property
    def _charpoly(self):
        return self._lambdify(list(self.model.characteristic_coefficients()), cse=False)

    # -- evaluation -----------------------------------------------------------------
    def rhs(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """f(x; p)."""
        return np.asarray(self._f(x, p), dtype=float)

    def jacobian(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """∂f/∂x at (x; p)."""
        return np.asarray(self._J(x, p), dtype=float)

    def charpoly(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """p_1..p_n of det(λI - J) at (x; p), from the exact symbolic charpoly."""
        return np.asarray(self._charpoly(x, p), dtype=float)

    # -- many points at once (rows of X and P) ----------------------------------------
    def _batch(self, fn, X: np.ndarray, P: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
        N = X.shape[0]
        out = fn(list(X.T), list(P.T))
        flat = np.empty((N,) + shape)
        # Constant entries come back as scalars: broadcast each entry over the batch.
        for idx in np.ndindex(*shape):
            e = out
            for i in idx:
                e = e[i]
            flat[(slice(None),) + idx] = e
        return flat

    def rhs_batch(self, X: np.ndarray, P: np.ndarray) -> np.ndarray:
        """f at each row of ``X`` (N, n) with the parameters of the same row of ``P`` (N, n_p)."""
        return self._batch(self._f, X, P, (self.n,))

    def jacobian_batch(self, X: np.ndarray, P: np.ndarray) -> np.ndarray:
        """∂f/∂x at each row pair, shape (N, n, n)."""
        return self._batch(self._J_rows, X, P, (self.n, self.n))

    def charpoly_batch(self, X: np.ndarray, P: np.ndarray) -> np.ndarray:
        """p_1..p_n at each row pair, shape (N, n)."""
        return self._batch(self._charpoly, X, P, (self.n,))

    def newton_batch(self, X0: np.ndarray, P: np.ndarray, max_iter: int = 20) -> tuple[np.ndarray, np.ndarray]:
        """Newton's method at every row at once; returns (X, converged), converged by the
        same test as :meth:`newton` (rows that fail are left for the caller to refine)."""
        X = np.array(X0, dtype=float)
        done = np.zeros(X.shape[0], dtype=bool)
        polished = False
        for _ in range(max_iter + 2):
            F, J = self.rhs_batch(X, P), self.jacobian_batch(X, P)
            res = np.max(np.abs(F), axis=1)
            scale = 1.0 + np.max(np.abs(J), axis=(1, 2)) * (1.0 + np.max(np.abs(X), axis=1))
            done = np.isfinite(res) & (res <= 1e-11 * scale)
            if polished:
                break
            # One step more once all pass: the test admits an error the quadratic step removes,
            # so the points agree with a tightly converged solver's to rounding.
            polished = bool(done.all())
            todo = np.isfinite(res) & (polished | ~done)
            try:
                X[todo] -= np.linalg.solve(J[todo], F[todo][..., None])[..., 0]
            except np.linalg.LinAlgError:
                break  # a singular Jacobian in the batch: the caller refines the rest one by one
        return X, done

    # -- equilibrium ----------------------------------------------------------------
    def newton(self, x0: np.ndarray, p: np.ndarray) -> np.ndarray | None:
        """Refine an equilibrium from ``x0``; None if Newton does not converge."""
        x0 = np.asarray(x0, dtype=float)
        if self._is_equilibrium(x0, p):
            return x0  # also where J is singular (static crossings), which Newton dislikes
        sol = root(lambda x: self.rhs(x, p), x0, jac=lambda x: self.jacobian(x, p),
                   method="hybr", options={"xtol": 1e-13})
        return sol.x if self._is_equilibrium(sol.x, p) else None

    def _is_equilibrium(self, x: np.ndarray, p: np.ndarray) -> bool:
        res = np.max(np.abs(self.rhs(x, p)))
        scale = 1.0 + np.max(np.abs(self.jacobian(x, p))) * (1.0 + np.max(np.abs(x)))
        return bool(np.isfinite(res) and res <= 1e-11 * scale)

    def equilibrium_derivative(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """dx_eq/dR = -J^{-1} ∂f/∂R (least squares where J is singular, i.e. at a static
        crossing, where the branch through a fixed equilibrium has ∂f/∂R = 0)."""
        J = self.jacobian(x, p)
        fR = np.asarray(self._fR(x, p), dtype=float)
        return -np.linalg.lstsq(J, fR, rcond=None)[0]

    def jacobian_derivative(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """Total dJ/dR along the equilibrium branch: ∂J/∂R + Σ ∂J/∂x_k dx_k/dR."""
        dx = self.equilibrium_derivative(x, p)
        Jx = [np.asarray(m, dtype=float) for m in self._Jx(x, p)]
        return np.asarray(self._JR(x, p), dtype=float) + sum(d * m for d, m in zip(dx, Jx))

    def eigenvalue_derivative(self, x: np.ndarray, p: np.ndarray, which: complex) -> complex:
        """dλ/dR of the eigenvalue nearest ``which``, from left and right eigenvectors."""
        J = self.jacobian(x, p)
        w, vl, vr = sla.eig(J, left=True, right=True)
        k = int(np.argmin(np.abs(w - which)))
        v, u = vr[:, k], vl[:, k]  # u^H J = λ u^H
        dJ = self.jacobian_derivative(x, p)
        return complex(u.conj() @ dJ @ v / (u.conj() @ v))


#: The :class:`LinearModel` of a model, built once per model object.
linear_model = per_model(LinearModel)


def _with_R(p: np.ndarray, R: float) -> np.ndarray:
    q = np.array(p, dtype=float)
    q[PARAMETER_INDEX["R"]] = R
    return q


def find_equilibria(lm: LinearModel, p: np.ndarray, omega_range: tuple[float, float] = (-500.0, 500.0),
                    n_starts: int = 41, box: float = 1e6) -> list[np.ndarray]:
    """Find the equilibria of a model in a searched region by multistart Newton.

    Starts lie along the speed axis (omega1 = omega2 = w for w in ``omega_range``; the
    other states 0), since at any equilibrium omega1 = omega2. Solutions are kept
    inside the box ``|x_i| <= box`` and ``omega`` in range, and de-duplicated.

    Returns
    -------
    list of numpy.ndarray
        Sorted by distance from the origin; empty if none was found.
    """
    names = lm.model.state_names
    iw = [names.index(n) for n in ("omega1", "omega2")]
    found: list[np.ndarray] = []
    lo, hi = omega_range
    for w in np.unique(np.concatenate([[0.0], np.linspace(lo, hi, n_starts)])):
        x0 = np.zeros(lm.n)
        x0[iw] = w
        x = lm.newton(x0, p)
        if x is None or np.max(np.abs(x)) > box or not (lo - 1e-9 <= x[iw[0]] <= hi + 1e-9):
            continue
        if all(np.max(np.abs(x - y)) > 1e-7 * (1 + np.max(np.abs(y))) for y in found):
            found.append(x)
    return sorted(found, key=lambda y: float(np.linalg.norm(y)))


def nearest_equilibrium(lm: LinearModel, p: np.ndarray, omega_range: tuple[float, float] = (-500.0, 500.0),
                        n_starts: int = 41) -> np.ndarray | None:
    """The equilibrium nearest the origin, or None if there is none in the searched region.

    Newton from the origin first: it lands on the nearest equilibrium in the ordinary
    case and costs one step where the origin is itself one; where it fails or lands
    farther out, the multistart search of :func:`find_equilibria` decides.
    """
    x = lm.newton(np.zeros(lm.n), p)
    if x is not None and np.max(np.abs(x)) <= 1e-9:
        return x
    eqs = find_equilibria(lm, p, omega_range, n_starts)
    return eqs[0] if eqs else None


@dataclass
class RScan:
    """The linear analysis sampled over a grid of R (for tables and plots)."""

    R: np.ndarray
    equilibria: np.ndarray
    p: np.ndarray
    delta: np.ndarray
    eig: np.ndarray


_SCAN_CHUNK = 16


def scan_R(lm: LinearModel, p: np.ndarray, R_values: np.ndarray, x_start: np.ndarray) -> RScan:
    """Follow the equilibrium along R, a chunk of grid points at a time.

    Each chunk is solved by one batched Newton iteration from the tangent predictor at the
    last point found (dx/dR from the Jacobian), so the branch is followed as by stepping
    point to point; a point whose batched Newton fails, or whose step from its neighbour is
    far from the predictor's, is refined on its own from the previous point. A start where
    f is exactly zero at every R is the branch itself.
    """
    R_values = np.asarray(R_values, dtype=float)
    N = R_values.size
    P = np.tile(np.asarray(p, dtype=float), (N, 1))
    P[:, PARAMETER_INDEX["R"]] = R_values
    X = np.empty((N, lm.n))
    x = np.array(x_start, dtype=float)
    R_prev, i = None, 0
    X0 = np.tile(x, (N, 1))
    if np.all(lm.rhs_batch(X0, P) == 0.0):
        # A branch that R does not move (the origin, where the paper's scenarios sit): every
        # predictor and Newton step below would be exactly zero, so the start is the branch.
        X[:], i = X0, N
    while i < N:
        j = min(N, i + _SCAN_CHUNK)
        dR = R_values[i:j] - (R_values[i] if R_prev is None else R_prev)
        slope = lm.equilibrium_derivative(x, P[i] if R_prev is None else _with_R(p, R_prev))
        guess = x + dR[:, None] * slope[None, :]
        Xc, ok = lm.newton_batch(guess, P[i:j])
        # The batch may land on another branch where the predictor is poor: check each step.
        prev = np.vstack([x[None, :], Xc[:-1]])
        bound = 1e-3 * (1.0 + np.max(np.abs(prev), axis=1)) + 10 * np.max(np.abs(guess - prev), axis=1)
        bad = np.flatnonzero(~ok | ~(np.max(np.abs(Xc - guess), axis=1) <= bound))
        # From the first doubtful point on, step point by point from the previous one.
        for k in range(bad[0] if bad.size else j - i, j - i):
            xn = lm.newton(x if k == 0 else Xc[k - 1], P[i + k])
            if xn is None:
                raise EquilibriumError(f"the equilibrium branch is lost at R = {R_values[i + k]:.6g}")
            Xc[k] = xn
        X[i:j] = Xc
        x, R_prev, i = Xc[-1], R_values[j - 1], j
    C = lm.charpoly_batch(X, P)
    eig = np.linalg.eigvals(lm.jacobian_batch(X, P))
    return RScan(R_values, X, C, hurwitz_determinants_batch(C), eig)


def find_crossings(lm: LinearModel, p: np.ndarray, R_range: tuple[float, float], n_grid: int = 400,
                   x_start: np.ndarray | None = None) -> tuple[list[Crossing], RScan]:
    """Locate every crossing of the imaginary axis by the spectrum in an R range.

    Sign changes of Δ_{n-1}(R) (a pair λ_i + λ_j = 0, by Orlando's formula) and of
    p_n(R) (a zero eigenvalue) are bracketed on a grid and refined by Brent's method
    to 1e-12 relative. Each root is confirmed by the eigenvalues: a pure imaginary pair
    is a Hopf crossing, a zero eigenvalue a static one; a real pair ±a (Δ_{n-1} = 0
    without a crossing) is dropped.

    Parameters
    ----------
    lm : LinearModel
    p : array
        Parameters (R is replaced along the scan).
    R_range : (float, float)
    n_grid : int
    x_start : array, optional
        Equilibrium guess at the lower end; by default the one nearest the origin.

    Returns
    -------
    crossings : list of Crossing
        Ordered by R.
    scan : RScan
        The grid data.
    """
    lo, hi = R_range
    # Over several decades a linear grid would put all its points in the top one, missing
    # every crossing below it: bracket on a log-spaced grid there.
    R_grid = np.geomspace(lo, hi, n_grid) if 0 < lo and hi > 1e3 * lo else np.linspace(lo, hi, n_grid)
    if x_start is None:
        # The one nearest the origin, as find_equilibria's first; the origin itself costs one step.
        x_start = nearest_equilibrium(lm, _with_R(p, lo))
        if x_start is None:
            raise EquilibriumError(f"no equilibrium found at R = {lo:.6g}")
    scan = scan_R(lm, p, R_grid, x_start)
    n = lm.n

    def eq_at(R: float) -> np.ndarray:
        k = int(np.argmin(np.abs(R_grid - R)))
        x = lm.newton(scan.equilibria[k], _with_R(p, R))
        if x is None:
            raise EquilibriumError(f"the equilibrium branch is lost at R = {R:.6g}")
        return x

    def delta_crit(R: float) -> float:
        return float(hurwitz_determinants(lm.charpoly(eq_at(R), _with_R(p, R)))[n - 2])

    def p_last(R: float) -> float:
        return float(lm.charpoly(eq_at(R), _with_R(p, R))[-1])

    crossings = []
    for kind, fun, series in (("hopf", delta_crit, scan.delta[:, n - 2]), ("static", p_last, scan.p[:, -1])):
        s = np.sign(series)
        # Brackets between successive grid points with a sign: a root exactly on a grid point
        # (Δ = 0 there) is bracketed by its two neighbours, not lost between two half-cells.
        signed = np.flatnonzero(s)
        for a, b in zip(signed[:-1], signed[1:]):
            if not s[a] * s[b] < 0:
                continue
            try:
                R0 = brentq(fun, R_grid[a], R_grid[b], xtol=1e-15, rtol=1e-13, maxiter=200)
                c = _make_crossing(lm, p, R0, eq_at(R0), kind, fun)
            except (RuntimeError, ValueError, EquilibriumError):
                # Reported, never raised: the sign change is real, its root is not located.
                crossings.append(_unresolved(R_grid[a], R_grid[b], scan.equilibria[a], n))
                continue
            if c is not None:
                crossings.append(c)
    return sorted(crossings, key=lambda c: c.R0), scan


def _unresolved(a: float, b: float, x: np.ndarray, n: int) -> Crossing:
    """A sign change whose root the finder could not locate: kind ``unresolved``, at the midpoint."""
    nan = float("nan")
    return Crossing(kind="unresolved", R0=float(0.5 * (a + b)), omega0=nan, dRe_dR=nan, dIm_dR=nan,
                    loses_stability=False, others=(), p=(nan,) * n, delta=(nan,) * n, dDelta_dR=nan,
                    equilibrium=tuple(float(v) for v in x))


def _make_crossing(lm: LinearModel, p: np.ndarray, R0: float, x: np.ndarray, kind: str, fun) -> Crossing | None:
    q = _with_R(p, R0)
    J = lm.jacobian(x, q)
    eig = np.linalg.eigvals(J)
    scale = max(1.0, float(np.max(np.abs(eig))))
    if kind == "hopf":
        upper = np.flatnonzero(eig.imag > 1e-9 * scale)
        if upper.size == 0:
            return None  # Δ_{n-1} = 0 from a real pair ±a: no crossing
        # The crossing pair is the one on the axis, not the fastest (a slow controller mode
        # can cross while the shaft mode is off it).
        k = upper[int(np.argmin(np.abs(eig[upper].real)))]
        pair = eig[k]
        if abs(pair.real) > 1e-6 * max(1.0, abs(pair)):
            return None  # Δ_{n-1} = 0 from a real pair ±a: no crossing
        conj = int(np.argmin(np.abs(eig - np.conj(pair)) + (np.arange(eig.size) == k) * 1e300))
        others = np.delete(eig, [k, conj])
        others = others[np.argsort(others.real)]
        which = complex(0.0, pair.imag)
        omega0 = float(pair.imag)
    else:
        k = int(np.argmin(np.abs(eig)))
        which = 0.0
        others = np.sort_complex(np.delete(eig, k))
        others = others[np.argsort(others.real)]
        omega0 = 0.0
    dl = lm.eigenvalue_derivative(x, q, which)
    h = 1e-6 * R0
    dD = (fun(R0 + h) - fun(R0 - h)) / (2 * h)
    c = lm.charpoly(x, q)
    return Crossing(
        kind=kind, R0=float(R0), omega0=omega0, dRe_dR=dl.real, dIm_dR=dl.imag if kind == "hopf" else 0.0,
        loses_stability=bool(np.all(np.asarray(others).real < -1e-9 * scale)),
        others=tuple(complex(e) for e in others), p=tuple(float(v) for v in c),
        delta=tuple(float(v) for v in hurwitz_determinants(c)), dDelta_dR=float(dD),
        equilibrium=tuple(float(v) for v in x),
    )


_exchanged = per_model(lambda model: {})  # each model's exchanged copies, by the pair


def exchange_parameters(model: StateModel, p: np.ndarray, a: str, b: str) -> tuple[StateModel, np.ndarray]:
    """The model and parameter vector with parameters ``a`` and ``b`` exchanged.

    An exact renaming of two symbols: a stage that works in R (a crossing search, the design
    chart's R axis) or in Kn (the chart's other axis) then works in any parameter, the
    result's "R" (or "Kn") being the value of the other.
    """
    from dataclasses import replace

    names = list(model.parameter_names)
    for n in (a, b):
        if n not in names:
            raise ValueError(f"{n!r} is not a parameter of the model")
    if a == b:
        return model, np.array(p, dtype=float)
    # One exchanged model per model and pair, so that its numeric forms (linear_model, ...)
    # are built once however often a stage exchanges the same two parameters.
    swaps = _exchanged(model)
    if (a, b) not in swaps:
        A, B = model.parameters[names.index(a)], model.parameters[names.index(b)]
        swap = {A: B, B: A}
        cp = model.characteristic_coefficients()
        swaps[(a, b)] = replace(model, rhs=model.rhs.xreplace(swap), charpoly=tuple(c.xreplace(swap) for c in cp))
    swapped = swaps[(a, b)]
    q = np.array(p, dtype=float)
    ia, ib = names.index(a), names.index(b)
    q[[ia, ib]] = q[[ib, ia]]
    return swapped, q


def relabel_parameters(model: StateModel, p: np.ndarray,
                       slots: Mapping[str, str]) -> tuple[StateModel, np.ndarray]:
    """The model and parameter vector with parameter ``slots[s]`` in the place of ``s``.

    A sequence of :func:`exchange_parameters`: a stage written over the places R, Kn and Kc
    (the design chart) then works over any parameters, ``{"R": "Kc", "Kn": "Kd"}`` putting Kc
    where the stage continues R and Kd where it steps Kn (the displaced R and Kn take the
    vacated places). The names in ``slots`` must be distinct.
    """
    wanted = list(slots.values())
    if len(set(wanted)) != len(wanted):
        raise ValueError(f"the parameters {wanted} are not distinct")
    names = list(model.parameter_names)
    held = {n: n for n in names}          # place -> the parameter it holds
    m, q = model, np.array(p, dtype=float)
    for place, name in slots.items():
        if name not in names:
            raise ValueError(f"{name!r} is not a parameter of the model")
        where = next(k for k, v in held.items() if v == name)
        if where != place:
            m, q = exchange_parameters(m, q, place, where)
            held[place], held[where] = held[where], held[place]
    return m, q


def find_crossings_in(model: StateModel, p: np.ndarray, name: str, value_range: tuple[float, float],
                      n_grid: int = 400) -> list[Crossing]:
    """Every crossing of the imaginary axis as the parameter ``name`` (a gain, say) runs over
    ``value_range``, the others (R among them) held at ``p``.

    The model with R and ``name`` exchanged (:func:`exchange_parameters`) is scanned in its
    "R" by :func:`find_crossings`. Each crossing's ``R0`` is then the value of ``name``, and
    ``dRe_dR``, ``dIm_dR``, ``dDelta_dR`` are derivatives in it.
    """
    swapped, q = exchange_parameters(model, p, "R", name)
    return find_crossings(linear_model(swapped), q, value_range, n_grid)[0]


def parameter_vector(params: Mapping[str, float], **overrides: float) -> np.ndarray:
    """Parameters in :data:`PARAMETER_NAMES` order, then a scenario's law parameters sorted by
    name (the order of :attr:`StateModel.parameter_names`), with overrides."""
    d = dict(params)
    d.update(overrides)
    extra = sorted(set(d) - set(PARAMETER_NAMES))
    return np.array([float(d[n]) for n in (*PARAMETER_NAMES, *extra)])


__all__.append("parameter_vector")
__all__.append("nearest_equilibrium")
__all__.append("scan_R")
__all__.append("RScan")
