"""Benchmark: the uncertainty stage's cost per sample, and what N = 10^6 would take on a cluster.

Times the per-sample measures (four boundary Hopf points, l1 at two Kn, the Kn threshold, the
critical temperature) over the config's design for one scenario (default: the first the config's
uncertainty section samples), after the one-off set-up (models, lambdified forms), on one core.
Target: <= 5 ms per sample. Where the section has a bistable design, it also times a bistable
sample (those measures and the first fold of cycles at each Kn). It then projects a run of
N = 10^6 samples on 100 nodes of 2 cores (one chunk per core, the set-up paid once per chunk) and
the default run's chunks on 2 cores, with what each chunk job pays before its first sample (a
fresh Python's start-up and imports, timed in a subprocess, the set-up and the designs). The
gather job (Sobol' indices, figures) is not in that figure: ``bench_pipeline.py`` times it.

    python benchmarks/bench_uncertainty.py [--config config.yaml] [--results results] [--samples 400]
"""

from __future__ import annotations

import argparse
import importlib
import json
import subprocess
import sys
import time
from pathlib import Path

from cutterdyn.model.derivation.results import build_state_model
from cutterdyn.pipeline.config import load_config
from cutterdyn.pipeline.scenarios import apply_fit, scenario_spec
from cutterdyn.stages.uncertainty_chunk import scenario_plan
from cutterdyn.uncertainty.analysis import BLOCK
from cutterdyn.uncertainty.sampling import sobol_design


def startup_seconds() -> float:
    """A chunk job's start-up: a fresh Python importing the chunk's front end and SALib's sampler."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "import cutterdyn.stages.uncertainty_chunk, SALib.sample.sobol"], check=True)
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="config.yaml")
    ap.add_argument("--results", default="results", help="where the calibrations' fit.json files are")
    ap.add_argument("--scenario", default=None)
    ap.add_argument("--samples", type=int, default=384, help="samples timed (the design's first)")
    ap.add_argument("--bistable-samples", type=int, default=32, help="bistable samples timed (that design's first)")
    args = ap.parse_args()
    cfg = load_config(args.config)
    section = cfg["uncertainty"]
    name = args.scenario or next(iter(section["scenarios"]))
    cals = cfg.get("calibrations", {})
    variant = section["scenarios"][name].get("variant") or cals.get(name, {}).get("variant") or "derived"
    fits = {}
    for c in cals:
        path = Path(args.results) / "calibration" / c / cals[c]["variant"] / "fit.json"
        if path.exists():
            fits[c] = json.loads(path.read_text())
    params, _ = apply_fit(scenario_spec(cfg, name), fits.get(name))
    t0 = time.perf_counter()
    models = {s: build_state_model(variant, s) for s in ("original", "controlled")}
    plan = scenario_plan(models, params, section, name, cfg["stability"]["R_range"], cfg.get("temperature"), fits)
    dists, evaluate = plan.inputs, plan.evaluate
    setup = time.perf_counter() - t0
    # sobol_design imports SALib's sampler on its first call: imported first, so that the designs'
    # timing is their own (the import is in a chunk job's start-up, startup_seconds).
    importlib.import_module("SALib.sample.sobol")
    t0 = time.perf_counter()
    design = sobol_design(dists, int(section["n"]), int(section.get("seed", 0)))
    designs = time.perf_counter() - t0
    names = [d.name for d in dists]
    k = min(args.samples, design.shape[0])
    t0 = time.perf_counter()
    for start in range(0, k, BLOCK):  # in the chunks' blocks
        evaluate([dict(zip(names, map(float, design[i]))) for i in range(start, min(start + BLOCK, k))])
    per = (time.perf_counter() - t0) / k
    n_design = design.shape[0]
    chunks = int(section["chunks"])
    bistable = section.get("bistable")
    per_b = 0.0
    if bistable:
        t0 = time.perf_counter()
        b_design = sobol_design(dists, int(bistable["n"]), int(section.get("seed", 0)))
        designs += time.perf_counter() - t0
        kb = min(args.bistable_samples, b_design.shape[0])
        t0 = time.perf_counter()
        plan.base_bistable()  # the shooting kernel loaded, once per chunk job, outside the samples' timing
        setup += time.perf_counter() - t0
        t0 = time.perf_counter()
        evaluate([dict(zip(names, map(float, b_design[i]))) for i in range(kb)], bistable=True)
        per_b = (time.perf_counter() - t0) / kb
        n_b = b_design.shape[0]
    print(f"scenario {name} ({variant} model), {len(dists)} inputs, design of {n_design} samples")
    print(f"cost per sample: {per * 1e3:.2f} ms over {k} samples (target <= 5 ms)")
    if bistable:
        print(f"cost per bistable sample (Kn = {', '.join(f'{k:g}' for k in bistable['Kn'])}): {per_b * 1e3:.1f} ms "
              f"over {kb} samples")
    startup = startup_seconds()
    print(f"paid once per chunk job: start-up (a fresh Python, the chunk's imports) {startup:.2f} s, set-up "
          f"(models, forms, the base's Hopf points{', the shooting kernel' if bistable else ''}) {setup:.2f} s, "
          f"designs {designs:.2f} s")
    measures = n_design * per + (n_b * per_b if bistable else 0.0)
    cpu = measures + chunks * (startup + setup + designs)
    print(f"default run: {n_design} samples" + (f" and {n_b} bistable samples" if bistable else "")
          + f" in {chunks} chunk jobs: {measures:.1f} s of measures, {cpu:.1f} s of CPU with each job's start-up, "
          f"set-up and designs, about {cpu / 2:.1f} s on 2 cores, before the gather job")
    big, cores = 10**6, 100 * 2
    print(f"N = 10^6 samples on 100 nodes of 2 cores ({cores} chunks): about "
          f"{(big * per / cores + startup + setup) / 60:.1f} min ({big * per / 3600:.1f} CPU-hours)")


if __name__ == "__main__":
    main()
