"""Periodic orbits by orthogonal collocation: the discretized boundary-value problem, its sparse
Jacobian, the mesh and its adaptation.

The orbit of period T of ``x' = f(x; λ)`` is sought as ``x(τ)``, τ = t/T in [0, 1] (Doedel, Keller &
Kernévez 1991; AUTO-07p's ``IPS = 2``, MatCont, BifurcationKit's ``PeriodicOrbitOCollProblem``). On a
mesh ``0 = τ_0 < ... < τ_N = 1`` (N = NTST) each interval carries a polynomial of degree m (NCOL),
given by its values at m + 1 equally spaced nodes, the last node of an interval the first of the next
and the last of the mesh the first (periodicity). The equations

    x'(z) = T f(x(z); λ)                                  (collocation)

hold at the m Gauss–Legendre points z of every interval, and the integral phase condition

    ∫_0^1 x(τ) · x̂'(τ) dτ = 0                            (phase)

fixes the phase against a reference orbit x̂ (the previous one on a branch). Unknowns: the N m nodes
(n states each), T and λ; equations: N m n collocation and one phase, so a branch is a curve, followed
by :mod:`cutterdyn.bifurcation.orbit_continuation`. The Jacobian is sparse: each interval's rows see its
m + 1 nodes, T and λ (:meth:`CollocationProblem.system`). The mesh is adapted by equidistributing
the error estimate AUTO uses (``IAD``): the (m + 1)-th derivative from the jumps of the m-th between
neighbouring intervals, to the power 1 / (m + 1) (:meth:`Orbit.adapted`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from math import comb

from ..simulation.kernels.compiled import collocation_kernels, compiled_variational

__all__ = ["Basis", "Orbit", "CollocationProblem", "basis", "constant_orbit", "scatter_nodes"]


@dataclass(frozen=True)
class Basis:
    """The polynomial pieces of degree m: Lagrange basis on m + 1 equally spaced nodes of [0, 1],
    and its values and derivatives at the m Gauss–Legendre points."""

    m: int
    z: np.ndarray        # Gauss points in [0, 1]
    w: np.ndarray        # their weights (sum 1)
    L: np.ndarray        # (m, m + 1): l_i(z_k)
    D: np.ndarray        # (m, m + 1): l_i'(z_k)
    mth: np.ndarray      # (m + 1,): the m-th finite difference (the m-th derivative times (1/m)^m)

    def values(self, s: np.ndarray) -> np.ndarray:
        """(len(s), m + 1): the basis at points ``s`` of [0, 1] (any, nodes included)."""
        return _lagrange(self.m, np.asarray(s, dtype=float))[0]

    def grid(self, k: int) -> np.ndarray:
        """(k, m + 1): the basis at k equally spaced points of [0, 1), built once."""
        return _grid(self.m, k)


@lru_cache(maxsize=32)
def _grid(m: int, k: int) -> np.ndarray:
    V = _lagrange(m, np.arange(k) / k)[0]
    V.flags.writeable = False
    return V


def _lagrange(m: int, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(V, dV): the Lagrange basis on m + 1 equally spaced nodes and its derivative at points ``s``,
    as products over the other nodes (no division by s - node: exact at the nodes too)."""
    nodes = np.arange(m + 1) / m
    eye = np.eye(m + 1, dtype=bool)
    den = np.prod(np.where(eye, 1.0, nodes[:, None] - nodes[None, :]), axis=1)
    diff = np.asarray(s, dtype=float)[:, None] - nodes[None, :]           # (K, m + 1): s - node_j
    # V_i = Π_{j ≠ i} (s - node_j) / den_i
    V = np.prod(np.where(eye[None], 1.0, diff[:, None, :]), axis=2) / den
    # dV_i = Σ_{k ≠ i} Π_{j ≠ i, k} (s - node_j) / den_i
    dV = np.zeros_like(V)
    for k in range(m + 1):
        other = np.arange(m + 1)[None, :] == k
        dV += np.where(other, 0.0, np.prod(np.where(eye | other, 1.0, diff[:, None, :]), axis=2))
    return V, dV / den


@lru_cache(maxsize=8)
def basis(m: int) -> Basis:
    """The :class:`Basis` of degree ``m`` (NCOL), built once."""
    x, w = np.polynomial.legendre.leggauss(m)
    z = (x + 1) / 2
    L, D = _lagrange(m, z)
    mth = np.array([(-1) ** (m - i) * comb(m, i) for i in range(m + 1)], dtype=float)
    for a in (z, w, L, D, mth):
        a.flags.writeable = False
    return Basis(m, z, w / 2, L, D, mth)


@dataclass
class Orbit:
    """A periodic orbit on a collocation mesh.

    Attributes
    ----------
    tau : (N + 1,) array
        The mesh, 0 to 1.
    X : (N m, n) array
        The nodes: interval j's are rows j m to j m + m, its last the next interval's first
        (the last interval's, row 0).
    T : float
        The period.
    lam : float
        The continued parameter.
    """

    tau: np.ndarray
    X: np.ndarray
    T: float
    lam: float

    @property
    def N(self) -> int:
        return self.tau.size - 1

    @property
    def m(self) -> int:
        return self.X.shape[0] // self.N

    @property
    def h(self) -> np.ndarray:
        return np.diff(self.tau)

    def local(self, X: np.ndarray | None = None) -> np.ndarray:
        """(N, m + 1, n): each interval's m + 1 nodes (of ``X``, default the orbit's own)."""
        X = self.X if X is None else X
        N, m = self.N, self.m
        idx = (np.arange(N)[:, None] * m + np.arange(m + 1)[None, :]) % (N * m)
        return X[idx]

    def vector(self) -> np.ndarray:
        """The unknowns u = (nodes, T, λ)."""
        return np.concatenate([self.X.ravel(), [self.T, self.lam]])

    def with_vector(self, u: np.ndarray) -> "Orbit":
        n = self.X.shape[1]
        return Orbit(self.tau, u[:-2].reshape(-1, n).copy(), float(u[-2]), float(u[-1]))

    def at(self, t: np.ndarray, X: np.ndarray | None = None) -> np.ndarray:
        """The orbit (or the node values ``X`` on its mesh) at points ``t`` of [0, 1]: (len(t), n)."""
        t = np.mod(np.asarray(t, dtype=float), 1.0)
        j = np.clip(np.searchsorted(self.tau, t, side="right") - 1, 0, self.N - 1)
        s = (t - self.tau[j]) / self.h[j]
        V = basis(self.m).values(s)
        return np.einsum("ki,kin->kn", V, self.local(X)[j])

    def samples(self, per_interval: int = 0) -> tuple[np.ndarray, np.ndarray]:
        """(t, x(t)) at ``per_interval`` equally spaced points of every interval (default 4 m),
        t from 0 up to 1 excluded."""
        k = per_interval or 4 * self.m
        s = np.arange(k) / k
        t = (self.tau[:-1, None] + self.h[:, None] * s[None, :]).ravel()
        V = basis(self.m).grid(k)
        x = np.einsum("ki,jin->jkn", V, self.local()).reshape(-1, self.X.shape[1])
        return t, x

    def extrema(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi): each state's least and largest value over the orbit, from samples refined by
        the parabola through the extreme sample and its neighbours."""
        t, x = self.samples()
        lo, hi = np.empty(x.shape[1]), np.empty(x.shape[1])
        for out, sign in ((hi, 1.0), (lo, -1.0)):
            k = np.argmax(sign * x, axis=0)
            a, b, c = (x[(k + d) % len(t), np.arange(x.shape[1])] for d in (-1, 0, 1))
            den = a - 2 * b + c
            # The vertex of the parabola through three equally spaced samples (where it bends the right way).
            ok = sign * den < 0
            out[:] = np.where(ok, b - 0.125 * (a - c) ** 2 / np.where(ok, den, 1.0), b)
        return lo, hi

    def amplitude(self) -> np.ndarray:
        """Half the peak-to-peak swing of each state."""
        lo, hi = self.extrema()
        return 0.5 * (hi - lo)

    def mth_derivatives(self, X: np.ndarray | None = None) -> np.ndarray:
        """(N, n): the m-th derivative of each interval's polynomial in τ (a constant)."""
        b = basis(self.m)
        return np.einsum("i,jin->jn", b.mth, self.local(X)) * (self.m / self.h[:, None]) ** self.m

    def adapted(self, scale: np.ndarray, X_extra: tuple[np.ndarray, ...] = (), N: int | None = None,
                floor: np.ndarray | None = None) -> tuple["Orbit", tuple]:
        """The orbit on a mesh of ``N`` intervals (default as many as now) that equidistributes AUTO's
        error estimate, and the node arrays ``X_extra`` (a tangent's states, say) moved onto it.

        The (m + 1)-th derivative at each mesh point is the jump of the m-th between the intervals on
        either side over their mean width; each state is measured in units of ``scale``; an
        interval's share of the error is its width times the mean of its ends' estimates to the
        power 1 / (m + 1). The new mesh gives every interval an equal share; with ``floor`` (one per
        current interval), that many intervals per unit τ are added to the orbit's own (the
        linearization's resolution: ``N`` then counts both)."""
        m = self.m
        N = self.N if N is None else int(N)
        d = self.mth_derivatives() / scale
        h = self.h
        jump = np.sum(np.abs(d - np.roll(d, 1, axis=0)), axis=1) / (0.5 * (h + np.roll(h, 1)))
        e = (0.5 * (jump + np.roll(jump, -1))) ** (1.0 / (m + 1))
        # A floor keeps every interval some width where the estimate vanishes (a sinusoid's near-zero
        # higher derivatives, rounding).
        e = np.maximum(e, 1e-3 * max(float(np.mean(e)), 1e-300))
        if floor is not None:
            e = e * self.N / float(np.sum(e * h)) + floor  # the orbit's density at its N, and the floor's
        cum = np.concatenate([[0.0], np.cumsum(e * h)])
        tau = np.interp(np.linspace(0.0, cum[-1], N + 1), cum, self.tau)
        tau[0], tau[-1] = 0.0, 1.0
        nodes = (tau[:-1, None] + np.diff(tau)[:, None] * (np.arange(m) / m)[None, :]).ravel()
        new = Orbit(tau, self.at(nodes), self.T, self.lam)
        return new, tuple(self.at(nodes, Xe) for Xe in X_extra)

    def doubled(self) -> "Orbit":
        """The same orbit traversed twice, as an orbit of period 2T on a mesh of 2N intervals."""
        tau = np.concatenate([self.tau[:-1], 1.0 + self.tau]) / 2
        return Orbit(tau, np.vstack([self.X, self.X]), 2 * self.T, self.lam)


def constant_orbit(x: np.ndarray, T: float, lam: float, N: int, m: int) -> Orbit:
    """The equilibrium ``x`` as an orbit of period T on a uniform mesh (a Hopf point's start)."""
    return Orbit(np.linspace(0.0, 1.0, N + 1), np.tile(np.asarray(x, dtype=float), (N * m, 1)), float(T), float(lam))


class CollocationProblem:
    """The collocation system of one model at fixed other parameters, its first parameter λ free.

    Parameters
    ----------
    lm : LinearModel
        The model's numeric forms (f, ∂f/∂x, ∂f/∂λ in batches).
    p : array
        The parameter vector; its first entry is λ, replaced by each orbit's.
    """

    def __init__(self, lm, p: np.ndarray):
        self.lm = lm
        self.p = np.array(p, dtype=float)
        self.n = lm.n
        # f, ∂f/∂x and ∂f/∂λ at the Gauss points by the model's compiled variational equations.
        self.variational = compiled_variational(lm.model)

    def params(self, lam: float) -> np.ndarray:
        q = self.p.copy()
        q[0] = lam
        return q

    def rhs(self, x: np.ndarray, lam: float) -> np.ndarray:
        return self.lm.rhs(x, self.params(lam))

    def system(self, orbit: Orbit, ref_derivative: np.ndarray, jacobian: bool = True):
        """The residual and (optionally) the Jacobian's parts at ``orbit``.

        ``ref_derivative``: (N, m, n), the reference orbit's τ-derivative at the Gauss points times
        the interval widths (:meth:`phase_reference`). Returns ``(F, parts)``: F of length N m n + 1
        (the collocation rows interval by interval, then the phase), and, with ``jacobian``, the
        :class:`cutterdyn.bifurcation.condensation.Parts` of its Jacobian: each interval's
        derivatives by its m + 1 nodes (N, m n, (m + 1) n) and by (T, λ) (N, m n, 2), and the phase
        row on the nodes (N m, n). None where f cannot be evaluated (not finite).
        """
        from .condensation import Parts

        N, m, n = orbit.N, orbit.m, self.n
        b = basis(m)
        F = np.empty(N * m * n + 1)
        blocks = np.empty((N, m * n, (m + 1) * n))
        pcols = np.empty((N, m * n, 2))
        # (the kernel's signature takes writable arrays: copies of the basis's frozen ones)
        ok = collocation_kernels().assemble(self.variational, np.ascontiguousarray(orbit.local()), orbit.h,
                                            float(orbit.T), self.params(orbit.lam), b.L.copy(), b.D.copy(),
                                            b.w.copy(), np.ascontiguousarray(ref_derivative), F, blocks, pcols)
        if not ok:
            return None
        return F, Parts(blocks, pcols, self.phase_row(orbit, ref_derivative)) if jacobian else None

    @staticmethod
    def phase_row(orbit: Orbit, ref_derivative: np.ndarray) -> np.ndarray:
        """(N m, n): the phase condition's derivative by the nodes, ∂/∂X of Σ_jk w_k x(z_jk)·x̂'_jk h_j
        (accumulated on the shared nodes); it depends on the reference alone."""
        b = basis(orbit.m)
        return scatter_nodes(np.einsum("k,ki,jkn->jin", b.w, b.L, ref_derivative), orbit.m)

    @staticmethod
    def phase_reference(orbit: Orbit, X: np.ndarray | None = None) -> np.ndarray:
        """(N, m, n): the τ-derivative of ``orbit`` (or of node values ``X`` on its mesh) at the Gauss
        points times the interval widths: the phase condition's weights against it."""
        b = basis(orbit.m)
        return np.einsum("ki,jin->jkn", b.D, orbit.local(X))

    @staticmethod
    def weighted(orbit: Orbit, X: np.ndarray, weights: np.ndarray) -> np.ndarray:
        """(N m, n): G X, where a ᵀ G b = ∫_0^1 a(τ)ᵀ W b(τ) dτ over node arrays on ``orbit``'s mesh,
        W = diag(``weights``) (Gauss quadrature, exact for the piecewise polynomials)."""
        b = basis(orbit.m)
        Mloc = np.einsum("k,ki,kl->il", b.w, b.L, b.L)
        loc = np.einsum("il,jln->jin", Mloc, orbit.local(X)) * orbit.h[:, None, None] * weights
        return scatter_nodes(loc, orbit.m)


def scatter_nodes(loc: np.ndarray, m: int) -> np.ndarray:
    """(N m, n): per-interval node values (N, m + 1, n) summed onto the shared nodes."""
    N, _, n = loc.shape
    out = loc[:, :m, :].reshape(N * m, n).copy()
    out[m::m] += loc[:-1, m, :]
    out[0] += loc[-1, m, :]
    return out
