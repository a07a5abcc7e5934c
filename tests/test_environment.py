"""The locked environment: the locks against pyproject.toml, and the run-time check."""

import re
import shutil
import subprocess
import sys
import tomllib

import pytest

from cutterdyn.pipeline.environment import (
    LOCKS, EnvironmentMismatch, check_environment, dependency_hash, lock_dependency_hash, read_lock,
    system_package_versions
)

from conftest import ROOT


def _names(requirements):
    return {re.sub(r"[-_.]+", "-", re.match(r"[A-Za-z0-9][A-Za-z0-9._-]*", r).group(0)).lower() for r in requirements}


@pytest.mark.parametrize("lock, extras", list(LOCKS.items()))
def test_each_lock_was_made_from_the_current_dependency_list(lock, extras):
    """A changed pyproject.toml with stale locks fails here: regenerate them with
    python -m cutterdyn.pipeline.environment update-locks."""
    assert lock_dependency_hash(ROOT / lock) == dependency_hash(ROOT / "pyproject.toml", extras), (
        f"{lock} is stale: run `pip install uv && python -m cutterdyn.pipeline.environment update-locks`")


@pytest.mark.parametrize("lock, extras", list(LOCKS.items()))
def test_each_lock_parses_and_pins_every_dependency_with_hashes(lock, extras):
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    wanted = _names(project["dependencies"]) | _names([r for e in extras for r in project["optional-dependencies"][e]])
    pins = read_lock(ROOT / lock)
    assert wanted <= set(pins), sorted(wanted - set(pins))
    text = (ROOT / lock).read_text()
    blocks = [b for b in re.split(r"\n(?=[A-Za-z0-9])", text) if re.match(r"[A-Za-z0-9]", b)]
    assert len(blocks) == len(pins) and all("--hash=sha256:" in b for b in blocks)


def test_the_dependency_hash_follows_the_list(tmp_path):
    p = tmp_path / "pyproject.toml"
    p.write_text('[project]\nname = "x"\ndependencies = ["a>=1", "b"]\n[project.optional-dependencies]\ntest = ["c"]\n')
    h0, ht = dependency_hash(p), dependency_hash(p, ("test",))
    p.write_text('[project]\nname = "x"\ndependencies = ["b", "a>=1"]\n[project.optional-dependencies]\ntest = ["c"]\n')
    assert dependency_hash(p) == h0 and dependency_hash(p, ("test",)) == ht  # order does not matter
    p.write_text('[project]\nname = "x"\ndependencies = ["a>=2", "b"]\n[project.optional-dependencies]\ntest = ["c"]\n')
    assert dependency_hash(p) != h0


def test_a_version_mismatch_warns_per_package_and_stops_a_strict_run(tmp_path):
    lock = tmp_path / "requirements.lock"
    lock.write_text("numpy==1.0.0 \\\n    --hash=sha256:" + "0" * 64 + "\nsympy==9.9 \\\n    --hash=sha256:" + "1" * 64
                    + "\npyyaml==6.0.2\n")
    installed = {"numpy": "2.4.0", "sympy": None, "pyyaml": "6.0.2"}.get
    lines = check_environment(lock, installed=installed)
    assert lines == ["environment: numpy 2.4.0 is running, the lock (requirements.lock) has 1.0.0",
                     "environment: sympy not installed is running, the lock (requirements.lock) has 9.9"]
    with pytest.raises(EnvironmentMismatch, match="numpy 2.4.0 is running.*sympy not installed"):
        check_environment(lock, strict=True, installed=installed)
    assert check_environment(lock, strict=True, installed={"numpy": "1.0.0", "sympy": "9.9", "pyyaml": "6.0.2"}.get) == []


def test_the_running_environment_matches_the_lock():
    """CI installs from the locks, so the check finds nothing there."""
    assert check_environment(ROOT / "requirements.lock") == []


@pytest.mark.slow
def test_the_workflow_warns_before_any_rule_and_strict_mode_stops_it(tmp_path):
    """A copy of the workflow whose lock pins another numpy: a dry run warns in one line,
    and with run.strict_environment it exits 1 naming the package."""
    wf = tmp_path / "wf"
    wf.mkdir()
    for name in ("Snakefile", "config.yaml", "requirements.lock"):
        shutil.copy(ROOT / name, wf / name)
    for folder in ("workflow", "report"):
        shutil.copytree(ROOT / folder, wf / folder, symlinks=True)
    lock = wf / "requirements.lock"
    lock.write_text(re.sub(r"^numpy==\S+", "numpy==1.0.0", lock.read_text(), flags=re.M))
    cmd = [sys.executable, "-m", "snakemake", "-s", str(wf / "Snakefile"), "-d", str(tmp_path / "run"), "-n",
           "--cores", "1"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    warned = [ln for ln in proc.stderr.splitlines() if ln.startswith("environment: ")]
    assert len(warned) == 1 and "numpy" in warned[0] and "has 1.0.0" in warned[0]
    strict = tmp_path / "strict.yaml"
    strict.write_text("run: {strict_environment: true}\n")
    proc = subprocess.run(cmd + ["--configfile", str(strict)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 1
    assert "run.strict_environment is set and numpy" in proc.stderr and "Traceback" not in proc.stderr


def test_system_packages_are_reported_with_their_versions():
    versions = system_package_versions()
    assert set(versions) == {"chromium", "auto-07p", "gfortran"}
    if shutil.which("gfortran"):
        assert versions["gfortran"] and re.match(r"\d", versions["gfortran"])
