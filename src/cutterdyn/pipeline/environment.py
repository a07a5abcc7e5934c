"""The locked environment: lock files, the run-time check against them, system packages.

``requirements.lock`` (the pipeline) and ``requirements-test.lock`` (with the test extras)
pin every package, with hashes, and record the hash of the dependency list of
``pyproject.toml`` they were compiled from, so that a changed list with stale locks is caught.
They are compiled by uv (``uv pip compile --generate-hashes``); regenerate them with::

    pip install uv && python -m cutterdyn.pipeline.environment update-locks

The pipeline compares the running versions of the locked packages with the lock before any
rule runs, and the report's provenance says whether they match.
"""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import subprocess
import sys
import tomllib
from importlib import metadata
from pathlib import Path
from typing import Callable, Mapping

__all__ = [
    "check_disk_space",
    "run_size_mb",
    "LOCKS",
    "SYSTEM_PACKAGES",
    "EnvironmentMismatch",
    "dependency_hash",
    "read_lock",
    "lock_dependency_hash",
    "environment_differences",
    "check_environment",
    "system_package_versions",
    "update_locks",
]

#: Lock file name -> the extras of ``pyproject.toml`` it includes.
LOCKS: dict[str, tuple[str, ...]] = {"requirements.lock": (), "requirements-test.lock": ("test",)}

#: Debian packages a stage or test uses: the report's browser test and the AUTO-07p cross-check.
SYSTEM_PACKAGES = ("chromium", "auto-07p", "gfortran")

_HASH_LINE = re.compile(r"^# dependencies-sha256: ([0-9a-f]{64})\s*$", re.M)
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)(?:\[[^\]]*\])?==([^\s;\\]+)")


class EnvironmentMismatch(RuntimeError):
    """The running packages differ from the lock and ``run.strict_environment`` is set."""


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def dependency_hash(pyproject: str | Path, extras: tuple[str, ...] = ()) -> str:
    """sha256 of the dependency list (and the given extras) of ``pyproject.toml``, as sorted JSON."""
    project = tomllib.loads(Path(pyproject).read_text())["project"]
    spec = {"dependencies": sorted(project.get("dependencies", [])),
            "extras": {e: sorted(project.get("optional-dependencies", {}).get(e, [])) for e in extras},
            "requires-python": project.get("requires-python", "")}
    return hashlib.sha256(json.dumps(spec, sort_keys=True).encode()).hexdigest()


def read_lock(path: str | Path) -> dict[str, str]:
    """The pinned version of every package of a lock file, by canonical name."""
    out = {}
    for line in Path(path).read_text().splitlines():
        m = _PIN.match(line)
        if m:
            out[_canonical(m.group(1))] = m.group(2)
    return out


def lock_dependency_hash(path: str | Path) -> str | None:
    """The dependency-list hash a lock file records (None if it records none)."""
    m = _HASH_LINE.search(Path(path).read_text())
    return m.group(1) if m else None


def environment_differences(lock: Mapping[str, str], installed: Callable[[str], str | None] | None = None
                            ) -> list[tuple[str, str, str | None]]:
    """(package, locked version, running version or None) of each locked package that differs."""
    def running(name: str) -> str | None:
        try:
            return metadata.version(name)
        except metadata.PackageNotFoundError:
            return None

    look = installed or running
    return [(n, v, look(n)) for n, v in sorted(lock.items()) if look(n) != v]


def check_environment(lock_path: str | Path, strict: bool = False, installed=None) -> list[str]:
    """Compare the running packages with a lock: one warning line per difference (returned);
    with ``strict``, any difference raises :class:`EnvironmentMismatch` naming them all."""
    lock_path = Path(lock_path)
    if not lock_path.exists():
        lines = [f"environment: no lock file {lock_path}: the environment cannot be checked"]
    else:
        lines = [f"environment: {n} {r or 'not installed'} is running, the lock ({lock_path.name}) has {v}"
                 for n, v, r in environment_differences(read_lock(lock_path), installed)]
    if strict and lines:
        raise EnvironmentMismatch("run.strict_environment is set and " + "; ".join(
            ln.removeprefix("environment: ") for ln in lines))
    return lines


def system_package_versions(packages: tuple[str, ...] = SYSTEM_PACKAGES) -> dict[str, str | None]:
    """The installed Debian version of each system package (None: not installed, or no dpkg)."""
    out: dict[str, str | None] = {}
    for p in packages:
        try:
            proc = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", p], capture_output=True, text=True,
                                  timeout=30)
            out[p] = proc.stdout.strip() or None if proc.returncode == 0 else None
        except (OSError, subprocess.SubprocessError):
            out[p] = None
    return out


def run_size_mb(n_scenarios: int) -> float:
    """About how many MB a run's results and logs take: 20 MB, and 12 MB per run scenario (the
    default config's four scenarios wrote 66 MB)."""
    return 20.0 + 12.0 * n_scenarios


def check_disk_space(folder: str | Path, need_mb: float) -> None:
    """One line before any job where ``folder``'s disk has less free space than the run still
    needs (:class:`cutterdyn.pipeline.loader.ConfigError`, so the workflow stops as on a bad value).

    What the folder's ``results/`` and ``logs/`` hold already counts as written: the rerun
    after a full disk, which keeps the finished results, needs only the rest."""
    import shutil

    from .loader import _MISSING, ConfigError

    folder = Path(folder)
    written = sum(p.stat().st_size for sub in ("results", "logs") if (folder / sub).is_dir()
                  for p in (folder / sub).rglob("*") if p.is_file() and not p.is_symlink()) / 1e6
    still = max(need_mb - written, 0.0)
    free = shutil.disk_usage(folder).free / 1e6
    if free < still:
        done = f" ({written:.0f} of its {need_mb:.0f} MB are written already)" if written >= 1 else ""
        raise ConfigError(f"disk space: the run needs about {still:.0f} MB in {folder.resolve()}, "
                          f"{free:.0f} MB free{done}", _MISSING, "free some space, or run elsewhere (-d)")


def update_locks(root: str | Path, upgrade: bool = False) -> list[Path]:
    """Compile both lock files with uv from ``pyproject.toml`` (keeping the pins of the existing
    locks unless ``upgrade``), each headed by the hash of the dependency list it was made from."""
    root = Path(root)
    uv = shutil.which("uv")
    if uv is None:
        raise RuntimeError("uv is not installed: pip install uv")
    written = []
    for name, extras in LOCKS.items():
        out = root / name
        cmd = [uv, "pip", "compile", str(root / "pyproject.toml"), "--generate-hashes", "--python-version", "3.11",
               "--python-platform", "x86_64-manylinux_2_28", "--no-header", "--quiet", "-o", str(out)]
        cmd += [a for e in extras for a in ("--extra", e)] + (["--upgrade"] if upgrade else [])
        subprocess.run(cmd, check=True, cwd=root)
        body = out.read_text()
        header = (f"# {name}: exact versions and hashes of the cutterdyn pipeline"
                  + (" and its " + ", ".join(extras) + " extras" if extras else "") + ".\n"
                  "# Compiled by uv from pyproject.toml; regenerate with:\n"
                  "#   pip install uv && python -m cutterdyn.pipeline.environment update-locks\n"
                  f"# dependencies-sha256: {dependency_hash(root / 'pyproject.toml', extras)}\n")
        out.write_text(header + body)
        written.append(out)
    return written


def _main(argv: list[str]) -> int:
    if argv[:1] != ["update-locks"]:
        print("usage: python -m cutterdyn.pipeline.environment update-locks [--upgrade] [ROOT]", file=sys.stderr)
        return 2
    rest = [a for a in argv[1:] if a != "--upgrade"]
    root = Path(rest[0]) if rest else Path.cwd()
    for p in update_locks(root, upgrade="--upgrade" in argv):
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(_main(sys.argv[1:]))
