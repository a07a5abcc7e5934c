"""The largest Lyapunov exponent against known values: the Lorenz attractor's, a stable
equilibrium's (the largest real part of its eigenvalues), and the chaos Li et al. (2002) report."""

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cutterdyn.linear.numeric import LinearModel
from cutterdyn.model.configured import configured_model, configured_parameters
from cutterdyn.simulation.chaos import largest_lyapunov_exponent

LORENZ = {"states": ["x", "y", "z"], "parameters": {"sigma": 10.0, "rho": 28.0, "beta": 8 / 3},
          "equations": {"x": "sigma*(y - x)", "y": "x*(rho - z) - y", "z": "x*y - beta*z"}}
LI = {"states": ["i_d", "i_q", "omega"], "parameters": {"sigma": 5.46, "gamma": 20.0},
      "equations": {"i_d": "-i_d + omega*i_q", "i_q": "-i_q - omega*i_d + gamma*omega",
                    "omega": "sigma*(i_q - omega)"}}


def _system(spec, **values):
    m = configured_model("m", spec)
    return LinearModel(m), configured_parameters(m, spec["parameters"], values, "test")


@pytest.mark.slow
def test_the_lorenz_attractors_exponent_is_its_known_value():
    """λ1 = 0.9056 at (10, 28, 8/3) (Sprott, Chaos and Time-Series Analysis, 2003)."""
    lm, p = _system(LORENZ)
    r = largest_lyapunov_exponent(lm, p, [1.0, 1.0, 1.0], 50.0, 300.0)
    assert r.chaotic
    assert abs(r.value - 0.9056) < max(3 * r.stderr, 0.02)


def test_a_stable_equilibrium_has_the_largest_real_part_of_its_eigenvalues():
    lm, p = _system(LI, gamma=10.0)
    w = np.sqrt(9.0)
    x_eq = np.array([w * w, w, w])
    expected = np.max(np.linalg.eigvals(lm.jacobian(x_eq, p)).real)
    r = largest_lyapunov_exponent(lm, p, [8.0, 3.0, 3.0], 50.0, 100.0)
    assert not r.chaotic
    assert_allclose(r.value, expected, rtol=2e-2)


def test_li2002_is_chaotic_at_gamma_20():
    lm, p = _system(LI)
    r = largest_lyapunov_exponent(lm, p, [20.0, 0.01, 3.0], 50.0, 200.0)
    assert r.chaotic and r.value > 3 * r.stderr


VAN_DER_POL = {"states": ["x", "y"], "parameters": {"mu": 1.0},
               "equations": {"x": "y", "y": "mu*(1 - x**2)*y - x"}}


def _case(spec, x_eq, dx0, t_end, chaos_test=True):
    from cutterdyn.simulation.cases import run_case
    from cutterdyn.simulation.trajectories import SimulationSettings

    m = configured_model("m", spec)
    p = configured_parameters(m, spec["parameters"], {}, "test")
    settings = SimulationSettings(h=0.002, bound=1e3, chaos_test=chaos_test)
    return run_case(m, p, np.array(x_eq, float), np.array(dx0, float), t_end, settings)[1]


def test_the_classifier_says_chaotic_for_the_lorenz_attractor_and_not_without_the_test():
    out = _case(LORENZ, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], 200.0)
    assert out.outcome == "chaotic" and out.lyapunov > 3 * out.lyapunov_stderr
    assert abs(out.lyapunov - 0.9056) < max(3 * out.lyapunov_stderr, 0.05)
    plain = _case(LORENZ, [0.0, 0.0, 0.0], [1.0, 1.0, 1.0], 200.0, chaos_test=False)
    assert plain.outcome != "chaotic" and plain.lyapunov is None


def test_a_stable_limit_cycle_stays_a_limit_cycle_with_an_exponent_near_zero():
    """Van der Pol (mu = 1): the cycle of amplitude 2.0086 in x; its largest exponent is 0 (the
    phase direction), within its error."""
    out = _case(VAN_DER_POL, [0.0, 0.0], [0.1, 0.0], 200.0)
    assert out.outcome == "limit_cycle"
    assert_allclose(out.amplitude["x"], 2.0086, rtol=2e-3)
    assert abs(out.lyapunov) < max(3 * out.lyapunov_stderr, 1e-2)


def test_a_span_too_short_to_decide_says_so_and_a_slow_decay_stays_a_decay():
    """Lorenz from C+ over 40 s: its window maxima fluctuate, the last one smaller, and λ1 is
    positive but not by three standard errors: neither 'decays' nor 'chaotic', but the span
    cannot decide (issue 47). A focus decaying at rate 0.01 over the same span is still
    decaying at its end, and keeps 'decays' with λ1 its rate."""
    b = 8 / 3
    c = math.sqrt(b * 27.0)
    out = _case(LORENZ, [c, c, 27.0], [1.0, 1.0, 1.0], 40.0)
    assert out.outcome == "other" and "a longer t_end decides" in out.note and out.lyapunov > 0, out
    focus = {"states": ["x", "y"], "parameters": {"a": -0.01}, "equations": {"x": "a*x - y", "y": "x + a*y"}}
    slow = _case(focus, [0.0, 0.0], [1.0, 0.0], 40.0)
    assert slow.outcome == "decays" and slow.note.startswith("still decaying"), slow
    assert_allclose(slow.lyapunov, -0.01, atol=3 * slow.lyapunov_stderr + 1e-3)
