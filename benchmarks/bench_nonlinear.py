"""Benchmark: the whole nonlinear stage for one scenario (target: under 30 s on 2 cores).

Prepares the stage's inputs (derivation, the eig_mechanical calibration, the stability
stage) untimed, then times the nonlinear stage exactly as the pipeline runs it, for
both model variants. Prints the figures.

    python benchmarks/bench_nonlinear.py [--repeat N]
"""

from __future__ import annotations

import argparse
import csv
import tempfile
import time
from pathlib import Path

from cutterdyn.pipeline.scenarios import apply_fit, scenario_spec
from cutterdyn.pipeline.config import load_config
from cutterdyn.model.derivation.results import derive_all
from cutterdyn.files import read_json
from cutterdyn.stages.calibrate import run_calibration
from cutterdyn.stages.nonlinear import run_nonlinear
from cutterdyn.stages.stability import run_stability

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--scenario", default="eig_mechanical")
    args = ap.parse_args()
    cfg = load_config(ROOT / "config.yaml")
    models = derive_all().models
    variants = ["derived", "printed"]
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        spec = scenario_spec(cfg, args.scenario)
        fit = None
        if spec["calibration"]:
            cal = cfg["calibrations"][args.scenario]
            fit = run_calibration(args.scenario, cal, scenario_spec(cfg, cal["base"])["parameters"], models,
                                  cfg["stability"], str(d / "fit.json"))
        params, prov = apply_fit(spec, fit)
        run_stability(models, params, prov, variants, cfg["stability"], spec["title"], out={
            "hopf": d / "hopf.csv", "claims": d / "sv.json", "equilibria": d / "eq.json", "scan": d / "scan.csv",
            "parameters": d / "p.json", "map_csv": str(d / "m_{variant}.csv"), "map_png": str(d / "m_{variant}.png"),
            "map_svg": str(d / "m_{variant}.svg")})
        rows = list(csv.DictReader(open(d / "hopf.csv", newline="")))
        times = []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            run_nonlinear(models, params, rows, variants, cfg.get("nonlinear", {}), out={
                "lyapunov": d / "l.csv", "normal_form": d / "nf.json", "steps": d / "st.json", "claims": d / "nc.json"})
            times.append(time.perf_counter() - t0)
        n_hopf = sum(r["kind"] == "hopf" for r in rows)
        nf = read_json(d / "nf.json")
    print(f"scenario {args.scenario}: {n_hopf} Hopf points, variants {', '.join(variants)}")
    print(f"normal form computed for: {', '.join(v for v in variants if not nf[v].get('absent'))}")
    print("nonlinear stage wall time [s]: " + ", ".join(f"{t:.2f}" for t in times)
          + f" (best {min(times):.2f}, target < 30)")


if __name__ == "__main__":
    main()
