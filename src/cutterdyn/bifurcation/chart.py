"""The design chart in (x, y): where a system is safe, oscillates softly, or is bistable.

x is the model's continued parameter (its first; its values are the engine's ``R``), y a
parameter stepped over a grid and ``held`` one held at a value, both by name. At one held
value:

- the Hopf curve of the operating equilibrium, by continuing its Hopf point in (x, y)
  (:func:`cutterdyn.bifurcation.codim2.continue_hopf_curve`), and the Bautin point on it,
  with l2 there. Where y does not enter the linearization (the paper's cubic gain at its
  operating point) the curve is the line x = x0*; where y moves it, the Hopf points are
  found anew at every step;
- the fold-of-cycles (LPC) curve, by *dense one-parameter continuation*: at every y of a
  grid (which holds the marked y values, so the curve passes through the folds of their
  one-parameter branches), the cycle branches from the operating equilibrium's Hopf points
  are continued in x and their folds located (:mod:`cutterdyn.bifurcation.cycles`); the
  curve emanating from the Bautin point is followed from it by continuity in (x, amplitude);
- the regions, from the same branches: at each (x, y), whether the operating equilibrium
  is stable and whether a stable cycle exists: ``stable`` (equilibrium stable and alone),
  ``bistable`` (stable equilibrium and a stable cycle), ``soft`` (a stable cycle only),
  ``unstable`` (neither);
- a check of the labels by direct simulation (the batch integrator) at sample points, from
  a small deviation and from a large one (on the stable cycle where there is one).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

from ..linear.numeric import LinearModel
from ..model.state_model import StateModel
from ..nonlinear.lyapunov import MultilinearForms
from ..nonlinear.second_lyapunov import HigherForms
from ..parameters import with_continued, with_parameters
from ..simulation.batch import integrate_batch
from ..simulation.kernels.compiled import compiled_rhs
from ..simulation.outcomes import classify_statistics
from ..simulation.trajectories import SimulationSettings
from .codim2 import continue_hopf_curve
from .cycles import CycleSettings
from .hopf_cycles import branch_from_hopf
from .equilibria import EquilibriumSettings, equilibrium_at
from .picture import cycle_spans, equilibrium_picture, flag_spans
from .shooting import ShootingProblem, orbit_at

__all__ = ["ChartSettings", "DesignChart", "design_chart", "REGION_LABELS", "REGION_COLUMNS"]

REGION_LABELS = ("stable", "bistable", "soft", "unstable")
# The rows' keys: ``held`` and ``y`` the two parameters' values, ``R_*`` the continued one's.
REGION_COLUMNS = ("held", "y", "R_from", "R_to", "label", "equilibrium_stable", "stable_cycle", "R_sample",
                  "small_start", "large_start", "agrees")


@dataclass(frozen=True)
class ChartSettings:
    """The config's ``chart`` section: y's window and grid, x's grid, the simulated checks."""

    y_range: tuple[float, float] = (0.0, 12.0)
    n_y: int = 17
    n_x: int = 80
    check_n_y: int = 5                    # y values at which every region's interval is simulated
    t_end: float = 600.0

    @classmethod
    def from_config(cls, section: Mapping | None) -> "ChartSettings":
        s = dict(section or {})
        kw = {}
        if "y_range" in s:
            kw["y_range"] = tuple(float(v) for v in s["y_range"])
        for k in ("n_y", "n_x", "check_n_y"):
            if k in s:
                kw[k] = int(s[k])
        if "t_end" in s:
            kw["t_end"] = float(s["t_end"])
        return cls(**kw)


@dataclass
class DesignChart:
    """Everything the chart of one system at one held value holds (``R`` the continued
    parameter's values, ``y`` and ``held`` the other two's)."""

    held: float
    R0: float | None = None                   # the boundary Hopf point x0* at the held value
    omega0: float | None = None
    other_lines: list = field(default_factory=list)   # (type, R) of the other HB and the BP lines
    bautin: list = field(default_factory=list)        # dicts held, R, y, omega0, l2
    lpc: list = field(default_factory=list)           # the fold curve from the Bautin point
    other_folds: list = field(default_factory=list)   # every other fold found on the grid
    regions: list = field(default_factory=list)       # rows of REGION_COLUMNS
    y_start: float = 0.0                              # the y at which the Hopf points are found first
    hopf_line: list = field(default_factory=list)     # dicts R, y: the Hopf curve, where y moves it
    special_at: list = field(default_factory=list)    # dicts type, R, y: other HB and BP points, where y moves them
    y_grid: np.ndarray = field(default_factory=lambda: np.zeros(0))
    R_grid: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def check_counts(self) -> dict:
        """Per label: sample points checked and how many the simulations confirm."""
        out = {}
        for r in self.regions:
            if r["R_sample"] is not None:
                c = out.setdefault(r["label"], {"checked": 0, "agree": 0})
                c["checked"] += 1
                c["agree"] += int(r["agrees"])
        return out


def _inside(r: float, spans) -> bool:
    return any(lo <= r <= hi for lo, hi in spans)


def design_chart(model: StateModel, lm: LinearModel, forms: MultilinearForms, higher: HigherForms,
                 p: np.ndarray, y: str, held: str, held_value: float, R_range: tuple[float, float],
                 settings: ChartSettings, y_marks: Sequence[float] = (),
                 cycle_settings: CycleSettings = CycleSettings(),
                 simulation: SimulationSettings = SimulationSettings(), seeds: Sequence | None = None
                 ) -> DesignChart:
    """The design chart of one system over (its continued parameter, ``y``) at ``held`` =
    ``held_value`` (see the module docstring).

    Parameters
    ----------
    y, held : str
        The stepped and the held parameter, by name (neither the continued one).
    R_range : (float, float)
        The continued parameter's window.
    y_marks : sequence of float
        y values the grid must hold (the configured branches'), so the fold curve passes
        through their one-parameter folds.
    seeds : sequence of ndarray, optional
        The equilibria at the range's foot whose branch the chart is of (a scenario's, followed
        from its seed); None: the multistart search's first branch.
    """
    names = model.parameter_names
    for role, name in (("y", y), ("held", held)):
        if name not in names or name == names[0] or (role == "held" and name == y):
            raise ValueError(f"the chart's {role} parameter {name!r} must be a parameter of the model other than "
                             f"its continued {names[0]!r}" + (f" and y {y!r}" if role == "held" else ""))
    chart = DesignChart(held=held_value)
    lo, hi = settings.y_range
    pad = (hi - lo) / 12.0                # the Hopf curve is followed a little beyond the range
    # The Hopf points are found first at the vector's y (a law's gain at its value), else at
    # y = 0, else at the range's foot.
    y0 = float(p[names.index(y)])
    chart.y_start = y0 if lo <= y0 <= hi else 0.0 if lo <= 0.0 <= hi else lo
    q = with_parameters(p, names, **{held: held_value, y: chart.y_start})
    eqs = equilibrium_picture(lm, q, R_range, forms, EquilibriumSettings(), seeds=seeds)
    if not eqs:
        return chart
    eq1 = eqs[0]
    hopf = sorted([s for s in eq1.special if s.type == "HB"], key=lambda s: -s.R)
    if not hopf:
        return chart
    h0 = hopf[0]
    chart.R0, chart.omega0 = h0.R, h0.data["omega0"]
    chart.other_lines = [("HB", s.R) for s in hopf[1:]] + [("BP", s.R) for s in eq1.special if s.type == "BP"]
    # The Bautin point: the Hopf point continued in (x, y), l1 along it, its zero located.
    q0 = with_continued(q, h0.R)
    curve = continue_hopf_curve(model, lm, forms, q0, y, h0.x, h0.data["omega0"], R_range,
                                (lo - pad, hi + pad), higher=higher)
    y_c, l1_c = np.array(curve.other), np.array(curve.l1)
    # y enters no linearization at the paper's operating point (the Hopf line is vertical);
    # another axis (a damping gain, say) moves the Hopf point, which is then found at every y.
    moves = bool(curve.R) and np.ptp(curve.R) > 1e-8 * abs(h0.R)
    if moves:
        chart.hopf_line = [{"R": r, "y": k} for r, k in zip(curve.R, curve.other) if lo <= k <= hi]
    chart.bautin = [{"held": held_value, "R": b.R, "y": b.gains[y], "omega0": b.omega0, "l2": b.l2,
                     # l1 < 0 (a soft, supercritical onset) on this side of the Bautin point:
                     "soft_side": "above" if np.mean(l1_c[y_c > b.gains[y]]) < 0 else "below"}
                    for b in curve.bautin if lo - pad <= b.gains[y] <= hi + pad]
    grid = set(np.linspace(lo, hi, settings.n_y).tolist()) | {float(k) for k in y_marks if lo <= k <= hi}
    grid |= {b["y"] + d * pad for b in chart.bautin for d in (-0.05, -0.02, -0.005) if lo <= b["y"] + d * pad <= hi}
    chart.y_grid = np.array(sorted(grid))
    chart.R_grid = np.linspace(R_range[0], R_range[1], settings.n_x)
    folds_at: dict[float, list] = {}
    per_y = {}
    iw = model.measured_index
    trivial = not np.any([np.any(x != 0) for x in eq1.x])
    for yk in chart.y_grid:
        qk = with_parameters(q, names, **{y: yk})
        # Away from the origin y enters the linearization, and a moving Hopf line is found anew.
        eqk = eq1 if trivial and not moves else equilibrium_picture(lm, qk, R_range, forms, seeds=[eq1.x[0]])[0]
        hopf_k = sorted([s for s in eqk.special if s.type == "HB"], key=lambda s: -s.R) if moves else hopf
        if moves:  # the other crossings of this row (the boundary is on the Hopf curve)
            chart.special_at += [{"type": s.type, "R": s.R, "y": float(yk)} for s in eqk.special
                                 if s.type in ("HB", "BP") and s is not (hopf_k[0] if hopf_k else None)]
        eq_stable = flag_spans(eqk.R, [nu == 0 for nu in eqk.n_unstable], eqk.at_special)
        eq_osc = []
        cyc_stable, starts, folds = [], [], []
        for h in hopf_k:
            qh = with_continued(qk, h.R)
            br, _ = branch_from_hopf(lm, forms, qh, h.R, h.data["omega0"], h.x, R_range=R_range,
                                     settings=cycle_settings, seed_amplitude=_seed(forms, h, qh, chart.bautin))
            cyc_stable += cycle_spans(br, h.R)
            starts.append(br)
            folds += [{"held": held_value, "y": float(yk), "R": s.R, "amplitude": s.amplitude,
                       "period": s.period} for s in br.special if s.type == "LPC"]
        folds_at[float(yk)] = folds
        per_y[float(yk)] = (eq_stable, eq_osc, cyc_stable, starts, qk, eqk)
    R_start = chart.bautin[0]["R"] if moves and chart.bautin else h0.R
    chart.lpc, chart.other_folds = _track_bautin_folds(folds_at, chart.bautin, R_start)
    _regions(chart, per_y, lm, model, settings, simulation, iw)
    return chart


def _seed(forms: MultilinearForms, h, q: np.ndarray, bautin: list) -> float:
    """The seed cycle's amplitude (2|w|, <q, q> = 1): a third of the fold's near a Bautin point,
    where the fold sits at |w|^2 = -Re(c1) / (2 l2), so that the branch starts before it."""
    if not bautin:
        return 1.0
    from ..nonlinear.lyapunov import first_lyapunov

    c1 = first_lyapunov(*forms.at(h.x, q), h.data["omega0"])
    l2 = bautin[0]["l2"]
    if c1.real > 0 > l2:
        return float(min(1.0, (2.0 / 3.0) * np.sqrt(c1.real / (-2.0 * l2))))
    return 1.0


def _track_bautin_folds(folds_at: dict, bautin: list, R0: float) -> tuple[list, list]:
    """The folds that continue the fold curve from the Bautin point, by continuity from (R0*, 0)."""
    chosen: list = []
    if not bautin:
        return chosen, [f for fs in folds_at.values() for f in fs]
    y_b = bautin[0]["y"]
    # The fold curve leaves the Bautin point on one side of y*: the side where folds exist near x0*.
    sides = {}
    for sign in (-1.0, 1.0):
        ks = sorted((k for k in folds_at if sign * (k - y_b) > 0), key=lambda k: abs(k - y_b))
        prev = {"R": R0, "amplitude": 0.0}
        path = []
        for k in ks:
            cand = folds_at[k]
            if not cand:
                break
            f = min(cand, key=lambda f: abs(f["R"] - prev["R"]) / max(R0, 1e-12)
                    + abs(f["amplitude"] - prev["amplitude"]) / max(1.0, prev["amplitude"]))
            if path and (abs(f["R"] - prev["R"]) > 0.2 * R0):
                break
            if not path and abs(f["R"] - R0) > 0.05 * R0:
                break  # the nearest y has no fold near x0*: not this side
            path.append(f)
            prev = f
        sides[sign] = path
    chosen = max(sides.values(), key=len)
    chosen = sorted(chosen, key=lambda f: f["y"])
    ids = {id(f) for f in chosen}
    others = [f for fs in folds_at.values() for f in fs if id(f) not in ids]
    return chosen, others


def _regions(chart: DesignChart, per_y: dict, lm: LinearModel, model: StateModel, settings: ChartSettings,
             simulation: SimulationSettings, iw: int) -> None:
    """Label x intervals at each y of the grid, exactly between the branches' stability changes
    (a thin bistable sliver between a branch point and a fold is kept, not lost between grid
    points); check one sample point per interval at a subset of the y values."""
    ys = sorted(per_y)
    lo, hi = float(chart.R_grid[0]), float(chart.R_grid[-1])
    checked = set(np.round(np.linspace(0, len(ys) - 1, settings.check_n_y)).astype(int).tolist())
    todo = []
    for j, yk in enumerate(ys):
        eq_stable, eq_osc, cyc_stable, starts, qk, eqk = per_y[yk]
        cuts = sorted({lo, hi} | {min(max(v, lo), hi) for span in eq_stable + eq_osc + cyc_stable for v in span})
        rows, start = [], None
        for a, b in zip(cuts[:-1], cuts[1:]):
            if b - a <= 1e-12 * hi:
                # A sliver below the resolution (a branch ending a rounding error inside the
                # window's edge) belongs to its neighbour: the rows still tile the window.
                if rows:
                    rows[-1]["R_to"] = b
                elif start is None:
                    start = a
                continue
            a, start = (a if start is None else start), None
            mid = 0.5 * (a + b)
            e, c = _inside(mid, eq_stable), _inside(mid, cyc_stable)
            label = "bistable" if e and c else "stable" if e else "soft" if c else "unstable"
            if rows and rows[-1]["label"] == label:
                rows[-1]["R_to"] = b
                continue
            rows.append({"held": chart.held, "y": yk, "R_from": a, "R_to": b, "label": label, "equilibrium_stable": e,
                         "stable_cycle": c, "R_sample": None, "small_start": None, "large_start": None,
                         "agrees": None})
        chart.regions += rows
        if j in checked:
            for r in rows:
                r["R_sample"] = 0.5 * (r["R_from"] + r["R_to"])
                todo.append((r, starts, qk, equilibrium_at(lm, eqk, qk, r["R_sample"])))
    if todo:
        _check(todo, lm, model, settings, simulation, iw)


def _check(todo, lm: LinearModel, model: StateModel, settings: ChartSettings, simulation: SimulationSettings,
           iw: int) -> None:
    """Simulate each sample point from a small deviation and from a large one (on a stable cycle
    of the continuation where there is one, else 0.7 in every state, the paper's large start)."""
    X0, P, Xeq, meta = [], [], [], []
    for row, starts, qk, x_eq in todo:
        qp = with_continued(qk, row["R_sample"])
        big = x_eq + 0.7
        for br in starts:
            pts = [pt for pt in br.points if pt.stable]
            near = [pt for pt in pts if abs(pt.R - row["R_sample"]) <= 0.02 * row["R_sample"]]
            if near:
                pt = min(near, key=lambda pt: abs(pt.R - row["R_sample"]))
                try:
                    big = orbit_at(ShootingProblem(lm, qp), pt, row["R_sample"]).x0
                except RuntimeError:
                    pass
                break
        for x0 in (x_eq + 1e-4, big):  # inside the smallest unstable cycle near a Bautin point
            X0.append(x0)
            P.append(qp)
            Xeq.append(x_eq)
        meta.append(row)
    st = integrate_batch(compiled_rhs(model), np.array(X0), np.array(P), np.array(Xeq), settings.t_end,
                         simulation.bound, simulation.window, iw)
    out = [classify_statistics(st.t_diverge[j], st.size0[j], st.r1[j], st.r2[j], st.amp1[j], st.amp2[j],
                               st.amp_measured[j], st.period[j] if np.isfinite(st.period[j]) else None, simulation)[0]
           for j in range(len(X0))]
    for k, row in enumerate(meta):
        small, large = out[2 * k], out[2 * k + 1]
        row.update(small_start=small, large_start=large)
        # Near the boundaries the equilibrium decays too slowly to finish in any span: a small
        # start that stays an order of magnitude below the large cycle has not left it.
        a_small, a_large = float(st.amp_measured[2 * k]), float(st.amp_measured[2 * k + 1])
        stays = small == "decays" or (np.isfinite(a_small) and a_small < 0.1 * max(a_large, 1e-3)
                                      and not np.isfinite(st.t_diverge[2 * k]))
        label = row["label"]
        if label == "stable":
            ok = stays and large == "decays"
        elif label == "bistable":
            ok = stays and large == "limit_cycle"
        elif label == "soft":
            # The equilibrium does not hold and a cycle attracts (near the Hopf line the growth
            # from a small start is too slow to reach it in any span; the start on it does).
            ok = small != "decays" and "limit_cycle" in (small, large)
        else:
            ok = small not in ("decays", "limit_cycle")
        row["agrees"] = bool(ok)
