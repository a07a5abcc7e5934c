"""The pipeline survives interruption and reruns exactly: a run killed part way and
rerun gives the same result files, byte for byte, as an uninterrupted one."""

from __future__ import annotations

import os
import random
import signal
import subprocess
import time
import warnings
from pathlib import Path

import pytest

from conftest import package_copy, snakemake


# Timings differ run to run by nature; the report carries the render time (provenance).
_VOLATILE = ("results/benchmarks/", "results/report/")


def _result_files(root: Path) -> dict[str, bytes]:
    out = {}
    for p in sorted((root / "results").rglob("*")):
        rel = p.relative_to(root).as_posix()
        if p.is_file() and p.suffix in (".csv", ".json", ".tex") and not rel.startswith(_VOLATILE):
            out[rel] = p.read_bytes()
    return out


def _n_files(root: Path) -> int:
    return sum(1 for p in (root / "results").rglob("*") if p.is_file())


@pytest.mark.slow
def test_interrupted_runs_rerun_to_identical_results(pipeline_run, tmp_path):
    reference = _result_files(pipeline_run)
    assert len(reference) > 30
    # The report's files are not compared (they carry the render time), so this run stops
    # short of the report and its typeset equations, the last and longest jobs.
    omit = ("--omit-from", "typeset", "report")
    n_total = _n_files(pipeline_run) - sum(1 for _ in (pipeline_run / "results" / "report").rglob("*.*"))
    # Stop the whole run (Snakemake and its jobs) at a random point, restart it with the README's
    # one recovery command, and stop it again, once per signal: as Ctrl-C does (SIGINT), as
    # `kill` does (SIGTERM), and as a lost machine does (SIGKILL). One run interrupted three
    # times costs one run, and each interruption lands in a later stage than the one before:
    # the stops are set by progress (the share of the result files written), not by the clock,
    # so a faster pipeline still meets all three.
    rng = random.Random(int(time.time()))
    stops = []
    for k, sig in enumerate((signal.SIGINT, signal.SIGTERM, signal.SIGKILL)):
        share = rng.uniform(0.10 + 0.25 * k, 0.30 + 0.25 * k)
        # The recovery command, whatever the signal: --unlock (a hard kill leaves the lock),
        # then a run that redoes the jobs left incomplete.
        if k:
            assert snakemake(tmp_path, "--unlock").returncode == 0
        proc = snakemake(tmp_path, "--rerun-incomplete", *omit, start_new_session=True, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL)
        deadline = time.monotonic() + 600
        while proc.poll() is None and _n_files(tmp_path) < share * n_total and time.monotonic() < deadline:
            time.sleep(0.05)
        if proc.poll() is None:
            os.killpg(proc.pid, sig)
            stops.append(f"{signal.Signals(sig).name} at {_n_files(tmp_path)} of {n_total} files")
        try:
            # A job inside one long compiled call sees SIGINT only when the call returns.
            proc.wait(timeout=300)
        except subprocess.TimeoutExpired:
            left = subprocess.run(["ps", "-o", "pid,etime,args", "-g", str(proc.pid)], capture_output=True,
                                  text=True).stdout
            logs = sorted((tmp_path / ".snakemake" / "log").glob("*.log"))
            tail = logs[-1].read_text()[-3000:] if logs else ""
            os.killpg(proc.pid, signal.SIGKILL)
            if sig == signal.SIGTERM and len(left.strip().splitlines()) == 2:
                # Snakemake alone, its jobs gone: its SIGTERM handler (JobScheduler.exit_gracefully,
                # snakemake 9.27) takes the scheduler's non-reentrant lock, which the main thread may
                # hold when the signal lands: a deadlock of Snakemake's, not of a job (the README
                # says so). Killed, the run must still recover: the checks below.
                warnings.warn(f"Snakemake deadlocked on {stops[-1]} (its SIGTERM handler); killed it")
                continue
            pytest.fail(f"the run did not stop within 300 s of {stops[-1]}; its processes:\n{left}\n"
                        f"its log's end:\n{tail}")
    assert len(stops) == 3, f"the run finished before every signal was sent: {stops}"
    assert snakemake(tmp_path, "--unlock").returncode == 0
    # No rule may leave a half-written output behind for a later rule to trust: every
    # result file that exists now is either complete (identical to the reference) or
    # redone by the rerun (Snakemake's incomplete-job tracking).
    rerun = snakemake(tmp_path, "--rerun-incomplete", *omit)
    assert rerun.returncode == 0, f"rerun after {stops} failed:\n{rerun.stderr[-3000:]}"
    again = _result_files(tmp_path)
    assert sorted(again) == sorted(reference)
    differ = [k for k in reference if again[k] != reference[k]]
    assert differ == [], f"stopped by {stops}; differ from an uninterrupted run: {differ}"


@pytest.mark.slow
def test_no_change_rerun_does_nothing_quickly(pipeline_run):
    t = time.perf_counter()
    proc = snakemake(pipeline_run)
    elapsed = time.perf_counter() - t
    assert proc.returncode == 0
    assert "Nothing to be done" in proc.stdout + proc.stderr
    # Not a timing test (that is benchmarks/); a no-op taking a minute would mean a rule reran.
    assert elapsed < 60, elapsed


@pytest.mark.slow
def test_code_change_reruns_the_rules_that_use_it(pipeline_run):
    # Changing a package source a rule lists as input reruns that rule and what depends
    # on it, and nothing else (Snakemake compares contents, so the edit must be real).
    # The pipeline runs import this worker's copy of src/ (conftest.package_copy): the edit
    # changes the copy, never the checkout.
    src = package_copy() / "cutterdyn" / "linear" / "temperature.py"
    original = src.read_bytes()
    try:
        src.write_bytes(original + b"\n# a change\n")
        proc = snakemake(pipeline_run, "-n")
    finally:
        src.write_bytes(original)
    jobs = set(line.split()[1].rstrip(":") for line in (proc.stdout + proc.stderr).splitlines()
               if line.startswith(("rule ", "localrule ")))
    # The chart uses the copper law; typeset runs the report's collection code, which imports it.
    assert jobs - {"all"} == {"critical_temperatures", "chart", "typeset", "report"}, jobs
