"""The uncertainty stage: SALib's Sobol' indices against the Ishigami function's analytic ones,
verdict probabilities against a claim that holds on exactly half of a box, the same samples
whatever the chunk count, and the config's bad distributions as one-line errors."""

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from numpy.testing import assert_allclose

from cutterdyn.claims.claims import Claim
from cutterdyn.pipeline.config import load_config
from cutterdyn.pipeline.loader import ConfigError
from cutterdyn.uncertainty.analysis import UncertaintyClaim, sensitivity_rows, verdict_rows, wilson_interval
from cutterdyn.uncertainty.sampling import Distribution, fit_modes, parse_distribution, sobol_design

ROOT = Path(__file__).resolve().parents[1]


def test_the_sobol_indices_of_the_ishigami_function_are_its_analytic_ones():
    """Ishigami (a = 7, b = 0.1) on [-pi, pi]^3: S1 = (0.3139, 0.4424, 0), ST = (0.5576, 0.4424, 0.2437)."""
    a, b = 7.0, 0.1
    dists = [Distribution(f"x{i}", "uniform", -math.pi, math.pi) for i in (1, 2, 3)]
    X = sobol_design(dists, 4096, seed=3)
    y = np.sin(X[:, 0]) + a * np.sin(X[:, 1]) ** 2 + b * X[:, 2] ** 4 * np.sin(X[:, 0])
    rows = [{"sample": i, "y": float(v)} for i, v in enumerate(y)]
    V = a**2 / 8 + b * math.pi**4 / 5 + b**2 * math.pi**8 / 18 + 0.5
    V1, V2, VT3 = 0.5 * (1 + b * math.pi**4 / 5) ** 2, a**2 / 8, 8 * b**2 * math.pi**8 / 225
    s = {r["parameter"]: r for r in sensitivity_rows(dists, rows, ["y"], seed=3)}
    assert_allclose([s[f"x{i}"]["S1"] for i in (1, 2, 3)], [V1 / V, V2 / V, 0.0], atol=0.02)
    assert_allclose([s[f"x{i}"]["ST"] for i in (1, 2, 3)], [(V1 + VT3) / V, V2 / V, VT3 / V], atol=0.02)


def test_a_claim_that_holds_on_half_a_box_is_reproduced_with_probability_one_half():
    """|x| <= 0.5 on x ~ U[-1, 1]: P = 1/2 exactly, inside the Wilson interval of the estimate."""
    claim = Claim(id="half", section=3, source="test", quantity="x", kind="number", stage="stability",
                  paper_value=0.0, tolerance={"abs": 0.5})
    d = [Distribution("x", "uniform", -1.0, 1.0), Distribution("z", "uniform", 0.0, 1.0)]
    X = sobol_design(d, 1024, seed=5)
    rows = [{"sample": i, "x": float(x)} for i, x in enumerate(X[:, 0])]
    (row,) = verdict_rows([UncertaintyClaim(claim, "x")], rows, {"x": 0.9})
    assert row["n_samples"] == 4096 and row["p_low"] <= 0.5 <= row["p_high"]
    assert abs(row["p_reproduced"] - 0.5) < 5e-3
    assert row["base_verdict"] == "not_reproduced" and row["flips"]
    lo, hi = wilson_interval(50, 100)
    assert_allclose([lo, hi], [0.4038, 0.5962], atol=1e-4)  # the textbook value for 50 of 100


@pytest.mark.parametrize("n", [1, 7, 40, 192, 1024, 4096])
def test_the_wilson_interval_holds_its_proportion_exactly_and_stays_in_0_1(n):
    """lo <= k/n <= hi for every k, to the last bit (k = n used to give hi = 1 - 1e-16 < 1,
    which the figure's error bars refused), and the closed forms at the ends: k = 0 gives
    [0, z²/(n + z²)], k = n gives [n/(n + z²), 1]."""
    z = 1.959963984540054
    for k in range(n + 1):
        lo, hi = wilson_interval(k, n)
        assert 0.0 <= lo <= k / n <= hi <= 1.0, (k, n, lo, hi)
    assert_allclose(wilson_interval(0, n), [0.0, z * z / (n + z * z)], rtol=1e-12, atol=1e-15)
    assert_allclose(wilson_interval(n, n), [n / (n + z * z), 1.0], rtol=1e-12)


def test_distributions_map_the_unit_interval_as_their_quantiles():
    u = np.array([0.0, 0.25, 0.5, 1.0])
    assert_allclose(parse_distribution("c", {"tolerance": 0.1}, 20.0, "k").quantile(u), [18.0, 19.0, 20.0, 22.0])
    assert_allclose(parse_distribution("c", {"log_uniform": [1.0, 100.0]}, 1.0, "k").quantile(u), [1.0, 10 ** 0.5, 10.0, 100.0])
    n = parse_distribution("c", {"normal": [3.0, 2.0]}, 1.0, "k").quantile(np.array([0.5, 0.8413447460685429]))
    assert_allclose(n, [3.0, 5.0], rtol=1e-9)


def test_a_fits_modes_reproduce_its_covariance():
    """from_fit: the principal directions of the fit's relative covariance, as independent unit
    normals, give back that covariance."""
    cov = np.array([[4e-4, 1e-4], [1e-4, 1e-4]])
    fit = {"fitted": {"C": -10.0, "K": 4000.0},
           "conditioning": {"relative_covariance": {"names": ["C", "K"], "matrix": cov.tolist()}}}
    m = fit_modes("cal", ["C", "K"], fit, "k")
    assert_allclose(m.directions @ m.directions.T, cov, rtol=1e-12, atol=1e-18)
    xi = np.random.default_rng(0).standard_normal((20000, 2))
    rel = np.array([[m.values(x)["C"] / -10.0 - 1, m.values(x)["K"] / 4000.0 - 1] for x in xi[:2000]])
    assert_allclose(np.cov(rel.T), cov, rtol=0.15)
    assert [d.name for d in m.inputs] == ["cal mode 1 (C)", "cal mode 2 (K)"]


PARAMS = dict(R=0.0565, L=2.3e-3, H=6.2e-5, K=6533.67, J1=200.921, J2=956.987, psi_f=3.8, C=156.175, kappa=0.0,
              gamma=-266.288, chi=10.0, T_L=0.0, u_d=0.0, u_q=0.0, Kc=0.0, Kn=0.0)


@pytest.mark.parametrize("block", [4, 64])
@pytest.mark.slow
def test_the_samples_are_the_same_whatever_the_chunk_count(tmp_path, monkeypatch, block):
    """Byte-identical files for 1, 3 and 8 chunks, with blocks small enough (4 rows) that every
    chunk holds some, and as large as the pipeline's (64)."""
    from cutterdyn.model.derivation.results import build_state_model
    from cutterdyn.stages.uncertainty import run_uncertainty
    from cutterdyn.stages.uncertainty_chunk import run_uncertainty_chunk
    from cutterdyn.uncertainty import analysis

    monkeypatch.setattr(analysis, "BLOCK", block)
    models = {s: build_state_model("printed", s) for s in ("original", "controlled")}
    texts = []
    for chunks in (1, 3, 8):
        section = {"n": 8, "chunks": chunks, "seed": 2, "bistable": {"n": 4, "Kn": [0.5]},
                   "scenarios": {"s": {"parameters": {"C": {"tolerance": 0.05}, "chi": {"log_uniform": [1.0, 100.0]}}}}}
        out = tmp_path / f"k{chunks}"
        out.mkdir()
        files = [out / f"chunk{k}.csv" for k in range(chunks)]
        bistable = [out / f"bistable{k}.csv" for k in range(chunks)]
        sizes = [run_uncertainty_chunk(models, PARAMS, section, "s", k, (0.01, 0.2), {"R_ref": 0.05}, {},
                                       {"main": f, "bistable": g}) for k, (f, g) in enumerate(zip(files, bistable))]
        assert sum(sizes) == 32 + 16 and (block > 4 or min(sizes) > 0)
        summary = run_uncertainty(models, PARAMS, section, "s", files, (0.01, 0.2), {"R_ref": 0.05}, {}, out,
                                  bistable)
        assert summary["n_samples"] == 32 and summary["bistable"]["n_samples"] == 16
        texts.append(tuple((out / n).read_bytes() for n in ("samples.csv", "verdicts.csv", "sensitivity.csv",
                                                            "bistable.csv")))
    assert texts[0] == texts[1] == texts[2]
    rows = (tmp_path / "k1" / "samples.csv").read_text().splitlines()
    assert rows[0].startswith("sample,C,chi,R0_original") and len(rows) == 33


def test_a_samples_measures_do_not_depend_on_the_samples_beside_it():
    """Rows measured one at a time and all in one block: the same numbers (the block's vectorized
    steps act row by row)."""
    from cutterdyn.model.derivation.results import build_state_model
    from cutterdyn.stages.uncertainty_chunk import scenario_plan
    from cutterdyn.uncertainty.sampling import sobol_design

    models = {s: build_state_model("printed", s) for s in ("original", "controlled")}
    section = {"n": 4, "chunks": 1, "seed": 5, "scenarios": {"s": {"parameters": {
        "C": {"tolerance": 0.3}, "J1": {"tolerance": 0.2}, "chi": {"log_uniform": [1.0, 100.0]}}}}}
    plan = scenario_plan(models, PARAMS, section, "s", (0.01, 0.2), {"R_ref": 0.05}, {})
    names = [d.name for d in plan.inputs]
    rows = [dict(zip(names, map(float, x))) for x in sobol_design(plan.inputs, 4, 5)]
    together = plan.evaluate(rows)
    alone = [plan.evaluate([r])[0] for r in rows]
    assert any(np.isnan(r["R0_Kc1.5"]) for r in alone) and not all(np.isnan(r["R0_Kc1.5"]) for r in alone)
    keys = list(together[0])
    assert_allclose([[r[k] for k in keys] for r in together], [[r[k] for k in keys] for r in alone],
                    rtol=1e-13, equal_nan=True)


def test_bistable_probability_over_temperature_is_the_share_of_intervals_holding_it():
    """Samples with known bistable intervals: P(T) is the share of the resolved samples whose
    interval holds T (an unresolved one is left out, a non-bistable one counts as not bistable);
    the summary's P with its Wilson interval and the widths' quantiles."""
    from cutterdyn.linear.temperature import CopperLaw
    from cutterdyn.uncertainty.analysis import bistable_probability, bistable_summary, wilson_interval

    law = CopperLaw(R_ref=0.05)
    # Intervals in R: (0.050, 0.052), (0.051, 0.053), none, unresolved.
    rows = [{"R_fold_Kn1": 0.052, "bistable_width_Kn1": 0.002}, {"R_fold_Kn1": 0.053, "bistable_width_Kn1": 0.002},
            {"R_fold_Kn1": float("nan"), "bistable_width_Kn1": 0.0},
            {"R_fold_Kn1": float("nan"), "bistable_width_Kn1": float("nan")}]
    T = np.array([law.temperature(R) for R in (0.0495, 0.0505, 0.0515, 0.0525, 0.0535)])
    assert_allclose(bistable_probability(rows, 1.0, law.temperature, T), [0, 1 / 3, 2 / 3, 1 / 3, 0])
    (s,) = bistable_summary(rows, [1.0])
    assert (s["n_resolved"], s["n_bistable"]) == (3, 2)
    assert_allclose([s["p_bistable"], s["p_low"], s["p_high"]], [2 / 3, *wilson_interval(2, 3)])
    assert_allclose([s["width_median"], s["width_p95"]], [0.002, 0.002])


def _config(tmp_path, **change):
    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    cfg["uncertainty"] = {**cfg["uncertainty"], **change}
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


@pytest.mark.parametrize("change, key", [
    ({"n": 100}, "uncertainty.n"),
    ({"bistable": {"n": 24, "Kn": [0.5]}}, "uncertainty.bistable.n"),
    ({"scenarios": {"eig_T35": {"parameters": {"chi": {"log_uniform": [0.0, 100.0]}}}}},
     "uncertainty.scenarios.eig_T35.parameters.chi.log_uniform"),
    ({"scenarios": {"eig_T35": {"parameters": {"chi": {"uniform": [5.0, 1.0]}}}}},
     "uncertainty.scenarios.eig_T35.parameters.chi.uniform"),
    ({"scenarios": {"eig_T35": {"parameters": {"chi": {"from_fit": "eig_T35"}}}}},
     "uncertainty.scenarios.eig_T35.parameters.chi.from_fit"),
    ({"scenarios": {"eig_T35": {"parameters": {"C": {"from_fit": "nope"}}}}},
     "uncertainty.scenarios.eig_T35.parameters.C.from_fit"),
    ({"scenarios": {"eig_T35": {"parameters": {"chii": {"tolerance": 0.1}}}}},
     "uncertainty.scenarios.eig_T35.parameters.chii"),
    ({"scenarios": {"eig_T35": {"parameters": {"chi": {"beta": [1, 2]}}}}},
     "uncertainty.scenarios.eig_T35.parameters.chi"),
    # The continued parameter: every sample scans it (issue 47: the gather's figure failed).
    ({"scenarios": {"eig_T35": {"parameters": {"R": {"uniform": [0.05, 0.1]}}}}},
     "uncertainty.scenarios.eig_T35.parameters.R"),
])
def test_bad_uncertainty_settings_are_one_line_config_errors(tmp_path, change, key):
    with pytest.raises(ConfigError) as err:
        load_config(_config(tmp_path, **change))
    assert str(err.value).startswith(f"config error: {key}") and "\n" not in str(err.value), str(err.value)


def test_bistable_Kn_defaults_to_the_nonlinear_claims_gains(tmp_path):
    """Without its own Kn the bistable design takes nonlinear.Kn; its own Kn is kept; without
    either, a one-line error naming the key."""
    cfg = load_config(_config(tmp_path, bistable={"n": 4}))
    assert cfg["uncertainty"]["bistable"]["Kn"] == cfg["nonlinear"]["Kn"] and cfg["nonlinear"]["Kn"]
    assert load_config(_config(tmp_path, bistable={"n": 4, "Kn": [0.5]}))["uncertainty"]["bistable"]["Kn"] == [0.5]
    raw = yaml.safe_load(_config(tmp_path, bistable={"n": 4}).read_text())
    del raw["nonlinear"]["Kn"]
    (tmp_path / "d.yaml").write_text(yaml.safe_dump(raw))
    with pytest.raises(ConfigError) as err:
        load_config(tmp_path / "d.yaml")
    assert str(err.value).startswith("config error: uncertainty.bistable.Kn"), str(err.value)


def test_one_samples_measures_agree_with_the_stability_and_nonlinear_stages_routes():
    """The per-sample route (secant on Δ, c1 in T's coordinates) against the stages' own: the
    boundary Hopf point by the bracketing search, and a, b of eq (59) by the sympy multiple-scales
    normal form, with the Kn threshold where a vanishes."""
    import sympy as sp

    from cutterdyn.linear.crossings import find_crossings
    from cutterdyn.linear.numeric import LinearModel
    from cutterdyn.model.derivation.results import build_state_model
    from cutterdyn.model.symbols import param
    from cutterdyn.nonlinear.lyapunov import MultilinearForms
    from cutterdyn.nonlinear.normal_form import derive_normal_form
    from cutterdyn.parameters import parameter_vector
    from cutterdyn.uncertainty.measures import SampleSettings, measure_samples

    lms = {s: LinearModel(build_state_model("printed", s)) for s in ("original", "controlled")}
    settings = SampleSettings(Kc_values=(1.5,), Kc_nf=1.5, R_range=(0.01, 0.2))
    (out,), _ = measure_samples(lms, MultilinearForms(lms["controlled"].model), [PARAMS], settings, {})
    p = parameter_vector(PARAMS, Kc=1.5)
    (h,) = [c for c in find_crossings(lms["controlled"], p, (0.01, 0.2), 400)[0]
            if c.kind == "hopf" and c.loses_stability and c.dRe < 0]
    assert_allclose([out["R0_Kc1.5"], out["omega0_Kc1.5"]], [h.value, h.omega0], rtol=1e-10)
    at = dict(PARAMS, R=h.value, Kc=1.5)
    dA = lms["controlled"].jacobian_derivative(np.zeros(4), parameter_vector(at))
    nf = derive_normal_form(lms["controlled"].model, np.zeros(4), at, dA, h.omega0)
    Kn, chi = param("Kn"), param("chi")
    a, b = (e.subs(chi, PARAMS["chi"]) for e in (nf.a, nf.b))
    assert_allclose([out["nf_a_0"], out["nf_a_Kn"], out["nf_b_0"], out["nf_b_Kn"]],
                    [float(a.subs(Kn, 0)), float(a.diff(Kn)), float(b.subs(Kn, 0)), float(b.diff(Kn))], rtol=1e-8)
    assert_allclose(out["kn_threshold"], float(sp.solve(a, Kn)[0]), rtol=1e-8)


def test_the_reports_robustness_sentence_is_built_from_the_results(tmp_path):
    """The headline: the reproduced verdict least often reproduced over the samples, and the measure
    with the largest total index, all read from the stage's summary."""
    import json

    from cutterdyn.figures.style import plt
    from cutterdyn.report.collect import _uncertainty

    d = tmp_path / "uncertainty" / "s"
    d.mkdir(parents=True)
    v = lambda c, p, base, flips: {"claim": c, "p_reproduced": p, "p_low": p / 2, "p_high": min(1, 2 * p),  # noqa: E731
                                   "base_verdict": base, "flips": flips}
    summary = {"n_samples": 64, "verdicts": [v("A", 1.0, "reproduced", False), v("B", 0.25, "reproduced", True),
                                             v("C", 0.01, "not_reproduced", True)],
               "most_sensitive": {"reproduced:B": {"parameter": "K", "ST": 0.5},
                                  "R0_original": {"parameter": "C", "ST": 0.875}}}
    (d / "summary.json").write_text(json.dumps(summary))
    for name in ("verdicts", "tornado"):
        fig, _ = plt.subplots(figsize=(2, 1))
        fig.savefig(d / f"{name}.png", dpi=50)
        plt.close(fig)
    s = _uncertainty(tmp_path, "s")["sentence"]
    assert "over 64 samples" in s and "1 of 3 verdicts hold in every sample" in s
    assert "the B verdict (reproduced at the scenario's own values) is reproduced in 25 %" in s
    assert "R0_original is most sensitive to C (S_T = 0.88)" in s
    assert _uncertainty(tmp_path, "other") is None
    # With a bistable design: the Kn where bistability is likeliest, and the scenario's own interval.
    k = lambda Kn, p, base: {"Kn": Kn, "p_bistable": p, "p_low": p / 2, "p_high": min(1, 2 * p),  # noqa: E731
                             "base_R": base}
    summary["bistable"] = {"n_samples": 32, "per_Kn": [k(0.0, 0.0, None), k(0.5, 0.375, [0.0565, 0.05654])]}
    (d / "summary.json").write_text(json.dumps(summary))
    s = _uncertainty(tmp_path, "s")["sentence"]
    assert ("at Kn = 0.5 the onset is bistable in 37.5 % of 32 samples (95 %: 18.8 %–75 %); the scenario itself "
            "is, for R in 0.0565–0.05654 Ω") in s


def test_the_batched_secant_finds_each_rows_boundary_hopf_point_as_the_bracketing_search_does():
    """Rows of perturbed parameters located together from the base's point, against
    :func:`find_crossings` on a fine grid row by row: the same boundary Hopf point to 1e-10, and
    None where a real eigenvalue crossing above it leaves none (here most rows at high C)."""
    from cutterdyn.linear.crossings import boundary_crossing, find_crossings
    from cutterdyn.linear.numeric import LinearModel
    from cutterdyn.model.derivation.results import build_state_model
    from cutterdyn.parameters import parameter_vector
    from cutterdyn.uncertainty.measures import boundary_hopf

    lm = LinearModel(build_state_model("printed", "controlled"))
    rng = np.random.default_rng(3)
    rows = [dict(PARAMS, C=PARAMS["C"] * f, J1=PARAMS["J1"] * g) for f, g in rng.uniform(0.5, 3.0, (12, 2))]
    P = np.array([parameter_vector(r, Kc=1.5, Kn=0.0) for r in rows])
    (base,) = boundary_hopf(lm, parameter_vector(PARAMS, Kc=1.5, Kn=0.0)[None], None, (0.01, 0.2))
    got = boundary_hopf(lm, P, base, (0.01, 0.2))
    want = [boundary_crossing(find_crossings(lm, p, (0.01, 0.2), 400, kinds=("hopf",))[0]) for p in P]
    assert [g is None for g in got] == [w is None for w in want]
    assert any(w is None for w in want) and any(w is not None for w in want)
    pairs = [(g, w) for g, w in zip(got, want) if w is not None]
    assert_allclose([g.R0 for g, _ in pairs], [w.value for _, w in pairs], rtol=1e-10)
    assert_allclose([g.omega0 for g, _ in pairs], [w.omega0 for _, w in pairs], rtol=1e-10)


def test_a_sample_with_no_equilibrium_in_the_range_has_no_boundary_hopf_point_and_the_others_theirs():
    """A row whose parameters leave no equilibrium to find (a NaN load) is None, not an error
    that loses the chunk's other samples (issue 47)."""
    from cutterdyn.linear.crossings import EquilibriumError, find_crossings
    from cutterdyn.linear.numeric import LinearModel
    from cutterdyn.model.derivation.results import build_state_model
    from cutterdyn.parameters import parameter_vector
    from cutterdyn.uncertainty.measures import boundary_hopf

    lm = LinearModel(build_state_model("printed", "controlled"))
    good, bad = parameter_vector(PARAMS, Kc=1.5, Kn=0.0), parameter_vector(PARAMS, Kc=1.5, Kn=0.0, gamma=float("nan"))
    with pytest.raises(EquilibriumError):
        find_crossings(lm, bad, (0.01, 0.2), 400, kinds=("hopf",))
    (alone,) = boundary_hopf(lm, good[None], None, (0.01, 0.2))
    got = boundary_hopf(lm, np.array([good, bad]), None, (0.01, 0.2))
    assert got[1] is None and got[0] is not None
    assert_allclose(got[0].R0, alone.R0, rtol=1e-10)


@pytest.mark.slow
def test_the_figure_case_design_judges_each_figure_claim_as_the_simulation_stage_does(tmp_path):
    """Opt-in figure claims: at the scenario's own values every case's outcome by the batched
    route the samples use equals the simulation stage's (fixed-step RK4 trajectories, CaseRunner),
    and each figure claim gets a verdict row over the figure-case design, its P within [0, 1] and
    counted from the samples' holds."""
    import csv

    from cutterdyn.model.derivation.results import build_state_model
    from cutterdyn.pipeline.config import load_config
    from cutterdyn.simulation.cases import CaseRunner
    from cutterdyn.simulation.trajectories import SimulationSettings
    from cutterdyn.stages.simulate import model_cases
    from cutterdyn.stages.uncertainty import run_uncertainty
    from cutterdyn.stages.uncertainty_chunk import run_uncertainty_chunk, scenario_plan

    simulation = load_config(ROOT / "config.yaml")["simulation"]
    models = {s: build_state_model("printed", s) for s in ("original", "controlled")}
    section = {"n": 8, "chunks": 2, "seed": 2, "figure_cases": {"n": 2},
               "scenarios": {"s": {"parameters": {"C": {"tolerance": 0.05}, "chi": {"log_uniform": [5.0, 20.0]}}}}}
    plan = scenario_plan(models, PARAMS, section, "s", (0.01, 0.2), {"R_ref": 0.05}, {}, simulation)
    assert plan.figure_claims
    keyed = {("printed", s): m for s, m in models.items()}
    runner = CaseRunner(keyed, PARAMS, model_cases(keyed, simulation), SimulationSettings.from_config(simulation))
    from cutterdyn.simulation.chi_sweep import case_outcomes_at

    for name, case in runner.cases.items():
        (batched,) = case_outcomes_at(keyed, [PARAMS], case, "printed", runner.settings, 1e-7)
        assert batched[0] == runner.run("printed", name)[1].outcome, name
    outs = [{"main": tmp_path / f"{k}.csv", "figure_cases": tmp_path / f"f{k}.csv"} for k in range(2)]
    for k, o in enumerate(outs):
        run_uncertainty_chunk(models, PARAMS, section, "s", k, (0.01, 0.2), {"R_ref": 0.05}, {}, o, simulation)
    run_uncertainty(models, PARAMS, section, "s", [o["main"] for o in outs], (0.01, 0.2), {"R_ref": 0.05}, {},
                    tmp_path, (), [o["figure_cases"] for o in outs], simulation)
    samples = list(csv.DictReader(open(tmp_path / "figure_cases.csv")))
    assert len(samples) == 2 * 4
    rows = {r["claim"]: r for r in csv.DictReader(open(tmp_path / "verdicts.csv"))}
    for c in plan.figure_claims:
        r = rows[c.id]
        k = sum(float(s[f"holds:{c.id}"]) == 1.0 for s in samples)
        assert int(r["n_samples"]) == 8 and int(r["n_reproduced"]) == k
        assert float(r["p_low"]) <= k / 8 <= float(r["p_high"])
