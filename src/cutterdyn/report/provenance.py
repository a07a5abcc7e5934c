"""Provenance of a run: project commit, package versions, config hash, rule durations."""

from __future__ import annotations

import csv
import hashlib
import json
import platform
import subprocess
from datetime import datetime, timezone
from importlib import metadata
from pathlib import Path
from typing import Any, Iterable, Mapping

import yaml

__all__ = ["config_hash", "git_revision", "package_versions", "rule_durations", "executor_record",
           "collect_provenance", "abridge_long_values"]

PACKAGES = ("cutterdyn", "sympy", "numpy", "scipy", "numba", "matplotlib", "pandas", "jinja2",
            "jsonschema", "snakemake", "weasyprint", "ziamath")


def config_hash(config: Mapping) -> str:
    """SHA-256 of the config as canonical JSON (sorted keys): equal configs, equal hashes."""
    return hashlib.sha256(json.dumps(config, sort_keys=True, default=str).encode()).hexdigest()


def git_revision(directory: str | Path) -> dict[str, str]:
    """The commit checked out in ``directory`` and whether its tree has uncommitted changes."""
    def git(*args: str) -> str:
        return subprocess.run(["git", "-C", str(directory), *args], capture_output=True, text=True,
                              check=True, timeout=20).stdout.strip()
    try:
        commit = git("rev-parse", "HEAD")
        dirty = bool(git("status", "--porcelain", "--untracked-files=no"))
    except (OSError, subprocess.SubprocessError):
        return {"commit": "unknown (not a git checkout)", "dirty": ""}
    return {"commit": commit, "dirty": "yes" if dirty else "no"}


def package_versions(names: Iterable[str] = PACKAGES) -> dict[str, str]:
    """Installed versions of the packages the analysis uses."""
    out = {"python": platform.python_version()}
    for n in names:
        try:
            out[n] = metadata.version(n)
        except metadata.PackageNotFoundError:
            out[n] = "not installed"
    return out


def rule_durations(benchmarks: Iterable[str | Path], root: str | Path) -> list[dict[str, str]]:
    """Wall-clock seconds and peak memory of each job, from Snakemake's ``benchmark:`` files."""
    rows = []
    for p in sorted(map(Path, benchmarks)):
        with open(p, newline="") as fh:
            last = list(csv.DictReader(fh, delimiter="\t"))[-1]
        rows.append({"job": str(p.relative_to(root).with_suffix("")), "seconds": last.get("s", ""),
                     "max_rss_mb": last.get("max_rss", "")})
    return rows


def executor_record(workdir: str | Path = ".", environ: Mapping[str, str] | None = None) -> dict:
    """The executor a run used and, for a SLURM run, each job's SLURM id.

    The report job runs under SLURM when the run does (``SLURM_JOB_ID`` is set); the ids are
    those of the SLURM executor plugin's logs (``.snakemake/slurm_logs/rule_<rule>/<wildcards>/
    <id>.log``), the newest per rule and wildcards: the job that wrote the current result.
    """
    import os

    env = os.environ if environ is None else environ
    if not env.get("SLURM_JOB_ID"):
        return {"executor": "local", "jobs": []}
    logs = Path(workdir) / ".snakemake" / "slurm_logs"
    newest: dict[str, tuple[int, str]] = {}
    for f in logs.rglob("*.log") if logs.is_dir() else []:
        if f.stem.isdigit():
            key = str(f.parent.relative_to(logs)).removeprefix("rule_")
            newest[key] = max(newest.get(key, (-1, "")), (int(f.stem), f.stem))
    return {"executor": "slurm", "report_job": env["SLURM_JOB_ID"],
            "jobs": [{"job": k, "slurm_job_id": v[1]} for k, v in sorted(newest.items())]}


def abridge_long_values(value: Any, keep: int = 120) -> Any:
    """A config with every string longer than ``keep`` characters shown as its start and its
    length (the provenance prints the config whole; a 20,000-character title added 18 pages)."""
    if isinstance(value, Mapping):
        return {k: abridge_long_values(v, keep) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [abridge_long_values(v, keep) for v in value]
    if isinstance(value, str) and len(value) > keep:
        return f"{value[:keep]}... ({len(value)} characters)"
    return value


def collect_provenance(config: Mapping, project_dir: str | Path, benchmarks: Iterable[str | Path],
                       benchmark_root: str | Path) -> dict:
    """Everything the provenance section shows. The only place with timestamps."""
    from ..pipeline.environment import check_environment, system_package_versions

    durations = rule_durations(benchmarks, benchmark_root)
    total = sum(float(r["seconds"]) for r in durations if r["seconds"] not in ("", "NA"))
    lock = Path(project_dir) / "requirements.lock"
    differences = check_environment(lock)
    return {
        "executor": executor_record(),
        "environment": {"lock": lock.name, "matches": not differences,
                        "differences": [d.removeprefix("environment: ") for d in differences]},
        "system_packages": system_package_versions(),
        "git": git_revision(project_dir),
        "versions": package_versions(),
        "config_hash": config_hash(config),
        "config_yaml": yaml.safe_dump(abridge_long_values(dict(config)), sort_keys=True, allow_unicode=True),
        "rendered": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC"),
        "durations": durations,
        "total_seconds": f"{total:.1f}",
    }
