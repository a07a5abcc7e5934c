"""Drive trains of growing size: the paper's PMSM driving a chain of m inertias by its energies.

Each inertia is coupled to the next by K and C, the load's gamma and chi act on the last; the
states are I_q, m - 1 twist angles and m speeds (2m states). For each size the stages are timed
in one process, each from a fresh model: the config check (``validate_config``), the derivation
(``model_record``), the crossings over R on every equilibrium branch (what ``cutterdyn hopf``
computes), l1 at each Hopf point (``cutterdyn lyapunov``) and the continuation of equilibria and
cycles (``cutterdyn continue``: the cycle families from every Hopf point, with how many reach
their natural ends, not ``incomplete``). With ``--study`` also the whole study of the scenario
without cases (rule ``scenario_analysis`` from the model's record: crossings, l1, normal forms,
the continuation and, where AUTO-07p is installed, its cross-check on two threads, as the rule
runs a study of one scenario on two cores, with how many rows agree).
The last line fits the growth exponent of each stage's seconds in the number of states. With
``--auto`` AUTO-07p's Hopf points on the same model are set beside the own (``cutterdyn continue
--engine auto``; minutes at 18 states).

Usage: ``python benchmarks/bench_scaling.py [--sizes 2 3 5 9] [--study] [--auto]``.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np


def chain_config(m: int) -> dict:
    """The study config of the PMSM driving ``m`` inertias (2m states), continued in R over [0.01, 0.2]."""
    th, om = [f"theta{i}" for i in range(m)], [f"omega{i}" for i in range(m)]
    model = {
        "title": f"the paper's PMSM driving a chain of {m} inertias",
        "coordinates": {"e_a": "i_a", "e_b": "i_b", "e_c": "i_c", **dict(zip(th, om))},
        "parameters": {"R": 0.09, "L": 0.0023, "H": 6.2e-05, "psi_f": 3.8, "K": 4.0e5, "C": 10.0, "J": 100.0,
                       "gamma": 80.0, "chi": 10.0, "kappa": 0.0, "T_L": 0.0, "Kc": 1.5, "Kn": 0.0},
        "energies": {
            "kinetic": " + ".join(f"J*{w}**2/2" for w in om),
            "potential": " + ".join(f"K*({th[i - 1]} - {th[i]})**2/2" for i in range(1, m)),
            "magnetic": "L*(i_a**2 + i_b**2 + i_c**2)/2 + H*(i_a*i_b + i_b*i_c + i_a*i_c) + psi_f*(i_a*cos(theta0)"
                        " + i_b*cos(theta0 - 2*pi/3) + i_c*cos(theta0 + 2*pi/3))",
            "dissipation": "R*(i_a**2 + i_b**2 + i_c**2)/2 + "
                           + " + ".join(f"C*({om[i - 1]} - {om[i]})**2/2" for i in range(1, m)),
            "forces": {th[-1]: f"T_L + kappa + gamma*{om[-1]} + chi*{om[-1]}**2"}},
        "transform": {"park": "theta0", "rates": ["i_a", "i_b", "i_c"], "to": ["i_d", "i_q", "i_0"],
                      "forces": {"i_q": "Kc*omega0 + Kn*omega0**3"}, "held": ["i_d", "i_0"]},
        "states": {"I_q": "i_q", **{f"alpha{i}": f"{th[i - 1]} - {th[i]}" for i in range(1, m)}, **{w: w for w in om}},
        "measured_state": "omega0",
    }
    return {"title": f"chain of {m}", "models": {"chain": model},
            "scenarios": {"chain": {"model": "chain", "continuation_parameter": "R", "range": [0.01, 0.2],
                                    "equilibrium_seed": [0.0] * (2 * m)}},
            "run": {"scenarios": ["chain"]}}


def _timed(fn):
    t = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t


def measure(m: int, work: Path, study: bool = False) -> dict:
    """Seconds of each stage for ``m`` inertias, and the Hopf points found (``study``: also the
    whole scenario analysis, and its cross-check rows by verdict)."""
    from cutterdyn.bifurcation.branch_crossings import crossings_on_branches
    from cutterdyn.bifurcation.picture import bifurcation_picture
    from cutterdyn.linear.numeric import linear_model
    from cutterdyn.model import configured as configured_module
    from cutterdyn.nonlinear.lyapunov import crossing_records, multilinear_forms
    from cutterdyn.pipeline.config import validate_config
    from cutterdyn.pipeline.scenarios import resolve_model_scenario
    from cutterdyn.stages.model_record import run_model_record

    cfg = chain_config(m)
    checked, t_check = _timed(lambda: validate_config(cfg))
    _, t_derive = _timed(lambda: run_model_record(checked, "chain", work / f"chain{m}.json"))
    sc = resolve_model_scenario(checked, "chain")
    lm = linear_model(sc.model)
    crossings, t_cross = _timed(lambda: crossings_on_branches(lm, sc.parameters, (0.01, 0.2), 400, seed=sc.seed,
                                                              seeds=sc.equilibrium_seeds(sc.parameters, 0.01)))
    hopf = [c for c in crossings if c.kind == "hopf"]
    records, t_l1 = _timed(lambda: crossing_records(hopf, multilinear_forms(sc.model), sc.parameters))
    pic, t_cont = _timed(lambda: bifurcation_picture(lm, multilinear_forms(sc.model), sc.parameters, (0.01, 0.2),
                                                      seeds=sc.equilibrium_seeds(sc.parameters, 0.01)))
    del configured_module
    t_study, verdicts = None, {}
    if study:
        from collections import Counter

        from cutterdyn.bifurcation.auto.fortran import auto_available
        from cutterdyn.bifurcation.auto.runner import AutoRunner
        from cutterdyn.files import read_csv
        from cutterdyn.stages.scenario_analysis import run_scenario_analysis

        out = work / f"study{m}"
        out.mkdir(exist_ok=True)
        # The threads a study of one scenario gets on two cores (rule scenario_analysis).
        runner = None if auto_available() else AutoRunner(threads=2)
        _, t_study = _timed(lambda: run_scenario_analysis(checked, "chain", out, runner, work / f"chain{m}.json"))
        verdicts = dict(Counter(r["verdict"] for r in read_csv(out / "crosscheck.csv")))
    return {"inertias": m, "states": 2 * m, "check": t_check, "derive": t_derive, "crossings": t_cross, "l1": t_l1,
            "continuation": t_cont, "study": t_study, "verdicts": verdicts, "families": len(pic.cycles),
            "complete": sum(1 for b in pic.cycles if b.complete),
            "hopf": [r["value"] for r in records], "l1_values": [r["l1"] for r in records]}


def _auto_hopf(m: int, work: Path) -> list[float]:
    import json
    import subprocess
    import sys

    import yaml

    path = work / f"chain{m}.yaml"
    path.write_text(yaml.safe_dump(chain_config(m), sort_keys=False))
    out = subprocess.run([sys.executable, "-m", "cutterdyn.cli", "continue", "--config", str(path), "--scenario",
                          "chain", "--over-range", "0.01", "0.2", "--engine", "auto"], capture_output=True, text=True)
    points = json.loads(out.stdout).get("special_points", []) if out.returncode == 0 else []
    return sorted({round(s["value"], 12) for s in points if s["type"] == "HB"})


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", nargs="*", type=int, default=[2, 3, 5, 9], help="numbers of inertias")
    parser.add_argument("--study", action="store_true", help="also time the whole study of the scenario")
    parser.add_argument("--auto", action="store_true", help="set AUTO-07p's Hopf points beside the own")
    args = parser.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        print(f"{'inertias':>8} {'states':>6} {'check s':>8} {'derive s':>9} {'crossings s':>11} {'l1 s':>6} hopf "
              f"{'continuation s':>14} families (complete)")
        for m in args.sizes:
            r = measure(m, work, args.study)
            rows.append(r)
            print(f"{m:8d} {2 * m:6d} {r['check']:8.2f} {r['derive']:9.2f} {r['crossings']:11.2f} {r['l1']:6.2f} "
                  f"{len(r['hopf']):4d} {r['continuation']:14.2f} {r['families']} ({r['complete']})", flush=True)
            if args.study:
                print(f"         study (scenario_analysis): {r['study']:.2f} s; cross-check {r['verdicts']}", flush=True)
            if args.auto:
                auto = _auto_hopf(m, work)
                ours = sorted(r["hopf"])
                unmatched = [a for a in auto if not any(abs(a - o) <= 1e-8 * max(abs(a), 1.0) for o in ours)]
                print(f"         AUTO-07p: {len(auto)} Hopf points, {len(auto) - len(unmatched)} within 1e-8 of ours; "
                      f"not ours: {[f'{a:.9g}' for a in unmatched]}", flush=True)
    if len(rows) >= 2:
        n = np.log([r["states"] for r in rows])
        fits = {k: np.polyfit(n, np.log([max(r[k], 1e-3) for r in rows]), 1)[0]
                for k in ("check", "derive", "crossings", "l1", "continuation") + (("study",) if args.study else ())}
        print("growth exponent in the states: " + ", ".join(f"{k} {v:.2f}" for k, v in fits.items()))


if __name__ == "__main__":
    main()
