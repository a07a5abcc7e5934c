"""The bifurcation picture against analytic branches, a known fold, simulation and AUTO-07p."""

import hashlib
import json
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from cutterdyn.simulation.kernels.compiled import compile_variational
from cutterdyn.bifurcation.cycles import CycleSettings
from cutterdyn.bifurcation.hopf_cycles import branch_from_hopf
from cutterdyn.bifurcation.shooting import ShootingProblem, orbit_at
from cutterdyn.bifurcation.picture import Picture, bifurcation_picture, equilibrium_picture
from cutterdyn.bifurcation.auto_drive import auto_picture, cycle_meshes
from cutterdyn.bifurcation.crosscheck import crosscheck_rows
from cutterdyn.bifurcation.auto.fort7 import AutoBranch, AutoPoint, _same_point, parse_fort7
from cutterdyn.bifurcation.auto.picture import DEGENERATE, AutoPicture
from cutterdyn.bifurcation.auto.runner import AutoRunner
from cutterdyn.bifurcation.auto.fortran import auto_available, mesh_intervals
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.linear.crossings import find_crossings
from cutterdyn.parameters import parameter_vector
from cutterdyn.nonlinear.lyapunov import MultilinearForms
from cutterdyn.model.state_model import StateModel
from cutterdyn.model.symbols import param, state

DATA = Path(__file__).parent / "data"


def oscillator(mu, cubic, quintic, w=2.0):
    """r' = mu r + cubic r^3 + quintic r^5, theta' = w in (omega1, omega2); two stable states."""
    x, y = state("omega1"), state("omega2")
    r2 = x**2 + y**2
    g = mu + cubic * r2 + quintic * r2**2
    rhs = sp.Matrix([-state("I_q"), -2 * state("alpha"), g * x - w * y, w * x + g * y])
    return LinearModel(StateModel("derived", "controlled", rhs))


def test_supercritical_cycles_period_amplitude_and_multipliers(base_parameters):
    lm = oscillator(param("R") - 0.07, -1, 0)
    br = branch_from_hopf(lm, MultilinearForms(lm.model), parameter_vector(base_parameters), 0.07, 2.0, np.zeros(4),
                          R_range=(0.0, 0.4), settings=CycleSettings(), seed_amplitude=0.05)[0]
    assert len(br.points) > 10 and br.end == "left the R range" and br.complete
    assert not [s for s in br.special if s.type != "END"]
    for pt in br.points:
        mu = pt.R - 0.07
        assert_allclose(pt.amplitude[2], np.sqrt(mu), rtol=1e-6)
        assert_allclose(pt.T, np.pi, rtol=1e-7)
        assert pt.stable
        # The trivial multiplier is removed: the other three are known exactly.
        assert_allclose(sorted(np.abs(pt.multipliers)),
                        sorted([np.exp(-2 * np.pi), np.exp(-np.pi), np.exp(-2 * mu * np.pi)]), rtol=1e-6)


def test_fold_of_cycles_located_exactly(base_parameters):
    """mu = 10 (R - 0.1): subcritical at R = 0.1, fold at mu = -1/4 (R = 0.075), r^2 = 1/2."""
    lm = oscillator(10 * (param("R") - 0.1), 1, -1)
    br = branch_from_hopf(lm, MultilinearForms(lm.model), parameter_vector(base_parameters), 0.1, 2.0, np.zeros(4),
                          R_range=(0.0, 0.2), settings=CycleSettings(), seed_amplitude=0.1)[0]
    (lpc,) = [s for s in br.special if s.type == "LPC"]
    assert_allclose(lpc.R, 0.075, atol=1e-8)
    assert_allclose(lpc.amplitude, np.sqrt(0.5), rtol=1e-5)
    assert not br.points[1].stable and br.points[-1].stable
    for pt in br.points:  # every point lies on the analytic branch
        mu = 10 * (pt.R - 0.1)
        r2 = pt.amplitude[2] ** 2
        assert_allclose(mu + r2 - r2**2, 0.0, atol=1e-5)  # amplitude from the Hermite extrema: ~1e-6 relative


def test_equilibrium_branches_branch_point_and_hopf_point(base_parameters):
    """omega1' = (R - 0.1) omega1 - omega1^2 (+ a rotation that makes R = 0.3 a Hopf point of the
    nontrivial branch): a transcritical branch point at R = 0.1 and two branches."""
    w1, w2, Iq, al = state("omega1"), state("omega2"), state("I_q"), state("alpha")
    R = param("R")
    rhs = sp.Matrix([-Iq, -al, (R - 0.1) * w1 - w1**2, w1 - w2])
    lm = LinearModel(StateModel("derived", "controlled", rhs))
    brs = equilibrium_picture(lm, parameter_vector(base_parameters), (0.0, 0.3))
    assert len(brs) == 2
    (bp,) = [s for b in brs for s in b.special if s.type == "BP"]
    assert_allclose(bp.R, 0.1, atol=1e-10)
    other = brs[1]
    for Rk, x in zip(other.R, other.x):  # the nontrivial branch omega1 = R - 0.1
        assert_allclose(x[2], Rk - 0.1, atol=1e-10)
    # Stability is exchanged at the crossing.
    triv = brs[0]
    assert all(nu == 0 for Rk, nu in zip(triv.R, triv.n_unstable) if Rk < 0.099)
    assert all(nu == 1 for Rk, nu in zip(triv.R, triv.n_unstable) if Rk > 0.101)


def test_hopf_point_on_equilibrium_branch_located_exactly(base_parameters):
    lm = oscillator(param("R") - 0.07, -1, 0)
    (b,) = equilibrium_picture(lm, parameter_vector(base_parameters), (0.0, 0.2), MultilinearForms(lm.model))
    (hb,) = [s for s in b.special if s.type == "HB"]
    assert_allclose(hb.R, 0.07, atol=1e-12)
    assert_allclose(hb.data["omega0"], 2.0, rtol=1e-12)
    assert hb.data["l1"] < 0


def test_branches_that_leave_the_range_end_exactly_on_its_bound(base_parameters):
    """r' = (R - 0.07) r - r^3: the cycle branch leaves R in [0, 0.4] at 0.4, where r = sqrt(0.33);
    its last orbit lies on the bound, as the equilibrium branch's ends do."""
    lm = oscillator(param("R") - 0.07, -1, 0)
    p = parameter_vector(base_parameters)
    br = branch_from_hopf(lm, MultilinearForms(lm.model), p, 0.07, 2.0, np.zeros(4), R_range=(0.0, 0.4),
                          settings=CycleSettings(), seed_amplitude=0.05)[0]
    assert br.end == "left the R range"
    end = br.special[-1]
    assert end.type == "END" and end.R == br.points[-1].R
    assert_allclose(end.R, 0.4, rtol=1e-12)
    assert_allclose(br.points[-1].amplitude[2], np.sqrt(0.33), rtol=1e-6)
    assert all(0.0 <= q.R <= 0.4 for q in br.points)
    (eq,) = equilibrium_picture(lm, p, (0.0, 0.2), MultilinearForms(lm.model))
    assert_allclose([eq.R[0], eq.R[-1]], [0.0, 0.2], atol=1e-14)
    assert [s_.R for s_ in eq.special if s_.type == "END"] == [eq.R[-1]]


def test_cycle_branch_ends_exactly_at_the_amplitude_bound(base_parameters):
    """With amplitude_max = 0.5, the branch r^2 = R - 0.07 ends where r = 0.5: R = 0.32; the note
    names the state and its amplitude."""
    lm = oscillator(param("R") - 0.07, -1, 0)
    br = branch_from_hopf(lm, MultilinearForms(lm.model), parameter_vector(base_parameters), 0.07, 2.0,
                          np.zeros(4), R_range=(0.0, 1.0), settings=CycleSettings(amplitude_max=0.5),
                          seed_amplitude=0.05)[0]
    last = br.points[-1]
    assert_allclose(np.max(last.amplitude), 0.5, rtol=1e-9)
    assert_allclose(last.R, 0.32, rtol=1e-6)  # the amplitude from the orbit's sampled extrema
    # On the circle the two states' amplitudes are equal: the note names the larger one's state.
    assert re.fullmatch(r"amplitude bound reached: the omega[12] amplitude 0\.5 rad/s at R = 0\.32", br.end)
    assert all(np.max(q.amplitude) <= 0.5 * (1 + 1e-9) for q in br.points)


def test_a_state_that_drifts_with_the_amplitude_does_not_make_the_steps_crawl(base_parameters):
    """r^2 = R - 0.07 with I_q' = -I_q + 100 r^2: on each cycle I_q = 100 (R - 0.07) with no swing,
    so a step scaled by I_q's swing alone would crawl; scaled by its drift, the branch reaches the
    R bound in under a hundred steps (it underflowed at the first), every orbit on the analytic one."""
    x, y, iq = state("omega1"), state("omega2"), state("I_q")
    r2, g = x**2 + y**2, param("R") - 0.07 - (x**2 + y**2)
    lm = LinearModel(StateModel("derived", "controlled", sp.Matrix([-iq + 100 * r2, -2 * state("alpha"),
                                                                     g * x - 2 * y, 2 * x + g * y])))
    br = branch_from_hopf(lm, MultilinearForms(lm.model), parameter_vector(base_parameters), 0.07, 2.0, np.zeros(4),
                          R_range=(0.0, 0.4), settings=CycleSettings(), seed_amplitude=0.05)[0]
    assert br.end == "left the R range" and len(br.points) < 100
    for pt in br.points:
        assert_allclose(pt.x0[0], 100 * (pt.R - 0.07), rtol=1e-6, atol=1e-8)
        assert_allclose(pt.amplitude[2], np.sqrt(pt.R - 0.07), rtol=1e-5)  # from the Hermite extrema


def test_auto_mesh_from_the_period_and_the_fastest_rate(base_parameters):
    """On the circle r^2 = R - 0.07, theta' = 2: each state changes at relative rate 2 over the
    period pi, 2 pi in all, which with the stiffness 2 pi gives the least mesh, 50 intervals; the
    scale is the radius."""
    lm = oscillator(param("R") - 0.07, -1, 0)
    br = branch_from_hopf(lm, MultilinearForms(lm.model), parameter_vector(base_parameters), 0.07, 2.0, np.zeros(4),
                          R_range=(0.0, 0.4), settings=CycleSettings(), seed_amplitude=0.05)[0]
    pic = Picture(cycles=[br], origins={br.id: {"R": 0.07}})
    (mesh,) = cycle_meshes(pic, ShootingProblem(lm, parameter_vector(base_parameters))).values()
    assert_allclose(mesh["rate_times_period"], 2 * np.pi, rtol=1e-3)
    # Largest |eigenvalue| on the circle: 2 (the decaying alpha), times the period pi.
    assert_allclose(mesh["stiffness"], 2 * np.pi, rtol=1e-6)
    assert mesh["ntst"] == 50 and "period_stop" not in mesh
    assert_allclose(mesh["scale"][2:], np.sqrt(0.4 - 0.07), rtol=1e-6)
    assert mesh_intervals(100.0) == 300 and mesh_intervals(1.0, 1e4) == 1000 and mesh_intervals(1e4) == 1600


def test_auto_mesh_of_a_family_that_arrives_at_a_hopf_point_counts_no_rounding():
    """r^2 = lam (1 - lam), theta' = 2, joins the Hopf points lam = 0 and 1: every orbit is a
    circle, relative rate 2 over the period pi, 2 pi. Where a family's arrival is located on the
    cycle of zero size, its last orbit has no size and its states' rates are rounding: they are
    not counted (they gave NTST 838 to the 18-state chain's family arriving at R = 0.18288). That
    orbit is stood in for here by the last one with its size recorded as 1e-8 of what it is."""
    from dataclasses import replace

    from cutterdyn.model.configured import configured_model

    model = configured_model("t", {"states": ["x", "y"], "parameters": {"lam": -0.5}, "equations": {
        "x": "x*(lam*(1 - lam) - x**2 - y**2) - 2*y", "y": "2*x + y*(lam*(1 - lam) - x**2 - y**2)"}})
    lm = LinearModel(model)
    pic = bifurcation_picture(lm, MultilinearForms(model), np.array([-0.5]), (-0.5, 1.5), seeds=[np.zeros(2)])
    (br,) = pic.cycles
    assert br.end.startswith("arrival at the Hopf point") and br.points[-1].amplitude[0] < 1e-3
    br.points.append(replace(br.points[-1], amplitude=1e-8 * br.points[-1].amplitude))
    meshes = cycle_meshes(pic, ShootingProblem(lm, np.array([-0.5])))
    assert sorted(meshes) == sorted([pic.origins[br.id]["R"], pic.origins[br.id]["ends_at"]["R"]])
    for mesh in meshes.values():
        assert_allclose(mesh["rate_times_period"], 2 * np.pi, rtol=1e-3)
        assert mesh["ntst"] == 50


def saddle_loop():
    """x' = y, y' = x - x^2 + y (R - 0.3 - H), H = y^2/2 - x^2/2 + x^3/3 (in omega1, omega2; two
    decaying states). dH/dt = y^2 (R - 0.3 - H): the level set H = R - 0.3 is an attracting cycle
    for R - 0.3 in (-1/6, 0). It is born at a Hopf point of (1, 0) at R = 0.3 - 1/6 (omega = 1) and
    ends at R = 0.3 on the loop H = 0 of the saddle (0, 0), its period growing without bound."""
    x, y = state("omega1"), state("omega2")
    H = y**2 / 2 - x**2 / 2 + x**3 / 3
    rhs = sp.Matrix([-state("I_q"), -2 * state("alpha"), y, x - x**2 + y * (param("R") - sp.Rational(3, 10) - H)])
    return LinearModel(StateModel("derived", "controlled", rhs))


def test_cycle_family_ends_on_a_saddle_loop_at_its_known_parameter(base_parameters):
    """The family ends as HOM at R = 0.3, named after the saddle's branch, with no fold where R
    has settled and only the period grows. Near the loop the shooting is ill conditioned (the
    monodromy grows as the inverse distance to the saddle): R is known there to about 1e-8."""
    lm = saddle_loop()
    pic = bifurcation_picture(lm, MultilinearForms(lm.model), parameter_vector(base_parameters), (0.05, 0.5))
    (hb,) = [s_ for b in pic.equilibria for s_ in b.special if s_.type == "HB"]
    assert_allclose([hb.R, hb.data["omega0"]], [0.3 - 1 / 6, 1.0], rtol=1e-10)
    (br,) = pic.cycles
    end = br.special[-1]
    assert end.type == "HOM" and br.complete
    assert abs(end.R - 0.3) < 1e-8
    assert end.period > CycleSettings().homoclinic_factor * 2 * np.pi
    assert_allclose(end.data["equilibrium"], np.zeros(4), atol=1e-10)
    saddle = next(b for b in pic.equilibria if b.contains(np.zeros(4), end.R))
    assert end.data["equilibrium_branch"] == saddle.id
    assert f"the equilibrium on {saddle.id} (1 unstable of 4 eigenvalues)" in br.end
    assert [s_.type for s_ in br.special] == ["HOM"]
    for q in br.points:  # every orbit lies on the level set H = R - 0.3
        x, y = q.x0[2], q.x0[3]
        assert_allclose(y**2 / 2 - x**2 / 2 + x**3 / 3, q.R - 0.3, atol=1e-9 if q.T < 3 * 2 * np.pi else 2e-7)


@pytest.mark.slow
def test_stable_branch_matches_direct_simulation(base_parameters, derivation):
    """The printed controlled model, Kn = 0.5: the continued orbit at R = 0.05 has the
    amplitude a long simulation settles to, within 1 %."""
    m = derivation.models[("printed", "controlled")]
    lm = LinearModel(m)
    P = dict(base_parameters, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
             gamma=-266.288, chi=10.0, Kc=1.5, Kn=0.5)
    (h,) = [c for c in find_crossings(lm, parameter_vector(P), (0.03, 0.1), 200)[0] if c.kind == "hopf"]
    p = parameter_vector(P, R=h.value)
    br, _ = branch_from_hopf(lm, MultilinearForms(m), p, h.value, h.omega0, np.zeros(4), R_range=(0.04, 0.1),
                             settings=CycleSettings())
    start = min(br.points, key=lambda pt: abs(pt.R - 0.05))
    orbit = orbit_at(ShootingProblem(lm, p), start, 0.05)
    q = parameter_vector(P, R=0.05)
    sol = solve_ivp(lambda t, x: lm.rhs(x, q), (0, 150), [0.1] * 4, method="DOP853", rtol=1e-9, atol=1e-11,
                    dense_output=True)
    w1 = sol.sol(np.linspace(120, 150, 30000))[2]
    assert_allclose(orbit.amplitude[2], 0.5 * (w1.max() - w1.min()), rtol=0.01)
    assert orbit.stable


def test_compiled_variational_equations_match_the_python_ones(derivation):
    m = derivation.models[("printed", "original")]
    lm = LinearModel(m)
    var = compile_variational(m)
    rng = np.random.default_rng(3)
    n = lm.n
    for _ in range(4):
        x, p = rng.normal(size=n), rng.uniform(0.5, 2.0, size=len(m.parameters))
        Phi, s = rng.normal(size=(n, n)), rng.normal(size=n)
        y = np.concatenate([x, Phi.ravel(), s])
        out = np.empty_like(y)
        var(y, p, out)
        J = lm.jacobian(x, p)
        expected = np.concatenate([lm.rhs(x, p), (J @ Phi).ravel(), J @ s + np.asarray(lm._fR(x, p), float)])
        assert_allclose(out, expected, rtol=1e-12, atol=1e-12)


def test_compiled_shooting_matches_solve_ivp(base_parameters, derivation):
    """The compiled Dormand-Prince flow of the variational system against scipy's DOP853."""
    m = derivation.models[("printed", "controlled")]
    lm = LinearModel(m)
    P = parameter_vector(dict(base_parameters, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
                              gamma=-266.288, chi=10.0, Kc=1.5, Kn=0.5, R=0.05))
    pr = ShootingProblem(lm, P)
    x0 = np.array([0.5, 1e-4, 0.1, 0.1])
    xT, Phi, s, _ = pr.flow(x0, 1.02, 0.05)
    var = compile_variational(m)

    def rhs(t, y):
        out = np.empty_like(y)
        var(y, P, out)
        return out

    y0 = np.concatenate([x0, np.eye(4).ravel(), np.zeros(4)])
    ref = solve_ivp(rhs, (0, 1.02), y0, method="DOP853", rtol=1e-12, atol=1e-14).y[:, -1]
    assert_allclose(np.concatenate([xT, Phi.ravel(), s]), ref, rtol=1e-7, atol=1e-9)


def test_auto_fort7_parser_on_stored_output():
    """fort.7 of AUTO-07p on the printed controlled model (eig_T35 parameters, Kc = 1.5, Kn = 0.5)."""
    eq = parse_fort7((DATA / "auto_fort7_equilibria.txt").read_text())
    types = [(p.type, round(p.R, 6)) for p in eq.points if p.type in (1, 3)]
    assert types == [(3, 0.012527), (1, 0.056029), (3, 0.0565)]
    assert all(p.amplitude == 0.0 for p in eq.points)
    cyc = parse_fort7((DATA / "auto_fort7_cycles.txt").read_text())
    assert "PERIOD" in cyc.points[0].values and "MAX U(1)" in cyc.points[0].values
    # The first cycle sits at the Hopf point: its period is 2 pi / omega0 there.
    assert_allclose(cyc.points[0].R, 0.05649999172, rtol=1e-9)
    assert_allclose(2 * np.pi / cyc.points[0].period, 6.1267999, rtol=1e-6)
    amp = [p.amplitude for p in cyc.points]
    assert amp[0] == 0.0 and all(b >= a for a, b in zip(amp, amp[1:]))
    with pytest.raises(ValueError, match="fort.7"):
        parse_fort7((DATA / "auto_fort7_cycles.txt").read_text() + "   1    41   0    0  0.1  0.2\n")


def test_one_hopf_point_met_on_two_auto_runs_is_one_point():
    """The Hopf point at R = 0.012527 of the printed controlled model, as AUTO located it on two
    runs (4.6e-6 apart in R), is one point; the two Hopf points at R = 0.05586 and 0.05588 of
    two equilibrium branches (4.3e-4 apart, states of opposite sign) are two."""
    def hb(R, *x):
        return AutoPoint(1, 1, 3, 1, {"PAR(1)": R, **{f"U({i + 1})": v for i, v in enumerate(x)}}, False)

    assert _same_point(hb(0.012526902715, 0.0, 0.0, 0.0), hb(0.012526960371, -0.0, 0.0, 0.0))
    assert not _same_point(hb(0.0558572, 1.44437, -0.00169, -0.02563), hb(0.0558812, -1.99185, 0.00233, 0.03543))
    assert not _same_point(hb(0.0558572, 1.44437, -0.00169), hb(0.0558572, -1.99185, 0.00233))
    assert not _same_point(hb(0.0558, 1.0), hb(0.0559, 1.0))


@pytest.mark.skipif(bool(auto_available()), reason=auto_available() or "AUTO available")
@pytest.mark.slow
def test_auto_executable_is_compiled_once_per_model_and_serves_every_parameter_set(base_parameters, derivation, tmp_path,
                                                                                   monkeypatch):
    """The parameters reach AUTO at run time: one cached executable for two gains, and its
    Hopf points equal those of a fresh compile and the Hurwitz route's."""
    from cutterdyn.bifurcation.auto.fortran import equations_file
    from cutterdyn.linear.crossings import find_crossings

    m = derivation.models[("printed", "controlled")]
    P = dict(base_parameters, L=2.3e-3, H=6.2e-5, K=3975.291472887015, J1=198.47518558082447, J2=198.75574364782648,
             psi_f=3.8, C=-9.872109240793861, gamma=-261.99045013603154, chi=10.0, Kc=1.5, Kn=0.5)
    assert "3975.291472887015" not in equations_file(m).replace("d+03", "")
    hopf = {}
    for cache, Kc in (("one", 1.5), ("one", 1.0), ("fresh", 1.0)):
        monkeypatch.setenv("CUTTERDYN_CACHE", str(tmp_path / cache))
        p = parameter_vector(dict(P, Kc=Kc))
        auto = AutoRunner().picture(m, p, [(np.zeros(4), 0.01, 1.0)], (0.01, 0.3))
        hopf[(cache, Kc)] = sorted(q.R for b in auto.equilibria for q in b.points if q.type == 3)
    assert len(list((tmp_path / "one").glob("auto_*.exe"))) == 1
    assert hopf[("one", 1.0)] == hopf[("fresh", 1.0)] and hopf[("one", 1.0)] != hopf[("one", 1.5)]
    for Kc in (1.5, 1.0):
        crossings = find_crossings(LinearModel(m), parameter_vector(dict(P, Kc=Kc)), (0.01, 0.3), 400)[0]
        for R0 in (c.value for c in crossings if c.kind == "hopf"):
            assert min(abs(R - R0) for R in hopf[("one", Kc)]) <= 1e-5 * R0  # AUTO's tolerance


@pytest.mark.parametrize("damage", ["truncate", "exit_zero", "no_checksum"])
@pytest.mark.slow
def test_a_damaged_cached_auto_executable_is_compiled_again(base_parameters, tmp_path, monkeypatch, capsys, damage):
    """A truncated cached executable ("Exec format error"), one that exits 0 at once (its
    checksum differs) or one without its checksum sidecar: one warning, compiled afresh, and
    the same Hopf point as from a clean cache."""
    if auto_available():
        pytest.skip(auto_available())
    lm = oscillator(param("R") - 0.07, -1, 0)
    p = parameter_vector(base_parameters)
    monkeypatch.setenv("CUTTERDYN_CACHE", str(tmp_path / "cache"))

    def hopf():
        auto = AutoRunner().picture(lm.model, p, [(np.zeros(4), 0.01, 1.0)], (0.01, 0.3))
        return [q.R for b in auto.equilibria for q in b.points if q.type == 3]

    clean = hopf()
    assert_allclose(clean, [0.07], rtol=1e-6)
    (exe,) = (tmp_path / "cache").glob("auto_*.exe")
    sidecar = exe.with_name(exe.name + ".sha256")
    assert sidecar.read_text().strip() == hashlib.sha256(exe.read_bytes()).hexdigest()
    if damage == "truncate":
        exe.write_bytes(exe.read_bytes()[:100])
    elif damage == "exit_zero":
        exe.write_text("#!/bin/sh\nexit 0\n")
    else:
        sidecar.unlink()
    capsys.readouterr()
    assert hopf() == clean
    warnings = [l for l in capsys.readouterr().err.splitlines() if l.startswith("warning: kernel cache")]
    assert len(warnings) == 1 and "AUTO-07p executable" in warnings[0]
    assert sidecar.read_text().strip() == hashlib.sha256(exe.read_bytes()).hexdigest()


def test_auto_installed_but_failing_is_auto_failed_not_not_run(base_parameters, monkeypatch, capsys):
    """Every AUTO run failing (here, its executable refusing to start even when compiled afresh):
    each cross-check row is ``auto_failed`` and the log names AUTO's message."""
    from cutterdyn.bifurcation.auto import runner as auto_runner

    lm = oscillator(param("R") - 0.07, -1, 0)
    p = parameter_vector(base_parameters)
    pic = bifurcation_picture(lm, MultilinearForms(lm.model), p, (0.01, 0.3))
    broken = AutoRunner()
    broken.reason = ""
    monkeypatch.setattr(auto_runner.AutoRunner, "_compile", lambda self, model, d, fresh=False: 4)
    monkeypatch.setattr(auto_runner.AutoRunner, "_run", lambda self, cmd, cwd: (_ for _ in ()).throw(
        auto_runner.AutoExecError("./eqs.exe cannot be run: Exec format error")))
    monkeypatch.setattr(auto_runner.AutoRunner, "_build", lambda self, d, fresh=False: None)
    rows = crosscheck_rows(pic, lm.model, p, (0.01, 0.3), {"variant": "derived", "tag": "controlled Kc=0 Kn=0"}, broken)
    assert rows and {r["verdict"] for r in rows} == {"auto_failed"}
    err = capsys.readouterr().err
    assert "AUTO-07p failed" in err and "Exec format error" in err


class StoredAuto:
    """An AutoRunner stand-in that returns a picture AUTO-07p computed before
    (``tests/data/make_auto_picture.py``), so that the comparison runs without AUTO."""

    reason = None

    def __init__(self, path: Path):
        data = json.loads(path.read_text())
        self.parameters, self.R_range = data["parameters"], tuple(data["R_range"])
        pts = lambda rows: AutoBranch([AutoPoint(**r) for r in rows])  # noqa: E731
        self.pic = AutoPicture(equilibria=[pts(b) for b in data["equilibria"]])
        for c in data["cycles"]:
            b = pts(c["points"])
            for R in c["R"]:
                self.pic.cycles.append((AutoPoint(0, 0, 3, 0, {"PAR(1)": R}, False), b))

    def picture(self, *args, **kwargs) -> AutoPicture:
        return self.pic


@pytest.mark.slow
def test_a_closed_family_finds_its_counterparts_on_a_stored_auto_run(derivation):
    """The printed controlled model at Kn = 0: the family born at R = 0.012527 closes on the
    Hopf point of EQ2 at R = 0.055831. AUTO runs it from both ends; compared as curves (R at an
    amplitude on steep stretches, amplitude at AUTO's R elsewhere), every row has a counterpart
    and agrees."""
    stored = StoredAuto(DATA / "auto_picture_printed_Kn0.json")
    m = derivation.models[("printed", "controlled")]
    p = parameter_vector(stored.parameters)
    pic = bifurcation_picture(LinearModel(m), MultilinearForms(m), p, stored.R_range)
    closed = next(b for b in pic.cycles if "ends_at" in pic.origins[b.id])
    assert_allclose([pic.origins[closed.id]["R"], pic.origins[closed.id]["ends_at"]["R"]], [0.012527, 0.055831],
                    rtol=1e-4)
    rows = crosscheck_rows(pic, m, p, stored.R_range, {"variant": "printed", "tag": "controlled Kc=1.5 Kn=0"}, stored)
    mine = [r for r in rows if r["branch"].endswith(closed.id)]
    assert len(mine) >= 6
    assert all(r["auto"] is not None and r["verdict"] == "agree" for r in mine), mine
    assert not [r for r in rows if r["verdict"] != "agree"]


@pytest.mark.slow
def test_shooting_is_the_second_route_to_the_same_folds_of_cycles(base_parameters, derivation):
    """The printed controlled model at Kn = 0.5, by collocation (the default) and by single
    shooting (``engine="shooting"``), two discretizations that share no code but the model: the
    same families, ending at the same Hopf points, with the same two folds (R to 1e-8, the
    amplitude to 1e-5, the period to 1e-9)."""
    from dataclasses import replace

    m = derivation.models[("printed", "controlled")]
    P = dict(base_parameters, L=2.3e-3, H=6.2e-5, K=3975.291472887015, J1=198.47518558082447, J2=198.75574364782648,
             psi_f=3.8, C=-9.872109240793861, gamma=-261.99045013603154, chi=10.0, Kc=1.5, Kn=0.5)
    p = parameter_vector(P)
    got = {e: bifurcation_picture(LinearModel(m), MultilinearForms(m), p, (0.01, 0.3),
                                  replace(CycleSettings(), engine=e)) for e in ("collocation", "shooting")}
    col, sho = got["collocation"], got["shooting"]
    assert [b.end for b in col.cycles] == [b.end for b in sho.cycles]
    a, b = ([s for s in pic.cycles[0].special if s.type == "LPC"] for pic in (col, sho))
    assert len(a) == len(b) == 2
    for x, y in zip(a, b):
        assert_allclose(x.R, y.R, rtol=1e-8)
        assert_allclose(x.amplitude, y.amplitude, rtol=1e-5)
        assert_allclose(x.period, y.period, rtol=1e-9)


@pytest.mark.skipif(bool(auto_available()), reason=auto_available() or "AUTO available")
@pytest.mark.slow
def test_fold_of_cycles_agrees_with_auto(base_parameters, derivation):
    """The fold of cycles on Kn = 0.5 by our collocation and by AUTO's, to 1e-4 in R and 1e-3 in amplitude."""
    m = derivation.models[("printed", "controlled")]
    P = dict(base_parameters, L=2.3e-3, H=6.2e-5, K=3975.291472887015, J1=198.47518558082447, J2=198.75574364782648,
             psi_f=3.8, C=-9.872109240793861, gamma=-261.99045013603154, chi=10.0, Kc=1.5, Kn=0.5)
    p = parameter_vector(P)
    lm = LinearModel(m)
    pic = bifurcation_picture(lm, MultilinearForms(m), p, (0.01, 0.3))
    ours = [s for s in pic.cycles[0].special if s.type == "LPC"]
    auto = AutoRunner().picture(m, p, [(np.zeros(4), 0.01, 1.0)], (0.01, 0.3))
    hb = max((q for q in auto.equilibria[0].points if q.type == 3), key=lambda q: q.R)
    theirs = [q for q in auto.cycles_from(hb.R).points if q.type == 5]
    assert ours and theirs
    assert_allclose(ours[0].R, theirs[0].R, rtol=1e-4)
    assert_allclose(ours[0].amplitude, theirs[0].amplitude, rtol=1e-3)


@pytest.mark.skipif(bool(auto_available()), reason=auto_available() or "AUTO available")
@pytest.mark.slow
def test_auto_cycle_run_stops_where_its_cycle_shrinks_onto_an_equilibrium(base_parameters, derivation):
    """The printed controlled model at Kn = 0.5: the cycles born at R0 = 0.0565 fold twice and
    shrink onto the Hopf point of the other equilibrium branch (R = 0.05597); AUTO's run stops
    there (a UZ point at PAR(22) = 0, SHRUNK of its largest amplitude, or where its
    Fourier coefficient changes sign, :func:`cut_at_hopf`), as the shooting
    branch does, not round the family again to NMX (its two folds would repeat)."""
    m = derivation.models[("printed", "controlled")]
    P = dict(base_parameters, L=2.3e-3, H=6.2e-5, K=3975.291472887015, J1=198.47518558082447, J2=198.75574364782648,
             psi_f=3.8, C=-9.872109240793861, gamma=-261.99045013603154, chi=10.0, Kc=1.5, Kn=0.5)
    p = parameter_vector(P)
    ours = bifurcation_picture(LinearModel(m), MultilinearForms(m), p, (0.01, 0.3))
    auto = auto_picture(AutoRunner(), m, p, ours.equilibria, (0.01, 0.3))
    pts = auto.cycles_from(0.0565, 1e-4).points
    amp = np.array([q.amplitude for q in pts])
    assert abs(pts[-1].type) == 4
    assert amp[-1] < DEGENERATE * amp.max()  # stopped at SHRUNK, or cut where it passes through
    assert_allclose(pts[-1].R, 0.055973, rtol=1e-5)  # at the Hopf point
    assert sorted(round(q.R, 4) for q in pts if q.type == 5) == [0.0207, 0.0565]
    br = next(b for b in ours.cycles if abs(ours.origins[b.id]["R"] - 0.0565) < 1e-4)
    assert br.end.startswith("arrival at the Hopf point of EQ2") and abs(br.points[-1].R - pts[-1].R) < 1e-6


@pytest.fixture
def eig_t35(base_parameters):
    """The eig_T35 calibration's parameters (printed model fit), here on the derived controlled model."""
    return dict(base_parameters, R=0.09, L=2.3e-3, H=6.2e-5, K=3975.291472887015, J1=198.47518558082447,
                J2=198.75574364782648, psi_f=3.8, C=-9.872109240793861, gamma=-261.99045013603154, chi=10.0,
                Kc=1.5, Kn=0.5)


@pytest.mark.skipif(bool(auto_available()), reason=auto_available() or "AUTO available")
@pytest.mark.slow
def test_cycles_leave_a_hopf_point_where_the_seed_offset_misleads(derivation, eig_t35):
    """The derived controlled model at Kn = 0.5: the cycles born at R0 = 0.025918 (on an
    equilibrium of Iq = -195 A) grow away from it and fold at the R where AUTO's collocation
    folds (1e-4), though the seed's offset test points the first step back into the Hopf point;
    their amplitudes and periods agree with AUTO's along the branch."""
    m = derivation.models[("derived", "controlled")]
    p = parameter_vector(eig_t35)
    pic = bifurcation_picture(LinearModel(m), MultilinearForms(m), p, (0.01, 0.2))
    br = next(b for b in pic.cycles if abs(pic.origins[b.id]["R"] - 0.025918) < 1e-5)
    assert br.complete and br.end == "left the R range"
    iw = m.state_names.index("omega1")
    assert max(float(q.amplitude[iw]) for q in br.points) > 100 * float(br.points[0].amplitude[iw])
    ours = [s_ for s_ in br.special if s_.type == "LPC"]
    assert len(ours) == 1
    rows = crosscheck_rows(pic, m, p, (0.01, 0.2), {"variant": "derived", "tag": "controlled Kc=1.5 Kn=0.5"}, AutoRunner())
    fold = next(r for r in rows if r["branch"].endswith(br.id) and r["quantity"].startswith("LPC R"))
    assert fold["verdict"] == "agree" and fold["tolerance"] <= 1e-4
    assert_allclose(fold["auto"], ours[0].R, rtol=1e-4)
    # AUTO's first cycles move R by 1e-12 either way, which is no fold: the amplitude and
    # period along the branch find their counterparts on AUTO's curve, as R at an amplitude on
    # steep stretches, as amplitude at AUTO's R elsewhere.
    along = [r for r in rows if r["branch"].endswith(br.id) and (" at R = " in r["quantity"]
                                                               or " at amplitude " in r["quantity"])]
    assert len(along) == 6 and all(r["verdict"] == "agree" for r in along)


def test_bistable_interval_ends_at_the_fold_and_the_hopf_point(base_parameters):
    """r' = mu r + r^3 - r^5, mu = 10 (R - 0.1): the origin is stable for R < 0.1 and the large
    stable cycle exists from the fold at R = 0.075: bistable exactly on [0.075, 0.1]."""
    from cutterdyn.bifurcation.picture import bistable_intervals

    lm = oscillator(10 * (param("R") - 0.1), 1, -1)
    pic = bifurcation_picture(lm, MultilinearForms(lm.model), parameter_vector(base_parameters), (0.0, 0.2))
    (iv,) = bistable_intervals(pic)
    assert_allclose(iv, (0.075, 0.1), atol=1e-8)


def test_a_cycle_family_without_points_gets_no_mesh_and_no_traceback():
    """A family that took no step from its Hopf point (seen on an 18-state drive) is skipped:
    AUTO-07p runs there on its own mesh."""
    from types import SimpleNamespace

    pic = SimpleNamespace(cycles=[SimpleNamespace(id="PO1", points=[], special=[])], origins={"PO1": {"R": 0.05}})
    assert cycle_meshes(pic, problem=None) == {}


def test_auto_runs_on_the_threads_its_job_holds(monkeypatch, tmp_path):
    """AUTO-07p's OpenMP threads are the runner's (the job's cores), one by default."""
    import subprocess

    from cutterdyn.bifurcation.auto import executable

    seen = []
    monkeypatch.setattr(executable.subprocess, "run",
                        lambda cmd, **kw: seen.append(kw["env"]["OMP_NUM_THREADS"]) or subprocess.CompletedProcess(cmd, 0))
    executable.AutoExecutable(threads=2)._run(["./eqs.exe"], tmp_path)
    executable.AutoExecutable()._run(["./eqs.exe"], tmp_path)
    assert seen == ["2", "1"]


def test_a_branch_points_corrector_thrown_where_the_model_overflows_finds_no_point_there():
    """x' = exp(x) - mu at x = 800: f and its Jacobian overflow, and the located point's corrector
    (``correct_between``) finds none there, as where Newton fails, so its caller bisects (on AUTO's
    demo pla, Plant's neuron, the least squares' SVD did not converge on the overflowed matrix:
    the study's job ended in a traceback)."""
    from cutterdyn.bifurcation.equilibria import EquilibriumSettings
    from cutterdyn.bifurcation.equilibrium_curve import equilibrium_curve
    from cutterdyn.linear.numeric import LinearModel
    from cutterdyn.model.configured import configured_model

    model = configured_model("e", {"states": ["x", "y"], "parameters": {"mu": 1.0},
                                   "equations": {"x": "exp(x) - mu", "y": "-y"}})
    curve = equilibrium_curve(LinearModel(model), np.array([1.0]), (0.5, 2.0), EquilibriumSettings())
    u, v = np.array([800.0, 0.0, 1.0]), np.array([801.0, 0.0, 1.1])
    with np.errstate(all="ignore"):
        assert curve.correct_between(u, v, curve.scale(u), 0.5) is None
        # and where the model is finite, the point on the branch x = log(mu) between two of its points
        a, b = np.array([0.0, 0.0, 1.0]), np.array([np.log(1.2), 0.0, 1.2])
        w = curve.correct_between(a, b, curve.scale(a), 0.5)
    assert_allclose(w[0], np.log(w[2]), atol=1e-10)
