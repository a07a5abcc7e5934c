"""The cross-check of the shooting continuation against AUTO-07p's collocation.

For every equilibrium branch (AUTO follows the one through the analysed equilibrium and
switches at its branch points) and every cycle branch, compares the Hopf points (R0, ω0),
every fold and branch point (R, and ω1 amplitude on cycles), and the amplitude and period
at common R values.
Without AUTO every row says ``not_run``.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..model.state_model import StateModel
from ..parameters import with_parameters
from .auto.fort7 import AUTO_TYPES
from .auto.runner import AutoPicture, AutoRunner

__all__ = ["CROSSCHECK_COLUMNS", "auto_picture", "crosscheck_rows", "chart_crosscheck_rows", "TOLERANCES"]

CROSSCHECK_COLUMNS = ("variant", "branch", "quantity", "cutterdyn", "auto", "rel_diff", "tolerance", "verdict")

#: Relative tolerances: Hopf points to AUTO's location accuracy (EPSS = 1e-6 of the step),
#: folds as the continuation issue asks, amplitudes and periods on the branches.
TOLERANCES = {"R0": 1e-5, "omega0": 1e-5, "R": 1e-4, "amplitude": 1e-3, "period": 1e-4}


def _row(context, branch, quantity, ours, theirs, tol_key):
    tol = TOLERANCES[tol_key]
    if theirs is None or not np.isfinite(theirs):
        return {"variant": context["variant"], "branch": branch, "quantity": quantity, "cutterdyn": ours,
                "auto": None, "rel_diff": None, "tolerance": tol, "verdict": "not_run"}
    rel = abs(ours - theirs) / max(abs(theirs), 1e-300)
    return {"variant": context["variant"], "branch": branch, "quantity": quantity, "cutterdyn": ours,
            "auto": theirs, "rel_diff": rel, "tolerance": tol, "verdict": "agree" if rel <= tol else "disagree"}


def _monotone_head(R: np.ndarray, y: np.ndarray, rel: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """The part of a branch before its first fold in R, sorted by R (for interpolation).

    A fold is R turning back by more than ``rel`` of R from its furthest value so far: near a
    Hopf point the branch is vertical in R and AUTO's first points move R by 1e-12 either
    way, which is no fold (taken as one, it left AUTO's head two points long, and most of
    the amplitude and period rows without a counterpart)."""
    k = len(R)
    tol = rel * float(np.max(np.abs(R))) if k else 0.0
    direction, far = 0.0, float(R[0]) if k else 0.0
    for i in range(1, k):
        if direction == 0.0:
            if abs(R[i] - R[0]) > tol:
                direction, far = float(np.sign(R[i] - R[0])), float(R[i])
            continue
        if direction * (R[i] - far) > 0:
            far = float(R[i])
        elif direction * (far - R[i]) > tol:
            k = i
            break
    order = np.argsort(R[:k], kind="stable")
    return R[:k][order], y[:k][order]


def _nearest(points, R: float, rel: float, x: np.ndarray | None = None):
    """The point nearest in R within ``rel``; with ``x``, only an equilibrium at the same state
    (in the components AUTO prints), so that two branches' Hopf points close in R are not confused."""
    if x is not None:
        at = dict(enumerate(np.asarray(x, dtype=float)))
        points = [a for a in points if a.at_state(at)]
    best = min(points, key=lambda a: abs(a.R - R)) if points else None
    return best if best is not None and abs(best.R - R) <= rel * abs(R) else None


def auto_picture(runner: AutoRunner, model: StateModel, p: np.ndarray, equilibria: Sequence,
                 R_range: tuple[float, float]) -> AutoPicture:
    """AUTO-07p's picture of the same system: started where each of our equilibrium branches was
    started from a found equilibrium (the others it reaches by switching at branch points, as we
    do), its arclength weighted by the size each state reaches on our branches."""
    starts = [(b.x[0], b.R[0], 1.0 if b.R[0] <= R_range[0] else -1.0) for b in equilibria
              if b.origin.startswith("equilibrium found")]
    return runner.picture(model, p, starts, R_range,
                          state_scale=np.max([np.max(np.abs(b.x), axis=0) for b in equilibria], axis=0))


def crosscheck_rows(pic, model: StateModel, p: np.ndarray, R_range: tuple[float, float], context: Mapping,
                    runner: AutoRunner | None) -> list[dict]:
    """Cross-check rows for one system and gains (see the module docstring)."""
    tag = f"{context['system']} Kc={context['Kc']:g} Kn={context['Kn']:g}"
    if not pic.equilibria:
        return []
    auto = AutoPicture()
    if runner is not None and not runner.reason:
        try:
            auto = auto_picture(runner, model, p, pic.equilibria, R_range)
        except RuntimeError:
            auto = AutoPicture()
    rows = []
    # Equilibria: every Hopf, fold and branch point, against the same kind on any AUTO branch.
    for b in pic.equilibria:
        for sp in b.special:
            code = {"HB": 3, "LP": 2, "BP": 1}.get(sp.type)
            if code is None:
                continue
            a = _nearest(auto.points(code), sp.R, 0.005, sp.x)
            key = "R0" if sp.type == "HB" else "R"
            rows.append(_row(context, f"{tag} {b.id}", f"{sp.type} R at {sp.R:.6g}", sp.R, a.R if a else None, key))
            if sp.type == "HB":
                ac = auto.cycles_from(a.R) if a is not None else None
                om = 2 * np.pi / ac.points[0].period if ac is not None and ac.points else None
                rows.append(_row(context, f"{tag} {b.id}", f"HB omega0 at {sp.R:.6g}", sp.data["omega0"], om,
                                 "omega0"))
    # Cycles: each branch against AUTO's from the same Hopf point.
    iw = model.state_names.index("omega1")
    for b in pic.cycles:
        R0 = pic.origins[b.id]["R"]
        ab = auto.cycles_from(R0, 1e-4)
        auto_special = [x for x in (ab.points if ab else []) if AUTO_TYPES.get(x.type) in ("LPC", "PD", "NS", "BPC")]
        for sp in [s_ for s_ in b.special if s_.type in ("LPC", "PD", "NS", "BPC")]:
            # The same kind of point, near in R and in amplitude (AUTO may flag a point at a
            # branch's start that is no bifurcation; that one is not this one).
            same = [x for x in auto_special if AUTO_TYPES[x.type] == sp.type and abs(x.R - sp.R) < 0.05 * sp.R
                    and abs(x.amplitude_omega1 - sp.amplitude_omega1) < 0.2 * max(sp.amplitude_omega1, 1e-12)]
            x = min(same, key=lambda x: abs(x.R - sp.R)) if same else None
            rows.append(_row(context, f"{tag} {b.id}", f"{sp.type} R at {sp.R:.6g}", sp.R, x.R if x else None, "R"))
            rows.append(_row(context, f"{tag} {b.id}", f"{sp.type} amplitude at {sp.R:.6g}", sp.amplitude_omega1,
                             x.amplitude_omega1 if x else None, "amplitude"))
        # Amplitude and period at common R values on the branch's first monotone stretch.
        R = np.array([pt.R for pt in b.points])
        A = np.array([float(pt.amplitude[iw]) for pt in b.points])
        T = np.array([pt.T for pt in b.points])
        if len(R) < 4:
            continue
        R1, A1 = _monotone_head(R, A)
        _, T1 = _monotone_head(R, T)
        if ab is not None and len(ab.points) > 3:
            Ra = np.array([x.R for x in ab.points])
            Ra1, Aa1 = _monotone_head(Ra, np.array([x.amplitude_omega1 for x in ab.points]))
            _, Ta1 = _monotone_head(Ra, np.array([x.period for x in ab.points]))
        else:
            Ra1 = Aa1 = Ta1 = None
        # Away from the Hopf point, where both engines' points are sparse in R for the amplitude.
        away = np.where(A1 >= 0.1 * A1.max())[0]
        if away.size == 0:
            continue
        for frac in (0.0, 0.5, 1.0):
            k = int(away[int(frac * (away.size - 1))])
            r = float(R1[k])
            inside = Ra1 is not None and Ra1[0] <= r <= Ra1[-1]
            # A^2 is nearly linear in R near a Hopf point: interpolate it, not A.
            rows.append(_row(context, f"{tag} {b.id}", f"amplitude at R = {r:.6g}", float(A1[k]),
                             float(np.sqrt(np.interp(r, Ra1, Aa1 ** 2))) if inside else None, "amplitude"))
            rows.append(_row(context, f"{tag} {b.id}", f"period at R = {r:.6g}", float(T1[k]),
                             float(np.interp(r, Ra1, Ta1)) if inside else None, "period"))
    return rows


def chart_crosscheck_rows(model: StateModel, p: np.ndarray, curve, chart, R_range: tuple[float, float],
                          Kc_range: tuple[float, float], Kn_range: tuple[float, float], context: Mapping,
                          runner: AutoRunner | None, names: Mapping[str, str] | None = None) -> list[dict]:
    """The design chart against AUTO-07p: the Hopf curve in (R, Kc) by AUTO's two-parameter Hopf
    continuation, compared in R at common Kc; the fold-of-cycles curve in (R, Kn) by AUTO's
    fold continuation, compared in R at our folds' Kn.

    ``names`` gives the parameters that stand in the places R, Kc and Kn (a relabelled chart,
    :func:`cutterdyn.model.relabel.relabel_parameters`), for the rows' labels.
    """
    nm = {"R": "R", "Kc": "Kc", "Kn": "Kn", **(names or {})}
    tag = f"controlled {nm['Kc']}={chart.Kc:g}"
    pts = []
    if runner is not None and not runner.reason and chart.R0 is not None:
        x0 = curve.x[0]
        try:
            pts = runner.hopf_curve(model, np.array(p, dtype=float), (np.zeros_like(x0) if not np.any(x0) else x0,
                                    R_range[0]), chart.R0, "Kc", Kc_range, R_range)
        except RuntimeError:
            pts = []
    rows = []
    if not curve.R:
        return rows
    # Our curve's own points (exact), AUTO's dense curve interpolated at their Kc.
    for frac in (0.1, 0.3, 0.5, 0.7, 0.9):
        i = int(frac * (len(curve.R) - 1))
        k, r = float(curve.other[i]), float(curve.R[i])
        theirs = None
        if len(pts) > 3:
            A = np.array(sorted(pts, key=lambda t: t[1]))
            if A[0, 1] <= k <= A[-1, 1]:
                theirs = float(np.interp(k, A[:, 1], A[:, 0]))
        rows.append(_row(context, f"{tag} Hopf curve", f"{nm['R']} on the Hopf curve at {nm['Kc']} = {k:.6g}", r,
                         theirs, "R0"))
    # The fold-of-cycles curve: AUTO continues the fold found on its own branch at one Kn of ours
    # in (R, Kn); compared in R at each of our folds' Kn inside its curve.
    if chart.lpc:
        folds = []
        if runner is not None and not runner.reason:
            f0 = chart.lpc[0]
            q = with_parameters(p, Kc=chart.Kc, Kn=f0["Kn"])
            try:
                folds = runner.fold_curve(model, q, (np.zeros(len(model.states)), R_range[0]), chart.R0, "Kn",
                                          Kn_range, R_range, f0["R"])
            except RuntimeError:
                folds = []
        A = np.array(sorted(folds, key=lambda t: t[1])) if len(folds) > 3 else None
        for f in chart.lpc:
            theirs = None
            if A is not None and A[0, 1] <= f["Kn"] <= A[-1, 1]:
                theirs = float(np.interp(f["Kn"], A[:, 1], A[:, 0]))
            rows.append(_row(context, f"{tag} fold-of-cycles curve", f"{nm['R']} of the fold at {nm['Kn']} = "
                             f"{f['Kn']:.6g}", f["R"], theirs, "R"))
    return rows
