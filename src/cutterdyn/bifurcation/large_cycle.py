"""Whether a stable large cycle exists: direct simulations started on a family's largest cycle.

A continued family of cycles says where stable cycles are only as far as it was followed. The
second route is the flow itself: at an R a little on each side of where the family turns or ends
(its last fold of cycles, else its end), a trajectory is started on the family's largest computed
cycle near that R (Newton-corrected to that R where it converges) and integrated with the batch
integrator of :mod:`cutterdyn.simulation.batch`; its outcome
(:func:`cutterdyn.simulation.outcomes.classify_statistics`) says whether it settles on a cycle of
comparable size (half the family's largest amplitude or more). A stable large cycle exists at
that R if it does.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..linear.numeric import LinearModel
from ..parameters import with_continued
from ..simulation.batch import integrate_batch
from ..simulation.kernels.compiled import compiled_rhs
from ..simulation.outcomes import classify_statistics
from ..simulation.trajectories import SimulationSettings
from .equilibria import equilibrium_at
from .shooting import ShootingProblem, orbit_at

__all__ = ["probe_large_cycles"]

#: The probes sit this fraction of R below and above the family's fold or end.
OFFSET = 0.01
#: A cycle the simulation settles on is "large" when its measured state's amplitude is at least this
#: fraction of the family's largest.
LARGE = 0.5


def probe_large_cycles(pic, lm: LinearModel, p: np.ndarray,
                       simulation: SimulationSettings = SimulationSettings(), t_end: float = 600.0,
                       periods: int = 40) -> dict[str, dict]:
    """For each cycle branch of ``pic`` (a :class:`cutterdyn.bifurcation.picture.Picture`): its
    largest cycle, the value R of the continued parameter where the family turns or ends, and the
    outcome of a simulation started on its largest cycle within 2 % of R, at (1 -/+ :data:`OFFSET`) R, over
    ``t_end`` or ``periods`` of the largest cycle, whichever is longer; deviations are from the
    equilibrium branch the family is born on, and diverge at the simulation's bound or ten times
    the cycle's reach from it, whichever is larger.

    Returns ``{branch id: {"largest": {...}, "edge": {...}, "probes": [...], "stable_large_cycle"}}``
    (keyed by the continued parameter's and the measured state's names: ``<parameter>``,
    ``amplitude_<state>``),
    where ``stable_large_cycle`` is whether any probe settles on a cycle of at least :data:`LARGE`
    of the largest amplitude.
    """
    iw = lm.model.measured_index
    # Keys and notes in the model's names (the continued parameter's and the measured state's).
    par, amp = lm.continued, f"amplitude_{lm.model.measured_state}"
    out: dict[str, dict] = {}
    for b in pic.cycles:
        born = pic.origins.get(b.id, {}).get("hopf_branch")
        eq = next((e for e in pic.equilibria if e.id == born), pic.equilibria[0] if pic.equilibria else None)
        if len(b.points) < 2 or eq is None:
            continue
        big = max(b.points, key=lambda q: float(q.amplitude[iw]))
        folds = [sp for sp in b.special if sp.type == "LPC"]
        edge = folds[-1] if folds else b.special[-1]
        R_e = float(edge.R)
        probes, X0, P, Xeq, sizes = [], [], [], [], []
        for R in (R_e * (1 - OFFSET), R_e * (1 + OFFSET)):
            if not R > 0:
                continue
            # The largest computed cycle within 2 % of this R (else the nearest), continued to it.
            near = [q for q in b.points if abs(q.R - R) <= 0.02 * R] or [min(b.points, key=lambda q: abs(q.R - R))]
            src = max(near, key=lambda q: float(q.amplitude[iw]))
            q = with_continued(p, R)
            try:
                x0 = orbit_at(ShootingProblem(lm, q), src, R).x0
                start = f"the cycle of {par} = {src.R:.6g}, continued to this {par}"
            except RuntimeError:
                x0 = src.x0
                start = f"the cycle of {par} = {src.R:.6g} (it does not continue to this {par})"
            probes.append({par: R, "start": start, f"start_{amp}": float(src.amplitude[iw])})
            sizes.append(src)
            X0.append(x0)
            P.append(q)
            Xeq.append(equilibrium_at(lm, eq, q, R))
        if probes:
            span = max(t_end, periods * max(q.T for q in sizes))
            # A cycle of kA in the current is no divergence: the bound grows with the family.
            reach = float(np.max(np.abs(np.array(X0) - np.array(Xeq)))) + 2 * max(float(np.max(q.amplitude))
                                                                                  for q in sizes)
            sim = replace(simulation, bound=max(simulation.bound, 10 * reach))
            st = integrate_batch(compiled_rhs(lm.model), np.array(X0), np.array(P), np.array(Xeq), span,
                                 sim.bound, sim.window, iw)
            for j, pr in enumerate(probes):
                period = st.period[j] if np.isfinite(st.period[j]) else None
                outcome, note = classify_statistics(st.t_diverge[j], st.size0[j], st.r1[j], st.r2[j], st.amp1[j],
                                                    st.amp2[j], st.amp_measured[j], period, sim)
                pr.update({"outcome": outcome, "note": note, amp: float(st.amp_measured[j]),
                           "large": bool(outcome == "limit_cycle"
                                         and st.amp_measured[j] >= LARGE * float(big.amplitude[iw])
                                         and st.amp_measured[j] >= LARGE * pr[f"start_{amp}"])})
        out[b.id] = {"largest": {par: big.R, amp: float(big.amplitude[iw]), "period": big.T,
                                 "stable": big.stable},
                     "edge": {"type": edge.type, par: R_e, "note": edge.note},
                     "probes": probes, "stable_anywhere": any(q.stable for q in b.points),
                     "stable_large_cycle": any(pr.get("large") for pr in probes)}
    return out
