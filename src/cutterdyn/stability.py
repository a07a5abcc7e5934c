"""The stability stage: crossings for every system and gain, the stability boundary,
and the values of the paper's stability claims.

A claim's ``measure`` and ``at`` (from the claims data) say what to compute and where;
:meth:`StabilityAnalysis.measure` computes it. The calibration uses the same method,
so a fitted target and a judged claim are one computation.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Mapping, Sequence

import numpy as np

from .claims import Claim
from .linear import (Crossing, EquilibriumError, LinearModel, find_crossings, find_equilibria,
                     nearest_equilibrium, parameter_vector, scan_R, split_eigenvalues)

__all__ = ["StabilitySettings", "StabilityAnalysis", "HOPF_COLUMNS", "GAIN_COLUMNS", "stability_map", "boundary_row",
           "find_gain_crossings"]

HOPF_COLUMNS = ("variant", "system", "Kc", "R0", "omega0", "dRe_dR", "dIm_dR", "kind", "loses_stability",
                "boundary", "others", "p_positive", "delta_positive", "delta_zero", "transversal", "dDelta_dR")
GAIN_COLUMNS = ("variant", "gain", "R", "range_from", "range_to", "value", "kind", "omega0", "dRe_dgain",
                "dIm_dgain", "loses_stability", "direction", "eig_re", "eig_im", "eig_agrees")
_EIG_RTOL = 1e-7   # the eigenvalue route's tolerance on Re λ = 0 and Im λ = ω0, relative to max(1, |λ|)


@dataclass(frozen=True)
class StabilitySettings:
    """Numerical settings of the stability stage (from the config's ``stability``)."""

    R_range: tuple[float, float] = (0.01, 0.2)
    n_grid: int = 400
    omega_range: tuple[float, float] = (-500.0, 500.0)
    n_starts: int = 41

    @classmethod
    def from_config(cls, section: Mapping | None) -> "StabilitySettings":
        """Build from the config's ``stability`` section (missing keys: defaults)."""
        s = dict(section or {})
        kw = {}
        if "R_range" in s:
            kw["R_range"] = tuple(s["R_range"])
        if "n_grid" in s:
            kw["n_grid"] = int(s["n_grid"])
        if "equilibrium_omega_range" in s:
            kw["omega_range"] = tuple(s["equilibrium_omega_range"])
        return cls(**kw)


class StabilityAnalysis:
    """Linear analysis of one scenario for every variant, system and gain.

    Parameters
    ----------
    linear_models : mapping
        ``{(variant, system): LinearModel}``.
    params : mapping
        The scenario's parameters.
    settings : StabilitySettings
    """

    def __init__(self, linear_models: Mapping[tuple[str, str], LinearModel], params: Mapping[str, float],
                 settings: StabilitySettings):
        self.lms = linear_models
        self.params = dict(params)
        self.settings = settings
        self._cache: dict = {}

    def vector(self, **overrides: float) -> np.ndarray:
        """The scenario's parameter vector with overrides (e.g. Kc, R)."""
        return parameter_vector(self.params, **overrides)

    def _gains(self, system: str, Kc: float | None) -> dict:
        return {"Kc": float(Kc)} if system == "controlled" and Kc is not None else {}

    @staticmethod
    def _key(kind: str, variant: str, system: str, Kc: float | None, *R: float) -> tuple:
        """The cache key of one result: the original system has no gain."""
        return (kind, variant, system, None if system == "original" else float(Kc or 0.0), *map(float, R))

    def crossings(self, variant: str, system: str, Kc: float | None = None) -> list[Crossing]:
        """All crossings in the configured R range (cached)."""
        key = self._key("crossings", variant, system, Kc)
        if key not in self._cache:
            p = self.vector(**self._gains(system, Kc))
            s = self.settings
            self._cache[key] = find_crossings(self.lms[(variant, system)], p, s.R_range, s.n_grid)[0]
        return self._cache[key]

    def boundary(self, variant: str, system: str, Kc: float | None = None) -> Crossing | None:
        """The Hopf point bounding the stable region from below, as in the paper:
        the largest R0 at which a pair crosses with every other eigenvalue stable and
        the equilibrium stable for R > R0 (d Re λ/dR < 0)."""
        cands = [c for c in self.crossings(variant, system, Kc)
                 if c.kind == "hopf" and c.loses_stability and c.dRe_dR < 0]
        return max(cands, key=lambda c: c.R0) if cands else None

    def equilibria(self, variant: str, system: str, Kc: float | None = None, R: float | None = None
                   ) -> list[np.ndarray]:
        """Equilibria in the searched region at the scenario's R (or ``R``)."""
        over = self._gains(system, Kc)
        if R is not None:
            over["R"] = R
        s = self.settings
        return find_equilibria(self.lms[(variant, system)], self.vector(**over), s.omega_range, s.n_starts)

    # -- claims -----------------------------------------------------------------------
    def _absent(self, variant: str, system: str, Kc) -> dict:
        found = self.crossings(variant, system, Kc)
        lo, hi = self.settings.R_range
        where = f"{system} system" + (f", Kc = {Kc:g}" if system == "controlled" else "")
        if not found:
            what = "the spectrum does not cross the imaginary axis"
        else:
            what = "crossings: " + "; ".join(
                f"{c.kind} at R = {c.R0:.6g}" + ("" if c.loses_stability else " (others unstable)")
                for c in found)
        return {"absent": True, "note": f"no Hopf point bounding a stable region in R in [{lo:g}, {hi:g}] "
                                        f"({where}; {what})"}

    def measure(self, claim: Claim, variant: str) -> dict:
        """Compute the value of one stability claim under one model variant.

        Returns
        -------
        dict
            ``{"value": ..., "note": ...}`` or ``{"absent": True, "note": ...}``.
        """
        at = claim.at
        system = at.get("system", "controlled")
        Kc = at.get("Kc")
        m = claim.measure
        if m in ("hopf_point", "hopf_condition", "hopf_pair_invertible", "transversality"):
            c = self.boundary(variant, system, Kc)
            if c is None:
                return self._absent(variant, system, Kc)
            if m == "hopf_point":
                return {"value": c.R0, "note": f"omega0 = {c.omega0:.6g} rad/s, dRe/dR = {c.dRe_dR:.6g}"}
            if m == "hopf_condition":
                cond = c.conditions
                note = (f"at R0 = {c.R0:.6g}: p = [{', '.join(f'{v:.4g}' for v in c.p)}], "
                        f"Delta = [{', '.join(f'{v:.4g}' for v in c.delta)}], dDelta/dR = {c.dDelta_dR:.4g}")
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
            if m == "hopf_pair_invertible":
                scale = max(1.0, max(abs(v) for v in c.p))
                ok = abs(c.p[-1]) > 1e-10 * scale and c.omega0 > 0
                return {"value": ok, "note": f"at R0 = {c.R0:.6g}: det A = p_n = {c.p[-1]:.6g}, "
                                             f"omega0 = {c.omega0:.6g}"}
            part = c.dRe_dR if at["part"] == "re" else c.dIm_dR
            return {"value": part, "note": f"at the model's R0* = {c.R0:.6g}"}
        if m in ("hopf_point_below_original", "hopf_point_decreasing"):
            orig = self.boundary(variant, "original", None) if m == "hopf_point_below_original" else None
            if m == "hopf_point_below_original" and orig is None:
                return self._absent(variant, "original", None)
            R0s = []
            for k in at["Kc_values"]:
                c = self.boundary(variant, system, k)
                if c is None:
                    return self._absent(variant, system, k)
                R0s.append(c.R0)
            listed = "R0* = " + ", ".join(f"{r:.6g}" for r in R0s) + " for Kc = " + ", ".join(
                f"{k:g}" for k in at["Kc_values"])
            if m == "hopf_point_decreasing":
                return {"value": bool(np.all(np.diff(R0s) < 0)), "note": listed}
            return {"value": bool(all(r < orig.R0 for r in R0s)), "note": f"R0 = {orig.R0:.6g} (original); {listed}"}
        if m == "equilibrium_unchanged":
            orig = self.equilibria(variant, "original")
            ctrl = self.equilibria(variant, "controlled", Kc)
            if not orig or not ctrl:
                return {"absent": True, "note": "no equilibrium found in the searched region"}
            a = np.asarray(orig[0])
            # I_d = 0 under vector control; a controller law's own states have no counterpart.
            b = np.concatenate([[0.0], ctrl[0][:a.size - 1]])
            same = bool(np.allclose(a, b, rtol=1e-9, atol=1e-9))
            return {"value": same, "note": f"original {np.round(a, 9).tolist()}, controlled (I_d = 0) "
                                           f"{np.round(b, 9).tolist()}; {len(orig)} and {len(ctrl)} equilibria found"}
        if m == "eigenvalue":
            eig = self.eigenvalues(variant, system, Kc, at["R"])
            if eig is None:
                return {"absent": True, "note": f"no equilibrium at R = {at['R']:g}"}
            pair, others = self._split(variant, system, Kc, at["R"])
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
        if m == "transformation_entry":
            from .normal_form import transformation_matrix

            x = self.equilibrium(variant, system, Kc, at["R"])
            eig = self.eigenvalues(variant, system, Kc, at["R"])
            if x is None or eig is None:
                return {"absent": True, "note": f"no equilibrium at R = {at['R']:g}"}
            pair, _ = self._split(variant, system, Kc, at["R"])
            if pair.imag <= 0:
                return {"absent": True, "note": f"no complex pair at R = {at['R']:g}: no T of eq (33)"}
            # One T serves every entry claimed at the same point (a calibration measures them all
            # at every step of its fit).
            key = self._key("T", variant, system, Kc, at["R"])
            if key not in self._cache:
                over = self._gains(system, Kc)
                over["R"] = at["R"]
                try:
                    self._cache[key] = transformation_matrix(
                        self.lms[(variant, system)].jacobian(x, self.vector(**over)), pair.imag)[0]
                except ValueError as exc:
                    self._cache[key] = str(exc)
            T = self._cache[key]
            if isinstance(T, str):
                return {"absent": True, "note": T}
            names = self.lms[(variant, system)].model.state_names
            return {"value": float(T[names.index(at["state"]), at["column"] - 1]),
                    "note": f"T = [u v U1 U2] at R = {at['R']:g}: unit-norm columns, largest component real and "
                            "positive (the scale and sign of T are conventions)"}
        raise ValueError(f"claim {claim.id}: unknown measure {m!r}")

    def equilibrium(self, variant: str, system: str, Kc: float | None, R: float) -> np.ndarray | None:
        """The equilibrium nearest the origin at R (cached)."""
        key = self._key("equilibrium", variant, system, Kc, R)
        if key not in self._cache:
            over = self._gains(system, Kc)
            over["R"] = R
            s = self.settings
            self._cache[key] = nearest_equilibrium(self.lms[(variant, system)], self.vector(**over),
                                                   s.omega_range, s.n_starts)
        return self._cache[key]

    def eigenvalues(self, variant: str, system: str, Kc: float | None, R: float) -> np.ndarray | None:
        """Eigenvalues of the Jacobian at the equilibrium nearest the origin, at R (cached)."""
        key = self._key("eig", variant, system, Kc, R)
        if key not in self._cache:
            x = self.equilibrium(variant, system, Kc, R)
            if x is None:
                self._cache[key] = None
            else:
                lm = self.lms[(variant, system)]
                over = self._gains(system, Kc)
                over["R"] = R
                self._cache[key] = np.linalg.eigvals(lm.jacobian(x, self.vector(**over)))
        return self._cache[key]

    def _split(self, variant: str, system: str, Kc: float | None, R: float) -> tuple[complex, np.ndarray]:
        """:func:`split_eigenvalues` of :meth:`eigenvalues` (cached: every eigenvalue claim at R reads it)."""
        key = self._key("split", variant, system, Kc, R)
        if key not in self._cache:
            self._cache[key] = split_eigenvalues(self.eigenvalues(variant, system, Kc, R))
        return self._cache[key]

    def claim_values(self, claims: Iterable[Claim], variants: Sequence[str]) -> dict:
        """``{variant: {claim_id: value}}`` for every stability claim."""
        out: dict = {}
        for v in variants:
            out[v] = {}
            for c in claims:
                if c.stage != "stability":
                    continue
                try:
                    out[v][c.id] = self.measure(c, v)
                except EquilibriumError as exc:
                    out[v][c.id] = {"absent": True, "note": str(exc)}
        return out

    def hopf_rows(self, variants: Sequence[str], Kc_values: Sequence[float]) -> list[dict]:
        """One row per crossing: the original system and the controlled one per Kc."""
        rows = []
        for v in variants:
            for system, gains in [("original", [0.0])] + [("controlled", list(Kc_values))]:
                for Kc in gains:
                    b = self.boundary(v, system, Kc)
                    for c in self.crossings(v, system, Kc):
                        cond = c.conditions
                        rows.append({
                            "variant": v, "system": system, "Kc": Kc, "R0": c.R0, "omega0": c.omega0,
                            "dRe_dR": c.dRe_dR, "dIm_dR": c.dIm_dR, "kind": c.kind,
                            "loses_stability": c.loses_stability, "boundary": c is b,
                            "others": " ".join(f"{e.real:.6g}{e.imag:+.6g}j" for e in c.others),
                            **cond, "dDelta_dR": c.dDelta_dR,
                        })
        return rows


def boundary_row(rows: Sequence[Mapping], variant: str, system: str, Kc: float | None) -> Mapping | None:
    """The boundary Hopf point of (variant, system, Kc) in ``hopf_points.csv`` rows, or None."""
    for r in rows:
        if (r["variant"] == variant and r["system"] == system and r["kind"] == "hopf"
                and str(r["boundary"]).lower() == "true"
                and (system == "original" or np.isclose(float(r["Kc"]), float(Kc or 0.0)))):
            return r
    return None


def stability_map(lm: LinearModel, params: Mapping[str, float], R_values: np.ndarray, Kc_values: np.ndarray
                  ) -> dict[str, np.ndarray]:
    """Sample stability over an (R, Kc) grid of the controlled system.

    Returns
    -------
    dict
        ``n_unstable``, ``max_re``, ``delta_crit`` (Δ_{n-1}), ``p_last`` (p_n), each of
        shape (len(Kc_values), len(R_values)); the equilibrium is followed along R.
    """
    shape = (len(Kc_values), len(R_values))
    out = {k: np.full(shape, np.nan) for k in ("n_unstable", "max_re", "delta_crit", "p_last")}
    for i, Kc in enumerate(Kc_values):
        p = parameter_vector(params, Kc=float(Kc), R=float(R_values[0]))
        # The equilibrium nearest the origin (find_equilibria's first), for one Newton step
        # where the origin is itself one, not 41.
        x0 = nearest_equilibrium(lm, p)
        if x0 is None:
            continue
        try:
            scan = scan_R(lm, p, R_values, x0)
        except EquilibriumError:
            continue
        scale = np.maximum(1.0, np.max(np.abs(scan.eig), axis=1))
        out["n_unstable"][i] = np.sum(scan.eig.real > 1e-9 * scale[:, None], axis=1)
        out["max_re"][i] = np.max(scan.eig.real, axis=1)
        out["delta_crit"][i] = scan.delta[:, lm.n - 2]
        out["p_last"][i] = scan.p[:, -1]
    return out


def find_gain_crossings(lm: LinearModel, p: np.ndarray, gain: str, R_values: Sequence[float],
                        value_range: tuple[float, float], n_grid: int = 400) -> list[dict]:
    """Every crossing of the imaginary axis as one gain runs over ``value_range``, at each R.

    The crossings are found on the Hurwitz determinants (:func:`cutterdyn.linear.find_crossings_in`,
    the gain in R's place); each is checked by a second route, the eigenvalues of the Jacobian
    at the crossing (``eig_re``, ``eig_im``: the eigenvalue nearest i ω0, ``eig_agrees``: Re λ = 0
    and Im λ = ω0 to ``_EIG_RTOL``). An R with no crossing in the range gets a row of kind
    ``none``. ``direction``: ``stabilizes`` where every other eigenvalue is stable and Re λ falls
    as the gain grows, ``destabilizes`` where it rises, ``among unstable modes`` otherwise.

    Returns
    -------
    list of dict
        Rows of :data:`GAIN_COLUMNS` (``variant`` left to the caller).
    """
    from .linear import find_crossings_in

    names = list(lm.model.parameter_names)
    if gain not in names:
        raise ValueError(f"{gain!r} is not a parameter of the model")
    ig, iR = names.index(gain), names.index("R")
    rows = []
    for R in R_values:
        q = np.array(p, dtype=float)
        q[iR] = R
        base = {"gain": gain, "R": float(R), "range_from": float(value_range[0]), "range_to": float(value_range[1])}
        found = find_crossings_in(lm.model, q, gain, value_range, n_grid)
        if not found:
            rows.append({**base, "kind": "none"})
        for c in found:
            row = {**base, "value": c.R0, "kind": c.kind, "omega0": c.omega0, "dRe_dgain": c.dRe_dR,
                   "dIm_dgain": c.dIm_dR, "loses_stability": c.loses_stability,
                   "direction": ("among unstable modes" if not c.loses_stability else
                                 "stabilizes" if c.dRe_dR < 0 else "destabilizes")}
            if c.kind != "unresolved":
                qc = q.copy()
                qc[ig] = c.R0
                eig = np.linalg.eigvals(lm.jacobian(np.array(c.equilibrium, dtype=float), qc))
                lam = eig[np.argmin(np.abs(eig - 1j * c.omega0))]
                tol = _EIG_RTOL * max(1.0, float(np.max(np.abs(eig))))
                row.update(eig_re=float(lam.real), eig_im=float(abs(lam.imag)),
                           eig_agrees=bool(abs(lam.real) <= tol and abs(abs(lam.imag) - c.omega0) <= tol))
            rows.append(row)
    return rows
