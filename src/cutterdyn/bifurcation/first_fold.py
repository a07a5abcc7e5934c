"""The first fold of the cycles born at a Hopf point, located cheaply: the bistable interval at
a subcritical onset.

At a subcritical Hopf point (l1 > 0, eq (36)) of an equilibrium that is stable for R > R0 the
cycles born there are unstable and lie at R > R0. Where their branch folds back (a fold of
cycles, LPC, at R_LPC) into stable cycles, a stable equilibrium and a stable cycle coexist for
R0 < R < R_LPC: the bistable interval of the design chart
(:mod:`cutterdyn.bifurcation.chart`).

The continuation engine follows a whole branch with every test function, special point and end
(:func:`cutterdyn.bifurcation.hopf_cycles.branch_from_hopf`); a parameter study needs the first
fold only, at thousands of parameter points. Here the same engine follows the same branch from
the same seed (:func:`cutterdyn.bifurcation.hopf_cycles.first_cycle`), watching the fold's test
function alone and ending at the first fold (:class:`FirstFoldContinuation`), with settings
for speed (:data:`FOLD_SETTINGS`: integration to 1e-8, long steps). The branch's other ends
(the R range, the amplitude and period bounds, a homoclinic orbit) end the search with no fold;
a bound ends it at the first step past it, unlocated.
A test checks the fold against the engine's at its default settings.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..linear.numeric import LinearModel
from ..nonlinear.lyapunov import MultilinearForms, first_lyapunov
from ..parameters import with_continued
from .cycles import CycleBranch, CycleContinuation, CycleSettings, continue_cycles
from .hopf_cycles import first_cycle, start_direction
from .shooting import ShootingProblem

__all__ = ["FOLD_SETTINGS", "FirstFold", "FirstFoldContinuation", "find_first_fold"]

#: The engine's settings for a fold search: integration to 1e-8 (R_LPC to about 1e-8 relative),
#: steps up to twice the scaled size with the amplitude doubling, Newton to 1e-7 (quadratic
#: convergence leaves the point far more accurate).
FOLD_SETTINGS = CycleSettings(ds=0.2, ds_max=2.0, max_turn=0.5, max_jump=1.0, newton_tol=1e-7, rtol=1e-8,
                              atol=1e-10, max_steps=200)

FOLD = "the first fold of cycles"


@dataclass(frozen=True)
class FirstFold:
    """The outcome of a fold search.

    Attributes
    ----------
    end : str
        ``fold`` (located); ``supercritical`` (l1 < 0: the cycles are born at R < R0, on the
        equilibrium's unstable side, and none is followed); ``no fold`` (the branch ended first:
        ``note`` says how, the engine's end); ``not converged`` (the first cycle or the branch
        could not be followed: ``note``).
    R : float
        The fold's R (nan unless ``end == "fold"``).
    stable_beyond : bool
        The cycles just past the fold are stable (then R0 < R < R_LPC is bistable).
    note : str
    """

    end: str
    R: float = float("nan")
    stable_beyond: bool = False
    note: str = ""

    @property
    def bistable(self) -> bool:
        """A fold into stable cycles."""
        return self.end == "fold" and self.stable_beyond


class FirstFoldContinuation(CycleContinuation):
    """The cycle continuation with the fold's test function alone, ending at the first fold."""

    tests = ("LPC",)
    # Past a bound with no fold in the step (the step's tests ran before its end), the search is
    # over: where the branch crosses the bound, which the engine locates along the step (a third
    # of a search that ends there), does not change the outcome.
    locate_bounds = False

    def end(self, new) -> str:
        if any(sp.type == "LPC" for sp in self.br.special):
            return FOLD
        return super().end(new)


def find_first_fold(lm: LinearModel, forms: MultilinearForms, p: np.ndarray, R0: float, omega0: float,
                    x_eq: np.ndarray, R_range: tuple[float, float], settings: CycleSettings = FOLD_SETTINGS
                    ) -> FirstFold:
    """The first fold of the cycles born at the Hopf point (R0, ω0, x_eq) of ``x' = f(x; p)``
    whose equilibrium is stable for R > R0 (see the module docstring).

    Parameters
    ----------
    lm : LinearModel
    forms : MultilinearForms
        The system's, for the normal-form seed.
    p : array
        Parameters (R is replaced).
    R0, omega0 : float
    x_eq : array
    R_range : (float, float)
        The branch ends without a fold where R leaves it.
    settings : CycleSettings
    """
    if first_lyapunov(*forms.at(x_eq, with_continued(p, R0)), omega0).real <= 0:
        return FirstFold("supercritical")
    problem = ShootingProblem(lm, p, rtol=settings.rtol, atol=settings.atol, bound=10 * settings.amplitude_max)
    amplitude = 1.0
    for _ in range(5):
        first, seed, _ = first_cycle(lm, forms, problem, R0, omega0, x_eq, amplitude)
        if first is None:
            return FirstFold("not converged", note="the first cycle did not converge")
        floor, t = start_direction(first, x_eq, R0)
        if t[-1] > 0:
            break
        # Heading away from the Hopf point R falls: the seed lies past a fold already (near a
        # Bautin point the fold sits at small amplitude). A smaller seed.
        amplitude = seed["amplitude"] / 4
    else:
        return FirstFold("not converged", note="every seed lies past a fold")
    br = continue_cycles(problem, first, t, R_range=R_range, settings=settings, hopf_period=2 * np.pi / omega0,
                         amplitude_floor=floor, i_measured=lm.model.measured_index, kind=FirstFoldContinuation)
    return _outcome(br)


def _outcome(br: CycleBranch) -> FirstFold:
    """The fold search's outcome from the branch the engine followed."""
    lpc = next((sp for sp in br.special if sp.type == "LPC"), None)
    if lpc is None:
        return FirstFold("no fold" if br.complete else "not converged", note=br.end)
    k = next(i for i, pt in enumerate(br.points) if pt.special and pt.R == lpc.R)
    beyond = br.points[k + 1] if k + 1 < len(br.points) else None
    return FirstFold("fold", R=float(lpc.R), stable_beyond=bool(beyond is not None and beyond.stable), note=br.end)
