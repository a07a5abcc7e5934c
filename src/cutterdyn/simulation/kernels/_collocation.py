"""The collocation kernels of :mod:`cutterdyn.bifurcation.collocation` and
:mod:`cutterdyn.bifurcation.condensation`, compiled once for every model.

``assemble`` evaluates a model's compiled ``variational(y, p, out)`` (a first-class function,
:data:`VARIATIONAL`: with Φ = I and s = 0 it gives f, ∂f/∂x and ∂f/∂λ at a point) at every
Gauss point of every mesh interval and writes the collocation residual, the phase condition and the
Jacobian's interval blocks; ``condense`` eliminates each interval's interior nodes by Gaussian
elimination with partial pivoting (the condensation of parameters) and ``eliminate`` applies that to
a right-hand side. One compiled call each replaces some hundred small
numpy operations per Newton iteration.
"""
import math

import numba
import numpy as np
from numba import types

_A1 = types.float64[::1]
_A2 = types.float64[:, ::1]
_A3 = types.float64[:, :, ::1]
#: The type of a model's ``variational(y, p, out)``.
VARIATIONAL = types.FunctionType(types.void(_A1, _A1, _A1))


@numba.njit(types.boolean(VARIATIONAL, _A3, _A1, types.float64, _A1, _A2, _A2, _A1, _A3, _A1, _A3, _A3), cache=True)
def assemble(variational, Xloc, h, T, p, L, D, w, ref, F, blocks, pcols):
    """Fill ``F`` (N m n + 1: the collocation rows, then the phase), ``blocks`` (N, m n, (m + 1) n)
    and ``pcols`` (N, m n, 2) at the orbit of interval nodes ``Xloc`` (N, m + 1, n), widths ``h``,
    period ``T``; ``ref`` (N, m, n) the phase condition's weights. Returns False where a value is not
    finite."""
    N, m1, n = Xloc.shape
    m = m1 - 1
    y = np.zeros(n + n * n + n)
    out = np.empty(n + n * n + n)
    for i in range(n):
        y[n + i * n + i] = 1.0
    dx = np.empty(n)
    phase = 0.0
    for j in range(N):
        for k in range(m):
            for a in range(n):
                s = 0.0
                d = 0.0
                for i in range(m1):
                    s += L[k, i] * Xloc[j, i, a]
                    d += D[k, i] * Xloc[j, i, a]
                y[a] = s
                dx[a] = d / h[j]
            variational(y, p, out)
            for a in range(n):
                r = k * n + a
                F[(j * m + k) * n + a] = dx[a] - T * out[a]
                phase += w[k] * y[a] * ref[j, k, a]
                pcols[j, r, 0] = -out[a]
                pcols[j, r, 1] = -T * out[n + n * n + a]
                for i in range(m1):
                    for b in range(n):
                        v = -T * L[k, i] * out[n + a * n + b]
                        if a == b:
                            v += D[k, i] / h[j]
                        blocks[j, r, i * n + b] = v
    F[N * m * n] = phase
    for q in range(F.size):
        if not math.isfinite(F[q]):
            return False
    for q in range(N):
        for r in range(m * n):
            for c in range(m1 * n):
                if not math.isfinite(blocks[q, r, c]):
                    return False
            if not (math.isfinite(pcols[q, r, 0]) and math.isfinite(pcols[q, r, 1])):
                return False
    return True


@numba.njit(types.boolean(_A3, _A3, types.int64, _A3, types.int64[:, ::1], _A3, _A3), cache=True)
def condense(blocks, pcols, n, W, piv, EGH, red):
    """Eliminate each interval's interior nodes by Gaussian elimination with partial pivoting on the
    interior columns of ``blocks[j]`` (m n rows; columns: left node, m - 1 interior, right node), as
    AUTO's condensation of parameters does: ``W[j]`` keeps the eliminated rows' multipliers and
    the upper triangle U (k × k, k = (m - 1) n), ``piv[j]`` the row swaps; ``EGH[j]`` = U⁻¹ (top
    rows of [left, right, (T, λ)]) (k × (2n + 2)), ``red[j]`` the remaining n rows of
    [left, right, (T, λ)], which no longer involve the interior nodes. Returns False where a
    pivot vanishes."""
    N, mn, _ = blocks.shape
    k = mn - n
    cols = k + 2 * n + 2
    for j in range(N):
        for r in range(mn):
            for c in range(k):
                W[j, r, c] = blocks[j, r, n + c]
            for c in range(n):
                W[j, r, k + c] = blocks[j, r, c]
                W[j, r, k + n + c] = blocks[j, r, mn + c]
            W[j, r, k + 2 * n] = pcols[j, r, 0]
            W[j, r, k + 2 * n + 1] = pcols[j, r, 1]
        for c in range(k):
            best, at = abs(W[j, c, c]), c
            for r in range(c + 1, mn):
                if abs(W[j, r, c]) > best:
                    best, at = abs(W[j, r, c]), r
            if best == 0.0:
                return False
            piv[j, c] = at
            if at != c:
                # (the columns already eliminated keep their multipliers in place: the rows they
                # belong to are those of their own step, which ``eliminate`` replays in order)
                for q in range(c, cols):
                    t = W[j, c, q]
                    W[j, c, q] = W[j, at, q]
                    W[j, at, q] = t
            d = W[j, c, c]
            for r in range(c + 1, mn):
                f = W[j, r, c] / d
                W[j, r, c] = f
                if f != 0.0:
                    for q in range(c + 1, cols):
                        W[j, r, q] -= f * W[j, c, q]
        for q in range(2 * n + 2):
            for r in range(k - 1, -1, -1):
                s = W[j, r, k + q]
                for c in range(r + 1, k):
                    s -= W[j, r, c] * EGH[j, c, q]
                EGH[j, r, q] = s / W[j, r, r]
        for r in range(n):
            for q in range(2 * n + 2):
                red[j, r, q] = W[j, k + r, k + q]
    return True


@numba.njit(types.void(_A3, types.int64[:, ::1], types.int64, _A2, _A2, _A2), cache=True)
def eliminate(W, piv, n, f, beta, g):
    """The right-hand side ``f`` (N, m n) under each interval's condensation (:func:`condense`):
    ``beta`` (N, k) = U⁻¹ (its top rows), ``g`` (N, n) its remaining rows."""
    N, mn, _ = W.shape
    k = mn - n
    x = np.empty(mn)
    for j in range(N):
        for r in range(mn):
            x[r] = f[j, r]
        for c in range(k):
            at = piv[j, c]
            if at != c:
                t = x[c]
                x[c] = x[at]
                x[at] = t
            for r in range(c + 1, mn):
                x[r] -= W[j, r, c] * x[c]
        for r in range(k - 1, -1, -1):
            s = x[r]
            for c in range(r + 1, k):
                s -= W[j, r, c] * beta[j, c]
            beta[j, r] = s / W[j, r, r]
        for r in range(n):
            g[j, r] = x[k + r]


@numba.njit(types.void(_A3, types.int64[::1], _A3), cache=True)
def group_products(B, bounds, out):
    """``out[g]`` = the product of ``B[bounds[g]:bounds[g + 1]]`` (the last group to the end), the
    later factors on the left."""
    N, k, _ = B.shape
    M = bounds.size
    tmp = np.empty((k, k))
    for g in range(M):
        a = bounds[g]
        b = bounds[g + 1] if g + 1 < M else N
        for r in range(k):
            for c in range(k):
                out[g, r, c] = B[a, r, c]
        for j in range(a + 1, b):
            for r in range(k):
                for c in range(k):
                    s = 0.0
                    for q in range(k):
                        s += B[j, r, q] * out[g, q, c]
                    tmp[r, c] = s
            for r in range(k):
                for c in range(k):
                    out[g, r, c] = tmp[r, c]


@numba.njit(cache=True)
def _householder(M, r0, c, rows, v):
    """The reflection that zeroes ``M[r0 + 1:r0 + rows, c]`` into ``v`` (rows long); returns
    (beta, the new diagonal), beta = 0 where the column is zero already."""
    norm = 0.0
    for r in range(rows):
        v[r] = M[r0 + r, c]
        norm += v[r] * v[r]
    norm = math.sqrt(norm)
    if norm == 0.0:
        return 0.0, 0.0
    alpha = -norm if v[0] >= 0 else norm
    v[0] -= alpha
    beta = 0.0
    for r in range(rows):
        beta += v[r] * v[r]
    return (2.0 / beta if beta > 0.0 else 0.0), alpha


@numba.njit(types.boolean(_A3, _A3, _A3, _A3, _A2, types.int64, _A3, _A2, _A3, _A3, _A3, _A3, _A3, _A2,
                          types.int64[::1]), cache=True)
def cyclic_factor(A, B, D, C, Wp, n, V, betas, R, P, Q, S, Cacc, final, piv):
    """Factor the cyclic block-bidiagonal system with two border rows,

        A_j a_j + B_j a_{j+1} + D_j p = g_j  (j < N, a_N = a_0),   Σ_j C[:, j] a_j + Wp p = h,

    by eliminating a_1 ... a_{N-1} in turn with Householder reflections of the stacked blocks of
    a_j (backward stable, where partial pivoting on such periodic systems can grow exponentially):
    step j keeps the reflections (``V[j]``, ``betas[j]``), ``R[j]`` and the top rows' coefficients of
    a_0 (``P[j]``), a_{j+1} (``Q[j]``) and p (``S[j]``), which give a_j back; the border rows'
    coefficient of a_j as it is eliminated (``Cacc[j]``); and ``final`` ((n + 2) square: the system in
    a_0 and p), LU-factored with its pivots ``piv``. Returns False where it is singular."""
    N = A.shape[0]
    X = np.empty((n, n))
    Y = np.empty((n, n))
    Z = np.empty((n, 2))
    Ca0 = np.zeros((2, n))      # the border rows' coefficient of a_0
    Cj = np.empty((2, n))       # ... of the a_j to eliminate next
    Wpa = Wp.copy()
    for r in range(n):
        for c in range(n):
            X[r, c] = A[0, r, c]
            Y[r, c] = B[0, r, c]
        Z[r, 0] = D[0, r, 0]
        Z[r, 1] = D[0, r, 1]
    for q in range(2):
        for c in range(n):
            Ca0[q, c] = C[q, 0, c]
            Cj[q, c] = C[q, 1 % N, c] if N > 1 else 0.0
    m2 = 2 * n
    # Stacked work rows: [a_j | a_0 | a_{j+1} | p]
    Wk = np.empty((m2, 3 * n + 2))
    v = np.empty(m2)
    for j in range(1, N):
        for r in range(n):
            for c in range(n):
                Wk[r, c] = Y[r, c]
                Wk[r, n + c] = X[r, c]
                Wk[r, 2 * n + c] = 0.0
                Wk[n + r, c] = A[j, r, c]
                Wk[n + r, n + c] = 0.0
                Wk[n + r, 2 * n + c] = B[j, r, c]
            Wk[r, 3 * n] = Z[r, 0]
            Wk[r, 3 * n + 1] = Z[r, 1]
            Wk[n + r, 3 * n] = D[j, r, 0]
            Wk[n + r, 3 * n + 1] = D[j, r, 1]
        for c in range(n):
            beta, alpha = _householder(Wk, c, c, m2 - c, v)
            betas[j, c] = beta
            for r in range(m2):
                V[j, r, c] = v[r - c] if r >= c else 0.0
            if beta == 0.0:
                continue
            for q in range(c, 3 * n + 2):
                s = 0.0
                for r in range(c, m2):
                    s += v[r - c] * Wk[r, q]
                s *= beta
                for r in range(c, m2):
                    Wk[r, q] -= s * v[r - c]
        for r in range(n):
            if Wk[r, r] == 0.0:
                return False
            for c in range(n):
                R[j, r, c] = Wk[r, c] if c >= r else 0.0
                P[j, r, c] = Wk[r, n + c]
                Q[j, r, c] = Wk[r, 2 * n + c]
                X[r, c] = Wk[n + r, n + c]
                Y[r, c] = Wk[n + r, 2 * n + c]
            S[j, r, 0] = Wk[r, 3 * n]
            S[j, r, 1] = Wk[r, 3 * n + 1]
            Z[r, 0] = Wk[n + r, 3 * n]
            Z[r, 1] = Wk[n + r, 3 * n + 1]
        # a_j = R⁻¹ (t - P a_0 - Q a_{j+1} - S p): the border rows' C_j a_j moves onto a_0, a_{j+1}, p.
        for q in range(2):
            w = np.empty(n)
            for c in range(n):   # w = C_j R⁻¹ (a row vector: forward substitution on Rᵀ)
                s = Cj[q, c]
                for r in range(c):
                    s -= w[r] * R[j, r, c]
                w[c] = s / R[j, c, c]
            for c in range(n):
                Cacc[j, q, c] = w[c]
            nxt = C[q, j + 1, :] if j + 1 < N else np.zeros(n)
            for c in range(n):
                s0 = 0.0
                s1 = 0.0
                for r in range(n):
                    s0 += w[r] * P[j, r, c]
                    s1 += w[r] * Q[j, r, c]
                Ca0[q, c] -= s0
                Cj[q, c] = nxt[c] - s1
            for c in range(2):
                s = 0.0
                for r in range(n):
                    s += w[r] * S[j, r, c]
                Wpa[q, c] -= s
    # a_N = a_0: the last block's and the border rows' coefficients of a_N fall on a_0.
    for r in range(n):
        for c in range(n):
            final[r, c] = X[r, c] + Y[r, c]
        final[r, n] = Z[r, 0]
        final[r, n + 1] = Z[r, 1]
    for q in range(2):
        for c in range(n):
            final[n + q, c] = Ca0[q, c] + (Cj[q, c] if N > 1 else 0.0)
        final[n + q, n] = Wpa[q, 0]
        final[n + q, n + 1] = Wpa[q, 1]
    # LU with partial pivoting of the small final system.
    K = n + 2
    for c in range(K):
        best, at = abs(final[c, c]), c
        for r in range(c + 1, K):
            if abs(final[r, c]) > best:
                best, at = abs(final[r, c]), r
        if best == 0.0:
            return False
        piv[c] = at
        if at != c:
            for q in range(c, K):  # (the multipliers of earlier steps stay: the solve replays them)
                t = final[c, q]
                final[c, q] = final[at, q]
                final[at, q] = t
        for r in range(c + 1, K):
            f = final[r, c] / final[c, c]
            final[r, c] = f
            for q in range(c + 1, K):
                final[r, q] -= f * final[c, q]
    return True


@numba.njit(types.void(_A3, _A2, _A3, _A3, _A3, _A3, _A3, _A2, types.int64[::1], types.int64, _A2, _A1, _A2,
                       _A1), cache=True)
def cyclic_solve(V, betas, R, P, Q, S, Cacc, final, piv, n, g, h, a, p):
    """The solution (``a`` (N, n), ``p`` (2)) of the system :func:`cyclic_factor` factored, for the
    right-hand sides ``g`` (N, n) and ``h`` (2)."""
    N = g.shape[0]
    m2 = 2 * n
    cur = np.empty(n)
    for r in range(n):
        cur[r] = g[0, r]
    hh = h.copy()
    T = np.empty((N, n))
    x = np.empty(m2)
    for j in range(1, N):
        for r in range(n):
            x[r] = cur[r]
            x[n + r] = g[j, r]
        for c in range(n):
            beta = betas[j, c]
            if beta == 0.0:
                continue
            s = 0.0
            for r in range(c, m2):
                s += V[j, r, c] * x[r]
            s *= beta
            for r in range(c, m2):
                x[r] -= s * V[j, r, c]
        for r in range(n):
            T[j, r] = x[r]
            cur[r] = x[n + r]
        for q in range(2):
            s = 0.0
            for c in range(n):
                s += Cacc[j, q, c] * T[j, c]
            hh[q] -= s
    K = n + 2
    z = np.empty(K)
    for r in range(n):
        z[r] = cur[r]
    z[n] = hh[0]
    z[n + 1] = hh[1]
    for c in range(K):
        at = piv[c]
        if at != c:
            t = z[c]
            z[c] = z[at]
            z[at] = t
        for r in range(c + 1, K):
            z[r] -= final[r, c] * z[c]
    for r in range(K - 1, -1, -1):
        s = z[r]
        for c in range(r + 1, K):
            s -= final[r, c] * z[c]
        z[r] = s / final[r, r]
    for r in range(n):
        a[0, r] = z[r]
    p[0] = z[n]
    p[1] = z[n + 1]
    for j in range(N - 1, 0, -1):
        for r in range(n - 1, -1, -1):
            s = T[j, r] - S[j, r, 0] * p[0] - S[j, r, 1] * p[1]
            for c in range(n):
                s -= P[j, r, c] * a[0, c] + Q[j, r, c] * a[(j + 1) % N, c]
            for c in range(r + 1, n):
                s -= R[j, r, c] * a[j, c]
            a[j, r] = s / R[j, r, r]
