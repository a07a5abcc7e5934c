"""A scenario's own controller and load laws: safe parsing, and each law's model against an
answer worked out by hand (a rank-one change of the Jacobian, l1's cubic term, a PI state)."""

import copy
import time

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cutterdyn.pipeline.loader import ConfigError
from cutterdyn.pipeline.config import load_config, validate_config
from cutterdyn.cli import parse_assignment
from cutterdyn.pipeline.scenarios import resolve_scenario
from cutterdyn.model.derivation.results import build_state_model
from cutterdyn.model.expressions import LawError
from cutterdyn.model.laws import Laws, apply_laws, parse_laws
from cutterdyn.linear.numeric import LinearModel
from cutterdyn.linear.crossings import find_crossings
from cutterdyn.linear.equilibria import nearest_equilibrium
from cutterdyn.parameters import parameter_vector
from cutterdyn.nonlinear.lyapunov import MultilinearForms, critical_vectors, hopf_coefficients
from cutterdyn.model.state_model import StateModel, load_model, save_model

from conftest import ROOT

# A fitted mechanical set with a Hopf point near R = 0.0565 at Kc = 1.5 (printed model).
P = dict(R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
         kappa=0.0, gamma=-266.288, chi=10.0, T_L=0.0, u_d=0.0, u_q=0.0, Kc=1.5, Kn=0.5)
STATES = ("I_q", "alpha", "omega1", "omega2")


def _config_with(controller=None, load=None, parameters=None):
    cfg = copy.deepcopy(load_config(ROOT / "config.yaml"))
    sc = {"base": "stated", "parameters": dict(parameters or {})}
    if controller is not None:
        sc["controller"] = controller
    if load is not None:
        sc["load"] = load
    cfg["scenarios"]["mine"] = sc
    return cfg


@pytest.mark.parametrize("law, says", [
    ("__import__('os').system('touch /tmp/cutterdyn_pwned')", "not an allowed function"),
    ("omega1.__class__", "attribute access"),
    ("(lambda x: x)(omega1)", "lambda"),
    ("Kc*omegaa", "unknown symbol 'omegaa' (did you mean"),
    ("Kc*(omega1", "syntax error"),
    ("Kc*omega1^3", "write ** for powers"),
    ("Abs(omega1)", "not smooth"),
    ("Min(omega1, 10.0)", "not smooth"),
])
def test_a_bad_controller_law_is_a_config_error_naming_its_key(law, says, tmp_path):
    cfg = _config_with({"u_q": law})
    with pytest.raises(ConfigError) as err:
        validate_config(cfg)
    assert err.value.key == "scenarios.mine.controller.u_q"
    assert says in str(err.value)
    assert not (tmp_path / "cutterdyn_pwned").exists() and not __import__("os").path.exists("/tmp/cutterdyn_pwned")


@pytest.mark.parametrize("law, says", [
    ("(omega1 + 1)**100000", "power 100000"),           # sympy's expand grew past 1.5 GB
    ("+".join(["omega1"] * 300000), "characters long"),   # a 2 MB sum: a RecursionError in ast.parse
    ("(" * 300 + "omega1" + ")" * 300, "nests deeper"),
    ("-" * 3000 + "omega1", "nests deeper"),
    ("(Kc + omega1 + omega2 + alpha)**12 * (Kn + omega1 + omega2)**12", "expand to about"),
    ("(Kc + 1)**100000 * omega1", "expand to about"),     # a power of parameters alone expands too
])
def test_an_expression_past_its_size_limits_is_refused_at_once(law, says):
    """Each is refused by the config check (what ``snakemake -n`` runs) in well under a second,
    in one line naming the key, showing a long expression abridged with its length."""
    t0 = time.perf_counter()
    with pytest.raises(ConfigError) as err:
        validate_config(_config_with({"u_q": law}))
    assert time.perf_counter() - t0 < 2.0
    assert err.value.key == "scenarios.mine.controller.u_q" and says in str(err.value)
    assert "\n" not in str(err.value) and len(str(err.value)) < 400


@pytest.mark.parametrize("controller, load, key", [
    ({"u_q": "Kc*omega1 + Ki*z", "parameters": {"Ki": 1.0}, "states": {"z": "omega_ref - omega1"}}, None,
     "scenarios.mine.controller.states.z"),  # omega_ref is not declared
    ({"u_q": "Kc*omega1", "parameters": {"R": 1.0}}, None, "scenarios.mine.controller.parameters.R"),
    ({"u_q": "Kc*omega1", "parameters": {"tanh": 1.0}}, None, "scenarios.mine.controller.parameters.tanh"),
    ({"u_q": "Kc*omega1", "states": {"z": "-omega1"}}, None, "scenarios.mine.controller.states.z"),  # unused
    (None, "kappa + Abs(omega2)", "scenarios.mine.load"),
    (None, "kappa + I_d", "scenarios.mine.load"),  # I_d is not a state of the controlled system
])
def test_other_bad_laws_name_their_key(controller, load, key):
    with pytest.raises(ConfigError) as err:
        validate_config(_config_with(controller, load))
    assert err.value.key == key


def test_a_parameter_the_laws_do_not_declare_is_an_unknown_key():
    with pytest.raises(ConfigError, match="scenarios.mine.parameters.Kdd: unknown key .did you mean 'Kd'"):
        validate_config(_config_with({"u_q": "Kc*omega1 + Kd*(omega1 - omega2)", "parameters": {"Kd": 0.0}},
                                     parameters={"Kdd": 1.0}))


def test_the_law_parameters_take_their_defaults_and_the_scenario_overrides_them():
    cfg = validate_config(_config_with({"u_q": "Kc*omega1 + Kd*(omega1 - omega2) + Ke*omega2",
                                        "parameters": {"Kd": 0.5, "Ke": 0.25}}, parameters={"Kd": 2.0}))
    sc = resolve_scenario(cfg, "mine")
    assert (sc.parameters["Kd"], sc.parameters["Ke"]) == (2.0, 0.25)
    assert sc.provenance["Ke"]["origin"] == "choice"
    assert list(sc.parameters)[-2:] == ["Kd", "Ke"]
    assert parse_assignment("Ke=3", names=list(sc.parameters)) == ("Ke", 3.0)
    with pytest.raises(ConfigError, match="--set Kx: unknown parameter"):
        parse_assignment("Kx=3", names=list(sc.parameters))


def test_the_paper_laws_give_the_derivation_models(derivation):
    for v in ("derived", "printed"):
        original = build_state_model(v, "original")
        for system in ("original", "controlled"):
            ref = build_state_model(v, system, derivation.dq.rhs if v == "derived" else None)
            if v == "derived" or system == "original":
                assert apply_laws(original, Laws(), system).to_dict() == ref.to_dict()
            # (eq (27) is transcribed as printed; eq (26) substituted into eq (17) equals it.)
            written = parse_laws({"u_q": "Kc*omega1 + Kn*omega1**3"}, "kappa + gamma*omega2 + chi*omega2**2 + T_L",
                                 "s")
            assert [sp.simplify(a - b) for a, b in zip(apply_laws(original, written, system).rhs, ref.rhs)] == \
                [0] * len(ref.rhs)


def test_a_model_with_a_law_state_and_parameter_survives_its_file(tmp_path):
    laws = parse_laws({"u_q": "Kc*omega1 + Ki*z", "parameters": {"Ki": 0.1}, "states": {"z": "-omega1"}}, None, "s")
    m = apply_laws(build_state_model("printed", "original"), laws, "controlled").with_charpoly()
    save_model(m, tmp_path / "m.json")
    back = load_model(tmp_path / "m.json")
    assert back.state_names == STATES + ("z",) and back.parameter_names[-1] == "Ki"
    assert back == m and back.charpoly == m.charpoly


def test_damping_injection_shifts_the_jacobian_by_a_rank_one_term():
    """u_q += Kd (omega1 - omega2) adds Kd/(L - H) e_Iq (e_w1 - e_w2)^T to the Jacobian, so by the
    matrix determinant lemma det(lam I - J') = det(lam I - J) - Kd/(L-H) c^T adj(lam I - J) b."""
    Kd = 0.7
    laws = parse_laws({"u_q": "Kc*omega1 + Kn*omega1**3 + Kd*(omega1 - omega2)", "parameters": {"Kd": 0.0}}, None, "s")
    paper = build_state_model("printed", "controlled")
    damped = apply_laws(build_state_model("printed", "original"), laws, "controlled").with_charpoly()
    x = np.array([0.3, -0.01, 2.0, 1.5])  # any point: the law is linear in the twist rate
    p0, p1 = parameter_vector(P), parameter_vector({**P, "Kd": Kd})
    J = LinearModel(paper).jacobian(x, p0)
    b = np.zeros(4); b[0] = 1.0 / (P["L"] - P["H"])
    c = np.array([0.0, 0.0, 1.0, -1.0])
    assert_allclose(LinearModel(damped).jacobian(x, p1), J + Kd * np.outer(b, c), rtol=1e-12, atol=1e-9)
    # The charpoly coefficients carried by the model (Berkowitz in sympy) against the lemma.
    coeffs = LinearModel(damped).charpoly(x, p1)
    for lam in (0.3, -1.1 + 2.0j, 5.0j):
        M = lam * np.eye(4) - J
        lhs = lam**4 + sum(ck * lam ** (3 - k) for k, ck in enumerate(coeffs))
        rhs = np.linalg.det(M) - Kd * c @ (np.linalg.det(M) * np.linalg.inv(M)) @ b
        assert_allclose(lhs, rhs, rtol=1e-9)


def test_a_known_cubic_term_adds_its_share_to_l1():
    """u_q = Kc omega1 + K3 omega1^3 at the equilibrium omega1 = 0 changes only the third
    derivative of the I_q equation, by 6 K3/(L - H): l1 grows by Re(conj(p_Iq) 6 K3/(L-H)
    q_w1^2 conj(q_w1)) / (2 omega0), and the Hopf point does not move."""
    laws = parse_laws({"u_q": "Kc*omega1 + K3*omega1**3", "parameters": {"K3": 0.0}}, None, "s")
    m = apply_laws(build_state_model("printed", "original"), laws, "controlled")
    lm, forms = LinearModel(m), MultilinearForms(m)
    out = {}
    for K3 in (0.0, 4.0):
        p = parameter_vector({**P, "K3": K3})
        hopf = [c for c in find_crossings(lm, p, (0.04, 0.07))[0] if c.kind == "hopf"]
        assert len(hopf) == 1
        h = hopf[0]
        q = p.copy(); q[0] = h.value
        out[K3] = (h, hopf_coefficients(forms, np.array(h.equilibrium), q, h.omega0), q)
    (h0, c0, q0), (h4, c4, _) = out[0.0], out[4.0]
    assert_allclose(h4.value, h0.value, rtol=1e-10)
    A = LinearModel(m).jacobian(np.array(h0.equilibrium), q0)
    qv, pv = critical_vectors(A, h0.omega0)
    iq, iw = 0, 2
    dc1 = 0.5 * np.conj(pv[iq]) * 6 * 4.0 / (P["L"] - P["H"]) * qv[iw] ** 2 * np.conj(qv[iw])
    assert_allclose(c4.l1 - c0.l1, dc1.real / h0.omega0, rtol=1e-8)
    # And the same law written as the paper's (Kn = K3) gives the paper model's l1.
    paper = build_state_model("printed", "controlled")
    cp = hopf_coefficients(MultilinearForms(paper), np.array(h0.equilibrium),
                           parameter_vector({**P, "R": h0.value, "Kn": 4.0}), h0.omega0)
    assert_allclose(cp.l1, c4.l1, rtol=1e-10)


def test_a_pi_loop_adds_its_integrator_to_the_equilibrium_and_the_jacobian():
    """z' = omega_ref - omega1 forces omega1 = omega2 = omega_ref; with the load balanced by the
    shaft and the motor, eq (27) gives I_q and alpha, and the I_q equation gives z, by hand."""
    laws = parse_laws({"u_q": "Kc*omega1 + Kn*omega1**3 + Ki*z", "parameters": {"Ki": 0.0, "omega_ref": 0.0},
                       "states": {"z": "omega_ref - omega1"}}, None, "s")
    m = apply_laws(build_state_model("printed", "original"), laws, "controlled")
    assert m.state_names == STATES + ("z",)
    w, Ki = 3.0, 0.2
    par = {**P, "T_L": 50.0, "kappa": 10.0, "Ki": Ki, "omega_ref": w}
    x = nearest_equilibrium(LinearModel(m), parameter_vector(par))
    load = par["kappa"] + par["gamma"] * w + par["chi"] * w**2 + par["T_L"]
    k = np.sqrt(6) / 2 * par["psi_f"]
    Iq = load / k  # eq (27): -K alpha - k I_q = 0 and K alpha + load = 0
    z = (par["R"] * Iq + k * w - par["Kc"] * w - par["Kn"] * w**3) / Ki
    assert_allclose(x, [Iq, -load / par["K"], w, w, z], rtol=1e-9)
    J = LinearModel(m).jacobian(x, parameter_vector(par))
    assert_allclose(J[4], [0, 0, -1, 0, 0])
    assert_allclose(J[:, 4], [Ki / (par["L"] - par["H"]), 0, 0, 0, 0])
    # The first four rows and columns are the paper's controlled Jacobian there.
    paper = {k: v for k, v in par.items() if k not in ("Ki", "omega_ref")}
    J0 = LinearModel(build_state_model("printed", "controlled")).jacobian(x[:4], parameter_vector(paper))
    assert_allclose(J[:4, :4], J0)


def test_a_load_law_replaces_the_torque_where_the_model_has_it():
    """A cubic friction c3 omega2^3 adds c3 omega2^3 with the load's coefficient in the omega2 equation."""
    laws = parse_laws({"parameters": {"c3": 0.0}}, "kappa + gamma*omega2 + chi*omega2**2 + T_L + c3*omega2**3", "s")
    for v in ("derived", "printed"):
        original = build_state_model(v, "original")
        coeff = sp.diff(original.rhs[4], sp.Symbol("T_L", real=True))
        for system in ("original", "controlled"):
            new, old = apply_laws(original, laws, system), apply_laws(original, Laws(), system)
            diff = [sp.simplify(a - b) for a, b in zip(new.rhs, old.rhs)]
            c3, w2 = sp.Symbol("c3", real=True), sp.Symbol("omega2", real=True)
            assert diff[:-1] == [0] * (len(diff) - 1)
            assert sp.simplify(diff[-1] - coeff * c3 * w2**3) == 0


def test_a_model_whose_load_enters_otherwise_is_refused():
    w2 = sp.Symbol("omega2", real=True)
    rhs = build_state_model("printed", "original").rhs.copy()
    rhs[0] = rhs[0] + sp.Symbol("gamma", real=True) * w2  # gamma outside the load torque
    with pytest.raises(ValueError, match="only through its torque"):
        apply_laws(StateModel("printed", "original", rhs), parse_laws(None, "T_L", "s"), "original")


def test_law_error_is_one_line():
    with pytest.raises(LawError) as err:
        parse_laws({"u_q": "Kc*omega1", "gain": 1}, None, "scenarios.x")
    assert err.value.key == "scenarios.x.controller.gain" and "\n" not in str(err.value)


@pytest.mark.slow
def test_the_normal_form_of_a_pi_loop_with_a_complex_non_critical_pair_equals_kuznetsov_c1():
    """The integrator gives the non-critical spectrum a complex pair: the multiple-scales
    procedure then works in the real block form, and its r^3 and r^2 coefficients are still
    Re c1 / 4 and Im c1 / 4 of Kuznetsov's formula in the same normalization."""
    from cutterdyn.nonlinear.lyapunov import first_lyapunov
    from cutterdyn.nonlinear.normal_form import block_form, derive_normal_form, transformation_matrix
    from cutterdyn.model.symbols import param

    laws = parse_laws({"u_q": "Kc*omega1 + Kn*omega1**3 + Ki*z", "parameters": {"Ki": 0.0},
                       "states": {"z": "omega1"}}, None, "s")
    m = apply_laws(build_state_model("printed", "original"), laws, "controlled")
    lm = LinearModel(m)
    par = {**P, "Ki": 2.0}
    # The shaft mode's Hopf point (the integrator's slow pair has its own, nearby).
    h = max((c for c in find_crossings(lm, parameter_vector(par), (0.03, 0.1), 200)[0] if c.kind == "hopf"),
            key=lambda c: c.omega0)
    assert h.omega0 > 6.0
    p = dict(par, R=h.value)
    x0 = np.zeros(5)
    A = lm.jacobian(x0, parameter_vector(p))
    T, eig = transformation_matrix(A, h.omega0)
    assert np.sum(np.abs(eig[1:].imag) > 1e-6) == 2  # a complex non-critical pair
    assert_allclose(np.linalg.inv(T) @ A @ T, block_form(eig, h.omega0), atol=1e-9 * np.abs(A).max())
    nf = derive_normal_form(m, x0, p, lm.jacobian_derivative(x0, parameter_vector(p)), h.omega0)
    q = nf.T[:, 0] + 1j * nf.T[:, 1]
    Tinv = np.linalg.inv(nf.T)
    pvec = np.conj((Tinv[0] - 1j * Tinv[1]) / 2)
    for kn, chi in ((0.5, 10.0), (3.0, 100.0)):
        A_, H2_, H3_ = MultilinearForms(m).at(x0, parameter_vector(p, Kn=kn, chi=chi))
        c1 = first_lyapunov(A_, H2_, H3_, h.omega0, q, pvec)
        at = {param("Kn"): kn, param("chi"): chi}
        assert_allclose(float(nf.a.subs(at)), c1.real / 4, rtol=1e-8)
        assert_allclose(float(nf.b.subs(at)), c1.imag / 4, rtol=1e-8)


def test_the_command_line_runs_a_scenario_under_its_laws_and_sets_their_parameters(tmp_path, capsys):
    import json

    import yaml

    from cutterdyn.cli import main

    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg["scenarios"]["fitted"] = {"base": "stated", "parameters": dict(P)}
    cfg["scenarios"]["damped"] = {"base": "fitted", "controller": {
        "u_q": "Kc*omega1 + Kn*omega1**3 + Kd*(omega1 - omega2)", "parameters": {"Kd": 0.0}}}
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(cfg))
    args = ["hopf", "--config", str(path), "--variant", "printed", "--system", "controlled", "--Kc", "1.5",
            "--R-range", "0.03", "0.1"]

    def hopf_R0(*extra):
        assert main(args + list(extra)) == 0
        return [c["R0"] for c in json.loads(capsys.readouterr().out)["crossings"] if c["kind"] == "hopf"]

    paper = hopf_R0("--scenario", "fitted")
    assert_allclose(hopf_R0("--scenario", "damped"), paper, rtol=1e-12)  # Kd = 0 is the paper's law
    damped = hopf_R0("--scenario", "damped", "--set", "Kd=0.05")
    assert len(damped) == len(paper) and abs(damped[0] - paper[0]) > 1e-4
    assert main(args + ["--scenario", "damped", "--set", "Kdd=1"]) == 2
    assert "--set Kdd: unknown parameter (did you mean 'Kd'?)" in capsys.readouterr().err
    assert main(args + ["--scenario", "fitted", "--set", "Kd=1"]) == 2


@pytest.mark.slow
def test_a_hopf_search_over_a_gain_finds_the_gain_of_a_hopf_point_found_over_R(tmp_path, capsys):
    """Scanning Kc at R = R0*(Kc = 1.5) must find Kc = 1.5, with the transversality numbers
    related by the chain rule: dRe/dKc = dRe/dR * dR0/dKc, dR0/dKc from two R searches."""
    import json

    import yaml

    from cutterdyn.cli import main

    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg["scenarios"]["fitted"] = {"base": "stated", "parameters": dict(P)}
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(cfg))
    base = ["hopf", "--config", str(path), "--scenario", "fitted", "--variant", "printed", "--system", "controlled"]

    def run(*extra):
        # The Hopf point of the drive at rest (the search over Kc follows that equilibrium); the
        # search in R also reports the one on the branch switched onto at its branch point.
        assert main(base + list(extra)) == 0, capsys.readouterr().err
        return [c for c in json.loads(capsys.readouterr().out)["crossings"] if c["kind"] == "hopf"
                and not any(c.get("equilibrium", ()))]

    (h,) = run("--Kc", "1.5", "--R-range", "0.03", "0.1")
    (g,) = run("--Kc", "1.5", "--over", "Kc", "--over-range", "0.5", "2.5", "--set", f"R={h['R0']!r}")
    assert_allclose(g["value"], 1.5, rtol=1e-9)
    assert_allclose(g["omega0"], h["omega0"], rtol=1e-9)
    dK = 1e-4
    (hp,) = run("--Kc", str(1.5 + dK), "--R-range", "0.03", "0.1")
    (hm,) = run("--Kc", str(1.5 - dK), "--R-range", "0.03", "0.1")
    assert_allclose(g["dRe"], -h["dRe_dR"] * (hp["R0"] - hm["R0"]) / (2 * dK), rtol=1e-5)
    assert main(base + ["--over", "Kq", "--over-range", "0", "1"]) == 2
    assert "--over = 'Kq': unknown parameter" in capsys.readouterr().err
    assert main(base + ["--over", "Kc"]) == 2


def test_both_hopf_points_of_a_pi_loop_are_found_by_the_search_and_the_continuation():
    """An integrator's slow pair (omega ~ 0.03 rad/s) crosses just before the shaft mode
    (6.1 rad/s): Delta_{n-1} changes sign twice within 0.0015 ohm. The crossing search must keep
    the slow crossing (its pair is on the axis, the faster one is not), and the continuation must
    not step over both (their signs cancel). Checked against the eigenvalues at each R0."""
    from cutterdyn.bifurcation.picture import equilibrium_picture

    laws = parse_laws({"u_q": "Kc*omega1 + Kn*omega1**3 + Ki*z", "parameters": {"Ki": 0.0},
                       "states": {"z": "omega1"}}, None, "s")
    m = apply_laws(build_state_model("printed", "original"), laws, "controlled").with_charpoly()
    lm = LinearModel(m)
    pv = parameter_vector({**P, "Kn": 0.0, "Ki": 0.01})
    hopf = [c for c in find_crossings(lm, pv, (0.01, 0.2), 400)[0] if c.kind == "hopf"]
    assert len(hopf) == 2
    slow, fast = hopf
    assert slow.value < fast.value < slow.value + 0.003 and slow.omega0 < 0.1 < 6.0 < fast.omega0
    for c in hopf:
        q = pv.copy(); q[0] = c.value
        eig = np.linalg.eigvals(lm.jacobian(np.array(c.equilibrium), q))
        k = int(np.argmin(np.abs(eig - 1j * c.omega0)))
        assert abs(eig[k].real) < 1e-9 and abs(eig[k].imag - c.omega0) < 1e-9 * c.omega0
    eqs = equilibrium_picture(lm, pv, (0.01, 0.2), MultilinearForms(m))
    hb = sorted(s.R for b in eqs for s in b.special if s.type == "HB")
    assert_allclose(hb, [slow.value, fast.value], rtol=1e-9)
