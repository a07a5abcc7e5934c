"""The nonlinear analysis of one scenario: l1 and Ψ of eq (24) at every Hopf point of the
stability table (``lyapunov.csv``), with l1 as an exact polynomial in Kn and χ and the values
where the criticality flips, and the normal form of eqs (33)–(63) at the controlled system's
boundary Hopf point (``normal_form.json``, ``normal_form_steps.json``)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np
import sympy as sp

from ..linear.analysis import boundary_row
from ..linear.equilibria import EquilibriumError, nearest_equilibrium
from ..linear.numeric import linear_model
from ..model.state_model import StateModel
from ..model.symbols import param
from ..parameters import parameter_vector
from .lyapunov import criticality, hopf_coefficients, lyapunov_polynomial, multilinear_forms
from .normal_form import NormalForm, derive_normal_form
from .steps import rounded, step_entry

__all__ = ["NonlinearSettings", "NonlinearAnalysis", "LYAPUNOV_COLUMNS", "critical_values"]

LYAPUNOV_COLUMNS = ("variant", "system", "Kc", "Kn", "chi", "R0", "omega0", "l1", "psi", "criticality",
                    "c1_re", "c1_im", "boundary", "l1_expression", "Kn_critical", "chi_critical")

_Kn, _chi = param("Kn"), param("chi")


@dataclass(frozen=True)
class NonlinearSettings:
    """The config's ``nonlinear`` section."""

    Kn: tuple[float, ...] = (0.0, 0.5, 10.0)
    nf_Kc: float = 1.5
    nf_Kn: float = 0.5
    eta: tuple[float, ...] = (-0.001, -0.002, -0.005)

    @classmethod
    def from_config(cls, section: Mapping | None) -> "NonlinearSettings":
        s = dict(section or {})
        nf = dict(s.get("normal_form", {}))
        return cls(Kn=tuple(float(k) for k in s.get("Kn", cls.Kn)), nf_Kc=float(nf.get("Kc", cls.nf_Kc)),
                   nf_Kn=float(nf.get("Kn", cls.nf_Kn)), eta=tuple(float(e) for e in nf.get("eta", cls.eta)))


def critical_values(l1_expr: sp.Expr, Kn: float, chi: float) -> tuple[float | None, list[float]]:
    """Where the criticality flips: Kn at the given chi, and the real chi at the given Kn.

    Verifies the structure: raises if l1 is not affine in Kn and polynomial in chi.
    """
    poly = sp.Poly(l1_expr, _Kn, _chi)
    if poly.degree(_Kn) > 1:
        raise ValueError(f"l1 is not affine in Kn: {l1_expr}")
    slope = float(poly.as_expr().diff(_Kn).subs(_chi, chi)) if poly.degree(_Kn) == 1 else 0.0
    const = float(l1_expr.subs({_Kn: 0, _chi: chi}))
    kn = -const / slope if slope != 0 else None
    in_chi = sp.Poly(sp.expand(l1_expr.subs(_Kn, Kn)), _chi)
    roots = [] if in_chi.degree() < 1 else [float(sp.re(z)) for z in in_chi.nroots() if abs(sp.im(z)) < 1e-12]
    return kn, sorted(roots)


class NonlinearAnalysis:
    """Nonlinear coefficients of one scenario.

    Parameters
    ----------
    models : mapping
        ``{(variant, system): StateModel}``.
    params : mapping
        The scenario's parameters.
    hopf_rows : sequence of dict
        The stability stage's ``hopf_points.csv`` rows.
    settings : NonlinearSettings
    """

    def __init__(self, models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                 hopf_rows: Sequence[Mapping], settings: NonlinearSettings):
        self.models = models
        self.params = dict(params)
        self.rows = [dict(r) for r in hopf_rows]
        self.settings = settings
        self._nf: dict = {}
        self._l1_polys: dict = {}

    def _p(self, system: str, R: float, Kc: float, Kn: float) -> dict:
        p = dict(self.params, R=R)
        if system == "controlled":
            p.update(Kc=Kc, Kn=Kn)
        return p

    def _equilibrium(self, key, p: dict) -> np.ndarray:
        x = nearest_equilibrium(linear_model(self.models[key]), parameter_vector(p))
        if x is None:
            raise EquilibriumError(f"no equilibrium at R = {p['R']:.6g}")
        return x

    def boundary(self, variant: str, system: str, Kc: float | None) -> Mapping | None:
        """The stability stage's boundary Hopf row for (variant, system, Kc)."""
        return boundary_row(self.rows, variant, system, Kc)

    def coefficients(self, variant: str, row: Mapping, Kn: float) -> dict:
        """l1, Psi, c1 and the l1 polynomial at one Hopf row."""
        system = row["system"]
        key = (variant, system)
        p = self._p(system, float(row["R0"]), float(row["Kc"]), Kn)
        x0 = self._equilibrium(key, p)
        hc = hopf_coefficients(multilinear_forms(self.models[key]), x0, parameter_vector(p), float(row["omega0"]))
        out = {"variant": variant, "system": system, "Kc": float(row["Kc"]), "Kn": Kn if system == "controlled" else 0.0,
               "chi": self.params["chi"], "R0": float(row["R0"]), "omega0": hc.omega0, "l1": hc.l1,
               "psi": hc.psi, "criticality": criticality(hc.l1, abs(hc.c1)), "c1_re": hc.c1.real,
               "c1_im": hc.c1.imag, "boundary": str(row["boundary"]).lower() == "true"}
        try:
            expr = self._lyapunov_polynomial(key, x0, p, hc.omega0)
            kn, chis = critical_values(expr, Kn, self.params["chi"])
            out.update(l1_expression=sp.sstr(sp.Float(1) * expr, full_prec=False),
                       Kn_critical=kn if system == "controlled" else None,
                       chi_critical=" ".join(f"{c:.6g}" for c in chis) or "none")
        except ValueError as exc:
            out.update(l1_expression=f"not polynomial: {exc}", Kn_critical=None, chi_critical="")
        return out

    def _lyapunov_polynomial(self, key: tuple[str, str], x0: np.ndarray, p: Mapping[str, float],
                             omega0: float) -> sp.Expr:
        """:func:`lyapunov_polynomial`, once per distinct input: the rows of one Hopf point at
        each configured Kn differ only in Kn, which the polynomial keeps as a symbol."""
        keep = ("Kn", "chi")
        k = (key, x0.tobytes(), omega0, tuple(sorted((n, v) for n, v in p.items() if n not in keep)))
        if k not in self._l1_polys:
            try:
                self._l1_polys[k] = lyapunov_polynomial(self.models[key], x0, p, omega0, keep)
            except ValueError as exc:
                self._l1_polys[k] = exc
        if isinstance(self._l1_polys[k], ValueError):
            raise self._l1_polys[k]
        return self._l1_polys[k]

    def lyapunov_rows(self, variants: Sequence[str]) -> list[dict]:
        """One row per Hopf point of the stability table and Kn."""
        rows = []
        for r in self.rows:
            if r["kind"] != "hopf" or r["variant"] not in variants:
                continue
            for Kn in (self.settings.Kn if r["system"] == "controlled" else (0.0,)):
                rows.append(self.coefficients(r["variant"], r, Kn))
        return rows

    def normal_form(self, variant: str, Kc: float) -> tuple[NormalForm, Mapping] | None:
        """The normal form at the controlled system's boundary Hopf point (cached)."""
        k = (variant, float(Kc))
        if k not in self._nf:
            row = self.boundary(variant, "controlled", Kc)
            if row is None:
                self._nf[k] = None
            else:
                key = (variant, "controlled")
                p = self._p("controlled", float(row["R0"]), Kc, 0.0)
                x0 = self._equilibrium(key, p)
                dA = linear_model(self.models[key]).jacobian_derivative(x0, parameter_vector(p))
                self._nf[k] = (derive_normal_form(self.models[key], x0, p, dA, float(row["omega0"])), row)
        return self._nf[k]

    def normal_form_summary(self, variant: str) -> dict | None:
        """JSON-ready normal form at the configured Kc, Kn, chi."""
        s = self.settings
        res = self.normal_form(variant, s.nf_Kc)
        if res is None:
            return None
        nf, row = res
        chi = self.params["chi"]
        at = {_Kn: s.nf_Kn, _chi: chi}
        a_val, b_val = float(nf.a.subs(at)), float(nf.b.subs(at))
        a0 = float(nf.a.subs({_Kn: 0, _chi: chi}))
        aKn = float(nf.a.diff(_Kn))
        kn_thr = -a0 / aKn if aKn != 0 else None
        iw1 = self.models[(variant, "controlled")].state_names.index("omega1")
        q_w1 = nf.state_amplitude(iw1)
        amps = []
        for e in s.eta:
            rr = nf.amplitude(e, s.nf_Kn, chi)
            amps.append({"eta": e, "R": float(row["R0"]) + e, "r": rr, "amplitude_omega1": rr * q_w1})
        return {
            "variant": variant, "Kc": s.nf_Kc, "R0": float(row["R0"]), "omega0": nf.omega0,
            "delta_r": nf.delta_r, "delta_theta": nf.delta_theta,
            "a": {"expression": sp.sstr(nf.a), "value": a_val, "Kn": s.nf_Kn, "chi": chi},
            "b": {"expression": sp.sstr(nf.b), "value": b_val, "Kn": s.nf_Kn, "chi": chi},
            "b_over_a": b_val / a_val if a_val else None,
            "kn_threshold": kn_thr,
            "supercritical_when": (None if kn_thr is None else
                                   f"Kn > {kn_thr:.6g}" if aKn < 0 else f"Kn < {kn_thr:.6g}"),
            "amplitude_prediction": amps,
            "omega1_per_unit_r": q_w1,
            "T": nf.T.tolist(), "eigenvalues": [[e.real, e.imag] for e in nf.eigenvalues],
            "block_deviation": nf.block_deviation,
        }

    def normal_form_document(self, variants: Sequence[str]) -> dict:
        """``normal_form.json``: :meth:`normal_form_summary` of each variant, or why there is none."""
        out = {}
        for v in variants:
            s = self.normal_form_summary(v)
            out[v] = s if s is not None else {"absent": True, "note": "no boundary Hopf point of the controlled "
                                                                      "system at the configured Kc"}
        return out

    def steps(self, variant: str) -> list[dict]:
        """Each order's equations of the multiple-scales derivation, as LaTeX.

        A step whose components are long polynomials also carries ``abridged``: the same step
        with each component cut after its first line, and how many of its terms that shows.
        The report sets the abridged form (a page of 6-digit cubic coefficients cannot be
        audited by eye, and costs the PDF seconds); ``latex`` keeps every term.
        """
        res = self.normal_form(variant, self.settings.nf_Kc)
        if res is None:
            return []
        return [step_entry(k, rounded(e, 6)) for k, e in res[0].steps]
