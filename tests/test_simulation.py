"""Simulation and outcome classification against trajectories known in closed form."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from cutterdyn.simulation.cases import Case
from cutterdyn.simulation.trajectories import SimulationSettings, simulate
from cutterdyn.simulation.outcomes import classify

NAMES = ("I_q", "alpha", "omega1", "omega2")
S = SimulationSettings(n_out=20000)


def hopf(mu, w=2.0, s=-1.0):
    """Stable states I_q, alpha; the (omega1, omega2) plane has r' = mu r + s r^3."""
    def f(x):
        r2 = x[2] ** 2 + x[3] ** 2
        return np.array([-x[0], -2 * x[1], mu * x[2] - w * x[3] + s * x[2] * r2,
                         w * x[2] + mu * x[3] + s * x[3] * r2])
    return f


def test_stable_focus_decays():
    traj = simulate(hopf(-0.5), np.zeros(4), [0.1] * 4, 40.0, S)
    assert classify(traj, NAMES, S, "omega1").outcome == "decays"


def test_limit_cycle_amplitude_and_period():
    mu, w = 0.25, 2.0
    traj = simulate(hopf(mu, w), np.zeros(4), [0.1] * 4, 120.0, S)
    out = classify(traj, NAMES, S, "omega1")
    assert out.outcome == "limit_cycle"
    assert_allclose(out.amplitude["omega1"], np.sqrt(mu), rtol=1e-3)
    assert_allclose(out.period, 2 * np.pi / w, rtol=1e-4)


def test_divergence_stops_at_the_bound_by_an_event():
    """x' = x from 0.1 reaches the bound B at t = ln(B / 0.1), never overflowing."""
    settings = SimulationSettings(bound=50.0)
    f = lambda x: np.array([x[0], -x[1], -x[2], -x[3]])  # noqa: E731
    traj = simulate(f, np.zeros(4), [0.1, 0.0, 0.0, 0.0], 1e6, settings)
    out = classify(traj, NAMES, settings, "omega1")
    assert out.outcome == "diverges"
    assert_allclose(out.t_diverge, np.log(50.0 / 0.1), rtol=1e-6)
    assert traj.t[-1] == pytest.approx(out.t_diverge)


def test_finite_time_blow_up_is_caught():
    """x' = x^2 blows up at t = 1/x0: the event stops it first."""
    f = lambda x: np.array([x[0] ** 2, -x[1], -x[2], -x[3]])  # noqa: E731
    traj = simulate(f, np.zeros(4), [1.0, 0, 0, 0], 10.0, SimulationSettings(bound=1e3))
    assert classify(traj, NAMES, S, "omega1").outcome == "diverges"
    assert traj.t_diverge == pytest.approx(1.0 - 1e-3, rel=1e-4)


def test_slow_growth_below_the_bound_is_other():
    traj = simulate(hopf(0.02, s=0.0), np.zeros(4), [0.0, 0.0, 0.1, 0.0], 100.0, S)
    out = classify(traj, NAMES, S, "omega1")
    assert out.outcome == "other" and "growing" in out.note


def test_deviations_are_about_the_equilibrium():
    x_eq = np.array([1.0, 2.0, 3.0, 4.0])
    f0 = hopf(-0.5)
    traj = simulate(lambda x: f0(x - x_eq), x_eq, [0.1] * 4, 1.0, S)
    assert_allclose(traj.dx[:, 0], [0.1] * 4)


def test_case_initial_condition_expansion():
    c = Case.from_config("f", {"system": "controlled", "R": 0.05, "x0": 0.7}, 4, 10.0)
    assert c.x0 == (0.7,) * 4 and c.t_end == 10.0
    with pytest.raises(ValueError, match="x0 has 3 entries"):
        Case.from_config("f", {"system": "controlled", "R": 0.05, "x0": [1, 2, 3]}, 4, 10.0)


def test_a_steady_cycle_too_slow_for_the_window_says_a_longer_span_decides():
    """The cycle r = sqrt(mu) of period pi reached early, but a span whose last window holds
    under two periods cannot time it: not a limit cycle yet, not 'growing' either; the span
    that holds enough periods is the limit cycle of amplitude sqrt(mu)."""
    mu = 0.5
    short = classify(simulate(hopf(mu), np.zeros(4), [0.0, 0.0, 0.5, 0.5], 20.0, S), NAMES, S, "omega1")
    assert short.outcome == "other" and "longer t_end decides" in short.note and "growing" not in short.note
    assert_allclose(short.amplitude["omega1"], np.sqrt(mu), rtol=1e-3)
    long = classify(simulate(hopf(mu), np.zeros(4), [0.0, 0.0, 0.5, 0.5], 80.0, S), NAMES, S, "omega1")
    assert long.outcome == "limit_cycle"
    assert_allclose(long.amplitude["omega1"], np.sqrt(mu), rtol=1e-3)
