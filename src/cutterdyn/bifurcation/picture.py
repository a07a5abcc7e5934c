"""The whole one-parameter picture of one system at fixed gains: every equilibrium
branch, and the cycle branch born at every Hopf point on any of them.

A cycle branch that ends by shrinking onto another Hopf point is the branch that point
would start: that point is then not continued again, so each family appears once; so is a
doubled family that halves back onto its parent's at another period doubling, that point's.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from ..linear.equilibria import find_equilibria
from ..linear.numeric import LinearModel
from ..nonlinear.lyapunov import MultilinearForms
from ..parameters import with_continued
from ..progress import LOG
from .collocation import CollocationProblem
from .cycle_switching import bpc_direction, doubled_start, follow_switch
from .cycles import CycleBranch, CycleSettings
from .hopf_cycles import branch_from_hopf
from .equilibria import POINT_FIELDS, EquilibriumBranch, EquilibriumContinuation, EquilibriumSettings
from .equilibrium_curve import equilibrium_curve
from .orbit_ends import HALVED
from .points import SpecialPoint

__all__ = ["Picture", "equilibrium_picture", "bifurcation_picture", "branch_columns", "bistable_intervals", "flag_spans",
           "union_spans", "cycle_spans"]


def branch_columns(context: Sequence[str], parameter: str, measured: str, state_names: Sequence[str]) -> list[str]:
    """The columns of :meth:`Picture.branch_rows`: the ``context`` columns (a stage's), the
    continued parameter and the measured state's amplitude by their names, and each point's
    state (``x0_<state>``)."""
    return [*context, "branch", "kind", parameter, f"amplitude_{measured}", "period", "stable", "max_multiplier",
            "n_unstable", *(f"x0_{s}" for s in state_names)]


@dataclass
class Picture:
    """Equilibrium and cycle branches of one system at fixed gains."""

    equilibria: list[EquilibriumBranch] = field(default_factory=list)
    cycles: list[CycleBranch] = field(default_factory=list)
    origins: dict = field(default_factory=dict)     # cycle branch id -> the Hopf point it starts at
    state_names: tuple = ()
    measured_state: str = ""  # the state the amplitudes are of (the model's measured_state)
    parameter: str = ""       # the continued parameter's name

    @property
    def special_points(self) -> list[SpecialPoint]:
        """Every located point and every branch end, equilibria first, each ordered along its branch."""
        return [sp for b in self.equilibria for sp in b.special] + [sp for b in self.cycles for sp in b.special]

    def branch_rows(self, **context) -> list[dict]:
        """Rows of the branch file (:func:`branch_columns`): equilibria (amplitude 0) and cycles,
        with each cycle's start."""
        iw = self.state_names.index(self.measured_state)
        par, amp = self.parameter, f"amplitude_{self.measured_state}"
        rows = []
        for b in self.equilibria:
            for R, x, nu in zip(b.R, b.x, b.n_unstable):
                rows.append({**context, "branch": b.id, "kind": "equilibrium", par: R, amp: 0.0,
                             "period": None, "stable": nu == 0, "max_multiplier": None, "n_unstable": nu,
                             **{f"x0_{s}": float(v) for s, v in zip(self.state_names, x)}})
        for b in self.cycles:
            for pt in b.points:
                rows.append({**context, "branch": b.id, "kind": "cycle", par: pt.R,
                             amp: float(pt.amplitude[iw]), "period": pt.T, "stable": pt.stable,
                             "max_multiplier": pt.max_multiplier,
                             "n_unstable": int(np.sum(np.abs(pt.multipliers) > 1.0)),
                             **{f"x0_{s}": float(v) for s, v in zip(self.state_names, pt.x0)}})
        return rows

    def folds_summary(self, **context) -> dict:
        """This picture's entry of ``folds.json``: each cycle branch's start, end and folds, and the
        intervals of the continued parameter where a stable equilibrium and a stable cycle coexist
        (``bistable_<parameter>``; ``context``: the stage's, e.g. variant, system, gains)."""
        par, amp = self.parameter, f"amplitude_{self.measured_state}"
        return {"cycles": {b.id: {"from_hopf": self.origins[b.id], "end": b.end, "complete": b.complete,
                                  "n_points": len(b.points),
                                  "folds": [{par: sp.R, amp: sp.amplitude}
                                            for sp in b.special if sp.type == "LPC"]} for b in self.cycles},
                f"bistable_{par}": [list(iv) for iv in bistable_intervals(self)], **context}

    def panel(self, label: str, variant: str, **context) -> dict:
        """This picture as a panel of :func:`cutterdyn.figures.diagrams.plot_bifurcation_diagram`:
        every branch's values of the continued parameter, its measured state's amplitude and
        stability, and the special points (no overlays yet); ``context``: the stage's keys
        (the axes' labels, the system and gains, say)."""
        iw = self.state_names.index(self.measured_state)
        return {"label": label, "variant": variant, "parameter": self.parameter, **context,
                "branches": [{"kind": "equilibrium", "R": b.R, "amplitude": [0.0] * len(b.R),
                              "stable": [nu == 0 for nu in b.n_unstable]} for b in self.equilibria]
                + [{"kind": "cycle", "R": [pt.R for pt in b.points],
                    "amplitude": [float(pt.amplitude[iw]) for pt in b.points],
                    "stable": [pt.stable for pt in b.points]} for b in self.cycles],
                "special": [{"type": sp.type, "R": sp.R, "amplitude": sp.amplitude}
                            for sp in self.special_points]}


def flag_spans(R: list, flag: list, special: list) -> list[tuple[float, float]]:
    """R intervals between consecutive points that have ``flag`` (e.g. stable); a located
    special point (where the property changes, so its own flag is moot) counts as flagged
    next to an ordinary flagged point."""
    ok = [a or b for a, b in zip(flag, special)]
    plain = [a and not b for a, b in zip(flag, special)]
    return [(min(R[k], R[k + 1]), max(R[k], R[k + 1])) for k in range(len(R) - 1)
            if ok[k] and ok[k + 1] and (plain[k] or plain[k + 1])]


def cycle_spans(branch: CycleBranch, R_hopf: float) -> list[tuple[float, float]]:
    """R intervals of stable cycles on a branch, from the Hopf point it is born at (where the
    family starts with amplitude zero) to its last stable point."""
    R = [R_hopf] + [p.R for p in branch.points]
    stable = [False] + [p.stable for p in branch.points]
    special = [True] + [p.special for p in branch.points]
    return flag_spans(R, stable, special)


def union_spans(spans: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[list[float]] = []
    for lo, hi in sorted(spans):
        if out and lo <= out[-1][1]:
            out[-1][1] = max(out[-1][1], hi)
        else:
            out.append([lo, hi])
    return [(a, b) for a, b in out]


def bistable_intervals(pic: "Picture") -> list[tuple[float, float]]:
    """The R intervals where a stable equilibrium and a stable cycle exist at once.

    Where stability changes at a located special point (a fold of cycles, a Hopf point),
    that point is on the branch, so the interval ends exactly there; elsewhere (a branch
    leaving the R range) at the last point.
    """
    eq = union_spans([s for b in pic.equilibria for s in flag_spans(b.R, [nu == 0 for nu in b.n_unstable], b.at_special)])
    cy = union_spans([s for b in pic.cycles for s in cycle_spans(b, pic.origins[b.id]["R"])])
    out = []
    for a0, a1 in eq:
        for b0, b1 in cy:
            lo, hi = max(a0, b0), min(a1, b1)
            if hi > lo:
                out.append((lo, hi))
    return out


def _arrival(br: CycleBranch, hopf: list[SpecialPoint], R_range: tuple[float, float]) -> SpecialPoint | None:
    """The Hopf point a branch ended on, if it ended by shrinking onto one (within 2 % in R, or in a
    hundredth of the range at R = 0, and in the period)."""
    if not br.end.startswith("the cycle shrinks") or not br.points:
        return None
    last = br.points[-1]
    near = [h for h in hopf if abs(h.R - last.R) < 0.02 * max(abs(h.R), 0.01 * (R_range[1] - R_range[0]))
            and abs(h.period - last.T) < 0.02 * h.period]
    return min(near, key=lambda h: abs(h.R - last.R) + np.max(np.abs(h.x - last.x0)) * 1e-9) if near else None


def _name_saddle(br: CycleBranch, eqs: list[EquilibriumBranch], lm: LinearModel, p: np.ndarray,
                 end: SpecialPoint | None = None) -> None:
    """Name, in a homoclinic end's note (the branch's last, or ``end``), the equilibrium branch the
    orbit returns to, with the equilibrium's eigenvalue signature (a saddle: ``n_unstable`` of them in
    the right half plane)."""
    end = br.special[-1] if end is None else end
    x_eq, R = np.array(end.data["equilibrium"]), end.R
    on = next((b.id for b in eqs if b.contains(x_eq, R, tol=1e-6)), None)
    lam = np.linalg.eigvals(lm.jacobian(x_eq, with_continued(p, R)))
    kind = f"{int(np.sum(lam.real > 0))} unstable of {lam.size} eigenvalues"
    end.data["equilibrium_branch"] = on
    where = f"the equilibrium on {on}" if on else "an equilibrium on no computed branch"
    br.end = br.end.replace("from an equilibrium", f"from {where} ({kind})")
    end.note = end.note.replace("from an equilibrium", f"from {where} ({kind})")


def equilibrium_picture(lm: LinearModel, p: np.ndarray, R_range: tuple[float, float],
                        forms: MultilinearForms | None = None,
                        settings: EquilibriumSettings = EquilibriumSettings(),
                        seeds: Sequence[np.ndarray] | None = None) -> list[EquilibriumBranch]:
    """Every equilibrium branch over an R range: those through the equilibria found at
    either end of the range, and every branch born at a branch point of another.

    Parameters
    ----------
    lm : LinearModel
    p : array
        Parameters (R is replaced).
    R_range : (float, float)
    forms : MultilinearForms, optional
        When given, each Hopf point carries l1 and Ψ.
    settings : EquilibriumSettings
    seeds : sequence of arrays, optional
        Equilibria at R_range[0] to start from (default: every one :func:`find_equilibria` finds
        at both ends of the range).

    Returns
    -------
    list of EquilibriumBranch
        Ids ``EQ1``, ``EQ2``, ... in the order found; each branch's points ordered along it.
    """
    lo, hi = R_range
    curve = equilibrium_curve(lm, p, R_range, settings)
    iw = lm.model.measured_index
    starts = []
    if seeds is not None:
        starts = [(np.asarray(x, float), lo) for x in seeds]
    else:
        for R in (lo, hi):
            starts += [(x, R) for x in find_equilibria(lm, curve.q(R), settings.omega_range, box=settings.box)]
    branches: list[EquilibriumBranch] = []
    known_bp: list = []
    queue: list = []  # (u, direction, origin)
    for x, R in starts:
        queue.append((np.concatenate([x, [R]]), None, f"equilibrium found at {lm.continued} = {R:.10g}"))
    while queue:
        u, d, origin = queue.pop(0)
        n_on = sum(b.contains(u[:-1], u[-1]) for b in branches)
        if n_on >= (1 if d is None else 2):
            continue  # a seed on a known branch, or a crossing whose other branch is known
        b = EquilibriumBranch(id=f"EQ{len(branches) + 1}", origin=origin)
        sc = curve.scale(u)
        t = d if d is not None else curve.tangent(u, sc, None)
        if d is None:
            # From an end of the range, head into it.
            if (u[-1] <= lo and t[-1] < 0) or (u[-1] >= hi and t[-1] > 0):
                t = -t
        halves = []
        for sign in ((1.0,) if d is None else (1.0, -1.0)):
            h = EquilibriumBranch(id=b.id)
            new = EquilibriumContinuation(curve, u, sign * t, h, R_range=R_range, iw=iw, forms=forms,
                                          known_bp=known_bp, switch=d is not None).run()
            halves.append(h)
            queue += [(w, dd, o) for w, dd, o in new]
        # Both halves from a branch point: the backward one reversed, then the forward one.
        back, fwd = halves if len(halves) == 2 else (None, halves[0])
        for name in POINT_FIELDS:
            setattr(b, name, (getattr(back, name)[::-1] + getattr(fwd, name)[1:]) if back else getattr(fwd, name))
        b.special = (back.special if back else []) + fwd.special
        ks = (len(b.R) // 4, len(b.R) // 2, 3 * len(b.R) // 4)
        if d is not None and any(all(o.contains(b.x[k], b.R[k], tol=1e-3) for k in ks) for o in branches):
            continue  # the switch landed back on a known branch
        branches.append(b)
    return branches


def bifurcation_picture(lm: LinearModel, forms: MultilinearForms, p: np.ndarray, R_range: tuple[float, float],
                        cycle_settings: CycleSettings = CycleSettings(),
                        equilibrium_settings: EquilibriumSettings = EquilibriumSettings(),
                        seeds: Sequence[np.ndarray] | None = None) -> Picture:
    """Equilibrium branches over ``R_range`` and the cycles from every Hopf point on them.

    Hopf points are continued boundary-first: those on the first branch (the one through
    the analysed equilibrium) from the largest R down, then the others. ``seeds``: as
    :func:`equilibrium_picture`'s (default, every equilibrium found at both ends).
    """
    t = time.perf_counter()
    eqs = equilibrium_picture(lm, p, R_range, forms, equilibrium_settings, seeds)
    LOG.info("equilibria: %d branches, %d points (%.1f s)", len(eqs), sum(len(b.R) for b in eqs),
             time.perf_counter() - t)
    pic = Picture(equilibria=eqs, state_names=lm.model.state_names, measured_state=lm.model.measured_state,
                  parameter=lm.continued)
    hopf = [sp for b in eqs for sp in b.special if sp.type == "HB"]
    order = sorted(hopf, key=lambda h: (h.branch != eqs[0].id if eqs else True, -h.R))
    covered: dict[int, str] = {}
    for h in order:
        if id(h) in covered:
            continue
        bid = f"PO{len(pic.cycles) + 1}"
        q = with_continued(p, h.R)
        t = time.perf_counter()
        br, seed = branch_from_hopf(lm, forms, q, h.R, h.data["omega0"], h.x, R_range=R_range,
                                    settings=cycle_settings, branch_id=bid)
        arrived = _arrival(br, [x for x in hopf if x is not h], R_range)
        if arrived is not None and id(arrived) in covered:
            # This family was followed already, from the point it arrives at: keep that one.
            pic.origins[covered[id(arrived)]].setdefault("also_reaches", []).append({"hopf_branch": h.branch, "R": h.R})
            covered[id(h)] = covered[id(arrived)]
            LOG.info("cycles from the Hopf point at %.8g: the family of %s, followed already (%.1f s)", h.R,
                     covered[id(arrived)], time.perf_counter() - t)
            continue
        pic.cycles.append(br)
        pic.origins[bid] = {"hopf_branch": h.branch, "R": h.R, "omega0": h.data["omega0"], "seed": seed}
        covered[id(h)] = bid
        if arrived is not None:
            covered[id(arrived)] = bid
            br.end = f"arrival at the Hopf point of {arrived.branch} at {lm.continued} = {arrived.R:.10g}"
            pic.origins[bid]["ends_at"] = {"hopf_branch": arrived.branch, "R": arrived.R}
        elif br.end.startswith("the cycle shrinks"):
            br.end, br.complete = "incomplete: the cycle shrank away from every Hopf point", False
        elif br.special[-1].type == "HOM":
            _name_saddle(br, eqs, lm, p)
        br.special[-1].note = br.end
        LOG.info("cycles %s from the Hopf point at %.8g: %d points, %s (%.1f s)", bid, h.R, len(br.points), br.end,
                 time.perf_counter() - t)
    if cycle_settings.engine == "collocation":
        switch_cycle_branches(pic, lm, p, R_range, cycle_settings, eqs)
    return pic


def switch_cycle_branches(pic: Picture, lm: LinearModel, p: np.ndarray, R_range: tuple[float, float],
                          settings: CycleSettings, eqs: list[EquilibriumBranch]) -> None:
    """Follow the families that branch off the picture's cycle branches: the other family through
    each branch point of cycles (both ways), the doubled family from each period doubling (and
    theirs in turn, a cascade), up to ``settings.max_branches`` cycle branches. A point met again
    (the crossing of two families already followed, a doubled family's return) is not followed
    twice."""
    problem = CollocationProblem(lm, p)
    iw = lm.model.measured_index
    seen: list[tuple[str, float, float]] = []

    def known(sp: SpecialPoint) -> bool:
        return any(t == sp.type and abs(R - sp.R) <= 1e-6 * max(abs(R), 1e-12)
                   and min(abs(T - sp.period), abs(T - 2 * sp.period), abs(2 * T - sp.period)) <= 1e-4 * T
                   for t, R, T in seen)

    def crossing(sp: SpecialPoint) -> bool:
        """A BPC two computed branches pass: the crossing of families both followed already."""
        return sp.type == "BPC" and sum(any(q.type == "BPC" and abs(q.R - sp.R) <= 1e-6 * max(abs(sp.R), 1e-12)
                                            and abs(q.period - sp.period) <= 1e-4 * sp.period for q in b.special)
                                        for b in pic.cycles) >= 2

    # The first switch points along each branch, at most switches_per_branch of them: near a
    # homoclinic orbit a branch has infinitely many (each fold's neighbour), each a family of its own;
    # the first period doubling of each doubled family in turn is a cascade.
    queue = [(b.id, sp, st) for b in pic.cycles for sp, st in b.switches[:settings.switches_per_branch]]
    while queue and len(pic.cycles) < settings.max_branches:
        parent, sp, st = queue.pop(0)
        if known(sp) or crossing(sp):
            continue
        seen.append((sp.type, sp.R, sp.period))
        bid = f"PO{len(pic.cycles) + 1}"
        root = pic.origins[parent]
        while "switch" in root:
            root = pic.origins[root["from_branch"]]
        ref_period = 2 * np.pi / root["omega0"]
        if sp.type == "BPC":
            z = bpc_direction(st)
            if z is None:
                continue
            br = follow_switch(problem, st, z, both_ways=True, lam_range=R_range, settings=settings, branch_id=bid,
                               measured=iw, ref_period=ref_period, avoid=st.t)
        else:
            start = doubled_start(st, settings.ntst_max)
            br = follow_switch(problem, start, start.t, both_ways=False, lam_range=R_range, settings=settings,
                               branch_id=bid, measured=iw, ref_period=ref_period, doubled=True)
        # Where the new branch meets this point again (its own start) it is no new one.
        br.switches = [(q, s_) for q, s_ in br.switches if not known(q)]
        if len(br.points) < 3 or _retraces(br, pic.cycles):
            continue  # the switch found no family but the known ones
        pic.cycles.append(br)
        pic.origins[bid] = {"switch": sp.type, "from_branch": parent, "R": sp.R, "period": sp.period}
        if br.end == HALVED:
            _name_halving(br, next(b for b in pic.cycles if b.id == parent), pic.origins[bid], lm.model, seen)
        LOG.info("cycles %s switched at the %s of %s at %.8g: %d points, %s", bid, sp.type, parent, sp.R,
                 len(br.points), br.end)
        for end in (x for x in br.special if x.type in ("END", "HOM")):
            if end.type == "HOM":
                _name_saddle(br, eqs, lm, p, end)
        queue += [(bid, q, s_) for q, s_ in br.switches[:settings.switches_per_branch]]


def _name_halving(br: CycleBranch, parent: CycleBranch, origin: dict, model, seen: list) -> None:
    """Name, in the end of a doubled family that halved onto its parent's (:data:`HALVED`), the
    parent's period doubling there (the same parameter to 1e-6 of it, half the period to 1e-4), and
    mark it seen, the same family's other end; without one the branch is incomplete."""
    last = br.points[-1]
    near = [q for q in parent.special if q.type == "PD" and abs(q.R - last.R) <= 1e-6 * max(abs(q.R), 1e-12)
            and abs(2 * q.period - last.T) <= 1e-4 * last.T]
    if near:
        pd = min(near, key=lambda q: abs(q.R - last.R))
        seen.append(("PD", pd.R, pd.period))
        origin["ends_at"] = {"switch": "PD", "from_branch": parent.id, "R": pd.R}
        br.end = f"{HALVED} of {parent.id} at {model.parameter_names[0]} = {pd.R:.10g}"
    else:
        br.end, br.complete = f"incomplete: the doubled cycle halved where {parent.id} has no period doubling", False
    br.special[-1].note = br.end


def _retraces(br: CycleBranch, others: list[CycleBranch], tol: float = 1e-6) -> bool:
    """Whether a switched branch's points away from its start (a quarter and three quarters along
    it) lie on a known branch (the same parameter, period, amplitudes and mid-ranges to ``tol``): a
    switch that fell back onto a known family."""
    probes = [br.points[len(br.points) // 4], br.points[(3 * len(br.points)) // 4]]

    def on(q, b):
        size = 1e-4 * max(float(np.max(q.amplitude)), 1e-12)
        return any(abs(pt.R - q.R) <= tol * max(abs(q.R), 1e-12) and abs(pt.T - q.T) <= tol * q.T
                   and np.allclose(pt.amplitude, q.amplitude, rtol=1e-4, atol=size)
                   and np.allclose(pt.center, q.center, rtol=1e-4, atol=size) for pt in b.points)

    return any(all(on(q, b) for q in probes) for b in others)
