"""Basins of attraction on a slice through the equilibrium: which initial conditions decay.

The slice passes through the equilibrium along d1 = (1, ..., 1)/sqrt(n) (the paper's initial
conditions lie on it) and d2, the real part of the least stable eigenvector orthogonalized to
d1. Every grid point of the slice is integrated as one batch (the compiled Dormand–Prince
integrator) and classified by the same rule as the single simulations.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.state_model import StateModel
from .batch import integrate_batch
from .kernels.compiled import compiled_rhs
from .outcomes import classify_statistics
from .trajectories import SimulationSettings

__all__ = ["BasinSlice", "basin_slice", "basin_outcomes", "project"]


@dataclass
class BasinSlice:
    """A square grid on the plane through ``x_eq`` spanned by ``d1`` and ``d2``."""

    x_eq: np.ndarray
    d1: np.ndarray
    d2: np.ndarray
    a: np.ndarray
    b: np.ndarray

    def points(self) -> np.ndarray:
        """The grid's states, one row per point (b slowest)."""
        A, B = np.meshgrid(self.a, self.b)
        return self.x_eq + A.reshape(-1, 1) * self.d1 + B.reshape(-1, 1) * self.d2

    def coordinates(self) -> tuple[np.ndarray, np.ndarray]:
        """(a, b) of each grid point, in the order of :meth:`points`."""
        A, B = np.meshgrid(self.a, self.b)
        return A.ravel(), B.ravel()


def basin_slice(jacobian: np.ndarray, x_eq: np.ndarray, extent: float, n: int) -> BasinSlice:
    """The slice through ``x_eq`` along (1, ..., 1) and the least stable eigenvector of
    ``jacobian``, ``n`` points a side over ±``extent``·sqrt(dim)."""
    dim = x_eq.size
    d1 = np.ones(dim) / np.sqrt(dim)
    w, V = np.linalg.eig(jacobian)
    v = np.real(V[:, int(np.argmax(w.real))])
    d2 = v - (v @ d1) * d1
    d2 /= np.linalg.norm(d2)
    ext = extent * np.sqrt(dim)
    return BasinSlice(x_eq=x_eq, d1=d1, d2=d2, a=np.linspace(-ext, ext, n), b=np.linspace(-ext, ext, n))


def basin_outcomes(model: StateModel, p: np.ndarray, slice_: BasinSlice, t_end: float, settings: SimulationSettings,
                   rtol: float) -> list[str]:
    """The classified outcome from every point of the slice (in the order of :meth:`BasinSlice.points`)."""
    X0 = slice_.points()
    N = X0.shape[0]
    iw = model.measured_index
    st = integrate_batch(compiled_rhs(model), X0, np.tile(p, (N, 1)), np.tile(slice_.x_eq, (N, 1)), t_end,
                         settings.bound, settings.window, iw, rtol)
    return [classify_statistics(st.t_diverge[j], st.size0[j], st.r1[j], st.r2[j], st.amp1[j], st.amp2[j],
                                st.amp_measured[j], st.period[j] if np.isfinite(st.period[j]) else None, settings)[0]
            for j in range(N)]


def project(X: np.ndarray, slice_: BasinSlice) -> tuple[list[float], list[float]]:
    """The states ``X`` (rows) projected onto the slice: their (a, b) coordinates."""
    Y = X - slice_.x_eq
    return (Y @ slice_.d1).tolist(), (Y @ slice_.d2).tolist()
