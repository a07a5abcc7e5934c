"""Shared fixtures: the derivation, and one small pipeline run, computed once per session."""

import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

ROOT = Path(__file__).resolve().parents[1]
PIPELINE_CONFIG = ROOT / "tests" / "config" / "report.yaml"


def snakemake(workdir: Path, *args: str, **popen) -> subprocess.CompletedProcess | subprocess.Popen:
    """Run the workflow on the small test config in ``workdir`` (Popen if ``popen`` is given)."""
    cmd = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(workdir),
           "--configfile", str(PIPELINE_CONFIG), "--cores", "2", *args]
    if popen:
        return subprocess.Popen(cmd, **popen)
    return subprocess.run(cmd, capture_output=True, text=True, timeout=900)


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
