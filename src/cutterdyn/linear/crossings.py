"""Crossings of the imaginary axis by the spectrum in R: Hopf points (Δ_{n-1} = 0) and
static crossings (p_n = 0), located on a grid and refined by Brent's method, each confirmed
by the eigenvalues, with the transversality numbers dRe λ/dR, dIm λ/dR from left and right
eigenvectors and the conditions of eqs (22)/(32).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.optimize import brentq

from ..model.relabel import exchange_parameters
from ..model.state_model import StateModel
from ..parameters import with_continued
from .equilibria import BranchLostError, EquilibriumError, RScan, nearest_equilibrium, scan_R
from .hurwitz import hurwitz_determinant, hurwitz_determinants
from .numeric import LinearModel, linear_model

__all__ = ["split_eigenvalues", "Crossing", "crossing_at", "find_crossings", "find_crossings_before_loss",
           "find_crossings_in", "boundary_crossing",
           "critical_pair", "tracked_real_part"]


def _without_pair(eig: np.ndarray, k: int) -> np.ndarray:
    """The eigenvalues without ``eig[k]`` and its conjugate, sorted by real part, most negative first."""
    conj = np.argmin(np.abs(eig - np.conj(eig[k])) + (np.arange(eig.size) == k) * 1e300)
    rest = np.delete(eig, [k, conj])
    return rest[np.argsort(rest.real)]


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
        return eig[k], _without_pair(eig, k)
    order = np.argsort(eig.real)
    rest = eig[order[:-2]]
    return complex(eig[order[-1]].real, 0.0), rest[np.argsort(rest.real)]


@dataclass(frozen=True)
class Crossing:
    """One crossing of the imaginary axis by the spectrum, where the searched parameter (R, or
    the gain a search runs over) has the value ``value`` (R0 of eqs (22)/(32) in R).

    Attributes
    ----------
    kind : {"hopf", "static", "unresolved"}
        ``unresolved``: a bracketed sign change whose root could not be located (``value`` is
        the bracket's midpoint, the other numbers are nan).
    value, omega0 : float
    dRe, dIm : float
        Transversality numbers d Re λ/dp, d Im λ/dp of the critical eigenvalue, in the searched
        parameter p.
    loses_stability : bool
        All other eigenvalues are in the open left half-plane.
    others : tuple of complex
        The remaining eigenvalues at the crossing.
    p, delta : tuple of float
        Characteristic-polynomial coefficients and Hurwitz determinants at the crossing.
    dDelta : float
        Derivative of the critical Hurwitz determinant (Δ_{n-1} for Hopf, p_n for static) in the
        searched parameter.
    equilibrium : tuple of float
    """

    kind: str
    value: float
    omega0: float
    dRe: float
    dIm: float
    loses_stability: bool
    others: tuple
    p: tuple
    delta: tuple
    dDelta: float
    equilibrium: tuple

    @property
    def conditions(self) -> dict[str, bool]:
        """The conditions of eq (22)/(32): p_i > 0, Δ_1..Δ_{n-2} > 0, the critical
        determinant zero and its R-derivative nonzero. The two on the Δ_k are None (not
        evaluable) where a determinant overflows a float (a large model's)."""
        n = len(self.p)
        crit = self.delta[n - 2] if self.kind == "hopf" else self.p[-1]
        scale = max(1.0, max(abs(d) for d in self.delta[: n - 2] or (1.0,)))
        finite = bool(np.all(np.isfinite(self.delta)))
        return {
            "p_positive": bool(all(x > 0 for x in self.p)),
            "delta_positive": bool(all(d > 0 for d in self.delta[: n - 2])) if finite else None,
            "delta_zero": bool(abs(crit) <= 1e-8 * scale) if finite else None,
            "transversal": bool(self.dDelta != 0 and np.isfinite(self.dDelta)),
        }


def find_crossings(lm: LinearModel, p: np.ndarray, R_range: tuple[float, float], n_grid: int = 400,
                   x_start: np.ndarray | None = None, kinds: tuple[str, ...] = ("hopf", "static")
                   ) -> tuple[list[Crossing], RScan]:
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
    kinds : tuple of str
        The kinds located (a caller that needs the Hopf points only skips the static ones).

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
        x_start = nearest_equilibrium(lm, with_continued(p, lo))
        if x_start is None:
            raise EquilibriumError(f"no equilibrium found at {lm.continued} = {lo:.6g}")
    scan = scan_R(lm, p, R_grid, x_start)
    n = lm.n

    def eq_at(R: float) -> np.ndarray:
        k = int(np.argmin(np.abs(R_grid - R)))
        x = lm.newton(scan.equilibria[k], with_continued(p, R))
        if x is None:
            raise BranchLostError(f"the equilibrium branch is lost at {lm.continued} = {R:.6g}", float(R))
        return x

    if lm.numeric_charpoly:
        # A large model: its Hurwitz determinants lose their digits and overflow; the crossings are
        # where the count of eigenvalues right of the axis changes, each refined on the real part
        # of the eigenvalue that crosses.
        return _eigenvalue_crossings(lm, p, R_grid, scan, eq_at), scan

    def delta_crit(R: float) -> float:
        return hurwitz_determinant(lm.charpoly(eq_at(R), with_continued(p, R)), n - 1)

    def p_last(R: float) -> float:
        return float(lm.charpoly(eq_at(R), with_continued(p, R))[-1])

    series_of = {"hopf": scan.delta[:, n - 2], "static": scan.p[:, -1]}

    crossings = []
    for kind, fun, series in (("hopf", delta_crit, series_of["hopf"]), ("static", p_last, series_of["static"])):
        if kind not in kinds or (kind == "hopf" and n < 2):  # one state has no pair to cross
            continue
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
        # A root exactly at an end of the range (no neighbour beyond it to bracket with) is in it.
        for end, inner in ((0, 1), (s.size - 1, s.size - 2)):
            if s.size > 1 and s[end] == 0 and s[inner] != 0:
                c = _make_crossing(lm, p, float(R_grid[end]), scan.equilibria[end], kind, fun)
                if c is not None:
                    crossings.append(c)
    return sorted(crossings, key=lambda c: c.value), scan


def _eigenvalue_crossings(lm: LinearModel, p: np.ndarray, R_grid: np.ndarray, scan: RScan, eq_at) -> list[Crossing]:
    """The crossings of a large model (:attr:`LinearModel.numeric_charpoly`): each grid cell where
    the number of eigenvalues with a positive real part changes holds one, of the eigenvalue nearest
    the axis there (a pair: Hopf, a real one: static), its root the zero of that eigenvalue's real
    part (followed by its frequency), by Brent's method to 1e-12 relative."""
    unstable = (scan.eig.real > 0).sum(axis=1)
    out = []
    for k in np.flatnonzero(np.diff(unstable)):
        ends = [scan.eig[k], scan.eig[k + 1]]
        scale = max(1.0, float(np.max(np.abs(ends[0]))))
        # The eigenvalue that crossed: nearest the axis at both ends, upper half plane.
        cand = [e[e.imag >= -1e-9 * scale] for e in ends]
        i0 = int(np.argmin(np.abs(cand[0].real)))
        omega = abs(float(cand[0][i0].imag))
        kind = "hopf" if omega > 1e-9 * scale else "static"

        re_crossing = tracked_real_part(lm, p, eq_at, omega)
        try:
            R0 = brentq(re_crossing, R_grid[k], R_grid[k + 1], xtol=1e-15, rtol=1e-13, maxiter=200)
            c = _make_crossing(lm, p, R0, eq_at(R0), kind, re_crossing)
        except (RuntimeError, ValueError, EquilibriumError):
            out.append(_unresolved(R_grid[k], R_grid[k + 1], scan.equilibria[k], lm.n))
            continue
        if c is not None:
            out.append(c)
    return sorted(out, key=lambda c: c.value)


def tracked_real_part(lm: LinearModel, p: np.ndarray, eq_at, omega: float):
    """R ↦ the real part of the eigenvalue nearest i·omega (of the upper half plane) at the
    equilibrium ``eq_at(R)``: a large model's crossing function, continuous through the crossing
    of a pair (omega > 0) or of a real eigenvalue (omega = 0)."""
    def fun(R: float) -> float:
        e = np.linalg.eigvals(lm.jacobian(eq_at(R), with_continued(p, R)))
        e = e[e.imag >= -1e-9 * max(1.0, float(np.max(np.abs(e))))]
        return float(e[int(np.argmin(np.abs(e.imag - omega) + np.abs(e.real)))].real)
    return fun


def critical_pair(eig: np.ndarray) -> int | None:
    """The index of the upper eigenvalue of a Hopf point's pair among ``eig``: of those in the
    upper half plane (each imaginary part against its own modulus, so that a stiff model's slow
    pair counts), the one nearest the imaginary axis, not the fastest (a slow controller mode can
    cross while a shaft mode is off it); None where there is none, or it is off the axis (Δ_{n-1}
    vanishes for a real pair ±a too)."""
    scale = max(1.0, float(np.max(np.abs(eig))))
    upper = np.flatnonzero(eig.imag > 1e-9 * np.abs(eig) + 1e-14 * scale)
    if upper.size == 0:
        return None
    k = int(upper[int(np.argmin(np.abs(eig[upper].real)))])
    return None if abs(eig[k].real) > 1e-6 * max(1.0, abs(eig[k])) else k


def boundary_crossing(crossings: Sequence[Crossing]) -> Crossing | None:
    """The Hopf point bounding the stable region from below, as in the paper: the largest R0 at
    which a pair crosses with every other eigenvalue stable and the equilibrium stable for
    R > R0 (d Re λ/dR < 0); None if there is none."""
    cands = [c for c in crossings if c.kind == "hopf" and c.loses_stability and c.dRe < 0]
    return max(cands, key=lambda c: c.value) if cands else None


def _unresolved(a: float, b: float, x: np.ndarray, n: int) -> Crossing:
    """A sign change whose root the finder could not locate: kind ``unresolved``, at the midpoint."""
    nan = float("nan")
    return Crossing(kind="unresolved", value=float(0.5 * (a + b)), omega0=nan, dRe=nan, dIm=nan,
                    loses_stability=False, others=(), p=(nan,) * n, delta=(nan,) * n, dDelta=nan,
                    equilibrium=tuple(float(v) for v in x))


def crossing_at(lm: LinearModel, p: np.ndarray, R0: float, x: np.ndarray, kind: str) -> Crossing | None:
    """The crossing of the kind ("hopf" or "static") at the equilibrium ``x`` at R0, located by
    another route (a continuation's Hopf or fold point): its eigenvalues, transversality and
    Hurwitz data as :func:`find_crossings` gives them, the determinant's derivative along the
    equilibrium through ``x``; None where the eigenvalues show no crossing there."""
    n = lm.n

    def equilibrium(R: float) -> np.ndarray:
        y = lm.newton(x, with_continued(p, R))
        if y is None:
            raise EquilibriumError(f"the equilibrium is lost at {lm.continued} = {R:.6g}")
        return y

    if lm.numeric_charpoly:
        # A large model: the point is refined on the real part of the eigenvalue nearest the axis,
        # so that two routes to one crossing give one value (the continuation's test functions
        # place it to about 1e-5 relative there).
        q0 = with_continued(p, R0)
        e0 = np.linalg.eigvals(lm.jacobian(np.asarray(x, dtype=float), q0))
        e0 = e0[e0.imag >= 0] if kind == "hopf" else e0[np.abs(e0.imag) <= 1e-9 * max(1.0, np.max(np.abs(e0)))]
        if e0.size == 0:
            return None
        omega = float(e0[int(np.argmin(np.abs(e0.real)))].imag)
        fun = tracked_real_part(lm, p, equilibrium, omega)
        h = 1e-7 * max(abs(R0), 1e-12)
        try:
            while fun(R0 - h) * fun(R0 + h) > 0 and h < 1e-2 * max(abs(R0), 1.0):
                h *= 4
            R0 = brentq(fun, R0 - h, R0 + h, xtol=1e-15, rtol=1e-13, maxiter=200)
            x = equilibrium(R0)
        except (ValueError, RuntimeError, EquilibriumError):
            pass  # not bracketed: the continuation's own point stands
        return _make_crossing(lm, p, float(R0), np.asarray(x, dtype=float), kind, fun)

    def fun(R: float) -> float:
        q = with_continued(p, R)
        c = lm.charpoly(equilibrium(R), q)
        return hurwitz_determinant(c, n - 1) if kind == "hopf" else float(c[-1])

    return _make_crossing(lm, p, float(R0), np.asarray(x, dtype=float), kind, fun)


def _make_crossing(lm: LinearModel, p: np.ndarray, R0: float, x: np.ndarray, kind: str, fun) -> Crossing | None:
    q = with_continued(p, R0)
    J = lm.jacobian(x, q)
    eig = np.linalg.eigvals(J)
    scale = max(1.0, float(np.max(np.abs(eig))))
    if kind == "hopf":
        k = critical_pair(eig)
        if k is None:
            return None  # Δ_{n-1} = 0 from a real pair ±a: no crossing
        pair = eig[k]
        others = _without_pair(eig, k)
        which = complex(0.0, pair.imag)
        omega0 = float(pair.imag)
    else:
        k = int(np.argmin(np.abs(eig)))
        which = 0.0
        others = np.sort_complex(np.delete(eig, k))
        others = others[np.argsort(others.real)]
        omega0 = 0.0
    dl = lm.eigenvalue_derivative(x, q, which)
    h = 1e-6 * R0 if R0 != 0 else 1e-6  # relative, but at a crossing at 0 absolute
    dD = (fun(R0 + h) - fun(R0 - h)) / (2 * h)
    c = lm.charpoly(x, q)
    return Crossing(
        kind=kind, value=float(R0), omega0=omega0, dRe=dl.real, dIm=dl.imag if kind == "hopf" else 0.0,
        loses_stability=bool(np.all(np.asarray(others).real < -1e-9 * scale)),
        others=tuple(complex(e) for e in others), p=tuple(float(v) for v in c),
        delta=tuple(float(v) for v in hurwitz_determinants(c)), dDelta=float(dD),
        equilibrium=tuple(float(v) for v in x),
    )


def find_crossings_in(model: StateModel, p: np.ndarray, name: str, value_range: tuple[float, float],
                      n_grid: int = 400) -> list[Crossing]:
    """Every crossing of the imaginary axis as the parameter ``name`` (a gain, say) runs over
    ``value_range``, the others (R among them) held at ``p``.

    The model with R and ``name`` exchanged (:func:`exchange_parameters`) is scanned in its
    "R" by :func:`find_crossings`. Each crossing's ``value`` is then the value of ``name``, and
    ``dRe``, ``dIm``, ``dDelta`` are derivatives in it.
    """
    swapped, q = exchange_parameters(model, p, "R", name)
    return find_crossings(linear_model(swapped), q, value_range, n_grid)[0]


def find_crossings_before_loss(lm: LinearModel, p: np.ndarray, R_range: tuple[float, float], n_grid: int = 400,
                               x_start: np.ndarray | None = None) -> tuple[list[Crossing], float, float | None]:
    """:func:`find_crossings` over ``R_range``, or, where the equilibrium followed from ``x_start`` is
    lost inside it (a fold, where the branch turns back), over the range below the loss.

    Returns
    -------
    crossings : list of Crossing
    upper : float
        The upper end of the range scanned: ``R_range[1]``, or 0.99 of the way to the loss (three
        tries, each below the last loss).
    lost : float or None
        Where the branch was first lost (None where it was not).

    Raises
    ------
    BranchLostError
        Where it is lost at the range's lower end, or again in each try.
    """
    lo, hi = R_range
    lost = None
    for tries_left in (3, 2, 1, 0):
        try:
            return find_crossings(lm, p, (lo, hi), n_grid, x_start=x_start)[0], hi, lost
        except BranchLostError as exc:
            if not (tries_left and exc.at > lo):
                raise
            lost = exc.at if lost is None else lost
            hi = lo + 0.99 * (exc.at - lo)
