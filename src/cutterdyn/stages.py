"""Stage runners: read a stage's inputs, run the science, write its result files.

The Snakemake scripts call one function here each; so does anyone running a stage
from Python. Result files are deterministic (see :mod:`cutterdyn.io`). Each runner imports the heavy
libraries only it needs (matplotlib, scipy.stats), since every pipeline job is a new process.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from .claims import load_claims, write_claim_values
from .io import write_csv, write_json
from .linear import EquilibriumError, LinearModel, linear_model, nearest_equilibrium, parameter_vector, scan_R
from .lyapunov import multilinear_forms
from .model import StateModel
from .stability import (GAIN_COLUMNS, HOPF_COLUMNS, StabilityAnalysis, StabilitySettings, find_gain_crossings,
                        stability_map)
from .symbols import PARAMETER_INDEX

__all__ = ["run_laws", "run_stability", "run_calibration", "compare_calibrations", "run_nonlinear", "run_simulations",
           "draw_case_figures", "run_continuation", "run_chi_sweep", "run_basins", "run_chart"]


def run_laws(originals: Mapping[str, StateModel], spec: Mapping, key: str, model_pattern: str,
             summary_path: str | Path) -> None:
    """Build a scenario's state models under its own controller and load laws.

    Parameters
    ----------
    originals : mapping
        The original-system model of each variant, as the derivation stage wrote it.
    spec : mapping
        The scenario's ``controller`` and ``load`` keys (:func:`cutterdyn.config.scenario_laws`).
    key : str
        The scenario's config key, named by any error.
    model_pattern : str
        Path of each model, with ``{variant}`` and ``{system}`` fields.
    summary_path : str or Path
        ``laws.json``: each law as written and in LaTeX, and for each model the change of
        every right-hand side from the paper's laws (zero where the law leaves it alone).
    """
    import sympy as sp

    from .laws import Laws, apply_laws, parse_laws
    from .model import SYSTEMS, save_model

    laws = parse_laws(spec.get("controller"), spec.get("load"), key)
    summary = {"laws": laws.text, "latex": {k: sp.latex(v) for k, v in
                                            (("u_q", laws.u_q), ("load", laws.load)) if v is not None},
               "states": {n: sp.latex(e) for n, e in laws.states.items()}, "models": {}}
    for variant, original in sorted(originals.items()):
        for system in SYSTEMS:
            model = apply_laws(original, laws, system).with_charpoly()
            paper = apply_laws(original, Laws(), system)
            change = [sp.latex(sp.simplify(a - b)) for a, b in zip(model.rhs, paper.rhs)]
            change += [sp.latex(e) for e in model.rhs[len(paper.rhs):]]
            summary["models"][f"{variant}_{system}"] = {"states": list(model.state_names), "change": change}
            save_model(model, model_pattern.format(variant=variant, system=system))
    write_json(summary, summary_path)


def _cases(models: Mapping[tuple[str, str], StateModel], simulation: Mapping) -> dict:
    """The configured figure cases; a controller law's own states start at the equilibrium."""
    from .simulation import Case
    from .symbols import STATE_NAMES

    t_end = float(simulation.get("t_end", 200.0))
    extra = {s: len(m.extra_states) for (v, s), m in models.items()}
    return {name: Case.from_config(name, c, len(STATE_NAMES[c["system"]]), t_end, extra[c["system"]])
            for name, c in simulation.get("cases", {}).items()}


def _linear_models(models: Mapping[tuple[str, str], StateModel]) -> dict[tuple[str, str], LinearModel]:
    return {k: linear_model(m) for k, m in models.items()}


def _scan_rows(sa: StabilityAnalysis, variants: Sequence[str], Kc_values: Sequence[float], n: int) -> list[dict]:
    """Hurwitz determinants and spectrum along R, for the report's curves."""
    lo, hi = sa.settings.R_range
    R = np.linspace(lo, hi, n)
    rows = []
    for v in variants:
        for system, gains in (("original", [0.0]), ("controlled", list(Kc_values))):
            lm = sa.lms[(v, system)]
            for Kc in gains:
                x0 = sa.equilibrium(v, system, Kc, lo)
                if x0 is None:
                    continue
                p = sa.vector(**({"Kc": Kc} if system == "controlled" else {}))
                try:
                    scan = scan_R(lm, p, R, x0)
                except EquilibriumError:
                    continue
                for k in range(n):
                    row = {"variant": v, "system": system, "Kc": Kc, "R": float(R[k]),
                           "max_re": float(np.max(scan.eig[k].real))}
                    row.update({f"p{i + 1}": float(c) for i, c in enumerate(scan.p[k])})
                    row.update({f"Delta{i + 1}": float(d) for i, d in enumerate(scan.delta[k])})
                    rows.append(row)
    return rows


def run_stability(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                  provenance: Mapping[str, dict], variants: Sequence[str], stability: Mapping,
                  title: str, out: Mapping[str, str]) -> None:
    """Run the stability stage for one scenario.

    Parameters
    ----------
    models : mapping
        ``{(variant, system): StateModel}``.
    params, provenance : mapping
        The scenario's parameters and their origins.
    variants : sequence of str
    stability : mapping
        The config's ``stability`` section.
    title : str
        The scenario's title, stored with its parameters.
    out : mapping
        Paths: ``hopf``, ``claims``, ``equilibria``, ``scan``, ``parameters``, ``gains`` and
        the patterns ``map_csv``, ``map_png``, ``map_svg`` with ``{variant}``.
    """
    settings = StabilitySettings.from_config(stability)
    Kc_values = [float(k) for k in stability.get("Kc", [0.0])]
    sa = StabilityAnalysis(_linear_models(models), params, settings)

    write_json({"parameters": params, "provenance": provenance, "title": title}, out["parameters"])
    rows = sa.hopf_rows(variants, Kc_values)
    write_csv(rows, HOPF_COLUMNS, out["hopf"])
    write_claim_values(sa.claim_values(load_claims(), variants), out["claims"])

    eq_report = []
    for v in variants:
        for system, gains in (("original", [0.0]), ("controlled", Kc_values)):
            for Kc in gains:
                eqs = sa.equilibria(v, system, Kc if system == "controlled" else None)
                lo, hi = settings.omega_range
                eq_report.append({
                    "variant": v, "system": system, "Kc": Kc, "R": params["R"], "n_found": len(eqs),
                    "equilibria": [dict(zip(models[(v, system)].state_names, map(float, e))) for e in eqs],
                    "analysed": "the one nearest the origin" if eqs else None,
                    "note": ("no equilibrium" if not eqs else "unique" if len(eqs) == 1 else
                             f"not unique: {len(eqs)} equilibria") + f" with omega in [{lo:g}, {hi:g}] rad/s",
                })
    write_json(eq_report, out["equilibria"])

    scan = _scan_rows(sa, variants, Kc_values, 200)
    n_max = max(m.rhs.shape[0] for m in models.values())
    cols = (["variant", "system", "Kc", "R", "max_re"] + [f"p{i}" for i in range(1, n_max + 1)]
            + [f"Delta{i}" for i in range(1, n_max + 1)])
    write_csv(scan, cols, out["scan"])

    # The Hopf search over each gain of stability.gain_search, at each of its R (the
    # scenario's R by default), the other parameters at the scenario's values.
    search = dict(stability.get("gain_search", {}))
    R_values = [float(r) for r in search.get("R", [params["R"]])]
    gain_rows = []
    for v in variants:
        lm = sa.lms[(v, "controlled")]
        for gain, rng in search.get("ranges", {}).items():
            if gain not in lm.model.parameter_names:
                print(f"stability.gain_search: {gain} is not a parameter of this scenario's controlled model: "
                      "not searched", file=sys.stderr)
                continue
            gain_rows += [{"variant": v, **r} for r in
                          find_gain_crossings(lm, sa.vector(), gain, R_values, tuple(rng), settings.n_grid)]
    write_csv(gain_rows, GAIN_COLUMNS, out["gains"])

    from .plotting import plot_stability_map

    mp = dict(stability.get("map", {}))
    kc_lo, kc_hi = mp.get("Kc_range", (0.0, max(Kc_values + [1.0])))
    R_grid = np.linspace(*settings.R_range, int(mp.get("n_R", 120)))
    Kc_grid = np.linspace(kc_lo, kc_hi, int(mp.get("n_Kc", 41)))
    for v in variants:
        data = stability_map(sa.lms[(v, "controlled")], params, R_grid, Kc_grid)
        map_rows = [{"R": float(R_grid[j]), "Kc": float(Kc_grid[i]),
                     **{k: float(data[k][i, j]) for k in ("n_unstable", "max_re", "delta_crit", "p_last")}}
                    for i in range(len(Kc_grid)) for j in range(len(R_grid))]
        write_csv(map_rows, ["R", "Kc", "n_unstable", "max_re", "delta_crit", "p_last"],
                  out["map_csv"].format(variant=v))
        mine = [r for r in rows if r["variant"] == v and r["system"] == "controlled"]
        plot_stability_map(
            R_grid, Kc_grid, data,
            hopf=[(r["R0"], r["Kc"]) for r in mine if r["kind"] == "hopf" and r["loses_stability"]],
            static=[(r["R0"], r["Kc"]) for r in mine if r["kind"] == "static"],
            title=f"{v} model, controlled system",
            paths=[out["map_png"].format(variant=v), out["map_svg"].format(variant=v)])


def run_calibration(name: str, spec: Mapping, base: Mapping[str, float],
                    models: Mapping[tuple[str, str], StateModel], stability: Mapping, out: str) -> dict:
    """Run one calibration and write its ``fit.json``.

    Parameters
    ----------
    name : str
    spec : mapping
        The calibration's config entry.
    base : mapping
        The base scenario's parameters.
    models : mapping
        ``{(variant, system): StateModel}`` (at least the calibration's variant).
    stability : mapping
        The config's ``stability`` section (R range and grid for Hopf-point targets).
    out : str
        Path of ``fit.json``.
    """
    from .calibration import CalibrationSpec, calibrate, default_analysis_factory

    claims = {c.id: c for c in load_claims()}
    targets = [claims[c] for c in spec["targets"]]
    if "held_out" in spec:
        held = [claims[c] for c in spec["held_out"]]
    else:
        held = [c for c in claims.values() if c.stage == "stability" and c.id not in spec["targets"]]
    cs = CalibrationSpec(
        name=name, variant=spec["variant"], free={k: tuple(v) for k, v in spec["free"].items()},
        targets=targets, held_out=held, starts=int(spec.get("starts", 8)), seed=int(spec.get("seed", 0)),
        admissible_only=bool(spec.get("admissible_only", False)),
    )
    v = spec["variant"]
    lms = _linear_models({k: m for k, m in models.items() if k[0] == v})
    result = calibrate(cs, base, default_analysis_factory(lms, StabilitySettings.from_config(stability)))
    data = result.to_json()
    data["title"] = spec.get("title", name)
    data["base"] = spec["base"]
    write_json(data, out)
    return data


def compare_calibrations(fits: Sequence[Mapping], out: str | Path) -> None:
    """One row per calibration: free set, fit quality, admissibility, held-out verdicts."""
    rows = []
    for f in fits:
        held = f["held_out"].values()
        rows.append({
            "calibration": f["name"], "variant": f["variant"], "free": " ".join(sorted(f["free"])),
            "targets": " ".join(sorted(f["targets"])), "cost": f["cost"],
            "max_abs_residual": f["max_abs_residual"],
            "targets_within_tolerance": sum(t["within_tolerance"] for t in f["targets"].values()),
            "n_targets": len(f["targets"]),
            "held_out_reproduced": sum(h["verdict"] == "reproduced" for h in held),
            "n_held_out": len(f["held_out"]), "admissible": f["admissible"],
            "pinned": " ".join(f["conditioning"]["pinned"]),
            "fitted": " ".join(f"{k}={v:.6g}" for k, v in sorted(f["fitted"].items())),
        })
    cols = ["calibration", "variant", "free", "targets", "cost", "max_abs_residual", "targets_within_tolerance",
            "n_targets", "held_out_reproduced", "n_held_out", "admissible", "pinned", "fitted"]
    write_csv(rows, cols, out)


def run_nonlinear(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                  hopf_rows: Sequence[Mapping], variants: Sequence[str], nonlinear: Mapping,
                  out: Mapping[str, str]) -> None:
    """Run the nonlinear stage for one scenario.

    Parameters
    ----------
    out : mapping
        Paths ``lyapunov`` (CSV), ``normal_form``, ``steps`` and ``claims`` (JSON).
    """
    from .nonlinear import LYAPUNOV_COLUMNS, NonlinearAnalysis, NonlinearSettings

    na = NonlinearAnalysis(models, params, hopf_rows, NonlinearSettings.from_config(nonlinear))
    write_csv(na.lyapunov_rows(variants), LYAPUNOV_COLUMNS, out["lyapunov"])
    nf = {v: na.normal_form_summary(v) for v in variants}
    write_json({v: (s if s is not None else {"absent": True, "note": "no boundary Hopf point of the "
                                             "controlled system at the configured Kc"}) for v, s in nf.items()},
               out["normal_form"])
    write_json({v: na.steps(v) for v in variants}, out["steps"])
    write_claim_values(na.claim_values(load_claims(), variants), out["claims"])


def run_simulations(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                    variants: Sequence[str], simulation: Mapping, normal_forms: Mapping | None,
                    out_dir: str | Path) -> None:
    """Run the simulation stage for one scenario: every figure case under every variant.

    Writes ``<case>.csv`` (trajectories, a ``variant`` column), ``summary.csv`` and
    ``claim_values.json`` in ``out_dir``; :func:`draw_case_figures` draws them.
    """
    from .cases import SUMMARY_COLUMNS, CaseRunner
    from .simulation import SimulationSettings

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    settings = SimulationSettings.from_config(simulation)
    cases = _cases(models, simulation)
    runner = CaseRunner(models, params, cases, settings)
    summary = []
    for name, case in cases.items():
        names = models[(variants[0], case.system)].state_names
        rows = []
        for v in variants:
            traj, outcome = runner.run(v, name)
            rows += [{"variant": v, "t": float(tt), **{s: float(x) for s, x in zip(names, traj.dx[:, k])}}
                     for k, tt in enumerate(traj.t)]
            summary.append(runner.summary_row(v, name))
        write_csv(rows, ["variant", "t", *names], out_dir / f"{name}.csv")
    write_csv(summary, SUMMARY_COLUMNS, out_dir / "summary.csv")
    write_claim_values(runner.claim_values(load_claims(), variants, normal_forms), out_dir / "claim_values.json")


def draw_case_figures(summary_path: str | Path, trajectory_paths: Mapping[str, str | Path],
                      variants: Sequence[str], title: str, out_dir: str | Path) -> None:
    """Draw ``<case>_<variant>.png/svg`` in ``out_dir`` from the simulation stage's files.

    Parameters
    ----------
    summary_path : path
        ``summary.csv`` (each case's system, gains and outcome under each variant).
    trajectory_paths : mapping
        Each case's ``<case>.csv``.
    variants : sequence of str
    title : str
        Said in every figure's title (the scenario).
    out_dir : path

    Raises
    ------
    IntermediateError
        A file that is damaged, or lacks a case or variant the figures need.
    """
    from .intermediates import IntermediateError, read_table
    from .plotting import plot_case

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rows = {(r["case"], r["variant"]): r for r in read_table(summary_path, "simulation_summary")}
    for name, path in trajectory_paths.items():
        table = read_table(path, "trajectory")
        names = [c for c in table[0] if c not in ("variant", "t")] if table else []
        for v in variants:
            case = rows.get((name, v))
            if case is None:
                raise IntermediateError(summary_path, f"no row for case {name} under the {v} model")
            mine = [r for r in table if r["variant"] == v]
            if not mine:
                raise IntermediateError(path, f"no trajectory under the {v} model")
            t = np.array([float(r["t"]) for r in mine])
            dx = np.array([[float(r[s]) for r in mine] for s in names])
            label = f"Fig. {case['figure']}" if case["figure"] else name
            gains = f", Kc = {float(case['Kc']):g}, Kn = {float(case['Kn']):g}" if case["system"] == "controlled" else ""
            plot_case(t, dx, names, f"{label}: {title}, {v} model, R = {float(case['R']):g}{gains}", case["outcome"],
                      [out_dir / f"{name}_{v}.png", out_dir / f"{name}_{v}.svg"])


def run_continuation(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float],
                     variants: Sequence[str], continuation: Mapping, R_range: tuple[float, float],
                     normal_forms: Mapping, simulations: Sequence[Mapping], out_dir: str | Path,
                     auto_runner=None) -> None:
    """The whole one-parameter bifurcation picture for every configured system and gains.

    Writes, in ``out_dir``: ``branch_Kc<Kc>_Kn<Kn>.csv`` (every equilibrium and cycle
    branch of every variant), ``special_points.csv``, ``folds.json`` (per system and gains:
    each cycle branch's start, end and folds, and the bistable R intervals, where a stable
    equilibrium and a stable cycle coexist), ``crosscheck.csv`` (against AUTO-07p when ``auto_runner`` is
    given and AUTO is installed; ``not_run`` rows otherwise) and ``diagram_<variant>.png/svg``, and ``diagram_headline.png/svg`` (both variants, two systems each).
    """
    import numpy as np

    from .bifurcation import (BRANCH_COLUMNS, SPECIAL_POINT_COLUMNS, CycleSettings, bifurcation_picture,
                              bistable_intervals)
    from .bifurcation.crosscheck import CROSSCHECK_COLUMNS, crosscheck_rows
    from .plotting import plot_bifurcation_diagram

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    settings = CycleSettings.from_config(continuation)
    info, panels, special_rows, check_rows = {}, {v: [] for v in variants}, [], []
    for spec in continuation.get("branches", []):
        system = spec["system"]
        Kc, Kn = (float(spec.get("Kc", 0.0)), float(spec.get("Kn", 0.0))) if system == "controlled" else (0.0, 0.0)
        rows = []
        for v in variants:
            m = models[(v, system)]
            context = {"variant": v, "system": system, "Kc": Kc, "Kn": Kn}
            label = f"{v}, {system}" + (f", Kc={Kc:g}, Kn={Kn:g}" if system == "controlled" else "")
            p = dict(params)
            if system == "controlled":
                p.update(Kc=Kc, Kn=Kn)
            pv = parameter_vector(p)
            pic = bifurcation_picture(linear_model(m), multilinear_forms(m), pv, R_range, settings)
            print(f"{label}: {len(pic.equilibria)} equilibrium and {len(pic.cycles)} cycle branches",
                  file=sys.stderr, flush=True)
            rows += pic.branch_rows(**context)
            special_rows += [sp.row(**context, engine="cutterdyn") for sp in pic.special_points]
            info[label] = {"cycles": {b.id: {"from_hopf": pic.origins[b.id], "end": b.end, "complete": b.complete,
                                             "n_points": len(b.points),
                                             "folds": [{"R": sp.R, "amplitude_omega1": sp.amplitude_omega1}
                                                       for sp in b.special if sp.type == "LPC"]} for b in pic.cycles},
                           "bistable_R": [list(iv) for iv in bistable_intervals(pic)],
                           "variant": v, "system": system, "Kc": Kc, "Kn": Kn}
            check_rows += crosscheck_rows(pic, m, pv, R_range, context, auto_runner)
            iw = m.state_names.index("omega1")
            panel = {"label": label, "variant": v, "system": system, "Kn": Kn,
                     "branches": [{"kind": "equilibrium", "R": b.R, "amplitude": [0.0] * len(b.R),
                                   "stable": [nu == 0 for nu in b.n_unstable]} for b in pic.equilibria]
                     + [{"kind": "cycle", "R": [pt.R for pt in b.points],
                         "amplitude": [float(pt.amplitude[iw]) for pt in b.points],
                         "stable": [pt.stable for pt in b.points]} for b in pic.cycles],
                     "special": [{"type": sp.type, "R": sp.R, "amplitude": sp.amplitude_omega1}
                                 for sp in pic.special_points]}
            panel["simulated"] = [(s_["case"], float(s_["R"]), float(s_["amplitude_omega1"])) for s_ in simulations
                                  if s_["variant"] == v and s_["outcome"] == "limit_cycle"
                                  and s_.get("system") in (None, system)
                                  and s_["amplitude_omega1"] not in ("", None)
                                  and np.isclose(float(s_.get("Kc") or 0.0), Kc) and np.isclose(float(s_.get("Kn") or 0.0), Kn)]
            panel["normal_form"] = _normal_form_overlay(normal_forms.get(v) or {}, params, system, Kc, Kn, R_range)
            panels[v].append(panel)
        x0_cols = [f"x0_{s_}" for s_ in models[(variants[0], system)].state_names]
        write_csv(rows, list(BRANCH_COLUMNS) + x0_cols, out_dir / f"branch_Kc{Kc:g}_Kn{Kn:g}.csv")
    write_csv(special_rows, SPECIAL_POINT_COLUMNS, out_dir / "special_points.csv")
    write_csv(check_rows, CROSSCHECK_COLUMNS, out_dir / "crosscheck.csv")
    write_json(info, out_dir / "folds.json")
    for v in variants:
        plot_bifurcation_diagram(panels[v], f"bifurcation diagram in R, {v} model",
                                 [out_dir / f"diagram_{v}.png", out_dir / f"diagram_{v}.svg"])
    # The report's headline: per variant, the original system beside the first controlled
    # system with a cubic gain (where the bistability lies).
    headline = []
    for v in variants:
        first = [pn for pn in panels[v] if pn["system"] == "original"][:1]
        cubic = [pn for pn in panels[v] if pn["system"] == "controlled" and pn["Kn"] > 0][:1]
        headline += first + cubic
    plot_bifurcation_diagram(headline, "bifurcation diagrams in R, " + " and ".join(variants) + " models",
                             [out_dir / "diagram_headline.png", out_dir / "diagram_headline.svg"],
                             panel_height=1.9)


def _normal_form_overlay(nf: Mapping, params: Mapping, system: str, Kc: float, Kn: float,
                         R_range: tuple[float, float]) -> list:
    """The normal form's cycle amplitude near R0*, for the controlled system at its Kc."""
    import numpy as np
    import sympy as sp

    if not nf or nf.get("absent") or system != "controlled" or not np.isclose(Kc, nf["Kc"]):
        return []
    a = float(sp.sympify(nf["a"]["expression"]).subs({sp.Symbol("Kn"): Kn, sp.Symbol("chi"): params["chi"]}))
    R = np.linspace(max(R_range[0], 0.9 * nf["R0"]), min(R_range[1], 1.1 * nf["R0"]), 200)
    r2 = -nf["delta_r"] * (R - nf["R0"]) / a
    amp = np.where(r2 > 0, np.sqrt(np.abs(r2)), np.nan) * nf["omega1_per_unit_r"]
    return [(f"normal form, Kn={Kn:g}", R, amp)]


def run_chi_sweep(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float], variant: str,
                  simulation: Mapping, out: Mapping[str, str], lyapunov: Sequence[Mapping] = (),
                  normal_form: Mapping | None = None) -> None:
    """The chi sweep of one scenario and variant, and the χ-set of every χ-dependent claim.

    ``out`` holds the paths ``csv``, ``json``, ``png``, ``svg`` (the sweep) and ``claims``
    (``chi_claims_<variant>.csv``), ``consistency`` (``chi_consistency_<variant>.json``),
    ``claims_png``, ``claims_svg`` (claims against χ); ``lyapunov`` and ``normal_form`` are
    the nonlinear stage's rows and the variant's normal form (the exact sets come from them).
    """
    import numpy as np

    from .batch import BATCH_RTOL
    from .chi_claims import CHI_CLAIM_COLUMNS, ChiSet, consistency, exact_chi_sets, refine_changes
    from .plotting import plot_chi_claims, plot_chi_sweep
    from .simulation import SimulationSettings
    from .sweeps import SWEEP_COLUMNS, case_outcomes, chi_sweep, figure_claim_cases, judge_figure_claim

    settings = SimulationSettings.from_config(simulation)
    cases = _cases(models, simulation)
    sw = dict(simulation.get("chi_sweep", {}))
    lo, hi = sw.get("range", (-100.0, 100.0))
    chi = np.linspace(lo, hi, int(sw.get("n", 41)))
    all_claims = load_claims()
    claims = [c for c in all_claims if c.stage == "simulation"]
    rtol = float(sw.get("rtol", BATCH_RTOL))
    rows, summary = chi_sweep(models, params, cases, claims, variant, chi, settings, rtol,
                              progress=lambda msg: print(msg, file=sys.stderr, flush=True))
    write_csv(rows, SWEEP_COLUMNS, out["csv"])
    write_json(summary, out["json"])
    ids = list(summary["claims"])
    holds = np.array([[r["holds"] for r in rows if r["claim"] == cid] for cid in ids])
    plot_chi_sweep(chi, ids, holds, f"figure claims against chi, {variant} model", [out["png"], out["svg"]])
    if "claims" not in out:
        return
    # Figure claims: the grid's verdicts, each change refined by bisection.
    steps = int(sw.get("bisect", 8))
    by_id = {c.id: c for c in claims}
    sets = []
    for k, cid in enumerate(ids):
        c = by_id[cid]

        def evaluate(xs, c=c):
            res = {n: case_outcomes(models, params, cases[n], variant, xs, settings, rtol) for n in figure_claim_cases(c)}
            return [h for h, _, _, _ in judge_figure_claim(c, res)]

        iv, ends = refine_changes(evaluate, chi, holds[k], steps)
        sets.append(ChiSet(cid, iv, ends, f"sweep of {len(chi)} values, {steps} bisections per change"))
    print(f"chi claims {variant}: figure claims refined", file=sys.stderr, flush=True)
    exact, skipped = exact_chi_sets(all_claims, variant, lyapunov, normal_form, (float(lo), float(hi)))
    skipped += [{"claim": c.id, "why": "its trend needs a simulation per chi; judged at the scenario's chi only"}
                for c in all_claims if c.stage == "simulation" and not figure_claim_cases(c)]
    sets = exact + sets
    write_csv([s.row() for s in sets], CHI_CLAIM_COLUMNS, out["claims"])
    doc = consistency(sets, (float(lo), float(hi)), float(params["chi"]))
    doc.update(variant=variant, not_analysed=skipped,
               methods={s.claim: s.method for s in sets}, notes={s.claim: s.note for s in sets if s.note})
    write_json(doc, out["consistency"])
    plot_chi_claims(sets, (float(lo), float(hi)), float(params["chi"]), f"where each chi-dependent claim holds, "
                    f"{variant} model", [out["claims_png"], out["claims_svg"]])


def run_basins(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float], variant: str,
               simulation: Mapping, basins: Mapping, branch_rows: Sequence[Mapping], out: Mapping[str, str]) -> None:
    """Basins of the bistable case on a 2-D slice: ``csv``, ``json``, ``png``, ``svg`` paths.

    The slice passes through the equilibrium along d1 = (1, ..., 1)/sqrt(n) (the paper's
    initial conditions lie on it) and d2, the real part of the least stable eigenvector
    orthogonalized to d1. Cycles from the continuation at the case's R are overlaid,
    projected onto the slice.
    """
    import numpy as np

    from .batch import BATCH_RTOL, compiled_rhs, integrate_batch
    from .bifurcation import OrbitPoint, ShootingProblem, orbit_at
    from .plotting import plot_basins
    from .simulation import SimulationSettings, classify_statistics

    settings = SimulationSettings.from_config(simulation)
    name = basins.get("case", "fig5")
    cfg_case = simulation["cases"][name]
    m = models[(variant, cfg_case["system"])]
    case = _cases({(variant, cfg_case["system"]): m}, {**simulation, "cases": {name: cfg_case}})[name]
    over = {"R": case.R} | ({"Kc": case.Kc, "Kn": case.Kn} if case.system == "controlled" else {})
    p = parameter_vector(params, **over)
    lm = linear_model(m)
    x_eq = nearest_equilibrium(lm, p)
    if x_eq is None:
        raise ValueError(f"basins: no equilibrium for case {name}")
    n = lm.n
    d1 = np.ones(n) / np.sqrt(n)
    w, V = np.linalg.eig(lm.jacobian(x_eq, p))
    v = np.real(V[:, int(np.argmax(w.real))])
    d2 = v - (v @ d1) * d1
    d2 /= np.linalg.norm(d2)
    ext = float(basins.get("extent", 1.0)) * np.sqrt(n)
    k = int(basins.get("n", 41))
    a = np.linspace(-ext, ext, k)
    b = np.linspace(-ext, ext, k)
    A, B = np.meshgrid(a, b)
    X0 = x_eq + A.reshape(-1, 1) * d1 + B.reshape(-1, 1) * d2
    N = X0.shape[0]
    iw = m.state_names.index("omega1")
    print(f"basins {variant}: integrating {N} initial conditions over {case.t_end:g} s", file=sys.stderr, flush=True)
    st = integrate_batch(compiled_rhs(m), X0, np.tile(p, (N, 1)), np.tile(x_eq, (N, 1)), case.t_end,
                         settings.bound, settings.window, iw, float(basins.get("rtol", BATCH_RTOL)))
    outcomes = [classify_statistics(st.t_diverge[j], st.size0[j], st.r1[j], st.r2[j], st.amp1[j], st.amp2[j],
                                    st.amp_w1[j], st.period[j] if np.isfinite(st.period[j]) else None, settings)[0]
                for j in range(N)]
    rows = [{"a": float(A.ravel()[j]), "b": float(B.ravel()[j]), "outcome": outcomes[j]} for j in range(N)]
    write_csv(rows, ["a", "b", "outcome"], out["csv"])

    # Cycles at the case's R, from the continued branch of the case's system and gains.
    cycles = []
    mine = [r for r in branch_rows if r["variant"] == variant and r.get("kind", "cycle") == "cycle"]
    problem = ShootingProblem(lm, p)
    for j in range(len(mine) - 1):
        r0, r1 = mine[j], mine[j + 1]
        if r0["branch"] != r1["branch"] or (float(r0["R"]) - case.R) * (float(r1["R"]) - case.R) > 0:
            continue
        start = OrbitPoint(x0=np.array([float(r0[f"x0_{s}"]) for s in m.state_names]), T=float(r0["period"]),
                           R=float(r0["R"]), multipliers=np.array([]), amplitude=np.ones(n))
        try:
            orb = orbit_at(problem, start, case.R)
        except RuntimeError:
            continue
        X = problem.samples(orb.x0, orb.T, case.R, 300) - x_eq
        cycles.append({"stable": orb.stable, "a": (X @ d1).tolist(), "b": (X @ d2).tolist()})
    paper = {f"x0 = {s:g}": [s * np.sqrt(n), 0.0] for s in basins.get("paper_ic", [0.1, 0.7])}
    counts = {o: outcomes.count(o) for o in sorted(set(outcomes))}
    write_json({"case": name, "variant": variant, "R": case.R, "slice": {"d1": d1, "d2": d2}, "counts": counts,
                "cycles_overlaid": len(cycles), "cycle_stability": [c["stable"] for c in cycles],
                "paper_initial_conditions": paper}, out["json"])
    plot_basins(a, b, np.array(outcomes).reshape(k, k), cycles, paper,
                f"{name}: basins on a slice, {variant} model, R = {case.R:g}", [out["png"], out["svg"]])


def run_chart(models: Mapping[tuple[str, str], StateModel], params: Mapping[str, float], variants: Sequence[str],
              chart: Mapping, R_range: tuple[float, float], Kc_range: tuple[float, float],
              continuation: Mapping, nonlinear: Mapping, temperature: Mapping, simulation: Mapping,
              out_dir: str | Path, auto_runner=None) -> None:
    """The controller design chart of one scenario, for every variant (the controlled system).

    The chart is over (x, y) at each value of a held parameter (``chart.x``, ``chart.y``,
    ``chart.at``; by default (R, Kn) at each Kc), x in ``chart.x_range`` (R: ``R_range``) and
    the held parameter's Hopf curve in ``chart.at_range`` (Kc: ``Kc_range``). Writes, in
    ``out_dir``, with those parameters' names for columns and keys: ``hopf_curve_<variant>.csv``
    (the Hopf curve of the operating equilibrium continued in (x, held), l1 along it at the
    chart's first y), ``bautin_<variant>.json``, ``lpc_curve_<variant>.csv``,
    ``regions_<variant>.csv``, ``chart_<variant>.png/svg``, where x is R also
    ``chart_T_<variant>.png/svg`` (winding temperature, y), ``chart.json`` (the findings per
    variant and held value) and ``crosscheck.csv`` (against AUTO-07p's two-parameter
    continuations).
    """
    import numpy as np

    from .bifurcation.chart import REGION_COLUMNS, ChartSettings, design_chart
    from .bifurcation.codim2 import continue_hopf_curve, higher_forms
    from .bifurcation.crosscheck import CROSSCHECK_COLUMNS, chart_crosscheck_rows
    from .config import chart_axes
    from .linear import relabel_parameters
    from .plotting import plot_design_chart
    from .simulation import SimulationSettings
    from .temperature import CopperLaw

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    settings = ChartSettings.from_config(chart)
    law = CopperLaw.from_config(temperature)
    sim = SimulationSettings.from_config(simulation)
    x, y, at, at_values = chart_axes(chart)
    x_range = tuple(R_range) if x == "R" else tuple(float(v) for v in chart["x_range"])
    at_range = tuple(Kc_range) if at == "Kc" else tuple(float(v) for v in chart["at_range"])
    # The chart works in the places R (x), Kn (y) and Kc (held): its results are renamed back.
    names = {"R": x, "Kn": y, "Kc": at, "R_from": f"{x}_from", "R_to": f"{x}_to", "R_sample": f"{x}_sample"}

    def named(rows):
        return [{names.get(k, k): v for k, v in r.items()} for r in rows]

    def value(entry, name):  # a branch's or case's value of a parameter: absent gains are 0
        if name in entry:
            return float(entry[name])
        return None if name == "R" else 0.0 if name in ("Kc", "Kn") else float(params[name])

    summary, checks = {}, []
    for v in variants:
        m, p = relabel_parameters(models[(v, "controlled")], parameter_vector(params), {"R": x, "Kn": y, "Kc": at})
        lm, forms, higher = linear_model(m), multilinear_forms(m), higher_forms(m)
        hopf_rows, bautin, lpc_rows, region_rows, per_Kc = [], [], [], [], {}
        for Kc in at_values:
            marks = sorted({value(b, y) for b in continuation.get("branches", [])
                            if b["system"] == "controlled" and value(b, y) is not None
                            and np.isclose(value(b, at) or 0.0, Kc)}
                           | ({float(k) for k in nonlinear.get("Kn", [])} if y == "Kn" else set()))
            ch = design_chart(m, lm, forms, higher, p, Kc, x_range, settings, Kn_marks=marks, simulation=sim)
            print(f"{v}, {at} = {Kc:g}: {x}0* = {ch.R0}, {len(ch.bautin)} Bautin point(s), {len(ch.lpc)} folds on "
                  f"the curve, checks {ch.check_counts()}", file=sys.stderr, flush=True)
            bautin += ch.bautin
            lpc_rows += ch.lpc
            region_rows += ch.regions
            if ch.R0 is not None and not hopf_rows:
                # The Hopf curve in (x, held) through this Hopf point; l1 along it at the first y.
                q = np.array(p, dtype=float)
                q[[PARAMETER_INDEX["R"], PARAMETER_INDEX["Kc"], PARAMETER_INDEX["Kn"]]] = ch.R0, Kc, ch.y_start
                curve = continue_hopf_curve(m, lm, forms, q, "Kc", _operating_point(lm, q),
                                            ch.omega0, x_range, at_range, higher=higher)
                hopf_rows = [{"Kc": k, "R": r, "omega0": w, "l1": l} for r, k, w, l in
                             zip(curve.R, curve.other, curve.omega0, curve.l1)]
                bautin += [{"Kc": b.gains["Kc"], "R": b.R, "Kn": ch.y_start, "omega0": b.omega0, "l2": b.l2}
                           for b in curve.bautin]
                checks += chart_crosscheck_rows(m, q, curve, ch, x_range, at_range, settings.y_range,
                                                {"variant": v}, auto_runner, names=names)
            per_Kc[f"{Kc:g}"] = _chart_findings(ch, marks, law if x == "R" else None, names)
            cases = [(f"Fig. {c.get('figure', name)}", value(c, x), value(c, y))
                     for name, c in simulation.get("cases", {}).items()
                     if c["system"] == "controlled" and np.isclose(value(c, at) or 0.0, Kc)
                     and value(c, x) is not None and value(c, y) is not None]
            data = {"regions": ch.regions, "Kn_grid": ch.Kn_grid.tolist(), "R0": ch.R0, "hopf_line": ch.hopf_line,
                    "special_at": ch.special_at, "other_lines": ch.other_lines, "lpc": ch.lpc, "bautin": ch.bautin,
                    "R_window": list(x_range)}
            tag = "" if len(at_values) == 1 else f"_{at}{Kc:g}"
            labels = {"xlabel": None if x == "R" else _axis_label(x), "ylabel": _axis_label(y)}
            plot_design_chart(data, f"controller design chart, {v} model, {at} = {Kc:g}",
                              [out_dir / f"chart{tag}_{v}.png", out_dir / f"chart{tag}_{v}.svg"], marks=cases,
                              **labels)
            if x == "R":
                plot_design_chart(data, f"controller design chart in winding temperature, {v} model, {at} = {Kc:g}",
                                  [out_dir / f"chart_T{tag}_{v}.png", out_dir / f"chart_T{tag}_{v}.svg"],
                                  to_x=law.temperature, xlabel="winding temperature [°C] (copper law)", marks=cases,
                                  ylabel=labels["ylabel"])
        write_csv(named(hopf_rows), [names[k] for k in ("Kc", "R")] + ["omega0", "l1"], out_dir / f"hopf_curve_{v}.csv")
        write_json(named(bautin), out_dir / f"bautin_{v}.json")
        write_csv(named(lpc_rows), [names[k] for k in ("Kc", "Kn", "R")] + ["amplitude_omega1", "period"],
                  out_dir / f"lpc_curve_{v}.csv")
        write_csv(named(region_rows), [names.get(k, k) for k in REGION_COLUMNS], out_dir / f"regions_{v}.csv")
        summary[v] = per_Kc
    write_json(summary, out_dir / "chart.json")
    write_csv(checks, CROSSCHECK_COLUMNS, out_dir / "crosscheck.csv")


def _axis_label(name: str) -> str:
    """A parameter's axis label: K_n, K_c, ... as mathtext, others as they are."""
    if len(name) > 1 and name[0] == "K":
        return f"${name[0]}_{name[1:]}$" if len(name) == 2 else f"${name[0]}_{{{name[1:]}}}$"
    return name


def _operating_point(lm: LinearModel, q) -> "np.ndarray":
    x = nearest_equilibrium(lm, q)
    if x is None:
        raise EquilibriumError("no operating equilibrium at the chart's Hopf point")
    return x


def _chart_findings(ch, marks: Sequence[float], law, names: Mapping[str, str]) -> dict:
    """What the chart says at one held value: the soft-onset y, the widest bistable interval in
    x (and, x being R, in temperature) at each configured y, whether each removes the
    bistability, the check counts. Keys carry the axes' names (``at_Kn``, ``bistable_R``)."""
    import numpy as np

    x, y = names["R"], names["Kn"]
    out = {"R0": ch.R0, "omega0": ch.omega0, "bautin": [{names.get(k, k): v for k, v in b.items()} for b in ch.bautin],
           "check_counts": ch.check_counts(), "soft_onset": None, f"at_{y}": {}}
    for b in ch.bautin:
        out["soft_onset"] = {y: b["Kn"], "side": b["soft_side"]}  # where l1 < 0: supercritical
    for k in marks:
        rows = [r for r in ch.regions if np.isclose(r["Kn"], k) and r["label"] == "bistable"]
        widest = max(rows, key=lambda r: r["R_to"] - r["R_from"], default=None)
        found = {f"bistable_{x}": [widest["R_from"], widest["R_to"]] if widest else None}
        if law is not None:
            found["bistable_T"] = [law.temperature(widest["R_from"]), law.temperature(widest["R_to"])] if widest else None
        out[f"at_{y}"][f"{k:g}"] = {**found, "bistable": widest is not None}
    return out