"""First Lyapunov coefficient two ways: Kuznetsov's l1 and the paper's Psi of eq (24).

Kuznetsov (Elements of Applied Bifurcation Theory, 3rd ed., sec. 3.5 and 10.2): with
A q = i w0 q, A^T p = -i w0 p, <p, q> = conj(p).q = 1,

    c1 = 1/2 <p, C(q, q, q̄) + B(q̄, h20) + 2 B(q, h11)>,
    h11 = -A^{-1} B(q, q̄),   h20 = (2 i w0 I - A)^{-1} B(q, q),
    l1 = Re(c1) / w0,

for the normalization x = z q + z̄ q̄; l1 < 0 is supercritical. Here q is normalized to
<q, q> = 1 (Kuznetsov's choice), which makes l1 unique.

The paper's Psi, eq (24), as printed, with U A = i w0 U, A V = i w0 V, U V = 1 and V of
unit Euclidean norm (the normalization "normalized ... vectors" implies):

    Psi = Re(-U C(V, V, V̄) + 2 U B(V, A^{-1} B(V, V̄)) + U B(V̄, (A - 2 i w0 I)^{-1} B(V, V)))

Since (A - 2 i w0)^{-1} = -(2 i w0 - A)^{-1}, Psi = -Re(2 c1) = -2 w0 l1 exactly: the
paper's "Psi > 0 is supercritical" agrees with l1 < 0 supercritical.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import scipy.linalg as sla
import sympy as sp

from ..linear.crossings import find_crossings
from ..linear.equilibria import EquilibriumError
from ..linear.numeric import LinearModel
from ..model.state_model import StateModel, per_model

__all__ = ["MultilinearForms", "multilinear_forms", "HopfCoefficients", "critical_vectors", "first_lyapunov", "paper_psi",
           "criticality"]


class MultilinearForms:
    """The Jacobian and the second/third derivative tensors of a model, exact.

    ``B(x, y)_i = Σ ∂²f_i/∂x_j∂x_k x_j y_k`` and ``C(x, y, z)_i = Σ ∂³f_i/∂x_j∂x_k∂x_l x_j y_k z_l``
    at a point, from the symbolic right-hand side.
    """

    def __init__(self, model: StateModel):
        x, p = model.states, model.parameters
        n = len(x)
        f = model.rhs
        J = f.jacobian(x)
        # Only the nonzero derivatives are formed and lambdified (each in the states its parent
        # holds): a drive's tensors are sparse, and at 34 states H3 has 1.3 million entries.
        H2 = _derivatives({(i, j): J[i, j] for i in range(n) for j in range(n)}, x)
        H3 = _derivatives(H2, x)
        self.n = n
        self._J = sp.lambdify([x, p], J)
        self._H2 = _SparseTensor(H2, (n, n, n), x, p)
        self._H3 = _SparseTensor(H3, (n, n, n, n), x, p)

    def at(self, x: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(A, H2, H3) as arrays at the point."""
        return np.asarray(self._J(x, p), dtype=float), self._H2(x, p), self._H3(x, p)


def _derivatives(entries: dict, x) -> dict:
    """Each nonzero derivative of each entry in each state it holds, keyed by index + (state,)."""
    return {(*key, k): d for key, e in entries.items() for k, xk in enumerate(x) if xk in e.free_symbols
            for d in (e.diff(xk),) if d != 0}


class _SparseTensor:
    """A derivative tensor's nonzero entries lambdified, evaluated into a dense array."""

    def __init__(self, entries: dict, shape: tuple[int, ...], x, p):
        self.shape = shape
        self.index = tuple(np.array([k[d] for k in entries], dtype=int) for d in range(len(shape)))
        self.fn = sp.lambdify([x, p], list(entries.values())) if entries else None

    def __call__(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        out = np.zeros(self.shape)
        if self.fn is not None:
            out[self.index] = np.asarray(self.fn(x, p), dtype=float)
        return out


#: The :class:`MultilinearForms` of a model, built once per model object.
multilinear_forms = per_model(MultilinearForms)


def _B(H2, a, b):
    return np.einsum("ijk,j,k->i", H2, a, b)


def _C(H3, a, b, c):
    return np.einsum("ijkl,j,k,l->i", H3, a, b, c)


def critical_vectors(A: np.ndarray, omega0: float) -> tuple[np.ndarray, np.ndarray]:
    """q, p with A q = i w0 q, A^T p = -i w0 p, <q, q> = 1, <p, q> = 1.

    ``<a, b> = conj(a) . b``. The phase of q is fixed by making its largest component real
    (LAPACK's convention), so results are reproducible.
    """
    w, vl, vr = sla.eig(A, left=True, right=True)
    k = int(np.argmin(np.abs(w - 1j * omega0)))
    q = vr[:, k] / np.linalg.norm(vr[:, k])
    m = int(np.argmax(np.abs(q)))
    q = q * np.exp(-1j * np.angle(q[m]))
    # Left eigenvector u (u^H A = λ u^H) is conj of p with A^T p = -i w0 p... p = u.
    u = vl[:, k]
    p = u / np.conj(np.vdot(u, q))  # np.vdot(u, q) = conj(u).q ; want conj(p).q = 1
    return q, p


@dataclass(frozen=True)
class HopfCoefficients:
    """Nonlinear coefficients at a Hopf point."""

    omega0: float
    c1: complex
    l1: float
    psi: float


def first_lyapunov(A: np.ndarray, H2: np.ndarray, H3: np.ndarray, omega0: float,
                   q: np.ndarray | None = None, p: np.ndarray | None = None) -> complex:
    """Kuznetsov's c1 (complex) for x = z q + z̄ q̄; by default q normalized, <q, q> = 1."""
    if q is None or p is None:
        q, p = critical_vectors(A, omega0)
    n = A.shape[0]
    h11 = -np.linalg.solve(A, _B(H2, q, np.conj(q)))
    h20 = np.linalg.solve(2j * omega0 * np.eye(n) - A, _B(H2, q, q))
    g = _C(H3, q, q, np.conj(q)) + _B(H2, np.conj(q), h20) + 2 * _B(H2, q, h11)
    return complex(0.5 * np.vdot(p, g))


def paper_psi(A: np.ndarray, H2: np.ndarray, H3: np.ndarray, omega0: float) -> float:
    """Psi of eq (24) as printed, with |V| = 1 and U V = 1."""
    w, vl, vr = sla.eig(A, left=True, right=True)
    k = int(np.argmin(np.abs(w - 1j * omega0)))
    V = vr[:, k] / np.linalg.norm(vr[:, k])
    U = np.conj(vl[:, k])  # row vector: U A = λ U
    U = U / (U @ V)
    n = A.shape[0]
    Vb = np.conj(V)
    term1 = -U @ _C(H3, V, V, Vb)
    term2 = 2 * U @ _B(H2, V, np.linalg.solve(A, _B(H2, V, Vb)))
    term3 = U @ _B(H2, Vb, np.linalg.solve(A - 2j * omega0 * np.eye(n), _B(H2, V, V)))
    return float(np.real(term1 + term2 + term3))


def criticality(l1: float, scale: float = 1.0) -> str:
    """``supercritical`` (l1 < 0), ``subcritical`` (l1 > 0) or ``degenerate``."""
    if abs(l1) <= 1e-12 * max(1.0, scale):
        return "degenerate"
    return "supercritical" if l1 < 0 else "subcritical"


def hopf_coefficients(forms: MultilinearForms, x: np.ndarray, p: np.ndarray, omega0: float) -> HopfCoefficients:
    """c1, l1 and Psi at a Hopf point (x, p)."""
    A, H2, H3 = forms.at(x, p)
    c1 = first_lyapunov(A, H2, H3, omega0)
    return HopfCoefficients(omega0=omega0, c1=c1, l1=c1.real / omega0, psi=paper_psi(A, H2, H3, omega0))


__all__.append("hopf_coefficients")


def crossing_records(crossings: Sequence, forms: MultilinearForms, p: np.ndarray) -> list[dict]:
    """Each crossing of a scan in the model's first parameter (:func:`cutterdyn.linear.crossings.find_crossings`)
    as a record: ``value``, ``omega0``, ``kind``, ``loses_stability`` and, at a Hopf point, ``l1``,
    ``psi`` (eq 36) and the ``criticality``."""
    rows = []
    for c in crossings:
        row = {"value": c.value, "omega0": c.omega0, "kind": c.kind, "loses_stability": c.loses_stability}
        if c.kind == "hopf":
            q = np.array(p, dtype=float)
            q[0] = c.value  # the scanned parameter: the vector's first
            hc = hopf_coefficients(forms, np.array(c.equilibrium), q, c.omega0)
            row.update(l1=hc.l1, psi=hc.psi, criticality=criticality(hc.l1, abs(hc.c1)))
        rows.append(row)
    return rows


__all__.append("crossing_records")


def lyapunov_polynomial(model: StateModel, x0: np.ndarray, params: dict, omega0: float,
                        keep: tuple[str, ...]) -> sp.Expr:
    """l1 as an exact expression in the parameters ``keep`` (all others numeric).

    The critical vectors are numeric (the Jacobian at x0 must not depend on ``keep``);
    the multilinear forms B and C keep the symbols, so the result shows the structure
    l1 has in them (for this model at the origin: affine in Kn, quadratic in chi),
    which the caller verifies with ``sympy.Poly`` rather than assumes.
    """
    from ..model.symbols import param, symbol

    syms = {param(k) for k in keep}
    x = model.states
    subs = {symbol(k): sp.Float(v, 17) for k, v in params.items() if symbol(k) not in syms}
    at = dict(zip(x, [sp.Float(v, 17) for v in x0]))
    # xreplace: the keys are plain symbols, so exact replacement is what subs would do,
    # without its pattern matching on every one of the n^3 + n^4 tensor entries.
    f = model.rhs.xreplace(subs)
    J = f.jacobian(x)
    A_sym = J.xreplace(at)
    if A_sym.free_symbols & syms:
        raise ValueError("the Jacobian at the equilibrium depends on " + ", ".join(keep))
    A = np.array(A_sym, dtype=float)
    q, p = critical_vectors(A, omega0)
    n = len(x)
    H2 = [[[J[i, j].diff(x[k]).xreplace(at) for k in range(n)] for j in range(n)] for i in range(n)]
    H3 = [[[[J[i, j].diff(x[k]).diff(x[m]).xreplace(at) for m in range(n)] for k in range(n)] for j in range(n)]
          for i in range(n)]

    def B(a, b):
        return sp.Matrix([sum(H2[i][j][k] * a[j] * b[k] for j in range(n) for k in range(n)) for i in range(n)])

    def C(a, b, c):
        return sp.Matrix([sum(H3[i][j][k][m] * a[j] * b[k] * c[m] for j in range(n) for k in range(n)
                              for m in range(n)) for i in range(n)])

    qs = sp.Matrix([sp.Float(v.real, 17) + sp.I * sp.Float(v.imag, 17) for v in q])
    qb = qs.conjugate()
    Ainv = sp.Matrix(np.linalg.inv(A).tolist())
    R2 = sp.Matrix(np.linalg.inv(2j * omega0 * np.eye(n) - A).tolist())
    h11 = -Ainv * B(qs, qb)
    h20 = R2 * B(qs, qs)
    g = C(qs, qs, qb) + B(qb, h20) + 2 * B(qs, h11)
    ps = sp.Matrix([sp.Float(v.real, 17) - sp.I * sp.Float(v.imag, 17) for v in p])  # conj(p)
    c1 = sp.expand((ps.T * g)[0] / 2)
    return sp.expand(sp.re(c1) / omega0)


__all__.append("lyapunov_polynomial")


def analyse_crossings(lm: LinearModel, forms: MultilinearForms, p: np.ndarray, window: tuple[float, float], parameter: str,
                      seed: np.ndarray | None, n_grid: int = 400) -> dict:
    """A parameter vector's crossings over ``window`` of its first parameter (``parameter``) with
    their records (:func:`crossing_records`), as a scenario's analysis: ``parameter``, ``range``,
    ``crossings``; ``failed`` says why where the equilibrium could not be followed (no crossings then)."""
    out = {"parameter": parameter, "range": list(window), "crossings": [], "failed": ""}
    try:
        crossings, _ = find_crossings(lm, p, window, n_grid, x_start=seed)
    except (EquilibriumError, np.linalg.LinAlgError, ArithmeticError) as exc:
        return {**out, "failed": f"{type(exc).__name__}: {exc}"}
    return {**out, "crossings": crossing_records(crossings, forms, p)}


__all__.append("analyse_crossings")
