"""Equilibria of a state model: the multistart search, the one nearest the origin, and
the branch followed along a grid of R (for the Hurwitz determinants and spectra of the
report's curves).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..parameters import with_continued
from .hurwitz import hurwitz_determinants_batch
from .numeric import LinearModel

__all__ = ["EquilibriumError", "BranchLostError", "DegenerateError", "MAX_CONDITION", "find_equilibria", "nearest_equilibrium", "RScan", "scan_R",
           "follow_equilibrium"]


class EquilibriumError(RuntimeError):
    """No equilibrium was found in the searched region."""


class BranchLostError(EquilibriumError):
    """The equilibrium followed along the parameter is lost at ``at`` (a fold, where the branch turns
    back, or a jump): the scan covers the values below it only."""

    def __init__(self, message: str, at: float):
        super().__init__(message)
        self.at = at


class DegenerateError(EquilibriumError):
    """The linearization overflows or is too ill-conditioned for a stability verdict; the
    message names the extreme parameters."""


def find_equilibria(lm: LinearModel, p: np.ndarray, omega_range: tuple[float, float] = (-500.0, 500.0),
                    n_starts: int = 41, box: float = 1e6) -> list[np.ndarray]:
    """Find the equilibria of a model in a searched region by multistart Newton.

    Starts lie along the model's search axes (:attr:`StateModel.search_axes`: each of those
    states w for w in ``omega_range``, the others 0): for the paper's drive its two speeds,
    equal at any equilibrium, and a solution's speed kept in range; for a model the config
    gives, the diagonal, every state w. Solutions are kept inside the box ``|x_i| <= box``
    and de-duplicated.

    Returns
    -------
    list of numpy.ndarray
        Sorted by distance from the origin; empty if none was found.
    """
    axes, bounded = lm.model.search_axes
    iw = list(axes)
    found: list[np.ndarray] = []
    lo, hi = omega_range
    for w in np.unique(np.concatenate([[0.0], np.linspace(lo, hi, n_starts)])):
        x0 = np.zeros(lm.n)
        x0[iw] = w
        x = lm.newton(x0, p)
        if x is None or np.max(np.abs(x)) > box or (bounded and not lo - 1e-9 <= x[iw[0]] <= hi + 1e-9):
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


def follow_equilibrium(lm: LinearModel, p: np.ndarray, R_values: np.ndarray, x_start: np.ndarray) -> np.ndarray:
    """The equilibrium followed along R from ``x_start`` (at ``R_values[0]``), a chunk of grid
    points at a time: one row per value.

    Each chunk is solved by one batched Newton iteration from the tangent predictor at the
    last point found (dx/dR from the Jacobian), so the branch is followed as by stepping
    point to point; a point whose batched Newton fails, or whose step from its neighbour is
    far from the predictor's, is refined on its own from the previous point. A start where
    f is exactly zero at every R is the branch itself.

    Raises
    ------
    BranchLostError
        Where the branch is lost (its ``at``).
    EquilibriumError
        Where the model is undefined on it.
    """
    R_values = np.asarray(R_values, dtype=float)
    N = R_values.size
    P = np.tile(np.asarray(p, dtype=float), (N, 1))
    P[:, 0] = R_values  # the continued parameter, the vector's first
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
        q = P[i] if R_prev is None else with_continued(p, R_prev)
        try:
            slope = lm.equilibrium_derivative(x, q)
        except np.linalg.LinAlgError:  # lstsq's SVD on a matrix that is not finite
            slope = None
        if slope is None or not np.all(np.isfinite(slope)):
            # A pole of f at the branch (a denominator, a singular mass matrix): no slope, no verdict.
            what = ("its Jacobian" if not np.all(np.isfinite(lm.jacobian(x, q)))
                    else f"its derivative in {lm.continued}")
            raise EquilibriumError(f"the model is undefined at the equilibrium ({', '.join(f'{v:.6g}' for v in x)}) "
                                   f"at {lm.continued} = {q[0]:.6g}: {what} is not finite there (a denominator "
                                   "vanishes, or a mass matrix is singular)")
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
                raise BranchLostError(f"the equilibrium branch is lost at {lm.continued} = {R_values[i + k]:.6g}",
                                      float(R_values[i + k]))
            Xc[k] = xn
        X[i:j] = Xc
        x, R_prev, i = Xc[-1], R_values[j - 1], j
    return X


def scan_R(lm: LinearModel, p: np.ndarray, R_values: np.ndarray, x_start: np.ndarray) -> RScan:
    """Follow the equilibrium along R (:func:`follow_equilibrium`) and analyse it at every value:
    the characteristic coefficients, the Hurwitz determinants and the eigenvalues.

    Raises
    ------
    DegenerateError
        Where the Jacobian or its coefficients overflow, or its condition number passes
        :data:`MAX_CONDITION`.
    """
    R_values = np.asarray(R_values, dtype=float)
    X = follow_equilibrium(lm, p, R_values, x_start)
    P = np.tile(np.asarray(p, dtype=float), (R_values.size, 1))
    P[:, 0] = R_values  # the continued parameter, the vector's first
    with np.errstate(all="ignore"):  # an overflow is reported below, in one line
        C = lm.charpoly_batch(X, P)
        J = lm.jacobian_batch(X, P)
        bad = ~(np.all(np.isfinite(J), axis=(1, 2)) & np.all(np.isfinite(C), axis=1))
        if bad.any():
            k = int(np.argmax(bad))
            raise DegenerateError(f"the Jacobian or its characteristic polynomial overflows at {lm.continued} = "
                                  f"{R_values[k]:.6g} {_extreme(lm, p)}: no stability verdict is possible")
        cond = np.linalg.cond(J)
        bad = cond > MAX_CONDITION
        # A singular Jacobian at a lone grid value is a zero eigenvalue there (a static crossing
        # exactly on the grid), not precision lost: its neighbours are well conditioned.
        bad &= np.r_[False, bad[:-1]] | np.r_[bad[1:], False] | (bad.size == 1)
        if bad.any():
            k = int(np.argmax(np.where(bad, cond, -np.inf)))
            raise DegenerateError(f"the Jacobian's condition number is {cond[k]:.3g} at {lm.continued} = {R_values[k]:.6g} "
                                  f"{_extreme(lm, p)}, past {MAX_CONDITION:g}: its eigenvalues are too "
                                  "inaccurate for a stability verdict")
        eig = np.linalg.eigvals(J)
        H = hurwitz_determinants_batch(C)
    return RScan(R_values, X, C, H, eig)


#: A Jacobian whose condition number passes this gives no stability verdict: its eigenvalues'
#: real parts are lost in rounding.
MAX_CONDITION = 1e12


def _extreme(lm: LinearModel, p: np.ndarray) -> str:
    """The parameters whose size is extreme (beyond 1e12 or below 1e-12), as "with K = ...", or
    "with these parameters"."""
    names = lm.model.parameter_names
    odd = [f"{n} = {v:.3g}" for n, v in zip(names, np.asarray(p, dtype=float))
           if v != 0 and not 1e-12 <= abs(v) <= 1e12]
    return "with " + (", ".join(odd) if odd else "these parameters")
