"""The largest Lyapunov exponent of a trajectory, from the variational equations along it
(Benettin et al. 1980): chaos as an outcome.

Along ``x' = f(x; p)`` a tangent vector obeys ``v' = J(x) v``. Integrated together over
intervals of length ``tau``, with ``v`` renormalised at the end of each, the mean of the
log-growths ``ln |v(t_k + tau)| / tau`` tends to the largest exponent λ1. Its standard error
is that of the means of consecutive blocks of intervals (blocks long against the correlation
time of the growths); a trajectory is chaotic where λ1 exceeds ``z`` standard errors and the
integration's resolution. On a stable equilibrium λ1 is the largest real part of the
Jacobian's eigenvalues, on a stable cycle 0: both negative or zero within their error.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.integrate import solve_ivp

from ..linear.numeric import LinearModel
from .outcomes import Outcome

__all__ = ["LyapunovExponent", "largest_lyapunov_exponent", "classify_chaos"]


@dataclass(frozen=True)
class LyapunovExponent:
    """The largest Lyapunov exponent of one trajectory.

    Attributes
    ----------
    value : float
        λ1, the mean log-growth rate of a tangent vector [1/time].
    stderr : float
        Its standard error, from the spread of the block means.
    n_blocks : int
    chaotic : bool
        λ1 above ``z`` standard errors and above ``floor``.
    """

    value: float
    stderr: float
    n_blocks: int
    chaotic: bool


def largest_lyapunov_exponent(lm: LinearModel, p: np.ndarray, x0: np.ndarray, t_transient: float, t_total: float,
                              tau: float = 1.0, n_blocks: int = 20, z: float = 3.0, floor: float = 1e-3,
                              rtol: float = 1e-9, atol: float = 1e-12) -> LyapunovExponent:
    """λ1 of the trajectory from ``x0`` after a transient, by the variational equations.

    Parameters
    ----------
    lm : LinearModel
        The model (its rhs and Jacobian).
    p : array
        Its parameters.
    x0 : array
        The initial state.
    t_transient : float
        Time integrated first and discarded (onto the attractor).
    t_total : float
        Time over which the growth is averaged; split into ``n_blocks`` blocks for the error.
    tau : float
        Renormalisation interval (short against the time a tangent vector takes to overflow).
    z, floor : float
        ``chaotic`` is ``value > z * stderr`` and ``value > floor``.

    Returns
    -------
    LyapunovExponent
    """
    n = lm.n
    if not (t_transient >= 0 and t_total > 0 and tau > 0 and n_blocks >= 2):
        raise ValueError("need t_transient >= 0, t_total > 0, tau > 0 and n_blocks >= 2")
    x = np.array(x0, dtype=float)
    if t_transient > 0:
        x = solve_ivp(lambda t, y: lm.rhs(y, p), (0.0, t_transient), x, method="DOP853", rtol=rtol,
                      atol=atol).y[:, -1]

    def both(t, y):
        J = lm.jacobian(y[:n], p)
        return np.concatenate([lm.rhs(y[:n], p), J @ y[n:]])

    v = np.ones(n) / np.sqrt(n)
    steps = max(n_blocks, int(round(t_total / tau)))
    steps -= steps % n_blocks
    growth = np.empty(steps)
    for k in range(steps):
        sol = solve_ivp(both, (0.0, tau), np.concatenate([x, v]), method="DOP853", rtol=rtol, atol=atol)
        if not sol.success or not np.all(np.isfinite(sol.y[:, -1])):
            raise RuntimeError(f"the trajectory or its tangent could not be integrated ({sol.message})")
        x, w = sol.y[:n, -1], sol.y[n:, -1]
        norm = float(np.linalg.norm(w))
        growth[k] = np.log(norm) / tau
        v = w / norm
    blocks = growth.reshape(n_blocks, -1).mean(axis=1)
    value = float(growth.mean())
    stderr = float(blocks.std(ddof=1) / np.sqrt(n_blocks))
    return LyapunovExponent(value=value, stderr=stderr, n_blocks=n_blocks,
                            chaotic=bool(value > z * stderr and value > floor))


def classify_chaos(outcome: Outcome, lm: LinearModel, p: np.ndarray, x_end: np.ndarray, t_span: float,
                   n_intervals: int = 200) -> Outcome:
    """``chaotic`` where a bounded trajectory's largest Lyapunov exponent is positive beyond its error.

    A diverging trajectory, and one whose deviation fell below the decay threshold, keep their
    outcome. One that oscillates (``limit_cycle`` or ``other``: an amplitude steady between two
    windows does not tell a cycle from a strange attractor), or was called decaying only because
    its last window's deviation was the smaller (a chaotic one's window maxima fluctuate so),
    gets λ1 from its end state ``x_end`` over ``t_span`` in ``n_intervals`` renormalisation
    intervals: it becomes ``chaotic`` where :func:`largest_lyapunov_exponent` says so, and
    ``other`` where λ1 contradicts the outcome without saying chaos (positive for a decay; for a
    cycle, positive by two standard errors but not three): the span cannot decide, a longer
    t_end would. λ1 and its error go into the outcome either way.
    """
    shrinking = outcome.outcome == "decays" and outcome.note.startswith("still decaying")
    if outcome.outcome not in ("limit_cycle", "other") and not shrinking:
        return outcome
    le = largest_lyapunov_exponent(lm, p, x_end, 0.0, t_span, tau=t_span / n_intervals)
    note = f"largest Lyapunov exponent {le.value:.3g} ± {le.stderr:.2g}"
    if le.chaotic:
        return replace(outcome, outcome="chaotic", period=None, lyapunov=le.value,
                       lyapunov_stderr=le.stderr, note=note + ", positive: chaotic")
    # A decay has λ1 < 0 (the equilibrium's slowest rate), a cycle λ1 = 0: an estimate that says
    # otherwise without saying chaos leaves the outcome open.
    if le.value > (0.0 if shrinking else 2 * le.stderr):
        return replace(outcome, outcome="other", period=None, lyapunov=le.value, lyapunov_stderr=le.stderr,
                       note=f"{note}: positive, but not beyond three standard errors, so the span cannot tell "
                            f"chaos from {'a decay' if shrinking else 'a cycle'} ({outcome.note}): a longer t_end "
                            "decides")
    return replace(outcome, lyapunov=le.value, lyapunov_stderr=le.stderr, note=f"{outcome.note}; {note}")
