"""The normal form of eqs (33)–(63) at a Hopf point, all numeric: the same multiple scales and
harmonic balance as :func:`cutterdyn.nonlinear.normal_form.derive_normal_form`, with the
quadratic and cubic terms h(Y) of eq (34) taken from the exact multilinear forms at the point
(:class:`cutterdyn.nonlinear.lyapunov.MultilinearForms`) instead of an expanded sympy
polynomial, so that it costs milliseconds at any size (the symbolic route takes seconds a point
at 18 states). Only the terms the secular conditions see are formed:

    X = x0 + T Y,  Y1 = r (cos ψ, −sin ψ, 0, …)                         (36)–(40)
    order ε²:  (D0 − J) Y2 = Q(Y1)              → Y2 = r² (c0 + c2 cos 2ψ + s2 sin 2ψ)
    order ε³:  (D0 − J) Y3 = −D2 Y1 + η M Y1 + 2 Q(Y1, Y2) + K(Y1)
    no secular terms:  ṙ = δr η r + a r³,  θ̇ = ω0 + δθ η + b r²          (59)

with Q(u, v) = ½ T⁻¹ B(Tu, Tv), K(u) = ⅙ T⁻¹ C(Tu, Tu, Tu) and M = T⁻¹ (dA/dR) T.
``tests/test_normal_form.py`` checks it against the symbolic route on several models.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from .lyapunov import first_lyapunov
from .normal_form import NormalForm, NormalFormError, block_form, transformation_matrix

__all__ = ["numeric_normal_form", "normal_form_at"]


def numeric_normal_form(A: np.ndarray, H2: np.ndarray, H3: np.ndarray, dA_dR: np.ndarray,
                        omega0: float) -> NormalForm:
    """The normal form at a Hopf point from the Jacobian ``A`` and the derivative tensors.

    Parameters
    ----------
    A, H2, H3 : numpy.ndarray
        The Jacobian and the second and third derivative tensors at the equilibrium
        (:meth:`MultilinearForms.at`).
    dA_dR : numpy.ndarray
        The total derivative of the Jacobian along the equilibrium branch.
    omega0 : float

    Returns
    -------
    NormalForm
        With ``a`` and ``b`` floats, no ``h`` and no steps (the symbolic route records them).
    """
    n = A.shape[0]
    T, eig = transformation_matrix(A, omega0)
    Tinv = np.linalg.inv(T)
    J = block_form(eig, omega0)
    J_dev = float(np.max(np.abs(Tinv @ A @ T - J)) / np.max(np.abs(A)))
    if J_dev > 1e-9:
        raise NormalFormError(f"T^-1 A T is not in block form (relative deviation {J_dev:.3g})")
    M = Tinv @ dA_dR @ T
    e1, e2 = T[:, 0], T[:, 1]

    def quad(u: np.ndarray, v: np.ndarray) -> np.ndarray:  # Q(u, v), u and v in X-space
        return 0.5 * Tinv @ np.einsum("ijk,j,k->i", H2, u, v)

    def cubic(u, v, w) -> np.ndarray:
        return Tinv @ np.einsum("ijkl,j,k,l->i", H3, u, v, w) / 6.0

    # Order ε²: Q(Y1)/r² = (Q11 + Q22)/2 + (Q11 − Q22)/2 cos 2ψ − Q12 sin 2ψ (no first harmonic).
    q11, q12, q22 = quad(e1, e1), quad(e1, e2), quad(e2, e2)
    c0 = -np.linalg.solve(J, (q11 + q22) / 2)  # (D0 − J) P0 = g0 with D0 P0 = 0
    # k = 2: 2ω0 S − J C = gc and −2ω0 C − J S = gs for Y = C cos 2ψ + S sin 2ψ.
    I = np.eye(n)
    big = np.block([[-J, 2 * omega0 * I], [-2 * omega0 * I, -J]])
    cs = np.linalg.solve(big, np.concatenate([(q11 - q22) / 2, -q12]))
    c2, s2 = cs[:n], cs[n:]
    # Order ε³: the first harmonic (cos ψ, sin ψ) of 2 Q(Y1, Y2) + K(Y1), per r³.
    Tc0, Tc2, Ts2 = T @ c0, T @ c2, T @ s2
    xc = 2 * (quad(e1, Tc0) + quad(e1, Tc2) / 2 - quad(e2, Ts2) / 2)
    xs = 2 * (-quad(e2, Tc0) + quad(e1, Ts2) / 2 + quad(e2, Tc2) / 2)
    k111, k112, k122, k222 = cubic(e1, e1, e1), cubic(e1, e1, e2), cubic(e1, e2, e2), cubic(e2, e2, e2)
    xc = xc + 0.75 * (k111 + k122)
    xs = xs - 0.75 * (k112 + k222)
    # −D2 Y1 adds (−D2r, r D2φ) to row 1's (cos, sin) and (r D2φ, D2r) to row 2's; the
    # conditions sin₁ + cos₂ = 0 and sin₂ − cos₁ = 0 then give ṙ and θ̇.
    a = float((xc[0] - xs[1]) / 2)
    b = float(-(xs[0] + xc[1]) / 2)
    delta_r = float((M[0, 0] + M[1, 1]) / 2)
    delta_theta = float((M[0, 1] - M[1, 0]) / 2)
    return NormalForm(omega0=omega0, delta_r=delta_r, delta_theta=delta_theta, a=a, b=b, T=T, eigenvalues=eig,
                      h=None, y=[], steps=[], block_deviation=J_dev)


def normal_form_at(model, lm, forms, x0: np.ndarray, p: np.ndarray, omega0: float,
                   cycles: Sequence = ()) -> dict:
    """A model's normal form at one Hopf point (:func:`numeric_normal_form`), with its two checks.

    The cubic coefficients a, b against Kuznetsov's c1 in the normalization of T (a = Re(c1)/4,
    b = Im(c1)/4, :func:`cutterdyn.nonlinear.lyapunov.first_lyapunov`); and, where a cycle branch
    of ``cycles`` (:class:`cutterdyn.bifurcation.cycles.CycleBranch`) starts at this Hopf point,
    the amplitude of the model's measured state that eq (63) predicts at the branch's first
    point at least 1 % of its span in the continued parameter from the Hopf point, against the
    continued cycle's.
    """
    A, H2, H3 = forms.at(x0, p)
    nf = numeric_normal_form(A, H2, H3, lm.jacobian_derivative(x0, p), omega0)
    q = nf.T[:, 0] + 1j * nf.T[:, 1]
    Tinv = np.linalg.inv(nf.T)
    pvec = np.conj((Tinv[0] - 1j * Tinv[1]) / 2)  # <p, q> = 1 with x = z q + c.c., z = (y1 - i y2) / 2
    c1 = first_lyapunov(A, H2, H3, omega0, q, pvec)
    im = model.measured_index
    out = {"delta_r": nf.delta_r, "delta_theta": nf.delta_theta, "a": float(nf.a), "b": float(nf.b),
           "a_from_c1": c1.real / 4, "b_from_c1": c1.imag / 4, "measured_per_unit_r": nf.state_amplitude(im),
           "block_deviation": nf.block_deviation, "cycle_check": None}
    value = float(p[0])
    # The branch born here: the one whose first orbit (the small seed cycle) is nearest the point.
    born = [br for br in cycles if br.points]
    br = min(born, key=lambda b: abs(b.points[0].R - value), default=None)
    if br is not None:
        span = max(abs(pt.R - value) for pt in br.points)
        if abs(br.points[0].R - value) <= 0.05 * span:
            pt = next((pt for pt in br.points if abs(pt.R - value) >= 0.01 * span), None)
            r2 = -nf.delta_r * (pt.R - value) / float(nf.a) if pt is not None else -1.0
            out["cycle_check"] = None if pt is None else {
                "branch": br.id, "R": pt.R, "continued": float(pt.amplitude[im]),
                "predicted": float(np.sqrt(r2)) * out["measured_per_unit_r"] if r2 > 0 else None}
    return out
