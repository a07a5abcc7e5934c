"""Floquet multipliers from the collocation system, by condensation and the lifted periodic
eigenproblem, the trivial multiplier deflated by the flow direction.

Each mesh interval's collocation rows (T and λ fixed), their interior nodes eliminated
(:mod:`cutterdyn.bifurcation.condensation`), leave ``A_j x_j + B_j x_{j+1} = 0``, the transfer
``M_j = -B_j⁻¹ A_j`` over the interval, and the monodromy ``M_{N-1} ··· M_0``. Its product is never formed: near a homoclinic orbit or along a slow
manifold the multipliers span 1e-30 to 1e30, and the product's eigenvalues lose the small ones (and
with them the classification near 1). Instead

1. the trivial multiplier is deflated: in an orthonormal basis ``Q_j`` whose first vector is the flow
   direction f(x(τ_j)) (transported by the variational equation, M_j f_j ≈ c_j f_{j+1}), each
   ``Q_{j+1}ᵀ M_j Q_j`` is block upper triangular up to the discretization error, which moves the
   other multipliers at second order only; Π c_j is the trivial multiplier, its distance from 1 the
   precision of the others;
2. the n - 1 others are the eigenvalues of the product of the trailing blocks, by the lifted
   (block-cyclic) form of the periodic eigenproblem over groups of the factors
   (:func:`product_eigenvalues`): each is the M-th power of an eigenvalue of moderate size,
   relatively accurate however far they spread, as
   the periodic Schur decomposition (Bojanczyk, Golub & Van Dooren 1992) and AUTO's deflated
   circuit pencil (Fairgrieve & Jepson 1991) are. (SLICOT's periodic QR, MB03WD through slycot,
   was tried first: on a product of 20 factors with eigenvalues 1e-20, 1, 1e20 it returned 0,
   1e20 and 0.97.)
"""

from __future__ import annotations

import numpy as np

from ..simulation.kernels.compiled import collocation_kernels

__all__ = ["MAX_GROUPS", "flow_bases", "floquet_multipliers", "product_eigenvalues"]


#: The most groups of the lifted form. The spread estimate counts multipliers far below rounding
#: (a stiff state's e^-5000), which need no relative accuracy; past about a hundred groups the
#: block-cyclic matrix's M-th roots, spaced 2π/M on their circles, mix under its rounding and the
#: powers ν^M amplify it M-fold: 256 and 640 groups gave multipliers of 1e21 and 1e235 for 0.97.
MAX_GROUPS = 64


def flow_bases(flow: np.ndarray) -> np.ndarray:
    """(N, n, n): orthogonal matrices whose first column is ``flow[j]`` normalized (a Householder
    reflection of e_1 onto it)."""
    N, n = flow.shape
    fh = flow / np.linalg.norm(flow, axis=1, keepdims=True)
    e1 = np.zeros(n)
    e1[0] = 1.0
    # v = e1 - s fh with s = -sign(fh_1): no cancellation; H e1 = s fh, then column 0 times s.
    s = np.where(fh[:, 0] > 0, -1.0, 1.0)
    v = e1[None, :] - s[:, None] * fh
    H = np.eye(n)[None] - 2 * v[:, :, None] * v[:, None, :] / np.sum(v * v, axis=1)[:, None, None]
    H[:, :, 0] *= s[:, None]
    return H


def _lifted(B: np.ndarray, bounds: np.ndarray) -> np.ndarray:
    """The eigenvalues of the product of ``B``'s factors grouped at ``bounds`` (indices where a group
    starts), from the block-cyclic matrix of the groups' products scaled to unit norm."""
    N, k, _ = B.shape
    groups = np.empty((bounds.size, k, k))
    collocation_kernels().group_products(np.ascontiguousarray(B), bounds.astype(np.int64), groups)
    norms = np.linalg.norm(groups, ord=2, axis=(1, 2))
    log_scale = float(np.sum(np.log(norms)))
    M = len(groups)
    if M == 1:
        return np.linalg.eigvals(groups[0] / norms[0]).astype(complex) * np.exp(log_scale)
    C = np.zeros((M * k, M * k))
    for j, (g, s) in enumerate(zip(groups, norms)):
        r = ((j + 1) % M) * k
        C[r:r + k, j * k:(j + 1) * k] = g / s
    nu = np.linalg.eigvals(C)
    # One root of each on the branch arg ν in (-π/M + δ, π/M + δ] (δ off the negative real axis'
    # roots at ±π/M, a period doubling's multiplier).
    delta = 0.1 * np.pi / M
    shifted = np.mod(np.angle(nu) + np.pi / M - delta, 2 * np.pi)
    inside = shifted < 2 * np.pi / M
    pick = nu[inside]
    if pick.size != k:
        # A multiplier at the noise floor (0, or past what a double holds) has M roots of rounding
        # size at random angles: the sector then holds more or fewer than one root of each. The
        # largest in the sector are the multipliers' roots (the smallest dropped); missing ones are
        # filled from the smallest outside it (dropping by angle lost a complex pair's conjugate).
        pick = pick[np.argsort(-np.abs(pick))][:k]
        rest = nu[~inside]
        pick = np.concatenate([pick, rest[np.argsort(np.abs(rest))][:k - pick.size]])
    # ν^M scaled back, in logs: |μ| may pass what a double holds only where the orbit's growth does.
    return np.exp(M * np.log(pick.astype(complex)) + log_scale)


def product_eigenvalues(B: np.ndarray, per_group: float = np.log(1e3)) -> np.ndarray:
    """The eigenvalues of ``B[-1] @ ... @ B[0]`` (B of shape (N, k, k)) without forming the product.

    The factors are multiplied in M consecutive groups and the eigenvalues ν of the block-cyclic
    matrix of the groups (each scaled to unit norm) are the M-th roots of the product's, each of
    moderate size and computed to rounding by QR: the root of each on the principal branch, raised to
    the M-th power and scaled back, is the eigenvalue, relatively accurate however far the product's
    spread (1e-30 to 1e30: the lifted form of a periodic eigenproblem). M is as many as the spread
    needs at ``per_group`` (e^per_group per group, at most :data:`MAX_GROUPS` groups), the spread
    bounded from the largest eigenvalue and the determinant (Π det B_j, exact in logs); the groups' bounds at equal shares of the
    factors' summed conditions (bounded by their norms and determinants), so that a stretch of fast
    growth (a saddle's passage) is split finely.
    """
    N, k, _ = B.shape
    if k == 0:
        return np.zeros(0, dtype=complex)
    sign, logdet = np.linalg.slogdet(B)
    if k == 1:
        return np.array([np.prod(sign) * np.exp(np.sum(logdet))], dtype=complex)
    # Each factor's share: k log ||B||_F - log |det B| >= log cond(B) - a constant (Hadamard).
    share = np.cumsum(k * np.log(np.linalg.norm(B, axis=(1, 2))) - logdet) + np.arange(1, N + 1) * 1e-12
    M = min(N, 8)
    for _ in range(4):
        bounds = np.unique(np.searchsorted(share, share[-1] * np.arange(M) / M, side="right").clip(0, N - 1))
        bounds[0] = 0
        mu = _lifted(B, bounds)
        big = float(np.max(np.log(np.abs(mu) + 1e-300)))
        need = int(np.ceil(max(k * big - float(np.sum(logdet)), 0.0) / per_group)) + 1
        if need <= M or M == min(N, MAX_GROUPS):
            return mu
        M = min(N, need, MAX_GROUPS)
    return mu


def floquet_multipliers(M: np.ndarray, flow: np.ndarray) -> tuple[np.ndarray, complex]:
    """The nontrivial Floquet multipliers and the trivial one, from the transfer matrices ``M``
    (N, n, n) and the flow direction at the mesh points ``flow`` (N, n) (τ_0 to τ_{N-1}).

    Returns ``(mu, trivial)``: the n - 1 nontrivial multipliers (the eigenvalues of the deflated
    product) and Π c_j, whose distance from 1 is their precision."""
    Q = flow_bases(flow)
    Qnext = np.roll(Q, -1, axis=0)
    P = np.swapaxes(Qnext, 1, 2) @ M @ Q
    trivial = complex(np.prod(P[:, 0, 0]))
    return product_eigenvalues(P[:, 1:, 1:]), trivial
