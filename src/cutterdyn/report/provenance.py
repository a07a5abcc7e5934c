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
from typing import Iterable, Mapping

import yaml

__all__ = ["config_hash", "git_revision", "package_versions", "rule_durations", "collect_provenance"]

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


def collect_provenance(config: Mapping, project_dir: str | Path, benchmarks: Iterable[str | Path],
                       benchmark_root: str | Path) -> dict:
    """Everything the provenance section shows. The only place with timestamps."""
    from ..environment import check_environment, system_package_versions

    durations = rule_durations(benchmarks, benchmark_root)
    total = sum(float(r["seconds"]) for r in durations if r["seconds"] not in ("", "NA"))
    lock = Path(project_dir) / "requirements.lock"
    differences = check_environment(lock)
    return {
        "environment": {"lock": lock.name, "matches": not differences,
                        "differences": [d.removeprefix("environment: ") for d in differences]},
        "system_packages": system_package_versions(),
        "git": git_revision(project_dir),
        "versions": package_versions(),
        "config_hash": config_hash(config),
        "config_yaml": yaml.safe_dump(dict(config), sort_keys=True, allow_unicode=True),
        "rendered": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC"),
        "durations": durations,
        "total_seconds": f"{total:.1f}",
    }
