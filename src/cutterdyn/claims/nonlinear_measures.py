"""The measures of the nonlinear claims: Ψ and the criticality of eq (24), the nonlinear terms
h(Y) of eq (35), and the normal form of eq (59) with its Kn threshold (61) and amplitudes (63).

Each is a function of a :class:`cutterdyn.nonlinear.analysis.NonlinearAnalysis`, the claim and
the model variant.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..model.symbols import param
from ..nonlinear.analysis import NonlinearAnalysis
from .claims import Claim
from .measures import measure

__all__ = ["psi", "criticality", "nf_h_cubic", "nf_h_friction", "nf_omega", "nf_coefficient", "nf_kn_threshold",
           "nf_amplitude_trend"]

_Kn, _chi = param("Kn"), param("chi")


def _coefficients(na: NonlinearAnalysis, claim: Claim, variant: str) -> tuple[dict | None, dict | None]:
    """l1 and Ψ at the boundary Hopf point of the claim's system, or the absence to report."""
    at = claim.at
    system = at.get("system", "controlled")
    row = na.boundary(variant, system, at.get("Kc"))
    if row is None:
        return None, {"absent": True, "note": f"no boundary Hopf point in the stability table ({system}"
                                              + (f", Kc = {at['Kc']:g})" if system == "controlled" else ")")}
    return na.coefficients(variant, row, float(at.get("Kn", 0.0))), None


@measure("psi", "nonlinear", eq="(24)")
def psi(na: NonlinearAnalysis, claim: Claim, variant: str) -> dict:
    """The paper's Ψ of eq (24) at the boundary Hopf point (Ψ = -2 ω0 l1)."""
    c, absent = _coefficients(na, claim, variant)
    if c is None:
        return absent
    return {"value": c["psi"], "note": f"at R0 = {c['R0']:.6g}: l1 = {c['l1']:.6g}, Psi = {c['psi']:.6g} "
                                       "(Psi = -2 omega0 l1)"}


@measure("criticality", "nonlinear", eq="(24), (61)")
def criticality(na: NonlinearAnalysis, claim: Claim, variant: str) -> dict:
    """Whether the Hopf bifurcation is supercritical or subcritical, from the sign of l1."""
    c, absent = _coefficients(na, claim, variant)
    if c is None:
        return absent
    return {"value": c["criticality"], "note": f"at R0 = {c['R0']:.6g}: l1 = {c['l1']:.6g}, Psi = {c['psi']:.6g} "
                                               "(Psi = -2 omega0 l1)"}


def _normal_form(na: NonlinearAnalysis, claim: Claim, variant: str):
    """(normal form, its Hopf row) at the claim's Kc, or (None, the absence to report)."""
    res = na.normal_form(variant, float(claim.at.get("Kc", na.settings.nf_Kc)))
    if res is None:
        return None, {"absent": True, "note": f"no boundary Hopf point of the controlled system at "
                                              f"Kc = {claim.at.get('Kc')}"}
    return res, None


def _h_entry(na: NonlinearAnalysis, claim: Claim, variant: str, state: str, scale: float, note: str) -> dict:
    res, absent = _normal_form(na, claim, variant)
    if res is None:
        return absent
    names = na.models[(variant, "controlled")].state_names
    v = np.linalg.inv(res[0].T)[claim.at["row"] - 1, names.index(state)] / scale
    return {"value": float(v), "note": note + " (the scale and sign of T are conventions)"}


@measure("nf_h_cubic", "nonlinear", eq="(35)")
def nf_h_cubic(na: NonlinearAnalysis, claim: Claim, variant: str) -> dict:
    """The coefficient of the cubic feedback term k_n x4³ in row i of h(Y), eq (35)."""
    # k_n (x4)^3 enters dx2/dt as (Kn/(L-H)) x4^3: its h-coefficient is T^-1[i, I_q].
    return _h_entry(na, claim, variant, "I_q", 1.0,
                    "(T^-1)[i, I_q], the coefficient of k_n x4^3 with k_n = Kn/(L-H)")


@measure("nf_h_friction", "nonlinear", eq="(35)")
def nf_h_friction(na: NonlinearAnalysis, claim: Claim, variant: str) -> dict:
    """The coefficient of the friction term (κ + T_L + χ x5²) in row i of h(Y), eq (35)."""
    return _h_entry(na, claim, variant, "omega2", na.params["J2"],
                    "(T^-1)[i, omega2]/J2, the coefficient of (kappa + T_L + chi x5^2)")


@measure("nf_omega", "nonlinear", eq="(59)")
def nf_omega(na: NonlinearAnalysis, claim: Claim, variant: str) -> dict:
    """ω0 of the normal form's phase equation at R0*."""
    res, absent = _normal_form(na, claim, variant)
    if res is None:
        return absent
    nf, row = res
    return {"value": nf.omega0, "note": f"at R0* = {float(row['R0']):.6g}"}


@measure("nf_coefficient", "nonlinear", eq="(59)")
def nf_coefficient(na: NonlinearAnalysis, claim: Claim, variant: str) -> dict:
    """The Kn-slope or the constant of the cubic coefficient a or b of eq (59), at the scenario's χ."""
    res, absent = _normal_form(na, claim, variant)
    if res is None:
        return absent
    nf, _ = res
    at, chi = claim.at, na.params["chi"]
    expr = nf.a if at["coefficient"] == "a" else nf.b
    v = float(expr.diff(_Kn)) if at["term"] == "Kn" else float(expr.subs({_Kn: 0, _chi: chi}))
    return {"value": v, "note": f"{at['coefficient']} = {sp.sstr(expr)} at chi = {chi:g} "
                                "(paper's coordinates, LAPACK-normalized T)"}


@measure("nf_kn_threshold", "nonlinear", eq="(61), (62)")
def nf_kn_threshold(na: NonlinearAnalysis, claim: Claim, variant: str) -> dict:
    """The Kn at which a changes sign: the bifurcation is supercritical beyond it."""
    res, absent = _normal_form(na, claim, variant)
    if res is None:
        return absent
    nf, _ = res
    chi = na.params["chi"]
    aKn = float(nf.a.diff(_Kn))
    a0 = float(nf.a.subs({_Kn: 0, _chi: chi}))
    if aKn == 0:
        return {"absent": True, "note": "a does not depend on Kn"}
    side = "above" if aKn < 0 else "below"
    return {"value": -a0 / aKn, "note": f"supercritical for Kn {side} it (a = {sp.sstr(nf.a)}, chi = {chi:g})"}


@measure("nf_amplitude_trend", "nonlinear", eq="(63)")
def nf_amplitude_trend(na: NonlinearAnalysis, claim: Claim, variant: str) -> dict:
    """Whether the ω1 amplitude of eq (63) falls as Kn grows, at the claim's R."""
    res, absent = _normal_form(na, claim, variant)
    if res is None:
        return absent
    nf, row = res
    at, chi = claim.at, na.params["chi"]
    e = float(at["R"]) - float(row["R0"])
    iw1 = na.models[(variant, "controlled")].state_names.index("omega1")
    amps = [nf.amplitude(e, k, chi) * nf.state_amplitude(iw1) for k in at["Kn_values"]]
    if not all(np.isfinite(amps)):
        return {"absent": True, "note": f"no limit cycle predicted at R = {at['R']:g} for every Kn "
                                        f"(amplitudes {amps})"}
    dec = bool(np.all(np.diff(amps) < 0))
    return {"value": dec, "note": "predicted omega1 amplitudes " + ", ".join(f"{a:.4g}" for a in amps)
                                  + " for Kn = " + ", ".join(f"{k:g}" for k in at["Kn_values"])}
