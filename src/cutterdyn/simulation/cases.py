"""The figure cases of one scenario: each case from its config entry, each simulated from its
deviation of the equilibrium (the compiled fixed-step RK4 integrator) and classified
(``<case>.csv``, ``summary.csv``)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from ..linear.equilibria import EquilibriumError, nearest_equilibrium
from ..linear.numeric import linear_model
from ..model.state_model import StateModel
from ..parameters import parameter_vector
from .batch import integrate_trajectory, stable_step
from .kernels.compiled import compiled_rhs
from .chaos import classify_chaos
from .outcomes import Outcome, classify, envelope_rate
from .trajectories import SimulationSettings, Trajectory

__all__ = ["Case", "build_cases", "CaseRunner", "SUMMARY_COLUMNS", "CHAOS_COLUMNS", "run_case", "trajectory_rows",
           "simulated_cycles"]

SUMMARY_COLUMNS = ("case", "figure", "variant", "system", "R", "Kc", "Kn", "outcome", "amplitude_omega1",
                   "period", "t_diverge", "envelope_rate", "amplitude_I_q", "amplitude_alpha", "amplitude_omega2",
                   "note")
#: The summary's columns where the chaos test is on (``simulation.chaos_test``).
CHAOS_COLUMNS = ("lyapunov_exponent", "lyapunov_stderr")


@dataclass(frozen=True)
class Case:
    """One figure case: system, gains, R, initial deviation, time span."""

    name: str
    figure: int | None
    system: str
    R: float
    Kc: float
    Kn: float
    x0: tuple
    t_end: float
    caption: str = ""

    @classmethod
    def from_config(cls, name: str, c: Mapping, n_states: int, default_t_end: float, n_extra: int = 0) -> "Case":
        """A case from its config entry; ``n_states`` counts the system's own states, and
        ``n_extra`` a controller law's, which start at their equilibrium (deviation 0)."""
        x0 = c["x0"]
        x0 = tuple([float(x0)] * n_states) if isinstance(x0, (int, float)) else tuple(float(v) for v in x0)
        if len(x0) != n_states:
            raise ValueError(f"case {name}: x0 has {len(x0)} entries, the {c['system']} system {n_states} states")
        x0 += (0.0,) * n_extra
        return cls(name=name, figure=c.get("figure"), system=c["system"], R=float(c["R"]),
                   Kc=float(c.get("Kc", 0.0)), Kn=float(c.get("Kn", 0.0)), x0=x0,
                   t_end=float(c.get("t_end", default_t_end)), caption=c.get("caption", ""))


def build_cases(simulation: Mapping, system_states: Mapping[str, int], extra_states: Mapping[str, int]
                ) -> dict[str, Case]:
    """The configured figure cases (the config's ``simulation`` section).

    ``system_states`` counts each system's own states, ``extra_states`` a controller law's,
    which start at their equilibrium (deviation 0).
    """
    t_end = float(simulation.get("t_end", 200.0))
    return {name: Case.from_config(name, c, system_states[c["system"]], t_end, extra_states[c["system"]])
            for name, c in simulation.get("cases", {}).items()}


class CaseRunner:
    """Simulate and classify the figure cases of one scenario (results cached).

    Parameters
    ----------
    models : mapping
        ``{(variant, system): StateModel}``.
    params : mapping
        The scenario's parameters.
    cases : mapping
        ``{name: Case}``.
    settings : SimulationSettings
    """

    def __init__(self, models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                 cases: Mapping[str, Case], settings: SimulationSettings):
        self.models = models
        self.params = dict(params)
        self.cases = dict(cases)
        self.settings = settings
        self._runs: dict = {}

    def vector(self, case: Case) -> np.ndarray:
        over = {"R": case.R}
        if case.system == "controlled":
            over.update(Kc=case.Kc, Kn=case.Kn)
        return parameter_vector(self.params, **over)

    def equilibrium(self, variant: str, case: Case) -> np.ndarray:
        """The equilibrium the case's deviations are taken from (the one nearest the origin)."""
        x = nearest_equilibrium(linear_model(self.models[(variant, case.system)]), self.vector(case))
        if x is None:
            raise EquilibriumError(f"case {case.name}: no equilibrium")
        return x

    def run(self, variant: str, name: str, scale: float = 1.0) -> tuple[Trajectory, Outcome]:
        """Simulate one case (initial deviation scaled by ``scale``) and classify it."""
        key = (variant, name, scale)
        if key not in self._runs:
            case = self.cases[name]
            self._runs[key] = run_case(self.models[(variant, case.system)], self.vector(case),
                                       self.equilibrium(variant, case), np.array(case.x0) * scale, case.t_end,
                                       self.settings)
        return self._runs[key]

    def summary_row(self, variant: str, name: str) -> dict:
        case = self.cases[name]
        traj, out = self.run(variant, name)
        row = {"case": name, "figure": case.figure, "variant": variant, "system": case.system, "R": case.R,
               "Kc": case.Kc, "Kn": case.Kn, "outcome": out.outcome, "period": out.period,
               "t_diverge": out.t_diverge, "envelope_rate": envelope_rate(traj, self.settings), "note": out.note}
        for s in ("I_q", "alpha", "omega1", "omega2"):
            row[f"amplitude_{s}"] = out.amplitude.get(s) if out.outcome == "limit_cycle" else None
        if self.settings.chaos_test:
            row.update(lyapunov_exponent=out.lyapunov, lyapunov_stderr=out.lyapunov_stderr)
        return row


def run_case(model: StateModel, p: np.ndarray, x_eq: np.ndarray, dx0: np.ndarray, t_end: float,
             settings: SimulationSettings) -> tuple[Trajectory, Outcome]:
    """Simulate one trajectory from ``x_eq + dx0`` (the compiled fixed-step RK4 integrator, its
    step kept stable near the equilibrium) and classify it, by its ``measured_state``; with
    ``settings.chaos_test``, an oscillating one is tested for chaos over its last half."""
    lm = linear_model(model)
    h = stable_step(lm.jacobian(x_eq, p), settings.h)
    traj = integrate_trajectory(compiled_rhs(model), x_eq + dx0, p, x_eq, t_end, h, settings.bound, settings.n_out)
    out = classify(traj, model.state_names, settings, model.measured_state)
    if settings.chaos_test:
        out = classify_chaos(out, lm, p, x_eq + traj.dx[:, -1], t_end / 2)
    return traj, out


def trajectory_rows(traj: Trajectory, state_names: Sequence[str], variant: str) -> list[dict]:
    """The rows of a case's ``<case>.csv``: time and each state's deviation, under one variant."""
    return [{"variant": variant, "t": float(tt), **{s: float(x) for s, x in zip(state_names, traj.dx[:, k])}}
            for k, tt in enumerate(traj.t)]


def simulated_cycles(summary: Sequence[Mapping], variant: str, system: str, Kc: float, Kn: float,
                     parameter: str, amplitude: str) -> list:
    """(case, parameter, amplitude) of each simulated figure case that ends on a limit cycle at
    these gains (``summary.csv`` rows, their continued parameter and amplitude under the keys
    ``parameter`` and ``amplitude``), for a diagram's overlay."""
    return [(s_["case"], float(s_[parameter]), float(s_[amplitude])) for s_ in summary
            if s_["variant"] == variant and s_["outcome"] == "limit_cycle" and s_.get("system") in (None, system)
            and s_[amplitude] not in ("", None)
            and np.isclose(float(s_.get("Kc") or 0.0), Kc) and np.isclose(float(s_.get("Kn") or 0.0), Kn)]
