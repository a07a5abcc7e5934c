"""AUTO-07p run on a model as our continuation ran it: started where our equilibrium branches
were, its arclength weighted by the states' size at our special points, its runs bounded by our
branches' reach and our cycle settings (:func:`auto_picture`), its mesh per cycle family from ours
(:func:`cycle_meshes`), its failed runs raised as one line (:func:`auto_failures`), and its
branches as ``cutterdyn continue`` prints them (:func:`auto_rows`).
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..linear.numeric import linear_model
from ..model.state_model import StateModel
from .auto.fortran import mesh_intervals
from .auto.picture import AutoPicture
from .auto.runner import WINDOW, AutoRunner
from .cycles import CycleSettings
from .shooting import ShootingProblem

__all__ = ["AUTO_SPAN", "auto_step", "auto_picture", "auto_failures", "auto_rows", "cycle_meshes"]


#: The width of the R range AUTO-07p's equilibrium steps are set for (the paper's, 0.01 to 0.2).
AUTO_SPAN = 0.19


def auto_step(value_range: tuple[float, float]) -> float:
    """The scale of AUTO-07p's equilibrium steps (``auto_picture``'s ``step``) for a range of a
    configured model's continuation parameter: its width in units of :data:`AUTO_SPAN`."""
    return (value_range[1] - value_range[0]) / AUTO_SPAN


def auto_picture(runner: AutoRunner, model: StateModel, p: np.ndarray, equilibria: Sequence,
                 R_range: tuple[float, float], settings: CycleSettings = CycleSettings(),
                 meshes: Mapping[float, Mapping] | None = None, step: float = 1.0) -> AutoPicture:
    """AUTO-07p's picture of the same system: started where each of our equilibrium branches was
    started from a found equilibrium (the others it reaches by switching at branch points, as we
    do), its arclength weighted by the typical size of each state on our branches, each of our Hopf
    points looked for again where AUTO's steps pass over it, its cycle branches stopped at the
    same amplitude and period bounds as ours and switched at as many period doublings and branch
    points of cycles (``settings``), with the mesh and state weights ``meshes`` (by Hopf point,
    :func:`cycle_meshes`); ``step`` scales AUTO's equilibrium steps (:meth:`AutoRunner.picture`)."""
    starts = [(b.x[0], b.R[0], 1.0 if b.R[0] <= R_range[0] else -1.0) for b in equilibria
              if b.origin.startswith("equilibrium found")]
    lm = linear_model(model)

    def window_start(x_h: np.ndarray, R_h: float) -> np.ndarray:
        # AUTO takes a start as a solution: a guess off the branch turns into a spurious fold.
        q = np.array(p, dtype=float)
        q[0] = R_h * (1 - WINDOW)
        x = lm.newton(x_h, q)
        return x_h if x is None else x

    hopf = [(np.asarray(sp.x, dtype=float), sp.R, window_start(np.asarray(sp.x, dtype=float), sp.R))
            for b in equilibria for sp in b.special if sp.type == "HB"]
    # The weights by the states' size at our special points (and starts), not on the whole
    # branches: a branch may run off far (pp3's fish to 174, chu's line of equilibria to 504), and
    # weights of 1/174^2 leave AUTO's steps in those states unbounded (pp3's switch at its branch
    # point jumped to the branch's other end; chu's steps passed over its branch points).
    X = np.abs(np.vstack([b.x for b in equilibria]))
    at = [np.abs(np.asarray(sp.x, dtype=float)) for b in equilibria for sp in b.special if sp.type != "END"]
    at += [np.abs(b.x[0]) for b in equilibria]
    return runner.picture(model, p, starts, R_range,
                          state_scale=np.max(at, axis=0), state_max=np.max(X, axis=0),
                          amplitude_max=settings.amplitude_max, period_max_factor=settings.period_max_factor,
                          max_branches=settings.max_branches, switches_per_branch=settings.switches_per_branch,
                          hopf=hopf, meshes=meshes, step=step)


def auto_failures(auto: AutoPicture) -> None:
    """Raise, in one line, where any of AUTO-07p's runs failed: a picture missing a branch is no
    result to print as AUTO's."""
    if auto.errors:
        more = f" (and {len(auto.errors) - 1} more of its runs)" if len(auto.errors) > 1 else ""
        raise RuntimeError(f"AUTO-07p failed: {auto.errors[0]}{more}")


def cycle_meshes(pic, problem: ShootingProblem, samples: int = 5) -> dict[float, dict]:
    """AUTO's mesh for the cycles from each of our Hopf points: ``ntst``
    (:func:`cutterdyn.bifurcation.auto.fortran.mesh_intervals`) from the largest period times
    fastest relative rate, max |f_i| / A_i over the orbit of each state swinging by more than a
    thousandth of its size on the family (below, its rate is rounding: the last orbit of a family
    that arrives at a Hopf point has no size), and period times largest |eigenvalue| of the
    Jacobian on it, of ``samples`` orbits along the branch (its last among them); ``scale``, each
    state's largest amplitude (or drift) on the branch; on a branch that ends at a homoclinic orbit, ``period_stop``, its end's period; for a
    stiff family (NTST over 100), ``dsmax``, AUTO's shorter largest step. Keyed by
    the R of the family's Hopf point, and of the one it ends at."""
    out = {}
    for b in pic.cycles:
        pts = b.points
        if not pts:
            continue  # a family that took no step from its Hopf point: AUTO runs on its own mesh there
        picks = sorted({int(k) for k in np.linspace(0, len(pts) - 1, samples)})
        # A state's size on the family: its swing, or its drift from the first orbit where
        # that is larger (an integrator's mean), as the shooting continuation scales its steps.
        size = np.max([np.maximum(q.amplitude, np.abs(q.center - pts[0].center)) if q.center.size else q.amplitude
                       for q in pts], axis=0)
        worst, stiff = 0.0, 0.0
        for k in picks:
            pt = pts[k]
            try:
                X = problem.samples(pt.x0, pt.T, pt.R, 400)
            except RuntimeError:
                continue
            q = problem._p(pt.R)
            F = np.abs(np.array([problem.f(x, q) for x in X]))
            live = pt.amplitude > 1e-3 * size
            if np.any(live):
                worst = max(worst, pt.T * float(np.max(F[:, live] / pt.amplitude[live])))
            lam = max(float(np.max(np.abs(np.linalg.eigvals(problem.lm.jacobian(x, q))))) for x in X[::40])
            stiff = max(stiff, pt.T * lam)
        mesh = {"ntst": mesh_intervals(worst, stiff), "scale": size, "rate_times_period": worst, "stiffness": stiff}
        if mesh["ntst"] > 100:
            # A stiff family's multipliers span hundreds of decades: AUTO's torus and fold tests
            # need short steps (the PI example's NS at R = 0.05224 was stepped over at 0.02).
            mesh["dsmax"] = 0.005
        if b.special and b.special[-1].type == "HOM":
            mesh["period_stop"] = b.special[-1].period
        # AUTO runs a family joining two Hopf points from both: the same mesh from either.
        origin = pic.origins[b.id]
        for R0 in [origin["R"]] + ([origin["ends_at"]["R"]] if "ends_at" in origin else []):
            out[R0] = mesh
    return out


def _end(branch) -> str:
    """How an AUTO run's branch ended, by its last point's type (fort.7's TY)."""
    last = branch.points[-1] if branch.points else None
    if last is None:
        return "AUTO: no points"
    return "AUTO: " + {-4: "user stop (a bound, the period bound, or at a Hopf point)",
                       4: "user stop (a bound, the period bound, or at a Hopf point)",
                       9: "end of the branch (NMX or a bound)", -9: "no convergence"}.get(
        last.type, f"type {last.type}") + f" at {last.R:.10g}"


def auto_rows(auto: AutoPicture, value: str, amplitude: str) -> tuple[list, list]:
    """(special points, branches) of AUTO-07p's picture as ``cutterdyn continue`` prints them, the
    continued parameter's value under the key ``value`` and the amplitude under ``amplitude``: the
    equilibria's BP, LP and HB, each cycle branch's LPC, BPC, PD and NS, numbered EQk and POk (the
    Hopf points' families by R, then the switched ones), with where each came from and ended."""
    from .auto.fort7 import AUTO_TYPES

    def pts(branch, bid, types, skip_first=False):
        return [{"type": AUTO_TYPES[a.type], value: a.R, amplitude: a.amplitude, "period": a.period,
                 "branch": bid} for a in branch.points[1 if skip_first else 0:] if a.type in types]

    points, branches = [], []
    for k, eq in enumerate(auto.equilibria, start=1):
        points += pts(eq, f"EQ{k}", (1, 2, 3), skip_first=k > 1)  # a switched run starts at its BP
        branches.append({"branch": f"EQ{k}", "from": None, "end": _end(eq), "n_points": len(eq.points)})
    families = [(hb.R, None, br) for hb, br in sorted(auto.cycle_branches(), key=lambda e: e[0].R)]
    families += [(q.R, AUTO_TYPES[q.type], br) for q, br in auto.switched]
    for k, (origin, switch, br) in enumerate(families, start=1):
        points += pts(br, f"PO{k}", (5, 6, 7, 8), skip_first=switch is not None)
        branches.append({"branch": f"PO{k}", "from": origin, **({"switch": switch} if switch else {}),
                         "end": _end(br), "n_points": len(br.points)})
    return points, branches
