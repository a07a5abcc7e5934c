"""The workflow itself: lint-clean, and the SLURM profile builds the DAG without a code change."""

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
PROFILE = ROOT / "workflow" / "profiles" / "slurm"


def _snakemake(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "snakemake", *args], capture_output=True, text=True, cwd=cwd,
                          timeout=300)


def test_slurm_profile_parses():
    prof = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert prof["executor"] == "slurm"
    assert {"runtime", "mem_mb", "slurm_partition"} <= set(prof["default-resources"])


def test_slurm_profile_dry_run_builds_the_dag(tmp_path):
    pytest.importorskip("snakemake_executor_plugin_slurm", reason="the SLURM executor plugin is not installed")
    proc = _snakemake("-s", str(ROOT / "Snakefile"), "-d", str(tmp_path), "--workflow-profile", str(PROFILE),
                      "--configfile", str(ROOT / "tests" / "config" / "ci.yaml"), "-n")
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout + proc.stderr
    for rule in ("derive", "stability", "nonlinear", "simulate", "continuation", "chi_sweep", "claims"):
        assert rule in out
    assert "slurm" in out.lower()


def test_lint_is_clean():
    proc = _snakemake("--lint")
    assert "Congratulations, your workflow is in a good condition" in proc.stdout + proc.stderr, proc.stdout[-3000:]
