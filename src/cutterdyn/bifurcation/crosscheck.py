"""The cross-check of our continuation (collocation or shooting) against AUTO-07p's collocation.

For every equilibrium branch (AUTO follows the one through the analysed equilibrium and
switches at its branch points) and every cycle branch, compares the Hopf points (R0, ω0),
every fold and branch point (R, and ω1 amplitude on cycles), and the amplitude and period
along each cycle branch, against AUTO's branches of the same family (run from both of its Hopf
points where it joins two) compared as curves: at AUTO's computed point nearest each sample of
ours, our orbit at exactly that R (its amplitude and period), or, where R barely moves along the
branch, R and the period at the same amplitude (R and the amplitude at the same period where the
amplitude is not reached, as near a homoclinic end; R and the amplitude of both ends where both
stop on the same bound).
Without AUTO every row says ``not_run``; with AUTO installed but failing (its executable does
not run, or writes nothing), ``auto_failed``, its message in the stage's log; where only some of
AUTO's runs fail (one cycle run times out), the rows without a counterpart are ``auto_failed``
and the log names each failed run.
"""

from __future__ import annotations

import sys
from typing import Mapping, Sequence

import numpy as np

from ..linear.numeric import linear_model
from ..model.state_model import StateModel
from ..parameters import with_parameters
from .auto.fort7 import AUTO_TYPES
from .auto.picture import AutoPicture
from .auto.runner import AutoExecError, AutoRunner
from .auto_drive import auto_picture, cycle_meshes
from .cycles import CycleSettings
from .shooting import ShootingProblem, orbit_at

__all__ = ["CROSSCHECK_COLUMNS", "crosscheck_rows", "chart_crosscheck_rows", "TOLERANCES"]

CROSSCHECK_COLUMNS = ("variant", "branch", "quantity", "cutterdyn", "auto", "rel_diff", "tolerance", "verdict")

#: Relative tolerances: Hopf points to AUTO's location accuracy on cycles (EPSS = 1e-6 of the step),
#: folds as the continuation issue asks, amplitudes and periods on the branches.
TOLERANCES = {"R0": 1e-5, "omega0": 1e-5, "R": 1e-4, "amplitude": 1e-3, "period": 1e-4}


def _row(context, branch, quantity, ours, theirs, tol_key):
    tol = TOLERANCES[tol_key]
    if theirs is None or not np.isfinite(theirs):
        # AUTO installed but failing is no missing counterpart: the run's log has its message.
        verdict = "auto_failed" if context.get("auto_failed") else "not_run"
        return {"variant": context["variant"], "branch": branch, "quantity": quantity, "cutterdyn": ours,
                "auto": None, "rel_diff": None, "tolerance": tol, "verdict": verdict}
    rel = abs(ours - theirs) / max(abs(theirs), 1e-300)
    return {"variant": context["variant"], "branch": branch, "quantity": quantity, "cutterdyn": ours,
            "auto": theirs, "rel_diff": rel, "tolerance": tol, "verdict": "agree" if rel <= tol else "disagree"}


def _nearest(points, R: float, rel: float, x: np.ndarray | None = None):
    """The point nearest in R within ``rel``; with ``x``, only an equilibrium at the same state
    (in the components AUTO prints), so that two branches' Hopf points close in R are not confused."""
    if x is not None:
        at = dict(enumerate(np.asarray(x, dtype=float)))
        points = [a for a in points if a.at_state(at)]
    best = min(points, key=lambda a: abs(a.R - R)) if points else None
    return best if best is not None and abs(best.R - R) <= rel * abs(R) else None


def crosscheck_rows(pic, model: StateModel, p: np.ndarray, R_range: tuple[float, float], context: Mapping,
                    runner: AutoRunner | None, settings: CycleSettings = CycleSettings(),
                    step: float = 1.0) -> list[dict]:
    """Cross-check rows for one system and gains (see the module docstring); ``context``: the rows'
    ``variant`` and the ``tag`` their branches are named by (a study's model's name, the paper's
    system and gains); ``settings``: those ``pic``'s cycle branches were continued with (their
    bounds); ``step``: :func:`auto_picture`'s."""
    pn = model.parameter_names[0]  # the continued parameter's name, in each row's quantity
    tag = context["tag"]
    if not pic.equilibria:
        return []
    auto = AutoPicture()
    problem = ShootingProblem(linear_model(model), p)
    if runner is not None and not runner.reason:
        try:
            auto = auto_picture(runner, model, p, pic.equilibria, R_range, settings,
                                meshes=cycle_meshes(pic, problem), step=step)
        except RuntimeError as exc:
            auto = AutoPicture()
            context = {**context, "auto_failed": str(exc)}
            print(f"AUTO-07p failed ({tag}): {exc}", file=sys.stderr, flush=True)
        if auto.errors:
            # A run that failed leaves its branch out: a point without a counterpart may be on it.
            context = {**context, "auto_failed": "; ".join(auto.errors)}
            for e in auto.errors:
                print(f"AUTO-07p failed ({tag}): {e}", file=sys.stderr, flush=True)
    rows = []
    # Equilibria: every Hopf, fold and branch point, against the same kind on any AUTO branch.
    for b in pic.equilibria:
        for sp in b.special:
            code = {"HB": 3, "LP": 2, "BP": 1}.get(sp.type)
            if code is None:
                continue
            a = _nearest(auto.points(code), sp.R, 0.005, sp.x)
            key = "R0" if sp.type == "HB" else "R"
            rows.append(_row(context, f"{tag} {b.id}", f"{sp.type} {pn} at {sp.R:.6g}", sp.R, a.R if a else None, key))
            if sp.type == "HB":
                ac = auto.cycles_from(a.R, x=a.state()) if a is not None else None
                om = 2 * np.pi / ac.points[0].period if ac is not None and ac.points else None
                rows.append(_row(context, f"{tag} {b.id}", f"HB omega0 at {sp.R:.6g}", sp.data["omega0"], om,
                                 "omega0"))
    # Cycles: each branch against AUTO's branches of the same family, compared as curves.
    iw = model.measured_index
    for b in pic.cycles:
        family = _family(auto, pic.origins[b.id], b.points[0].center if b.points and b.points[0].center.size else None)
        auto_special = [x for ab in family for x in ab.points if AUTO_TYPES.get(x.type) in ("LPC", "PD", "NS", "BPC")]
        for sp in [s_ for s_ in b.special if s_.type in ("LPC", "PD", "NS", "BPC")]:
            # The same kind of point, near in R and in amplitude (AUTO may flag a point at a
            # branch's start that is no bifurcation; that one is not this one).
            same = [x for x in auto_special if AUTO_TYPES[x.type] == sp.type and abs(x.R - sp.R) < 0.05 * sp.R
                    and abs(x.amplitude - sp.amplitude) < 0.2 * max(sp.amplitude, 1e-12)]
            x = min(same, key=lambda x: abs(x.R - sp.R)) if same else None
            rows.append(_row(context, f"{tag} {b.id}", f"{sp.type} {pn} at {sp.R:.6g}", sp.R, x.R if x else None, "R"))
            rows.append(_row(context, f"{tag} {b.id}", f"{sp.type} amplitude at {sp.R:.6g}", sp.amplitude,
                             x.amplitude if x else None, "amplitude"))
        R = np.array([pt.R for pt in b.points])
        A = np.array([float(pt.amplitude[iw]) for pt in b.points])
        T = np.array([pt.T for pt in b.points])
        if len(R) < 4:
            continue
        curves = [(np.array([x.R for x in ab.points]), np.array([x.amplitude for x in ab.points]),
                   np.array([x.period for x in ab.points])) for ab in family if len(ab.points) > 3]
        # Away from the Hopf point, where both engines' points are sparse in R for the amplitude.
        # Not on a located point: a fold's own rows compare it, and at a fold the orbit at a
        # given R is singular (the branch's end stays, where it is one).
        away = np.array([i for i in np.where(A >= 0.1 * A.max())[0]
                         if not b.points[i].special or i == len(b.points) - 1])
        for frac in (0.0, 0.5, 1.0):
            k = int(away[int(frac * (away.size - 1))])
            r, a_, t_ = float(R[k]), float(A[k]), float(T[k])
            where = f"{tag} {b.id}"
            if _steep(R, A, k):
                # R barely moves along the branch here: R at the amplitude is the well-posed comparison.
                theirs = _on_curves(curves, 1, a_, 0, r)
                if theirs[0] is not None:
                    rows.append(_row(context, where, f"{pn} at amplitude {a_:.6g}", r, theirs[0], "R"))
                    rows.append(_row(context, where, f"period at amplitude {a_:.6g}", t_, theirs[2], "period"))
                    continue
                # AUTO's curve does not reach this amplitude (the amplitude wiggles where R has
                # settled on a homoclinic orbit): R and the amplitude at the same period.
                theirs = _on_curves(curves, 2, t_, 0, r)
                if theirs[0] is not None:
                    rows.append(_row(context, where, f"{pn} at period {t_:.6g}", r, theirs[0], "R"))
                    rows.append(_row(context, where, f"amplitude at period {t_:.6g}", a_, theirs[1], "amplitude"))
                    continue
                if k == len(R) - 1 and curves:
                    rows += _end_rows(context, where, pn, curves, r, a_)
                    continue
                # Else the amplitude at an R AUTO computed, below.
            # AUTO's computed point nearest ours on the family, and our orbit at exactly its R: two
            # solutions at one R, with no interpolation between either engine's sparse points.
            near = _nearest_point(curves, r, a_)
            mine = None
            if near is not None:
                j = int(np.argmin(((R - near[0]) / r) ** 2 + ((A - near[1]) / a_) ** 2))
                try:
                    mine = orbit_at(problem, b.points[j], near[0])
                except RuntimeError:
                    mine = None
            if mine is None and k == len(R) - 1 and near is not None:
                # Shooting does not converge at the branch's end (a homoclinic orbit's): the ends compared.
                rows += _end_rows(context, where, pn, curves, r, a_)
                continue
            if mine is None:
                rows.append(_row(context, where, f"amplitude at {pn} = {r:.6g}", a_, None, "amplitude"))
                rows.append(_row(context, where, f"period at {pn} = {r:.6g}", t_, None, "period"))
                continue
            rows.append(_row(context, where, f"amplitude at {pn} = {near[0]:.6g}", float(mine.amplitude[iw]), near[1],
                             "amplitude"))
            rows.append(_row(context, where, f"period at {pn} = {near[0]:.6g}", mine.T, near[2], "period"))
    return rows


def _end_rows(context, where: str, pn: str, curves, r: float, a_: float) -> list[dict]:
    """Our branch's end (``r``, ``a_``) against the end of AUTO's curve nearest it: both stop on the
    same bound or limit, located each on its own mesh."""
    end = min(curves, key=lambda cv: ((cv[0][-1] - r) / r) ** 2 + ((cv[1][-1] - a_) / max(a_, 1e-300)) ** 2)
    return [_row(context, where, f"{pn} at the end", r, float(end[0][-1]), "R"),
            _row(context, where, "amplitude at the end", a_, float(end[1][-1]), "amplitude")]


def _family(auto: AutoPicture, origin: Mapping, x0: np.ndarray | None = None) -> list:
    """AUTO's cycle branches of a family of ours: those from its Hopf point (of two at one R, the
    one nearest ``x0``, our branch's first orbit's centre) and, where ours ends on another Hopf
    point, from that one (a family joining two Hopf points, run from both ends)."""
    ends = [(origin["R"], x0)] + ([(origin["ends_at"]["R"], None)] if "ends_at" in origin else [])
    out = []
    for R0, x in ends:
        ab = auto.cycles_from(R0, 1e-4, None if x is None else dict(enumerate(x)))
        if ab is not None and all(ab is not o for o in out):
            out.append(ab)
    return out


def _nearest_point(curves: Sequence[tuple[np.ndarray, ...]], r: float, a: float, within: float = 0.2
                   ) -> tuple[float, float, float] | None:
    """(R, amplitude, period) of AUTO's point nearest (r, a), in relative distance, on any of the
    curves; None where none is within ``within`` (AUTO's branch does not come near)."""
    best, best_d = None, within ** 2
    for Rs, As, Ts in curves:
        d = ((Rs - r) / r) ** 2 + ((As - a) / max(a, 1e-300)) ** 2
        j = int(np.argmin(d))
        if d[j] <= best_d:
            best, best_d = (float(Rs[j]), float(As[j]), float(Ts[j])), float(d[j])
    return best


def _steep(R: np.ndarray, A: np.ndarray, k: int, ratio: float = 0.1) -> bool:
    """Whether a branch is steep at its point ``k``: on both segments next to it, R changes by
    less than ``ratio`` of the amplitude's relative change (as near a Hopf point, or on a
    near-vertical stretch), and the amplitude is no extremum there (at a peak the amplitude at R
    is the well-posed comparison, and R at the peak amplitude has no neighbour to interpolate)."""
    segs = [(i, i + 1) for i in (k - 1, k) if 0 <= i and i + 1 < len(R)]
    if len(segs) == 2 and (A[k] - A[k - 1]) * (A[k + 1] - A[k]) <= 0:
        return False
    rel = lambda v, i, j: abs(v[j] - v[i]) / max(abs(v[k]), 1e-300)  # noqa: E731
    return bool(segs) and all(rel(R, i, j) < ratio * rel(A, i, j) for i, j in segs)


def _on_curves(curves: Sequence[tuple[np.ndarray, ...]], axis: int, value: float, near: int, target: float
               ) -> tuple[float | None, ...]:
    """The point of AUTO's curves (R, amplitude, period arrays) where coordinate ``axis`` equals
    ``value``, by interpolation along each curve's segments: linear where the abscissa is R (in the
    squared amplitude: it is nearly linear in R near a Hopf point), quadratic through the next
    point where it is the amplitude or the period; of several crossings, the one whose
    coordinate ``near`` is nearest ``target``. (None, None, None) where no curve reaches ``value``
    (an end within 1e-7 of it counts, as where both engines stop on a range's bound)."""
    best, best_d = (None, None, None), np.inf
    for cv in curves:
        X = cv[axis]
        tol = 1e-7 * max(abs(value), 1e-300)
        for i in range(len(X) - 1):
            x0, x1 = X[i], X[i + 1]
            if not (min(x0, x1) - tol <= value <= max(x0, x1) + tol):
                continue
            w = 0.0 if x1 == x0 else float(np.clip((value - x0) / (x1 - x0), 0.0, 1.0))
            # Against the amplitude or the period, a third point where the abscissa goes on the
            # same way: quadratic interpolation (R is quadratic in the amplitude at a fold).
            third = None
            if axis != 0 and x1 != x0:
                for j in (i + 2, i - 1):
                    if 0 <= j < len(X) and (X[j] - (x1 if j > i else x0)) * (x1 - x0) * (1 if j > i else -1) > 0:
                        third = j
                        break
            point = []
            for c, Y in enumerate(cv):
                if c == axis:
                    point.append(value)
                elif c == 1 and axis == 0:
                    point.append(float(np.sqrt((1 - w) * Y[i] ** 2 + w * Y[i + 1] ** 2)))
                elif third is not None:
                    xs = (X[i], X[i + 1], X[third])
                    ys = (Y[i], Y[i + 1], Y[third])
                    point.append(float(sum(ys[a] * np.prod([(value - xs[b]) / (xs[a] - xs[b]) for b in range(3) if b != a])
                                           for a in range(3))))
                else:
                    point.append(float((1 - w) * Y[i] + w * Y[i + 1]))
            d = abs(point[near] - target)
            if d < best_d:
                best, best_d = tuple(point), d
    return best


def chart_crosscheck_rows(model: StateModel, p: np.ndarray, curve, chart, y: str, held: str,
                          R_range: tuple[float, float], held_range: tuple[float, float], y_range: tuple[float, float],
                          context: Mapping, runner: AutoRunner | None, names: Mapping[str, str]) -> list[dict]:
    """The design chart (:mod:`cutterdyn.bifurcation.chart`, over (x, ``y``) at ``held``)
    against AUTO-07p: the Hopf curve in (x, held) by AUTO's two-parameter Hopf continuation,
    compared in x at common held values; the fold-of-cycles curve in (x, y) by AUTO's fold
    continuation, compared in x at our folds' y.

    ``names``: the rows' labels for the chart's keys ``R``, ``y`` and ``held``
    (:func:`cutterdyn.bifurcation.chart_study.chart_names`).
    """
    nm = names
    tag = f"controlled {nm['held']}={chart.held:g}"
    pts, x_hopf = [], None
    if runner is not None and not runner.reason and chart.R0 is not None:
        x0 = curve.x[0]
        if len(curve.x):
            x_hopf = np.asarray(curve.x[int(np.argmin(np.abs(np.asarray(curve.other) - chart.held)))], dtype=float)
        try:
            pts = runner.hopf_curve(model, np.array(p, dtype=float), (np.zeros_like(x0) if not np.any(x0) else x0,
                                    R_range[0]), chart.R0, held, held_range, R_range, x_hopf=x_hopf)
        except AutoExecError as exc:  # the executable itself: no AUTO result anywhere
            pts = []
            context = {**context, "auto_failed": str(exc)}
            print(f"AUTO-07p failed ({tag} Hopf curve): {exc}", file=sys.stderr, flush=True)
        except RuntimeError:
            pts = []
    rows = []
    if not curve.R:
        return rows
    # Our curve's own points (exact), AUTO's dense curve interpolated at their held values.
    for frac in (0.1, 0.3, 0.5, 0.7, 0.9):
        i = int(frac * (len(curve.R) - 1))
        k, r = float(curve.other[i]), float(curve.R[i])
        theirs = None
        if len(pts) > 3:
            A = np.array(sorted(pts, key=lambda t: t[1]))
            if A[0, 1] <= k <= A[-1, 1]:
                theirs = float(np.interp(k, A[:, 1], A[:, 0]))
        rows.append(_row(context, f"{tag} Hopf curve", f"{nm['R']} on the Hopf curve at {nm['held']} = {k:.6g}", r,
                         theirs, "R0"))
    # The fold-of-cycles curve: AUTO continues the fold found on its own branch at one y of ours
    # in (x, y); compared in x at each of our folds' y inside its curve.
    if chart.lpc:
        folds = []
        if runner is not None and not runner.reason:
            f0 = chart.lpc[0]
            q = with_parameters(p, model.parameter_names, **{held: chart.held, y: f0["y"]})
            try:
                folds = runner.fold_curve(model, q, (np.zeros(len(model.states)), R_range[0]), chart.R0, y,
                                          y_range, R_range, f0["R"], x_hopf=x_hopf)
            except RuntimeError:
                folds = []
        A = np.array(sorted(folds, key=lambda t: t[1])) if len(folds) > 3 else None
        for f in chart.lpc:
            theirs = None
            if A is not None and A[0, 1] <= f["y"] <= A[-1, 1]:
                theirs = float(np.interp(f["y"], A[:, 1], A[:, 0]))
            elif runner is not None and not runner.reason:
                # Beyond AUTO's curve (it creeps toward a Bautin point in small steps): AUTO
                # restarted at this fold's y, its own fold of cycles there.
                q = with_parameters(p, model.parameter_names, **{held: chart.held, y: f["y"]})
                try:
                    theirs = runner.fold_at(model, q, (np.zeros(len(model.states)), R_range[0]), chart.R0, R_range,
                                            f["R"], x_hopf=x_hopf).R
                except RuntimeError:
                    theirs = None
            rows.append(_row(context, f"{tag} fold-of-cycles curve", f"{nm['R']} of the fold at {nm['y']} = "
                             f"{f['y']:.6g}", f["R"], theirs, "R"))
    return rows
