"""A converged orbit of a collocation continuation and what its steps and tests need: its tangent,
its Floquet multipliers (computed when first asked for), the factored Jacobian; the test functions
of LPC, PD, NS and BPC; its record on the branch (an :class:`~cutterdyn.bifurcation.shooting.OrbitPoint`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .collocation import Orbit
from .condensation import CondensedJacobian
from .floquet import floquet_multipliers
from .shooting import OrbitPoint

__all__ = ["OrbitState", "tests_of", "orbit_point"]


@dataclass
class OrbitState:
    """A converged orbit with what the steps and tests need; its multipliers computed when first
    asked for (a fold's location and a bound's need none)."""

    orbit: Orbit
    t: np.ndarray               # tangent (nodes, T, λ), unit in the step's norm
    _multipliers: np.ndarray | None  # nontrivial
    _trivial: complex | None    # the trivial multiplier as computed (its distance from 1: the precision)
    iterations: int
    jac: CondensedJacobian | None = None  # the bordered Jacobian at the orbit, factored
    point: OrbitPoint | None = None
    flow: np.ndarray | None = None  # f at the mesh points (the trivial multiplier's direction)

    @property
    def multipliers(self) -> np.ndarray:
        if self._multipliers is None:
            self._multipliers, self._trivial = floquet_multipliers(self.jac.transfers(), self.flow)
        return self._multipliers

    @property
    def trivial(self) -> complex:
        self.multipliers
        return self._trivial

    @property
    def gain(self) -> float:
        """The bordered Jacobian's inverse on a fixed random vector, its size: it grows without bound
        at a branch point, where that matrix is singular (not at a fold); 0 for an orbit just moved
        onto a new mesh, which has none yet."""
        if self.jac is None:
            return 0.0
        probe = np.random.default_rng(self.t.size).standard_normal(self.t.size)
        return float(np.max(np.abs(self.jac.solve(probe))))


def tests_of(state: OrbitState) -> dict[str, float]:
    """The test functions of LPC, PD, NS and BPC at a converged orbit."""
    mu = state.multipliers
    ns = 1.0 + 0j
    for i in range(mu.size):
        for j in range(i + 1, mu.size):
            ns *= mu[i] * mu[j] - 1.0
    t_lam = float(state.t[-1])
    return {"LPC": t_lam, "PD": float(np.real(np.prod(mu + 1.0))), "NS": float(np.real(ns)),
            "BPC": t_lam * float(np.real(np.prod(mu - 1.0)))}


def orbit_point(state: OrbitState, measured: int) -> OrbitPoint:
    """The :class:`OrbitPoint` of a converged orbit (its start, period, λ, multipliers, amplitudes)."""
    orb = state.orbit
    lo, hi = orb.extrema()
    pt = OrbitPoint(x0=orb.X[0].copy(), T=orb.T, R=orb.lam, multipliers=state.multipliers,
                    amplitude=0.5 * (hi - lo), center=0.5 * (hi + lo), tangent=state.t[-1:].copy())
    pt.profile = orb
    pt.precision = float(abs(state.trivial - 1.0))
    return pt
