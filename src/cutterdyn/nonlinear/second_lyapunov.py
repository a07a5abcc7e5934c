"""The second Lyapunov coefficient l2 at a Hopf point, where l1 vanishes (a Bautin point).

Kuznetsov (1999, "Numerical normalization techniques for all codim 2 bifurcations of equilibria
in ODE's", SIAM J. Numer. Anal. 36, sec. 7), with q, p as for l1 (<q, q> = 1, <p, q> = 1) and
exact multilinear forms up to fifth order: l2 = Re(G32) / 12, the coefficient of w|w|^4 in the
normal form ẇ = iω w + (G21/2) w|w|^2 + (G32/12) w|w|^4 (as MatCont reports it). Its sign says on
which side of the Hopf curve the fold of cycles emanates: l2 < 0, stable large cycles beyond the
fold.
"""

from __future__ import annotations

import itertools

import numpy as np
import sympy as sp

from ..model.state_model import StateModel, per_model
from .lyapunov import MultilinearForms, critical_vectors

__all__ = ["HigherForms", "higher_forms", "second_lyapunov"]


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
