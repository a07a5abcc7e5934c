"""Time the whole default pipeline from an empty results/ on N cores, then a no-change rerun.

Prints the wall time of both, each stage's share of the job-seconds (from Snakemake's
benchmark files), the lower bounds that the jobs' own times set (the critical path: the chain
of jobs, each waiting on the one before for an input, whose job times add up to the most; and
the job-seconds over the cores), the machine's speed (a fixed Python loop) and how much of its
cores' work it does at once (the loop in one process, then in one per core). Targets
(issue 35): cold run <= 60 s on 2 cores with a cold kernel cache, no-change rerun <= 2 s.

With ``--baseline COMMIT`` it runs that commit, from a clean clone of this repository, side
by side with this working tree: ``--repeat`` pairs, alternating which goes first (a slower
moment of a shared machine then falls on both), and prints both medians and their ratio.

    python benchmarks/bench_pipeline.py [--cores 2] [--configfile extra.yaml] [--workdir DIR]
                                        [--warm-cache] [--baseline COMMIT [--repeat 2]]
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from cutterdyn.report.provenance import rule_durations

ROOT = Path(__file__).resolve().parents[1]


@dataclass
class Measurement:
    """One cold run and its no-change rerun, with the jobs' own times."""

    label: str
    full: float
    noop: float
    reference: float
    rows: list[tuple[str, float]]
    jobs: dict[str, dict] = field(repr=False)
    critical: float
    path: list[str]

    @property
    def job_seconds(self) -> float:
        return sum(s for _, s in self.rows)


def run(root: Path, workdir: Path, cores: int, extra: list[str], env: dict) -> tuple[float, str]:
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(root / "Snakefile"), "-d", str(workdir),
                           "--cores", str(cores), *extra], capture_output=True, text=True, env=env)
    if proc.returncode:
        sys.exit(f"{root}: snakemake failed ({proc.returncode}):\n{proc.stderr[-3000:]}")
    return time.perf_counter() - t, proc.stdout + proc.stderr


def parse_jobs(log: str) -> dict[str, dict]:
    """Each job of a Snakemake log: rule, inputs, outputs and benchmark file, by job id."""
    jobs = {}
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", log):
        m = re.match(r"(?:local)?rule (\w+):", block)
        jid = re.search(r"^\s+jobid: (\d+)", block, re.M)
        if not m or not jid:
            continue
        field_ = lambda k: [s.strip() for s in (re.search(rf"^\s+{k}: (.*)$", block, re.M) or [None, ""])[1].split(",")
                            if s.strip()]
        jobs[jid.group(1)] = {"rule": m.group(1), "input": field_("input"), "output": field_("output"),
                              "benchmark": (field_("benchmark") or [None])[0]}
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


#: A fixed pure-Python loop (30 million additions), printing its own time.
_LOOP = "import time\nt = time.perf_counter()\ns = 0\nfor i in range(30_000_000):\n    s += i\nprint(time.perf_counter() - t)"


def _reference_loops(k: int) -> list[float]:
    """The reference loop's time in each of ``k`` processes started at once."""
    procs = [subprocess.Popen([sys.executable, "-c", _LOOP], stdout=subprocess.PIPE, text=True) for _ in range(k)]
    return [float(p.communicate()[0]) for p in procs]


def reference_seconds() -> float:
    """The reference loop's time alone: the machine's speed at the time of the run, so that runs
    on different machines, or on one shared machine at different times, can be set side by side."""
    return _reference_loops(1)[0]


def parallel_reference(cores: int) -> tuple[float, float]:
    """The reference loop run alone, then in ``cores`` processes at once: (alone, the mean at
    once). ``cores * alone / at_once`` is the work the cores do together, in cores: 2 on two
    real cores, less where they share a physical core or the machine's other tenants."""
    return reference_seconds(), statistics.mean(_reference_loops(cores))


def print_parallelism(cores: int) -> float:
    """Print how much of ``cores`` cores' work the machine does at once; return it (in cores)."""
    alone, together = parallel_reference(cores)
    effective = cores * alone / together
    print(f"machine parallelism: the reference loop takes {alone:.2f} s alone, {together:.2f} s in each of "
          f"{cores} processes at once: the {cores} cores do the work of {effective:.2f}")
    return effective


def bench_name(benchmark: str) -> str:
    """A job's name as ``rule_durations`` gives it: its benchmark file under results/benchmarks."""
    return str(Path(benchmark).relative_to("results/benchmarks").with_suffix(""))


def measure(label: str, root: Path, workdir: Path, cores: int, extra: list[str], warm_cache: bool) -> Measurement:
    """A cold run of the pipeline at ``root`` in the empty ``workdir``, then a no-change rerun."""
    env = dict(os.environ)
    if root != ROOT:
        # The clone's own package, ahead of the editable install of this tree.
        env["PYTHONPATH"] = os.pathsep.join([str(root / "src"), *filter(None, [env.get("PYTHONPATH")])])
    if not warm_cache:
        env["CUTTERDYN_CACHE"] = tempfile.mkdtemp(prefix="cutterdyn-cache-")
    reference = reference_seconds()
    full, log = run(root, workdir, cores, extra, env)
    noop, _ = run(root, workdir, cores, extra, env)
    bench = workdir / "results" / "benchmarks"
    rows = [(r["job"], float(r["seconds"])) for r in rule_durations(bench.rglob("*.tsv"), bench)]
    jobs = parse_jobs(log)
    by_bench = {bench_name(d["benchmark"]): j for j, d in jobs.items() if d["benchmark"]}
    critical, path = critical_path(jobs, {by_bench[name]: s for name, s in rows if name in by_bench})
    return Measurement(label, full, noop, reference, rows, jobs, critical, path)


def print_bounds(m: Measurement, cores: int, effective: float | None = None) -> None:
    """The lower bounds the jobs' own times set on the run's wall time; with the machine's
    ``effective`` parallelism (:func:`print_parallelism`), also the job-seconds as the jobs
    would take them on ``cores`` real cores."""
    report = dict(m.rows).get("report", 0.0)
    print(f"  sum of job times: {m.job_seconds:.1f} s over {len(m.rows)} jobs; over {cores} cores: "
          f"{m.job_seconds / cores:.1f} s; with the report after every other job, alone: "
          f"{report + (m.job_seconds - report) / cores:.1f} s")
    if effective is not None and effective < cores:
        # Nearly every job of a cold run shares the machine with another: each runs at
        # effective / cores of its speed alone.
        alone = m.job_seconds * effective / cores
        print(f"  the jobs share the {cores} cores nearly throughout: alone, they would take about "
              f"{alone:.1f} job-seconds, {alone / cores:.1f} s over {cores} real cores")
    print(f"  critical path: {m.critical:.1f} s of job time")


def print_detail(m: Measurement, cores: int) -> None:
    """Each stage's share of the job-seconds, the critical path's jobs and every job's time."""
    by_stage: dict[str, list[float]] = defaultdict(list)
    for name, s in m.rows:
        by_stage[name.split("/")[0]].append(s)
    print("\nstage            jobs   seconds   share")
    for stage, ss in sorted(by_stage.items(), key=lambda kv: -sum(kv[1])):
        print(f"  {stage:14s} {len(ss):4d} {sum(ss):9.1f} {100 * sum(ss) / m.job_seconds:6.1f} %")
    seconds = {name: s for name, s in m.rows}
    print(f"\ncritical path: {m.critical:.1f} s of job time")
    for j in m.path:
        name = bench_name(m.jobs[j]["benchmark"]) if m.jobs[j]["benchmark"] else ""
        print(f"  {seconds.get(name, 0.0):7.2f} s  {m.jobs[j]['rule']}" + (f"  ({name})" if name else ""))
    print("\njobs, slowest first")
    for name, s in sorted(m.rows, key=lambda r: -r[1]):
        print(f"  {s:7.2f} s  {name}")


def clone(commit: str, into: Path) -> Path:
    """A clean clone of this repository at ``commit``."""
    subprocess.run(["git", "clone", "-q", str(ROOT), str(into)], check=True)
    subprocess.run(["git", "-C", str(into), "checkout", "-q", commit], check=True)
    return into


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--configfile", default=None)
    ap.add_argument("--workdir", default=None, help="default: a new temporary folder")
    ap.add_argument("--warm-cache", action="store_true", help="keep the compiled-kernel cache (default: a cold one)")
    ap.add_argument("--baseline", default=None, metavar="COMMIT",
                    help="also run this commit, from a clean clone, alternating with this tree")
    ap.add_argument("--repeat", type=int, default=2, help="pairs of runs with --baseline (default 2)")
    args = ap.parse_args()
    top = Path(args.workdir or tempfile.mkdtemp(prefix="cutterdyn-bench-"))
    extra = ["--configfile", str(Path(args.configfile).resolve())] if args.configfile else []
    cache = "warm" if args.warm_cache else "cold"
    if not args.baseline:
        m = measure("this tree", ROOT, top, args.cores, extra, args.warm_cache)
        print(f"workdir: {top}")
        print(f"machine reference (30M-iteration Python loop): {m.reference:.2f} s")
        effective = print_parallelism(args.cores)
        print(f"full pipeline, {args.cores} cores, from empty, {cache} kernel cache: {m.full:.1f} s")
        print(f"no-change rerun: {m.noop:.1f} s")
        print_bounds(m, args.cores, effective)
        print_detail(m, args.cores)
        return

    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", args.baseline], check=True,
                            capture_output=True, text=True).stdout.strip()
    roots = {f"baseline {commit}": clone(commit, top / "baseline"), "this tree": ROOT}
    results: dict[str, list[Measurement]] = defaultdict(list)
    effective = print_parallelism(args.cores)
    for i in range(args.repeat):
        order = list(roots) if i % 2 == 0 else list(roots)[::-1]
        for label in order:
            m = measure(label, roots[label], top / f"run{i}-{label.split()[0]}", args.cores, extra, args.warm_cache)
            results[label].append(m)
            print(f"pair {i + 1}, {label}: {m.full:.1f} s cold ({cache} kernel cache), no-change rerun {m.noop:.1f} s, "
                  f"machine reference {m.reference:.2f} s", flush=True)
            print_bounds(m, args.cores, effective)
    print(f"\nworkdir: {top}")
    print(f"{args.repeat} pairs, {args.cores} cores, alternating")
    medians = {}
    for label, ms in results.items():
        medians[label] = statistics.median(m.full for m in ms)
        print(f"  {label:18s} median cold run {medians[label]:7.1f} s, no-change rerun "
              f"{statistics.median(m.noop for m in ms):5.1f} s, job-seconds {statistics.median(m.job_seconds for m in ms):6.1f}, "
              f"critical path {statistics.median(m.critical for m in ms):5.1f} s")
    base, this = medians[f"baseline {commit}"], medians["this tree"]
    print(f"  ratio (this tree / baseline): {this / base:.3f}")
    print_detail(results["this tree"][-1], args.cores)


if __name__ == "__main__":
    main()
