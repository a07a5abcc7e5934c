"""The paper's printed equations, transcribed once, as sympy.

Transcription conventions (the paper's own notation, read literally):

* ``k`` in eqs (3), (12), (13) and ``K`` in eqs (15), (17) are the same shaft stiffness.
* ``L_a = L_b = L_c = L`` and ``R_a = R_b = R_c = R`` (stated after eq (5)); eq (15)'s
  ``R_i a`` is read as ``R i_a``.
* Eq (10) prints ``M di_c/dt``; ``M`` is kept as a separate symbol, because the audit
  must show what is printed.
* The abbreviations of section 3/4 are substituted: k1 = -R/(L-H),
  k2 = -sqrt(6) psi_f / (2 (L-H)), k3 = -sqrt(6) psi_f / (2 J1), kc = Kc/(L-H).
* Eq (27) is in x2..x5 = (I_q, alpha, omega1, omega2) with u_q = Kc x4 + Kn x4^3.

Nothing here is a result: the audit (:mod:`cutterdyn.model.audit`) compares these
transcriptions with what the derivation gives.
"""

from __future__ import annotations

import sympy as sp

from .symbols import SQRT6_2, STATE_NAMES, abc_functions, current_functions, param, state, t

__all__ = [
    "M_TYPO",
    "abbreviations",
    "printed_abc_equations",
    "printed_eq15",
    "printed_state_rhs",
    "printed_jacobian",
    "printed_charpoly_coefficients",
]

#: The undefined symbol ``M`` printed in eq (10).
M_TYPO = sp.Symbol("M", real=True)


def abbreviations() -> dict[str, sp.Expr]:
    """Return the paper's abbreviations k1, k2, k3, kc in terms of the parameters."""
    R, L, H, J1, psi_f, Kc = (param(n) for n in ("R", "L", "H", "J1", "psi_f", "Kc"))
    return {
        "k1": -R / (L - H),
        "k2": -SQRT6_2 * psi_f / (L - H),
        "k3": -SQRT6_2 * psi_f / J1,
        "kc": Kc / (L - H),
    }


def _abc():
    f = abc_functions()
    i_a, i_b, i_c = current_functions()
    return f, (i_a, i_b, i_c), f["theta1"], f["theta2"]


def printed_abc_equations() -> dict[str, sp.Eq]:
    """Return eqs (9)–(13) as printed.

    Returns
    -------
    dict
        Keys ``"9"``, ``"10"``, ``"11"`` (phase voltage equations, ``u_k = ...``),
        ``"12"`` (``J1 θ1'' = ...``) and ``"13"`` (``J2 θ2'' = ...``).
    """
    f, (i_a, i_b, i_c), th1, th2 = _abc()
    L, H, R, psi_f, K, C, J1, J2 = (param(n) for n in ("L", "H", "R", "psi_f", "K", "C", "J1", "J2"))
    kappa, gamma, chi, T_L = (param(n) for n in ("kappa", "gamma", "chi", "T_L"))
    d = sp.Derivative
    tp = 2 * sp.pi / 3
    w1, w2 = th1.diff(t), th2.diff(t)
    return {
        "9": sp.Eq(f["u_a"], L * i_a.diff(t) + H * i_b.diff(t) + H * i_c.diff(t)
                   + d(psi_f * sp.cos(th1), t) + R * i_a),
        "10": sp.Eq(f["u_b"], L * i_b.diff(t) + H * i_a.diff(t) + M_TYPO * i_c.diff(t)
                    + d(psi_f * sp.cos(th1 - tp), t) + R * i_b),
        "11": sp.Eq(f["u_c"], L * i_c.diff(t) + H * i_a.diff(t) + H * i_b.diff(t)
                    + d(psi_f * sp.cos(th1 + tp), t) + R * i_c),
        "12": sp.Eq(J1 * th1.diff(t, 2),
                    -i_a * psi_f * sp.sin(th1) - i_b * psi_f * sp.sin(th1 - tp)
                    - i_c * psi_f * sp.sin(th1 + tp) - K * (th1 - th2) - C * (w1 - w2)),
        "13": sp.Eq(J2 * th2.diff(t, 2),
                    -K * (th1 - th2) + C * (w1 - w2) + T_L + kappa + gamma * w2 + chi * w2**2),
    }


def printed_eq15() -> list[sp.Eq]:
    """Return the five rows of eq (15) as printed."""
    f, (i_a, i_b, i_c), th1, th2 = _abc()
    L, H, R, psi_f, K, C, J1, J2 = (param(n) for n in ("L", "H", "R", "psi_f", "K", "C", "J1", "J2"))
    kappa, gamma, chi, T_L = (param(n) for n in ("kappa", "gamma", "chi", "T_L"))
    tp = 2 * sp.pi / 3
    w1, w2 = th1.diff(t), th2.diff(t)
    di = [x.diff(t) for x in (i_a, i_b, i_c)]
    return [
        sp.Eq(L * di[0] + H * di[1] + H * di[2] - psi_f * w1 * sp.sin(th1) + R * i_a, f["u_a"]),
        sp.Eq(L * di[1] + H * di[0] + H * di[2] - psi_f * w1 * sp.sin(th1 - tp) + R * i_b, f["u_b"]),
        sp.Eq(L * di[2] + H * di[0] + H * di[1] - psi_f * w1 * sp.sin(th1 + tp) + R * i_c, f["u_c"]),
        sp.Eq(J1 * th1.diff(t, 2) + C * (w1 - w2) + K * (th1 - th2),
              -i_a * psi_f * sp.sin(th1) - i_b * psi_f * sp.sin(th1 - tp) - i_c * psi_f * sp.sin(th1 + tp)),
        sp.Eq(J2 * th2.diff(t, 2) - C * (w1 - w2) - K * (th1 - th2),
              T_L + kappa + gamma * w2 + chi * w2**2),
    ]


def printed_state_rhs(system: str) -> sp.Matrix:
    """Return the right-hand side of eq (17) (``original``) or eq (27) (``controlled``).

    Parameters
    ----------
    system : {"original", "controlled"}

    Returns
    -------
    sympy.Matrix
        In the states of :data:`cutterdyn.names.STATE_NAMES` for that system.
    """
    R, L, H, psi_f, K, C, J1, J2 = (param(n) for n in ("R", "L", "H", "psi_f", "K", "C", "J1", "J2"))
    kappa, gamma, chi, T_L, u_d, u_q, Kc, Kn = (
        param(n) for n in ("kappa", "gamma", "chi", "T_L", "u_d", "u_q", "Kc", "Kn"))
    I_d, I_q, alpha, w1, w2 = (state(n) for n in STATE_NAMES["original"])
    Ls = L - H
    mech = [
        w1 - w2,
        (-C * (w1 - w2) - K * alpha - SQRT6_2 * psi_f * I_q) / J1,
        (C * (w1 - w2) + K * alpha + kappa + gamma * w2 + chi * w2**2 + T_L) / J2,
    ]
    if system == "original":
        return sp.Matrix([
            -R / Ls * I_d + u_d / Ls + w1 * I_q,
            -R / Ls * I_q + u_q / Ls - SQRT6_2 * psi_f / Ls * w1 - w1 * I_d,
            *mech,
        ])
    if system == "controlled":
        return sp.Matrix([
            -R / Ls * I_q + (Kc * w1 + Kn * w1**3) / Ls - SQRT6_2 * psi_f / Ls * w1,
            *mech,
        ])
    raise ValueError(f"system must be 'original' or 'controlled', got {system!r}")


def printed_jacobian(system: str) -> sp.Matrix:
    """Return the printed Jacobian, eq (18) (``original``) or eq (28) (``controlled``)."""
    k = abbreviations()
    K, C, J1, J2, gamma = (param(n) for n in ("K", "C", "J1", "J2", "gamma"))
    k1, k2, k3, kc = k["k1"], k["k2"], k["k3"], k["kc"]
    if system == "original":
        return sp.Matrix([
            [k1, 0, 0, 0, 0],
            [0, k1, 0, k2, 0],
            [0, 0, 0, 1, -1],
            [0, k3, -K / J1, -C / J1, C / J1],
            [0, 0, K / J2, C / J2, (gamma - C) / J2],
        ])
    if system == "controlled":
        return sp.Matrix([
            [k1, 0, kc + k2, 0],
            [0, 0, 1, -1],
            [k3, -K / J1, -C / J1, C / J1],
            [0, K / J2, C / J2, (gamma - C) / J2],
        ])
    raise ValueError(f"system must be 'original' or 'controlled', got {system!r}")


def printed_charpoly_coefficients(system: str) -> list[sp.Expr]:
    """Return p1..p5 of eq (20) (``original``) or p1'..p4' of eq (30) (``controlled``).

    The characteristic polynomial is ``λ^n + p1 λ^(n-1) + ... + pn``.
    """
    k = abbreviations()
    K, C, J1, J2, g = (param(n) for n in ("K", "C", "J1", "J2", "gamma"))
    k1, k2, k3, kc = k["k1"], k["k2"], k["k3"], k["kc"]
    if system == "original":
        return [
            C / J1 + (C - g) / J2 - 2 * k1,
            (K + J2 * k1**2 + 2 * g * k1 - 2 * C * k1 - J2 * k2 * k3) / J2
            + (K - 2 * k1 * C) / J1 - g * C / (J1 * J2),
            (C * k1**2 - 2 * K * k1) / J1
            + (C * k1**2 + J2 * k1 * k2 * k3 - g * k1**2 - 2 * K * k1 - (C - g) * k2 * k3) / J2
            + (2 * k1 * g * C - g * K) / (J1 * J2),
            K * k1**2 / J1 + (K * k1**2 + (C - g) * k1 * k2 * k3 - K * k2 * k3) / J2
            + (2 * K * k1 * g - k1**2 * g * C) / (J1 * J2),
            K * k1 * k2 * k3 / J2 - g * K * k1**2 / (J1 * J2),
        ]
    if system == "controlled":
        return [
            C / J1 + (C - g) / J2 - k1,
            (K - C * k1) / J1 + (K - C * k1 + k1 * g) / J2 - C * g / (J1 * J2)
            - (k2 * k3 + k3 * kc),
            -K * k1 / J1 + (k2 * k3 * g + kc * k3 * g - K * k1 - C * k2 * k3 - C * k3 * kc) / J2
            + (C * k1 * g - K * g) / (J1 * J2),
            (-K * k2 * k3 - K * k3 * kc) / J2 + K * k1 * g / (J1 * J2),
        ]
    raise ValueError(f"system must be 'original' or 'controlled', got {system!r}")
