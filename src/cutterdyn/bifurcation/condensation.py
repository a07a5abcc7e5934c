"""The collocation Jacobian condensed onto the mesh points, as AUTO's condensation of parameters.

Each interval's m n collocation rows involve its left mesh point a_j, its m - 1 interior nodes b_j,
its right mesh point a_{j+1} and p = (T, λ). Gaussian elimination with partial pivoting on the
interior columns (a compiled kernel, ``_collocation.condense``) splits them into (m - 1) n rows that
give the interior nodes,

    b_j = β_j - E_j a_j - G_j a_{j+1} - H_j p,

and n that do not involve them,

    A_j a_j + B_j a_{j+1} + D_j p = g_j,

the cyclic block-bidiagonal system on the N mesh points that the border rows (the phase condition,
the arclength) close (their interior coefficients substituted). It has N n + 2 unknowns instead of
N m n + 2 and is solved by sparse LU (SuperLU); ``M_j = -B_j⁻¹ A_j`` are the transfer matrices of the
Floquet multipliers (:mod:`cutterdyn.bifurcation.floquet`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spl

from ..simulation.kernels.compiled import collocation_kernels

__all__ = ["Parts", "LocalCondensation", "CondensedJacobian"]


@dataclass
class Parts:
    """The collocation Jacobian in parts: ``blocks`` (N, m n, (m + 1) n), each interval's rows by its
    nodes; ``pcols`` (N, m n, 2), by (T, λ); ``phase`` (N m, n), the phase row on the nodes (0 on p)."""

    blocks: np.ndarray
    pcols: np.ndarray
    phase: np.ndarray


@lru_cache(maxsize=16)
def _pattern(N: int, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The reduced matrix's structure for entries given in the order of
    :class:`CondensedJacobian`'s values (A, B, D blocks, then the two border rows): their rows and
    columns, and its CSC form (``order`` takes the values to CSC order; ``indices``, ``indptr``)."""
    j, a, b = np.ix_(np.arange(N), np.arange(n), np.arange(n))
    r = np.broadcast_to(j * n + a, (N, n, n)).ravel()
    cA = np.broadcast_to(j * n + b, (N, n, n)).ravel()
    cB = np.broadcast_to(((j + 1) % N) * n + b, (N, n, n)).ravel()
    jj, aa, kk = np.ix_(np.arange(N), np.arange(n), np.arange(2))
    rD = np.broadcast_to(jj * n + aa, (N, n, 2)).ravel()
    cD = np.broadcast_to(N * n + kk, (N, n, 2)).ravel()
    k2, c2 = np.ix_(np.arange(2), np.arange(N * n + 2))
    rW = np.broadcast_to(N * n + k2, (2, N * n + 2)).ravel()
    cW = np.broadcast_to(c2, (2, N * n + 2)).ravel()
    rows, cols = np.concatenate([r, r, rD, rW]), np.concatenate([cA, cB, cD, cW])
    # (N = 1: A and B fall on the same entries, which CSC sums as COO does; no such mesh is built)
    order = np.lexsort((rows, cols))
    indptr = np.searchsorted(cols[order], np.arange(N * n + 3))
    return rows, cols, order, rows[order].astype(np.int32), indptr.astype(np.int32)


class LocalCondensation:
    """Each interval's interior nodes eliminated: the QR factors, β's operators E, G, H and the reduced
    blocks A, B, D (see the module docstring), from the Jacobian's :class:`Parts`."""

    def __init__(self, parts: Parts, m: int):
        blocks, P = parts.blocks, parts.pcols
        N, mn, _ = blocks.shape
        n = mn // m
        self.N, self.m, self.n = N, m, n
        k = (m - 1) * n
        self.W = np.empty((N, mn, k + 2 * n + 2))
        self.piv = np.empty((N, k), dtype=np.int64)
        EGH = np.empty((N, k, 2 * n + 2))
        reduced = np.empty((N, n, 2 * n + 2))
        if not collocation_kernels().condense(blocks, P, n, self.W, self.piv, EGH, reduced):
            raise np.linalg.LinAlgError("an interval's interior columns are singular")
        self.E, self.G, self.H = EGH[:, :, :n], EGH[:, :, n:2 * n], EGH[:, :, 2 * n:]
        self.A, self.B, self.D = reduced[:, :, :n], reduced[:, :, n:2 * n], reduced[:, :, 2 * n:]

    def eliminate(self, f: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(β, g): a right-hand side of the collocation rows (N, m n) under the condensation."""
        k = (self.m - 1) * self.n
        beta, g = np.empty((self.N, k)), np.empty((self.N, self.n))
        collocation_kernels().eliminate(self.W, self.piv, self.n, np.ascontiguousarray(f), beta, g)
        return beta, g


class CondensedJacobian:
    """The bordered collocation Jacobian, condensed and factored.

    Parameters
    ----------
    local : LocalCondensation
        The collocation rows' condensation (reusable under other border rows: a chord step).
    phase : array (N m, n)
        The phase row on the nodes.
    row : array (N m n + 2,)
        The last border row (the arclength, or a pinned component), below the phase row.
    """

    def __init__(self, local: LocalCondensation, phase: np.ndarray, row: np.ndarray):
        self.local = local
        N, m, n = local.N, local.m, local.n
        self.N, self.m, self.n = N, m, n
        k = (m - 1) * n
        # The border rows on the nodes (2, N, m, n) and on p (2, 2).
        W = np.stack([np.concatenate([phase.ravel(), [0.0, 0.0]]), np.asarray(row, dtype=float)])
        Wn = W[:, :-2].reshape(2, N, m, n)
        self.Wb = Wn[:, :, 1:, :].reshape(2, N, k)
        aW = Wn[:, :, 0, :].copy()                       # (2, N, n)
        Wp = W[:, -2:].copy()
        if k:
            aW -= np.einsum("rjk,jkn->rjn", self.Wb, local.E)
            aW -= np.roll(np.einsum("rjk,jkn->rjn", self.Wb, local.G), 1, axis=1)  # b_{j-1} sees a_j
            Wp -= np.einsum("rjk,jkp->rp", self.Wb, local.H)
        # The cyclic block-bidiagonal system with its borders, factored by Householder reflections.
        f = self._factors = (np.empty((N, 2 * n, n)), np.empty((N, n)), np.empty((N, n, n)), np.empty((N, n, n)),
                             np.empty((N, n, n)), np.empty((N, n, 2)), np.empty((N, 2, n)),
                             np.empty((n + 2, n + 2)), np.empty(n + 2, dtype=np.int64))
        if not collocation_kernels().cyclic_factor(np.ascontiguousarray(local.A), np.ascontiguousarray(local.B),
                                                   np.ascontiguousarray(local.D), np.ascontiguousarray(aW), Wp, n, *f):
            raise np.linalg.LinAlgError("the condensed collocation system is singular")

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """The solution of the bordered system for ``rhs`` = (collocation rows (N m n), the two border
        rows' values)."""
        N, m, n = self.N, self.m, self.n
        f = rhs[:N * m * n].reshape(N, m * n)
        fb = rhs[N * m * n:].copy()
        k = (m - 1) * n
        c = self.local
        beta, g = c.eliminate(f)
        if k:
            fb -= np.einsum("rjk,jk->r", self.Wb, beta)
        a, p = np.empty((N, n)), np.empty(2)
        collocation_kernels().cyclic_solve(*self._factors, n, np.ascontiguousarray(g), fb, a, p)
        out = np.empty((N, m, n))
        out[:, 0] = a
        if k:
            b = beta - np.einsum("jkn,jn->jk", c.E, a) - np.einsum("jkn,jn->jk", c.G, np.roll(a, -1, axis=0)) \
                - c.H @ p
            out[:, 1:] = b.reshape(N, m - 1, n)
        return np.concatenate([out.ravel(), p])

    def antiperiodic_mode(self) -> np.ndarray:
        """(N m, n): the node values of the solution of the variational equation with v(1) = -v(0)
        (the eigenfunction of a multiplier -1 at a period doubling), by inverse iteration on the
        condensed system with the cyclic block's sign flipped; scaled to unit largest entry."""
        N, m, n = self.N, self.m, self.n
        c = self.local
        rows, cols = _pattern(N, n)[:2]
        k = N * n * n
        B = c.B.copy()
        B[-1] *= -1.0  # a_N = -a_0
        M = sps.csc_matrix((np.concatenate([c.A.ravel(), B.ravel()]), (rows[:2 * k], cols[:2 * k])),
                           shape=(N * n, N * n))
        lu = spl.splu(M + sps.identity(N * n, format="csc") * 1e-14 * abs(M).max())
        a = np.random.default_rng(0).standard_normal(N * n)
        for _ in range(3):
            a = lu.solve(a)
            a /= np.max(np.abs(a))
        a = a.reshape(N, n)
        out = np.empty((N, m, n))
        out[:, 0] = a
        if (m - 1) * n:
            nxt = np.roll(a, -1, axis=0)
            nxt[-1] *= -1.0
            b = -np.einsum("jkn,jn->jk", c.E, a) - np.einsum("jkn,jn->jk", c.G, nxt)
            out[:, 1:] = b.reshape(N, m - 1, n)
        v = out.reshape(N * m, n)
        return v / np.max(np.abs(v))

    def transfers(self) -> np.ndarray:
        """(N, n, n): the transfer matrices ``M_j = -B_j⁻¹ A_j`` over each interval."""
        return -np.linalg.solve(self.local.B, self.local.A)
