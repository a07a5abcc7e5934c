"""The one continuation engine: pseudo-arclength predictor–corrector with step control, the null
tangent, sign changes of test functions located along the step, and end rules.

A curve of solutions of ``F(u) = 0`` (n equations in n + 1 unknowns) is followed from a point
``u`` along its tangent ``t`` (the null vector of the scaled ``dF/du``): the predictor
``u + ds t sc`` is corrected by Newton's method on the bordered system

    F(v) = 0,    t . (v - u) / sc = ds,

in variables scaled by ``sc``. A step is rejected (and retried at half the size, down to
``ds_min``) when the corrector fails or the subclass refuses the new point; an accepted step
grows the next one. Between two accepted points each test function is watched: a sign change
is located along the step (:func:`locate_zero`), classified, and recorded in its place. The
curve ends when a subclass's end rule says so, at the step budget, or when the step underflows.

In the manner of scipy's ``OdeSolver``: :class:`Continuation` holds the loop; a subclass gives
its defining system and test functions (:mod:`cutterdyn.bifurcation.equilibria`, ``cycles`` and
``codim2``).
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

import numpy as np

__all__ = ["Continuation", "locate_zero", "null_tangent", "step_cap_scale"]


def step_cap_scale(n_states: int) -> float:
    """The factor on a cycle family's largest arclength step for a model of ``n_states`` states.

    The arclength spans every state, the period and the parameter: a step of ``ds_max`` changes
    each of n states' scaled values by about ds_max / sqrt(n + 2). The caps are set for up to
    five states (the paper's drive, AUTO's demos; factor 1); a larger model keeps that relative
    change per state, or its families take steps sqrt(n / 5) times shorter (AUTO's too: its
    arclength is the same sum over the states)."""
    return max(1.0, float(np.sqrt((n_states + 2) / 7.0)))


def null_tangent(M: np.ndarray, orient: np.ndarray | None = None, normalize: bool = True) -> np.ndarray:
    """The null vector of the (scaled) n x (n + 1) Jacobian ``M`` by SVD, oriented along ``orient``."""
    t = np.linalg.svd(M)[2][-1]
    if orient is not None and t @ orient < 0:
        t = -t
    return t / np.linalg.norm(t) if normalize else t


def locate_zero(test: Callable[[float], float], s1: float, psi0: float, psi1: float, s_tol: float,
                max_iter: int = 60, step_tol: float | None = None) -> float:
    """The zero of ``test(s)`` on ``(0, s1)``, where ``test(0) = psi0`` and ``test(s1) = psi1``
    have opposite signs (Illinois regula falsi; bisection where the secant stalls).

    ``test(s)`` is the test function at the point a step's corrector gives at ``s`` along the
    step (nan where there is none: the point is then moved toward the step's start). Returns
    the ``s`` of the zero, bracketed to ``s_tol``, or, with ``step_tol``, where two successive
    estimates are that close (the secant's superlinear convergence: AUTO's criterion, about half
    the evaluations of bracketing a fold of cycles to 1e-10 of the step).
    """
    a, b, fa, fb = 0.0, s1, psi0, psi1
    side = 0
    last = None
    for _ in range(max_iter):
        if abs(b - a) <= s_tol:
            break
        s = (a * fb - b * fa) / (fb - fa) if fb != fa else 0.5 * (a + b)
        if not (min(a, b) < s < max(a, b)):
            s = 0.5 * (a + b)
        if step_tol is not None and last is not None and abs(s - last) <= step_tol:
            return s
        last = s
        fs = test(s)
        for _ in range(8):  # no branch point there: move toward the earlier end, which is
            if np.isfinite(fs):
                break
            s = 0.5 * (a + s)
            fs = test(s)
        if not np.isfinite(fs):
            break
        if fs == 0.0:
            return s
        if np.sign(fs) == np.sign(fb):
            b, fb = s, fs
            if side == -1:
                fa *= 0.5
            side = -1
        else:
            a, fa = s, fs
            if side == 1:
                fb *= 0.5
            side = 1
    return (a * fb - b * fa) / (fb - fa) if fb != fa else 0.5 * (a + b)


class Continuation:
    """Follow one direction of a curve from its current point until an end rule holds.

    Class attributes a subclass sets: ``tests`` (the names of its test functions), the Newton
    settings ``max_iter``, ``rcond`` (None: the bordered system solved by LU; a number: by the
    SVD truncated there).

    Parameters
    ----------
    ds, ds_max, ds_min : float
        First, largest and smallest step, in scaled arclength.
    max_steps : int
        The step budget (a safety limit: reaching it ends the curve as incomplete).

    Notes
    -----
    A subclass holds its curve's current point and implements:

    - :meth:`step` — the predictor–corrector from the current point (its ``u``, tangent and
      scale), returning the new point (any object) or None when the step is refused;
    - :meth:`test_values` — the test functions at the current point and at a new one;
    - :meth:`locate` — a sign change of one test function inside the step, located;
    - :meth:`accept` — the new point and the points located inside the step, recorded;
    - :meth:`end` — why the curve ends at the new point ('' to go on);
    - :meth:`finish` — the curve's end, recorded with its note.

    and may override :meth:`changes`, :meth:`grow`, :meth:`exhausted` and the notes.
    """

    tests: Sequence[str] = ()
    max_iter: int = 20
    rcond: float | None = None

    def __init__(self, ds: float, ds_max: float, ds_min: float, max_steps: int):
        self.ds, self.ds_max, self.ds_min, self.max_steps = ds, ds_max, ds_min, max_steps

    # -- the loop -------------------------------------------------------------------
    def run(self) -> Any:
        """Take steps until an end rule, the step budget or an underflow ends the curve; return
        :meth:`finish`'s result."""
        step, attempts = self.ds, 0
        while True:
            if self.exhausted(attempts):
                return self.finish(self.budget_note(), False)
            attempts += 1
            new = self.step(step)
            if new is None:
                step /= 2
                if step < self.ds_min:
                    return self.finish(self.underflow_note(), False)
                continue
            before, after = self.test_values(None), self.test_values(new)
            hits = []
            for kind in self.tests:
                if self.changes(kind, before, after):
                    hit = self.locate(kind, new, step, before[kind], after[kind])
                    if hit is not None:
                        hits.append(hit)
            self.accept(new, hits)
            why = self.end(new)
            if why:
                return self.finish(why, True)
            step = self.grow(step, new)

    # -- the corrector ----------------------------------------------------------------
    def newton(self, u: np.ndarray, t: np.ndarray, sc: np.ndarray, s: float) -> Any:
        """The point at scaled arclength ``s`` from ``u`` along ``t``: Newton's method on the
        bordered system, with :meth:`system`, :meth:`bordered`, :meth:`admissible`,
        :meth:`converged`, :meth:`solution` and :meth:`unconverged` of the subclass."""
        v = u + s * t * sc
        for it in range(1, self.max_iter + 1):
            got = self.system(v)
            if got is None:
                return None
            F, D = got[0], got[1]
            G = np.concatenate([F, [t @ ((v - u) / sc) - s]])
            dv = sc * self.solve(self.bordered(D, t, sc), -G)
            v = v + dv
            if not self.admissible(v):
                return None
            if self.converged(dv, F, sc):
                return self.solution(v, it)
        return self.unconverged(v)

    def solve(self, M: np.ndarray, b: np.ndarray) -> np.ndarray:
        """The corrector's step from the bordered system ``M dv = b``: by LU where ``rcond`` is
        None (three times faster than the SVD at these sizes), by least squares where M is
        singular; by the SVD truncated at ``rcond`` where a subclass sets it."""
        if self.rcond is None:
            try:
                return np.linalg.solve(M, b)
            except np.linalg.LinAlgError:
                pass
        return np.linalg.lstsq(M, b, rcond=self.rcond)[0]

    def system(self, v: np.ndarray) -> tuple | None:
        """``(F(v), dF/du(v), ...)``, or None where it cannot be evaluated."""
        raise NotImplementedError

    def bordered(self, D: np.ndarray, t: np.ndarray, sc: np.ndarray) -> np.ndarray:
        """The bordered matrix of the corrector in scaled variables: ``[D sc; t]``."""
        M = np.empty((D.shape[0] + 1, D.shape[1]))
        M[:-1] = D * sc
        M[-1] = t
        return M

    def admissible(self, v: np.ndarray) -> bool:
        """Whether a Newton iterate may go on (a period must stay positive, say)."""
        return True

    def converged(self, dv: np.ndarray, F: np.ndarray, sc: np.ndarray) -> bool:
        """Whether the last Newton step was small enough."""
        raise NotImplementedError

    def solution(self, v: np.ndarray, iterations: int) -> Any:
        """The corrector's result at a converged ``v`` (None to refuse it)."""
        return v

    def unconverged(self, v: np.ndarray) -> Any:
        """The corrector's result when Newton ran out of iterations at ``v`` (None: failed)."""
        return None

    # -- step control and the subclass's curve ------------------------------------------
    def changes(self, kind: str, before: dict, after: dict) -> bool:
        """Whether the test function ``kind`` changes sign inside the step."""
        a, b = before[kind], after[kind]
        return bool(np.isfinite(a) and np.isfinite(b) and a * b < 0)

    def grow(self, step: float, new: Any) -> float:
        """The next step after an accepted one."""
        return min(step * 1.5, self.ds_max)

    def exhausted(self, attempts: int) -> bool:
        """Whether the step budget is spent (by default, by the attempts, refused ones included)."""
        return attempts >= self.max_steps

    def budget_note(self) -> str:
        return f"incomplete: max_steps = {self.max_steps} reached"

    def underflow_note(self) -> str:
        return "incomplete: step size underflow"

    def step(self, ds: float) -> Any:
        raise NotImplementedError

    def test_values(self, new: Any) -> dict:
        """The test functions at ``new``, or at the current point when ``new`` is None."""
        raise NotImplementedError

    def locate(self, kind: str, new: Any, ds: float, before: float, after: float) -> Any:
        raise NotImplementedError

    def accept(self, new: Any, hits: list) -> None:
        raise NotImplementedError

    def end(self, new: Any) -> str:
        raise NotImplementedError

    def finish(self, note: str, complete: bool) -> Any:
        raise NotImplementedError
