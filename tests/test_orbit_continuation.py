"""Branches of cycles by collocation against closed forms: special points where they are known
exactly, the branches switched at them, and the ends a branch reaches."""

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.optimize import brentq

from cutterdyn.bifurcation.cycles import CycleSettings
from cutterdyn.bifurcation.orbit_ends import HALVED, LOOP
from cutterdyn.bifurcation.picture import bifurcation_picture
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.model.configured import configured_model
from cutterdyn.nonlinear.lyapunov import MultilinearForms


def _picture(states, equations, lam_range, settings=CycleSettings(), **parameters):
    spec = {"states": states, "parameters": {"lam": lam_range[0], **parameters},
            "equations": dict(zip(states, equations))}
    model = configured_model("t", spec)
    lm = LinearModel(model)
    p = np.array([lam_range[0], *parameters.values()])
    return bifurcation_picture(lm, MultilinearForms(model), p, lam_range, settings, seeds=[np.zeros(len(states))])


def _points(branch, kind):
    return [sp for sp in branch.special if sp.type == kind]


def test_a_pitchfork_of_cycles_is_located_and_the_other_family_followed():
    """The circle r^2 = lam of (x, y); z' = z (r^2 - 1/2) - z^3 is transversally unstable past
    lam = 1/2, where the cycles with z^2 = lam - 1/2 branch off: a BPC at 1/2 exactly, period 2 pi."""
    pic = _picture(["x", "y", "z"], ["x*(lam - x**2 - y**2) - y", "x + y*(lam - x**2 - y**2)",
                                    "z*(x**2 + y**2 - 0.5) - z**3"], (-0.2, 1.0))
    first, other = pic.cycles
    (bpc,) = _points(first, "BPC")
    assert_allclose([bpc.R, bpc.period], [0.5, 2 * np.pi], rtol=1e-8)
    assert not _points(first, "LPC") and not _points(first, "PD")
    assert pic.origins[other.id] == {"switch": "BPC", "from_branch": first.id, "R": bpc.R, "period": bpc.period}
    # The new family, both ways from the branch point: z on its cycles is z^2 = lam - 1/2, constant.
    zs = np.array([pt.center[2] for pt in other.points])
    lam = np.array([pt.R for pt in other.points])
    assert zs.min() < -0.5 and zs.max() > 0.5
    assert_allclose(zs ** 2, lam - 0.5, atol=1e-7)
    assert other.complete and all(sp.type == "END" for sp in other.special)
    assert all(pt.stable for pt in other.points if pt.R > 0.51)
    assert not any(pt.stable for pt in first.points if pt.R > 0.51)


def test_a_family_through_two_branch_points_closes_on_itself():
    """z' = z (1/4 - lam^2) - z^3 on the circle r^2 = lam + 1: the cycles with z^2 = 1/4 - lam^2 form
    a closed loop through the branch points of cycles at lam = -1/2 and 1/2, followed once round
    from the first and ended there (followed on, round and round until the step budget)."""
    pic = _picture(["x", "y", "z"], ["x*(lam + 1 - x**2 - y**2) - y", "x + y*(lam + 1 - x**2 - y**2)",
                                    "z*(0.25 - lam**2) - z**3"], (-1.2, 1.0))
    first, loop = pic.cycles
    assert_allclose([sp.R for sp in _points(first, "BPC")], [-0.5, 0.5], atol=1e-9)
    assert loop.complete and loop.end.startswith(LOOP) and [sp.type for sp in loop.special] == ["END"]
    assert_allclose(loop.points[-1].R, -0.5, atol=1e-9)
    zs, lam = np.array([pt.center[2] for pt in loop.points]), np.array([pt.R for pt in loop.points])
    assert_allclose(zs ** 2, 0.25 - lam ** 2, atol=1e-7)
    assert zs.min() < -0.49 and zs.max() > 0.49 and lam.max() > 0.5 - 1e-6 and len(lam) < 400


def test_a_period_doubling_is_located_and_the_doubled_family_followed():
    """A cycle whose transverse plane turns half a revolution per period (a Möbius band): in the
    turning frame its transverse exponents are lam +- sqrt(r^2 - 1/4), r^2 = lam + 1 on the cycle,
    and the multipliers -exp(2 pi (lam +- ...)): one passes -1 at lam = -1/2 exactly."""
    pic = _picture(["x", "y", "u", "v"],
                   ["x*(lam + 1 - x**2 - y**2) - y", "x + y*(lam + 1 - x**2 - y**2)",
                    "(lam + x)*u + y*v - (u**2 + v**2)*u", "y*u + (lam - x)*v - (u**2 + v**2)*v"], (-1.5, 0.0))
    first, doubled = pic.cycles
    (pd,) = _points(first, "PD")
    assert_allclose([pd.R, pd.period], [-0.5, 2 * np.pi], rtol=1e-8)
    assert pic.origins[doubled.id]["switch"] == "PD"
    assert not [sp for sp in doubled.special if sp.type != "END"]
    assert_allclose([pt.T for pt in doubled.points], 4 * np.pi, rtol=1e-8)
    grown = [pt for pt in doubled.points if pt.R > -0.45]
    assert grown and all(pt.amplitude[2] > 0.05 and pt.stable for pt in grown)
    assert doubled.special[-1].note == "left the lam range"


def test_a_doubled_family_joining_two_period_doublings_ends_on_the_second():
    """The Möbius band of the test above with the transverse exponent c0 - lam^2 + sqrt(lam + 3/4)
    positive between its two roots only (c0 = -0.6): the doubled family born at one period doubling
    halves back onto the parent's cycle at the other, where it ends (followed on, it would run round
    the loop of its two phases until the step budget). In the turning frame its orbit is a fixed
    point of size u^2 + v^2 = the exponent."""
    pic = _picture(["x", "y", "u", "v"],
                   ["x*(lam + 1 - x**2 - y**2) - y", "x + y*(lam + 1 - x**2 - y**2)",
                    "(c0 - lam**2 + x)*u + y*v - (u**2 + v**2)*u", "y*u + (c0 - lam**2 - x)*v - (u**2 + v**2)*v"],
                   (-1.5, 1.5), c0=-0.6)

    def exponent(lam):
        return -0.6 - lam ** 2 + np.sqrt(lam + 0.75)

    roots = [brentq(exponent, -0.7, 0.2), brentq(exponent, 0.2, 1.4)]
    first, doubled = pic.cycles
    assert_allclose([sp.R for sp in _points(first, "PD")], roots, rtol=1e-8)
    assert pic.origins[doubled.id]["switch"] == "PD" and pic.origins[doubled.id]["ends_at"]["R"] == _points(first, "PD")[1].R
    assert doubled.complete and [sp.type for sp in doubled.special] == ["END"]
    assert doubled.end == f"{HALVED} of {first.id} at lam = {_points(first, 'PD')[1].R:.10g}"
    assert_allclose(doubled.points[-1].R, roots[1], rtol=1e-8)
    lam = np.array([pt.R for pt in doubled.points])
    assert np.all((lam > roots[0] - 1e-9) & (lam < roots[1] + 1e-9)) and len(lam) < 200
    for pt in doubled.points:
        assert_allclose(pt.amplitude[2] ** 2, exponent(pt.R), atol=1e-7)
        assert_allclose(pt.T, 4 * np.pi, rtol=1e-8)


def test_a_family_joining_two_hopf_points_ends_on_the_second():
    """r^2 = lam (1 - lam): born at lam = 0, it shrinks back to an equilibrium at lam = 1, the
    branch that point would start; the picture follows it once."""
    pic = _picture(["x", "y"], ["x*(lam*(1 - lam) - x**2 - y**2) - 2*y", "2*x + y*(lam*(1 - lam) - x**2 - y**2)"],
                   (-0.5, 1.5))
    (br,) = pic.cycles
    assert br.end.startswith("arrival at the Hopf point") and br.complete
    assert_allclose(sorted([pic.origins[br.id]["R"], pic.origins[br.id]["ends_at"]["R"]]), [0.0, 1.0], atol=1e-12)
    assert_allclose(br.points[-1].R, pic.origins[br.id]["ends_at"]["R"], atol=1e-5)
    for pt in br.points:
        assert_allclose(pt.amplitude[0] ** 2, pt.R * (1 - pt.R), atol=1e-8)


def test_a_shrinking_cycle_arrives_in_steps_that_do_not_shrink_with_it():
    """The family of r^2 = lam (1 - lam) about an equilibrium that drifts, x = 3 lam: below a tenth
    of its largest size the cycle is stepped in units that stop shrinking (ARRIVAL_FLOOR), so it
    arrives in a few steps (17 when sized by its own swing, which approaches the Hopf point
    geometrically), and the drift does not carry a step past the arrival."""
    pic = _picture(["x", "y"], ["(x - 3*lam)*(lam*(1 - lam) - (x - 3*lam)**2 - y**2) - 2*y",
                                "2*(x - 3*lam) + y*(lam*(1 - lam) - (x - 3*lam)**2 - y**2)"], (-0.5, 1.5))
    (br,) = pic.cycles
    assert br.end.startswith("arrival at the Hopf point") and br.complete
    assert_allclose(br.points[-1].R, pic.origins[br.id]["ends_at"]["R"], atol=1e-5)
    a = np.array([pt.amplitude[0] for pt in br.points])
    tail = a[int(np.argmax(a)):] < 0.1 * a.max()
    assert np.sum(tail) <= 8, np.sum(tail)
    for pt in br.points:
        assert_allclose(pt.amplitude[0] ** 2, pt.R * (1 - pt.R), atol=1e-8)
        assert_allclose(pt.center[0], 3 * pt.R, atol=1e-8)


@pytest.mark.parametrize("centre, c", [("c*lam", 300.0), ("c*lam", 1000.0), ("c*(1 - lam)", 1000.0)])
def test_a_family_about_a_far_drifting_equilibrium_arrives_at_its_other_hopf_point(centre, c):
    """r^2 = lam (1 - lam) about an equilibrium far larger than the cycle, x = c lam or c (1 - lam):
    the family joins its Hopf points at lam = 0 and 1, once, with no special point. Three ways it
    failed: seeded at a thousandth of x = 300 the first cycle has amplitude 0.3, and the branch,
    not counted as grown from it, passed through the arrival (a spurious BPC and LPC, then a step
    underflow); at x = 1000 the equilibrium branch stopped at the paper's speed bound of 500; and
    shrinking onto x = 1000, the cycle is lost in the solve's rounding at 2e-3 of its peak."""
    X = f"(x - {centre.replace('c', repr(c))})"
    model = configured_model("t", {"states": ["x", "y"], "parameters": {"lam": -0.5}, "equations": {
        "x": f"{X}*(lam*(1 - lam) - {X}**2 - y**2) - 2*y", "y": f"2*{X} + y*(lam*(1 - lam) - {X}**2 - y**2)"}})
    at = lambda lam: c * lam if centre == "c*lam" else c * (1 - lam)  # noqa: E731
    pic = bifurcation_picture(LinearModel(model), MultilinearForms(model), np.array([-0.5]), (-0.5, 1.5),
                              seeds=[np.array([at(-0.5), 0.0])])
    (eq,) = pic.equilibria
    assert_allclose(sorted(sp.R for sp in eq.special if sp.type == "HB"), [0.0, 1.0], atol=1e-8)
    (br,) = pic.cycles
    assert br.end.startswith("arrival at the Hopf point") and br.complete, br.end
    assert [sp.type for sp in br.special] == ["END"]
    assert_allclose(sorted([pic.origins[br.id]["R"], pic.origins[br.id]["ends_at"]["R"]]), [0.0, 1.0], atol=1e-8)
    assert_allclose(br.points[-1].R, pic.origins[br.id]["ends_at"]["R"], atol=1e-5)
    for pt in br.points:
        assert_allclose(pt.amplitude[0] ** 2, pt.R * (1 - pt.R), atol=1e-7)
        assert_allclose(pt.center[0], at(pt.R), atol=1e-7 * c)


def test_a_neutral_saddle_of_multipliers_is_no_torus_point():
    """The circle r^2 = lam (period 2 pi) with decoupled transverse states: multipliers e^{-4 pi lam},
    e^{0.6 pi}, e^{2 pi (lam - 0.8)} and e^{2 pi (-1e-5 +- 1.7 i)}. None crosses the unit circle in
    (0, 0.7), but two products of two of them pass 1 (at lam = 0.15 and 0.5), where the NS test
    vanishes, and a complex pair sits within 1e-3 of the circle, as a lightly damped drive
    train's do: no Neimark-Sacker point (it gave two, as the 34-state chain's spurious ones)."""
    pic = _picture(["x", "y", "w1", "w2", "u", "v"],
                   ["x*(lam - x**2 - y**2) - y", "x + y*(lam - x**2 - y**2)", "0.3*w1", "(lam - 0.8)*w2",
                    "-1e-5*u - 1.7*v", "1.7*u - 1e-5*v"], (-0.2, 0.7))
    (br,) = pic.cycles
    assert [sp.type for sp in br.special] == ["END"], [(sp.type, sp.R) for sp in br.special]
    for pt in br.points[1:]:
        assert_allclose(np.sort(np.abs(pt.multipliers)), np.sort(np.exp(2 * np.pi * np.array(
            [-2 * pt.R, 0.3, pt.R - 0.8, -1e-5, -1e-5]))), rtol=1e-6, atol=1e-9)


def test_a_linear_centre_gets_no_special_points():
    """At lam = 1 every circle is a cycle, lam fixed along the family: the tangent's lam component is
    rounding, which is no fold nor branch point (it gave 8 LPC and 2 BPC)."""
    pic = _picture(["x", "y"], ["(lam - 1)*x - 2*y", "2*x + (lam - 1)*y"], (0.5, 2.1), CycleSettings(amplitude_max=10.0))
    (br,) = pic.cycles
    assert [sp.type for sp in br.special] == ["END"]
    assert br.end.startswith("amplitude bound reached")
    assert_allclose([pt.R for pt in br.points], 1.0, atol=1e-9)



def test_an_amplitude_bound_note_names_the_states_unit_from_the_models_config():
    """The linear centre's family ends at the amplitude bound; the note names the state's unit
    where the model's ``units`` give it, and none where they do not (a state named I_q, as the
    paper's current is, is no current of this model's)."""
    spec = {"states": ["I_q", "y"], "parameters": {"lam": 0.5},
            "equations": {"I_q": "(lam - 1)*I_q - 2*y", "y": "2*I_q + (lam - 1)*y"}}
    ends = []
    for units in ({}, {"units": {"I_q": "kA"}}):
        model = configured_model("t", {**spec, **units})
        pic = bifurcation_picture(LinearModel(model), MultilinearForms(model), np.array([0.5]), (0.5, 2.1),
                                  CycleSettings(amplitude_max=10.0), seeds=[np.zeros(2)])
        ends.append(pic.cycles[0].end)
    assert ends[0] == "amplitude bound reached: the I_q amplitude 10 at lam = 1", ends
    assert ends[1] == "amplitude bound reached: the I_q amplitude 10 kA at lam = 1", ends
    assert configured_model("t", {**spec, "units": {"I_q": "kA"}}).to_dict()["units"] == {"I_q": "kA"}


def test_a_conservative_familys_steps_are_not_split_by_its_rounding():
    """AUTO-07p's demo phs at p = 0 is conservative, H = u1²/2 − u1³/3 + u2²/2: its family is
    vertical and ends at the saddle (1, 0)'s homoclinic orbit. The branch-point test is rounding
    there, as the fold's is; it split a third of the steps, and the family took 399 of its 400
    (it now ends in a tenth of that)."""
    pic = _picture(["u1", "u2"], ["-lam*u1 - u2", "u1*(1 - u1)"], (-1.0, 1.0))
    (br,) = pic.cycles
    assert [sp.type for sp in br.special] == ["HOM"] and abs(br.special[0].R) < 1e-12
    assert len(br.points) <= 100
    # On the way, each orbit is a level set of H: its period grows with its size toward the separatrix.
    assert np.all(np.diff([pt.T for pt in br.points]) > -1e-9)


def test_a_large_models_steps_change_each_state_as_a_small_ones_do():
    """The Hopf normal form (x, y) driving a chain of first-order lags z_i' = z_{i-1} − z_i (every
    state swings): with 10 lags (12 states) its family from lam = 0 to the range's end takes about
    as many steps as with 3 (5 states, as many as the paper's drive), not sqrt(14/7) times as many
    (the arclength's cap is per state)."""
    def lags(k):
        states = ["x", "y"] + [f"z{i}" for i in range(k)]
        eqs = ["x*(lam - x**2 - y**2) - y", "x + y*(lam - x**2 - y**2)"] + [
            f"{'x' if i == 0 else f'z{i - 1}'} - z{i}" for i in range(k)]
        (br,) = _picture(states, eqs, (-0.2, 0.5)).cycles
        assert br.end.startswith("left the")
        return len(br.points)

    small, large = lags(3), lags(10)
    assert large <= 1.2 * small, (small, large)
