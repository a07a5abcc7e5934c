"""Branch switching on cycle branches: the other family through a branch point of cycles, and the
doubled family born at a period doubling.

At a BPC the bordered Jacobian [F_u; r] of the collocation system is singular (the null space of F_u
is two-dimensional); its near-null vector, by inverse iteration on the factors the corrector left
(:class:`cutterdyn.bifurcation.condensation.CondensedJacobian`), without its component along the
branch's own tangent, is the other family's direction, followed both ways. At a PD the
variational equation has a solution with v(1) = -v(0)
(:meth:`~cutterdyn.bifurcation.condensation.CondensedJacobian.antiperiodic_mode`); the orbit
traversed twice is a solution of period 2T, and (v, -v) over its two halves the doubled family's
direction there (Kuznetsov, Elements of Applied Bifurcation Theory, sec. 10.3; AUTO-07p's ``ISW = -1``).
"""

from __future__ import annotations

import numpy as np

from .cycles import CycleBranch
from .orbit_continuation import OrbitContinuation
from .orbit_ends import LOOP
from .orbit_state import OrbitState, orbit_point

__all__ = ["bpc_direction", "doubled_start", "follow_switch"]


def bpc_direction(st: OrbitState) -> np.ndarray | None:
    """The near-null vector of the bordered Jacobian at the branch point ``st`` (largest entry 1):
    a direction in the two-dimensional null space of F_u, not the branch's own (which the border
    excludes); None where the solve fails."""
    z = np.random.default_rng(0).standard_normal(st.t.size)
    for _ in range(3):
        z = st.jac.solve(z)
        if not np.all(np.isfinite(z)):
            return None
        z /= np.max(np.abs(z))
    return z


def doubled_start(st: OrbitState, ntst_max: int) -> OrbitState:
    """The orbit of a period doubling traversed twice (period 2T, 2N intervals, or ``ntst_max`` on a
    mesh adapted to it where 2N passes that), with the direction of the doubled family born there."""
    v = st.jac.antiperiodic_mode()
    orb, V = st.orbit.doubled(), np.vstack([v, -v])
    if orb.N > ntst_max:
        orb, (V,) = orb.adapted(np.maximum(orb.amplitude(), 1e-12), (V,), ntst_max)
    t = np.concatenate([V.ravel(), [0.0, 0.0]])
    return OrbitState(orb, t, st.multipliers ** 2, st.trivial ** 2, 0)


def follow_switch(problem, start: OrbitState, direction: np.ndarray, *, both_ways: bool, lam_range, settings,
                  branch_id: str, measured: int, ref_period: float, avoid: np.ndarray | None = None,
                  doubled: bool = False) -> CycleBranch:
    """The family through ``start`` followed along ``direction`` (and its opposite, ``both_ways``) as
    one branch, the opposite half's points reversed before the other's; ``avoid``, the tangent of the
    branch it crosses, is projected out of the direction in the new branch's metric, so that the
    arclength hyperplane of the first step is parallel to that branch and meets only the new one;
    ``ref_period``, the period the new branch's period and homoclinic bounds count in (that of the
    Hopf point its family tree grew from, so that a cascade ends at the picture's period bound);
    ``doubled``, the family born at a period doubling (it ends where it halves onto its parent's).
    The branch points and period doublings located on it are in its ``switches``."""
    halves = []
    for sign in ((1.0, -1.0) if both_ways else (1.0,)):
        first = OrbitState(start.orbit, sign * direction, start.multipliers, start.trivial, 0)
        pt = orbit_point(first, measured)
        cont = OrbitContinuation(problem, first, lam_range=lam_range, settings=settings, ref_period=ref_period,
                                 branch_id=branch_id, measured=measured, start_center=pt.center, hopf_start=False,
                                 doubled=doubled)
        d = sign * direction
        if avoid is not None:
            a = cont._normalize(start.orbit, avoid)
            d = d - (cont._row(start.orbit, a) @ d) * a
        cont.cur.t = cont._normalize(first.orbit, d)
        halves.append(cont.run())
        if halves[0].end.startswith(LOOP):
            break  # round a closed family and back: the other way is the same loop
    fwd = halves[0]
    if len(halves) == 1:
        return fwd
    back = halves[1]
    return CycleBranch(id=branch_id, points=back.points[::-1] + fwd.points[1:], special=back.special + fwd.special,
                       end=f"{back.end}; {fwd.end}", complete=back.complete and fwd.complete,
                       switches=back.switches + fwd.switches)
