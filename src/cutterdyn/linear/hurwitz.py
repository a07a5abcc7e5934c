"""The Hurwitz matrix and its leading minors Δ_1..Δ_n, eq (21).

For ``λ^n + p_1 λ^(n-1) + ... + p_n`` the matrix has entry (i, j) = ``p_{2i-j}``; by Orlando's
formula Δ_{n-1} is (up to a sign) the product of the sums of eigenvalue pairs, so it vanishes
at a Hopf point, and p_n at a zero eigenvalue (the conditions of eqs (22) and (32)).

The same Δ_{n-1} comes straight from a Jacobian, without its characteristic polynomial: the
bialternate product 2A ⊙ I has the eigenvalues λ_i + λ_j (i < j), so that by Orlando's formula
Δ_{n-1} = (-1)^{n(n-1)/2} det(2A ⊙ I) (:func:`orlando_determinant`; Kuznetsov, Elements of
Applied Bifurcation Theory, 3rd ed., section 10.2).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Sequence

import numpy as np

__all__ = ["hurwitz_matrix", "hurwitz_determinant", "hurwitz_determinants", "hurwitz_determinants_batch",
           "bialternate_product", "orlando_determinant", "scaled_orlando"]


def hurwitz_matrix(p: Sequence[float]) -> np.ndarray:
    """Hurwitz matrix of ``λ^n + p1 λ^(n-1) + ... + pn``, eq (21).

    Entry (i, j) (1-based) is ``p_{2i-j}`` with ``p_0 = 1`` and ``p_k = 0`` outside 0..n.
    """
    n = len(p)
    a = np.concatenate([[1.0], np.asarray(p, dtype=float), [0.0]])  # index n + 1 holds the zeros
    return a[_hurwitz_index(n)]


@lru_cache(maxsize=None)
def _hurwitz_index(n: int) -> np.ndarray:
    """Index into ``(1, p_1, ..., p_n, 0)`` of each Hurwitz-matrix entry: 2i - j, or n + 1 outside 0..n."""
    k = 2 * np.arange(1, n + 1)[:, None] - np.arange(1, n + 1)[None, :]
    index = np.where((k >= 0) & (k <= n), k, n + 1)
    index.flags.writeable = False  # cached: shared by every call
    return index


def hurwitz_determinant(p: Sequence[float], k: int) -> float:
    """The leading principal minor Δ_k of the Hurwitz matrix alone (a test function needs one)."""
    return float(np.linalg.det(hurwitz_matrix(p)[:k, :k]))


def hurwitz_determinants(p: Sequence[float]) -> np.ndarray:
    """Leading principal minors Δ_1..Δ_n of the Hurwitz matrix (±inf where one overflows a
    float, as a drive train's of 30 states and more do)."""
    H = hurwitz_matrix(p)
    with np.errstate(over="ignore"):
        return np.array([np.linalg.det(H[:k, :k]) for k in range(1, len(p) + 1)])


def hurwitz_determinants_batch(P: np.ndarray) -> np.ndarray:
    """:func:`hurwitz_determinants` of each row of ``P`` (shape (N, n)), in one pass per minor."""
    P = np.asarray(P, dtype=float)
    N, n = P.shape
    a = np.concatenate([np.ones((N, 1)), P, np.zeros((N, 1))], axis=1)
    H = a[:, _hurwitz_index(n)]
    return np.stack([np.linalg.det(H[:, :m, :m]) for m in range(1, n + 1)], axis=1)


@lru_cache(maxsize=None)
def _bialternate_index(n: int) -> tuple[np.ndarray, ...]:
    """Where each entry of 2A ⊙ I comes from: the row pairs (p, q), p > q, in Kuznetsov's order,
    and for each (row, column) of it up to two entries of A (flat index, sign; index n*n: none)."""
    pairs = [(p, q) for p in range(1, n) for q in range(p)]
    m = len(pairs)
    first = np.full((m, m), n * n)
    second = np.full((m, m), n * n)
    sign1, sign2 = np.zeros((m, m)), np.zeros((m, m))
    for i, (p, q) in enumerate(pairs):
        for j, (r, s) in enumerate(pairs):
            if r == p and s == q:
                first[i, j], sign1[i, j], second[i, j], sign2[i, j] = p * n + p, 1.0, q * n + q, 1.0
            elif r == q:
                first[i, j], sign1[i, j] = p * n + s, -1.0
            elif s == p:
                first[i, j], sign1[i, j] = q * n + r, -1.0
            elif s == q:
                first[i, j], sign1[i, j] = p * n + r, 1.0
            elif r == p:
                first[i, j], sign1[i, j] = q * n + s, 1.0
    out = (first, sign1, second, sign2)
    for a in out:
        a.flags.writeable = False
    return out


def bialternate_product(A: np.ndarray) -> np.ndarray:
    """The bialternate product 2A ⊙ I of a square matrix (or of each of a stack), whose
    eigenvalues are the sums λ_i + λ_j, i < j, of A's."""
    A = np.asarray(A, dtype=float)
    n = A.shape[-1]
    first, sign1, second, sign2 = _bialternate_index(n)
    flat = np.concatenate([A.reshape(A.shape[:-2] + (n * n,)), np.zeros(A.shape[:-2] + (1,))], axis=-1)
    return sign1 * flat[..., first] + sign2 * flat[..., second]


def orlando_determinant(A: np.ndarray) -> np.ndarray | float:
    """Δ_{n-1} of A's characteristic polynomial from A itself (or of each of a stack):
    (-1)^{n(n-1)/2} det(2A ⊙ I), by Orlando's formula."""
    A = np.asarray(A, dtype=float)
    n = A.shape[-1]
    d = (-1.0) ** (n * (n - 1) // 2) * np.linalg.det(bialternate_product(A))
    return float(d) if A.ndim == 2 else d


def scaled_orlando(A: np.ndarray) -> np.ndarray | float:
    """Δ_{n-1}'s sign (Orlando's formula, :func:`orlando_determinant`) times the geometric mean of
    |λ_i + λ_j| over the pairs (or of each of a stack): continuous, zero exactly where Δ_{n-1} is,
    and finite for a large model whose determinant itself overflows."""
    A = np.asarray(A, dtype=float)
    n = A.shape[-1]
    sign, logabs = np.linalg.slogdet(bialternate_product(A))
    d = (-1.0) ** (n * (n - 1) // 2) * sign * np.exp(logabs / (n * (n - 1) // 2))
    return float(d) if A.ndim == 2 else d
