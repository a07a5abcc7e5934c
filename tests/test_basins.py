"""The basin map on an analytic bistable system, with the unstable cycle overlaid."""

import json

import numpy as np
import pytest
import sympy as sp

from cutterdyn.bifurcation.cycles import CycleSettings
from cutterdyn.bifurcation.hopf_cycles import branch_from_hopf
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.parameters import parameter_vector
from cutterdyn.nonlinear.lyapunov import MultilinearForms
from cutterdyn.model.state_model import StateModel
from cutterdyn.stages.basins import run_basins
from cutterdyn.model.symbols import param, state



@pytest.mark.slow
def test_bistable_slice_has_both_outcomes_and_the_unstable_cycle(base_parameters, tmp_path):
    """mu = 10 (R - 0.1), r' = mu r + r^3 - r^5: at R = 0.09 (mu = -0.1) the origin is stable,
    an unstable cycle at r^2 = (1 - sqrt(0.6))/2 separates it from a stable one at (1 + sqrt(0.6))/2."""
    x, y = state("omega1"), state("omega2")
    r2 = x**2 + y**2
    g = 10 * (param("R") - 0.1) + r2 - r2**2
    rhs = sp.Matrix([-state("I_q"), -2 * state("alpha"), g * x - 2 * y, 2 * x + g * y])
    model = StateModel("derived", "controlled", rhs)
    lm = LinearModel(model)
    branch, _ = branch_from_hopf(lm, MultilinearForms(model), parameter_vector(base_parameters), 0.1, 2.0, np.zeros(4),
                                 R_range=(0.0, 0.2), settings=CycleSettings(amplitude_max=10.0), seed_amplitude=0.1)
    rows = [{"variant": "derived", "branch": "PO1", "kind": "cycle", "R": p.R, "period": p.T,
             **{f"x0_{s}": v for s, v in zip(model.state_names, p.x0)}} for p in branch.points]
    simulation = {"t_end": 60.0, "cases": {"bi": {"system": "controlled", "R": 0.09, "x0": 0.1}}}
    out = {k: str(tmp_path / f"b.{k}") for k in ("csv", "json", "png", "svg")}
    run_basins({("derived", "controlled"): model}, base_parameters, "derived", simulation,
               {"case": "bi", "n": 15, "extent": 0.8, "h": 0.005}, rows, out)
    info = json.loads((tmp_path / "b.json").read_text())
    assert info["counts"].get("decays", 0) > 0 and info["counts"].get("limit_cycle", 0) > 0
    # Both cycles at R = 0.09 are found on the branch and overlaid; the small one unstable.
    assert info["cycles_overlaid"] == 2
    assert sorted(info["cycle_stability"]) == [False, True]


def test_a_configured_models_basins_are_told_by_its_own_measured_state():
    """The same bistable r-dynamics as a configured model with states u, v (no omega1): from
    r = 0.1, inside the unstable cycle (r = 0.47 at mu = -0.1), it decays; from r = 0.8 it
    settles on the stable cycle (r = 0.94)."""
    from cutterdyn.model.configured import configured_model
    from cutterdyn.simulation.basins import BasinSlice, basin_outcomes
    from cutterdyn.simulation.trajectories import SimulationSettings

    g = "(mu + (u**2 + v**2) - (u**2 + v**2)**2)"
    spec = {"states": ["u", "v"], "parameters": {"mu": -0.1}, "measured_state": "v",
            "equations": {"u": f"{g}*u - 2*v", "v": f"2*u + {g}*v"}}
    model = configured_model("bistable", spec)
    e1, e2 = np.eye(2)
    sl = BasinSlice(x_eq=np.zeros(2), d1=e1, d2=e2, a=np.array([0.1, 0.8]), b=np.array([0.0]))
    p = np.array([-0.1])
    assert model.measured_index == 1
    out = basin_outcomes(model, p, sl, 200.0, SimulationSettings(), 1e-8)
    assert out == ["decays", "limit_cycle"]
