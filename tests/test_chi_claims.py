"""The χ-sets of the χ-dependent claims: exact roots against sympy, bisection against a fine
sweep, and the pipeline's sets against the claims table at the scenario's χ."""

import json

import numpy as np
import pytest
import sympy as sp
from numpy.testing import assert_allclose

from cutterdyn.claims.chi_sets import consistency, exact_chi_sets, holding_set, real_roots_in, refine_changes
from cutterdyn.claims.claims import load_claims

CHI = sp.Symbol("chi", real=True)
C0, C2 = "-2.5128584972198495e-8", "1.49107014048769e-8"


def test_the_criticality_set_ends_at_the_sympy_root_of_l1():
    rows = [{"variant": "printed", "system": "original", "boundary": "true", "Kc": "0.0", "R0": "0.09",
             "omega0": "6.15", "l1_expression": f"{C2}*chi**2 + {C0}"}]
    sets, _ = exact_chi_sets(load_claims(), "printed", rows, None, (-100.0, 100.0))
    crit = next(s for s in sets if s.claim == "criticality_R0")  # the paper: subcritical, l1 > 0
    root = sp.solve(sp.Float(C2, 30) * CHI**2 + sp.Float(C0, 30), CHI)
    r = float(max(root))
    assert_allclose(crit.endpoints, [-r, r], rtol=1e-10)
    assert crit.holds_on == [(-100.0, -crit.endpoints[1]), (crit.endpoints[1], 100.0)]
    assert not crit.contains(0.0) and crit.contains(2 * r)
    # Psi = -2 omega0 l1 must be -0.8962 (abs tol 5e-5): never, for an l1 of size 1e-8.
    psi = next(s for s in sets if s.claim == "psi_R0")
    assert psi.holds_on == []


def test_a_number_claim_holds_between_the_roots_of_value_plus_and_minus_tolerance():
    """|f - v| <= tol for f = chi^2: the set is two intervals with endpoints sqrt(v -+ tol)."""
    truth = lambda x: abs(x**2 - 4.0) <= 0.5  # noqa: E731
    iv, ends = holding_set(truth, [CHI**2 - 3.5, CHI**2 - 4.5], (-10.0, 10.0))
    a, b = np.sqrt(3.5), np.sqrt(4.5)
    assert_allclose(np.array(iv), [[-b, -a], [a, b]], rtol=1e-13)
    assert_allclose(ends, [-b, -a, a, b], rtol=1e-13)
    assert real_roots_in(CHI**2 + 1, (-10.0, 10.0)) == []


def test_bisection_finds_each_change_of_an_analytic_predicate():
    chi = np.linspace(0.5, 10.0, 11)
    holds = np.sin(chi) > 0
    iv, ends = refine_changes(lambda xs: [bool(np.sin(x) > 0) for x in xs], chi, holds, 20)
    assert_allclose(ends, [np.pi, 2 * np.pi, 3 * np.pi], atol=1.0 / 2**20)
    assert_allclose(np.array(iv), [[0.5, np.pi], [2 * np.pi, 3 * np.pi]], atol=1.0 / 2**20)


def test_the_bisection_endpoint_of_a_figure_claim_agrees_with_a_fine_sweep(derivation):
    from cutterdyn.simulation.batch import BATCH_RTOL
    from cutterdyn.simulation.cases import Case
    from cutterdyn.simulation.trajectories import SimulationSettings
    from cutterdyn.simulation.chi_sweep import case_outcomes
    from cutterdyn.claims.figure_sweep import judge_figure_claim

    P = dict(R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
             kappa=0.0, gamma=-266.288, chi=10.0, T_L=0.0, u_d=0.0, u_q=0.0, Kc=1.5, Kn=0.5)
    models = dict(derivation.models)
    claim = next(c for c in load_claims() if c.id == "fig8")  # Kn = 0 from 0.1: a steady state
    case = Case.from_config("fig8", {"system": "controlled", "R": 0.0566, "Kc": 1.5, "Kn": 0.0, "x0": 0.1}, 4, 300.0)
    settings = SimulationSettings()

    def evaluate(xs):
        res = {"fig8": case_outcomes(models, P, case, "printed", xs, settings, BATCH_RTOL)}
        return [h for h, _, _, _ in judge_figure_claim(claim, res)]

    grid = np.linspace(0.0, 100.0, 6)
    holds = np.array(evaluate(list(grid)))
    assert holds[0] and not holds[-1]  # decays at chi = 0, diverges at 100
    step = grid[1] - grid[0]
    _, ends = refine_changes(evaluate, grid, holds, 6)
    e = ends[0]
    fine = np.linspace(e - 0.5, e + 0.5, 21)
    fh = np.array(evaluate(list(fine)))
    flips = np.flatnonzero(fh[:-1] != fh[1:])
    assert len(flips) == 1
    # The fine sweep's change lies within one of its steps and the bisection's final half
    # bracket (step/2**7) of the endpoint.
    assert fine[flips[0]] - step / 2**7 <= e <= fine[flips[0] + 1] + step / 2**7


def test_consistency_finds_the_largest_subset_and_its_chi():
    from cutterdyn.claims.chi_sets import ChiSet

    sets = [ChiSet("a", [(-1.0, 2.0)], [-1.0, 2.0], "exact"), ChiSet("b", [(1.0, 3.0)], [1.0, 3.0], "exact"),
            ChiSet("c", [(2.5, 4.0)], [2.5], "exact")]
    doc = consistency(sets, (-5.0, 4.0), 0.0)
    assert not doc["self_consistent"] and doc["largest_subset"]["size"] == 2
    assert [(c["chi_from"], c["chi_to"], c["claims"]) for c in doc["largest_subset"]["cells"]] == [
        (1.0, 2.0, ["a", "b"]), (2.5, 3.0, ["b", "c"])]
    assert doc["at_scenario_chi"]["hold"] == ["a"]
    assert consistency(sets[:2], (-5.0, 4.0), 0.0)["all_hold_on"] == [[1.0, 2.0]]


@pytest.mark.parametrize("chi", [10.0, 3.0, 40.0])
@pytest.mark.slow
def test_the_exact_sets_agree_with_the_nonlinear_stage_at_a_chi(derivation, tmp_path, chi):
    """The nonlinear stage computes l1, Psi, a, b numerically at one χ; each exact χ-set read at
    that χ must give the verdict the claims table gives its value."""
    from cutterdyn.claims.claims import judge_claim
    from cutterdyn.pipeline.config import load_config
    from cutterdyn.intermediates import read_table
    from cutterdyn.stages.nonlinear import run_nonlinear
    from cutterdyn.stages.stability import run_stability

    from conftest import ROOT

    cfg = load_config(ROOT / "config.yaml")
    P = dict(R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175,
             kappa=0.0, gamma=-266.288, chi=chi, T_L=0.0, u_d=0.0, u_q=0.0, Kc=1.5, Kn=0.5)
    models, variants = dict(derivation.models), ["printed"]
    st = {"R_range": [0.03, 0.15], "Kc": [0.0, 1.5], "n_grid": 120, "map": {"Kc_range": [0.0, 2.0], "n_R": 4, "n_Kc": 3}}
    o = {k: str(tmp_path / f"{k}.{e}") for k, e in [("hopf", "csv"), ("claims", "json"), ("equilibria", "json"),
                                                    ("scan", "csv"), ("parameters", "json"), ("gains", "csv")]}
    o.update(map_csv=str(tmp_path / "map.csv"), map_png=str(tmp_path / "map.png"), map_svg=str(tmp_path / "map.svg"))
    run_stability(models, P, {k: {"origin": "choice"} for k in P}, variants, st, "test", o)
    nl = {k: str(tmp_path / f"nl_{k}.json") for k in ("normal_form", "steps", "claims")}
    nl["lyapunov"] = str(tmp_path / "lyapunov.csv")
    run_nonlinear(models, P, read_table(o["hopf"], "hopf_points"), variants, cfg["nonlinear"], nl)
    values = json.loads((tmp_path / "nl_claims.json").read_text())["printed"]
    sets, _ = exact_chi_sets(load_claims(), "printed", read_table(nl["lyapunov"], "lyapunov"),
                             json.loads((tmp_path / "nl_normal_form.json").read_text())["printed"], (-100.0, 100.0))
    by_id = {c.id: c for c in load_claims()}
    checked = 0
    for s in sets:
        if s.claim not in values or values[s.claim].get("absent"):
            continue
        verdict = judge_claim(by_id[s.claim], values[s.claim])[1]
        assert s.contains(chi) == (verdict == "reproduced"), (s.claim, s.holds_on, values[s.claim])
        checked += 1
    assert checked >= 8
