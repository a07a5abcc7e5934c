"""Benchmark: the whole bifurcation picture, cutterdyn's shooting against AUTO-07p's collocation.

For each configured system and gains of one scenario (default eig_T35, printed model), times
the whole picture with each engine, as the pipeline runs it: every equilibrium branch, the
cycles from every Hopf point to their ends, every special point located. The headline is the
wall time of both (target: cutterdyn at most 1x AUTO), with how well the two agree: the
cross-check's rows (every special point, the ends and points along each family) and the largest
relative difference of the special points' R. Per-point times follow as a second line, then the
whole continuation stage (target: <= 15 s per scenario on 2 cores).

    python benchmarks/bench_continuation.py [--scenario NAME] [--variant printed]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections import Counter
from pathlib import Path

from cutterdyn.bifurcation.picture import bifurcation_picture
from cutterdyn.bifurcation.auto.runner import AutoRunner
from cutterdyn.bifurcation.auto_drive import auto_picture, cycle_meshes
from cutterdyn.bifurcation.crosscheck import crosscheck_rows
from cutterdyn.bifurcation.shooting import ShootingProblem
from cutterdyn.pipeline.scenarios import apply_fit, scenario_spec
from cutterdyn.pipeline.config import load_config
from cutterdyn.model.derivation.results import derive_all
from cutterdyn.linear.numeric import linear_model
from cutterdyn.parameters import parameter_vector
from cutterdyn.nonlinear.lyapunov import multilinear_forms
from cutterdyn.stages.calibrate import run_calibration
from cutterdyn.stages.continuation import run_continuation

ROOT = Path(__file__).resolve().parents[1]


class _Computed:
    """A runner that hands the cross-check the AUTO picture already timed."""

    reason = None

    def __init__(self, pic):
        self.pic = pic

    def picture(self, *args, **kwargs):
        return self.pic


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
        print(f"{'system, gains':26s} {'cutterdyn [s]':>13s} {'AUTO [s]':>9s} {'ratio':>6s} {'points':>12s} "
              f"{'cross-check':>22s} {'special R':>10s}")
        wall = {"cutterdyn": 0.0, "auto": 0.0}
        points = {"cutterdyn": 0, "auto": 0}
        verdicts: Counter = Counter()
        for b in cfg["continuation"]["branches"]:
            system = b["system"]
            gains = {"Kc": float(b.get("Kc", 0)), "Kn": float(b.get("Kn", 0))} if system == "controlled" else {}
            m = models[(args.variant, system)]
            p = parameter_vector(params, **gains)
            lm, forms = linear_model(m), multilinear_forms(m)
            label = f"{system} " + " ".join(f"{k}={v:g}" for k, v in gains.items())
            bifurcation_picture(lm, forms, p, R_range)  # compile and warm up, untimed
            t0 = time.perf_counter()
            pic = bifurcation_picture(lm, forms, p, R_range)
            t_ours = time.perf_counter() - t0
            n = sum(len(c.points) for c in pic.cycles) + sum(len(e.R) for e in pic.equilibria)
            wall["cutterdyn"] += t_ours
            points["cutterdyn"] += n
            if runner.reason:
                print(f"{label:26s} {t_ours:13.2f}  AUTO skipped: {runner.reason}")
                continue
            meshes = cycle_meshes(pic, ShootingProblem(lm, p))  # AUTO's mesh and weights, from ours
            auto_picture(runner, m, p, pic.equilibria, R_range, meshes=meshes)  # warm up (the compile)
            t0 = time.perf_counter()
            auto = auto_picture(runner, m, p, pic.equilibria, R_range, meshes=meshes)
            t_auto = time.perf_counter() - t0
            # A family AUTO reaches from two Hopf points is one branch under two keys: counted once.
            na = sum(len(c.points) for c in (c for _, c in auto.cycle_branches())) \
                + sum(len(e.points) for e in auto.equilibria)
            wall["auto"] += t_auto
            points["auto"] += na
            context = {"variant": args.variant, "system": system, "Kc": gains.get("Kc", 0.0),
                       "Kn": gains.get("Kn", 0.0)}
            rows = crosscheck_rows(pic, m, p, R_range, context, _Computed(auto))
            verdicts.update(r["verdict"] for r in rows)
            special = [r["rel_diff"] for r in rows if r["rel_diff"] is not None
                       and r["quantity"].split(" ")[0] in ("HB", "LP", "BP", "LPC", "PD", "NS", "BPC")
                       and " R at " in r["quantity"]]
            worst = f"{max(special):.1e}" if special else "-"
            counts = " ".join(f"{k} {v}" for k, v in sorted(Counter(r["verdict"] for r in rows).items()))
            print(f"{label:26s} {t_ours:13.2f} {t_auto:9.2f} {t_ours / t_auto:6.2f} {n:5d} / {na:5d} {counts:>22s} "
                  f"{worst:>10s}")
        if wall["auto"]:
            print(f"whole picture, all systems: cutterdyn {wall['cutterdyn']:.2f} s, AUTO-07p {wall['auto']:.2f} s, "
                  f"ratio {wall['cutterdyn'] / wall['auto']:.2f} (target <= 1); cross-check "
                  + ", ".join(f"{v} {k}" for k, v in sorted(verdicts.items())))
            print(f"per point: cutterdyn {1e3 * wall['cutterdyn'] / max(points['cutterdyn'], 1):.2f} ms "
                  f"({points['cutterdyn']} points), AUTO-07p {1e3 * wall['auto'] / max(points['auto'], 1):.2f} ms "
                  f"({points['auto']} points)")
        sims = []
        t0 = time.perf_counter()
        run_continuation(models, params, cfg["run"]["variants"], cfg["continuation"], R_range, {}, sims,
                         Path(tmp) / "continuation", auto_runner=runner)
        print(f"whole continuation stage, both variants, with the AUTO cross-check: "
              f"{time.perf_counter() - t0:.1f} s (target <= 15)")


if __name__ == "__main__":
    main()
