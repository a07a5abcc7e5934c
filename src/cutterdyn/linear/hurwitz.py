"""The Hurwitz matrix and its leading minors Δ_1..Δ_n, eq (21).

For ``λ^n + p_1 λ^(n-1) + ... + p_n`` the matrix has entry (i, j) = ``p_{2i-j}``; by Orlando's
formula Δ_{n-1} is (up to a sign) the product of the sums of eigenvalue pairs, so it vanishes
at a Hopf point, and p_n at a zero eigenvalue (the conditions of eqs (22) and (32)).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Sequence

import numpy as np

__all__ = ["hurwitz_matrix", "hurwitz_determinant", "hurwitz_determinants", "hurwitz_determinants_batch"]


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
    """Leading principal minors Δ_1..Δ_n of the Hurwitz matrix."""
    H = hurwitz_matrix(p)
    return np.array([np.linalg.det(H[:k, :k]) for k in range(1, len(p) + 1)])


def hurwitz_determinants_batch(P: np.ndarray) -> np.ndarray:
    """:func:`hurwitz_determinants` of each row of ``P`` (shape (N, n)), in one pass per minor."""
    P = np.asarray(P, dtype=float)
    N, n = P.shape
    a = np.concatenate([np.ones((N, 1)), P, np.zeros((N, 1))], axis=1)
    H = a[:, _hurwitz_index(n)]
    return np.stack([np.linalg.det(H[:, :m, :m]) for m in range(1, n + 1)], axis=1)
