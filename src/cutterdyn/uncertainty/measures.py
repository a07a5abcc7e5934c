"""The cheap measures of one parameter sample of the paper's drive: the linear and l1 claims.

At each sample, for the original system and the controlled one at each Kc:

- R0*, the boundary Hopf point (the largest R at which a pair crosses with every other eigenvalue
  stable and d Re λ / dR < 0, as :meth:`cutterdyn.linear.analysis.StabilityAnalysis.boundary`),
  located by the secant method on Δ_{n-1}(R) = 0 (eqs (21), (31); Δ_{n-1} by Orlando's formula
  from the Jacobian) from the base sample's R0*, and confirmed by the eigenvalues; where the
  secant fails, by a grid over the stability stage's R range and the Illinois method. The
  samples of a block are located together, each step vectorized over them;
- ω0 there, and the critical winding temperature of R0* (the copper law);
- at the controlled system's R0*(Kc) of the nonlinear claims, Kuznetsov's l1 (eq (36)) at Kn = 0
  and Kn = 1: at the origin, where the paper analyses it, Kn enters no linear part, and l1 is
  affine in it; hence l1 at every claimed Kn, the criticality there, the Kn threshold where
  l1 = 0 (eqs (61), (62)), and the normal form's cubic coefficients a = Re(c1)/4, b = Im(c1)/4
  (eq (59), constant and Kn-slope), c1 in the coordinates of its T (eq (35)).

One sample costs about 3 ms on one core (``benchmarks/bench_uncertainty.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from ..bifurcation.cycles import CycleSettings
from ..bifurcation.first_fold import FOLD_SETTINGS
from ..linear.crossings import boundary_crossing, find_crossings
from ..linear.equilibria import EquilibriumError
from ..linear.hurwitz import orlando_determinant
from ..linear.numeric import LinearModel
from ..linear.temperature import CopperLaw
from ..nonlinear.lyapunov import MultilinearForms, criticality, first_lyapunov
from ..nonlinear.normal_form import transformation_matrix
from ..parameters import PARAMETER_INDEX, parameter_vector

__all__ = ["SampleSettings", "HopfPoint", "boundary_hopf", "measure_samples", "MEASURES"]

_R = PARAMETER_INDEX["R"]

#: What each sample records (columns of ``samples.csv`` after the inputs).
MEASURES = ("R0_original", "omega0_original", "R0_Kc", "omega0_Kc", "T_crit", "l1_Kn0", "l1_dKn",
            "kn_threshold", "nf_a_0", "nf_a_Kn", "nf_b_0", "nf_b_Kn")


@dataclass(frozen=True)
class SampleSettings:
    """Where the measures are taken: the controlled system's gains, the nonlinear claims' Kc,
    the R range of the fallback search, the copper law, and the Kn values of the bistable
    intervals with the fold search's settings."""

    Kc_values: tuple[float, ...]
    Kc_nf: float
    R_range: tuple[float, float]
    law: CopperLaw | None = None
    Kn_bistable: tuple[float, ...] = ()
    fold: CycleSettings = FOLD_SETTINGS


@dataclass(frozen=True)
class HopfPoint:
    """A located boundary Hopf point: R0, ω0 and the equilibrium there."""

    R0: float
    omega0: float
    x: np.ndarray
    sign: float = 1.0   # sign(dΔ_{n-1}/dR) / sign(d Re λ/dR) at this crossing


def _boundary_omega(eig: np.ndarray) -> float | None:
    """ω0 if the spectrum ``eig`` has a pair on the axis and every other eigenvalue stable."""
    scale = max(1.0, float(np.max(np.abs(eig))))
    upper = np.flatnonzero(eig.imag > 1e-9 * scale)
    if upper.size == 0:
        return None
    k = upper[int(np.argmin(np.abs(eig[upper].real)))]
    if abs(eig[k].real) > 1e-6 * scale:
        return None
    rest = np.delete(eig, [k, int(np.argmin(np.abs(eig - np.conj(eig[k]))))])
    return float(eig[k].imag) if np.all(rest.real < -1e-9 * scale) else None


def boundary_hopf(lm: LinearModel, P: np.ndarray, guess: HopfPoint | None, R_range: tuple[float, float],
                  n_grid: int = 40, max_iter: int = 30) -> list[HopfPoint | None]:
    """The boundary Hopf point at each row of parameters ``P`` (shape (m, n_p)), or None.

    All rows at once: the secant steps on Δ_{n-1}(R) from ``guess`` (the base sample's point)
    are taken together, each equilibrium refined by :meth:`LinearModel.newton_batch` and each
    Δ_{n-1} by Orlando's formula from the Jacobian (:func:`orlando_determinant`: the Hurwitz
    minor of the stability stage, by another route). Rows whose secant does not end on a boundary
    point are searched over ``R_range`` on a grid of ``n_grid``, together (:func:`_search_batch`),
    and a row whose equilibrium is lost there alone by :func:`find_crossings`. A row's result
    depends on its own parameters only.
    """
    P = np.atleast_2d(np.asarray(P, dtype=float))
    m, n = P.shape[0], lm.n
    out: list[HopfPoint | None] = [None] * m
    todo = np.ones(m, dtype=bool)
    if guess is not None:
        X = np.tile(guess.x, (m, 1))
        ok = np.ones(m, dtype=bool)

        def delta(R: np.ndarray, rows: np.ndarray) -> np.ndarray:
            d, Y, done = _delta_at(lm, P[rows], R, X[rows])
            X[rows] = np.where(done[:, None], Y, X[rows])
            ok[rows] &= done
            return np.where(done, d, np.nan)

        every = np.arange(m)
        r0 = np.full(m, guess.R0)
        r1 = r0 * (1 + 1e-3)
        f0 = delta(r0, every)
        f1 = delta(r1, every)
        slope = np.zeros(m)
        active = ok & np.isfinite(f0) & np.isfinite(f1)
        converged = np.zeros(m, dtype=bool)
        for _ in range(max_iter):
            rows = np.flatnonzero(active)
            if rows.size == 0:
                break
            stuck = f1[rows] == f0[rows]
            active[rows[stuck]] = False
            rows = rows[~stuck]
            if rows.size == 0:
                break
            with np.errstate(all="ignore"):
                r2 = r1[rows] - f1[rows] * (r1[rows] - r0[rows]) / (f1[rows] - f0[rows])
            r0[rows], f0[rows], r1[rows] = r1[rows], f1[rows], r2
            f1[rows] = delta(r1[rows], rows)
            bad = ~np.isfinite(f1[rows]) | ~ok[rows]
            active[rows[bad]] = False
            rows = rows[~bad]
            # The slope's sign from the last step still wide enough to rise above rounding (at
            # the last one, 1e-12 apart, the two values are both rounding noise about zero).
            sep = np.abs(r1[rows] - r0[rows])
            wide = rows[sep > 1e-9 * np.abs(r1[rows])]
            slope[wide] = (f1[wide] - f0[wide]) / (r1[wide] - r0[wide])
            done = sep <= 1e-12 * np.abs(r1[rows])
            converged[rows[done]] = True
            active[rows[done]] = False
        rows = np.flatnonzero(converged)
        if rows.size:
            Q = P[rows].copy()
            Q[:, _R] = r1[rows]
            eigs = np.linalg.eigvals(lm.jacobian_batch(X[rows], Q))
            for i, eig in zip(rows, eigs):
                # Stability lost as R falls (d Re λ/dR < 0): by Orlando's formula Δ_{n-1} has
                # the sign of Re λ times that of the other eigenvalues' pair sums, which the
                # guess's crossing gives (``guess.sign``), while every other one is stable.
                w = _boundary_omega(eig)
                if w is not None and R_range[0] <= r1[i] <= R_range[1] and slope[i] * guess.sign < 0:
                    out[i] = HopfPoint(float(r1[i]), w, X[i].copy(), guess.sign)
                    todo[i] = False
    rows = np.flatnonzero(todo)
    if rows.size:
        X0 = np.tile(guess.x if guess is not None else np.zeros(n), (rows.size, 1))
        found, searched = _search_batch(lm, P[rows], X0, R_range, n_grid)
        for i, h, ok in zip(rows, found, searched):
            out[i] = h
            if ok:
                continue
            try:
                c = boundary_crossing(find_crossings(lm, P[i], R_range, n_grid, kinds=("hopf",))[0])
            except EquilibriumError:
                continue  # this sample has no equilibrium in the range (a parameter far out): no Hopf point
            if c is not None:
                out[i] = HopfPoint(c.value, c.omega0, np.array(c.equilibrium),
                                   float(np.sign(c.dDelta) * np.sign(c.dRe)) or 1.0)
    return out


def _delta_at(lm: LinearModel, P: np.ndarray, R: np.ndarray, X: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Δ_{n-1} at R (one per row of ``P``), by Orlando's formula from the Jacobian at the
    equilibrium Newton refines from ``X``: (Δ_{n-1}, the equilibria, which converged)."""
    Q = P.copy()
    Q[:, _R] = R
    Y, done = lm.newton_batch(X, Q)
    with np.errstate(all="ignore"):
        d = orlando_determinant(lm.jacobian_batch(Y, Q))
    return d, Y, done


def _search_batch(lm: LinearModel, P: np.ndarray, X0: np.ndarray, R_range: tuple[float, float], n_grid: int,
                  max_iter: int = 100) -> tuple[list[HopfPoint | None], np.ndarray]:
    """The boundary Hopf point of each row by a grid of Δ_{n-1}(R) and the Illinois method, all
    rows at once; and whether each row's search ran (a row whose equilibrium Newton loses on the
    grid is left to :func:`find_crossings`).

    A boundary point is a root at which Δ_{n-1} rises with R while every other eigenvalue is
    stable: with the others stable, Δ_{n-1} > 0 exactly when the pair's real part is negative
    (Orlando's formula and Routh-Hurwitz), so a rising Δ_{n-1} is d Re λ/dR < 0. Of such roots,
    confirmed by the eigenvalues, the largest R is the boundary (:func:`boundary_crossing`).
    """
    m, n = P.shape[0], lm.n
    lo, hi = R_range
    grid = np.geomspace(lo, hi, n_grid) if 0 < lo and hi > 1e3 * lo else np.linspace(lo, hi, n_grid)
    X = np.array(X0, dtype=float)
    ok = np.ones(m, dtype=bool)
    Xg = np.empty((n_grid, m, n))
    D = np.empty((n_grid, m))

    for j, R in enumerate(grid):
        D[j], X, done = _delta_at(lm, P, np.full(m, R), X)
        ok &= done
        Xg[j] = X
    out: list[HopfPoint | None] = [None] * m
    # Brackets where Δ_{n-1} rises through zero, every row's at once.
    jj, ii = np.nonzero((D[:-1] < 0) & (D[1:] > 0) & ok[None, :])
    if jj.size:
        a, b = grid[jj], grid[jj + 1]
        fa, fb = D[jj, ii], D[jj + 1, ii]
        Xb = Xg[jj, ii]
        side = np.zeros(jj.size)
        active = np.ones(jj.size, dtype=bool)
        for _ in range(max_iter):
            k = np.flatnonzero(active)
            if k.size == 0:
                break
            c = (a[k] * fb[k] - b[k] * fa[k]) / (fb[k] - fa[k])
            fc, Y, done = _delta_at(lm, P[ii[k]], c, Xb[k])
            Xb[k] = np.where(done[:, None], Y, Xb[k])
            lost = ~done | ~np.isfinite(fc)
            ok[ii[k[lost]]] = False
            active[k[lost]] = False
            left = (fc < 0) & ~lost   # the root lies in [c, b]
            right = (fc > 0) & ~lost  # in [a, c]
            kl, kr = k[left], k[right]
            a[kl], fa[kl] = c[left], fc[left]
            fb[kl] *= np.where(side[kl] == -1, 0.5, 1.0)  # Illinois: halve the end kept twice
            side[kl] = -1
            b[kr], fb[kr] = c[right], fc[right]
            fa[kr] *= np.where(side[kr] == 1, 0.5, 1.0)
            side[kr] = 1
            exact = (fc == 0) & ~lost
            a[k[exact]] = b[k[exact]] = c[exact]
            active[k] &= ~exact & (np.abs(b[k] - a[k]) > 1e-13 * np.abs(c)) & ~lost
        roots = np.where(np.abs(fa) < np.abs(fb), a, b)
        Q = P[ii].copy()
        Q[:, _R] = roots
        Y, done = lm.newton_batch(Xb, Q)
        eigs = np.linalg.eigvals(lm.jacobian_batch(Y, Q))
        for k in np.argsort(-roots, kind="stable"):
            i = ii[k]
            if out[i] is not None or not ok[i] or not done[k]:
                continue
            w = _boundary_omega(eigs[k])
            if w is not None:
                out[i] = HopfPoint(float(roots[k]), w, Y[k].copy(), -1.0)
    return out, ok


def measure_samples(lms: Mapping[str, LinearModel], forms: MultilinearForms, params: Sequence[Mapping[str, float]],
                    settings: SampleSettings, guesses: Mapping[tuple[str, float], HopfPoint | None]
                    ) -> tuple[list[dict], list[dict]]:
    """Every measure of each sample of ``params``, and each one's Hopf points (guesses for others).

    ``lms``: the linear models of the ``original`` and ``controlled`` systems; ``forms``: the
    controlled system's multilinear forms. Absent quantities (no boundary Hopf point) are NaN.
    The Hopf points of all samples are located together (:func:`boundary_hopf`), the normal
    form's coefficients sample by sample.
    """
    nan = float("nan")
    m = len(params)
    outs: list[dict] = [{} for _ in range(m)]
    found: list[dict] = [{} for _ in range(m)]
    systems = [("original", 0.0, {})] + [("controlled", Kc, {"Kc": Kc, "Kn": 0.0}) for Kc in settings.Kc_values]
    for system, Kc, over in systems:
        P = np.array([parameter_vector(q, **over) for q in params])
        points = boundary_hopf(lms[system], P, guesses.get((system, Kc)), settings.R_range)
        col = "original" if system == "original" else f"Kc{Kc:g}"
        for out, f, h in zip(outs, found, points):
            f[(system, Kc)] = h
            out[f"R0_{col}"], out[f"omega0_{col}"] = (h.R0, h.omega0) if h else (nan, nan)
    for q, out, f in zip(params, outs, found):
        h = f.get(("controlled", settings.Kc_nf))
        out["T_crit"] = settings.law.temperature(h.R0) if h and settings.law else nan
        out.update(_normal_form(forms, q, settings.Kc_nf, h))
    return outs, found


def _normal_form(forms: MultilinearForms, params: Mapping[str, float], Kc: float, h: HopfPoint | None) -> dict:
    """l1 at Kn = 0 and its Kn-slope, the Kn threshold and eq (59)'s a, b at the Hopf point ``h``."""
    nan = float("nan")
    if h is None:
        return dict(l1_Kn0=nan, l1_dKn=nan, kn_threshold=nan, nf_a_0=nan, nf_a_Kn=nan, nf_b_0=nan, nf_b_Kn=nan)
    # c1 in the normal form's coordinates (T of eq (35), LAPACK-normalized: |q| = 1, so that
    # l1 = Re(c1)/ω0 is Kuznetsov's, and a = Re(c1)/4, b = Im(c1)/4 are eq (59)'s coefficients).
    forms0 = forms.at(h.x, parameter_vector(params, R=h.R0, Kc=Kc, Kn=0.0))
    T, _ = transformation_matrix(forms0[0], h.omega0)
    q = T[:, 0] + 1j * T[:, 1]
    Tinv = np.linalg.inv(T)
    pvec = np.conj((Tinv[0] - 1j * Tinv[1]) / 2)  # <p, q> = 1 with x = z q + c.c., z = (y1 - i y2)/2
    c1 = [first_lyapunov(*forms0, h.omega0, q, pvec),
          first_lyapunov(*forms.at(h.x, parameter_vector(params, R=h.R0, Kc=Kc, Kn=1.0)), h.omega0, q, pvec)]
    l1 = [c.real / h.omega0 for c in c1]
    return {"l1_Kn0": l1[0], "l1_dKn": l1[1] - l1[0],
            "kn_threshold": -l1[0] / (l1[1] - l1[0]) if l1[1] != l1[0] else nan,
            "nf_a_0": c1[0].real / 4, "nf_a_Kn": (c1[1] - c1[0]).real / 4,
            "nf_b_0": c1[0].imag / 4, "nf_b_Kn": (c1[1] - c1[0]).imag / 4}


def l1_at(row: Mapping, Kn: float) -> float:
    """l1 at the gain Kn from a sample's affine l1 (exact at the origin)."""
    return float(row["l1_Kn0"]) + Kn * float(row["l1_dKn"])


def criticality_at(row: Mapping, Kn: float) -> str | None:
    """The criticality at Kn of a sample (None where it has no Hopf point)."""
    l1 = l1_at(row, Kn)
    return None if not np.isfinite(l1) else criticality(l1, 1.0)


__all__ += ["l1_at", "criticality_at"]
