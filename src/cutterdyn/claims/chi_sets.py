"""Where in χ each χ-dependent claim holds, and whether any χ makes the paper self-consistent.

The quadratic friction coefficient χ is never stated. l1 is an exact polynomial in χ
(and affine in Kn), and so are the normal form's coefficients a and b of eq (59); a claim
on any of them (a criticality, Ψ, a coefficient, the Kn threshold of eq (61), a ratio of
coefficients, the trend of the amplitude of eq (63)) therefore holds on a set of χ whose
endpoints are roots of polynomials: between two consecutive roots its verdict cannot
change, and it is read at the midpoint, with the same judgement as the claims table.
A figure claim holds where its simulated outcome does: its set comes from the χ sweep's
grid, each change of verdict refined by bisection.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import numpy as np
import sympy as sp

from .claims import Claim, judge_claim

__all__ = [
    "CHI_CLAIM_COLUMNS",
    "ChiSet",
    "real_roots_in",
    "holding_set",
    "exact_chi_sets",
    "refine_changes",
    "consistency",
]

CHI_CLAIM_COLUMNS = ("claim", "holds_on", "endpoints", "method")

_chi, _Kn = sp.Symbol("chi", real=True), sp.Symbol("Kn", real=True)


@dataclass
class ChiSet:
    """The χ where one claim holds: closed intervals within the swept domain."""

    claim: str
    holds_on: list[tuple[float, float]]
    endpoints: list[float]
    method: str
    note: str = ""

    def row(self) -> dict:
        """The row of ``chi_claims_<variant>.csv`` (full precision, ``;`` between intervals)."""
        return {"claim": self.claim,
                "holds_on": ";".join(f"[{a!r}, {b!r}]" for a, b in self.holds_on) or "nowhere",
                "endpoints": ";".join(repr(e) for e in self.endpoints), "method": self.method}

    def contains(self, chi: float) -> bool:
        """Whether the claim holds at χ (on an interval's closure)."""
        return any(a <= chi <= b for a, b in self.holds_on)


def _sym(expr) -> sp.Expr:
    """An expression of a result file (sympy's str form) in the real symbols chi and Kn."""
    return sp.sympify(expr).xreplace({sp.Symbol("chi"): _chi, sp.Symbol("Kn"): _Kn})


def real_roots_in(expr: sp.Expr, domain: tuple[float, float]) -> list[float]:
    """The real roots of a polynomial in χ inside the open domain, to full double precision."""
    poly = sp.Poly(sp.expand(expr), _chi)
    if poly.degree() < 1:
        return []
    roots = []
    for z in poly.nroots(n=30, maxsteps=200):
        z = complex(z)
        if abs(z.imag) <= 1e-12 * max(1.0, abs(z)) and domain[0] < z.real < domain[1]:
            roots.append(float(z.real))
    return sorted(set(roots))


def holding_set(truth: Callable[[float], bool], polys: Sequence[sp.Expr], domain: tuple[float, float]
                ) -> tuple[list[tuple[float, float]], list[float]]:
    """Closed intervals of the domain where ``truth`` holds, given polynomials in χ whose roots
    are the only places it can change: (intervals, their endpoints inside the domain)."""
    lo, hi = domain
    cuts = sorted({lo, hi, *[r for p in polys for r in real_roots_in(p, domain)]})
    cells = [(a, b) for a, b in zip(cuts[:-1], cuts[1:]) if b > a]
    out: list[list[float]] = []
    for a, b in cells:
        if truth(0.5 * (a + b)):
            if out and out[-1][1] == a:
                out[-1][1] = b
            else:
                out.append([a, b])
    intervals = [(float(a), float(b)) for a, b in out]
    return intervals, sorted({e for iv in intervals for e in iv if lo < e < hi})


def _number_truth(claim: Claim, f: Callable[[float], float | None]) -> Callable[[float], bool]:
    return lambda x: (v := f(x)) is not None and judge_claim(claim, {"value": v, "note": ""})[1] == "reproduced"


def _rational(claim: Claim, N: sp.Expr, D: sp.Expr, domain, method: str, note: str) -> ChiSet:
    """A number claim on N(χ)/D(χ): it can change where N - (v ± tol) D or D vanishes."""
    v, tol = float(claim.paper_value), claim.abs_tolerance()
    fN, fD = sp.lambdify(_chi, N), sp.lambdify(_chi, D)

    def f(x):
        d = float(fD(x))
        return None if d == 0 else float(fN(x)) / d

    truth = _number_truth(claim, f)
    iv, ends = holding_set(truth, [N - (v - tol) * D, N - (v + tol) * D, D], domain)
    return ChiSet(claim.id, iv, ends, method, note)


def _criticality(claim: Claim, l1: sp.Expr, domain, note: str) -> ChiSet:
    fl = sp.lambdify(_chi, l1)
    accepted = claim.accept or (claim.paper_value,)
    truth = lambda x: ("supercritical" if float(fl(x)) < 0 else "subcritical") in accepted  # noqa: E731
    iv, ends = holding_set(truth, [l1], domain)
    return ChiSet(claim.id, iv, ends, "exact: roots of l1(chi)", note)


def _boundary_l1(lyapunov: Sequence[Mapping], variant: str, system: str, Kc: float | None) -> Mapping | None:
    for r in lyapunov:
        if (r["variant"] == variant and r["system"] == system and str(r["boundary"]).lower() == "true"
                and (system == "original" or np.isclose(float(r["Kc"]), float(Kc)))):
            return r
    return None


def exact_chi_sets(claims: Sequence[Claim], variant: str, lyapunov: Sequence[Mapping], normal_form: Mapping | None,
                   domain: tuple[float, float]) -> tuple[list[ChiSet], list[dict]]:
    """The exact χ-set of every χ-dependent claim of the nonlinear stage, and the ratios of
    eq (59)'s coefficients (which no normalization of T changes).

    Returns
    -------
    sets : list of ChiSet
    skipped : list of dict
        ``{"claim", "why"}`` for each nonlinear claim not analysed (χ-independent or absent).
    """
    sets, skipped = [], []
    by_id = {c.id: c for c in claims}
    nf = normal_form or {}
    a = _sym(nf["a"]["expression"]) if nf and not nf.get("absent") else None
    b = _sym(nf["b"]["expression"]) if nf and not nf.get("absent") else None
    for c in claims:
        if c.stage != "nonlinear":
            continue
        m, at = c.measure, c.at
        if m in ("psi", "criticality"):
            system = at.get("system", "controlled")
            row = _boundary_l1(lyapunov, variant, system, at.get("Kc"))
            if row is None:
                skipped.append({"claim": c.id, "why": "no boundary Hopf point"})
                continue
            l1 = _sym(row["l1_expression"]).subs(_Kn, float(at.get("Kn", 0.0)))
            note = f"l1 = {sp.sstr(l1)} at R0 = {float(row['R0']):.6g}"
            if m == "criticality":
                sets.append(_criticality(c, l1, domain, note))
            else:
                w0 = float(row["omega0"])
                sets.append(_rational(c, -2 * w0 * l1, sp.Integer(1), domain, "exact: Psi = -2 omega0 l1(chi)", note))
            continue
        if a is None:
            skipped.append({"claim": c.id, "why": "no normal form"})
            continue
        if m == "nf_coefficient":
            expr = a if at["coefficient"] == "a" else b
            f = sp.diff(expr, _Kn) if at["term"] == "Kn" else expr.subs(_Kn, 0)
            if not f.has(_chi):
                skipped.append({"claim": c.id, "why": f"independent of chi ({sp.sstr(f)})"})
                continue
            sets.append(_rational(c, f, sp.Integer(1), domain, "exact: polynomial in chi",
                                  f"{at['coefficient']} = {sp.sstr(expr)}"))
        elif m == "nf_kn_threshold":
            sets.append(_rational(c, -a.subs(_Kn, 0), sp.diff(a, _Kn), domain, "exact: -a_0(chi)/a_Kn(chi)",
                                  f"a = {sp.sstr(a)}"))
        elif m == "nf_amplitude_trend":
            sets.append(_amplitude_trend(c, a, nf, domain))
        else:
            skipped.append({"claim": c.id, "why": "independent of chi (the linearization at the equilibrium "
                                                  "omega2 = 0 holds no chi)"})
    if a is not None:
        sets += _ratio_sets(by_id, a, b, domain)
    return sets, skipped


def _amplitude_trend(claim: Claim, a: sp.Expr, nf: Mapping, domain) -> ChiSet:
    """eq (63): r^2 = -delta_r eta / a(Kn, chi); the claim holds where both amplitudes exist and
    the larger Kn gives the smaller one. It can change only where an a(Kn_i) or a difference vanishes."""
    eta = float(claim.at["R"]) - float(nf["R0"])
    c = -float(nf["delta_r"]) * eta
    As = [a.subs(_Kn, float(k)) for k in claim.at["Kn_values"]]
    fs = [sp.lambdify(_chi, A) for A in As]

    def truth(x):
        r2 = [c / float(f(x)) if float(f(x)) != 0 else -1.0 for f in fs]
        return all(v > 0 for v in r2) and all(np.diff(r2) < 0)

    polys = As + [A2 - A1 for A1, A2 in zip(As[:-1], As[1:])]
    iv, ends = holding_set(truth, polys, domain)
    return ChiSet(claim.id, iv, ends, "exact: roots of a(Kn_i, chi) and their differences",
                  f"eta = {eta:.6g}, a = {sp.sstr(a)}")


def _ratio_sets(by_id: Mapping[str, Claim], a: sp.Expr, b: sp.Expr, domain) -> list[ChiSet]:
    """a_0/a_Kn, b_Kn/a_Kn and b_0/a_0: the interval the printed coefficients allow (each within half
    a unit of its last digit) against the model's ratio, a quotient of polynomials in χ."""
    terms = {"nf_a_0": a.subs(_Kn, 0), "nf_a_Kn": sp.diff(a, _Kn), "nf_b_0": b.subs(_Kn, 0),
             "nf_b_Kn": sp.diff(b, _Kn)}
    out = []
    for num, den in (("nf_a_0", "nf_a_Kn"), ("nf_b_Kn", "nf_a_Kn"), ("nf_b_0", "nf_a_0")):
        if num not in by_id or den not in by_id:
            continue
        cn, cd = by_id[num], by_id[den]
        n0, tn, d0, td = float(cn.paper_value), cn.abs_tolerance(), float(cd.paper_value), cd.abs_tolerance()
        if (d0 - td) * (d0 + td) <= 0:
            continue  # the printed denominator allows zero: no bounded ratio
        corners = [x / y for x in (n0 - tn, n0 + tn) for y in (d0 - td, d0 + td)]
        rmin, rmax = min(corners), max(corners)
        N, D = terms[num], terms[den]
        fN, fD = sp.lambdify(_chi, N), sp.lambdify(_chi, D)

        def truth(x, fN=fN, fD=fD, rmin=rmin, rmax=rmax):
            d = float(fD(x))
            return d != 0 and rmin <= float(fN(x)) / d <= rmax

        iv, ends = holding_set(truth, [N - rmin * D, N - rmax * D, D], domain)
        out.append(ChiSet(f"ratio {num}/{den}", iv, ends,
                          f"exact: printed {n0:g}/{d0:g} allows [{rmin:.6g}, {rmax:.6g}]",
                          f"{sp.sstr(N)} / ({sp.sstr(D)})"))
    return out


def refine_changes(evaluate: Callable[[list[float]], list[bool]], chi: np.ndarray, holds: np.ndarray,
                   steps: int) -> tuple[list[tuple[float, float]], list[float]]:
    """Intervals where a claim holds from a grid, each change of verdict between two grid points
    refined by ``steps`` bisections (all brackets at once: one ``evaluate`` call per step).

    Returns (intervals, endpoints inside the grid's range); an endpoint is the midpoint of its
    final bracket, within (grid step)/2**(steps + 1) of a change (one per grid cell).
    """
    chi = np.asarray(chi, dtype=float)
    holds = np.asarray(holds, dtype=bool)
    brackets = [[chi[k], chi[k + 1], bool(holds[k])] for k in range(len(chi) - 1) if holds[k] != holds[k + 1]]
    for _ in range(steps):
        if not brackets:
            break
        mids = [0.5 * (lo + hi) for lo, hi, _ in brackets]
        for br, m, h in zip(brackets, mids, evaluate(mids)):
            if h == br[2]:
                br[0] = m
            else:
                br[1] = m
    change = [0.5 * (lo + hi) for lo, hi, _ in brackets]
    intervals, start, j = [], (chi[0] if holds[0] else None), 0
    for k in range(len(chi) - 1):
        if holds[k] != holds[k + 1]:
            if holds[k]:
                intervals.append((float(start), float(change[j])))
            else:
                start = change[j]
            j += 1
    if holds[-1]:
        intervals.append((float(start), float(chi[-1])))
    return intervals, [float(c) for c in change]


def consistency(sets: Sequence[ChiSet], domain: tuple[float, float], at_chi: float) -> dict:
    """Where all claims hold together, and the largest subset that can, with its χ.

    The χ-sets' endpoints cut the domain into cells on which no claim changes; each cell's
    claims are read at its midpoint.
    """
    lo, hi = domain
    cuts = sorted({lo, hi, *[e for s in sets for iv in s.holds_on for e in iv]})
    cells = [(a, b) for a, b in zip(cuts[:-1], cuts[1:]) if b > a]
    table = [((a, b), [s.claim for s in sets if s.contains(0.5 * (a + b))]) for a, b in cells]
    best = max((len(ids) for _, ids in table), default=0)
    largest = [{"chi_from": a, "chi_to": b, "chi": 0.5 * (a + b), "claims": ids} for (a, b), ids in table
               if len(ids) == best]
    all_hold = [[a, b] for (a, b), ids in table if len(ids) == len(sets)]
    return {"domain": list(domain), "n_claims": len(sets), "claims": [s.claim for s in sets],
            "all_hold_on": all_hold, "self_consistent": bool(all_hold),
            "largest_subset": {"size": best, "cells": largest,
                               "left_out": sorted(set(s.claim for s in sets) - set(largest[0]["claims"]))
                               if largest else []},
            "at_scenario_chi": {"chi": at_chi, "hold": [s.claim for s in sets if s.contains(at_chi)]}}
