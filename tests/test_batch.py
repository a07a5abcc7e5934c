"""Batched compiled integration against scipy, and the chi sweep's bookkeeping."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp
from scipy.interpolate import interp1d

from cutterdyn.simulation.kernels.compiled import compile_rhs
from cutterdyn.simulation.batch import integrate_batch, integrate_trajectory, stable_step
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.linear.equilibria import nearest_equilibrium
from cutterdyn.parameters import parameter_vector
from cutterdyn.model.state_model import StateModel
from cutterdyn.simulation.trajectories import SimulationSettings, simulate
from cutterdyn.simulation.outcomes import classify_statistics
from cutterdyn.claims.figure_sweep import holding_intervals
from cutterdyn.model.symbols import param, state



def hopf_model():
    x, y = state("omega1"), state("omega2")
    mu = param("R") - 0.07
    r2 = x**2 + y**2
    rhs = sp.Matrix([-state("I_q"), -2 * state("alpha"), mu * x - 2 * y - x * r2, 2 * x + mu * y - y * r2])
    return StateModel("derived", "controlled", rhs)


def test_compiled_rhs_equals_the_symbolic_model(derivation):
    m = derivation.models[("printed", "controlled")]
    f = compile_rhs(m)
    rng = np.random.default_rng(1)
    for _ in range(5):
        x, p = rng.normal(size=4), rng.uniform(0.5, 2.0, size=16)
        out = np.empty(4)
        f(x, p, out)
        exact = np.array(m.rhs.subs(dict(zip(m.states, x))).subs(dict(zip(m.parameters, p))), dtype=float).ravel()
        assert_allclose(out, exact, rtol=1e-12)


def test_batch_statistics_match_the_analytic_cycle_and_scipy(base_parameters):
    m = hopf_model()
    f = compile_rhs(m)
    Rs = np.array([0.05, 0.09, 0.16])
    P = np.array([parameter_vector(base_parameters, R=R) for R in Rs])
    X0 = np.tile([0.1, 0.1, 0.1, 0.1], (3, 1))
    st = integrate_batch(f, X0, P, np.zeros((3, 4)), 150.0, 1e3, 0.25, 2)
    settings = SimulationSettings()
    outcomes = [classify_statistics(st.t_diverge[k], st.size0[k], st.r1[k], st.r2[k], st.amp1[k], st.amp2[k],
                                    st.amp_measured[k], st.period[k], settings)[0] for k in range(3)]
    assert outcomes == ["decays", "limit_cycle", "limit_cycle"]
    assert_allclose(st.amp_measured[1:], np.sqrt(Rs[1:] - 0.07), rtol=2e-3)  # the cycle has not quite settled
    assert_allclose(st.period[1:], np.pi, rtol=1e-4)
    # The largest deviation in the last window, against scipy at tight tolerance.
    def f_py(t, x):
        g = 0.02 - (x[2] ** 2 + x[3] ** 2)
        return np.array([-x[0], -2 * x[1], g * x[2] - 2 * x[3], 2 * x[2] + g * x[3]])

    sol = solve_ivp(f_py, (0, 150.0), X0[1], method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True)
    window = sol.sol(np.linspace(112.5, 150.0, 20001))
    assert_allclose(st.r2[1], np.max(np.abs(window)), rtol=1e-4)


def test_batch_divergence_stops_at_the_bound(base_parameters):
    x = state("omega1")
    rhs = sp.Matrix([-state("I_q"), -state("alpha"), x, -state("omega2")])
    f = compile_rhs(StateModel("derived", "controlled", rhs))
    st = integrate_batch(f, np.array([[0, 0, 0.1, 0]]), parameter_vector(base_parameters)[None, :], np.zeros((1, 4)),
                         1e4, 50.0, 0.25, 2)
    # Located on the step's interpolant, not at its end.
    assert_allclose(st.t_diverge[0], np.log(500.0), atol=2e-3)


def test_batch_tolerance_is_checked(base_parameters):
    m = hopf_model()
    f = compile_rhs(m)
    with pytest.raises(ValueError, match="rtol = 0.0 must lie in"):
        integrate_batch(f, np.zeros((1, 4)), parameter_vector(base_parameters)[None, :], np.zeros((1, 4)), 1.0, 1e3, 0.25, 2,
                        rtol=0.0)


def test_holding_intervals():
    chi = np.array([-2.0, -1.0, 0.0, 1.0, 2.0, 3.0])
    assert holding_intervals(chi, np.array([1, 1, 0, 1, 0, 1], bool)) == [[-2.0, -1.0], [1.0, 1.0], [3.0, 3.0]]
    assert holding_intervals(chi, np.zeros(6, bool)) == []


def test_figure_case_trajectory_matches_scipy_on_the_printed_model(base_parameters, derivation):
    # The figure cases run on the compiled RK4 integrator; solve_ivp (DOP853, tight
    # tolerances) is the independent reference, on the paper's Fig 9 setting.
    m = derivation.models[("printed", "controlled")]
    params = dict(base_parameters, R=0.0566, Kc=1.5, Kn=0.0, C=-9.87, gamma=-262.0, K=3975.0, J1=198.5, J2=198.8, chi=10.0)
    p = parameter_vector(params)
    lm = LinearModel(m)
    x_eq = nearest_equilibrium(lm, p)
    h = stable_step(lm.jacobian(x_eq, p), 0.002)
    rk4 = integrate_trajectory(compile_rhs(m), x_eq + 0.7, p, x_eq, 60.0, h, 1e3, 3000)
    ref = simulate(lambda x: lm.rhs(x, p), x_eq, np.full(4, 0.7), 60.0, SimulationSettings(rtol=1e-11, atol=1e-12))
    ref_at = interp1d(ref.t, ref.dx, kind="cubic")(rk4.t[rk4.t <= ref.t[-1]])
    assert_allclose(rk4.dx[:, : ref_at.shape[1]], ref_at, atol=1e-6 * np.max(np.abs(ref.dx)))


@pytest.mark.slow
def test_compile_kernels_fills_the_cache_the_jobs_load_from(tmp_path):
    """The compile_kernels job's function: every model-independent kernel compiled into the
    cache folder, under the module name it reports (a later job loads that module)."""
    env = dict(os.environ, CUTTERDYN_CACHE=str(tmp_path))
    code = "import json; from cutterdyn.simulation.kernels.compiled import compile_kernels; print(json.dumps(compile_kernels()))"
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    modules = json.loads(proc.stdout)
    assert set(modules) == {"kernels", "shooting", "collocation"}
    compiled = {p.name.split(".")[0] + "." + p.name.split(".")[1].split("-")[0]
                for p in (tmp_path / "__pycache__").glob("*.nbi")}
    assert {f"{modules['kernels']}.trajectory", f"{modules['kernels']}.integrate_adaptive",
            f"{modules['shooting']}.shoot", f"{modules['collocation']}.assemble",
            f"{modules['collocation']}.condense", f"{modules['collocation']}.cyclic_factor"} <= compiled
    for name in modules.values():
        assert (tmp_path / f"{name}.py").is_file()


def test_states_and_parameters_named_as_the_kernels_own_variables_compile_and_agree():
    """A configured model may name a state x or out, or a parameter p or c_0: the generated
    kernels rename them, and give what the model's lambdified equations give."""
    from cutterdyn.model.configured import configured_model, configured_parameters
    from cutterdyn.simulation.kernels.compiled import compile_rhs, compile_variational

    spec = {"states": ["x", "out", "J"], "parameters": {"p": 0.7, "c_0": 2.0, "lambda_": 0.3},
            "equations": {"x": "-p*x + out*J", "out": "c_0*x - out - x*J", "J": "x*out - lambda_*J"}}
    m = configured_model("m", spec)
    p = configured_parameters(m, spec["parameters"], {}, "test")
    x = np.array([0.3, -1.2, 2.5])
    out = np.empty(3)
    compile_rhs(m)(x, p, out)
    assert_allclose(out, m.lambdify()(x, p), rtol=1e-14)
    y = np.concatenate([x, np.eye(3).ravel(), np.zeros(3)])
    dy = np.empty(y.size)
    compile_variational(m)(y, p, dy)
    J = np.array(m.jacobian().subs(dict(zip(m.states, x))).subs(dict(zip(m.parameters, p))), dtype=float)
    assert_allclose(dy[3:12].reshape(3, 3), J, rtol=1e-14)
