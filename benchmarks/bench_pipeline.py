"""Time the whole default pipeline from an empty results/ on N cores, then a no-change rerun.

Prints the wall time of both, and each job's time from Snakemake's benchmark files
(target: full run < 3 min on 2 cores; no-change rerun < 5 s).

    python benchmarks/bench_pipeline.py [--cores 2] [--configfile extra.yaml] [--workdir DIR]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from cutterdyn.report.provenance import rule_durations

ROOT = Path(__file__).resolve().parents[1]


def run(workdir: Path, cores: int, extra: list[str]) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir),
                    "--cores", str(cores), *extra], check=True, capture_output=True, text=True)
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--configfile", default=None)
    ap.add_argument("--workdir", default=None, help="default: a new temporary folder")
    args = ap.parse_args()
    workdir = Path(args.workdir or tempfile.mkdtemp(prefix="cutterdyn-bench-"))
    extra = ["--configfile", args.configfile] if args.configfile else []
    full = run(workdir, args.cores, extra)
    noop = run(workdir, args.cores, extra)
    root = workdir / "results" / "benchmarks"
    rows = [(r["job"], float(r["seconds"])) for r in rule_durations(root.rglob("*.tsv"), root)]
    print(f"workdir: {workdir}")
    print(f"full pipeline, {args.cores} cores, from empty: {full:.1f} s")
    print(f"no-change rerun: {noop:.1f} s")
    print(f"sum of job times: {sum(s for _, s in rows):.1f} s over {len(rows)} jobs")
    for name, s in sorted(rows, key=lambda r: -r[1]):
        print(f"  {s:7.2f} s  {name}")


if __name__ == "__main__":
    main()
