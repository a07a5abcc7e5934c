"""Shared fixtures: the derivation, and one small pipeline run, computed once per session.

The tests that use the pipeline run are marked ``slow`` and grouped on one worker
(``pytest -n 2 --dist loadgroup``), so the run is made once; so are the tests this module's
``SLOW_MODULES`` names (pipeline runs, Snakemake invocations, compiles). The fast tier is
``pytest -m "not slow"``. The pipeline runs on a copy of the package's sources made once per
process (:func:`package_copy`), so a test that changes a source changes the copy, never the
checkout's ``src/``.
"""

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
import sympy as sp

ROOT = Path(__file__).resolve().parents[1]
PIPELINE_CONFIG = ROOT / "tests" / "config" / "report.yaml"

#: The copy of ``src/`` this process's pipeline runs import (made by :func:`package_copy`).
_PACKAGE_COPY: list[Path] = []


def package_copy() -> Path:
    """The ``src/`` folder of this process's copy of the package (made on first use), which
    the pipeline runs import in place of the checkout's: a test may edit it."""
    if not _PACKAGE_COPY:
        dest = Path(tempfile.mkdtemp(prefix="cutterdyn_src_")) / "src"
        shutil.copytree(ROOT / "src", dest, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        _PACKAGE_COPY.append(dest)
    return _PACKAGE_COPY[0]


def snakemake(workdir: Path, *args: str, **popen) -> subprocess.CompletedProcess | subprocess.Popen:
    """Run the workflow on the small test config in ``workdir`` (Popen if ``popen`` is given),
    importing the package from :func:`package_copy`."""
    import os

    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir),
           "--configfile", str(PIPELINE_CONFIG), "--cores", "2", *args]
    env = {**(popen.pop("env", None) or os.environ), "PYTHONPATH": str(package_copy())}
    if popen:
        return subprocess.Popen(cmd, env=env, **popen)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=900, env=env)


def pytest_collection_modifyitems(config, items):
    """The pipeline run's users: marked slow and grouped on one worker, so it is made once."""
    for item in items:
        if "pipeline_run" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.slow)
            item.add_marker(pytest.mark.xdist_group("pipeline_run"))


@pytest.fixture(scope="session")
def pipeline_run(tmp_path_factory) -> Path:
    """One small pipeline run (every stage, one scenario, both variants) with its report."""
    d = tmp_path_factory.mktemp("pipeline_run")
    proc = snakemake(d)
    assert proc.returncode == 0, proc.stderr[-4000:]
    return d


@pytest.fixture
def base_parameters() -> dict:
    """A unit drive for the analytic tests: L = K = J1 = J2 = psi_f = 1, R = 0.1, everything else 0
    (a fresh copy for each test, so a test may change it)."""
    return dict(R=0.1, L=1.0, H=0.0, K=1.0, J1=1.0, J2=1.0, psi_f=1.0, C=0.0, kappa=0.0, gamma=0.0, chi=0.0,
                T_L=0.0, u_d=0.0, u_q=0.0, Kc=0.0, Kn=0.0)


@pytest.fixture(scope="session")
def derivation():
    from cutterdyn.model.derivation.results import derive_all

    return derive_all()


@pytest.fixture(scope="session")
def stated_parameters():
    from cutterdyn.pipeline.config import load_config
    from cutterdyn.pipeline.scenarios import resolve_scenario

    return resolve_scenario(load_config(ROOT / "config.yaml"), "stated").parameters


def gh_coefficient(coeffs, w):
    """Guckenheimer & Holmes (3.4.11): a = 1/16 (f_xxx + f_xyy + g_xxy + g_yyy)
    + 1/(16 w) (f_xy (f_xx + f_yy) - g_xy (g_xx + g_yy) - f_xx g_xx + f_yy g_yy)."""
    x, y = sp.symbols("x y")
    f = sum(c * x**i * y**j for (i, j), c in coeffs["f"].items())
    g = sum(c * x**i * y**j for (i, j), c in coeffs["g"].items())
    d = lambda e, *v: float(sp.diff(e, *v).subs({x: 0, y: 0}))  # noqa: E731
    return (d(f, x, x, x) + d(f, x, y, y) + d(g, x, x, y) + d(g, y, y, y)) / 16 + (
        d(f, x, y) * (d(f, x, x) + d(f, y, y)) - d(g, x, y) * (d(g, x, x) + d(g, y, y))
        - d(f, x, x) * d(g, x, x) + d(f, y, y) * d(g, y, y)) / (16 * w)
