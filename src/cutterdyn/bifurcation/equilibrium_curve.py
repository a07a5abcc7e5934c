"""The defining system of an equilibrium branch, f(x; R) = 0 in u = (x, R), in scaled variables: its
Jacobian and tangent, the test functions LP, BP and HB (:mod:`cutterdyn.bifurcation.equilibria`),
the stability at a point, and the corrector between two points of a step that keeps to one branch.
"""

from __future__ import annotations

import numpy as np

from ..linear.hurwitz import hurwitz_determinant, scaled_orlando
from ..linear.numeric import LinearModel
from ..parameters import with_continued
from .continuation import null_tangent

__all__ = ["equilibrium_curve"]


class _Curve:
    """f(x; R) = 0 of one model at fixed other parameters, in scaled variables."""

    def __init__(self, lm: LinearModel, p: np.ndarray, R_scale: float, settings):
        self.lm, self.p, self.s = lm, np.array(p, dtype=float), settings
        self.n = lm.n
        self.R_scale = R_scale
        # A step evaluates D and the eigenvalues at its new point several times (tangent, tests,
        # the stability guard, the record): each is kept for the last few points.
        self._D: dict[bytes, np.ndarray] = {}
        self._eig: dict[bytes, tuple] = {}

    @staticmethod
    def _remember(cache: dict, key: bytes, value):
        if len(cache) >= 8:
            cache.pop(next(iter(cache)))
        cache[key] = value
        return value

    def q(self, R: float) -> np.ndarray:
        return with_continued(self.p, R)

    def scale(self, u: np.ndarray) -> np.ndarray:
        return np.concatenate([1.0 + np.abs(u[:-1]), [self.R_scale]])

    def D(self, u: np.ndarray) -> np.ndarray:
        key = u.tobytes()
        if key in self._D:
            return self._D[key]
        q = self.q(u[-1])
        D = np.empty((self.n, self.n + 1))
        D[:, :-1] = self.lm.jacobian(u[:-1], q)
        D[:, -1] = self.lm.rhs_R(u[:-1], q)
        D.flags.writeable = False  # shared by every use at this point: none may change it
        return self._remember(self._D, key, D)

    def tangent(self, u: np.ndarray, sc: np.ndarray, orient: np.ndarray | None) -> np.ndarray:
        return null_tangent(self.D(u) * sc, orient)

    def correct_between(self, u: np.ndarray, v: np.ndarray, sc: np.ndarray, theta: float,
                        rank: int = 0) -> np.ndarray | None:
        """The branch point between two close points ``u``, ``v`` whose component of largest
        scaled change (or the ``rank``-th largest) is ``theta`` of the way from u to v. Fixing
        that component (never R at a fold, and on a branch through a crossing, a value the other
        branch does not take) keeps the corrector on this branch where an arclength hyperplane,
        in which R counts little, could meet the other one."""
        k = int(np.argsort(-np.abs(v - u) / sc)[rank])
        free = [i for i in range(u.size) if i != k]
        w = u + theta * (v - u)
        for _ in range(30):
            F, D = self.lm.rhs(w[:-1], self.q(w[-1])), self.D(w)[:, free]
            if not (np.all(np.isfinite(F)) and np.all(np.isfinite(D))):
                return None  # thrown where the model overflows (an exponential's argument): no point there
            dw = np.linalg.lstsq(D, -F, rcond=None)[0]
            w[free] += dw
            if np.max(np.abs(dw / sc[free])) < self.s.newton_tol:
                return w if np.all(np.isfinite(w)) else None
        return None

    def tests(self, u: np.ndarray, t: np.ndarray, sc: np.ndarray) -> dict[str, float]:
        x, q = u[:-1], self.q(u[-1])
        M = np.empty((self.n + 1, self.n + 1))
        M[:-1] = self.D(u) * sc
        M[-1] = t
        if self.n < 2:
            hb = 1.0
        elif self.lm.numeric_charpoly:
            # A large model: Δ_{n-1} by Orlando's formula from the Jacobian (its sign and scale),
            # not from numeric coefficients that lose their digits.
            hb = scaled_orlando(self.D(u)[:, :-1])
        else:
            hb = hurwitz_determinant(self.lm.charpoly(x, q), self.n - 1)
        return {"LP": float(t[-1]), "BP": float(np.linalg.det(M)), "HB": hb}

    def stability(self, u: np.ndarray) -> tuple[int, float, np.ndarray]:
        key = u.tobytes()
        if key not in self._eig:
            eig = np.linalg.eigvals(self.D(u)[:, :-1])
            scale = max(1.0, float(np.abs(eig).max()))
            self._remember(self._eig, key, (int(np.count_nonzero(eig.real > 1e-10 * scale)), float(eig.real.max()), eig))
        n_u, mre, eig = self._eig[key]
        return n_u, mre, eig.copy()

    @staticmethod
    def real_unstable(eig: np.ndarray) -> int:
        scale = max(1.0, float(np.abs(eig).max()))
        return int(np.count_nonzero((eig.real > 1e-10 * scale) & (np.abs(eig.imag) <= 1e-9 * scale)))


def equilibrium_curve(lm: LinearModel, p: np.ndarray, R_range: tuple[float, float], settings) -> _Curve:
    """The defining system f(x; R) = 0 of one model over an R range, for :class:`EquilibriumContinuation`."""
    return _Curve(lm, p, R_scale=R_range[1] - R_range[0], settings=settings)
