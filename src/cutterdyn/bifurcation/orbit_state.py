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


def _product(factors: np.ndarray, log_abs: np.ndarray, angle: np.ndarray) -> float:
    """The real part of the product of ``factors`` (closed under conjugation); where it overflows
    (a stiff family's multipliers reach 1e300), its sign and size from the factors' logs and angles."""
    with np.errstate(over="ignore", invalid="ignore"):
        value = float(np.real(np.prod(factors)))
    if np.isfinite(value):
        return value
    return float(np.cos(np.sum(angle)) * np.exp(min(float(np.sum(log_abs)), 700.0)))


def tests_of(state: OrbitState) -> dict[str, float]:
    """The test functions of LPC, PD, NS and BPC at a converged orbit (their sign and size kept
    where the product overflows)."""
    mu = np.nan_to_num(np.asarray(state.multipliers, dtype=complex))
    i, j = np.triu_indices(mu.size, 1)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        pairs = mu[i] * mu[j] - 1.0
        huge = ~np.isfinite(pairs)
        log_mu = np.log(np.abs(mu))
        pair_log = np.where(huge, log_mu[i] + log_mu[j], np.log(np.abs(pairs)))
        pair_angle = np.where(huge, np.angle(mu[i]) + np.angle(mu[j]), np.angle(pairs))
        ns = _product(pairs, pair_log, pair_angle)
        pd = _product(mu + 1.0, np.log(np.abs(mu + 1.0)), np.angle(mu + 1.0))
        bpc = _product(mu - 1.0, np.log(np.abs(mu - 1.0)), np.angle(mu - 1.0))
    t_lam = float(state.t[-1])
    return {"LPC": t_lam, "PD": pd, "NS": ns, "BPC": t_lam * bpc}


def orbit_point(state: OrbitState, measured: int) -> OrbitPoint:
    """The :class:`OrbitPoint` of a converged orbit (its start, period, λ, multipliers, amplitudes)."""
    orb = state.orbit
    lo, hi = orb.extrema()
    pt = OrbitPoint(x0=orb.X[0].copy(), T=orb.T, R=orb.lam, multipliers=state.multipliers,
                    amplitude=0.5 * (hi - lo), center=0.5 * (hi + lo), tangent=state.t[-1:].copy())
    pt.profile = orb
    pt.precision = float(abs(state.trivial - 1.0))
    return pt
