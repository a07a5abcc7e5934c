"""Benchmark: cycle continuation, cutterdyn's shooting against AUTO-07p's collocation.

For each configured system and gains of one scenario (default eig_T35, printed model),
computes the cycle branches from the Hopf points of the branch through the analysed
equilibrium with both engines, and prints milliseconds per cycle point for each
(target: cutterdyn within 3x of AUTO), then times the whole continuation stage as the
pipeline runs it (target: <= 15 s per scenario on 2 cores).

    python benchmarks/bench_continuation.py [--scenario NAME] [--variant printed]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from cutterdyn.bifurcation.picture import bifurcation_picture
from cutterdyn.bifurcation.auto.runner import AutoRunner
from cutterdyn.pipeline.scenarios import apply_fit, scenario_spec
from cutterdyn.pipeline.config import load_config
from cutterdyn.model.derivation.results import derive_all
from cutterdyn.linear.numeric import linear_model
from cutterdyn.parameters import parameter_vector
from cutterdyn.nonlinear.lyapunov import multilinear_forms
from cutterdyn.stages.calibrate import run_calibration
from cutterdyn.stages.continuation import run_continuation

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="eig_T35")
    ap.add_argument("--variant", default="printed")
    args = ap.parse_args()
    cfg = load_config(ROOT / "config.yaml")
    models = derive_all().models
    spec = scenario_spec(cfg, args.scenario)
    fit = None
    with tempfile.TemporaryDirectory() as tmp:
        if spec["calibration"]:
            cal = cfg["calibrations"][args.scenario]
            fit = run_calibration(args.scenario, cal, scenario_spec(cfg, cal["base"])["parameters"], models,
                                  cfg["stability"], str(Path(tmp) / "fit.json"))
        params, _ = apply_fit(spec, fit)
        R_range = tuple(cfg["stability"]["R_range"])
        runner = AutoRunner()
        print(f"scenario {args.scenario}, {args.variant} model, R in [{R_range[0]:g}, {R_range[1]:g}]")
        print(f"{'system, gains':32s} {'engine':10s} {'branches':>8s} {'points':>7s} {'ms/point':>9s}")
        totals = {"cutterdyn": [0.0, 0], "auto": [0.0, 0]}
        for b in cfg["continuation"]["branches"]:
            system = b["system"]
            gains = {"Kc": float(b.get("Kc", 0)), "Kn": float(b.get("Kn", 0))} if system == "controlled" else {}
            m = models[(args.variant, system)]
            p = parameter_vector(params, **gains)
            lm, forms = linear_model(m), multilinear_forms(m)
            bifurcation_picture(lm, forms, p, R_range)  # compile and warm up, untimed
            t0 = time.perf_counter()
            pic = bifurcation_picture(lm, forms, p, R_range)
            t_all = time.perf_counter() - t0
            t0 = time.perf_counter()
            from cutterdyn.bifurcation.picture import equilibrium_picture

            equilibrium_picture(lm, p, R_range, forms)
            t_cyc = t_all - (time.perf_counter() - t0)
            n = sum(len(c.points) for c in pic.cycles)  # cycle points; the equilibria take milliseconds
            label = f"{system} " + " ".join(f"{k}={v:g}" for k, v in gains.items())
            print(f"{label:32s} {'cutterdyn':10s} {len(pic.cycles):8d} {n:7d} {1e3 * t_cyc / max(n, 1):9.2f}")
            totals["cutterdyn"][0] += t_cyc
            totals["cutterdyn"][1] += n
            if runner.reason:
                print(f"{'':32s} {'auto':10s} skipped: {runner.reason}")
                continue
            starts = [(b.x[0], b.R[0], 1.0 if b.R[0] <= R_range[0] else -1.0) for b in pic.equilibria
                      if b.origin.startswith("equilibrium found")]
            t0 = time.perf_counter()
            auto = runner.picture(m, p, starts, R_range,
                                  state_scale=np.max([np.max(np.abs(b.x), axis=0) for b in pic.equilibria], axis=0))
            t_auto = time.perf_counter() - t0
            na = sum(len(c.points) for c in auto.cycles.values()) + sum(len(b.points) for b in auto.equilibria)
            print(f"{'':32s} {'auto':10s} {len(auto.cycles):8d} {na:7d} {1e3 * t_auto / max(na, 1):9.2f}"
                  "  (incl. compiling the equations file)")
            totals["auto"][0] += t_auto
            totals["auto"][1] += na
        for k, (t, n) in totals.items():
            if n:
                print(f"all branches, {k}: {n} points, {1e3 * t / n:.2f} ms per point")
        if totals["auto"][1] and totals["cutterdyn"][1]:
            ratio = (totals["cutterdyn"][0] / totals["cutterdyn"][1]) / (totals["auto"][0] / totals["auto"][1])
            print(f"cutterdyn / AUTO time per point: {ratio:.2f} (target <= 3)")
        sims = []
        t0 = time.perf_counter()
        run_continuation(models, params, cfg["run"]["variants"], cfg["continuation"], R_range, {}, sims,
                         Path(tmp) / "continuation", auto_runner=runner)
        print(f"whole continuation stage, both variants, with the AUTO cross-check: "
              f"{time.perf_counter() - t0:.1f} s (target <= 15)")


if __name__ == "__main__":
    main()
