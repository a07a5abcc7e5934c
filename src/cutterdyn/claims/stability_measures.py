"""The measures of the stability claims, eqs (18)–(33): the Hopf point and its conditions, the
controller's shift of it, the equilibrium, the eigenvalues and the transformation matrix T.

Each is a function of a :class:`cutterdyn.linear.analysis.StabilityAnalysis` (which caches
everything, so the claims and a calibration's evaluations share one computation), the claim and
the model variant; a claim's ``at`` says where (system, Kc, R, which eigenvalue).
"""

from __future__ import annotations

import numpy as np

from ..linear.analysis import StabilityAnalysis
from ..linear.crossings import Crossing
from .claims import Claim
from .measures import measure

__all__ = ["hopf_point", "hopf_condition", "hopf_pair_invertible", "transversality", "hopf_point_below_original",
           "hopf_point_decreasing", "equilibrium_unchanged", "eigenvalue", "transformation_entry"]


def _where(claim: Claim) -> tuple[str, float | None]:
    return claim.at.get("system", "controlled"), claim.at.get("Kc")


def _boundary(sa: StabilityAnalysis, claim: Claim, variant: str) -> tuple[Crossing | None, dict | None]:
    """The boundary Hopf point of the claim's system and Kc, or the absence to report."""
    system, Kc = _where(claim)
    c = sa.boundary(variant, system, Kc)
    return c, (None if c is not None else {"absent": True, "note": sa.absence(variant, system, Kc)})


@measure("hopf_point", "stability", eq="(22), (32)")
def hopf_point(sa: StabilityAnalysis, claim: Claim, variant: str) -> dict:
    """R0 of the Hopf point bounding the stable region from below."""
    c, absent = _boundary(sa, claim, variant)
    if c is None:
        return absent
    return {"value": c.value, "note": f"omega0 = {c.omega0:.6g} rad/s, dRe/dR = {c.dRe:.6g}"}


@measure("hopf_condition", "stability", eq="(22), (32)")
def hopf_condition(sa: StabilityAnalysis, claim: Claim, variant: str) -> dict:
    """One of the Hurwitz conditions of the Hopf point (p_i > 0, Δ_i > 0, Δ_{n-1} = 0, transversality)."""
    c, absent = _boundary(sa, claim, variant)
    if c is None:
        return absent
    at = claim.at
    cond = c.conditions
    note = (f"at R0 = {c.value:.6g}: p = [{', '.join(f'{v:.4g}' for v in c.p)}], "
            f"Delta = [{', '.join(f'{v:.4g}' for v in c.delta)}], dDelta/dR = {c.dDelta:.4g}")
    if at["condition"] == "delta_zero":
        n = len(c.p)
        # Which determinant vanishes is the paper's question for the 4-state system.
        scale = max(1.0, max(abs(d) for d in c.delta[: n - 2] or (1.0,)))
        note += (f". For the {n}-state system a pair +-i omega0 makes Delta_{n - 1} vanish (Orlando: "
                 f"Delta_{n - 1} is the product of the sums of eigenvalue pairs); Delta_{n} = p_{n} "
                 f"Delta_{n - 1} then vanishes with it: computed Delta_{n - 1} = {c.delta[n - 2]:.4g} "
                 f"({abs(c.delta[n - 2]) / scale:.1e} of the largest lower determinant), "
                 f"Delta_{n} = {c.delta[n - 1]:.4g}")
    return {"value": cond[at["condition"]], "note": note}


@measure("hopf_pair_invertible", "stability", eq="(24)")
def hopf_pair_invertible(sa: StabilityAnalysis, claim: Claim, variant: str) -> dict:
    """Whether A(0) is invertible at the Hopf point (p_n != 0) with a pair ±i ω0, ω0 > 0, as eq (24) needs."""
    c, absent = _boundary(sa, claim, variant)
    if c is None:
        return absent
    scale = max(1.0, max(abs(v) for v in c.p))
    ok = abs(c.p[-1]) > 1e-10 * scale and c.omega0 > 0
    return {"value": ok, "note": f"at R0 = {c.value:.6g}: det A = p_n = {c.p[-1]:.6g}, omega0 = {c.omega0:.6g}"}


@measure("transversality", "stability", eq="(60)")
def transversality(sa: StabilityAnalysis, claim: Claim, variant: str) -> dict:
    """d Re λ/dR or d Im λ/dR of the critical eigenvalue at the boundary Hopf point."""
    c, absent = _boundary(sa, claim, variant)
    if c is None:
        return absent
    part = c.dRe if claim.at["part"] == "re" else c.dIm
    return {"value": part, "note": f"at the model's R0* = {c.value:.6g}"}


def _shifted(sa: StabilityAnalysis, claim: Claim, variant: str) -> tuple[list[float] | None, dict | None, str]:
    """R0* at each of the claim's Kc values, or the first absence; and their listing."""
    system, _ = _where(claim)
    R0s = []
    for k in claim.at["Kc_values"]:
        c = sa.boundary(variant, system, k)
        if c is None:
            return None, {"absent": True, "note": sa.absence(variant, system, k)}, ""
        R0s.append(c.value)
    listed = "R0* = " + ", ".join(f"{r:.6g}" for r in R0s) + " for Kc = " + ", ".join(
        f"{k:g}" for k in claim.at["Kc_values"])
    return R0s, None, listed


@measure("hopf_point_below_original", "stability", eq="(32)")
def hopf_point_below_original(sa: StabilityAnalysis, claim: Claim, variant: str) -> dict:
    """Whether the controller moves the Hopf point below the original system's at each Kc."""
    orig = sa.boundary(variant, "original", None)
    if orig is None:
        return {"absent": True, "note": sa.absence(variant, "original", None)}
    R0s, absent, listed = _shifted(sa, claim, variant)
    if R0s is None:
        return absent
    return {"value": bool(all(r < orig.value for r in R0s)), "note": f"R0 = {orig.value:.6g} (original); {listed}"}


@measure("hopf_point_decreasing", "stability", eq="(32)")
def hopf_point_decreasing(sa: StabilityAnalysis, claim: Claim, variant: str) -> dict:
    """Whether R0* falls as Kc grows over the claim's Kc values."""
    R0s, absent, listed = _shifted(sa, claim, variant)
    if R0s is None:
        return absent
    return {"value": bool(np.all(np.diff(R0s) < 0)), "note": listed}


@measure("equilibrium_unchanged", "stability", eq="(27)")
def equilibrium_unchanged(sa: StabilityAnalysis, claim: Claim, variant: str) -> dict:
    """Whether the controlled system's equilibrium is the original one's with I_d = 0."""
    _, Kc = _where(claim)
    orig = sa.equilibria(variant, "original")
    ctrl = sa.equilibria(variant, "controlled", Kc)
    if not orig or not ctrl:
        return {"absent": True, "note": "no equilibrium found in the searched region"}
    a = np.asarray(orig[0])
    # I_d = 0 under vector control; a controller law's own states have no counterpart.
    b = np.concatenate([[0.0], ctrl[0][:a.size - 1]])
    same = bool(np.allclose(a, b, rtol=1e-9, atol=1e-9))
    return {"value": same, "note": f"original {np.round(a, 9).tolist()}, controlled (I_d = 0) "
                                   f"{np.round(b, 9).tolist()}; {len(orig)} and {len(ctrl)} equilibria found"}


@measure("eigenvalue", "stability", eq="(33)")
def eigenvalue(sa: StabilityAnalysis, claim: Claim, variant: str) -> dict:
    """Re or Im of the critical pair, or the real part of another eigenvalue, at the claim's R."""
    system, Kc = _where(claim)
    at = claim.at
    eig = sa.eigenvalues(variant, system, Kc, at["R"])
    if eig is None:
        return {"absent": True, "note": f"no equilibrium at R = {at['R']:g}"}
    pair, others = sa.split(variant, system, Kc, at["R"])
    text = "eigenvalues " + ", ".join(f"{e.real:.6g}{e.imag:+.6g}j" for e in eig)
    w = at["which"]
    if w == "pair_re":
        return {"value": float(pair.real), "note": text}
    if w == "pair_im":
        return {"value": float(pair.imag), "note": text}
    k = int(w.split("_")[1]) - 1
    if k >= len(others):
        return {"absent": True, "note": text}
    return {"value": float(others[k].real), "note": text}


@measure("transformation_entry", "stability", eq="(33), (35)")
def transformation_entry(sa: StabilityAnalysis, claim: Claim, variant: str) -> dict:
    """One entry of the transformation matrix T = [u v U1 U2] of eq (33) at the claim's R."""
    from ..nonlinear.normal_form import NormalFormError, transformation_matrix

    system, Kc = _where(claim)
    at = claim.at
    x = sa.equilibrium(variant, system, Kc, at["R"])
    eig = sa.eigenvalues(variant, system, Kc, at["R"])
    if x is None or eig is None:
        return {"absent": True, "note": f"no equilibrium at R = {at['R']:g}"}
    pair, _ = sa.split(variant, system, Kc, at["R"])
    if pair.imag <= 0:
        return {"absent": True, "note": f"no complex pair at R = {at['R']:g}: no T of eq (33)"}

    def compute():
        # One T serves every entry claimed at the same point (a calibration measures them all
        # at every step of its fit).
        try:
            return transformation_matrix(sa.jacobian(variant, system, Kc, at["R"]), pair.imag)[0]
        except NormalFormError as exc:
            return str(exc)

    T = sa.memo(sa.key("T", variant, system, Kc, at["R"]), compute)
    if isinstance(T, str):
        return {"absent": True, "note": T}
    names = sa.lms[(variant, system)].model.state_names
    return {"value": float(T[names.index(at["state"]), at["column"] - 1]),
            "note": f"T = [u v U1 U2] at R = {at['R']:g}: unit-norm columns, largest component real and "
                    "positive (the scale and sign of T are conventions)"}
