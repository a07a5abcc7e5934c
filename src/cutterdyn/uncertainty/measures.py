"""The cheap measures of one parameter sample of the paper's drive: the linear and l1 claims.

At each sample, for the original system and the controlled one at each Kc:

- R0*, the boundary Hopf point (the largest R at which a pair crosses with every other eigenvalue
  stable and d Re λ / dR < 0, as :meth:`cutterdyn.linear.analysis.StabilityAnalysis.boundary`),
  located by the secant method on Δ_{n-1}(R) = 0 (eqs (21), (31)) from the base sample's R0*, and
  confirmed by the eigenvalues; where the secant fails, by the bracketing search of
  :func:`cutterdyn.linear.crossings.find_crossings` over the stability stage's R range;
- ω0 there, and the critical winding temperature of R0* (the copper law);
- at the controlled system's R0*(Kc) of the nonlinear claims, Kuznetsov's l1 (eq (36)) at Kn = 0
  and Kn = 1: at the origin, where the paper analyses it, Kn enters no linear part, and l1 is
  affine in it; hence l1 at every claimed Kn, the criticality there, the Kn threshold where
  l1 = 0 (eqs (61), (62)), and the normal form's cubic coefficients a = Re(c1)/4, b = Im(c1)/4
  (eq (59), constant and Kn-slope), c1 in the coordinates of its T (eq (35)).

One sample costs a few milliseconds (``benchmarks/bench_uncertainty.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from ..linear.crossings import boundary_crossing, find_crossings
from ..linear.hurwitz import hurwitz_determinant
from ..linear.numeric import LinearModel
from ..linear.temperature import CopperLaw
from ..nonlinear.lyapunov import MultilinearForms, criticality, first_lyapunov
from ..nonlinear.normal_form import transformation_matrix
from ..parameters import parameter_vector, with_parameters

__all__ = ["SampleSettings", "HopfPoint", "boundary_hopf", "measure_sample", "MEASURES"]

#: What each sample records (columns of ``samples.csv`` after the inputs).
MEASURES = ("R0_original", "omega0_original", "R0_Kc", "omega0_Kc", "T_crit", "l1_Kn0", "l1_dKn",
            "kn_threshold", "nf_a_0", "nf_a_Kn", "nf_b_0", "nf_b_Kn")


@dataclass(frozen=True)
class SampleSettings:
    """Where the measures are taken: the controlled system's gains, the nonlinear claims' Kc,
    the R range of the fallback search, the copper law."""

    Kc_values: tuple[float, ...]
    Kc_nf: float
    R_range: tuple[float, float]
    law: CopperLaw | None = None


@dataclass(frozen=True)
class HopfPoint:
    """A located boundary Hopf point: R0, ω0 and the equilibrium there."""

    R0: float
    omega0: float
    x: np.ndarray
    sign: float = 1.0   # sign(dΔ_{n-1}/dR) / sign(d Re λ/dR) at this crossing


def _is_boundary(lm: LinearModel, x: np.ndarray, q: np.ndarray) -> float | None:
    """ω0 if the spectrum at (x; q) has a pair on the axis and every other eigenvalue stable."""
    eig = np.linalg.eigvals(lm.jacobian(x, q))
    scale = max(1.0, float(np.max(np.abs(eig))))
    upper = np.flatnonzero(eig.imag > 1e-9 * scale)
    if upper.size == 0:
        return None
    k = upper[int(np.argmin(np.abs(eig[upper].real)))]
    if abs(eig[k].real) > 1e-6 * scale:
        return None
    rest = np.delete(eig, [k, int(np.argmin(np.abs(eig - np.conj(eig[k]))))])
    return float(eig[k].imag) if np.all(rest.real < -1e-9 * scale) else None


def boundary_hopf(lm: LinearModel, p: np.ndarray, guess: HopfPoint | None, R_range: tuple[float, float],
                  n_grid: int = 40) -> HopfPoint | None:
    """The boundary Hopf point at parameters ``p``, from ``guess`` (a nearby sample's), or None."""
    n = lm.n
    if guess is not None:
        x = guess.x

        def delta(R: float) -> float:
            nonlocal x
            q = with_parameters(p, R=R)
            y = lm.newton(x, q)
            if y is None:
                raise ArithmeticError("no equilibrium")
            x = y
            return hurwitz_determinant(lm.charpoly(y, q), n - 1)

        try:
            r0, r1 = guess.R0, guess.R0 * (1 + 1e-3)
            f0, f1 = delta(r0), delta(r1)
            for _ in range(30):
                if f1 == f0:
                    break
                r2 = r1 - f1 * (r1 - r0) / (f1 - f0)
                r0, f0, r1 = r1, f1, r2
                f1 = delta(r1)
                if abs(r1 - r0) <= 1e-12 * abs(r1):
                    # Stability lost as R falls (d Re λ/dR < 0): by Orlando's formula Δ_{n-1} has
                    # the sign of Re λ times that of the other eigenvalues' pair sums, which the
                    # guess's crossing gives (``guess.sign``), while every other one is stable.
                    q = with_parameters(p, R=r1)
                    w = _is_boundary(lm, x, q)
                    slope = (f1 - f0) / (r1 - r0) if r1 != r0 else 0.0
                    if w is not None and R_range[0] <= r1 <= R_range[1] and slope * guess.sign < 0:
                        return HopfPoint(float(r1), w, x, guess.sign)
                    break
        except ArithmeticError:
            pass
    c = boundary_crossing(find_crossings(lm, p, R_range, n_grid, kinds=("hopf",))[0])
    if c is None:
        return None
    return HopfPoint(c.value, c.omega0, np.array(c.equilibrium), float(np.sign(c.dDelta) * np.sign(c.dRe)) or 1.0)


def measure_sample(lms: Mapping[str, LinearModel], forms: MultilinearForms, params: Mapping[str, float],
                   settings: SampleSettings, guesses: Mapping[tuple[str, float], HopfPoint | None]
                   ) -> tuple[dict, dict]:
    """Every measure of one sample, and its Hopf points (the next sample's guesses).

    ``lms``: the linear models of the ``original`` and ``controlled`` systems; ``forms``: the
    controlled system's multilinear forms. Absent quantities (no boundary Hopf point) are NaN.
    """
    nan = float("nan")
    out: dict = {}
    found: dict = {}
    h = boundary_hopf(lms["original"], parameter_vector(params), guesses.get(("original", 0.0)), settings.R_range)
    found[("original", 0.0)] = h
    out["R0_original"], out["omega0_original"] = (h.R0, h.omega0) if h else (nan, nan)
    for Kc in settings.Kc_values:
        p = parameter_vector(params, Kc=Kc, Kn=0.0)
        h = boundary_hopf(lms["controlled"], p, guesses.get(("controlled", Kc)), settings.R_range)
        found[("controlled", Kc)] = h
        out[f"R0_Kc{Kc:g}"], out[f"omega0_Kc{Kc:g}"] = (h.R0, h.omega0) if h else (nan, nan)
    h = found.get(("controlled", settings.Kc_nf))
    out["T_crit"] = settings.law.temperature(h.R0) if h and settings.law else nan
    if h is None:
        out.update(l1_Kn0=nan, l1_dKn=nan, kn_threshold=nan, nf_a_0=nan, nf_a_Kn=nan, nf_b_0=nan, nf_b_Kn=nan)
        return out, found
    # c1 in the normal form's coordinates (T of eq (35), LAPACK-normalized: |q| = 1, so that
    # l1 = Re(c1)/ω0 is Kuznetsov's, and a = Re(c1)/4, b = Im(c1)/4 are eq (59)'s coefficients).
    forms0 = forms.at(h.x, parameter_vector(params, R=h.R0, Kc=settings.Kc_nf, Kn=0.0))
    T, _ = transformation_matrix(forms0[0], h.omega0)
    q = T[:, 0] + 1j * T[:, 1]
    Tinv = np.linalg.inv(T)
    pvec = np.conj((Tinv[0] - 1j * Tinv[1]) / 2)  # <p, q> = 1 with x = z q + c.c., z = (y1 - i y2)/2
    c1 = [first_lyapunov(*forms0, h.omega0, q, pvec),
          first_lyapunov(*forms.at(h.x, parameter_vector(params, R=h.R0, Kc=settings.Kc_nf, Kn=1.0)), h.omega0,
                         q, pvec)]
    l1 = [c.real / h.omega0 for c in c1]
    out["l1_Kn0"], out["l1_dKn"] = l1[0], l1[1] - l1[0]
    out["kn_threshold"] = -l1[0] / (l1[1] - l1[0]) if l1[1] != l1[0] else nan
    out.update(nf_a_0=c1[0].real / 4, nf_a_Kn=(c1[1] - c1[0]).real / 4, nf_b_0=c1[0].imag / 4,
               nf_b_Kn=(c1[1] - c1[0]).imag / 4)
    return out, found


def l1_at(row: Mapping, Kn: float) -> float:
    """l1 at the gain Kn from a sample's affine l1 (exact at the origin)."""
    return float(row["l1_Kn0"]) + Kn * float(row["l1_dKn"])


def criticality_at(row: Mapping, Kn: float) -> str | None:
    """The criticality at Kn of a sample (None where it has no Hopf point)."""
    l1 = l1_at(row, Kn)
    return None if not np.isfinite(l1) else criticality(l1, 1.0)


__all__ += ["l1_at", "criticality_at"]
