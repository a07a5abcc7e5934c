"""The numeric linear analysis of one state model: f, its Jacobian, their derivatives in R
and the characteristic-polynomial coefficients of eqs (19)/(29), lambdified from the exact
symbolic model, and Newton's method on f(x; p) = 0.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np
import scipy.linalg as sla
import sympy as sp
from scipy.optimize import root

from ..model.spec import SYMBOLIC_CHARPOLY_STATES
from ..model.state_model import CONFIGURED, StateModel, per_model

__all__ = ["LinearModel", "linear_model"]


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
        return self._lambdify(list(self.model.rhs.diff(self.model.parameters[0])))

    @cached_property
    def _JR(self):
        return self._lambdify(self._jacobian_expr.diff(self.model.parameters[0]))

    @cached_property
    def _Jx(self):
        return self._lambdify([self._jacobian_expr.diff(xi) for xi in self.model.states])

    @cached_property
    def _charpoly(self):
        return self._lambdify(list(self.model.characteristic_coefficients()), cse=False)

    # -- evaluation -----------------------------------------------------------------
    def rhs(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """f(x; p)."""
        return _evaluated(self._f, x, p, (self.n,))

    def rhs_R(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """∂f/∂R at (x; p): in the continuation parameter, a model's first (R for the paper's)."""
        return _evaluated(self._fR, x, p, (self.n,))

    def jacobian(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """∂f/∂x at (x; p)."""
        return _evaluated(self._J, x, p, (self.n, self.n))

    @property
    def continued(self) -> str:
        """The name of the parameter every analysis continues in: the model's first (R for the
        paper's), as the messages name it."""
        return self.model.parameter_names[0]

    @property
    def numeric_charpoly(self) -> bool:
        """Whether the characteristic coefficients come from the numeric Jacobian's eigenvalues,
        not from the symbolic polynomial: a model too large for that one carries none (past
        :data:`~cutterdyn.model.spec.SYMBOLIC_CHARPOLY_STATES` states, or a configured model past
        :data:`~cutterdyn.model.spec.SYMBOLIC_CHARPOLY_OPS`)."""
        return self.model.charpoly is None and (self.n > SYMBOLIC_CHARPOLY_STATES or self.model.system == CONFIGURED)

    def charpoly(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        """p_1..p_n of det(λI - J) at (x; p): from the exact symbolic charpoly, or for a large
        model (:attr:`numeric_charpoly`) from the eigenvalues of the numeric Jacobian."""
        if self.numeric_charpoly:
            return np.real(np.poly(self.jacobian(x, p)))[1:]
        return _evaluated(self._charpoly, x, p, (self.n,))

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
        if self.numeric_charpoly:
            return np.array([np.real(np.poly(J))[1:] for J in self.jacobian_batch(X, P)]).reshape(-1, self.n)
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
        fR = self.rhs_R(x, p)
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


def _evaluated(fn, x, p, shape: tuple[int, ...]) -> np.ndarray:
    """``fn`` at (x; p) as a float array; NaN where the model is undefined there (a division by
    zero, a logarithm of a negative number: Python's float arithmetic raises where numpy's gives
    inf or NaN), so that the equilibrium's and the branch's checks say so, not a traceback."""
    try:
        return np.asarray(fn(*_scalars(x, p)), dtype=float)
    except (ZeroDivisionError, OverflowError, ValueError):
        return np.full(shape, np.nan)


def _scalars(x, p) -> tuple:
    """Real 1-D arrays as lists of Python floats: the lambdified expressions then do scalar
    arithmetic on floats, not on numpy scalars, bit for bit the same (IEEE double either way)
    and two to three times faster; anything else (a batch, complex values) as given."""
    return _floats(x), _floats(p)


def _floats(a):
    return a.tolist() if type(a) is np.ndarray and a.ndim == 1 and a.dtype.char == "d" else a


#: The :class:`LinearModel` of a model, built once per model object.
linear_model = per_model(LinearModel)
