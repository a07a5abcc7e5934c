"""Time the whole default pipeline from an empty results/ on N cores, then a no-change rerun.

Prints the wall time of both, each stage's share of the job-seconds (from Snakemake's
benchmark files) and the critical path: the chain of jobs, each waiting on the one before
for an input, whose job times add up to the most. Targets (issue 15): cold run <= 90 s on
2 cores with a cold kernel cache, no-change rerun <= 2 s.

    python benchmarks/bench_pipeline.py [--cores 2] [--configfile extra.yaml] [--workdir DIR]
                                        [--warm-cache]
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

from cutterdyn.report.provenance import rule_durations

ROOT = Path(__file__).resolve().parents[1]


def run(workdir: Path, cores: int, extra: list[str], env: dict) -> tuple[float, str]:
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir),
                           "--cores", str(cores), *extra], check=True, capture_output=True, text=True, env=env)
    return time.perf_counter() - t, proc.stdout + proc.stderr


def parse_jobs(log: str) -> dict[str, dict]:
    """Each job of a Snakemake log: rule, inputs, outputs and benchmark file, by job id."""
    jobs = {}
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", log):
        m = re.match(r"(?:local)?rule (\w+):", block)
        jid = re.search(r"^\s+jobid: (\d+)", block, re.M)
        if not m or not jid:
            continue
        field = lambda k: [s.strip() for s in (re.search(rf"^\s+{k}: (.*)$", block, re.M) or [None, ""])[1].split(",")
                           if s.strip()]
        jobs[jid.group(1)] = {"rule": m.group(1), "input": field("input"), "output": field("output"),
                              "benchmark": (field("benchmark") or [None])[0]}
    return jobs


def critical_path(jobs: dict[str, dict], seconds: dict[str, float]) -> tuple[float, list[str]]:
    """The longest chain of jobs through their input files, weighted by job seconds."""
    producer = {o: j for j, d in jobs.items() for o in d["output"]}
    deps = {j: {producer[i] for i in d["input"] if i in producer} - {j} for j, d in jobs.items()}
    memo: dict[str, tuple[float, list[str]]] = {}

    def longest(j: str) -> tuple[float, list[str]]:
        if j not in memo:
            best = max((longest(d) for d in deps[j]), default=(0.0, []))
            memo[j] = (best[0] + seconds.get(j, 0.0), best[1] + [j])
        return memo[j]

    return max((longest(j) for j in jobs), default=(0.0, []))


def reference_seconds() -> float:
    """A fixed pure-Python loop (30 million additions): the machine's speed at the time of the
    run, so that runs on different machines, or on one shared machine at different times, can
    be set side by side."""
    t = time.perf_counter()
    s = 0
    for i in range(30_000_000):
        s += i
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--configfile", default=None)
    ap.add_argument("--workdir", default=None, help="default: a new temporary folder")
    ap.add_argument("--warm-cache", action="store_true", help="keep the compiled-kernel cache (default: a cold one)")
    args = ap.parse_args()
    workdir = Path(args.workdir or tempfile.mkdtemp(prefix="cutterdyn-bench-"))
    extra = ["--configfile", args.configfile] if args.configfile else []
    env = dict(os.environ)
    if not args.warm_cache:
        env["CUTTERDYN_CACHE"] = tempfile.mkdtemp(prefix="cutterdyn-cache-")
    reference = reference_seconds()
    full, log = run(workdir, args.cores, extra, env)
    noop, _ = run(workdir, args.cores, extra, env)
    root = workdir / "results" / "benchmarks"
    rows = [(r["job"], float(r["seconds"])) for r in rule_durations(root.rglob("*.tsv"), root)]
    total = sum(s for _, s in rows)
    print(f"workdir: {workdir}")
    print(f"machine reference (30M-iteration Python loop): {reference:.2f} s")
    print(f"full pipeline, {args.cores} cores, from empty, {'warm' if args.warm_cache else 'cold'} kernel cache: "
          f"{full:.1f} s")
    print(f"no-change rerun: {noop:.1f} s")
    print(f"sum of job times: {total:.1f} s over {len(rows)} jobs "
          f"(lower bound on {args.cores} cores: {total / args.cores:.1f} s)")

    by_stage: dict[str, list[float]] = defaultdict(list)
    for name, s in rows:
        by_stage[name.split("/")[0]].append(s)
    print("\nstage            jobs   seconds   share")
    for stage, ss in sorted(by_stage.items(), key=lambda kv: -sum(kv[1])):
        print(f"  {stage:14s} {len(ss):4d} {sum(ss):9.1f} {100 * sum(ss) / total:6.1f} %")

    jobs = parse_jobs(log)
    by_bench = {str(Path(d["benchmark"]).relative_to("results/benchmarks").with_suffix("")): j
                for j, d in jobs.items() if d["benchmark"]}
    seconds = {by_bench[name]: s for name, s in rows if name in by_bench}
    length, path = critical_path(jobs, seconds)
    print(f"\ncritical path: {length:.1f} s of job time")
    # The report reads every result, so it runs after every other job, alone on its core.
    report = dict(rows).get("report", 0.0)
    print(f"lower bound with the report after every other job: {report + (total - report) / args.cores:.1f} s")
    for j in path:
        print(f"  {seconds.get(j, 0.0):7.2f} s  {jobs[j]['rule']}"
              + (f"  ({Path(jobs[j]['benchmark']).stem})" if jobs[j]["benchmark"] else ""))
    print("\njobs, slowest first")
    for name, s in sorted(rows, key=lambda r: -r[1]):
        print(f"  {s:7.2f} s  {name}")


if __name__ == "__main__":
    main()
